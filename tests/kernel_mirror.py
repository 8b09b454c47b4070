"""A Python mirror of the stance kernel's algorithm (rslip/stance_kernel.c.in), step for step: the
tests' oracle for the kernel's step control and lift-off location (the same trial steps and
right-hand-side evaluations). Not part of the library: rslip without a compiler runs the
accurate stride per cell (``rslip.engine.BatchEngine(..., compiled=False)``)."""
import numpy as np

from rslip import dop853
from rslip import flight as fl
from rslip import kernel as kn
from rslip.rules import GUARD_STATUS, touchdown_guards
from rslip.status import Status


def _scalar(a) -> float:
    return float(np.asarray(a, dtype=float).ravel()[0])


class _Fns:
    """The model's functions at fixed p, interpreted, returning flat numpy arrays."""

    def __init__(self, m, p):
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
                    or np.max(np.abs(x[self.m.rates])) > cfg["max_rate"])


def _start(fn, cfg, v, alpha, beta):
    """Touchdown: (status code or -1, (x0, f0, g0, e0, xc0)), as start_stride in the kernel; e0 is the
    energy minus the work at touchdown."""
    m, p = fn.m, fn.p
    x0 = np.asarray(m.fn.touchdown(v, alpha, beta, p), dtype=float).ravel()
    maxq = float(np.max(np.abs(x0[m.rates])))
    eps = cfg["tension_eps"] * max(1.0, maxq)
    for g, rate, status in zip(*touchdown_guards(m, p, x0), GUARD_STATUS):
        if g > eps or (g >= -eps and rate > eps):
            return status, None
    g0, _ = fn.guard(x0)
    if fn.leg(x0) <= cfg["leg_eps"]:
        return Status.SINGULAR_LEG, None
    f0 = fn.ode(x0)
    if not (np.all(np.isfinite(x0)) and np.all(np.isfinite(f0)) and maxq <= cfg["max_rate"]):
        return Status.SINGULAR_LEG, None
    e0 = _scalar(m.fn.energy(x0, p)[0]) - _scalar(m.fn.work(x0, p))
    xc0 = _scalar(m.fn.contact(x0, p))
    return -1, (x0, f0, g0, e0, xc0)


def _stance(fn, cfg, x, f, g):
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
                    if abs(gs) <= 1e-15 * (1 + np.max(np.abs(x_lo[:2 * fn.m.nq]))) or hi - lo <= 4e-16 * (1 + tau):
                        break
                    if not fn.m.conservative and abs(gs) <= 1e-15 * (1 + tau) * abs(gd):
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


def interpreted_run(eng, v, alpha, beta, cap: int) -> dict:
    """The kernel's algorithm cell by cell on the interpreted CasADi functions (no compiler)."""
    m, p, n = eng.model, eng.p, v.size
    cfg = dict(zip(kn.CFG, eng.cfg(cap)))
    fn = _Fns(m, p)
    out = {"steps": np.zeros(n, dtype=np.int64), "status": np.full(n, Status.OK, dtype=np.int64),
           "alpha_next": np.full(n, np.nan), "stance_time": np.full(n, np.nan), "flight_time": np.full(n, np.nan),
           "liftoff": np.full((n, 4), np.nan), "energy_err": np.full(n, np.nan), "alpha_last": alpha.copy(),
           "v_next": np.full(n, np.nan), "v_last": v.astype(float)}
    counters = dict.fromkeys(kn.COUNTERS, 0)
    g = cfg["g"]
    for c in range(n):
        h_td = _scalar(m.fn.touchdown_height(beta[c], p))
        while True:
            st, start = _start(fn, cfg, out["v_last"][c], out["alpha_last"][c], beta[c])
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
            if out["steps"][c] == 0:
                e1 = _scalar(m.fn.energy(x_lo, p)[0]) - _scalar(m.fn.work(x_lo, p))
                out["stance_time"][c], out["flight_time"][c], out["alpha_next"][c] = t_lo, t_f, a_next
                out["liftoff"][c] = (pos[0] - xc0, z, xd, zd)
                out["energy_err"][c] = abs(e1 - e0) / cfg["energy_scale"]
                if fst == Status.OK:
                    out["v_next"][c] = float(fl.touchdown_speed(z, xd, zd, g, h_td))
            if fst != Status.OK:
                out["status"][c] = fst
                break
            out["steps"][c] += 1
            out["alpha_last"][c] = a_next
            if not m.conservative:
                out["v_last"][c] = float(fl.touchdown_speed(z, xd, zd, g, h_td))
            if out["steps"][c] >= cap:
                break
    out["counters"] = counters
    return out
