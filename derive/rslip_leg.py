r'''The R-SLIP leg of section 2: statics of a torsion spring on the rim of the half-circular leg.

The half-circular leg (derive/arc.py, the same fixed axes: the rim's center O at the origin, the
hip P_H = (0, r) on top, a rim point at angle psi from P_H about O is r (sin psi, cos psi)) as the
R-SLIP sees it: a torsion spring k_t at P_T on the rim, a rigid bar P_T -> P_H of length l (the
chord: the mass at P_H lies on the rim in the natural configuration), a rigid arc P_T -> P_c, the
bar held at the hip. A force F at the contact point P_c = P(theta_t), along u, the unit vector
from P_c towards P_H::

        P_H  hip (the R-SLIP's mass)
        |'.
        |   * P_T  torsion spring k_t at psi_T = 2 asin(l / 2r): the chord P_H P_T is l
        |    \
      O +     |    F along u (P_c -> P_H) has the moment arm h about P_T
        |    /
        |   * P_c  contact point at theta_t (psi_T < theta_t < 2 pi)
        |.'
        P_E  (theta_t = pi)

Small-deflection statics: the moment of F u about P_T, M = (P_c - P_T) x F u = -F h (clockwise),
turns the spring by M / k_t; P_c moves by that angle times ez x (P_c - P_T), perpendicular to the chord
P_T P_c (length a). Its component along u is the deflection F h^2 / k_t (Castigliano with
U = M^2 / (2 k_t)). Checked below, as identities, against the closed forms u = (-cos(theta_t/2), sin(theta_t/2)),
a = 2 r sin((theta_t - psi_T)/2) and h = l sin((theta_t - psi_T)/2) (inscribed-angle theorem).

`python -m derive` prints the result as generated/rslip_leg.py; rslip/leg/ reads it from there.
'''
from __future__ import annotations

from functools import cache
from pathlib import Path

import sympy as sp

from derive.arc import r, rim_point, theta_t
from derive.codegen import functions_module_source
from derive.mechanics import Function

l, k_t, F = sp.symbols("l k_t F", positive=True)  # bar length, torsion stiffness, force along u
psi_t = sp.Symbol("psi_t", positive=True)  # spring angle from the hip about O

#: the spring point's angle for a bar of length l (its chord from P_H)
SPRING_ANGLE = 2 * sp.asin(l / (2 * r))
#: the bar length whose spring point lies at psi_t (the inverse of SPRING_ANGLE)
BAR_LENGTH = 2 * r * sp.sin(psi_t / 2)
#: the natural spring angle: the angle at P_T between the bar and the line to the rim's center
#: when the rim passes through the hip (the chord l of a circle of radius r), cos(phi0) = l / (2 r)
NATURAL_ANGLE = sp.acos(l / (2 * r))
q = sp.Symbol("q", real=True)  # hip angle of the bar P_T -> hip from the body's forward axis
#: the hip height at which the undeformed leg at hip angle q (body level) just touches a flat
#: floor: the hip lies on the rim at beta = pi - phi0 - q above the horizontal behind the rim's
#: center, as the R-SLIP's mass at touchdown (eq. 13), r (1 + sin beta) above the lowest rim point
TOUCHING_HEIGHT = r * (1 + sp.sin(sp.pi - NATURAL_ANGLE - q))


def _cross(a: sp.Matrix, b: sp.Matrix) -> sp.Expr:
    return a[0] * b[1] - a[1] * b[0]


_a, _b = sp.symbols("a b", real=True)  # half angles: theta_t = 2 a, psi_t = 2 b


def _identity(expr) -> bool:
    """expr == 0 identically (trigonometric identities checked in the half angles)."""
    return sp.simplify(sp.expand_trig(sp.expand(expr.subs({theta_t: 2 * _a, psi_t: 2 * _b})))) == 0


@cache
def statics() -> dict[str, sp.Expr | sp.Matrix]:
    """The leg's statics in sympy, in terms of theta_t, psi_t and r (l = BAR_LENGTH).

    Keys: ``u`` unit vector P_c -> P_H (2x1); ``chord`` a = |P_T P_c|; ``arm`` h, the moment arm
    of a force along u about P_T (positive; the moment is clockwise); ``direction`` the unit direction
    of P_c's displacement under a force along u (2x1); ``deflection_per_force`` h^2 / k_t, the
    displacement along u per unit force. Raises AssertionError if a closed form fails its check.
    """
    ph, pc, pt = rim_point(0), rim_point(theta_t), rim_point(psi_t)
    assert _identity((pt - ph).dot(pt - ph) - BAR_LENGTH**2), "the bar is not the chord P_H P_T"
    u = sp.Matrix([-sp.cos(theta_t / 2), sp.sin(theta_t / 2)])
    to_hip = ph - pc  # = 2 r sin(theta_t / 2) u, and sin(theta_t / 2) > 0 for 0 < theta_t < 2 pi
    assert all(_identity(e) for e in to_hip - 2 * r * sp.sin(theta_t / 2) * u), "u is not the unit P_c -> P_H"
    d = pc - pt  # the rigid arc's chord P_T -> P_c
    half = (theta_t - psi_t) / 2  # in (0, pi) for psi_T < theta_t < 2 pi: sin(half) > 0
    chord = 2 * r * sp.sin(half)
    assert _identity(d.dot(d) - chord**2), "chord |P_T P_c| is not 2 r sin((theta_t - psi_T)/2)"
    arm = BAR_LENGTH * sp.sin(half)
    assert _identity(_cross(u, d) - arm), "moment arm is not l sin((theta_t - psi_T)/2)"
    rotation = -F * arm / k_t  # the moment of F u about P_T, (P_c - P_T) x F u = -F h, over k_t
    swept = sp.Matrix([-d[1], d[0]])  # ez x (P_c - P_T): P_c moves by rotation * swept
    assert _identity((swept.T * u)[0, 0] + arm), "the swept direction does not project to -h on u"
    along = rotation * -arm  # the displacement along u
    energy = (F * arm) ** 2 / (2 * k_t)
    assert sp.simplify(along - sp.diff(energy, F)) == 0, "deflection along u is not dU/dF (Castigliano)"
    mid = (theta_t + psi_t) / 2
    direction = -sp.Matrix([sp.sin(mid), sp.cos(mid)])  # of -swept, since rotation < 0 for F > 0
    assert all(_identity(e) for e in swept + chord * direction), "direction is not -ez x chord / a"
    return {"u": u, "chord": chord, "arm": arm, "direction": direction, "deflection_per_force": arm**2 / k_t}


def _of_l(expr) -> sp.Expr:
    """``expr`` with the spring angle written through the bar length l."""
    return expr.subs(psi_t, SPRING_ANGLE)


def functions() -> tuple[Function, ...]:
    """The functions of generated/rslip_leg.py (see its docstring)."""
    s = statics()
    geo = (("theta_t", (theta_t,)), ("l", (l,)), ("r", (r,)))
    m = sp.Matrix
    return (
        Function("spring_angle", "l [length] bar length, r [length] rim radius (0 < l < 2 r); psi_t [rad] "
                 "angle of the spring point P_T from the hip about the rim's center, 2 asin(l / 2r)",
                 (("l", (l,)), ("r", (r,))), (("psi_t", m([SPRING_ANGLE])),)),
        Function("bar_length", "psi_t [rad] spring angle, r [length]; l [length] the bar whose spring point "
                 "lies at psi_t, 2 r sin(psi_t / 2)", (("psi_t", (psi_t,)), ("r", (r,))), (("l", m([BAR_LENGTH])),)),
        Function("natural_angle", "l, r [length]; phi0 [rad] the natural spring angle, cos(phi0) = l / (2 r)",
                 (("l", (l,)), ("r", (r,))), (("phi0", m([NATURAL_ANGLE])),)),
        Function("touching_height", "q [rad] hip angle (body level), l, r [length]; z [length] the hip's "
                 "height at which the undeformed leg just touches a flat floor, r (1 + sin(pi - phi0 - q))",
                 (("q", (q,)), ("l", (l,)), ("r", (r,))), (("z", m([TOUCHING_HEIGHT])),)),
        Function("hip_direction", "theta_t [rad] contact angle from the hip; u (2x1) unit vector from the "
                 "contact point towards the hip, fixed axes", (("theta_t", (theta_t,)),), (("u", s["u"]),)),
        Function("chord", "theta_t [rad], l, r [length]; a [length] distance of the spring point from the "
                 "contact point", geo, (("a", m([_of_l(s["chord"])])),)),
        Function("moment_arm", "theta_t [rad], l, r [length]; h [length] moment arm about P_T of a force "
                 "along u (P_c -> P_H)", geo, (("h", m([_of_l(s["arm"])])),)),
        Function("deflection_direction", "theta_t [rad], l, r [length]; n (2x1) unit direction of the "
                 "contact point's displacement under a force along u (perpendicular to P_T P_c)",
                 geo, (("n", _of_l(s["direction"])),)),
        Function("deflection", "theta_t [rad], F [force] along u, k_t [force length/rad], l, r [length]; "
                 "delta [length] displacement of the contact point along u, F h^2 / k_t (positive: towards "
                 "the hip)", (("theta_t", (theta_t,)), ("F", (F,)), ("k_t", (k_t,)), ("l", (l,)), ("r", (r,))),
                 (("delta", m([_of_l(F * s["deflection_per_force"])])),)),
    )


DOC = """Statics of the R-SLIP leg (Huang et al. 2014, section 2): a torsion spring on the rim.

The half-circular leg of radius r in the fixed axes of generated/arc.py (P_H = (0, r) the hip,
a rim point at angle psi from P_H about the center is r (sin psi, cos psi)). The R-SLIP leg: a
torsion spring k_t at P_T on the rim at psi_T = 2 asin(l / 2r), a rigid bar P_T -> P_H of length
l, a rigid arc P_T -> P_c with the contact point P_c at theta_t (psi_T < theta_t < 2 pi), the bar
held at the hip. A force F at P_c along u (P_c -> P_H); small deflections.
"""

UNITS = {"q": "rad", "phi0": "rad", "z": "length", "theta_t": "rad", "psi_t": "rad", "l": "length", "r": "length",
         "F": "force", "k_t": "force length/rad", "u": "1", "a": "length", "h": "length", "n": "1", "delta": "length"}


def module_source(root: Path) -> str:
    """The text of ``generated/rslip_leg.py``."""
    return functions_module_source("rslip_leg", DOC, functions(), UNITS, Path(__file__).resolve(), root)
