r'''Clock-torqued damped bipedal SLIP (a test model outside the zoo): the damped bipedal SLIP
(derive/models/damped_bipedal_slip.py) whose hip torque is driven by each leg's clock, the time t
since its own touchdown: tau(t) = tau_0 + tau_1 sin(omega t), omega = pi / T_s for a stance of
about T_s. Each leg's clock t_left, t_right is in the hybrid state (reset at its touchdown) and
the VLO of each leg carries its own. With tau_1 = 0 it is the damped bipedal SLIP at
tau_h = tau_0.
'''
import dataclasses

import sympy as sp

from derive.legs import SpringLeg
from derive.model import Quantity
from derive.models import damped_bipedal_slip as base

c = base.c
tau_0, tau_1, omega = sp.symbols("tau_0 tau_1 omega", nonnegative=True)
k, l0, alpha0 = base.k, base.l0, base.alpha0


def _leg(name: str) -> SpringLeg:
    L, L_dot, t = sp.symbols(f"L_{name} L_dot_{name} time_{name}")
    return SpringLeg(name, f"the {name} leg: spring, damper and a clock-driven hip torque", length=L,
                     force=k * (l0 - L), rest_length=l0, angle_of_attack=alpha0, rate=L_dot,
                     dissipation=c * L_dot**2 / 2, forces=(sp.Integer(0), tau_0 + tau_1 * sp.sin(omega * t)), time=t)


MODEL = dataclasses.replace(
    base.MODEL,
    name="clock_biped",
    doc=__doc__,
    label="clock-torqued bipedal SLIP",
    legs=(_leg("left"), _leg("right")),
    params=base.base.MODEL.params + (
        Quantity(c, "viscous damping of each leg", "mass/time", default=0.0),
        Quantity(tau_0, "constant part of each stance leg's hip torque", "mass length^2/time^2", default=0.0),
        Quantity(tau_1, "clock-driven part of the hip torque", "mass length^2/time^2", default=0.0),
        Quantity(omega, "clock rate of the hip torque, from each leg's touchdown", "rad/time", default=3.0),
    ),
    groups=base.base.MODEL.groups,
)
