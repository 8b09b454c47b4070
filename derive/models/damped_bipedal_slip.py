r'''Damped and torqued bipedal SLIP: the bipedal spring-mass model (derive/models/bipedal_slip.py)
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
'''
import dataclasses

import sympy as sp

from derive.legs import SpringLeg
from derive.model import Group, Quantity
from derive.models import bipedal_slip as base

c, tau_h = sp.symbols("c tau_h", nonnegative=True)
m, g, l0, k, alpha0 = base.m, base.g, base.l0, base.k, base.alpha0
time_unit = sp.sqrt(l0 / g)


def _leg(name: str) -> SpringLeg:
    L, L_dot = sp.symbols(f"L_{name} L_dot_{name}")
    return SpringLeg(name, f"the {name} leg: a linear spring k (l0 - L), a damper c and a hip torque tau_h in stance",
                     length=L, force=k * (l0 - L), rest_length=l0, angle_of_attack=alpha0, rate=L_dot,
                     dissipation=c * L_dot**2 / 2, forces=(sp.Integer(0), tau_h))


MODEL = dataclasses.replace(
    base.MODEL,
    name="damped_bipedal_slip",
    doc=__doc__,
    label="damped bipedal SLIP",
    legs=(_leg("left"), _leg("right")),
    params=base.MODEL.params + (
        Quantity(c, "viscous damping of each leg", "mass/time", default=0.0),
        Quantity(tau_h, "hip torque on each stance leg, turning it forward", "mass length^2/time^2", default=0.0),
    ),
    groups=base.MODEL.groups + (
        Group("c_tilde", c * time_unit / m, "1", "dimensionless leg damping c sqrt(l0/g) / m", sets=c),
        Group("zeta", c / (2 * sp.sqrt(k * m)), "1", "damping ratio c / (2 sqrt(k m)) of a leg"),
        Group("tau_tilde", tau_h / (m * g * l0), "1", "dimensionless hip torque tau_h / (m g l0)", sets=tau_h),
    ),
)
