r"""The hexapod as a MuJoCo model, built with ``mujoco.MjSpec`` from the robot and its design.

The model is the template's anchor of section 7 (geometry: :mod:`rslip.hexapod.design`):

* body ``torso``: a box of table 3's size (L × W × H); its mass is the robot's mass less the six
  legs', so the whole robot weighs M = m of the template. Free joint ``root``; the body collides
  with the floor (that is a fall), never with the legs.
* six hips at x = ±0.8 L/2 and 0, y = ±(W/2 + clearance), z = 0. Each hip is a hinge about the
  body's −y axis named as in :data:`rslip.gaitfile.JOINTS`, so its angle is the exported hip
  angle q.
* each leg: a bar ``bar_<tag>`` of length l to a torsion-spring hinge ``spring_<tag>`` (stiffness
  k_t/3, at rest in the natural configuration, so one tripod is the model's spring), then a rigid
  circular arc of radius r through P_T. Its contact geometry (``HexapodSpec.rim``) is one oblate
  spheroid ``rim_<tag>`` whose equator is the rim, with the mass and inertia of the chain of
  capsules it replaces (:func:`arc_inertia`); or the chain of capsules ``arc_<tag>_<i>`` whose
  outer surface lies on the rim. ``visual=True`` adds the capsules to the spheroid as drawn,
  massless geoms that collide with nothing. Arcs collide with the floor only.
* hips are driven by high-gain servos: a position actuator ``pos_<joint>`` (kp) whose target is
  its activation, integrating its control (the commanded rate; MuJoCo's ``intvelocity``, with
  ``actearly``), and a velocity actuator ``vel_<joint>`` (kv) on the commanded rate,
  τ = kp (q_c − q) + kv (q̇_c − q̇); the simulator sets the activation to the command at each
  control sample and the rate to reach the next one (:mod:`rslip.hexapod.simulate`).
* contacts: friction and solref/solimp of :class:`~rslip.hexapod.design.HexapodSpec` on every geom.
* the floor ``floor``: a plane, or a height field ``terrain`` (:class:`rslip.hexapod.terrain.HeightField`).

Tags: FL, ML, RL, FR, MR, RR (:data:`rslip.hexapod.design.LEG_TAGS`).
"""
from __future__ import annotations

import os

import numpy as np

if "MUJOCO_GL" not in os.environ and not os.environ.get("DISPLAY"):
    os.environ["MUJOCO_GL"] = "egl"  # headless rendering; the user's choice wins
import mujoco  # noqa: E402

from rslip.gaitfile import JOINTS, TRIPOD_OF  # noqa: E402
from rslip.hexapod.design import LEG_TAGS, HexapodSpec, arc_points, hip_positions, rim_center  # noqa: E402
from rslip.hexapod.terrain import HeightField  # noqa: E402
from rslip.hexapod.warn import mujoco_warnings_as_errors  # noqa: E402
from rslip.robot import Robot  # noqa: E402

#: collision bits: arcs (2) touch the floor (1); the torso (4) touches the floor; bars nothing
FLOOR_BITS, ARC_BITS, TORSO_BITS = 1, 2, 4
#: the geom group of the spheroid rim when the drawn capsule arc is added (group 3: not drawn)
RIM_GROUP = 3
_COLOURS = {"A": [0.85, 0.35, 0.2, 1.0], "B": [0.2, 0.45, 0.85, 1.0]}


def _friction(spec: HexapodSpec) -> list[float]:
    return [spec.friction, 0.005, 0.0001]


def arc_inertia(robot: Robot, spec: HexapodSpec) -> tuple[float, np.ndarray, np.ndarray, np.ndarray]:
    """The arc's mass [kg], centre of mass [m, (3,)], principal axes (quaternion, (4,)) and
    principal moments [kg m², (3,)] in the arc body's frame: those MuJoCo gives the chain of
    ``arc_segments`` capsules of mass ``arc_mass`` (compiled once here), so the spheroid rim
    carries exactly the capsule arc's inertia."""
    s = mujoco.MjSpec()
    b = s.worldbody.add_body(name="arc")
    b.add_freejoint()
    pts = arc_points(robot, spec)
    seg_mass = spec.arc_mass / (len(pts) - 1)
    for a, c in zip(pts[:-1], pts[1:]):
        b.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, size=[spec.leg_radius, 0, 0],
                   fromto=[a[0], 0, a[1], c[0], 0, c[1]], mass=seg_mass)
    m = s.compile()
    i = m.body("arc").id
    return float(m.body_mass[i]), m.body_ipos[i].copy(), m.body_iquat[i].copy(), m.body_inertia[i].copy()


def _add_leg(torso, joint: str, pos: np.ndarray, robot: Robot, spec: HexapodSpec, pts: np.ndarray,
             inertia, visual: bool) -> None:
    tag = LEG_TAGS[joint]
    leg = torso.add_body(name=f"leg_{tag}", pos=pos)
    leg.add_joint(name=joint, type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, -1, 0], armature=spec.hip_armature)
    leg.add_geom(name=f"bar_{tag}", type=mujoco.mjtGeom.mjGEOM_CAPSULE, size=[0.8 * spec.leg_radius, 0, 0],
                 fromto=[0, 0, 0, -robot.bar, 0, 0], mass=spec.bar_mass, contype=0, conaffinity=0,
                 rgba=[0.3, 0.3, 0.3, 1])
    arc = leg.add_body(name=f"arc_{tag}", pos=[-robot.bar, 0, 0])
    arc.add_joint(name=f"spring_{tag}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, -1, 0],
                  stiffness=robot.k_t / 3, springref=0.0, damping=spec.spring_damping)
    colour = _COLOURS[TRIPOD_OF[joint]]
    if spec.rim == "capsules":
        seg_mass = spec.arc_mass / (len(pts) - 1)
        for i, (a, b) in enumerate(zip(pts[:-1], pts[1:])):
            arc.add_geom(name=f"arc_{tag}_{i}", type=mujoco.mjtGeom.mjGEOM_CAPSULE, size=[spec.leg_radius, 0, 0],
                         fromto=[a[0], 0, a[1], b[0], 0, b[1]], mass=seg_mass, contype=ARC_BITS,
                         conaffinity=FLOOR_BITS, condim=3, friction=_friction(spec), rgba=colour)
        return
    mass, ipos, iquat, moments = inertia
    arc.explicitinertial = True
    arc.mass, arc.ipos, arc.iquat, arc.inertia = mass, ipos, iquat, moments
    cx, cz = rim_center(robot)
    arc.add_geom(name=f"rim_{tag}", type=mujoco.mjtGeom.mjGEOM_ELLIPSOID,
                 size=[robot.radius, spec.leg_radius, robot.radius], pos=[cx, 0, cz], mass=0, contype=ARC_BITS,
                 conaffinity=FLOOR_BITS, condim=3, friction=_friction(spec), rgba=colour,
                 group=RIM_GROUP if visual else 0)
    if visual:  # the arc as drawn: massless capsules that collide with nothing
        for i, (a, b) in enumerate(zip(pts[:-1], pts[1:])):
            arc.add_geom(name=f"arc_{tag}_{i}", type=mujoco.mjtGeom.mjGEOM_CAPSULE, size=[spec.leg_radius, 0, 0],
                         fromto=[a[0], 0, a[1], b[0], 0, b[1]], mass=0, contype=0, conaffinity=0, rgba=colour)


def _add_floor(s: mujoco.MjSpec, spec: HexapodSpec, floor: HeightField | None) -> None:
    """The plane, or the height field: MuJoCo scales its normalised elevations (row 0 at
    y = −half_width) to [0, hi − lo] and the geom sits at the lowest node's height."""
    kw = dict(name="floor", material="grid", contype=FLOOR_BITS, conaffinity=ARC_BITS | TORSO_BITS,
              friction=_friction(spec))
    if floor is None:
        s.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0, 0, 0.05], **kw)
        return
    lo, hi = floor.relief
    ny, nx = floor.heights.shape
    s.add_hfield(name="terrain", nrow=ny, ncol=nx, size=[floor.half_length, floor.half_width, hi - lo, 0.05],
                 userdata=((floor.heights - lo) / (hi - lo)).ravel().tolist())
    s.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_HFIELD, hfieldname="terrain",
                         pos=[floor.x0 + floor.half_length, 0, lo], **kw)


def _add_scene(s: mujoco.MjSpec, spec: HexapodSpec, floor: HeightField | None = None) -> None:
    s.visual.global_.offwidth, s.visual.global_.offheight = 1280, 720
    s.add_texture(name="grid", type=mujoco.mjtTexture.mjTEXTURE_2D, builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
                  width=512, height=512, rgb1=[0.82, 0.84, 0.86], rgb2=[0.62, 0.64, 0.68])
    mat = s.add_material(name="grid", texrepeat=[4, 4], texuniform=True)
    mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "grid"
    s.worldbody.add_light(name="sun", pos=[0, 0, 3], dir=[0, 0, -1], type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL)
    _add_floor(s, spec, floor)


def build_spec(robot: Robot, spec: HexapodSpec = HexapodSpec(), floor: HeightField | None = None, *,
               visual: bool = False) -> mujoco.MjSpec:
    """The hexapod of ``robot`` as an editable ``mujoco.MjSpec`` (names in the module docstring);
    ``floor``: a height field instead of the plane; ``visual``: also the drawn capsule arcs
    (massless, colliding with nothing: the physics is the same, for videos).

    Raises ValueError when the legs outweigh the robot (6 · leg mass ≥ robot mass).
    """
    body_mass = robot.mass - 6 * spec.leg_mass()
    if body_mass <= 0:
        raise ValueError(f"bar_mass + arc_mass must be below mass/6 = {robot.mass / 6:g} kg, got {spec.leg_mass():g}")
    s = mujoco.MjSpec()
    s.modelname = f"rhex_{robot.name}"
    s.compiler.degree = False
    s.option.timestep = spec.timestep
    s.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    s.option.gravity = [0, 0, -robot.g]
    s.default.geom.solref = list(spec.solref)
    s.default.geom.solimp = list(spec.solimp) + [0.5, 2.0]
    _add_scene(s, spec, floor)
    torso = s.worldbody.add_body(name="torso", pos=[0, 0, 0.3])
    torso.add_freejoint(name="root")
    cam = torso.add_camera(name="side", mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM, pos=[0, -1.4, 0.25])
    cam.alt.type = mujoco.mjtOrientation.mjORIENTATION_XYAXES
    cam.alt.xyaxes = [1, 0, 0, 0, 0.2, 1]
    L, W, H = robot.body_length, robot.body_width, robot.body_height
    torso.add_geom(name="torso", type=mujoco.mjtGeom.mjGEOM_BOX, size=[L / 2, W / 2, H / 2], mass=body_mass,
                   contype=TORSO_BITS, conaffinity=FLOOR_BITS, rgba=[0.55, 0.55, 0.5, 1])
    pts = arc_points(robot, spec)
    inertia = arc_inertia(robot, spec) if spec.rim == "spheroid" else None
    for joint, pos in hip_positions(robot, spec).items():
        _add_leg(torso, joint, pos, robot, spec, pts, inertia, visual)
    for j in JOINTS:
        pos = s.add_actuator(name=f"pos_{j}", target=j, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        pos.set_to_intvelocity(kp=spec.kp)   # target = its activation, ramped at the commanded rate
        pos.actlimited = mujoco.mjtLimited.mjLIMITED_FALSE
        pos.actearly = True                  # each step's force uses the target at the step's end
        s.add_actuator(name=f"vel_{j}", target=j, trntype=mujoco.mjtTrn.mjTRN_JOINT).set_to_velocity(kv=spec.kv)
    return s


def build_model(robot: Robot, spec: HexapodSpec = HexapodSpec(), floor: HeightField | None = None, *,
                visual: bool = False) -> mujoco.MjModel:
    """The compiled MuJoCo model of :func:`build_spec` (MuJoCo warnings raised as errors)."""
    with mujoco_warnings_as_errors("building the hexapod"):
        return build_spec(robot, spec, floor, visual=visual).compile()
