r'''Thrust SLIP: a SLIP whose leg has a viscous damper c beside its spring k and a constant thrust f
along the leg in stance (a model file written outside rslip's zoo, tests/test_forced_model.py)::

              m  (x, z) = (-L cos(psi), L sin(psi))
               \
                \  L: leg length; spring k (rest length l0), damper c and thrust f, in parallel
                 \
             psi  \
      ------------ * ---- ground, foot at the origin

Forces beyond the spring: the Rayleigh dissipation D = c L_dot^2 / 2 and the generalized force
Q = (f, 0) on (L, psi): the thrust pushes the mass away from the foot. The leg force on the
ground is k (l0 - L) - c L_dot + f; lift-off is where it vanishes while the leg lengthens.
With c = f = 0 it is the SLIP.
'''
import sympy as sp

from derive.model import Group, Guard, Model, Quantity

L, psi, L_dot, psi_dot = sp.symbols("L psi L_dot psi_dot")
m, g, l0, k = sp.symbols("m g l0 k", positive=True)
c, f = sp.symbols("c f", nonnegative=True)
beta = sp.Symbol("beta")

MODEL = Model(
    name="thrust_slip",
    doc=__doc__,
    label="thrust SLIP",
    coordinates=(Quantity(L, "leg length, foot to mass", "length"),
                 Quantity(psi, "leg angle from the horizontal, behind the foot", "rad")),
    rates=(Quantity(L_dot, "rate of L", "length/time"), Quantity(psi_dot, "rate of psi", "rad/time")),
    params=(Quantity(m, "point mass", "mass", default=1.0),
            Quantity(g, "gravitational acceleration", "length/time^2", default=1.0),
            Quantity(l0, "leg rest length", "length", default=1.0),
            Quantity(k, "leg spring stiffness", "mass/time^2"),
            Quantity(c, "viscous damping of the leg", "mass/time", default=0.0),
            Quantity(f, "constant leg thrust in stance", "mass length/time^2", default=0.0)),
    mass=m,
    gravity=g,
    mass_position=(-L * sp.cos(psi), L * sp.sin(psi)),
    contact_x=sp.Integer(0),
    kinetic_energy=sp.Rational(1, 2) * m * (L_dot**2 + L**2 * psi_dot**2),
    potential_energy=sp.Rational(1, 2) * k * (L - l0) ** 2 + m * g * L * sp.sin(psi),
    landing_angle=beta,
    touchdown_coordinates=(l0, beta),
    # the leg force on the ground, over k: negative while the leg presses on the ground
    liftoff_guard=(L - l0) + (c * L_dot - f) / k,
    leg_guards=(Guard(L * sp.sin(psi) / l0, "height of the mass above the ground / l0"),),
    length_scale=l0,
    dissipation=c * L_dot**2 / 2,
    forces=(f, sp.Integer(0)),
    groups=(Group("k_tilde", k * l0 / (m * g), "1", "dimensionless leg stiffness k l0 / (m g)", sets=k),
            Group("c_tilde", c * sp.sqrt(l0 / g) / m, "1", "dimensionless leg damping c sqrt(l0/g) / m", sets=c),
            Group("f_tilde", f / (m * g), "1", "dimensionless leg thrust f / (m g)", sets=f)),
    figure_stiffness="k_tilde",
    figure_stiffness_tex=r"$\tilde k$",
)
