"""The batched stride engine: thousands of initial conditions advanced at once.

Every lane integrates its own stance with the 8th-order Dormand–Prince pair (the coefficients
of scipy's DOP853, error estimate and step-size control as there), built as one CasADi
function from the generated ``stance_ode`` and guards, and evaluated for all active lanes per
call by a compiled C loop (:func:`rslip.compiled.batched`; interpreted when no compiler).
Lift-off is located inside the step by re-stepping: Newton on the step length τ with the
generated guard rate dg/dt, safeguarded by the bracket. Finished lanes drop out and are
refilled from the queue; a lane that survives a stride starts its next stride in place.

The failure rules are those of :mod:`rslip.stride` (same guards, thresholds and order of
checks), so the two agree on the outcome and, for a successful stride, on α' to ~1e-10 rad.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import casadi as ca
import numpy as np
from scipy.integrate._ivp import dop853_coefficients as _dop

from rslip import flight as fl
from rslip.compiled import BUILD_LOCK, batched
from rslip.model import Model, load
from rslip.params import Params, time_scale
from rslip.stride import LEG_GUARD_EPS, MAX_RATE, MAX_STANCE_TIME, MIN_STEP

CODES = {name: i for i, name in enumerate(fl.REASONS)}  # status name -> integer code
_SAFETY, _MIN_FACTOR, _MAX_FACTOR = 0.9, 0.2, 10.0


@functools.cache
def _step_function(model_name: str) -> ca.Function:
    """One DOP853 step of the stance ODE with its error norm and the guards at the new state.

    Inputs: x (nx), f0 = f(x) (nx), p, h (step length), tol = (rtol, atol).
    Outputs: x_new, f_new = f(x_new), err (scipy's DOP853 error norm; accept when ≤ 1),
    g (lift-off guard at x_new), gd (its rate dg/dt), leg (leg guards at x_new, min).
    """
    m = load(model_name)
    nx, npar = m.nx, len(m.param_names)
    x, f0 = ca.SX.sym("x", nx), ca.SX.sym("f0", nx)
    p, h, tol = ca.SX.sym("p", npar), ca.SX.sym("h"), ca.SX.sym("tol", 2)
    A, B, E3, E5 = _dop.A, _dop.B, _dop.E3, _dop.E5
    K = [f0]
    for s in range(1, _dop.N_STAGES):
        dy = sum((A[s, j] * K[j] for j in range(s) if A[s, j] != 0), ca.SX.zeros(nx))
        K.append(m.stance_ode(x + h * dy, p))
    x_new = x + h * sum((B[i] * K[i] for i in range(_dop.N_STAGES)), ca.SX.zeros(nx))
    f_new = m.stance_ode(x_new, p)
    K.append(f_new)
    scale = tol[1] + tol[0] * ca.fmax(ca.fabs(x), ca.fabs(x_new))
    e5 = sum((E5[i] * K[i] for i in range(len(K)) if E5[i] != 0), ca.SX.zeros(nx)) / scale
    e3 = sum((E3[i] * K[i] for i in range(len(K)) if E3[i] != 0), ca.SX.zeros(nx)) / scale
    n5, n3 = ca.sumsqr(e5), ca.sumsqr(e3)
    denom = n5 + 0.01 * n3
    err = ca.if_else(denom > 0, ca.fabs(h) * n5 / ca.sqrt(denom * nx + 1e-300), 0.0)
    g, gd = m.liftoff_guard(x_new, p)
    leg = ca.mmin(m.leg_guard(x_new, p))
    return ca.Function(f"{model_name}_dop853_step", [x, f0, p, h, tol], [x_new, f_new, err, g, gd, leg],
                       ["x", "f0", "p", "h", "tol"], ["x_new", "f_new", "err", "g", "gd", "leg"])



#: events of one advance: 0 running, 1 lift-off inside the step, 2 singular leg, 3 no lift-off
RUNNING, CROSSED, SINGULAR, TIMEOUT = 0, 1, 2, 3


@functools.cache
def _advance_function(model_name: str) -> ca.Function:
    """One controlled step for a lane: the DOP853 step, acceptance, the next step length and the
    events, all in one compiled graph (so the Python loop only reads the event codes).

    Inputs: x, f0, p, h, t, g (lift-off guard at x), cfg = (rtol, atol, h_max, t_max, min_step,
    leg_eps, max_rate). Outputs: x_out, f_out, g_out (the new state if accepted, else unchanged), h_next,
    t_out, event (RUNNING/CROSSED/SINGULAR/TIMEOUT), h_used, g_new, gd_new (the tried step's
    guard and its rate, for locating lift-off).
    """
    m = load(model_name)
    nx, npar = m.nx, len(m.param_names)
    step = _step_function(model_name)
    x, f0, p = ca.SX.sym("x", nx), ca.SX.sym("f0", nx), ca.SX.sym("p", npar)
    h, t, g, cfg = ca.SX.sym("h"), ca.SX.sym("t"), ca.SX.sym("g"), ca.SX.sym("cfg", 7)
    rtol, atol, h_max, t_max, min_step, leg_eps, max_rate = (cfg[i] for i in range(7))
    hs = ca.fmin(h, t_max - t + 1e-12)
    x_new, f_new, err, g_new, gd_new, leg = step(x, f0, p, hs, ca.vertcat(rtol, atol))
    finite = ca.logic_and(err == err, ca.fabs(err) < ca.inf)
    accept = ca.logic_and(finite, err <= 1)
    factor = ca.if_else(err > 0, _SAFETY * ca.power(ca.fmax(err, 1e-300), -1.0 / 8.0), _MAX_FACTOR)
    factor = ca.if_else(finite, factor, _MIN_FACTOR)
    h_next = ca.if_else(accept, ca.fmin(hs * ca.fmin(ca.fmax(factor, _MIN_FACTOR), _MAX_FACTOR), h_max),
                        hs * ca.fmin(ca.fmax(factor, _MIN_FACTOR), 1.0))
    cross = ca.logic_and(accept, ca.logic_and(g < 0, g_new >= 0))
    sing = ca.logic_and(ca.logic_not(cross), ca.logic_or(
        ca.logic_and(accept, ca.logic_or(ca.logic_or(leg <= leg_eps, hs < min_step),
                                         ca.mmax(ca.fabs(x_new[m.nq:])) > max_rate)),
        ca.logic_and(ca.logic_not(accept), h_next < min_step)))
    t_out = ca.if_else(accept, t + hs, t)
    timeout = ca.logic_and(ca.logic_not(ca.logic_or(cross, sing)), t_out >= t_max - 1e-12)
    event = ca.if_else(cross, CROSSED, ca.if_else(sing, SINGULAR, ca.if_else(timeout, TIMEOUT, RUNNING)))
    x_out = ca.if_else(accept, x_new, x)
    f_out = ca.if_else(accept, f_new, f0)
    g_out = ca.if_else(accept, g_new, g)
    return ca.Function(f"{model_name}_dop853_advance", [x, f0, p, h, t, g, cfg],
                       [x_out, f_out, g_out, h_next, t_out, event, hs, g_new, gd_new],
                       ["x", "f0", "p", "h", "t", "g", "cfg"],
                       ["x_out", "f_out", "g_out", "h_next", "t_out", "event", "h_used", "g_new", "gd_new"])


def _kernels(model_name: str):
    with BUILD_LOCK:
        return _kernels_unlocked(model_name)


@functools.cache
def _kernels_unlocked(model_name: str):
    m = load(model_name)
    return dict(step=batched(_step_function(model_name)), advance=batched(_advance_function(model_name)),
                ode=batched(m.stance_ode),
                touchdown=batched(m.touchdown), guard=batched(m.liftoff_guard), leg=batched(m.leg_guard),
                com=batched(m.com), contact=batched(m.contact), energy=batched(m.energy),
                h_td=batched(m.touchdown_height))


@dataclass(frozen=True)
class BatchResult:
    """Per-initial-condition results, arrays of shape (n,).

    steps: successful strides (steps-to-fall); status: code of the failure that ended the run
    (``CODES``; ``CODES['ok']`` when the cap was reached); alpha_next, stance_time,
    flight_time, liftoff (n, 4: x, z, xd, zd), energy_rel_error: of the first stride (NaN
    where it failed); alpha_last: the last touchdown angle reached; stances: stance
    integrations done in total.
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

    def reason(self, i: int) -> str:
        return fl.REASONS[int(self.status[i])]


class BatchEngine:
    """Advance many strides of one model and parameter set at once.

    Args:
        model: model or name; params: its parameters.
        rtol, atol: DOP853 tolerances (default 1e-10: α' within ~1e-10 rad of the accurate
            stride at 1e-12).
        lanes: number of stances advanced together per call.
    """

    def __init__(self, model: Model | str, params: Params, *, rtol: float = 1e-10, atol: float = 1e-10,
                 lanes: int = 2048):
        self.model = load(model) if isinstance(model, str) else model
        if params.model != self.model:
            raise ValueError(f"parameters are for the {params.model!r} model, not {self.model.name!r}")
        self.params = params
        self.p = params.vector(self.model.param_names)
        self.tol = np.array([rtol, atol], dtype=float)
        self.lanes = int(lanes)
        self.k = _kernels(self.model.name)
        tu = time_scale(params)
        self.t_max, self.min_step = MAX_STANCE_TIME * tu, MIN_STEP * tu
        self.h0, self.h_max = 1e-2 * tu, 0.25 * tu
        self.cfg = np.array([rtol, atol, self.h_max, self.t_max, self.min_step, LEG_GUARD_EPS, MAX_RATE / tu])

    # -- public --------------------------------------------------------------------------
    def strides(self, v, alpha, beta) -> BatchResult:
        """One stride from each (v, alpha, beta) (arrays broadcast together; rad)."""
        return self.run(v, alpha, beta, cap=1)

    def steps_to_fall(self, v, alpha, beta, *, cap: int = 24) -> BatchResult:
        """Steps-to-fall from each (v, alpha, beta), at most ``cap`` strides each."""
        return self.run(v, alpha, beta, cap=cap)

    # -- the lane machine ------------------------------------------------------------------
    def run(self, v, alpha, beta, *, cap: int) -> BatchResult:
        v, alpha, beta = (np.ravel(a).astype(float) for a in np.broadcast_arrays(v, alpha, beta))
        n = v.size
        nx = self.model.nx
        out = BatchResult(steps=np.zeros(n, dtype=np.int64), status=np.full(n, CODES[fl.OK], dtype=np.int64),
                          alpha_next=np.full(n, np.nan), stance_time=np.full(n, np.nan),
                          flight_time=np.full(n, np.nan), liftoff=np.full((n, 4), np.nan),
                          energy_rel_error=np.full(n, np.nan), alpha_last=alpha.copy(), stances=0)
        h_td_all = self.k["h_td"](n, beta, self.p)[0][:, 0]
        queue = 0
        # lane arrays: which IC, state, f(state), step, time, guard, energy and contact at touchdown
        lanes = (np.zeros(0, dtype=np.int64), np.zeros((0, nx)), np.zeros((0, nx)), *(np.zeros(0) for _ in range(5)))
        stances = 0
        cur_alpha = alpha.copy()
        while True:
            ic, X, F, H, T, G, E0, XC = lanes
            if ic.size == 0:
                if queue >= n:
                    break
                new = np.arange(queue, min(n, queue + self.lanes))
                queue = new[-1] + 1
                lanes, started = self._start(lanes, new, v, cur_alpha, beta, out)
                stances += started
                continue
            m = ic.size
            Xo, Fo, Go, H, T, ev, Hs, g_new, gd_new = self.k["advance"](m, X, F, self.p, H, T, G, self.cfg)
            H, T, ev = H[:, 0], T[:, 0], ev[:, 0]
            finished = ev != RUNNING
            cross = ev == CROSSED
            if cross.any():
                # lift-off inside an accepted step: locate it by re-stepping from the step's start
                idx = np.flatnonzero(cross)
                tau, x_lo = self._locate(X[idx], F[idx], Hs[idx, 0], G[idx], g_new[idx, 0], gd_new[idx, 0],
                                         Xo[idx])
                self._liftoff(ic[idx], T[idx] - Hs[idx, 0] + tau, x_lo, E0[idx], XC[idx], v, beta, h_td_all,
                              cur_alpha, out, cap)
            out.status[ic[ev == SINGULAR]] = CODES[fl.SINGULAR_LEG]
            out.status[ic[ev == TIMEOUT]] = CODES[fl.NO_LIFTOFF]
            X, F, G = Xo, Fo, Go[:, 0]
            if not finished.any():
                lanes = (ic, X, F, H, T, G, E0, XC)
                continue
            # lanes that lifted off and continue their steps-to-fall restart in place; free lanes
            # are refilled from the queue in batches (each start costs several kernel calls)
            again = finished & (out.status[ic] == CODES[fl.OK]) & (out.steps[ic] < cap) & cross
            restart = ic[again]
            keep = ~finished
            ic, X, F, H, T, G, E0, XC = (a[keep] for a in (ic, X, F, H, T, G, E0, XC))
            free = self.lanes - ic.size - restart.size
            if queue < n and free >= max(1, self.lanes // 8):
                new = np.arange(queue, min(n, queue + free))
                queue = new[-1] + 1
                restart = np.concatenate([restart, new])
            lanes = (ic, X, F, H, T, G, E0, XC)
            if restart.size:
                lanes, started = self._start(lanes, restart, v, cur_alpha, beta, out)
                stances += started
        out.alpha_last[:] = cur_alpha
        return BatchResult(**{**out.__dict__, "stances": stances})

    def _start(self, lanes, ids, v, cur_alpha, beta, out):
        """Append the touchdown states of ``ids`` to the lane arrays; returns (lanes, started)."""
        started = self._touchdown(ids, v, cur_alpha, beta, out)
        if started is None:
            return lanes, 0
        ids, x0, f0, g0, e0, xc = started
        ic, X, F, H, T, G, E0, XC = lanes
        return (np.concatenate([ic, ids]), np.vstack([X, x0]), np.vstack([F, f0]),
                np.concatenate([H, np.full(ids.size, self.h0)]), np.concatenate([T, np.zeros(ids.size)]),
                np.concatenate([G, g0]), np.concatenate([E0, e0]), np.concatenate([XC, xc])), ids.size

    def _touchdown(self, ids, v, cur_alpha, beta, out):
        """Touchdown states of the lanes ``ids``; fails spring-tension and singular starts."""
        k = ids.size
        x0 = self.k["touchdown"](k, v[ids], cur_alpha[ids], beta[ids], self.p)[0]
        g0, rate = self.k["guard"](k, x0, self.p)
        leg = self.k["leg"](k, x0, self.p)[0].min(axis=1)
        nq = self.model.nq
        tension = rate[:, 0] > 1e-12 * np.maximum(1.0, np.abs(x0[:, nq:]).max(axis=1))
        singular = ~tension & (leg <= LEG_GUARD_EPS)
        out.status[ids[tension]] = CODES[fl.SPRING_TENSION]
        out.status[ids[singular]] = CODES[fl.SINGULAR_LEG]
        ok = ~(tension | singular)
        if not ok.any():
            return None
        ids, x0, g0 = ids[ok], x0[ok], g0[ok, 0]
        f0 = self.k["ode"](ids.size, x0, self.p)[0]
        e0 = self.k["energy"](ids.size, x0, self.p)[0][:, 0]
        xc = self.k["contact"](ids.size, x0, self.p)[0][:, 0]
        return ids, x0, f0, g0, e0, xc

    def _locate(self, X, F, H, g_lo, g_hi, gd_hi, x_hi):
        """Step length τ in (0, H] where the lift-off guard of step(X, τ) is zero, per lane.

        Newton on τ with the guard rate dg/dt at step(X, τ), kept inside the bracket (bisection
        when it leaves). Returns τ and the state step(X, τ), shape (m,) and (m, nx).
        """
        m = X.shape[0]
        lo, hi = np.zeros(m), H.copy()
        tau = np.where(gd_hi > 0, H - g_hi / np.where(gd_hi > 0, gd_hi, 1.0), H * (-g_lo) / (g_hi - g_lo))
        tau_eval, x_best = H.copy(), x_hi.copy()
        active = np.ones(m, dtype=bool)
        for _ in range(60):
            idx = np.flatnonzero(active)
            t = tau[idx]
            t = np.where((t > lo[idx]) & (t < hi[idx]) & np.isfinite(t), t, 0.5 * (lo[idx] + hi[idx]))
            xn, _, _, g, gd, _ = self.k["step"](idx.size, X[idx], F[idx], self.p, t, self.tol)
            g, gd = g[:, 0], gd[:, 0]
            x_best[idx], tau_eval[idx] = xn, t
            neg = g < 0
            lo[idx] = np.where(neg, t, lo[idx])
            hi[idx] = np.where(neg, hi[idx], t)
            done = (np.abs(g) <= 1e-15 * (1 + np.abs(xn).max(axis=1))) | (hi[idx] - lo[idx] <= 4e-16 * (1 + t))
            with np.errstate(divide="ignore", invalid="ignore"):
                tau[idx] = t - g / gd
            active[idx[done]] = False
            if not active.any():
                break
        return tau_eval, x_best

    def _liftoff(self, ids, t_lo, x_lo, e0, xc0, v, beta, h_td_all, cur_alpha, out, cap):
        """Flight after lift-off for the lanes ``ids``; updates results and next α."""
        k = ids.size
        pos, vel = self.k["com"](k, x_lo, self.p)
        z, xd, zd = pos[:, 1], vel[:, 0], vel[:, 1]
        t_f, a_next, st = fl.flight(z, xd, zd, self.params.g, h_td_all[ids])
        ok = st == fl.OK
        ok &= (a_next >= 0) & (a_next <= math.pi / 2)
        codes = np.array([CODES[s] for s in st], dtype=np.int64)
        codes[(st == fl.OK) & ~ok] = CODES[fl.BACKWARD_LIFTOFF]
        first = out.steps[ids] == 0
        f_ids = ids[first]
        if f_ids.size:
            e1 = self.k["energy"](k, x_lo, self.p)[0][:, 0]
            out.stance_time[f_ids] = t_lo[first]
            out.flight_time[f_ids] = t_f[first]
            out.alpha_next[f_ids] = a_next[first]
            out.liftoff[f_ids] = np.column_stack([pos[:, 0] - xc0, z, xd, zd])[first]
            out.energy_rel_error[f_ids] = (np.abs(e1 - e0) / np.abs(e0))[first]
        out.status[ids] = codes
        out.steps[ids[ok]] += 1
        cur_alpha[ids[ok]] = a_next[ok]

