r'''Bipedal spring-mass model (Geyer, Seyfarth & Blickhan 2006, Proc. R. Soc. B 273:2861).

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
'''
import sympy as sp

from derive.legs import Body, LeggedModel, Section, SpringLeg
from derive.model import Group, Quantity

x, z, x_dot, z_dot = sp.symbols("x z x_dot z_dot")
m, g, l0, k = sp.symbols("m g l0 k", positive=True)
alpha0 = sp.Symbol("alpha0", positive=True)


def _leg(name: str) -> SpringLeg:
    L = sp.Symbol(f"L_{name}", positive=True)
    return SpringLeg(name, f"the {name} leg: a linear spring k (l0 - L)", length=L, force=k * (l0 - L),
                     rest_length=l0, angle_of_attack=alpha0)


MODEL = LeggedModel(
    name="bipedal_slip",
    doc=__doc__,
    body=Body(
        coordinates=(Quantity(x, "horizontal position of the mass", "length"),
                     Quantity(z, "height of the mass above the ground", "length")),
        rates=(Quantity(x_dot, "horizontal speed", "length/time"),
               Quantity(z_dot, "vertical speed", "length/time")),
        mass=m, gravity=g),
    legs=(_leg("left"), _leg("right")),
    params=(
        Quantity(m, "point mass", "mass", default=1.0),
        Quantity(g, "gravitational acceleration", "length/time^2", default=1.0),
        Quantity(l0, "leg rest length", "length", default=1.0),
        Quantity(k, "stiffness of each leg spring", "mass/time^2"),
        Quantity(alpha0, "angle of attack of the swing leg, from the ground (rslip's landing angle beta)", "rad"),
    ),
    sections=(
        Section("vlo", "vlo", "vertical leg orientation: the mass above the stance foot in single support",
                coordinates=(z, z_dot), energy_fixes=x_dot),
        Section("apex", "apex", "flight apex: z_dot = 0 descending, no foot on the ground",
                coordinates=(z,), energy_fixes=x_dot),
    ),
    landing_angles=(alpha0,),
    label="bipedal SLIP",
    length_scale=l0,
    groups=(Group("k_tilde", k * l0 / (m * g), "1", "dimensionless leg stiffness k l0 / (m g)", sets=k),),
    figure_stiffness="k_tilde",
    figure_stiffness_tex=r"$\tilde k$",
)
