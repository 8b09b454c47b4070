# generated from derive/rslip_leg.py by `python -m derive` (sympy 1.14.0) -- do not edit;
# regenerate with `python -m derive`. Source sha256: 62c93f894fec4db87b0cc401aa599e57c445c62ec52f3b374c0ed7bac85c0c86
r"""Statics of the R-SLIP leg (Huang et al. 2014, section 2): a torsion spring on the rim.

The half-circular leg of radius r in the fixed axes of generated/arc.py (P_H = (0, r) the hip,
a rim point at angle psi from P_H about the center is r (sin psi, cos psi)). The R-SLIP leg: a
torsion spring k_t at P_T on the rim at psi_T = 2 asin(l / 2r), a rigid bar P_T -> P_H of length
l, a rigid arc P_T -> P_c with the contact point P_c at theta_t (psi_T < theta_t < 2 pi), the bar
held at the hip. A force F at P_c along u (P_c -> P_H); small deflections.

Functions (casadi.Function, named inputs and outputs):
    spring_angle(l, r) -> psi_t: l [length] bar length, r [length] rim radius (0 < l < 2 r); psi_t [rad] angle of the spring point P_T from the hip about the rim's center, 2 asin(l / 2r)
    bar_length(psi_t, r) -> l: psi_t [rad] spring angle, r [length]; l [length] the bar whose spring point lies at psi_t, 2 r sin(psi_t / 2)
    natural_angle(l, r) -> phi0: l, r [length]; phi0 [rad] the natural spring angle, cos(phi0) = l / (2 r)
    touching_height(q, l, r) -> z: q [rad] hip angle (body level), l, r [length]; z [length] the hip's height at which the undeformed leg just touches a flat floor, r (1 + sin(pi - phi0 - q))
    hip_direction(theta_t) -> u: theta_t [rad] contact angle from the hip; u (2x1) unit vector from the contact point towards the hip, fixed axes
    chord(theta_t, l, r) -> a: theta_t [rad], l, r [length]; a [length] distance of the spring point from the contact point
    moment_arm(theta_t, l, r) -> h: theta_t [rad], l, r [length]; h [length] moment arm about P_T of a force along u (P_c -> P_H)
    deflection_direction(theta_t, l, r) -> n: theta_t [rad], l, r [length]; n (2x1) unit direction of the contact point's displacement under a force along u (perpendicular to P_T P_c)
    deflection(theta_t, F, k_t, l, r) -> delta: theta_t [rad], F [force] along u, k_t [force length/rad], l, r [length]; delta [length] displacement of the contact point along u, F h^2 / k_t (positive: towards the hip)
"""
import casadi as ca

NAME = "rslip_leg"
UNITS = {'q': 'rad', 'phi0': 'rad', 'z': 'length', 'theta_t': 'rad', 'psi_t': 'rad', 'l': 'length', 'r': 'length', 'F': 'force', 'k_t': 'force length/rad', 'u': '1', 'a': 'length', 'h': 'length', 'n': '1', 'delta': 'length'}
FUNCTIONS = ('spring_angle', 'bar_length', 'natural_angle', 'touching_height', 'hip_direction', 'chord', 'moment_arm', 'deflection_direction', 'deflection')


def _build(name, inputs, outputs, body):
    syms = [ca.SX.sym(n, k) for n, k in inputs]
    return ca.Function(name, syms, body(*syms), [n for n, _ in inputs], outputs)


def _spring_angle(l, r):
    """l [length] bar length, r [length] rim radius (0 < l < 2 r); psi_t [rad] angle of the spring point P_T from the hip about the rim's center, 2 asin(l / 2r)"""
    psi_t = ca.vertcat(2*ca.asin(l/(2*r)))
    return [psi_t]


spring_angle = _build("spring_angle", [("l", 1), ("r", 1)], ["psi_t"], _spring_angle)


def _bar_length(psi_t, r):
    """psi_t [rad] spring angle, r [length]; l [length] the bar whose spring point lies at psi_t, 2 r sin(psi_t / 2)"""
    l = ca.vertcat(2*r*ca.sin(psi_t/2))
    return [l]


bar_length = _build("bar_length", [("psi_t", 1), ("r", 1)], ["l"], _bar_length)


def _natural_angle(l, r):
    """l, r [length]; phi0 [rad] the natural spring angle, cos(phi0) = l / (2 r)"""
    phi0 = ca.vertcat(ca.acos(l/(2*r)))
    return [phi0]


natural_angle = _build("natural_angle", [("l", 1), ("r", 1)], ["phi0"], _natural_angle)


def _touching_height(q, l, r):
    """q [rad] hip angle (body level), l, r [length]; z [length] the hip's height at which the undeformed leg just touches a flat floor, r (1 + sin(pi - phi0 - q))"""
    z = ca.vertcat(r*(1 + ca.sin(q + ca.acos(l/(2*r)))))
    return [z]


touching_height = _build("touching_height", [("q", 1), ("l", 1), ("r", 1)], ["z"], _touching_height)


def _hip_direction(theta_t):
    """theta_t [rad] contact angle from the hip; u (2x1) unit vector from the contact point towards the hip, fixed axes"""
    w0 = theta_t/2
    u = ca.vertcat(-ca.cos(w0), ca.sin(w0))
    return [u]


hip_direction = _build("hip_direction", [("theta_t", 1)], ["u"], _hip_direction)


def _chord(theta_t, l, r):
    """theta_t [rad], l, r [length]; a [length] distance of the spring point from the contact point"""
    a = ca.vertcat(2*r*ca.sin(theta_t/2 - ca.asin(l/(2*r))))
    return [a]


chord = _build("chord", [("theta_t", 1), ("l", 1), ("r", 1)], ["a"], _chord)


def _moment_arm(theta_t, l, r):
    """theta_t [rad], l, r [length]; h [length] moment arm about P_T of a force along u (P_c -> P_H)"""
    h = ca.vertcat(l*ca.sin(theta_t/2 - ca.asin(l/(2*r))))
    return [h]


moment_arm = _build("moment_arm", [("theta_t", 1), ("l", 1), ("r", 1)], ["h"], _moment_arm)


def _deflection_direction(theta_t, l, r):
    """theta_t [rad], l, r [length]; n (2x1) unit direction of the contact point's displacement under a force along u (perpendicular to P_T P_c)"""
    w0 = theta_t/2 + ca.asin(l/(2*r))
    n = ca.vertcat(-ca.sin(w0), -ca.cos(w0))
    return [n]


deflection_direction = _build("deflection_direction", [("theta_t", 1), ("l", 1), ("r", 1)], ["n"], _deflection_direction)


def _deflection(theta_t, F, k_t, l, r):
    """theta_t [rad], F [force] along u, k_t [force length/rad], l, r [length]; delta [length] displacement of the contact point along u, F h^2 / k_t (positive: towards the hip)"""
    delta = ca.vertcat(F*l**2*ca.sin(theta_t/2 - ca.asin(l/(2*r)))**2/k_t)
    return [delta]


deflection = _build("deflection", [("theta_t", 1), ("F", 1), ("k_t", 1), ("l", 1), ("r", 1)], ["delta"], _deflection)
