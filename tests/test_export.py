"""rslip.export: the tripod gait's hip commands, their files and the export CLI."""
import argparse
import json
import math

import numpy as np
import pytest

from rslip import params as P
from rslip.export import (JOINTS, TRIPOD_OF, TRIPODS, export_gait, quintic, read_gait, register_cli,
                          touching_height, write_gait)
from rslip.model import load
from rslip.stride import integrate_stance

ROBOT = P.robot("rhex2014")


@pytest.fixture(scope="module")
def gait():
    return export_gait(ROBOT, 1.5, math.radians(10), cycles=3, rate=1000.0)


@pytest.fixture(scope="module")
def slip_gait():
    return export_gait(ROBOT, 1.5, math.radians(10), template="slip", cycles=2, rate=1000.0)


@pytest.fixture(scope="module")
def files(gait, tmp_path_factory):
    path = tmp_path_factory.mktemp("gait") / "gait.csv"
    write_gait(gait, path)
    return path


def _stance(model, params, v, alpha, beta):
    m = load(model)
    p = params.vector(m.param_names)
    x_td = np.asarray(m.touchdown(v, alpha, beta, p), dtype=float).ravel()
    status, t_lo, _, sol = integrate_stance(m, p, x_td, t_max=1.0, dense=True)
    assert status == "ok"
    return t_lo, sol


def test_gait_is_the_papers_fixed_point(gait):
    assert math.degrees(gait.beta) == pytest.approx(49.06, abs=0.01)
    assert gait.period == pytest.approx(0.175, abs=0.001)
    assert gait.fixed_point.stable and "stable" in gait.choice
    assert gait.cycle_time == pytest.approx(2 * gait.period)


def test_stance_angles_equal_theta_at_the_samples(gait, files):
    """Every sample inside a stance of either tripod equals the model's θ(t) to 1e-9 rad (read
    back from the CSV, against an independent integration of the stance)."""
    t_s, sol = _stance("rslip", ROBOT.rslip(), 1.5, math.radians(10), gait.beta)
    assert t_s == pytest.approx(gait.stance_time, abs=1e-12)
    f = read_gait(files)
    n_checked = 0
    for k, j in enumerate(JOINTS):
        u = f.t - (0.0 if TRIPOD_OF[j] == "A" else gait.period)
        c = np.floor(u / gait.cycle_time)
        w = u - c * gait.cycle_time
        st = (w >= 0) & (w <= t_s)
        theta = sol(w[st])[0]
        assert np.max(np.abs(f.q[st, k] + 2 * math.pi * c[st] - theta)) < 1e-9
        assert np.max(np.abs(f.qd[st, k] - sol(w[st])[2])) < 1e-8
        n_checked += st.sum()
    assert n_checked > 6 * 2 * 100


def test_hip_angle_at_touchdown_is_pi_minus_phi0_minus_beta(gait):
    p = ROBOT.rslip()
    assert gait.touchdown_angle == pytest.approx(math.pi - p.phi0 - gait.beta, abs=1e-12)
    assert touching_height(ROBOT, gait.touchdown_angle) == pytest.approx(p.r * (1 + math.sin(gait.beta)), abs=1e-12)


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
    # and on the command of all six joints, across both tripods' switches
    sw = g.phase_switches()
    for name in TRIPODS:
        for t in np.concatenate([sw[name]["touchdown"][1:], sw[name]["liftoff"]]):
            qa, va = g.command(np.array([t - eps, t + eps]))
            assert np.max(np.abs(np.diff(qa, axis=0))) < 1e-6
            assert np.max(np.abs(np.diff(va, axis=0))) < 1e-5


def test_tripods_are_one_model_period_apart(gait, files):
    f = read_gait(files)
    for name, legs in TRIPODS.items():
        cols = [JOINTS.index(j) for j in legs]
        assert np.array_equal(f.q[:, cols[0]], f.q[:, cols[1]]) and np.array_equal(f.q[:, cols[0]], f.q[:, cols[2]])
    a, b = JOINTS.index("hip_front_left"), JOINTS.index("hip_front_right")
    later = f.t >= gait.period
    qa_shift, qda_shift = gait.leg(f.t[later] - gait.period)
    assert np.max(np.abs(f.q[later, b] - qa_shift)) < 1e-12
    assert np.max(np.abs(f.qd[later, b] - qda_shift)) < 1e-12
    meta = json.loads(files.with_suffix(".json").read_text())
    assert meta["tripod_offset"] == pytest.approx(gait.period)
    assert meta["first_touchdown"] == {"A": 0.0, "B": pytest.approx(gait.period)}


def test_angles_never_wrap_and_drop_two_pi_per_cycle(gait, files):
    f = read_gait(files)
    dt = np.diff(f.t)
    dq = np.diff(f.q, axis=0)
    assert np.all(dq < 0), "the legs always turn forward (q decreases), with no jump"
    assert np.max(np.abs(dq)) < 1.05 * np.max(np.abs(f.qd)) * dt.max()
    assert np.all(f.qd < 0)
    q0 = gait.leg(np.array([0.0]))[0][0]
    for c in range(1, gait.cycles + 1):
        assert gait.leg(np.array([c * gait.cycle_time]))[0][0] == pytest.approx(q0 - 2 * math.pi * c, abs=1e-9)


def test_rates_are_the_derivative_of_the_angles(gait, files):
    f = read_gait(files)
    mid = 0.5 * (f.qd[1:] + f.qd[:-1])
    fd = np.diff(f.q, axis=0) / np.diff(f.t)[:, None]
    assert np.max(np.abs(fd - mid)) < 0.05  # rad/s, at 1 kHz


def test_quintic_matches_its_end_conditions():
    f = quintic(0.2, 0.7, (1.0, -2.0, 30.0), (-4.0, -5.0, -10.0))
    for t, want in ((0.2, (1.0, -2.0, 30.0)), (0.7, (-4.0, -5.0, -10.0))):
        assert np.allclose([float(x) for x in f(t)], want, atol=1e-9)


def test_sidecar_carries_units_joints_params_gait_and_initial_state(gait, files):
    meta = json.loads(files.with_suffix(".json").read_text())
    assert meta["schema"] == "rslip.gait" and meta["schema_version"] == 1
    assert meta["units"]["time"] == "s" and meta["units"]["angle"] == "rad" and meta["units"]["rate"] == "rad/s"
    assert meta["joints"] == list(JOINTS)
    assert meta["columns"] == ["t", *JOINTS, *(f"{j}_rate" for j in JOINTS)]
    assert meta["model"]["params"] == pytest.approx({"m": 6.884, "g": 9.81, "r": 0.075, "l": 0.082, "k_t": 22.8})
    g = meta["gait"]
    assert g["beta_deg"] == pytest.approx(math.degrees(gait.beta))
    assert g["period"] == pytest.approx(g["stance_time"] + g["flight_time"])
    assert g["fixed_point"]["stable"] is True and g["fixed_point"]["choice"]
    ini = meta["initial_state"]
    assert ini["height"] == pytest.approx(ROBOT.radius * (1 + math.sin(gait.beta)))
    assert ini["height"] == pytest.approx(ini["model_touchdown_height"])
    assert ini["forward_velocity"] == pytest.approx(1.5 * math.cos(math.radians(10)))
    assert ini["vertical_velocity"] == pytest.approx(-1.5 * math.sin(math.radians(10)))
    f = read_gait(files)
    assert f.t[0] == 0.0 and np.allclose(np.diff(f.t), 1e-3)
    assert f.t[-1] == pytest.approx(gait.cycles * gait.cycle_time, abs=1e-3)


def test_slip_template_follows_the_slip_leg_angle(slip_gait):
    g = slip_gait
    p = ROBOT.rslip()
    beta_r = 2 * (g.beta - math.pi / 4)
    assert g.beta_rslip == pytest.approx(beta_r)
    assert g.touchdown_angle == pytest.approx(math.pi - p.phi0 - beta_r, abs=1e-12)
    t_s, sol = _stance("slip", ROBOT.slip(), 1.5, math.radians(10), g.beta)
    u = np.linspace(0, t_s, 50)
    q, qd = g.leg(u)
    X = sol(u)
    assert np.max(np.abs(q - (g.touchdown_angle - (X[1] - g.beta)))) < 1e-9
    assert np.max(np.abs(qd + X[3])) < 1e-8
    assert g.sidecar()["gait"]["fixed_point"]["stable"]


def test_bad_arguments_raise_value_errors_naming_them():
    with pytest.raises(ValueError, match="template"):
        export_gait(ROBOT, 1.5, 0.2, template="spring")
    with pytest.raises(ValueError, match="alpha"):
        export_gait(ROBOT, 1.5, 2.0)
    with pytest.raises(ValueError, match="rate"):
        export_gait(ROBOT, 1.5, 0.2, rate=20)
    with pytest.raises(ValueError, match="cycles"):
        export_gait(ROBOT, 1.5, 0.2, cycles=0)
    with pytest.raises(ValueError, match="speed"):
        export_gait(ROBOT, -1, 0.2)


def _parser():
    from rslip.cli import _positive, emit
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="command", required=True)
    register_cli(sub, emit, _positive)
    return ap


def test_cli_export_writes_files_and_json(tmp_path, capsys):
    out = tmp_path / "g.csv"
    args = _parser().parse_args(["export", "--robot", "rhex2014", "--speed", "1.5", "--alpha", "10",
                                 "--out", str(out), "--cycles", "1", "--rate", "500", "--json"])
    args.fn(args)
    d = json.loads(capsys.readouterr().out)
    assert d["beta_deg"] == pytest.approx(49.06, abs=0.01)
    assert d["files"] == [str(out), str(out.with_suffix(".json"))]
    assert read_gait(out).t.size == d["samples"]


@pytest.mark.parametrize("argv, flag", [
    (["--speed", "1.5", "--alpha", "95", "--out", "g.csv"], "--alpha"),
    (["--speed", "1.5", "--alpha", "10", "--out", "g.txt"], "--out"),
    (["--robot", "nope", "--speed", "1.5", "--alpha", "10", "--out", "g.csv"], "--robot"),
    (["--speed", "1.5", "--alpha", "10", "--out", "g.csv", "--rate", "5"], "--rate"),
])
def test_cli_export_bad_input_names_the_argument(tmp_path, argv, flag):
    argv = [a if a != "g.csv" and a != "g.txt" else str(tmp_path / a) for a in argv]
    args = _parser().parse_args(["export", *argv])
    with pytest.raises(ValueError, match=flag):
        args.fn(args)
