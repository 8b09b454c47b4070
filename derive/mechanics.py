"""From a model declaration to the contract functions (sympy).

The shared derivation for every model in ``derive/models/``:

* the Euler–Lagrange equations (eq. 10) solved for the accelerations (eq. 11);
* the total energy, the mass position and velocity, the ground contact point;
* the velocity Jacobian of eq. (13), J = d(x, z)/dq, and the touchdown state from (v, α, β);
* the ground reaction force on the leg, m (a + g e_z) (the mass is the only massive body);
* the lift-off guard with its rate, and the leg guards.

The result is a list of :class:`Function` records, each a set of named sympy inputs and
outputs; :mod:`derive.codegen` prints them as CasADi functions.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from derive.model import Model


@dataclass(frozen=True)
class Function:
    """A contract function: named inputs (lists of symbols) and named outputs (matrices)."""

    name: str
    doc: str
    inputs: tuple[tuple[str, tuple[sp.Symbol, ...]], ...]
    outputs: tuple[tuple[str, sp.Matrix], ...]


@dataclass(frozen=True)
class Derived:
    """The derived sympy quantities of one model (see the module docstring)."""

    model: Model
    mass_matrix: sp.Matrix
    generalized_force: sp.Matrix
    qdd: sp.Matrix
    jacobian: sp.Matrix
    velocity: sp.Matrix
    acceleration: sp.Matrix
    grf: sp.Matrix
    energy: sp.Expr
    touchdown_state: sp.Matrix
    touchdown_height: sp.Expr
    functions: tuple[Function, ...]


def kinetic_energy_from_kinematics(model: Model) -> sp.Expr:
    """T = ½ m |d/dt (x, z)|² from the mass kinematics (used to check the declared T)."""
    v = sp.Matrix(model.mass_position).jacobian(model.q) * model.qd
    return sp.Rational(1, 2) * model.mass * (v.T * v)[0, 0]


def derive(model: Model) -> Derived:
    """Derive every contract quantity of ``model``."""
    q, qd, p = model.q, model.qd, model.p
    n = len(q)
    T, V = model.kinetic_energy, model.potential_energy
    Lag = T - V

    # Eq. (10): d/dt(dL/dq̇) - dL/dq = 0  <=>  M(q) q̈ = dL/dq - (d²L/dq̇ dq) q̇
    dL_dqd = sp.Matrix([sp.diff(Lag, s) for s in qd])
    M = sp.Matrix(n, n, lambda i, j: sp.expand(sp.diff(T, qd[i], qd[j])))
    h = sp.Matrix([sp.diff(Lag, s) for s in q]) - dL_dqd.jacobian(q) * qd
    # eq. (11) by Cramer's rule on the 2x2 mass matrix
    det = sp.factor(sp.trigsimp(M.det()))
    qdd = (M.adjugate() * h) / det

    pos = sp.Matrix(model.mass_position)
    J = pos.jacobian(q)
    vel = J * qd
    acc = J * qdd + (vel.jacobian(q) * qd)
    grf = model.mass * (acc + sp.Matrix([0, model.gravity]))
    energy = T + V

    # Eq. (13): touchdown state from (v, alpha, beta): q from the geometry, q̇ = J⁻¹ v (cos α, -sin α)
    v, alpha = sp.symbols("v alpha")
    beta = model.landing_angle
    q_td = sp.Matrix(model.touchdown_coordinates)
    td = dict(zip(q, q_td))
    J_td = J.subs(td)
    qd_td = J_td.adjugate() * sp.Matrix([v * sp.cos(alpha), -v * sp.sin(alpha)]) / J_td.det()
    x_td = sp.Matrix.vstack(q_td, qd_td)
    h_td = pos[1].subs(td)

    guard = sp.Matrix([model.liftoff_guard])
    guard_rate = guard.jacobian(q) * qd
    leg = sp.Matrix([lg.expr for lg in model.leg_guards])

    xs = tuple(q) + tuple(qd)
    ps = tuple(p)
    X = (("x", xs), ("p", ps))
    f = Function
    functions = (
        f("stance_ode", "x' = f(x, p) in stance, eq. (10)-(11)", X,
          (("xdot", sp.Matrix.vstack(qd, qdd)),)),
        f("energy", "total mechanical energy E = T + V (kinetic + gravity + spring)", X,
          (("E", sp.Matrix([energy])), ("T", sp.Matrix([T])), ("V", sp.Matrix([V])))),
        f("com", "mass position (stance ground frame) and velocity", X,
          (("pos", pos), ("vel", vel))),
        f("contact", "ground x of the contact point, same frame as com", X,
          (("x_c", sp.Matrix([model.contact_x])),)),
        f("touchdown", "stance state at touchdown from speed v, angle alpha, landing angle beta, eq. (13)",
          (("v", (v,)), ("alpha", (alpha,)), ("beta", (beta,)), ("p", ps)),
          (("x", x_td),)),
        f("touchdown_height", "mass height at touchdown for landing angle beta",
          (("beta", (beta,)), ("p", ps)), (("z", sp.Matrix([h_td])),)),
        f("velocity_jacobian", "J = d(x, z)/dq, the matrix of eq. (13): (xd, zd) = J q̇", X,
          (("J", J),)),
        f("liftoff_guard", "zero at lift-off (spring back at rest), negative in compression; and its rate", X,
          (("guard", guard), ("rate", guard_rate))),
        f("leg_guard", "positive while the leg can carry load; zero in a singular leg configuration", X,
          (("guard", leg),)),
        f("grf", "ground reaction force on the leg (fx, fz)", X, (("f", grf),)),
        f("mass_matrix", "stance mass matrix M(q) of eq. (10)", X, (("M", M),)),
    )
    return Derived(model, M, h, qdd, J, vel, acc, grf, energy, x_td, h_td, functions)
