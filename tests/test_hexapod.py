"""rslip.hexapod: the MuJoCo hexapod builds from the robot parameters and runs the exported gait."""
import argparse
import json
import math
import time

import numpy as np
import pytest

from rslip import params as P
from rslip.export import JOINTS, export_gait, write_gait
from rslip.hexapod import (HexapodSpec, arc_points, build_mjcf, build_model, command_at, hip_positions,
                           register_cli, simulate)

ROBOT = P.robot("rhex2014")
KEYS = {"fell", "mean_speed", "model_speed", "flight_share", "model_flight_share", "periods_with_flight",
        "pitch_mean_deg", "pitch_std_deg", "roll_mean_deg", "roll_std_deg"}


@pytest.fixture(scope="module")
def gait_csv(tmp_path_factory):
    path = tmp_path_factory.mktemp("hex") / "gait.csv"
    write_gait(export_gait(ROBOT, 1.5, math.radians(10), cycles=2), path)
    return path


def test_mjcf_builds_with_the_robots_mass_size_and_springs():
    xml = build_mjcf(ROBOT)
    assert xml.startswith("<mujoco")
    m = build_model(ROBOT)
    assert m.nu == 12 and m.njnt == 1 + 12
    assert sum(m.body_mass) == pytest.approx(ROBOT.mass, rel=1e-9)
    torso = m.geom("torso")
    assert np.allclose(m.geom_size[torso.id], [0.235, 0.115, 0.085])
    for j in JOINTS:
        tag = {"front": "F", "middle": "M", "rear": "R"}[j.split("_")[1]] + ("L" if j.endswith("left") else "R")
        assert m.jnt_stiffness[m.joint(f"spring_{tag}").id] == pytest.approx(ROBOT.k_t / 3)
        assert m.jnt_stiffness[m.joint(j).id] == 0
    hips = hip_positions(ROBOT)
    assert hips["hip_front_left"] == pytest.approx([0.8 * 0.235, 0.115 + HexapodSpec().hip_clearance, 0])
    assert hips["hip_middle_right"][0] == 0 and hips["hip_middle_right"][1] < 0


def test_arc_capsules_lie_on_the_rim_and_the_hip_on_the_circle():
    spec = HexapodSpec()
    p = ROBOT.rslip()
    pts = arc_points(ROBOT, spec)
    c = np.array([p.r * math.cos(p.phi0), -p.r * math.sin(p.phi0)])  # from P_T, spring at rest
    assert np.allclose(np.hypot(*(pts - c).T) + spec.leg_radius, p.r)
    hip = np.array([p.l, 0.0])  # the hip seen from P_T at zero hip angle
    assert np.hypot(*(hip - c)) == pytest.approx(p.r)
    assert np.allclose(pts[0], c + (p.r - spec.leg_radius) * (-c / np.hypot(*c)))  # the arc starts at P_T


def test_arcs_collide_with_the_floor_only():
    m = build_model(ROBOT)

    def collide(a, b):
        return bool(m.geom_contype[a] & m.geom_conaffinity[b]) or bool(m.geom_contype[b] & m.geom_conaffinity[a])

    floor, torso = m.geom("floor").id, m.geom("torso").id
    arcs = [g for g in range(m.ngeom) if (m.geom(g).name or "").startswith("arc_")]
    bars = [g for g in range(m.ngeom) if (m.geom(g).name or "").startswith("bar_")]
    assert len(arcs) == 6 * HexapodSpec().arc_segments
    assert all(collide(a, floor) for a in arcs)
    assert not any(collide(a, b) for a in arcs[:: 7] for b in arcs[3:: 11])
    assert not any(collide(a, torso) for a in arcs)
    assert not any(collide(b, floor) or collide(b, torso) for b in bars)
    assert collide(torso, floor)


def test_command_follows_the_csv_and_continues_periodically(gait_csv):
    from rslip.export import read_gait
    g = read_gait(gait_csv)
    q, qd = command_at(g, g.t)
    assert np.allclose(q, g.q, atol=1e-12) and np.allclose(qd, g.qd, atol=1e-12)
    cyc = g.meta["gait"]["cycle_time"]
    t = np.array([0.05, 0.13])
    q1, _ = command_at(g, t)
    q2, _ = command_at(g, t + 3 * cyc)
    assert np.allclose(q2, q1 - 6 * math.pi, atol=1e-9)


def test_short_simulation_runs_and_reports(gait_csv):
    t0 = time.perf_counter()
    run = simulate(gait_csv, 0.5, settle_periods=0)
    wall = time.perf_counter() - t0
    s = run.summary
    assert KEYS <= set(s)
    assert not s["fell"]
    assert s["initial_height_raised"] == 0
    assert run.t.size == 2500 and run.pos.shape == (2500, 3) and run.contact.shape == (2500, 6)
    assert run.pos[0, 2] == pytest.approx(ROBOT.radius * (1 + math.sin(math.radians(49.057))), abs=2e-3)
    assert s["periods_with_flight"] == 1.0 and s["flight_share"] > 0.1
    assert run.flight.any() and run.contact[:, [0, 2, 4]].any() and run.contact[:, [1, 3, 5]].any()
    # ground force holds the robot up on average; the body stays level
    assert 0.8 < s["mean_vertical_force_over_weight"] < 1.3
    assert abs(s["pitch_mean_deg"]) < 2 and s["pitch_std_deg"] < 2
    assert wall < 30
    json.dumps(s)


def test_bad_input_raises_value_errors(gait_csv, tmp_path):
    with pytest.raises(ValueError, match="duration"):
        simulate(gait_csv, -1)
    with pytest.raises(ValueError, match="does not exist"):
        simulate(tmp_path / "none.csv", 1)
    (tmp_path / "lonely.csv").write_text("t\n0\n")
    with pytest.raises(ValueError, match="sidecar"):
        simulate(tmp_path / "lonely.csv", 1)
    with pytest.raises(ValueError, match="arc_segments"):
        HexapodSpec(arc_segments=1)


def _parser():
    from rslip.cli import _positive, emit
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="command", required=True)
    register_cli(sub, emit, _positive)
    return ap


def test_cli_hexapod_json(gait_csv, capsys):
    args = _parser().parse_args(["hexapod", str(gait_csv), "--duration", "0.4", "--settle", "0", "--json"])
    args.fn(args)
    d = json.loads(capsys.readouterr().out)
    assert KEYS <= set(d)


def test_cli_hexapod_bad_video_names_the_argument(gait_csv):
    args = _parser().parse_args(["hexapod", str(gait_csv), "--duration", "0.1", "--video", "out.avi"])
    with pytest.raises(ValueError, match="--video"):
        args.fn(args)


def test_gif_video_or_a_clear_gl_error(gait_csv, tmp_path):
    out = tmp_path / "run.gif"
    try:
        run = simulate(gait_csv, 0.1, video=out, video_size=(160, 90))
    except RuntimeError as e:
        assert "MUJOCO_GL" in str(e)
        pytest.skip(f"no OpenGL here: {e}")
    assert out.stat().st_size > 1000 and run.summary["video"] == str(out)


@pytest.mark.slow
def test_acceptance_five_seconds_at_1_5_m_s(tmp_path):
    path = tmp_path / "gait.csv"
    write_gait(export_gait(ROBOT, 1.5, math.radians(10), cycles=16), path)
    t0 = time.perf_counter()
    s = simulate(path, 5.0).summary
    wall = time.perf_counter() - t0
    assert not s["fell"]
    assert s["periods_with_flight"] >= 0.9
    assert abs(s["flight_share"] - s["model_flight_share"]) <= 0.05
    assert s["mean_speed"] >= 0.85 * s["model_speed"]
    assert s["pitch_std_deg"] < 5
    assert wall < 60
