"""Periodic gaits as NLPs: collocation against shooting, exact slopes against finite differences."""
import json
import math
import subprocess
import sys

import numpy as np
import pytest

from rslip import collocation as co
from rslip import shooting
from rslip.model import load
from rslip.params import Params
from rslip.robot import robot

from support import dimensionless

d = math.radians
SETTINGS = [(m, k, v, given, val)
            for m, ks in (("rslip", (10.0, 20.0, 30.0)), ("slip", (10.0, 20.0, 30.0)))
            for k in ks for v in (2.0, 2.5)
            for given, val in (("alpha", 10.0), ("beta", 55.0 if m == "rslip" else 50.0))]


#: the issue's examples: shooting finds α* = 36.146° and 72.195° (R-SLIP k̃10% = 10, ṽ = 2.5,
#: β = 50°) and α* = 54.565° (k̃10% = 20, ṽ = 3, β = 60°), which a fixed 16×4 mesh missed
HARD = [("rslip", 10.0, 2.5, "beta", 50.0), ("rslip", 20.0, 3.0, "beta", 60.0),
        ("rslip", 20.0, 3.0, "beta", 65.0), ("rslip", 20.0, 3.0, "beta", 85.0)]
#: settings of both models for the slow test (≥ 50 of them with fixed points): speeds,
#: stiffnesses, both given angles
SLOW = [(m, k, v, given, val)
        for m in ("rslip", "slip") for k in (5.0, 10.0, 15.0, 20.0, 25.0, 30.0) for v in (1.5, 2.0, 3.0)
        for given, val in (("alpha", 10.0), ("alpha", 30.0), ("beta", 50.0 if m == "rslip" else 60.0))] + HARD


def _pairs(model, k, v, given, val):
    prm = dimensionless(model, k)
    if given == "alpha":
        col = co.fixed_points(prm.model, prm, v, alpha=d(val))
        sh = shooting.fixed_points_given_alpha(prm.model, prm, v, d(val))
    else:
        col = co.fixed_points(prm.model, prm, v, beta=d(val))
        sh = shooting.fixed_points_given_beta(prm.model, prm, v, d(val))
    return col, sh


def _compare(settings):
    """Every shooting fixed point is found, by collocation (not the fallback), to 1e-9 rad in α
    and β and 1e-6 in the slope; returns the number of fixed points compared and of settings
    with at least one."""
    compared, with_points = 0, 0
    for setting in settings:
        col, sh = _pairs(*setting)
        assert all(c.success for c in col), (setting, [c.status for c in col])
        assert len(col) == len(sh), setting
        for c in col:
            assert c.point.method == "collocation", (setting, c.point.collocation_failure)
            match = [s for s in sh if abs(s.alpha - c.point.alpha) < 1e-3 and abs(s.beta - c.point.beta) < 1e-3]
            assert match, (setting, c.point)
            s = match[0]
            assert abs(s.alpha - c.point.alpha) < 1e-9 and abs(s.beta - c.point.beta) < 1e-9, (setting, c.history)
            assert abs(s.slope - c.point.slope) < 1e-6, (setting, s.slope, c.point.slope)
            assert c.point.resimulation_residual <= co.ACCEPT
            assert c.point.mesh == c.mesh.shape and c.point.refinements == c.refinements
            compared += 1
        with_points += bool(col)
    return compared, with_points


def test_collocation_agrees_with_shooting_on_24_settings():
    assert _compare(SETTINGS)[0] >= 20


def test_collocation_finds_the_gaits_a_fixed_mesh_missed():
    assert _compare(HARD[:2])[0] >= 3
    col, _ = _pairs(*HARD[0])
    # these long stances need more than the fixed 16×4 mesh
    assert any(c.point.mesh != (16, 4) or c.refinements > 0 for c in col)
    assert sorted(round(math.degrees(c.point.alpha), 3) for c in col) == [36.146, 72.195]
    col, _ = _pairs(*HARD[1])
    assert 54.565 in [round(math.degrees(c.point.alpha), 3) for c in col]


def test_collocation_agrees_with_shooting_on_50_settings_of_both_models():
    # 25 s on this 2-core machine (38 s under load): in the default suite
    for model in ("rslip", "slip"):
        points, settings = _compare([s for s in SLOW if s[0] == model])
        assert settings >= 25 and points >= settings, model


def test_first_mesh_follows_the_seed_stance():
    m = load("rslip")
    prm = dimensionless("rslip", 10.0)
    acc = co._accurate(m, prm, 2.5, d(72.2), d(50), dense=True)
    mesh = co.mesh_from_stance(acc, 16, 4)
    h = np.asarray(mesh.fractions)
    assert mesh.shape == (16, 4) and abs(h.sum() - 1) < 1e-12 and (h > 0).all()
    assert h.max() / h.min() > 3             # not uniform: short intervals in the fast part
    uniform = co.Mesh.uniform(16, 4)
    u = [2.5, d(72.2), d(50)]
    p = prm.vector()
    # the equidistributed mesh has a far smaller collocation defect on the seed stance
    assert co._defect(m, mesh, co._guess(acc, mesh), u, p).max() < 0.1 * co._defect(
        m, uniform, co._guess(acc, uniform), u, p).max()


def test_a_seed_collocation_cannot_solve_is_solved_by_shooting(monkeypatch):
    prm = dimensionless("slip", 10.0)
    (lo, hi, seed), *_ = shooting.scan_brackets(load("slip"), prm, 2.0, beta=d(50))
    failing = co.Solution(None, False, "Maximum_Iterations_Exceeded on mesh 16x4", 60, None)
    monkeypatch.setattr(co, "solve", lambda *a, **k: failing)
    sol = co.solve_seed(load("slip"), prm, 2.0, lo, hi, seed, beta=d(50))
    assert sol.success and sol.point.method == "shooting"
    assert sol.point.collocation_failure == failing.status and sol.point.mesh is None
    assert abs(shooting.alpha_next(load("slip"), prm, 2.0, sol.point.alpha, d(50)) - sol.point.alpha) < 1e-12
    # a collocation fixed point outside the seed's bracket (another seed's) is not this seed's
    other = co.Solution(shooting.FixedPoint(hi + 0.1, d(50), 0.5, 1.0, 1.0, 0.0, "collocation", (16, 4)), True,
                        "Solve_Succeeded", 2, None)
    monkeypatch.setattr(co, "solve", lambda *a, **k: other)
    sol = co.solve_seed(load("slip"), prm, 2.0, lo, hi, seed, beta=d(50))
    assert sol.success and sol.point.method == "shooting" and lo <= sol.point.alpha <= hi
    assert "outside the bracket" in sol.point.collocation_failure
    monkeypatch.setattr(co, "solve", lambda *a, **k: failing)
    # both failing: not a fixed point, and the reason names both
    sol = co.solve_seed(load("slip"), prm, 2.0, lo, lo + 1e-3, lo, beta=d(50))
    assert not sol.success and "shooting" in sol.status and "collocation" in sol.status


@pytest.mark.parametrize("model, k, v, alpha", [("rslip", 20.0, 2.0, 10.0), ("slip", 10.0, 2.0, 10.0),
                                                 ("rslip", 10.0, 2.5, 30.0), ("slip", 20.0, 2.5, 20.0)])
def test_exact_slope_agrees_with_finite_differences_at_two_steps(model, k, v, alpha):
    prm = dimensionless(model, k)
    sols = [s for s in co.fixed_points(prm.model, prm, v, alpha=d(alpha)) if s.success and s.method == "collocation"]
    assert sols
    sol = sols[0]
    fp = sol.point
    for h in (1e-4, 1e-5):
        fd = shooting.slope(prm.model, prm, v, fp.alpha, fp.beta, h=h)
        assert abs(fd - fp.slope) < 1e-5, (h, fd, fp.slope)
    # the monodromy of the touchdown velocity has eigenvalues 1 (energy) and the slope
    ev = sorted(e.real for e in sol.eigenvalues)
    assert min(abs(e - 1) for e in ev) < 1e-5 and min(abs(e - fp.slope) for e in ev) < 1e-5


def test_a_failed_solve_is_not_a_fixed_point():
    prm = dimensionless("rslip", 20.0)
    sol = co.solve(load("rslip"), prm, 2.0, beta=d(85.0), guess_alpha=d(5.0))
    assert not sol.success and sol.point is None and sol.status


def test_section6_and_section7_statements():
    rs = [c for c in co.fixed_points(load("rslip"), dimensionless("rslip", 20.0), 2.0, alpha=d(10)) if c.success]
    assert any(abs(math.degrees(c.point.beta) - 55) < 1.5 and c.point.stable for c in rs)
    sl = [c for c in co.fixed_points(load("slip"), dimensionless("slip", 10.0), 2.0, alpha=d(10)) if c.success]
    assert any(abs(math.degrees(c.point.beta) - 50) < 1.5 and c.point.stable for c in sl)
    rob = Params.from_robot(load("rslip"), robot("rhex2014"))
    for v, a, stable in ((1.0, 20, False), (1.25, 20, False), (1.25, 10, False), (1.5, 10, True), (1.75, 10, True)):
        sols = [c for c in co.fixed_points(load("rslip"), rob, v, alpha=d(a)) if c.success]
        assert sols and all(c.point.stable == stable for c in sols), (v, a)


def test_continuation_in_beta_finds_the_loss_of_stability():
    prm = dimensionless("rslip", 20.0)
    start = co.solve(load("rslip"), prm, 2.0, beta=d(55), guess_alpha=d(9.3))
    br = co.continuation(load("rslip"), prm, 2.0, start, parameter="beta",
                         values=np.radians(np.arange(55.5, 62.1, 0.5)))
    assert len(br.points) >= 10
    assert br.points[0].point.stable and not br.points[-1].point.stable
    assert len(br.stability_changes) == 1 and 57 < math.degrees(br.stability_changes[0]) < 61
    for p in br.points:
        assert abs(p.value - p.point.beta) < 1e-12 and p.point.residual < 1e-8


def test_fixed_points_cli_json():
    r = subprocess.run([sys.executable, "-m", "rslip.cli", "fixed-points", "--robot", "rhex2014", "--speed", "1.5",
                        "--alpha", "10", "--json"], capture_output=True, text=True, timeout=300, check=True)
    d_ = json.loads(r.stdout)
    assert d_["method"] == "collocation" and d_["units"]["time"] == "s"
    fp = d_["fixed_points"][0]
    assert {"alpha_deg", "beta_deg", "slope", "stable", "stance_time", "flight_time", "period", "residual",
            "resimulation_residual", "method", "mesh", "refinements"} <= set(fp)
    assert fp["method"] == "collocation" and fp["mesh"]["intervals"] >= 16 and fp["resimulation_residual"] < 1e-9
    assert d_["failed_solves"] == []
    assert fp["stable"] and abs(fp["period"] - 0.175) < 0.005
    r = subprocess.run([sys.executable, "-m", "rslip.cli", "fixed-points", "--model", "slip", "--k", "10", "--v", "2",
                        "--beta", "50", "--method", "shooting", "--json"], capture_output=True, text=True, timeout=300,
                       check=True)
    assert json.loads(r.stdout)["method"] == "shooting"


def test_figures_7_and_9_scan_one_slip_landing_angle_domain():
    from rslip import gaits
    from rslip.paper import sweeps
    assert np.allclose(np.degrees(sweeps.landing_angles("slip", np.radians([0.0, 90.0]))), [45.0, 90.0])
    assert np.allclose(sweeps.landing_angles("rslip", [0.1, 1.2]), [0.1, 1.2])
    # the paper: no stable SLIP fixed point at ṽ = 3, k̃ = 10; figure 9 on figure 7's domain agrees,
    # while the old 0–90° SLIP domain counted stable points at β_SLIP below 45°
    counts = sweeps.figure9_data(step_deg=2.0, ks=(10.0,), vs=(3.0,), workers=1, progress=False)
    assert counts["slip"][0, 0] == 0
    assert gaits.stable_count(load("slip"), dimensionless("slip", 10.0), 3.0, 2.0)["stable"][0] > 0


def test_rolling_back_stance_of_a_stable_high_angle_gait():
    from rslip.paper import figure8
    prm = dimensionless("rslip", 20.0)
    sol = co.solve(load("rslip"), prm, 3.0, beta=d(65.0), guess_alpha=d(76.5))
    assert sol.success and sol.point.stable and math.degrees(sol.point.alpha) > 60
    m = load("rslip")
    st, xc = figure8.stance_contact(m, prm, 3.0, sol.point.alpha, sol.point.beta)
    assert xc[0] == 0 and xc.min() < -0.1 and xc[-1] > 0      # rolls back > 0.1 l0, then forward
    assert (np.diff(st.x) > 0).all()                           # while the mass keeps moving forward
    rig = figure8._rig(m, prm, st.state[len(st.t) // 2])       # the spring point lies on the rim
    assert abs(np.hypot(*(rig["spring"] - rig["centre"])) - prm.r) < 1e-9


@pytest.mark.slow
def test_figure8(tmp_path):
    from rslip.paper.figures import figure8
    res = figure8(tmp_path, step=1.0)
    rb = res.data[0]
    assert rb is not None and abs(rb.slope) < 1 and rb.backward > 0.1
    assert math.degrees(rb.alpha) >= 60 and math.degrees(rb.beta) >= 60
    assert all(f.endswith((".png", ".pdf")) for f in res.files) and len(res.files) == 2


def test_continuation_in_a_parameter_changes_only_that_parameter():
    """At l/r = 1.5 (not the default): following k̃10% keeps l/r, following l/r keeps k_t; each
    branch point equals a direct solve at parameters built the same way (the old default rebuilt
    the parameters from k alone and lost l/r: α = 7.746° instead of 11.751°)."""
    m = load("rslip")
    prm = dimensionless("rslip", 20.0, l_over_r=1.5)
    start = co.solve(m, prm, 2.0, beta=d(55), guess_alpha=d(10))
    assert start.success, start.status
    br = co.continuation(m, prm, 2.0, start, parameter="k10_tilde", values=[21.0, 22.0])
    assert br.end == "completed" and len(br.points) == 3
    direct = co.solve(m, dimensionless("rslip", 22.0, l_over_r=1.5), 2.0, beta=d(55),
                      guess_alpha=br.points[-1].point.alpha)
    assert abs(br.points[-1].point.alpha - direct.point.alpha) < 1e-9
    default_lr = co.solve(m, dimensionless("rslip", 22.0), 2.0, beta=d(55), guess_alpha=br.points[-1].point.alpha)
    assert abs(br.points[-1].point.alpha - default_lr.point.alpha) > 1e-3  # l/r matters: the test can fail
    br = co.continuation(m, prm, 2.0, start, parameter="l_over_r", values=[1.45, 1.4])
    assert br.end == "completed"
    direct = co.solve(m, prm.replace(l_over_r=1.4), 2.0, beta=d(55), guess_alpha=br.points[-1].point.alpha)
    assert prm.replace(l_over_r=1.4).k_t == prm.k_t
    assert abs(br.points[-1].point.alpha - direct.point.alpha) < 1e-9
