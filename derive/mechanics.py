"""From a model declaration to the contract functions (sympy).

The shared derivation for every model in ``derive/models/``:

* the Euler–Lagrange equations (eq. 10) solved for the accelerations (eq. 11), with the
  declaration's dissipation and generalized forces where it has them, and their power;
* the total energy, the mass position and velocity, the ground contact point;
* the velocity Jacobian of eq. (13), J = d(x, z)/dq, and the touchdown state from (v, α, β);
* the ground reaction force on the leg, m (a + g e_z) (the mass is the only massive body);
* the lift-off guard with its rate (for a non-conservative model the first zero of the leg's
  force or of the vertical ground force, with the two components, :func:`liftoff_guards`), and
  the leg guards;
* the declaration's metadata as functions of p: the scales (m, g, length), the relations, the
  derived groups and, for each settable group, its inverse solved symbolically for the
  parameter it sets; the hip map with its rate and acceleration; the robot mapping.

The result is a list of :class:`Function` records, each a set of named sympy inputs and
outputs; :mod:`derive.codegen` prints them as CasADi functions.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from derive.model import Model, Quantity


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
    power: sp.Expr = sp.Integer(0)
    states: tuple = ()


def kinetic_energy_from_kinematics(model: Model) -> sp.Expr:
    """T = ½ m |d/dt (x, z)|² from the mass kinematics (used to check the declared T)."""
    v = sp.Matrix(model.mass_position).jacobian(model.q) * model.qd
    return sp.Rational(1, 2) * model.mass * (v.T * v)[0, 0]


def _column(exprs) -> sp.Matrix:
    return sp.Matrix(len(exprs), 1, list(exprs))


def solve_group(model: Model, group) -> sp.Expr:
    """The parameter ``group.sets`` as an expression of the group's value and the other parameters."""
    value = sp.Symbol("value")
    sols = sp.solve(sp.Eq(group.expr, value), group.sets, dict=False)
    if len(sols) != 1:
        raise ValueError(f"model {model.name}: group {group.name} = value has {len(sols)} solutions for "
                         f"{group.sets}; declare a group that determines it uniquely")
    return sols[0]


def metadata_functions(model: Model) -> tuple[Function, ...]:
    """The optional declaration metadata as contract functions of the parameter vector p."""
    ps = tuple(model.p)
    P = (("p", ps),)
    f = Function
    out = [
        f("scales", "mass, gravity and length scale of the dimensionless analysis", P,
          (("mass", sp.Matrix([model.mass])), ("gravity", sp.Matrix([model.gravity])),
           ("length", sp.Matrix([sp.sympify(model.length_scale)])))),
        f("relations", "parameter relations, each positive when it holds", P,
          (("c", _column([r.expr for r in model.relations])),)),
        f("groups", "derived groups of the parameters (GROUPS)", P,
          (("g", _column([g.expr for g in model.groups])),)),
    ]
    value = sp.Symbol("value")
    for g in model.groups:
        if g.sets is not None:
            out.append(f(f"solve_{g.name}", f"the parameter {g.sets} that gives {g.name} = value",
                         (("value", (value,)),) + P, ((g.sets.name, sp.Matrix([solve_group(model, g)])),)))
    if model.robot is not None:
        rs = tuple(q.symbol for q in model.robot.fields)
        out.append(f("from_robot", "model parameters p from the robot's quantities (ROBOT_FIELDS, SI)",
                     (("robot", rs),), (("p", _column(model.robot.params)),)))
    if model.hip is not None:
        if model.robot is None:
            raise ValueError(f"model {model.name}: a hip map needs a robot mapping")
        rs = tuple(q.symbol for q in model.robot.fields)
        q, qd = model.q, model.qd
        allowed = set(q) | {model.landing_angle} | set(rs)
        if not sp.sympify(model.hip.angle).free_symbols <= allowed:
            raise ValueError(f"model {model.name}: the hip angle may use the coordinates, the landing angle and "
                             "the robot's quantities only")
        x = tuple(s.symbol for s in stance_states(model))
        xdot = sp.symbols(f"xdot0:{len(x)}")
        qdd = sp.Matrix(xdot[len(q):2 * len(q)])
        h = sp.Matrix([model.hip.angle])
        dh = h.jacobian(q)
        hd = dh * qd
        hdd = dh * qdd + hd.jacobian(q) * qd
        out.append(f("hip", "anchor hip angle q [rad], its rate and acceleration from the stance state x and "
                            "xdot = stance_ode(x)",
                     (("x", x), ("xdot", xdot), ("beta", (model.landing_angle,)), ("robot", rs)),
                     (("q", h), ("qd", hd), ("qdd", hdd))))
        out.append(f("anchor_landing_angle", "the anchor leg's landing angle of the same touchdown geometry [rad]",
                     (("beta", (model.landing_angle,)), ("robot", rs)),
                     (("beta_anchor", sp.Matrix([model.hip.anchor_landing_angle])),)))
    return tuple(out)


def stance_states(model: Model) -> tuple[Quantity, ...]:
    """The stance state's entries: (q, q̇), and for a non-conservative model the time since
    touchdown and the work W of the non-conservative forces since touchdown."""
    states = model.coordinates + model.rates
    if model.conservative:
        return states
    t = model.time if model.time is not None else sp.Symbol("t")
    names = {s.name for s in states} | {s.name for s in model.p}
    for s in (t.name, "W"):
        if s in names:
            raise ValueError(f"model {model.name}: the stance state of a non-conservative model adds {t.name!r} "
                             f"and 'W'; rename the symbol {s!r}")
    return states + (Quantity(t, "time since touchdown", "time"),
                     Quantity(sp.Symbol("W"), "work of the non-conservative forces since touchdown",
                              "mass length^2/time^2"))


def _rate(expr: sp.Expr, model: Model, qdd: sp.Matrix) -> sp.Expr:
    """d/dt of an expression of (q, q̇, t) along the stance: ∂/∂q q̇ + ∂/∂q̇ q̈ + ∂/∂t."""
    out = sum(sp.diff(expr, s) * r for s, r in zip(model.q, model.qd))
    out += sum(sp.diff(expr, s) * a for s, a in zip(model.qd, qdd))
    if model.time is not None:
        out += sp.diff(expr, model.time)
    return out


def liftoff_guards(model: Model, grf: sp.Matrix, qdd: sp.Matrix):
    """The lift-off guard of a non-conservative model and its components.

    Components (each negative while the ground pushes on the foot, zero where it stops): the
    declared guard g_leg (the leg's spring and damper force) and g_fz = −f_z/(m g), f_z the
    vertical ground force (it depends on q̈, so on q, q̇ and t). The guard is max(g_leg, g_fz):
    lift-off is the first zero of either. Its rate is the rate of the larger component (at a
    lift-off the crossing one). Returns ((components (2, 1), rates (2, 1)), guard (1, 1),
    rate (1, 1)).
    """
    g_leg = sp.sympify(model.liftoff_guard)
    g_fz = -grf[1] / (model.mass * model.gravity)
    r_leg, r_fz = _rate(g_leg, model, qdd), _rate(g_fz, model, qdd)
    guard = sp.Max(g_leg, g_fz, evaluate=False)
    rate = sp.Piecewise((r_leg, g_leg >= g_fz), (r_fz, True), evaluate=False)
    return (sp.Matrix([g_leg, g_fz]), sp.Matrix([r_leg, r_fz])), sp.Matrix([guard]), sp.Matrix([rate])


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
    # the non-conservative generalized forces Q - dD/dq̇ and their power
    D = sp.sympify(model.dissipation)
    Q = sp.Matrix(list(model.forces)) if model.forces else sp.zeros(n, 1)
    Qnc = Q - sp.Matrix([sp.diff(D, s) for s in qd])
    power = sp.expand((Qnc.T * qd)[0, 0])
    states = stance_states(model)
    aug = not model.conservative
    # eq. (11) by Cramer's rule on the 2x2 mass matrix
    det = sp.factor(sp.trigsimp(M.det()))
    qdd = (M.adjugate() * (h + Qnc)) / det if aug else (M.adjugate() * h) / det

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
    x_td = sp.Matrix.vstack(q_td, qd_td, sp.zeros(2, 1)) if aug else sp.Matrix.vstack(q_td, qd_td)
    h_td = pos[1].subs(td)

    guard = sp.Matrix([model.liftoff_guard])
    # d/dt of the guard; a guard of the rates (a damped leg's force) needs the accelerations
    guard_rate = guard.jacobian(q) * qd + guard.jacobian(qd) * qdd
    guards = None
    if aug:
        # lift-off is where the ground stops pushing: the first zero of the leg's force (the
        # declared guard) or of the vertical ground force f_z. A hip torque's reaction can drive
        # f_z negative before the leg force vanishes (the ground would pull on the foot); a
        # conservative leg's f_z vanishes with its spring, so its guard stays the declared one.
        guards, guard, guard_rate = liftoff_guards(model, grf, qdd)
    leg = sp.Matrix([lg.expr for lg in model.leg_guards])

    xs = tuple(s.symbol for s in states)
    ps = tuple(p)
    X = (("x", xs), ("p", ps))
    f = Function
    if aug:
        xdot = sp.Matrix.vstack(qd, qdd, sp.Matrix([1, power]))
        ode_doc = ("x' = f(x, p) in stance, eq. (10)-(11) with the forces -dD/dq̇ + Q; "
                   "the time since touchdown t' = 1 and the work W' = P")
    else:
        xdot, ode_doc = sp.Matrix.vstack(qd, qdd), "x' = f(x, p) in stance, eq. (10)-(11)"
    work = sp.Matrix([xs[2 * n + 1]]) if aug else sp.Matrix([0])
    functions = (
        f("stance_ode", ode_doc, X, (("xdot", xdot),)),
        f("energy", "total mechanical energy E = T + V (kinetic + gravity + spring)", X,
          (("E", sp.Matrix([energy])), ("T", sp.Matrix([T])), ("V", sp.Matrix([V])))),
        f("power", "power P = (Q - dD/dq̇) . q̇ of the non-conservative forces (0 for a conservative model)", X,
          (("P", sp.Matrix([power])),)),
        f("work", "work W of the non-conservative forces since touchdown: E(x) - E(touchdown) = W", X,
          (("W", work),)),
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
        f("liftoff_guard", "zero at lift-off (spring back at rest), negative in compression; and its rate"
          if guards is None else "zero at lift-off, negative while the ground pushes: the larger of the leg force's "
          "and the vertical ground force's guard (liftoff_guards); and its rate", X,
          (("guard", guard), ("rate", guard_rate))),
    ) + ((
        f("liftoff_guards", "the lift-off guard's components, each negative while the ground pushes: the leg force "
                            "(the declared guard) and -f_z/(m g) (the vertical ground force); and their rates", X,
          (("guards", guards[0]), ("rates", guards[1]))),
    ) if guards is not None else ()) + (
        f("leg_guard", "positive while the leg can carry load; zero in a singular leg configuration", X,
          (("guard", leg),)),
        f("grf", "ground reaction force on the leg (fx, fz)", X, (("f", grf),)),
        f("mass_matrix", "stance mass matrix M(q) of eq. (10)", X, (("M", M),)),
    ) + metadata_functions(model)
    return Derived(model, M, h, qdd, J, vel, acc, grf, energy, x_td, h_td, functions, power, states)
