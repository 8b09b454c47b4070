r'''The half-circular leg of section 2: compliance of a thin elastic circular arc (eq. 1-4).

A thin, massless, elastic, isotropic circular arc of radius r (bending stiffness EI) is clamped
at the hip end P_H and loaded by a force F = (F_h, F_v) at a contact point P_c, the point at
angle theta_t from P_H about the arc's center O. theta_t = pi is the half circle's end P_E
(figure 2(a)); for theta_t < pi only the part of the arc between P_H and P_c carries load::

                 P_H (0, r)   clamped (the hip)
                 |'.
                 |   '.        the arc: P(psi) = r (sin psi, cos psi), 0 <= psi <= pi
                 |     \
               O +      | (r, 0)          fixed axes of eq. (4) and table 1:
                 |     /                  h = horizontal (towards the arc), v = vertical (up)
                 |   .'  P_c = P(theta_t), loaded by F = (F_h, F_v)
                 |.'
                 P_E (0, -r)   theta_t = pi

Bending moment at P_a = P(psi), written for the loaded point (in the fixed axes):
M(psi) = (P_c - P_a) x F. Strain energy (bending only, eq. 2): U = int_0^theta_t M^2/(2 EI) r dpsi.
Castigliano: delta = dU/dF = C F, and C is printed in units of r^3/(2 EI).

The paper's own route is eq. (1) in the frame of the loaded point, M_b(theta) =
r (F_v' sin theta - F_h' (1 - cos theta)) with theta from P_c towards P_H, integrated over
0 <= theta <= theta_t, followed by the "coordinate rotation" of the force and displacement
from that local frame (h' tangent, v' towards O at P_c) into the fixed axes. Both routes are
derived below and must agree; at theta_t = pi the matrix is eq. (4), [[3 pi, -4], [-4, pi]].

`python -m derive` prints the result as generated/arc.py (a casadi.Function
``compliance(theta_t) -> C``); rslip/leg.py reads it from there.
'''
from __future__ import annotations

from functools import cache
from pathlib import Path

import sympy as sp

from derive.codegen import functions_module_source
from derive.mechanics import Function

psi, theta = sp.symbols("psi theta", real=True)  # arc coordinate from P_H; eq. (1)'s angle from P_c
theta_t = sp.Symbol("theta_t", real=True)  # contact angle from P_H (pi: the end P_E)
F_h, F_v = sp.symbols("F_h F_v", real=True)
r, EI = sp.symbols("r EI", positive=True)
F = sp.Matrix([F_h, F_v])

#: unit of the compliance matrix
UNIT = r**3 / (2 * EI)


def rim_point(angle) -> sp.Matrix:
    """The arc's point at ``angle`` from P_H about O, in the fixed axes (O at the origin)."""
    return r * sp.Matrix([sp.sin(angle), sp.cos(angle)])


def local_axes(angle) -> sp.Matrix:
    """Columns: eq. (1)'s h' (tangent) and v' (towards O) axes at the point ``angle``, in fixed axes.

    At angle = pi (the end P_E) they are the fixed axes themselves.
    """
    h = sp.Matrix([-sp.cos(angle), sp.sin(angle)])
    v = -rim_point(angle) / r
    return h.row_join(v)


def _castigliano(U) -> sp.Matrix:
    """delta = dU/dF (Castigliano), returned as the matrix d delta / dF in units of r^3/(2 EI)."""
    delta = sp.Matrix([sp.diff(U, f) for f in F])
    return (delta.jacobian(F) / UNIT).applyfunc(lambda e: sp.simplify(sp.expand(e)))


@cache
def compliance_fixed_axes() -> sp.Matrix:
    """C(theta_t) from the moment written directly in the fixed axes (units r^3/(2 EI))."""
    arm = rim_point(theta_t) - rim_point(psi)  # from P_a to the loaded point P_c
    M = arm[0] * F_v - arm[1] * F_h  # z-component of arm x F
    U = sp.integrate(M**2 / (2 * EI) * r, (psi, 0, theta_t))
    return _castigliano(U)


@cache
def compliance_local() -> sp.Matrix:
    """C'(theta_t) in eq. (1)'s local frame at the loaded point (units r^3/(2 EI))."""
    Fl_h, Fl_v = sp.symbols("Fl_h Fl_v", real=True)
    Mb = r * (Fl_v * sp.sin(theta) - Fl_h * (1 - sp.cos(theta)))  # eq. (1)
    U = sp.integrate(Mb**2 / (2 * EI) * r, (theta, 0, theta_t))  # eq. (2), loaded part only
    return (sp.hessian(U, (Fl_h, Fl_v)) / UNIT).applyfunc(sp.simplify)


@cache
def compliance_paper_route() -> sp.Matrix:
    """C(theta_t) by the paper's route: eq. (1)-(2) locally, then the coordinate rotation."""
    R = local_axes(theta_t)
    return (R * compliance_local() * R.T).applyfunc(sp.simplify)


@cache
def compliance() -> sp.Matrix:
    """The 2x2 compliance matrix of the arc at contact angle theta_t, fixed axes, units r^3/(2 EI).

    Derived both ways and checked: the two routes agree and theta_t = pi gives eq. (4).
    Raises AssertionError if either check fails.
    """
    C = compliance_fixed_axes()
    diff = (C - compliance_paper_route()).applyfunc(lambda e: sp.simplify(sp.expand_trig(e)))
    assert diff == sp.zeros(2, 2), f"the two derivations of the arc compliance differ: {diff}"
    eq4 = sp.Matrix([[3 * sp.pi, -4], [-4, sp.pi]])
    assert sp.simplify(C.subs(theta_t, sp.pi) - eq4) == sp.zeros(2, 2), "theta_t = pi is not eq. (4)"
    assert sp.simplify(C - C.T) == sp.zeros(2, 2), "the compliance is not symmetric"
    return C


DOC = """Compliance of the half-circular leg (Huang et al. 2014, section 2, eq. 1-4).

A thin elastic circular arc of radius r and bending stiffness EI, clamped at the hip P_H and
loaded by F = (F_h, F_v) at the contact point at angle theta_t from P_H about the arc's center
(theta_t = pi: the half circle's end P_E). Fixed axes of eq. (4): P_H = (0, r) on top, the arc
on the +h side, h horizontal, v vertical (up). Only the arc between P_H and the contact point
bends. The displacement of the contact point is (delta_h, delta_v) = r^3/(2 EI) C(theta_t) F.
"""


def functions() -> tuple[Function, ...]:
    """The functions of generated/arc.py: ``compliance(theta_t) -> C`` (2x2, r^3/(2 EI))."""
    return (Function("compliance", "theta_t [rad] contact angle from the hip; C [r^3/(2 EI)] 2x2, "
                     "symmetric positive definite; C(pi) = [[3 pi, -4], [-4, pi]] (eq. 4)",
                     (("theta_t", (theta_t,)),), (("C", compliance()),)),)


def module_source(root: Path) -> str:
    """The text of ``generated/arc.py``: a casadi.Function ``compliance(theta_t) -> C``."""
    return functions_module_source("arc", DOC, functions(), {"theta_t": "rad", "C": "r^3/(2 EI)"},
                                   Path(__file__).resolve(), root)
