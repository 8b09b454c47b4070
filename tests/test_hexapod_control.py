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


def test_a_run_that_reaches_the_floors_edge_is_left_floor_not_a_fall(tmp_path):
    """A 2 m floor (x in [−1, 1] m): the robot runs off its far end at 1.5 m/s. The run stops when
    the footprint's front corners (0.344 m ahead of the body's centre) pass x = 1 m, labelled
    ``left_floor``; the same run on the default floor, as wide as the run, stays on it."""
    from rslip.export import write_gait
    from rslip.hexapod.design import footprint
    from rslip.hexapod.simulate import simulate
    gait = export_gait(load("rslip"), ROBOT, 1.5, math.radians(10), cycles=2)
    write_gait(gait, tmp_path / "g.csv")
    small = rough_floor(0.002, seed=0, length=2.0, width=1.0)
    s = simulate(tmp_path / "g.csv", 1.0, floor=small, log_every=5).summary
    assert s["left_floor"] and not s["fell"] and math.isnan(s["fall_time"])
    reach = float(footprint(ROBOT)[0, 0])
    assert reach == pytest.approx(0.8 * 0.235 + 2 * ROBOT.radius + 0.006)
    t_edge = (small.bounds[1] - reach) / gait.mean_speed            # the body's centre at 1 m − reach
    assert s["left_floor_time"] == pytest.approx(t_edge, abs=0.05)
    assert s["duration"] == pytest.approx(s["left_floor_time"])
    assert "lateral_drift" in s and "yaw_end_deg" in s
    wide = rough_floor(0.002, seed=0, length=5.0)
    assert wide.bounds[2:] == (-3.0, 3.0)
    s = simulate(tmp_path / "g.csv", 1.0, floor=wide, log_every=5).summary
    assert not s["left_floor"] and not s["fell"] and s["duration"] == pytest.approx(1.0)


def test_feedback_command_runs_and_decides_each_stride():
    gait = export_gait(load("rslip"), ROBOT, 1.5, math.radians(10), cycles=2)
    res = FB.simulate_closed_loop(gait, 1.0)
    s = res.run.summary
    assert not s["fell"]
    assert len(res.decisions) >= int(1.0 / gait.period) - 1     # one decision per model stance after the first
    assert all(not d["fallback"] for d in res.decisions)
    assert all(abs(d["beta_deg"] - math.degrees(gait.beta)) < 5 for d in res.decisions)
    assert s["hip_tracking_error_max_deg"] < 10                   # the hips follow the re-planned command


def test_cli_control_hexapod_json_reports_both_runs(capsys):
    import json
    code = main(["control-hexapod", "--speed", "1.5", "--alpha", "10", "--duration", "0.6", "--terrain", "0.002",
                 "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code in (0, None)
    for k in ("open_loop", "closed_loop"):
        run = out[k]
        keys = {"fell", "fall_time", "left_floor", "mean_speed", "flight_share", "lateral_drift", "yaw_end_deg"}
        assert keys <= set(run)
        assert run["fell"] is False and run["left_floor"] is False and abs(run["lateral_drift"]) < 0.05
    x0, x1, y0, y1 = out["terrain"]["bounds"]
    assert y0 <= -3 and y1 >= 3 and x1 > 1.5 * 0.6 * 2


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
