"""The accurate stride: conservation, event location, geometry, failure reasons, the paper's examples."""
import math

import casadi as ca
import numpy as np
import pytest

from rslip.accurate import steps_to_fall, stride, trajectory
from rslip.model import load
from rslip.status import Status

from support import dimensionless

d = math.radians
SETTINGS = [("rslip", 20.0), ("rslip", 10.0), ("slip", 10.0), ("slip", 20.0)]


def _random_ok_strides(model, k, rng, n):
    p = dimensionless(model, k)
    out = []
    while len(out) < n:
        a, b = rng.uniform(0, d(90), 2)
        res = stride(p.model, p, rng.uniform(1.0, 3.0), a, b)
        if res.ok:
            out.append(res)
    return out


@pytest.mark.parametrize("model, k", SETTINGS)
def test_energy_is_conserved_over_a_stance_and_liftoff_is_on_the_guard(model, k, rng):
    for res in _random_ok_strides(model, k, rng, 15):
        assert res.energy_rel_error < 1e-9
        assert abs(res.liftoff_guard) < 1e-10
        assert res.liftoff.zd > -1e-9 or res.apex_height > 0


@pytest.mark.parametrize("name", ["rslip", "slip"])
def test_velocity_jacobian_matches_finite_differences_of_the_mass_position(name, rng):
    m = load(name)
    p = dimensionless(name, 15.0).vector()
    for _ in range(20):
        x = np.concatenate([rng.uniform(0.4, 1.4, 2), rng.normal(size=2)])
        J = np.asarray(m.fn.velocity_jacobian(x, p))
        h = 1e-6
        for j in range(2):
            e = np.zeros(4)
            e[j] = h
            fd = (np.asarray(m.fn.com(x + e, p)[0]) - np.asarray(m.fn.com(x - e, p)[0])).ravel() / (2 * h)
            np.testing.assert_allclose(J[:, j], fd, atol=1e-8)
        vel = np.asarray(m.fn.com(x, p)[1]).ravel()
        np.testing.assert_allclose(vel, J @ x[2:], atol=1e-12)


@pytest.mark.parametrize("name", ["rslip", "slip"])
def test_ground_force_is_mass_times_acceleration_plus_weight(name, rng):
    """grf = m (d/dt velocity + g e_z), the acceleration taken by AD along the stance ODE."""
    m = load(name)
    prm = dimensionless(name, 15.0)
    p = prm.vector()
    X = ca.SX.sym("x", 4)
    acc = ca.Function("acc", [X], [ca.jtimes(m.fn.com(X, p)[1], X, m.fn.stance_ode(X, p))])
    for _ in range(20):
        x = np.concatenate([rng.uniform(0.4, 1.4, 2), rng.normal(size=2)])
        want = prm.m * (np.asarray(acc(x)).ravel() + [0, prm.gravity])
        np.testing.assert_allclose(np.asarray(m.fn.grf(x, p)).ravel(), want, rtol=1e-10, atol=1e-10)


def test_rslip_ground_force_runs_along_contact_to_mass_with_torque_over_arm(rng):
    """docs/conventions.md: |f| = spring torque / distance of the spring point to the contact→mass line."""
    m = load("rslip")
    prm = dimensionless("rslip", 20.0)
    p = prm.vector()
    for _ in range(20):
        th, ph = rng.uniform(0.8, 1.6), rng.uniform(prm.phi0 - 0.5, prm.phi0)
        x = np.array([th, ph, *rng.normal(size=2)])
        mass = np.asarray(m.fn.com(x, p)[0]).ravel()
        contact = np.array([float(m.fn.contact(x, p)), 0.0])
        spring = mass - prm.l * np.array([math.cos(th), math.sin(th)])
        u = (mass - contact) / np.linalg.norm(mass - contact)
        w = spring - contact
        arm = abs(w[0] * u[1] - w[1] * u[0])
        f = np.asarray(m.fn.grf(x, p)).ravel()
        torque = prm.k_t * (prm.phi0 - ph)
        np.testing.assert_allclose(f, torque / arm * u, rtol=1e-9, atol=1e-12)


def test_slip_ground_force_is_the_leg_spring():
    m = load("slip")
    prm = dimensionless("slip", 12.0)
    x = np.array([0.8, 1.2, 0.3, -0.7])
    f = np.asarray(m.fn.grf(x, prm.vector())).ravel()
    u = np.array([math.cos(1.2), -math.sin(1.2)]) * -1  # foot -> mass
    np.testing.assert_allclose(f, prm.k * (1 - 0.8) * u, rtol=1e-12)


def _reference_alpha_next(model, prm, v, a, b):
    """An independent reference: implicit Radau (scipy) at rtol 1e-12 on the generated ODE, with
    scipy's own event location, then the flight of eq. (12)/(17) written out here."""
    from scipy.integrate import solve_ivp
    m = load(model)
    p = prm.vector()
    x0 = np.asarray(m.fn.touchdown(v, a, b, p)).ravel()

    def event(t, x):
        return float(m.fn.liftoff_guard(x, p)[0])

    event.terminal, event.direction = True, 1
    jac = ca.Function("j", [X], [ca.jacobian(m.fn.stance_ode(X, p), X)])
    sol = solve_ivp(lambda t, x: np.asarray(m.fn.stance_ode(x, p)).ravel(), (0, 10), x0, method="Radau", rtol=1e-12,
                    atol=1e-13, events=event, jac=lambda t, x: np.asarray(jac(x)))
    x_lo = sol.y_events[0][0]
    pos, vel = (np.asarray(q).ravel() for q in m.fn.com(x_lo, p))
    h = float(m.fn.touchdown_height(b, p))
    zd_td = -math.sqrt(vel[1] ** 2 + 2 * prm.gravity * (pos[1] - h))
    return math.atan2(-zd_td, vel[0]), sol.t_events[0][0]


X = ca.SX.sym("x", 4)


@pytest.mark.parametrize("model, k", SETTINGS)
def test_stride_agrees_with_an_independent_reference_integrator(model, k, rng):
    for res_v_a_b in _random_ok_cases(model, k, rng, 3):
        res, v, a, b = res_v_a_b
        ref_alpha, ref_t = _reference_alpha_next(model, dimensionless(model, k), v, a, b)
        assert abs(res.alpha_next - ref_alpha) < 1e-8
        assert abs(res.stance_time - ref_t) < 1e-8


def _random_ok_cases(model, k, rng, n):
    p = dimensionless(model, k)
    out = []
    while len(out) < n:
        v, a, b = rng.uniform(1.0, 3.0), *rng.uniform(0, d(90), 2)
        res = stride(p.model, p, v, a, b)
        if res.ok:
            out.append((res, v, a, b))
    return out


def test_the_accurate_stride_is_thread_safe():
    from concurrent.futures import ThreadPoolExecutor
    p = dimensionless("rslip", 20.0)
    betas = np.radians(np.linspace(45, 60, 16))
    serial = [stride(load("rslip"), p, 2.0, d(10), b).alpha_next for b in betas]
    with ThreadPoolExecutor(4) as ex:
        threaded = list(ex.map(lambda b: stride(load("rslip"), p, 2.0, d(10), b).alpha_next, betas))
    np.testing.assert_array_equal(serial, threaded)


def _fixed_beta(model, k, alpha, lo, hi):
    """β in [lo, hi] with α_next(α) = α, by bisection on the accurate stride."""
    p = dimensionless(model, k)

    def g(b):
        return stride(p.model, p, 2.0, alpha, b).alpha_next - alpha

    a, b = d(lo), d(hi)
    ga, gb = g(a), g(b)
    assert ga * gb < 0
    for _ in range(40):
        c = 0.5 * (a + b)
        gc = g(c)
        if ga * gc <= 0:
            b, gb = c, gc
        else:
            a, ga = c, gc
    return math.degrees(0.5 * (a + b))


def test_section6_slip_fixed_point_near_alpha10_beta50():
    res = stride(load("slip"), dimensionless("slip", 10), 2.0, d(10), d(50))
    assert res.ok and abs(math.degrees(res.alpha_next) - 10) < 1.5
    assert abs(_fixed_beta("slip", 10, d(10), 45, 51) - 50) < 1.0


def test_section6_rslip_fixed_point_near_alpha10_beta55():
    res = stride(load("rslip"), dimensionless("rslip", 20), 2.0, d(10), d(55))
    assert res.ok and abs(math.degrees(res.alpha_next) - 10) < 1.5
    assert abs(_fixed_beta("rslip", 20, d(10), 50, 58) - 55) < 1.0


def test_failure_reasons_each_have_a_case():
    d20 = dimensionless("rslip", 20)
    assert stride(load("rslip"), d20, 2.0, d(0), d(70)).status == Status.APEX_TOO_LOW
    assert stride(load("rslip"), d20, 2.0, d(70), d(30)).status == Status.BACKWARD_LIFTOFF
    assert stride(load("rslip"), d20, 2.0, d(10), d(0)).status == Status.SINGULAR_LEG
    long_bar = dimensionless("rslip", None, kt_tilde=3, l_over_r=1.5)
    assert stride(load("rslip"), long_bar, 2.0, d(30), d(0)).status == Status.SPRING_TENSION
    assert stride(load("slip"), dimensionless("slip", 10), 2.0, d(0), d(0)).status == Status.SINGULAR_LEG
    soft = dimensionless("slip", 0.5)
    assert stride(load("slip"), soft, 0.3, d(80), d(85)).status in (Status.NO_LIFTOFF, Status.SINGULAR_LEG)


def test_a_grazing_stance_lifts_off_normally():
    """docs/conventions.md: at ṽ = 2, k̃10% = 20, β = 15°, α = 50° the spring point grazes the ground."""
    res = stride(load("rslip"), dimensionless("rslip", 20), 2.0, d(50), d(15))
    assert res.ok


def test_steps_to_fall_at_a_stable_gait_and_an_unstable_one():
    p = dimensionless("rslip", 20)
    s = steps_to_fall(load("rslip"), p, 2.0, d(10), d(55))
    assert s.steps == 24 and s.reason is None and len(s.alphas) == 25
    u = steps_to_fall(load("rslip"), p, 2.0, d(10), d(65))
    assert u.steps < 24 and u.reason in set(Status) - {Status.OK}
    assert steps_to_fall(load("rslip"), p, 2.0, d(10), d(55), cap=3).steps == 3
    with pytest.raises(ValueError, match="cap"):
        steps_to_fall(load("rslip"), p, 2.0, d(10), d(55), cap=0)


def test_bad_touchdown_input_names_the_argument():
    p = dimensionless("rslip", 20)
    with pytest.raises(ValueError, match="alpha"):
        stride(load("rslip"), p, 2.0, d(95), d(55))
    with pytest.raises(ValueError, match="beta"):
        stride(load("rslip"), p, 2.0, d(5), float("nan"))
    with pytest.raises(ValueError, match="speed"):
        stride(load("rslip"), p, -1.0, d(5), d(55))
    with pytest.raises(ValueError, match="slip"):
        stride(load("slip"), p, 2.0, d(5), d(55))


def test_trajectory_is_continuous_across_phases():
    p = dimensionless("rslip", 20)
    tr = trajectory(load("rslip"), p, 2.0, d(10), d(55), strides=3, samples=400)
    assert [r.status for r in tr.results] == [Status.OK] * 3
    switch = np.flatnonzero(np.diff(tr.phase) != 0)
    assert len(switch) == 5
    for i in switch:
        assert abs(tr.x[i + 1] - tr.x[i]) < 1e-9 and abs(tr.z[i + 1] - tr.z[i]) < 1e-9
        assert abs(tr.xd[i + 1] - tr.xd[i]) < 1e-9 and abs(tr.zd[i + 1] - tr.zd[i]) < 1e-9
    stance = tr.phase == 0
    fz = tr.fz[stance].reshape(3, -1)  # zero at touchdown and lift-off (eq. 14), positive between
    assert np.all(fz[:, 1:-1] > 0) and np.all(np.abs(fz[:, [0, -1]]) < 1e-12)
    assert np.all(np.diff(tr.t) >= 0)


def test_leg_guard_wins_over_a_liftoff_in_the_same_step():
    """SLIP k̃ = 30, ṽ = 1.5, α = 67.5°, β = 37.5°: the mass reaches the ground at t = 0.50035 in the
    step that also crosses lift-off (at z = -0.0158 before this rule): singular leg."""
    r = stride(load("slip"), dimensionless("slip", 30.0), 1.5, math.radians(67.5), math.radians(37.5))
    assert r.status == Status.SINGULAR_LEG


def test_absurd_touchdown_speed_fails_without_hanging():
    r = stride(load("rslip"), dimensionless("rslip", 20.0), 1e200, math.radians(10), math.radians(55))
    assert r.status == Status.SINGULAR_LEG
    tr = trajectory(load("rslip"), dimensionless("rslip", 20.0), 1e200, math.radians(10), math.radians(55), strides=2)
    assert [x.status for x in tr.results] == [Status.SINGULAR_LEG] and tr.t.size == 0


def test_mapped_functions_are_built_once_and_under_the_build_lock(monkeypatch):
    """control.touchdown_heights, stride.trajectory and export.hip_angles map the model's functions
    over columns: each (function, size) is built once, always holding compiled.BUILD_LOCK."""
    from rslip import compiled
    from rslip.control import touchdown_heights
    from rslip.export import hip_angles
    from rslip.robot import Robot

    builds = []
    original = ca.Function.map

    def counting(self, *args, **kw):
        assert compiled.BUILD_LOCK._is_owned(), f"{self.name()}.map built outside the lock"
        builds.append((self.name(), args[0] if args else None))
        return original(self, *args, **kw)

    monkeypatch.setattr(ca.Function, "map", counting)
    if hasattr(compiled, "mapped"):
        compiled.mapped.cache_clear()  # built afresh here, whatever ran before
    m = load("rslip")
    p = dimensionless("rslip", 20.0)
    rob = Robot(name="r", mass=2.0, body_length=0.5, body_width=0.2, body_height=0.1, radius=0.1, bar=0.12,
                k_t=20.0, g=9.81)
    for _ in range(3):
        touchdown_heights(m, p, np.radians([50.0, 55.0, 60.0]))
        trajectory(m, p, 2.0, d(10), d(55), samples=37)
        hip_angles(m, p, rob, d(55), np.full((m.nx, 5), 0.5))
    assert builds and len(builds) == len(set(builds)), builds


def _shifted(model, c):
    """``model`` with its potential moved by the constant c (E and V + c): the same physics."""
    import dataclasses
    x, p = ca.SX.sym("x", model.nx), ca.SX.sym("p", len(model.param_names))
    E, T, V = model.fn.energy(x, p)
    energy = ca.Function("energy", [x, p], [E + c, T, V + c], ["x", "p"], ["E", "T", "V"])
    return dataclasses.replace(model, functions={**model.functions, "energy": energy},
                               source=f"{model.source} shifted by {c!r}")


@pytest.mark.parametrize("where", ["zero", "large"])
def test_the_energy_check_does_not_depend_on_the_potentials_zero(where):
    """The same stance with V + c, c putting E(touchdown) at 0 or at 100 m g l0: the accurate stride,
    the interpreted engine and the compiled kernel report the drift of the unshifted model (to the
    rounding of E + c: 100 eps)."""
    from rslip.engine import BatchEngine
    from rslip.params import Params
    m = load("slip")
    p = dimensionless("slip", 10.0)
    v, a, b = 2.0, d(10), d(50)  # section 6: a stable gait
    ref = stride(m, p, v, a, b)
    e_td = float(m.fn.energy(ref.touchdown_state, p.vector())[0])
    s = _shifted(m, -e_td if where == "zero" else 100.0 - e_td)
    ps = Params(s, p.values)
    assert abs(float(s.fn.energy(ref.touchdown_state, ps.vector())[0])) < 1e-12 or where == "large"
    r = stride(s, ps, v, a, b)
    assert r.alpha_next == ref.alpha_next and ref.ok
    assert 1e-13 < ref.energy_rel_error < 1e-9
    assert r.energy_rel_error == pytest.approx(ref.energy_rel_error, rel=0.1, abs=3e-14)
    for compiled in (False, True):
        got = BatchEngine(s, ps, compiled=compiled).strides(v, a, b).energy_rel_error[0]
        want = BatchEngine(m, p, compiled=compiled).strides(v, a, b).energy_rel_error[0]
        assert got < 1e-9 and got == pytest.approx(want, rel=0.1, abs=3e-14), compiled
