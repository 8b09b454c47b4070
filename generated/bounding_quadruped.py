# generated from derive/models/bounding_quadruped.py by `python -m derive` (sympy 1.14.0) -- do not edit;
# regenerate with `python -m derive`. Source sha256: 5e5e90b86a250361ef237a293d59be1d4bd196163765738cd0899757ffd09a06
r"""Sagittal bounding quadruped: a rigid body with pitch inertia on a hind and a front spring leg
(Poulakakis, Papadopoulos & Buehler 2006, Int. J. Robot. Res. 25:669; the slip_quadruped of
Legged_Model_Zoo).

A rigid body of mass m and pitch inertia J about its center of mass; the hips sit a distance d
behind and ahead of it on the body's axis. Each leg is a massless linear spring (rest length
l0, stiffness k) with a point foot that stays put on the ground in its stance::

               hind hip      (x, z), pitch      front hip
                  o===============*===============o      body: m, J; hips at -d and +d
                  |\                               \
          L_hind  | \                               \  L_front: each pushes with k (l0 - L)
                  |  \                               \
      ------------*---*-------------------------------*------- ground
                  foot_hind                        foot_front

pitch is positive nose up. A leg in flight is held at its angle of attack (alpha_hind,
alpha_front, from the ground, foot in front of its hip) and lands when its foot reaches the
ground; it lifts off when its force is back at zero (L = l0). Section: the flight apex
(z_dot = 0 descending) with state (z, pitch, pitch_dot); the system energy fixes x_dot. A
bounding stride (hind stance, flight, front stance, flight) crosses it twice: its map returns
at the second apex.

Hybrid state vector x (STATE_NAMES):
     0  x          [length]  horizontal position of the center of mass
     1  z          [length]  height of the center of mass
     2  pitch      [rad]  pitch of the body, nose up
     3  x_dot      [length/time]  horizontal speed
     4  z_dot      [length/time]  vertical speed
     5  pitch_dot  [rad/time]  pitch rate
     6  foot_hind  [length]  ground x of the hind foot (in its stance)
     7  foot_front [length]  ground x of the front foot (in its stance)

Parameter vector p (PARAM_NAMES):
     0  m          [mass]  body mass
     1  g          [length/time^2]  gravitational acceleration
     2  l0         [length]  leg rest length
     3  k          [mass/time^2]  stiffness of each leg spring
     4  J          [mass length^2]  pitch inertia about the center of mass
     5  d          [length]  half the hip distance: center of mass to each hip
     6  alpha_hind [rad]  angle of attack of the hind leg, from the ground
     7  alpha_front [rad]  angle of attack of the front leg, from the ground

Contact modes (MODES): flight (no leg), hind (hind), front (front), hind_front (hind, front)

Sections (SECTIONS):
    apex         flight apex: z_dot = 0 descending, no foot on the ground; a bounding stride returns at the second apex

Functions (casadi.Function, named inputs and outputs):
    ode_flight(x, p) -> xdot: x' = f(x, p) with no leg in stance (the feet do not move)
    energy_flight(x, p) -> E, T, V: energy E = T + V with no leg in stance (gravity and leg springs)
    ode_hind(x, p) -> xdot: x' = f(x, p) with hind in stance (the feet do not move)
    energy_hind(x, p) -> E, T, V: energy E = T + V with hind in stance (gravity and leg springs)
    ode_front(x, p) -> xdot: x' = f(x, p) with front in stance (the feet do not move)
    energy_front(x, p) -> E, T, V: energy E = T + V with front in stance (gravity and leg springs)
    ode_hind_front(x, p) -> xdot: x' = f(x, p) with hind, front in stance (the feet do not move)
    energy_hind_front(x, p) -> E, T, V: energy E = T + V with hind, front in stance (gravity and leg springs)
    leg_hind(x, p) -> length, force, grf, hip: the hind leg in stance: its length, axial force (positive pushing), the ground force on it (fx, fz) and its hip's position (x, z)
    liftoff_hind(x, p) -> guard, rate: lift-off guard of the hind leg, -F/(m g): negative while it pushes, zero at lift-off; and its rate
    touchdown_hind(x, p) -> guard, rate, foot: touchdown guard of the hind leg held at its angle of attack: minus its foot height over the length scale (zero at touchdown, rising); its rate; and the ground x where the foot lands
    leg_front(x, p) -> length, force, grf, hip: the front leg in stance: its length, axial force (positive pushing), the ground force on it (fx, fz) and its hip's position (x, z)
    liftoff_front(x, p) -> guard, rate: lift-off guard of the front leg, -F/(m g): negative while it pushes, zero at lift-off; and its rate
    touchdown_front(x, p) -> guard, rate, foot: touchdown guard of the front leg held at its angle of attack: minus its foot height over the length scale (zero at touchdown, rising); its rate; and the ground x where the foot lands
    fall(x, p) -> guard: the body's height over the length scale: positive while it is off the ground
    section_apex(x, p) -> guard, rate: section guard of apex (zero on the section, rising through it) and its rate
    section_apex_state(s, E, p) -> x: the hybrid state on apex from its coordinates s (z, pitch, pitch_dot) and the energy E (x_dot > 0 from E; the other feet 0)
    section_apex_coords(x, p) -> s: the coordinates s of apex of a hybrid state
    scales(p) -> mass, gravity, length: mass, gravity and length scale of the dimensionless analysis
    relations(p) -> c: parameter relations, each positive when it holds
    groups(p) -> g: derived groups of the parameters (GROUPS)
    solve_k_tilde(value, p) -> k: the parameter k that gives k_tilde = value
    solve_J_tilde(value, p) -> J: the parameter J that gives J_tilde = value
"""
import casadi as ca

NAME = "bounding_quadruped"
#: a body on several legs (derive/legs.py); not a one-leg stance model
KIND = 'legged'
STATE_NAMES = ('x', 'z', 'pitch', 'x_dot', 'z_dot', 'pitch_dot', 'foot_hind', 'foot_front')
STATE_UNITS = ('length', 'length', 'rad', 'length/time', 'length/time', 'rad/time', 'length', 'length')
#: body coordinates: x = (q, q̇, one foot x per leg)
NQ = 3
PARAM_NAMES = ('m', 'g', 'l0', 'k', 'J', 'd', 'alpha_hind', 'alpha_front')
PARAM_UNITS = ('mass', 'length/time^2', 'length', 'mass/time^2', 'mass length^2', 'length', 'rad', 'rad')
#: (name, description, frame of the angle of attack) per leg, in foot order
LEGS = (('hind', 'the hind leg: a linear spring k (l0 - L), hip at -d on the body axis', 'world'), ('front', 'the front leg: a linear spring k (l0 - L), hip at d on the body axis', 'world'))
#: (name, legs in stance) per contact mode; ode_<name>, energy_<name>
MODES = (('flight', ()), ('hind', ('hind',)), ('front', ('front',)), ('hind_front', ('hind', 'front')))
#: (name, section, kind, its stance legs, coordinate names, rate fixed by the energy, symmetric, description, the crossing its map returns at)
SECTIONS = (('apex', 'apex', 'apex', (), ('z', 'pitch', 'pitch_dot'), 'x_dot', True, 'flight apex: z_dot = 0 descending, no foot on the ground; a bounding stride returns at the second apex', 2),)
#: the parameters that are angles of attack (set from a landing angle)
LANDING_ANGLES = ('alpha_hind', 'alpha_front')
FUNCTIONS = ('ode_flight', 'energy_flight', 'ode_hind', 'energy_hind', 'ode_front', 'energy_front', 'ode_hind_front', 'energy_hind_front', 'leg_hind', 'liftoff_hind', 'touchdown_hind', 'leg_front', 'liftoff_front', 'touchdown_front', 'fall', 'section_apex', 'section_apex_state', 'section_apex_coords', 'scales', 'relations', 'groups', 'solve_k_tilde', 'solve_J_tilde')
LABEL = 'bounding quadruped'
#: (name, unit, bound, dimensionless default, description) per parameter, in p order
PARAMS = (('m', 'mass', 'positive', 1.0, 'body mass'), ('g', 'length/time^2', 'positive', 1.0, 'gravitational acceleration'), ('l0', 'length', 'positive', 1.0, 'leg rest length'), ('k', 'mass/time^2', 'positive', None, 'stiffness of each leg spring'), ('J', 'mass length^2', 'positive', None, 'pitch inertia about the center of mass'), ('d', 'length', 'positive', None, 'half the hip distance: center of mass to each hip'), ('alpha_hind', 'rad', 'positive', None, 'angle of attack of the hind leg, from the ground'), ('alpha_front', 'rad', 'positive', None, 'angle of attack of the front leg, from the ground'))
#: conditions on p; relations(p) is positive where each holds
RELATIONS = ()
#: (name, unit, description, parameter it sets or None) per derived group; groups(p) in this order
GROUPS = (('k_tilde', '1', 'dimensionless leg stiffness k l0 / (m g)', 'k'), ('J_tilde', '1', 'dimensionless pitch inertia J / (m d^2)', 'J'))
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


def _ode_flight(x, p):
    """x' = f(x, p) with no leg in stance (the feet do not move)"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    xdot = ca.vertcat(x_dot, z_dot, pitch_dot, 0, -g, 0, 0, 0)
    return [xdot]


ode_flight = _build("ode_flight", [("x", 8), ("p", 8)], ["xdot"], _ode_flight)


def _energy_flight(x, p):
    """energy E = T + V with no leg in stance (gravity and leg springs)"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    w0 = z*g*m
    w1 = J*pitch_dot**2/2 + m*(x_dot**2 + z_dot**2)/2
    E = ca.vertcat(w0 + w1)
    T = ca.vertcat(w1)
    V = ca.vertcat(w0)
    return [E, T, V]


energy_flight = _build("energy_flight", [("x", 8), ("p", 8)], ["E", "T", "V"], _energy_flight)


def _ode_hind(x, p):
    """x' = f(x, p) with hind in stance (the feet do not move)"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    w0 = 1/m
    w1 = d*ca.cos(pitch)
    w2 = x - foot_hind - w1
    w3 = ca.sin(pitch)
    w4 = z - w3*d
    w5 = ca.sqrt(w2**2 + w4**2)
    w6 = 1/w5
    w7 = l0 - w5
    w8 = w6*w7*k
    xdot = ca.vertcat(x_dot, z_dot, pitch_dot, w0*w2*w8, w0*(-g*m + w4*w6*w7*k), w8*(-w1*w4 + w2*w3*d)/J, 0, 0)
    return [xdot]


ode_hind = _build("ode_hind", [("x", 8), ("p", 8)], ["xdot"], _ode_hind)


def _energy_hind(x, p):
    """energy E = T + V with hind in stance (gravity and leg springs)"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    w0 = J*pitch_dot**2/2 + m*(x_dot**2 + z_dot**2)/2
    w1 = k*(l0 - ca.sqrt((z - d*ca.sin(pitch))**2 + (x - foot_hind - d*ca.cos(pitch))**2))**2/2 + z*g*m
    E = ca.vertcat(w0 + w1)
    T = ca.vertcat(w0)
    V = ca.vertcat(w1)
    return [E, T, V]


energy_hind = _build("energy_hind", [("x", 8), ("p", 8)], ["E", "T", "V"], _energy_hind)


def _ode_front(x, p):
    """x' = f(x, p) with front in stance (the feet do not move)"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    w0 = 1/m
    w1 = d*ca.cos(pitch)
    w2 = w1 + x - foot_front
    w3 = d*ca.sin(pitch)
    w4 = w3 + z
    w5 = ca.sqrt(w2**2 + w4**2)
    w6 = 1/w5
    w7 = l0 - w5
    w8 = w6*w7*k
    xdot = ca.vertcat(x_dot, z_dot, pitch_dot, w0*w2*w8, w0*(-g*m + w4*w6*w7*k), w8*(w1*w4 - w2*w3)/J, 0, 0)
    return [xdot]


ode_front = _build("ode_front", [("x", 8), ("p", 8)], ["xdot"], _ode_front)


def _energy_front(x, p):
    """energy E = T + V with front in stance (gravity and leg springs)"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    w0 = J*pitch_dot**2/2 + m*(x_dot**2 + z_dot**2)/2
    w1 = k*(l0 - ca.sqrt((z + d*ca.sin(pitch))**2 + (x - foot_front + d*ca.cos(pitch))**2))**2/2 + z*g*m
    E = ca.vertcat(w0 + w1)
    T = ca.vertcat(w0)
    V = ca.vertcat(w1)
    return [E, T, V]


energy_front = _build("energy_front", [("x", 8), ("p", 8)], ["E", "T", "V"], _energy_front)


def _ode_hind_front(x, p):
    """x' = f(x, p) with hind, front in stance (the feet do not move)"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    w0 = 1/m
    w1 = d*ca.cos(pitch)
    w2 = w1 + x - foot_front
    w3 = ca.sin(pitch)
    w4 = w3*d
    w5 = w4 + z
    w6 = ca.sqrt(w2**2 + w5**2)
    w7 = k*(l0 - w6)/w6
    w8 = x - foot_hind - w1
    w9 = z - w4
    w10 = ca.sqrt(w8**2 + w9**2)
    w11 = k*(l0 - w10)/w10
    xdot = ca.vertcat(x_dot, z_dot, pitch_dot, w0*(w11*w8 + w2*w7), w0*(w11*w9 + w5*w7 - g*m), (w11*(-w1*w9 + w3*w8*d) + w7*(w1*w5 - w2*w4))/J, 0, 0)
    return [xdot]


ode_hind_front = _build("ode_hind_front", [("x", 8), ("p", 8)], ["xdot"], _ode_hind_front)


def _energy_hind_front(x, p):
    """energy E = T + V with hind, front in stance (gravity and leg springs)"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    w0 = J*pitch_dot**2/2 + m*(x_dot**2 + z_dot**2)/2
    w1 = d*ca.sin(pitch)
    w2 = d*ca.cos(pitch)
    w3 = k/2
    w4 = w3*(l0 - ca.sqrt((w1 + z)**2 + (w2 + x - foot_front)**2))**2 + w3*(l0 - ca.sqrt((z - w1)**2 + (x - foot_hind - w2)**2))**2 + z*g*m
    E = ca.vertcat(w0 + w4)
    T = ca.vertcat(w0)
    V = ca.vertcat(w4)
    return [E, T, V]


energy_hind_front = _build("energy_hind_front", [("x", 8), ("p", 8)], ["E", "T", "V"], _energy_hind_front)


def _leg_hind(x, p):
    """the hind leg in stance: its length, axial force (positive pushing), the ground force on it (fx, fz) and its hip's position (x, z)"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    w0 = z - d*ca.sin(pitch)
    w1 = -x + d*ca.cos(pitch)
    w2 = -foot_hind - w1
    w3 = ca.sqrt(w0**2 + w2**2)
    w4 = k*(l0 - w3)
    w5 = w4/w3
    length = ca.vertcat(w3)
    force = ca.vertcat(w4)
    grf = ca.vertcat(w2*w5, w0*w5)
    hip = ca.vertcat(-w1, w0)
    return [length, force, grf, hip]


leg_hind = _build("leg_hind", [("x", 8), ("p", 8)], ["length", "force", "grf", "hip"], _leg_hind)


def _liftoff_hind(x, p):
    """lift-off guard of the hind leg, -F/(m g): negative while it pushes, zero at lift-off; and its rate"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    w0 = ca.sin(pitch)
    w1 = z - w0*d
    w2 = d*ca.cos(pitch)
    w3 = x - foot_hind - w2
    w4 = ca.sqrt(w1**2 + w3**2)
    w5 = k/(g*m)
    w6 = w5/w4
    guard = ca.vertcat(-w5*(l0 - w4))
    rate = ca.vertcat(pitch_dot*w6*(-w1*w2 + w0*w3*d) + w1*w6*z_dot + w3*w6*x_dot)
    return [guard, rate]


liftoff_hind = _build("liftoff_hind", [("x", 8), ("p", 8)], ["guard", "rate"], _liftoff_hind)


def _touchdown_hind(x, p):
    """touchdown guard of the hind leg held at its angle of attack: minus its foot height over the length scale (zero at touchdown, rising); its rate; and the ground x where the foot lands"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    w0 = 1/l0
    w1 = d*ca.cos(pitch)
    guard = ca.vertcat(w0*(-z + d*ca.sin(pitch) + l0*ca.sin(alpha_hind)))
    rate = ca.vertcat(-w0*z_dot + pitch_dot*w0*w1)
    foot = ca.vertcat(x - w1 + l0*ca.cos(alpha_hind))
    return [guard, rate, foot]


touchdown_hind = _build("touchdown_hind", [("x", 8), ("p", 8)], ["guard", "rate", "foot"], _touchdown_hind)


def _leg_front(x, p):
    """the front leg in stance: its length, axial force (positive pushing), the ground force on it (fx, fz) and its hip's position (x, z)"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    w0 = z + d*ca.sin(pitch)
    w1 = x + d*ca.cos(pitch)
    w2 = w1 - foot_front
    w3 = ca.sqrt(w0**2 + w2**2)
    w4 = k*(l0 - w3)
    w5 = w4/w3
    length = ca.vertcat(w3)
    force = ca.vertcat(w4)
    grf = ca.vertcat(w2*w5, w0*w5)
    hip = ca.vertcat(w1, w0)
    return [length, force, grf, hip]


leg_front = _build("leg_front", [("x", 8), ("p", 8)], ["length", "force", "grf", "hip"], _leg_front)


def _liftoff_front(x, p):
    """lift-off guard of the front leg, -F/(m g): negative while it pushes, zero at lift-off; and its rate"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    w0 = d*ca.sin(pitch)
    w1 = w0 + z
    w2 = d*ca.cos(pitch)
    w3 = w2 + x - foot_front
    w4 = ca.sqrt(w1**2 + w3**2)
    w5 = k/(g*m)
    w6 = w5/w4
    guard = ca.vertcat(-w5*(l0 - w4))
    rate = ca.vertcat(pitch_dot*w6*(w1*w2 - w0*w3) + w1*w6*z_dot + w3*w6*x_dot)
    return [guard, rate]


liftoff_front = _build("liftoff_front", [("x", 8), ("p", 8)], ["guard", "rate"], _liftoff_front)


def _touchdown_front(x, p):
    """touchdown guard of the front leg held at its angle of attack: minus its foot height over the length scale (zero at touchdown, rising); its rate; and the ground x where the foot lands"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    w0 = 1/l0
    w1 = d*ca.cos(pitch)
    guard = ca.vertcat(w0*(-z + l0*ca.sin(alpha_front) - d*ca.sin(pitch)))
    rate = ca.vertcat(-w0*z_dot - pitch_dot*w0*w1)
    foot = ca.vertcat(w1 + x + l0*ca.cos(alpha_front))
    return [guard, rate, foot]


touchdown_front = _build("touchdown_front", [("x", 8), ("p", 8)], ["guard", "rate", "foot"], _touchdown_front)


def _fall(x, p):
    """the body's height over the length scale: positive while it is off the ground"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    guard = ca.vertcat(z/l0)
    return [guard]


fall = _build("fall", [("x", 8), ("p", 8)], ["guard"], _fall)


def _section_apex(x, p):
    """section guard of apex (zero on the section, rising through it) and its rate"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    guard = ca.vertcat(-z_dot/(ca.sqrt(g)*ca.sqrt(l0)))
    rate = ca.vertcat(0)
    return [guard, rate]


section_apex = _build("section_apex", [("x", 8), ("p", 8)], ["guard", "rate"], _section_apex)


def _section_apex_state(s, E, p):
    """the hybrid state on apex from its coordinates s (z, pitch, pitch_dot) and the energy E (x_dot > 0 from E; the other feet 0)"""
    s_z, s_pitch, s_pitch_dot, = ca.vertsplit(s)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    x = ca.vertcat(0, s_z, s_pitch, ca.sqrt(2*E - J*s_pitch_dot**2 - 2*s_z*g*m)/ca.sqrt(m), 0, s_pitch_dot, 0, 0)
    return [x]


section_apex_state = _build("section_apex_state", [("s", 3), ("E", 1), ("p", 8)], ["x"], _section_apex_state)


def _section_apex_coords(x, p):
    """the coordinates s of apex of a hybrid state"""
    x, z, pitch, x_dot, z_dot, pitch_dot, foot_hind, foot_front, = ca.vertsplit(x)
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    s = ca.vertcat(z, pitch, pitch_dot)
    return [s]


section_apex_coords = _build("section_apex_coords", [("x", 8), ("p", 8)], ["s"], _section_apex_coords)


def _scales(p):
    """mass, gravity and length scale of the dimensionless analysis"""
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    mass = ca.vertcat(m)
    gravity = ca.vertcat(g)
    length = ca.vertcat(l0)
    return [mass, gravity, length]


scales = _build("scales", [("p", 8)], ["mass", "gravity", "length"], _scales)


def _relations(p):
    """parameter relations, each positive when it holds"""
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    c = ca.SX(0, 1)
    return [c]


relations = _build("relations", [("p", 8)], ["c"], _relations)


def _groups(p):
    """derived groups of the parameters (GROUPS)"""
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    w0 = 1/m
    g = ca.vertcat(w0*k*l0/g, w0*J/d**2)
    return [g]


groups = _build("groups", [("p", 8)], ["g"], _groups)


def _solve_k_tilde(value, p):
    """the parameter k that gives k_tilde = value"""
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    k = ca.vertcat(value*g*m/l0)
    return [k]


solve_k_tilde = _build("solve_k_tilde", [("value", 1), ("p", 8)], ["k"], _solve_k_tilde)


def _solve_J_tilde(value, p):
    """the parameter J that gives J_tilde = value"""
    m, g, l0, k, J, d, alpha_hind, alpha_front, = ca.vertsplit(p)
    J = ca.vertcat(value*m*d**2)
    return [J]


solve_J_tilde = _build("solve_J_tilde", [("value", 1), ("p", 8)], ["J"], _solve_J_tilde)
