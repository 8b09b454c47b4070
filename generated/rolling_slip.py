# generated from derive/models/rolling_slip.py by `python -m derive` (sympy 1.14.0) -- do not edit;
# regenerate with `python -m derive`. Source sha256: 3fec8e4f2de579385d6e54cc079974c648aee02109c1daf1aa98365f43dc7f4e
r"""Rolling-foot SLIP: a SLIP whose leg ends in a rigid circular foot that rolls without slipping.

A point mass m on a massless telescoping linear leg spring (rest length l0, stiffness k) that
starts at the centre C of a rigid circular foot of radius rho. The foot is rigidly attached to
the leg direction: it turns with the leg angle psi, as the R-SLIP's rim turns with its bar, and
rolls on the ground without slipping, so C moves forward by rho dpsi as the leg sweeps::

                m  (x, z) = (rho psi - L cos(psi), rho + L sin(psi))
                 \
                  \  L: leg length, foot centre C to mass, spring at rest when L = l0
                   \
              psi   \
           --------- C         foot: radius rho, fixed to the leg, rolls without slipping
                  (  |  )
      -------------'-*-'-------- ground, contact point (rho psi, 0) below C

psi is the leg angle from the horizontal, measured behind the foot (as the SLIP's). The contact
point is always below C, at x_c = rho psi (the ground frame's origin is the contact point at
psi = 0, a constant offset rho beta from the touchdown contact point). Touchdown: L = l0 and
psi = beta, the foot's lowest point on the ground, so the touchdown height of the mass is
rho + l0 sin(beta). Lift-off: L back at l0 while lengthening; the ground force lies along the
contact -> mass line (massless leg and foot, no hip torque) and its component along the leg is
the spring force, so it vanishes there.

The mass matrix is m [[1, -rho cos psi], [-rho cos psi, L^2 + rho^2 + 2 rho L sin psi]], with
determinant m^2 (L + rho sin psi)^2 (L + rho sin psi is the contact -> mass distance along the
leg). It is positive in every stance with 0 < psi < pi, and for L > rho the mass reaches the
ground before it vanishes, so the leg guard is the SLIP's: the height of the mass above the
ground over l0.

rho -> 0 gives the SLIP exactly: the same coordinates (L, psi), the same mass position, kinetic
and potential energy, touchdown state (L = l0, psi = beta) and touchdown height l0 sin(beta), the
same lift-off guard L - l0 and the same leg guard (mass height / l0), contact point fixed at 0.
The dimensionless default rho = 0.1 l0 is a small foot: its rolling moves the contact point by
0.1 l0 per radian of leg sweep (about 0.06 l0 over a symmetric stance at beta = 72 deg), enough to change
the stance visibly while the gaits stay in the SLIP's region at the same k_tilde and beta.

State vector x (STATE_NAMES):
     0  L          [length]  leg length, foot centre to mass
     1  psi        [rad]  leg angle from the horizontal, behind the foot
     2  L_dot      [length/time]  rate of L
     3  psi_dot    [rad/time]  rate of psi

Parameter vector p (PARAM_NAMES):
     0  m          [mass]  point mass
     1  g          [length/time^2]  gravitational acceleration
     2  l0         [length]  leg rest length, foot centre to mass
     3  k          [mass/time^2]  leg spring stiffness
     4  rho        [length]  foot radius (0: the SLIP)

Parameter bounds and dimensionless defaults:
    m          > 0   default 1.0
    g          > 0   default 1.0
    l0         > 0   default 1.0
    k          > 0   default None
    rho        >= 0  default 0.1

Relations:
    rho < l0 (the mass outside the foot at rest)

Derived groups (GROUPS):
    k_tilde    [1]  dimensionless leg stiffness k l0 / (m g) (sets k)
    rho_over_l0 [1]  foot radius over leg rest length (sets rho)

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
    solve_rho_over_l0(value, p) -> rho: the parameter rho that gives rho_over_l0 = value
"""
import casadi as ca

NAME = "rolling_slip"
STATE_NAMES = ('L', 'psi', 'L_dot', 'psi_dot')
STATE_UNITS = ('length', 'rad', 'length/time', 'rad/time')
#: generalized coordinates: x = (q, q̇) or, for a non-conservative model, (q, q̇, t, W)
NQ = 2
#: no dissipation and no generalized force: energy is conserved in stance (else W balances it)
CONSERVATIVE = True
PARAM_NAMES = ('m', 'g', 'l0', 'k', 'rho')
PARAM_UNITS = ('mass', 'length/time^2', 'length', 'mass/time^2', 'length')
LEG_GUARDS = ('height of the mass above the ground / l0',)
FUNCTIONS = ('stance_ode', 'energy', 'power', 'work', 'com', 'contact', 'touchdown', 'touchdown_height', 'velocity_jacobian', 'liftoff_guard', 'leg_guard', 'grf', 'mass_matrix', 'scales', 'relations', 'groups', 'solve_k_tilde', 'solve_rho_over_l0')
LABEL = 'rolling-foot SLIP'
#: (name, unit, bound, dimensionless default, description) per parameter, in p order
PARAMS = (('m', 'mass', 'positive', 1.0, 'point mass'), ('g', 'length/time^2', 'positive', 1.0, 'gravitational acceleration'), ('l0', 'length', 'positive', 1.0, 'leg rest length, foot centre to mass'), ('k', 'mass/time^2', 'positive', None, 'leg spring stiffness'), ('rho', 'length', 'nonnegative', 0.1, 'foot radius (0: the SLIP)'))
#: conditions on p; relations(p) is positive where each holds
RELATIONS = ('rho < l0 (the mass outside the foot at rest)',)
#: (name, unit, description, parameter it sets or None) per derived group; groups(p) in this order
GROUPS = (('k_tilde', '1', 'dimensionless leg stiffness k l0 / (m g)', 'k'), ('rho_over_l0', '1', 'foot radius over leg rest length', 'rho'))
#: the name of the length unit of the dimensionless analysis (a group or the length scale's expression)
LENGTH_UNIT = 'l0'
FIGURE_STIFFNESS = 'k_tilde'
FIGURE_STIFFNESS_TEX = '$\\tilde k$'
HIP_MAP = None
#: (name, SI unit, description) of the robot quantities from_robot(robot) takes
ROBOT_FIELDS = ()


def _build(name, inputs, outputs, body):
    syms = [ca.SX.sym(n, k) for n, k in inputs]
    return ca.Function(name, syms, body(*syms), [n for n, _ in inputs], outputs)


def _stance_ode(x, p):
    """x' = f(x, p) in stance, eq. (10)-(11)"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, rho, = ca.vertsplit(p)
    w0 = 2*L
    w1 = ca.sin(psi)
    w2 = w1*rho
    w3 = w2*m
    w4 = g*m
    w5 = psi_dot**2
    w6 = 2*w2
    w7 = w0 + w6
    w8 = -w1*w4 - w3*w5 - k*(w0 - 2*l0)/2 + w5*w7*m/2
    w9 = ca.cos(psi)
    w10 = L*w9
    w11 = L_dot*w6
    w12 = w9*rho
    w13 = m*(m*(psi_dot*w11 + w0*w12*w5)/2 - w10*w4 - psi_dot*m*(w11 + 4*psi_dot*w10*rho)/2 - L_dot*psi_dot*w7*m)
    w14 = 1/(m**2*(L + w2)**2)
    xdot = ca.vertcat(L_dot, psi_dot, w14*(w12*w13 + w8*(w0*w3 + m*L**2 + m*rho**2)), w14*(w13 + w12*w8*m))
    return [xdot]


stance_ode = _build("stance_ode", [("x", 4), ("p", 5)], ["xdot"], _stance_ode)


def _energy(x, p):
    """total mechanical energy E = T + V (kinetic + gravity + spring)"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, rho, = ca.vertsplit(p)
    w0 = 2*rho
    w1 = L*ca.sin(psi)
    w2 = m*(L_dot**2 + psi_dot**2*(L**2 + rho**2 + w0*w1) - L_dot*psi_dot*w0*ca.cos(psi))/2
    w3 = k*(L - l0)**2/2 + g*m*(w1 + rho)
    E = ca.vertcat(w2 + w3)
    T = ca.vertcat(w2)
    V = ca.vertcat(w3)
    return [E, T, V]


energy = _build("energy", [("x", 4), ("p", 5)], ["E", "T", "V"], _energy)


def _power(x, p):
    """power P = (Q - dD/dq̇) . q̇ of the non-conservative forces (0 for a conservative model)"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, rho, = ca.vertsplit(p)
    P = ca.vertcat(0)
    return [P]


power = _build("power", [("x", 4), ("p", 5)], ["P"], _power)


def _work(x, p):
    """work W of the non-conservative forces since touchdown: E(x) - E(touchdown) = W"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, rho, = ca.vertsplit(p)
    W = ca.vertcat(0)
    return [W]


work = _build("work", [("x", 4), ("p", 5)], ["W"], _work)


def _com(x, p):
    """mass position (stance ground frame) and velocity"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, rho, = ca.vertsplit(p)
    w0 = ca.cos(psi)
    w1 = L*w0
    w2 = ca.sin(psi)
    w3 = rho + L*w2
    pos = ca.vertcat(-w1 + psi*rho, w3)
    vel = ca.vertcat(psi_dot*w3 - L_dot*w0, L_dot*w2 + psi_dot*w1)
    return [pos, vel]


com = _build("com", [("x", 4), ("p", 5)], ["pos", "vel"], _com)


def _contact(x, p):
    """ground x of the contact point, same frame as com"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, rho, = ca.vertsplit(p)
    x_c = ca.vertcat(psi*rho)
    return [x_c]


contact = _build("contact", [("x", 4), ("p", 5)], ["x_c"], _contact)


def _touchdown(v, alpha, beta, p):
    """stance state at touchdown from speed v, angle alpha, landing angle beta, eq. (13)"""
    m, g, l0, k, rho, = ca.vertsplit(p)
    w0 = ca.cos(beta)
    w1 = v*ca.cos(alpha)
    w2 = ca.sin(beta)
    w3 = v*ca.sin(alpha)
    w4 = 1/(-w2*rho - l0*w0**2 - l0*w2**2)
    x = ca.vertcat(l0, beta, w4*(-w3*(-rho - w2*l0) + w0*w1*l0), w4*(w0*w3 - w1*w2))
    return [x]


touchdown = _build("touchdown", [("v", 1), ("alpha", 1), ("beta", 1), ("p", 5)], ["x"], _touchdown)


def _touchdown_height(beta, p):
    """mass height at touchdown for landing angle beta"""
    m, g, l0, k, rho, = ca.vertsplit(p)
    z = ca.vertcat(rho + l0*ca.sin(beta))
    return [z]


touchdown_height = _build("touchdown_height", [("beta", 1), ("p", 5)], ["z"], _touchdown_height)


def _velocity_jacobian(x, p):
    """J = d(x, z)/dq, the matrix of eq. (13): (xd, zd) = J q̇"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, rho, = ca.vertsplit(p)
    w0 = ca.cos(psi)
    w1 = ca.sin(psi)
    J = ca.vertcat(ca.horzcat(-w0, rho + L*w1), ca.horzcat(w1, L*w0))
    return [J]


velocity_jacobian = _build("velocity_jacobian", [("x", 4), ("p", 5)], ["J"], _velocity_jacobian)


def _liftoff_guard(x, p):
    """zero at lift-off (spring back at rest), negative in compression; and its rate"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, rho, = ca.vertsplit(p)
    guard = ca.vertcat(L - l0)
    rate = ca.vertcat(L_dot)
    return [guard, rate]


liftoff_guard = _build("liftoff_guard", [("x", 4), ("p", 5)], ["guard", "rate"], _liftoff_guard)


def _leg_guard(x, p):
    """positive while the leg can carry load; zero in a singular leg configuration"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, rho, = ca.vertsplit(p)
    guard = ca.vertcat((rho + L*ca.sin(psi))/l0)
    return [guard]


leg_guard = _build("leg_guard", [("x", 4), ("p", 5)], ["guard"], _leg_guard)


def _grf(x, p):
    """ground reaction force on the leg (fx, fz)"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, rho, = ca.vertsplit(p)
    w0 = ca.sin(psi)
    w1 = L_dot*w0
    w2 = psi_dot*w1
    w3 = ca.cos(psi)
    w4 = L*w3
    w5 = psi_dot*w4
    w6 = L*w0
    w7 = g*m
    w8 = psi_dot**2
    w9 = w0*rho
    w10 = w9*m
    w11 = 2*L
    w12 = w11 + 2*w9
    w13 = -w0*w7 - w10*w8 - k*(w11 - 2*l0)/2 + w12*w8*m/2
    w14 = w3*rho
    w15 = 2*rho
    w16 = m*(m*(w15*w2 + w11*w14*w8)/2 - w4*w7 - psi_dot*m*(w1*w15 + 4*w5*rho)/2 - L_dot*psi_dot*w12*m)
    w17 = 1/(m**2*(L + w9)**2)
    w18 = w17*(w16 + w13*w14*m)
    w19 = w17*(w13*(w10*w11 + m*L**2 + m*rho**2) + w14*w16)
    f = ca.vertcat(m*(w2 + psi_dot*(w1 + w5) + w18*(w6 + rho) - w19*w3), m*(g + psi_dot*(L_dot*w3 - psi_dot*w6) + w0*w19 + w18*w4 + L_dot*psi_dot*w3))
    return [f]


grf = _build("grf", [("x", 4), ("p", 5)], ["f"], _grf)


def _mass_matrix(x, p):
    """stance mass matrix M(q) of eq. (10)"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l0, k, rho, = ca.vertsplit(p)
    w0 = rho*m
    w1 = -w0*ca.cos(psi)
    M = ca.vertcat(ca.horzcat(m, w1), ca.horzcat(w1, m*L**2 + m*rho**2 + 2*L*w0*ca.sin(psi)))
    return [M]


mass_matrix = _build("mass_matrix", [("x", 4), ("p", 5)], ["M"], _mass_matrix)


def _scales(p):
    """mass, gravity and length scale of the dimensionless analysis"""
    m, g, l0, k, rho, = ca.vertsplit(p)
    mass = ca.vertcat(m)
    gravity = ca.vertcat(g)
    length = ca.vertcat(l0)
    return [mass, gravity, length]


scales = _build("scales", [("p", 5)], ["mass", "gravity", "length"], _scales)


def _relations(p):
    """parameter relations, each positive when it holds"""
    m, g, l0, k, rho, = ca.vertsplit(p)
    c = ca.vertcat(l0 - rho)
    return [c]


relations = _build("relations", [("p", 5)], ["c"], _relations)


def _groups(p):
    """derived groups of the parameters (GROUPS)"""
    m, g, l0, k, rho, = ca.vertsplit(p)
    g = ca.vertcat(k*l0/(g*m), rho/l0)
    return [g]


groups = _build("groups", [("p", 5)], ["g"], _groups)


def _solve_k_tilde(value, p):
    """the parameter k that gives k_tilde = value"""
    m, g, l0, k, rho, = ca.vertsplit(p)
    k = ca.vertcat(value*g*m/l0)
    return [k]


solve_k_tilde = _build("solve_k_tilde", [("value", 1), ("p", 5)], ["k"], _solve_k_tilde)


def _solve_rho_over_l0(value, p):
    """the parameter rho that gives rho_over_l0 = value"""
    m, g, l0, k, rho, = ca.vertsplit(p)
    rho = ca.vertcat(value*l0)
    return [rho]


solve_rho_over_l0 = _build("solve_rho_over_l0", [("value", 1), ("p", 5)], ["rho"], _solve_rho_over_l0)
