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


def test_a_fall_says_whether_the_body_touched_the_floor_or_tipped_over(tmp_path, monkeypatch):
    """On a ±25 mm floor the export's body touches a bump within a second, barely tilted (a
    ``body_contact`` fall at a few degrees of tilt); with the tilt threshold lowered to 1° the same
    run is a ``tilted`` fall first, at a tilt past 1°, and earlier."""
    from rslip.export import write_gait
    from rslip.hexapod import simulate as S
    gait = export_gait(load("rslip"), ROBOT, 1.5, math.radians(10), cycles=2)
    write_gait(gait, tmp_path / "g.csv")
    floor = FB.floor_for(0.025, 13, 1.5, 20.0, 16.0)
    s = S.simulate(tmp_path / "g.csv", 1.5, floor=floor, log_every=1).summary
    assert s["fell"] and s["fall_cause"] == "body_contact" and 0 < s["fall_tilt_deg"] < 20
    assert s["fall_time"] < 1.5
    monkeypatch.setattr(S, "_COS_FALL", math.cos(math.radians(1.0)))
    t = S.simulate(tmp_path / "g.csv", 1.5, floor=floor, log_every=1).summary
    assert t["fell"] and t["fall_cause"] == "tilted" and t["fall_tilt_deg"] > 1.0 and t["fall_time"] < s["fall_time"]
    flat = S.simulate(tmp_path / "g.csv", 0.5, log_every=5).summary
    assert not flat["fell"] and flat["fall_cause"] is None and math.isnan(flat["fall_tilt_deg"])


def test_feedback_command_runs_and_decides_each_stride():
    gait = export_gait(load("rslip"), ROBOT, 1.5, math.radians(10), cycles=2)
    res = FB.simulate_closed_loop(gait, 1.0)
    s = res.run.summary
    assert not s["fell"]
    assert len(res.decisions) >= int(1.0 / gait.period) - 1     # one decision per model stance after the first
    assert all(not d["fallback"] for d in res.decisions)
    assert all(abs(d["beta_deg"] - math.degrees(gait.beta)) < 5 for d in res.decisions)
    assert s["hip_tracking_error_max_deg"] < 10                   # the hips follow the re-planned command


def test_fast_stance_plan_matches_the_accurate_one():
    """The compiled fixed-step RK4 planner against DOP853 at 1e-10 (the planner before the
    speed-up) on disturbed touchdowns: the hip command to 1e-8 rad, the lift-off state to 1e-8
    and the stance time to 1e-9 s (measured ~6e-10 rad, 2e-9, 2e-11 s)."""
    gait = export_gait(load("rslip"), ROBOT, 1.5, math.radians(10), cycles=2)
    ctl = FB.TemplateController(gait)
    for da, db in ((0.0, 0.0), (0.08, -0.06), (-0.1, 0.1)):
        args = (gait.speed, gait.alpha + da, gait.beta + db, 0.3)
        ctl.fast_plan = True
        fast = ctl._stance(*args)
        ctl.fast_plan = False
        ref = ctl._stance(*args)
        assert fast is not None and ref is not None
        assert fast.duration == pytest.approx(ref.duration, abs=1e-9)
        assert np.max(np.abs(fast.x_lo - ref.x_lo)) < 1e-8
        t = np.linspace(0.3, 0.3 + ref.duration, 501)
        assert np.max(np.abs(fast.hip(t)[0] - ref.hip(t)[0])) < 1e-8
    # a stance that leaves the fixed grid's trust (a rate above MAX_RATE at once) is not planned on it
    x_bad = np.asarray(gait.touchdown_state, dtype=float).copy()
    x_bad[load("rslip").rates] = 1e9
    assert FB.plan_stance(gait.model, gait.params, ROBOT, x_bad, gait.beta) is None


def test_fast_deadbeat_matches_the_full_table_search():
    """The robot's deadbeat in a few engine calls about the target against
    :func:`rslip.control.choose` over the whole β table: the same root to 1e-11 rad where it
    decides, and None (the full search) where the target is out of reach."""
    from rslip import control as C
    gait = export_gait(load("rslip"), ROBOT, 1.5, math.radians(10), cycles=2)
    ctl = FB.TemplateController(gait)
    z0, decided = ctl.target.height, 0
    for z, xd, zd in ((z0, 1.5, 0.25), (1.02 * z0, 1.47, 0.3), (0.98 * z0, 1.53, 0.2), (z0, 1.5, 0.0)):
        full = C.choose(ctl.map_model, ctl.map_prm, ctl.map_target, ctl.policy, np.array([[z, xd, zd, 0.0]]),
                        engine=ctl.map_engine)
        fast = ctl._deadbeat((z, xd, zd))
        if fast is not None:
            decided += 1
            assert fast == pytest.approx(float(full.beta[0]), abs=1e-11)
        else:
            assert not bool(full.reached[0]) or abs(float(full.beta[0]) - gait.beta) > FB.DEADBEAT_WINDOW - 0.02
    assert decided >= 3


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
    assert {"fall_cause", "fall_tilt_deg"} <= set(out["closed_loop"]) and out["closed_loop"]["fall_cause"] is None
    code = main(["control-hexapod", "--speed", "1.5", "--alpha", "10", "--duration", "0.3", "--terrain", "0.002",
                 "--floor-width", "16", "--closed-only", "--json"])
    wide = json.loads(capsys.readouterr().out)
    assert code in (0, None) and wide["terrain"]["bounds"][2:] == [-8.0, 8.0]
    assert out["units"]["speed"] == "m/s" and out["units"]["length"] == "m"


@pytest.mark.parametrize("argv, flag", [
    (("--terrain", "0.2"), "--terrain"),
    (("--perceive",), "--perceive"),
    (("--duration", "500"), "--duration"),
    (("--robot", "nope"), "--robot"),
    (("--model", "nope"), "--model"),
    (("--alpha", "90"), "--alpha"),
    (("--floor-width", "16"), "--floor-width"),
    (("--terrain", "0.01", "--floor-width", "0.5"), "--floor-width"),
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
