r'''R-SLIP: rolling spring-loaded inverted pendulum (Huang et al. 2014, section 3).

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
'''
import sympy as sp

from derive.equivalent_stiffness import k10_per_kt
from derive.model import Group, Guard, HipMap, Model, Quantity, Relation, RobotMap

theta, phi = sp.symbols("theta phi")
theta_dot, phi_dot = sp.symbols("theta_dot phi_dot")
m, g, r, l, k_t = sp.symbols("m g r l k_t", positive=True)
beta = sp.Symbol("beta")

phi0 = sp.acos(l / (2 * r))  # natural spring angle: the mass on the rim

# Eq. (8), measured from the ground point under C when phi = theta (eq. (8)'s origin, the
# touchdown contact point, differs from it by the constant r (theta0 - phi0)).
contact_x = r * (phi - theta)
x_s = contact_x - r * sp.cos(phi - theta) + l * sp.cos(theta)
z_s = r + r * sp.sin(phi - theta) + l * sp.sin(theta)

# Eq. (9), as printed in the paper (a test checks it against eq. (8)).
T = m * (
    r**2 * (1 + sp.sin(phi - theta)) * (phi_dot - theta_dot) ** 2
    + r * l * (sp.cos(phi) - sp.sin(theta)) * (phi_dot * theta_dot - theta_dot**2)
    + sp.Rational(1, 2) * l**2 * theta_dot**2
)
V = sp.Rational(1, 2) * k_t * (phi0 - phi) ** 2 + m * g * (r + r * sp.sin(phi - theta) + l * sp.sin(theta))

l0 = 2 * r  # the length scale: the rest length of the equivalent linear spring (section 4.3)
k10 = k_t * k10_per_kt(l, r)  # eq. (18)-(20)

# a physical robot (table 3): the model's parameters are its own
mass_R, radius_R, bar_R, kt_R, g_R = sp.symbols("mass radius bar k_t g", positive=True)

#: the robot's bar over rim radius (table 3: l = 0.082 m, r = 0.075 m), the default l/r
DEFAULT_L_OVER_R = 0.082 / 0.075

MODEL = Model(
    name="rslip",
    doc=__doc__,
    coordinates=(
        Quantity(theta, "bar angle from the horizontal (spring point -> mass)", "rad"),
        Quantity(phi, "spring angle between the bar and the spring point -> rim center line", "rad"),
    ),
    rates=(
        Quantity(theta_dot, "rate of theta", "rad/time"),
        Quantity(phi_dot, "rate of phi", "rad/time"),
    ),
    params=(
        Quantity(m, "point mass", "mass", default=1.0),
        Quantity(g, "gravitational acceleration", "length/time^2", default=1.0),
        Quantity(r, "rim radius", "length", default=0.5),
        Quantity(l, "bar length, spring point to mass", "length", default=0.5 * DEFAULT_L_OVER_R),
        Quantity(k_t, "torsion spring stiffness", "mass length^2/time^2/rad"),
    ),
    mass=m,
    gravity=g,
    mass_position=(x_s, z_s),
    contact_x=contact_x,
    kinetic_energy=T,
    potential_energy=V,
    landing_angle=beta,
    touchdown_coordinates=(sp.pi - phi0 - beta, phi0),
    liftoff_guard=phi - phi0,
    leg_guards=(
        # figure 3(c): the spring point P_T touches the ground (its height over r)
        Guard(1 + sp.sin(phi - theta), "height of the spring point above the ground / r"),
        # figure 3(c)/(d): P_T on the contact -> mass line; the Jacobian of eq. (13) has
        # determinant -r l (sin(phi) + cos(theta)), the mass matrix its square times m^2
        Guard(sp.sin(phi) + sp.cos(theta), "(distance of P_T from the contact -> mass line) |CM| / (r l)"),
    ),
    label="R-SLIP",
    length_scale=l0,
    relations=(Relation(2 * r - l, "l < 2 r (the mass lies on the rim in the natural configuration)"),),
    groups=(
        Group("l_over_r", l / r, "1", "bar length over rim radius", sets=l),
        Group("phi0", phi0, "rad", "natural spring angle, cos(phi0) = l / (2 r)"),
        Group("l0", l0, "length", "rest length of the equivalent linear spring, 2 r"),
        Group("kt_tilde", k_t / (m * g * l0), "1", "dimensionless torsion stiffness k_t / (m g l0)", sets=k_t),
        Group("k10", k10, "mass/time^2", "equivalent linear stiffness k10% (eq. 18-20)"),
        Group("k10_tilde", k10 * l0 / (m * g), "1", "dimensionless k10% l0 / (m g), the paper's figure axes",
              sets=k_t),
    ),
    figure_stiffness="k10_tilde",
    figure_stiffness_tex=r"$\tilde k_{10\%}$",
    hip=HipMap(theta, beta, "q = theta (the bar angle of the R-SLIP); body level (section 7)"),
    robot=RobotMap(
        fields=(
            Quantity(mass_R, "body mass", "kg"),
            Quantity(radius_R, "leg rim radius", "m"),
            Quantity(bar_R, "bar length, hip to spring point", "m"),
            Quantity(kt_R, "torsion stiffness of one tripod (three legs)", "N m/rad"),
            Quantity(g_R, "gravitational acceleration", "m/s^2"),
        ),
        params=(mass_R, g_R, radius_R, bar_R, kt_R),
    ),
)
