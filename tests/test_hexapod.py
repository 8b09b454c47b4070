"""rslip.hexapod: the MuJoCo hexapod builds from the robot (MjSpec) and runs the exported gait."""
import json
import math
import time

import numpy as np
import pytest

from rslip import gaitfile
from rslip.cli import robot as robot_cli
from rslip.cli.common import CliError, Parser
from rslip.export import export_gait, write_gait
from rslip.gaitfile import JOINTS, GaitFileError, read
from rslip.hexapod.build import build_model, build_spec, mujoco
from rslip.hexapod.command import command_at
from rslip.hexapod.design import LEG_TAGS, HexapodSpec, arc_points, hip_positions, natural_angle, rim_center
from rslip.hexapod.simulate import simulate
from rslip.hexapod.stats import intervals, period_profiles
from rslip.hexapod.video import VideoError
from rslip.hexapod.warn import MujocoWarning, mujoco_warnings_as_errors
from rslip.model import load
from rslip.robot import robot

from conftest import set_cell

ROBOT = robot("rhex2014")
KEYS = {"fell", "mean_speed", "model_speed", "flight_share", "model_flight_share", "periods_with_flight",
        "pitch_mean_deg", "pitch_std_deg", "roll_mean_deg", "roll_std_deg"}


@pytest.fixture(scope="module")
def gait_csv(tmp_path_factory):
    path = tmp_path_factory.mktemp("hex") / "gait.csv"
    write_gait(export_gait(load("rslip"), ROBOT, 1.5, math.radians(10), cycles=2), path)
    return path


def test_model_builds_with_the_robots_mass_size_and_springs():
    assert build_spec(ROBOT).to_xml().startswith("<mujoco")
    m = build_model(ROBOT)
    assert m.nu == 12 and m.njnt == 1 + 12
    assert sum(m.body_mass) == pytest.approx(ROBOT.mass, rel=1e-9)
    assert np.allclose(m.geom_size[m.geom("torso").id], [0.235, 0.115, 0.085])
    assert m.opt.timestep == HexapodSpec().timestep and m.opt.gravity[2] == -ROBOT.g
    for j in JOINTS:
        assert m.jnt_stiffness[m.joint(f"spring_{LEG_TAGS[j]}").id] == pytest.approx(ROBOT.k_t / 3)
        assert m.jnt_stiffness[m.joint(j).id] == 0
        assert m.actuator_gainprm[m.actuator(f"pos_{j}").id][0] == HexapodSpec().kp
        assert m.actuator_gainprm[m.actuator(f"vel_{j}").id][0] == HexapodSpec().kv
    assert np.allclose(m.geom_solref[m.geom("rim_FL").id], HexapodSpec().solref)
    assert m.actuator_dyntype[m.actuator("pos_hip_front_left").id] == mujoco.mjtDyn.mjDYN_INTEGRATOR
    hips = hip_positions(ROBOT)
    assert hips["hip_front_left"] == pytest.approx([0.8 * 0.235, 0.115 + HexapodSpec().hip_clearance, 0])
    assert hips["hip_middle_right"][0] == 0 and hips["hip_middle_right"][1] < 0


def test_legs_heavier_than_the_robot_are_refused():
    with pytest.raises(ValueError, match="bar_mass"):
        build_spec(ROBOT, HexapodSpec(arc_mass=2.0))


def test_arc_capsules_lie_on_the_rim_and_the_hip_on_the_circle():
    spec = HexapodSpec()
    r = ROBOT.radius
    pts = arc_points(ROBOT, spec)
    c = rim_center(ROBOT)
    assert np.allclose(c, [r * math.cos(natural_angle(ROBOT)), -r * math.sin(natural_angle(ROBOT))])
    assert np.allclose(np.hypot(*(pts - c).T) + spec.leg_radius, r)
    assert np.hypot(*(np.array([ROBOT.bar, 0.0]) - c)) == pytest.approx(r)  # the hip on the rim
    assert np.allclose(pts[0], c + (r - spec.leg_radius) * (-c / np.hypot(*c)))  # the arc starts at P_T


def test_the_spheroid_rim_carries_the_capsule_arcs_inertia_and_its_rim():
    """One oblate spheroid per leg (equator: the rim, radius r about the rim centre) in place of
    80 capsules, with the capsule chain's mass, centre of mass and inertia; the drawn capsules
    (``visual``) are massless and collide with nothing, so the physics is bit for bit the same."""
    sph, cap = build_model(ROBOT), build_model(ROBOT, HexapodSpec(rim="capsules"))
    for b in ("arc_FL", "arc_MR", "torso"):
        i, j = sph.body(b).id, cap.body(b).id
        assert sph.body_mass[i] == pytest.approx(cap.body_mass[j], rel=1e-12)
        assert np.allclose(sph.body_ipos[i], cap.body_ipos[j], atol=1e-12)
        assert np.allclose(sph.body_inertia[i], cap.body_inertia[j], rtol=1e-9, atol=1e-15)
    g = sph.geom("rim_FL").id
    assert sph.geom_type[g] == mujoco.mjtGeom.mjGEOM_ELLIPSOID
    assert np.allclose(sph.geom_size[g], [ROBOT.radius, HexapodSpec().leg_radius, ROBOT.radius])
    assert np.allclose(sph.geom_pos[g], [rim_center(ROBOT)[0], 0, rim_center(ROBOT)[1]])
    assert sph.ngeom == 1 + 1 + 6 * 2                         # floor, torso, a bar and a rim per leg
    vis = build_model(ROBOT, visual=True)
    assert vis.ngeom == sph.ngeom + 6 * HexapodSpec().arc_segments and vis.geom_group[vis.geom("rim_FL").id] == 3
    runs = []
    for m in (sph, vis):
        d = mujoco.MjData(m)
        d.qpos[2] = 0.2
        mujoco.mj_step(m, d, nstep=200)
        runs.append(d.qpos.copy())
    assert np.array_equal(runs[0], runs[1])


def test_arcs_collide_with_the_floor_only():
    m = build_model(ROBOT, HexapodSpec(rim="capsules"))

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
    g = read(gait_csv)
    q, qd = command_at(g, g.t)
    assert np.allclose(q, g.q, atol=1e-12) and np.allclose(qd, g.qd, atol=1e-12)
    cyc = g.meta["gait"]["cycle_time"]
    t = np.array([0.05, 0.13])
    q1, _ = command_at(g, t)
    q2, _ = command_at(g, t + 3 * cyc)
    assert np.allclose(q2, q1 - 6 * math.pi, atol=1e-9)


def test_stats_helpers():
    t = np.arange(10.0)
    assert intervals(np.array([0, 1, 1, 0, 0, 1, 0, 0, 1, 1], dtype=bool), t) == [(1.0, 2.0), (5.0, 5.0), (8.0, 9.0)]


def test_a_run_shorter_than_its_settling_is_summarised_whole_and_says_so(gait_csv):
    whole = simulate(gait_csv, 0.3, settle_periods=0).summary
    settled = simulate(gait_csv, 0.3, settle_periods=50).summary
    assert settled["settle_time"] == 0.0 and settled["mean_speed"] == whole["mean_speed"]
    assert simulate(gait_csv, 0.3, settle_periods=1).summary["settle_time"] > 0


def test_short_simulation_runs_and_reports(gait_csv, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    t0 = time.perf_counter()
    run = simulate(gait_csv, 0.5, settle_periods=0)
    wall = time.perf_counter() - t0
    s = run.summary
    assert KEYS <= set(s)
    assert not s["fell"]
    assert s["initial_height_raised"] == 0
    assert run.t.size == 500 and run.pos.shape == (500, 3) and run.contact.shape == (500, 6)  # one per 1 ms period
    assert s["arc_contact_deg"][0] > 60 and s["arc_contact_deg"][1] < 160 and s["off_arc_contacts"] == 0
    assert run.pos[0, 2] == pytest.approx(ROBOT.radius * (1 + math.sin(math.radians(49.057))), abs=2e-3)
    assert s["periods_with_flight"] == 1.0 and s["flight_share"] > 0.1
    assert run.flight.any() and run.contact[:, [0, 2, 4]].any() and run.contact[:, [1, 3, 5]].any()
    assert 0.8 < s["mean_vertical_force_over_weight"] < 1.3
    assert abs(s["pitch_mean_deg"]) < 2 and s["pitch_std_deg"] < 2
    assert wall < 30
    _, mean, std, n = period_profiles(run, float(run.meta["gait"]["period"]), settle_periods=0)
    assert n >= 2 and np.all(np.isfinite(mean)) and np.all(std >= 0)
    json.dumps(s)
    assert list(tmp_path.iterdir()) == [], "no MUJOCO_LOG.TXT or other file in the working directory"


def test_a_plain_feedback_callable_is_sampled_each_control_period(gait_csv):
    """A feedback command without ``block`` is called once per control period for its end time;
    fed the gait file's own command it reproduces the open-loop run exactly."""
    g = read(gait_csv)
    calls = []

    def command(t, model, data):
        calls.append(t)
        q, qd = command_at(g, [t])
        return q[0], qd[0]

    a = simulate(gait_csv, 0.3, settle_periods=0).pos
    b = simulate(gait_csv, 0.3, settle_periods=0, command=command).pos
    assert np.array_equal(a, b)
    assert len(calls) == 300 and calls[:2] == pytest.approx([1e-3, 2e-3])


@pytest.mark.parametrize("name, rows, meta, match", [
    ("nan", set_cell(4, 2, "nan"), None, r"nan\.csv: row 5, column 'hip_middle_left': nan is not finite"),
    ("inf", set_cell(7, 9, "inf"), None, r"inf\.csv: row 8, column 'hip_rear_left_rate': inf is not finite"),
    ("empty", lambda lines: [], None, r"empty\.csv: the file is empty"),
    ("nojoints", None, lambda m: m.pop("joints"), r"nojoints\.json: required field 'joints' is missing"),
    ("fewjoints", lambda lines: [",".join(r.split(",")[:4] + r.split(",")[7:10]) for r in lines],
     lambda m: m.update(joints=m["joints"][:3]), r"fewjoints\.json: field 'joints'.*differ from the hexapod's"),
    ("robot", None, lambda m: m["robot"].update(bar=1.0), r"robot\.json: field 'robot': .*shorter than the rim"),
    ("light", None, lambda m: m["robot"].update(mass=0.2), r"light\.json: field 'robot.mass': 0.2 kg is not more"),
])
def test_bad_gait_files_are_refused_by_name(gait_csv, bad_gait, name, rows, meta, match):
    path = bad_gait(gait_csv, name, rows, meta)
    with pytest.raises(GaitFileError, match=match):
        simulate(path, 0.1)


def test_mujoco_warnings_are_errors_and_leave_no_log(gait_csv, bad_gait, tmp_path, monkeypatch):
    """A finite but huge command makes MuJoCo warn: the run stops with the warning, no log file."""
    path = bad_gait(gait_csv, "huge", set_cell(20, 3, "1e12"))
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    with pytest.raises(MujocoWarning, match=r"huge\.csv: MuJoCo warned \(t = .*\): Nan, Inf or huge value in CTRL"):
        simulate(path, 0.1)
    assert list(work.iterdir()) == []
    previous = mujoco.get_mju_user_warning()
    with pytest.raises(MujocoWarning, match="a test"):
        with mujoco_warnings_as_errors("a test"):
            mujoco.get_mju_user_warning()("test warning")  # what MuJoCo calls
    assert mujoco.get_mju_user_warning() is previous


def test_bad_options_raise_value_errors(gait_csv):
    for kw, name in ((dict(duration=-1), "duration"), (dict(duration=120), "at most 60 s"),
                     (dict(duration=1.0, settle_periods=-1), "settle_periods"),
                     (dict(duration=1.0, log_every=0), "log_every"), (dict(duration=1e-6), "one control period")):
        with pytest.raises(ValueError, match=name):
            simulate(gait_csv, **kw)
    with pytest.raises(ValueError, match="arc_segments"):
        HexapodSpec(arc_segments=1)
    with pytest.raises(ValueError, match="control_period"):
        HexapodSpec(control_period=7e-4)
    with pytest.raises(ValueError, match="rim"):
        HexapodSpec(rim="mesh")
    with pytest.raises(VideoError, match="must end in .mp4 or .gif"):
        simulate(gait_csv, 0.1, video="out.avi")


# --- CLI ------------------------------------------------------------------------------------------

def _run(argv):
    ap = Parser(prog="rslip")
    robot_cli.register(ap.add_subparsers(dest="command", required=True))
    args = ap.parse_args(argv)
    args.fn(args)


def test_cli_hexapod_json(gait_csv, capsys):
    _run(["hexapod", str(gait_csv), "--duration", "0.4", "--settle", "0", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert KEYS <= set(out) and out["units"]["speed"] == "m/s" and out["units"]["length"] == "m"


@pytest.mark.parametrize("argv, match", [
    (["--duration", "0.1", "--video", "out.avi"], "^--video: .*must end in .mp4 or .gif"),
    (["--duration", "100"], "^--duration: must be at most 60 s"),
    (["--duration", "2", "--max-duration", "1"], "^--duration: must be at most 1 s"),
])
def test_cli_hexapod_bad_options_name_the_flag(gait_csv, argv, match):
    with pytest.raises(CliError, match=match):
        _run(["hexapod", str(gait_csv), *argv])


def test_cli_hexapod_bad_file_names_the_file(gait_csv, bad_gait, tmp_path):
    path = bad_gait(gait_csv, "nan", set_cell(4, 2, "nan"))
    with pytest.raises(CliError, match=r"nan\.csv: row 5, column 'hip_middle_left'"):
        _run(["hexapod", str(path), "--duration", "0.1"])
    with pytest.raises(CliError, match="none.csv: gait file does not exist"):
        _run(["hexapod", str(tmp_path / "none.csv")])
    with pytest.raises(CliError, match=r"--settle: 1000 model periods \(.* s\) leave nothing of the 0.5 s run"):
        _run(["hexapod", str(gait_csv), "--duration", "0.5", "--settle", "1000"])


@pytest.mark.parametrize("argv", [["--duration", "1e300"], ["--duration", "nan"], ["--settle", "-1"],
                                  ["--settle", "1e9"]])
def test_cli_hexapod_out_of_bounds_values_exit_with_one_line(gait_csv, argv, capsys):
    with pytest.raises(SystemExit) as e:
        _run(["hexapod", str(gait_csv), *argv])
    err = capsys.readouterr().err
    assert e.value.code == 2 and err.count("\n") == 1 and argv[0] in err


def test_gif_video_or_a_clear_gl_error(gait_csv, tmp_path):
    out = tmp_path / "run.gif"
    try:
        run = simulate(gait_csv, 0.1, video=out, video_size=(160, 90))
    except VideoError as e:
        assert "MUJOCO_GL" in str(e)
        pytest.skip(f"no OpenGL here: {e}")
    assert out.stat().st_size > 1000 and run.summary["video"] == str(out)
    assert run.summary["video_frames"] == 3  # a frame every 33 control periods of 100


@pytest.mark.slow
@pytest.mark.parametrize("template", ["rslip", "slip"])
def test_acceptance_five_seconds_at_1_5_m_s(tmp_path, template):
    path = tmp_path / "gait.csv"
    write_gait(export_gait(load(template), ROBOT, 1.5, math.radians(10), cycles=16), path)
    t0 = time.perf_counter()
    s = simulate(path, 5.0).summary
    wall = time.perf_counter() - t0
    assert not s["fell"]
    assert wall < 60
    if template == "rslip":
        assert s["periods_with_flight"] >= 0.9
        assert abs(s["flight_share"] - s["model_flight_share"]) <= 0.05
        assert s["flight_share"] == pytest.approx(0.196, abs=0.002)   # 0.208 with 80 capsules and a 0.2 ms step
        assert s["speed_ratio"] == pytest.approx(1.011, abs=0.002)     # 1.006 then
        assert s["pitch_std_deg"] < 5
    assert gaitfile.read(path).meta["gait"]["template"] == template


def test_the_robot_legs_touching_height_is_the_rslip_touchdown_height():
    """The hexapod's leg geometry (generated/rslip_leg.py) agrees with the R-SLIP's touchdown
    geometry (eq. 13): the hip at hip angle q is the mass at landing angle β = π − φ0 − q."""
    import math

    from rslip.hexapod.design import natural_angle, touching_height
    from rslip.model import load
    from rslip.params import Params
    from rslip.robot import robot
    rob, m = robot("rhex2014"), load("rslip")
    p = Params.from_robot(m, rob)
    assert natural_angle(rob) == pytest.approx(p.phi0, rel=1e-14)
    for q in (1.2, 1.6, 2.0):
        beta = math.pi - p.phi0 - q
        assert touching_height(rob, q) == pytest.approx(float(m.fn.touchdown_height(beta, p.vector())), rel=1e-13)
