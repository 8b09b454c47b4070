"""Periodic strides as nonlinear programs: direct collocation of the stance, solved by IPOPT.

Unknowns: the stance state on a Legendre collocation grid (``N`` intervals of degree ``d``,
free stance duration T_s), the flight time t_f and the free angle of the fixed point (β given
α, or α given β). Constraints (paper equations in brackets):

* the touchdown state from (ṽ, α, β) [13]; collocation of the generated ``stance_ode`` [11];
* the lift-off guard zero at the end of stance [14] and non-positive inside (spring compressed),
  the leg guards positive (no singular leg);
* forward lift-off [15]; ballistic flight to the touchdown height with t_f a variable and the
  descending branch required [12, 16] (a closed-form flight time with a square root gives IPOPT
  invalid numbers, docs/numerics.md);
* periodicity: the next touchdown velocity has angle α [17] (the speed follows from energy).

The slope dα_{i+1}/dα_i comes from the implicit-function theorem on the discretised stride
(the collocation equations with the lift-off guard pin the stance duration, so the lift-off
time correction, the saltation, is included exactly); the full-state monodromy of the
touchdown velocity (xd, zd) gives eigenvalues {1 (energy), slope}. Every solution is checked by
re-simulating it with the accurate stride; a failed solve is reported as such.
"""
from __future__ import annotations

import functools
import math
import threading
import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from rslip import flight as fl
from rslip.compiled import BUILD_LOCK
from rslip.model import Model, load
from rslip.params import Params
from rslip.shooting import FixedPoint
from rslip.stride import LEG_GUARD_EPS, MAX_STANCE_TIME, integrate_stance, stride

N_INTERVALS, DEGREE = 16, 4
_IPOPT_LOCK = threading.Lock()
IPOPT = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.tol": 1e-12,
         "ipopt.acceptable_tol": 1e-10, "ipopt.max_iter": 200, "ipopt.mu_strategy": "adaptive"}


def _collocation_matrices(d: int):
    tau = np.append(0, ca.collocation_points(d, "legendre"))
    C, D = np.zeros((d + 1, d + 1)), np.zeros(d + 1)
    for j in range(d + 1):
        p = np.poly1d([1])
        for r in range(d + 1):
            if r != j:
                p *= np.poly1d([1, -tau[r]]) / (tau[j] - tau[r])
        D[j] = p(1.0)
        dp = np.polyder(p)
        for r in range(d + 1):
            C[j, r] = dp(tau[r])
    return tau, C, D


@dataclass(frozen=True)
class _Problem:
    """The symbolic discretised stride of one model (see the module docstring)."""

    nw: int
    G: ca.Function           # (w, u=(v, alpha, beta), p) -> square residual
    H: ca.Function           # (w, u, p) -> inequalities (must be >= 0)
    out: ca.Function         # (w, u, p) -> (alpha_next, xd_next, zd_next, T_s, t_f)
    jac: ca.Function         # (w, u, p) -> (dG/dw, dG/du, d out/dw, d out/du)
    slices: dict


def _problem(model_name: str, N: int = N_INTERVALS, d: int = DEGREE) -> _Problem:
    with BUILD_LOCK:
        return _problem_unlocked(model_name, N, d)


@functools.cache
def _problem_unlocked(model_name: str, N: int, d: int) -> _Problem:
    m = load(model_name)
    nx, npar = m.nx, len(m.param_names)
    tau, C, D = _collocation_matrices(d)
    npts = N * (d + 1) + 1
    w = ca.SX.sym("w", npts * nx + 2)
    u, p = ca.SX.sym("u", 3), ca.SX.sym("p", npar)
    v, alpha, beta = u[0], u[1], u[2]
    X = [w[i * nx:(i + 1) * nx] for i in range(npts)]
    Ts, tf = w[npts * nx], w[npts * nx + 1]
    g_grav = m.scales(p)[1]
    h = Ts / N
    res = [X[0] - m.touchdown(v, alpha, beta, p)]
    ineq = []
    for k in range(N):
        Xk = X[k * (d + 1):(k + 1) * (d + 1) + 1]   # interval start, d collocation points, next start
        for r in range(1, d + 1):
            xp = sum(C[j, r] * Xk[j] for j in range(d + 1))
            res.append(h * m.stance_ode(Xk[r], p) - xp)
        res.append(Xk[d + 1] - sum(D[j] * Xk[j] for j in range(d + 1)))
        for r in range(1, d + 2):
            if not (k == N - 1 and r == d + 1):
                ineq.append(-m.liftoff_guard(Xk[r], p)[0])     # spring compressed inside
            ineq.append(m.leg_guard(Xk[r], p) - LEG_GUARD_EPS)  # no singular leg
    x_lo = X[-1]
    res.append(m.liftoff_guard(x_lo, p)[0])
    pos, vel = m.com(x_lo, p)
    z, xd, zd = pos[1], vel[0], vel[1]
    h_td = m.touchdown_height(beta, p)
    res.append(z + zd * tf - 0.5 * g_grav * tf**2 - h_td)
    zd_next = zd - g_grav * tf
    ineq += [xd, -zd_next, tf, Ts]
    alpha_next = ca.atan2(-zd_next, xd)
    Gv, Hv = ca.vertcat(*res), ca.vertcat(*ineq)
    outv = ca.vertcat(alpha_next, xd, zd_next, Ts, tf)
    G = ca.Function("G", [w, u, p], [Gv])
    H = ca.Function("H", [w, u, p], [Hv])
    out = ca.Function("out", [w, u, p], [outv])
    jac = ca.Function("stride_jacobians", [w, u, p], [ca.jacobian(Gv, w), ca.jacobian(Gv, u), ca.jacobian(outv, w),
                                         ca.jacobian(outv, u)])
    return _Problem(w.numel(), G, H, out, jac, {"npts": npts, "nx": nx, "N": N, "d": d, "tau": tau})


def _solver(model_name: str, free: str, N: int = N_INTERVALS, d: int = DEGREE):
    """IPOPT solver of the fixed-point NLP; ``free`` is the unknown angle ('alpha' or 'beta')."""
    with BUILD_LOCK:
        return _solver_unlocked(model_name, free, N, d)


@functools.cache
def _solver_unlocked(model_name: str, free: str, N: int, d: int):
    prob = _problem(model_name, N, d)
    m = load(model_name)
    npar = len(m.param_names)
    w, a_free = ca.SX.sym("w", prob.nw), ca.SX.sym("a")
    P = ca.SX.sym("P", npar + 2)          # p, v, the given angle
    p, v, given = P[:npar], P[npar], P[npar + 1]
    alpha, beta = (a_free, given) if free == "alpha" else (given, a_free)
    u = ca.vertcat(v, alpha, beta)
    outv = prob.out(w, u, p)
    g = ca.vertcat(prob.G(w, u, p), ca.sin(outv[0] - alpha), prob.H(w, u, p))
    nlp = {"x": ca.vertcat(w, a_free), "p": P, "f": 0, "g": g}
    solver = ca.nlpsol(f"fixed_point_{model_name}_{free}", "ipopt", nlp, {**IPOPT, "expand": True})
    n_eq = prob.G.size1_out(0) + 1
    n_in = prob.H.size1_out(0)
    lbg = np.concatenate([np.zeros(n_eq), np.zeros(n_in)])
    ubg = np.concatenate([np.zeros(n_eq), np.full(n_in, np.inf)])
    return solver, lbg, ubg


def _guess_from_simulation(model: Model, params: Params, v: float, alpha: float, beta: float,
                           N: int = N_INTERVALS, d: int = DEGREE):
    """Collocation guess w from the accurate stride at (alpha, beta); None if it fails."""
    res = stride(model, params, v, alpha, beta)
    if not res.ok:
        return None
    p = params.vector()
    tu = params.time_scale
    _, t_lo, _, sol = integrate_stance(model, p, res.touchdown_state, t_max=MAX_STANCE_TIME * tu, time_unit=tu,
                                       dense=True)
    tau = _problem(model.name, N, d).slices["tau"]
    times = np.concatenate([(k + tau) / N for k in range(N)] + [np.array([1.0])]) * t_lo
    X = sol(np.minimum(times, sol.t_max)).T
    return np.concatenate([X.ravel(), [t_lo, res.flight_time]])


@dataclass(frozen=True)
class Solution:
    """A fixed point from collocation with its diagnostics."""

    point: FixedPoint | None
    success: bool
    status: str
    iterations: int
    w: np.ndarray | None
    eigenvalues: tuple[complex, ...] = ()
    solve_seconds: float = math.nan


def solve(model: Model, params: Params, v: float, *, alpha: float | None = None, beta: float | None = None,
          guess_alpha: float | None = None, guess_beta: float | None = None, warm: np.ndarray | None = None,
          N: int = N_INTERVALS, d: int = DEGREE) -> Solution:
    """One fixed point: given ``alpha`` find β, or given ``beta`` find α (rad).

    The initial guess is ``warm`` (a previous solution's w, with the guess angles) or a
    simulation of the accurate stride at (guess_alpha, guess_beta).
    """
    if (alpha is None) == (beta is None):
        raise ValueError("give exactly one of alpha and beta")
    free = "beta" if alpha is not None else "alpha"
    a0 = guess_alpha if alpha is None else alpha
    b0 = guess_beta if beta is None else beta
    if a0 is None or b0 is None:
        raise ValueError(f"a guess for {free} is needed (guess_{free})")
    w0 = warm if warm is not None else _guess_from_simulation(model, params, v, a0, b0, N, d)
    if w0 is None:
        return Solution(None, False, "initial guess: the simulated stride fails", 0, None)
    solver, lbg, ubg = _solver(model.name, free, N, d)
    p = params.vector()
    given = alpha if alpha is not None else beta
    x0 = np.concatenate([w0, [b0 if free == "beta" else a0]])
    lbx = np.full(x0.size, -np.inf)
    ubx = np.full(x0.size, np.inf)
    lbx[-1], ubx[-1] = 1e-6, math.pi / 2 - 1e-6
    with _IPOPT_LOCK:  # IPOPT's default linear solver (MUMPS) is not thread-safe
        t0 = time.perf_counter()
        sol = solver(x0=x0, p=np.concatenate([p, [v, given]]), lbg=lbg, ubg=ubg, lbx=lbx, ubx=ubx)
        seconds = time.perf_counter() - t0
        stats = solver.stats()
    ok = bool(stats["success"])
    xs = np.asarray(sol["x"]).ravel()
    w, a_free = xs[:-1], float(xs[-1])
    a, b = (a_free, beta) if free == "alpha" else (alpha, a_free)
    if not ok:
        return Solution(None, False, stats["return_status"], int(stats["iter_count"]), w, (), seconds)
    slope, eig = sensitivities(model, params, v, a, b, w, N, d)
    prob = _problem(model.name, N, d)
    o = np.asarray(prob.out(w, [v, a, b], p)).ravel()
    check = stride(model, params, v, a, b)
    residual = abs(check.alpha_next - a) if check.ok else math.inf
    fp = FixedPoint(a, b, slope, float(o[3]), float(o[4]), residual, "collocation")
    good = check.ok and residual < 1e-6
    return Solution(fp if good else None, good, stats["return_status"] if good else
                    f"re-simulation disagrees ({check.status}, residual {residual:.1e})",
                    int(stats["iter_count"]), w, eig, seconds)


def sensitivities(model: Model, params: Params, v: float, alpha: float, beta: float, w: np.ndarray,
                  N: int = N_INTERVALS, d: int = DEGREE):
    """Slope dα'/dα at fixed β, and the eigenvalues of d(xd', zd')/d(xd, zd) at touchdown.

    Implicit-function theorem on the discretised stride G(w, u) = 0, u = (v, α, β):
    dw/du = −G_w⁻¹ G_u, d out/du = out_w dw/du + out_u.
    """
    prob = _problem(model.name, N, d)
    p = params.vector()
    Gw, Gu, Ow, Ou = (np.asarray(M) for M in prob.jac(w, [v, alpha, beta], p))
    dw_du = -np.linalg.solve(Gw, Gu)
    dout_du = Ow @ dw_du + Ou              # rows: alpha', xd', zd', Ts, tf; columns: v, alpha, beta
    slope = float(dout_du[0, 1])
    # touchdown velocity (xd, zd) = v (cos α, −sin α): du/d(xd, zd)
    dv = np.array([math.cos(alpha), -math.sin(alpha)])
    da = np.array([-math.sin(alpha), -math.cos(alpha)]) / v
    M = dout_du[1:3, :2] @ np.vstack([dv, da])
    return slope, tuple(complex(e) for e in np.linalg.eigvals(M))


def fixed_points(model: Model, params: Params, v: float, *, alpha: float | None = None,
                 beta: float | None = None) -> list[Solution]:
    """All fixed points given α (find β) or given β (find α), seeded from a return-map scan."""
    from rslip.shooting import scan_brackets
    seeds = [s for _, _, s in scan_brackets(model, params, v, alpha=alpha, beta=beta)]
    if alpha is not None:
        return [solve(model, params, v, alpha=alpha, guess_beta=s) for s in seeds]
    return [solve(model, params, v, beta=beta, guess_alpha=s) for s in seeds]


@dataclass(frozen=True)
class BranchPoint:
    """One point of a continuation branch: the parameter value and the fixed point there."""

    value: float
    point: FixedPoint
    eigenvalues: tuple[complex, ...]


@dataclass(frozen=True)
class Branch:
    """A followed branch of fixed points; ``end`` says why it stopped; ``stability_changes``
    lists the parameter values where |slope| crosses 1."""

    parameter: str
    points: list[BranchPoint]
    end: str
    stability_changes: list[float]
    end_value: float | None = None


def continuation(model: Model, params: Params, v: float, start: Solution, *, parameter: str,
                 values) -> Branch:
    """Follow ``start`` as ``parameter`` runs through ``values``, changing only that parameter.

    ``parameter``: ``"beta"`` (solve for α at each β, rad), ``"alpha"`` (solve for β at each α,
    rad), ``"v"`` (keep β, solve for α), or any parameter or settable group of the model
    (``params.replace``: e.g. ``"k10_tilde"`` changes k_t alone, ``"l_over_r"`` changes l alone;
    keep β, solve for α). Each solve is warm-started from the last; a failed solve ends the
    branch (a fold, or the fixed point leaving the feasible region), after trying half steps.
    """
    names = ("beta", "alpha", "v", *model.param_names, *model.settable)
    if parameter not in names:
        raise ValueError(f"parameter must be one of {', '.join(names)}, got {parameter!r}")
    if start.point is None:
        raise ValueError("the starting fixed point did not solve")
    pts = [BranchPoint(_value(parameter, start.point, v, params), start.point, start.eigenvalues)]
    cur, w, end, end_value = start.point, start.w, "completed", None
    prev_val = pts[0].value
    for target in values:
        val = prev_val
        step = target - prev_val
        for _ in range(6):
            trial = val + step
            sol = _solve_at(model, params, v, parameter, trial, cur, w)
            if sol.success:
                break
            step /= 2
        if not sol.success:
            end, end_value = f"solve failed ({sol.status}): a fold or the end of the region", trial
            break
        if abs(trial - target) > 1e-12 * max(1, abs(target)):
            # the half step worked: go on towards the target from there
            cur, w, prev_val = sol.point, sol.w, trial
            sol = _solve_at(model, params, v, parameter, target, cur, w)
            if not sol.success:
                pts.append(BranchPoint(trial, cur, ()))
                end, end_value = f"solve failed ({sol.status}): a fold or the end of the region", target
                break
        pts.append(BranchPoint(target, sol.point, sol.eigenvalues))
        cur, w, prev_val = sol.point, sol.w, target
    changes = [0.5 * (a.value + b.value) for a, b in zip(pts, pts[1:]) if a.point.stable != b.point.stable]
    return Branch(parameter, pts, end, changes, end_value)


def _value(parameter, fp, v, params) -> float:
    if parameter in ("beta", "alpha"):
        return getattr(fp, parameter)
    return v if parameter == "v" else float(getattr(params, parameter))


def _solve_at(model, params, v, parameter, value, cur: FixedPoint, w) -> Solution:
    if parameter == "beta":
        return solve(model, params, v, beta=value, guess_alpha=cur.alpha, warm=w)
    if parameter == "alpha":
        return solve(model, params, v, alpha=value, guess_beta=cur.beta, warm=w)
    if parameter == "v":
        return solve(model, params, value, beta=cur.beta, guess_alpha=cur.alpha, warm=w)
    try:
        changed = params.replace(**{parameter: value})
    except ValueError as e:
        return Solution(None, False, f"parameter out of range: {e}", 0, None)
    return solve(model, changed, v, beta=cur.beta, guess_alpha=cur.alpha, warm=w)
