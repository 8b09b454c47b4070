r'''Rolling-foot SLIP: a SLIP whose leg ends in a rigid circular foot that rolls without slipping.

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
'''
import sympy as sp

from derive.model import Group, Guard, Model, Quantity, Relation

L, psi = sp.symbols("L psi")
L_dot, psi_dot = sp.symbols("L_dot psi_dot")
m, g, l0, k = sp.symbols("m g l0 k", positive=True)
rho = sp.Symbol("rho", nonnegative=True)
beta = sp.Symbol("beta")

contact_x = rho * psi  # rolling without slipping: the contact point is below C
x = contact_x - L * sp.cos(psi)
z = rho + L * sp.sin(psi)

# T = 1/2 m |(xd, zd)|^2 (a test checks it against the kinematics)
T = sp.Rational(1, 2) * m * (
    L_dot**2 + (L**2 + rho**2 + 2 * rho * L * sp.sin(psi)) * psi_dot**2 - 2 * rho * sp.cos(psi) * L_dot * psi_dot
)
V = sp.Rational(1, 2) * k * (L - l0) ** 2 + m * g * z

MODEL = Model(
    name="rolling_slip",
    doc=__doc__,
    coordinates=(
        Quantity(L, "leg length, foot centre to mass", "length"),
        Quantity(psi, "leg angle from the horizontal, behind the foot", "rad"),
    ),
    rates=(
        Quantity(L_dot, "rate of L", "length/time"),
        Quantity(psi_dot, "rate of psi", "rad/time"),
    ),
    params=(
        Quantity(m, "point mass", "mass", default=1.0),
        Quantity(g, "gravitational acceleration", "length/time^2", default=1.0),
        Quantity(l0, "leg rest length, foot centre to mass", "length", default=1.0),
        Quantity(k, "leg spring stiffness", "mass/time^2"),
        Quantity(rho, "foot radius (0: the SLIP)", "length", bound="nonnegative", default=0.1),
    ),
    mass=m,
    gravity=g,
    mass_position=(x, z),
    contact_x=contact_x,
    kinetic_energy=T,
    potential_energy=V,
    landing_angle=beta,
    touchdown_coordinates=(l0, beta),
    liftoff_guard=L - l0,
    leg_guards=(
        # the mass reaching the ground is the fall in stance (for L > rho it comes before the
        # mass matrix's determinant m^2 (L + rho sin psi)^2 vanishes)
        Guard(z / l0, "height of the mass above the ground / l0"),
    ),
    label="rolling-foot SLIP",
    length_scale=l0,
    relations=(Relation(l0 - rho, "rho < l0 (the mass outside the foot at rest)"),),
    groups=(
        Group("k_tilde", k * l0 / (m * g), "1", "dimensionless leg stiffness k l0 / (m g)", sets=k),
        Group("rho_over_l0", rho / l0, "1", "foot radius over leg rest length", sets=rho),
    ),
    figure_stiffness="k_tilde",
    figure_stiffness_tex=r"$\tilde k$",
)
