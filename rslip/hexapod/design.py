r"""The simulated hexapod's design: modelling choices and the leg and body geometry (no MuJoCo).

The robot's own numbers come from :class:`rslip.robot.Robot` (table 3); :class:`HexapodSpec`
holds what table 3 does not say. Each leg is the anchor leg of section 7, shaped like the R-SLIP:
a bar of length l (``robot.bar``) from the hip H to a torsion-spring point P_T, then a rigid
circular arc of radius r (``robot.radius``) attached at P_T, its spring at rest when the rim
passes through the hip (the natural configuration, cos φ0 = l/(2r))::

         ──── body (level) ────────  H (hip)            q: angle of the bar P_T → H from the
                                   ╱                       body's forward axis +x, positive
                                  ╱ l                      counter-clockwise in a side view
                                 ╱  q                      with x to the right and z up
                          P_T ──┘-------  +x               (right-handed about body −y)
                         ╱  '.
                        |  C  |   arc of radius r
                         '.__.'

Frames: body x forward, y left, z up, origin at the body's center (the template's mass is the
hip height). Lengths in m, angles in rad unless a name says ``_deg``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rslip.gaitfile import JOINTS
from rslip.model import generated_module
from rslip.params import positive
from rslip.robot import Robot

#: the R-SLIP leg's geometry and statics, derived in derive/rslip_leg.py
_LEG = generated_module("rslip_leg")

#: short leg tags used in MuJoCo names, by joint
LEG_TAGS = {"hip_front_left": "FL", "hip_middle_left": "ML", "hip_rear_left": "RL",
            "hip_front_right": "FR", "hip_middle_right": "MR", "hip_rear_right": "RR"}


@dataclass(frozen=True)
class HexapodSpec:
    """Modelling choices of the simulated robot (SI).

    Attributes:
        hip_clearance: lateral gap between the body side and the leg plane, m.
        hip_x_fraction: front/rear hips at ±fraction·L/2.
        bar_mass, arc_mass: mass of one leg's bar and arc, kg (the body gets M − 6 (bar + arc)).
        arc_deg: the arc's span (start, end) around the rim counter-clockwise from P_T, deg
            (the model's stance contact runs from 73° to 151° past P_T at 1.5 m/s).
        arc_segments: capsules in one drawn arc (and in the capsule rim).
        rim: the arc's contact geometry: ``"spheroid"`` (default), one oblate spheroid per leg
            whose equator is the rim (radius r, half-thickness ``leg_radius``), carrying the
            capsule arc's mass and inertia; or ``"capsules"``, the chain of ``arc_segments``
            capsules (the model before issue 17: 80 geoms per leg, 6× the collision work). The
            spheroid is a whole circle: it would touch the floor past the arc's ends only with
            the hip below about 0.08 m (the run reports ``off_arc_contacts``).
        leg_radius: capsule radius of the arc (its outer surface is on the rim) and the bar, m.
        spring_damping: damping of the leg's torsion spring hinge, N m s/rad.
        hip_armature: reflected rotor inertia at each hip, kg m².
        kp, kv: hip servo gains, N m/rad and N m s/rad.
        friction: sliding friction of arcs on the floor.
        solref: contact time constant [s] and damping ratio (MuJoCo solref), set on every geom:
            MuJoCo mixes the two geoms' solref, so setting it on the floor only left the arcs'
            default 0.02 s in the mix (measured at 1.5 m/s: ≈ 1 mm sink under load, the flight
            share cut from 0.21 to 0.15 and the speed by 6%).
        solimp: contact impedance (MuJoCo solimp: d at zero and at full width, width in m).
        timestep: physics step, s: 1/3 ms, three per control period (measured on the 20 s flat run
            at 1.5 m/s, spheroid rim: speed 1.4523, 1.4517, 1.4501, 1.4472 m/s and flight share
            0.2094, 0.2086, 0.2005, 0.1953 at 0.1, 0.2, 1/3 and 0.5 ms; docs/control.md).
        control_period: the hip command's sample period, s, a whole number of physics steps:
            the servo targets ramp linearly between samples inside MuJoCo (a first-order hold
            at 1 kHz by default; docs/control.md, "A hexapod faster than real time").
    """

    hip_clearance: float = 0.02
    hip_x_fraction: float = 0.8
    bar_mass: float = 0.01
    arc_mass: float = 0.03
    arc_deg: tuple[float, float] = (0.0, 200.0)
    arc_segments: int = 80
    rim: str = "spheroid"
    leg_radius: float = 0.006
    spring_damping: float = 0.005
    hip_armature: float = 0.002
    kp: float = 2000.0
    kv: float = 4.0
    friction: float = 1.0
    solref: tuple[float, float] = (0.001, 1.0)
    solimp: tuple[float, float, float] = (0.9, 0.95, 0.001)
    timestep: float = 1 / 3000
    control_period: float = 1e-3

    def __post_init__(self):
        for f in ("hip_clearance", "hip_x_fraction", "bar_mass", "arc_mass", "leg_radius", "hip_armature",
                  "kp", "friction", "timestep", "control_period"):
            positive(f, getattr(self, f))
        for f in ("spring_damping", "kv"):
            v = getattr(self, f)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0):
                raise ValueError(f"{f} must be a non-negative finite number, got {v!r}")
        if int(self.arc_segments) != self.arc_segments or not 2 <= self.arc_segments <= 1000:
            raise ValueError(f"arc_segments must be a whole number in [2, 1000], got {self.arc_segments!r}")
        if self.rim not in ("spheroid", "capsules"):
            raise ValueError(f"rim must be 'spheroid' or 'capsules', got {self.rim!r}")
        a0, a1 = self.arc_deg
        if not a0 < a1 <= a0 + 360:
            raise ValueError(f"arc_deg must be (start, end) with start < end ≤ start + 360, got {self.arc_deg!r}")

        k = self.control_period / self.timestep
        if abs(k - round(k)) > 1e-9 * k or round(k) < 1:
            raise ValueError(f"control_period must be a whole number of timesteps ({self.timestep:g} s), got "
                             f"{self.control_period!r}")

    def control_steps(self) -> int:
        """Physics steps per control period."""
        return int(round(self.control_period / self.timestep))

    def leg_mass(self) -> float:
        """One leg's mass (bar and arc), kg."""
        return self.bar_mass + self.arc_mass


def _leg(fn: str, *args) -> float:
    return float(np.asarray(getattr(_LEG, fn)(*args), dtype=float).ravel()[0])


def natural_angle(robot: Robot) -> float:
    """φ0 of the robot's leg, rad: the angle at P_T between the bar and the line to the rim
    center when the spring is at rest and the rim passes through the hip, cos φ0 = l/(2r)
    (generated/rslip_leg.py)."""
    return _leg("natural_angle", robot.bar, robot.radius)


def rim_center(robot: Robot) -> np.ndarray:
    """The rim center seen from P_T with the spring at rest, in the leg frame (x along the bar
    P_T → hip, z up at zero hip angle), m, shape (2,) as (x, z)."""
    phi0 = natural_angle(robot)
    return np.array([robot.radius * math.cos(phi0), -robot.radius * math.sin(phi0)])


def hip_positions(robot: Robot, spec: HexapodSpec = HexapodSpec()) -> dict[str, np.ndarray]:
    """Hip positions in the body frame by joint name, m, each shape (3,)."""
    xf = spec.hip_x_fraction * robot.body_length / 2
    y = robot.body_width / 2 + spec.hip_clearance
    xs = {"front": xf, "middle": 0.0, "rear": -xf}
    return {j: np.array([xs[j.split("_")[1]], y if j.endswith("left") else -y, 0.0]) for j in JOINTS}


def footprint(robot: Robot, spec: HexapodSpec = HexapodSpec()) -> np.ndarray:
    """The corners of a rectangle in the body frame that holds the robot's plan view (the body and
    every leg at any hip angle: a leg lies within the rim's diameter 2r of its hip, plus the
    capsule radius), m, shape (4, 2) as (x, y)."""
    hx = max(robot.body_length / 2, spec.hip_x_fraction * robot.body_length / 2 + 2 * robot.radius + spec.leg_radius)
    hy = max(robot.body_width / 2, robot.body_width / 2 + spec.hip_clearance + spec.leg_radius)
    return np.array([[hx, hy], [hx, -hy], [-hx, -hy], [-hx, hy]])


def arc_points(robot: Robot, spec: HexapodSpec = HexapodSpec()) -> np.ndarray:
    """Capsule end points of one arc in the leg frame at P_T (see :func:`rim_center`), m,
    shape (arc_segments + 1, 2) as (x, z). They lie on the circle of radius r − leg_radius about
    the rim center, so the capsules' outer surface is on the rim; angle 0 is P_T."""
    cx, cz = rim_center(robot)
    a = np.radians(np.linspace(*spec.arc_deg, int(spec.arc_segments) + 1))
    gamma = math.pi - natural_angle(robot) + a  # direction from the center; a = 0 is P_T
    rho = robot.radius - spec.leg_radius
    return np.column_stack([cx + rho * np.cos(gamma), cz + rho * np.sin(gamma)])


def touching_height(robot: Robot, q: float) -> float:
    """Hip height [m] at which an undeformed leg at hip angle q [rad] (body level) just touches a
    flat floor: the hip lies on the rim at β = π − φ0 − q above the horizontal behind the rim
    center, so it is r (1 + sin β) above the floor (the lowest rim point; generated/rslip_leg.py)."""
    return _leg("touching_height", q, robot.bar, robot.radius)
