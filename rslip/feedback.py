r"""Landing-angle feedback on the simulated hexapod: the template's policy closes the loop per stride.

The open-loop export (:mod:`rslip.export`) plays one periodic gait of a template on both tripods.
Here the hip commands are planned stride by stride instead (:class:`TemplateController`):

1. At the planned lift-off of the stance tripod (its template stance has ended), the flight state
   is estimated from the simulated body as a robot would: the body velocity (IMU) and the hip
   height above the stance feet from the leg kinematics (hip encoders, spring deflection and the
   body attitude: the rim centres' height below the hips, plus r).
2. The policy of :mod:`rslip.control` (deadbeat by default) picks the other tripod's landing
   angle β from that state; the template predicts its touchdown: the ballistic flight to
   ``touchdown_height(β)`` gives the touchdown time, speed and angle.
3. The other tripod's swing is re-planned from its current commanded angle, rate and acceleration
   to the new stance's first hip angle, rate and acceleration at the predicted touchdown time (a
   quintic, as in the export); its stance is the template's stance from the predicted touchdown
   state (the model's hip map of the accurate stride's dense stance, sampled every
   :data:`STANCE_SAMPLE` s and interpolated by cubic Hermite), and after it a placeholder swing
   to the nominal next touchdown, re-planned at the next decision. At this decision the tripod
   that has just lifted off gets its own placeholder re-timed to reach the nominal touchdown one
   predicted flight after the other tripod's planned lift-off (timed for the template's flight,
   the robot's longer flights brought the leg near its touchdown angle too early, and the late
   re-plan overshot it and struck the floor early: docs/control.md, "Struck strides"). The stance is planned at the
   target's energy: planned at the measured speed, the hips fed the speed back and the robot ran
   away (to 1.7 m/s at a 1.5 m/s gait).

The observation is blind to the floor ahead unless the controller is given the floor
(``terrain_map``: a terrain map or range sensor; the flight is then observed above the next
tripod's predicted footholds). A failed prediction (no touchdown, a failing template stance)
falls back to the nominal gait for that stride. Units SI (s, m, rad); summaries in degrees where
the key says ``_deg``.
"""
from __future__ import annotations

import dataclasses
import math
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np

from rslip import control as C
from rslip import flight as fl
from rslip.accurate import MAX_STANCE_TIME, integrate_stance
from rslip.compiled import built_once, native
from rslip.export import Gait, export_gait, hip_angles, quintic, robot_vector, write_gait
from rslip.gaitfile import JOINTS, TRIPODS
from rslip.hexapod.command import hermite
from rslip.hexapod.design import LEG_TAGS, HexapodSpec, rim_center
from rslip.hexapod.simulate import HexapodRun, simulate
from rslip.hexapod.stats import UNITS
from rslip.hexapod.terrain import FLOOR_WIDTH, HeightField, floor_height, rough_floor
from rslip.model import Model
from rslip.params import Params
from rslip.robot import Robot
from rslip.rules import LEG_GUARD_EPS, MAX_RATE
from rslip.status import Status

TRIPOD_INDEX = {name: [JOINTS.index(j) for j in js] for name, js in TRIPODS.items()}
#: the default policy on the robot: the deadbeat refined on the batched engine (its root within
#: ~1e-10 rad of the accurate stride's Newton, far below what the hip servos resolve; each
#: decision about 3× cheaper)
ROBOT_POLICY = C.Policy("deadbeat", accurate=False)
#: tolerance (rtol = atol) of a planned stance's integration (the hip command is sampled from it
#: every STANCE_SAMPLE s)
STANCE_TOL = 1e-10
#: sample spacing of a planned stance's hip angle, s
STANCE_SAMPLE = 2.5e-4
#: the robot's deadbeat evaluates its β table within this of the target's β first, rad
DEADBEAT_WINDOW = C.DEADBEAT_WINDOW
#: points inside the table's bracket at which the robot's deadbeat evaluates its map (one engine call)
DEADBEAT_FINE = 15
#: offsets (fractions of the bracket) of the robot's deadbeat's refinement points about its estimate
_OFFSETS = np.array([-1e-2, -1e-4, -1e-6, -1e-8, 0.0, 1e-8, 1e-6, 1e-4, 1e-2])
#: the robot's deadbeat returns the secant root of a bracket this narrow, rad (measured within ~1e-12 rad
#: of the root, docs/control.md)
DEADBEAT_BRACKET = 1e-6
#: lanes of the compiled touchdown heights of the robot's deadbeat
HEIGHTS_LANES = 16
#: fixed RK4 steps (of STANCE_SAMPLE each) per call of the compiled stance planner
PLAN_CHUNK = 200
#: keys of a run's summary reported by :func:`compare`
KEYS = ("fell", "fall_time", "fall_cause", "fall_tilt_deg", "left_floor", "left_floor_time", "duration", "mean_speed",
        "model_speed", "speed_ratio", "flight_share", "model_flight_share", "periods_with_flight", "lateral_drift",
        "yaw_end_deg", "pitch_std_deg", "roll_std_deg", "wall_time", "real_time_factor")


#: a re-planned swing may command at most this multiple of the export's peak hip rate (see
#: :class:`TemplateController`)
SWING_RATE_FACTOR = 1.5
#: samples of a planned swing checked against the hip rate limit
SWING_SAMPLES = 64
#: on an identified map the deadbeat searches β within this of the map's β*, rad: the map is
#: fitted on strides within a degree or two of it, and beyond the fitted region its strides may
#: fail where the robot's do not (the first identified template, of the regulator's first law,
#: refused every β from 30° to 55° at a low-energy start, and the full table's only root, β = 16°,
#: felled the robot at once)
MAP_BETA_SPAN = math.radians(8.0)


def peak_hip_rate(gait: Gait) -> float:
    """The export's fastest hip rate over one leg cycle, rad/s (its swing's peak)."""
    t = np.linspace(0.0, 2 * gait.period, 2001)
    return float(np.max(np.abs(gait.leg(t, acceleration=True)[1])))


def swing_overshoot(q: np.ndarray, start, end) -> float:
    """How far a swing's angles ``q`` (rad) pass beyond its end angle ``end[0]`` in the leg's
    direction of turning (the sign of the end rate ``end[1]``, else of end − start), rad (0 if
    never). ``start``/``end``: (angle rad, rate rad/s, acceleration rad/s²)."""
    s = math.copysign(1.0, end[1]) if end[1] != 0 else math.copysign(1.0, end[0] - start[0])
    return max(0.0, float(np.max(s * (np.asarray(q, dtype=float) - end[0]))))


@dataclass
class _Stance:
    """A planned stance: start time [s], duration [s], its hip angle as ``fn(t) -> (q, q̇, q̈)``
    (before the cycle offset) and the lift-off state."""

    t0: float
    duration: float
    hip: Callable
    x_lo: np.ndarray


@built_once
def _planner(model: Model):
    """The compiled stance planner of ``model``: ``chunk(x0, p, h, beta, robot)`` takes PLAN_CHUNK
    classical RK4 steps of h (time unit of p) of the generated ``stance_ode`` from x0 and returns
    the states after each step (nx, PLAN_CHUNK), their lift-off guard (1, PLAN_CHUNK), leg guards
    (nl, PLAN_CHUNK) and anchor hip angle, rate and acceleration (the generated ``hip`` map; 1,
    PLAN_CHUNK each); ``step(x, p, h)`` is one step (its state and lift-off guard) and
    ``point(x, p, beta, robot)`` the guards and hip map at a state."""
    f, fn = model.fn.stance_ode, model.fn
    x, p = ca.SX.sym("x", model.nx), ca.SX.sym("p", fn.stance_ode.size1_in(1))
    h, beta, rob = ca.SX.sym("h"), ca.SX.sym("beta"), ca.SX.sym("robot", fn.hip.size1_in(3))
    def rk4(x, k1):
        k2 = f(x + h / 2 * k1, p)
        k3 = f(x + h / 2 * k2, p)
        k4 = f(x + h * k3, p)
        return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)

    # the accumulated state carries x and x' = f(x): a step's k1 is the previous step's end rate,
    # which the hip map needs there anyway (four right-hand sides per step)
    nx = model.nx
    z = ca.SX.sym("z", 2 * nx)
    x1 = rk4(z[:nx], z[nx:])
    d1 = f(x1, p)
    one = ca.Function(f"{model.name}_plan_step", [z, p, h, beta, rob],
                      [ca.vertcat(x1, d1), fn.liftoff_guard(x1, p)[0], fn.leg_guard(x1, p), *fn.hip(x1, d1, beta, rob)])
    acc = one.mapaccum(f"{model.name}_plan_acc", PLAN_CHUNK)
    X0, P, H, B, R = (ca.MX.sym(n, *a.shape)
                      for n, a in (("x0", x), ("p", p), ("h", h), ("beta", beta), ("robot", rob)))
    Z, *rest = acc(ca.vertcat(X0, f(X0, P)), ca.repmat(P, 1, PLAN_CHUNK), ca.repmat(H, 1, PLAN_CHUNK),
                   ca.repmat(B, 1, PLAN_CHUNK), ca.repmat(R, 1, PLAN_CHUNK))
    chunk = ca.Function(f"{model.name}_plan_chunk", [X0, P, H, B, R], [Z[:nx, :], *rest])
    xs = rk4(x, f(x, p))
    step = ca.Function(f"{model.name}_plan_one", [x, p, h], [xs, *fn.liftoff_guard(xs, p)])
    xq = ca.SX.sym("xq", model.nx)
    point = ca.Function(f"{model.name}_plan_point", [xq, p, beta, rob],
                        [fn.liftoff_guard(xq, p)[0], fn.leg_guard(xq, p), *fn.hip(xq, f(xq, p), beta, rob)])
    return native(chunk), native(step), native(point)


def plan_stance(model: Model, params: Params, robot: Robot, x_td: np.ndarray, beta: float, *,
                h: float = STANCE_SAMPLE, t_max: float | None = None):
    """The stance from touchdown state x_td (shape (nx,)) at landing angle β [rad] on a fixed grid:
    classical RK4 with step h [s] (compiled, :func:`_planner`; its state agrees with the accurate
    stride's DOP853 at 1e-10 to ~1e-9, docs/control.md), the lift-off located by Newton on the
    length of the last step (:func:`_liftoff_in_step`). The hip command is sampled at the steps.

    Returns (times [s] from touchdown, shape (n,); hip angle, rate, acceleration at them, rad,
    rad/s, rad/s², shape (n,) each; the lift-off state, shape (nx,)), or None where the fixed grid
    is not to be trusted (a non-finite state, a leg guard at or below LEG_GUARD_EPS, a rate above
    MAX_RATE, no lift-off by ``t_max`` (default MAX_STANCE_TIME time units)): the caller then
    integrates the stance accurately (:func:`rslip.accurate.integrate_stance`).
    """
    chunk, step, point = _planner(model)
    p, r = params.vector(), robot_vector(model, robot)
    tu = params.time_scale
    t_max = MAX_STANCE_TIME * tu if t_max is None else t_max
    x0 = np.asarray(x_td, dtype=float).ravel()
    g0, lg0, q0, qd0, qdd0 = (float(np.ravel(a)[0]) if np.size(a) == 1 else a for a in point(x0, p, beta, r))
    rate_max = MAX_RATE / tu

    def fine(x, lg) -> bool:   # the accurate stance's singular-leg test, on the grid's states
        return bool(np.all(np.isfinite(x)) and np.min(lg) > LEG_GUARD_EPS and np.abs(x[model.rates]).max() <= rate_max)

    if not fine(x0, lg0):
        return None
    xs, qs, g_prev, x_prev, k0 = [x0[:, None]], [np.array([[q0], [qd0], [qdd0]])], g0, x0, 0
    while k0 * h < t_max:
        X, G, LG, Q, QD, QDD = chunk(x_prev, p, h, beta, r)
        G = G.ravel()
        ok = (np.isfinite(X).all(axis=0) & (LG.min(axis=0) > LEG_GUARD_EPS)
              & (np.abs(X[model.rates]).max(axis=0) <= rate_max))
        gp = np.concatenate([[g_prev], G[:-1]])
        cross = np.flatnonzero((gp < 0) & (G >= 0))
        bad = np.flatnonzero(~ok)
        k = int(cross[0]) if cross.size else PLAN_CHUNK
        if bad.size and bad[0] < k:  # a failure before the lift-off, or at its step: not on this grid
            return None
        if not cross.size:
            xs.append(X)
            qs.append(np.vstack([Q, QD, QDD]))
            g_prev, x_prev, k0 = float(G[-1]), X[:, -1], k0 + PLAN_CHUNK
            continue
        xa = X[:, k - 1] if k > 0 else x_prev
        d, x_lo = _liftoff_in_step(step, xa, p, h, float(gp[k]), float(G[k]))
        _, lg, ql, qdl, qddl = point(x_lo, p, beta, r)
        if not fine(x_lo, lg):
            return None
        xs.append(X[:, :k])
        qs.append(np.vstack([Q[:, :k], QD[:, :k], QDD[:, :k]]))
        n = sum(a.shape[1] for a in xs)
        t = np.append(np.arange(n) * h, (n - 1) * h + d)
        hq = np.hstack(qs + [np.array([[float(ql[0, 0])], [float(qdl[0, 0])], [float(qddl[0, 0])]])])
        if d < 1e-3 * h and n > 1:  # a sliver of a last interval: drop the knot before it
            t, hq = np.delete(t, n - 1), np.delete(hq, n - 1, axis=1)
        return t, hq[0], hq[1], hq[2], x_lo
    return None


@built_once
def _heights_fn(model: Model):
    """``touchdown_height`` compiled on :data:`HEIGHTS_LANES` landing angles at once."""
    f = model.fn.touchdown_height
    B, P = ca.MX.sym("beta", 1, HEIGHTS_LANES), ca.MX.sym("p", f.size1_in(1))
    return native(ca.Function(f"{model.name}_heights{HEIGHTS_LANES}", [B, P],
                              [f.map(HEIGHTS_LANES)(B, ca.repmat(P, 1, HEIGHTS_LANES))]))


def _heights(model: Model, params: Params, beta: np.ndarray) -> np.ndarray:
    """touchdown_height(β) of the landing angles β (rad, shape (m,)), shape (m,): as
    :func:`rslip.control.touchdown_heights`, in compiled calls of :data:`HEIGHTS_LANES` lanes."""
    f, p, m = _heights_fn(model), params.vector(), beta.size
    out = np.empty(m)
    for i in range(0, m, HEIGHTS_LANES):
        b = np.full(HEIGHTS_LANES, beta[i])
        b[:min(HEIGHTS_LANES, m - i)] = beta[i:i + HEIGHTS_LANES]
        out[i:i + HEIGHTS_LANES] = f(b, p)[0].ravel()[:min(HEIGHTS_LANES, m - i)]
    return out


@built_once(maxsize=64)
def _gait_target(model: Model, params: Params, v: float, alpha: float, beta: float) -> C.Target:
    """:func:`rslip.control.target_from_fixed_point`, computed once per gait in a process (a
    frozen result of frozen inputs; ~0.1 s each, a twentieth of a 20 s closed-loop run)."""
    return C.target_from_fixed_point(model, params, v, alpha, beta)


def _inverse_cubic(x: np.ndarray, f: np.ndarray) -> float | None:
    """The root of f by Lagrange interpolation of x as a function of f through four points
    (shape (4,)), or None unless f is finite and strictly monotonic there."""
    if x.size != 4 or not np.all(np.isfinite(f)):
        return None
    df = np.diff(f)
    if not (np.all(df > 0) or np.all(df < 0)):
        return None
    root = 0.0
    for i in range(4):
        w = 1.0
        for k in range(4):
            if k != i:
                w *= (0.0 - f[k]) / (f[i] - f[k])
        root += w * x[i]
    return float(root)


def _liftoff_in_step(step, xa: np.ndarray, p: np.ndarray, h: float, ga: float, gb: float) -> tuple[float, np.ndarray]:
    """The length d ∈ [0, h] of the RK4 step from xa whose end is on the lift-off guard (ga < 0 ≤ gb
    at its two ends), and that end state: Newton on d with the guard's rate (``step`` returns the
    state, the guard and its time rate), kept inside the shrinking bracket (a secant step where
    Newton leaves it); converged when |guard| ≤ 1e-15 or the bracket is below 1e-15 h."""
    lo, hi, g_lo, g_hi = 0.0, h, ga, gb
    d = h * ga / (ga - gb)
    x = xa
    for _ in range(30):
        x, g, rate = step(xa, p, d)
        g, rate = float(g[0, 0]), float(rate[0, 0])
        if g < 0:
            lo, g_lo = d, g
        else:
            hi, g_hi = d, g
        if abs(g) <= 1e-15 or hi - lo <= 1e-15 * h:
            break
        nd = d - g / rate if rate != 0 else math.nan
        d = nd if lo < nd < hi else lo - g_lo * (hi - lo) / (g_hi - g_lo)
    return d, np.asarray(x, dtype=float).ravel()


@dataclass(frozen=True)
class StrideMap:
    """A stride map for the policy: a template's (model, parameters) and the touchdown speed
    (m/s) of its target: the landing angle whose stride returns the gait's α at that speed
    (:func:`rslip.control.target_at_speed`), e.g. a template identified from the robot at the
    robot's own touchdown speed."""

    model: Model
    params: Params
    speed: float


def check_map(gait: Gait, model: Model, params: Params) -> None:
    """ValueError unless ``model``'s landing angle is the gait's: the same touchdown height at
    the gait's β (1e-9 relative). A map's β is commanded to the robot as the gait model's β, so a
    template with another landing-angle convention or geometry (a SLIP against the R-SLIP's
    rim) would be silently misused."""
    h_map = float(C.touchdown_heights(model, params, gait.beta)[0])
    h_gait = float(C.touchdown_heights(gait.model, gait.params, gait.beta)[0])
    if not abs(h_map - h_gait) <= 1e-9 * abs(h_gait):
        raise ValueError(f"model {model.name}: its touchdown height at beta = {math.degrees(gait.beta):.4g} deg is "
                         f"{h_map:.6g}, the gait model {gait.model.name}'s is {h_gait:.6g}: its landing angle is not "
                         "the gait's")


class TemplateController:
    """The feedback command of :func:`rslip.hexapod.simulate.simulate` (``command(t, model, data)``).

    Each stance is planned on the fixed RK4 grid of :func:`plan_stance` (``fast_plan``, the
    default), or where that grid is not to be trusted, and with ``fast_plan = False``, by the
    accurate stride's DOP853 at :data:`STANCE_TOL` (the planner before issue 17's speed-up).
    The engine's deadbeat (the default policy) is found in a few batched engine calls about the
    target (``fast_deadbeat``, :meth:`_deadbeat`), or with ``fast_deadbeat = False`` by
    :func:`rslip.control.choose` over the whole table.

    Args:
        gait: the exported nominal gait (its template, parameters and robot).
        policy: the landing-angle policy (:class:`rslip.control.Policy`).
        spec: the simulated hexapod's modelling choices (the estimate reads only the robot's geometry).
        terrain_map: the floor as the robot perceives it, or None (blind).
        max_hip_rate: the fastest hip rate a re-planned swing may command, rad/s: a swing that
            would exceed it falls back to the nominal stride (``swing_limited`` in the decision).
            Default :data:`SWING_RATE_FACTOR` × the export's own peak hip rate; ``math.inf``: no
            limit (the controller before issue 17 item 6, whose swings reached 110,000°/s).
        map: the stride map the policy inverts (:class:`StrideMap`, e.g. a template identified
            from the robot, :mod:`rslip.identify`); default the gait's own template and its gait.
            The stances are still planned on the gait's template. On such a map the deadbeat
            searches β within :data:`MAP_BETA_SPAN` of the map's β* (no root there: the β whose
            α' is nearest the target; every β there failing: the nominal stride).
    """

    fast_plan: bool = True
    fast_deadbeat: bool = True
    #: each tripod's placeholder swing is re-timed at its lift-off to the touchdown then expected
    #: (False: the nominal timing, the controller before the fix)
    retime_placeholder: bool = True
    last_overshoot: float = 0.0

    def __init__(self, gait: Gait, policy: C.Policy = ROBOT_POLICY, spec: HexapodSpec = HexapodSpec(),
                 terrain_map: HeightField | None = None, max_hip_rate: float | None = None,
                 map: StrideMap | None = None):
        self.gait, self.policy, self.spec, self.terrain_map = gait, policy, spec, terrain_map
        self.max_hip_rate = (SWING_RATE_FACTOR * peak_hip_rate(gait) if max_hip_rate is None
                             else float(max_hip_rate))
        self.model, self.prm, self.robot = gait.model, gait.params, gait.robot
        self.p = self.prm.vector()
        self.target = _gait_target(self.model, self.prm, gait.speed, gait.alpha, gait.beta)
        self.engine = C.BatchEngine(self.model, self.prm)
        if map is None:
            self.map_model, self.map_prm = self.model, self.prm
            self.map_target, self.map_engine = self.target, self.engine
        else:
            check_map(gait, map.model, map.params)
            self.map_model, self.map_prm = map.model, map.params
            self.map_target = C.target_at_speed(map.model, map.params, map.speed, gait.alpha, gait.beta)
            self.map_engine = C.BatchEngine(map.model, map.params)
            b = self.map_target.beta   # the deadbeat's table near the map's β* (MAP_BETA_SPAN)
            near = policy.table[np.abs(policy.table - b) <= MAP_BETA_SPAN]
            self.policy = dataclasses.replace(policy, table=np.unique(np.concatenate([near, [b]])))
        # the nominal touchdown's hip angle, rate and acceleration (the placeholder swings' end)
        self._nominal = tuple(float(a[0]) for a in hip_angles(self.model, self.prm, self.robot, gait.beta,
                                                               gait.touchdown_state))
        T, Ts = gait.period, gait.stance_time
        # per tripod: list of (start time, fn(t) -> (q, qd, qdd)); the last one started applies
        self.plan = {"A": [(-math.inf, lambda t: gait.leg(t, acceleration=True))],
                     "B": [(-math.inf, lambda t: gait.leg(t - T, acceleration=True))]}
        self.cycles = {"A": 0, "B": -1}   # completed touchdowns − 1 (B's first touchdown is at T)
        self.next_event = ("A", Ts)        # (stance tripod, its planned lift-off time)
        self.decisions: list[dict] = []
        self._window: tuple | None = None   # (the policy's table, its window's touchdown heights)
        self._ids: dict[str, tuple[int, int]] = {}
        self._lo: dict[str, tuple] = {}   # per tripod: its planned lift-off (s), hip state there, offset
        cx, cz = rim_center(self.robot)
        self._center_local = np.array([cx, 0.0, cz])

    # -- the command ------------------------------------------------------------------------------
    def __call__(self, t: float, model, data):
        X, t_lo = self.next_event
        if t >= t_lo:
            self._decide(X, t_lo, model, data)
        q, qd = np.zeros(6), np.zeros(6)
        for name, idx in TRIPOD_INDEX.items():
            q[idx], qd[idx], _ = self._eval(name, t)
        return q, qd

    def _eval(self, name, t):
        fn = next(f for t0, f in reversed(self.plan[name]) if t >= t0)
        return tuple(float(np.ravel(a)[0]) for a in fn(np.array([t])))

    def block(self, times: np.ndarray, model, data) -> np.ndarray:
        """The hip angle commands [rad] at the control instants ``times`` [s] (ascending; the
        state in ``data`` is the one before the first), shape (m, 6): first the decision, if the
        first instant reaches the planned lift-off; then the plan at the instants before the next
        decision (m ≥ 1; :func:`rslip.hexapod.simulate.simulate` asks again from there)."""
        times = np.asarray(times, dtype=float)
        X, t_lo = self.next_event
        if times[0] >= t_lo:
            self._decide(X, t_lo, model, data)
        m = max(1, int(np.searchsorted(times, self.next_event[1], side="left")))
        ts = times[:m]
        q = np.zeros((m, 6))
        for name, idx in TRIPOD_INDEX.items():
            starts = np.array([p[0] for p in self.plan[name]])
            piece = np.searchsorted(starts, ts, side="right") - 1
            col = np.zeros(m)
            for k in np.unique(piece):
                sel = piece == k
                col[sel] = np.ravel(self.plan[name][k][1](ts[sel])[0])
            q[:, idx] = col[:, None]
        return q

    # -- estimation -------------------------------------------------------------------------------
    def estimate(self, model, data, tripod: str) -> tuple[float, float, float]:
        """(z, xd, zd): hip height above the stance feet (leg kinematics), forward and vertical
        body velocity (IMU), m and m/s."""
        zs = [data.xpos[self._body(model, j)[1]][2] - self._foot(model, data, j)[2] for j in TRIPODS[tripod]]
        return float(np.mean(zs)), float(data.qvel[0]), float(data.qvel[2])

    def _body(self, model, joint):
        tag = LEG_TAGS[joint]
        if tag not in self._ids:
            self._ids[tag] = (model.body(f"arc_{tag}").id, model.body(f"leg_{tag}").id)
        return self._ids[tag]

    def _foot(self, model, data, joint) -> np.ndarray:
        """The rim's lowest point of a leg (world, m): r below its centre (leg kinematics)."""
        arc, _ = self._body(model, joint)
        centre = data.xpos[arc] + data.xmat[arc].reshape(3, 3) @ self._center_local
        return centre - np.array([0.0, 0.0, self.robot.radius])

    def _foothold_step(self, model, data, X, Y, flight, beta) -> float:
        """The perceived floor under Y's next footholds minus under X's feet, m: Y's hips one
        predicted flight ahead, the contact r cos β before them."""
        z, xd, zd = flight
        g = self.prm.gravity
        hb = float(C.touchdown_heights(self.model, self.prm, beta)[0])
        ok, t_down, _ = fl.descent(z, zd, g, hb)
        t_f = float(t_down) if ok else self.gait.flight_time
        ahead = np.array([xd * t_f + self.robot.radius * math.cos(beta), 0.0])
        assert self.terrain_map is not None  # called only with a map
        here = [floor_height(self.terrain_map, *self._foot(model, data, j)[:2]) for j in TRIPODS[X]]
        there = [floor_height(self.terrain_map, *(data.xpos[self._body(model, j)[1]][:2] + ahead)) for j in TRIPODS[Y]]
        return float(np.mean(there) - np.mean(here))

    # -- the decision at a lift-off ---------------------------------------------------------------
    def _choose(self, flight) -> float:
        if self.fast_deadbeat and self.policy.kind == "deadbeat" and not self.policy.accurate:
            beta = self._deadbeat(flight)
            if beta is not None:
                return beta
        ch = C.choose(self.map_model, self.map_prm, self.map_target, self.policy, np.array([[*flight, 0.0]]),
                      engine=self.map_engine)
        return float(ch.beta[0])

    def _next_alpha(self, flight, beta: np.ndarray, heights: np.ndarray | None = None) -> np.ndarray:
        """The map's next observed α [rad] of one flight (z, xd, zd) at each landing angle β (rad,
        shape (m,); ``heights``: their touchdown heights, if known), on its engine (NaN where the
        stride fails)."""
        m, t = beta.size, self.map_target
        z, xd, zd = (np.full(m, float(a)) for a in flight)
        hb = _heights(self.map_model, self.map_prm, beta) if heights is None else heights
        return C._next_alpha_engine(self.map_engine, self.map_prm.gravity, z, xd, zd, np.zeros(m), beta, hb, t.height)

    def _deadbeat(self, flight) -> float | None:
        """The engine's deadbeat β (:func:`rslip.control.deadbeat` with ``accurate=False``: the root
        of the map's next α = the target's in the table's sign change nearest the target's β) of one
        flight in two batched engine calls, or None where only the full search decides (the caller
        then runs it).

        The policy's table is evaluated within :data:`DEADBEAT_WINDOW` of the target's β; its
        sign change nearest the target is the full table's when it lies nearer than any the
        window leaves out (otherwise None). The bracket is then evaluated at
        :data:`DEADBEAT_FINE` equally spaced points inside it (1/16° apart with the 1° table),
        and the root estimated by inverse cubic interpolation through the four points about its
        sign change (the secant where they are not monotonic). Then each call evaluates the
        estimate and points at 1e-2, 1e-4, 1e-6 and 1e-8 of the bracket either side of it and
        keeps the tightest sign change, until a point's residual is at most
        :data:`rslip.control.DEADBEAT_TOL` (the full search's test) or the bracket is below
        :data:`DEADBEAT_BRACKET` (its secant root). Measured within ~1e-12 rad of the full
        search's Illinois root on the engine (docs/control.md). A failing stride inside the
        bracket, or more than one sign change in it: None."""
        t, table = self.map_target, np.asarray(self.policy.table, dtype=float)
        guess = t.beta
        span = C.table_window(table, guess, DEADBEAT_WINDOW)
        if span is None:
            return None
        i0, i1 = span
        win = table[i0:i1 + 1]
        if self._window is None or self._window[0] is not self.policy.table:
            self._window = (self.policy.table, C.touchdown_heights(self.map_model, self.map_prm, win))
        r = self._next_alpha(flight, win, self._window[1]) - t.alpha
        jt = C.nearest_bracket(table, r, guess, i0)     # the whole table's bracket, or None
        if jt is None:
            return None
        j = jt - i0
        a, b, fa, fb = float(win[j]), float(win[j + 1]), float(r[j]), float(r[j + 1])
        for x, fx in ((a, fa), (b, fb)):
            if abs(fx) <= C.DEADBEAT_TOL:
                return x
        xx = np.linspace(a, b, DEADBEAT_FINE + 2)
        fp = self._next_alpha(flight, xx[1:-1]) - t.alpha
        if not np.all(np.isfinite(fp)):
            return None
        ff = np.concatenate([[fa], fp, [fb]])
        k = np.flatnonzero(ff[:-1] * ff[1:] <= 0)
        if k.size != 1:   # a fold inside the bracket: the full search decides
            return None
        k0 = int(k[0])
        xs = _inverse_cubic(xx[k0 - 1:k0 + 3], ff[k0 - 1:k0 + 3]) if 1 <= k0 <= xx.size - 3 else None
        a, b, fa, fb = float(xx[k0]), float(xx[k0 + 1]), float(ff[k0]), float(ff[k0 + 1])
        for _ in range(8):   # the multi-point secant about the estimate
            if xs is None or not a < xs < b:
                xs = a - fa * (b - a) / (fb - fa) if fb != fa else 0.5 * (a + b)
            if b - a <= DEADBEAT_BRACKET:
                return xs
            pts = np.unique(np.clip(xs + (b - a) * _OFFSETS, a, b))
            pts = pts[(pts > a) & (pts < b)]
            fp = self._next_alpha(flight, pts) - t.alpha
            if not np.all(np.isfinite(fp)):
                return None
            xx, ff = np.concatenate([[a], pts, [b]]), np.concatenate([[fa], fp, [fb]])
            ok = np.flatnonzero(np.abs(ff) <= C.DEADBEAT_TOL)
            if ok.size:
                return float(xx[ok[np.argmin(np.abs(ff[ok]))]])
            k = np.flatnonzero(ff[:-1] * ff[1:] < 0)
            if not k.size:
                return None
            k0 = int(k[np.argmin(xx[k + 1] - xx[k])])
            a, b, fa, fb = float(xx[k0]), float(xx[k0 + 1]), float(ff[k0]), float(ff[k0 + 1])
            xs = None
        return None

    def _decide(self, X: str, t_lo: float, model, data):
        Y = "B" if X == "A" else "A"
        g = self.prm.gravity
        z, xd, zd = self.estimate(model, data, X)
        beta = self._choose((z, xd, zd))
        step = 0.0
        if self.terrain_map is not None and math.isfinite(beta):
            step = self._foothold_step(model, data, X, Y, (z, xd, zd), beta)
            z -= step
            beta = self._choose((z, xd, zd))
        ok_obs, _, a_obs = C.descending_crossing(g, z, xd, zd, -np.inf, self.target.height)
        rec = {"t": t_lo, "tripod": Y, "z": z, "xd": xd, "zd": zd, "step": step,
               "observed_alpha_deg": math.degrees(float(a_obs)) if ok_obs else None,
               "beta_deg": math.degrees(beta) if math.isfinite(beta) else None, "fallback": False}
        stance = None
        if math.isfinite(beta):
            hb = float(self.model.native("touchdown_height")(beta, self.p)[0][0, 0])
            ok, v, a = C.descending_crossing(g, z, xd, zd, 0.0, hb)
            if ok and 0 < a < math.pi / 2:
                t_f = float(fl.descent(z, zd, g, hb)[1])
                v_plan = math.sqrt(max(2 * (self.target.energy - g * hb), 1e-12))   # the target's energy
                stance = self._stance(v_plan, float(a), beta, t_lo + t_f)
                rec.update(touchdown_alpha_deg=math.degrees(float(a)), touchdown_speed=float(v), flight_time=t_f)
        if stance is None:  # the nominal stride: the fixed point's touchdown one flight time later
            rec["fallback"] = True
            stance = self._stance(self.gait.speed, self.gait.alpha, self.gait.beta, t_lo + self.gait.flight_time)
        assert stance is not None  # the gait's own touchdown has a stance
        off = -2 * math.pi * (self.cycles[Y] + 1)
        # Y's swing, re-planned from its current command to the new touchdown
        swing, rate = self._swing(Y, t_lo, stance, off)
        rec["swing_peak_rate_deg_s"] = math.degrees(rate)
        rec["swing_limited"] = False
        if rate > self.max_hip_rate and not rec["fallback"]:   # the hip cannot get there in time
            rec.update(fallback=True, swing_limited=True)
            stance = self._stance(self.gait.speed, self.gait.alpha, self.gait.beta, t_lo + self.gait.flight_time)
            assert stance is not None
            swing, rate = self._swing(Y, t_lo, stance, off)
            rec["swing_peak_rate_deg_s"] = math.degrees(rate)
        rec["swing_overshoot_deg"] = math.degrees(self.last_overshoot)
        self.decisions.append(rec)
        self.cycles[Y] += 1
        t_end = stance.t0 + stance.duration

        def stance_fn(t, st=stance, off=off):
            q, qd, qdd = st.hip(t)
            return q + off, qd, qdd

        # after the stance: a placeholder swing to the nominal next touchdown (re-planned later)
        q_lo = tuple(float(a[0]) for a in stance.hip(np.array([t_end])))
        start = (q_lo[0] + off, *q_lo[1:])
        t_next = t_end + self.gait.stance_time + 2 * self.gait.flight_time
        self._lo[Y] = (t_end, start, off)
        self.plan[Y] = ([p for p in self.plan[Y] if p[0] < t_lo] + [(t_lo, swing), (stance.t0, stance_fn)]
                        + self._placeholder(t_end, start, off, t_next))
        # X has just lifted off: its placeholder swing is re-timed to the touchdown now expected, one
        # flight (the one just predicted) after Y's planned lift-off (the nominal timing assumes the
        # template's stance and flight; the robot's flights run up to ~35 ms longer, and a swing
        # timed for the nominal one arrives near its touchdown angle too early)
        if self.retime_placeholder and self._lo.get(X) is not None and self._lo[X][0] <= t_lo:
            t0x, startx, offx = self._lo[X]
            t_f = self.gait.flight_time if rec["fallback"] else float(rec.get("flight_time", self.gait.flight_time))  # type: ignore[arg-type]
            t_nx = max(t_end + t_f, t0x + 1e-3)
            rec["placeholder_shift"] = t_nx - (t0x + self.gait.stance_time + 2 * self.gait.flight_time)
            self.plan[X] = [p for p in self.plan[X] if p[0] < t0x] + self._placeholder(t0x, startx, offx, t_nx)
        self.next_event = (Y, t_end)

    def _placeholder(self, t_end: float, start, off: float, t_next: float) -> list:
        """The placeholder swing from a stance's end (time s, hip state ``start`` with the cycle
        offset ``off``) to the nominal touchdown at ``t_next`` (s), then turning on at its rate: the
        plan's pieces [(start time, fn)]."""
        nominal = self._nominal
        q_next = nominal[0] + off - 2 * math.pi
        after = quintic(t_end, t_next, start, (q_next, nominal[1], nominal[2]))
        hold_rate = nominal[1]

        def hold(t):
            t = np.asarray(t, dtype=float)
            return q_next + hold_rate * (t - t_next), np.full(t.shape, hold_rate), np.zeros(t.shape)

        return [(t_end, after), (t_next, hold)]

    def _swing(self, Y: str, t_lo: float, stance: _Stance, off: float):
        """Y's swing from its command at ``t_lo`` to the stance's first hip state (the quintic) and
        its peak hip rate, rad/s; ``self.last_overshoot``: how far it passes beyond the touchdown
        angle, rad (:func:`swing_overshoot`)."""
        q_td = tuple(float(a[0]) for a in stance.hip(np.array([stance.t0])))
        start, end = self._eval(Y, t_lo), (q_td[0] + off, *q_td[1:])
        swing = quintic(t_lo, stance.t0, start, end)
        q, qd, _ = swing(np.linspace(t_lo, stance.t0, SWING_SAMPLES))
        self.last_overshoot = swing_overshoot(q, start, end)
        return swing, float(np.max(np.abs(qd)))

    def _stance(self, v, alpha, beta, t0) -> _Stance | None:
        x_td = self.model.native("touchdown")(v, alpha, beta, self.p)[0].ravel()
        plan = plan_stance(self.model, self.prm, self.robot, x_td, beta) if self.fast_plan else None
        if plan is not None:
            u, q, qd, qdd, x_lo = plan
            t_lo = float(u[-1])
        else:  # the accurate stance (DOP853 at STANCE_TOL), sampled every STANCE_SAMPLE s
            tu = self.prm.time_scale
            status, t_lo, x_lo, sol = integrate_stance(self.model, self.p, x_td, t_max=MAX_STANCE_TIME * tu,
                                                       time_unit=tu, dense=True, rtol=STANCE_TOL, atol=STANCE_TOL)
            if status != Status.OK:
                return None
            n = max(2, int(math.ceil(t_lo / STANCE_SAMPLE)) + 1)
            u = np.linspace(0.0, float(t_lo), n)
            q, qd, qdd = hip_angles(self.model, self.prm, self.robot, beta, sol(u))
        tk = t0 + u

        def hip(t):
            t = np.clip(np.atleast_1d(np.asarray(t, dtype=float)), tk[0], tk[-1])
            a, ad = hermite(t, tk, q[:, None], qd[:, None])
            return a[:, 0], ad[:, 0], np.interp(t, tk, qdd)

        return _Stance(t0, float(t_lo), hip, np.asarray(x_lo, dtype=float))


@dataclass
class ControlRun:
    """A hexapod run under feedback: the simulation, the controller's decisions, the gait and the
    policy's target gait (on its stride map)."""

    run: HexapodRun
    decisions: list = field(default_factory=list)
    gait: Gait | None = None
    target: C.Target | None = None


def _simulate(gait: Gait, duration: float, **kw) -> HexapodRun:
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "gait.csv"
        write_gait(gait, path)
        return simulate(path, duration, **kw)


def simulate_closed_loop(gait: Gait, duration: float, *, floor: HeightField | None = None,
                         policy: C.Policy = ROBOT_POLICY, spec: HexapodSpec = HexapodSpec(),
                         log_every: int = 3, perceive: bool = False, max_hip_rate: float | None = None,
                         map: StrideMap | None = None) -> ControlRun:
    """Run the hexapod for ``duration`` s from the gait's initial state under the feedback command
    (``perceive``: the controller knows the floor; ``max_hip_rate``: rad/s; ``map``: the stride map
    the policy inverts; see :class:`TemplateController`)."""
    ctl = TemplateController(gait, policy, spec, floor if perceive else None, max_hip_rate=max_hip_rate, map=map)
    return simulate_with(gait, duration, ctl, floor=floor, spec=spec, log_every=log_every)


def simulate_with(gait: Gait, duration: float, controller: TemplateController, *, floor: HeightField | None = None,
                  spec: HexapodSpec = HexapodSpec(), log_every: int = 3) -> ControlRun:
    """Run the hexapod for ``duration`` s from the gait's initial state under ``controller`` (a
    :class:`TemplateController` or a subclass, e.g. :class:`rslip.robot_map.ProbeController`)."""
    run = _simulate(gait, duration, spec=spec, floor=floor, command=controller, log_every=log_every)
    return ControlRun(run, controller.decisions, gait, controller.map_target)


def simulate_open_loop(gait: Gait, duration: float, *, floor: HeightField | None = None,
                       spec: HexapodSpec = HexapodSpec(), log_every: int = 3) -> HexapodRun:
    """The open-loop export on the same floor (for comparison)."""
    return _simulate(gait, duration, spec=spec, floor=floor, log_every=log_every)


@dataclass
class Pair:
    """The export and the feedback on one floor: the gait, the floor, the open-loop run (or None)
    and the closed-loop run."""

    gait: Gait
    floor: HeightField | None
    open_loop: HexapodRun | None
    closed_loop: ControlRun


def floor_for(terrain: float, seed: int, speed: float, duration: float,
              width: float | None = None) -> HeightField | None:
    """The rough floor of a run at ``speed`` m/s for ``duration`` s: node heights uniform in
    ±terrain m (None, the flat plane, for terrain = 0), 2.5 times the run's distance long and
    ``width`` m wide (default :data:`~rslip.hexapod.terrain.FLOOR_WIDTH` or a fifth of the
    distance, whichever is more). The field's size, and so its heights for a seed, depend on the
    distance and the width."""
    distance = speed * duration
    w = max(FLOOR_WIDTH, 0.2 * distance) if width is None else float(width)
    return rough_floor(terrain, seed=seed, length=max(40.0, 2.5 * distance), width=w) if terrain > 0 else None


def run_pair(model: Model, robot: Robot, speed: float, alpha: float, *, duration: float = 20.0, terrain: float = 0.0,
             seed: int = 0, open_loop: bool = True, policy: C.Policy = ROBOT_POLICY,
             perceive: bool = False, max_hip_rate: float | None = None, map: StrideMap | None = None,
             floor_width: float | None = None) -> Pair:
    """The open-loop export and the closed loop of the gait at (speed m/s, alpha rad) on a flat
    (terrain = 0) or rough floor (node heights uniform in ±terrain m on a 0.1 m grid,
    :func:`rslip.hexapod.terrain.rough_floor` with ``seed``, 2.5 times the run's distance long and
    ``floor_width`` m wide, default :data:`~rslip.hexapod.terrain.FLOOR_WIDTH` or a fifth of the
    distance, whichever is more: the robot drifted sideways by up to 7 % of its distance on ±4 mm
    floors, and by up to 7.75 m in 20 s on ±17.5 mm floors; :func:`floor_for`), ``duration`` s each."""
    gait = export_gait(model, robot, speed, alpha, cycles=2)
    floor = floor_for(terrain, seed, speed, duration, floor_width)
    op = simulate_open_loop(gait, duration, floor=floor) if open_loop else None
    cl = simulate_closed_loop(gait, duration, floor=floor, policy=policy, perceive=perceive, max_hip_rate=max_hip_rate,
                              map=map)
    return Pair(gait, floor, op, cl)


def compare(model: Model, robot: Robot, speed: float, alpha: float, *, duration: float = 20.0, terrain: float = 0.0,
            seed: int = 0, open_loop: bool = True, policy: C.Policy = ROBOT_POLICY,
            perceive: bool = False, max_hip_rate: float | None = None, map: StrideMap | None = None,
            floor_width: float | None = None, pair: Pair | None = None) -> dict:
    """:func:`run_pair` as a JSON-ready dict (speed m/s, angles deg, times s); ``pair``: the
    runs already made (the other arguments must be theirs); ``map`` (the policy's stride map,
    default the template's) is reported with its target gait."""
    pair = pair or run_pair(model, robot, speed, alpha, duration=duration, terrain=terrain, seed=seed,
                            open_loop=open_loop, policy=policy, perceive=perceive, max_hip_rate=max_hip_rate,
                            map=map, floor_width=floor_width)
    out: dict[str, Any]
    out = {"model": model.name, "robot": robot.name, "speed": speed, "alpha_deg": math.degrees(alpha),
           "beta_deg": math.degrees(pair.gait.beta), "duration": duration, "policy": policy.kind,
           "terrain": {"h": terrain, "unit": "m", "seed": seed, "perceived": perceive,
                       "spacing": None if pair.floor is None else pair.floor.spacing,
                       "bounds": None if pair.floor is None else list(pair.floor.bounds)}}
    if pair.open_loop is not None:
        out["open_loop"] = {k: pair.open_loop.summary.get(k) for k in KEYS}
    cl = pair.closed_loop
    if map is not None:
        mt = cl.target
        assert mt is not None  # a closed-loop run carries its target
        out["map"] = {"model": map.model.name, "params": map.params.as_dict(), "speed": map.speed,
                      "target_beta_deg": math.degrees(mt.beta),
                      "target_alpha_deg": math.degrees(mt.alpha), "target_speed": mt.v}
    out["closed_loop"] = {k: cl.run.summary.get(k) for k in KEYS}
    out["units"] = UNITS
    betas = [d["beta_deg"] for d in cl.decisions if d["beta_deg"] is not None]
    late = [d["observed_alpha_deg"] for d in cl.decisions
            if d["t"] >= cl.run.summary["duration"] / 2 and d["observed_alpha_deg"] is not None]
    out["closed_loop"].update(decisions=len(cl.decisions), fallbacks=sum(d["fallback"] for d in cl.decisions),
                              swing_limited=sum(d["swing_limited"] for d in cl.decisions),
                              swing_peak_rate_deg_s=max((d["swing_peak_rate_deg_s"] for d in cl.decisions),
                                                        default=None),
                              beta_deg_range=[min(betas), max(betas)] if betas else None,
                              observed_alpha_deg_second_half=({"mean": float(np.mean(late)), "std": float(np.std(late)),
                                                               "n": len(late)} if late else None))
    return out


_CAUSE = {"body_contact": "the body touched the floor", "tilted": "the body tilted past 45°"}


def summary_text(out: dict) -> str:
    """A few lines of :func:`compare`'s result."""
    lines = [f"hexapod {out['robot']} at {out['speed']:g} m/s, alpha {out['alpha_deg']:g}°, floor "
             f"±{out['terrain']['h']:g} m (seed {out['terrain']['seed']})"]
    for k in ("open_loop", "closed_loop"):
        if k in out:
            s = out[k]
            end = (f"fell at {s['fall_time']:.2f} s ({_CAUSE.get(s.get('fall_cause'), 'cause unknown')}, tilted "
                   f"{s['fall_tilt_deg']:.1f}°)" if s["fell"] else
                   f"left the floor at {s['left_floor_time']:.2f} s" if s["left_floor"] else "no fall")
            lines.append(f"  {k.replace('_', ' ')}: {end}, speed {s['mean_speed']:.3f} m/s (model "
                         f"{s['model_speed']:.3f}), flight share {s['flight_share']:.3f} (model "
                         f"{s['model_flight_share']:.3f}), lateral drift {s['lateral_drift']:+.3f} m, yaw "
                         f"{s['yaw_end_deg']:+.1f}°")
    return "\n".join(lines)
