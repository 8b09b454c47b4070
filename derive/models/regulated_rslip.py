r'''Energy-regulated R-SLIP: the damped R-SLIP with a hip torque (derive/models/damped_rslip.py) whose hip
also regulates the stance's mechanical energy towards a reference.

The mechanism is the R-SLIP's::

                 m      tau_h: hip torque on the bar, positive driving the body forward
                  \
                   \ l            theta: angle of the bar from the horizontal
                    \             phi:   angle between the bar and P_T -> C
                     P_T  torsion spring k_t and damper c_t, in parallel
                   /   '.
                  |  C  |   rim radius r, rolls on the ground
                   '.__.'
                 ------*------- ground

The hip torque is the damped R-SLIP's clock-driven torque plus an energy regulator that acts
through the loaded leg,

    tau_h = tau_0 + tau_1 sin(omega_h t) - kappa (E_ref - E) theta_dot lambda,
    lambda = k_t (phi0 - phi) / (m g l0)

(E: the mechanical energy, kinetic + gravity + spring, gravity from the ground; t: time since
touchdown; lambda: the spring's torque over m g l0, the leg's load, zero at touchdown). The
regulator's power kappa (E_ref - E) theta_dot^2 lambda fills the stance up to E_ref when it has
less and drains it when it has more, at a rate set by kappa: a stance that lands faster or slower
than the reference's speed is pulled towards the reference stance. This is what the simulated
hexapod's position-servoed hips do: they play stances planned at the gait's energy, whatever the
touchdown speed (docs/control.md, "A template identified from the robot"). The load factor lambda
is what a hip can push on the ground through a compliant leg: without it (the first law) the
regulator's torque at the unloaded touchdown makes the ground pull on the rim, and every touchdown
below E_ref fails (``ground_pull``; the hexapod's identified map refused every touchdown slower
than its gait's, docs/control.md, "The regulator through the loaded leg").
Forces beyond the spring: the Rayleigh dissipation D = c_t phi_dot^2 / 2 and the generalized force
Q = (-tau_h, 0) on (theta, phi).

Lift-off is where the ground force vanishes, as for the damped R-SLIP. With kappa = 0 it is the damped
R-SLIP; with kappa = c_t = tau_0 = tau_1 = 0 it is the R-SLIP.
'''
import dataclasses

import sympy as sp

from derive.model import Group, Quantity, RobotMap
from derive.models import damped_rslip as base

kappa = sp.Symbol("kappa", nonnegative=True)
E_ref = sp.Symbol("E_ref", positive=True)
rs = base.base
m, g, theta_dot, l0, time_unit = rs.m, rs.g, rs.theta_dot, base.l0, base.time_unit

energy = rs.T + rs.V
load = rs.k_t * (rs.phi0 - rs.phi) / (m * g * l0)   # the leg's load: the spring's torque over m g l0
tau_h = base.tau_h - kappa * (E_ref - energy) * theta_dot * load

robot = base.MODEL.robot
assert robot is not None  # the base model maps a robot

MODEL = dataclasses.replace(
    base.MODEL,
    name="regulated_rslip",
    doc=__doc__,
    label="energy-regulated R-SLIP",
    params=base.MODEL.params + (
        Quantity(kappa, "gain of the hip's energy regulator", "time/rad", default=0.0),
        Quantity(E_ref, "the energy regulator's reference energy", "mass length^2/time^2", default=1.6),
    ),
    forces=(-tau_h, sp.Integer(0)),
    groups=base.MODEL.groups + (
        Group("kappa_tilde", kappa / time_unit, "1", "dimensionless regulator gain kappa / sqrt(l0/g)",
              sets=kappa),
        Group("E_ref_tilde", E_ref / (m * g * l0), "1", "dimensionless reference energy E_ref / (m g l0)",
              sets=E_ref),
    ),
    # the reference energy defaults to about the robot's 1.5 m/s gait's (1.6 m g l0; off with kappa = 0)
    robot=RobotMap(robot.fields, robot.params + (0, sp.Rational(8, 5) * rs.mass_R * rs.g_R * 2 * rs.radius_R)),
)
