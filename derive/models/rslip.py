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

from derive.model import Guard, Model, Quantity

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
        Quantity(m, "point mass", "mass"),
        Quantity(g, "gravitational acceleration", "length/time^2"),
        Quantity(r, "rim radius", "length"),
        Quantity(l, "bar length, spring point to mass", "length"),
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
)
