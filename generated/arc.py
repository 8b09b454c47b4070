# generated from derive/arc.py by `python -m derive` (sympy 1.14.0) -- do not edit;
# regenerate with `python -m derive`. Source sha256: 3d10ee5985884a614574bcee9e24ff2d7d701d63ae842bccd452820a1f2345ec
r"""Compliance of the half-circular leg (Huang et al. 2014, section 2, eq. 1-4).

A thin elastic circular arc of radius r and bending stiffness EI, clamped at the hip P_H and
loaded by F = (F_h, F_v) at the contact point at angle theta_t from P_H about the arc's center
(theta_t = pi: the half circle's end P_E). Fixed axes of eq. (4): P_H = (0, r) on top, the arc
on the +h side, h horizontal, v vertical (up). Only the arc between P_H and the contact point
bends. The displacement of the contact point is (delta_h, delta_v) = r^3/(2 EI) C(theta_t) F.

Functions (casadi.Function, named inputs and outputs):
    compliance(theta_t) -> C: theta_t [rad] contact angle from the hip; C [r^3/(2 EI)] 2x2, symmetric positive definite; C(pi) = [[3 pi, -4], [-4, pi]] (eq. 4)
"""
import casadi as ca

NAME = "arc"
UNITS = {'theta_t': 'rad', 'C': 'r^3/(2 EI)'}
FUNCTIONS = ('compliance',)


def _build(name, inputs, outputs, body):
    syms = [ca.SX.sym(n, k) for n, k in inputs]
    return ca.Function(name, syms, body(*syms), [n for n, _ in inputs], outputs)


def _compliance(theta_t):
    """theta_t [rad] contact angle from the hip; C [r^3/(2 EI)] 2x2, symmetric positive definite; C(pi) = [[3 pi, -4], [-4, pi]] (eq. 4)"""
    w0 = 2*theta_t
    w1 = ca.sin(w0)
    w2 = ca.cos(w0)
    w3 = -3*w1/2 + w2*theta_t
    w4 = (-1/2) + 2*ca.cos(theta_t) - 3*w2/2 - w1*theta_t
    C = ca.vertcat(ca.horzcat(w0 + w3, w4), ca.horzcat(w4, -w3 - 4*ca.sin(theta_t) + 2*theta_t))
    return [C]


compliance = _build("compliance", [("theta_t", 1)], ["C"], _compliance)
