"""The accurate stride map: touchdown → stance (event-located lift-off) → flight → touchdown.

One initial condition at a time, integrated with an 8th-order Dormand–Prince method (scipy's
DOP853) on the generated ``stance_ode``; lift-off is the root of the generated
``liftoff_guard`` found on the dense output (never the nearest step). This is the reference
that the batched engines are checked against.

Units are those of the parameters (dimensionless: m = g = l0 = 1; robot: SI); angles in rad.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.integrate import DOP853, OdeSolution
from scipy.optimize import brentq

from rslip import flight as fl
from rslip.compat import UNSET, renamed
from rslip.compiled import mapped
from rslip.model import Model
from rslip.params import Params, check_angle
from rslip.results import jsonable
from rslip.rules import (  # noqa: F401  the thresholds, re-exported under their earlier home
    LEG_GUARD_EPS,
    MAX_RATE,
    MAX_STANCE_TIME,
    MIN_STEP,
    TENSION_EPS,
    singular,
    touchdown_status,
)
from rslip.status import Status

#: default number of strides in steps-to-fall (section 5)
STRIDE_CAP = 24


@dataclass(frozen=True)
class MassState:
    """Mass position (x from the stride's touchdown contact point, z above ground) and velocity."""

    x: float
    z: float
    xd: float
    zd: float


@dataclass(frozen=True)
class StrideResult:
    """The outcome of one stride from a touchdown state.

    Attributes:
        status: ``Status.OK`` or the failure (:class:`rslip.status.Status`).
        alpha_next: next touchdown angle, rad (NaN unless ok).
        v_next: next touchdown speed (parameters' unit; NaN unless ok). Equal to ``v`` up to the
            integration error for a conservative model; a non-conservative stance changes it.
        stance_time, flight_time: durations in the parameters' time unit (NaN where undefined).
        touchdown_state: stance state x at touchdown, shape (nx,).
        liftoff_state: stance state x at lift-off, shape (nx,), or None.
        liftoff: mass state at lift-off, or None.
        apex_height: highest mass height in flight (NaN without lift-off).
        energy_rel_error: |E(lift-off) − E(touchdown) − W| / (m g ℓ), the error of the stance's
            energy balance relative to :func:`energy_scale` (NaN without lift-off); W = 0 for a
            conservative model.
        work: W, the work of the non-conservative forces over the stance (parameters' energy
            unit; 0 for a conservative model, NaN without lift-off).
        liftoff_guard: the lift-off guard at the located lift-off (≈ 0).
        stance: with ``stride(..., dense=True)``, the stance's dense solution (a scipy
            OdeSolution, x(t) of shape (nx,) or (nx, N), over the integrated span: to lift-off, or
            to where the stance failed), else None.
        v, alpha, beta: the touchdown speed (parameters' unit) and angles (rad) of the stride.
    """

    status: Status
    alpha_next: float
    stance_time: float
    flight_time: float
    touchdown_state: np.ndarray = field(repr=False)
    liftoff_state: np.ndarray | None = field(repr=False)
    liftoff: MassState | None
    apex_height: float
    energy_rel_error: float
    liftoff_guard: float = math.nan
    stance: Any = field(default=None, repr=False, compare=False)
    v: float = math.nan
    alpha: float = math.nan
    beta: float = math.nan
    v_next: float = math.nan
    work: float = math.nan

    @property
    def ok(self) -> bool:
        """Whether the stride succeeded (``status`` is ``Status.OK``)."""
        return self.status == Status.OK

    @property
    def period(self) -> float:
        """Stance plus flight time (parameters' time unit; NaN unless ok)."""
        return self.stance_time + self.flight_time

    def to_dict(self) -> dict:
        """JSON-ready: angles in degrees (keys ``*_deg``), times and lengths in the parameters'
        units, states as lists (:attr:`rslip.model.Model.state_names` order), NaN as None."""
        lo = self.liftoff
        return jsonable({
            "status": self.status, "ok": self.ok, "v": self.v, "alpha_deg": math.degrees(self.alpha),
            "beta_deg": math.degrees(self.beta), "alpha_next_deg": math.degrees(self.alpha_next),
            "v_next": self.v_next, "work": self.work, "stance_time": self.stance_time,
            "flight_time": self.flight_time, "period": self.period,
            "apex_height": self.apex_height, "energy_rel_error": self.energy_rel_error,
            "liftoff_guard": self.liftoff_guard,
            "liftoff": None if lo is None else {"x": lo.x, "z": lo.z, "xd": lo.xd, "zd": lo.zd},
            "touchdown_state": self.touchdown_state, "liftoff_state": self.liftoff_state})


def energy_scale(params: Params) -> float:
    """m g ℓ (mass, gravity and length scale of ``params``): the energy the stance's energy check
    divides by. Unlike |E(touchdown)| it does not depend on where a model puts its potential's
    zero (a potential V + c gives the same check)."""
    return params.mass * params.gravity * params.length_scale


def _model_and_p(model: Model, params: Params):
    if not isinstance(model, Model):
        raise TypeError(f"model must be a rslip.Model (rslip.load(name)), got {type(model).__name__}")
    if not isinstance(params, Params):
        raise TypeError(f"params must be a rslip.Params (rslip.Params.dimensionless(model, ...)), got "
                        f"{type(params).__name__}")
    if params.model != model:
        raise ValueError(f"parameters are for the {params.model.name!r} model, not {model.name!r}")
    return model, params.vector()


def _f(fn, *args) -> np.ndarray:
    return np.asarray(fn(*args), dtype=float).ravel()


def _touchdown(model: Model, p, v: float, alpha: float, beta: float) -> np.ndarray:
    check_angle("alpha", alpha)
    check_angle("beta", beta)
    if not (math.isfinite(v) and v > 0):
        raise ValueError(f"touchdown speed v must be positive, got {v!r}")
    return _f(model.fn.touchdown, v, alpha, beta, p)


def integrate_stance(model: Model, p, x_td: np.ndarray, *, t_max: float, time_unit: float = 1.0,
                     rtol=1e-12, atol=1e-12, dense: bool = False, augmented=None):
    """Integrate one stance from x_td until lift-off, a leg guard, a stall, or t_max.

    DOP853 steps; after each step the guards are checked, and the lift-off time is the root of
    the lift-off guard on the step's dense output (Brent's method).

    Order of checks after each step: a step below MIN_STEP (singular leg); a lift-off crossing,
    located, then judged at the lift-off state: a leg guard at or below LEG_GUARD_EPS or a rate
    above MAX_RATE there is the singular-leg failure (the leg guard wins over the lift-off in
    the same step: a lift-off below ground is a fall in stance); without a crossing, a
    non-finite state, a leg guard at or below LEG_GUARD_EPS or a rate above MAX_RATE at the
    step's end is the singular-leg failure.

    Returns (status, t_lo, x_lo, sol): status is ``Status.OK`` (lift-off found),
    ``Status.SINGULAR_LEG`` or ``Status.NO_LIFTOFF``; sol is a scipy OdeSolution over the
    integrated span when ``dense``.

    ``augmented``: the right-hand side ``f(xa) -> xa'`` of a longer state whose first nx entries
    are the stance state (e.g. with its variational equations, :func:`rslip.control.section_step`);
    x_td, x_lo and sol are then that state, and the guards read its first nx entries.
    """
    ode, guard = model.native("stance_ode"), model.native("liftoff_guard")
    nx = model.nx

    def rhs(t, x):
        return augmented(x) if augmented is not None else ode(x, p)[0].ravel()

    def g(x):
        return float(guard(x[:nx], p)[0][0, 0])

    def is_singular(x):
        return singular(model, p, x[:nx], time_unit)

    if is_singular(x_td) or not np.all(np.isfinite(rhs(0.0, x_td))):
        return Status.SINGULAR_LEG, math.nan, None, None  # would not integrate (scipy's first step is NaN)
    # a stance whose state overflows (absurd parameters: k = 1e300) ends as singular_leg, its failure;
    # scipy's step-size arithmetic on the way warns of it, so its warnings are silenced here only
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        solver = DOP853(rhs, 0.0, x_td, t_max, rtol=rtol, atol=atol)
        ts, pieces = [0.0], []
        g_prev = g(x_td)
        status, t_lo, x_lo = Status.NO_LIFTOFF, math.nan, None
        while solver.status == "running":
            solver.step()
            if solver.status == "failed" or solver.step_size < MIN_STEP * time_unit:
                status = Status.SINGULAR_LEG
                break
            x = solver.y
            if dense:
                ts.append(solver.t)
                pieces.append(solver.dense_output())
            g_new = g(x)
            if g_prev < 0 <= g_new:
                interp = pieces[-1] if dense else solver.dense_output()
                t_root = brentq(lambda t: g(interp(t)), solver.t_old, solver.t, xtol=1e-15,  # noqa: B023 called here
                                rtol=4 * np.finfo(float).eps)
                x_root = interp(t_root)
                # the leg guards win: judged at the lift-off itself (the step's end lies beyond it, where
                # the stance equations no longer hold), so a lift-off below ground is a fall in stance
                if is_singular(x_root):
                    status = Status.SINGULAR_LEG
                else:
                    status, t_lo, x_lo = Status.OK, t_root, x_root
                break
            if is_singular(x):
                status = Status.SINGULAR_LEG
                break
            g_prev = g_new
    sol = OdeSolution(ts, pieces) if dense and pieces else None
    return status, t_lo, x_lo, sol


def stride(model: Model, params: Params, v: float, alpha: float, beta: float, *,
           rtol: float = 1e-12, atol: float = 1e-12, dense: bool = False,
           ground_step: float = 0.0) -> StrideResult:
    """One stride of ``model`` from touchdown speed v, touchdown angle alpha, landing angle beta.

    Touchdown, stance (DOP853 with the lift-off located on the dense output), ballistic flight
    to the next touchdown at the same landing angle.

    Args:
        model: a loaded model (:func:`rslip.model.load`).
        params: parameters of that model (dimensionless or SI).
        v: touchdown speed (parameters' units).
        alpha: touchdown angle, the velocity's angle below the horizontal, rad, in [0, π/2].
        beta: landing angle, rad, in [0, π/2].
        rtol: DOP853 relative tolerance.
        atol: DOP853 absolute tolerance.
        dense: also return the stance's dense solution (``StrideResult.stance``).
        ground_step: the next touchdown's ground height minus this one's (parameters' length
            unit): the flight ends at ``touchdown_height(beta) + ground_step`` above this ground.

    Returns:
        StrideResult: the outcome (:class:`rslip.status.Status`), the next touchdown angle α'
        (rad) and the stride's times and states.

    The README's Python section runs it on the R-SLIP (tests/test_api.py checks its output).
    """
    out = _stride(model, params, v, alpha, beta, rtol=rtol, atol=atol, dense=dense, ground_step=ground_step)
    return dataclasses.replace(out, v=float(v), alpha=float(alpha), beta=float(beta))


def _stride(model: Model, params: Params, v: float, alpha: float, beta: float, *,
            rtol: float, atol: float, dense: bool, ground_step: float) -> StrideResult:
    model, p = _model_and_p(model, params)
    return stride_from_state(model, params, _touchdown(model, p, v, alpha, beta), beta, rtol=rtol, atol=atol,
                             dense=dense, ground_step=ground_step)


def touchdown_state(model: Model, params: Params, v: float, alpha: float, beta: float) -> np.ndarray:
    """The stance state x at the touchdown (v, alpha, beta), shape (nx,), unchecked: any numbers
    (the batched engine's inputs), where :func:`stride` rejects a bad speed or angle."""
    return _f(model.fn.touchdown, v, alpha, beta, params.vector())


def stride_from_state(model: Model, params: Params, x_td: np.ndarray, beta: float, *, rtol: float = 1e-12,
                      atol: float = 1e-12, dense: bool = False, ground_step: float = 0.0) -> StrideResult:
    """:func:`stride` from its touchdown stance state x_td (shape (nx,)) and landing angle beta:
    the touchdown checks, the stance, the flight (``v``, ``alpha``, ``beta`` of the result unset)."""
    model, p = _model_and_p(model, params)
    nan = math.nan
    tu = params.time_scale
    status = touchdown_status(model, p, x_td, tu)
    if status != Status.OK:
        return StrideResult(status, nan, nan, nan, x_td, None, None, nan, nan)
    status, t_lo, x_lo, sol = integrate_stance(model, p, x_td, t_max=MAX_STANCE_TIME * tu, time_unit=tu,
                                               rtol=rtol, atol=atol, dense=dense)
    if status != Status.OK:
        return StrideResult(status, nan, nan, nan, x_td, None, None, nan, nan, stance=sol)
    pos, vel = (np.asarray(a, dtype=float).ravel() for a in model.fn.com(x_lo, p))
    x0 = float(model.fn.contact(x_td, p))
    lo = MassState(float(pos[0] - x0), float(pos[1]), float(vel[0]), float(vel[1]))
    e_td, e_lo = float(model.fn.energy(x_td, p)[0]), float(model.fn.energy(x_lo, p)[0])
    work = float(model.fn.work(x_lo, p)) - float(model.fn.work(x_td, p))
    h_td = float(model.fn.touchdown_height(beta, p)) + float(ground_step)
    t_f, a_next, st = fl.flight(lo.z, lo.xd, lo.zd, params.gravity, h_td)
    status = Status(int(st))
    v_next = float(fl.touchdown_speed(lo.z, lo.xd, lo.zd, params.gravity, h_td)) if status == Status.OK else nan
    return StrideResult(status, float(a_next), t_lo, float(t_f), x_td, x_lo, lo,
                        float(fl.apex_height(lo.z, lo.zd, params.gravity)),
                        abs(e_lo - e_td - work) / energy_scale(params),
                        float(model.fn.liftoff_guard(x_lo, p)[0]), stance=sol, v_next=v_next, work=work)


@dataclass(frozen=True)
class StepsToFall:
    """Steps-to-fall from one initial condition (section 5).

    Attributes:
        steps: successful strides before the fall (≤ the cap).
        reason: why the last stride failed (a :class:`rslip.status.Status`), or None when the
            cap was reached.
        alphas: touchdown angles visited, rad (the first is the initial one), length steps + 1.
        cap: the most strides counted.
        speeds: touchdown speeds visited (parameters' unit), length steps + 1: the given one
            throughout for a conservative model (the map of the paper at fixed ṽ), the speed
            each stride lands with for a non-conservative one.
    """

    steps: int
    reason: Status | None
    alphas: tuple[float, ...]
    cap: int = STRIDE_CAP
    speeds: tuple[float, ...] = ()

    def to_dict(self) -> dict:
        """JSON-ready: ``steps``, ``cap``, ``reason`` (None at the cap), ``alphas_deg``, ``speeds``."""
        return jsonable({"steps": self.steps, "cap": self.cap, "reason": self.reason,
                         "alphas_deg": [math.degrees(a) for a in self.alphas], "speeds": list(self.speeds)})


def steps_to_fall(model: Model, params: Params, v: float, alpha: float, beta: float, *,
                  cap: int = STRIDE_CAP, strides=UNSET) -> StepsToFall:
    """Count successful strides from (v, alpha, beta) at fixed beta, at most ``cap``.

    A conservative model keeps the touchdown speed v (the paper's map α → α' at fixed ṽ); a
    non-conservative one lands each stride with the speed the last one gave it (the map
    (ṽ, α) → (ṽ', α')).

    Args:
        model, params: the model and its parameters.
        v: touchdown speed (parameters' unit).
        alpha, beta: first touchdown angle and the landing angle, rad.
        cap: the most strides counted (section 5: 24).
        strides: deprecated name of ``cap``.
    """
    cap = renamed("steps_to_fall", "strides", "cap", strides, cap, STRIDE_CAP)
    if int(cap) != cap or cap < 1:
        raise ValueError(f"cap must be a positive integer, got {cap!r}")
    alphas, speeds = [alpha], [float(v)]
    for _ in range(int(cap)):
        res = stride(model, params, speeds[-1], alphas[-1], beta)
        if not res.ok:
            return StepsToFall(len(alphas) - 1, res.status, tuple(alphas), int(cap), tuple(speeds))
        alphas.append(res.alpha_next)
        speeds.append(speeds[-1] if model.conservative else res.v_next)
    return StepsToFall(len(alphas) - 1, None, tuple(alphas), int(cap), tuple(speeds))


@dataclass(frozen=True)
class Trajectory:
    """Time series of one or more strides (for plotting and export).

    All arrays have shape (N,); ``state`` has shape (N, nx) (NaN in flight). x is measured from
    the first touchdown contact point. ``phase`` is 0 in stance and 1 in flight; ``stride`` the
    stride index. ``fx``, ``fz`` is the ground reaction force on the leg (zero in flight).
    Units: the parameters' (time, length, speed, force); ``results`` holds each stride's
    :class:`StrideResult`.
    """

    t: np.ndarray
    phase: np.ndarray
    stride: np.ndarray
    state: np.ndarray
    x: np.ndarray
    z: np.ndarray
    xd: np.ndarray
    zd: np.ndarray
    fx: np.ndarray
    fz: np.ndarray
    state_names: tuple[str, ...]
    results: tuple[StrideResult, ...]

    def to_dict(self) -> dict:
        """JSON-ready: the time series as lists (``state`` as rows of ``state_names``), and
        ``strides``: each stride's :meth:`StrideResult.to_dict`. NaN (the state in flight) as None."""
        cols = ("t", "phase", "stride", "state", "x", "z", "xd", "zd", "fx", "fz")
        return jsonable({**{c: getattr(self, c) for c in cols}, "state_names": self.state_names,
                         "strides": [r.to_dict() for r in self.results]})


def trajectory(model: Model, params: Params, v: float, alpha: float, beta: float, *,
               strides: int = 1, samples: int = 200) -> Trajectory:
    """Simulate up to ``strides`` strides, sampling each phase at ``samples`` points.

    Stops early at a failed stride (the failed stride's stance, if any, is included).
    """
    model, p = _model_and_p(model, params)
    nx = model.nx
    com = mapped(model.fn.com, samples)
    grf = mapped(model.fn.grf, samples)
    parts, results = [], []
    t0 = x_off = 0.0
    for k in range(int(strides)):
        res = stride(model, params, v, alpha, beta, dense=True)
        results.append(res)
        x_td, sol = res.touchdown_state, res.stance
        if sol is None:  # failed at touchdown
            break
        # to lift-off, or to where the stance failed
        t_end = res.stance_time if math.isfinite(res.stance_time) else float(sol.t_max)
        ts = np.linspace(0.0, t_end, samples)
        X = sol(ts)
        pos, vel = (np.asarray(a) for a in com(X, p))
        f = np.asarray(grf(X, p))
        xc0 = float(model.fn.contact(x_td, p))
        parts.append(dict(t=t0 + ts, phase=np.zeros(samples), stride=np.full(samples, k), state=X.T,
                          x=x_off + pos[0] - xc0, z=pos[1], xd=vel[0], zd=vel[1], fx=f[0], fz=f[1]))
        if not res.ok:
            break
        lo = res.liftoff
        assert lo is not None  # an ok stride lifts off
        tf = np.linspace(0.0, res.flight_time, samples)
        xf = x_off + lo.x + lo.xd * tf
        zf, zdf = fl.ballistic(lo.z, lo.zd, params.gravity, tf)
        parts.append(dict(t=t0 + res.stance_time + tf, phase=np.ones(samples), stride=np.full(samples, k),
                          state=np.full((samples, nx), np.nan), x=xf, z=zf, xd=np.full(samples, lo.xd),
                          zd=zdf, fx=np.zeros(samples), fz=np.zeros(samples)))
        # next touchdown: the new contact point lies where the model's geometry puts it
        alpha = res.alpha_next
        v = v if model.conservative else res.v_next
        x_next = _touchdown(model, p, v, alpha, beta)
        rel = float(np.asarray(model.fn.com(x_next, p)[0]).ravel()[0]) - float(model.fn.contact(x_next, p))
        x_off = xf[-1] - rel
        t0 += res.period
    cat = {key: np.concatenate([d[key] for d in parts]) for key in parts[0]} if parts else None
    if cat is None:
        e = np.zeros(0)
        return Trajectory(e, e, e, np.zeros((0, nx)), e, e, e, e, e, e, model.state_names, tuple(results))
    return Trajectory(**cat, state_names=model.state_names, results=tuple(results))
