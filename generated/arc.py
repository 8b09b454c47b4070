# generated from derive/arc.py by `python -m derive` (sympy 1.14.0) -- do not edit;
# regenerate with `python -m derive`. Source sha256: a7b3ed73b5291714194b00e9bb6fae5159a5b339fad0790b8260842bfe935378
r"""Compliance of the half-circular leg (Huang et al. 2014, section 2, eq. 1-4).

A thin elastic circular arc of radius r and bending stiffness EI, clamped at the hip P_H and
loaded by F = (F_h, F_v) at the contact point at angle theta_t from P_H about the arc's center
(theta_t = pi: the half circle's end P_E). Fixed axes of eq. (4): P_H = (0, r) on top, the arc
on the +h side, h horizontal, v vertical (up). Only the arc between P_H and the contact point
bends. The displacement of the contact point is (delta_h, delta_v) = r^3/(2 EI) C(theta_t) F.

Functions (casadi.Function, named inputs and outputs):
    compliance(theta_t) -> C: theta_t [rad] contact angle from the hip; C [r^3/(2 EI)] 2x2,
        symmetric positive definite; C(pi) = [[3 pi, -4], [-4, pi]] (eq. 4)
"""
import casadi as ca

NAME = "arc"
UNITS = {"theta_t": "rad", "C": "r^3/(2 EI)"}
FUNCTIONS = ("compliance",)


def _build(name, inputs, outputs, body):
    syms = [ca.SX.sym(n, k) for n, k in inputs]
    return ca.Function(name, syms, body(*syms), [n for n, _ in inputs], outputs)


def _compliance(theta_t):
    """Compliance of the arc at contact angle theta_t [rad], fixed axes, units r^3/(2 EI)."""
    C = ca.vertcat(
        ca.horzcat(2*theta_t - 3*ca.sin(2*theta_t)/2 + theta_t*ca.cos(2*theta_t), (-1/2) + 2*ca.cos(theta_t) - 3*ca.cos(2*theta_t)/2 - theta_t*ca.sin(2*theta_t)),
        ca.horzcat((-1/2) + 2*ca.cos(theta_t) - 3*ca.cos(2*theta_t)/2 - theta_t*ca.sin(2*theta_t), -4*ca.sin(theta_t) + 2*theta_t + 3*ca.sin(2*theta_t)/2 - theta_t*ca.cos(2*theta_t)))
    return [C]


compliance = _build("compliance", [("theta_t", 1)], ["C"], _compliance)
