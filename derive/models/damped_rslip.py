r'''Damped R-SLIP with a hip torque: the R-SLIP (derive/models/rslip.py) whose torsion spring has a
viscous damper c_t beside it, driven in stance by a hip torque tau_h(t) on the bar.

The mechanism is the R-SLIP's::

                 m      tau_h(t): hip torque on the bar, positive driving the body forward
                  \
                   \ l            theta: angle of the bar from the horizontal
                    \             phi:   angle between the bar and P_T -> C
                     P_T  torsion spring k_t and damper c_t, in parallel
                   /   '.
                  |  C  |   rim radius r, rolls on the ground
                   '.__.'
                 ------*------- ground

Forces beyond the spring: the Rayleigh dissipation D = c_t phi_dot^2 / 2 and the generalized
force Q = (-tau_h(t), 0) on (theta, phi): the body is level, so a hip torque turns the bar's
absolute angle theta, and a torque that drives the body forward turns theta backward
(theta decreases over a forward stance). The torque law is clock-driven from touchdown,
tau_h(t) = tau_0 + tau_1 sin(omega_h t) (t: time since touchdown); tau_1 = 0 is a constant torque.

Lift-off is where the ground force vanishes: for the damped leg, where the spring and damper
torque together, k_t (phi0 - phi) - c_t phi_dot, comes back to zero while the leg extends (before
phi reaches phi0). With c_t = tau_0 = tau_1 = 0 it is the R-SLIP.
'''
import dataclasses

import sympy as sp

from derive.model import Group, Quantity, RobotMap
from derive.models import rslip as base

c_t, tau_0, tau_1, omega_h = sp.symbols("c_t tau_0 tau_1 omega_h", nonnegative=True)
t = sp.Symbol("t")
m, g, r, l, k_t, phi, phi_dot, theta = base.m, base.g, base.r, base.l, base.k_t, base.phi, base.phi_dot, base.theta

tau_h = tau_0 + tau_1 * sp.sin(omega_h * t)
l0 = base.l0
time_unit = sp.sqrt(l0 / g)

robot = base.MODEL.robot
assert robot is not None  # the base model maps a robot

MODEL = dataclasses.replace(
    base.MODEL,
    name="damped_rslip",
    doc=__doc__,
    label="damped R-SLIP",
    params=base.MODEL.params + (
        Quantity(c_t, "viscous damping of the torsion spring", "mass length^2/time/rad", default=0.0),
        Quantity(tau_0, "constant part of the stance hip torque", "mass length^2/time^2", default=0.0),
        Quantity(tau_1, "amplitude of the clock-driven part of the hip torque", "mass length^2/time^2",
                 default=0.0),
        Quantity(omega_h, "clock rate of the hip torque, from touchdown", "rad/time", default=float(sp.pi)),
    ),
    dissipation=c_t * phi_dot**2 / 2,
    forces=(-tau_h, sp.Integer(0)),
    time=t,
    # the spring and damper torque together, over k_t: negative while it presses the foot on the ground
    liftoff_guard=(phi - base.phi0) + c_t / k_t * phi_dot,
    groups=base.MODEL.groups + (
        Group("ct_tilde", c_t / (m * g * l0 * time_unit), "1",
              "dimensionless torsion damping c_t / (m g l0 sqrt(l0/g))", sets=c_t),
        Group("zeta", c_t / (2 * sp.sqrt(k_t * m * l0**2)), "1",
              "damping ratio c_t / (2 sqrt(k_t m l0^2)) of the torsion spring"),
        Group("tau0_tilde", tau_0 / (m * g * l0), "1", "dimensionless constant hip torque tau_0 / (m g l0)",
              sets=tau_0),
        Group("tau1_tilde", tau_1 / (m * g * l0), "1", "dimensionless clock-driven hip torque tau_1 / (m g l0)",
              sets=tau_1),
        Group("omega_tilde", omega_h * time_unit, "1", "dimensionless clock rate omega_h sqrt(l0/g)",
              sets=omega_h),
    ),
    # a robot's quantities give the R-SLIP's parameters; the damper and the torque are set on top
    robot=RobotMap(robot.fields, robot.params + (0, 0, 0, sp.pi * sp.sqrt(
        base.g_R / (2 * base.radius_R)))),
)
