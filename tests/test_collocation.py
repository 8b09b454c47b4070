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


def _pairs(model, k, v, given, val):
    prm = dimensionless(model, k)
    if given == "alpha":
        col = co.fixed_points(prm.model, prm, v, alpha=d(val))
        sh = shooting.fixed_points_given_alpha(prm.model, prm, v, d(val))
    else:
        col = co.fixed_points(prm.model, prm, v, beta=d(val))
        sh = shooting.fixed_points_given_beta(prm.model, prm, v, d(val))
    return [c for c in col if c.success], sh


def test_collocation_agrees_with_shooting_on_24_settings():
    compared = 0
    for setting in SETTINGS:
        col, sh = _pairs(*setting)
        assert len(col) == len(sh), setting  # every shooting fixed point is found by collocation
        for c in col:
            match = [s for s in sh if abs(s.alpha - c.point.alpha) < 1e-3 and abs(s.beta - c.point.beta) < 1e-3]
            assert match, (setting, c.point)
            s = match[0]
            assert abs(s.alpha - c.point.alpha) < 1e-6 and abs(s.beta - c.point.beta) < 1e-6, setting
            assert abs(s.slope - c.point.slope) < 1e-4, setting
            assert c.point.residual < 1e-8
            compared += 1
    assert compared >= 20


@pytest.mark.parametrize("model, k, v, alpha", [("rslip", 20.0, 2.0, 10.0), ("slip", 10.0, 2.0, 10.0),
                                                 ("rslip", 10.0, 2.5, 30.0), ("slip", 20.0, 2.5, 20.0)])
def test_exact_slope_agrees_with_finite_differences_at_two_steps(model, k, v, alpha):
    prm = dimensionless(model, k)
    sols = [s for s in co.fixed_points(prm.model, prm, v, alpha=d(alpha)) if s.success]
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
    br = co.continuation(load("rslip"), prm, 2.0, start, parameter="beta", values=np.radians(np.arange(55.5, 62.1, 0.5)))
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
    assert {"alpha_deg", "beta_deg", "slope", "stable", "stance_time", "flight_time", "period", "residual"} <= set(fp)
    assert fp["stable"] and abs(fp["period"] - 0.175) < 0.005
    r = subprocess.run([sys.executable, "-m", "rslip.cli", "fixed-points", "--model", "slip", "--k", "10", "--v", "2",
                        "--beta", "50", "--method", "shooting", "--json"], capture_output=True, text=True, timeout=300,
                       check=True)
    assert json.loads(r.stdout)["method"] == "shooting"
