"""generated/: the banner and the contract of a generated module; no sympy in the runtime.

(Every model's functions are checked against sympy at random points in tests/test_models.py.)"""
import pytest

sp = pytest.importorskip("sympy")

import casadi as ca  # noqa: E402


def test_generated_modules_carry_the_banner_and_the_contract():
    import generated.rslip as g
    text = open(g.__file__).read()
    assert text.startswith("# generated from derive/models/rslip.py")
    assert "do not edit" in text.splitlines()[0]
    assert g.STATE_NAMES == ("theta", "phi", "theta_dot", "phi_dot")
    assert g.PARAM_NAMES == ("m", "g", "r", "l", "k_t")
    assert isinstance(g.stance_ode, ca.Function)


def test_no_sympy_and_no_hand_written_dynamics_in_the_runtime():
    import re
    from pathlib import Path
    root = Path(__file__).resolve().parent.parent / "rslip"
    for f in root.rglob("*.py"):
        text = f.read_text()
        assert not re.search(r"^\s*(import|from) sympy\b", text, re.M), f
        if f.name != "model.py":  # the one door to generated/
            assert not re.search(r"^\s*(import generated\b|from generated\b)|import_module\(.generated", text, re.M), f
