"""The closed loop's swing to a late-changed touchdown: no overshoot past the touchdown angle and
no early contact (issue 17; docs/control.md "struck strides").

Probing β = β* + U(±1°) on the flat floor (seed 0), the controller before the fix (the
placeholder swing timed for the template's nominal flight) struck at 1.086 s: at the decision
its landing tripod was 5.3° from the new touchdown angle turning at 1,020°/s, the re-planned
quintic passed the angle by 3.6° and the rim touched the floor 48 ms before the predicted
touchdown. With each placeholder re-timed at its tripod's lift-off to the touchdown then
expected, the same run has no overshoot and every first contact within STRIKE_MARGIN."""
import math

import numpy as np
import pytest

from rslip import feedback as FB
from rslip import robot_map as RM
from rslip.export import export_gait
from rslip.model import load
from rslip.robot import robot


@pytest.fixture(scope="module")
def gait():
    return export_gait(load("rslip"), robot("rhex2014"), 1.5, math.radians(10), cycles=2)


def _probe(gait, retime: bool, duration: float = 1.5):
    ctl = RM.ProbeController(gait, RM.AMPLITUDE, 0)
    ctl.retime_placeholder = retime
    run = FB.simulate_with(gait, duration, ctl, log_every=1).run
    lead = RM.touchdown_lead(ctl.decisions, run.t, run.contact)
    over = np.array([d["swing_overshoot_deg"] for d in ctl.decisions])
    return run, ctl.decisions, lead, over


def test_swing_overshoot_measures_passing_beyond_the_touchdown_angle():
    # turning negative (the hips' direction) to -1 rad at -5 rad/s: -1.1 is 0.1 rad beyond, -0.9 short
    assert FB.swing_overshoot(np.array([-0.5, -1.1, -1.0]), (-0.5, -5.0, 0.0), (-1.0, -5.0, 0.0)) == pytest.approx(0.1)
    assert FB.swing_overshoot(np.array([-0.5, -0.9, -1.0]), (-0.5, -5.0, 0.0), (-1.0, -5.0, 0.0)) == 0.0


def test_the_nominal_placeholder_strikes_and_the_retimed_one_does_not(gait):
    _, dec0, lead0, over0 = _probe(gait, retime=False)
    struck0 = np.flatnonzero(np.nan_to_num(lead0) > RM.STRIKE_MARGIN)
    assert struck0.size >= 1                       # the defect reproduced: a late re-plan that strikes
    assert over0[struck0].max() > 2.0               # ... by passing beyond the touchdown angle
    run, dec, lead, over = _probe(gait, retime=True)
    assert not run.summary["fell"]
    assert len(dec) >= len(dec0) - 1
    assert over.max() < 0.05                        # no swing passes beyond its touchdown angle, deg
    ok = np.isfinite(lead)
    assert ok.sum() >= len(dec) - 2
    assert np.all(lead[ok] <= RM.STRIKE_MARGIN)     # no tripod lands early
    # the placeholders were re-timed to later touchdowns (the robot's flights run long)
    assert max(d.get("placeholder_shift", 0.0) for d in dec) > 0.005
