r'''Clock-torqued SLIP: the SLIP (derive/models/slip.py) with a viscous leg damper c and a hip torque
from a PD law that tracks a clock (after Seipel & Holmes' clock-torqued spring-loaded leg)::

              m      tau(t) = k_p (psi_c(t) - psi) + k_d (omega_c - psi_dot)
               \     psi_c(t) = psi_c0 + omega_c t: the clock, restarted at each touchdown
                \  L: leg spring k and damper c, in parallel
                 \
             psi  \
      ------------ * ---- ground, foot at the origin

Forces beyond the spring: the Rayleigh dissipation D = c L_dot^2 / 2 and the generalized force
Q = (0, tau(t)) on (L, psi); tau > 0 turns the leg forward (psi grows over a forward stance).
Lift-off is where the leg force of the spring and damper together, k (l0 - L) - c L_dot, comes
back to zero while the leg lengthens (before L reaches l0). With c = k_p = k_d = 0 it is the SLIP.
'''
import dataclasses

import sympy as sp

from derive.model import Group, Quantity, RobotMap
from derive.models import slip as base

c, k_p, k_d, omega_c = sp.symbols("c k_p k_d omega_c", nonnegative=True)
psi_c0 = sp.Symbol("psi_c0")
t = sp.Symbol("t")
m, g, l0, k, L, psi, L_dot, psi_dot = base.m, base.g, base.l0, base.k, base.L, base.psi, base.L_dot, base.psi_dot

tau = k_p * (psi_c0 + omega_c * t - psi) + k_d * (omega_c - psi_dot)
time_unit = sp.sqrt(l0 / g)

robot = base.MODEL.robot
assert robot is not None  # the base model maps a robot

MODEL = dataclasses.replace(
    base.MODEL,
    name="clock_slip",
    doc=__doc__,
    label="clock-torqued SLIP",
    params=base.MODEL.params + (
        Quantity(c, "viscous damping of the leg spring", "mass/time", default=0.0),
        Quantity(k_p, "proportional gain of the hip torque", "mass length^2/time^2/rad", default=0.0),
        Quantity(k_d, "derivative gain of the hip torque", "mass length^2/time/rad", default=0.0),
        Quantity(omega_c, "clock rate: the leg angle's reference speed", "rad/time", default=1.0),
        Quantity(psi_c0, "the clock's leg angle at touchdown", "rad", default=float(sp.pi / 4)),
    ),
    dissipation=c * L_dot**2 / 2,
    forces=(sp.Integer(0), tau),
    time=t,
    # the leg force of the spring and damper together, over k: negative while it presses the foot down
    liftoff_guard=(L - l0) + c / k * L_dot,
    groups=base.MODEL.groups + (
        Group("c_tilde", c * time_unit / m, "1", "dimensionless leg damping c sqrt(l0/g) / m", sets=c),
        Group("zeta", c / (2 * sp.sqrt(k * m)), "1", "damping ratio c / (2 sqrt(k m)) of the leg"),
        Group("kp_tilde", k_p / (m * g * l0), "1", "dimensionless proportional gain k_p / (m g l0)", sets=k_p),
        Group("kd_tilde", k_d / (m * g * l0 * time_unit), "1",
              "dimensionless derivative gain k_d / (m g l0 sqrt(l0/g))", sets=k_d),
        Group("omega_tilde", omega_c * time_unit, "1", "dimensionless clock rate omega_c sqrt(l0/g)",
              sets=omega_c),
    ),
    robot=RobotMap(robot.fields, robot.params + (
        0, 0, 0, sp.sqrt(base.g_R / (2 * base.radius_R)), sp.pi / 4)),
)
