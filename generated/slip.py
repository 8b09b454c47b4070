# generated from derive/models/slip.py by `python -m derive` (sympy 1.14.0) -- do not edit;
# regenerate with `python -m derive`. Source sha256: 8a4e09d44e3ac9d947e8b2e37de0ec813eee962760a97dfac85eab4066375aff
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

Parameter bounds and dimensionless defaults:
    m          > 0   default 1.0
    g          > 0   default 1.0
    l0         > 0   default 1.0
    k          > 0   default None

Relations:
    (none)

Derived groups (GROUPS):
    k_tilde    [1]  dimensionless leg stiffness k l0 / (m g) (sets k)

Leg guards (positive while the leg carries load):
     0  height of the mass above the ground / l0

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
    solve_k_tilde(value, p) -> k: the parameter k that gives k_tilde = value
    from_robot(robot) -> p: model parameters p from the robot's quantities (ROBOT_FIELDS, SI)
    hip(x, xdot, beta, robot) -> q, qd, qdd: anchor hip angle q [rad], its rate and acceleration from the stance state x and xdot = stance_ode(x)
    anchor_landing_angle(beta, robot) -> beta_anchor: the anchor leg's landing angle of the same touchdown geometry [rad]
"""
import casadi as ca

NAME = "slip"
STATE_NAMES = ('L', 'psi', 'L_dot', 'psi_dot')
STATE_UNITS = ('length', 'rad', 'length/time', 'rad/time')
#: generalized coordinates: x = (q, q̇) or, for a non-conservative model, (q, q̇, t, W)
NQ = 2
#: no dissipation and no generalized force: energy is conserved in stance (else W balances it)
CONSERVATIVE = True
PARAM_NAMES = ('m', 'g', 'l0', 'k')
PARAM_UNITS = ('mass', 'length/time^2', 'length', 'mass/time^2')
LEG_GUARDS = ('height of the mass above the ground / l0',)
FUNCTIONS = ('stance_ode', 'energy', 'power', 'work', 'com', 'contact', 'touchdown', 'touchdown_height', 'velocity_jacobian', 'liftoff_guard', 'leg_guard', 'grf', 'mass_matrix', 'scales', 'relations', 'groups', 'solve_k_tilde', 'from_robot', 'hip', 'anchor_landing_angle')
LABEL = 'SLIP'
#: (name, unit, bound, dimensionless default, description) per parameter, in p order
PARAMS = (('m', 'mass', 'positive', 1.0, 'point mass'), ('g', 'length/time^2', 'positive', 1.0, 'gravitational acceleration'), ('l0', 'length', 'positive', 1.0, 'leg rest length'), ('k', 'mass/time^2', 'positive', None, 'leg spring stiffness'))
#: conditions on p; relations(p) is positive where each holds
RELATIONS = ()
#: (name, unit, description, parameter it sets or None) per derived group; groups(p) in this order
GROUPS = (('k_tilde', '1', 'dimensionless leg stiffness k l0 / (m g)', 'k'),)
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


def _power(x, p):
    """power P = (Q - dD/dq̇) . q̇ of the non-conservative forces (0 for a conservative model)"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, = ca.vertsplit(p)
    P = ca.vertcat(0)
    return [P]


power = _build("power", [("x", 4), ("p", 4)], ["P"], _power)


def _work(x, p):
    """work W of the non-conservative forces since touchdown: E(x) - E(touchdown) = W"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, = ca.vertsplit(p)
    W = ca.vertcat(0)
    return [W]


work = _build("work", [("x", 4), ("p", 4)], ["W"], _work)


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


def _scales(p):
    """mass, gravity and length scale of the dimensionless analysis"""
    m, g, l0, k, = ca.vertsplit(p)
    mass = ca.vertcat(m)
    gravity = ca.vertcat(g)
    length = ca.vertcat(l0)
    return [mass, gravity, length]


scales = _build("scales", [("p", 4)], ["mass", "gravity", "length"], _scales)


def _relations(p):
    """parameter relations, each positive when it holds"""
    m, g, l0, k, = ca.vertsplit(p)
    c = ca.SX(0, 1)
    return [c]


relations = _build("relations", [("p", 4)], ["c"], _relations)


def _groups(p):
    """derived groups of the parameters (GROUPS)"""
    m, g, l0, k, = ca.vertsplit(p)
    g = ca.vertcat(k*l0/(g*m))
    return [g]


groups = _build("groups", [("p", 4)], ["g"], _groups)


def _solve_k_tilde(value, p):
    """the parameter k that gives k_tilde = value"""
    m, g, l0, k, = ca.vertsplit(p)
    k = ca.vertcat(value*g*m/l0)
    return [k]


solve_k_tilde = _build("solve_k_tilde", [("value", 1), ("p", 4)], ["k"], _solve_k_tilde)


def _from_robot(robot):
    """model parameters p from the robot's quantities (ROBOT_FIELDS, SI)"""
    mass, radius, bar, k_t, g, = ca.vertsplit(robot)
    w0 = bar**2
    w1 = radius**2
    w2 = -w0 + 4*w1
    w3 = 1/(ca.sqrt(w2)*bar)
    p = ca.vertcat(mass, g, 2*radius, 9*w3*k_t*(ca.pi/2 - ca.acos(19*w1*w3/50))/ca.sqrt(1 - 361*radius**4/(2500*w0*w2)))
    return [p]


from_robot = _build("from_robot", [("robot", 5)], ["p"], _from_robot)


def _hip(x, xdot, beta, robot):
    """anchor hip angle q [rad], its rate and acceleration from the stance state x and xdot = stance_ode(x)"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    xdot0, xdot1, xdot2, xdot3, = ca.vertsplit(xdot)
    mass, radius, bar, k_t, g, = ca.vertsplit(robot)
    q = ca.vertcat(-beta - psi - ca.acos(bar/(2*radius)) + 3*ca.pi/2)
    qd = ca.vertcat(-psi_dot)
    qdd = ca.vertcat(-xdot3)
    return [q, qd, qdd]


hip = _build("hip", [("x", 4), ("xdot", 4), ("beta", 1), ("robot", 5)], ["q", "qd", "qdd"], _hip)


def _anchor_landing_angle(beta, robot):
    """the anchor leg's landing angle of the same touchdown geometry [rad]"""
    mass, radius, bar, k_t, g, = ca.vertsplit(robot)
    beta_anchor = ca.vertcat(2*beta - ca.pi/2)
    return [beta_anchor]


anchor_landing_angle = _build("anchor_landing_angle", [("beta", 1), ("robot", 5)], ["beta_anchor"], _anchor_landing_angle)
