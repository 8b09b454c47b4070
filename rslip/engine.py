"""The batched stride engine: thousands of initial conditions advanced at once.

Whole strides run in one generated C loop per call (:mod:`rslip.kernel`): each lane takes its
adaptive DOP853 steps (the tableau of :mod:`rslip.dop853`, step control as scipy's DOP853),
lift-off is the root of the lift-off guard on the step's 7th-order dense output, flight is
ballistic, and a lane that survives a stride starts its next stride in place; lanes that finish
are refilled from a queue of cells shared by the threads of one call (the compiled call releases
the GIL, so one batch uses every core).

The failure rules are those of :mod:`rslip.rules`, with its constants (LEG_GUARD_EPS,
MAX_STANCE_TIME, MIN_STEP, MAX_RATE, TENSION_EPS), its status codes and its order of checks.
The engine and the accurate stride agree on the outcome and, for a successful stride, on α' to
~1e-10 rad at the default tolerance (tests/test_engine.py).

Without a C compiler (or with ``compiled=False``) each cell runs on the accurate stride
(:func:`rslip.accurate.stride`, at the engine's tolerances): one implementation of the rules,
one cell at a time, much slower; its α' agrees with the kernel's to the same ~1e-10 rad, and
its counters count stances and lift-offs only (the step counters are the kernel's).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from rslip import kernel as kn
from rslip.accurate import STRIDE_CAP, energy_scale, stride_from_state, touchdown_state
from rslip.compat import deprecated
from rslip.compiled import cores
from rslip.model import Model
from rslip.params import Params
from rslip.rules import kernel_settings, touchdown_status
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
    :func:`rslip.accurate.energy_scale`, with the work of the non-conservative forces balanced
    (|E_lo − E_td − W|; NaN where it failed); v_next: the first stride's next touchdown speed
    (parameters' unit, NaN unless it succeeded; v up to the integration error for a conservative
    model); alpha_last, v_last: the last touchdown angle (rad) and speed reached -- a
    non-conservative model carries each stride's landing speed to the next, a conservative one
    keeps the given v (the paper's map at fixed speed), as :func:`rslip.accurate.steps_to_fall`;
    stances: stance integrations done in total; counters: work done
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
    v_next: np.ndarray
    v_last: np.ndarray
    stances: int
    counters: dict = field(default_factory=dict)

    def reason(self, i: int) -> Status:
        """The :class:`rslip.status.Status` of cell ``i``."""
        return Status(int(self.status[i]))


class BatchEngine:
    """Advance many strides of one model and parameter set at once.

    Args:
        model: model or name; params: its parameters.
        rtol, atol: DOP853 tolerances; by default chosen by the task: :data:`STRIDE_TOL` (1e-10)
            for single strides, :data:`STEPS_TO_FALL_TOL` (1e-8) for steps-to-fall (cap > 1).
        threads: threads sharing one batch (default: every core, at most one per 64 cells).
        compiled: False forces the fallback without a compiler: the accurate stride per cell, at the
            engine's tolerances (for tests and comparisons).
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
        rules = kernel_settings(tu)
        self.t_max, self.min_step = rules["t_max"], rules["min_step"]
        self.h0, self.h_max = 1e-2 * tu, 0.25 * tu
        self._cfg = dict(h0=self.h0, h_max=self.h_max, g=params.gravity, energy_scale=energy_scale(params), **rules)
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
            threads = self.threads or cores()
            threads = max(1, min(threads, -(-n // kn.LANES)))
            out = self.kernel.run(v, alpha, beta, self.p, self.cfg(int(cap)), int(cap), threads=threads)
        else:
            out = self._run_accurate(v, alpha, beta, int(cap))
        return BatchResult(steps=out["steps"], status=out["status"], alpha_next=out["alpha_next"],
                           stance_time=out["stance_time"], flight_time=out["flight_time"], liftoff=out["liftoff"],
                           energy_rel_error=out["energy_err"], alpha_last=out["alpha_last"],
                           v_next=out["v_next"], v_last=out["v_last"], stances=out["counters"]["stances"],
                           counters=out["counters"])

    def _run_accurate(self, v, alpha, beta, cap: int) -> dict:
        """The fallback without a compiler: each cell's strides on the accurate stride
        (:func:`rslip.accurate.stride_from_state`) at this run's tolerances, with the kernel's
        outputs: those of the first stride, the status of the stride that ended the run
        (``Status.OK`` at the cap), the stances started and the lift-offs located; the speed
        carried from stride to stride for a non-conservative model."""
        n, m, prm, tu = v.size, self.model, self.params, self.params.time_scale
        rtol, atol = self.tolerances(cap)
        out = {"steps": np.zeros(n, dtype=np.int64), "status": np.full(n, Status.OK, dtype=np.int64),
               "alpha_next": np.full(n, np.nan), "stance_time": np.full(n, np.nan),
               "flight_time": np.full(n, np.nan), "liftoff": np.full((n, 4), np.nan),
               "energy_err": np.full(n, np.nan), "alpha_last": alpha.copy(), "v_next": np.full(n, np.nan),
               "v_last": v.copy()}
        counters = dict.fromkeys(kn.COUNTERS, 0)
        for c in range(n):
            for k in range(cap):
                x_td = touchdown_state(m, prm, out["v_last"][c], out["alpha_last"][c], beta[c])
                st = touchdown_status(m, self.p, x_td, tu)  # the kernel counts the stances that start
                if st != Status.OK:
                    out["status"][c] = st
                    break
                counters["stances"] += 1
                r = stride_from_state(m, prm, x_td, beta[c], rtol=rtol, atol=atol)
                if r.liftoff is not None:
                    counters["liftoffs_located"] += 1
                if k == 0:
                    out["alpha_next"][c], out["stance_time"][c], out["flight_time"][c] = (
                        r.alpha_next, r.stance_time, r.flight_time)
                    out["v_next"][c], out["energy_err"][c] = r.v_next, r.energy_rel_error
                    if r.liftoff is not None:
                        lo = r.liftoff
                        out["liftoff"][c] = (lo.x, lo.z, lo.xd, lo.zd)
                if not r.ok:
                    out["status"][c] = r.status
                    break
                out["steps"][c] += 1
                out["alpha_last"][c] = r.alpha_next
                if not m.conservative:
                    out["v_last"][c] = r.v_next
        out["counters"] = counters
        return out
