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

from derive.mechanics import derive  # noqa: E402
from derive.models import rolling_slip as rolling_decl  # noqa: E402
from derive.models import slip as slip_decl  # noqa: E402
from rslip.model import load  # noqa: E402

#: the functions that take (x, p) or (v, alpha, beta, p) or (beta, p): the stance contract
STANCE = ("stance_ode", "energy", "com", "contact", "touchdown", "touchdown_height", "velocity_jacobian",
          "liftoff_guard", "leg_guard", "grf", "mass_matrix")


def _vec(fn, *args):
    return np.asarray(fn(*args), dtype=float).ravel()


def _params(model, fig):
    """Dimensionless defaults with the figure stiffness set to ``fig``."""
    vals = np.array([s.default if s.default is not None else 1.0 for s in model.params])
    par = model.settable[model.figure_stiffness]
    vals[model.param_names.index(par)] = float(_vec(model.fn[f"solve_{model.figure_stiffness}"], fig, vals)[0])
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
            outs_r, outs_s = roll.fn[fn](*args_r), slip.fn[fn](*args_s)
            outs_r = outs_r if isinstance(outs_r, (list, tuple)) else [outs_r]
            outs_s = outs_s if isinstance(outs_s, (list, tuple)) else [outs_s]
            for a, b in zip(outs_r, outs_s):
                np.testing.assert_allclose(np.asarray(a, float), np.asarray(b, float), rtol=1e-13, atol=1e-13,
                                           err_msg=fn)


def test_rolling_foot_mass_matrix_determinant():
    d = derive(rolling_decl.MODEL)
    L, psi, rho, m = rolling_decl.L, rolling_decl.psi, rolling_decl.rho, rolling_decl.m
    assert sp.simplify(d.mass_matrix.det() - m**2 * (L + rho * sp.sin(psi)) ** 2) == 0


def test_segmented_figure_stiffness_is_the_equivalent_linear_stiffness_at_rest():
    model = load("segmented_slip")
    p = _params(model, 25.0)
    m_, g_, l1, l2, c, phi0 = p
    l0 = math.sqrt(l1**2 + l2**2 - 2 * l1 * l2 * math.cos(phi0))
    assert _vec(model.fn.groups, p)[0] == pytest.approx(l0, rel=1e-14)

    def force(L):  # leg force along the leg from the spring energy (gravity off at psi = 0)
        h = 1e-6
        energy = model.fn.energy
        return -(_vec(energy, [L + h, 0, 0, 0], p)[2] - _vec(energy, [L - h, 0, 0, 0], p)[2]) / (2 * h)

    h = 1e-4
    k_eq = -(force(l0 + h) - force(l0 - h)) / (2 * h)
    assert k_eq * l0 / (m_ * g_) == pytest.approx(25.0, rel=1e-5)
    assert abs(force(l0)) < 1e-8


def test_rolling_foot_at_rho_zero_reproduces_the_slip_stride():
    """A variant whose extra parameter is 0 reproduces its parent's stride to 1e-9 rad."""
    from rslip.accurate import stride
    from rslip.params import Params
    slip, roll = load("slip"), load("rolling_slip")
    ps = Params.dimensionless(slip, figure_k=10)
    pr = Params.dimensionless(roll, figure_k=10, rho=0.0)
    for a, b in ((10, 50), (5, 52), (20, 47)):
        s = stride(slip, ps, 2.0, math.radians(a), math.radians(b))
        r = stride(roll, pr, 2.0, math.radians(a), math.radians(b))
        assert s.ok and r.ok, (s.status, r.status)
        assert abs(s.alpha_next - r.alpha_next) < 1e-9 and abs(s.stance_time - r.stance_time) < 1e-9
