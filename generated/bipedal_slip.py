# generated from derive/models/bipedal_slip.py by `python -m derive` (sympy 1.14.0) -- do not edit;
# regenerate with `python -m derive`. Source sha256: 20be35e8957c4f2575873d8b5cf73b26a59e9280d58cb2cad83de4c27d45a52a
r"""Bipedal spring-mass model (Geyer, Seyfarth & Blickhan 2006, Proc. R. Soc. B 273:2861).

A point mass m on two massless linear leg springs of rest length l0 and stiffness k each; each
foot stays put on the ground during its stance::

                    m  (x, z)
                   / \
          L_left  /   \  L_right: each leg pushes with k (l0 - L) while its foot is down
                 /     \
      ----------*-------*---------- ground
           foot_left   foot_right

A swing leg is held at the angle of attack alpha0 (from the ground, foot in front) and lands
when the mass descends to l0 sin(alpha0); a stance leg lifts off when its force is back at
zero (L = l0). It walks (single support, double support while both feet are down) and runs
(single stance and flight). alpha0 is rslip's landing angle beta; the tools take the system
energy E as the setting. Sections: the vertical leg orientation (VLO, the mass above the
stance foot in single support; state (z, z_dot), x_dot from E) and the flight apex (state z).

Hybrid state vector x (STATE_NAMES):
     0  x          [length]  horizontal position of the mass
     1  z          [length]  height of the mass above the ground
     2  x_dot      [length/time]  horizontal speed
     3  z_dot      [length/time]  vertical speed
     4  foot_left  [length]  ground x of the left foot (in its stance)
     5  foot_right [length]  ground x of the right foot (in its stance)

Parameter vector p (PARAM_NAMES):
     0  m          [mass]  point mass
     1  g          [length/time^2]  gravitational acceleration
     2  l0         [length]  leg rest length
     3  k          [mass/time^2]  stiffness of each leg spring
     4  alpha0     [rad]  angle of attack of the swing leg, from the ground (rslip's landing angle beta)

Contact modes (MODES): flight (no leg), left (left), right (right), left_right (left, right)

Sections (SECTIONS):
    vlo_left     vertical leg orientation: the mass above the stance foot in single support
    vlo_right    vertical leg orientation: the mass above the stance foot in single support
    apex         flight apex: z_dot = 0 descending, no foot on the ground

Functions (casadi.Function, named inputs and outputs):
    ode_flight(x, p) -> xdot: x' = f(x, p) with no leg in stance (the feet do not move)
    energy_flight(x, p) -> E, T, V: energy E = T + V with no leg in stance (gravity and leg springs)
    ode_left(x, p) -> xdot: x' = f(x, p) with left in stance (the feet do not move)
    energy_left(x, p) -> E, T, V: energy E = T + V with left in stance (gravity and leg springs)
    ode_right(x, p) -> xdot: x' = f(x, p) with right in stance (the feet do not move)
    energy_right(x, p) -> E, T, V: energy E = T + V with right in stance (gravity and leg springs)
    ode_left_right(x, p) -> xdot: x' = f(x, p) with left, right in stance (the feet do not move)
    energy_left_right(x, p) -> E, T, V: energy E = T + V with left, right in stance (gravity and leg springs)
    leg_left(x, p) -> length, force, grf, hip: the left leg in stance: its length, axial force (positive pushing), the ground force on it (fx, fz) and its hip's position (x, z)
    liftoff_left(x, p) -> guard, rate: lift-off guard of the left leg, -F/(m g): negative while it pushes, zero at lift-off; and its rate
    touchdown_left(x, p) -> guard, rate, foot: touchdown guard of the left leg held at its angle of attack: minus its foot height over the length scale (zero at touchdown, rising); its rate; and the ground x where the foot lands
    leg_right(x, p) -> length, force, grf, hip: the right leg in stance: its length, axial force (positive pushing), the ground force on it (fx, fz) and its hip's position (x, z)
    liftoff_right(x, p) -> guard, rate: lift-off guard of the right leg, -F/(m g): negative while it pushes, zero at lift-off; and its rate
    touchdown_right(x, p) -> guard, rate, foot: touchdown guard of the right leg held at its angle of attack: minus its foot height over the length scale (zero at touchdown, rising); its rate; and the ground x where the foot lands
    fall(x, p) -> guard: the body's height over the length scale: positive while it is off the ground
    section_vlo_left(x, p) -> guard, rate: section guard of vlo_left (zero on the section, rising through it) and its rate
    section_vlo_left_state(s, E, p) -> x: the hybrid state on vlo_left from its coordinates s (z, z_dot) and the energy E (x_dot > 0 from E; the other feet 0)
    section_vlo_left_coords(x, p) -> s: the coordinates s of vlo_left of a hybrid state
    section_vlo_right(x, p) -> guard, rate: section guard of vlo_right (zero on the section, rising through it) and its rate
    section_vlo_right_state(s, E, p) -> x: the hybrid state on vlo_right from its coordinates s (z, z_dot) and the energy E (x_dot > 0 from E; the other feet 0)
    section_vlo_right_coords(x, p) -> s: the coordinates s of vlo_right of a hybrid state
    section_apex(x, p) -> guard, rate: section guard of apex (zero on the section, rising through it) and its rate
    section_apex_state(s, E, p) -> x: the hybrid state on apex from its coordinates s (z) and the energy E (x_dot > 0 from E; the other feet 0)
    section_apex_coords(x, p) -> s: the coordinates s of apex of a hybrid state
    scales(p) -> mass, gravity, length: mass, gravity and length scale of the dimensionless analysis
    relations(p) -> c: parameter relations, each positive when it holds
    groups(p) -> g: derived groups of the parameters (GROUPS)
    solve_k_tilde(value, p) -> k: the parameter k that gives k_tilde = value
"""
import casadi as ca

NAME = "bipedal_slip"
#: a body on several legs (derive/legs.py); not a one-leg stance model
KIND = 'legged'
STATE_NAMES = ('x', 'z', 'x_dot', 'z_dot', 'foot_left', 'foot_right')
STATE_UNITS = ('length', 'length', 'length/time', 'length/time', 'length', 'length')
#: body coordinates: x = (q, q̇, one foot x per leg)
NQ = 2
PARAM_NAMES = ('m', 'g', 'l0', 'k', 'alpha0')
PARAM_UNITS = ('mass', 'length/time^2', 'length', 'mass/time^2', 'rad')
#: (name, description, frame of the angle of attack) per leg, in foot order
LEGS = (('left', 'the left leg: a linear spring k (l0 - L)', 'world'), ('right', 'the right leg: a linear spring k (l0 - L)', 'world'))
#: (name, legs in stance) per contact mode; ode_<name>, energy_<name>
MODES = (('flight', ()), ('left', ('left',)), ('right', ('right',)), ('left_right', ('left', 'right')))
#: (name, section, kind, its stance legs, coordinate names, rate fixed by the energy, symmetric, description, the crossing its map returns at)
SECTIONS = (('vlo_left', 'vlo', 'vlo', ('left',), ('z', 'z_dot'), 'x_dot', True, 'vertical leg orientation: the mass above the stance foot in single support', 1), ('vlo_right', 'vlo', 'vlo', ('right',), ('z', 'z_dot'), 'x_dot', True, 'vertical leg orientation: the mass above the stance foot in single support', 1), ('apex', 'apex', 'apex', (), ('z',), 'x_dot', True, 'flight apex: z_dot = 0 descending, no foot on the ground', 1))
#: the parameters that are angles of attack (set from a landing angle)
LANDING_ANGLES = ('alpha0',)
FUNCTIONS = ('ode_flight', 'energy_flight', 'ode_left', 'energy_left', 'ode_right', 'energy_right', 'ode_left_right', 'energy_left_right', 'leg_left', 'liftoff_left', 'touchdown_left', 'leg_right', 'liftoff_right', 'touchdown_right', 'fall', 'section_vlo_left', 'section_vlo_left_state', 'section_vlo_left_coords', 'section_vlo_right', 'section_vlo_right_state', 'section_vlo_right_coords', 'section_apex', 'section_apex_state', 'section_apex_coords', 'scales', 'relations', 'groups', 'solve_k_tilde')
LABEL = 'bipedal SLIP'
#: (name, unit, bound, dimensionless default, description) per parameter, in p order
PARAMS = (('m', 'mass', 'positive', 1.0, 'point mass'), ('g', 'length/time^2', 'positive', 1.0, 'gravitational acceleration'), ('l0', 'length', 'positive', 1.0, 'leg rest length'), ('k', 'mass/time^2', 'positive', None, 'stiffness of each leg spring'), ('alpha0', 'rad', 'positive', None, "angle of attack of the swing leg, from the ground (rslip's landing angle beta)"))
#: conditions on p; relations(p) is positive where each holds
RELATIONS = ()
#: (name, unit, description, parameter it sets or None) per derived group; groups(p) in this order
GROUPS = (('k_tilde', '1', 'dimensionless leg stiffness k l0 / (m g)', 'k'),)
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
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    xdot = ca.vertcat(x_dot, z_dot, 0, -g, 0, 0)
    return [xdot]


ode_flight = _build("ode_flight", [("x", 6), ("p", 5)], ["xdot"], _ode_flight)


def _energy_flight(x, p):
    """energy E = T + V with no leg in stance (gravity and leg springs)"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    w0 = z*g*m
    w1 = m*(x_dot**2 + z_dot**2)/2
    E = ca.vertcat(w0 + w1)
    T = ca.vertcat(w1)
    V = ca.vertcat(w0)
    return [E, T, V]


energy_flight = _build("energy_flight", [("x", 6), ("p", 5)], ["E", "T", "V"], _energy_flight)


def _ode_left(x, p):
    """x' = f(x, p) with left in stance (the feet do not move)"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    w0 = 1/m
    w1 = x - foot_left
    w2 = ca.sqrt(w1**2 + z**2)
    w3 = 1/w2
    w4 = l0 - w2
    xdot = ca.vertcat(x_dot, z_dot, w0*w1*w3*w4*k, w0*(-g*m + w3*w4*z*k), 0, 0)
    return [xdot]


ode_left = _build("ode_left", [("x", 6), ("p", 5)], ["xdot"], _ode_left)


def _energy_left(x, p):
    """energy E = T + V with left in stance (gravity and leg springs)"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    w0 = m*(x_dot**2 + z_dot**2)/2
    w1 = k*(l0 - ca.sqrt(z**2 + (x - foot_left)**2))**2/2 + z*g*m
    E = ca.vertcat(w0 + w1)
    T = ca.vertcat(w0)
    V = ca.vertcat(w1)
    return [E, T, V]


energy_left = _build("energy_left", [("x", 6), ("p", 5)], ["E", "T", "V"], _energy_left)


def _ode_right(x, p):
    """x' = f(x, p) with right in stance (the feet do not move)"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    w0 = 1/m
    w1 = x - foot_right
    w2 = ca.sqrt(w1**2 + z**2)
    w3 = 1/w2
    w4 = l0 - w2
    xdot = ca.vertcat(x_dot, z_dot, w0*w1*w3*w4*k, w0*(-g*m + w3*w4*z*k), 0, 0)
    return [xdot]


ode_right = _build("ode_right", [("x", 6), ("p", 5)], ["xdot"], _ode_right)


def _energy_right(x, p):
    """energy E = T + V with right in stance (gravity and leg springs)"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    w0 = m*(x_dot**2 + z_dot**2)/2
    w1 = k*(l0 - ca.sqrt(z**2 + (x - foot_right)**2))**2/2 + z*g*m
    E = ca.vertcat(w0 + w1)
    T = ca.vertcat(w0)
    V = ca.vertcat(w1)
    return [E, T, V]


energy_right = _build("energy_right", [("x", 6), ("p", 5)], ["E", "T", "V"], _energy_right)


def _ode_left_right(x, p):
    """x' = f(x, p) with left, right in stance (the feet do not move)"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    w0 = 1/m
    w1 = -x
    w2 = -foot_left - w1
    w3 = z**2
    w4 = ca.sqrt(w3 + w2**2)
    w5 = k*(l0 - w4)/w4
    w6 = -foot_right - w1
    w7 = ca.sqrt(w3 + w6**2)
    w8 = k*(l0 - w7)/w7
    xdot = ca.vertcat(x_dot, z_dot, w0*(w2*w5 + w6*w8), w0*(w5*z + w8*z - g*m), 0, 0)
    return [xdot]


ode_left_right = _build("ode_left_right", [("x", 6), ("p", 5)], ["xdot"], _ode_left_right)


def _energy_left_right(x, p):
    """energy E = T + V with left, right in stance (gravity and leg springs)"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    w0 = m*(x_dot**2 + z_dot**2)/2
    w1 = z**2
    w2 = -x
    w3 = k/2
    w4 = w3*(l0 - ca.sqrt(w1 + (-foot_left - w2)**2))**2 + w3*(l0 - ca.sqrt(w1 + (-foot_right - w2)**2))**2 + z*g*m
    E = ca.vertcat(w0 + w4)
    T = ca.vertcat(w0)
    V = ca.vertcat(w4)
    return [E, T, V]


energy_left_right = _build("energy_left_right", [("x", 6), ("p", 5)], ["E", "T", "V"], _energy_left_right)


def _leg_left(x, p):
    """the left leg in stance: its length, axial force (positive pushing), the ground force on it (fx, fz) and its hip's position (x, z)"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    w0 = x - foot_left
    w1 = ca.sqrt(w0**2 + z**2)
    w2 = k*(l0 - w1)
    w3 = w2/w1
    length = ca.vertcat(w1)
    force = ca.vertcat(w2)
    grf = ca.vertcat(w0*w3, w3*z)
    hip = ca.vertcat(x, z)
    return [length, force, grf, hip]


leg_left = _build("leg_left", [("x", 6), ("p", 5)], ["length", "force", "grf", "hip"], _leg_left)


def _liftoff_left(x, p):
    """lift-off guard of the left leg, -F/(m g): negative while it pushes, zero at lift-off; and its rate"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    w0 = x - foot_left
    w1 = ca.sqrt(w0**2 + z**2)
    w2 = k/(g*m)
    w3 = w2/w1
    guard = ca.vertcat(-w2*(l0 - w1))
    rate = ca.vertcat(w0*w3*x_dot + w3*z*z_dot)
    return [guard, rate]


liftoff_left = _build("liftoff_left", [("x", 6), ("p", 5)], ["guard", "rate"], _liftoff_left)


def _touchdown_left(x, p):
    """touchdown guard of the left leg held at its angle of attack: minus its foot height over the length scale (zero at touchdown, rising); its rate; and the ground x where the foot lands"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    w0 = 1/l0
    guard = ca.vertcat(w0*(-z + l0*ca.sin(alpha0)))
    rate = ca.vertcat(-w0*z_dot)
    foot = ca.vertcat(x + l0*ca.cos(alpha0))
    return [guard, rate, foot]


touchdown_left = _build("touchdown_left", [("x", 6), ("p", 5)], ["guard", "rate", "foot"], _touchdown_left)


def _leg_right(x, p):
    """the right leg in stance: its length, axial force (positive pushing), the ground force on it (fx, fz) and its hip's position (x, z)"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    w0 = x - foot_right
    w1 = ca.sqrt(w0**2 + z**2)
    w2 = k*(l0 - w1)
    w3 = w2/w1
    length = ca.vertcat(w1)
    force = ca.vertcat(w2)
    grf = ca.vertcat(w0*w3, w3*z)
    hip = ca.vertcat(x, z)
    return [length, force, grf, hip]


leg_right = _build("leg_right", [("x", 6), ("p", 5)], ["length", "force", "grf", "hip"], _leg_right)


def _liftoff_right(x, p):
    """lift-off guard of the right leg, -F/(m g): negative while it pushes, zero at lift-off; and its rate"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    w0 = x - foot_right
    w1 = ca.sqrt(w0**2 + z**2)
    w2 = k/(g*m)
    w3 = w2/w1
    guard = ca.vertcat(-w2*(l0 - w1))
    rate = ca.vertcat(w0*w3*x_dot + w3*z*z_dot)
    return [guard, rate]


liftoff_right = _build("liftoff_right", [("x", 6), ("p", 5)], ["guard", "rate"], _liftoff_right)


def _touchdown_right(x, p):
    """touchdown guard of the right leg held at its angle of attack: minus its foot height over the length scale (zero at touchdown, rising); its rate; and the ground x where the foot lands"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    w0 = 1/l0
    guard = ca.vertcat(w0*(-z + l0*ca.sin(alpha0)))
    rate = ca.vertcat(-w0*z_dot)
    foot = ca.vertcat(x + l0*ca.cos(alpha0))
    return [guard, rate, foot]


touchdown_right = _build("touchdown_right", [("x", 6), ("p", 5)], ["guard", "rate", "foot"], _touchdown_right)


def _fall(x, p):
    """the body's height over the length scale: positive while it is off the ground"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    guard = ca.vertcat(z/l0)
    return [guard]


fall = _build("fall", [("x", 6), ("p", 5)], ["guard"], _fall)


def _section_vlo_left(x, p):
    """section guard of vlo_left (zero on the section, rising through it) and its rate"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    w0 = 1/l0
    guard = ca.vertcat(w0*(x - foot_left))
    rate = ca.vertcat(w0*x_dot)
    return [guard, rate]


section_vlo_left = _build("section_vlo_left", [("x", 6), ("p", 5)], ["guard", "rate"], _section_vlo_left)


def _section_vlo_left_state(s, E, p):
    """the hybrid state on vlo_left from its coordinates s (z, z_dot) and the energy E (x_dot > 0 from E; the other feet 0)"""
    s_z, s_z_dot, = ca.vertsplit(s)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    x = ca.vertcat(0, s_z, ca.sqrt(2*E - k*(l0 - ca.sqrt(s_z**2))**2 - m*s_z_dot**2 - 2*s_z*g*m)/ca.sqrt(m), s_z_dot, 0, 0)
    return [x]


section_vlo_left_state = _build("section_vlo_left_state", [("s", 2), ("E", 1), ("p", 5)], ["x"], _section_vlo_left_state)


def _section_vlo_left_coords(x, p):
    """the coordinates s of vlo_left of a hybrid state"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    s = ca.vertcat(z, z_dot)
    return [s]


section_vlo_left_coords = _build("section_vlo_left_coords", [("x", 6), ("p", 5)], ["s"], _section_vlo_left_coords)


def _section_vlo_right(x, p):
    """section guard of vlo_right (zero on the section, rising through it) and its rate"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    w0 = 1/l0
    guard = ca.vertcat(w0*(x - foot_right))
    rate = ca.vertcat(w0*x_dot)
    return [guard, rate]


section_vlo_right = _build("section_vlo_right", [("x", 6), ("p", 5)], ["guard", "rate"], _section_vlo_right)


def _section_vlo_right_state(s, E, p):
    """the hybrid state on vlo_right from its coordinates s (z, z_dot) and the energy E (x_dot > 0 from E; the other feet 0)"""
    s_z, s_z_dot, = ca.vertsplit(s)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    x = ca.vertcat(0, s_z, ca.sqrt(2*E - k*(l0 - ca.sqrt(s_z**2))**2 - m*s_z_dot**2 - 2*s_z*g*m)/ca.sqrt(m), s_z_dot, 0, 0)
    return [x]


section_vlo_right_state = _build("section_vlo_right_state", [("s", 2), ("E", 1), ("p", 5)], ["x"], _section_vlo_right_state)


def _section_vlo_right_coords(x, p):
    """the coordinates s of vlo_right of a hybrid state"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    s = ca.vertcat(z, z_dot)
    return [s]


section_vlo_right_coords = _build("section_vlo_right_coords", [("x", 6), ("p", 5)], ["s"], _section_vlo_right_coords)


def _section_apex(x, p):
    """section guard of apex (zero on the section, rising through it) and its rate"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    guard = ca.vertcat(-z_dot/(ca.sqrt(g)*ca.sqrt(l0)))
    rate = ca.vertcat(0)
    return [guard, rate]


section_apex = _build("section_apex", [("x", 6), ("p", 5)], ["guard", "rate"], _section_apex)


def _section_apex_state(s, E, p):
    """the hybrid state on apex from its coordinates s (z) and the energy E (x_dot > 0 from E; the other feet 0)"""
    s_z, = ca.vertsplit(s)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    x = ca.vertcat(0, s_z, ca.sqrt(2*E - 2*s_z*g*m)/ca.sqrt(m), 0, 0, 0)
    return [x]


section_apex_state = _build("section_apex_state", [("s", 1), ("E", 1), ("p", 5)], ["x"], _section_apex_state)


def _section_apex_coords(x, p):
    """the coordinates s of apex of a hybrid state"""
    x, z, x_dot, z_dot, foot_left, foot_right, = ca.vertsplit(x)
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    s = ca.vertcat(z)
    return [s]


section_apex_coords = _build("section_apex_coords", [("x", 6), ("p", 5)], ["s"], _section_apex_coords)


def _scales(p):
    """mass, gravity and length scale of the dimensionless analysis"""
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    mass = ca.vertcat(m)
    gravity = ca.vertcat(g)
    length = ca.vertcat(l0)
    return [mass, gravity, length]


scales = _build("scales", [("p", 5)], ["mass", "gravity", "length"], _scales)


def _relations(p):
    """parameter relations, each positive when it holds"""
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    c = ca.SX(0, 1)
    return [c]


relations = _build("relations", [("p", 5)], ["c"], _relations)


def _groups(p):
    """derived groups of the parameters (GROUPS)"""
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    g = ca.vertcat(k*l0/(g*m))
    return [g]


groups = _build("groups", [("p", 5)], ["g"], _groups)


def _solve_k_tilde(value, p):
    """the parameter k that gives k_tilde = value"""
    m, g, l0, k, alpha0, = ca.vertsplit(p)
    k = ca.vertcat(value*g*m/l0)
    return [k]


solve_k_tilde = _build("solve_k_tilde", [("value", 1), ("p", 5)], ["k"], _solve_k_tilde)
