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
    liftoff_guard(x, p) -> guard, rate: zero at lift-off, negative while the ground pushes: the larger of the leg force's and the vertical ground force's guard (liftoff_guards); and its rate
    liftoff_guards(x, p) -> guards, rates: the lift-off guard's components, each negative while the ground pushes: the leg force (the declared guard) and -f_z/(m g) (the vertical ground force); and their rates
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
FUNCTIONS = ('stance_ode', 'energy', 'power', 'work', 'com', 'contact', 'touchdown', 'touchdown_height', 'velocity_jacobian', 'liftoff_guard', 'liftoff_guards', 'leg_guard', 'grf', 'mass_matrix', 'scales', 'relations', 'groups', 'solve_l_over_r', 'solve_kt_tilde', 'solve_k10_tilde', 'solve_ct_tilde', 'solve_tau0_tilde', 'solve_tau1_tilde', 'solve_omega_tilde', 'from_robot', 'hip', 'anchor_landing_angle')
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
    """zero at lift-off, negative while the ground pushes: the larger of the leg force's and the vertical ground force's guard (liftoff_guards); and its rate"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    w0 = 1/k_t
    w1 = phi_dot*c_t
    w2 = 1/r
    w3 = ca.acos(w2*l/2)
    w4 = phi - w3 + w0*w1
    w5 = 1/g
    w6 = phi - theta
    w7 = ca.sin(w6)
    w8 = w7*r
    w9 = phi_dot*w8
    w10 = ca.sin(theta)
    w11 = w10*l
    w12 = -w11 - w8
    w13 = theta_dot*w12
    w14 = r**2
    w15 = 2*w14
    w16 = w15*m
    w17 = w16 + w16*w7
    w18 = t*omega_h
    w19 = ca.cos(theta)
    w20 = w19*l
    w21 = ca.cos(w6)
    w22 = w21*r
    w23 = w20 - w22
    w24 = g*m
    w25 = 2*theta_dot
    w26 = -w25
    w27 = phi_dot + w26
    w28 = ca.sin(phi)
    w29 = l*r
    w30 = w28*w29
    w31 = 2*phi_dot
    w32 = w26 + w31
    w33 = -w32
    w34 = w14*w21
    w35 = w33*w34
    w36 = m*(w35 - w27*w30)
    w37 = w20*r
    w38 = theta_dot*m
    w39 = -theta_dot**2 + phi_dot*theta_dot
    w40 = (phi_dot - theta_dot)**2
    w41 = w34*w40
    w42 = -tau_0 + m*(-w41 - w37*w39) - phi_dot*w36 - w23*w24 - w38*(-w35 - w27*w37) - tau_1*ca.sin(w18)
    w43 = w11*r
    w44 = w43*m
    w45 = ca.cos(phi)
    w46 = w29*w45
    w47 = w46*m
    w48 = w17 + w44 - w47
    w49 = w32*w34
    w50 = phi_dot*m
    w51 = m*(-w49 - theta_dot*w37)
    w52 = -w1 + m*(w41 - w30*w39) - theta_dot*w51 - w22*w24 - w50*(w49 - theta_dot*w30) - k_t*(-2*w3 + 2*phi)/2
    w53 = w17*w42 + w48*w52
    w54 = 1/w14
    w55 = 2*w19
    w56 = 1 + w28**2 - w10**2 + w28*w55
    w57 = l**2
    w58 = 1/(w57*m**2)
    w59 = w58/w56
    w60 = w54*w59
    w61 = w23*w60
    w62 = w17 - 2*w47 + 2*w44 + w57*m
    w63 = w42*w48 + w52*w62
    w64 = w2*w59
    w65 = w21*w64
    w66 = -w5*(g + phi_dot*(-w9 + theta_dot*w7*r) + theta_dot*(w13 + w9) + w53*w61 + w63*w65)
    w67 = w60*w63
    w68 = omega_h*tau_1*ca.cos(w18)
    w69 = w31*w8
    w70 = -c_t - w31*w34*m + 2*theta_dot*w14*w21*m
    w71 = w15*w21
    w72 = -w71
    w73 = w38*(-w37 - w72) + w50*(-w30 - w71)
    w74 = w51 - w36 - w73
    w75 = 2*w28
    w76 = w29*w75
    w77 = -w38*(w72 + 2*w37) - w50*(w71 + w76)
    w78 = w36 - w51 - w73
    w79 = w53*w60
    w80 = phi_dot*w22
    w81 = w80 - theta_dot*w21*r
    w82 = w64*w7
    w83 = w63*w82
    w84 = w58/w56**2
    w85 = w84*(-w45*w55 - w45*w75)
    w86 = w23*w53*w54
    w87 = w2*w21*w63
    w88 = w14*w7
    w89 = w33*w88
    w90 = w24*w8
    w91 = w90 - w14*w40*w7*m
    w92 = -w91 - w38*w89 - w50*(-w89 - w27*w46)
    w93 = w32*w88
    w94 = w40*w88
    w95 = w90 - k_t + m*(-w94 - w39*w46) - w38*w93 - w50*(-w93 - theta_dot*w46)
    w96 = w16*w21
    w97 = w42*w96
    w98 = w96 + w30*m
    w99 = w84*(w10*w55 + w10*w75)
    w100 = -w91 - w38*(-w93 + theta_dot*w43) - w50*w93
    w101 = m*(-w94 + w39*w43) - w12*w24 - w38*(-w89 + w27*w43) - w50*w89
    w102 = w37*m
    w103 = -w96
    w104 = w102 + w103
    guard = ca.vertcat(ca.fmax(w4, w66))
    rate = ca.vertcat(ca.if_else((w4 >= w66), phi_dot + w0*w67*c_t, -w5*(-w17*w61*w68 - w48*w65*w68) - phi_dot*w5*(-w83 + theta_dot*w81 + w53*w82 + w61*(w97 + w17*w92 + w48*w95 + w52*w98) + w65*(w42*w98 + w48*w92 + w52*(w96 + w76*m) + w62*w95) + w85*w86 + w85*w87 - phi_dot*w81) - theta_dot*w5*(w83 + phi_dot*w81 + theta_dot*(-w80 - theta_dot*w23) + w12*w79 + w61*(-w97 + w100*w48 + w101*w17 + w104*w52) + w65*(w100*w62 + w101*w48 + w104*w42 + w52*(w103 + 2*w102)) + w86*w99 + w87*w99) - w5*w67*(-w69 + w25*w8 + w61*(w17*w74 + w48*w70) + w65*(w48*w74 + w62*w70)) - w5*w79*(w69 + 2*w13 + w61*(w17*w77 + w48*w78) + w65*(w48*w77 + w62*w78))))
    return [guard, rate]


liftoff_guard = _build("liftoff_guard", [("x", 6), ("p", 9)], ["guard", "rate"], _liftoff_guard)


def _liftoff_guards(x, p):
    """the lift-off guard's components, each negative while the ground pushes: the leg force (the declared guard) and -f_z/(m g) (the vertical ground force); and their rates"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, = ca.vertsplit(p)
    w0 = 1/k_t
    w1 = phi_dot*c_t
    w2 = 1/r
    w3 = ca.acos(w2*l/2)
    w4 = 1/g
    w5 = phi - theta
    w6 = ca.sin(w5)
    w7 = w6*r
    w8 = phi_dot*w7
    w9 = ca.sin(theta)
    w10 = w9*l
    w11 = -w10 - w7
    w12 = theta_dot*w11
    w13 = r**2
    w14 = 2*w13
    w15 = w14*m
    w16 = w15 + w15*w6
    w17 = t*omega_h
    w18 = ca.cos(theta)
    w19 = w18*l
    w20 = ca.cos(w5)
    w21 = w20*r
    w22 = w19 - w21
    w23 = g*m
    w24 = 2*theta_dot
    w25 = -w24
    w26 = phi_dot + w25
    w27 = ca.sin(phi)
    w28 = l*r
    w29 = w27*w28
    w30 = 2*phi_dot
    w31 = w25 + w30
    w32 = -w31
    w33 = w13*w20
    w34 = w32*w33
    w35 = m*(w34 - w26*w29)
    w36 = w19*r
    w37 = theta_dot*m
    w38 = -theta_dot**2 + phi_dot*theta_dot
    w39 = (phi_dot - theta_dot)**2
    w40 = w33*w39
    w41 = -tau_0 + m*(-w40 - w36*w38) - phi_dot*w35 - w22*w23 - w37*(-w34 - w26*w36) - tau_1*ca.sin(w17)
    w42 = w10*r
    w43 = w42*m
    w44 = ca.cos(phi)
    w45 = w28*w44
    w46 = w45*m
    w47 = w16 + w43 - w46
    w48 = w31*w33
    w49 = phi_dot*m
    w50 = m*(-w48 - theta_dot*w36)
    w51 = -w1 + m*(w40 - w29*w38) - theta_dot*w50 - w21*w23 - w49*(w48 - theta_dot*w29) - k_t*(-2*w3 + 2*phi)/2
    w52 = w16*w41 + w47*w51
    w53 = 1/w13
    w54 = 2*w18
    w55 = 1 + w27**2 - w9**2 + w27*w54
    w56 = l**2
    w57 = 1/(w56*m**2)
    w58 = w57/w55
    w59 = w53*w58
    w60 = w22*w59
    w61 = w16 - 2*w46 + 2*w43 + w56*m
    w62 = w41*w47 + w51*w61
    w63 = w2*w58
    w64 = w20*w63
    w65 = w59*w62
    w66 = omega_h*tau_1*ca.cos(w17)
    w67 = w30*w7
    w68 = -c_t - w30*w33*m + 2*theta_dot*w13*w20*m
    w69 = w14*w20
    w70 = -w69
    w71 = w37*(-w36 - w70) + w49*(-w29 - w69)
    w72 = w50 - w35 - w71
    w73 = 2*w27
    w74 = w28*w73
    w75 = -w37*(w70 + 2*w36) - w49*(w69 + w74)
    w76 = w35 - w50 - w71
    w77 = w52*w59
    w78 = phi_dot*w21
    w79 = w78 - theta_dot*w20*r
    w80 = w6*w63
    w81 = w62*w80
    w82 = w57/w55**2
    w83 = w82*(-w44*w54 - w44*w73)
    w84 = w22*w52*w53
    w85 = w2*w20*w62
    w86 = w13*w6
    w87 = w32*w86
    w88 = w23*w7
    w89 = w88 - w13*w39*w6*m
    w90 = -w89 - w37*w87 - w49*(-w87 - w26*w45)
    w91 = w31*w86
    w92 = w39*w86
    w93 = w88 - k_t + m*(-w92 - w38*w45) - w37*w91 - w49*(-w91 - theta_dot*w45)
    w94 = w15*w20
    w95 = w41*w94
    w96 = w94 + w29*m
    w97 = w82*(w54*w9 + w73*w9)
    w98 = -w89 - w37*(-w91 + theta_dot*w42) - w49*w91
    w99 = m*(-w92 + w38*w42) - w11*w23 - w37*(-w87 + w26*w42) - w49*w87
    w100 = w36*m
    w101 = -w94
    w102 = w100 + w101
    guards = ca.vertcat(phi - w3 + w0*w1, -w4*(g + phi_dot*(-w8 + theta_dot*w6*r) + theta_dot*(w12 + w8) + w52*w60 + w62*w64))
    rates = ca.vertcat(phi_dot + w0*w65*c_t, -w4*(-w16*w60*w66 - w47*w64*w66) - phi_dot*w4*(-w81 + theta_dot*w79 + w52*w80 + w60*(w95 + w16*w90 + w47*w93 + w51*w96) + w64*(w41*w96 + w47*w90 + w51*(w94 + w74*m) + w61*w93) + w83*w84 + w83*w85 - phi_dot*w79) - theta_dot*w4*(w81 + phi_dot*w79 + theta_dot*(-w78 - theta_dot*w22) + w11*w77 + w60*(-w95 + w102*w51 + w16*w99 + w47*w98) + w64*(w102*w41 + w47*w99 + w51*(w101 + 2*w100) + w61*w98) + w84*w97 + w85*w97) - w4*w65*(-w67 + w24*w7 + w60*(w16*w72 + w47*w68) + w64*(w47*w72 + w61*w68)) - w4*w77*(w67 + 2*w12 + w60*(w16*w75 + w47*w76) + w64*(w47*w75 + w61*w76)))
    return [guards, rates]


liftoff_guards = _build("liftoff_guards", [("x", 6), ("p", 9)], ["guards", "rates"], _liftoff_guards)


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
