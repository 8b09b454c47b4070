# generated from derive/models/rslip.py by `python -m derive` (sympy 1.14.0) -- do not edit;
# regenerate with `python -m derive`. Source sha256: c46b4b2cddae671cf1f5c90ac6d77acce60c12c5f2ae627429352b0fea7ad3ea
r"""R-SLIP: rolling spring-loaded inverted pendulum (Huang et al. 2014, section 3).

A point mass m sits on a rigid bar of length l. The bar's other end is a torsion spring P_T
(stiffness k_t) fixed on the rim of a rigid circular foot of radius r, which rolls on the
ground without slipping::

                 m  (x_s, z_s)
                  \
                   \ l            theta: angle of the bar from the horizontal
                    \             phi:   angle between the bar and P_T -> C
                     P_T  torsion spring k_t, at rest when phi = phi0
                   /   '.
                  |  C  |   rim radius r, rolls on the ground
                   '.__.'
                 ------*------- ground, contact point below C

Natural configuration: the mass lies on the rim, cos(phi0) = l / (2 r). At touchdown (eq. 13)
theta = pi - phi0 - beta and phi = phi0: the mass is on the rim at angle beta above the
horizontal, behind the rim's center. Lift-off: phi back at phi0 (zero ground force, eq. 14).

State vector x (STATE_NAMES):
     0  theta      [rad]  bar angle from the horizontal (spring point -> mass)
     1  phi        [rad]  spring angle between the bar and the spring point -> rim center line
     2  theta_dot  [rad/time]  rate of theta
     3  phi_dot    [rad/time]  rate of phi

Parameter vector p (PARAM_NAMES):
     0  m          [mass]  point mass
     1  g          [length/time^2]  gravitational acceleration
     2  r          [length]  rim radius
     3  l          [length]  bar length, spring point to mass
     4  k_t        [mass length^2/time^2/rad]  torsion spring stiffness

Parameter bounds and dimensionless defaults:
    m          > 0   default 1.0
    g          > 0   default 1.0
    r          > 0   default 0.5
    l          > 0   default 0.5466666666666667
    k_t        > 0   default None

Relations:
    l < 2 r (the mass lies on the rim in the natural configuration)

Derived groups (GROUPS):
    l_over_r   [1]  bar length over rim radius (sets l)
    phi0       [rad]  natural spring angle, cos(phi0) = l / (2 r)
    l0         [length]  rest length of the equivalent linear spring, 2 r
    kt_tilde   [1]  dimensionless torsion stiffness k_t / (m g l0) (sets k_t)
    k10        [mass/time^2]  equivalent linear stiffness k10% (eq. 18-20)
    k10_tilde  [1]  dimensionless k10% l0 / (m g), the paper's figure axes (sets k_t)

Leg guards (positive while the leg carries load):
     0  height of the spring point above the ground / r
     1  (distance of P_T from the contact -> mass line) |CM| / (r l)

Functions (casadi.Function, named inputs and outputs):
    stance_ode(x, p) -> xdot: x' = f(x, p) in stance, eq. (10)-(11)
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
    from_robot(robot) -> p: model parameters p from the robot's quantities (ROBOT_FIELDS, SI)
    hip(x, xdot, beta, robot) -> q, qd, qdd: anchor hip angle q [rad], its rate and acceleration from the stance state x and xdot = stance_ode(x)
    anchor_landing_angle(beta, robot) -> beta_anchor: the anchor leg's landing angle of the same touchdown geometry [rad]
"""
import casadi as ca

NAME = "rslip"
STATE_NAMES = ('theta', 'phi', 'theta_dot', 'phi_dot')
STATE_UNITS = ('rad', 'rad', 'rad/time', 'rad/time')
#: generalized coordinates: x = (q, q̇) or, for a non-conservative model, (q, q̇, t, W)
NQ = 2
#: no dissipation and no generalized force: energy is conserved in stance (else W balances it)
CONSERVATIVE = True
PARAM_NAMES = ('m', 'g', 'r', 'l', 'k_t')
PARAM_UNITS = ('mass', 'length/time^2', 'length', 'length', 'mass length^2/time^2/rad')
LEG_GUARDS = ('height of the spring point above the ground / r', '(distance of P_T from the contact -> mass line) |CM| / (r l)')
FUNCTIONS = ('stance_ode', 'energy', 'power', 'work', 'com', 'contact', 'touchdown', 'touchdown_height', 'velocity_jacobian', 'liftoff_guard', 'leg_guard', 'grf', 'mass_matrix', 'scales', 'relations', 'groups', 'solve_l_over_r', 'solve_kt_tilde', 'solve_k10_tilde', 'from_robot', 'hip', 'anchor_landing_angle')
LABEL = 'R-SLIP'
#: (name, unit, bound, dimensionless default, description) per parameter, in p order
PARAMS = (('m', 'mass', 'positive', 1.0, 'point mass'), ('g', 'length/time^2', 'positive', 1.0, 'gravitational acceleration'), ('r', 'length', 'positive', 0.5, 'rim radius'), ('l', 'length', 'positive', 0.5466666666666667, 'bar length, spring point to mass'), ('k_t', 'mass length^2/time^2/rad', 'positive', None, 'torsion spring stiffness'))
#: conditions on p; relations(p) is positive where each holds
RELATIONS = ('l < 2 r (the mass lies on the rim in the natural configuration)',)
#: (name, unit, description, parameter it sets or None) per derived group; groups(p) in this order
GROUPS = (('l_over_r', '1', 'bar length over rim radius', 'l'), ('phi0', 'rad', 'natural spring angle, cos(phi0) = l / (2 r)', None), ('l0', 'length', 'rest length of the equivalent linear spring, 2 r', None), ('kt_tilde', '1', 'dimensionless torsion stiffness k_t / (m g l0)', 'k_t'), ('k10', 'mass/time^2', 'equivalent linear stiffness k10% (eq. 18-20)', None), ('k10_tilde', '1', "dimensionless k10% l0 / (m g), the paper's figure axes", 'k_t'))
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
    """x' = f(x, p) in stance, eq. (10)-(11)"""
    theta, phi, theta_dot, phi_dot, = ca.vertsplit(x)
    m, g, r, l, k_t, = ca.vertsplit(p)
    w0 = r**2
    w1 = 2*m
    w2 = w0*w1
    w3 = phi - theta
    w4 = w2 + w2*ca.sin(w3)
    w5 = ca.cos(theta)
    w6 = w5*l
    w7 = ca.cos(w3)
    w8 = w7*r
    w9 = g*m
    w10 = -2*theta_dot
    w11 = phi_dot + w10
    w12 = ca.sin(phi)
    w13 = l*r
    w14 = w12*w13
    w15 = w10 + 2*phi_dot
    w16 = w0*w7
    w17 = -w15*w16
    w18 = phi_dot*m
    w19 = w6*r
    w20 = theta_dot*m
    w21 = -theta_dot**2 + phi_dot*theta_dot
    w22 = w16*(phi_dot - theta_dot)**2
    w23 = m*(-w22 - w19*w21) - w18*(w17 - w11*w14) - w20*(-w17 - w11*w19) - w9*(w6 - w8)
    w24 = ca.sin(theta)
    w25 = w13*m
    w26 = ca.cos(phi)
    w27 = w4 + w24*w25 - w25*w26
    w28 = w15*w16
    w29 = m*(w22 - w14*w21) - w18*(w28 - theta_dot*w14) - w20*(-w28 - theta_dot*w19) - w8*w9 - k_t*(-2*ca.acos(l/(2*r)) + 2*phi)/2
    w30 = l**2
    w31 = 1/(w0*w30*m**2*(1 + w12**2 - w24**2 + 2*w12*w5))
    w32 = w1*w13
    xdot = ca.vertcat(theta_dot, phi_dot, w31*(w23*w4 + w27*w29), w31*(w23*w27 + w29*(w4 + w24*w32 + w30*m - w26*w32)))
    return [xdot]


stance_ode = _build("stance_ode", [("x", 4), ("p", 5)], ["xdot"], _stance_ode)


def _energy(x, p):
    """total mechanical energy E = T + V (kinetic + gravity + spring)"""
    theta, phi, theta_dot, phi_dot, = ca.vertsplit(x)
    m, g, r, l, k_t, = ca.vertsplit(p)
    w0 = theta_dot**2
    w1 = ca.sin(phi - theta)
    w2 = ca.sin(theta)
    w3 = m*(w0*l**2/2 + r**2*(phi_dot - theta_dot)**2*(1 + w1) + l*r*(-w0 + phi_dot*theta_dot)*(-w2 + ca.cos(phi)))
    w4 = k_t*(-phi + ca.acos(l/(2*r)))**2/2 + g*m*(r + w1*r + w2*l)
    E = ca.vertcat(w3 + w4)
    T = ca.vertcat(w3)
    V = ca.vertcat(w4)
    return [E, T, V]


energy = _build("energy", [("x", 4), ("p", 5)], ["E", "T", "V"], _energy)


def _power(x, p):
    """power P = (Q - dD/dq̇) . q̇ of the non-conservative forces (0 for a conservative model)"""
    theta, phi, theta_dot, phi_dot, = ca.vertsplit(x)
    m, g, r, l, k_t, = ca.vertsplit(p)
    P = ca.vertcat(0)
    return [P]


power = _build("power", [("x", 4), ("p", 5)], ["P"], _power)


def _work(x, p):
    """work W of the non-conservative forces since touchdown: E(x) - E(touchdown) = W"""
    theta, phi, theta_dot, phi_dot, = ca.vertsplit(x)
    m, g, r, l, k_t, = ca.vertsplit(p)
    W = ca.vertcat(0)
    return [W]


work = _build("work", [("x", 4), ("p", 5)], ["W"], _work)


def _com(x, p):
    """mass position (stance ground frame) and velocity"""
    theta, phi, theta_dot, phi_dot, = ca.vertsplit(x)
    m, g, r, l, k_t, = ca.vertsplit(p)
    w0 = phi - theta
    w1 = r*ca.cos(w0)
    w2 = -w1 + l*ca.cos(theta)
    w3 = r + r*ca.sin(w0)
    w4 = w3 + l*ca.sin(theta)
    pos = ca.vertcat(w2 + w0*r, w4)
    vel = ca.vertcat(phi_dot*w3 - theta_dot*w4, phi_dot*w1 + theta_dot*w2)
    return [pos, vel]


com = _build("com", [("x", 4), ("p", 5)], ["pos", "vel"], _com)


def _contact(x, p):
    """ground x of the contact point, same frame as com"""
    theta, phi, theta_dot, phi_dot, = ca.vertsplit(x)
    m, g, r, l, k_t, = ca.vertsplit(p)
    x_c = ca.vertcat(r*(phi - theta))
    return [x_c]


contact = _build("contact", [("x", 4), ("p", 5)], ["x_c"], _contact)


def _touchdown(v, alpha, beta, p):
    """stance state at touchdown from speed v, angle alpha, landing angle beta, eq. (13)"""
    m, g, r, l, k_t, = ca.vertsplit(p)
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
    x = ca.vertcat(ca.pi - w1, w0, w10*(-w3*w4 - w7*(w6 - r)), w10*(w4*(w8 - w3) - w7*(-w9 - r + w5*r)))
    return [x]


touchdown = _build("touchdown", [("v", 1), ("alpha", 1), ("beta", 1), ("p", 5)], ["x"], _touchdown)


def _touchdown_height(beta, p):
    """mass height at touchdown for landing angle beta"""
    m, g, r, l, k_t, = ca.vertsplit(p)
    w0 = ca.acos(l/(2*r))
    z = ca.vertcat(r + l*ca.sin(beta + w0) - r*ca.sin(beta + 2*w0))
    return [z]


touchdown_height = _build("touchdown_height", [("beta", 1), ("p", 5)], ["z"], _touchdown_height)


def _velocity_jacobian(x, p):
    """J = d(x, z)/dq, the matrix of eq. (13): (xd, zd) = J q̇"""
    theta, phi, theta_dot, phi_dot, = ca.vertsplit(x)
    m, g, r, l, k_t, = ca.vertsplit(p)
    w0 = phi - theta
    w1 = r + r*ca.sin(w0)
    w2 = r*ca.cos(w0)
    J = ca.vertcat(ca.horzcat(-w1 - l*ca.sin(theta), w1), ca.horzcat(-w2 + l*ca.cos(theta), w2))
    return [J]


velocity_jacobian = _build("velocity_jacobian", [("x", 4), ("p", 5)], ["J"], _velocity_jacobian)


def _liftoff_guard(x, p):
    """zero at lift-off (spring back at rest), negative in compression; and its rate"""
    theta, phi, theta_dot, phi_dot, = ca.vertsplit(x)
    m, g, r, l, k_t, = ca.vertsplit(p)
    guard = ca.vertcat(phi - ca.acos(l/(2*r)))
    rate = ca.vertcat(phi_dot)
    return [guard, rate]


liftoff_guard = _build("liftoff_guard", [("x", 4), ("p", 5)], ["guard", "rate"], _liftoff_guard)


def _leg_guard(x, p):
    """positive while the leg can carry load; zero in a singular leg configuration"""
    theta, phi, theta_dot, phi_dot, = ca.vertsplit(x)
    m, g, r, l, k_t, = ca.vertsplit(p)
    guard = ca.vertcat(1 + ca.sin(phi - theta), ca.cos(theta) + ca.sin(phi))
    return [guard]


leg_guard = _build("leg_guard", [("x", 4), ("p", 5)], ["guard"], _leg_guard)


def _grf(x, p):
    """ground reaction force on the leg (fx, fz)"""
    theta, phi, theta_dot, phi_dot, = ca.vertsplit(x)
    m, g, r, l, k_t, = ca.vertsplit(p)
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
    w20 = l*r
    w21 = w19*w20
    w22 = w17 + 2*phi_dot
    w23 = w1*w12
    w24 = -w22*w23
    w25 = phi_dot*m
    w26 = w5*r
    w27 = theta_dot*m
    w28 = -theta_dot**2 + phi_dot*theta_dot
    w29 = w23*(phi_dot - theta_dot)**2
    w30 = m*(-w29 - w26*w28) - w16*w6 - w25*(w24 - w18*w21) - w27*(-w24 - w18*w26)
    w31 = w8*r
    w32 = w20*ca.cos(phi)
    w33 = w15 + w31*m - w32*m
    w34 = 1/r
    w35 = w22*w23
    w36 = m*(w29 - w21*w28) - w16*w2 - w25*(w35 - theta_dot*w21) - w27*(-w35 - theta_dot*w26) - k_t*(-2*ca.acos(w34*l/2) + 2*phi)/2
    w37 = l**2
    w38 = 1/w37
    w39 = m**(-2)
    w40 = 1/(1 + w19**2 - w7**2 + 2*w19*w4)
    w41 = w38*w39*w40/w12
    w42 = w41*(w15*w30 + w33*w36)
    w43 = w30*w33 + w36*(w15 + w13*w31 + w37*m - w13*w32)
    w44 = phi_dot*w10
    f = ca.vertcat(m*(phi_dot*(w3 - theta_dot*w2) + theta_dot*(-w3 - theta_dot*w6) + w42*(-w11 - w8) + w11*w41*w43), m*(g + phi_dot*(-w44 + theta_dot*w9*r) + theta_dot*(w44 + theta_dot*(-w10 - w8)) + w42*w6 + w1*w34*w38*w39*w40*w43))
    return [f]


grf = _build("grf", [("x", 4), ("p", 5)], ["f"], _grf)


def _mass_matrix(x, p):
    """stance mass matrix M(q) of eq. (10)"""
    theta, phi, theta_dot, phi_dot, = ca.vertsplit(x)
    m, g, r, l, k_t, = ca.vertsplit(p)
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


mass_matrix = _build("mass_matrix", [("x", 4), ("p", 5)], ["M"], _mass_matrix)


def _scales(p):
    """mass, gravity and length scale of the dimensionless analysis"""
    m, g, r, l, k_t, = ca.vertsplit(p)
    mass = ca.vertcat(m)
    gravity = ca.vertcat(g)
    length = ca.vertcat(2*r)
    return [mass, gravity, length]


scales = _build("scales", [("p", 5)], ["mass", "gravity", "length"], _scales)


def _relations(p):
    """parameter relations, each positive when it holds"""
    m, g, r, l, k_t, = ca.vertsplit(p)
    c = ca.vertcat(-l + 2*r)
    return [c]


relations = _build("relations", [("p", 5)], ["c"], _relations)


def _groups(p):
    """derived groups of the parameters (GROUPS)"""
    m, g, r, l, k_t, = ca.vertsplit(p)
    w0 = 1/r
    w1 = w0*l
    w2 = k_t/(g*m)
    w3 = l**2
    w4 = r**2
    w5 = -w3 + 4*w4
    w6 = 1/(ca.sqrt(w5)*l)
    w7 = w6*(ca.pi/2 - ca.acos(19*w4*w6/50))/ca.sqrt(1 - 361*r**4/(2500*w3*w5))
    g = ca.vertcat(w1, ca.acos(w1/2), 2*r, w0*w2/2, 9*w7*k_t, 18*w2*w7*r)
    return [g]


groups = _build("groups", [("p", 5)], ["g"], _groups)


def _solve_l_over_r(value, p):
    """the parameter l that gives l_over_r = value"""
    m, g, r, l, k_t, = ca.vertsplit(p)
    l = ca.vertcat(value*r)
    return [l]


solve_l_over_r = _build("solve_l_over_r", [("value", 1), ("p", 5)], ["l"], _solve_l_over_r)


def _solve_kt_tilde(value, p):
    """the parameter k_t that gives kt_tilde = value"""
    m, g, r, l, k_t, = ca.vertsplit(p)
    k_t = ca.vertcat(2*value*g*m*r)
    return [k_t]


solve_kt_tilde = _build("solve_kt_tilde", [("value", 1), ("p", 5)], ["k_t"], _solve_kt_tilde)


def _solve_k10_tilde(value, p):
    """the parameter k_t that gives k10_tilde = value"""
    m, g, r, l, k_t, = ca.vertsplit(p)
    w0 = l**2
    w1 = r**2
    w2 = w0 - 4*w1
    w3 = ca.sqrt(-w2)
    k_t = ca.vertcat(-value*w3*g*m*ca.sqrt((361*r**4 + 2500*l**4 - 10000*w0*w1)/w2)/(450*r*(-ca.pi + 2*ca.acos(19*w1/(50*w3*l)))))
    return [k_t]


solve_k10_tilde = _build("solve_k10_tilde", [("value", 1), ("p", 5)], ["k_t"], _solve_k10_tilde)


def _from_robot(robot):
    """model parameters p from the robot's quantities (ROBOT_FIELDS, SI)"""
    mass, radius, bar, k_t, g, = ca.vertsplit(robot)
    p = ca.vertcat(mass, g, radius, bar, k_t)
    return [p]


from_robot = _build("from_robot", [("robot", 5)], ["p"], _from_robot)


def _hip(x, xdot, beta, robot):
    """anchor hip angle q [rad], its rate and acceleration from the stance state x and xdot = stance_ode(x)"""
    theta, phi, theta_dot, phi_dot, = ca.vertsplit(x)
    xdot0, xdot1, xdot2, xdot3, = ca.vertsplit(xdot)
    mass, radius, bar, k_t, g, = ca.vertsplit(robot)
    q = ca.vertcat(theta)
    qd = ca.vertcat(theta_dot)
    qdd = ca.vertcat(xdot2)
    return [q, qd, qdd]


hip = _build("hip", [("x", 4), ("xdot", 4), ("beta", 1), ("robot", 5)], ["q", "qd", "qdd"], _hip)


def _anchor_landing_angle(beta, robot):
    """the anchor leg's landing angle of the same touchdown geometry [rad]"""
    mass, radius, bar, k_t, g, = ca.vertsplit(robot)
    beta_anchor = ca.vertcat(beta)
    return [beta_anchor]


anchor_landing_angle = _build("anchor_landing_angle", [("beta", 1), ("robot", 5)], ["beta_anchor"], _anchor_landing_angle)
