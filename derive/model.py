"""The declaration of a planar stance model: what a file in ``derive/models/`` provides.

A model file declares only the physics of its stance phase in sympy: the generalized
coordinates, the parameters with units, the mass kinematics, the kinetic and potential energy,
the touchdown geometry and the guards. Everything else (equations of motion, Jacobians,
touchdown state, ground force) is derived from it by :mod:`derive.mechanics`.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class Quantity:
    """A named symbol with a description and a unit (``"rad"``, ``"kg"``, ``"N m/rad"`` …)."""

    symbol: sp.Symbol
    description: str
    unit: str

    @property
    def name(self) -> str:
        return self.symbol.name


@dataclass(frozen=True)
class Guard:
    """A dimensionless guard expression with its meaning."""

    expr: sp.Expr
    description: str


@dataclass(frozen=True)
class Model:
    """Declaration of one planar point-mass stance model.

    Frames: x forward, z up, ground at z = 0. ``mass_position`` and ``contact_x`` are measured in
    one ground frame that is fixed during a stance (its origin may differ from the touchdown
    contact point by a constant).

    Attributes:
        name: module name of the generated file (``generated/<name>.py``).
        doc: the model's docstring for the generated module (with an ASCII sketch).
        coordinates: generalized coordinates q (length n).
        rates: their time derivatives q̇ (length n), same order.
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

    def __post_init__(self):
        n = len(self.coordinates)
        if len(self.rates) != n or len(self.touchdown_coordinates) != n:
            raise ValueError(f"model {self.name}: coordinates, rates and touchdown_coordinates differ in length")
        if n != 2:
            raise ValueError(f"model {self.name}: the touchdown map of eq. (13) needs exactly 2 coordinates, got {n}")
        names = [q.name for q in self.coordinates + self.rates + self.params]
        if len(set(names)) != len(names):
            raise ValueError(f"model {self.name}: duplicate symbol names {names}")

    @property
    def q(self) -> sp.Matrix:
        return sp.Matrix([c.symbol for c in self.coordinates])

    @property
    def qd(self) -> sp.Matrix:
        return sp.Matrix([c.symbol for c in self.rates])

    @property
    def p(self) -> sp.Matrix:
        return sp.Matrix([c.symbol for c in self.params])
