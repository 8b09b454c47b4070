# generated from derive/models/segmented_slip.py by `python -m derive` (sympy 1.14.0) -- do not edit;
# regenerate with `python -m derive`. Source sha256: c724fdd44471fb4014ca2957d6d1ad8e1d5be6626d022d39c624e8d7f447f3b0
r"""Segmented-leg SLIP: a point mass at the hip of a two-segment leg with a knee torsion spring
(Rummel and Seyfarth 2008, "Stable running with segmented legs", IJRR).

The point mass m sits at the hip of a massless leg of two rigid segments, thigh l1 (hip to knee)
and shank l2 (knee to foot), joined at the knee by a torsion spring of stiffness c that is at
rest at the knee angle phi0. The point foot pivots on the ground::

                    m   hip, (x, z) = (-L cos(psi), L sin(psi))
                   /:
              l1  / :
                 /  :  L: hip -> foot distance, L^2 = l1^2 + l2^2 - 2 l1 l2 cos(phi)
         knee   o   :
      (c, phi0)  \  :  phi: knee angle between thigh and shank (pi: stretched knee)
               l2 \ :
             psi   \:
      --------------*------- ground, point foot at the origin

The coordinates are the SLIP's: the hip -> foot distance L and the leg angle psi of the foot ->
hip line from the horizontal, behind the foot. The knee angle follows from L by the law of
cosines, phi(L) = acos((l1^2 + l2^2 - L^2) / (2 l1 l2)), and the spring energy is
c (phi(L) - phi0)^2 / 2, so the leg force along the foot -> hip line is
F(L) = c (phi0 - phi) dphi/dL with the knee leverage dphi/dL = L / (l1 l2 sin(phi)): a nonlinear
leg spring (softening for a bent rest knee, phi0 > pi/2), whose leverage is singular at the
stretched knee (phi = pi, L = l1 + l2) and at the folded knee (phi = 0, L = |l1 - l2|).
The ground force lies along the foot -> hip line (massless leg, pin joints, no hip torque).

Rest length l0 = sqrt(l1^2 + l2^2 - 2 l1 l2 cos(phi0)), the hip -> foot distance at the rest
knee angle. Touchdown: L = l0 (knee at phi0) and psi = beta, touchdown height l0 sin(beta).
Lift-off: L back at l0 while lengthening (the knee back at its rest angle, zero leg force).

Dimensionless analysis: m = g = 1 and the length scale is the stretched leg l1 + l2 = 1
(not l0, which moves with phi0); defaults l1 = l2 = 0.5 and phi0 = 2.5 rad (143 deg), a
moderately bent knee as in running legs: l0 = sin(1.25) = 0.949, far enough from the stretched
knee (sin(phi0) = 0.60) that the leverage stays moderate over a stance, bent enough that the
force-length curve is visibly nonlinear. The figure stiffness is the equivalent linear
stiffness at rest in the SLIP's units, k_tilde = k_eq l0 / (m g) with
k_eq = dF/dL at L = l0 = c (l0 / (l1 l2 sin(phi0)))^2; it sets c and equals the SLIP's k_tilde
for small compressions only: at the defaults the leg softens strongly, F / (k_eq (l0 - L)) is
0.79 at L = 0.93 and 0.31 at L = 0.76, so it runs at larger k_tilde than the SLIP.

State vector x (STATE_NAMES):
     0  L          [length]  leg length, foot to hip (mass)
     1  psi        [rad]  leg angle (foot -> hip line) from the horizontal, behind the foot
     2  L_dot      [length/time]  rate of L
     3  psi_dot    [rad/time]  rate of psi

Parameter vector p (PARAM_NAMES):
     0  m          [mass]  point mass
     1  g          [length/time^2]  gravitational acceleration
     2  l1         [length]  thigh length, hip to knee
     3  l2         [length]  shank length, knee to foot
     4  c          [mass length^2/time^2/rad]  knee torsion spring stiffness
     5  phi0       [rad]  rest angle of the knee spring (pi: stretched)

Parameter bounds and dimensionless defaults:
    m          > 0   default 1.0
    g          > 0   default 1.0
    l1         > 0   default 0.5
    l2         > 0   default 0.5
    c          > 0   default None
    phi0       > 0   default 2.5

Relations:
    phi0 < pi (a bent rest knee)

Derived groups (GROUPS):
    l0         [length]  rest length, hip -> foot at the rest knee angle
    c_tilde    [1]  dimensionless knee stiffness c / (m g (l1 + l2)) (sets c)
    k_eq       [mass/time^2]  equivalent linear leg stiffness at rest, c (l0 / (l1 l2 sin phi0))^2
    k_tilde    [1]  dimensionless equivalent stiffness k_eq l0 / (m g) (sets c)

Leg guards (positive while the leg carries load):
     0  height of the hip above the ground / (l1 + l2)
     1  stretched knee: (l1 + l2 - L) / (l1 + l2)
     2  folded knee: (L^2 - (l1 - l2)^2) / (l1 + l2)^2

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
    solve_c_tilde(value, p) -> c: the parameter c that gives c_tilde = value
    solve_k_tilde(value, p) -> c: the parameter c that gives k_tilde = value
"""
import casadi as ca

NAME = "segmented_slip"
STATE_NAMES = ('L', 'psi', 'L_dot', 'psi_dot')
STATE_UNITS = ('length', 'rad', 'length/time', 'rad/time')
#: generalized coordinates: x = (q, q̇) or, for a non-conservative model, (q, q̇, t, W)
NQ = 2
#: no dissipation and no generalized force: energy is conserved in stance (else W balances it)
CONSERVATIVE = True
PARAM_NAMES = ('m', 'g', 'l1', 'l2', 'c', 'phi0')
PARAM_UNITS = ('mass', 'length/time^2', 'length', 'length', 'mass length^2/time^2/rad', 'rad')
LEG_GUARDS = ('height of the hip above the ground / (l1 + l2)', 'stretched knee: (l1 + l2 - L) / (l1 + l2)', 'folded knee: (L^2 - (l1 - l2)^2) / (l1 + l2)^2')
FUNCTIONS = ('stance_ode', 'energy', 'power', 'work', 'com', 'contact', 'touchdown', 'touchdown_height', 'velocity_jacobian', 'liftoff_guard', 'leg_guard', 'grf', 'mass_matrix', 'scales', 'relations', 'groups', 'solve_c_tilde', 'solve_k_tilde')
LABEL = 'segmented-leg SLIP'
#: (name, unit, bound, dimensionless default, description) per parameter, in p order
PARAMS = (('m', 'mass', 'positive', 1.0, 'point mass'), ('g', 'length/time^2', 'positive', 1.0, 'gravitational acceleration'), ('l1', 'length', 'positive', 0.5, 'thigh length, hip to knee'), ('l2', 'length', 'positive', 0.5, 'shank length, knee to foot'), ('c', 'mass length^2/time^2/rad', 'positive', None, 'knee torsion spring stiffness'), ('phi0', 'rad', 'positive', 2.5, 'rest angle of the knee spring (pi: stretched)'))
#: conditions on p; relations(p) is positive where each holds
RELATIONS = ('phi0 < pi (a bent rest knee)',)
#: (name, unit, description, parameter it sets or None) per derived group; groups(p) in this order
GROUPS = (('l0', 'length', 'rest length, hip -> foot at the rest knee angle', None), ('c_tilde', '1', 'dimensionless knee stiffness c / (m g (l1 + l2))', 'c'), ('k_eq', 'mass/time^2', 'equivalent linear leg stiffness at rest, c (l0 / (l1 l2 sin phi0))^2', None), ('k_tilde', '1', 'dimensionless equivalent stiffness k_eq l0 / (m g)', 'c'))
#: the name of the length unit of the dimensionless analysis (a group or the length scale's expression)
LENGTH_UNIT = 'l1 + l2'
FIGURE_STIFFNESS = 'k_tilde'
FIGURE_STIFFNESS_TEX = '$\\tilde k_{eq}$'
HIP_MAP = None
#: (name, SI unit, description) of the robot quantities from_robot(robot) takes
ROBOT_FIELDS = ()


def _build(name, inputs, outputs, body):
    syms = [ca.SX.sym(n, k) for n, k in inputs]
    return ca.Function(name, syms, body(*syms), [n for n, _ in inputs], outputs)


def _stance_ode(x, p):
    """x' = f(x, p) in stance, eq. (10)-(11)"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    w0 = 1/m
    w1 = l1**2
    w2 = l2**2
    w3 = L**2
    w4 = w1 + w2 - w3
    w5 = 1/(l1*l2)
    w6 = L*m
    xdot = ca.vertcat(L_dot, psi_dot, w0*(L*m*psi_dot**2 - g*m*ca.sin(psi) - L*w5*c*(-phi0 + ca.acos(w4*w5/2))/ca.sqrt(1 - w4**2/(4*w1*w2))), w0*(-w6*g*ca.cos(psi) - 2*L_dot*psi_dot*w6)/w3)
    return [xdot]


stance_ode = _build("stance_ode", [("x", 4), ("p", 6)], ["xdot"], _stance_ode)


def _energy(x, p):
    """total mechanical energy E = T + V (kinetic + gravity + spring)"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    w0 = L**2
    w1 = m*(L_dot**2 + w0*psi_dot**2)/2
    w2 = c*(-phi0 + ca.acos((l1**2 + l2**2 - w0)/(2*l1*l2)))**2/2 + L*g*m*ca.sin(psi)
    E = ca.vertcat(w1 + w2)
    T = ca.vertcat(w1)
    V = ca.vertcat(w2)
    return [E, T, V]


energy = _build("energy", [("x", 4), ("p", 6)], ["E", "T", "V"], _energy)


def _power(x, p):
    """power P = (Q - dD/dq̇) . q̇ of the non-conservative forces (0 for a conservative model)"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    P = ca.vertcat(0)
    return [P]


power = _build("power", [("x", 4), ("p", 6)], ["P"], _power)


def _work(x, p):
    """work W of the non-conservative forces since touchdown: E(x) - E(touchdown) = W"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    W = ca.vertcat(0)
    return [W]


work = _build("work", [("x", 4), ("p", 6)], ["W"], _work)


def _com(x, p):
    """mass position (stance ground frame) and velocity"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    w0 = ca.cos(psi)
    w1 = L*w0
    w2 = ca.sin(psi)
    w3 = L*w2
    pos = ca.vertcat(-w1, w3)
    vel = ca.vertcat(psi_dot*w3 - L_dot*w0, L_dot*w2 + psi_dot*w1)
    return [pos, vel]


com = _build("com", [("x", 4), ("p", 6)], ["pos", "vel"], _com)


def _contact(x, p):
    """ground x of the contact point, same frame as com"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    x_c = ca.vertcat(0)
    return [x_c]


contact = _build("contact", [("x", 4), ("p", 6)], ["x_c"], _contact)


def _touchdown(v, alpha, beta, p):
    """stance state at touchdown from speed v, angle alpha, landing angle beta, eq. (13)"""
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    w0 = ca.sqrt(l1**2 + l2**2 - 2*l1*l2*ca.cos(phi0))
    w1 = ca.sin(alpha)
    w2 = ca.sin(beta)
    w3 = v*w2
    w4 = ca.cos(alpha)
    w5 = ca.cos(beta)
    w6 = v*w5
    w7 = 1/(-w0*w2**2 - w0*w5**2)
    x = ca.vertcat(w0, beta, w7*(w0*w1*w3 + w0*w4*w6), w7*(w1*w6 - w3*w4))
    return [x]


touchdown = _build("touchdown", [("v", 1), ("alpha", 1), ("beta", 1), ("p", 6)], ["x"], _touchdown)


def _touchdown_height(beta, p):
    """mass height at touchdown for landing angle beta"""
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    z = ca.vertcat(ca.sqrt(l1**2 + l2**2 - 2*l1*l2*ca.cos(phi0))*ca.sin(beta))
    return [z]


touchdown_height = _build("touchdown_height", [("beta", 1), ("p", 6)], ["z"], _touchdown_height)


def _velocity_jacobian(x, p):
    """J = d(x, z)/dq, the matrix of eq. (13): (xd, zd) = J q̇"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    w0 = ca.cos(psi)
    w1 = ca.sin(psi)
    J = ca.vertcat(ca.horzcat(-w0, L*w1), ca.horzcat(w1, L*w0))
    return [J]


velocity_jacobian = _build("velocity_jacobian", [("x", 4), ("p", 6)], ["J"], _velocity_jacobian)


def _liftoff_guard(x, p):
    """zero at lift-off (spring back at rest), negative in compression; and its rate"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    guard = ca.vertcat(L - ca.sqrt(l1**2 + l2**2 - 2*l1*l2*ca.cos(phi0)))
    rate = ca.vertcat(L_dot)
    return [guard, rate]


liftoff_guard = _build("liftoff_guard", [("x", 4), ("p", 6)], ["guard", "rate"], _liftoff_guard)


def _leg_guard(x, p):
    """positive while the leg can carry load; zero in a singular leg configuration"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    w0 = l1 + l2
    w1 = 1/w0
    guard = ca.vertcat(L*w1*ca.sin(psi), w1*(w0 - L), (L**2 - (l1 - l2)**2)/w0**2)
    return [guard]


leg_guard = _build("leg_guard", [("x", 4), ("p", 6)], ["guard"], _leg_guard)


def _grf(x, p):
    """ground reaction force on the leg (fx, fz)"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    w0 = ca.sin(psi)
    w1 = L_dot*w0
    w2 = ca.cos(psi)
    w3 = L*psi_dot
    w4 = 1/m
    w5 = w4*(-2*L_dot*w3*m - L*w2*g*m)/L
    w6 = l1**2
    w7 = l2**2
    w8 = w6 + w7 - L**2
    w9 = 1/(l1*l2)
    w10 = w4*(L*m*psi_dot**2 - w0*g*m - L*w9*c*(-phi0 + ca.acos(w8*w9/2))/ca.sqrt(1 - w8**2/(4*w6*w7)))
    f = ca.vertcat(m*(psi_dot*w1 + psi_dot*(w1 + w2*w3) + w0*w5 - w10*w2), m*(g + psi_dot*(L_dot*w2 - w0*w3) + w0*w10 + w2*w5 + L_dot*psi_dot*w2))
    return [f]


grf = _build("grf", [("x", 4), ("p", 6)], ["f"], _grf)


def _mass_matrix(x, p):
    """stance mass matrix M(q) of eq. (10)"""
    L, psi, L_dot, psi_dot, = ca.vertsplit(x)
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    M = ca.vertcat(ca.horzcat(m, 0), ca.horzcat(0, m*L**2))
    return [M]


mass_matrix = _build("mass_matrix", [("x", 4), ("p", 6)], ["M"], _mass_matrix)


def _scales(p):
    """mass, gravity and length scale of the dimensionless analysis"""
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    mass = ca.vertcat(m)
    gravity = ca.vertcat(g)
    length = ca.vertcat(l1 + l2)
    return [mass, gravity, length]


scales = _build("scales", [("p", 6)], ["mass", "gravity", "length"], _scales)


def _relations(p):
    """parameter relations, each positive when it holds"""
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    c = ca.vertcat(ca.pi - phi0)
    return [c]


relations = _build("relations", [("p", 6)], ["c"], _relations)


def _groups(p):
    """derived groups of the parameters (GROUPS)"""
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    w0 = l1**2
    w1 = l2**2
    w2 = w0 + w1 - 2*l1*l2*ca.cos(phi0)
    w3 = c/(g*m)
    w4 = 1/(w0*w1*ca.sin(phi0)**2)
    g = ca.vertcat(ca.sqrt(w2), w3/(l1 + l2), w2*w4*c, w3*w4*w2**((3/2)))
    return [g]


groups = _build("groups", [("p", 6)], ["g"], _groups)


def _solve_c_tilde(value, p):
    """the parameter c that gives c_tilde = value"""
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    c = ca.vertcat(value*g*m*(l1 + l2))
    return [c]


solve_c_tilde = _build("solve_c_tilde", [("value", 1), ("p", 6)], ["c"], _solve_c_tilde)


def _solve_k_tilde(value, p):
    """the parameter c that gives k_tilde = value"""
    m, g, l1, l2, c, phi0, = ca.vertsplit(p)
    w0 = l1**2
    w1 = l2**2
    c = ca.vertcat(value*w0*w1*g*m*ca.sin(phi0)**2/(w0 + w1 - 2*l1*l2*ca.cos(phi0))**((3/2)))
    return [c]


solve_k_tilde = _build("solve_k_tilde", [("value", 1), ("p", 6)], ["c"], _solve_k_tilde)
