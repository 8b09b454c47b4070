# generated from derive/models/regulated_rslip.py by `python -m derive` (sympy 1.14.0) -- do not edit;
# regenerate with `python -m derive`. Source sha256: ff0c72e47e4f9f1b2c9a6703a4b59978d2cd05d00f06a58fb0a35f3953a7578b
r"""Energy-regulated R-SLIP: the damped R-SLIP with a hip torque (derive/models/damped_rslip.py) whose hip
also regulates the stance's mechanical energy towards a reference.

The mechanism is the R-SLIP's::

                 m      tau_h: hip torque on the bar, positive driving the body forward
                  \
                   \ l            theta: angle of the bar from the horizontal
                    \             phi:   angle between the bar and P_T -> C
                     P_T  torsion spring k_t and damper c_t, in parallel
                   /   '.
                  |  C  |   rim radius r, rolls on the ground
                   '.__.'
                 ------*------- ground

The hip torque is the damped R-SLIP's clock-driven torque plus an energy regulator that acts
through the loaded leg,

    tau_h = tau_0 + tau_1 sin(omega_h t) - kappa (E_ref - E) theta_dot lambda,
    lambda = k_t (phi0 - phi) / (m g l0)

(E: the mechanical energy, kinetic + gravity + spring, gravity from the ground; t: time since
touchdown; lambda: the spring's torque over m g l0, the leg's load, zero at touchdown). The
regulator's power kappa (E_ref - E) theta_dot^2 lambda fills the stance up to E_ref when it has
less and drains it when it has more, at a rate set by kappa: a stance that lands faster or slower
than the reference's speed is pulled towards the reference stance. This is what the simulated
hexapod's position-servoed hips do: they play stances planned at the gait's energy, whatever the
touchdown speed (docs/control.md, "A template identified from the robot"). The load factor lambda
is what a hip can push on the ground through a compliant leg: without it (the first law) the
regulator's torque at the unloaded touchdown makes the ground pull on the rim, and every touchdown
below E_ref fails (``ground_pull``; the hexapod's identified map refused every touchdown slower
than its gait's, docs/control.md, "The regulator through the loaded leg").
Forces beyond the spring: the Rayleigh dissipation D = c_t phi_dot^2 / 2 and the generalized force
Q = (-tau_h, 0) on (theta, phi).

Lift-off is where the ground force vanishes, as for the damped R-SLIP. With kappa = 0 it is the damped
R-SLIP; with kappa = c_t = tau_0 = tau_1 = 0 it is the R-SLIP.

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
     9  kappa      [time/rad]  gain of the hip's energy regulator
    10  E_ref      [mass length^2/time^2]  the energy regulator's reference energy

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
    kappa      >= 0  default 0.0
    E_ref      > 0   default 1.6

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
    kappa_tilde [1]  dimensionless regulator gain kappa / sqrt(l0/g) (sets kappa)
    E_ref_tilde [1]  dimensionless reference energy E_ref / (m g l0) (sets E_ref)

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
    solve_kappa_tilde(value, p) -> kappa: the parameter kappa that gives kappa_tilde = value
    solve_E_ref_tilde(value, p) -> E_ref: the parameter E_ref that gives E_ref_tilde = value
    from_robot(robot) -> p: model parameters p from the robot's quantities (ROBOT_FIELDS, SI)
    hip(x, xdot, beta, robot) -> q, qd, qdd: anchor hip angle q [rad], its rate and acceleration from the stance state x and xdot = stance_ode(x)
    anchor_landing_angle(beta, robot) -> beta_anchor: the anchor leg's landing angle of the same touchdown geometry [rad]
"""
import casadi as ca

NAME = "regulated_rslip"
STATE_NAMES = ('theta', 'phi', 'theta_dot', 'phi_dot', 't', 'W')
STATE_UNITS = ('rad', 'rad', 'rad/time', 'rad/time', 'time', 'mass length^2/time^2')
#: generalized coordinates: x = (q, q̇) or, for a non-conservative model, (q, q̇, t, W)
NQ = 2
#: no dissipation and no generalized force: energy is conserved in stance (else W balances it)
CONSERVATIVE = False
PARAM_NAMES = ('m', 'g', 'r', 'l', 'k_t', 'c_t', 'tau_0', 'tau_1', 'omega_h', 'kappa', 'E_ref')
PARAM_UNITS = ('mass', 'length/time^2', 'length', 'length', 'mass length^2/time^2/rad', 'mass length^2/time/rad', 'mass length^2/time^2', 'mass length^2/time^2', 'rad/time', 'time/rad', 'mass length^2/time^2')
LEG_GUARDS = ('height of the spring point above the ground / r', '(distance of P_T from the contact -> mass line) |CM| / (r l)')
FUNCTIONS = ('stance_ode', 'energy', 'power', 'work', 'com', 'contact', 'touchdown', 'touchdown_height', 'velocity_jacobian', 'liftoff_guard', 'liftoff_guards', 'leg_guard', 'grf', 'mass_matrix', 'scales', 'relations', 'groups', 'solve_l_over_r', 'solve_kt_tilde', 'solve_k10_tilde', 'solve_ct_tilde', 'solve_tau0_tilde', 'solve_tau1_tilde', 'solve_omega_tilde', 'solve_kappa_tilde', 'solve_E_ref_tilde', 'from_robot', 'hip', 'anchor_landing_angle')
LABEL = 'energy-regulated R-SLIP'
#: (name, unit, bound, dimensionless default, description) per parameter, in p order
PARAMS = (('m', 'mass', 'positive', 1.0, 'point mass'), ('g', 'length/time^2', 'positive', 1.0, 'gravitational acceleration'), ('r', 'length', 'positive', 0.5, 'rim radius'), ('l', 'length', 'positive', 0.5466666666666667, 'bar length, spring point to mass'), ('k_t', 'mass length^2/time^2/rad', 'positive', None, 'torsion spring stiffness'), ('c_t', 'mass length^2/time/rad', 'nonnegative', 0.0, 'viscous damping of the torsion spring'), ('tau_0', 'mass length^2/time^2', 'nonnegative', 0.0, 'constant part of the stance hip torque'), ('tau_1', 'mass length^2/time^2', 'nonnegative', 0.0, 'amplitude of the clock-driven part of the hip torque'), ('omega_h', 'rad/time', 'nonnegative', 3.141592653589793, 'clock rate of the hip torque, from touchdown'), ('kappa', 'time/rad', 'nonnegative', 0.0, "gain of the hip's energy regulator"), ('E_ref', 'mass length^2/time^2', 'positive', 1.6, "the energy regulator's reference energy"))
#: conditions on p; relations(p) is positive where each holds
RELATIONS = ('l < 2 r (the mass lies on the rim in the natural configuration)',)
#: (name, unit, description, parameter it sets or None) per derived group; groups(p) in this order
GROUPS = (('l_over_r', '1', 'bar length over rim radius', 'l'), ('phi0', 'rad', 'natural spring angle, cos(phi0) = l / (2 r)', None), ('l0', 'length', 'rest length of the equivalent linear spring, 2 r', None), ('kt_tilde', '1', 'dimensionless torsion stiffness k_t / (m g l0)', 'k_t'), ('k10', 'mass/time^2', 'equivalent linear stiffness k10% (eq. 18-20)', None), ('k10_tilde', '1', "dimensionless k10% l0 / (m g), the paper's figure axes", 'k_t'), ('ct_tilde', '1', 'dimensionless torsion damping c_t / (m g l0 sqrt(l0/g))', 'c_t'), ('zeta', '1', 'damping ratio c_t / (2 sqrt(k_t m l0^2)) of the torsion spring', None), ('tau0_tilde', '1', 'dimensionless constant hip torque tau_0 / (m g l0)', 'tau_0'), ('tau1_tilde', '1', 'dimensionless clock-driven hip torque tau_1 / (m g l0)', 'tau_1'), ('omega_tilde', '1', 'dimensionless clock rate omega_h sqrt(l0/g)', 'omega_h'), ('kappa_tilde', '1', 'dimensionless regulator gain kappa / sqrt(l0/g)', 'kappa'), ('E_ref_tilde', '1', 'dimensionless reference energy E_ref / (m g l0)', 'E_ref'))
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
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    w0 = ca.sin(theta)
    w1 = w0*l
    w2 = w1*r
    w3 = ca.cos(phi)
    w4 = l*r
    w5 = w3*w4
    w6 = r**2
    w7 = 2*m
    w8 = w6*w7
    w9 = phi - theta
    w10 = ca.sin(w9)
    w11 = w8 + w10*w8
    w12 = w11 + w2*m - w5*m
    w13 = ca.cos(w9)
    w14 = w13*r
    w15 = g*m
    w16 = 1/r
    w17 = w16/2
    w18 = ca.acos(w17*l)
    w19 = k_t/2
    w20 = ca.sin(phi)
    w21 = w20*w4
    w22 = -2*theta_dot
    w23 = w22 + 2*phi_dot
    w24 = w13*w6
    w25 = w23*w24
    w26 = phi_dot*m
    w27 = ca.cos(theta)
    w28 = w27*l
    w29 = w28*r
    w30 = theta_dot*m
    w31 = theta_dot**2
    w32 = -w31 + phi_dot*theta_dot
    w33 = (phi_dot - theta_dot)**2
    w34 = w24*w33
    w35 = m*(w34 - w21*w32) - phi_dot*c_t - w14*w15 - w19*(-2*w18 + 2*phi) - w26*(w25 - theta_dot*w21) - w30*(-w25 - theta_dot*w29)
    w36 = tau_1*ca.sin(t*omega_h)
    w37 = phi_dot + w22
    w38 = -w23*w24
    w39 = 1/g
    w40 = 1/m
    w41 = w18 - phi
    w42 = w10*r
    w43 = l**2
    w44 = w31/2
    w45 = -w36 - tau_0 + m*(-w34 - w29*w32) - w15*(w28 - w14) - w26*(w38 - w21*w37) - w30*(-w38 - w29*w37) + theta_dot*w16*w39*w40*w41*kappa*k_t*(E_ref - w15*(w1 + w42 + r) - w19*w41**2 - m*(w43*w44 + w32*w4*(w3 - w0) + w33*w6*(1 + w10)))/2
    w46 = 1/(w43*w6*m**2*(1 + w20**2 - w0**2 + 2*w20*w27))
    w47 = phi_dot**2
    w48 = theta_dot**4
    w49 = phi*kappa
    w50 = w39*r
    w51 = theta_dot**3
    w52 = phi_dot*w51
    w53 = w52*k_t
    w54 = w18*kappa
    w55 = w44*w54*k_t
    w56 = w19*w48
    w57 = w39*w56
    w58 = w3*l
    w59 = w19*w52
    w60 = w17*w31*k_t
    w61 = w39*w40
    w62 = w54*w57
    w63 = k_t**2
    w64 = w39*w54
    w65 = w16/4
    w66 = w31*w63
    xdot = ca.vertcat(theta_dot, phi_dot, w46*(w11*w45 + w12*w35), w46*(w12*w45 + w35*(w11 + w2*w7 + w43*m - w5*w7)), 1, -w55 - theta_dot*w36 - theta_dot*tau_0 - w1*w62 - w10*w55 - w42*w62 - w47*c_t - w1*w54*w60 - w47*w50*w55 - w49*w50*w53 - w49*w57*w58 - w50*w54*w56 - w58*w59*w64 + phi*w31*kappa*k_t/2 - w1*w39*w49*w59 - w39*w42*w47*w55 - w39*w42*w49*w53 - w49*w60*w61*E_ref + phi*w10*w31*kappa*k_t/2 - w43*w48*w64*w65*k_t - w61*w65*w66*kappa*w18**3 - 3*w16*w40*w64*w66*phi**2/4 + phi*w39*w48*kappa*k_t*r/2 + phi_dot*w18*w39*w51*kappa*k_t*r + phi*w0*w16*w31*kappa*k_t*l/2 + phi*w0*w39*w48*kappa*k_t*l/2 + phi*w10*w39*w48*kappa*k_t*r/2 + phi*w31*w39*w47*kappa*k_t*r/2 + w18*w3*w39*w48*kappa*k_t*l/2 + phi*w16*w39*w43*w48*kappa*k_t/4 + w16*w31*w39*w40*w63*kappa*phi**3/4 + phi_dot*w10*w18*w39*w51*kappa*k_t*r + phi*phi_dot*w3*w39*w51*kappa*k_t*l/2 + phi*w10*w31*w39*w47*kappa*k_t*r/2 + phi_dot*w0*w18*w39*w51*kappa*k_t*l/2 + w16*w18*w31*w39*w40*kappa*E_ref*k_t/2 + 3*phi*w16*w31*w39*w40*w63*kappa*w18**2/4)
    return [xdot]


stance_ode = _build("stance_ode", [("x", 6), ("p", 11)], ["xdot"], _stance_ode)


def _energy(x, p):
    """total mechanical energy E = T + V (kinetic + gravity + spring)"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    w0 = theta_dot**2
    w1 = ca.sin(phi - theta)
    w2 = ca.sin(theta)
    w3 = m*(w0*l**2/2 + r**2*(phi_dot - theta_dot)**2*(1 + w1) + l*r*(-w0 + phi_dot*theta_dot)*(-w2 + ca.cos(phi)))
    w4 = k_t*(-phi + ca.acos(l/(2*r)))**2/2 + g*m*(r + w1*r + w2*l)
    E = ca.vertcat(w3 + w4)
    T = ca.vertcat(w3)
    V = ca.vertcat(w4)
    return [E, T, V]


energy = _build("energy", [("x", 6), ("p", 11)], ["E", "T", "V"], _energy)


def _power(x, p):
    """power P = (Q - dD/dq̇) . q̇ of the non-conservative forces (0 for a conservative model)"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    w0 = phi_dot**2
    w1 = theta_dot**2
    w2 = 1/g
    w3 = theta_dot**4
    w4 = w2*r
    w5 = theta_dot**3
    w6 = phi_dot*w5
    w7 = kappa*k_t
    w8 = phi*w7
    w9 = w4*w6*w8
    w10 = 1/r
    w11 = l/2
    w12 = w10*w11
    w13 = ca.acos(w12)
    w14 = w7/2
    w15 = w13*w14
    w16 = w1*w15
    w17 = ca.sin(phi - theta)
    w18 = ca.sin(theta)
    w19 = ca.cos(phi)
    w20 = w2*w3
    w21 = w11*w20
    w22 = w11*w2*w6
    w23 = l**2
    w24 = w15*w3*w4
    w25 = 1/m
    w26 = w2*w25
    w27 = w16*w17
    w28 = w13*w7
    w29 = w0*w4
    w30 = k_t**2
    w31 = w10/4
    w32 = w1*w26*w30*kappa
    P = ca.vertcat(-w16 - w24 - w27 - w9 - theta_dot*tau_0 - w0*c_t - w16*w29 - w17*w24 - w17*w9 - w27*w29 - theta_dot*tau_1*ca.sin(t*omega_h) - w18*w21*w28 - w18*w22*w8 - w19*w21*w8 - w19*w22*w28 - w31*w32*w13**3 + phi*w1*kappa*k_t/2 - w1*w12*w18*w28 - w20*w23*w28*w31 - 3*w10*w13*w32*phi**2/4 + phi*w1*w17*kappa*k_t/2 + phi*w2*w3*kappa*k_t*r/2 - phi*w1*w10*w14*w26*E_ref + phi_dot*w13*w2*w5*kappa*k_t*r + phi*w0*w1*w2*kappa*k_t*r/2 + phi*w1*w10*w18*kappa*k_t*l/2 + phi*w17*w2*w3*kappa*k_t*r/2 + phi*w18*w2*w3*kappa*k_t*l/2 + w13*w19*w2*w3*kappa*k_t*l/2 + phi*w10*w2*w23*w3*kappa*k_t/4 + w1*w10*w2*w25*w30*kappa*phi**3/4 + phi_dot*w13*w17*w2*w5*kappa*k_t*r + phi*phi_dot*w19*w2*w5*kappa*k_t*l/2 + phi*w0*w1*w17*w2*kappa*k_t*r/2 + phi_dot*w13*w18*w2*w5*kappa*k_t*l/2 + w1*w10*w13*w2*w25*kappa*E_ref*k_t/2 + 3*phi*w1*w10*w2*w25*w30*kappa*w13**2/4)
    return [P]


power = _build("power", [("x", 6), ("p", 11)], ["P"], _power)


def _work(x, p):
    """work W of the non-conservative forces since touchdown: E(x) - E(touchdown) = W"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    W = ca.vertcat(W)
    return [W]


work = _build("work", [("x", 6), ("p", 11)], ["W"], _work)


def _com(x, p):
    """mass position (stance ground frame) and velocity"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    w0 = phi - theta
    w1 = r*ca.cos(w0)
    w2 = -w1 + l*ca.cos(theta)
    w3 = r + r*ca.sin(w0)
    w4 = w3 + l*ca.sin(theta)
    pos = ca.vertcat(w2 + w0*r, w4)
    vel = ca.vertcat(phi_dot*w3 - theta_dot*w4, phi_dot*w1 + theta_dot*w2)
    return [pos, vel]


com = _build("com", [("x", 6), ("p", 11)], ["pos", "vel"], _com)


def _contact(x, p):
    """ground x of the contact point, same frame as com"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    x_c = ca.vertcat(r*(phi - theta))
    return [x_c]


contact = _build("contact", [("x", 6), ("p", 11)], ["x_c"], _contact)


def _touchdown(v, alpha, beta, p):
    """stance state at touchdown from speed v, angle alpha, landing angle beta, eq. (13)"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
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


touchdown = _build("touchdown", [("v", 1), ("alpha", 1), ("beta", 1), ("p", 11)], ["x"], _touchdown)


def _touchdown_height(beta, p):
    """mass height at touchdown for landing angle beta"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    w0 = ca.acos(l/(2*r))
    z = ca.vertcat(r + l*ca.sin(beta + w0) - r*ca.sin(beta + 2*w0))
    return [z]


touchdown_height = _build("touchdown_height", [("beta", 1), ("p", 11)], ["z"], _touchdown_height)


def _velocity_jacobian(x, p):
    """J = d(x, z)/dq, the matrix of eq. (13): (xd, zd) = J q̇"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    w0 = phi - theta
    w1 = r + r*ca.sin(w0)
    w2 = r*ca.cos(w0)
    J = ca.vertcat(ca.horzcat(-w1 - l*ca.sin(theta), w1), ca.horzcat(-w2 + l*ca.cos(theta), w2))
    return [J]


velocity_jacobian = _build("velocity_jacobian", [("x", 6), ("p", 11)], ["J"], _velocity_jacobian)


def _liftoff_guard(x, p):
    """zero at lift-off, negative while the ground pushes: the larger of the leg force's and the vertical ground force's guard (liftoff_guards); and its rate"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    w0 = 1/k_t
    w1 = phi_dot*c_t
    w2 = 1/r
    w3 = w2/2
    w4 = ca.acos(w3*l)
    w5 = phi - w4
    w6 = w5 + w0*w1
    w7 = 1/g
    w8 = phi - theta
    w9 = ca.sin(w8)
    w10 = w9*r
    w11 = phi_dot*w10
    w12 = ca.sin(theta)
    w13 = w12*l
    w14 = w10 + w13
    w15 = -w14
    w16 = theta_dot*w15
    w17 = w13*r
    w18 = w17*m
    w19 = ca.cos(phi)
    w20 = l*r
    w21 = w19*w20
    w22 = w21*m
    w23 = r**2
    w24 = 2*w23
    w25 = w24*m
    w26 = w25 + w25*w9
    w27 = w18 + w26 - w22
    w28 = theta_dot**2
    w29 = -w28 + phi_dot*theta_dot
    w30 = ca.sin(phi)
    w31 = w20*w30
    w32 = (phi_dot - theta_dot)**2
    w33 = ca.cos(w8)
    w34 = w23*w33
    w35 = w32*w34
    w36 = m*(w35 - w29*w31)
    w37 = 2*phi_dot
    w38 = 2*theta_dot
    w39 = -w38
    w40 = w37 + w39
    w41 = w34*w40
    w42 = phi_dot*m
    w43 = ca.cos(theta)
    w44 = w43*l
    w45 = w44*r
    w46 = m*(-w41 - theta_dot*w45)
    w47 = k_t/2
    w48 = w33*r
    w49 = g*m
    w50 = w47*(-2*w4 + 2*phi) + w48*w49
    w51 = w36 - w1 - w50 - theta_dot*w46 - w42*(w41 - theta_dot*w31)
    w52 = t*omega_h
    w53 = w44 - w48
    w54 = w49*w53
    w55 = phi_dot + w39
    w56 = -w40
    w57 = w34*w56
    w58 = m*(w57 - w31*w55)
    w59 = theta_dot*m
    w60 = m*(-w35 - w29*w45)
    w61 = 1/m
    w62 = -w5
    w63 = l**2
    w64 = 1 + w9
    w65 = w23*w32
    w66 = w20*(w19 - w12)
    w67 = E_ref - w47*w62**2 - w49*(w14 + r) - m*(w29*w66 + w64*w65 + w28*w63/2)
    w68 = w60 - w54 - tau_0 - phi_dot*w58 - w59*(-w57 - w45*w55) - tau_1*ca.sin(w52) + theta_dot*w2*w61*w62*w67*w7*kappa*k_t/2
    w69 = w26*w68 + w27*w51
    w70 = 1/w23
    w71 = 2*w43
    w72 = 1 + w30**2 - w12**2 + w30*w71
    w73 = 1/(w63*m**2)
    w74 = w73/w72
    w75 = w70*w74
    w76 = w53*w75
    w77 = w26 - 2*w22 + 2*w18 + w63*m
    w78 = w27*w68 + w51*w77
    w79 = w2*w74
    w80 = w33*w79
    w81 = -w7*(g + phi_dot*(-w11 + theta_dot*w9*r) + theta_dot*(w11 + w16) + w69*w76 + w78*w80)
    w82 = w75*w78
    w83 = omega_h*tau_1*ca.cos(w52)
    w84 = w10*w37
    w85 = -c_t - w34*w37*m + 2*theta_dot*w23*w33*m
    w86 = w23*w64
    w87 = theta_dot*w7
    w88 = w3*w87*kappa*k_t
    w89 = w62*w88
    w90 = w24*w33
    w91 = -w90
    w92 = w42*(-w31 - w90) + w59*(-w45 - w91)
    w93 = w46 - w58 - w92 - w89*(theta_dot*w66 + w40*w86)
    w94 = w58 - w46 - w92
    w95 = 2*w30
    w96 = w20*w95
    w97 = -w42*(w90 + w96) - w59*(w91 + 2*w45) - w89*(theta_dot*w63 + w55*w66 + w56*w86) + w2*w61*w62*w67*w7*kappa*k_t/2
    w98 = w69*w75
    w99 = phi_dot*w48
    w100 = w99 - theta_dot*w33*r
    w101 = w79*w9
    w102 = w101*w78
    w103 = w53*w69*w70
    w104 = w73/w72**2
    w105 = w104*(w12*w71 + w12*w95)
    w106 = w2*w33*w78
    w107 = w23*w9
    w108 = w107*w40
    w109 = w10*w49
    w110 = w109 - w23*w32*w9*m
    w111 = -w110 - w108*w42 - w59*(-w108 + theta_dot*w17)
    w112 = w45*m
    w113 = w25*w33
    w114 = -w113
    w115 = w112 + w114
    w116 = w107*w56
    w117 = w65*w9
    w118 = m*(-w117 + w17*w29) - w116*w42 - w15*w49 - w59*(-w116 + w17*w55) + theta_dot*w2*w61*w62*w7*kappa*k_t*(-w54 - w60)/2
    w119 = w113*w68
    w120 = w104*(-w19*w71 - w19*w95)
    w121 = w109 - k_t + m*(-w117 - w21*w29) - w108*w59 - w42*(-w108 - theta_dot*w21)
    w122 = w113 + w31*m
    w123 = -w110 - w116*w59 - w42*(-w116 - w21*w55) - w61*w67*w88 + theta_dot*w2*w61*w62*w7*kappa*k_t*(-w36 - w50)/2
    guard = ca.vertcat(ca.fmax(w6, w81))
    rate = ca.vertcat(ca.if_else((w6 >= w81), phi_dot + w0*w82*c_t, -w7*(-w26*w76*w83 - w27*w80*w83) - w87*(w102 + phi_dot*w100 + theta_dot*(-w99 - theta_dot*w53) + w103*w105 + w105*w106 + w15*w98 + w76*(-w119 + w111*w27 + w115*w51 + w118*w26) + w80*(w111*w77 + w115*w68 + w118*w27 + w51*(w114 + 2*w112))) - phi_dot*w7*(-w102 + theta_dot*w100 + w101*w69 + w103*w120 + w106*w120 + w76*(w119 + w121*w27 + w122*w51 + w123*w26) + w80*(w121*w77 + w122*w68 + w123*w27 + w51*(w113 + w96*m)) - phi_dot*w100) - w7*w82*(-w84 + w10*w38 + w76*(w26*w93 + w27*w85) + w80*(w27*w93 + w77*w85)) - w7*w98*(w84 + 2*w16 + w76*(w26*w97 + w27*w94) + w80*(w27*w97 + w77*w94))))
    return [guard, rate]


liftoff_guard = _build("liftoff_guard", [("x", 6), ("p", 11)], ["guard", "rate"], _liftoff_guard)


def _liftoff_guards(x, p):
    """the lift-off guard's components, each negative while the ground pushes: the leg force (the declared guard) and -f_z/(m g) (the vertical ground force); and their rates"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    w0 = 1/k_t
    w1 = phi_dot*c_t
    w2 = 1/r
    w3 = w2/2
    w4 = ca.acos(w3*l)
    w5 = phi - w4
    w6 = 1/g
    w7 = phi - theta
    w8 = ca.sin(w7)
    w9 = w8*r
    w10 = phi_dot*w9
    w11 = ca.sin(theta)
    w12 = w11*l
    w13 = w12 + w9
    w14 = -w13
    w15 = theta_dot*w14
    w16 = w12*r
    w17 = w16*m
    w18 = ca.cos(phi)
    w19 = l*r
    w20 = w18*w19
    w21 = w20*m
    w22 = r**2
    w23 = 2*w22
    w24 = w23*m
    w25 = w24 + w24*w8
    w26 = w17 + w25 - w21
    w27 = theta_dot**2
    w28 = -w27 + phi_dot*theta_dot
    w29 = ca.sin(phi)
    w30 = w19*w29
    w31 = (phi_dot - theta_dot)**2
    w32 = ca.cos(w7)
    w33 = w22*w32
    w34 = w31*w33
    w35 = m*(w34 - w28*w30)
    w36 = 2*phi_dot
    w37 = 2*theta_dot
    w38 = -w37
    w39 = w36 + w38
    w40 = w33*w39
    w41 = phi_dot*m
    w42 = ca.cos(theta)
    w43 = w42*l
    w44 = w43*r
    w45 = m*(-w40 - theta_dot*w44)
    w46 = k_t/2
    w47 = w32*r
    w48 = g*m
    w49 = w46*(-2*w4 + 2*phi) + w47*w48
    w50 = w35 - w1 - w49 - theta_dot*w45 - w41*(w40 - theta_dot*w30)
    w51 = t*omega_h
    w52 = w43 - w47
    w53 = w48*w52
    w54 = phi_dot + w38
    w55 = -w39
    w56 = w33*w55
    w57 = m*(w56 - w30*w54)
    w58 = theta_dot*m
    w59 = m*(-w34 - w28*w44)
    w60 = 1/m
    w61 = -w5
    w62 = l**2
    w63 = 1 + w8
    w64 = w22*w31
    w65 = w19*(w18 - w11)
    w66 = E_ref - w46*w61**2 - w48*(w13 + r) - m*(w28*w65 + w63*w64 + w27*w62/2)
    w67 = w59 - w53 - tau_0 - phi_dot*w57 - w58*(-w56 - w44*w54) - tau_1*ca.sin(w51) + theta_dot*w2*w6*w60*w61*w66*kappa*k_t/2
    w68 = w25*w67 + w26*w50
    w69 = 1/w22
    w70 = 2*w42
    w71 = 1 + w29**2 - w11**2 + w29*w70
    w72 = 1/(w62*m**2)
    w73 = w72/w71
    w74 = w69*w73
    w75 = w52*w74
    w76 = w25 - 2*w21 + 2*w17 + w62*m
    w77 = w26*w67 + w50*w76
    w78 = w2*w73
    w79 = w32*w78
    w80 = w74*w77
    w81 = omega_h*tau_1*ca.cos(w51)
    w82 = w36*w9
    w83 = -c_t - w33*w36*m + 2*theta_dot*w22*w32*m
    w84 = w22*w63
    w85 = theta_dot*w6
    w86 = w3*w85*kappa*k_t
    w87 = w61*w86
    w88 = w23*w32
    w89 = -w88
    w90 = w41*(-w30 - w88) + w58*(-w44 - w89)
    w91 = w45 - w57 - w90 - w87*(theta_dot*w65 + w39*w84)
    w92 = w57 - w45 - w90
    w93 = 2*w29
    w94 = w19*w93
    w95 = -w41*(w88 + w94) - w58*(w89 + 2*w44) - w87*(theta_dot*w62 + w54*w65 + w55*w84) + w2*w6*w60*w61*w66*kappa*k_t/2
    w96 = w68*w74
    w97 = phi_dot*w47
    w98 = w97 - theta_dot*w32*r
    w99 = w78*w8
    w100 = w77*w99
    w101 = w52*w68*w69
    w102 = w72/w71**2
    w103 = w102*(w11*w70 + w11*w93)
    w104 = w2*w32*w77
    w105 = w22*w8
    w106 = w105*w39
    w107 = w48*w9
    w108 = w107 - w22*w31*w8*m
    w109 = -w108 - w106*w41 - w58*(-w106 + theta_dot*w16)
    w110 = w44*m
    w111 = w24*w32
    w112 = -w111
    w113 = w110 + w112
    w114 = w105*w55
    w115 = w64*w8
    w116 = m*(-w115 + w16*w28) - w114*w41 - w14*w48 - w58*(-w114 + w16*w54) + theta_dot*w2*w6*w60*w61*kappa*k_t*(-w53 - w59)/2
    w117 = w111*w67
    w118 = w102*(-w18*w70 - w18*w93)
    w119 = w107 - k_t + m*(-w115 - w20*w28) - w106*w58 - w41*(-w106 - theta_dot*w20)
    w120 = w111 + w30*m
    w121 = -w108 - w114*w58 - w41*(-w114 - w20*w54) - w60*w66*w86 + theta_dot*w2*w6*w60*w61*kappa*k_t*(-w35 - w49)/2
    guards = ca.vertcat(w5 + w0*w1, -w6*(g + phi_dot*(-w10 + theta_dot*w8*r) + theta_dot*(w10 + w15) + w68*w75 + w77*w79))
    rates = ca.vertcat(phi_dot + w0*w80*c_t, -w6*(-w25*w75*w81 - w26*w79*w81) - w85*(w100 + phi_dot*w98 + theta_dot*(-w97 - theta_dot*w52) + w101*w103 + w103*w104 + w14*w96 + w75*(-w117 + w109*w26 + w113*w50 + w116*w25) + w79*(w109*w76 + w113*w67 + w116*w26 + w50*(w112 + 2*w110))) - phi_dot*w6*(-w100 + theta_dot*w98 + w101*w118 + w104*w118 + w68*w99 + w75*(w117 + w119*w26 + w120*w50 + w121*w25) + w79*(w119*w76 + w120*w67 + w121*w26 + w50*(w111 + w94*m)) - phi_dot*w98) - w6*w80*(-w82 + w37*w9 + w75*(w25*w91 + w26*w83) + w79*(w26*w91 + w76*w83)) - w6*w96*(w82 + 2*w15 + w75*(w25*w95 + w26*w92) + w79*(w26*w95 + w76*w92)))
    return [guards, rates]


liftoff_guards = _build("liftoff_guards", [("x", 6), ("p", 11)], ["guards", "rates"], _liftoff_guards)


def _leg_guard(x, p):
    """positive while the leg can carry load; zero in a singular leg configuration"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    guard = ca.vertcat(1 + ca.sin(phi - theta), ca.cos(theta) + ca.sin(phi))
    return [guard]


leg_guard = _build("leg_guard", [("x", 6), ("p", 11)], ["guard"], _leg_guard)


def _grf(x, p):
    """ground reaction force on the leg (fx, fz)"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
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
    w12 = w11 + w8
    w13 = m*r
    w14 = ca.cos(phi)
    w15 = w14*l
    w16 = r**2
    w17 = 2*m
    w18 = w16*w17
    w19 = w18 + w18*w9
    w20 = w19 + w13*w8 - w13*w15
    w21 = g*m
    w22 = 1/r
    w23 = ca.acos(w22*l/2)
    w24 = k_t/2
    w25 = ca.sin(phi)
    w26 = l*r
    w27 = w25*w26
    w28 = -2*theta_dot
    w29 = w28 + 2*phi_dot
    w30 = w1*w16
    w31 = w29*w30
    w32 = phi_dot*m
    w33 = w5*r
    w34 = theta_dot*m
    w35 = theta_dot**2
    w36 = -w35 + phi_dot*theta_dot
    w37 = (phi_dot - theta_dot)**2
    w38 = w30*w37
    w39 = m*(w38 - w27*w36) - phi_dot*c_t - w2*w21 - w24*(-2*w23 + 2*phi) - w32*(w31 - theta_dot*w27) - w34*(-w31 - theta_dot*w33)
    w40 = phi_dot + w28
    w41 = -w29*w30
    w42 = w23 - phi
    w43 = l**2
    w44 = -tau_0 + m*(-w38 - w33*w36) - w21*w6 - w32*(w41 - w27*w40) - w34*(-w41 - w33*w40) - tau_1*ca.sin(t*omega_h) + theta_dot*w22*w42*kappa*k_t*(E_ref - w12*w21 - w24*w42**2 - m*(w35*w43/2 + w16*w37*(1 + w9) + w26*w36*(w14 - w7)))/(2*g*m)
    w45 = 1/w43
    w46 = m**(-2)
    w47 = 1/(1 + w25**2 - w7**2 + 2*w25*w4)
    w48 = w45*w46*w47/w16
    w49 = w48*(w19*w44 + w20*w39)
    w50 = w17*r
    w51 = w20*w44 + w39*(w19 + w43*m + w50*w8 - w15*w50)
    w52 = phi_dot*w10
    f = ca.vertcat(m*(phi_dot*(w3 - theta_dot*w2) + theta_dot*(-w3 - theta_dot*w6) - w12*w49 + w11*w48*w51), m*(g + phi_dot*(-w52 + theta_dot*w9*r) + theta_dot*(w52 + theta_dot*(-w10 - w8)) + w49*w6 + w1*w22*w45*w46*w47*w51))
    return [f]


grf = _build("grf", [("x", 6), ("p", 11)], ["f"], _grf)


def _mass_matrix(x, p):
    """stance mass matrix M(q) of eq. (10)"""
    theta, phi, theta_dot, phi_dot, t, W, = ca.vertsplit(x)
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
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


mass_matrix = _build("mass_matrix", [("x", 6), ("p", 11)], ["M"], _mass_matrix)


def _scales(p):
    """mass, gravity and length scale of the dimensionless analysis"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    mass = ca.vertcat(m)
    gravity = ca.vertcat(g)
    length = ca.vertcat(2*r)
    return [mass, gravity, length]


scales = _build("scales", [("p", 11)], ["mass", "gravity", "length"], _scales)


def _relations(p):
    """parameter relations, each positive when it holds"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    c = ca.vertcat(-l + 2*r)
    return [c]


relations = _build("relations", [("p", 11)], ["c"], _relations)


def _groups(p):
    """derived groups of the parameters (GROUPS)"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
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
    w11 = ca.sqrt(2)
    w12 = ca.sqrt(g)
    w13 = w11/w12
    w14 = c_t/4
    w15 = w2*w3*w5
    w16 = ca.sqrt(r)
    g = ca.vertcat(w1, ca.acos(w1/2), 2*r, w4*w5, 9*w10*k_t, 18*w10*w4*r, w13*w14*w3/r**((3/2)), w0*w14/(ca.sqrt(k_t)*ca.sqrt(m)), w15*tau_0, w15*tau_1, w13*w16*omega_h, w11*w12*kappa/(2*w16), w15*E_ref)
    return [g]


groups = _build("groups", [("p", 11)], ["g"], _groups)


def _solve_l_over_r(value, p):
    """the parameter l that gives l_over_r = value"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    l = ca.vertcat(value*r)
    return [l]


solve_l_over_r = _build("solve_l_over_r", [("value", 1), ("p", 11)], ["l"], _solve_l_over_r)


def _solve_kt_tilde(value, p):
    """the parameter k_t that gives kt_tilde = value"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    k_t = ca.vertcat(2*value*g*m*r)
    return [k_t]


solve_kt_tilde = _build("solve_kt_tilde", [("value", 1), ("p", 11)], ["k_t"], _solve_kt_tilde)


def _solve_k10_tilde(value, p):
    """the parameter k_t that gives k10_tilde = value"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    w0 = l**2
    w1 = r**2
    w2 = w0 - 4*w1
    w3 = ca.sqrt(-w2)
    k_t = ca.vertcat(-value*w3*g*m*ca.sqrt((361*r**4 + 2500*l**4 - 10000*w0*w1)/w2)/(450*r*(-ca.pi + 2*ca.acos(19*w1/(50*w3*l)))))
    return [k_t]


solve_k10_tilde = _build("solve_k10_tilde", [("value", 1), ("p", 11)], ["k_t"], _solve_k10_tilde)


def _solve_ct_tilde(value, p):
    """the parameter c_t that gives ct_tilde = value"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    c_t = ca.vertcat(2*value*m*ca.sqrt(2)*ca.sqrt(g)*r**((3/2)))
    return [c_t]


solve_ct_tilde = _build("solve_ct_tilde", [("value", 1), ("p", 11)], ["c_t"], _solve_ct_tilde)


def _solve_tau0_tilde(value, p):
    """the parameter tau_0 that gives tau0_tilde = value"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    tau_0 = ca.vertcat(2*value*g*m*r)
    return [tau_0]


solve_tau0_tilde = _build("solve_tau0_tilde", [("value", 1), ("p", 11)], ["tau_0"], _solve_tau0_tilde)


def _solve_tau1_tilde(value, p):
    """the parameter tau_1 that gives tau1_tilde = value"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    tau_1 = ca.vertcat(2*value*g*m*r)
    return [tau_1]


solve_tau1_tilde = _build("solve_tau1_tilde", [("value", 1), ("p", 11)], ["tau_1"], _solve_tau1_tilde)


def _solve_omega_tilde(value, p):
    """the parameter omega_h that gives omega_tilde = value"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    omega_h = ca.vertcat(value*ca.sqrt(2)*ca.sqrt(g)/(2*ca.sqrt(r)))
    return [omega_h]


solve_omega_tilde = _build("solve_omega_tilde", [("value", 1), ("p", 11)], ["omega_h"], _solve_omega_tilde)


def _solve_kappa_tilde(value, p):
    """the parameter kappa that gives kappa_tilde = value"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    kappa = ca.vertcat(value*ca.sqrt(2)*ca.sqrt(r)/ca.sqrt(g))
    return [kappa]


solve_kappa_tilde = _build("solve_kappa_tilde", [("value", 1), ("p", 11)], ["kappa"], _solve_kappa_tilde)


def _solve_E_ref_tilde(value, p):
    """the parameter E_ref that gives E_ref_tilde = value"""
    m, g, r, l, k_t, c_t, tau_0, tau_1, omega_h, kappa, E_ref, = ca.vertsplit(p)
    E_ref = ca.vertcat(2*value*g*m*r)
    return [E_ref]


solve_E_ref_tilde = _build("solve_E_ref_tilde", [("value", 1), ("p", 11)], ["E_ref"], _solve_E_ref_tilde)


def _from_robot(robot):
    """model parameters p from the robot's quantities (ROBOT_FIELDS, SI)"""
    mass, radius, bar, k_t, g, = ca.vertsplit(robot)
    p = ca.vertcat(mass, g, radius, bar, k_t, 0, 0, 0, ca.pi*ca.sqrt(2)*ca.sqrt(g)/(2*ca.sqrt(radius)), 0, 16*g*mass*radius/5)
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
