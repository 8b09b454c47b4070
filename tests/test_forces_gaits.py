"""Gaits of the non-conservative zoo models where the damper's loss and the hip torque's injection
balance (issue 15, item 6), found by shooting in the section state (v, α): the table of
tests/forces_settings.py re-found, re-simulated and their eigenvalues checked against the exact
derivative of the stride (variational equations) and a plain finite difference; with no force the
2-D machinery reproduces the conservative models' fixed points."""
import json
import math

import numpy as np
import pytest
from forces_settings import GAITS, SETTINGS

from rslip import shooting as sh
from rslip.accurate import stride
from rslip.cli import main
from rslip.control import section_step
from rslip.model import load
from rslip.params import Params

from support import damper_work

d = math.radians
CASES = list(zip(SETTINGS, GAITS))
TORQUE = {"damped_rslip": ("tau_0", "tau_1"), "regulated_rslip": ("tau_0", "tau_1", "kappa"),
          "clock_slip": ("k_p", "k_d")}
IDS = [f"{name}-{i}" for i, ((name, _, _), _) in enumerate(CASES)]


def _params(name, kw):
    m = load(name)
    return m, Params.dimensionless(m, **kw)


def _stable(eig):
    return all(abs(e) < 1 for e in eig)


def _refind(case):
    """The table's gait re-found by fixed_points_given_beta from a round speed near it."""
    (name, kw, beta), (v, alpha, eig) = case
    m, p = _params(name, kw)
    fps = sh.fixed_points_given_beta(m, p, round(v, 1), beta)
    near = [f for f in fps if abs(f.alpha - alpha) < 1e-6 and abs(f.v - v) < 1e-6 * v]
    assert len(near) == 1, [(f.v, math.degrees(f.alpha)) for f in fps]
    return m, p, near[0]


def _check(case):
    (name, kw, beta), (v, alpha, eig) = case
    m, p, fp = _refind(case)
    assert not m.conservative and not fp.conservative and fp.method == "shooting"
    # the table's numbers, as found again
    assert abs(fp.alpha - alpha) < 1e-9 and abs(fp.v - v) < 1e-9 * v and fp.beta == beta
    assert len(fp.eigenvalues) == 2
    assert max(min(abs(e - f) for f in eig) for e in fp.eigenvalues) < 1e-7
    assert fp.stable == _stable(fp.eigenvalues) == _stable(eig)
    # the 2-D Newton re-simulates: a periodic stride in the whole touchdown state
    r = stride(m, p, fp.v, fp.alpha, fp.beta)
    assert r.ok and abs(r.alpha_next - fp.alpha) < 1e-10 and abs(r.v_next - fp.v) < 1e-10 * fp.v
    assert fp.residual < 1e-10
    # loss and injection balance: over the gait's stance the damper takes energy and the torque puts it
    # back (its work W less the damper's, by quadrature); from the gait's touchdown the damper alone
    # slows the mass. (The torque alone is no stride of the damped R-SLIP: with no damper the spring is
    # at rest at touchdown, nothing holds the foot down against the torque's reaction, ground_pull.)
    torque = TORQUE[name]
    dense = stride(m, p, fp.v, fp.alpha, fp.beta, dense=True)
    w_damper = damper_work(m, p, dense)
    assert w_damper < -1e-3 and dense.work - w_damper > 1e-3
    # the net work is the energy the spring still holds at lift-off, which the massless leg loses in flight
    lo = dense.liftoff
    e_mass = 0.5 * p.mass * (lo.xd ** 2 + lo.zd ** 2) + p.mass * p.gravity * lo.z
    spring = float(m.fn.energy(dense.liftoff_state, p.vector())[0]) - e_mass
    assert spring > 0 and dense.work == pytest.approx(spring, abs=1e-9)
    only_damper = stride(m, p.replace(**{t: 0.0 for t in torque}), fp.v, fp.alpha, fp.beta)
    assert only_damper.ok and only_damper.v_next < fp.v - 1e-3
    return m, p, fp


def test_the_table_holds_at_least_12_settings_of_each_model_with_a_stable_gait_each():
    for name in ("damped_rslip", "clock_slip"):
        rows = [(s, g) for s, g in CASES if s[0] == name]
        assert len({(repr(sorted(s[1].items())), s[2]) for s, _ in rows}) == len(rows) >= 12
        assert any(_stable(g[2]) for _, g in rows), name
        for (_, _, beta), (v, alpha, _) in rows:
            assert 0.5 < v < 4 and d(2) < alpha < d(50) and 0 < beta < math.pi / 2


# the default suite: the first stable and the first unstable gait of each model
FEW = sorted(next(i for i, (s, g) in enumerate(CASES) if s[0] == n and _stable(g[2]) == st)
             for n in ("damped_rslip", "clock_slip") for st in (True, False))


@pytest.mark.parametrize("i", FEW, ids=lambda i: IDS[i])
def test_a_few_gaits_are_found_again_and_resimulate(i):
    _check(CASES[i])


@pytest.mark.slow
@pytest.mark.parametrize("i", range(len(CASES)), ids=IDS)
def test_every_gait_is_found_again_and_resimulates(i):
    _check(CASES[i])


@pytest.mark.parametrize("i", FEW, ids=lambda i: IDS[i])
def test_eigenvalues_match_the_exact_and_a_plain_finite_difference_jacobian(i):
    (name, kw, beta), (v, alpha, eig) = CASES[i]
    m, p = _params(name, kw)
    fp = sh.newton(m, p, v, alpha, beta=beta)
    assert fp is not None
    # exact: the stance's variational equations (rslip.control.section_step), section at the touchdown height
    st = section_step(m, p, fp.v, fp.alpha, beta, float(m.fn.touchdown_height(beta, p.vector())))
    J = np.array([[st.jacobian[1, 0], st.jacobian[1, 1]], [st.jacobian[0, 0], st.jacobian[0, 1]]])  # (v', α')/(v, α)
    ev = np.linalg.eigvals(J)
    assert max(min(abs(e - f) for f in ev) for e in fp.eigenvalues) < 1e-8
    # a plain central difference of the accurate stride (step 1e-6): good to ~1e-6
    h = 1e-6
    F = [[sh.section_map(m, p, fp.v + s * h * (j == 0), fp.alpha + s * h * (j == 1), beta) for s in (1, -1)]
         for j in (0, 1)]
    Jc = np.array([[(F[j][0][k] - F[j][1][k]) / (2 * h) for j in (0, 1)] for k in (0, 1)])
    assert np.abs(Jc - J).max() < 1e-5
    ec = np.linalg.eigvals(Jc)
    assert max(min(abs(e - f) for f in ec) for e in fp.eigenvalues) < 1e-5


def test_given_alpha_finds_the_landing_angle_and_speed_of_a_stable_gait():
    i = next(i for i, (s, g) in enumerate(CASES) if _stable(g[2]) and s[0] == "damped_rslip")
    (name, kw, beta), (v, alpha, eig) = CASES[i]
    m, p = _params(name, kw)
    fps = sh.fixed_points_given_alpha(m, p, round(v, 1), alpha)
    near = [f for f in fps if abs(f.beta - beta) < 1e-6]
    assert len(near) == 1
    assert abs(near[0].beta - beta) < 1e-9 and abs(near[0].v - v) < 1e-9 * v and near[0].alpha == alpha
    assert near[0].stable and max(min(abs(e - f) for f in eig) for e in near[0].eigenvalues) < 1e-7


@pytest.mark.parametrize("forced, base, k, v, beta", [("damped_rslip", "rslip", 20.0, 2.0, 55.0),
                                                      ("clock_slip", "slip", 10.0, 2.0, 60.0)])
def test_without_forces_the_2d_machinery_gives_the_conservative_fixed_points(forced, base, k, v, beta):
    """No damper, no torque: the non-conservative path (the model is declared non-conservative)
    finds the conservative model's fixed points at the given speed, with a multiplier 1 along v."""
    m, p = load(forced), Params.dimensionless(load(forced), figure_k=k)
    mb, pb = load(base), Params.dimensionless(load(base), figure_k=k)
    assert not m.conservative and mb.conservative
    got = sh.fixed_points_given_beta(m, p, v, d(beta))
    ref = sh.fixed_points_given_beta(mb, pb, v, d(beta))
    assert len(got) == len(ref) >= 1
    for g, r in zip(got, ref):
        assert abs(g.v - v) < 1e-12 * v and abs(g.alpha - r.alpha) < 1e-9 and r.eigenvalues == (1.0, r.slope)
        assert sorted(abs(e) for e in g.eigenvalues) == pytest.approx(sorted([1.0, abs(r.slope)]), abs=1e-6)
        assert min(abs(e - 1) for e in g.eigenvalues) < 1e-8 and not g.conservative
    # from a seed off the family, Newton ends on it: the conservative fixed point at the speed it reached
    fp = sh.newton(m, p, v, got[0].alpha + d(1.0), beta=d(beta))
    assert fp is not None and fp.v != v
    at = [r for r in sh.fixed_points_given_beta(mb, pb, fp.v, d(beta)) if abs(r.alpha - fp.alpha) < 1e-3]
    assert len(at) == 1 and abs(at[0].alpha - fp.alpha) < 1e-9
    assert min(abs(e - 1) for e in fp.eigenvalues) < 1e-7
    assert min(abs(e - at[0].slope) for e in fp.eigenvalues) < 1e-6


def test_stability_rules():
    base = dict(alpha=0.2, beta=1.0, stance_time=1.0, flight_time=1.0, residual=0.0, method="shooting", v=2.0)
    # conservative: the slope decides (the multiplier 1 along v is not a loss of stability)
    assert sh.FixedPoint(slope=0.5, eigenvalues=(1.0, 0.5), **base).stable
    assert not sh.FixedPoint(slope=1.5, eigenvalues=(1.0, 1.5), **base).stable
    # non-conservative: every eigenvalue inside the unit circle, complex pairs by modulus
    assert not sh.FixedPoint(slope=0.5, eigenvalues=(1.01, 0.5), conservative=False, **base).stable
    assert sh.FixedPoint(slope=0.5, eigenvalues=(0.5 + 0.7j, 0.5 - 0.7j), conservative=False, **base).stable
    assert not sh.FixedPoint(slope=0.5, eigenvalues=(0.6 + 0.8j, 0.6 - 0.8j), conservative=False, **base).stable


def test_cli_fixed_points_of_a_non_conservative_model(capsys):
    (name, kw, beta), (v, alpha, eig) = next((s, g) for s, g in CASES if s[0] == "damped_rslip" and _stable(g[2]))
    sets = [a for k, val in kw.items() if k != "k10_tilde" for a in ("--set", f"{k}={val!r}")]
    args = ["fixed-points", "--model", name, "--k", repr(kw["k10_tilde"]), *sets, "--v", f"{v:.1f}",
            "--beta", repr(math.degrees(beta)), "--method", "shooting"]
    assert main([*args, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    fp = next(f for f in out["fixed_points"] if abs(f["alpha_deg"] - math.degrees(alpha)) < 1e-6)
    assert abs(fp["v"] - v) < 1e-9 * v and abs(fp["alpha_deg"] - math.degrees(alpha)) < 1e-7
    assert abs(fp["beta_deg"] - math.degrees(beta)) < 1e-9 and fp["stable"] is True
    assert len(fp["eigenvalues"]) == 2 and all(len(e) == 2 for e in fp["eigenvalues"])
    assert max(min(abs(complex(*e) - f) for f in eig) for e in fp["eigenvalues"]) < 1e-7
    assert main(args) == 0
    text = capsys.readouterr().out
    moduli = ", ".join(f"{abs(e):.5f}" for e in eig)
    assert f"v {v:.8g} ṽ, |eigenvalues| {moduli} (stable)" in text


def test_cli_fixed_points_of_a_conservative_model_carry_v_and_both_eigenvalues(capsys):
    assert main(["fixed-points", "--robot", "rhex2014", "--speed", "1.5", "--alpha", "10", "--method", "shooting",
                 "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["fixed_points"]
    for f in out["fixed_points"]:
        assert f["v"] == 1.5 and f["eigenvalues"] == [[1.0, 0.0], [f["slope"], 0.0]]  # m/s; (1, slope)
        assert f["stable"] == (abs(f["slope"]) < 1)
