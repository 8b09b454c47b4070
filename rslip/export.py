r"""Push a periodic gait of a template onto an RHex-style hexapod as six hip-angle commands.

The robot runs an alternating tripod gait (section 7, figure 10(b)): tripod A = {front-left,
middle-right, rear-left} and tripod B = {front-right, middle-left, rear-right}
(:data:`rslip.gaitfile.TRIPODS`). Each tripod is the model's single leg. Tripod A touches down
at t = 0 and tripod B one model period T later, so a leg's cycle lasts two model periods: one
model stance, then a swing that spans two model flights and one model stance, in which the leg
recirculates forward over the top.

Any model works that declares a hip map and a robot mapping (derive/models/<name>.py): its
generated ``hip(x, xdot, beta, robot) -> q, qd, qdd`` turns the stance state into the anchor's
hip angle (the R-SLIP leg's bar angle, see :mod:`rslip.hexapod.design` for the convention), and
``anchor_landing_angle(beta, robot)`` gives the anchor leg's landing angle of equal touchdown
geometry. The R-SLIP's map is q = θ (section 7: "the leg orientation with respect to the body is
equal to θ"); the SLIP's follows its leg angle ψ one to one, q = π − φ0 − β_R − (ψ − β_SLIP)
with β_SLIP = π/4 + β_R/2 (section 4.2). (Not chosen for the SLIP: following the contact → hip
line of the undeformed rolling rim, q = 3π/2 − φ0 − 2ψ, doubles the sweep to ~130° in the SLIP's
stance time; simulated, that robot fell within 0.3 s at all five gaits.)

The command never wraps: a leg's angle drops by exactly 2π per cycle, q(t + 2T) = q(t) − 2π,
and tripod B runs tripod A's profile one model period later, q_B(t) = q_A(t − T).

Leg profile over one cycle of a leg (u = time since its touchdown, 0 ≤ u < 2T):

* stance, 0 ≤ u ≤ T_s: the template's dense stance solution mapped by the hip map;
* swing, T_s ≤ u ≤ 2T (duration T_s + 2 T_f): a quintic in time from the lift-off angle, rate
  and acceleration to the next touchdown's angle − 2π, rate and acceleration, so angle, rate
  and acceleration are continuous at both phase switches.

Fixed point choice: of the periodic gaits f(α; β) = α at the given (v, α), the stable one if
there is one (the first stable one by β), else the first by β; the sidecar says which.

The initial body state is the first touchdown of tripod A: the hip height at which its
undeformed arcs just touch the floor (:func:`rslip.hexapod.design.touching_height`), the
touchdown velocity, level body. Files: :func:`write_gait` through :mod:`rslip.gaitfile`.
Library angles are radians; SI units throughout.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from rslip import __version__, gaitfile
from rslip.accurate import stride
from rslip.compiled import mapped
from rslip.gaitfile import JOINTS, TRIPOD_OF, TRIPODS
from rslip.hexapod.design import natural_angle, touching_height
from rslip.model import Model, available, load
from rslip.params import Params, positive, si_unit
from rslip.results import jsonable
from rslip.robot import Robot
from rslip.shooting import FixedPoint, fixed_points_given_alpha

#: the most samples a gait may hold unless the caller says otherwise (13 columns of 17 digits:
#: about 250 bytes a row in the CSV)
MAX_SAMPLES = 2_000_000
#: fewest samples per model stance
MIN_STANCE_SAMPLES = 10


class ExportError(ValueError):
    """A gait that cannot be built as asked; ``argument`` names the argument to change
    (``"model"``, ``"speed/alpha"``, ``"rate"``, ``"cycles/rate"``)."""

    def __init__(self, argument: str, message: str):
        super().__init__(message)
        self.argument = argument


def hip_map_models() -> tuple[str, ...]:
    """Names of the generated models that declare a hip map and a robot mapping."""
    return tuple(n for n in available() if load(n).hip_map is not None and load(n).has_robot)


def check_hip_map(model: Model) -> None:
    """:class:`ExportError` (one line, naming the models that have one) unless ``model`` declares a hip
    map and a robot mapping."""
    if model.hip_map is None or not model.has_robot:
        what = "hip map" if model.hip_map is None else "robot mapping"
        raise ExportError("model", f"model {model.name} declares no {what}, so its gaits cannot drive the robot; "
                         f"models with both: {', '.join(hip_map_models()) or 'none'}")


def robot_vector(model: Model, robot: Robot) -> np.ndarray:
    """The robot quantities the model's mapping reads (``model.robot_fields``), SI, shape (nr,)."""
    return np.array([float(getattr(robot, name)) for name, _, _ in model.robot_fields])


def hip_angles(model: Model, params: Params, robot: Robot, beta: float, X: np.ndarray):
    """The anchor hip angle of stance states X (shape (nx, N)) by the model's generated hip map.

    Returns (q, q̇, q̈), each shape (N,): rad, rad/s, rad/s².
    """
    X = np.asarray(X, dtype=float).reshape(model.nx, -1)
    n = X.shape[1]
    p = params.vector()
    Xd = np.asarray(mapped(model.fn.stance_ode, n)(X, p), dtype=float)
    out = mapped(model.fn.hip, n)(X, Xd, beta, robot_vector(model, robot))
    return tuple(np.asarray(a, dtype=float).ravel() for a in out)


# --- the swing: a quintic in time ---------------------------------------------------------------

def quintic(t0: float, t1: float, y0, y1):
    """The quintic on [t0, t1] (s) matching (angle, rate, acceleration) y0 at t0 and y1 at t1.

    Returns ``f(t) -> (q, q̇, q̈)``, vectorised over t (arrays like t).
    """
    h = t1 - t0
    p0, v0, a0 = y0
    p1, v1, a1 = y1
    # in s = (t − t0)/h ∈ [0, 1], derivatives scaled by h
    v0s, a0s, v1s, a1s = v0 * h, a0 * h * h, v1 * h, a1 * h * h
    c0, c1, c2 = p0, v0s, a0s / 2
    d = p1 - (c0 + c1 + c2)
    e = v1s - (c1 + 2 * c2)
    f = a1s - 2 * c2
    c = (c0, c1, c2, 10 * d - 4 * e + f / 2, -15 * d + 7 * e - f, 6 * d - 3 * e + f / 2)

    def fn(t):
        s = (np.asarray(t, dtype=float) - t0) / h
        q = c[0] + s * (c[1] + s * (c[2] + s * (c[3] + s * (c[4] + s * c[5]))))
        qd = c[1] + s * (2 * c[2] + s * (3 * c[3] + s * (4 * c[4] + s * 5 * c[5])))
        qdd = 2 * c[2] + s * (6 * c[3] + s * (12 * c[4] + s * 20 * c[5]))
        return q, qd / h, qdd / (h * h)

    return fn


# --- the gait -----------------------------------------------------------------------------------

@dataclass(frozen=True)
class Gait:
    """A tripod gait of six hip commands built from a template's periodic gait.

    Attributes:
        model: the template (a model with a hip map). params: its parameters of the robot (SI).
        robot: the robot (SI).
        speed: touchdown speed v, m/s. alpha: touchdown angle α, rad.
        beta: the template's landing angle, rad. beta_anchor: the anchor leg's landing angle of
            the same touchdown geometry, rad.
        fixed_point: the template's fixed point. choice: which fixed point was taken and why.
        candidates: all fixed points found at (v, α), as (β rad, stable) pairs.
        stance_time, flight_time, period: the template's T_s, T_f, T = T_s + T_f, s.
        mean_speed: the template's mean forward speed over a period, m/s.
        touchdown_state, liftoff_state: the template's stance state at both ends, shape (nx,).
        stance: the dense stance solution, ``stance(u)`` → state (nx, ...), u in [0, T_s] s.
        swing: the swing quintic ``swing(u) -> (q, q̇, q̈)``, u in [T_s, 2T] s.
        t: sample times, s, shape (N,). q, qd: hip angles [rad] and rates [rad/s] at t, shape
            (N, 6), columns in :data:`rslip.gaitfile.JOINTS` order.
        rate: samples per second. cycles: leg cycles (two model periods each) in the samples.
    """

    model: Model
    params: Params
    robot: Robot
    speed: float
    alpha: float
    beta: float
    beta_anchor: float
    fixed_point: FixedPoint
    choice: str
    candidates: tuple
    stance_time: float
    flight_time: float
    period: float
    mean_speed: float
    touchdown_state: np.ndarray = field(repr=False)
    liftoff_state: np.ndarray = field(repr=False)
    stance: Callable = field(repr=False)
    swing: Callable = field(repr=False)
    t: np.ndarray = field(repr=False)
    q: np.ndarray = field(repr=False)
    qd: np.ndarray = field(repr=False)
    rate: float = 1000.0
    cycles: int = 10

    @property
    def cycle_time(self) -> float:
        """A leg's cycle: two model periods, s."""
        return 2 * self.period

    @property
    def flight_share(self) -> float:
        """T_f / T of the template."""
        return self.flight_time / self.period

    @property
    def touchdown_angle(self) -> float:
        """The hip angle at touchdown, rad."""
        return float(self.leg(0.0)[0][0])

    def offset(self, joint: str) -> float:
        """Time of the first touchdown of ``joint``'s tripod, s (A: 0, B: T)."""
        return 0.0 if TRIPOD_OF[joint] == "A" else self.period

    def leg(self, u, *, acceleration: bool = False):
        """One leg's hip command at time u [s] since its first touchdown (any real u).

        Returns (q, q̇) [rad, rad/s] (and q̈ [rad/s²] with ``acceleration``), arrays of u's size.
        """
        u = np.atleast_1d(np.asarray(u, dtype=float))
        c = np.floor(u / self.cycle_time)
        w = np.clip(u - c * self.cycle_time, 0.0, self.cycle_time)
        q, qd, qdd = (np.empty_like(w) for _ in range(3))
        st = w <= self.stance_time
        if st.any():
            X = np.asarray(self.stance(w[st])).reshape(self.model.nx, -1)
            q[st], qd[st], qdd[st] = hip_angles(self.model, self.params, self.robot, self.beta, X)
        if (~st).any():
            q[~st], qd[~st], qdd[~st] = self.swing(w[~st])
        q = q - 2 * math.pi * c
        return (q, qd, qdd) if acceleration else (q, qd)

    def command(self, t):
        """All six hip commands at times t [s]: (q, q̇), each shape (len(t), 6), JOINTS order."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        pairs = [self.leg(t - self.offset(j)) for j in JOINTS]
        return np.column_stack([p[0] for p in pairs]), np.column_stack([p[1] for p in pairs])

    def phase_switches(self, t_end: float | None = None) -> dict:
        """Touchdown and lift-off times [s] of each tripod in [0, t_end] (default: the samples' span)."""
        t_end = float(self.t[-1]) if t_end is None else t_end
        out = {}
        for name in TRIPODS:
            tds = np.arange(0.0 if name == "A" else self.period, t_end + 1e-12, self.cycle_time)
            out[name] = {"touchdown": tds, "liftoff": (tds + self.stance_time)[tds + self.stance_time <= t_end]}
        return out

    def to_dict(self) -> dict:
        """JSON-ready: the gait's sidecar content (:func:`sidecar`; SI units, angles ``*_rad``
        and ``*_deg``), without the samples (:func:`write_gait` writes them)."""
        return jsonable(sidecar(self))

    def initial_state(self) -> dict:
        """Body state at the first touchdown (tripod A), SI: the hip height at which tripod A's
        undeformed arcs just touch the floor, the touchdown velocity, level body; hip angles."""
        q0, qd0 = self.command(np.array([0.0]))
        h_model = float(self.model.fn.touchdown_height(self.beta, self.params.vector()))
        return {
            "time": 0.0, "x": 0.0, "y": 0.0,
            "height": touching_height(self.robot, float(q0[0, 0])),
            "model_touchdown_height": h_model,
            "forward_velocity": self.speed * math.cos(self.alpha),
            "vertical_velocity": -self.speed * math.sin(self.alpha),
            "pitch": 0.0, "roll": 0.0, "yaw": 0.0,
            "hip_angles": dict(zip(JOINTS, q0[0].tolist())),
            "hip_rates": dict(zip(JOINTS, qd0[0].tolist())),
            "stance_tripod": "A",
        }


def sidecar(gait: Gait) -> dict:
    """The gait's JSON sidecar content (schema :data:`rslip.gaitfile.SCHEMA`; the file format
    adds the schema, the columns and the CSV name when writing)."""
    rob, fp = gait.robot, gait.fixed_point
    q_td, q_lo = float(gait.leg(0.0)[0][0]), float(gait.leg(gait.stance_time)[0][0])
    return {
        "generator": f"rslip {__version__}",
        "units": dict(gaitfile.UNITS),
        "joints": list(JOINTS),
        "tripods": {k: list(v) for k, v in TRIPODS.items()},
        "tripod_offset": gait.period,
        "first_touchdown": {"A": 0.0, "B": gait.period},
        "hip_angle_convention": gaitfile.HIP_ANGLE_CONVENTION,
        "rate_hz": gait.rate, "samples": int(gait.t.size), "cycles": gait.cycles, "duration": float(gait.t[-1]),
        "robot": {"name": rob.name, "mass": rob.mass, "body_length": rob.body_length, "body_width": rob.body_width,
                  "body_height": rob.body_height, "radius": rob.radius, "bar": rob.bar, "k_t": rob.k_t,
                  "leg_k_t": rob.k_t / 3, "g": rob.g, "phi0_rad": natural_angle(rob)},
        "model": {"name": gait.model.name, "label": gait.model.label, "params": gait.params.as_dict(),
                  "param_units": {s.name: si_unit(s.unit) for s in gait.model.params},
                  "describe": gait.params.describe(si=True)},
        "gait": {
            "template": gait.model.name, "speed": gait.speed,
            "alpha_rad": gait.alpha, "alpha_deg": math.degrees(gait.alpha),
            "beta_rad": gait.beta, "beta_deg": math.degrees(gait.beta),
            "beta_anchor_deg": math.degrees(gait.beta_anchor),
            "stance_time": gait.stance_time, "flight_time": gait.flight_time, "period": gait.period,
            "cycle_time": gait.cycle_time, "flight_share": gait.flight_share, "mean_speed": gait.mean_speed,
            "fixed_point": {"slope": fp.slope, "stable": fp.stable, "residual_rad": fp.residual, "choice": gait.choice,
                            "candidates": [{"beta_deg": math.degrees(b), "stable": s} for b, s in gait.candidates]},
            "hip_map": gait.model.hip_map,
        },
        "leg_profile": {
            "stance": "template stance mapped to the hip angle (see gait.hip_map), 0 <= u <= stance_time",
            "swing": "quintic in time matching angle, rate and acceleration at lift-off and at the next "
                     "touchdown (angle - 2 pi), stance_time <= u <= cycle_time",
            "touchdown_angle_rad": q_td, "liftoff_angle_rad": q_lo,
            "stance_sweep_rad": q_td - q_lo, "swing_sweep_rad": 2 * math.pi - (q_td - q_lo),
            "angle_step_per_cycle_rad": -2 * math.pi,
        },
        "initial_state": gait.initial_state(),
    }


def write_gait(gait: Gait, path) -> list[str]:
    """Write the gait's CSV ``path`` and its JSON sidecar (:func:`rslip.gaitfile.write`); returns both paths."""
    return gaitfile.write(path, gait.t, gait.q, gait.qd, sidecar(gait))


def pick(fps) -> tuple[FixedPoint, str]:
    """The fixed point to run (the first stable one by β, else the first) and why."""
    stable = [f for f in fps if f.stable]
    if stable:
        why = ("the only fixed point (stable)" if len(fps) == 1
               else f"the stable one of {len(fps)} fixed points" if len(stable) == 1
               else f"the first stable one (by beta) of {len(fps)} fixed points")
        return stable[0], why
    why = ("the only fixed point (unstable)" if len(fps) == 1
           else f"the first (by beta) of {len(fps)} unstable fixed points")
    return fps[0], why


def _check_counts(cycles, rate: float) -> int:
    if isinstance(cycles, bool) or not isinstance(cycles, (int, np.integer, float)) or int(cycles) != cycles \
            or cycles < 1:
        raise ValueError(f"cycles must be a positive whole number, got {cycles!r}")
    positive("rate", rate)
    return int(cycles)


def export_gait(model: Model, robot: Robot, speed: float, alpha: float, *, cycles: int = 10,
                rate: float = 1000.0, max_samples: int = MAX_SAMPLES) -> Gait:
    """Build the tripod gait of ``model`` at touchdown speed ``speed`` and angle ``alpha``.

    Args:
        model: a model that declares a hip map and a robot mapping (:func:`hip_map_models`).
        robot: the robot (SI); the model's parameters come from its robot mapping.
        speed: touchdown speed, m/s.
        alpha: touchdown angle, rad, in (0, π/2).
        cycles: leg cycles in the samples; one cycle is two model periods (each tripod one stance).
        rate: samples per second of the command.
        max_samples: cap on the samples (cycles · 2T · rate + 1), a bound on work and memory.

    Raises ValueError naming the argument for a bad number, and :class:`ExportError` (a
    ValueError whose ``argument`` says which) for a model without a hip map (naming those with
    one), no periodic gait at (speed, alpha), a rate too low to resolve the stance (fewer than 10
    samples) or more samples than ``max_samples``.
    """
    check_hip_map(model)
    speed = positive("speed", speed)
    cycles = _check_counts(cycles, rate)
    rate = float(rate)
    alpha = float(alpha)
    if not (math.isfinite(alpha) and 0 < alpha < math.pi / 2):
        raise ValueError(f"alpha must lie in (0, pi/2) rad, got {alpha!r}")
    params = Params.from_robot(model, robot)
    fps = fixed_points_given_alpha(model, params, speed, alpha)
    if not fps:
        raise ExportError("speed/alpha", f"no periodic {model.name} gait at speed {speed:g} m/s and alpha "
                                         f"{math.degrees(alpha):g} deg (no fixed point of the return map); "
                                         f"try another speed or alpha")
    fp, why = pick(fps)
    beta = fp.beta
    rv = robot_vector(model, robot)
    beta_anchor = float(np.asarray(model.fn.anchor_landing_angle(beta, rv)).ravel()[0])

    pv = params.vector()
    res = stride(model, params, speed, alpha, beta, dense=True)
    if not res.ok:  # pragma: no cover - a fixed point's stride succeeds
        raise ValueError(f"the {model.name} stride at the fixed point failed: {res.status}")
    x_td, x_lo, sol = res.touchdown_state, res.liftoff_state, res.stance
    assert x_lo is not None and res.liftoff is not None  # an ok stride lifts off
    t_s, t_f = float(res.stance_time), float(res.flight_time)
    T = t_s + t_f
    if rate * t_s < MIN_STANCE_SAMPLES:
        raise ExportError("rate", f"rate must give at least {MIN_STANCE_SAMPLES} samples per stance ({t_s:.4g} s): "
                                  f"at least {MIN_STANCE_SAMPLES / t_s:.0f} Hz, got {rate:g}")
    n = int(math.floor(cycles * 2 * T * rate + 1e-9)) + 1
    if n > max_samples:
        raise ExportError("cycles/rate", f"cycles and rate give {n} samples ({cycles} cycles of {2 * T:.4g} s at "
                                         f"{rate:g} Hz), more than the cap of {max_samples}; export fewer cycles or "
                                         f"a lower rate")
    # the template's mean forward speed over one period (touchdown to touchdown)
    x_td_rel = float(np.asarray(model.fn.com(x_td, pv)[0]).ravel()[0]) - float(model.fn.contact(x_td, pv))
    lo = res.liftoff
    mean_speed = (lo.x + lo.xd * t_f - x_td_rel) / T

    # stance ends, mapped to hip angles, for the swing's boundary conditions
    qe, qde, qdde = hip_angles(model, params, robot, beta, np.column_stack([x_td, x_lo]))
    swing = quintic(t_s, 2 * T, (qe[1], qde[1], qdde[1]), (qe[0] - 2 * math.pi, qde[0], qdde[0]))
    t = np.arange(n) / rate
    gait = Gait(model=model, params=params, robot=robot, speed=speed, alpha=alpha, beta=beta, beta_anchor=beta_anchor,
                fixed_point=fp, choice=why, candidates=tuple((f.beta, f.stable) for f in fps),
                stance_time=t_s, flight_time=t_f, period=T, mean_speed=float(mean_speed),
                touchdown_state=np.asarray(x_td, dtype=float), liftoff_state=np.asarray(x_lo, dtype=float),
                stance=lambda u: sol(np.asarray(u, dtype=float)), swing=swing, t=t, q=np.zeros((n, 6)),
                qd=np.zeros((n, 6)), rate=rate, cycles=cycles)
    q, qd = gait.command(t)
    gait.q[:] = q
    gait.qd[:] = qd
    return gait
