"""The hexapod under landing-angle feedback: the rough floor, the feedback command, the CLI."""
import math

import mujoco
import numpy as np
import pytest

from rslip import feedback as FB
from rslip.cli import main
from rslip.export import export_gait
from rslip.hexapod.build import build_model
from rslip.hexapod.terrain import floor_height, rough_floor
from rslip.model import load
from rslip.robot import robot

ROBOT = robot("rhex2014")


def test_rough_floor_is_seeded_flat_at_the_start_and_bounded():
    f = rough_floor(0.01, seed=3, length=5.0)
    assert np.abs(f.heights).max() <= 0.01
    x = f.x0 + np.arange(f.heights.shape[1]) * f.spacing
    assert np.all(f.heights[:, x < 0.3] == 0)
    assert np.array_equal(f.heights, rough_floor(0.01, seed=3, length=5.0).heights)
    with pytest.raises(ValueError, match="terrain height"):
        rough_floor(-0.01)


def test_floor_height_matches_mujoco_ray():
    f = rough_floor(0.01, seed=3, length=10.0)
    m = build_model(ROBOT, floor=f)
    assert m.nhfield == 1 and m.geom("floor").type == mujoco.mjtGeom.mjGEOM_HFIELD
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    gid = np.zeros(1, dtype=np.int32)
    rng = np.random.default_rng(0)
    for _ in range(100):
        x, y = rng.uniform(0, 8), rng.uniform(-0.4, 0.4)
        dist = mujoco.mj_ray(m, d, np.array([x, y, 1.0]), np.array([0, 0, -1.0]), None, 1, m.body("torso").id, gid)
        assert 1 - dist == pytest.approx(floor_height(f, x, y), abs=1e-8)


def test_feedback_command_runs_and_decides_each_stride():
    gait = export_gait(load("rslip"), ROBOT, 1.5, math.radians(10), cycles=2)
    res = FB.simulate_closed_loop(gait, 1.0)
    s = res.run.summary
    assert not s["fell"]
    assert len(res.decisions) >= int(1.0 / gait.period) - 1     # one decision per model stance after the first
    assert all(not d["fallback"] for d in res.decisions)
    assert all(abs(d["beta_deg"] - math.degrees(gait.beta)) < 5 for d in res.decisions)
    assert s["hip_tracking_error_max_deg"] < 10                   # the hips follow the re-planned command


@pytest.mark.parametrize("argv, flag", [
    (("--terrain", "0.2"), "--terrain"),
    (("--perceive",), "--perceive"),
    (("--duration", "500"), "--duration"),
    (("--robot", "nope"), "--robot"),
    (("--model", "nope"), "--model"),
    (("--alpha", "90"), "--alpha"),
])
def test_cli_control_hexapod_errors(capsys, argv, flag):
    try:
        code = main(["control-hexapod", "--speed", "1.5", "--alpha", "10", *argv])
    except SystemExit as e:  # argparse's own refusals
        code = e.code
    _, err = capsys.readouterr()
    assert code == 2 and flag in err and len(err.strip().splitlines()) == 1


@pytest.mark.slow
def test_closed_loop_flat_floor_20_s():
    out = FB.compare(load("rslip"), ROBOT, 1.5, math.radians(10), duration=20.0, open_loop=False)
    c = out["closed_loop"]
    assert not c["fell"]
    assert abs(c["speed_ratio"] - 1) < 0.05
    assert abs(c["flight_share"] - 0.242) <= 2 * 0.073          # table 4's robot share, ± 2 std
    assert c["pitch_std_deg"] < 2.2 and c["roll_std_deg"] < 2.2  # table 4's bound
