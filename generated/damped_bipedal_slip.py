# generated from derive/models/damped_bipedal_slip.py by `python -m derive` (sympy 1.14.0) -- do not edit;
# regenerate with `python -m derive`. Source sha256: 1d9c7c969cb66a4d8dbcf439316c79efc1a36860efd6c4b24bd5067d20ba87cc
r"""Damped and torqued bipedal SLIP: the bipedal spring-mass model (derive/models/bipedal_slip.py)
whose legs each have a viscous damper c beside the spring and a constant hip torque tau_h in
stance that puts back what the dampers take (after Ankarali & Saranli 2010's torque-actuated
dissipative spring-mass hopper, on Geyer's two legs)::

                    m  (x, z)          tau_h: hip torque on each stance leg, turning it forward
                   / \
          L_left  /   \  L_right: each leg pushes with k (l0 - L) - c L_dot while its foot is down
                 /psi  \
      ----------*-------*---------- ground
           foot_left   foot_right

psi is a leg's angle from the ground behind its foot (the SLIP's psi: it grows over a forward
stance); a hip torque tau_h > 0 pushes the body forward, so the ground force on a foot has,
beside the axial force, a part tau_h / L across the leg: upward while the hip is behind the
foot, downward once it is ahead. Forces beyond the springs (derive/legs.py): each leg's
Rayleigh dissipation D = c L_dot^2 / 2 and generalized forces (Q_L, Q_psi) = (0, tau_h).

A swing leg lands at its angle of attack alpha0 with its spring at rest (the damper already
pushes); a stance leg lifts off at the first zero of its axial force, k (l0 - L) - c L_dot
(before L is back at l0), or of its vertical ground force (the trailing leg's torque pulls the
foot down). Energy changes from step to step (W, the work of the dampers and torques, balances
it), so a section state is free: the VLO's (z, z_dot, x_dot). With c = tau_h = 0 it is the
bipedal SLIP.

Hybrid state vector x (STATE_NAMES):
     0  x          [length]  horizontal position of the mass
     1  z          [length]  height of the mass above the ground
     2  x_dot      [length/time]  horizontal speed
     3  z_dot      [length/time]  vertical speed
     4  foot_left  [length]  ground x of the left foot (in its stance)
     5  foot_right [length]  ground x of the right foot (in its stance)
     6  W          [mass length^2/time^2]  work of the legs' dampers, actuators and hip torques since the start

Parameter vector p (PARAM_NAMES):
     0  m          [mass]  point mass
     1  g          [length/time^2]  gravitational acceleration
     2  l0         [length]  leg rest length
     3  k          [mass/time^2]  stiffness of each leg spring
     4  alpha0     [rad]  angle of attack of the swing leg, from the ground (rslip's landing angle beta)
     5  c          [mass/time]  viscous damping of each leg
     6  tau_h      [mass length^2/time^2]  hip torque on each stance leg, turning it forward

Contact modes (MODES): flight (no leg), left (left), right (right), left_right (left, right)

Sections (SECTIONS):
    vlo_left     vertical leg orientation: the mass above the stance foot in single support
    vlo_right    vertical leg orientation: the mass above the stance foot in single support
    apex         flight apex: z_dot = 0 descending, no foot on the ground

Functions (casadi.Function, named inputs and outputs):
    ode_flight(x, p) -> xdot: x' = f(x, p) with no leg in stance (the feet do not move; the work W' = P)
    energy_flight(x, p) -> E, T, V: energy E = T + V with no leg in stance (gravity and leg springs)
    power_flight(x, p) -> P: power P of the forces beyond the springs with no leg in stance (dampers, actuators, hip torques): dE/dt = P
    ode_left(x, p) -> xdot: x' = f(x, p) with left in stance (the feet do not move; the work W' = P)
    energy_left(x, p) -> E, T, V: energy E = T + V with left in stance (gravity and leg springs)
    power_left(x, p) -> P: power P of the forces beyond the springs with left in stance (dampers, actuators, hip torques): dE/dt = P
    liftoff_rates_left(x, p) -> guards, rates: the lift-off guard components of the stance legs in left (per leg in foot order: the axial force's, the vertical ground force's) and their rates in this mode
    ode_right(x, p) -> xdot: x' = f(x, p) with right in stance (the feet do not move; the work W' = P)
    energy_right(x, p) -> E, T, V: energy E = T + V with right in stance (gravity and leg springs)
    power_right(x, p) -> P: power P of the forces beyond the springs with right in stance (dampers, actuators, hip torques): dE/dt = P
    liftoff_rates_right(x, p) -> guards, rates: the lift-off guard components of the stance legs in right (per leg in foot order: the axial force's, the vertical ground force's) and their rates in this mode
    ode_left_right(x, p) -> xdot: x' = f(x, p) with left, right in stance (the feet do not move; the work W' = P)
    energy_left_right(x, p) -> E, T, V: energy E = T + V with left, right in stance (gravity and leg springs)
    power_left_right(x, p) -> P: power P of the forces beyond the springs with left, right in stance (dampers, actuators, hip torques): dE/dt = P
    liftoff_rates_left_right(x, p) -> guards, rates: the lift-off guard components of the stance legs in left_right (per leg in foot order: the axial force's, the vertical ground force's) and their rates in this mode
    leg_left(x, p) -> length, force, grf, hip: the left leg in stance: its length, axial force (positive pushing), the ground force on it (fx, fz) and its hip's position (x, z)
    liftoff_left(x, p) -> guard, guards: lift-off guard of the left leg: the larger of -F/(m g) (F its axial force: spring, damper and actuator) and -f_z/(m g) (its vertical ground force); negative while the ground pushes, zero at lift-off; and the two components (their rates depend on the mode: liftoff_rates_<mode>)
    touchdown_left(x, p) -> guard, rate, foot: touchdown guard of the left leg held at its angle of attack: minus its foot height over the length scale (zero at touchdown, rising); its rate; and the ground x where the foot lands
    leg_right(x, p) -> length, force, grf, hip: the right leg in stance: its length, axial force (positive pushing), the ground force on it (fx, fz) and its hip's position (x, z)
    liftoff_right(x, p) -> guard, guards: lift-off guard of the right leg: the larger of -F/(m g) (F its axial force: spring, damper and actuator) and -f_z/(m g) (its vertical ground force); negative while the ground pushes, zero at lift-off; and the two components (their rates depend on the mode: liftoff_rates_<mode>)
    touchdown_right(x, p) -> guard, rate, foot: touchdown guard of the right leg held at its angle of attack: minus its foot height over the length scale (zero at touchdown, rising); its rate; and the ground x where the foot lands
    fall(x, p) -> guard: the body's height over the length scale: positive while it is off the ground
    section_vlo_left(x, p) -> guard, rate: section guard of vlo_left (zero on the section, rising through it) and its rate
    section_vlo_left_state(s, E, p) -> x: the hybrid state on vlo_left from its coordinates s (z, z_dot, x_dot) (the state is free: E is not used; the other feet and the work 0)
    section_vlo_left_coords(x, p) -> s: the coordinates s of vlo_left of a hybrid state
    section_vlo_right(x, p) -> guard, rate: section guard of vlo_right (zero on the section, rising through it) and its rate
    section_vlo_right_state(s, E, p) -> x: the hybrid state on vlo_right from its coordinates s (z, z_dot, x_dot) (the state is free: E is not used; the other feet and the work 0)
    section_vlo_right_coords(x, p) -> s: the coordinates s of vlo_right of a hybrid state
    section_apex(x, p) -> guard, rate: section guard of apex (zero on the section, rising through it) and its rate
    section_apex_state(s, E, p) -> x: the hybrid state on apex from its coordinates s (z, x_dot) (the state is free: E is not used; the other feet and the work 0)
    section_apex_coords(x, p) -> s: the coordinates s of apex of a hybrid state
    scales(p) -> mass, gravity, length: mass, gravity and length scale of the dimensionless analysis
    relations(p) -> c: parameter relations, each positive when it holds
    groups(p) -> g: derived groups of the parameters (GROUPS)
    solve_k_tilde(value, p) -> k: the parameter k that gives k_tilde = value
    solve_c_tilde(value, p) -> c: the parameter c that gives c_tilde = value
    solve_tau_tilde(value, p) -> tau_h: the parameter tau_h that gives tau_tilde = value
"""
import casadi as ca

NAME = "damped_bipedal_slip"
#: a body on several legs (derive/legs.py); not a one-leg stance model
KIND = 'legged'
#: forces beyond the springs: the state ends with their work W, E(t) - E(0) = W(t); sections are free
CONSERVATIVE = False
STATE_NAMES = ('x', 'z', 'x_dot', 'z_dot', 'foot_left', 'foot_right', 'W')
STATE_UNITS = ('length', 'length', 'length/time', 'length/time', 'length', 'length', 'mass length^2/time^2')
#: body coordinates: x = (q, q̇, one foot x per leg)
NQ = 2
PARAM_NAMES = ('m', 'g', 'l0', 'k', 'alpha0', 'c', 'tau_h')
PARAM_UNITS = ('mass', 'length/time^2', 'length', 'mass/time^2', 'rad', 'mass/time', 'mass length^2/time^2')
#: (name, description, frame of the angle of attack) per leg, in foot order
LEGS = (('left', 'the left leg: a linear spring k (l0 - L), a damper c and a hip torque tau_h in stance', 'world'), ('right', 'the right leg: a linear spring k (l0 - L), a damper c and a hip torque tau_h in stance', 'world'))
#: (name, legs in stance) per contact mode; ode_<name>, energy_<name>
MODES = (('flight', ()), ('left', ('left',)), ('right', ('right',)), ('left_right', ('left', 'right')))
#: (name, section, kind, its stance legs, coordinate names, rate fixed by the energy, symmetric, description, the crossing its map returns at)
SECTIONS = (('vlo_left', 'vlo', 'vlo', ('left',), ('z', 'z_dot', 'x_dot'), 'x_dot', True, 'vertical leg orientation: the mass above the stance foot in single support', 1), ('vlo_right', 'vlo', 'vlo', ('right',), ('z', 'z_dot', 'x_dot'), 'x_dot', True, 'vertical leg orientation: the mass above the stance foot in single support', 1), ('apex', 'apex', 'apex', (), ('z', 'x_dot'), 'x_dot', True, 'flight apex: z_dot = 0 descending, no foot on the ground', 1))
#: the parameters that are angles of attack (set from a landing angle)
LANDING_ANGLES = ('alpha0',)
FUNCTIONS = ('ode_flight', 'energy_flight', 'power_flight', 'ode_left', 'energy_left', 'power_left', 'liftoff_rates_left', 'ode_right', 'energy_right', 'power_right', 'liftoff_rates_right', 'ode_left_right', 'energy_left_right', 'power_left_right', 'liftoff_rates_left_right', 'leg_left', 'liftoff_left', 'touchdown_left', 'leg_right', 'liftoff_right', 'touchdown_right', 'fall', 'section_vlo_left', 'section_vlo_left_state', 'section_vlo_left_coords', 'section_vlo_right', 'section_vlo_right_state', 'section_vlo_right_coords', 'section_apex', 'section_apex_state', 'section_apex_coords', 'scales', 'relations', 'groups', 'solve_k_tilde', 'solve_c_tilde', 'solve_tau_tilde')
LABEL = 'damped bipedal SLIP'
#: (name, unit, bound, dimensionless default, description) per parameter, in p order
PARAMS = (('m', 'mass', 'positive', 1.0, 'point mass'), ('g', 'length/time^2', 'positive', 1.0, 'gravitational acceleration'), ('l0', 'length', 'positive', 1.0, 'leg rest length'), ('k', 'mass/time^2', 'positive', None, 'stiffness of each leg spring'), ('alpha0', 'rad', 'positive', None, "angle of attack of the swing leg, from the ground (rslip's landing angle beta)"), ('c', 'mass/time', 'nonnegative', 0.0, 'viscous damping of each leg'), ('tau_h', 'mass length^2/time^2', 'nonnegative', 0.0, 'hip torque on each stance leg, turning it forward'))
#: conditions on p; relations(p) is positive where each holds
RELATIONS = ()
#: (name, unit, description, parameter it sets or None) per derived group; groups(p) in this order
GROUPS = (('k_tilde', '1', 'dimensionless leg stiffness k l0 / (m g)', 'k'), ('c_tilde', '1', 'dimensionless leg damping c sqrt(l0/g) / m', 'c'), ('zeta', '1', 'damping ratio c / (2 sqrt(k m)) of a leg', None), ('tau_tilde', '1', 'dimensionless hip torque tau_h / (m g l0)', 'tau_h'))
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
    """x' = f(x, p) with no leg in stance (the feet do not move; the work W' = P)"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    xdot = ca.vertcat(x_dot, z_dot, 0, -g, 0, 0, 0)
    return [xdot]


ode_flight = _build("ode_flight", [("x", 7), ("p", 7)], ["xdot"], _ode_flight)


def _energy_flight(x, p):
    """energy E = T + V with no leg in stance (gravity and leg springs)"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = z*g*m
    w1 = m*(x_dot**2 + z_dot**2)/2
    E = ca.vertcat(w0 + w1)
    T = ca.vertcat(w1)
    V = ca.vertcat(w0)
    return [E, T, V]


energy_flight = _build("energy_flight", [("x", 7), ("p", 7)], ["E", "T", "V"], _energy_flight)


def _power_flight(x, p):
    """power P of the forces beyond the springs with no leg in stance (dampers, actuators, hip torques): dE/dt = P"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    P = ca.vertcat(0)
    return [P]


power_flight = _build("power_flight", [("x", 7), ("p", 7)], ["P"], _power_flight)


def _ode_left(x, p):
    """x' = f(x, p) with left in stance (the feet do not move; the work W' = P)"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = 1/m
    w1 = z**2
    w2 = foot_left - x
    w3 = 1/(w1 + w2**2)
    w4 = -w2
    w5 = ca.sqrt(w1 + w4**2)
    w6 = 1/w5
    w7 = w4*w6
    w8 = l0 - w5
    w9 = w6*z
    w10 = w7*x_dot + w9*z_dot
    w11 = w10*c
    xdot = ca.vertcat(x_dot, z_dot, w0*(-w11*w7 + w3*z*tau_h + w7*w8*k), w0*(-w11*w9 - g*m + w2*w3*tau_h + w6*w8*z*k), 0, 0, tau_h*(w2*w3*z_dot + w3*x_dot*z) - c*w10**2)
    return [xdot]


ode_left = _build("ode_left", [("x", 7), ("p", 7)], ["xdot"], _ode_left)


def _energy_left(x, p):
    """energy E = T + V with left in stance (gravity and leg springs)"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = m*(x_dot**2 + z_dot**2)/2
    w1 = k*(l0 - ca.sqrt(z**2 + (x - foot_left)**2))**2/2 + z*g*m
    E = ca.vertcat(w0 + w1)
    T = ca.vertcat(w0)
    V = ca.vertcat(w1)
    return [E, T, V]


energy_left = _build("energy_left", [("x", 7), ("p", 7)], ["E", "T", "V"], _energy_left)


def _power_left(x, p):
    """power P of the forces beyond the springs with left in stance (dampers, actuators, hip torques): dE/dt = P"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = z**2
    w1 = foot_left - x
    w2 = 1/(w0 + w1**2)
    w3 = -w1
    w4 = (1/ca.sqrt(w0 + w3**2))
    P = ca.vertcat(tau_h*(w1*w2*z_dot + w2*x_dot*z) - c*(w3*w4*x_dot + w4*z*z_dot)**2)
    return [P]


power_left = _build("power_left", [("x", 7), ("p", 7)], ["P"], _power_left)


def _liftoff_rates_left(x, p):
    """the lift-off guard components of the stance legs in left (per leg in foot order: the axial force's, the vertical ground force's) and their rates in this mode"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = z**2
    w1 = foot_left - x
    w2 = -w1
    w3 = w0 + w2**2
    w4 = ca.sqrt(w3)
    w5 = l0 - w4
    w6 = w5*k
    w7 = 1/w4
    w8 = w7*x_dot
    w9 = c*(w2*w8 + w7*z*z_dot)
    w10 = w9 - w6
    w11 = 1/g
    w12 = w11/m
    w13 = 1/w3
    w14 = -w10
    w15 = w14*w7
    w16 = w7*k
    w17 = w3**((-3/2))
    w18 = w0*w17
    w19 = w2*x_dot
    w20 = w16*z + c*(w7*z_dot - w18*z_dot - w17*w19*z)
    w21 = w12*z_dot
    w22 = w1*w17
    w23 = w22*z
    w24 = w16*w2 + c*(w8 + w19*w22 + w23*z_dot)
    w25 = w12*x_dot
    w26 = w7*z
    w27 = 1/(w0 + w1**2)
    w28 = w11*c/m**2
    w29 = w28*(-w26*w9 - g*m + w1*w27*tau_h + w5*w7*z*k)
    w30 = w2*w7
    w31 = w28*(w30*w6 - w30*w9 + w27*z*tau_h)
    w32 = w1*tau_h/w3**2
    guards = ca.vertcat(w10*w12, w12*(-w15*z - w1*w13*tau_h))
    rates = ca.vertcat(w20*w21 + w24*w25 + w26*w29 + w30*w31, w21*(-w15 + w14*w18 + w20*w26 + 2*w32*z) + w25*(w13*tau_h + w24*w26 - w14*w23 - w32*(-2*x + 2*foot_left)) + w0*w13*w29 + w13*w2*w31*z)
    return [guards, rates]


liftoff_rates_left = _build("liftoff_rates_left", [("x", 7), ("p", 7)], ["guards", "rates"], _liftoff_rates_left)


def _ode_right(x, p):
    """x' = f(x, p) with right in stance (the feet do not move; the work W' = P)"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = 1/m
    w1 = z**2
    w2 = foot_right - x
    w3 = 1/(w1 + w2**2)
    w4 = -w2
    w5 = ca.sqrt(w1 + w4**2)
    w6 = 1/w5
    w7 = w4*w6
    w8 = l0 - w5
    w9 = w6*z
    w10 = w7*x_dot + w9*z_dot
    w11 = w10*c
    xdot = ca.vertcat(x_dot, z_dot, w0*(-w11*w7 + w3*z*tau_h + w7*w8*k), w0*(-w11*w9 - g*m + w2*w3*tau_h + w6*w8*z*k), 0, 0, tau_h*(w2*w3*z_dot + w3*x_dot*z) - c*w10**2)
    return [xdot]


ode_right = _build("ode_right", [("x", 7), ("p", 7)], ["xdot"], _ode_right)


def _energy_right(x, p):
    """energy E = T + V with right in stance (gravity and leg springs)"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = m*(x_dot**2 + z_dot**2)/2
    w1 = k*(l0 - ca.sqrt(z**2 + (x - foot_right)**2))**2/2 + z*g*m
    E = ca.vertcat(w0 + w1)
    T = ca.vertcat(w0)
    V = ca.vertcat(w1)
    return [E, T, V]


energy_right = _build("energy_right", [("x", 7), ("p", 7)], ["E", "T", "V"], _energy_right)


def _power_right(x, p):
    """power P of the forces beyond the springs with right in stance (dampers, actuators, hip torques): dE/dt = P"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = z**2
    w1 = foot_right - x
    w2 = 1/(w0 + w1**2)
    w3 = -w1
    w4 = (1/ca.sqrt(w0 + w3**2))
    P = ca.vertcat(tau_h*(w1*w2*z_dot + w2*x_dot*z) - c*(w3*w4*x_dot + w4*z*z_dot)**2)
    return [P]


power_right = _build("power_right", [("x", 7), ("p", 7)], ["P"], _power_right)


def _liftoff_rates_right(x, p):
    """the lift-off guard components of the stance legs in right (per leg in foot order: the axial force's, the vertical ground force's) and their rates in this mode"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = z**2
    w1 = foot_right - x
    w2 = -w1
    w3 = w0 + w2**2
    w4 = ca.sqrt(w3)
    w5 = l0 - w4
    w6 = w5*k
    w7 = 1/w4
    w8 = w7*x_dot
    w9 = c*(w2*w8 + w7*z*z_dot)
    w10 = w9 - w6
    w11 = 1/g
    w12 = w11/m
    w13 = 1/w3
    w14 = -w10
    w15 = w14*w7
    w16 = w7*k
    w17 = w3**((-3/2))
    w18 = w0*w17
    w19 = w2*x_dot
    w20 = w16*z + c*(w7*z_dot - w18*z_dot - w17*w19*z)
    w21 = w12*z_dot
    w22 = w1*w17
    w23 = w22*z
    w24 = w16*w2 + c*(w8 + w19*w22 + w23*z_dot)
    w25 = w12*x_dot
    w26 = w7*z
    w27 = 1/(w0 + w1**2)
    w28 = w11*c/m**2
    w29 = w28*(-w26*w9 - g*m + w1*w27*tau_h + w5*w7*z*k)
    w30 = w2*w7
    w31 = w28*(w30*w6 - w30*w9 + w27*z*tau_h)
    w32 = w1*tau_h/w3**2
    guards = ca.vertcat(w10*w12, w12*(-w15*z - w1*w13*tau_h))
    rates = ca.vertcat(w20*w21 + w24*w25 + w26*w29 + w30*w31, w21*(-w15 + w14*w18 + w20*w26 + 2*w32*z) + w25*(w13*tau_h + w24*w26 - w14*w23 - w32*(-2*x + 2*foot_right)) + w0*w13*w29 + w13*w2*w31*z)
    return [guards, rates]


liftoff_rates_right = _build("liftoff_rates_right", [("x", 7), ("p", 7)], ["guards", "rates"], _liftoff_rates_right)


def _ode_left_right(x, p):
    """x' = f(x, p) with left, right in stance (the feet do not move; the work W' = P)"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = 1/m
    w1 = z**2
    w2 = -x
    w3 = foot_left + w2
    w4 = 1/(w1 + w3**2)
    w5 = z*tau_h
    w6 = foot_right + w2
    w7 = 1/(w1 + w6**2)
    w8 = -w3
    w9 = ca.sqrt(w1 + w8**2)
    w10 = 1/w9
    w11 = w10*w8
    w12 = k*(l0 - w9)
    w13 = -w6
    w14 = ca.sqrt(w1 + w13**2)
    w15 = 1/w14
    w16 = w13*w15
    w17 = k*(l0 - w14)
    w18 = z*z_dot
    w19 = w10*w18 + w11*x_dot
    w20 = w19*c
    w21 = w15*w18 + w16*x_dot
    w22 = w21*c
    w23 = w3*w4
    w24 = w6*w7
    w25 = w10*z
    w26 = w15*z
    w27 = x_dot*z
    xdot = ca.vertcat(x_dot, z_dot, w0*(w11*w12 + w16*w17 + w4*w5 + w5*w7 - w11*w20 - w16*w22), w0*(w12*w25 + w17*w26 + w23*tau_h + w24*tau_h - w20*w25 - w22*w26 - g*m), 0, 0, tau_h*(w23*z_dot + w27*w4) + tau_h*(w24*z_dot + w27*w7) - c*w19**2 - c*w21**2)
    return [xdot]


ode_left_right = _build("ode_left_right", [("x", 7), ("p", 7)], ["xdot"], _ode_left_right)


def _energy_left_right(x, p):
    """energy E = T + V with left, right in stance (gravity and leg springs)"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = m*(x_dot**2 + z_dot**2)/2
    w1 = z**2
    w2 = -x
    w3 = k/2
    w4 = w3*(l0 - ca.sqrt(w1 + (-foot_left - w2)**2))**2 + w3*(l0 - ca.sqrt(w1 + (-foot_right - w2)**2))**2 + z*g*m
    E = ca.vertcat(w0 + w4)
    T = ca.vertcat(w0)
    V = ca.vertcat(w4)
    return [E, T, V]


energy_left_right = _build("energy_left_right", [("x", 7), ("p", 7)], ["E", "T", "V"], _energy_left_right)


def _power_left_right(x, p):
    """power P of the forces beyond the springs with left, right in stance (dampers, actuators, hip torques): dE/dt = P"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = z**2
    w1 = -x
    w2 = foot_left + w1
    w3 = 1/(w0 + w2**2)
    w4 = x_dot*z
    w5 = foot_right + w1
    w6 = 1/(w0 + w5**2)
    w7 = -w2
    w8 = (1/ca.sqrt(w0 + w7**2))
    w9 = z*z_dot
    w10 = -w5
    w11 = (1/ca.sqrt(w0 + w10**2))
    P = ca.vertcat(tau_h*(w3*w4 + w2*w3*z_dot) + tau_h*(w4*w6 + w5*w6*z_dot) - c*(w11*w9 + w10*w11*x_dot)**2 - c*(w8*w9 + w7*w8*x_dot)**2)
    return [P]


power_left_right = _build("power_left_right", [("x", 7), ("p", 7)], ["P"], _power_left_right)


def _liftoff_rates_left_right(x, p):
    """the lift-off guard components of the stance legs in left_right (per leg in foot order: the axial force's, the vertical ground force's) and their rates in this mode"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = z**2
    w1 = -x
    w2 = foot_left + w1
    w3 = -w2
    w4 = w0 + w3**2
    w5 = ca.sqrt(w4)
    w6 = k*(l0 - w5)
    w7 = 1/w5
    w8 = w7*x_dot
    w9 = c*(w3*w8 + w7*z*z_dot)
    w10 = w9 - w6
    w11 = 1/g
    w12 = w11/m
    w13 = 1/w4
    w14 = -w10
    w15 = w14*w7
    w16 = foot_right + w1
    w17 = -w16
    w18 = w0 + w17**2
    w19 = ca.sqrt(w18)
    w20 = k*(l0 - w19)
    w21 = 1/w19
    w22 = w21*x_dot
    w23 = c*(w17*w22 + w21*z*z_dot)
    w24 = w23 - w20
    w25 = 1/w18
    w26 = -w24
    w27 = w21*w26
    w28 = w7*k
    w29 = w4**((-3/2))
    w30 = w0*w29
    w31 = w3*x_dot
    w32 = w28*z + c*(w7*z_dot - w30*z_dot - w29*w31*z)
    w33 = w12*z_dot
    w34 = w2*w29
    w35 = w34*z
    w36 = w28*w3 + c*(w8 + w31*w34 + w35*z_dot)
    w37 = w12*x_dot
    w38 = w7*z
    w39 = tau_h/(w0 + w2**2)
    w40 = tau_h/(w0 + w16**2)
    w41 = w21*z
    w42 = w11*c/m**2
    w43 = w42*(w16*w40 + w2*w39 + w20*w41 + w38*w6 - w23*w41 - w38*w9 - g*m)
    w44 = w3*w7
    w45 = w17*w21
    w46 = w42*(w20*w45 + w39*z + w40*z + w44*w6 - w23*w45 - w44*w9)
    w47 = -2*x
    w48 = w2*tau_h/w4**2
    w49 = w0*w43
    w50 = w46*z
    w51 = 2*z
    w52 = w21*k
    w53 = w18**((-3/2))
    w54 = w0*w53
    w55 = w17*x_dot
    w56 = w52*z + c*(w21*z_dot - w54*z_dot - w53*w55*z)
    w57 = w16*w53
    w58 = w57*z
    w59 = w17*w52 + c*(w22 + w55*w57 + w58*z_dot)
    w60 = w16*tau_h/w18**2
    guards = ca.vertcat(w10*w12, w12*(-w15*z - w13*w2*tau_h), w12*w24, w12*(-w27*z - w16*w25*tau_h))
    rates = ca.vertcat(w32*w33 + w36*w37 + w38*w43 + w44*w46, w13*w49 + w33*(-w15 + w14*w30 + w32*w38 + w48*w51) + w37*(w13*tau_h + w36*w38 - w14*w35 - w48*(w47 + 2*foot_left)) + w13*w3*w50, w33*w56 + w37*w59 + w41*w43 + w45*w46, w25*w49 + w33*(-w27 + w26*w54 + w41*w56 + w51*w60) + w37*(w25*tau_h + w41*w59 - w26*w58 - w60*(w47 + 2*foot_right)) + w17*w25*w50)
    return [guards, rates]


liftoff_rates_left_right = _build("liftoff_rates_left_right", [("x", 7), ("p", 7)], ["guards", "rates"], _liftoff_rates_left_right)


def _leg_left(x, p):
    """the left leg in stance: its length, axial force (positive pushing), the ground force on it (fx, fz) and its hip's position (x, z)"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = foot_left - x
    w1 = -w0
    w2 = w1**2 + z**2
    w3 = ca.sqrt(w2)
    w4 = 1/w3
    w5 = w4*z
    w6 = w1*w4
    w7 = k*(l0 - w3) - c*(w5*z_dot + w6*x_dot)
    w8 = tau_h/w2
    length = ca.vertcat(w3)
    force = ca.vertcat(w7)
    grf = ca.vertcat(w6*w7 + w8*z, w0*w8 + w5*w7)
    hip = ca.vertcat(x, z)
    return [length, force, grf, hip]


leg_left = _build("leg_left", [("x", 7), ("p", 7)], ["length", "force", "grf", "hip"], _leg_left)


def _liftoff_left(x, p):
    """lift-off guard of the left leg: the larger of -F/(m g) (F its axial force: spring, damper and actuator) and -f_z/(m g) (its vertical ground force); negative while the ground pushes, zero at lift-off; and the two components (their rates depend on the mode: liftoff_rates_<mode>)"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = foot_left - x
    w1 = -w0
    w2 = w1**2 + z**2
    w3 = ca.sqrt(w2)
    w4 = 1/w3
    w5 = w4*z
    w6 = c*(w5*z_dot + w1*w4*x_dot) - k*(l0 - w3)
    w7 = 1/(g*m)
    w8 = w6*w7
    w9 = w7*(w5*w6 - w0*tau_h/w2)
    guard = ca.vertcat(ca.fmax(w8, w9))
    guards = ca.vertcat(w8, w9)
    return [guard, guards]


liftoff_left = _build("liftoff_left", [("x", 7), ("p", 7)], ["guard", "guards"], _liftoff_left)


def _touchdown_left(x, p):
    """touchdown guard of the left leg held at its angle of attack: minus its foot height over the length scale (zero at touchdown, rising); its rate; and the ground x where the foot lands"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = 1/l0
    guard = ca.vertcat(w0*(-z + l0*ca.sin(alpha0)))
    rate = ca.vertcat(-w0*z_dot)
    foot = ca.vertcat(x + l0*ca.cos(alpha0))
    return [guard, rate, foot]


touchdown_left = _build("touchdown_left", [("x", 7), ("p", 7)], ["guard", "rate", "foot"], _touchdown_left)


def _leg_right(x, p):
    """the right leg in stance: its length, axial force (positive pushing), the ground force on it (fx, fz) and its hip's position (x, z)"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = foot_right - x
    w1 = -w0
    w2 = w1**2 + z**2
    w3 = ca.sqrt(w2)
    w4 = 1/w3
    w5 = w4*z
    w6 = w1*w4
    w7 = k*(l0 - w3) - c*(w5*z_dot + w6*x_dot)
    w8 = tau_h/w2
    length = ca.vertcat(w3)
    force = ca.vertcat(w7)
    grf = ca.vertcat(w6*w7 + w8*z, w0*w8 + w5*w7)
    hip = ca.vertcat(x, z)
    return [length, force, grf, hip]


leg_right = _build("leg_right", [("x", 7), ("p", 7)], ["length", "force", "grf", "hip"], _leg_right)


def _liftoff_right(x, p):
    """lift-off guard of the right leg: the larger of -F/(m g) (F its axial force: spring, damper and actuator) and -f_z/(m g) (its vertical ground force); negative while the ground pushes, zero at lift-off; and the two components (their rates depend on the mode: liftoff_rates_<mode>)"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = foot_right - x
    w1 = -w0
    w2 = w1**2 + z**2
    w3 = ca.sqrt(w2)
    w4 = 1/w3
    w5 = w4*z
    w6 = c*(w5*z_dot + w1*w4*x_dot) - k*(l0 - w3)
    w7 = 1/(g*m)
    w8 = w6*w7
    w9 = w7*(w5*w6 - w0*tau_h/w2)
    guard = ca.vertcat(ca.fmax(w8, w9))
    guards = ca.vertcat(w8, w9)
    return [guard, guards]


liftoff_right = _build("liftoff_right", [("x", 7), ("p", 7)], ["guard", "guards"], _liftoff_right)


def _touchdown_right(x, p):
    """touchdown guard of the right leg held at its angle of attack: minus its foot height over the length scale (zero at touchdown, rising); its rate; and the ground x where the foot lands"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = 1/l0
    guard = ca.vertcat(w0*(-z + l0*ca.sin(alpha0)))
    rate = ca.vertcat(-w0*z_dot)
    foot = ca.vertcat(x + l0*ca.cos(alpha0))
    return [guard, rate, foot]


touchdown_right = _build("touchdown_right", [("x", 7), ("p", 7)], ["guard", "rate", "foot"], _touchdown_right)


def _fall(x, p):
    """the body's height over the length scale: positive while it is off the ground"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    guard = ca.vertcat(z/l0)
    return [guard]


fall = _build("fall", [("x", 7), ("p", 7)], ["guard"], _fall)


def _section_vlo_left(x, p):
    """section guard of vlo_left (zero on the section, rising through it) and its rate"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = 1/l0
    guard = ca.vertcat(w0*(x - foot_left))
    rate = ca.vertcat(w0*x_dot)
    return [guard, rate]


section_vlo_left = _build("section_vlo_left", [("x", 7), ("p", 7)], ["guard", "rate"], _section_vlo_left)


def _section_vlo_left_state(s, E, p):
    """the hybrid state on vlo_left from its coordinates s (z, z_dot, x_dot) (the state is free: E is not used; the other feet and the work 0)"""
    s_z, s_z_dot, s_x_dot, = ca.vertsplit(s)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    x = ca.vertcat(0, s_z, s_x_dot, s_z_dot, 0, 0, 0)
    return [x]


section_vlo_left_state = _build("section_vlo_left_state", [("s", 3), ("E", 1), ("p", 7)], ["x"], _section_vlo_left_state)


def _section_vlo_left_coords(x, p):
    """the coordinates s of vlo_left of a hybrid state"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    s = ca.vertcat(z, z_dot, x_dot)
    return [s]


section_vlo_left_coords = _build("section_vlo_left_coords", [("x", 7), ("p", 7)], ["s"], _section_vlo_left_coords)


def _section_vlo_right(x, p):
    """section guard of vlo_right (zero on the section, rising through it) and its rate"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = 1/l0
    guard = ca.vertcat(w0*(x - foot_right))
    rate = ca.vertcat(w0*x_dot)
    return [guard, rate]


section_vlo_right = _build("section_vlo_right", [("x", 7), ("p", 7)], ["guard", "rate"], _section_vlo_right)


def _section_vlo_right_state(s, E, p):
    """the hybrid state on vlo_right from its coordinates s (z, z_dot, x_dot) (the state is free: E is not used; the other feet and the work 0)"""
    s_z, s_z_dot, s_x_dot, = ca.vertsplit(s)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    x = ca.vertcat(0, s_z, s_x_dot, s_z_dot, 0, 0, 0)
    return [x]


section_vlo_right_state = _build("section_vlo_right_state", [("s", 3), ("E", 1), ("p", 7)], ["x"], _section_vlo_right_state)


def _section_vlo_right_coords(x, p):
    """the coordinates s of vlo_right of a hybrid state"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    s = ca.vertcat(z, z_dot, x_dot)
    return [s]


section_vlo_right_coords = _build("section_vlo_right_coords", [("x", 7), ("p", 7)], ["s"], _section_vlo_right_coords)


def _section_apex(x, p):
    """section guard of apex (zero on the section, rising through it) and its rate"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    guard = ca.vertcat(-z_dot/(ca.sqrt(g)*ca.sqrt(l0)))
    rate = ca.vertcat(0)
    return [guard, rate]


section_apex = _build("section_apex", [("x", 7), ("p", 7)], ["guard", "rate"], _section_apex)


def _section_apex_state(s, E, p):
    """the hybrid state on apex from its coordinates s (z, x_dot) (the state is free: E is not used; the other feet and the work 0)"""
    s_z, s_x_dot, = ca.vertsplit(s)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    x = ca.vertcat(0, s_z, s_x_dot, 0, 0, 0, 0)
    return [x]


section_apex_state = _build("section_apex_state", [("s", 2), ("E", 1), ("p", 7)], ["x"], _section_apex_state)


def _section_apex_coords(x, p):
    """the coordinates s of apex of a hybrid state"""
    x, z, x_dot, z_dot, foot_left, foot_right, W, = ca.vertsplit(x)
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    s = ca.vertcat(z, x_dot)
    return [s]


section_apex_coords = _build("section_apex_coords", [("x", 7), ("p", 7)], ["s"], _section_apex_coords)


def _scales(p):
    """mass, gravity and length scale of the dimensionless analysis"""
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    mass = ca.vertcat(m)
    gravity = ca.vertcat(g)
    length = ca.vertcat(l0)
    return [mass, gravity, length]


scales = _build("scales", [("p", 7)], ["mass", "gravity", "length"], _scales)


def _relations(p):
    """parameter relations, each positive when it holds"""
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    c = ca.SX(0, 1)
    return [c]


relations = _build("relations", [("p", 7)], ["c"], _relations)


def _groups(p):
    """derived groups of the parameters (GROUPS)"""
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    w0 = 1/m
    w1 = w0/g
    g = ca.vertcat(w1*k*l0, w0*c*ca.sqrt(l0)/ca.sqrt(g), c/(2*ca.sqrt(k)*ca.sqrt(m)), w1*tau_h/l0)
    return [g]


groups = _build("groups", [("p", 7)], ["g"], _groups)


def _solve_k_tilde(value, p):
    """the parameter k that gives k_tilde = value"""
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    k = ca.vertcat(value*g*m/l0)
    return [k]


solve_k_tilde = _build("solve_k_tilde", [("value", 1), ("p", 7)], ["k"], _solve_k_tilde)


def _solve_c_tilde(value, p):
    """the parameter c that gives c_tilde = value"""
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    c = ca.vertcat(value*m*ca.sqrt(g)/ca.sqrt(l0))
    return [c]


solve_c_tilde = _build("solve_c_tilde", [("value", 1), ("p", 7)], ["c"], _solve_c_tilde)


def _solve_tau_tilde(value, p):
    """the parameter tau_h that gives tau_tilde = value"""
    m, g, l0, k, alpha0, c, tau_h, = ca.vertsplit(p)
    tau_h = ca.vertcat(value*g*l0*m)
    return [tau_h]


solve_tau_tilde = _build("solve_tau_tilde", [("value", 1), ("p", 7)], ["tau_h"], _solve_tau_tilde)
