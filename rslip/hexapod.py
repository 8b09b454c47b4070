r"""An RHex-style hexapod in MuJoCo, built from the robot parameters, run open-loop on a gait CSV.

The model (:func:`build_mjcf`) is the template's anchor of section 7:

* body: a box of table 3's size (L × W × H); its mass is the robot's mass less the six legs', so
  the whole robot weighs M = m of the R-SLIP. Free joint; the body collides with the floor
  (that is a fall), never with the legs.
* six hips at x = ±0.8 L/2 and 0, y = ±(W/2 + clearance), z = 0 (the body's center height: the
  template's mass is the hip). Each hip is a hinge about the body's −y axis, so its angle is the
  exported hip angle q (see :mod:`rslip.export`): q = θ of the R-SLIP with the body level.
* each leg is an R-SLIP leg: a bar of length l from the hip to a torsion-spring hinge P_T
  (stiffness k_t/3, at rest in the natural configuration cos φ0 = l/(2r), so one tripod is the
  model's spring), then a rigid circular arc of radius r through P_T, centered where the
  model's rim is, built as a chain of capsules whose outer surface lies on the rim. The arc
  spans ``arc_deg`` measured counter-clockwise (side view, x right, z up) around the rim from
  P_T (the model's stance contact runs from 73° to 151° past P_T at 1.5 m/s). Leg mass small.
  Arcs collide with the floor only (contype/conaffinity: not with each other nor the body).
* hips are driven by high-gain servos: a position actuator (kp) on the commanded angle and a
  velocity actuator (kv) on the commanded rate, i.e. τ = kp (q_c − q) + kv (q̇_c − q̇). The
  command is the CSV, played open-loop (cubic Hermite between samples from its angles and
  rates); past the file's end it repeats with period 2T and a −2π step per cycle.
* contacts: friction 1, solref (0.001 s, 1) on every geom. MuJoCo mixes the two geoms' solref,
  so setting it on the floor only left the arcs' default 0.02 s in the mix: measured at 1.5 m/s,
  that softer contact (≈ 1 mm sink under load) cut the flight share from 0.21 to 0.15 and the
  speed by 6%. A 0.1 ms step or twice the capsules changes the summary by < 0.01.

:func:`simulate` starts in the exported initial state (first touchdown of tripod A: hip height,
touchdown velocity, level body; raised, and reported as ``initial_height_raised``, if a swing
leg of tripod B would start below the floor) and reports the body path, speed, pitch and roll, foot contacts,
the ground force and the flight phases. Units: SI (s, m, kg, N, rad; summaries in degrees where
the key says ``_deg``). Pitch is positive nose-up, roll positive right side down (rotation about
+x, the forward axis).
"""
from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

if "MUJOCO_GL" not in os.environ and not os.environ.get("DISPLAY"):
    os.environ["MUJOCO_GL"] = "egl"  # headless rendering; the user's choice wins
import mujoco  # noqa: E402

from rslip import params as P  # noqa: E402
from rslip.export import JOINTS, TRIPOD_OF, read_gait  # noqa: E402

_LEG_TAGS = {"hip_front_left": "FL", "hip_middle_left": "ML", "hip_rear_left": "RL",
             "hip_front_right": "FR", "hip_middle_right": "MR", "hip_rear_right": "RR"}


@dataclass(frozen=True)
class HexapodSpec:
    """Modelling choices of the simulated robot (SI). The robot's own numbers come from
    :class:`rslip.params.Robot`; these are what table 3 does not say.

    Attributes:
        hip_clearance: lateral gap between the body side and the leg plane, m.
        hip_x_fraction: front/rear hips at ±fraction·L/2.
        bar_mass, arc_mass: mass of one leg's bar and arc, kg (the body gets M − 6 (bar + arc)).
        arc_deg: the arc's span (start, end) around the rim counter-clockwise from P_T, deg.
        arc_segments: capsules in one arc.
        leg_radius: capsule radius of the arc (its outer surface is on the rim) and the bar, m.
        spring_damping: damping of the leg's torsion spring hinge, N m s/rad.
        hip_armature: reflected rotor inertia at each hip, kg m².
        kp, kv: hip servo gains, N m/rad and N m s/rad.
        friction: sliding friction of arcs on the floor.
        solref: contact time constant and damping ratio (MuJoCo solref), set on every geom.
        solimp: contact impedance (MuJoCo solimp: d at zero and at full width, width in m).
        timestep: physics step, s.
    """

    hip_clearance: float = 0.02
    hip_x_fraction: float = 0.8
    bar_mass: float = 0.01
    arc_mass: float = 0.03
    arc_deg: tuple[float, float] = (0.0, 200.0)
    arc_segments: int = 80
    leg_radius: float = 0.006
    spring_damping: float = 0.005
    hip_armature: float = 0.002
    kp: float = 2000.0
    kv: float = 4.0
    friction: float = 1.0
    solref: tuple[float, float] = (0.001, 1.0)
    solimp: tuple[float, float, float] = (0.9, 0.95, 0.001)
    timestep: float = 2e-4

    def __post_init__(self):
        for f in ("hip_clearance", "hip_x_fraction", "bar_mass", "arc_mass", "leg_radius", "hip_armature",
                  "kp", "friction", "timestep"):
            P._positive(f, getattr(self, f))
        for f in ("spring_damping", "kv"):
            if not getattr(self, f) >= 0:
                raise ValueError(f"{f} must be non-negative, got {getattr(self, f)!r}")
        if int(self.arc_segments) != self.arc_segments or self.arc_segments < 2:
            raise ValueError(f"arc_segments must be a whole number ≥ 2, got {self.arc_segments!r}")
        a0, a1 = self.arc_deg
        if not a0 < a1 <= a0 + 360:
            raise ValueError(f"arc_deg must be (start, end) with start < end ≤ start + 360, got {self.arc_deg!r}")


def _f(x) -> str:
    return " ".join(f"{float(v):.9g}" for v in np.atleast_1d(x))


def hip_positions(robot: P.Robot, spec: HexapodSpec = HexapodSpec()) -> dict:
    """Hip positions in the body frame (x forward, y left, z up; origin at the body center), m."""
    xf = spec.hip_x_fraction * robot.body_length / 2
    y = robot.body_width / 2 + spec.hip_clearance
    xs = {"front": xf, "middle": 0.0, "rear": -xf}
    return {j: np.array([xs[j.split("_")[1]], y if j.endswith("left") else -y, 0.0]) for j in JOINTS}


def arc_points(robot: P.Robot, spec: HexapodSpec = HexapodSpec()) -> np.ndarray:
    """Capsule end points of one arc in the arc body's frame (origin P_T, x along the bar
    P_T → hip at zero hip angle, z up), shape (segments + 1, 2) as (x, z); they lie on the
    circle of radius r − leg_radius about the rim center, so the capsules' outer surface is on the rim."""
    p = robot.rslip()
    cx, cz = p.r * math.cos(p.phi0), -p.r * math.sin(p.phi0)  # rim center from P_T, spring at rest
    a = np.radians(np.linspace(*spec.arc_deg, int(spec.arc_segments) + 1))
    gamma = math.pi - p.phi0 + a  # direction from the center; a = 0 is P_T
    rho = p.r - spec.leg_radius
    return np.column_stack([cx + rho * np.cos(gamma), cz + rho * np.sin(gamma)])


def build_mjcf(robot: P.Robot | str = "rhex2014", spec: HexapodSpec = HexapodSpec()) -> str:
    """The MJCF (XML string) of the hexapod for ``robot`` (see the module docstring).

    Names: body ``torso`` (free joint ``root``), hip joints as in :data:`rslip.export.JOINTS`,
    spring joints ``spring_<tag>``, arc geoms ``arc_<tag>_<i>``, actuators ``pos_<joint>`` and
    ``vel_<joint>`` (tags FL, ML, RL, FR, MR, RR).
    """
    if isinstance(robot, str):
        robot = P.robot(robot)
    p = robot.rslip()
    leg_mass = spec.bar_mass + spec.arc_mass
    body_mass = robot.mass - 6 * leg_mass
    if body_mass <= 0:
        raise ValueError(f"bar_mass + arc_mass must be below mass/6 = {robot.mass / 6:g} kg, got {leg_mass:g}")
    pts = arc_points(robot, spec)
    seg_mass = spec.arc_mass / (len(pts) - 1)
    L, W, H = robot.body_length, robot.body_width, robot.body_height
    k_leg = robot.k_t / 3
    rho = spec.leg_radius
    fr = spec.friction
    legs = []
    for j, pos in hip_positions(robot, spec).items():
        tag = _LEG_TAGS[j]
        rgba = "0.85 0.35 0.2 1" if TRIPOD_OF[j] == "A" else "0.2 0.45 0.85 1"
        caps = "\n".join(
            f'            <geom name="arc_{tag}_{i}" type="capsule" size="{rho:.9g}" '
            f'fromto="{_f([a[0], 0, a[1]])} {_f([b[0], 0, b[1]])}" mass="{seg_mass:.9g}" '
            f'contype="2" conaffinity="1" condim="3" friction="{fr:.9g} 0.005 0.0001" rgba="{rgba}"/>'
            for i, (a, b) in enumerate(zip(pts[:-1], pts[1:])))
        legs.append(f"""
      <body name="leg_{tag}" pos="{_f(pos)}">
        <joint name="{j}" type="hinge" axis="0 -1 0" armature="{spec.hip_armature:.9g}"/>
        <geom name="bar_{tag}" type="capsule" size="{rho * 0.8:.9g}" fromto="0 0 0 {-p.l:.9g} 0 0"
              mass="{spec.bar_mass:.9g}" contype="0" conaffinity="0" rgba="0.3 0.3 0.3 1"/>
        <body name="arc_{tag}" pos="{-p.l:.9g} 0 0">
          <joint name="spring_{tag}" type="hinge" axis="0 -1 0" stiffness="{k_leg:.9g}" springref="0"
                 damping="{spec.spring_damping:.9g}"/>
{caps}
        </body>
      </body>""")
    acts = "\n".join(f'    <position name="pos_{j}" joint="{j}" kp="{spec.kp:.9g}"/>\n'
                     f'    <velocity name="vel_{j}" joint="{j}" kv="{spec.kv:.9g}"/>' for j in JOINTS)
    return f"""<mujoco model="rhex_rslip_{robot.name}">
  <compiler angle="radian"/>
  <default>
    <geom solref="{_f(spec.solref)}" solimp="{_f(spec.solimp)}"/>
  </default>
  <option timestep="{spec.timestep:.9g}" integrator="implicitfast" gravity="0 0 {-robot.g:.9g}"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512" rgb1="0.82 0.84 0.86" rgb2="0.62 0.64 0.68"/>
    <material name="grid" texture="grid" texrepeat="4 4" texuniform="true"/>
  </asset>
  <worldbody>
    <light name="sun" pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="grid" contype="1" conaffinity="6"
          friction="{fr:.9g} 0.005 0.0001"/>
    <body name="torso" pos="0 0 0.3">
      <freejoint name="root"/>
      <camera name="side" mode="trackcom" pos="0 -1.4 0.25" xyaxes="1 0 0 0 0.2 1"/>
      <geom name="torso" type="box" size="{L / 2:.9g} {W / 2:.9g} {H / 2:.9g}" mass="{body_mass:.9g}"
            contype="4" conaffinity="1" rgba="0.55 0.55 0.5 1"/>{''.join(legs)}
    </body>
  </worldbody>
  <actuator>
{acts}
  </actuator>
</mujoco>
"""


def build_model(robot: P.Robot | str = "rhex2014", spec: HexapodSpec = HexapodSpec()) -> mujoco.MjModel:
    """The compiled MuJoCo model of :func:`build_mjcf`."""
    return mujoco.MjModel.from_xml_string(build_mjcf(robot, spec))


# --- the command ----------------------------------------------------------------------------------

def _hermite(t, tk, qk, qdk):
    """Cubic Hermite interpolation of samples (tk, qk, qdk) at times t; qk, qdk shape (N, n)."""
    i = np.clip(np.searchsorted(tk, t, side="right") - 1, 0, len(tk) - 2)
    h = (tk[i + 1] - tk[i])[:, None]
    s = ((t - tk[i])[:, None]) / h
    q0, q1, v0, v1 = qk[i], qk[i + 1], qdk[i] * h, qdk[i + 1] * h
    s2, s3 = s * s, s * s * s
    q = (2 * s3 - 3 * s2 + 1) * q0 + (s3 - 2 * s2 + s) * v0 + (-2 * s3 + 3 * s2) * q1 + (s3 - s2) * v1
    qd = ((6 * s2 - 6 * s) * q0 + (3 * s2 - 4 * s + 1) * v0 + (-6 * s2 + 6 * s) * q1 + (3 * s2 - 2 * s) * v1) / h
    return q, qd


def command_at(gait, t) -> tuple[np.ndarray, np.ndarray]:
    """The hip command (q, q̇) of a :class:`rslip.export.GaitFile` at times t, shape (len(t), 6).

    Inside the file: cubic Hermite from the samples' angles and rates. Past its end (or before
    0): the periodic continuation q(t + 2T) = q(t) − 2π with 2T the sidecar's cycle time.
    """
    t = np.atleast_1d(np.asarray(t, dtype=float))
    cyc = float(gait.meta["gait"]["cycle_time"])
    t0, t1 = float(gait.t[0]), float(gait.t[-1])
    if np.any(t < t0 - 1e-12):
        raise ValueError(f"t: the gait file starts at {t0:g} s")
    k = np.where(t > t1, np.ceil((t - t1) / cyc - 1e-12), 0.0)
    tt = t - k * cyc
    if np.any(tt < t0 - 1e-12):
        raise ValueError(f"duration: the gait file spans less than one leg cycle ({cyc:.4g} s), so it cannot be "
                         f"continued past its end ({t1:.4g} s); export more cycles")
    q, qd = _hermite(np.clip(tt, t0, t1), gait.t, gait.q, gait.qd)
    return q - 2 * math.pi * k[:, None], qd


# --- simulation -----------------------------------------------------------------------------------

@dataclass
class HexapodRun:
    """A simulated run, SI. Arrays are sampled every ``log_every`` physics steps, length N.

    Attributes:
        t: time, s. pos: body center (x, y, z), m, shape (N, 3). vel: its velocity, m/s, (N, 3).
        pitch, roll, yaw: body attitude, rad (pitch nose-up positive, roll right-side-down positive).
        contact: per-leg floor contact, bool (N, 6) in :data:`rslip.export.JOINTS` order.
        grf: total ground force on the robot (fx forward, fy, fz up), N, shape (N, 3).
        leg_fz: vertical ground force on each leg, N, (N, 6).
        flight: no leg on the floor, bool (N,).
        q, q_cmd: hip angles and their commands, rad, (N, 6); spring: leg spring deflections, rad, (N, 6).
        torque: hip torques, N m, (N, 6).
        summary: the summary dict (see :func:`simulate`).
        meta: the gait sidecar.
    """

    t: np.ndarray
    pos: np.ndarray
    vel: np.ndarray
    pitch: np.ndarray
    roll: np.ndarray
    yaw: np.ndarray
    contact: np.ndarray
    grf: np.ndarray
    leg_fz: np.ndarray
    flight: np.ndarray
    q: np.ndarray
    q_cmd: np.ndarray
    spring: np.ndarray
    torque: np.ndarray
    summary: dict = field(default_factory=dict)
    meta: dict = field(default_factory=dict, repr=False)
    flights: list = field(default_factory=list)


def _robot_from_meta(meta) -> P.Robot:
    r = meta["robot"]
    return P.Robot(name=r["name"], mass=r["mass"], body_length=r["body_length"], body_width=r["body_width"],
                   body_height=r["body_height"], radius=r["radius"], bar=r["bar"], k_t=r["k_t"], g=r["g"])


def _euler(quat: np.ndarray):
    """(pitch nose-up, roll right-side-down, yaw left) from MuJoCo quaternions (w, x, y, z), shape (N, 4)."""
    w, x, y, z = quat.T
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch_about_y = np.arcsin(np.clip(2 * (w * y - z * x), -1, 1))
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return -pitch_about_y, roll, yaw


def _intervals(mask: np.ndarray, t: np.ndarray):
    """Start and end times of the runs of True in mask."""
    m = np.concatenate([[False], mask, [False]]).astype(int)
    d = np.diff(m)
    s, e = np.flatnonzero(d == 1), np.flatnonzero(d == -1) - 1
    return [(float(t[a]), float(t[b])) for a, b in zip(s, e)]


def simulate(gait_csv, duration: float, *, spec: HexapodSpec = HexapodSpec(), settle_periods: int = 2,
             min_flight: float = 2e-3, log_every: int = 1, video=None, video_fps: int = 30,
             video_size: tuple[int, int] = (640, 368)) -> HexapodRun:
    """Run the hexapod open-loop on a gait CSV (and its JSON sidecar) for ``duration`` s.

    Args:
        gait_csv: path of a file written by :func:`rslip.export.write_gait`.
        duration: simulated time, s.
        spec: modelling choices (:class:`HexapodSpec`).
        settle_periods: model periods at the start left out of the statistics.
        min_flight: shortest no-contact spell counted as a flight phase in ``periods_with_flight``, s.
        log_every: log every n-th physics step.
        video: optional .mp4 or .gif path (needs OpenGL: MUJOCO_GL=egl or osmesa).

    Summary keys: ``fell`` (the body touched the floor or tilted past 45°), ``fall_time``,
    ``mean_speed`` (forward distance / time after the settling), ``model_speed`` (the template's
    mean speed), ``flight_share`` (time share with no leg on the floor), ``model_flight_share``
    (T_f/T), ``periods_with_flight`` (share of whole model periods containing a flight phase of
    at least ``min_flight``), ``pitch_mean_deg``, ``pitch_std_deg``, ``roll_mean_deg``,
    ``roll_std_deg``, plus yaw, lateral drift, torques, tracking error, wall time.
    """
    duration = P._positive("duration", duration)
    gait = read_gait(gait_csv)
    meta = gait.meta
    if tuple(gait.joints) != JOINTS:
        raise ValueError(f"gait_csv: joints {gait.joints} differ from {JOINTS}")
    robot = _robot_from_meta(meta)
    model = build_model(robot, spec)
    data = mujoco.MjData(model)
    dt = model.opt.timestep
    n_steps = int(round(duration / dt))
    t_steps = (np.arange(n_steps) + 1) * dt
    q_cmd_all, qd_cmd_all = command_at(gait, np.concatenate([[0.0], t_steps]))

    # ids
    hip_q = np.array([model.jnt_qposadr[model.joint(j).id] for j in JOINTS])
    hip_v = np.array([model.jnt_dofadr[model.joint(j).id] for j in JOINTS])
    spr_q = np.array([model.jnt_qposadr[model.joint(f"spring_{_LEG_TAGS[j]}").id] for j in JOINTS])
    pos_act = np.array([model.actuator(f"pos_{j}").id for j in JOINTS])
    vel_act = np.array([model.actuator(f"vel_{j}").id for j in JOINTS])
    floor = model.geom("floor").id
    torso_geom = model.geom("torso").id
    leg_of_geom = np.full(model.ngeom, -1)
    seg_of_geom = np.full(model.ngeom, -1)
    for k, j in enumerate(JOINTS):
        tag = _LEG_TAGS[j]
        for g in range(model.ngeom):
            name = model.geom(g).name or ""
            if name.startswith(f"arc_{tag}_"):
                leg_of_geom[g] = k
                seg_of_geom[g] = int(name.rsplit("_", 1)[1])
    seg_lo, seg_hi = int(spec.arc_segments), -1

    # initial state: first touchdown of tripod A
    ini = meta["initial_state"]
    data.qpos[:3] = [ini["x"], ini["y"], ini["height"]]
    data.qpos[3:7] = [1, 0, 0, 0]
    data.qvel[:3] = [ini["forward_velocity"], 0.0, ini["vertical_velocity"]]
    data.qpos[hip_q] = q_cmd_all[0]
    data.qvel[hip_v] = qd_cmd_all[0]
    mujoco.mj_forward(model, data)
    # a swing leg of the other tripod may reach below the floor at the exported height (seen with
    # the SLIP template): start just high enough that no arc penetrates
    raised = 0.0
    for _ in range(20):
        pen = min((data.contact[c].dist for c in range(data.ncon)), default=0.0)
        if pen >= -1e-9:
            break
        data.qpos[2] += -pen + 1e-6
        raised += -pen + 1e-6
        mujoco.mj_forward(model, data)

    n_log = n_steps // log_every
    T = float(meta["gait"]["period"])
    log = {k: np.zeros((n_log, w)) for k, w in (("pos", 3), ("vel", 3), ("quat", 4), ("grf", 3), ("q", 6),
                                               ("qc", 6), ("spring", 6), ("tau", 6), ("leg_fz", 6))}
    contact_log = np.zeros((n_log, 6), dtype=bool)
    t_log = np.zeros(n_log)
    renderer, frames, cam = None, [], None
    if video is not None:
        renderer, cam = _renderer(model, video, video_size)
        frame_every = max(1, int(round(1.0 / (video_fps * dt))))
    f6 = np.zeros(6)
    fell, fall_time = False, math.nan
    wall0 = time.perf_counter()
    render_time = 0.0
    k_log = 0
    for i in range(n_steps):
        data.ctrl[pos_act] = q_cmd_all[i + 1]
        data.ctrl[vel_act] = qd_cmd_all[i + 1]
        mujoco.mj_step(model, data)
        if (i + 1) % log_every == 0 and k_log < n_log:
            grf = np.zeros(3)
            leg_fz = np.zeros(6)
            legs = np.zeros(6, dtype=bool)
            body_on_floor = False
            for c in range(data.ncon):
                con = data.contact[c]
                g1, g2 = con.geom1, con.geom2
                other = g2 if g1 == floor else g1 if g2 == floor else -1
                if other < 0:
                    continue
                if other == torso_geom:
                    body_on_floor = True
                    continue
                mujoco.mj_contactForce(model, data, c, f6)
                fw = con.frame.reshape(3, 3).T @ f6[:3]  # on geom2, along the normal geom1 -> geom2
                fw = fw if g2 == other else -fw
                grf += fw
                if leg_of_geom[other] >= 0:
                    legs[leg_of_geom[other]] = True
                    leg_fz[leg_of_geom[other]] += fw[2]
                    seg_lo, seg_hi = min(seg_lo, seg_of_geom[other]), max(seg_hi, seg_of_geom[other])
            log["pos"][k_log] = data.qpos[:3]
            log["vel"][k_log] = data.qvel[:3]
            log["quat"][k_log] = data.qpos[3:7]
            log["grf"][k_log] = grf
            log["leg_fz"][k_log] = leg_fz
            log["q"][k_log] = data.qpos[hip_q]
            log["qc"][k_log] = q_cmd_all[i + 1]
            log["spring"][k_log] = data.qpos[spr_q]
            log["tau"][k_log] = data.actuator_force[pos_act] + data.actuator_force[vel_act]
            contact_log[k_log] = legs
            t_log[k_log] = data.time
            k_log += 1
            w, x, y, z = data.qpos[3:7]
            up_z = 1 - 2 * (x * x + y * y)  # body z axis · world z
            if body_on_floor or up_z < math.cos(math.radians(45)):
                fell, fall_time = True, float(data.time)
                break
        if renderer is not None and (i + 1) % frame_every == 0:
            r0 = time.perf_counter()
            renderer.update_scene(data, camera=cam)
            frames.append(renderer.render().copy())
            render_time += time.perf_counter() - r0
    wall = time.perf_counter() - wall0 - render_time
    n = k_log
    t = t_log[:n]
    pitch, roll, yaw = _euler(log["quat"][:n])
    contact = contact_log[:n]
    flight = ~contact.any(axis=1)
    run = HexapodRun(t=t, pos=log["pos"][:n], vel=log["vel"][:n], pitch=pitch, roll=roll, yaw=yaw,
                     contact=contact, grf=log["grf"][:n], leg_fz=log["leg_fz"][:n], flight=flight, q=log["q"][:n], q_cmd=log["qc"][:n],
                     spring=log["spring"][:n], torque=log["tau"][:n], meta=meta)
    run.flights = _intervals(flight, t)
    a0, a1 = spec.arc_deg
    da = (a1 - a0) / spec.arc_segments
    run.summary = {"initial_height": float(ini["height"]) + raised, "initial_height_raised": raised,
                   "arc_contact_deg": [float(a0 + seg_lo * da), float(a0 + (seg_hi + 1) * da)] if seg_hi >= 0 else None,
                   "arc_deg": [a0, a1]}
    run.summary.update(_summary(run, meta, T, settle_periods, min_flight, fell, fall_time, duration, wall, robot,
                           float(dt)))
    if renderer is not None:
        _write_video(video, frames, video_fps)
        run.summary["video"] = str(video)
        run.summary["render_time"] = render_time
        renderer.close()
    return run


def _summary(run: HexapodRun, meta, T, settle_periods, min_flight, fell, fall_time, duration, wall, robot,
             timestep) -> dict:
    t = run.t
    t_settle = settle_periods * T
    sel = t >= t_settle
    if sel.sum() < 2:
        sel = np.ones_like(t, dtype=bool)
    ts = t[sel]
    x = run.pos[sel, 0]
    span = ts[-1] - ts[0] if ts.size > 1 else math.nan
    mean_speed = (x[-1] - x[0]) / span if ts.size > 1 else math.nan
    flights = [(a, b) for a, b in run.flights if b - a >= min_flight - 1e-12]
    k0 = int(math.ceil(t_settle / T - 1e-9))
    k1 = int(math.floor(t[-1] / T + 1e-9)) if t.size else k0
    with_flight = []
    for k in range(k0, k1):
        a, b = k * T, (k + 1) * T
        with_flight.append(any(fa < b and fb > a for fa, fb in flights))
    g = meta["gait"]
    deg = math.degrees
    flight_time_per_period = []
    for k in range(k0, k1):
        a, b = k * T, (k + 1) * T
        m = (t >= a) & (t < b)
        if m.any():
            flight_time_per_period.append(run.flight[m].mean())
    return {
        "fell": bool(fell), "fall_time": fall_time,
        "duration": float(t[-1]) if t.size else 0.0, "requested_duration": duration,
        "template": g["template"], "speed_command": g["speed"], "alpha_deg": g["alpha_deg"], "beta_deg": g["beta_deg"],
        "mean_speed": float(mean_speed), "model_speed": float(g["mean_speed"]),
        "speed_ratio": float(mean_speed / g["mean_speed"]),
        "flight_share": float(run.flight[sel].mean()), "model_flight_share": float(g["flight_share"]),
        "flight_share_per_period_std": float(np.std(flight_time_per_period)) if flight_time_per_period else math.nan,
        "periods_with_flight": float(np.mean(with_flight)) if with_flight else math.nan,
        "periods_counted": len(with_flight),
        "pitch_mean_deg": deg(float(np.mean(run.pitch[sel]))), "pitch_std_deg": deg(float(np.std(run.pitch[sel]))),
        "roll_mean_deg": deg(float(np.mean(run.roll[sel]))), "roll_std_deg": deg(float(np.std(run.roll[sel]))),
        "yaw_end_deg": deg(float(run.yaw[-1])) if t.size else math.nan,
        "lateral_drift": float(run.pos[-1, 1] - run.pos[0, 1]) if t.size else math.nan,
        "height_mean": float(np.mean(run.pos[sel, 2])),
        "mean_vertical_force_over_weight": float(np.mean(run.grf[sel, 2]) / (robot.mass * robot.g)),
        "hip_torque_max": float(np.max(np.abs(run.torque[sel]))) if t.size else math.nan,
        "hip_tracking_error_max_deg": deg(float(np.max(np.abs(run.q[sel] - run.q_cmd[sel])))) if t.size else math.nan,
        "spring_deflection_max_deg": deg(float(np.max(np.abs(run.spring[sel])))) if t.size else math.nan,
        "settle_time": t_settle, "min_flight": min_flight,
        "wall_time": wall,  # physics, logging and contact forces; rendering excluded
        "real_time_factor": (float(t[-1]) / wall) if t.size and wall > 0 else math.nan,
        "timestep": timestep,
    }


# --- video --------------------------------------------------------------------------------------

def _renderer(model, video, size):
    suffix = Path(video).suffix.lower()
    if suffix not in (".mp4", ".gif"):
        raise ValueError(f"--video must end in .mp4 or .gif, got {str(video)!r}")
    if suffix == ".mp4":
        try:
            import imageio_ffmpeg  # noqa: F401
        except ImportError:
            raise RuntimeError("writing .mp4 needs the imageio-ffmpeg package (pip install imageio-ffmpeg); "
                               "or write a .gif") from None
    w, h = size
    try:
        renderer = mujoco.Renderer(model, height=h, width=w)
    except Exception as e:  # noqa: BLE001 - any GL failure
        raise RuntimeError(f"no OpenGL context ({type(e).__name__}: {e}); set MUJOCO_GL=egl or "
                           f"MUJOCO_GL=osmesa before mujoco is first imported (MUJOCO_GL is "
                           f"{os.environ.get('MUJOCO_GL')!r})") from None
    return renderer, model.camera("side").id


def _write_video(path, frames, fps):
    import imageio.v2 as iio
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    if Path(path).suffix.lower() == ".gif":
        iio.mimsave(path, frames, duration=1000.0 / fps, loop=0)
    else:
        iio.mimsave(path, frames, fps=fps)


# --- CLI ----------------------------------------------------------------------------------------

SUMMARY_TEXT = (("fell", "fell", "{}"), ("mean_speed", "mean speed", "{:.3f} m/s"),
                ("model_speed", "model speed", "{:.3f} m/s"), ("flight_share", "flight share", "{:.3f}"),
                ("model_flight_share", "model flight share", "{:.3f}"),
                ("periods_with_flight", "periods with a flight phase", "{:.3f}"),
                ("pitch_mean_deg", "pitch mean", "{:+.2f}°"), ("pitch_std_deg", "pitch std", "{:.2f}°"),
                ("roll_mean_deg", "roll mean", "{:+.2f}°"), ("roll_std_deg", "roll std", "{:.2f}°"),
                ("wall_time", "wall time", "{:.1f} s"))


def summary_text(s: dict) -> str:
    lines = [f"{s['template']} gait, {s['speed_command']:g} m/s, alpha {s['alpha_deg']:g}°: "
             f"{s['duration']:.2f} s simulated"]
    for key, label, fmt in SUMMARY_TEXT:
        v = s.get(key)
        lines.append(f"  {label:28s} " + ("-" if v is None or (isinstance(v, float) and math.isnan(v)) else fmt.format(v)))
    return "\n".join(lines)


def cmd_hexapod(args, emit):
    if args.settle < 0:
        raise ValueError(f"--settle must be a non-negative number of model periods, got {args.settle}")
    try:
        run = simulate(args.gait, args.duration, settle_periods=args.settle, video=args.video)
    except RuntimeError as e:
        raise ValueError(f"--video: {e}") from None
    except ValueError as e:
        msg = str(e)
        raise ValueError(msg if msg.startswith(("--", "duration")) else f"gait: {msg}") from None
    emit(args, run.summary, summary_text(run.summary))


def register_cli(sub, emit, positive_float) -> None:
    """Add the ``hexapod`` subcommand to an argparse subparsers object.

    ``emit(args, data, text)`` prints the result; ``positive_float`` is the argparse type for
    positive numbers. Bad input raises ValueError naming the argument.
    """
    desc = ("simulate the RHex-style hexapod (MuJoCo) open-loop on a gait CSV written by `rslip export`; "
            "reports speed, flight phases, pitch and roll")
    p = sub.add_parser("hexapod", help=desc, description=desc)
    p.add_argument("gait", metavar="GAIT.csv", help="gait CSV (with its JSON sidecar beside it)")
    p.add_argument("--duration", type=positive_float, default=5.0, metavar="S", help="simulated time, s (default 5)")
    p.add_argument("--settle", type=int, default=2, metavar="N",
                   help="model periods left out of the statistics at the start (default 2)")
    p.add_argument("--video", metavar="OUT.mp4|OUT.gif",
                   help="also render a video (needs OpenGL: MUJOCO_GL=egl or osmesa; .mp4 needs imageio-ffmpeg)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(fn=lambda args: cmd_hexapod(args, emit))
