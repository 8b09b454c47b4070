"""The batched stride engine: thousands of initial conditions advanced at once.

Whole strides run in one generated C loop per call (:mod:`rslip.kernel`): each lane takes its
adaptive DOP853 steps (the tableau of :mod:`rslip.dop853`, step control as scipy's DOP853),
lift-off is the root of the lift-off guard on the step's 7th-order dense output, flight is
ballistic, and a lane that survives a stride starts its next stride in place; lanes that finish
are refilled from a queue of cells shared by the threads of one call (the compiled call releases
the GIL, so one batch uses every core). Without a C compiler the same algorithm runs in Python
on the interpreted CasADi functions (:func:`_interpreted_run`; same rules, much slower).

The failure rules are those of :mod:`rslip.accurate`, with its constants (LEG_GUARD_EPS,
MAX_STANCE_TIME, MIN_STEP, MAX_RATE, TENSION_EPS) and its order of checks: after an accepted
step, a step below MIN_STEP is ``singular_leg``; a step that crosses lift-off is judged at the
located lift-off state, where a non-finite state, a leg guard at or below LEG_GUARD_EPS or a
rate above MAX_RATE is ``singular_leg`` (the leg guard wins over the lift-off: a lift-off below
ground is a fall in stance); otherwise the same test at the step's end. A touchdown with a
non-finite state or derivative or a rate above MAX_RATE is ``singular_leg``. The engine and
the accurate stride agree on the outcome and, for a successful stride, on α' to ~1e-10 rad at
the default tolerance.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

import numpy as np

from rslip import dop853
from rslip import flight as fl
from rslip import kernel as kn
from rslip.accurate import LEG_GUARD_EPS, MAX_RATE, MAX_STANCE_TIME, MIN_STEP, STRIDE_CAP, TENSION_EPS, energy_scale
from rslip.compat import deprecated
from rslip.model import Model
from rslip.params import Params
from rslip.status import Status

#: DOP853 rtol = atol of single strides (return maps, fixed-point brackets): α' within ~1e-10 rad
#: of the accurate stride at 1e-12
STRIDE_TOL = 1e-10
#: rtol = atol of steps-to-fall runs (cap > 1) unless given: steps-to-fall and the failure reason
#: are identical to those at STRIDE_TOL on every interior cell of the 5° reference panels (R-SLIP
#: k̃10% = 10, 20 and SLIP k̃ = 10, 20 at ṽ = 2) and α' within 1e-6 rad of STRIDE_TOL's on them
#: (tests/test_engine.py); about 1.5x fewer right-hand-side evaluations
STEPS_TO_FALL_TOL = 1e-8


def __getattr__(name):
    if name == "CODES":
        deprecated("rslip.engine.CODES is deprecated; use rslip.Status (Status(code), Status.OK == 0)",
                   stacklevel=3)
        return {m.reason: int(m) for m in Status}
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


@dataclass(frozen=True)
class BatchResult:
    """Per-initial-condition results, arrays of shape (n,).

    steps: successful strides (steps-to-fall); status: the :class:`rslip.status.Status` code of
    the failure that ended the run (integers; ``Status.OK`` when the cap was reached);
    alpha_next (rad), stance_time, flight_time (parameters' time unit), liftoff (n, 4: x from the
    touchdown contact, z, xd, zd), energy_rel_error: of the first stride, |ΔE| / (m g ℓ) as
    :func:`rslip.accurate.energy_scale` (NaN where it failed); alpha_last: the last touchdown
    angle reached (rad); stances: stance integrations done in total; counters: work done
    (:data:`rslip.kernel.COUNTERS`: stances, trial steps, accepted steps, lift-offs located,
    right-hand-side evaluations).
    """

    steps: np.ndarray
    status: np.ndarray
    alpha_next: np.ndarray
    stance_time: np.ndarray
    flight_time: np.ndarray
    liftoff: np.ndarray
    energy_rel_error: np.ndarray
    alpha_last: np.ndarray
    stances: int
    counters: dict = field(default_factory=dict)

    def reason(self, i: int) -> Status:
        """The :class:`rslip.status.Status` of cell ``i``."""
        return Status(int(self.status[i]))


def _cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


class BatchEngine:
    """Advance many strides of one model and parameter set at once.

    Args:
        model: model or name; params: its parameters.
        rtol, atol: DOP853 tolerances; by default chosen by the task: :data:`STRIDE_TOL` (1e-10)
            for single strides, :data:`STEPS_TO_FALL_TOL` (1e-8) for steps-to-fall (cap > 1).
        threads: threads sharing one batch (default: every core, at most one per 64 cells).
        compiled: False forces the interpreted path (same rules; for tests and comparisons).
    """

    def __init__(self, model: Model, params: Params, *, rtol: float | None = None,
                 atol: float | None = None, threads: int | None = None, compiled: bool = True):
        self.model = model
        if params.model != model:
            raise ValueError(f"parameters are for the {params.model.name!r} model, not {model.name!r}")
        for name, tol in (("rtol", rtol), ("atol", atol)):
            if tol is not None and not (math.isfinite(tol) and tol > 0):
                raise ValueError(f"{name} must be a positive number, got {tol!r}")
        self.params = params
        self.p = params.vector()
        self.rtol, self.atol = rtol, atol
        self.threads = threads
        tu = params.time_scale
        self.t_max, self.min_step = MAX_STANCE_TIME * tu, MIN_STEP * tu
        self.h0, self.h_max = 1e-2 * tu, 0.25 * tu
        self._cfg = dict(h0=self.h0, h_max=self.h_max, t_max=self.t_max, min_step=self.min_step,
                         leg_eps=LEG_GUARD_EPS, max_rate=MAX_RATE / tu, g=params.gravity, tension_eps=TENSION_EPS,
                         energy_scale=energy_scale(params))
        self.kernel = kn.load(self.model) if compiled else None

    def tolerances(self, cap: int) -> tuple[float, float]:
        """(rtol, atol) of a run with ``cap`` strides: as given, else chosen by the task."""
        default = STEPS_TO_FALL_TOL if cap > 1 else STRIDE_TOL
        return (self.rtol or default, self.atol or default)

    def cfg(self, cap: int) -> np.ndarray:
        """The kernel's settings vector (:data:`rslip.kernel.CFG`) for a run with ``cap`` strides."""
        rtol, atol = self.tolerances(cap)
        c = {**self._cfg, "rtol": rtol, "atol": atol}
        return np.array([c[k] for k in kn.CFG], dtype=float)

    # -- public --------------------------------------------------------------------------
    def strides(self, v, alpha, beta) -> BatchResult:
        """One stride from each (v, alpha, beta) (arrays broadcast together; rad)."""
        return self.run(v, alpha, beta, cap=1)

    def steps_to_fall(self, v, alpha, beta, *, cap: int = STRIDE_CAP) -> BatchResult:
        """Steps-to-fall from each (v, alpha, beta), at most ``cap`` strides each."""
        return self.run(v, alpha, beta, cap=cap)

    def run(self, v, alpha, beta, *, cap: int) -> BatchResult:
        """Every (v, alpha, beta) (broadcast, flattened; rad) to its fall or ``cap`` strides."""
        if int(cap) != cap or cap < 1:
            raise ValueError(f"cap must be a positive integer, got {cap!r}")
        v, alpha, beta = (np.ravel(a).astype(float) for a in np.broadcast_arrays(v, alpha, beta))
        n = v.size
        if self.kernel is not None:
            threads = self.threads or _cores()
            threads = max(1, min(threads, -(-n // kn.LANES)))
            out = self.kernel.run(v, alpha, beta, self.p, self.cfg(int(cap)), int(cap), threads=threads)
        else:
            out = _interpreted_run(self, v, alpha, beta, int(cap))
        return BatchResult(steps=out["steps"], status=out["status"], alpha_next=out["alpha_next"],
                           stance_time=out["stance_time"], flight_time=out["flight_time"], liftoff=out["liftoff"],
                           energy_rel_error=out["energy_err"], alpha_last=out["alpha_last"],
                           stances=out["counters"]["stances"], counters=out["counters"])


# -- the interpreted path: the kernel's algorithm (rslip/kernel_template.py) in Python ---------------


def _scalar(a) -> float:
    return float(np.asarray(a, dtype=float).ravel()[0])


class _Fns:
    """The model's functions at fixed p, interpreted, returning flat numpy arrays."""

    def __init__(self, m: Model, p):
        self.m, self.p = m, p

    def ode(self, x):
        return np.asarray(self.m.fn.stance_ode(x, self.p), dtype=float).ravel()

    def guard(self, x):
        g, gd = self.m.fn.liftoff_guard(x, self.p)
        return _scalar(g), _scalar(gd)

    def leg(self, x):
        return float(np.min(np.asarray(self.m.fn.leg_guard(x, self.p), dtype=float)))

    def singular(self, x, cfg) -> bool:
        """Not finite, a leg guard at or below leg_eps, or a rate above max_rate."""
        return bool(not np.all(np.isfinite(x)) or self.leg(x) <= cfg["leg_eps"]
                    or np.max(np.abs(x[self.m.nq:])) > cfg["max_rate"])


def _start(fn: _Fns, cfg, v, alpha, beta):
    """Touchdown: (status code or -1, x0, f0, g0, e0, xc0), as start_stride in the kernel."""
    m, p, nq = fn.m, fn.p, fn.m.nq
    x0 = np.asarray(m.fn.touchdown(v, alpha, beta, p), dtype=float).ravel()
    g0, rate = fn.guard(x0)
    maxq = float(np.max(np.abs(x0[nq:])))
    if rate > cfg["tension_eps"] * max(1.0, maxq):
        return Status.SPRING_TENSION, None
    if fn.leg(x0) <= cfg["leg_eps"]:
        return Status.SINGULAR_LEG, None
    f0 = fn.ode(x0)
    if not (np.all(np.isfinite(x0)) and np.all(np.isfinite(f0)) and maxq <= cfg["max_rate"]):
        return Status.SINGULAR_LEG, None
    e0 = _scalar(m.fn.energy(x0, p)[0])
    xc0 = _scalar(m.fn.contact(x0, p))
    return -1, (x0, f0, g0, e0, xc0)


def _stance(fn: _Fns, cfg, x, f, g):
    """One stance from touchdown: ("running" never returned) -> (code or -1 on lift-off, t_lo, x_lo, steps)."""
    t, h, rejected = 0.0, cfg["h0"], False
    rtol, atol = cfg["rtol"], cfg["atol"]
    evals = 0
    while True:
        hs = min(h, cfg["t_max"] - t)
        with np.errstate(all="ignore"):
            xn, fnew, err, K = dop853.step(fn.ode, x, f, hs, rtol, atol)
        evals += 12
        if np.isfinite(err) and err < 1:
            factor = dop853.MAX_FACTOR if err == 0 else min(dop853.MAX_FACTOR,
                                                              dop853.SAFETY * err ** dop853.ERROR_EXPONENT)
            if rejected:
                factor = min(1.0, factor)
            t_old, t = t, t + hs
            if hs < cfg["min_step"]:
                return Status.SINGULAR_LEG, None, None, evals
            gn = fn.guard(xn)[0]
            if g < 0 <= gn:
                interp = dop853.dense(fn.ode, x, xn, hs, K)
                evals += 3
                a, fa, b, fb, side = 0.0, g, 1.0, gn, 0
                for _ in range(200):
                    sm = (a * fb - b * fa) / (fb - fa)
                    if not (a < sm < b):
                        sm = 0.5 * (a + b)
                    gs = fn.guard(interp(sm))[0]
                    if gs == 0:
                        a = b = sm
                        break
                    if gs < 0:
                        a, fa = sm, gs
                        if side == -1:
                            fb *= 0.5
                        side = -1
                    else:
                        b, fb = sm, gs
                        if side == 1:
                            fa *= 0.5
                        side = 1
                    if (b - a) * hs <= 1e-15 + 8.9e-16 * abs(t_old + sm * hs):
                        break
                # re-step to the root (the interpolant is less accurate than the step): Newton on
                # the step length with the guard rate, inside the bracket
                lo, hi, tau = 0.0, hs, b * hs
                for _ in range(12):
                    x_lo = dop853.step(fn.ode, x, f, tau, rtol, atol)[0]
                    evals += 11
                    gs, gd = fn.guard(x_lo)
                    if abs(gs) <= 1e-15 * (1 + np.max(np.abs(x_lo))) or hi - lo <= 4e-16 * (1 + tau):
                        break
                    lo, hi = (tau, hi) if gs < 0 else (lo, tau)
                    tn = tau - gs / gd
                    tau = tn if lo < tn < hi else 0.5 * (lo + hi)
                if fn.singular(x_lo, cfg):  # judged at the lift-off: the leg guard wins
                    return Status.SINGULAR_LEG, None, None, evals
                return -1, t_old + tau, x_lo, evals
            if fn.singular(xn, cfg):
                return Status.SINGULAR_LEG, None, None, evals
            if t >= cfg["t_max"]:
                return Status.NO_LIFTOFF, None, None, evals
            x, f, g, h, rejected = xn, fnew, gn, min(hs * factor, cfg["h_max"]), False
        else:
            factor = max(dop853.MIN_FACTOR, dop853.SAFETY * err ** dop853.ERROR_EXPONENT) if np.isfinite(err) \
                else dop853.MIN_FACTOR
            h, rejected = hs * factor, True
            if not h >= cfg["min_step"]:
                return Status.SINGULAR_LEG, None, None, evals


def _interpreted_run(eng: BatchEngine, v, alpha, beta, cap: int) -> dict:
    """The kernel's algorithm cell by cell on the interpreted CasADi functions (no compiler)."""
    m, p, n = eng.model, eng.p, v.size
    cfg = dict(zip(kn.CFG, eng.cfg(cap)))
    fn = _Fns(m, p)
    out = {"steps": np.zeros(n, dtype=np.int64), "status": np.full(n, Status.OK, dtype=np.int64),
           "alpha_next": np.full(n, np.nan), "stance_time": np.full(n, np.nan), "flight_time": np.full(n, np.nan),
           "liftoff": np.full((n, 4), np.nan), "energy_err": np.full(n, np.nan), "alpha_last": alpha.copy()}
    counters = dict.fromkeys(kn.COUNTERS, 0)
    g = cfg["g"]
    for c in range(n):
        h_td = _scalar(m.fn.touchdown_height(beta[c], p))
        while True:
            st, start = _start(fn, cfg, v[c], out["alpha_last"][c], beta[c])
            counters["rhs_evaluations"] += 1
            if st >= 0:
                out["status"][c] = st
                break
            x0, f0, g0, e0, xc0 = start
            counters["stances"] += 1
            st, t_lo, x_lo, evals = _stance(fn, cfg, x0, f0, g0)
            counters["rhs_evaluations"] += evals
            if st >= 0:
                out["status"][c] = st
                break
            counters["liftoffs_located"] += 1
            pos, vel = (np.asarray(a, dtype=float).ravel() for a in m.fn.com(x_lo, p))
            z, xd, zd = pos[1], vel[0], vel[1]
            t_f, a_next, fst = fl.flight(z, xd, zd, g, h_td)
            t_f, a_next, fst = float(t_f), float(a_next), Status(int(fst))
            if fst == Status.OK and not 0 <= a_next <= math.pi / 2:
                fst, t_f, a_next = Status.BACKWARD_LIFTOFF, math.nan, math.nan
            if out["steps"][c] == 0:
                e1 = _scalar(m.fn.energy(x_lo, p)[0])
                out["stance_time"][c], out["flight_time"][c], out["alpha_next"][c] = t_lo, t_f, a_next
                out["liftoff"][c] = (pos[0] - xc0, z, xd, zd)
                out["energy_err"][c] = abs(e1 - e0) / cfg["energy_scale"]
            if fst != Status.OK:
                out["status"][c] = fst
                break
            out["steps"][c] += 1
            out["alpha_last"][c] = a_next
            if out["steps"][c] >= cap:
                break
    out["counters"] = counters
    return out
