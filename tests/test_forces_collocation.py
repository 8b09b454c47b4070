"""Gaits of the non-conservative models as NLPs (issue 15, item 3): collocation with the speed
free against shooting on the accurate stride, every eigenvalue of the section map
(ṽ, α) → (ṽ', α'); continuation with the speed free, its folds and stability changes.

The reference is a 2-D Newton iteration on the accurate stride (below), started from the
shooting gaits of tests/forces_settings.py (the shooting helper's table)."""
import json
import math
import subprocess
import sys

import numpy as np
import pytest
from forces_settings import GAITS, SETTINGS

from rslip import collocation as co
from rslip import shooting
from rslip.accurate import stride
from rslip.model import load
from rslip.params import Params

from support import dimensionless

d = math.radians
#: the agreement the issue asks for: α (rad), ṽ (relative), eigenvalues
ALPHA_TOL, V_TOL, EIG_TOL = 1e-9, 1e-9, 1e-6
DAMPED = [i for i, s in enumerate(SETTINGS) if s[0] == "damped_rslip"]
CLOCK = [i for i, s in enumerate(SETTINGS) if s[0] == "clock_slip"]
#: the default suite's settings: the table's first two of each model
QUICK = DAMPED[:2] + CLOCK[:2]
#: this file's own settings (model, parameters, β) with a gait's (ṽ, α) near it, the reference
#: re-found by Newton in each test: a damped R-SLIP gait that folds in τ̃0 (below 0.02726), and
#: a stable clock-torqued SLIP gait (eigenvalues 0.93, −0.85) whose negative eigenvalue leaves
#: the unit circle as ψ_c0 grows
DAMPED_FOLD = ("damped_rslip", {"k10_tilde": 20, "ct_tilde": 0.05, "tau0_tilde": 0.05}, math.radians(55),
               1.6926, 0.2818)
CLOCK_FLIP = ("clock_slip", {"k_tilde": 15, "c_tilde": 0.1, "kp_tilde": 0.1, "kd_tilde": 0.1, "omega_tilde": 2.0,
                             "psi_c0": math.radians(70)}, math.radians(60), 1.8809, 0.0949)


def _section(model, prm, x, beta):
    r = stride(model, prm, x[0], x[1], beta)
    assert r.ok, r.status
    return np.array([r.v_next, r.alpha_next])


def _jacobian(model, prm, x, beta, h=1e-5):
    """d(v', α')/d(v, α) of the accurate stride: central differences at h and h/2 (v relative),
    Richardson-combined."""
    J = np.zeros((2, 2))
    for j, e in enumerate((np.array([x[0], 0.0]), np.array([0.0, 1.0]))):
        def f(s, e=e):
            return _section(model, prm, x + s * e, beta)
        J[:, j] = (4 * (f(h / 2) - f(-h / 2)) / h - (f(h) - f(-h)) / (2 * h)) / 3
    J[:, 0] /= x[0]
    return J


def newton(model, prm, v, alpha, beta, *, tol=1e-13):
    """The gait (v*, α*) at β by Newton's method on the accurate stride's section map from
    (v, α), and the eigenvalues of its Jacobian there."""
    x = np.array([v, alpha], dtype=float)
    for _ in range(30):
        dx = np.linalg.solve(_jacobian(model, prm, x, beta) - np.eye(2), x - _section(model, prm, x, beta))
        x = x + dx
        if abs(dx[0]) <= tol * x[0] and abs(dx[1]) <= tol:
            break
    else:
        raise AssertionError(f"Newton did not converge at {x}")
    return x[0], x[1], np.linalg.eigvals(_jacobian(model, prm, x, beta))


def _eig_close(a, b, tol):
    """Whether the eigenvalue pairs a and b agree to tol (in either order)."""
    a, b = np.asarray(a, complex), np.asarray(b, complex)
    return min(np.abs(a - b).max(), np.abs(a - b[::-1]).max()) <= tol


def _check_setting(i):
    name, kw, beta = SETTINGS[i]
    v_sh, a_sh, eig_sh = GAITS[i]
    model = load(name)
    prm = Params.dimensionless(model, **kw)
    # a real solve: from a guess 3% off in speed and 0.5° off in α
    sol = co.solve(model, prm, 1.03 * v_sh, beta=beta, guess_alpha=a_sh + d(0.5))
    assert sol.success, (i, sol.status)
    fp = sol.point
    v_n, a_n, eig_n = newton(model, prm, v_sh, a_sh, beta)
    # the shooting table and the Newton reference agree (the reference is sound)
    assert abs(v_n - v_sh) <= V_TOL * v_sh and abs(a_n - a_sh) <= ALPHA_TOL, i
    # collocation against both
    for v_ref, a_ref, eig_ref in ((v_n, a_n, eig_n), (v_sh, a_sh, eig_sh)):
        assert abs(fp.alpha - a_ref) <= ALPHA_TOL, (i, fp.alpha - a_ref)
        assert abs(fp.v - v_ref) <= V_TOL * v_ref, (i, fp.v - v_ref)
        assert len(fp.eigenvalues) == 2 and _eig_close(fp.eigenvalues, eig_ref, EIG_TOL), (i, fp.eigenvalues, eig_ref)
    assert sol.eigenvalues == fp.eigenvalues
    # the gait re-simulates: the accurate stride from it lands at it
    r = stride(model, prm, fp.v, fp.alpha, beta)
    assert abs(r.alpha_next - fp.alpha) <= ALPHA_TOL and abs(r.v_next - fp.v) <= V_TOL * fp.v
    # a gait of loss and injection: the stance's forces do work, and the energy balance holds
    assert r.energy_rel_error < 1e-9 and abs(r.work) > 1e-8
    assert co.stable(model, fp) == all(abs(e) < 1 for e in eig_sh)
    return fp


@pytest.mark.parametrize("i", QUICK)
def test_collocation_agrees_with_shooting_on_the_gaits(i):
    _check_setting(i)


@pytest.mark.slow
def test_collocation_agrees_with_shooting_on_every_setting():
    assert len(DAMPED) >= 10 and len(CLOCK) >= 10
    stable = {name: 0 for name, _, _ in SETTINGS}
    for i in range(len(SETTINGS)):
        fp = _check_setting(i)
        stable[SETTINGS[i][0]] += co.stable(load(SETTINGS[i][0]), fp)
    assert stable["clock_slip"] >= 1, stable


def test_the_speed_is_free_and_found_from_a_guess():
    """The same gait from two speed guesses (the speed is an unknown), and a conservative
    model's speed stays the given one with eigenvalues exactly (1, slope)."""
    name, kw, beta, v_sh, a_sh = CLOCK_FLIP
    model = load(name)
    prm = Params.dimensionless(model, **kw)
    a = co.solve(model, prm, 0.95 * v_sh, beta=beta, guess_alpha=a_sh)
    b = co.solve(model, prm, 1.05 * v_sh, beta=beta, guess_alpha=a_sh)
    assert a.success and b.success
    assert abs(a.point.v - b.point.v) <= V_TOL * v_sh and abs(a.point.alpha - b.point.alpha) <= ALPHA_TOL
    # the warm start keeps its speed
    c = co.solve(model, prm, 9.0, beta=beta, warm=a)
    assert c.success and abs(c.point.v - a.point.v) <= V_TOL * v_sh
    rs = dimensionless("rslip", 20.0)
    s = co.solve(rs.model, rs, 2.0, beta=d(55), guess_alpha=d(10))
    assert s.success and s.point.v == 2.0
    assert s.eigenvalues == (1.0, s.point.slope) and s.point.eigenvalues == s.eigenvalues


def test_a_damped_model_without_its_forces_finds_a_conservative_gait():
    """damped_rslip with c_t = τ = 0 is the R-SLIP: its gaits are a family over the speed, and
    the speed-free solve lands on one of them near the given speed (the NLP's objective), an
    R-SLIP fixed point at the speed found, with the eigenvalues 1 (energy) and the R-SLIP's
    slope there."""
    dm = dimensionless("damped_rslip", 20.0)
    s = co.solve(dm.model, dm, 2.0, beta=d(55), guess_alpha=d(10))
    assert s.success
    rs = dimensionless("rslip", 20.0)
    fp = s.point
    assert abs(fp.v - 2.0) < 1e-6
    r = stride(rs.model, rs, fp.v, fp.alpha, d(55))
    assert abs(r.alpha_next - fp.alpha) <= ALPHA_TOL and abs(r.v_next - fp.v) <= V_TOL * fp.v
    assert _eig_close(s.eigenvalues, [1.0, shooting.slope(rs.model, rs, fp.v, fp.alpha, d(55))], EIG_TOL)


def test_fixed_points_scan_and_solve_a_non_conservative_model():
    name, kw, beta, v0, a0 = CLOCK_FLIP
    model = load(name)
    prm = Params.dimensionless(model, **kw)
    v_sh, a_sh, _ = newton(model, prm, v0, a0, beta)
    sols = co.fixed_points(model, prm, v_sh, beta=beta)
    found = [s.point for s in sols if s.success]
    assert any(abs(fp.alpha - a_sh) <= ALPHA_TOL and abs(fp.v - v_sh) <= V_TOL * v_sh for fp in found), found
    # no gait twice, sorted by α
    alphas = [fp.alpha for fp in found]
    assert alphas == sorted(alphas) and len(set(np.round(alphas, 7))) == len(alphas)


# --- continuation ---------------------------------------------------------------------------

def _start(setting):
    name, kw, beta, v0, a0 = setting
    model = load(name)
    prm = Params.dimensionless(model, **kw)
    sol = co.solve(model, prm, v0, beta=beta, guess_alpha=a0)
    assert sol.success
    return model, prm, beta, sol


def test_continuation_in_a_force_parameter_traces_the_gait_with_its_speed():
    model, prm, beta, sol = _start(DAMPED_FOLD)
    br = co.continuation(model, prm, sol.point.v, sol, parameter="tau0_tilde", values=[0.06, 0.07])
    assert br.end == "completed", br.end
    assert [p.value for p in br.points[1:]] == pytest.approx([0.06, 0.07], abs=1e-12)
    for p in br.points[1:]:
        v_n, a_n, eig_n = newton(model, prm.replace(tau0_tilde=p.value), p.point.v, p.point.alpha, beta)
        assert abs(p.point.alpha - a_n) <= ALPHA_TOL and abs(p.point.v - v_n) <= V_TOL * v_n
        assert _eig_close(p.eigenvalues, eig_n, EIG_TOL)
    # the torque's work grows with τ0: the gait goes slower and steeper (no fold here)
    assert br.points[2].point.v < br.points[1].point.v < br.points[0].point.v and not br.folds
    with pytest.raises(ValueError, match="speed is an unknown"):
        co.continuation(model, prm, sol.point.v, sol, parameter="v", values=[2.0])


@pytest.mark.slow
def test_continuation_goes_round_a_fold_where_an_eigenvalue_is_one():
    """damped_rslip (k̃10% = 20, c̃t = 0.05, β = 55°) from τ̃0 = 0.04 down: the gait speeds up
    until a fold near τ̃0 = 0.02726, where the section map has the eigenvalue 1 (det(A − I) = 0
    on the accurate stride), and comes back on a faster branch."""
    name, kw, beta, _, _ = DAMPED_FOLD
    model = load(name)
    prm = Params.dimensionless(model, **{**kw, "tau0_tilde": 0.04})
    sol = co.solve(model, prm, 1.8, beta=beta, guess_alpha=d(12))
    assert sol.success
    # toward 0, below the fold: the branch turns there and comes back (the step cap ends it)
    br = co.continuation(model, prm, sol.point.v, sol, parameter="tau0_tilde", values=np.linspace(0.04, 0.0, 9)[1:],
                         max_steps=26)
    assert br.folds and br.end != "completed", br.end
    f = br.folds[0]
    assert 0.0272 < f.value < 0.0273
    assert min(abs(e - 1) for e in f.eigenvalues) < 1e-6
    # the fold by other means: the eigenvalue-1 condition on the accurate stride's Jacobian
    J = _jacobian(model, prm.replace(tau0_tilde=f.value), np.array([f.point.v, f.point.alpha]), beta)
    assert abs(np.linalg.det(J - np.eye(2))) < 1e-5
    # before the fold τ̃0 falls along the path, after it τ̃0 grows again on a faster branch
    i = next(k for k, p in enumerate(br.path) if p is f)
    before, after = br.path[:i], br.path[i + 1:]
    assert all(p.value > f.value for p in before + after) and after
    assert all(p.point.v < f.point.v for p in before) and all(p.point.v > f.point.v for p in after)
    p = after[-1]
    # the point re-simulates to the tolerances; its distance to the exact gait is that residual over
    # min |1 - λ|, large this close to the fold (an eigenvalue 0.9996 on the faster branch)
    assert p.point.residual <= ALPHA_TOL
    v_n, a_n, _ = newton(model, prm.replace(tau0_tilde=p.value), p.point.v, p.point.alpha, beta)
    gain = 1 / min(abs(1 - e) for e in p.eigenvalues)
    assert abs(p.point.alpha - a_n) <= ALPHA_TOL * gain and abs(p.point.v - v_n) <= V_TOL * v_n * gain


def test_continuation_reports_a_stability_change_from_all_eigenvalues():
    """clock_slip from a stable gait (eigenvalues 0.93, −0.85) in ψ_c0: the negative eigenvalue
    leaves the unit circle (a period doubling; |slope| alone says nothing of it)."""
    model, prm, beta, sol = _start(CLOCK_FLIP)
    assert co.stable(model, sol.point)
    psi0 = prm.psi_c0
    br = co.continuation(model, prm, sol.point.v, sol, parameter="psi_c0", values=psi0 + np.array([0.05, 0.1, 0.15]))
    assert br.stability_changes, [(p.value, p.eigenvalues) for p in br.points]
    c = br.stability_changes[0]
    before = [p for p in br.points if p.value < c]
    after = [p for p in br.points if p.value > c]
    assert before and after
    assert co.stable(model, before[-1].point) and not co.stable(model, after[0].point)
    # on the accurate stride: an eigenvalue's modulus crosses 1 between the two points
    for p, inside in ((before[-1], True), (after[0], False)):
        _, _, eig = newton(model, prm.replace(psi_c0=p.value), p.point.v, p.point.alpha, beta)
        assert (max(abs(eig)) < 1) == inside


def test_cli_continue_on_a_damped_model(tmp_path):
    name, kw, beta, v0, a0 = DAMPED_FOLD
    model = load(name)
    v_sh, a_sh, _ = newton(model, Params.dimensionless(model, **kw), v0, a0, beta)
    out = subprocess.run([sys.executable, "-m", "rslip.cli", "continue", "--model", name, "--k", "20",
                          "--set", "ct_tilde=0.05", "--set", "tau0_tilde=0.05", "--v", f"{1.02 * v_sh}",
                          "--alpha", f"{math.degrees(a_sh)}", "--beta", f"{math.degrees(beta)}",
                          "--param", "tau0_tilde", "--to", "0.06", "--steps", "2", "--json"],
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    res = json.loads(out.stdout)
    assert res["end"] == "completed" and res["parameter"] == "tau0_tilde"
    first = res["branch"][0]
    assert abs(first["v"] - v_sh) <= V_TOL * v_sh and abs(d(first["alpha_deg"]) - a_sh) <= ALPHA_TOL
    assert len(first["eigenvalues"]) == 2 and first["stable"] is False
    last = res["branch"][-1]
    assert last["value"] == pytest.approx(0.06, abs=1e-12)
    prm = Params.dimensionless(model, **{**kw, "tau0_tilde": 0.06})
    v_n, a_n, _ = newton(model, prm, last["v"], d(last["alpha_deg"]), beta)
    assert abs(d(last["alpha_deg"]) - a_n) <= 1e-9 and abs(last["v"] - v_n) <= 1e-9 * v_n
    # the speed is not a continuation parameter of a non-conservative model
    bad = subprocess.run([sys.executable, "-m", "rslip.cli", "continue", "--model", name, "--k", "20",
                          "--set", "ct_tilde=0.05", "--set", "tau0_tilde=0.05", "--v", f"{v_sh}",
                          "--alpha", f"{math.degrees(a_sh)}", "--beta", f"{math.degrees(beta)}",
                          "--param", "v", "--to", "2.5"], capture_output=True, text=True, timeout=600)
    assert bad.returncode != 0 and "--param" in bad.stderr and len(bad.stderr.strip().splitlines()) == 1
