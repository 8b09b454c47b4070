r'''SLIP: spring-loaded inverted pendulum with a point foot (Huang et al. 2014, figure 1(b)).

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
'''
import sympy as sp

from derive.equivalent_stiffness import k10_per_kt
from derive.model import Group, Guard, HipMap, Model, Quantity, RobotMap

L, psi = sp.symbols("L psi")
L_dot, psi_dot = sp.symbols("L_dot psi_dot")
m, g, l0, k = sp.symbols("m g l0 k", positive=True)
beta = sp.Symbol("beta")

x = -L * sp.cos(psi)
z = L * sp.sin(psi)

T = sp.Rational(1, 2) * m * (L_dot**2 + L**2 * psi_dot**2)
V = sp.Rational(1, 2) * k * (L - l0) ** 2 + m * g * L * sp.sin(psi)

# a physical robot with R-SLIP legs (table 3): the SLIP template has the leg's rest length
# 2 r and the R-SLIP's equivalent stiffness k10% (section 4.3)
mass_R, radius_R, bar_R, kt_R, g_R = sp.symbols("mass radius bar k_t g", positive=True)
phi0_R = sp.acos(bar_R / (2 * radius_R))  # the robot leg's natural spring angle
beta_anchor = 2 * beta - sp.pi / 2  # the R-SLIP landing angle of equal touchdown geometry (section 4.2)

MODEL = Model(
    name="slip",
    doc=__doc__,
    coordinates=(
        Quantity(L, "leg length, foot to mass", "length"),
        Quantity(psi, "leg angle from the horizontal, behind the foot", "rad"),
    ),
    rates=(
        Quantity(L_dot, "rate of L", "length/time"),
        Quantity(psi_dot, "rate of psi", "rad/time"),
    ),
    params=(
        Quantity(m, "point mass", "mass", default=1.0),
        Quantity(g, "gravitational acceleration", "length/time^2", default=1.0),
        Quantity(l0, "leg rest length", "length", default=1.0),
        Quantity(k, "leg spring stiffness", "mass/time^2"),
    ),
    mass=m,
    gravity=g,
    mass_position=(x, z),
    contact_x=sp.Integer(0),
    kinetic_energy=T,
    potential_energy=V,
    landing_angle=beta,
    touchdown_coordinates=(l0, beta),
    liftoff_guard=L - l0,
    leg_guards=(
        # the mass reaching the ground is the fall in stance
        Guard(L * sp.sin(psi) / l0, "height of the mass above the ground / l0"),
    ),
    label="SLIP",
    length_scale=l0,
    groups=(Group("k_tilde", k * l0 / (m * g), "1", "dimensionless leg stiffness k l0 / (m g)", sets=k),),
    figure_stiffness="k_tilde",
    figure_stiffness_tex=r"$\tilde k$",
    # the hip follows the SLIP leg angle one to one from the anchor's touchdown angle
    hip=HipMap(sp.pi - phi0_R - beta_anchor - (psi - beta), beta_anchor,
               "q = pi - phi0 - beta_R - (psi - beta_SLIP), qdot = -psi_dot: the hip follows the SLIP leg angle psi "
               "one to one from the touchdown angle of equal touchdown geometry (beta_SLIP = pi/4 + beta_R/2, "
               "section 4.2)"),
    robot=RobotMap(
        fields=(
            Quantity(mass_R, "body mass", "kg"),
            Quantity(radius_R, "leg rim radius", "m"),
            Quantity(bar_R, "bar length, hip to spring point", "m"),
            Quantity(kt_R, "torsion stiffness of one tripod (three legs)", "N m/rad"),
            Quantity(g_R, "gravitational acceleration", "m/s^2"),
        ),
        params=(mass_R, g_R, 2 * radius_R, kt_R * k10_per_kt(bar_R, radius_R)),
    ),
)
