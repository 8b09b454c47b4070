"""The zoo's new models: the rolling-foot SLIP (rho -> 0 is the SLIP) and the segmented-leg SLIP.

Checked on the sympy declarations and on the generated CasADi functions: the rolling-foot SLIP
at rho = 0 equals the SLIP (symbolically and at random points); T equals the kinematics; the
generated functions equal sympy; a stance conserves energy; the ground force lies along the
contact -> mass line and vanishes at lift-off; the segmented leg's figure stiffness is its
equivalent linear stiffness at rest.
"""
import math

import numpy as np
import pytest

sp = pytest.importorskip("sympy")

from derive.mechanics import derive, kinetic_energy_from_kinematics  # noqa: E402
from derive.models import rolling_slip as rolling_decl  # noqa: E402
from derive.models import segmented_slip as segmented_decl  # noqa: E402
from derive.models import slip as slip_decl  # noqa: E402
from rslip.model import load  # noqa: E402

NEW = [rolling_decl.MODEL, segmented_decl.MODEL]
IDS = [m.name for m in NEW]
#: the functions that take (x, p) or (v, alpha, beta, p) or (beta, p): the stance contract
STANCE = ("stance_ode", "energy", "com", "contact", "touchdown", "touchdown_height", "velocity_jacobian",
          "liftoff_guard", "leg_guard", "grf", "mass_matrix")


def _vec(fn, *args):
    return np.asarray(fn(*args), dtype=float).ravel()


def _params(model, fig):
    """Dimensionless defaults with the figure stiffness set to ``fig``."""
    vals = np.array([s.default if s.default is not None else 1.0 for s in model.params])
    par = model.settable[model.figure_stiffness]
    vals[model.param_names.index(par)] = float(_vec(model.functions[f"solve_{model.figure_stiffness}"], fig, vals)[0])
    return vals


def test_rolling_foot_at_rho_zero_is_the_slip_symbolically():
    rho = rolling_decl.rho
    roll, slip = derive(rolling_decl.MODEL), derive(slip_decl.MODEL)
    assert [q.name for q in rolling_decl.MODEL.coordinates] == [q.name for q in slip_decl.MODEL.coordinates]
    fr = {f.name: f for f in roll.functions}
    for fs in slip.functions:
        if fs.name not in STANCE:
            continue
        for (name, a), (_, b) in zip(fr[fs.name].outputs, fs.outputs):
            diff = sp.simplify(a.subs(rho, 0) - b)
            assert diff == sp.zeros(*diff.shape), (fs.name, name)


def test_rolling_foot_at_rho_zero_equals_the_slip_generated(rng):
    roll, slip = load("rolling_slip"), load("slip")
    assert roll.state_names == slip.state_names
    assert roll.param_names[:4] == slip.param_names and roll.param_names[4] == "rho"
    for _ in range(20):
        ps = np.array([rng.uniform(0.5, 2), rng.uniform(0.5, 2), rng.uniform(0.5, 2), rng.uniform(5, 50)])
        pr = np.append(ps, 0.0)
        x = np.array([rng.uniform(0.5, 1.0) * ps[2], rng.uniform(0.3, 2.8), rng.normal(), rng.normal()])
        v, alpha, beta = rng.uniform(0.5, 3), rng.uniform(0, 1.5), rng.uniform(0.6, 1.5)
        for fn in STANCE:
            if fn == "touchdown":
                args_r, args_s = (v, alpha, beta, pr), (v, alpha, beta, ps)
            elif fn == "touchdown_height":
                args_r, args_s = (beta, pr), (beta, ps)
            else:
                args_r, args_s = (x, pr), (x, ps)
            outs_r, outs_s = roll.functions[fn](*args_r), slip.functions[fn](*args_s)
            outs_r = outs_r if isinstance(outs_r, (list, tuple)) else [outs_r]
            outs_s = outs_s if isinstance(outs_s, (list, tuple)) else [outs_s]
            for a, b in zip(outs_r, outs_s):
                np.testing.assert_allclose(np.asarray(a, float), np.asarray(b, float), rtol=1e-13, atol=1e-13,
                                           err_msg=fn)


@pytest.mark.parametrize("decl", NEW, ids=IDS)
def test_kinetic_energy_is_the_kinematics(decl):
    assert sp.simplify(kinetic_energy_from_kinematics(decl) - decl.kinetic_energy) == 0


@pytest.mark.parametrize("decl", NEW, ids=IDS)
def test_generated_functions_equal_sympy(decl, rng):
    derived = derive(decl)
    model = load(decl.name)
    assert set(f.name for f in derived.functions) == set(model.functions)
    for fn in derived.functions:
        syms = [s for _, group in fn.inputs for s in group]
        lam = [sp.lambdify(syms, mat, "numpy") for _, mat in fn.outputs]
        for _ in range(5):
            vals = rng.uniform(0.4, 0.8, size=len(syms))  # real knee angles: |l1 - l2| < L < l1 + l2
            groups, k = [], 0
            for _, group in fn.inputs:
                groups.append(vals[k:k + len(group)])
                k += len(group)
            outs = model.functions[fn.name](*groups)
            outs = outs if isinstance(outs, (list, tuple)) else [outs]
            for got, f in zip(outs, lam):
                want = np.asarray(f(*vals), dtype=float)
                np.testing.assert_allclose(np.asarray(got).reshape(want.shape), want, rtol=1e-11, atol=1e-12,
                                           err_msg=fn.name)


def test_rolling_foot_mass_matrix_determinant():
    d = derive(rolling_decl.MODEL)
    L, psi, rho, m = rolling_decl.L, rolling_decl.psi, rolling_decl.rho, rolling_decl.m
    assert sp.simplify(d.mass_matrix.det() - m**2 * (L + rho * sp.sin(psi)) ** 2) == 0


def test_segmented_figure_stiffness_is_the_equivalent_linear_stiffness_at_rest():
    model = load("segmented_slip")
    p = _params(model, 25.0)
    m_, g_, l1, l2, c, phi0 = p
    l0 = math.sqrt(l1**2 + l2**2 - 2 * l1 * l2 * math.cos(phi0))
    assert _vec(model.functions["groups"], p)[0] == pytest.approx(l0, rel=1e-14)

    def force(L):  # leg force along the leg from the spring energy (gravity off at psi = 0)
        h = 1e-6
        return -(_vec(model.energy, [L + h, 0, 0, 0], p)[2] - _vec(model.energy, [L - h, 0, 0, 0], p)[2]) / (2 * h)

    h = 1e-4
    k_eq = -(force(l0 + h) - force(l0 - h)) / (2 * h)
    assert k_eq * l0 / (m_ * g_) == pytest.approx(25.0, rel=1e-5)
    assert abs(force(l0)) < 1e-8


@pytest.mark.parametrize("name,fig", [("rolling_slip", 20.0), ("segmented_slip", 40.0)])
def test_stance_conserves_energy_and_the_ground_force_points_at_the_mass(name, fig):
    from scipy.integrate import solve_ivp

    model = load(name)
    p = _params(model, fig)
    x_td = _vec(model.touchdown, 1.6, math.radians(60), math.radians(72), p)

    def liftoff(t, x):
        return _vec(model.liftoff_guard, x, p)[0]
    liftoff.terminal, liftoff.direction = True, 1
    sol = solve_ivp(lambda t, x: _vec(model.stance_ode, x, p), (0, 10), x_td, method="DOP853", rtol=1e-12,
                    atol=1e-12, events=liftoff, dense_output=True)
    assert sol.status == 1 and len(sol.t_events[0]) == 1
    x_lo = sol.y_events[0][0]
    e0 = _vec(model.energy, x_td, p)[0]
    ts = np.linspace(0, sol.t_events[0][0], 41)
    xs = [sol.sol(t) for t in ts] + [x_lo]
    assert max(abs(_vec(model.energy, x, p)[0] - e0) for x in xs) / abs(e0) < 1e-9
    assert min(_vec(model.leg_guard, x, p).min() for x in xs) > 0
    forces = [_vec(model.grf, x, p) for x in xs]
    fmax = max(np.linalg.norm(f) for f in forces)
    assert fmax > 1.0  # more than the weight m g = 1 at mid-stance
    for x, f in zip(xs, forces):
        pos = _vec(model.com, x, p)[:2]
        r = pos - np.array([_vec(model.contact, x, p)[0], 0.0])
        assert abs(f[0] * r[1] - f[1] * r[0]) / (np.linalg.norm(r) * fmax) < 1e-10
        assert f[1] >= -1e-10 * fmax
    assert np.linalg.norm(forces[-1]) / fmax < 1e-8
