r"""Push a periodic gait of a template onto an RHex-style hexapod as six hip-angle commands.

The robot runs an alternating tripod gait (section 7, figure 10(b)): tripod A = {front-left,
middle-right, rear-left} and tripod B = {front-right, middle-left, rear-right}. Each tripod is
the model's single leg. Tripod A touches down at t = 0 and tripod B one model period T later,
so a leg's cycle lasts two model periods: one model stance, then a swing that spans two model
flights and one model stance, in which the leg recirculates forward over the top.

Hip angle (for every leg, in the body frame)
--------------------------------------------
An R-SLIP leg is a rigid bar of length l from the hip H to the torsion-spring point P_T on the
rim, then a rigid circular arc of radius r attached at P_T (its spring at rest when the rim
passes through H, cos φ0 = l/(2r))::

         ──── body (level) ────────  H (hip)            q: angle of the bar P_T → H from the
                                   ╱                       body's forward axis +x, positive
                                  ╱ l                      counter-clockwise in a side view
                                 ╱  q                      with x to the right and z up, i.e.
                          P_T ──┘-------  +x               a right-handed rotation about the
                         ╱  '.                             body's −y axis (y points left).
                        |  C  |   arc of radius r
                         '.__.'

The hip angle is q = θ, the R-SLIP's bar angle (generated/rslip.py), because the template's
mass is the hip and the body stays level (section 7: "the leg orientation with respect to the
body is equal to θ"). With the bar P_T → H vertical (P_T straight below the hip) q = π/2;
running forward the legs turn clockwise in that view, so q decreases. The command never wraps:
a leg's angle drops by exactly 2π per cycle, q(t + 2T) = q(t) − 2π, and tripod B runs tripod A's
profile one model period later, q_B(t) = q_A(t − T).

Leg profile over one cycle of a leg (u = time since its touchdown, 0 ≤ u < 2T)
-------------------------------------------------------------------------------
* stance, 0 ≤ u ≤ T_s: the template's stance, mapped to a hip angle (below). For the R-SLIP
  q(u) = θ(u) of the model's dense stance solution, to integration accuracy.
* swing, T_s ≤ u ≤ 2T (duration T_s + 2 T_f): a quintic in time from the lift-off angle, rate
  and acceleration to the next touchdown's angle − 2π, rate and acceleration, so angle, rate
  and acceleration are continuous at both phase switches.

Templates
---------
* ``"rslip"``: q = θ, q̇ = θ̇ (the R-SLIP's own periodic gait at speed v and touchdown angle α).
* ``"slip"``: the SLIP's periodic gait at the same speed and α, played on the same R-SLIP leg.
  The hip follows the SLIP leg angle ψ (from the horizontal, behind the foot) one to one,
  q̇ = −ψ̇, from the touchdown angle of equal touchdown geometry: the R-SLIP landing angle
  β_R with β_SLIP = π/4 + β_R/2 (section 4.2; the undeformed rim's contact → hip line then has
  the SLIP leg's angle), so ``q = π − φ0 − β_R − (ψ − β_SLIP)``. The hip sweeps the SLIP leg's
  stance angle, at the SLIP's nearly constant rate (figure 13). Not chosen: following the
  contact → hip line of the undeformed rolling rim through the whole stance (q = 3π/2 − φ0 − 2ψ,
  q̇ = −2ψ̇) doubles the sweep to ~130° in the SLIP's stance time, about twice the distance the
  body covers; simulated (rslip.hexapod) that robot fell within 0.3 s at all five gaits.
  The undeformed leg at the touchdown angle puts the hip at r (1 + sin β_R), lower than the
  SLIP's l0 sin β_SLIP; the initial state uses the robot's height (the legs just touch).

Fixed point choice: of the periodic gaits f(α; β) = α at the given (v, α), the stable one if
there is one (the first stable one by β), else the first by β; the sidecar says which.

Files: :func:`write_gait` writes ``NAME.csv`` (header row; time [s], one column per joint
[rad], then their rates [rad/s]) and the JSON sidecar ``NAME.json`` (schema
``rslip.gait`` version 1: units, joints, tripods, model parameters, the gait, the initial body
state at the first touchdown). Library angles are radians; the CLI takes degrees.
"""
from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from rslip import __version__
from rslip import params as P
from rslip.model import load
from rslip.stride import MAX_STANCE_TIME, integrate_stance, stride

SCHEMA = "rslip.gait"
SCHEMA_VERSION = 1

#: joint names in CSV column order
JOINTS = ("hip_front_left", "hip_middle_left", "hip_rear_left",
          "hip_front_right", "hip_middle_right", "hip_rear_right")
#: the two tripods; A touches down at t = 0, B one model period later
TRIPODS = {"A": ("hip_front_left", "hip_middle_right", "hip_rear_left"),
           "B": ("hip_front_right", "hip_middle_left", "hip_rear_right")}
TRIPOD_OF = {j: name for name, js in TRIPODS.items() for j in js}
#: SI units of model parameters by name
PARAM_UNITS_SI = {"m": "kg", "g": "m/s^2", "r": "m", "l": "m", "l0": "m", "k_t": "N m/rad", "k": "N/m"}

HIP_ANGLE_CONVENTION = (
    "q: angle of the bar from the spring point P_T to the hip, from the body's forward axis +x, "
    "counter-clockwise positive in a side view with x right and z up (right-handed about body -y); "
    "q = pi/2 with P_T straight below the hip; q decreases when running forward; R-SLIP stance: q = theta; "
    "no wrap: q(t + 2T) = q(t) - 2 pi; tripod B: q_B(t) = q_A(t - T)")


# --- template → hip-angle maps ----------------------------------------------------------------

@dataclass(frozen=True)
class HipMap:
    """How a template's stance state becomes a hip angle of the R-SLIP leg.

    ``fn`` takes the stance state x and its time derivative (shape (nx, N)) and
    returns (q, q̇, q̈), each shape (N,), rad, rad/s, rad/s²; ``fn(x, xdot, robot, beta)`` also
    gets the template's landing angle β (rad).
    """

    fn: Callable
    doc: str
    beta_rslip: Callable  # the template's landing angle -> the R-SLIP's of the same touchdown geometry, rad


def _hip_rslip(x, xdot, robot, beta):
    return x[0], x[2], xdot[2]


def _hip_slip(x, xdot, robot, beta_slip):
    # q_td = π − φ0 − β_R with β_R = 2 β_S − π/2 (equal touchdown geometry), then q̇ = −ψ̇
    phi0 = robot.rslip().phi0
    q_td = math.pi - phi0 - float(P.beta_rslip_from_slip(beta_slip))
    return q_td - (x[1] - beta_slip), -x[3], -xdot[3]


HIP_MAPS = {
    "rslip": HipMap(_hip_rslip, "q = theta (bar angle of the R-SLIP); body level", lambda b: b),
    "slip": HipMap(_hip_slip, "q = pi - phi0 - beta_R - (psi - beta_SLIP), qdot = -psi_dot: the hip follows the SLIP "
                              "leg angle psi one to one from the touchdown angle of equal touchdown geometry "
                              "(beta_SLIP = pi/4 + beta_R/2, section 4.2)", lambda b: float(P.beta_rslip_from_slip(b))),
}


def touching_height(robot: P.Robot, q: float) -> float:
    """Hip height at which an undeformed leg at hip angle q (body level) just touches the floor.

    The hip is on the rim at angle β = π − φ0 − q above the horizontal behind the rim center:
    the R-SLIP's touchdown height for that β (the generated ``touchdown_height``).
    """
    p = robot.rslip()
    m = load("rslip")
    return float(m.touchdown_height(math.pi - p.phi0 - q, p.vector(m.param_names)))


# --- the swing: a quintic in time ---------------------------------------------------------------

def quintic(t0: float, t1: float, y0, y1):
    """The quintic on [t0, t1] matching (angle, rate, acceleration) y0 at t0 and y1 at t1.

    Returns ``f(t) -> (q, q̇, q̈)``, vectorised over t.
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
    c3 = 10 * d - 4 * e + f / 2
    c4 = -15 * d + 7 * e - f
    c5 = 6 * d - 3 * e + f / 2
    c = (c0, c1, c2, c3, c4, c5)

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
        template: ``"rslip"`` or ``"slip"``.
        robot: the robot (SI).
        speed: touchdown speed v, m/s.
        alpha: touchdown angle α, rad.
        beta: the template's landing angle, rad (SLIP: β_SLIP).
        beta_rslip: the R-SLIP landing angle of the same touchdown geometry, rad.
        fixed_point: the template's fixed point (rslip.shooting.FixedPoint).
        choice: which fixed point was taken and why.
        candidates: all fixed points found at (v, α), as (β rad, stable) pairs.
        stance_time, flight_time, period: the template's T_s, T_f, T = T_s + T_f, s.
        mean_speed: the template's mean forward speed over a period, m/s.
        stance: the template's dense stance solution, ``stance(u)`` → state (nx, ...), u in [0, T_s].
        t: sample times, s, shape (N,).
        q, qd: hip angles [rad] and rates [rad/s] at t, shape (N, 6), columns in :data:`JOINTS`.
        rate: samples per second; cycles: leg cycles (2 model periods each) in the file.
    """

    template: str
    robot: P.Robot
    speed: float
    alpha: float
    beta: float
    beta_rslip: float
    fixed_point: object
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
        return float(self.leg(np.array([0.0]))[0][0])

    def offset(self, joint: str) -> float:
        """Time of the first touchdown of ``joint``'s tripod, s (A: 0, B: T)."""
        return 0.0 if TRIPOD_OF[joint] == "A" else self.period

    def leg(self, u, *, acceleration: bool = False):
        """One leg's hip command at time u since its first touchdown (any real u, s).

        Returns (q, q̇) [rad, rad/s] (and q̈ [rad/s²] with ``acceleration``), arrays like u.
        """
        u = np.atleast_1d(np.asarray(u, dtype=float))
        c = np.floor(u / self.cycle_time)
        w = u - c * self.cycle_time
        w = np.clip(w, 0.0, self.cycle_time)
        q, qd, qdd = (np.empty_like(w) for _ in range(3))
        st = w <= self.stance_time
        if st.any():
            X = np.asarray(self.stance(w[st])).reshape(len(self.touchdown_state), -1)
            q[st], qd[st], qdd[st] = self._map(X)
        if (~st).any():
            q[~st], qd[~st], qdd[~st] = self.swing(w[~st])
        q = q - 2 * math.pi * c
        return (q, qd, qdd) if acceleration else (q, qd)

    def _map(self, X):
        m = load(self.template)
        p = self.robot.params(self.template).vector(m.param_names)
        Xd = np.asarray(m.stance_ode.map(X.shape[1])(X, p), dtype=float)
        return HIP_MAPS[self.template].fn(X, Xd, self.robot, self.beta)

    def command(self, t):
        """All six hip commands at times t (s): (q, q̇), each shape (len(t), 6), :data:`JOINTS` order."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        qs, qds = [], []
        for j in JOINTS:
            q, qd = self.leg(t - self.offset(j))
            qs.append(q)
            qds.append(qd)
        return np.column_stack(qs), np.column_stack(qds)

    def phase_switches(self, t_end: float | None = None) -> dict:
        """Touchdown and lift-off times of each tripod in [0, t_end] (default: the file's span)."""
        t_end = float(self.t[-1]) if t_end is None else t_end
        out = {}
        for name in TRIPODS:
            t0 = 0.0 if name == "A" else self.period
            tds = np.arange(t0, t_end + 1e-12, self.cycle_time)
            out[name] = {"touchdown": tds, "liftoff": (tds + self.stance_time)[tds + self.stance_time <= t_end]}
        return out

    def initial_state(self) -> dict:
        """Body state at the first touchdown (tripod A), SI: the hip height at which tripod A's
        undeformed arcs just touch the floor, the touchdown velocity, level body; hip angles."""
        q0, qd0 = self.command(np.array([0.0]))
        m = load(self.template)
        p = self.robot.params(self.template)
        h_model = float(m.touchdown_height(self.beta, p.vector(m.param_names)))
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

    def sidecar(self, csv_name: str = "") -> dict:
        """The JSON sidecar (schema ``rslip.gait`` v1)."""
        rob = self.robot
        prm = rob.params(self.template)
        fp = self.fixed_point
        rp = rob.rslip()
        model_params = {n: getattr(prm, n) for n in load(self.template).param_names}
        q_td, q_lo = float(self.leg(0.0)[0][0]), float(self.leg(self.stance_time)[0][0])
        return {
            "schema": SCHEMA, "schema_version": SCHEMA_VERSION, "generator": f"rslip {__version__}",
            "csv": csv_name,
            "columns": ["t", *JOINTS, *(f"{j}_rate" for j in JOINTS)],
            "units": {"time": "s", "angle": "rad", "rate": "rad/s", "length": "m", "mass": "kg",
                      "speed": "m/s", "torsion_stiffness": "N m/rad", "linear_stiffness": "N/m", "g": "m/s^2"},
            "joints": list(JOINTS),
            "tripods": {k: list(v) for k, v in TRIPODS.items()},
            "tripod_offset": self.period,
            "first_touchdown": {"A": 0.0, "B": self.period},
            "hip_angle_convention": HIP_ANGLE_CONVENTION,
            "rate_hz": self.rate, "samples": int(self.t.size), "cycles": self.cycles,
            "duration": float(self.t[-1]),
            "robot": {"name": rob.name, "mass": rob.mass, "body_length": rob.body_length,
                      "body_width": rob.body_width, "body_height": rob.body_height, "radius": rob.radius,
                      "bar": rob.bar, "k_t": rob.k_t, "leg_k_t": rob.k_t / 3, "g": rob.g,
                      "phi0_rad": rp.phi0, "k10": rp.k10},
            "model": {"name": self.template, "params": model_params,
                      "param_units": {n: PARAM_UNITS_SI.get(n, "SI") for n in model_params}},
            "gait": {
                "template": self.template, "speed": self.speed,
                "alpha_rad": self.alpha, "alpha_deg": math.degrees(self.alpha),
                "beta_rad": self.beta, "beta_deg": math.degrees(self.beta),
                "beta_rslip_equivalent_deg": math.degrees(self.beta_rslip),
                "stance_time": self.stance_time, "flight_time": self.flight_time, "period": self.period,
                "cycle_time": self.cycle_time, "flight_share": self.flight_share, "mean_speed": self.mean_speed,
                "fixed_point": {"slope": fp.slope, "stable": fp.stable, "residual_rad": fp.residual,
                                "choice": self.choice,
                                "candidates": [{"beta_deg": math.degrees(b), "stable": s} for b, s in self.candidates]},
                "hip_map": HIP_MAPS[self.template].doc,
            },
            "leg_profile": {
                "stance": "template stance mapped to the hip angle (see hip_map), 0 <= u <= stance_time",
                "swing": "quintic in time matching angle, rate and acceleration at lift-off and at the next "
                         "touchdown (angle - 2 pi), stance_time <= u <= cycle_time",
                "touchdown_angle_rad": q_td, "liftoff_angle_rad": q_lo,
                "stance_sweep_rad": q_td - q_lo, "swing_sweep_rad": 2 * math.pi - (q_td - q_lo),
                "angle_step_per_cycle_rad": -2 * math.pi,
            },
            "initial_state": self.initial_state(),
        }


def _pick(fps) -> tuple:
    stable = [f for f in fps if f.stable]
    if stable:
        fp = stable[0]
        why = ("the only fixed point (stable)" if len(fps) == 1
               else f"the stable one of {len(fps)} fixed points" if len(stable) == 1
               else f"the first stable one (by beta) of {len(fps)} fixed points")
    else:
        fp = fps[0]
        why = "the only fixed point (unstable)" if len(fps) == 1 else f"the first (by beta) of {len(fps)} unstable fixed points"
    return fp, why


def export_gait(robot: P.Robot | str, speed: float, alpha: float, *, template: str = "rslip",
                cycles: int = 10, rate: float = 1000.0) -> Gait:
    """Build the tripod gait of ``template`` at touchdown speed ``speed`` (m/s) and angle ``alpha`` (rad).

    Args:
        robot: a :class:`rslip.params.Robot` or a preset name.
        speed: touchdown speed, m/s.
        alpha: touchdown angle, rad, in (0, π/2).
        template: ``"rslip"`` (the paper's template) or ``"slip"`` (see the module docstring).
        cycles: leg cycles in the samples; one cycle is two model periods (each tripod one stance).
        rate: samples per second of the command.

    Raises ValueError naming the argument: unknown robot or template, a bad number, no periodic
    gait at (speed, alpha), or a rate too low to resolve the stance (fewer than 10 samples).
    """
    from rslip.shooting import fixed_points_given_alpha
    if isinstance(robot, str):
        robot = P.robot(robot)
    if template not in HIP_MAPS:
        raise ValueError(f"template must be one of {', '.join(HIP_MAPS)}, got {template!r}")
    speed = P._positive("speed", speed)
    rate = P._positive("rate", rate)
    if int(cycles) != cycles or cycles < 1:
        raise ValueError(f"cycles must be a positive whole number, got {cycles!r}")
    cycles = int(cycles)
    alpha = float(alpha)
    if not (math.isfinite(alpha) and 0 < alpha < math.pi / 2):
        raise ValueError(f"alpha must lie in (0, pi/2) rad, got {alpha!r}")
    params = robot.params(template)
    fps = fixed_points_given_alpha(template, params, speed, alpha)
    if not fps:
        raise ValueError(f"no periodic {template} gait at speed {speed:g} m/s and alpha "
                         f"{math.degrees(alpha):g} deg (no fixed point of the return map); try another speed or alpha")
    fp, why = _pick(fps)
    beta = fp.beta
    beta_rslip = HIP_MAPS[template].beta_rslip(beta)

    m = load(template)
    pv = params.vector(m.param_names)
    res = stride(m, params, speed, alpha, beta)
    if not res.ok:  # pragma: no cover - a fixed point's stride succeeds
        raise ValueError(f"the {template} stride at the fixed point failed: {res.status}")
    x_td = res.touchdown_state
    tu = P.time_scale(params)
    status, t_lo, x_lo, sol = integrate_stance(m, pv, x_td, t_max=MAX_STANCE_TIME * tu, time_unit=tu, dense=True)
    if status != "ok":  # pragma: no cover
        raise ValueError(f"the {template} stance at the fixed point failed: {status}")
    t_s, t_f = float(t_lo), float(res.flight_time)
    T = t_s + t_f
    if rate * t_s < 10:
        raise ValueError(f"rate must give at least 10 samples per stance ({t_s:.4g} s): at least "
                         f"{10 / t_s:.0f} Hz, got {rate:g}")
    # the template's mean forward speed over one period (touchdown to touchdown)
    x_c = float(m.contact(x_td, pv))
    x_td_rel = float(np.asarray(m.com(x_td, pv)[0]).ravel()[0]) - x_c
    lo = res.liftoff
    mean_speed = (lo.x + lo.xd * t_f - x_td_rel) / T

    def stance_state(u):
        return sol(np.asarray(u, dtype=float))

    # stance ends, mapped to hip angles, for the swing boundary conditions
    ends = np.column_stack([x_td, x_lo])
    ends_d = np.asarray(m.stance_ode.map(2)(ends, pv), dtype=float)
    qe, qde, qdde = HIP_MAPS[template].fn(ends, ends_d, robot, beta)
    swing = quintic(t_s, 2 * T, (qe[1], qde[1], qdde[1]), (qe[0] - 2 * math.pi, qde[0], qdde[0]))

    n = int(math.floor(cycles * 2 * T * rate + 1e-9)) + 1
    t = np.arange(n) / rate
    gait = Gait(template=template, robot=robot, speed=speed, alpha=alpha, beta=beta, beta_rslip=beta_rslip,
                fixed_point=fp, choice=why, candidates=tuple((f.beta, f.stable) for f in fps),
                stance_time=t_s, flight_time=t_f, period=T, mean_speed=float(mean_speed),
                touchdown_state=np.asarray(x_td, dtype=float), liftoff_state=np.asarray(x_lo, dtype=float),
                stance=stance_state, swing=swing, t=t, q=np.zeros((n, 6)), qd=np.zeros((n, 6)),
                rate=rate, cycles=cycles)
    q, qd = gait.command(t)
    gait.q[:] = q
    gait.qd[:] = qd
    return gait


# --- files --------------------------------------------------------------------------------------

def sidecar_path(csv_path) -> Path:
    """The JSON sidecar beside a gait CSV: same name, suffix .json."""
    return Path(csv_path).with_suffix(".json")


def write_gait(gait: Gait, path) -> list[str]:
    """Write ``path`` (CSV) and its JSON sidecar; returns both paths.

    CSV: a header row ``t, <joints>, <joints>_rate``, then one row per sample; time in s,
    angles in rad, rates in rad/s, printed with 17 significant digits (lossless).
    """
    path = Path(path)
    if path.suffix.lower() != ".csv":
        raise ValueError(f"out must be a .csv file, got {str(path)!r}")
    path.parent.mkdir(parents=True, exist_ok=True)
    side = sidecar_path(path)
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["t", *JOINTS, *(f"{j}_rate" for j in JOINTS)])
        for row in np.column_stack([gait.t, gait.q, gait.qd]):
            w.writerow([repr(float(v)) for v in row])
    side.write_text(json.dumps(gait.sidecar(path.name), indent=2))
    return [str(path), str(side)]


@dataclass(frozen=True)
class GaitFile:
    """A gait read back from CSV + sidecar: t (N,), q and qd (N, 6) in ``joints`` order, meta (sidecar)."""

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    joints: tuple[str, ...]
    meta: dict


def read_gait(path) -> GaitFile:
    """Read a gait CSV and its JSON sidecar. ValueError naming the file on a bad or missing file."""
    path = Path(path)
    if not path.exists():
        raise ValueError(f"gait file {str(path)!r} does not exist")
    side = sidecar_path(path)
    if not side.exists():
        raise ValueError(f"gait file {str(path)!r} has no JSON sidecar {side.name!r} (write it with rslip export)")
    meta = json.loads(side.read_text())
    if meta.get("schema") != SCHEMA or meta.get("schema_version") != SCHEMA_VERSION:
        raise ValueError(f"{side.name}: not an {SCHEMA} v{SCHEMA_VERSION} sidecar")
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    header, body = rows[0], rows[1:]
    joints = tuple(meta["joints"])
    want = ["t", *joints, *(f"{j}_rate" for j in joints)]
    if header != want:
        raise ValueError(f"{path.name}: columns {header} differ from the sidecar's {want}")
    a = np.array(body, dtype=float)
    if a.ndim != 2 or a.shape[0] < 2:
        raise ValueError(f"{path.name}: needs at least two samples")
    n = len(joints)
    return GaitFile(a[:, 0], a[:, 1:1 + n], a[:, 1 + n:1 + 2 * n], joints, meta)


# --- CLI ----------------------------------------------------------------------------------------

def cmd_export(args, emit):
    if not 0 < args.alpha < 90:
        raise ValueError(f"--alpha must lie in (0, 90) degrees, got {args.alpha:g}")
    try:
        rob = P.robot(args.robot)
    except ValueError as e:
        raise ValueError(f"--robot: {e}") from None
    if not str(args.out).lower().endswith(".csv"):
        raise ValueError(f"--out must name a .csv file, got {args.out!r}")
    try:
        gait = export_gait(rob, args.speed, math.radians(args.alpha), template=args.template,
                           cycles=args.cycles, rate=args.rate)
    except ValueError as e:
        msg = str(e)
        flag = ("--rate" if msg.startswith("rate") else "--cycles" if msg.startswith("cycles")
                else "--template" if msg.startswith("template") else "--speed/--alpha")
        raise ValueError(f"{flag}: {msg}") from None
    files = write_gait(gait, args.out)
    side = gait.sidecar(Path(args.out).name)
    g = side["gait"]
    data = {"files": files, "template": gait.template, "speed": gait.speed, "alpha_deg": args.alpha,
            "beta_deg": g["beta_deg"], "beta_rslip_equivalent_deg": g["beta_rslip_equivalent_deg"],
            "stance_time": gait.stance_time, "flight_time": gait.flight_time, "period": gait.period,
            "mean_speed": gait.mean_speed, "flight_share": gait.flight_share,
            "fixed_point": g["fixed_point"], "samples": int(gait.t.size), "duration": float(gait.t[-1]),
            "initial_state": side["initial_state"],
            "units": {"time": "s", "speed": "m/s", "angle": "deg (gait), rad (files)"}}
    text = (f"{gait.template} gait at {gait.speed:g} m/s, alpha {args.alpha:g}°: beta {g['beta_deg']:.4f}° "
            f"({gait.choice}); stance {gait.stance_time:.4f} s, flight {gait.flight_time:.4f} s, "
            f"period {gait.period:.4f} s\nwrote {', '.join(files)} ({gait.t.size} samples, {float(gait.t[-1]):.3f} s)")
    emit(args, data, text)


def register_cli(sub, emit, positive_float) -> None:
    """Add the ``export`` subcommand to an argparse subparsers object.

    ``emit(args, data, text)`` prints the result; ``positive_float`` is the argparse type for
    positive numbers. Bad input raises ValueError naming the argument.
    """
    from rslip.cli import _count  # the CLI's own argparse types
    desc = ("export a periodic template gait as six hip-angle commands of a tripod gait "
            "(CSV: t [s], angles [rad], rates [rad/s]; JSON sidecar with the gait and initial state)")
    p = sub.add_parser("export", help=desc, description=desc)
    p.add_argument("--robot", default="rhex2014", metavar="NAME",
                   help=f"robot preset: {', '.join(P.ROBOTS)} (default rhex2014)")
    p.add_argument("--speed", type=positive_float, required=True, metavar="M_PER_S", help="touchdown speed, m/s")
    p.add_argument("--alpha", type=positive_float, required=True, metavar="DEG",
                   help="touchdown angle α below the horizontal, degrees (0 < α < 90)")
    p.add_argument("--out", required=True, metavar="FILE.csv", help="CSV output; the sidecar is FILE.json")
    p.add_argument("--cycles", type=_count, default=10, metavar="N",
                   help="leg cycles (two model periods each) in the file (default 10)")
    p.add_argument("--rate", type=positive_float, default=1000.0, metavar="HZ",
                   help="samples per second (default 1000)")
    p.add_argument("--template", choices=tuple(HIP_MAPS), default="rslip",
                   help="rslip (default) or slip (the SLIP gait mapped onto the R-SLIP leg)")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.set_defaults(fn=lambda args: cmd_export(args, emit))
