"""generated/: every CasADi function equals its sympy expression at random points."""
import numpy as np
import pytest

sp = pytest.importorskip("sympy")

import casadi as ca  # noqa: E402
from derive.mechanics import derive  # noqa: E402
from derive.models import rslip as rslip_model  # noqa: E402
from derive.models import slip as slip_model  # noqa: E402
from rslip.model import load  # noqa: E402


@pytest.mark.parametrize("decl", [rslip_model.MODEL, slip_model.MODEL], ids=["rslip", "slip"])
def test_generated_functions_equal_sympy(decl, rng):
    derived = derive(decl)
    model = load(decl.name)
    assert set(f.name for f in derived.functions) == set(model.functions)
    for fn in derived.functions:
        cas = model.functions[fn.name]
        assert cas.name_in() == [n for n, _ in fn.inputs]
        assert cas.name_out() == [n for n, _ in fn.outputs]
        syms = [s for _, group in fn.inputs for s in group]
        lam = [sp.lambdify(syms, mat, "numpy") for _, mat in fn.outputs]
        for _ in range(10):
            vals = rng.uniform(0.4, 0.8, size=len(syms))  # keeps l < 2r (the acos of phi0 is real)
            groups, k = [], 0
            for _, group in fn.inputs:
                groups.append(vals[k:k + len(group)])
                k += len(group)
            outs = cas(*groups)
            outs = outs if isinstance(outs, (list, tuple)) else [outs]
            for got, f in zip(outs, lam):
                want = np.asarray(f(*vals), dtype=float)
                np.testing.assert_allclose(np.asarray(got).reshape(want.shape), want, rtol=1e-12, atol=1e-12,
                                           err_msg=fn.name)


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
