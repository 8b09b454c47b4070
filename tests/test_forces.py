"""Forces beyond springs: the physics of the non-conservative stance (docs/models.md).

* the energy balance E(lift-off) − E(touchdown) = W over random stances of EVERY zoo model
  (random damping and torques for the non-conservative ones, W = 0 for the conservative ones),
  and W equal to the quadrature of the generated power along the dense stance (independent of
  the W state);
* the lift-off of a damped leg: the ground force vanishes there, while the spring alone is still
  compressed (it lifts off before the spring is back at rest, where the ground would have to pull);
* the reductions: the damped R-SLIP without damper and torque is the R-SLIP, the clock-torqued
  SLIP without damper and gains is the SLIP (stride to 1e-9);
* the generated power equals (Q − ∂D/∂q̇)·q̇ written from the declaration, and x' carries t' = 1
  and W' = P;
* the signs: a hip torque that drives the body forward does positive work, a damper negative work;
* lift-off where the ground stops pushing: the vertical ground force never pulls (random torqued
  stances, the README's gaits, every gait of tests/forces_settings.py), the stance ends at the
  first zero of the leg force or of f_z, the guard's components against the declaration and a
  finite-difference f_z = m (z̈ + g), their rates against finite differences along the flow, and a
  touchdown where the ground would pull fails as ``ground_pull``.
"""
import importlib
import math

import numpy as np
import pytest

from rslip.accurate import energy_scale, stride, touchdown_state
from rslip.model import available, load
from rslip.params import Params
from rslip.status import Status

from support import damper_work, vertical_ground_force

MODELS = available()
#: Gauss–Legendre nodes per solver step of the power's quadrature
GL = np.polynomial.legendre.leggauss(8)


def _vec(fn, *args):
    return np.asarray(fn(*args), dtype=float).ravel()


def random_params(model, rng) -> Params:
    """The figure stiffness at 20, and for a non-conservative model random forces within sensible
    ranges (every settable group of the forces that the model declares)."""
    ranges = {"ct_tilde": (0.0, 0.1), "c_tilde": (0.0, 0.3), "tau0_tilde": (0.0, 0.05),
              "tau1_tilde": (0.0, 0.05), "kp_tilde": (0.0, 1.0), "kd_tilde": (0.0, 0.1),
              "omega_tilde": (0.5, 4.0)}
    given = {} if model.conservative else {g: rng.uniform(*r) for g, r in ranges.items() if g in model.settable}
    if "psi_c0" in model.param_names:
        given["psi_c0"] = rng.uniform(0.6, 1.2)
    if not model.conservative:
        assert given, f"{model.name}: no force groups drawn"
    return Params.dimensionless(model, figure_k=20.0, **given)


def _touchdown(rng):
    """A random touchdown: speed, touchdown angle, landing angle (rad)."""
    return rng.uniform(1.5, 3.0), math.radians(rng.uniform(3, 30)), math.radians(rng.uniform(45, 80))


def random_stances(model, rng, n, *, params=None, dense=False):
    """n strides that lift off (the flight may still fail), each with its own random parameters
    unless ``params`` is given."""
    out = []
    for _ in range(100 * n):
        p = params if params is not None else random_params(model, rng)
        r = stride(model, p, *_touchdown(rng), dense=dense)
        if r.liftoff_state is not None:
            out.append((p, r))
            if len(out) == n:
                return out
    pytest.fail(f"{model.name}: fewer than {n} stances lift off")


def power_quadrature(model, params, r) -> float:
    """∫ P dt from touchdown to lift-off: Gauss–Legendre on every solver step of the dense stance
    (the last one cut at lift-off), the power evaluated on the state's dense output."""
    p = params.vector()
    sol = r.stance
    ts = np.append(sol.ts[sol.ts < r.stance_time], r.stance_time)
    total = 0.0
    for a, b in zip(ts[:-1], ts[1:]):
        t = 0.5 * (a + b) + 0.5 * (b - a) * GL[0]
        X = sol(t)
        P = np.array([float(model.fn.power(X[:, i], p)) for i in range(t.size)])
        total += 0.5 * (b - a) * float(GL[1] @ P)
    return total


@pytest.mark.parametrize("name", MODELS)
def test_energy_balance_over_random_stances(name, rng):
    model = load(name)
    for params, r in random_stances(model, rng, 6, dense=True):
        assert r.energy_rel_error < 1e-9, (params, r.v, r.alpha, r.beta)
        e_td = float(model.fn.energy(r.touchdown_state, params.vector())[0])
        e_lo = float(model.fn.energy(r.liftoff_state, params.vector())[0])
        assert abs(e_lo - e_td - r.work) <= 1e-9 * energy_scale(params)
        quad = power_quadrature(model, params, r)
        assert abs(quad - r.work) <= 1e-9 * energy_scale(params), (quad, r.work)
        if model.conservative:
            assert r.work == 0.0 and quad == 0.0
        else:
            assert r.touchdown_state[-2:].tolist() == [0.0, 0.0]   # touchdown: t = W = 0
            assert r.liftoff_state[-2] == pytest.approx(r.stance_time, abs=1e-12)  # t' = 1


def test_the_balance_sees_forces_that_do_work(rng):
    """The check can fail: with the forces on, the energy changes by far more than the tolerance
    (so E_lo − E_td = W is not met by W = 0)."""
    for name in ("damped_rslip", "clock_slip"):
        model = load(name)
        works = [abs(r.work) / energy_scale(p) for p, r in random_stances(model, rng, 6)]
        assert max(works) > 1e-3


DAMPED = {"damped_rslip": ({"ct_tilde": 0.08}, "phi", "phi0"), "clock_slip": ({"c_tilde": 0.3}, "L", "l0")}


@pytest.mark.parametrize("name", sorted(DAMPED))
def test_a_damped_leg_lifts_off_where_the_ground_force_vanishes(name, rng):
    """Damping on, no torque: the ground force is zero at the located lift-off (to 1e-8 m g), the
    spring alone is still compressed there (phi < phi0, L < l0: by c/k times the extension rate),
    and carrying the stance equations on to the spring's rest would need a pulling ground."""
    from scipy.integrate import solve_ivp
    model = load(name)
    given, coord, rest = DAMPED[name]
    params = Params.dimensionless(model, figure_k=20.0, **given)
    p = params.vector()
    i = model.state_names.index(coord)
    rest_value = {**params.as_dict(), **params.groups}[rest]
    ode = model.native("stance_ode")
    for _, r in random_stances(model, rng, 4, params=params):
        x_lo = r.liftoff_state
        grf = _vec(model.fn.grf, x_lo, p)
        assert np.linalg.norm(grf) < 1e-8 * params.mass * params.gravity
        spring = x_lo[i] - rest_value                 # the spring-only guard
        rate = x_lo[model.nq + i]
        assert rate > 0 and spring < -1e-4
        assert spring == pytest.approx(-given_damping(model, params) * rate, rel=1e-8)
        # on past lift-off to the spring's rest: the ground force there points into the ground
        ev = lambda t, x: x[i] - rest_value  # noqa: E731
        ev.terminal, ev.direction = True, 1
        s = solve_ivp(lambda t, x: np.asarray(ode(x, p)[0]).ravel(), (0.0, 1.0), x_lo, events=ev, rtol=1e-10,
                      atol=1e-12)
        assert s.t_events[0].size == 1
        x_rest = s.y_events[0][0]
        assert _vec(model.fn.grf, x_rest, p)[1] < -1e-4 * params.mass * params.gravity


def given_damping(model, params) -> float:
    """c/k of the damped leg: the lift-off guard is spring + (c/k) · rate."""
    v = params.as_dict()
    return v["c_t"] / v["k_t"] if "c_t" in v else v["c"] / v["k"]


REDUCES = {"damped_rslip": ("rslip", {"omega_tilde": 2.5}), "clock_slip": ("slip", {"omega_tilde": 1.7, "psi_c0": 0.9})}


@pytest.mark.parametrize("name", sorted(REDUCES))
def test_without_damping_and_torque_it_is_the_base_model(name, rng):
    base_name, given = REDUCES[name]
    model, base = load(name), load(base_name)
    pm = Params.dimensionless(model, figure_k=20.0, **given)
    pb = Params.dimensionless(base, figure_k=20.0)
    assert pm.vector()[:len(base.param_names)].tolist() == pb.vector().tolist()
    n_ok = 0
    for _ in range(12):
        td = _touchdown(rng)
        a, b = stride(model, pm, *td), stride(base, pb, *td)
        assert a.status == b.status, td
        if b.liftoff_state is None:
            continue
        assert abs(a.stance_time - b.stance_time) < 1e-9
        np.testing.assert_allclose(a.liftoff_state[:2 * model.nq], b.liftoff_state, atol=1e-9)
        assert a.work == 0.0
        if b.ok:
            assert abs(a.alpha_next - b.alpha_next) < 1e-9 and abs(a.v_next - b.v_next) < 1e-9
            n_ok += 1
    assert n_ok >= 3


@pytest.mark.parametrize("name", [n for n in MODELS if not load(n).conservative])
def test_generated_power_is_the_one_of_the_declaration(name, rng):
    """P = (Q − ∂D/∂q̇)·q̇, written here from the declaration's D and Q; x' ends with (1, P)."""
    sp = pytest.importorskip("sympy")
    decl = importlib.import_module(f"derive.models.{name}").MODEL
    t = decl.time if decl.time is not None else sp.Symbol("t")
    D = sp.sympify(decl.dissipation)
    P = sum((sp.sympify(Q) - sp.diff(D, qd)) * qd for Q, qd in zip(decl.forces, decl.qd))
    lam = sp.lambdify((*decl.q, *decl.qd, t, *decl.p), P, "numpy")
    model = load(name)
    for _ in range(20):
        params = random_params(model, rng)
        q = rng.uniform(0.3, 1.2, 2 * model.nq)
        tt, W = rng.uniform(0, 2), rng.uniform(-1, 1)
        x = np.concatenate([q, [tt, W]])
        p = params.vector()
        want = float(lam(*q, tt, *p))
        assert float(model.fn.power(x, p)) == pytest.approx(want, rel=1e-12, abs=1e-14)
        f = _vec(model.fn.stance_ode, x, p)
        assert f[-2] == 1.0 and f[-1] == pytest.approx(want, rel=1e-12, abs=1e-14)
        assert float(model.fn.work(x, p)) == W


def test_a_forward_hip_torque_does_positive_work_and_a_damper_negative(rng):
    """The torque's work is W less the damper's (−∫ c φ̇² dt by quadrature). With the torque alone
    the ground would pull at touchdown (the spring is at rest there: nothing holds the foot down
    against the torque's reaction), so the torque runs beside a damper."""
    model = load("damped_rslip")
    torque = Params.dimensionless(model, figure_k=20.0, ct_tilde=0.08, tau0_tilde=0.04)
    for _, r in random_stances(model, rng, 4, params=torque, dense=True):
        assert r.work - damper_work(model, torque, r) > 1e-3 * energy_scale(torque)
    alone = Params.dimensionless(model, figure_k=20.0, tau0_tilde=0.04)
    assert stride(model, alone, *_touchdown(rng)).status == Status.GROUND_PULL
    for name, given in (("damped_rslip", {"ct_tilde": 0.08}), ("clock_slip", {"c_tilde": 0.3})):
        m = load(name)
        damper = Params.dimensionless(m, figure_k=20.0, **given)
        for _, r in random_stances(m, rng, 4, params=damper, dense=True):
            assert r.work < -1e-3 * energy_scale(damper)
            X = r.stance(np.linspace(0, r.stance_time, 50))
            assert max(float(m.fn.power(X[:, j], damper.vector())) for j in range(50)) <= 0.0


def test_models_says_which_models_are_non_conservative(capsys):
    import json

    from rslip.cli import main
    assert main(["models", "--json"]) == 0
    entries = {e["name"]: e for e in json.loads(capsys.readouterr().out)["models"]}
    assert {n for n, e in entries.items() if not e["conservative"]} == {"damped_rslip", "regulated_rslip", "clock_slip"}
    assert [s["name"] for s in entries["damped_rslip"]["states"]][-2:] == ["t", "W"]


#: the README's gaits of the torqued models (section "The zoo"): model, parameters, ṽ*, α*, β (deg)
README_GAITS = [
    ("damped_rslip", dict(figure_k=30, ct_tilde=0.6, tau0_tilde=0.8), 0.8387532384947362, 36.71654348229074, 40.0),
    ("clock_slip", dict(figure_k=25, c_tilde=0.1, kp_tilde=0.3, kd_tilde=0.1, omega_tilde=2, psi_c0=1.1345),
     1.854221793393071, 9.762429242478023, 65.0),
    ("clock_slip", dict(figure_k=25, c_tilde=0.1, kp_tilde=0.3, kd_tilde=0.1, omega_tilde=2, psi_c0=1.1345),
     1.919298393926503, 37.23987671222853, 65.0),
]
TORQUED = ("damped_rslip", "clock_slip")


def _components(model, p, x):
    g, r = model.fn.liftoff_guards(x, p)
    return _vec(lambda: g), _vec(lambda: r)


def _liftoff_on_the_ground_force(model, params, r):
    """The stance of a successful stride ``r`` (dense): f_z ≥ −1e-9 m g throughout, and the
    lift-off is a zero of the leg force's guard or of f_z, the other still negative. Returns
    which one ended the stance ("fz" or "leg")."""
    mg = params.mass * params.gravity
    fz = vertical_ground_force(model, params, r)
    assert fz.min() >= -1e-9 * mg, (fz.min(), int(np.argmin(fz)), fz.size)
    (g_leg, g_fz), _ = _components(model, params.vector(), r.liftoff_state)
    assert max(g_leg, g_fz) == pytest.approx(0.0, abs=1e-10)
    assert min(g_leg, g_fz) < -1e-6  # one branch at a time
    assert fz[-1] == pytest.approx(-g_fz * mg, abs=1e-12)
    return "fz" if g_fz > g_leg else "leg"


@pytest.mark.parametrize("name", TORQUED)
def test_the_ground_never_pulls_in_a_torqued_stance(name, rng):
    """Random dampers, torques and touchdowns: from touchdown to lift-off the vertical ground
    force stays ≥ 0 (the ground pushes, never pulls), and the stance ends at the first zero of
    the leg force or of f_z (the ground force's zero comes first in some of them at least)."""
    model = load(name)
    ends = set()
    for params, r in random_stances(model, rng, 8, dense=True):
        ends.add(_liftoff_on_the_ground_force(model, params, r))
    assert "fz" in ends


@pytest.mark.parametrize("name, given, v, alpha, beta", README_GAITS)
def test_the_readme_gaits_lift_off_where_the_ground_stops_pushing(name, given, v, alpha, beta):
    """The README's torqued gaits (a strong hip torque): the ground force's zero comes first, the
    leg (spring and damper) still compressed and pushing there; the stride is periodic."""
    model = load(name)
    params = Params.dimensionless(model, **given)
    r = stride(model, params, v, math.radians(alpha), math.radians(beta), dense=True)
    assert r.ok and abs(r.alpha_next - math.radians(alpha)) < 1e-9 and abs(r.v_next - v) < 1e-9 * v
    assert _liftoff_on_the_ground_force(model, params, r) == "fz"
    (g_leg, _), _ = _components(model, params.vector(), r.liftoff_state)
    assert g_leg < -1e-3
    # the spring still holds energy at lift-off, which the massless leg loses in flight: over a periodic
    # stride the forces' net work W = E_lo − E_td is that energy
    assert r.energy_rel_error < 1e-9
    lo = r.liftoff
    e_mass = 0.5 * params.mass * (lo.xd ** 2 + lo.zd ** 2) + params.mass * params.gravity * lo.z
    spring = float(model.fn.energy(r.liftoff_state, params.vector())[0]) - e_mass
    assert spring > 1e-4 * energy_scale(params) and r.work == pytest.approx(spring, abs=1e-8)


def test_the_ground_never_pulls_in_the_gaits_of_the_table():
    """Every gait of tests/forces_settings.py: f_z ≥ −1e-9 m g from touchdown to lift-off, and the
    stance ends at a zero of one guard component, the other still negative; the damped R-SLIP's
    and the clock-torqued SLIP's where f_z vanishes, the leg still pushing (all 30 of them: their
    torques unload the foot first; the energy-regulated R-SLIP's regulator is nearly idle at
    lift-off and its gaits end on the leg force)."""
    from forces_settings import GAITS, SETTINGS
    for (name, kw, beta), (v, alpha, _) in zip(SETTINGS, GAITS):
        model = load(name)
        params = Params.dimensionless(model, **kw)
        r = stride(model, params, v, alpha, beta, dense=True)
        assert r.ok and abs(r.alpha_next - alpha) < 1e-9, (name, kw)
        end = _liftoff_on_the_ground_force(model, params, r)
        assert end == ("leg" if name == "regulated_rslip" else "fz"), (name, kw)


@pytest.mark.parametrize("name", TORQUED)
def test_the_liftoff_guard_is_the_first_zero_of_the_leg_force_and_the_vertical_ground_force(name, rng):
    """Along random stances (states off the dense output), against physics written here: the first
    component is the declared guard, the second −f_z/(m g) with f_z = m (z̈ + g) by a central
    difference of the mass velocity along the flow; the guard is their max, and every rate is
    the central difference of its guard along the flow, t included (x' = f(x))."""
    sp = pytest.importorskip("sympy")
    decl = importlib.import_module(f"derive.models.{name}").MODEL
    declared = sp.lambdify((*decl.q, *decl.qd, *decl.p), decl.liftoff_guard, "numpy")
    model = load(name)
    ode = model.native("stance_ode")
    h = 1e-6
    n = 0
    for params, r in random_stances(model, rng, 4, dense=True):
        p, mg = params.vector(), params.mass * params.gravity
        for t in rng.uniform(0.0, r.stance_time, 5):
            x = r.stance(t)
            f = np.asarray(ode(x, p)[0]).ravel()
            (g_leg, g_fz), (r_leg, r_fz) = _components(model, p, x)
            assert g_leg == pytest.approx(float(declared(*x[:2 * model.nq], *p)), rel=1e-12, abs=1e-14)
            zd = [_vec(model.fn.com, x + s * h * f, p)[3] for s in (1, -1)]
            assert g_fz == pytest.approx(-params.mass * ((zd[0] - zd[1]) / (2 * h) + params.gravity) / mg,
                                         rel=1e-6, abs=1e-6)
            for k, rate in ((0, r_leg), (1, r_fz)):
                gs = [_components(model, p, x + s * h * f)[0][k] for s in (1, -1)]
                assert rate == pytest.approx((gs[0] - gs[1]) / (2 * h), rel=1e-6, abs=1e-6)
            g, rate = (float(a) for a in model.fn.liftoff_guard(x, p))
            assert g == max(g_leg, g_fz) and rate == (r_leg if g_leg >= g_fz else r_fz)
            n += 1
    assert n == 20


def test_a_touchdown_where_the_ground_would_pull_fails_as_ground_pull():
    """A hip torque with no damper: at touchdown the spring is at rest, nothing presses the foot
    down, and the torque's reaction lifts it (f_z < 0): ``ground_pull``, in the accurate stride and
    the kernel alike; a damper beside the spring holds the foot down."""
    from rslip.engine import BatchEngine
    model = load("damped_rslip")
    params = Params.dimensionless(model, figure_k=20.0, tau0_tilde=0.04)
    x = touchdown_state(model, params, 2.0, math.radians(10), math.radians(60))
    (g_leg, g_fz), (r_leg, _) = _components(model, params.vector(), x)
    assert g_leg == 0.0 and r_leg < 0 and g_fz > 1e-3      # the leg would load, the ground would pull
    assert stride(model, params, 2.0, math.radians(10), math.radians(60)).status == Status.GROUND_PULL
    r = BatchEngine(model, params).strides(np.array([2.0]), np.radians([10.0]), np.radians([60.0]))
    assert r.status[0] == Status.GROUND_PULL and str(r.reason(0)) == "ground_pull"
    # a damper beside the spring presses the foot down from touchdown on (its force ∝ the compression rate)
    damped = params.replace(ct_tilde=0.08)
    (g_leg, g_fz), _ = _components(model, damped.vector(), x)
    assert g_leg < 0 and g_fz < 0
    assert stride(model, damped, 2.0, math.radians(10), math.radians(60)).status != Status.GROUND_PULL
