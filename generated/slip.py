# generated from derive/models/slip.py by `python -m derive` (sympy 1.14.0) -- do not edit;
# regenerate with `python -m derive`. Source sha256: 5332888535d0455749a659f122134db43f61d23a812aa54b6e2a29b39bc8f095
r"""SLIP: spring-loaded inverted pendulum with a point foot (Huang et al. 2014, figure 1(b)).

A point mass m on a massless linear leg spring of rest length l0 and stiffness k, pivoting on a
fixed point foot::

              m  (x, z) = (-L cos(psi), L sin(psi))
               \
                \  L: leg length, spring at rest when L = l0
                 \
             psi  \
      ------------ * ---- ground, foot at the origin

psi is the leg angle from the horizontal, measured behind the foot. Touchdown: L = l0 and
psi = beta_SLIP (the leg's own landing angle). Lift-off: L back at l0 while lengthening.

State vector x (STATE_NAMES):
     0  L          [length]  leg length, foot to mass
     1  psi        [rad]  leg angle from the horizontal, behind the foot
     2  L_dot      [length/time]  rate of L
     3  psi_dot    [rad/time]  rate of psi

Parameter vector p (PARAM_NAMES):
     0  m          [mass]  point mass
     1  g          [length/time^2]  gravitational acceleration
     2  l0         [length]  leg rest length
     3  k          [mass/time^2]  leg spring stiffness

Leg guards (positive while the leg carries load):
     0  height of the mass above the ground / l0

Functions (casadi.Function, named inputs and outputs):
    stance_ode(x, p) -> xdot: x' = f(x, p) in stance, eq. (10)-(11)
    energy(x, p) -> E, T, V: total mechanical energy E = T + V (kinetic + gravity + spring)
    com(x, p) -> pos, vel: mass position (stance ground frame) and velocity
    contact(x, p) -> x_c: ground x of the contact point, same frame as com
    touchdown(v, alpha, beta, p) -> x: stance state at touchdown from speed v, angle alpha, landing angle beta, eq. (13)
    touchdown_height(beta, p) -> z: mass height at touchdown for landing angle beta
    velocity_jacobian(x, p) -> J: J = d(x, z)/dq, the matrix of eq. (13): (xd, zd) = J q̇
    liftoff_guard(x, p) -> guard, rate: zero at lift-off (spring back at rest), negative in compression; and its rate
    leg_guard(x, p) -> guard: positive while the leg can carry load; zero in a singular leg configuration
    grf(x, p) -> f: ground reaction force on the leg (fx, fz)
    mass_matrix(x, p) -> M: stance mass matrix M(q) of eq. (10)
"""
import casadi as ca

NAME = "slip"
STATE_NAMES = ('L', 'psi', 'L_dot', 'psi_dot')
STATE_UNITS = ('length', 'rad', 'length/time', 'rad/time')
PARAM_NAMES = ('m', 'g', 'l0', 'k')
PARAM_UNITS = ('mass', 'length/time^2', 'length', 'mass/time^2')
LEG_GUARDS = ('height of the mass above the ground / l0',)
FUNCTIONS = ('stance_ode', 'energy', 'com', 'contact', 'touchdown', 'touchdown_height', 'velocity_jacobian', 'liftoff_guard', 'leg_guard', 'grf', 'mass_matrix')


def _build(name, inputs, outputs, body):
    syms = [ca.SX.sym(n, k) for n, k in inputs]
    return ca.Function(name, syms, body(*syms), [n for n, _ in inputs], outputs)


def _stance_ode(x, p):
    """x' = f(x, p) in stance, eq. (10)-(11)"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, = ca.vertsplit(p)
    w0 = 1/m
    w1 = 2*L
    xdot = ca.vertcat(L_dot, psi_dot, w0*(-k*(w1 - 2*l0)/2 + L*m*psi_dot**2 - g*m*ca.sin(psi)), w0*(-L*g*m*ca.cos(psi) - L_dot*psi_dot*w1*m)/L**2)
    return [xdot]


stance_ode = _build("stance_ode", [("x", 4), ("p", 4)], ["xdot"], _stance_ode)


def _energy(x, p):
    """total mechanical energy E = T + V (kinetic + gravity + spring)"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, = ca.vertsplit(p)
    w0 = m*(L_dot**2 + L**2*psi_dot**2)/2
    w1 = k*(L - l0)**2/2 + L*g*m*ca.sin(psi)
    E = ca.vertcat(w0 + w1)
    T = ca.vertcat(w0)
    V = ca.vertcat(w1)
    return [E, T, V]


energy = _build("energy", [("x", 4), ("p", 4)], ["E", "T", "V"], _energy)


def _com(x, p):
    """mass position (stance ground frame) and velocity"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, = ca.vertsplit(p)
    w0 = ca.cos(psi)
    w1 = L*w0
    w2 = ca.sin(psi)
    w3 = L*w2
    pos = ca.vertcat(-w1, w3)
    vel = ca.vertcat(psi_dot*w3 - L_dot*w0, L_dot*w2 + psi_dot*w1)
    return [pos, vel]


com = _build("com", [("x", 4), ("p", 4)], ["pos", "vel"], _com)


def _contact(x, p):
    """ground x of the contact point, same frame as com"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, = ca.vertsplit(p)
    x_c = ca.vertcat(0)
    return [x_c]


contact = _build("contact", [("x", 4), ("p", 4)], ["x_c"], _contact)


def _touchdown(v, alpha, beta, p):
    """stance state at touchdown from speed v, angle alpha, landing angle beta, eq. (13)"""
    m, g, l0, k, = ca.vertsplit(p)
    w0 = ca.sin(alpha)
    w1 = ca.sin(beta)
    w2 = v*w1
    w3 = ca.cos(alpha)
    w4 = ca.cos(beta)
    w5 = v*w4
    w6 = 1/(-l0*w1**2 - l0*w4**2)
    x = ca.vertcat(l0, beta, w6*(w0*w2*l0 + w3*w5*l0), w6*(w0*w5 - w2*w3))
    return [x]


touchdown = _build("touchdown", [("v", 1), ("alpha", 1), ("beta", 1), ("p", 4)], ["x"], _touchdown)


def _touchdown_height(beta, p):
    """mass height at touchdown for landing angle beta"""
    m, g, l0, k, = ca.vertsplit(p)
    z = ca.vertcat(l0*ca.sin(beta))
    return [z]


touchdown_height = _build("touchdown_height", [("beta", 1), ("p", 4)], ["z"], _touchdown_height)


def _velocity_jacobian(x, p):
    """J = d(x, z)/dq, the matrix of eq. (13): (xd, zd) = J q̇"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, = ca.vertsplit(p)
    w0 = ca.cos(psi)
    w1 = ca.sin(psi)
    J = ca.vertcat(ca.horzcat(-w0, L*w1), ca.horzcat(w1, L*w0))
    return [J]


velocity_jacobian = _build("velocity_jacobian", [("x", 4), ("p", 4)], ["J"], _velocity_jacobian)


def _liftoff_guard(x, p):
    """zero at lift-off (spring back at rest), negative in compression; and its rate"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, = ca.vertsplit(p)
    guard = ca.vertcat(L - l0)
    rate = ca.vertcat(L_dot)
    return [guard, rate]


liftoff_guard = _build("liftoff_guard", [("x", 4), ("p", 4)], ["guard", "rate"], _liftoff_guard)


def _leg_guard(x, p):
    """positive while the leg can carry load; zero in a singular leg configuration"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, = ca.vertsplit(p)
    guard = ca.vertcat(L*ca.sin(psi)/l0)
    return [guard]


leg_guard = _build("leg_guard", [("x", 4), ("p", 4)], ["guard"], _leg_guard)


def _grf(x, p):
    """ground reaction force on the leg (fx, fz)"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, = ca.vertsplit(p)
    w0 = ca.sin(psi)
    w1 = L_dot*w0
    w2 = ca.cos(psi)
    w3 = L*psi_dot
    w4 = 1/m
    w5 = 2*L
    w6 = w4*(-L*w2*g*m - L_dot*psi_dot*w5*m)/L
    w7 = w4*(-k*(w5 - 2*l0)/2 + L*m*psi_dot**2 - w0*g*m)
    f = ca.vertcat(m*(psi_dot*w1 + psi_dot*(w1 + w2*w3) + w0*w6 - w2*w7), m*(g + psi_dot*(L_dot*w2 - w0*w3) + w0*w7 + w2*w6 + L_dot*psi_dot*w2))
    return [f]


grf = _build("grf", [("x", 4), ("p", 4)], ["f"], _grf)


def _mass_matrix(x, p):
    """stance mass matrix M(q) of eq. (10)"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, = ca.vertsplit(p)
    M = ca.vertcat(ca.horzcat(m, 0), ca.horzcat(0, m*L**2))
    return [M]


mass_matrix = _build("mass_matrix", [("x", 4), ("p", 4)], ["M"], _mass_matrix)
