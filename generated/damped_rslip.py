# generated from derive/models/damped_rslip.py by `python -m derive` (sympy 1.14.0) -- do not edit;
# regenerate with `python -m derive`. Source sha256: e863e35b4fe208b50b6a0cb2d325a3e54c7744c0a4b41924d88a161460fbd7a2
r"""Damped R-SLIP with a hip torque: the R-SLIP (derive/models/rslip.py) whose torsion spring has a
viscous damper c_t beside it, driven in stance by a hip torque tau_h(t) on the bar.

The mechanism is the R-SLIP's::

                 m      tau_h(t): hip torque on the bar, positive driving the body forward
                  \
                   \ l            theta: angle of the bar from the horizontal
                    \             phi:   angle between the bar and P_T -> C
                     P_T  torsion spring k_t and damper c_t, in parallel
                   /   '.
                  |  C  |   rim radius r, rolls on the ground
                   '.__.'
                 ------*------- ground

Forces beyond the spring: the Rayleigh dissipation D = c_t phi_dot^2 / 2 and the generalized
force Q = (-tau_h(t), 0) on (theta, phi): the body is level, so a hip torque turns the bar's
absolute angle theta, and a torque that drives the body forward turns theta backward
(theta decreases over a forward stance). The torque law is clock-driven from touchdown,
tau_h(t) = tau_0 + tau_1 sin(omega_h t) (t: time since touchdown); tau_1 = 0 is a constant torque.

Lift-off is where the ground force vanishes: for the damped leg, where the spring and damper
torque together, k_t (phi0 - phi) - c_t phi_dot, comes back to zero while the leg extends (before
phi reaches phi0). With c_t = tau_0 = tau_1 = 0 it is the R-SLIP.

State vector x (STATE_NAMES):
     0  theta      [rad]  bar angle from the horizontal (spring point -> mass)
     1  phi        [rad]  spring angle between the bar and the spring point -> rim center line
     2  theta_dot  [rad/time]  rate of theta
     3  phi_dot    [rad/time]  rate of phi
     4  t          [time]  time since touchdown
     5  W          [mass length^2/time^2]  work of the non-conservative forces since touchdown

Parameter vector p (PARAM_NAMES):
     0  m          [mass]  point mass
     1  g          [length/time^2]  gravitational acceleration
     2  r          [length]  rim radius
     3  l          [length]  bar length, spring point to mass
     4  k_t        [mass length^2/time^2/rad]  torsion spring stiffness
     5  c_t        [mass length^2/time/rad]  viscous damping of the torsion spring
     6  tau_0      [mass length^2/time^2]  constant part of the stance hip torque
     7  tau_1      [mass length^2/time^2]  amplitude of the clock-driven part of the hip torque
     8  omega_h    [rad/time]  clock rate of the hip torque, from touchdown

Parameter bounds and dimensionless defaults:
    m          > 0   default 1.0
    g          > 0   default 1.0
    r          > 0   default 0.5
    l          > 0   default 0.5466666666666667
    k_t        > 0   default None
    c_t        >= 0  default 0.0
    tau_0      >= 0  default 0.0
    tau_1      >= 0  default 0.0
    omega_h    >= 0  default 3.141592653589793

Relations:
    l < 2 r (the mass lies on the rim in the natural configuration)

Derived groups (GROUPS):
    l_over_r   [1]  bar length over rim radius (sets l)
    phi0       [rad]  natural spring angle, cos(phi0) = l / (2 r)
    l0         [length]  rest length of the equivalent linear spring, 2 r
    kt_tilde   [1]  dimensionless torsion stiffness k_t / (m g l0) (sets k_t)
    k10        [mass/time^2]  equivalent linear stiffness k10% (eq. 18-20)
    k10_tilde  [1]  dimensionless k10% l0 / (m g), the paper's figure axes (sets k_t)
    ct_tilde   [1]  dimensionless torsion damping c_t / (m g l0 sqrt(l0/g)) (sets c_t)
    zeta       [1]  damping ratio c_t / (2 sqrt(k_t m l0^2)) of the torsion spring
    tau0_tilde [1]  dimensionless constant hip torque tau_0 / (m g l0) (sets tau_0)
    tau1_tilde [1]  dimensionless clock-driven hip torque tau_1 / (m g l0) (sets tau_1)
    omega_tilde [1]  dimensionless clock rate omega_h sqrt(l0/g) (sets omega_h)

Leg guards (positive while the leg carries load):
     0  height of the spring point above the ground / r
     1  (distance of P_T from the contact -> mass line) |CM| / (r l)

Functions (casadi.Function, named inputs and outputs):
    stance_ode(x, p) -> xdot: x' = f(x, p) in stance, eq. (10)-(11) with the forces -dD/dq̇ + Q; the time since touchdown t' = 1 and the work W' = P
    energy(x, p) -> E, T, V: total mechanical energy E = T + V (kinetic + gravity + spring)
    power(x, p) -> P: power P = (Q - dD/dq̇) . q̇ of the non-conservative forces (0 for a conservative model)
    work(x, p) -> W: work W of the non-conservative forces since touchdown: E(x) - E(touchdown) = W
    com(x, p) -> pos, vel: mass position (stance ground frame) and velocity
    contact(x, p) -> x_c: ground x of the contact point, same frame as com
    touchdown(v, alpha, beta, p) -> x: stance state at touchdown from speed v, angle alpha, landing angle beta, eq. (13)
    touchdown_height(beta, p) -> z: mass height at touchdown for landing angle beta
    velocity_jacobian(x, p) -> J: J = d(x, z)/dq, the matrix of eq. (13): (xd, zd) = J q̇
    liftoff_guard(x, p) -> guard, rate: zero at lift-off (spring back at rest), negative in compression; and its rate
    leg_guard(x, p) -> guard: positive while the leg can carry load; zero in a singular leg configuration
    grf(x, p) -> f: ground reaction force on the leg (fx, fz)
    mass_matrix(x, p) -> M: stance mass matrix M(q) of eq. (10)
    scales(p) -> mass, gravity, length: mass, gravity and length scale of the dimensionless analysis
    relations(p) -> c: parameter relations, each positive when it holds
    groups(p) -> g: derived groups of the parameters (GROUPS)
    solve_l_over_r(value, p) -> l: the parameter l that gives l_over_r = value
    solve_kt_tilde(value, p) -> k_t: the parameter k_t that gives kt_tilde = value
    solve_k10_tilde(value, p) -> k_t: the parameter k_t that gives k10_tilde = value
    solve_ct_tilde(value, p) -> c_t: the parameter c_t that gives ct_tilde = value
    solve_tau0_tilde(value, p) -> tau_0: the parameter tau_0 that gives tau0_tilde = value
    solve_tau1_tilde(value, p) -> tau_1: the parameter tau_1 that gives tau1_tilde = value
    solve_omega_tilde(value, p) -> omega_h: the parameter omega_h that gives omega_tilde = value
    from_robot(robot) -> p: model parameters p from the robot's quantities (ROBOT_FIELDS, SI)
    hip(x, xdot, beta, robot) -> q, qd, qdd: anchor hip angle q [rad], its rate and acceleration from the stance state x and xdot = stance_ode(x)
    anchor_landing_angle(beta, robot) -> beta_anchor: the anchor leg's landing angle of the same touchdown geometry [rad]
"""
import casadi as ca

NAME = "damped_rslip"
STATE_NAMES = ('theta', 'phi', 'theta_dot', 'phi_dot', 't', 'W')
STATE_UNITS = ('rad', 'rad', 'rad/time', 'rad/time', 'time', 'mass length^2/time^2')
#: generalized coordinates: x = (q, q̇) or, for a non-conservative model, (q, q̇, t, W)
NQ = 2
#: no dissipation and no generalized force: energy is conserved in stance (else W balances it)
CONSERVATIVE = False
PARAM_NAMES = ('m', 'g', 'r', 'l', 'k_t', 'c_t', 'tau_0', 'tau_1', 'omega_h')
PARAM_UNITS = ('mass', 'length/time^2', 'length', 'length', 'mass length^2/time^2/rad', 'mass length^2/time/rad', 'mass length^2/time^2', 'mass length^2/time^2', 'rad/time')
LEG_GUARDS = ('height of the spring point above the ground / r', '(distance of P_T from the contact -> mass line) |CM| / (r l)')
FUNCTIONS = ('stance_ode', 'energy', 'power', 'work', 'com', 'contact', 'touchdown', 'touchdown_height', 'velocity_jacobian', 'liftoff_guard', 'leg_guard', 'grf', 'mass_matrix', 'scales', 'relations', 'groups', 'solve_l_over_r', 'solve_kt_tilde', 'solve_k10_tilde', 'solve_ct_tilde', 'solve_tau0_tilde', 'solve_tau1_tilde', 'solve_omega_tilde', 'from_robot', 'hip', 'anchor_landing_angle')
LABEL = 'damped R-SLIP'
#: (name, unit, bound, dimensionless default, description) per parameter, in p order
PARAMS = (('m', 'mass', 'positive', 1.0, 'point mass'), ('g', 'length/time^2', 'positive', 1.0, 'gravitational acceleration'), ('r', 'length', 'positive', 0.5, 'rim radius'), ('l', 'length', 'positive', 0.5466666666666667, 'bar length, spring point to mass'), ('k_t', 'mass length^2/time^2/rad', 'positive', None, 'torsion spring stiffness'), ('c_t', 'mass length^2/time/rad', 'nonnegative', 0.0, 'viscous damping of the torsion spring'), ('tau_0', 'mass length^2/time^2', 'nonnegative', 0.0, 'constant part of the stance hip torque'), ('tau_1', 'mass length^2/time^2', 'nonnegative', 0.0, 'amplitude of the clock-driven part of the hip torque'), ('omega_h', 'rad/time', 'nonnegative', 3.141592653589793, 'clock rate of the hip torque, from touchdown'))
#: conditions on p; relations(p) is positive where each holds
RELATIONS = ('l < 2 r (the mass lies on the rim in the natural configuration)',)
#: (name, unit, description, parameter it sets or None) per derived group; groups(p) in this order
GROUPS = (('l_over_r', '1', 'bar length over rim radius', 'l'), ('phi0', 'rad', 'natural spring angle, cos(phi0) = l / (2 r)', None), ('l0', 'length', 'rest length of the equivalent linear spring, 2 r', None), ('kt_tilde', '1', 'dimensionless torsion stiffness k_t / (m g l0)', 'k_t'), ('k10', 'mass/time^2', 'equivalent linear stiffness k10% (eq. 18-20)', None), ('k10_tilde', '1', "dimensionless k10% l0 / (m g), the paper's figure axes", 'k_t'), ('ct_tilde', '1', 'dimensionless torsion damping c_t / (m g l0 sqrt(l0/g))', 'c_t'), ('zeta', '1', 'damping ratio c_t / (2 sqrt(k_t m l0^2)) of the torsion spring', None), ('tau0_tilde', '1', 'dimensionless constant hip torque tau_0 / (m g l0)', 'tau_0'), ('tau1_tilde', '1', 'dimensionless clock-driven hip torque tau_1 / (m g l0)', 'tau_1'), ('omega_tilde', '1', 'dimensionless clock rate omega_h sqrt(l0/g)', 'omega_h'))
#: the name of the length unit of the dimensionless analysis (a group or the length scale's expression)
LENGTH_UNIT = 'l0'
FIGURE_STIFFNESS = 'k10_tilde'
FIGURE_STIFFNESS_TEX = '$\\tilde k_{10\\%}$'
HIP_MAP = 'q = theta (the bar angle of the R-SLIP); body level (section 7)'
#: (name, SI unit, description) of the robot quantities from_robot(robot) takes
ROBOT_FIELDS = (('mass', 'kg', 'body mass'), ('radius', 'm', 'leg rim radius'), ('bar', 'm', 'bar length, hip to spring point'), ('k_t', 'N m/rad', 'torsion stiffness of one tripod (three legs)'), ('g', 'm/s^2', 'gravitational acceleration'))


def _build(name, inputs, outputs, body):
    syms = [ca.SX.sym(n, k) for n, k in inputs]
    return ca.Function(name, syms, body(*syms), [n for n, _ in inputs], outputs)


def _stance_ode(x, p):
    """x' = f(x, p) in stance, eq. (10)-(11) with the forces -dD/dq̇ + Q; the time since touchdown t' = 1 and the work W' = P"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    w0 = r**2
    w1 = 2*m
    w2 = w0*w1
    w3 = phi - theta
    w4 = w2 + w2*ca.sin(w3)
    w5 = tau_1*ca.sin(t*omega_h)
    w6 = ca.cos(theta)
    w7 = w6*l
    w8 = ca.cos(w3)
    w9 = w8*r
    w10 = g*m
    w11 = -2*theta_dot
    w12 = phi_dot + w11
    w13 = ca.sin(phi)
    w14 = l*r
    w15 = w13*w14
    w16 = w11 + 2*phi_dot
    w17 = w0*w8
    w18 = -w16*w17
    w19 = phi_dot*m
    w20 = w7*r
    w21 = theta_dot*m
    w22 = -theta_dot**2 + phi_dot*theta_dot
    w23 = w17*(phi_dot - theta_dot)**2
    w24 = -w5 - tau_0 + m*(-w23 - w20*w22) - w10*(w7 - w9) - w19*(w18 - w12*w15) - w21*(-w18 - w12*w20)
    w25 = ca.sin(theta)
    w26 = w14*m
    w27 = ca.cos(phi)
    w28 = w4 + w25*w26 - w26*w27
    w29 = w16*w17
    w30 = m*(w23 - w15*w22) - phi_dot*c_t - w10*w9 - w19*(w29 - theta_dot*w15) - w21*(-w29 - theta_dot*w20) - k_t*(-2*ca.acos(l/(2*r)) + 2*phi)/2
    w31 = l**2
    w32 = 1/(w0*w31*m**2*(1 + w13**2 - w25**2 + 2*w13*w6))
    w33 = w1*w14
    xdot = ca.vertcat(theta_dot, phi_dot, w32*(w24*w4 + w28*w30), w32*(w24*w28 + w30*(w4 + w25*w33 + w31*m - w27*w33)), 1, -theta_dot*w5 - theta_dot*tau_0 - c_t*phi_dot**2)
    return [xdot]


stance_ode = _build("stance_ode", [("x", 6), ("p", 9)], ["xdot"], _stance_ode)


def _energy(x, p):
    """total mechanical energy E = T + V (kinetic + gravity + spring)"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    w0 = theta_dot**2
    w1 = ca.sin(phi - theta)
    w2 = ca.sin(theta)
    w3 = m*(w0*l**2/2 + r**2*(phi_dot - theta_dot)**2*(1 + w1) + l*r*(-w0 + phi_dot*theta_dot)*(-w2 + ca.cos(phi)))
    w4 = k_t*(-phi + ca.acos(l/(2*r)))**2/2 + g*m*(r + w1*r + w2*l)
    E = ca.vertcat(w3 + w4)
    T = ca.vertcat(w3)
    V = ca.vertcat(w4)
    return [E, T, V]


energy = _build("energy", [("x", 6), ("p", 9)], ["E", "T", "V"], _energy)


def _power(x, p):
    """power P = (Q - dD/dq̇) . q̇ of the non-conservative forces (0 for a conservative model)"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    P = ca.vertcat(-theta_dot*tau_0 - c_t*phi_dot**2 - theta_dot*tau_1*ca.sin(t*omega_h))
    return [P]


power = _build("power", [("x", 6), ("p", 9)], ["P"], _power)


def _work(x, p):
    """work W of the non-conservative forces since touchdown: E(x) - E(touchdown) = W"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    W = ca.vertcat(W)
    return [W]


work = _build("work", [("x", 6), ("p", 9)], ["W"], _work)


def _com(x, p):
    """mass position (stance ground frame) and velocity"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    w0 = phi - theta
    w1 = r*ca.cos(w0)
    w2 = -w1 + l*ca.cos(theta)
    w3 = r + r*ca.sin(w0)
    w4 = w3 + l*ca.sin(theta)
    pos = ca.vertcat(w2 + w0*r, w4)
    vel = ca.vertcat(phi_dot*w3 - theta_dot*w4, phi_dot*w1 + theta_dot*w2)
    return [pos, vel]


com = _build("com", [("x", 6), ("p", 9)], ["pos", "vel"], _com)


def _contact(x, p):
    """ground x of the contact point, same frame as com"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    x_c = ca.vertcat(r*(phi - theta))
    return [x_c]


contact = _build("contact", [("x", 6), ("p", 9)], ["x_c"], _contact)


def _touchdown(v, alpha, beta, p):
    """stance state at touchdown from speed v, angle alpha, landing angle beta, eq. (13)"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    w0 = ca.acos(l/(2*r))
    w1 = beta + w0
    w2 = beta + 2*w0
    w3 = r*ca.cos(w2)
    w4 = v*ca.cos(alpha)
    w5 = ca.sin(w2)
    w6 = w5*r
    w7 = v*ca.sin(alpha)
    w8 = l*ca.cos(w1)
    w9 = l*ca.sin(w1)
    w10 = 1/(w3*w9 + w8*r - w6*w8)
    x = ca.vertcat(ca.pi - w1, w0, w10*(-w3*w4 - w7*(w6 - r)), w10*(w4*(w8 - w3) - w7*(-w9 - r + w5*r)), 0, 0)
    return [x]


touchdown = _build("touchdown", [("v", 1), ("alpha", 1), ("beta", 1), ("p", 9)], ["x"], _touchdown)


def _touchdown_height(beta, p):
    """mass height at touchdown for landing angle beta"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    w0 = ca.acos(l/(2*r))
    z = ca.vertcat(r + l*ca.sin(beta + w0) - r*ca.sin(beta + 2*w0))
    return [z]


touchdown_height = _build("touchdown_height", [("beta", 1), ("p", 9)], ["z"], _touchdown_height)


def _velocity_jacobian(x, p):
    """J = d(x, z)/dq, the matrix of eq. (13): (xd, zd) = J q̇"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    w0 = phi - theta
    w1 = r + r*ca.sin(w0)
    w2 = r*ca.cos(w0)
    J = ca.vertcat(ca.horzcat(-w1 - l*ca.sin(theta), w1), ca.horzcat(-w2 + l*ca.cos(theta), w2))
    return [J]


velocity_jacobian = _build("velocity_jacobian", [("x", 6), ("p", 9)], ["J"], _velocity_jacobian)


def _liftoff_guard(x, p):
    """zero at lift-off (spring back at rest), negative in compression; and its rate"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    w0 = 1/k_t
    w1 = phi_dot*c_t
    w2 = ca.acos(l/(2*r))
    w3 = l**2
    w4 = r**2
    w5 = ca.sin(phi)
    w6 = ca.cos(theta)
    w7 = ca.sin(theta)
    w8 = l*r
    w9 = w8*m
    w10 = ca.cos(phi)
    w11 = 2*m
    w12 = w11*w4
    w13 = phi - theta
    w14 = w12 + w12*ca.sin(w13)
    w15 = w6*l
    w16 = ca.cos(w13)
    w17 = w16*r
    w18 = g*m
    w19 = -2*theta_dot
    w20 = phi_dot + w19
    w21 = w5*w8
    w22 = w19 + 2*phi_dot
    w23 = w16*w4
    w24 = -w22*w23
    w25 = phi_dot*m
    w26 = w15*r
    w27 = theta_dot*m
    w28 = -theta_dot**2 + phi_dot*theta_dot
    w29 = w23*(phi_dot - theta_dot)**2
    w30 = w11*w8
    w31 = w22*w23
    guard = ca.vertcat(phi - w2 + w0*w1)
    rate = ca.vertcat(phi_dot + w0*c_t*((w14 + w7*w9 - w10*w9)*(-tau_0 + m*(-w29 - w26*w28) - w18*(w15 - w17) - w25*(w24 - w20*w21) - w27*(-w24 - w20*w26) - tau_1*ca.sin(t*omega_h)) + (w14 + w3*m + w30*w7 - w10*w30)*(-w1 + m*(w29 - w21*w28) - w17*w18 - w25*(w31 - theta_dot*w21) - w27*(-w31 - theta_dot*w26) - k_t*(-2*w2 + 2*phi)/2))/(w3*w4*m**2*(1 + w5**2 - w7**2 + 2*w5*w6)))
    return [guard, rate]


liftoff_guard = _build("liftoff_guard", [("x", 6), ("p", 9)], ["guard", "rate"], _liftoff_guard)


def _leg_guard(x, p):
    """positive while the leg can carry load; zero in a singular leg configuration"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    guard = ca.vertcat(1 + ca.sin(phi - theta), ca.cos(theta) + ca.sin(phi))
    return [guard]


leg_guard = _build("leg_guard", [("x", 6), ("p", 9)], ["guard"], _leg_guard)


def _grf(x, p):
    """ground reaction force on the leg (fx, fz)"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    w0 = phi - theta
    w1 = ca.cos(w0)
    w2 = w1*r
    w3 = phi_dot*w2
    w4 = ca.cos(theta)
    w5 = w4*l
    w6 = w5 - w1*r
    w7 = ca.sin(theta)
    w8 = w7*l
    w9 = ca.sin(w0)
    w10 = w9*r
    w11 = w10 + r
    w12 = r**2
    w13 = 2*m
    w14 = w12*w13
    w15 = w14 + w14*w9
    w16 = g*m
    w17 = -2*theta_dot
    w18 = phi_dot + w17
    w19 = ca.sin(phi)
    w20 = w19*l*r
    w21 = w17 + 2*phi_dot
    w22 = w1*w12
    w23 = -w21*w22
    w24 = phi_dot*m
    w25 = w5*r
    w26 = theta_dot*m
    w27 = -theta_dot**2 + phi_dot*theta_dot
    w28 = w22*(phi_dot - theta_dot)**2
    w29 = -tau_0 + m*(-w28 - w25*w27) - w16*w6 - w24*(w23 - w18*w20) - w26*(-w23 - w18*w25) - tau_1*ca.sin(t*omega_h)
    w30 = m*r
    w31 = l*ca.cos(phi)
    w32 = w15 + w30*w8 - w30*w31
    w33 = 1/r
    w34 = w21*w22
    w35 = m*(w28 - w20*w27) - phi_dot*c_t - w16*w2 - w24*(w34 - theta_dot*w20) - w26*(-w34 - theta_dot*w25) - k_t*(-2*ca.acos(w33*l/2) + 2*phi)/2
    w36 = l**2
    w37 = 1/w36
    w38 = m**(-2)
    w39 = 1/(1 + w19**2 - w7**2 + 2*w19*w4)
    w40 = w37*w38*w39/w12
    w41 = w40*(w15*w29 + w32*w35)
    w42 = w13*r
    w43 = w29*w32 + w35*(w15 + w36*m + w42*w8 - w31*w42)
    w44 = phi_dot*w10
    f = ca.vertcat(m*(phi_dot*(w3 - theta_dot*w2) + theta_dot*(-w3 - theta_dot*w6) + w41*(-w11 - w8) + w11*w40*w43), m*(g + phi_dot*(-w44 + theta_dot*w9*r) + theta_dot*(w44 + theta_dot*(-w10 - w8)) + w41*w6 + w1*w33*w37*w38*w39*w43))
    return [f]


grf = _build("grf", [("x", 6), ("p", 9)], ["f"], _grf)


def _mass_matrix(x, p):
    """stance mass matrix M(q) of eq. (10)"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    w0 = ca.cos(phi)
    w1 = 2*m
    w2 = l*r
    w3 = w1*w2
    w4 = ca.sin(theta)
    w5 = w1*r**2
    w6 = w5 + w5*ca.sin(phi - theta)
    w7 = -w6 - w2*w4*m + w0*l*m*r
    M = ca.vertcat(ca.horzcat(w6 + w3*w4 + m*l**2 - w0*w3, w7), ca.horzcat(w7, w6))
    return [M]


mass_matrix = _build("mass_matrix", [("x", 6), ("p", 9)], ["M"], _mass_matrix)


def _scales(p):
    """mass, gravity and length scale of the dimensionless analysis"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    mass = ca.vertcat(m)
    gravity = ca.vertcat(g)
    length = ca.vertcat(2*r)
    return [mass, gravity, length]


scales = _build("scales", [("p", 9)], ["mass", "gravity", "length"], _scales)


def _relations(p):
    """parameter relations, each positive when it holds"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    c = ca.vertcat(-l + 2*r)
    return [c]


relations = _build("relations", [("p", 9)], ["c"], _relations)


def _groups(p):
    """derived groups of the parameters (GROUPS)"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    w0 = 1/r
    w1 = w0*l
    w2 = 1/g
    w3 = 1/m
    w4 = w2*w3*k_t
    w5 = w0/2
    w6 = l**2
    w7 = r**2
    w8 = -w6 + 4*w7
    w9 = 1/(ca.sqrt(w8)*l)
    w10 = w9*(ca.pi/2 - ca.acos(19*w7*w9/50))/ca.sqrt(1 - 361*r**4/(2500*w6*w8))
    w11 = ca.sqrt(2)/ca.sqrt(g)
    w12 = c_t/4
    w13 = w2*w3*w5
    g = ca.vertcat(w1, ca.acos(w1/2), 2*r, w4*w5, 9*w10*k_t, 18*w10*w4*r, w11*w12*w3/r**((3/2)), w0*w12/(ca.sqrt(k_t)*ca.sqrt(m)), w13*tau_0, w13*tau_1, w11*omega_h*ca.sqrt(r))
    return [g]


groups = _build("groups", [("p", 9)], ["g"], _groups)


def _solve_l_over_r(value, p):
    """the parameter l that gives l_over_r = value"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    l = ca.vertcat(value*r)
    return [l]


solve_l_over_r = _build("solve_l_over_r", [("value", 1), ("p", 9)], ["l"], _solve_l_over_r)


def _solve_kt_tilde(value, p):
    """the parameter k_t that gives kt_tilde = value"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    k_t = ca.vertcat(2*value*g*m*r)
    return [k_t]


solve_kt_tilde = _build("solve_kt_tilde", [("value", 1), ("p", 9)], ["k_t"], _solve_kt_tilde)


def _solve_k10_tilde(value, p):
    """the parameter k_t that gives k10_tilde = value"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    w0 = l**2
    w1 = r**2
    w2 = w0 - 4*w1
    w3 = ca.sqrt(-w2)
    k_t = ca.vertcat(-value*w3*g*m*ca.sqrt((361*r**4 + 2500*l**4 - 10000*w0*w1)/w2)/(450*r*(-ca.pi + 2*ca.acos(19*w1/(50*w3*l)))))
    return [k_t]


solve_k10_tilde = _build("solve_k10_tilde", [("value", 1), ("p", 9)], ["k_t"], _solve_k10_tilde)


def _solve_ct_tilde(value, p):
    """the parameter c_t that gives ct_tilde = value"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    c_t = ca.vertcat(2*value*m*ca.sqrt(2)*ca.sqrt(g)*r**((3/2)))
    return [c_t]


solve_ct_tilde = _build("solve_ct_tilde", [("value", 1), ("p", 9)], ["c_t"], _solve_ct_tilde)


def _solve_tau0_tilde(value, p):
    """the parameter tau_0 that gives tau0_tilde = value"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    tau_0 = ca.vertcat(2*value*g*m*r)
    return [tau_0]


solve_tau0_tilde = _build("solve_tau0_tilde", [("value", 1), ("p", 9)], ["tau_0"], _solve_tau0_tilde)


def _solve_tau1_tilde(value, p):
    """the parameter tau_1 that gives tau1_tilde = value"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    tau_1 = ca.vertcat(2*value*g*m*r)
    return [tau_1]


solve_tau1_tilde = _build("solve_tau1_tilde", [("value", 1), ("p", 9)], ["tau_1"], _solve_tau1_tilde)


def _solve_omega_tilde(value, p):
    """the parameter omega_h that gives omega_tilde = value"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    omega_h = ca.vertcat(value*ca.sqrt(2)*ca.sqrt(g)/(2*ca.sqrt(r)))
    return [omega_h]


solve_omega_tilde = _build("solve_omega_tilde", [("value", 1), ("p", 9)], ["omega_h"], _solve_omega_tilde)


def _from_robot(robot):
    """model parameters p from the robot's quantities (ROBOT_FIELDS, SI)"""
    mass, radius, bar, k_t, g, = ca.vertsplit(robot)
    p = ca.vertcat(mass, g, radius, bar, k_t, 0, 0, 0, ca.pi*ca.sqrt(2)*ca.sqrt(g)/(2*ca.sqrt(radius)))
    return [p]


from_robot = _build("from_robot", [("robot", 5)], ["p"], _from_robot)


def _hip(x, xdot, beta, robot):
    """anchor hip angle q [rad], its rate and acceleration from the stance state x and xdot = stance_ode(x)"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    xdot0, xdot1, xdot2, xdot3, xdot4, xdot5, = ca.vertsplit(xdot)
    mass, radius, bar, k_t, g, = ca.vertsplit(robot)
    q = ca.vertcat(theta)
    qd = ca.vertcat(theta_dot)
    qdd = ca.vertcat(xdot2)
    return [q, qd, qdd]


hip = _build("hip", [("x", 6), ("xdot", 6), ("beta", 1), ("robot", 5)], ["q", "qd", "qdd"], _hip)


def _anchor_landing_angle(beta, robot):
    """the anchor leg's landing angle of the same touchdown geometry [rad]"""
    mass, radius, bar, k_t, g, = ca.vertsplit(robot)
    beta_anchor = ca.vertcat(beta)
    return [beta_anchor]


anchor_landing_angle = _build("anchor_landing_angle", [("beta", 1), ("robot", 5)], ["beta_anchor"], _anchor_landing_angle)
