r'''Sagittal bounding quadruped: a rigid body with pitch inertia on a hind and a front spring leg
(Poulakakis, Papadopoulos & Buehler 2006, Int. J. Robot. Res. 25:669; the slip_quadruped of
Legged_Model_Zoo).

A rigid body of mass m and pitch inertia J about its center of mass; the hips sit a distance d
behind and ahead of it on the body's axis. Each leg is a massless linear spring (rest length
l0, stiffness k) with a point foot that stays put on the ground in its stance::

               hind hip      (x, z), pitch      front hip
                  o===============*===============o      body: m, J; hips at -d and +d
                  |\                               \
          L_hind  | \                               \  L_front: each pushes with k (l0 - L)
                  |  \                               \
      ------------*---*-------------------------------*------- ground
                  foot_hind                        foot_front

pitch is positive nose up. A leg in flight is held at its angle of attack (alpha_hind,
alpha_front, from the ground, foot in front of its hip) and lands when its foot reaches the
ground; it lifts off when its force is back at zero (L = l0). Section: the flight apex
(z_dot = 0 descending) with state (z, pitch, pitch_dot); the system energy fixes x_dot. A
bounding stride (hind stance, flight, front stance, flight) crosses it twice: its map returns
at the second apex.
'''
import sympy as sp

from derive.legs import Body, LeggedModel, Section, SpringLeg
from derive.model import Group, Quantity

x, z, pitch, x_dot, z_dot, pitch_dot = sp.symbols("x z pitch x_dot z_dot pitch_dot")
m, J, g, d, l0, k = sp.symbols("m J g d l0 k", positive=True)
alpha_hind, alpha_front = sp.symbols("alpha_hind alpha_front", positive=True)


def _leg(name: str, offset, alpha) -> SpringLeg:
    L = sp.Symbol(f"L_{name}", positive=True)
    return SpringLeg(name, f"the {name} leg: a linear spring k (l0 - L), hip at {offset} on the body axis",
                     length=L, force=k * (l0 - L), rest_length=l0, angle_of_attack=alpha, hip_offset=offset)


MODEL = LeggedModel(
    name="bounding_quadruped",
    doc=__doc__,
    body=Body(
        coordinates=(Quantity(x, "horizontal position of the center of mass", "length"),
                     Quantity(z, "height of the center of mass", "length"),
                     Quantity(pitch, "pitch of the body, nose up", "rad")),
        rates=(Quantity(x_dot, "horizontal speed", "length/time"),
               Quantity(z_dot, "vertical speed", "length/time"),
               Quantity(pitch_dot, "pitch rate", "rad/time")),
        mass=m, gravity=g, inertia=J),
    legs=(_leg("hind", -d, alpha_hind), _leg("front", d, alpha_front)),
    params=(
        Quantity(m, "body mass", "mass", default=1.0),
        Quantity(g, "gravitational acceleration", "length/time^2", default=1.0),
        Quantity(l0, "leg rest length", "length", default=1.0),
        Quantity(k, "stiffness of each leg spring", "mass/time^2"),
        Quantity(J, "pitch inertia about the center of mass", "mass length^2"),
        Quantity(d, "half the hip distance: center of mass to each hip", "length"),
        Quantity(alpha_hind, "angle of attack of the hind leg, from the ground", "rad"),
        Quantity(alpha_front, "angle of attack of the front leg, from the ground", "rad"),
    ),
    sections=(
        Section("apex", "apex", "flight apex: z_dot = 0 descending, no foot on the ground; a bounding stride "
                "returns at the second apex", coordinates=(z, pitch, pitch_dot), energy_fixes=x_dot, crossings=2),
    ),
    landing_angles=(alpha_hind, alpha_front),
    label="bounding quadruped",
    length_scale=l0,
    groups=(Group("k_tilde", k * l0 / (m * g), "1", "dimensionless leg stiffness k l0 / (m g)", sets=k),
            Group("J_tilde", J / (m * d**2), "1", "dimensionless pitch inertia J / (m d^2)", sets=J)),
    figure_stiffness="k_tilde",
    figure_stiffness_tex=r"$\tilde k$",
)
