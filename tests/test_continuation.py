"""Pseudo-arclength continuation: a fold located against a direct scan of the return map, the
branch round it, and a branch without folds that gives the natural continuation's points."""
import json
import math
import subprocess
import sys

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

from rslip import collocation as co
from rslip import shooting
from rslip.accurate import stride
from rslip.model import load
from rslip.params import Params
from rslip.robot import robot

from support import dimensionless

d = math.radians
#: the issue's example: the table-3 robot at 1.5 m/s, β = 49.06°, the branch of α* = 9.97° in k̃10%
BETA, V = d(49.06), 1.5


@pytest.fixture(scope="module")
def rhex():
    m = load("rslip")
    return m, Params.from_robot(m, robot("rhex2014"))


def scan_fold(m, p):
    """The fold by other means, on the accurate stride alone: at fixed β the two fixed points of
    F(α; k) = α'(α) − α merge where the map is tangent to the identity, i.e. min over α of F is
    0 (F < 0 between the two fixed points). Returns (k̃10%, α) there."""
    def lowest(k):
        pk = p.replace(k10_tilde=k)
        r = minimize_scalar(lambda a: stride(m, pk, V, a, BETA).alpha_next - a, bounds=(d(21), d(26)),
                            method="bounded", options={"xatol": 1e-8})
        return r.fun, r.x
    k = brentq(lambda k: lowest(k)[0], 9.7195, 9.72, xtol=1e-11)
    return k, lowest(k)[1]


def test_the_fold_agrees_with_a_direct_scan_and_the_branch_comes_back(rhex):
    m, p = rhex
    # the dense scan of fixed points by shooting: two fixed points just below the fold, none above
    scan = np.radians(np.arange(20.0, 27.0, 0.05))
    below = shooting.fixed_points_given_beta(m, p.replace(k10_tilde=9.7195), V, BETA, scan=scan)
    above = shooting.fixed_points_given_beta(m, p.replace(k10_tilde=9.7200), V, BETA, scan=scan)
    assert len(below) == 2 and len(above) == 0
    k_scan, a_scan = scan_fold(m, p)
    assert 9.7195 < k_scan < 9.72

    start = co.solve(m, p, V, beta=BETA, guess_alpha=d(10))
    assert start.success
    k0 = p.k10_tilde                                              # 9.4573
    br = co.continuation(m, p, V, start, parameter="k10_tilde", values=[9.6, 9.0], to=30.0, max_step=1.0,
                         max_steps=9)
    assert len(br.folds) == 1
    fold = br.folds[0]
    assert abs(fold.value - k_scan) < 1e-8                        # k̃10% at the fold (measured: 8e-11)
    assert abs(fold.point.alpha - a_scan) < 1e-6                  # α there (measured: 3e-8 rad)
    assert abs(fold.point.slope - 1) < 1e-6 and fold.point.residual < 1e-9
    assert br.stability_changes == [fold.value]                   # stable below, unstable above the fold
    # the branch: the start, 9.6 on the lower side, the fold, 9.6 and 9.0 on the upper side: k
    # rises to the fold and falls after it
    vals = [q.value for q in br.points]
    i = next(i for i, q in enumerate(br.points) if q is fold)
    assert vals[:i + 1] == sorted(vals[:i + 1]) and vals[i:] == sorted(vals[i:], reverse=True)
    assert [round(x, 12) for x in vals[:i]] == [round(k0, 12), 9.6]
    assert [round(x, 12) for x in vals[i + 1:i + 4]] == [9.6, round(k0, 12), 9.0]   # the start's k̃10% again
    lower, upper = br.points[1].point, br.points[i + 1].point
    assert lower.alpha < fold.point.alpha < upper.alpha and lower.stable and not upper.stable
    # points on both sides of the fold are the shooting fixed points at their k̃10% to 1e-9 rad
    for q in (br.points[1], br.points[i + 1], br.points[i + 2], br.points[i + 3]):
        assert q.point.residual < 1e-9 and abs(q.point.beta - BETA) < 1e-12
        fps = shooting.fixed_points_given_beta(m, p.replace(k10_tilde=q.value), V, BETA,
                                               scan=q.point.alpha + np.radians(np.arange(-2.95, 3.0, 0.5)))
        assert min(abs(f.alpha - q.point.alpha) for f in fps) < 1e-9, q.value
    # the path: every step on the branch, k turning back once
    dk = np.diff([q.value for q in br.path])
    assert (dk[:2] > 0).all() and (dk[-3:] < 0).all() and np.count_nonzero(np.diff(np.sign(dk))) == 1
    assert br.end.startswith("step cap")


def test_a_branch_without_folds_gives_the_natural_continuations_points():
    """β from 55° at k̃10% = 20, ṽ = 2: the points at each β are the fixed points solved there
    directly (the old natural continuation's), to 1e-9 rad; |slope| passes 1 at β = 58.5719°."""
    m = load("rslip")
    prm = dimensionless("rslip", 20.0)
    start = co.solve(m, prm, 2.0, beta=d(55), guess_alpha=d(9.3))
    betas = np.radians(np.arange(55.5, 60.1, 0.5))
    br = co.continuation(m, prm, 2.0, start, parameter="beta", values=betas)
    assert br.end == "completed" and br.folds == [] and len(br.points) == betas.size + 1
    (c,) = br.stability_changes    # between the points at 58.5° and 59°, where |slope| is 1
    assert 58.5 < math.degrees(c) < 59.0
    at_c = co.solve(m, prm, 2.0, beta=c, guess_alpha=br.points[7].point.alpha).point
    at_mid = co.solve(m, prm, 2.0, beta=d(58.75), guess_alpha=br.points[7].point.alpha).point
    assert abs(abs(at_c.slope) - 1) < 1e-5 and abs(abs(at_mid.slope) - 1) > 0.1   # the midpoint's: 0.136
    for q, b in zip(br.points[1:], betas):
        assert q.value == b and abs(q.point.beta - b) < 1e-12
        direct = co.solve(m, prm, 2.0, beta=b, guess_alpha=q.point.alpha)
        assert abs(direct.point.alpha - q.point.alpha) < 1e-9 and abs(direct.point.slope - q.point.slope) < 1e-6
    # the old natural continuation's numbers (main before the pseudo-arclength change)
    assert br.points[6].point.alpha == pytest.approx(0.0693713638655, abs=1e-9)     # β = 58°
    assert br.points[-1].point.alpha == pytest.approx(0.0269405958093, abs=1e-9)    # β = 60°


def test_continue_cli_reports_the_fold_and_goes_past_it():
    r = subprocess.run([sys.executable, "-m", "rslip.cli", "continue", "--robot", "rhex2014", "--speed", "1.5",
                        "--alpha", "10", "--beta", "49.06", "--param", "k", "--to", "30", "--steps", "20",
                        "--max-steps", "8", "--json"], capture_output=True, text=True, timeout=600, check=True)
    out = json.loads(r.stdout)
    assert out["parameter"] == "k10_tilde" and len(out["folds"]) == 1
    f = out["folds"][0]
    assert f["value"] == pytest.approx(9.7198723, abs=1e-6) and f["alpha_deg"] == pytest.approx(23.2375, abs=1e-3)
    after = out["branch"][[b["value"] for b in out["branch"]].index(f["value"]) + 1:]
    assert after and all(b["value"] < f["value"] and b["alpha_deg"] > f["alpha_deg"] for b in after)
    assert out["stability_changes"] == [f["value"]] and out["end"].startswith("step cap (8 steps)")


def test_continue_cli_text_lists_the_located_stability_change():
    r = subprocess.run([sys.executable, "-m", "rslip.cli", "continue", "--model", "rslip", "--k", "20", "--v", "2",
                        "--alpha", "10", "--beta", "55", "--param", "beta", "--to", "60", "--steps", "5"],
                       capture_output=True, text=True, timeout=600, check=True)
    assert r.stdout.rstrip().endswith("stability changes near beta = 58.5719")


def test_a_fold_in_the_landing_angle_and_the_branch_back_to_the_other_fixed_point():
    """β from 55° down at k̃10% = 20, ṽ = 2: the low-α branch folds at β = 50.2234° (slope 1) and
    comes back to β = 55° as the other fixed point there, α* = 63.911°."""
    m = load("rslip")
    prm = dimensionless("rslip", 20.0)
    start = co.solve(m, prm, 2.0, beta=d(55), guess_alpha=d(9.3))
    br = co.continuation(m, prm, 2.0, start, parameter="beta", values=[d(51)], to=d(40), max_step=d(3),
                         max_steps=40)
    assert len(br.folds) == 1 and math.degrees(br.folds[0].value) == pytest.approx(50.2234, abs=1e-4)
    assert abs(br.folds[0].point.slope - 1) < 1e-6 and br.folds[0].point.residual < 1e-9
    back = [q for q in br.points[2:] if q.value == d(55)]
    assert len(back) == 1 and not back[0].point.stable
    other = [f.alpha for f in shooting.fixed_points_given_beta(m, prm, 2.0, d(55))]
    assert len(other) == 2 and abs(back[0].point.alpha - other[1]) < 1e-9 and abs(start.point.alpha - other[0]) < 1e-9
