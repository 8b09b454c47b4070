"""Run the hexapod open-loop on a gait file and record what it does.

:func:`simulate` reads and validates the gait file (:mod:`rslip.gaitfile`), builds the robot of
its sidecar (:mod:`rslip.hexapod.build`), starts in the exported initial state (first touchdown
of tripod A: hip height, touchdown velocity, level body; raised, and reported as
``initial_height_raised``, if a swing leg of tripod B would start below the floor), plays the
command (:mod:`rslip.hexapod.command`) into the hip servos, and records the body path, attitude,
foot contacts, ground force, hip torques and spring deflections; :mod:`rslip.hexapod.stats`
summarises it. Any MuJoCo warning ends the run with :class:`~rslip.hexapod.warn.MujocoWarning`.
Units: SI (s, m, kg, N, rad).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from rslip import gaitfile
from rslip.gaitfile import JOINTS
from rslip.hexapod import stats
from rslip.hexapod.build import build_model, mujoco
from rslip.hexapod.command import command_at
from rslip.hexapod.design import LEG_TAGS, HexapodSpec, footprint, natural_angle
from rslip.hexapod.terrain import HeightField
from rslip.hexapod.video import Recorder
from rslip.hexapod.warn import mujoco_warnings_as_errors
from rslip.params import positive
from rslip.results import jsonable
from rslip.robot import Robot

#: longest simulated time a run accepts unless the caller says otherwise, s (at the default
#: 1 ms control period: 60,000 log samples, about 30 MB, a few seconds of wall time)
MAX_DURATION = 60.0
#: control periods whose command is interpolated at once
COMMAND_CHUNK = 10_000
#: the body tilted past this angle from upright is a fall, deg
FALL_TILT_DEG = 45.0
#: the causes of a fall (``fall_cause``): the body tilted past FALL_TILT_DEG, or it touched the floor
FALLS = ("tilted", "body_contact")


@dataclass
class HexapodRun:
    """A simulated run, SI. Arrays are sampled every ``log_every`` physics steps, length N.

    Attributes:
        t: time, s. pos: body center (x, y, z), m, shape (N, 3). vel: its velocity, m/s, (N, 3).
        pitch, roll, yaw: body attitude, rad (pitch nose-up positive, roll right-side-down positive).
        contact: per-leg floor contact, bool (N, 6) in :data:`rslip.gaitfile.JOINTS` order.
        grf: total ground force on the robot (fx forward, fy, fz up), N, shape (N, 3).
        leg_fz: vertical ground force on each leg, N, (N, 6).
        flight: no leg on the floor, bool (N,).
        q, q_cmd: hip angles and their commands, rad, (N, 6); spring: leg spring deflections, rad, (N, 6).
        torque: hip torques, N m, (N, 6).
        summary: the summary dict (see :func:`simulate`). meta: the gait sidecar.
        flights: (start, end) times of the no-contact spells, s.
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

    def to_dict(self) -> dict:
        """JSON-ready: the run's summary (the one ``rslip hexapod --json`` prints; SI, ``*_deg``
        keys in degrees)."""
        return jsonable(self.summary)


def robot_of(gait: gaitfile.GaitFile) -> Robot:
    """The robot of a gait file's sidecar (its ``robot`` fields); GaitFileError naming the file."""
    r = gait.meta["robot"]
    try:
        return Robot(name=r["name"], mass=r["mass"], body_length=r["body_length"], body_width=r["body_width"],
                     body_height=r["body_height"], radius=r["radius"], bar=r["bar"], k_t=r["k_t"], g=r["g"])
    except ValueError as e:
        raise gaitfile.GaitFileError(f"{gaitfile.sidecar_path(gait.path)}: field 'robot': {e}") from None


@dataclass(frozen=True)
class _Ids:
    """Addresses in the compiled model, in JOINTS order."""

    hip_q: np.ndarray
    hip_v: np.ndarray
    spring_q: np.ndarray
    pos_act: np.ndarray
    pos_act_adr: np.ndarray  # the position servos' activations (their targets), in data.act
    vel_act: np.ndarray
    floor: int
    torso: int
    torso_body: int
    leg_of_geom: np.ndarray  # geom id → leg index, −1 for geoms that do not touch the floor as a leg
    arc_body: np.ndarray     # arc body id per leg

    @classmethod
    def of(cls, model) -> _Ids:
        leg_of = np.full(model.ngeom, -1)
        tags = {LEG_TAGS[j]: k for k, j in enumerate(JOINTS)}
        for g in range(model.ngeom):
            name = model.geom(g).name or ""
            parts = name.split("_")
            if parts[0] in ("arc", "rim") and len(parts) >= 2 and parts[1] in tags and model.geom_contype[g]:
                leg_of[g] = tags[parts[1]]
        return cls(hip_q=np.array([model.jnt_qposadr[model.joint(j).id] for j in JOINTS]),
                   hip_v=np.array([model.jnt_dofadr[model.joint(j).id] for j in JOINTS]),
                   spring_q=np.array([model.jnt_qposadr[model.joint(f"spring_{LEG_TAGS[j]}").id] for j in JOINTS]),
                   pos_act=np.array([model.actuator(f"pos_{j}").id for j in JOINTS]),
                   pos_act_adr=np.array([model.actuator_actadr[model.actuator(f"pos_{j}").id] for j in JOINTS]),
                   vel_act=np.array([model.actuator(f"vel_{j}").id for j in JOINTS]),
                   floor=model.geom("floor").id, torso=model.geom("torso").id,
                   torso_body=model.body("torso").id, leg_of_geom=leg_of,
                   arc_body=np.array([model.body(f"arc_{LEG_TAGS[j]}").id for j in JOINTS]))


def place(model, data, ids: _Ids, initial: dict, q0: np.ndarray, qd0: np.ndarray) -> float:
    """Put the robot in the sidecar's initial state with hip angles q0 and rates qd0 (shape (6,));
    raise it until no arc is below the floor. Returns how far it was raised, m."""
    data.qpos[:3] = [initial["x"], initial["y"], initial["height"]]
    data.qpos[3:7] = [1, 0, 0, 0]
    data.qvel[:3] = [initial["forward_velocity"], 0.0, initial["vertical_velocity"]]
    data.qpos[ids.hip_q] = q0
    data.qvel[ids.hip_v] = qd0
    mujoco.mj_forward(model, data)
    raised = 0.0
    for _ in range(20):
        pen = min((data.contact[c].dist for c in range(data.ncon)), default=0.0)
        if pen >= -1e-9:
            break
        data.qpos[2] += -pen + 1e-6
        raised += -pen + 1e-6
        mujoco.mj_forward(model, data)
    return raised


class _Log:
    """Preallocated raw records of n samples (copies of MuJoCo's arrays, a few per sample); the
    run's quantities are derived from them at the end (:meth:`run`).

    Contact forces are the net contact force on each arc body and on the torso (MuJoCo's
    ``cfrc_ext`` after ``mj_rnePostConstraint``: arcs and torso touch only the floor); a leg is
    on the floor when its force is non-zero."""

    def __init__(self, n: int, model, ids: _Ids):
        self.ids = ids
        self.t = np.zeros(n)
        self.qpos, self.qvel = np.zeros((n, model.nq)), np.zeros((n, 3))
        # the arcs (JOINTS order) and the torso, read in ascending body id (a strided view when the
        # ids are evenly spaced, as the builder makes them: one plain copy instead of a gather)
        bodies = np.append(ids.arc_body, ids.torso_body)
        order = np.argsort(bodies)
        self._bodies, self._arcs = _rows(bodies[order]), _rows(np.sort(ids.arc_body))
        self._force_order = np.argsort(order)              # raw position of arcs..., torso
        self._down_order = np.argsort(np.argsort(ids.arc_body))
        self._force = np.zeros((n, 7, 3))
        self.target = np.zeros((n, 6))
        self.tau = np.zeros((n, model.nu))
        self._down = np.zeros((n, 6, 3))
        self._views: tuple | None = None
        self.n = 0

    @property
    def force(self) -> np.ndarray:
        """Net contact force on each arc (JOINTS order) and the torso, N, shape (n, 7, 3)."""
        return self._force[:self.n][:, self._force_order]

    @property
    def down(self) -> np.ndarray:
        """World +z in each arc body's frame (its rotation's row 3), shape (n, 6, 3), JOINTS order."""
        return self._down[:self.n][:, self._down_order]

    def record(self, data, q_cmd: np.ndarray) -> None:
        """Log the state now (``mj_rnePostConstraint`` must have run); ``q_cmd``: the command."""
        if self._views is None:  # MjData's arrays are fixed buffers: their views stay valid
            self._views = (data.qpos, data.qvel[:3], data.cfrc_ext[self._bodies, 3:] if isinstance(self._bodies, slice)
                           else None, data.actuator_force,
                           data.xmat[self._arcs, 6:] if isinstance(self._arcs, slice) else None)
        qpos, qvel, force, tau, down = self._views
        k = self.n
        self.t[k] = data.time
        self.qpos[k] = qpos
        self.qvel[k] = qvel
        self._force[k] = force if force is not None else data.cfrc_ext[self._bodies, 3:]
        self.target[k] = q_cmd
        self.tau[k] = tau
        self._down[k] = down if down is not None else data.xmat[self._arcs, 6:]
        self.n += 1

    def arc_contacts(self, rim_angle: float, arc_deg) -> tuple[float, float, int]:
        """The arc angles (deg past P_T) of the contacts, lowest and highest, and how many lie
        outside ``arc_deg``: the rim point under its centre (exact on a flat floor; on a rough
        one within the floor's local slope), ``rim_angle`` = π − φ0."""
        on = np.any(self.force[:, :6] != 0, axis=2)
        if not on.any():
            return math.inf, -math.inf, 0
        d = -self.down[on]                        # the arc frame's view of world −z
        a = np.degrees((np.arctan2(d[:, 2], d[:, 0]) - rim_angle) % (2 * math.pi))
        off = int(np.sum((a < arc_deg[0] - 1e-6) | (a > arc_deg[1] + 1e-6)))
        return float(a.min()), float(a.max()), off

    def run(self, meta: dict) -> HexapodRun:
        n, ids = self.n, self.ids
        qpos = self.qpos[:n]
        pitch, roll, yaw = stats.euler(qpos[:, 3:7])
        legs = self.force[:, :6]
        contact = np.any(legs != 0, axis=2)
        tau = self.tau[:n]
        run = HexapodRun(t=self.t[:n], pos=qpos[:, :3].copy(), vel=self.qvel[:n], pitch=pitch, roll=roll, yaw=yaw,
                         contact=contact, grf=legs.sum(axis=1), leg_fz=legs[:, :, 2].copy(),
                         flight=~contact.any(axis=1),  # type: ignore[arg-type]  # numpy's stub: any(axis=) -> bool | ndarray
                         q=qpos[:, ids.hip_q], q_cmd=self.target[:n], spring=qpos[:, ids.spring_q],
                         torque=tau[:, ids.pos_act] + tau[:, ids.vel_act], meta=meta)
        run.flights = stats.intervals(run.flight, run.t)
        return run


_COS_FALL = math.cos(math.radians(FALL_TILT_DEG))


def _rows(ids: np.ndarray):
    """Ascending row indices as a slice when evenly spaced (a view, no gather), else the array."""
    if len(ids) > 1 and np.all(np.diff(ids) == ids[1] - ids[0]) and ids[1] > ids[0]:
        return slice(int(ids[0]), int(ids[-1]) + 1, int(ids[1] - ids[0]))
    return ids


def _check_options(duration, settle_periods, log_every, min_flight, max_duration) -> float:
    duration = positive("duration", duration)
    if duration > max_duration:
        raise ValueError(f"duration must be at most {max_duration:g} s (a cap on work and memory), got {duration:g}")
    if isinstance(settle_periods, bool) or int(settle_periods) != settle_periods or settle_periods < 0:
        raise ValueError(f"settle_periods must be a non-negative whole number, got {settle_periods!r}")
    if isinstance(log_every, bool) or int(log_every) != log_every or log_every < 1:
        raise ValueError(f"log_every must be a positive whole number, got {log_every!r}")
    positive("min_flight", min_flight)
    return duration


def _off_floor(data, ids: _Ids, floor: HeightField | None, corners: np.ndarray) -> bool:
    """A corner of the robot's footprint (:func:`rslip.hexapod.design.footprint`, body frame,
    shape (4, 2)) is beyond the height field's edge (never on the plane)."""
    if floor is None:
        return False
    R = data.xmat[ids.torso_body].reshape(3, 3)
    xy = data.xpos[ids.torso_body][:2] + corners @ R[:2, :2].T
    return not bool(np.all(floor.contains(xy[:, 0], xy[:, 1])))


class _Ends:
    """The per-control-period checks of :func:`_steps` on plain floats (a few µs per period; the
    numpy version :func:`_off_floor` costs ~40 µs): a fall (the body tilted past
    :data:`FALL_TILT_DEG`, from its quaternion, or touching the floor, a contact force on it),
    and the footprint against the floor's edge, tested only when the body's origin is within the
    footprint's circumradius of the edge (every corner lies within that radius of the origin, so
    the answer is :func:`_off_floor`'s)."""

    def __init__(self, data, ids: _Ids, floor: HeightField | None, corners: np.ndarray):
        self.data, self.ids, self.floor, self.corners = data, ids, floor, corners
        self.qpos, self.cfrc = data.qpos, data.cfrc_ext[ids.torso_body]
        self.xpos = data.xpos[ids.torso_body]
        if floor is not None:
            rad = float(np.max(np.hypot(corners[:, 0], corners[:, 1]))) if len(corners) else 0.0
            x0, x1, y0, y1 = floor.bounds
            self.inner = (x0 + rad, x1 - rad, y0 + rad, y1 - rad)

    def __call__(self) -> str | None:
        """A fall (``"tilted"``, ``"body_contact"``), ``"left_floor"`` or None
        (``mj_rnePostConstraint`` must have run)."""
        q, f = self.qpos, self.cfrc
        x, y = float(q[4]), float(q[5])
        if 1 - 2 * (x * x + y * y) < _COS_FALL:
            return "tilted"
        if f[3] != 0 or f[4] != 0 or f[5] != 0:
            return "body_contact"
        if self.floor is None:
            return None
        px, py = float(self.xpos[0]), float(self.xpos[1])
        a, b, c, d = self.inner
        if a < px < b and c < py < d:
            return None
        return "left_floor" if _off_floor(self.data, self.ids, self.floor, self.corners) else None


def _commands(command, gait: gaitfile.GaitFile, times: np.ndarray, model, data) -> np.ndarray:
    """Hip angle commands [rad] at the control instants ``times`` [s] (the next ones first),
    shape (m, 6) with 1 ≤ m ≤ len(times): the gait file's (all of them), a feedback command's
    ``block`` (those before its next decision), or a plain feedback callable's first one."""
    if command is None:
        return command_at(gait, times)[0]
    if hasattr(command, "block"):
        return np.atleast_2d(command.block(times, model, data))
    return np.atleast_2d(command(float(times[0]), model, data)[0])


def _steps(model, data, ids: _Ids, gait: gaitfile.GaitFile, n_steps: int, log_every: int, log: _Log, watch,
           recorder: Recorder | None, frame_every: int, command=None, floor: HeightField | None = None,
           corners: np.ndarray | None = None, control_steps: int = 1,
           q0: np.ndarray | None = None) -> tuple[str | None, float, float, float]:
    """Step the physics ``n_steps`` times (whole control periods of ``control_steps`` steps) on
    the gait's command (or the feedback ``command``), logging every ``log_every`` control periods
    and rendering every ``frame_every``; stop at a fall, when the robot's footprint (``corners``)
    reaches the edge of the ``floor``, or at a MuJoCo warning.

    The hip command is sampled once per control period, at its end: each servo's target (the
    position actuator's activation) starts the period at the previous sample and ramps to this
    one at the constant rate of the period (the velocity actuator's target), inside MuJoCo
    (``mj_step`` with ``nstep``; no Python per physics step). ``q0``: the command at t = 0.

    Returns (why it stopped early: a fall, ``"tilted"`` or ``"body_contact"``, ``"left_floor"`` or
    None; the time of that [s] or NaN; wall time of the physics and logging [s]; render time [s]).
    """
    dt = model.opt.timestep
    T = control_steps * dt
    render_time, wall0 = 0.0, time.perf_counter()
    corners = np.zeros((0, 2)) if corners is None else corners
    n_periods = n_steps // control_steps
    q_prev = np.asarray(q0 if q0 is not None else data.qpos[ids.hip_q], dtype=float).copy()
    block, b0 = np.zeros((0, 6)), 0
    ends = _Ends(data, ids, floor, corners)
    act, ctrl, messages, n_log = data.act, data.ctrl, watch.messages, len(log.t)
    step, post = mujoco.mj_step, mujoco.mj_rnePostConstraint
    acts, ctrls = np.zeros((0, model.na)), np.zeros((0, model.nu))
    for c in range(n_periods):
        if c - b0 >= len(block):  # the next commands: a chunk of the file, or until the next decision
            b0 = c
            block = _commands(command, gait, (np.arange(c, min(c + COMMAND_CHUNK, n_periods)) + 1) * T, model, data)
            start = np.vstack([q_prev, block[:-1]])
            rate = (block - start) / T
            acts, ctrls = np.zeros((len(block), model.na)), np.zeros((len(block), model.nu))
            acts[:, ids.pos_act_adr] = start          # each period's servo targets start here ...
            ctrls[:, ids.pos_act] = rate              # ... and ramp at this rate
            ctrls[:, ids.vel_act] = rate
            q_prev = block[-1]
        qc = block[c - b0]
        act[:] = acts[c - b0]
        ctrl[:] = ctrls[c - b0]
        step(model, data, nstep=control_steps)
        if messages:
            watch.check(f"t = {data.time:.4f} s")
        if (c + 1) % log_every == 0 and log.n < n_log:
            post(model, data)   # the contact forces on the bodies (cfrc_ext)
            log.record(data, qc)
            end = ends()
            if end is not None:
                return end, float(data.time), time.perf_counter() - wall0 - render_time, render_time
        if recorder is not None and (c + 1) % frame_every == 0:
            r0 = time.perf_counter()
            recorder.capture(data)
            render_time += time.perf_counter() - r0
    return None, math.nan, time.perf_counter() - wall0 - render_time, render_time


def simulate(gait_csv, duration: float, *, spec: HexapodSpec = HexapodSpec(), settle_periods: int = 2,
             min_flight: float = 2e-3, log_every: int = 1, video=None, video_fps: int = 30,
             video_size: tuple[int, int] = (640, 368), max_duration: float = MAX_DURATION,
             floor: HeightField | None = None, command=None) -> HexapodRun:
    """Run the hexapod open-loop on a gait CSV (and its JSON sidecar) for ``duration`` s.

    Args:
        gait_csv: path of a gait file (:func:`rslip.gaitfile.read` validates it: shape, schema,
            required fields, finite samples) with the joints of :data:`rslip.gaitfile.JOINTS`.
        duration: simulated time, s, at most ``max_duration``.
        spec: modelling choices (:class:`rslip.hexapod.design.HexapodSpec`).
        settle_periods: model periods at the start left out of the statistics.
        min_flight: shortest no-contact spell counted as a flight phase in ``periods_with_flight``, s.
        log_every: log every n-th physics step, rounded to whole control periods (at least one:
            by default one sample per control period).
        video: optional .mp4 or .gif path (:class:`rslip.hexapod.video.Recorder`).
        max_duration: the cap on ``duration``, s.
        floor: a rough floor (:class:`rslip.hexapod.terrain.HeightField`) instead of the plane.
        command: a feedback command ``command(t, model, data) -> (q, q̇)`` (shape (6,) each,
            :data:`rslip.gaitfile.JOINTS` order, rad and rad/s), called before each control
            period (``spec.control_period``) for the period's end time t; only q is used (the
            servo targets ramp linearly from sample to sample). An object with a method
            ``block(times, model, data) -> q`` (shape (m, 6), 1 ≤ m ≤ len(times)) is asked for
            the samples up to its next decision at once (e.g.
            :class:`rslip.feedback.TemplateController`); the gait file then gives only the
            initial state.

    Summary keys: ``fell`` (the body touched the floor or tilted past 45°), ``fall_time``,
    ``fall_cause`` (``"body_contact"`` or ``"tilted"``; None without a fall), ``fall_tilt_deg``
    (the body's tilt from upright at the fall: a body that touched a bump of a rough floor
    tilted by a few degrees, where a tip-over is at 45°),
    ``left_floor`` (the robot reached the edge of the height field: a corner of its footprint,
    :func:`rslip.hexapod.design.footprint`, beyond it; the run stops there and is not a fall),
    ``left_floor_time``, ``lateral_drift`` (m, sideways from the start) and ``yaw_end_deg``,
    ``mean_speed``, ``model_speed`` (the template's mean speed), ``speed_ratio``,
    ``flight_share``, ``model_flight_share`` (T_f/T), ``periods_with_flight``, pitch and roll
    statistics (:func:`rslip.hexapod.stats.summary`), wall time (physics, logging and contact
    forces; rendering excluded).

    Raises GaitFileError (a ValueError) for a bad gait file, ValueError for a bad option,
    :class:`~rslip.hexapod.video.VideoError` for a video that cannot be written and
    :class:`~rslip.hexapod.warn.MujocoWarning` when MuJoCo warns (non-finite or huge values).
    """
    duration = _check_options(duration, settle_periods, log_every, min_flight, max_duration)
    gait = gaitfile.read(gait_csv)
    if tuple(gait.joints) != JOINTS:
        raise gaitfile.GaitFileError(f"{gaitfile.sidecar_path(gait.path)}: field 'joints': {list(gait.joints)} "
                                     f"differ from the hexapod's {list(JOINTS)}")
    meta, robot = gait.meta, robot_of(gait)
    if robot.mass <= 6 * spec.leg_mass():
        raise gaitfile.GaitFileError(f"{gaitfile.sidecar_path(gait.path)}: field 'robot.mass': {robot.mass:g} kg is "
                                     f"not more than six legs of {spec.leg_mass():g} kg (HexapodSpec bar_mass + "
                                     f"arc_mass)")
    try:
        model = build_model(robot, spec, floor, visual=video is not None)
    except ValueError as e:  # MuJoCo's compiler refuses the robot's numbers
        raise gaitfile.GaitFileError(f"{gaitfile.sidecar_path(gait.path)}: field 'robot': MuJoCo cannot build this "
                                     f"robot: {' '.join(str(e).split())}") from None
    data = mujoco.MjData(model)
    ids = _Ids.of(model)
    dt = model.opt.timestep
    k = spec.control_steps()
    n_steps = k * int(round(duration / (k * dt)))
    if n_steps < 1:
        raise ValueError(f"duration must be at least one control period ({k * dt:g} s), got {duration:g}")
    log_periods = max(1, int(round(int(log_every) / k)))
    log = _Log(n_steps // (k * log_periods), model, ids)
    recorder = Recorder(model, video, size=video_size, fps=video_fps) if video is not None else None
    try:
        with mujoco_warnings_as_errors(f"simulating {gait.path}") as watch:
            q0, qd0 = command_at(gait, [0.0])
            raised = place(model, data, ids, meta["initial_state"], q0[0], qd0[0])
            end, t_end, wall, render_time = _steps(model, data, ids, gait, n_steps, log_periods, log, watch,
                                                   recorder, max(1, int(round(1.0 / (video_fps * k * dt)))),
                                                   command, floor, footprint(robot, spec), k, q0[0])
    finally:
        if recorder is not None:
            recorder.close()
    run = log.run(meta)
    run.summary = _summary(run, meta, spec, settle_periods, min_flight, robot,
                           end=end, t_end=t_end, duration=duration, wall=wall, raised=raised,
                           arc_contacts=log.arc_contacts(math.pi - natural_angle(robot), spec.arc_deg),
                           timestep=float(dt))
    if recorder is not None:
        run.summary.update(video=str(video), render_time=render_time, video_frames=recorder.frames)
    return run


def _summary(run: HexapodRun, meta: dict, spec: HexapodSpec, settle_periods: int, min_flight: float, robot: Robot,
             *, end, t_end, duration, wall, raised, arc_contacts, timestep) -> dict:
    g = meta["gait"]
    a0, a1 = spec.arc_deg
    lo, hi, off_arc = arc_contacts
    fell = end in FALLS
    tilt = math.nan
    if fell and run.t.size:   # the body's tilt from upright at the fall (its last sample)
        tilt = math.degrees(math.acos(min(1.0, math.cos(run.pitch[-1]) * math.cos(run.roll[-1]))))
    s = {"fell": fell, "fall_time": t_end if fell else math.nan, "fall_cause": end if fell else None,
         "fall_tilt_deg": tilt,
         "left_floor": end == "left_floor", "left_floor_time": t_end if end == "left_floor" else math.nan,
         "duration": float(run.t[-1]) if run.t.size else 0.0, "requested_duration": duration,
         "template": g["template"], "speed_command": g["speed"], "alpha_deg": g["alpha_deg"], "beta_deg": g["beta_deg"],
         "model_speed": float(g["mean_speed"]), "model_flight_share": float(g["flight_share"]),
         "initial_height": float(meta["initial_state"]["height"]) + raised, "initial_height_raised": raised,
         "arc_contact_deg": [float(lo), float(hi)] if hi >= lo else None, "off_arc_contacts": int(off_arc),
         "arc_deg": [a0, a1], "rim": spec.rim}
    if run.t.size:
        s.update(stats.summary(run, period=float(g["period"]), settle_periods=settle_periods, min_flight=min_flight,
                               weight=robot.mass * robot.g))
        s["speed_ratio"] = float(s["mean_speed"] / g["mean_speed"]) if g["mean_speed"] else math.nan
    s.update(wall_time=wall, real_time_factor=(s["duration"] / wall) if wall > 0 else math.nan, timestep=timestep)
    return s
