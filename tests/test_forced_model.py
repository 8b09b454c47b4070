"""A model file written outside the zoo, with a dissipation function and a generalized force,
derives and runs every CLI tool (issue 15's acceptance).

The model is tests/data/thrust_slip.py: a SLIP whose leg has a viscous damper c and a constant
thrust f beside its spring (D = c L̇²/2, Q = (f, 0)), its lift-off where the leg's whole force
k (l0 − L) − c L̇ + f vanishes. It is copied into a temporary models folder beside the SLIP,
generated there (``python -m derive --models DIR --out GEN``) and run through the CLI with
``RSLIP_GENERATED=GEN``: ``models``, ``stride``, ``steps``, ``steps-to-fall``, ``return-map``,
``fixed-points`` and ``continue``. With c = f = 0 it is the SLIP. At k̃ = 20, c̃ = 0.1, f̃ = 1.2,
β = 65° the damper's loss and the thrust's work balance on a gait near ṽ = 2.1, α = 13°.
"""
import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("sympy")

ROOT = Path(__file__).resolve().parent.parent
MODEL_FILE = ROOT / "tests" / "data" / "thrust_slip.py"
FORCES = ["--model", "thrust_slip", "--k", "20", "--set", "c_tilde=0.1", "--set", "f_tilde=1.2"]
BETA = 65.0


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("forced")
    models, gen = tmp / "models", tmp / "generated"
    models.mkdir()
    shutil.copy(MODEL_FILE, models / "thrust_slip.py")
    shutil.copy(ROOT / "derive" / "models" / "slip.py", models / "slip.py")
    r = subprocess.run([sys.executable, "-m", "derive", "--models", str(models), "--out", str(gen)], cwd=ROOT,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    return gen


@pytest.fixture
def library(generated, monkeypatch):
    """The library on the generated folder, in this process: (load, Params)."""
    monkeypatch.setenv("RSLIP_GENERATED", str(generated))
    from rslip.model import load
    from rslip.params import Params
    return load, Params


def rslip(gen, *args):
    env = dict(os.environ, RSLIP_GENERATED=str(gen), PYTHONPATH=str(ROOT))
    r = subprocess.run([sys.executable, "-m", "rslip.cli", *args], cwd=ROOT, env=env, capture_output=True,
                       text=True, timeout=900)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def _params(library, **given):
    load, Params = library
    model = load("thrust_slip")
    return model, Params.dimensionless(model, figure_k=20.0, **given)


def test_models_lists_the_forced_model(generated):
    d = rslip(generated, "models", "--json")
    m = next(m for m in d["models"] if m["name"] == "thrust_slip")
    assert [s["name"] for s in m["states"]] == ["L", "psi", "L_dot", "psi_dot", "t", "W"]
    assert [p["name"] for p in m["parameters"]] == ["m", "g", "l0", "k", "c", "f"]
    assert {g["name"] for g in m["groups"]} >= {"k_tilde", "c_tilde", "f_tilde"}


def test_stride_balances_the_energy_and_reduces_to_the_slip(generated, library):
    args = ["--v", "2.1", "--alpha", "12", "--beta", str(BETA), "--json"]
    s = rslip(generated, "stride", *FORCES, *args)
    assert s["status"] == "ok" and s["energy_rel_error"] < 1e-9
    model, prm = _params(library, c_tilde=0.1, f_tilde=1.2)
    from rslip.accurate import stride
    r = stride(model, prm, 2.1, math.radians(12), math.radians(BETA))
    assert s["work"] == pytest.approx(r.work, abs=1e-12) and abs(r.work) > 1e-3
    assert s["v_next"] == pytest.approx(r.v_next, abs=1e-12)
    # the flight keeps the mass's energy: from lift-off down to the touchdown height at v_next
    lo = s["liftoff"]
    h_td = math.sin(math.radians(BETA))
    assert 0.5 * s["v_next"] ** 2 + h_td == pytest.approx(0.5 * (lo["xd"] ** 2 + lo["zd"] ** 2) + lo["z"], abs=1e-12)
    # the damper and the thrust switched off: the SLIP
    args = ["--v", "2.1", "--alpha", "12", "--beta", "60", "--json"]
    off = rslip(generated, "stride", "--model", "thrust_slip", "--k", "20", *args)
    slip = rslip(generated, "stride", "--model", "slip", "--k", "20", *args)
    assert off["status"] == slip["status"] == "ok" and off["work"] == 0.0
    assert abs(off["alpha_next_deg"] - slip["alpha_next_deg"]) < math.degrees(1e-9)
    assert abs(off["stance_time"] - slip["stance_time"]) < 1e-9
    assert abs(off["v_next"] - 2.1) < 1e-9


def test_steps_carry_the_speed(generated, library):
    st = rslip(generated, "steps", *FORCES, "--v", "2.1", "--alpha", "12", "--beta", str(BETA), "--json")
    model, prm = _params(library, c_tilde=0.1, f_tilde=1.2)
    from rslip.accurate import steps_to_fall
    want = steps_to_fall(model, prm, 2.1, math.radians(12), math.radians(BETA))
    assert st["steps"] == want.steps >= 2
    np.testing.assert_allclose(st["speeds"], want.speeds, atol=1e-12)
    assert len(set(np.round(st["speeds"], 9))) > 1   # the speed changes stride to stride


def _steps_at_fixed_speed(model, prm, v, alpha, beta, cap=24):
    """Steps-to-fall as if the speed stayed v (the conservative map): the wrong map here."""
    from rslip.accurate import stride
    for n in range(cap):
        r = stride(model, prm, v, alpha, beta)
        if not r.ok:
            return n
        alpha = r.alpha_next
    return cap


def test_steps_to_fall_grid_is_the_map_in_the_whole_touchdown_state(generated, library):
    """Each cell of the grid is the accurate steps-to-fall that lands every stride with the
    speed the last one gave it (the batched engine may differ at a few boundary cells), also at
    the cells where keeping the speed would count otherwise."""
    grid = rslip(generated, "steps-to-fall", *FORCES, "--v", "2.1", "--step", "10", "--no-progress", "--json")
    model, prm = _params(library, c_tilde=0.1, f_tilde=1.2)
    from rslip.accurate import steps_to_fall
    got = np.array(grid["steps"])   # rows beta, columns alpha
    assert got.shape == (10, 10)
    same = total = 0
    differ = []
    for i, a in enumerate(grid["alpha_deg"]):
        for j, b in enumerate(grid["beta_deg"]):
            if not (0 < a < 90 and 0 < b < 90):
                continue
            total += 1
            want = steps_to_fall(model, prm, 2.1, math.radians(a), math.radians(b)).steps
            same += got[j, i] == want
            # the first stride is the same in both maps: they can differ only after it
            if want and want != _steps_at_fixed_speed(model, prm, 2.1, math.radians(a), math.radians(b)):
                differ.append((a, b, want, got[j, i]))
    assert same >= 0.95 * total
    assert differ, "no cell tells the two maps apart"
    assert all(w == g for _, _, w, g in differ), differ


def test_return_map_reports_the_next_speed(generated, library):
    rm = rslip(generated, "return-map", *FORCES, "--v", "2.1", "--beta", str(BETA), "--step", "5", "--no-progress",
               "--json")
    row = rm["betas"][0]
    assert "v_next" in row, "the return map of a non-conservative model reports v_next beside alpha_next"
    model, prm = _params(library, c_tilde=0.1, f_tilde=1.2)
    from rslip.accurate import stride
    checked = 0
    for a, an, vn in zip(row["alpha_deg"], row["alpha_next_deg"], row["v_next"]):
        if an is None or not 0 < a < 90:
            continue
        r = stride(model, prm, 2.1, math.radians(a), math.radians(BETA))
        assert r.ok and abs(math.radians(an) - r.alpha_next) < 1e-8 and abs(vn - r.v_next) < 1e-8
        checked += 1
    assert checked >= 3


def _periodic(library, c, f, v, alpha_deg):
    """(α' − α, v' − v) of the accurate stride at a reported gait, rad and speed."""
    model, prm = _params(library, c_tilde=c, f_tilde=f)
    from rslip.accurate import stride
    r = stride(model, prm, v, math.radians(alpha_deg), math.radians(BETA))
    assert r.ok
    return abs(r.alpha_next - math.radians(alpha_deg)), abs(r.v_next - v)


def _gait_oracle(library, c, f, v, alpha_deg):
    """The gait (v, α deg) at β = BETA near (v, α): scipy's fsolve on the accurate stride, an
    independent reference."""
    from scipy.optimize import fsolve
    model, prm = _params(library, c_tilde=c, f_tilde=f)
    from rslip.accurate import stride

    def F(u):
        r = stride(model, prm, u[0], u[1], math.radians(BETA))
        return [r.alpha_next - u[1], r.v_next - u[0]]

    u, _, ok, msg = fsolve(F, [v, math.radians(alpha_deg)], xtol=1e-13, full_output=True)
    assert ok == 1, msg
    assert max(abs(x) for x in F(u)) < 1e-11
    return float(u[0]), math.degrees(u[1])


def test_fixed_points_of_the_speed_and_the_angle(generated, library):
    fp = rslip(generated, "fixed-points", *FORCES, "--v", "2.1", "--beta", str(BETA), "--json")
    assert fp["fixed_points"], fp.get("failed_solves")
    for p in fp["fixed_points"]:
        assert {"alpha_deg", "beta_deg", "v", "eigenvalues", "stable"} <= set(p)
        assert len(p["eigenvalues"]) == 2
        da, dv = _periodic(library, 0.1, 1.2, p["v"], p["alpha_deg"])
        assert da < 1e-9 and dv < 1e-9 * p["v"], (p, da, dv)
        assert p["stable"] == all(math.hypot(*e) < 1 for e in p["eigenvalues"])
    v, a = _gait_oracle(library, 0.1, 1.2, 2.1, 13.0)
    low = min(fp["fixed_points"], key=lambda p: abs(p["alpha_deg"] - a))
    assert low["v"] == pytest.approx(v, rel=1e-9) and low["alpha_deg"] == pytest.approx(a, abs=math.degrees(1e-9))


def test_continue_in_the_thrust(generated, library):
    v, a = _gait_oracle(library, 0.1, 1.2, 2.1, 13.0)
    br = rslip(generated, "continue", *FORCES, "--v", repr(v), "--alpha", repr(a), "--beta", str(BETA),
               "--param", "f", "--to", "1.3", "--steps", "2", "--json")
    pts = br["branch"]
    assert pts and pts[-1]["value"] == pytest.approx(1.3)
    for p in pts:
        da, dv = _periodic(library, 0.1, p["value"], p["v"], p["alpha_deg"])
        assert da < 1e-8 and dv < 1e-8 * p["v"], (p, da, dv)
    assert pts[0]["v"] == pytest.approx(v, rel=1e-8)
    v1, a1 = _gait_oracle(library, 0.1, 1.3, v, a)
    assert pts[-1]["v"] == pytest.approx(v1, rel=1e-8) and abs(v1 - v) > 1e-3   # more thrust, another speed
