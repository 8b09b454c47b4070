"""rslip.export and rslip.gaitfile: the tripod gait's hip commands, their files and the export CLI."""
import ast
import dataclasses
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from rslip import gaitfile
from rslip.accurate import integrate_stance
from rslip.cli import robot as robot_cli
from rslip.cli.common import CliError, Parser
from rslip.export import (
    ExportError,
    check_hip_map,
    export_gait,
    hip_angles,
    hip_map_models,
    quintic,
    sidecar,
    write_gait,
)
from rslip.gaitfile import JOINTS, TRIPOD_OF, TRIPODS, GaitFileError, read
from rslip.hexapod.design import natural_angle, touching_height
from rslip.model import available, load
from rslip.params import Params
from rslip.robot import Robot, robot
from rslip.status import Status

from conftest import set_cell

ROBOT = robot("rhex2014")
RSLIP, SLIP = load("rslip"), load("slip")
LIBRARY = Path(__file__).resolve().parents[1] / "rslip"


@pytest.fixture(scope="module")
def gait():
    return export_gait(RSLIP, ROBOT, 1.5, math.radians(10), cycles=3, rate=1000.0)


@pytest.fixture(scope="module")
def slip_gait():
    return export_gait(SLIP, ROBOT, 1.5, math.radians(10), cycles=2, rate=1000.0)


@pytest.fixture(scope="module")
def files(gait, tmp_path_factory):
    path = tmp_path_factory.mktemp("gait") / "gait.csv"
    write_gait(gait, path)
    return path


def _stance(model, v, alpha, beta):
    p = Params.from_robot(model, ROBOT).vector()
    x_td = np.asarray(model.fn.touchdown(v, alpha, beta, p), dtype=float).ravel()
    status, t_lo, _, sol = integrate_stance(model, p, x_td, t_max=1.0, dense=True)
    assert status == Status.OK
    return t_lo, sol


def test_gait_is_the_papers_fixed_point(gait):
    assert math.degrees(gait.beta) == pytest.approx(49.06, abs=0.01)
    assert gait.period == pytest.approx(0.175, abs=0.001)
    assert gait.fixed_point.stable and "stable" in gait.choice
    assert gait.cycle_time == pytest.approx(2 * gait.period)
    assert gait.beta_anchor == gait.beta


def test_stance_angles_equal_theta_at_the_samples(gait, files):
    """Every sample inside a stance of either tripod equals the model's θ(t) to 1e-9 rad (read
    back from the CSV, against an independent integration of the stance)."""
    t_s, sol = _stance(RSLIP, 1.5, math.radians(10), gait.beta)
    assert t_s == pytest.approx(gait.stance_time, abs=1e-12)
    f = read(files)
    n_checked = 0
    for k, j in enumerate(JOINTS):
        u = f.t - (0.0 if TRIPOD_OF[j] == "A" else gait.period)
        c = np.floor(u / gait.cycle_time)
        w = u - c * gait.cycle_time
        st = (w >= 0) & (w <= t_s)
        assert np.max(np.abs(f.q[st, k] + 2 * math.pi * c[st] - sol(w[st])[0])) < 1e-9
        assert np.max(np.abs(f.qd[st, k] - sol(w[st])[2])) < 1e-8
        n_checked += st.sum()
    assert n_checked > 6 * 2 * 100


def test_hip_angle_at_touchdown_is_pi_minus_phi0_minus_beta(gait):
    p = Params.from_robot(RSLIP, ROBOT)
    assert natural_angle(ROBOT) == pytest.approx(p.phi0, abs=1e-15)
    assert gait.touchdown_angle == pytest.approx(math.pi - p.phi0 - gait.beta, abs=1e-12)
    assert touching_height(ROBOT, gait.touchdown_angle) == pytest.approx(p.r * (1 + math.sin(gait.beta)), abs=1e-12)
    # the undeformed leg touching the floor is the R-SLIP's touchdown height
    assert touching_height(ROBOT, gait.touchdown_angle) == pytest.approx(
        float(RSLIP.fn.touchdown_height(gait.beta, p.vector())), abs=1e-12)


def _random_robot(rng) -> Robot:
    radius = rng.uniform(0.03, 0.3)
    return Robot(name="random", mass=rng.uniform(1, 50), body_length=0.5, body_width=0.2, body_height=0.1,
                 radius=radius, bar=rng.uniform(0.6, 1.8) * radius, k_t=rng.uniform(1, 100), g=rng.uniform(1, 20))


def test_generated_hip_maps_equal_the_hand_written_ones_at_random_points(rng):
    """R-SLIP: q = θ, q̇ = θ̇, q̈ = θ̈. SLIP: q = π − φ0 − β_R − (ψ − β_SLIP) with β_R = 2 β_SLIP − π/2
    and cos φ0 = l/(2r), q̇ = −ψ̇, q̈ = −ψ̈; the anchor landing angles β and 2β − π/2."""
    for _ in range(20):
        rob = _random_robot(rng)
        phi0 = math.acos(rob.bar / (2 * rob.radius))
        for model in (RSLIP, SLIP):
            p = Params.from_robot(model, rob)
            X = rng.uniform(0.3, 1.5, size=(4, 7))
            beta = rng.uniform(0.2, 1.4)
            Xd = np.asarray(model.fn.stance_ode.map(7)(X, p.vector()), dtype=float)
            q, qd, qdd = hip_angles(model, p, rob, beta, X)
            rv = [getattr(rob, n) for n, _, _ in model.robot_fields]
            beta_anchor = float(model.fn.anchor_landing_angle(beta, rv))
            if model is RSLIP:
                want = (X[0], X[2], Xd[2])
                assert beta_anchor == pytest.approx(beta, abs=1e-15)
            else:
                beta_r = 2 * beta - math.pi / 2
                want = (math.pi - phi0 - beta_r - (X[1] - beta), -X[3], -Xd[3])
                assert beta_anchor == pytest.approx(beta_r, abs=1e-14)
            for got, w in zip((q, qd, qdd), want):
                assert np.allclose(got, w, rtol=1e-13, atol=1e-13)


def test_every_model_with_a_hip_map_exports():
    assert set(hip_map_models()) >= {"rslip", "slip"}
    for name in hip_map_models():
        check_hip_map(load(name))


def test_a_model_without_a_hip_map_is_refused_naming_those_with_one():
    plain = dataclasses.replace(SLIP, name="plain", hip_map=None)
    with pytest.raises(ExportError, match="model plain declares no hip map.*models with both: "
                                          "clock_slip, damped_rslip, regulated_rslip, rslip, slip") as e:
        export_gait(plain, ROBOT, 1.5, 0.2)
    assert e.value.argument == "model" and "\n" not in str(e.value)


@pytest.mark.parametrize("which", ["rslip", "slip"])
def test_angle_rate_and_acceleration_continuous_at_every_phase_switch(gait, slip_gait, which):
    g = gait if which == "rslip" else slip_gait
    eps = 1e-9
    switches = [g.stance_time + k * g.cycle_time for k in range(g.cycles)] + \
               [k * g.cycle_time for k in range(1, g.cycles + 1)]
    for u in switches:
        (q0, v0, a0), (q1, v1, a1) = g.leg(u - eps, acceleration=True), g.leg(u + eps, acceleration=True)
        assert abs(q1[0] - q0[0]) < 1e-6
        assert abs(v1[0] - v0[0]) < 1e-5
        assert abs(a1[0] - a0[0]) < 1e-2 * max(1.0, abs(a0[0]))
    sw = g.phase_switches()
    for name in TRIPODS:
        for t in np.concatenate([sw[name]["touchdown"][1:], sw[name]["liftoff"]]):
            qa, va = g.command(np.array([t - eps, t + eps]))
            assert np.max(np.abs(np.diff(qa, axis=0))) < 1e-6
            assert np.max(np.abs(np.diff(va, axis=0))) < 1e-5


def test_tripods_are_one_model_period_apart(gait, files):
    f = read(files)
    for legs in TRIPODS.values():
        cols = [JOINTS.index(j) for j in legs]
        assert np.array_equal(f.q[:, cols[0]], f.q[:, cols[1]]) and np.array_equal(f.q[:, cols[0]], f.q[:, cols[2]])
    b = JOINTS.index("hip_front_right")
    later = f.t >= gait.period
    qa_shift, qda_shift = gait.leg(f.t[later] - gait.period)
    assert np.max(np.abs(f.q[later, b] - qa_shift)) < 1e-12
    assert np.max(np.abs(f.qd[later, b] - qda_shift)) < 1e-12
    assert f.meta["tripod_offset"] == pytest.approx(gait.period)
    assert f.meta["first_touchdown"] == {"A": 0.0, "B": pytest.approx(gait.period)}


def test_angles_never_wrap_and_drop_two_pi_per_cycle(gait, files):
    f = read(files)
    dq = np.diff(f.q, axis=0)
    assert np.all(dq < 0), "the legs always turn forward (q decreases), with no jump"
    assert np.max(np.abs(dq)) < 1.05 * np.max(np.abs(f.qd)) * np.diff(f.t).max()
    assert np.all(f.qd < 0)
    q0 = gait.leg(np.array([0.0]))[0][0]
    for c in range(1, gait.cycles + 1):
        assert gait.leg(np.array([c * gait.cycle_time]))[0][0] == pytest.approx(q0 - 2 * math.pi * c, abs=1e-9)


def test_rates_are_the_derivative_of_the_angles(files):
    f = read(files)
    mid = 0.5 * (f.qd[1:] + f.qd[:-1])
    fd = np.diff(f.q, axis=0) / np.diff(f.t)[:, None]
    assert np.max(np.abs(fd - mid)) < 0.05  # rad/s, at 1 kHz


def test_quintic_matches_its_end_conditions():
    f = quintic(0.2, 0.7, (1.0, -2.0, 30.0), (-4.0, -5.0, -10.0))
    for t, want in ((0.2, (1.0, -2.0, 30.0)), (0.7, (-4.0, -5.0, -10.0))):
        assert np.allclose([float(x) for x in f(t)], want, atol=1e-9)


def test_sidecar_carries_units_joints_params_gait_and_initial_state(gait, files):
    meta = json.loads(files.with_suffix(".json").read_text())
    assert meta["schema"] == "rslip.gait" and meta["schema_version"] == 1 and meta["csv"] == files.name
    assert meta["units"]["time"] == "s" and meta["units"]["angle"] == "rad" and meta["units"]["rate"] == "rad/s"
    assert meta["joints"] == list(JOINTS)
    assert meta["columns"] == ["t", *JOINTS, *(f"{j}_rate" for j in JOINTS)]
    assert meta["model"]["params"] == pytest.approx({"m": 6.884, "g": 9.81, "r": 0.075, "l": 0.082, "k_t": 22.8})
    assert meta["model"]["describe"]["k_t"]["unit"] == "kg m^2/s^2/rad"
    assert meta["model"]["param_units"] == {"m": "kg", "g": "m/s^2", "r": "m", "l": "m", "k_t": "kg m^2/s^2/rad"}
    g = meta["gait"]
    assert g["template"] == "rslip" and g["hip_map"] == RSLIP.hip_map
    assert g["beta_deg"] == pytest.approx(math.degrees(gait.beta))
    assert g["period"] == pytest.approx(g["stance_time"] + g["flight_time"])
    assert g["fixed_point"]["stable"] is True and g["fixed_point"]["choice"]
    ini = meta["initial_state"]
    assert ini["height"] == pytest.approx(ROBOT.radius * (1 + math.sin(gait.beta)))
    assert ini["height"] == pytest.approx(ini["model_touchdown_height"])
    assert ini["forward_velocity"] == pytest.approx(1.5 * math.cos(math.radians(10)))
    assert ini["vertical_velocity"] == pytest.approx(-1.5 * math.sin(math.radians(10)))
    f = read(files)
    assert f.t[0] == 0.0 and np.allclose(np.diff(f.t), 1e-3)
    assert f.t[-1] == pytest.approx(gait.cycles * gait.cycle_time, abs=1e-3)


def test_slip_template_follows_the_slip_leg_angle(slip_gait):
    g = slip_gait
    phi0 = natural_angle(ROBOT)
    beta_r = 2 * (g.beta - math.pi / 4)
    assert g.beta_anchor == pytest.approx(beta_r)
    assert g.touchdown_angle == pytest.approx(math.pi - phi0 - beta_r, abs=1e-12)
    t_s, sol = _stance(SLIP, 1.5, math.radians(10), g.beta)
    u = np.linspace(0, t_s, 50)
    q, qd = g.leg(u)
    X = sol(u)
    assert np.max(np.abs(q - (g.touchdown_angle - (X[1] - g.beta)))) < 1e-9
    assert np.max(np.abs(qd + X[3])) < 1e-8
    assert sidecar(g)["gait"]["fixed_point"]["stable"]


def test_bad_arguments_raise_value_errors_naming_them():
    for kw, name in ((dict(alpha=2.0), "alpha"), (dict(rate=20), "rate"), (dict(cycles=0), "cycles"),
                     (dict(speed=-1), "speed"), (dict(cycles=1000, rate=1e5), "samples")):
        args = dict(speed=1.5, alpha=0.2) | kw
        with pytest.raises(ValueError, match=name):
            export_gait(RSLIP, ROBOT, **args)


def test_no_model_name_literal_and_no_export_import_in_the_robot_library():
    """Library code names no model; the hexapod reads the file format, never export."""
    names = set(available())
    for path in [LIBRARY / "export.py", LIBRARY / "gaitfile.py", *sorted((LIBRARY / "hexapod").glob("*.py"))]:
        tree = ast.parse(path.read_text())
        literals = {n.value for n in ast.walk(tree) if isinstance(n, ast.Constant) and isinstance(n.value, str)}
        assert not literals & names, f"{path.name} names a model: {literals & names}"
        if path.parent.name == "hexapod":
            imported = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)} | \
                       {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
            bad = {m for m in imported if m and m.startswith(("rslip.export", "rslip.cli", "rslip.paper"))}
            assert not bad, f"{path.name} imports {bad}"


# --- the file format ----------------------------------------------------------------------------

@pytest.mark.parametrize("name, rows, meta, match", [
    ("nan", set_cell(5, 3, "nan"), None, r"nan\.csv: row 6, column 'hip_rear_left': nan is not finite"),
    ("inf", set_cell(9, 8, "-inf"), None, r"inf\.csv: row 10, column 'hip_middle_left_rate': -inf is not finite"),
    ("text", set_cell(3, 1, "abc"), None, r"text\.csv: row 4, column 'hip_front_left': not a number"),
    ("empty", lambda lines: [], None, r"empty\.csv: the file is empty"),
    ("header", lambda lines: lines[1:], None, r"header\.csv: row 1: the columns"),
    ("short", lambda lines: lines[:2], None, r"short\.csv: needs at least two samples"),
    ("ragged", lambda lines: lines[:4] + [lines[4][:20]] + lines[5:], None, r"ragged\.csv: row 5: \d+ values"),
    ("time", set_cell(6, 0, "0"), None, r"time\.csv: row 7, column 't': times must increase"),
    ("nojoints", None, lambda m: m.pop("joints"), r"nojoints\.json: required field 'joints' is missing"),
    ("period", None, lambda m: m["gait"].update(period=float("nan")), r"period\.json: field 'gait.period'"),
    ("schema", None, lambda m: m.update(schema_version=2), r"schema\.json: not an rslip\.gait v1 sidecar"),
    ("robot", None, lambda m: m["robot"].pop("k_t"), r"robot\.json: required field 'robot.k_t' is missing"),
])
def test_bad_gait_files_are_refused_by_name(files, bad_gait, name, rows, meta, match):
    path = bad_gait(files, name, rows=rows, meta=meta)
    with pytest.raises(GaitFileError, match=match):
        read(path)


def test_missing_files_and_bad_json_are_refused_by_name(files, tmp_path):
    with pytest.raises(GaitFileError, match="none.csv: gait file does not exist"):
        read(tmp_path / "none.csv")
    (tmp_path / "lonely.csv").write_text(files.read_text())
    with pytest.raises(GaitFileError, match="no JSON sidecar 'lonely.json'"):
        read(tmp_path / "lonely.csv")
    (tmp_path / "lonely.json").write_text('{"schema": ')
    with pytest.raises(GaitFileError, match=r"lonely\.json: not valid JSON \(line 1"):
        read(tmp_path / "lonely.csv")


def test_writing_refuses_non_finite_samples_and_writes_nothing(gait, tmp_path):
    q = gait.q.copy()
    q[3, 2] = np.nan
    with pytest.raises(GaitFileError, match="row 5, column 'hip_rear_left'"):
        gaitfile.write(tmp_path / "g.csv", gait.t, q, gait.qd, sidecar(gait))
    with pytest.raises(GaitFileError, match=".csv"):
        gaitfile.write(tmp_path / "g.txt", gait.t, gait.q, gait.qd, sidecar(gait))
    assert list(tmp_path.iterdir()) == []


# --- CLI ------------------------------------------------------------------------------------------

def _run(argv):
    ap = Parser(prog="rslip")
    robot_cli.register(ap.add_subparsers(dest="command", required=True))
    args = ap.parse_args(argv)
    args.fn(args)


def test_cli_export_writes_files_and_json(tmp_path, capsys):
    out = tmp_path / "g.csv"
    _run(["export", "--robot", "rhex2014", "--speed", "1.5", "--alpha", "10", "--out", str(out), "--cycles", "1",
          "--rate", "500", "--json"])
    d = json.loads(capsys.readouterr().out)
    assert d["beta_deg"] == pytest.approx(49.06, abs=0.01) and d["model"] == "rslip"
    assert d["files"] == [str(out), str(out.with_suffix(".json"))]
    assert read(out).t.size == d["samples"]


def test_cli_export_model_and_its_old_name(tmp_path, capsys):
    for flag in ("--model", "--template"):
        _run(["export", flag, "slip", "--speed", "1.5", "--alpha", "10", "--out", str(tmp_path / "s.csv"),
              "--cycles", "1", "--json"])
        d = json.loads(capsys.readouterr().out)
        assert d["model"] == "slip" and d["beta_deg"] == pytest.approx(57.718, abs=0.01)


@pytest.mark.parametrize("argv, flag", [
    (["--speed", "1.5", "--alpha", "90", "--out", "g.csv"], "--alpha"),
    (["--speed", "1.5", "--alpha", "10", "--out", "g.txt"], "--out"),
    (["--speed", "1.5", "--alpha", "10", "--out", "."], "--out"),
    (["--robot", "nope", "--speed", "1.5", "--alpha", "10", "--out", "g.csv"], "--robot"),
    (["--model", "nope", "--speed", "1.5", "--alpha", "10", "--out", "g.csv"], "--model"),
    (["--speed", "1.5", "--alpha", "10", "--out", "g.csv", "--rate", "5"], "--rate"),
    (["--speed", "1.5", "--alpha", "10", "--out", "g.csv", "--cycles", "1000", "--rate", "1e5"], "--cycles/--rate"),
])
def test_cli_export_bad_input_names_the_argument(tmp_path, argv, flag):
    argv = [str(tmp_path / a) if a in ("g.csv", "g.txt", ".") else a for a in argv]
    with pytest.raises(CliError, match=f"^{flag}"):
        _run(["export", *argv])
    assert not (tmp_path / "g.csv").exists()


@pytest.mark.parametrize("argv", [["--speed", "1e9"], ["--speed", "-1"], ["--cycles", "100000"], ["--rate", "nan"],
                                  ["--alpha", "inf"]])
def test_cli_export_out_of_bounds_values_exit_with_one_line(tmp_path, argv, capsys):
    base = {"--speed": "1.5", "--alpha": "10", "--out": str(tmp_path / "g.csv")}
    base.update(dict(zip(argv[::2], argv[1::2])))
    with pytest.raises(SystemExit) as e:
        _run(["export", *[x for kv in base.items() for x in kv]])
    err = capsys.readouterr().err
    assert e.value.code == 2 and err.count("\n") == 1 and argv[0] in err


def test_the_robot_commands_load_without_mujoco_scipy_or_matplotlib():
    code = ("import sys, rslip.cli.robot; print(sorted(m for m in ('mujoco', 'scipy', 'matplotlib', 'sympy', "
            "'rslip.export', 'rslip.hexapod.build') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
