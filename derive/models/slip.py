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

from derive.model import Guard, Model, Quantity

L, psi = sp.symbols("L psi")
L_dot, psi_dot = sp.symbols("L_dot psi_dot")
m, g, l0, k = sp.symbols("m g l0 k", positive=True)
beta = sp.Symbol("beta")

x = -L * sp.cos(psi)
z = L * sp.sin(psi)

T = sp.Rational(1, 2) * m * (L_dot**2 + L**2 * psi_dot**2)
V = sp.Rational(1, 2) * k * (L - l0) ** 2 + m * g * L * sp.sin(psi)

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
        Quantity(m, "point mass", "mass"),
        Quantity(g, "gravitational acceleration", "length/time^2"),
        Quantity(l0, "leg rest length", "length"),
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
)
