"""The declaration of a planar stance model: what a file in ``derive/models/`` provides.

A model file declares the physics of its stance phase in sympy — the generalized coordinates,
the parameters with units, the mass kinematics, the kinetic and potential energy, the touchdown
geometry and the guards — and, optionally, everything a tool needs to treat the model without
knowing its name: parameter bounds and dimensionless defaults, the length scale, named derived
groups (some of which can set a parameter, such as the stiffness on the paper's figure axes),
relations between parameters, the hip angle of the template-to-anchor map and the mapping from
a physical robot. A declaration may add forces beyond its springs: a Rayleigh dissipation
function D(q, q̇, p) and generalized forces Q(q, q̇, t, p), t the time since touchdown
(docs/models.md, "Forces beyond springs"). Everything else (equations of motion, Jacobians, touchdown state, ground
force, the inverse of each settable group) is derived from it by ``derive/mechanics.py``.

Only the fields of the first block of :class:`Model` are required; a file written with those
alone derives and runs every tool that does not need the optional metadata (docs/models.md).
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

#: parameter bounds a declaration may state
BOUNDS = ("positive", "nonnegative")


@dataclass(frozen=True)
class Quantity:
    """A named symbol with a description and a unit.

    Units are written in the generic dimensions ``mass``, ``length``, ``time`` and ``rad``
    (``"mass length^2/time^2/rad"``); SI outputs replace them by kg, m and s.

    Attributes:
        bound: ``"positive"``, ``"nonnegative"`` or None. None takes the bound from the sympy
            symbol's assumptions (``positive=True`` → ``"positive"``).
        default: the dimensionless default value (m = g = 1, length scale 1), or None when the
            parameter must be given (it is then set by a group, e.g. the figure stiffness).
    """

    symbol: sp.Symbol
    description: str
    unit: str
    bound: str | None = None
    default: float | None = None

    @property
    def name(self) -> str:
        return self.symbol.name

    @property
    def effective_bound(self) -> str | None:
        if self.bound is not None:
            if self.bound not in BOUNDS:
                raise ValueError(f"parameter {self.name}: bound must be one of {BOUNDS}, got {self.bound!r}")
            return self.bound
        if self.symbol.is_positive:
            return "positive"
        if self.symbol.is_nonnegative:
            return "nonnegative"
        return None


@dataclass(frozen=True)
class Guard:
    """A dimensionless guard expression with its meaning."""

    expr: sp.Expr
    description: str


@dataclass(frozen=True)
class Relation:
    """A condition on the parameters: ``expr > 0`` must hold, e.g. ``2*r - l`` for "l < 2r"."""

    expr: sp.Expr
    description: str


@dataclass(frozen=True)
class Group:
    """A named derived group of the parameters (φ0, k̃_t, k10%, …).

    Attributes:
        name: identifier (``"k10_tilde"``), also the key in outputs and of ``--set``.
        expr: the group as a sympy expression of the parameters.
        unit: its unit in the generic dimensions (``"1"`` when dimensionless).
        description: one line.
        sets: the parameter this group determines when it is given (``derive`` solves
            ``expr = value`` for it symbolically), or None for a group that is only reported.
    """

    name: str
    expr: sp.Expr
    unit: str
    description: str
    sets: sp.Symbol | None = None


@dataclass(frozen=True)
class HipMap:
    """The template-to-anchor map: the hip angle of an RHex-style leg (a bar from the hip to a
    spring point on a rim) as a function of the template's stance state.

    Attributes:
        angle: hip angle q [rad] as a function of the coordinates, the landing angle and the
            robot's quantities (:class:`RobotMap` symbols); q̇ and q̈ are derived from it.
        anchor_landing_angle: the anchor leg's landing angle of the same touchdown geometry,
            as a function of the template's landing angle (and robot symbols) [rad].
        description: one line for files and ``rslip models``.
    """

    angle: sp.Expr
    anchor_landing_angle: sp.Expr
    description: str


@dataclass(frozen=True)
class RobotMap:
    """How a physical robot's quantities become the model's parameters (SI units).

    Attributes:
        fields: the robot quantities used, each a :class:`Quantity` whose symbol name is the
            robot's field name (``mass``, ``radius``, ``bar``, ``k_t``, ``g``) and unit SI.
        params: one expression of the robot symbols per model parameter, in parameter order.
    """

    fields: tuple[Quantity, ...]
    params: tuple[sp.Expr, ...]


@dataclass(frozen=True)
class Model:
    """Declaration of one planar point-mass stance model.

    Frames: x forward, z up, ground at z = 0. ``mass_position`` and ``contact_x`` are measured in
    one ground frame that is fixed during a stance (its origin may differ from the touchdown
    contact point by a constant).

    Required attributes:
        name: module name of the generated file (``generated/<name>.py``).
        doc: the model's docstring for the generated module (with an ASCII sketch).
        coordinates: generalized coordinates q (length 2).
        rates: their time derivatives q̇ (length 2), same order.
        params: model parameters p, in the order of the generated ``p`` vector.
        mass, gravity: the expressions (usually parameter symbols) of m and g.
        mass_position: (x, z) of the point mass as functions of q and p.
        contact_x: ground x of the contact point, same frame as ``mass_position``.
        kinetic_energy, potential_energy: T(q, q̇, p) and V(q, p) (gravity included in V).
        landing_angle: the symbol β used by ``touchdown_coordinates``.
        touchdown_coordinates: q at touchdown as functions of β and p (spring at rest).
        liftoff_guard: zero at lift-off, negative while the spring is compressed.
        leg_guards: dimensionless quantities that are positive while the leg can carry load and
            reach zero in a singular or collapsed leg configuration.

    Optional attributes:
        label: display name (``"R-SLIP"``); default the name.
        length_scale: the length unit of the dimensionless analysis (2r, l0) as an expression
            of the parameters; default 1.
        relations: conditions ``expr > 0`` on the parameters beyond their bounds.
        groups: named derived groups; those with ``sets`` can be given instead of a parameter.
        figure_stiffness: name of the settable group on the paper's figure axes (``--k``).
        figure_stiffness_tex: its axis label (matplotlib TeX).
        hip: the template-to-anchor hip map, or None.
        robot: the mapping from a physical robot, or None.
        dissipation: a Rayleigh dissipation function D(q, q̇, p) ≥ 0 [mass length²/time³]: the
            force −∂D/∂q̇ enters the Euler–Lagrange equations (a viscous damper c on a rate ω is
            ½ c ω²); default 0.
        forces: generalized forces Q(q, q̇, t, p), one per coordinate in coordinate order
            (a hip torque τ on an angle q_i is τ at place i), or () for none.
        time: the symbol t of ``forces``, the time since touchdown; None when they do not use it.

    A model with a dissipation function or generalized forces is non-conservative: its stance
    state gains two entries after (q, q̇), the time since touchdown and the work W done since
    touchdown by the non-conservative forces (W' = (Q − ∂D/∂q̇)·q̇), so the accurate stride can
    balance E(lift-off) − E(touchdown) = W. Its lift-off guard may use the rates q̇ (a damped
    leg lifts off where the spring and damper force together vanishes).
    """

    name: str
    doc: str
    coordinates: tuple[Quantity, ...]
    rates: tuple[Quantity, ...]
    params: tuple[Quantity, ...]
    mass: sp.Expr
    gravity: sp.Expr
    mass_position: tuple[sp.Expr, sp.Expr]
    contact_x: sp.Expr
    kinetic_energy: sp.Expr
    potential_energy: sp.Expr
    landing_angle: sp.Symbol
    touchdown_coordinates: tuple[sp.Expr, ...]
    liftoff_guard: sp.Expr
    leg_guards: tuple[Guard, ...]
    label: str = ""
    length_scale: sp.Expr = sp.Integer(1)
    relations: tuple[Relation, ...] = ()
    groups: tuple[Group, ...] = ()
    figure_stiffness: str | None = None
    figure_stiffness_tex: str = ""
    hip: HipMap | None = None
    robot: RobotMap | None = None
    dissipation: sp.Expr = sp.Integer(0)
    forces: tuple[sp.Expr, ...] = ()
    time: sp.Symbol | None = None

    def __post_init__(self):
        n = len(self.coordinates)
        if len(self.rates) != n or len(self.touchdown_coordinates) != n:
            raise ValueError(f"model {self.name}: coordinates, rates and touchdown_coordinates differ in length")
        if n != 2:
            raise ValueError(f"model {self.name}: the touchdown map of eq. (13) needs exactly 2 coordinates, got {n}")
        names = [q.name for q in self.coordinates + self.rates + self.params]
        if len(set(names)) != len(names):
            raise ValueError(f"model {self.name}: duplicate symbol names {names}")
        for q in self.params:
            q.effective_bound  # noqa: B018 - validates the bound
        psyms = set(self.p)
        gnames = [g.name for g in self.groups]
        if len(set(gnames)) != len(gnames) or set(gnames) & set(names):
            raise ValueError(f"model {self.name}: group names must be unique and differ from symbol names")
        for g in self.groups:
            if not g.name.isidentifier():
                raise ValueError(f"model {self.name}: group name {g.name!r} is not an identifier")
            if not g.expr.free_symbols <= psyms:
                raise ValueError(f"model {self.name}: group {g.name} uses symbols that are not parameters")
            if g.sets is not None and g.sets not in psyms:
                raise ValueError(f"model {self.name}: group {g.name} sets {g.sets}, which is not a parameter")
        for rel in self.relations:
            if not rel.expr.free_symbols <= psyms:
                raise ValueError(f"model {self.name}: relation {rel.description!r} uses symbols "
                                 "that are not parameters")
        if not sp.sympify(self.length_scale).free_symbols <= psyms:
            raise ValueError(f"model {self.name}: length_scale must be an expression of the parameters")
        if self.figure_stiffness is not None:
            fig = [g for g in self.groups if g.name == self.figure_stiffness]
            if not fig or fig[0].sets is None:
                raise ValueError(f"model {self.name}: figure_stiffness {self.figure_stiffness!r} must name a group "
                                 "that sets a parameter")
        if self.robot is not None and len(self.robot.params) != len(self.params):
            raise ValueError(f"model {self.name}: the robot mapping needs one expression per parameter")
        state = set(self.q) | set(self.qd) | psyms
        if not sp.sympify(self.dissipation).free_symbols <= state:
            raise ValueError(f"model {self.name}: the dissipation function may use the coordinates, their rates "
                             "and the parameters only")
        if self.forces and len(self.forces) != n:
            raise ValueError(f"model {self.name}: forces needs one generalized force per coordinate, got "
                             f"{len(self.forces)} for {n}")
        timed = state | ({self.time} if self.time is not None else set())
        for i, f in enumerate(self.forces):
            if not sp.sympify(f).free_symbols <= timed:
                raise ValueError(f"model {self.name}: generalized force {i} may use the coordinates, their rates, "
                                 "the parameters and the time since touchdown (declare it as time=) only")
        if self.time is not None and self.time.name in names:
            raise ValueError(f"model {self.name}: the time symbol {self.time.name} is already a symbol")
        if not sp.sympify(self.liftoff_guard).free_symbols <= state:
            raise ValueError(f"model {self.name}: the lift-off guard may use the coordinates, their rates and the "
                             "parameters only")

    @property
    def conservative(self) -> bool:
        """No dissipation function and no generalized force: energy is conserved in stance."""
        return sp.sympify(self.dissipation) == 0 and all(sp.sympify(f) == 0 for f in self.forces)

    @property
    def q(self) -> sp.Matrix:
        return sp.Matrix([c.symbol for c in self.coordinates])

    @property
    def qd(self) -> sp.Matrix:
        return sp.Matrix([c.symbol for c in self.rates])

    @property
    def p(self) -> sp.Matrix:
        return sp.Matrix([c.symbol for c in self.params])
