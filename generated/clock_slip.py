# generated from derive/models/clock_slip.py by `python -m derive` (sympy 1.14.0) -- do not edit;
# regenerate with `python -m derive`. Source sha256: c1b7e30aa2a53170f78cc6ba454bba502e6a05d28a222624bdfca56cfb32e0b5
r"""Clock-torqued SLIP: the SLIP (derive/models/slip.py) with a viscous leg damper c and a hip torque
from a PD law that tracks a clock (after Seipel & Holmes' clock-torqued spring-loaded leg)::

              m      tau(t) = k_p (psi_c(t) - psi) + k_d (omega_c - psi_dot)
               \     psi_c(t) = psi_c0 + omega_c t: the clock, restarted at each touchdown
                \  L: leg spring k and damper c, in parallel
                 \
             psi  \
      ------------ * ---- ground, foot at the origin

Forces beyond the spring: the Rayleigh dissipation D = c L_dot^2 / 2 and the generalized force
Q = (0, tau(t)) on (L, psi); tau > 0 turns the leg forward (psi grows over a forward stance).
Lift-off is where the leg force of the spring and damper together, k (l0 - L) - c L_dot, comes
back to zero while the leg lengthens (before L reaches l0). With c = k_p = k_d = 0 it is the SLIP.

State vector x (STATE_NAMES):
     0  L          [length]  leg length, foot to mass
     1  psi        [rad]  leg angle from the horizontal, behind the foot
     2  L_dot      [length/time]  rate of L
     3  psi_dot    [rad/time]  rate of psi
     4  t          [time]  time since touchdown
     5  W          [mass length^2/time^2]  work of the non-conservative forces since touchdown

Parameter vector p (PARAM_NAMES):
     0  m          [mass]  point mass
     1  g          [length/time^2]  gravitational acceleration
     2  l0         [length]  leg rest length
     3  k          [mass/time^2]  leg spring stiffness
     4  c          [mass/time]  viscous damping of the leg spring
     5  k_p        [mass length^2/time^2/rad]  proportional gain of the hip torque
     6  k_d        [mass length^2/time/rad]  derivative gain of the hip torque
     7  omega_c    [rad/time]  clock rate: the leg angle's reference speed
     8  psi_c0     [rad]  the clock's leg angle at touchdown

Parameter bounds and dimensionless defaults:
    m          > 0   default 1.0
    g          > 0   default 1.0
    l0         > 0   default 1.0
    k          > 0   default None
    c          >= 0  default 0.0
    k_p        >= 0  default 0.0
    k_d        >= 0  default 0.0
    omega_c    >= 0  default 1.0
    psi_c0     any   default 0.7853981633974483

Relations:
    (none)

Derived groups (GROUPS):
    k_tilde    [1]  dimensionless leg stiffness k l0 / (m g) (sets k)
    c_tilde    [1]  dimensionless leg damping c sqrt(l0/g) / m (sets c)
    zeta       [1]  damping ratio c / (2 sqrt(k m)) of the leg
    kp_tilde   [1]  dimensionless proportional gain k_p / (m g l0) (sets k_p)
    kd_tilde   [1]  dimensionless derivative gain k_d / (m g l0 sqrt(l0/g)) (sets k_d)
    omega_tilde [1]  dimensionless clock rate omega_c sqrt(l0/g) (sets omega_c)

Leg guards (positive while the leg carries load):
     0  height of the mass above the ground / l0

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
    liftoff_guard(x, p) -> guard, rate: zero at lift-off, negative while the ground pushes: the larger of the leg force's and the vertical ground force's guard (liftoff_guards); and its rate
    liftoff_guards(x, p) -> guards, rates: the lift-off guard's components, each negative while the ground pushes: the leg force (the declared guard) and -f_z/(m g) (the vertical ground force); and their rates
    leg_guard(x, p) -> guard: positive while the leg can carry load; zero in a singular leg configuration
    grf(x, p) -> f: ground reaction force on the leg (fx, fz)
    mass_matrix(x, p) -> M: stance mass matrix M(q) of eq. (10)
    scales(p) -> mass, gravity, length: mass, gravity and length scale of the dimensionless analysis
    relations(p) -> c: parameter relations, each positive when it holds
    groups(p) -> g: derived groups of the parameters (GROUPS)
    solve_k_tilde(value, p) -> k: the parameter k that gives k_tilde = value
    solve_c_tilde(value, p) -> c: the parameter c that gives c_tilde = value
    solve_kp_tilde(value, p) -> k_p: the parameter k_p that gives kp_tilde = value
    solve_kd_tilde(value, p) -> k_d: the parameter k_d that gives kd_tilde = value
    solve_omega_tilde(value, p) -> omega_c: the parameter omega_c that gives omega_tilde = value
    from_robot(robot) -> p: model parameters p from the robot's quantities (ROBOT_FIELDS, SI)
    hip(x, xdot, beta, robot) -> q, qd, qdd: anchor hip angle q [rad], its rate and acceleration from the stance state x and xdot = stance_ode(x)
    anchor_landing_angle(beta, robot) -> beta_anchor: the anchor leg's landing angle of the same touchdown geometry [rad]
"""
import casadi as ca

NAME = "clock_slip"
STATE_NAMES = ('L', 'psi', 'L_dot', 'psi_dot', 't', 'W')
STATE_UNITS = ('length', 'rad', 'length/time', 'rad/time', 'time', 'mass length^2/time^2')
#: generalized coordinates: x = (q, q̇) or, for a non-conservative model, (q, q̇, t, W)
NQ = 2
#: no dissipation and no generalized force: energy is conserved in stance (else W balances it)
CONSERVATIVE = False
PARAM_NAMES = ('m', 'g', 'l0', 'k', 'c', 'k_p', 'k_d', 'omega_c', 'psi_c0')
PARAM_UNITS = ('mass', 'length/time^2', 'length', 'mass/time^2', 'mass/time', 'mass length^2/time^2/rad', 'mass length^2/time/rad', 'rad/time', 'rad')
LEG_GUARDS = ('height of the mass above the ground / l0',)
FUNCTIONS = ('stance_ode', 'energy', 'power', 'work', 'com', 'contact', 'touchdown', 'touchdown_height', 'velocity_jacobian', 'liftoff_guard', 'liftoff_guards', 'leg_guard', 'grf', 'mass_matrix', 'scales', 'relations', 'groups', 'solve_k_tilde', 'solve_c_tilde', 'solve_kp_tilde', 'solve_kd_tilde', 'solve_omega_tilde', 'from_robot', 'hip', 'anchor_landing_angle')
LABEL = 'clock-torqued SLIP'
#: (name, unit, bound, dimensionless default, description) per parameter, in p order
PARAMS = (('m', 'mass', 'positive', 1.0, 'point mass'), ('g', 'length/time^2', 'positive', 1.0, 'gravitational acceleration'), ('l0', 'length', 'positive', 1.0, 'leg rest length'), ('k', 'mass/time^2', 'positive', None, 'leg spring stiffness'), ('c', 'mass/time', 'nonnegative', 0.0, 'viscous damping of the leg spring'), ('k_p', 'mass length^2/time^2/rad', 'nonnegative', 0.0, 'proportional gain of the hip torque'), ('k_d', 'mass length^2/time/rad', 'nonnegative', 0.0, 'derivative gain of the hip torque'), ('omega_c', 'rad/time', 'nonnegative', 1.0, "clock rate: the leg angle's reference speed"), ('psi_c0', 'rad', None, 0.7853981633974483, "the clock's leg angle at touchdown"))
#: conditions on p; relations(p) is positive where each holds
RELATIONS = ()
#: (name, unit, description, parameter it sets or None) per derived group; groups(p) in this order
GROUPS = (('k_tilde', '1', 'dimensionless leg stiffness k l0 / (m g)', 'k'), ('c_tilde', '1', 'dimensionless leg damping c sqrt(l0/g) / m', 'c'), ('zeta', '1', 'damping ratio c / (2 sqrt(k m)) of the leg', None), ('kp_tilde', '1', 'dimensionless proportional gain k_p / (m g l0)', 'k_p'), ('kd_tilde', '1', 'dimensionless derivative gain k_d / (m g l0 sqrt(l0/g))', 'k_d'), ('omega_tilde', '1', 'dimensionless clock rate omega_c sqrt(l0/g)', 'omega_c'))
#: the name of the length unit of the dimensionless analysis (a group or the length scale's expression)
LENGTH_UNIT = 'l0'
FIGURE_STIFFNESS = 'k_tilde'
FIGURE_STIFFNESS_TEX = '$\\tilde k$'
HIP_MAP = 'q = pi - phi0 - beta_R - (psi - beta_SLIP), qdot = -psi_dot: the hip follows the SLIP leg angle psi one to one from the touchdown angle of equal touchdown geometry (beta_SLIP = pi/4 + beta_R/2, section 4.2)'
#: (name, SI unit, description) of the robot quantities from_robot(robot) takes
ROBOT_FIELDS = (('mass', 'kg', 'body mass'), ('radius', 'm', 'leg rim radius'), ('bar', 'm', 'bar length, hip to spring point'), ('k_t', 'N m/rad', 'torsion stiffness of one tripod (three legs)'), ('g', 'm/s^2', 'gravitational acceleration'))


def _build(name, inputs, outputs, body):
    syms = [ca.SX.sym(n, k) for n, k in inputs]
    return ca.Function(name, syms, body(*syms), [n for n, _ in inputs], outputs)


def _stance_ode(x, p):
    """x' = f(x, p) in stance, eq. (10)-(11) with the forces -dD/dq̇ + Q; the time since touchdown t' = 1 and the work W' = P"""
    L, psi, L_dot, psi_dot, t, W, = ca.vertsplit(x)
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    w0 = 1/m
    w1 = psi_dot**2
    w2 = 2*L
    xdot = ca.vertcat(L_dot, psi_dot, w0*(-L_dot*c - k*(w2 - 2*l0)/2 + L*w1*m - g*m*ca.sin(psi)), w0*(k_d*(omega_c - psi_dot) + k_p*(psi_c0 - psi + t*omega_c) - L*g*m*ca.cos(psi) - L_dot*psi_dot*w2*m)/L**2, 1, -w1*k_d - c*L_dot**2 + psi_c0*psi_dot*k_p + psi_dot*k_d*omega_c - psi*psi_dot*k_p + psi_dot*t*k_p*omega_c)
    return [xdot]


stance_ode = _build("stance_ode", [("x", 6), ("p", 9)], ["xdot"], _stance_ode)


def _energy(x, p):
    """total mechanical energy E = T + V (kinetic + gravity + spring)"""
    L, psi, L_dot, psi_dot, t, W, = ca.vertsplit(x)
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    w0 = m*(L_dot**2 + L**2*psi_dot**2)/2
    w1 = k*(L - l0)**2/2 + L*g*m*ca.sin(psi)
    E = ca.vertcat(w0 + w1)
    T = ca.vertcat(w0)
    V = ca.vertcat(w1)
    return [E, T, V]


energy = _build("energy", [("x", 6), ("p", 9)], ["E", "T", "V"], _energy)


def _power(x, p):
    """power P = (Q - dD/dq̇) . q̇ of the non-conservative forces (0 for a conservative model)"""
    L, psi, L_dot, psi_dot, t, W, = ca.vertsplit(x)
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    P = ca.vertcat(-c*L_dot**2 - k_d*psi_dot**2 + psi_c0*psi_dot*k_p + psi_dot*k_d*omega_c - psi*psi_dot*k_p + psi_dot*t*k_p*omega_c)
    return [P]


power = _build("power", [("x", 6), ("p", 9)], ["P"], _power)


def _work(x, p):
    """work W of the non-conservative forces since touchdown: E(x) - E(touchdown) = W"""
    L, psi, L_dot, psi_dot, t, W, = ca.vertsplit(x)
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    W = ca.vertcat(W)
    return [W]


work = _build("work", [("x", 6), ("p", 9)], ["W"], _work)


def _com(x, p):
    """mass position (stance ground frame) and velocity"""
    L, psi, L_dot, psi_dot, t, W, = ca.vertsplit(x)
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    w0 = ca.cos(psi)
    w1 = L*w0
    w2 = ca.sin(psi)
    w3 = L*w2
    pos = ca.vertcat(-w1, w3)
    vel = ca.vertcat(psi_dot*w3 - L_dot*w0, L_dot*w2 + psi_dot*w1)
    return [pos, vel]


com = _build("com", [("x", 6), ("p", 9)], ["pos", "vel"], _com)


def _contact(x, p):
    """ground x of the contact point, same frame as com"""
    L, psi, L_dot, psi_dot, t, W, = ca.vertsplit(x)
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    x_c = ca.vertcat(0)
    return [x_c]


contact = _build("contact", [("x", 6), ("p", 9)], ["x_c"], _contact)


def _touchdown(v, alpha, beta, p):
    """stance state at touchdown from speed v, angle alpha, landing angle beta, eq. (13)"""
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    w0 = ca.sin(alpha)
    w1 = ca.sin(beta)
    w2 = v*w1
    w3 = ca.cos(alpha)
    w4 = ca.cos(beta)
    w5 = v*w4
    w6 = 1/(-l0*w1**2 - l0*w4**2)
    x = ca.vertcat(l0, beta, w6*(w0*w2*l0 + w3*w5*l0), w6*(w0*w5 - w2*w3), 0, 0)
    return [x]


touchdown = _build("touchdown", [("v", 1), ("alpha", 1), ("beta", 1), ("p", 9)], ["x"], _touchdown)


def _touchdown_height(beta, p):
    """mass height at touchdown for landing angle beta"""
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    z = ca.vertcat(l0*ca.sin(beta))
    return [z]


touchdown_height = _build("touchdown_height", [("beta", 1), ("p", 9)], ["z"], _touchdown_height)


def _velocity_jacobian(x, p):
    """J = d(x, z)/dq, the matrix of eq. (13): (xd, zd) = J q̇"""
    L, psi, L_dot, psi_dot, t, W, = ca.vertsplit(x)
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    w0 = ca.cos(psi)
    w1 = ca.sin(psi)
    J = ca.vertcat(ca.horzcat(-w0, L*w1), ca.horzcat(w1, L*w0))
    return [J]


velocity_jacobian = _build("velocity_jacobian", [("x", 6), ("p", 9)], ["J"], _velocity_jacobian)


def _liftoff_guard(x, p):
    """zero at lift-off, negative while the ground pushes: the larger of the leg force's and the vertical ground force's guard (liftoff_guards); and its rate"""
    L, psi, L_dot, psi_dot, t, W, = ca.vertsplit(x)
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    w0 = 1/k
    w1 = L_dot*c
    w2 = L - l0 + w0*w1
    w3 = 1/g
    w4 = ca.cos(psi)
    w5 = L_dot*w4
    w6 = ca.sin(psi)
    w7 = L*psi_dot
    w8 = g*m
    w9 = w6*w8
    w10 = psi_dot**2
    w11 = 2*L
    w12 = -w1 - w9 - k*(w11 - 2*l0)/2 + L*w10*m
    w13 = 1/m
    w14 = w13*w6
    w15 = L_dot*m
    w16 = psi_dot*w15
    w17 = w4*w8
    w18 = k_d*(omega_c - psi_dot) + k_p*(psi_c0 - psi + t*omega_c) - L*w17 - w11*w16
    w19 = 1/L
    w20 = w13*w4
    w21 = w19*w20
    w22 = -w3*(g + psi_dot*w5 + psi_dot*(L_dot*w4 - w6*w7) + w12*w14 + w18*w21)
    w23 = w18/L**2
    w24 = L_dot*w6
    guard = ca.vertcat(ca.fmax(w2, w22))
    rate = ca.vertcat(ca.if_else((w2 >= w22), L_dot + w0*w12*w13*c, -L_dot*w3*(-w10*w6 - w20*w23 + w13*w6*(-k + w10*m) + w13*w19*w4*(-w17 - 2*w16)) - psi_dot*w3*(psi_dot*(-w24 - w4*w7) - psi_dot*w24 + w12*w13*w4 - w14*w18*w19 - w4*w6*g + w13*w19*w4*(-k_p + L*w9)) - w13*w23*w3*(2*w5 + w21*(-k_d - w11*w15)) - w21*w3*k_p*omega_c + w12*w3*w6*c/m**2))
    return [guard, rate]


liftoff_guard = _build("liftoff_guard", [("x", 6), ("p", 9)], ["guard", "rate"], _liftoff_guard)


def _liftoff_guards(x, p):
    """the lift-off guard's components, each negative while the ground pushes: the leg force (the declared guard) and -f_z/(m g) (the vertical ground force); and their rates"""
    L, psi, L_dot, psi_dot, t, W, = ca.vertsplit(x)
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    w0 = 1/k
    w1 = L_dot*c
    w2 = 1/g
    w3 = ca.cos(psi)
    w4 = L_dot*w3
    w5 = ca.sin(psi)
    w6 = L*psi_dot
    w7 = g*m
    w8 = w5*w7
    w9 = psi_dot**2
    w10 = 2*L
    w11 = -w1 - w8 - k*(w10 - 2*l0)/2 + L*w9*m
    w12 = 1/m
    w13 = w12*w5
    w14 = L_dot*m
    w15 = psi_dot*w14
    w16 = w3*w7
    w17 = k_d*(omega_c - psi_dot) + k_p*(psi_c0 - psi + t*omega_c) - L*w16 - w10*w15
    w18 = 1/L
    w19 = w12*w3
    w20 = w18*w19
    w21 = w17/L**2
    w22 = L_dot*w5
    guards = ca.vertcat(L - l0 + w0*w1, -w2*(g + psi_dot*w4 + psi_dot*(L_dot*w3 - w5*w6) + w11*w13 + w17*w20))
    rates = ca.vertcat(L_dot + w0*w11*w12*c, -L_dot*w2*(-w19*w21 - w5*w9 + w12*w5*(-k + w9*m) + w12*w18*w3*(-w16 - 2*w15)) - psi_dot*w2*(psi_dot*(-w22 - w3*w6) - psi_dot*w22 + w11*w12*w3 - w13*w17*w18 - w3*w5*g + w12*w18*w3*(-k_p + L*w8)) - w12*w2*w21*(2*w4 + w20*(-k_d - w10*w14)) - w2*w20*k_p*omega_c + w11*w2*w5*c/m**2)
    return [guards, rates]


liftoff_guards = _build("liftoff_guards", [("x", 6), ("p", 9)], ["guards", "rates"], _liftoff_guards)


def _leg_guard(x, p):
    """positive while the leg can carry load; zero in a singular leg configuration"""
    L, psi, L_dot, psi_dot, t, W, = ca.vertsplit(x)
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    guard = ca.vertcat(L*ca.sin(psi)/l0)
    return [guard]


leg_guard = _build("leg_guard", [("x", 6), ("p", 9)], ["guard"], _leg_guard)


def _grf(x, p):
    """ground reaction force on the leg (fx, fz)"""
    L, psi, L_dot, psi_dot, t, W, = ca.vertsplit(x)
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    w0 = ca.sin(psi)
    w1 = L_dot*w0
    w2 = ca.cos(psi)
    w3 = L*psi_dot
    w4 = 1/m
    w5 = 2*L
    w6 = w4*(-L_dot*c - k*(w5 - 2*l0)/2 + L*m*psi_dot**2 - w0*g*m)
    w7 = w4*(k_d*(omega_c - psi_dot) + k_p*(psi_c0 - psi + t*omega_c) - L*w2*g*m - L_dot*psi_dot*w5*m)/L
    f = ca.vertcat(m*(psi_dot*w1 + psi_dot*(w1 + w2*w3) + w0*w7 - w2*w6), m*(g + psi_dot*(L_dot*w2 - w0*w3) + w0*w6 + w2*w7 + L_dot*psi_dot*w2))
    return [f]


grf = _build("grf", [("x", 6), ("p", 9)], ["f"], _grf)


def _mass_matrix(x, p):
    """stance mass matrix M(q) of eq. (10)"""
    L, psi, L_dot, psi_dot, t, W, = ca.vertsplit(x)
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    M = ca.vertcat(ca.horzcat(m, 0), ca.horzcat(0, m*L**2))
    return [M]


mass_matrix = _build("mass_matrix", [("x", 6), ("p", 9)], ["M"], _mass_matrix)


def _scales(p):
    """mass, gravity and length scale of the dimensionless analysis"""
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    mass = ca.vertcat(m)
    gravity = ca.vertcat(g)
    length = ca.vertcat(l0)
    return [mass, gravity, length]


scales = _build("scales", [("p", 9)], ["mass", "gravity", "length"], _scales)


def _relations(p):
    """parameter relations, each positive when it holds"""
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    c = ca.SX(0, 1)
    return [c]


relations = _build("relations", [("p", 9)], ["c"], _relations)


def _groups(p):
    """derived groups of the parameters (GROUPS)"""
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    w0 = 1/m
    w1 = w0/g
    w2 = (1/ca.sqrt(g))
    w3 = w2*ca.sqrt(l0)
    g = ca.vertcat(w1*k*l0, w0*w3*c, c/(2*ca.sqrt(k)*ca.sqrt(m)), w1*k_p/l0, w0*w2*k_d/l0**((3/2)), w3*omega_c)
    return [g]


groups = _build("groups", [("p", 9)], ["g"], _groups)


def _solve_k_tilde(value, p):
    """the parameter k that gives k_tilde = value"""
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    k = ca.vertcat(value*g*m/l0)
    return [k]


solve_k_tilde = _build("solve_k_tilde", [("value", 1), ("p", 9)], ["k"], _solve_k_tilde)


def _solve_c_tilde(value, p):
    """the parameter c that gives c_tilde = value"""
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    c = ca.vertcat(value*m*ca.sqrt(g)/ca.sqrt(l0))
    return [c]


solve_c_tilde = _build("solve_c_tilde", [("value", 1), ("p", 9)], ["c"], _solve_c_tilde)


def _solve_kp_tilde(value, p):
    """the parameter k_p that gives kp_tilde = value"""
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    k_p = ca.vertcat(value*g*l0*m)
    return [k_p]


solve_kp_tilde = _build("solve_kp_tilde", [("value", 1), ("p", 9)], ["k_p"], _solve_kp_tilde)


def _solve_kd_tilde(value, p):
    """the parameter k_d that gives kd_tilde = value"""
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    k_d = ca.vertcat(value*m*ca.sqrt(g)*l0**((3/2)))
    return [k_d]


solve_kd_tilde = _build("solve_kd_tilde", [("value", 1), ("p", 9)], ["k_d"], _solve_kd_tilde)


def _solve_omega_tilde(value, p):
    """the parameter omega_c that gives omega_tilde = value"""
    m, g, l0, k, c, k_p, k_d, omega_c, psi_c0, = ca.vertsplit(p)
    omega_c = ca.vertcat(value*ca.sqrt(g)/ca.sqrt(l0))
    return [omega_c]


solve_omega_tilde = _build("solve_omega_tilde", [("value", 1), ("p", 9)], ["omega_c"], _solve_omega_tilde)


def _from_robot(robot):
    """model parameters p from the robot's quantities (ROBOT_FIELDS, SI)"""
    mass, radius, bar, k_t, g, = ca.vertsplit(robot)
    w0 = bar**2
    w1 = radius**2
    w2 = -w0 + 4*w1
    w3 = 1/(ca.sqrt(w2)*bar)
    p = ca.vertcat(mass, g, 2*radius, 9*w3*k_t*(ca.pi/2 - ca.acos(19*w1*w3/50))/ca.sqrt(1 - 361*radius**4/(2500*w0*w2)), 0, 0, 0, ca.sqrt(2)*ca.sqrt(g)/(2*ca.sqrt(radius)), ca.pi/4)
    return [p]


from_robot = _build("from_robot", [("robot", 5)], ["p"], _from_robot)


def _hip(x, xdot, beta, robot):
    """anchor hip angle q [rad], its rate and acceleration from the stance state x and xdot = stance_ode(x)"""
    L, psi, L_dot, psi_dot, t, W, = ca.vertsplit(x)
    xdot0, xdot1, xdot2, xdot3, xdot4, xdot5, = ca.vertsplit(xdot)
    mass, radius, bar, k_t, g, = ca.vertsplit(robot)
    q = ca.vertcat(-beta - psi - ca.acos(bar/(2*radius)) + 3*ca.pi/2)
    qd = ca.vertcat(-psi_dot)
    qdd = ca.vertcat(-xdot3)
    return [q, qd, qdd]


hip = _build("hip", [("x", 6), ("xdot", 6), ("beta", 1), ("robot", 5)], ["q", "qd", "qdd"], _hip)


def _anchor_landing_angle(beta, robot):
    """the anchor leg's landing angle of the same touchdown geometry [rad]"""
    mass, radius, bar, k_t, g, = ca.vertsplit(robot)
    beta_anchor = ca.vertcat(2*beta - ca.pi/2)
    return [beta_anchor]


anchor_landing_angle = _build("anchor_landing_angle", [("beta", 1), ("robot", 5)], ["beta_anchor"], _anchor_landing_angle)
