"""A body with several legs in one declaration, and its derivation per contact mode (sympy).

A :class:`LeggedModel` declares a planar **body** — a point mass (x, z) or a rigid body (x, z,
pitch) with its pitch inertia — and its **legs**, each a massless leg with a point foot that
stays put on the ground during its stance (:class:`SpringLeg`). Each leg declares

* its force law: the axial spring force F(L, p) as a function of its length L, positive while
  it pushes the body away from the foot (a linear spring k (l0 − L)); and, optionally, the
  forces beyond the spring, named as a one-leg model's (:class:`derive.model.Model`): a Rayleigh
  dissipation D(L̇, p) of the leg's length rate (a damper c: ½ c L̇², axial force −∂D/∂L̇) and
  generalized forces (Q_L, Q_ψ) on the leg's own polar coordinates (L, ψ), ψ the leg's angle
  from the ground behind the foot (the SLIP's ψ): an axial actuator force Q_L and a hip torque
  Q_ψ between the body and the leg (positive turning the leg forward; the body takes the
  reaction), each a function of L, L̇, ψ, ψ̇, the parameters and, for a clock-driven law, the
  time since the leg's touchdown (``time``: the state then carries that leg's clock t_<leg>);
* its touchdown rule: the leg is held at its angle of attack α (from the ground, the foot in
  front of the hip; in the world frame, or in the body frame, where the body's pitch turns it)
  and lands when that foot reaches the ground;
* its lift-off: the leg's force back at zero; for a leg with forces beyond its spring, the first
  zero of its axial force (spring, damper and actuator together) or of its vertical ground
  force (a hip torque's reaction can make the ground pull before the axial force vanishes), as
  the one-leg rule of derive/mechanics.py.

The **contact modes** are the subsets of legs in stance (flight, single support, double
support, front stance, …); the phases of a stride follow from the events. For each mode the
Euler–Lagrange equations of T − V_gravity − Σ V_leg (V_leg = −∫_{l0}^{L} F) are solved for the
accelerations. Poincaré **sections** are declared by the model (:class:`Section`): the
vertical leg orientation (VLO: the body above a stance foot, in that leg's single support) and
the apex (ż = 0 descending, in flight); each names its free coordinates and the rate that the
energy fixes.

The hybrid state is x = (q, q̇, foot_1 … foot_n): the body's coordinates and rates, then the
ground x of each leg's foot (its value matters only while the leg is in stance; foot' = 0). A
model with forces beyond its springs (non-conservative) adds the work W of those forces since
the start (W' = P, the power of every stance leg's damper, actuator and hip torque), so a run
balances E(t) − E(0) = W(t); its sections fix no rate by the energy: the section state is free
(the rate the energy fixes in a conservative model becomes one of its coordinates).

:func:`derive_legged` returns :class:`derive.mechanics.Function` records; :func:`module_source`
prints them with :mod:`derive.codegen` as ``generated/<name>.py``. Every event function is a
guard that crosses zero **upwards** at its event (negative before), with its time derivative.
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

from derive.codegen import _banner, _module, _signatures, _table, metadata_lines
from derive.mechanics import Function
from derive.model import Group, Quantity, Relation

FRAMES = ("world", "body")
#: the state entry of a non-conservative model: the work of the legs' forces beyond their springs
WORK = sp.Symbol("W")
SECTION_KINDS = ("vlo", "apex")


@dataclass(frozen=True)
class Body:
    """The body: a point mass (coordinates x, z) or a rigid body (x, z, pitch).

    Attributes:
        coordinates: (x, z) of the center of mass [length], and the pitch [rad] for a rigid body
            (positive nose up, counterclockwise with x forward and z up).
        rates: their time derivatives, same order.
        mass: the body's mass m (an expression of the parameters).
        gravity: g.
        inertia: the pitch inertia about the center of mass [mass length²] (rigid body only).
    """

    coordinates: tuple[Quantity, ...]
    rates: tuple[Quantity, ...]
    mass: sp.Expr
    gravity: sp.Expr
    inertia: sp.Expr | None = None

    @property
    def rigid(self) -> bool:
        return len(self.coordinates) == 3

    @property
    def q(self) -> sp.Matrix:
        return sp.Matrix([c.symbol for c in self.coordinates])

    @property
    def qd(self) -> sp.Matrix:
        return sp.Matrix([c.symbol for c in self.rates])

    @property
    def pitch(self) -> sp.Expr:
        return self.coordinates[2].symbol if self.rigid else sp.Integer(0)

    def kinetic_energy(self) -> sp.Expr:
        qd = self.qd
        T = sp.Rational(1, 2) * self.mass * (qd[0] ** 2 + qd[1] ** 2)
        if self.rigid:
            T += sp.Rational(1, 2) * sp.sympify(self.inertia) * qd[2] ** 2
        return T

    def potential_energy(self) -> sp.Expr:
        return self.mass * self.gravity * self.q[1]


@dataclass(frozen=True)
class SpringLeg:
    """A massless leg with a point foot, fixed on the ground in its stance.

    Attributes:
        name: identifier (``"left"``), used in function, phase and state names.
        description: one line.
        length: the symbol L of the leg's length (foot to hip) used in ``force``.
        force: the axial spring force F(L, p) [mass length/time²], positive while the leg pushes
            the hip away from the foot; zero at the rest length. A function of L and the
            parameters only (the spring: its potential is −∫ F dL).
        rest_length: the leg's length when it lands (the force is zero there) [length].
        angle_of_attack: α, the leg's angle from the ground at touchdown, foot in front of the
            hip (an expression of the parameters) [rad].
        frame: ``"world"``: α from the horizontal ground; ``"body"``: α from the body's axis, so
            the world angle is α − pitch.
        hip_offset: the hip's distance from the center of mass along the body's axis, forward
            positive [length] (0 for a point mass).
        rate, angle, angle_rate: the symbols of L̇ [length/time], ψ [rad] (the leg's angle from
            the ground behind the foot: hip − foot = L (−cos ψ, sin ψ); ψ grows over a forward
            stance) and ψ̇ [rad/time] that ``dissipation`` and ``forces`` use (None: unused).
        dissipation: a Rayleigh dissipation D(L̇, p) ≥ 0 [mass length²/time³]: the axial force
            −∂D/∂L̇ (a damper c beside the spring: ½ c L̇²); default 0.
        forces: (Q_L, Q_ψ) or (): the axial actuator force [mass length/time²] (positive
            pushing) and the hip torque [mass length²/time²] (positive turning the leg forward,
            ψ growing, against the body: its power is Q_ψ (ψ̇ + pitch rate)), functions of L,
            L̇, ψ, ψ̇, the parameters and ``time``.
        time: the symbol of the time since this leg's touchdown that ``forces`` may use (a
            clock-driven torque or thrust), or None. The hybrid state then has the leg's clock
            t_<leg> (rate 1, reset to 0 at its touchdown), and its VLO section has it as a
            coordinate.

    A leg with a dissipation or generalized forces does work on the body (module docstring);
    it lands at rest length (its spring unloaded) and lifts off where the ground stops pushing.
    """

    name: str
    description: str
    length: sp.Symbol
    force: sp.Expr
    rest_length: sp.Expr
    angle_of_attack: sp.Expr
    frame: str = "world"
    hip_offset: sp.Expr = sp.Integer(0)
    rate: sp.Symbol | None = None
    angle: sp.Symbol | None = None
    angle_rate: sp.Symbol | None = None
    dissipation: sp.Expr = sp.Integer(0)
    forces: tuple[sp.Expr, ...] = ()
    time: sp.Symbol | None = None

    @property
    def clock(self) -> sp.Symbol | None:
        """The state symbol t_<leg> of the leg's clock (None without ``time``)."""
        return None if self.time is None else sp.Symbol(f"t_{self.name}")

    @property
    def conservative(self) -> bool:
        """No dissipation and no generalized force: the leg is a spring only."""
        return sp.sympify(self.dissipation) == 0 and all(sp.sympify(f) == 0 for f in self.forces)

    @property
    def leg_symbols(self) -> dict[str, sp.Symbol]:
        """The declared symbols of the leg's polar state, by role (``L``, ``L_dot``, ``psi``, ``psi_dot``)."""
        out = {"L": self.length, "L_dot": self.rate, "psi": self.angle, "psi_dot": self.angle_rate, "t": self.time}
        return {k: v for k, v in out.items() if v is not None}


@dataclass(frozen=True)
class Section:
    """A Poincaré section declared by the model.

    Attributes:
        name: identifier (``"vlo"``).
        kind: ``"vlo"`` (vertical leg orientation: the center of mass above the stance foot of
            one of ``legs`` in its single support, crossed moving forward) or ``"apex"`` (ż = 0,
            descending, in flight).
        description: one line.
        coordinates: the free coordinates of the section state (body coordinate and rate
            symbols), in order; with the energy they determine the state.
        energy_fixes: the rate symbol the energy fixes (its positive root).
        legs: for ``"vlo"``, the names of the legs whose VLO it is (default every leg).
        symmetric: the legs of ``legs`` are identical, so the section map may return at any of
            them (a step); else it returns at the same leg (a stride).
        crossings: the section map returns at this crossing (a bounding stride has two flights,
            each with its apex: 2).
    """

    name: str
    kind: str
    description: str
    coordinates: tuple[sp.Symbol, ...]
    energy_fixes: sp.Symbol
    legs: tuple[str, ...] = ()
    symmetric: bool = True
    crossings: int = 1


@dataclass(frozen=True)
class LeggedModel:
    """Declaration of a planar body on several massless legs (module docstring).

    Attributes:
        name: module name of the generated file (``generated/<name>.py``).
        doc: the model's docstring for the generated module (with an ASCII sketch).
        body: the body (:class:`Body`).
        legs: the legs, in foot order of the state.
        params: model parameters p, in the order of the generated ``p`` vector.
        sections: the declared Poincaré sections.
        landing_angles: the parameters that are angles of attack, which the tools set from a
            landing angle β (``--beta``).
        label: display name; default the name.
        length_scale, relations, groups, figure_stiffness, figure_stiffness_tex: as in
            :class:`derive.model.Model`.
    """

    name: str
    doc: str
    body: Body
    legs: tuple[SpringLeg, ...]
    params: tuple[Quantity, ...]
    sections: tuple[Section, ...]
    landing_angles: tuple[sp.Symbol, ...] = ()
    label: str = ""
    length_scale: sp.Expr = sp.Integer(1)
    relations: tuple[Relation, ...] = ()
    groups: tuple[Group, ...] = ()
    figure_stiffness: str | None = None
    figure_stiffness_tex: str = ""
    # the one-leg metadata a legged model does not have (derive.codegen.metadata_lines reads them)
    hip: None = None
    robot: None = None

    def __post_init__(self):
        b = self.body
        nq = len(b.coordinates)
        if nq not in (2, 3) or len(b.rates) != nq:
            raise ValueError(f"model {self.name}: the body has (x, z) or (x, z, pitch) coordinates and as many rates")
        if b.rigid and b.inertia is None:
            raise ValueError(f"model {self.name}: a rigid body (x, z, pitch) needs its pitch inertia")
        if not self.legs:
            raise ValueError(f"model {self.name}: declare at least one leg")
        lnames = [leg.name for leg in self.legs]
        if len(set(lnames)) != len(lnames) or not all(n.isidentifier() for n in lnames):
            raise ValueError(f"model {self.name}: leg names must be unique identifiers, got {lnames}")
        names = [q.name for q in b.coordinates + b.rates + self.params] + [f"foot_{leg.name}" for leg in self.legs] \
            + [leg.clock.name for leg in self.legs if leg.clock is not None]
        if len(set(names)) != len(names):
            raise ValueError(f"model {self.name}: duplicate symbol names {names}")
        psyms = set(self.p)
        state_syms = set(b.q) | set(b.qd) | set(self.feet)
        for q in self.params:
            q.effective_bound  # noqa: B018 - validates the bound
        if WORK.name in names:
            raise ValueError(f"model {self.name}: the symbol name {WORK.name} is the work of a non-conservative model")
        for leg in self.legs:
            if leg.frame not in FRAMES:
                raise ValueError(f"model {self.name}: leg {leg.name}: frame must be one of {FRAMES}, got {leg.frame!r}")
            if not sp.sympify(leg.force).free_symbols <= psyms | {leg.length}:
                raise ValueError(f"model {self.name}: leg {leg.name}: the force law may use its length "
                                 f"{leg.length} and the parameters only")
            for what in ("rest_length", "angle_of_attack", "hip_offset"):
                if not sp.sympify(getattr(leg, what)).free_symbols <= psyms:
                    raise ValueError(f"model {self.name}: leg {leg.name}: {what} must be an expression of the "
                                     "parameters")
            own = set(leg.leg_symbols.values())
            if len(own) != len(leg.leg_symbols) or own & (psyms | state_syms):
                raise ValueError(f"model {self.name}: leg {leg.name}: its length, rate and angle symbols must be "
                                 "distinct and differ from the body's and the parameters'")
            if leg.forces and len(leg.forces) != 2:
                raise ValueError(f"model {self.name}: leg {leg.name}: forces is (axial force, hip torque), got "
                                 f"{len(leg.forces)} entries")
            if leg.time is not None and leg.conservative:
                raise ValueError(f"model {self.name}: leg {leg.name}: a clock (time) drives its forces; declare them")
            for what, e in (("dissipation", leg.dissipation), *(("forces", f) for f in leg.forces)):
                if what == "dissipation" and leg.time is not None and leg.time in sp.sympify(e).free_symbols:
                    raise ValueError(f"model {self.name}: leg {leg.name}: the dissipation may not use the time")
                if not sp.sympify(e).free_symbols <= psyms | own:
                    raise ValueError(f"model {self.name}: leg {leg.name}: {what} may use the leg's declared length, "
                                     "rate, angle and angle rate and the parameters only")
            if sp.simplify(sp.sympify(leg.force).subs(leg.length, leg.rest_length)) != 0:
                raise ValueError(f"model {self.name}: leg {leg.name}: the force must vanish at the rest length "
                                 "(the leg lands unloaded)")
        state = set(b.q) | set(b.qd)
        snames = [s.name for s in self.sections]
        if len(set(snames)) != len(snames):
            raise ValueError(f"model {self.name}: section names must be unique, got {snames}")
        for s in self.sections:
            if s.kind not in SECTION_KINDS:
                raise ValueError(f"model {self.name}: section {s.name}: kind must be one of {SECTION_KINDS}")
            if not set(s.coordinates) | {s.energy_fixes} <= state or s.energy_fixes not in set(b.qd):
                raise ValueError(f"model {self.name}: section {s.name}: its coordinates are body coordinates or "
                                 "rates, and the energy fixes a rate")
            unknown = set(s.legs) - set(lnames)
            if unknown:
                raise ValueError(f"model {self.name}: section {s.name} names unknown legs {sorted(unknown)}")
            if int(s.crossings) != s.crossings or s.crossings < 1:
                raise ValueError(f"model {self.name}: section {s.name}: crossings must be a positive whole number")
            free = state - set(s.coordinates) - {s.energy_fixes} - set(_section_fixed(b, s))
            if free:
                raise ValueError(f"model {self.name}: section {s.name} leaves {sorted(map(str, free))} undetermined")
        if not set(self.landing_angles) <= psyms:
            raise ValueError(f"model {self.name}: landing_angles must be parameters")
        for g in self.groups:
            if not g.expr.free_symbols <= psyms or (g.sets is not None and g.sets not in psyms):
                raise ValueError(f"model {self.name}: group {g.name} uses symbols that are not parameters")

    @property
    def p(self) -> sp.Matrix:
        return sp.Matrix([c.symbol for c in self.params])

    @property
    def conservative(self) -> bool:
        """Every leg a spring only: the energy is conserved (else the state carries the work W)."""
        return all(leg.conservative for leg in self.legs)

    @property
    def feet(self) -> tuple[sp.Symbol, ...]:
        return tuple(sp.Symbol(f"foot_{leg.name}") for leg in self.legs)

    @property
    def states(self) -> tuple[Quantity, ...]:
        """The hybrid state's entries: (q, q̇, foot_1 … foot_n, the clocks of the clock-driven legs, W
        of a non-conservative model)."""
        b = self.body
        out = b.coordinates + b.rates + tuple(
            Quantity(f, f"ground x of the {leg.name} foot (in its stance)", "length")
            for f, leg in zip(self.feet, self.legs))
        out += tuple(Quantity(leg.clock, f"time since the {leg.name} leg's touchdown (its clock)", "time")
                     for leg in self.legs if leg.clock is not None)
        if not self.conservative:
            out += (Quantity(WORK, "work of the legs' dampers, actuators and hip torques since the start",
                             "mass length^2/time^2"),)
        return out

    @property
    def mass(self) -> sp.Expr:
        return self.body.mass

    @property
    def gravity(self) -> sp.Expr:
        return self.body.gravity

    def modes(self) -> tuple[tuple[SpringLeg, ...], ...]:
        """Every contact mode (the legs in stance), flight first, then by the number of legs."""
        return tuple(c for n in range(len(self.legs) + 1) for c in itertools.combinations(self.legs, n))


def mode_name(legs) -> str:
    """A contact mode's name: ``flight``, or its stance legs joined by ``_`` (``left_right``)."""
    return "_".join(leg.name for leg in legs) or "flight"


def _section_fixed(body: Body, section: Section) -> dict:
    """The state entries a section's kind fixes: the center of mass at x = 0 (above the stance
    foot at VLO, the frame's origin at the apex), and ż = 0 at the apex."""
    q, qd = body.q, body.qd
    fixed = {q[0]: sp.Integer(0)}
    if section.kind == "apex":
        fixed[qd[1]] = sp.Integer(0)
    return fixed


def section_coordinates(model: LeggedModel, section: Section, leg: SpringLeg | None = None) -> tuple[sp.Symbol, ...]:
    """The free coordinates of a section's state (of its instance at ``leg``'s VLO): the declared
    ones; for a non-conservative model (the energy changes from step to step) the rate the energy
    fixes in a conservative one; at the VLO of a clock-driven leg, its clock."""
    if model.conservative:
        return tuple(section.coordinates)
    clock = (leg.clock,) if leg is not None and leg.clock is not None else ()
    return tuple(section.coordinates) + (section.energy_fixes,) + clock


def section_instances(model: LeggedModel) -> tuple[tuple[Section, SpringLeg | None], ...]:
    """(section, leg) per generated section: one per leg for a VLO, one (leg None) for an apex."""
    out: list[tuple[Section, SpringLeg | None]] = []
    for s in model.sections:
        if s.kind == "vlo":
            out += [(s, leg) for leg in model.legs if not s.legs or leg.name in s.legs]
        else:
            out.append((s, None))
    return tuple(out)


def instance_name(section: Section, leg: SpringLeg | None) -> str:
    return section.name if leg is None else f"{section.name}_{leg.name}"


@dataclass(frozen=True)
class LegKinematics:
    """One leg's derived quantities (sympy) in the hybrid state.

    ``force`` is the spring's axial force; ``nc_force`` the axial force beyond it (damper and
    actuator) and ``torque`` the hip torque, both 0 for a spring leg; ``total`` = force +
    nc_force; ``grf`` the ground force on the foot, total along the leg plus torque/L across it;
    ``power`` the power of the forces beyond the spring while the leg is in stance."""

    hip: sp.Matrix
    length: sp.Expr
    force: sp.Expr
    potential: sp.Expr
    grf: sp.Matrix
    world_angle: sp.Expr
    foot_height: sp.Expr
    foot_landing: sp.Expr
    angle: sp.Expr = sp.Integer(0)
    nc_force: sp.Expr = sp.Integer(0)
    torque: sp.Expr = sp.Integer(0)
    power: sp.Expr = sp.Integer(0)

    @property
    def total(self) -> sp.Expr:
        return self.force + self.nc_force


def leg_kinematics(model: LeggedModel, leg: SpringLeg, foot: sp.Symbol) -> LegKinematics:
    """Hip position, length, forces, potential and ground force of ``leg`` with its foot at
    (foot, 0); the foot height and ground x when held at its angle of attack."""
    b = model.body
    q, qd = b.q, b.qd
    th = b.pitch
    d = sp.sympify(leg.hip_offset)
    hip = sp.Matrix([q[0] + d * sp.cos(th), q[1] + d * sp.sin(th)])
    rel = hip - sp.Matrix([foot, 0])
    L = sp.sqrt(rel[0] ** 2 + rel[1] ** 2)
    s = sp.Dummy("s")
    F_of = sp.sympify(leg.force)
    potential = -sp.integrate(F_of.subs(leg.length, s), (s, leg.rest_length, leg.length))
    potential = sp.factor(sp.expand(potential)).subs(leg.length, L)
    F = F_of.subs(leg.length, L)
    a = leg.angle_of_attack - th if leg.frame == "body" else sp.sympify(leg.angle_of_attack)
    l0 = leg.rest_length
    if leg.conservative:
        grf = F * rel / L
        return LegKinematics(hip, L, F, potential, grf, a, hip[1] - l0 * sp.sin(a), hip[0] + l0 * sp.cos(a))
    # the leg's polar state (L, ψ) and its rates in the body's: hip − foot = L (−cos ψ, sin ψ)
    psi = sp.atan2(rel[1], -rel[0])
    L_dot, psi_dot = _rate(L, q, qd), _rate(psi, q, qd)
    polar = {leg.length: L, leg.rate: L_dot, leg.angle: psi, leg.angle_rate: psi_dot, leg.time: leg.clock}
    polar = {k: v for k, v in polar.items() if k is not None}
    Q = [sp.sympify(f) for f in leg.forces] if leg.forces else [sp.Integer(0), sp.Integer(0)]
    D = sp.sympify(leg.dissipation)
    damper = -sp.diff(D, leg.rate) if leg.rate is not None else sp.Integer(0)
    nc = (damper + Q[0]).subs(polar, simultaneous=True)
    tau = Q[1].subs(polar, simultaneous=True)
    # ground force on the foot: the axial force along foot → hip, the torque's over L across it
    # (along ∂(hip − foot)/∂ψ / L = (sin ψ, cos ψ): forward and, ahead of the foot, up)
    e_psi = sp.Matrix([rel[1], -rel[0]]) / L
    grf = (F + nc) * rel / L + tau / L * e_psi
    power = nc * L_dot + tau * (psi_dot + _rate(th, q, qd))
    return LegKinematics(hip, L, F, potential, grf, a, hip[1] - l0 * sp.sin(a), hip[0] + l0 * sp.cos(a),
                         psi, nc, tau, power)


def _liftoff_components(k: LegKinematics, mg: sp.Expr) -> list[sp.Expr]:
    """A non-conservative leg's lift-off guard components: −F/(m g) (its axial force) and
    −f_z/(m g) (its vertical ground force), each negative while the ground pushes."""
    return [-k.total / mg, -k.grf[1] / mg]


def _liftoff_rates(model: LeggedModel, legs, kin, q, qd, qdd, name: str, X) -> Function:
    """The rates in a mode of its stance legs' lift-off guard components (they depend on q̇
    through a damper, so their rates on the mode's q̇)."""
    mg = model.body.mass * model.body.gravity
    comps = [c for leg in legs for c in _liftoff_components(kin[leg.name], mg)]
    rates = [(sp.Matrix([c]).jacobian(q) * qd + sp.Matrix([c]).jacobian(qd) * qdd)[0, 0] for c in comps]
    clocks = [leg.clock for leg in model.legs if leg.clock is not None]
    rates = [r + sum((sp.diff(c, t) for t in clocks), sp.Integer(0)) for r, c in zip(rates, comps)]  # t' = 1
    return Function(f"liftoff_rates_{name}", f"the lift-off guard components of the stance legs in {name} "
                    "(per leg in foot order: the axial force's, the vertical ground force's) and their rates in "
                    "this mode", X, (("guards", _col(comps)), ("rates", _col(rates))))


def _col(exprs) -> sp.Matrix:
    return sp.Matrix(len(exprs), 1, list(exprs))


def _rate(expr, q, qd) -> sp.Expr:
    """d/dt of an expression of q (and the parameters)."""
    return (sp.Matrix([expr]).jacobian(q) * qd)[0, 0]


def energy_fixed_rate(T: sp.Expr, rate: sp.Symbol, budget: sp.Expr) -> sp.Expr:
    """The positive root r of T(r) = budget, T quadratic in r (a r² + b r + c)."""
    poly = sp.Poly(sp.expand(T), rate)
    if poly.degree() != 2:
        raise ValueError(f"the kinetic energy is not quadratic in {rate}")
    a, b, c = (poly.coeff_monomial(rate**k) for k in (2, 1, 0))
    return sp.simplify((-b + sp.sqrt(b**2 - 4 * a * (c - budget))) / (2 * a))


def derive_legged(model: LeggedModel) -> tuple[Function, ...]:
    """Every generated function of a legged model (see the module docstring)."""
    b = model.body
    q, qd = b.q, b.qd
    nq = len(q)
    feet = model.feet
    xs = tuple(s.symbol for s in model.states)
    ps = tuple(model.p)
    X = (("x", xs), ("p", ps))
    f = Function
    ell = sp.sympify(model.length_scale)
    mg = b.mass * b.gravity
    kin = {leg.name: leg_kinematics(model, leg, foot) for leg, foot in zip(model.legs, feet)}
    T = b.kinetic_energy()
    Vg = b.potential_energy()
    M = sp.Matrix(nq, nq, lambda i, j: sp.diff(T, qd[i], qd[j]))
    out: list[Function] = []
    for legs in model.modes():
        name = mode_name(legs)
        V = Vg + sum((kin[leg.name].potential for leg in legs), sp.Integer(0))
        # M q̈ = -dV/dq (T = ½ q̇ᵀ M q̇ with a constant M: no velocity terms), a leg's -dV_leg/dq
        # written as F(L) dL/dq (V_leg' = -F), which keeps F's own form
        Q = -sp.Matrix([sp.diff(Vg, s) for s in q])
        for leg in legs:
            Q += kin[leg.name].force * sp.Matrix([kin[leg.name].length]).jacobian(q).T
            if not leg.conservative:  # the damper and actuator along the leg, the hip torque on ψ + pitch
                k = kin[leg.name]
                Q += k.nc_force * sp.Matrix([k.length]).jacobian(q).T
                Q += k.torque * sp.Matrix([k.angle + b.pitch]).jacobian(q).T
        qdd = M.LUsolve(Q)
        xdot = sp.Matrix.vstack(qd, qdd, sp.zeros(len(feet), 1))
        n_clocks = sum(leg.clock is not None for leg in model.legs)
        if n_clocks:  # every clock runs (a swing leg's is reset at its touchdown)
            xdot = sp.Matrix.vstack(xdot, sp.ones(n_clocks, 1))
        stance = ", ".join(leg.name for leg in legs) or "no leg"
        power = sum((kin[leg.name].power for leg in legs), sp.Integer(0))
        if not model.conservative:
            xdot = sp.Matrix.vstack(xdot, sp.Matrix([power]))
        out.append(f(f"ode_{name}", f"x' = f(x, p) with {stance} in stance (the feet do not move"
                     + ("; the work W' = P)" if not model.conservative else ")"), X, (("xdot", xdot),)))
        out.append(f(f"energy_{name}", f"energy E = T + V with {stance} in stance (gravity and leg springs)", X,
                     (("E", sp.Matrix([T + V])), ("T", sp.Matrix([T])), ("V", sp.Matrix([V])))))
        if not model.conservative:
            out.append(f(f"power_{name}", f"power P of the forces beyond the springs with {stance} in stance "
                         "(dampers, actuators, hip torques): dE/dt = P", X, (("P", sp.Matrix([power])),)))
            if legs:
                out.append(_liftoff_rates(model, legs, kin, q, qd, qdd, name, X))
    for leg in model.legs:
        k = kin[leg.name]
        out.append(f(f"leg_{leg.name}", f"the {leg.name} leg in stance: its length, axial force (positive "
                     "pushing), the ground force on it (fx, fz) and its hip's position (x, z)", X,
                     (("length", sp.Matrix([k.length])), ("force", sp.Matrix([k.total])), ("grf", k.grf),
                      ("hip", k.hip))))
        if model.conservative:
            g_lo = -k.force / mg
            out.append(f(f"liftoff_{leg.name}", f"lift-off guard of the {leg.name} leg, -F/(m g): negative while "
                         "it pushes, zero at lift-off; and its rate", X,
                         (("guard", sp.Matrix([g_lo])), ("rate", sp.Matrix([_rate(g_lo, q, qd)])))))
        else:  # the first zero of the axial force or of the vertical ground force (derive/mechanics.py's rule)
            comps = _liftoff_components(k, mg)
            out.append(f(f"liftoff_{leg.name}", f"lift-off guard of the {leg.name} leg: the larger of -F/(m g) (F its "
                         "axial force: spring, damper and actuator) and -f_z/(m g) (its vertical ground force); "
                         "negative while the ground pushes, zero at lift-off; and the two components (their rates "
                         "depend on the mode: liftoff_rates_<mode>)", X,
                         (("guard", sp.Matrix([sp.Max(*comps, evaluate=False)])), ("guards", sp.Matrix(comps)))))
        g_td = -k.foot_height / ell
        out.append(f(f"touchdown_{leg.name}", f"touchdown guard of the {leg.name} leg held at its angle of attack: "
                     "minus its foot height over the length scale (zero at touchdown, rising); its rate; and "
                     "the ground x where the foot lands", X,
                     (("guard", sp.Matrix([g_td])), ("rate", sp.Matrix([_rate(g_td, q, qd)])),
                      ("foot", sp.Matrix([k.foot_landing])))))
    out.append(f("fall", "the body's height over the length scale: positive while it is off the ground", X,
                 (("guard", sp.Matrix([q[1] / ell])),)))
    for section, sleg in section_instances(model):
        iname = instance_name(section, sleg)
        if sleg is None:  # apex: zd falls through zero
            g_s = -qd[1] / sp.sqrt(b.gravity * ell)
            legs_in: tuple[SpringLeg, ...] = ()
        else:  # VLO: the center of mass passes over the foot, moving forward
            g_s = (q[0] - feet[model.legs.index(sleg)]) / ell
            legs_in = (sleg,)
        out.append(f(f"section_{iname}", f"section guard of {iname} (zero on the section, rising through it) "
                     "and its rate", X, (("guard", sp.Matrix([g_s])), ("rate", sp.Matrix([_rate(g_s, q, qd)])))))
        # the state on the section from its free coordinates and the energy
        fixed = _section_fixed(b, section)
        if sleg is not None:
            fixed[feet[model.legs.index(sleg)]] = sp.Integer(0)
        coords = section_coordinates(model, section, sleg)
        s_syms = tuple(sp.Symbol(f"s_{c.name}") for c in coords)
        E = sp.Symbol("E")
        sub = {**fixed, **dict(zip(coords, s_syms))}
        if model.conservative:
            V = (Vg + sum((kin[lg.name].potential for lg in legs_in), sp.Integer(0))).subs(sub)
            r = energy_fixed_rate(T.subs(sub), section.energy_fixes, E - V)
            sub[section.energy_fixes] = r
            how = f"and the energy E ({section.energy_fixes.name} > 0 from E; the other feet 0)"
        else:
            how = "(the state is free: E is not used; the other feet and the work 0)"
        x_s = _col([sub.get(s, sp.Integer(0)) for s in xs])
        out.append(f(f"section_{iname}_state", f"the hybrid state on {iname} from its coordinates s "
                     f"({', '.join(c.name for c in coords)}) {how}",
                     (("s", s_syms), ("E", (E,)), ("p", ps)), (("x", x_s),)))
        out.append(f(f"section_{iname}_coords", f"the coordinates s of {iname} of a hybrid state", X,
                     (("s", _col(coords)),)))
    out += _metadata_functions(model)
    return tuple(out)


def _metadata_functions(model: LeggedModel) -> list[Function]:
    ps = tuple(model.p)
    P = (("p", ps),)
    f = Function
    out = [
        f("scales", "mass, gravity and length scale of the dimensionless analysis", P,
          (("mass", sp.Matrix([model.mass])), ("gravity", sp.Matrix([model.gravity])),
           ("length", sp.Matrix([sp.sympify(model.length_scale)])))),
        f("relations", "parameter relations, each positive when it holds", P,
          (("c", _col([r.expr for r in model.relations])),)),
        f("groups", "derived groups of the parameters (GROUPS)", P, (("g", _col([g.expr for g in model.groups])),)),
    ]
    value = sp.Symbol("value")
    for g in model.groups:
        if g.sets is not None:
            sols = sp.solve(sp.Eq(g.expr, value), g.sets)
            if len(sols) != 1:
                raise ValueError(f"model {model.name}: group {g.name} = value does not determine {g.sets} uniquely")
            out.append(f(f"solve_{g.name}", f"the parameter {g.sets} that gives {g.name} = value",
                         (("value", (value,)),) + P, ((g.sets.name, sp.Matrix([sols[0]])),)))
    return out


def module_source(model: LeggedModel, source: Path, root: Path) -> str:
    """The text of ``generated/<name>.py`` for a legged model."""
    functions = derive_legged(model)
    states = model.states
    modes = tuple((mode_name(legs), tuple(leg.name for leg in legs)) for legs in model.modes())
    legs = tuple((leg.name, leg.description, leg.frame) for leg in model.legs)
    sections = tuple((instance_name(s, leg), s.name, s.kind, () if leg is None else (leg.name,),
                      tuple(c.name for c in section_coordinates(model, s, leg)), s.energy_fixes.name, s.symmetric,
                      s.description,
                      int(s.crossings))
                     for s, leg in section_instances(model))
    doc = (
        f"{model.doc.strip()}\n\n"
        f"Hybrid state vector x (STATE_NAMES):\n{_table(states)}\n\n"
        f"Parameter vector p (PARAM_NAMES):\n{_table(model.params)}\n\n"
        "Contact modes (MODES): " + ", ".join(f"{n} ({', '.join(ls) or 'no leg'})" for n, ls in modes) + "\n\n"
        "Sections (SECTIONS):\n" + "\n".join(f"    {s[0]:<12s} {s[7]}" for s in sections) + "\n\n"
        f"Functions (casadi.Function, named inputs and outputs):\n{_signatures(functions)}\n"
    )
    head = [
        *_banner(source, root),
        f'r"""{doc}"""',
        "import casadi as ca",
        "",
        f'NAME = "{model.name}"',
        "#: a body on several legs (derive/legs.py); not a one-leg stance model",
        "KIND = 'legged'",
        f"STATE_NAMES = {tuple(q.name for q in states)!r}",
        f"STATE_UNITS = {tuple(q.unit for q in states)!r}",
        "#: body coordinates: x = (q, q̇, one foot x per leg)",
        f"NQ = {len(model.body.coordinates)}",
        f"PARAM_NAMES = {tuple(q.name for q in model.params)!r}",
        f"PARAM_UNITS = {tuple(q.unit for q in model.params)!r}",
        "#: (name, description, frame of the angle of attack) per leg, in foot order",
        f"LEGS = {legs!r}",
        "#: (name, legs in stance) per contact mode; ode_<name>, energy_<name>",
        f"MODES = {modes!r}",
        "#: (name, section, kind, its stance legs, coordinate names, rate fixed by the energy, symmetric, "
        "description, the crossing its map returns at)",
        f"SECTIONS = {sections!r}",
        "#: the parameters that are angles of attack (set from a landing angle)",
        f"LANDING_ANGLES = {tuple(s.name for s in model.landing_angles)!r}",
        f"FUNCTIONS = {tuple(fn.name for fn in functions)!r}",
        *metadata_lines(model),
    ]
    if not model.conservative:  # (a conservative model's file has no such line: CONSERVATIVE defaults to True)
        head[head.index("KIND = 'legged'") + 1:head.index("KIND = 'legged'") + 1] = [
            "#: forces beyond the springs: the state ends with their work W, E(t) - E(0) = W(t); sections are free",
            "CONSERVATIVE = False"]
    clocks = tuple((leg.name, [q.name for q in states].index(leg.clock.name)) for leg in model.legs
                   if leg.clock is not None)
    if clocks:
        head[head.index("CONSERVATIVE = False") + 1:head.index("CONSERVATIVE = False") + 1] = [
            "#: (leg, state index) of each clock-driven leg's clock: the time since its touchdown (reset there)",
            f"CLOCKS = {clocks!r}"]
    return _module(head, functions)


def package_line(names) -> str:
    """The line of ``generated/__init__.py`` that lists the legged models."""
    return f"LEGGED_MODELS = {tuple(names)!r}\n"
