"""Landing-angle control: the deadbeat step against a brute-force β scan on the accurate stride,
the exact derivatives against finite differences, the rough-terrain touchdown against a
hand-computed case, the CLI, and (slow) the acceptance runs."""
import json
import math
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from rslip import control as C
from rslip.accurate import stride
from rslip.cli import main
from rslip.model import load
from rslip.params import Params
from rslip.robot import robot
from rslip.status import Status

MODEL = load("rslip")
ROBOT = Params.from_robot(MODEL, robot("rhex2014"))


@pytest.fixture(scope="module")
def gait20():
    """The robot's 1 m/s, α = 20° gait (open-loop unstable, slope +1.54)."""
    return C.target_gait(MODEL, ROBOT, 1.0, math.radians(20))


def _touchdown(prm, target, v, alpha, beta):
    """Hand ballistics: from crossing the target height at (v, alpha) down (or up) to h_td(beta)."""
    h = float(C.touchdown_heights(MODEL, prm, beta)[0])
    xd, zd = v * math.cos(alpha), -v * math.sin(alpha)
    disc = zd ** 2 + 2 * prm.gravity * (target.height - h)
    if disc <= 0:
        return None  # the leg at beta cannot reach the ground: the apex lies below h_td(beta)
    zd_td = -math.sqrt(disc)
    return math.hypot(xd, zd_td), math.atan2(-zd_td, xd)


def test_deadbeat_against_brute_force_scan(gait20):
    t = gait20
    a0 = math.radians(25)
    F = np.array([[t.height, t.v * math.cos(a0), -t.v * math.sin(a0), -np.inf]])
    ch = C.deadbeat(MODEL, ROBOT, t, F)
    assert ch.reached[0]
    b = float(ch.beta[0])

    def next_alpha(beta):
        td = _touchdown(ROBOT, t, t.v, a0, beta)
        if td is None:
            return math.nan
        v, a = td
        r = C.observed_next(MODEL, ROBOT, t, v, a, beta)
        return r.alpha_next if r.ok else math.nan

    assert abs(next_alpha(b) - t.alpha) < 1e-10
    # brute force: every 0.02° within ±1° of the deadbeat β; the scan's sign change brackets it
    scan = b + np.radians(np.arange(-1.0, 1.0001, 0.02))
    res = np.array([next_alpha(x) for x in scan]) - t.alpha
    k = int(np.flatnonzero(res[:-1] * res[1:] < 0)[0])
    assert scan[k] <= b <= scan[k + 1]
    assert np.nanmin(np.abs(res)) >= abs(next_alpha(b) - t.alpha)
    # the coarse scan on even degrees lies inside the reported reachable hull (the table has every degree)
    coarse = np.radians(np.arange(2.0, 89.0, 8.0))
    vals = np.array([next_alpha(x) for x in coarse])
    vals = vals[np.isfinite(vals)]
    assert vals.min() >= ch.reach_lo[0] - 1e-8 and vals.max() <= ch.reach_hi[0] + 1e-8


def test_unreachable_target_reports_the_reachable_set(gait20):
    t = gait20
    F = np.array([[t.height, t.v * math.cos(t.alpha), -t.v * math.sin(t.alpha), -np.inf]])
    hull = C.deadbeat(MODEL, ROBOT, t, F)
    assert 0 < hull.reach_lo[0] < t.alpha < hull.reach_hi[0]
    far = C.Target(0.5 * hull.reach_lo[0], t.beta, t.v, t.height, t.energy, t.slope, t.dbeta, t.stance_time,
                   t.flight_time)
    F = np.array([[t.height, t.v * math.cos(t.alpha), -t.v * math.sin(t.alpha), -np.inf]])
    ch = C.deadbeat(MODEL, ROBOT, far, F)
    assert not ch.reached[0]
    assert ch.reach_lo[0] > far.alpha
    assert ch.predicted[0] == pytest.approx(ch.reach_lo[0], abs=1e-9)


@pytest.fixture(scope="module")
def gait15():
    """The robot's 1.5 m/s, α = 10° gait (the report's rough-terrain gait)."""
    return C.target_gait(MODEL, ROBOT, 1.5, math.radians(10))


def _disturbed_flights(t, n, seed):
    """Flights crossing the target height ±12 mm off (rough ground), at 2–30° and 0.8–1.2 v*."""
    rng = np.random.default_rng(seed)
    dz, a, v = rng.uniform(-0.012, 0.012, n), np.radians(rng.uniform(2, 30, n)), t.v * rng.uniform(0.8, 1.2, n)
    return np.column_stack([t.height + dz, v * np.cos(a), -v * np.sin(a), np.full(n, -np.inf)])


def test_windowed_deadbeat_is_the_full_table_search(gait15):
    t = gait15
    F = _disturbed_flights(t, 40, seed=3)
    full = C.deadbeat(MODEL, ROBOT, t, F, accurate=False)
    narrow = math.radians(2.0)
    for w in (C.DEADBEAT_WINDOW, narrow):
        win = C.deadbeat(MODEL, ROBOT, t, F, accurate=False, window=w)
        # the same β, prediction and verdict, to the last bit
        assert np.array_equal(full.beta, win.beta, equal_nan=True)
        assert np.array_equal(full.predicted, win.predicted, equal_nan=True)
        assert np.array_equal(full.reached, win.reached)
        assert np.all(np.isnan(win.reach_lo) & np.isnan(win.reach_hi))
    # the states cover every way: roots inside the narrow window, roots beyond it (the whole table
    # decides) and unreachable targets (the table's nearest β)
    off = np.abs(full.beta - t.beta)
    assert np.any(full.reached & (off < narrow - math.radians(1)))
    assert np.any(full.reached & (off > narrow + math.radians(1)))
    assert np.any(~full.reached)
    assert np.all(np.isfinite(full.reach_lo))
    # with Newton on the accurate stride after it, on a few of them
    few = F[np.flatnonzero(full.reached)[:3]]
    a, b = (C.deadbeat(MODEL, ROBOT, t, few, window=w) for w in (None, C.DEADBEAT_WINDOW))
    assert np.array_equal(a.beta, b.beta) and np.array_equal(a.predicted, b.predicted)


def test_windowed_deadbeat_run_on_rough_ground(gait15):
    t = gait15
    G = C.rough_ground(8, 30, 0.01, seed=1)
    runs = [C.run(MODEL, ROBOT, t, C.Policy("deadbeat", accurate=False, window=w), strides=30, trials=8, ground=G,
                  plant="engine") for w in (None, C.DEADBEAT_WINDOW)]
    for key in ("beta", "alpha_td", "observed"):
        assert np.array_equal(getattr(runs[0], key), getattr(runs[1], key), equal_nan=True)
    assert runs[0].status == runs[1].status and np.array_equal(runs[0].steps, runs[1].steps)


def test_nearest_bracket_leaves_undecidable_windows_to_the_table():
    table = np.radians(np.arange(1.0, 90.0, 1.0))
    guess = table[40]                                   # 41°
    r = np.ones(table.size)
    r[45:] = -1.0                                       # one sign change: entries 44, 45 (45.5° mid)
    assert C.nearest_bracket(table, r, guess) == 44
    i0, i1 = C.table_window(table, guess, math.radians(6.5))
    assert (i0, i1) == (34, 46)
    assert C.nearest_bracket(table, r[i0:i1 + 1], guess, i0) == 44
    # a window whose only sign change is farther than the pairs it leaves out: the table decides
    i0, i1 = C.table_window(table, guess, math.radians(4.5))
    assert (i0, i1) == (36, 44)
    r2 = np.ones(table.size)
    r2[44:] = -1.0                                      # the sign change 43, 44 (44.5°): 3.5° away
    r2[30] = -1.0                                       # and 29–30, 30–31 outside (10.5° away, 9.5°)
    assert C.nearest_bracket(table, r2[i0:i1 + 1], guess, i0) == 43
    r3 = np.ones(table.size)
    r3[35:] = -1.0                                      # the sign change 34, 35 just outside (35.5°: 5.5°)
    r3[44:] = 1.0                                       # and 43, 44 inside (44.5°: 3.5°)
    assert C.nearest_bracket(table, r3[i0:i1 + 1], guess, i0) == 43
    # an uneven table: the window's only sign change (44.98°–44.99°) lies farther from the guess (40°)
    # than a pair it leaves out (34.9°–35.5°, 4.8° away), which the whole table may take instead
    uneven = np.radians([34.9, 35.5, 40.0, 44.98, 44.99, 50.0])
    assert C.table_window(uneven, math.radians(40.0), math.radians(5.0)) == (1, 4)
    r4 = np.array([1.0, -1.0, -1.0, -1.0, 1.0, 1.0])
    assert C.nearest_bracket(uneven, r4[1:5], math.radians(40.0), 1) is None
    assert C.nearest_bracket(uneven, r4, math.radians(40.0)) == 0
    assert C.nearest_bracket(table, np.ones(table.size)[i0:i1 + 1], guess, i0) is None
    assert C.table_window(table, math.radians(200.0), math.radians(6.0)) is None


def test_exact_derivatives_against_finite_differences(gait20):
    t = gait20
    h = 1e-5
    f = lambda a: stride(MODEL, ROBOT, t.v, a, t.beta).alpha_next  # noqa: E731
    slope_fd = (f(t.alpha + h) - f(t.alpha - h)) / (2 * h)

    def g(beta):
        v, a = _touchdown(ROBOT, t, t.v, t.alpha, beta)
        return C.observed_next(MODEL, ROBOT, t, v, a, beta).alpha_next

    dbeta_fd = (g(t.beta + h) - g(t.beta - h)) / (2 * h)
    assert t.slope == pytest.approx(slope_fd, rel=1e-6)
    assert t.dbeta == pytest.approx(dbeta_fd, rel=1e-6)
    assert t.deadbeat_gain == pytest.approx(-slope_fd / dbeta_fd, rel=1e-6)
    # the speed column of the section map as well
    st = C.section_step(MODEL, ROBOT, t.v, t.alpha, t.beta, t.height)
    fv = lambda v: stride(MODEL, ROBOT, v, t.alpha, t.beta).alpha_next  # noqa: E731
    assert st.jacobian[0, 0] == pytest.approx((fv(t.v + h) - fv(t.v - h)) / (2 * h), rel=1e-6)


def test_ground_step_flight_hand_computed():
    prm = Params.dimensionless(MODEL, figure_k=20)
    a, b, step = math.radians(10), math.radians(55), 0.03
    flat = stride(MODEL, prm, 2.0, a, b)
    up = stride(MODEL, prm, 2.0, a, b, ground_step=step)
    lo = flat.liftoff
    h_td = float(MODEL.fn.touchdown_height(b, prm.vector()))
    zd_td = -math.sqrt(lo.zd ** 2 + 2 * prm.gravity * (lo.z - h_td - step))
    assert up.alpha_next == pytest.approx(math.atan2(-zd_td, lo.xd), abs=1e-14)
    assert up.flight_time == pytest.approx((lo.zd - zd_td) / prm.gravity, abs=1e-14)
    assert up.stance_time == flat.stance_time
    assert stride(MODEL, prm, 2.0, a, b, ground_step=1.0).status == Status.APEX_TOO_LOW


def test_terrain_touchdown_hand_computed(gait20):
    """Open loop over one raised touchdown: the second touchdown's angle and speed by hand."""
    t = gait20
    step = 0.004  # m, the ground under the second touchdown
    G = np.array([[0.0, step, step]])
    r = C.run(MODEL, ROBOT, t, C.Policy("open"), strides=2, ground=G)
    lo = stride(MODEL, ROBOT, t.v, t.alpha, t.beta).liftoff
    zd_td = -math.sqrt(lo.zd ** 2 + 2 * ROBOT.gravity * (lo.z - step - t.height))
    assert r.alpha_td[0, 1] == pytest.approx(math.atan2(-zd_td, lo.xd), abs=1e-12)
    assert r.v_td[0, 1] == pytest.approx(math.hypot(lo.xd, zd_td), abs=1e-12)
    assert r.alpha_td[0, 1] == pytest.approx(stride(MODEL, ROBOT, t.v, t.alpha, t.beta, ground_step=step).alpha_next,
                                             abs=1e-12)
    g = C.rough_ground(3, 4, 0.01, seed=7)
    assert g.shape == (3, 5) and np.all(g[:, 0] == 0) and np.abs(g).max() <= 0.01
    assert np.array_equal(g, C.rough_ground(3, 4, 0.01, seed=7))


def test_a_stride_is_judged_against_its_real_next_touchdown():
    """1.5 m/s, 10° gait (β* = 49.06°), a flight observed at h* with 1.8 m/s, 3°: its stride's apex
    is 2.2 mm below touchdown_height(β*) above the ground it left, so on flat ground it falls
    (apex_too_low). On a foothold 5 mm lower, or with a next landing angle 6° lower (its
    touchdown height 5.5 mm lower), the same stride lands: the plant judges the flight against
    the next touchdown, touchdown_height(β_{i+1}) above G_{i+1}."""
    import dataclasses
    t = C.target_gait(MODEL, ROBOT, 1.5, math.radians(10))
    v0, a0, drop = 1.8, math.radians(3), 0.005
    own = stride(MODEL, ROBOT, v0, a0, t.beta)
    assert own.status == Status.APEX_TOO_LOW and own.apex_height < t.height - 0.002
    kw = dict(alpha0=a0, v0=v0, strides=2)
    for plant in ("accurate", "engine"):
        flat = C.run(MODEL, ROBOT, t, C.Policy("open"), plant=plant, **kw)
        assert flat.steps[0] == 0 and flat.status == (Status.APEX_TOO_LOW,)
        low = C.run(MODEL, ROBOT, t, C.Policy("open"), plant=plant, ground=np.array([[0.0, -drop, -drop]]), **kw)
        assert low.steps[0] >= 1 and np.isfinite(low.alpha_td[0, 1])
        landed = stride(MODEL, ROBOT, v0, a0, t.beta, ground_step=-drop)
        assert landed.ok
        assert low.alpha_td[0, 1] == pytest.approx(landed.alpha_next, abs=1e-12 if plant == "accurate" else 1e-8)
        b1 = t.beta - math.radians(6)
        h1 = float(C.touchdown_heights(MODEL, ROBOT, b1)[0])
        assert h1 < t.height - 0.005
        shorter = dataclasses.replace(t, beta=b1, height=h1)
        nxt = C.run(MODEL, ROBOT, t, C.Policy("open"), plant=plant, targets=[t, shorter], **kw)
        assert nxt.steps[0] >= 1 and nxt.beta[0, 1] == pytest.approx(b1)
        h0 = float(C.touchdown_heights(MODEL, ROBOT, t.beta)[0])
        assert nxt.alpha_td[0, 1] == pytest.approx(stride(MODEL, ROBOT, v0, a0, t.beta, ground_step=h1 - h0).alpha_next,
                                                   abs=1e-12 if plant == "accurate" else 1e-8)


def test_deadbeat_converges_in_one_stride_short(gait20):
    r = C.run(MODEL, ROBOT, gait20, C.Policy("deadbeat"), alpha0=math.radians(25), strides=4)
    assert r.status == (Status.OK,)
    assert np.max(np.abs(np.degrees(r.alpha_td[0, 1:]) - 20)) < 1e-6
    lin = C.run(MODEL, ROBOT, gait20, C.Policy("linear"), alpha0=math.radians(22), strides=6)
    assert lin.status == (Status.OK,) and abs(math.degrees(lin.alpha_td[0, -1]) - 20) < 1e-3


def test_speed_kick_recovered_in_one_stride(gait20):
    """+0.1 m/s forward in the flight before stride 4 of the unstable 1 m/s gait: the deadbeat's
    next observed α is back on 20° (at the kicked energy); the open loop falls."""
    K = np.zeros((1, 8))
    K[0, 4] = 0.1
    cl = C.run(MODEL, ROBOT, gait20, C.Policy("deadbeat"), strides=8, kicks=K)
    op = C.run(MODEL, ROBOT, gait20, C.Policy("open"), strides=8, kicks=K)
    assert cl.status == (Status.OK,) and op.status[0] != Status.OK
    assert abs(math.degrees(cl.observed[0, 4]) - 20) > 1            # the kick's effect
    assert np.all(np.abs(np.degrees(cl.observed[0, 5:]) - 20) < 1e-6)


def test_policy_validation():
    with pytest.raises(ValueError, match="policy"):
        C.Policy("pid")
    with pytest.raises(ValueError, match="terrain height"):
        C.rough_ground(2, 2, -1.0, 0)


def _cli(capsys, *argv):
    try:
        code = main(list(argv))
    except SystemExit as e:  # argparse's own refusals
        code = e.code
    out, err = capsys.readouterr()
    return code, out, err


def test_cli_control_json(capsys):
    code, out, _ = _cli(capsys, "control", "--robot", "rhex2014", "--speed", "1", "--target-alpha", "20",
                        "--alpha0", "25", "--strides", "4", "--json")
    assert code == 0
    d = json.loads(out)
    assert set(d["target"]) >= {"alpha_deg", "beta_deg", "slope"}
    assert d["target"]["slope"] == pytest.approx(1.542, abs=1e-3)
    for k in ("open_loop", "closed_loop"):
        assert set(d[k]) >= {"alpha_deg", "beta_deg", "status"}
    assert d["closed_loop"]["status"] == "ok" and len(d["closed_loop"]["alpha_deg"]) == 4
    assert abs(d["closed_loop"]["alpha_deg"][2] - 20) < 1e-6


def test_cli_control_terrain_json(capsys):
    code, out, _ = _cli(capsys, "control", "--model", "rslip", "--k", "20", "--v", "2", "--target-alpha", "10",
                        "--strides", "3", "--terrain", "0.002", "--trials", "2", "--seed", "1", "--plant", "engine",
                        "--json")
    assert code == 0
    d = json.loads(out)
    for k in ("open_loop", "closed_loop"):
        assert set(d[k]) >= {"survival", "mean_strides"}
    assert d["terrain"]["trials"] == 2 and d["terrain"]["unit"] == "l0"


@pytest.mark.parametrize("argv, flag", [
    (("--terrain", "-0.01"), "--terrain"),
    (("--gain", "0.3"), "--gain"),
    (("--strides", "5000"), "--strides"),
    (("--trials", "3"), "--trials"),
    (("--target-alpha", "95"), "--target-alpha"),
    (("--target-alpha", "90"), "--target-alpha"),
    (("--plot", "conv.txt"), "--plot"),
    (("--terrain", "0.01", "--alpha0", "25"), "--alpha0"),
])
def test_cli_control_errors_name_the_flag(capsys, argv, flag, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    base = ["control", "--robot", "rhex2014", "--speed", "1", "--target-alpha", "20"]
    if "--target-alpha" in argv:
        base = base[:-2]
    code, _, err = _cli(capsys, *base, *argv)
    assert code == 2
    assert flag in err and len(err.strip().splitlines()) == 1
    assert not list(tmp_path.iterdir())


def test_cli_control_plot(capsys, tmp_path):
    plot = tmp_path / "conv.png"
    code, out, _ = _cli(capsys, "control", "--robot", "rhex2014", "--speed", "1", "--target-alpha", "20",
                        "--alpha0", "25", "--strides", "3", "--plot", str(plot), "--json")
    assert code == 0 and json.loads(out)["plot"] == str(plot)
    assert plot.stat().st_size > 10_000


@pytest.mark.parametrize("name, k, v, alpha", [("slip", 20.0, 2.0, 20.0), ("rolling_slip", 20.0, 2.0, 15.0)])
def test_deadbeat_is_generic_over_models(name, k, v, alpha):
    model = load(name)
    prm = Params.dimensionless(model, figure_k=k)
    t = C.target_gait(model, prm, v, math.radians(alpha))
    r = C.run(model, prm, t, C.Policy("deadbeat"), alpha0=math.radians(alpha + 2), strides=4)
    assert r.status == (Status.OK,)
    assert np.max(np.abs(np.degrees(r.alpha_td[0, 1:]) - alpha)) < 1e-6


# --- non-conservative models: the speed changes from stride to stride --------------------------

DAMPED = load("damped_rslip")
#: a damped R-SLIP whose hip torque puts back what the damper takes: the gait at α* = 10° is
#: open-loop unstable along the speed (eigenvalues 1.0176 and 0.0994)
DAMPED_PRM = Params.dimensionless(DAMPED, figure_k=20, ct_tilde=0.05, tau0_tilde=0.05)


@pytest.fixture(scope="module")
def damped10():
    return C.target_gait(DAMPED, DAMPED_PRM, 2.0, math.radians(10))


def test_the_damped_target_is_a_fixed_point_of_the_speed_and_the_angle(damped10):
    t = damped10
    assert not t.conservative and t.v == pytest.approx(2.308, abs=1e-3)   # found, away from the given 2
    r = stride(DAMPED, DAMPED_PRM, t.v, t.alpha, t.beta)
    assert r.ok and abs(r.alpha_next - t.alpha) < 1e-9 and abs(r.v_next - t.v) < 1e-9 * t.v
    # loss and injection balance: the forces' net work W is what the damped leg keeps in its spring
    # at lift-off (it lifts off before the spring is at rest; that energy leaves with the massless leg)
    p = DAMPED_PRM.vector()
    e_lo = float(DAMPED.fn.energy(r.liftoff_state, p)[0])
    lo = r.liftoff
    e_mass = 0.5 * DAMPED_PRM.mass * (lo.xd ** 2 + lo.zd ** 2) + DAMPED_PRM.mass * DAMPED_PRM.gravity * lo.z
    assert r.work > 1e-4 and r.work == pytest.approx(e_lo - e_mass, abs=1e-9)
    # the eigenvalues of (v, α) → (v', α') at fixed β* against central differences of the accurate stride
    h = 1e-6

    def F(v, a):
        s = stride(DAMPED, DAMPED_PRM, v, a, t.beta)
        return np.array([s.v_next, s.alpha_next])

    M = np.column_stack([(F(t.v + h, t.alpha) - F(t.v - h, t.alpha)) / (2 * h),
                         (F(t.v, t.alpha + h) - F(t.v, t.alpha - h)) / (2 * h)])
    want = np.sort(np.linalg.eigvals(M).real)
    got = np.sort([e.real for e in t.eigenvalues])
    np.testing.assert_allclose(got, want, rtol=1e-6)
    assert max(abs(e) for e in t.eigenvalues) > 1 and not t.stable
    assert t.speed_gain == pytest.approx(-M[1, 0] / t.dbeta, rel=1e-6)


def test_section_step_derivative_of_a_clock_driven_stance():
    """The variational equations carry the whole stance state (q, q̇, t, W): with a clock-driven
    torque (τ_1 sin(ω_h t)) the stance depends on t, and the lift-off-time correction needs t' = 1.
    The exact d(α', v')/d(v, α, β) against central differences of the section map."""
    prm = Params.dimensionless(DAMPED, figure_k=20, ct_tilde=0.05, tau0_tilde=0.03, tau1_tilde=0.04,
                               omega_tilde=2.0)
    v, a, b = 2.0, math.radians(10), math.radians(55)
    h = float(C.touchdown_heights(DAMPED, prm, b)[0])
    st = C.section_step(DAMPED, prm, v, a, b, h)
    assert st.status == Status.OK

    def F(u):
        s = C.section_step(DAMPED, prm, *u, h)
        return np.array([s.alpha, s.v])

    u0, eps = np.array([v, a, b]), 1e-6
    fd = np.column_stack([(F(u0 + eps * e) - F(u0 - eps * e)) / (2 * eps) for e in np.eye(3)])
    np.testing.assert_allclose(st.jacobian, fd, rtol=1e-6, atol=1e-8)
    assert abs(fd[1, 0] - 1) > 1e-3    # the speed map is not neutral: the forces do work


def test_deadbeat_holds_a_damped_gait(damped10):
    """From α0 = 15° the deadbeat puts the next observed α on α* and keeps it there (to 1e-9 rad);
    the speed, which no β is chosen for, comes back towards v* (the closed loop's speed multiplier
    is 0.97); the open loop leaves the gait along the unstable speed direction."""
    t = damped10
    cl = C.run(DAMPED, DAMPED_PRM, t, C.Policy("deadbeat"), alpha0=math.radians(15), strides=30)
    assert cl.status == (Status.OK,)
    assert np.max(np.abs(cl.observed[0, 1:] - t.alpha)) < 1e-9
    dev = np.abs(cl.v_td[0] - t.v)
    assert np.all(np.diff(dev[1:]) < 0) and dev[-1] < 0.5 * dev[1]
    op = C.run(DAMPED, DAMPED_PRM, t, C.Policy("open"), alpha0=math.radians(15), strides=30)
    dev_op = np.abs(op.v_td[0, :op.steps[0]] - t.v)
    assert dev_op[-1] > 3 * dev[-1] and dev_op[-1] > dev_op[len(dev_op) // 2]
    lin = C.run(DAMPED, DAMPED_PRM, t, C.Policy("linear"), alpha0=math.radians(12), strides=10)
    assert lin.status == (Status.OK,) and np.max(np.abs(lin.observed[0, 4:] - t.alpha)) < math.radians(0.05)


def test_a_damped_model_with_its_forces_off_controls_like_the_rslip(gait20):
    """damped_rslip at its defaults (no damper, no torque) on the robot: the same target and the
    same closed-loop strides as the R-SLIP, to 1e-9."""
    prm = Params.from_robot(DAMPED, robot("rhex2014"))
    t = C.target_gait(DAMPED, prm, 1.0, math.radians(20))
    assert t.conservative and t.v == 1.0 and t.eigenvalues[0] == 1.0
    for f in ("beta", "slope", "dbeta", "height", "stance_time", "flight_time"):
        assert getattr(t, f) == pytest.approx(getattr(gait20, f), abs=1e-9), f
    for pol, a0 in (("deadbeat", 25), ("linear", 22)):
        a = C.run(DAMPED, prm, t, C.Policy(pol), alpha0=math.radians(a0), strides=4)
        b = C.run(MODEL, ROBOT, gait20, C.Policy(pol), alpha0=math.radians(a0), strides=4)
        assert a.status == b.status == (Status.OK,)
        for f in ("alpha_td", "beta", "v_td", "observed"):
            np.testing.assert_allclose(getattr(a, f), getattr(b, f), atol=1e-9, err_msg=f"{pol} {f}")


def test_deadbeat_on_the_clock_torqued_slip():
    model = load("clock_slip")
    prm = Params.dimensionless(model, figure_k=20, c_tilde=0.1, kd_tilde=0.1, omega_tilde=3.0)
    t = C.target_gait(model, prm, 2.0, math.radians(10))
    assert not t.conservative and t.stable        # eigenvalues 0.956 and −0.049
    r = stride(model, prm, t.v, t.alpha, t.beta)
    assert abs(r.alpha_next - t.alpha) < 1e-9 and abs(r.v_next - t.v) < 1e-9 * t.v
    cl = C.run(model, prm, t, C.Policy("deadbeat"), alpha0=math.radians(13), strides=6)
    assert cl.status == (Status.OK,) and np.max(np.abs(cl.observed[0, 1:] - t.alpha)) < 1e-9
    with pytest.raises(ValueError, match="not conservative"):
        C.target_at_energy(model, prm, t.energy, t.alpha)


def test_cli_control_on_a_damped_model(capsys):
    code, out, _ = _cli(capsys, "control", "--model", "damped_rslip", "--k", "20", "--set", "ct_tilde=0.05",
                        "--set", "tau0_tilde=0.05", "--v", "2", "--target-alpha", "10", "--alpha0", "15",
                        "--strides", "3", "--json")
    assert code == 0
    d = json.loads(out)
    assert d["target"]["v"] == pytest.approx(2.308, abs=1e-3) and len(d["target"]["eigenvalues"]) == 2
    assert {"dalpha_dv", "speed_gain"} <= set(d["target"])
    assert d["closed_loop"]["status"] == "ok" and abs(d["closed_loop"]["observed_alpha_deg"][2] - 10) < 1e-7
    # a conservative model's target keeps today's keys
    code, out, _ = _cli(capsys, "control", "--model", "rslip", "--k", "20", "--v", "2", "--target-alpha", "10",
                        "--strides", "2", "--json")
    assert code == 0 and "eigenvalues" not in json.loads(out)["target"]


# --- acceptance (slow) --------------------------------------------------------------------------

@pytest.mark.slow
def test_acceptance_deadbeat_unstable_gait(gait20):
    cl = C.run(MODEL, ROBOT, gait20, C.Policy("deadbeat"), alpha0=math.radians(25), strides=50)
    assert cl.status == (Status.OK,) and cl.steps[0] == 50
    assert np.max(np.abs(np.degrees(cl.alpha_td[0, 1:]) - 20)) < 1e-6
    op = C.run(MODEL, ROBOT, gait20, C.Policy("open"), alpha0=math.radians(25), strides=50)
    assert op.steps[0] < 50


@pytest.mark.slow
def test_acceptance_rough_terrain():
    t = C.target_gait(MODEL, ROBOT, 1.5, math.radians(10))
    G = C.rough_ground(50, 100, 0.01, seed=1)
    cl = C.run(MODEL, ROBOT, t, C.Policy("deadbeat"), strides=100, trials=50, ground=G)
    op = C.run(MODEL, ROBOT, t, C.Policy("open"), strides=100, trials=50, ground=G)
    assert cl.survival >= 0.95 and cl.survival > op.survival, (Counter(cl.status), Counter(op.status))


@pytest.mark.slow
def test_acceptance_transition_figure7f():
    prm = Params.dimensionless(MODEL, figure_k=20)
    A = C.target_gait(MODEL, prm, 3.0, math.radians(10))
    B = C.target_at_energy(MODEL, prm, A.energy, math.radians(70), beta_guess=math.radians(60))
    plan = [A] * 3 + [B] * 10 + [A] * 10
    r = C.run(MODEL, prm, A, C.Policy("deadbeat"), strides=len(plan), targets=plan)
    assert r.status == (Status.OK,)
    obs = np.degrees(r.observed[0])
    assert np.all(np.abs(obs[3 + 6:13] - 70) < 1e-6)         # on B within 6 strides (obs[k]: at target k's height)
    assert np.all(np.abs(obs[13 + 6:] - 10) < 1e-6)          # back on A within 6 strides


@pytest.mark.slow
def test_report_section_quick(tmp_path):
    from rslip.paper.control import section_control
    sec = section_control(tmp_path, True)
    model_rows = [r for r in sec.rows if "hexapod" not in r.quantity]
    assert all(r.holds in (True, None) for r in model_rows), [r for r in model_rows if r.holds is False]
    rough = [r for r in sec.rows if "rough floor" in r.quantity]
    assert len(rough) == 1 and rough[0].holds in (True, False)   # reported as measured, either way
    assert all(Path(f).exists() for f in sec.figures)

