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
re-simulating it with the accurate stride.

Meshes: the first mesh is equidistributed in arc length of the seed stance (the accurate stride
at the bracketed seed, which also gives the initial guess); the interval fractions are NLP
parameters, so solvers are cached per mesh shape (intervals, degree). After each solve the
collocation defect between the collocation points says where the discretisation error is, and
the mesh is refined there (intervals split, then the degree raised) until the re-simulated
stride agrees with the fixed point to :data:`TOL` or the caps are reached. A seed collocation
cannot solve is solved by shooting on the same bracket (:func:`solve_seed`).
"""
from __future__ import annotations

import dataclasses
import functools
import math
import threading
import time
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np
import scipy.sparse.linalg as spla

from rslip import flight as fl
from rslip import shooting
from rslip.accurate import LEG_GUARD_EPS, StrideResult, stride
from rslip.compiled import built_once
from rslip.model import Model
from rslip.params import Params
from rslip.results import jsonable
from rslip.shooting import FixedPoint

#: the smallest mesh: intervals and degree (the first of :data:`SHAPES`)
N_INTERVALS, DEGREE = 16, 4
#: refinement stops when the re-simulated stride agrees with the fixed point to TOL (rad): the
#: residual |α'(α*, β*) − α*| of the accurate stride, and its effect on the free angle
#: (residual / |∂(α' − α)/∂(free angle)|)
TOL = 1e-10
#: a collocation fixed point is accepted when its re-simulation residual is at most this (rad)
ACCEPT = 1e-9
#: the cap on refinement rounds (the mesh cap is the last of :data:`SHAPES`)
MAX_REFINEMENTS = 6
#: when the first mesh gives no solution that re-simulates, retry this many finer shapes from
#: the seed stance (each counts as a refinement)
MAX_RETRIES = 2
_IPOPT_LOCK = threading.Lock()
#: IPOPT options; 60 iterations: a seed that needs more fails fast (a finer shape, or shooting, follows)
IPOPT: dict[str, Any] = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.tol": 1e-12,
         "ipopt.acceptable_tol": 1e-10, "ipopt.max_iter": 60, "ipopt.mu_strategy": "adaptive"}


@dataclass(frozen=True)
class Mesh:
    """A stance mesh: interval lengths as fractions of the stance duration T_s (sum 1), and the
    collocation degree (Legendre points per interval)."""

    fractions: tuple[float, ...]
    degree: int

    @property
    def intervals(self) -> int:
        return len(self.fractions)

    @property
    def shape(self) -> tuple[int, int]:
        """(intervals, degree): the NLP's size; one cached solver per shape."""
        return self.intervals, self.degree

    def times(self, ts: float, tau: np.ndarray) -> np.ndarray:
        """Times of the mesh's points (interval starts, collocation points, the end), shape
        (intervals (degree + 1) + 1,), for a stance of duration ``ts``."""
        h = np.asarray(self.fractions)
        t0 = np.concatenate([[0.0], np.cumsum(h)[:-1]])
        t = (t0[:, None] + h[:, None] * tau[None, :]).ravel()
        return np.append(t, 1.0) * ts

    @staticmethod
    def uniform(n: int, degree: int) -> Mesh:
        return Mesh(tuple(np.full(n, 1.0 / n)), degree)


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


def _lagrange(tau: np.ndarray, s: np.ndarray):
    """Lagrange basis on nodes tau at points s: values L (len(s), len(tau)) and derivatives dL."""
    L, dL = np.zeros((s.size, tau.size)), np.zeros((s.size, tau.size))
    for j in range(tau.size):
        p = np.poly1d([1])
        for r in range(tau.size):
            if r != j:
                p *= np.poly1d([1, -tau[r]]) / (tau[j] - tau[r])
        L[:, j], dL[:, j] = p(s), np.polyder(p)(s)
    return L, dL


@dataclass(frozen=True)
class _Problem:
    """The symbolic discretised stride of one model and mesh shape (see the module docstring).

    Every function takes (w, u = (v, α, β), p, h) with h the interval fractions, shape (N,)."""

    nw: int
    G: ca.Function           # square residual
    H: ca.Function           # inequalities (must be >= 0)
    out: ca.Function         # (alpha_next, xd_next, zd_next, T_s, t_f)
    jac: ca.Function         # (dG/dw, dG/du, d out/dw, d out/du)
    defect: ca.Function      # per interval: h_k T_s max |x_poly' − f(x_poly)| between collocation points
    slices: dict


@built_once
def _problem(m: Model, N: int = N_INTERVALS, d: int = DEGREE) -> _Problem:
    nx, npar = m.nx, len(m.param_names)
    tau, C, D = _collocation_matrices(d)
    mid = 0.5 * (np.append(tau, 1.0)[:-1] + np.append(tau, 1.0)[1:])   # between the points
    Lm, dLm = _lagrange(tau, mid)
    npts = N * (d + 1) + 1
    w = ca.SX.sym("w", npts * nx + 2)
    u, p, hf = ca.SX.sym("u", 3), ca.SX.sym("p", npar), ca.SX.sym("h", N)
    v, alpha, beta = u[0], u[1], u[2]
    X = [w[i * nx:(i + 1) * nx] for i in range(npts)]
    Ts, tf = w[npts * nx], w[npts * nx + 1]
    g_grav = m.fn.scales(p)[1]
    res = [X[0] - m.fn.touchdown(v, alpha, beta, p)]
    ineq, defects = [], []
    for k in range(N):
        h = Ts * hf[k]
        Xk = X[k * (d + 1):(k + 1) * (d + 1) + 1]   # interval start, d collocation points, next start
        for r in range(1, d + 1):
            xp = sum(C[j, r] * Xk[j] for j in range(d + 1))
            res.append(h * m.fn.stance_ode(Xk[r], p) - xp)
        res.append(Xk[d + 1] - sum(D[j] * Xk[j] for j in range(d + 1)))
        for r in range(1, d + 2):
            if not (k == N - 1 and r == d + 1):
                ineq.append(-m.fn.liftoff_guard(Xk[r], p)[0])     # spring compressed inside
            ineq.append(m.fn.leg_guard(Xk[r], p) - LEG_GUARD_EPS)  # no singular leg
        dk = []
        for i in range(mid.size):
            xs = sum(Lm[i, j] * Xk[j] for j in range(d + 1))
            xps = sum(dLm[i, j] * Xk[j] for j in range(d + 1))
            dk.append(ca.norm_inf(xps - h * m.fn.stance_ode(xs, p)))   # = h |x' − f| in time units
        defects.append(ca.mmax(ca.vertcat(*dk)))
    x_lo = X[-1]
    res.append(m.fn.liftoff_guard(x_lo, p)[0])
    pos, vel = m.fn.com(x_lo, p)
    z, xd, zd = pos[1], vel[0], vel[1]
    h_td = m.fn.touchdown_height(beta, p)
    z_next, zd_next = fl.ballistic(z, zd, g_grav, tf)
    res.append(z_next - h_td)
    ineq += [xd, -zd_next, tf, Ts]
    alpha_next = ca.atan2(-zd_next, xd)
    Gv, Hv = ca.vertcat(*res), ca.vertcat(*ineq)
    outv = ca.vertcat(alpha_next, xd, zd_next, Ts, tf)
    args = [w, u, p, hf]
    G = ca.Function("G", args, [Gv])
    H = ca.Function("H", args, [Hv])
    out = ca.Function("out", args, [outv])
    jac = ca.Function("stride_jacobians", args, [ca.jacobian(Gv, w), ca.jacobian(Gv, u), ca.jacobian(outv, w),
                                                 ca.jacobian(outv, u)])
    defect = ca.Function("defect", args, [ca.vertcat(*defects)])
    return _Problem(w.numel(), G, H, out, jac, defect, {"npts": npts, "nx": nx, "N": N, "d": d, "tau": tau})


@built_once
def _solver(m: Model, free: str, N: int = N_INTERVALS, d: int = DEGREE):
    """IPOPT solver of the fixed-point NLP on an (N, d) mesh shape; ``free`` is the unknown
    angle ('alpha' or 'beta'). Cached per (model, free angle, N, d): the interval fractions are
    NLP parameters, so a moved mesh of the same shape reuses the solver."""
    prob = _problem(m, N, d)
    npar = len(m.param_names)
    w, a_free = ca.SX.sym("w", prob.nw), ca.SX.sym("a")
    P = ca.SX.sym("P", npar + 2 + N)          # p, v, the given angle, the interval fractions
    p, v, given, hf = P[:npar], P[npar], P[npar + 1], P[npar + 2:]
    alpha, beta = (a_free, given) if free == "alpha" else (given, a_free)
    u = ca.vertcat(v, alpha, beta)
    outv = prob.out(w, u, p, hf)
    g = ca.vertcat(prob.G(w, u, p, hf), ca.sin(outv[0] - alpha), prob.H(w, u, p, hf))
    nlp = {"x": ca.vertcat(w, a_free), "p": P, "f": 0, "g": g}
    solver = ca.nlpsol(f"fixed_point_{m.name}_{free}_{N}x{d}", "ipopt", nlp, {**IPOPT, "expand": True})
    n_eq = prob.G.size1_out(0) + 1
    n_in = prob.H.size1_out(0)
    lbg = np.concatenate([np.zeros(n_eq), np.zeros(n_in)])
    ubg = np.concatenate([np.zeros(n_eq), np.full(n_in, np.inf)])
    return solver, lbg, ubg


@dataclass(frozen=True)
class _Accurate:
    """The accurate stride from one touchdown: its result and (optionally) the dense stance."""

    result: StrideResult
    sol: Any = None          # scipy OdeSolution over [0, T_s], or None


#: DOP853 tolerance of the strides that seed a mesh and its initial guess (not of the
#: re-simulation check, which uses the accurate stride's 1e-12): the NLP corrects the guess,
#: and the step density that places the mesh has the same shape at 1e-9 with ~2.4x fewer steps
SEED_RTOL = 1e-9


def _accurate(model: Model, params: Params, v: float, alpha: float, beta: float, *, dense: bool) -> _Accurate:
    """The accurate stride at (α, β) (rtol = atol = 1e-12), or with ``dense`` a seed stride at
    :data:`SEED_RTOL` with its dense stance (for meshes and initial guesses)."""
    if not dense:
        return _Accurate(stride(model, params, v, alpha, beta))
    res = stride(model, params, v, alpha, beta, rtol=SEED_RTOL, atol=SEED_RTOL, dense=True)
    return _Accurate(res, res.stance) if res.ok else _Accurate(res)


def mesh_from_stance(acc: _Accurate, n: int = N_INTERVALS, degree: int = DEGREE) -> Mesh:
    """A mesh of ``n`` intervals equidistributed over a stance's arc length measured in the
    integrator's local error: the DOP853 steps of the seed stride (rtol = atol =
    :data:`SEED_RTOL`) each carry the same local error, so their density is the stance's speed in the sense
    that matters for collocation, and the mesh puts short intervals in the stance's fast parts
    (near-singular legs, the roll-back of figure 8). Each interval holds the same number of
    integrator steps (interpolated), shape-agnostic in the model."""
    ts = acc.result.stance_time
    tt = np.asarray(acc.sol.ts, dtype=float)
    tt = np.append(tt[tt < ts], ts)
    steps = np.arange(tt.size, dtype=float)
    edges = np.interp(np.linspace(0.0, steps[-1], n + 1), steps, tt / ts)
    edges[0], edges[-1] = 0.0, 1.0
    return Mesh(tuple(np.diff(edges)), degree)


#: the mesh shapes (intervals, degree) refinement climbs through: one cached NLP solver each
SHAPES = ((16, 4), (24, 4), (32, 4), (32, 6), (48, 6), (64, 6), (64, 8), (96, 8), (128, 8))
#: the first mesh is the smallest shape on which the seed stance's collocation defect (per
#: interval, h |x' − f(x)| between collocation points, state units) is at most this
SEED_DEFECT = 1e-2


def _defect(model: Model, mesh: Mesh, w, u, p) -> np.ndarray:
    """Per-interval collocation defect of w on ``mesh``, shape (intervals,)."""
    return np.asarray(_problem(model, *mesh.shape).defect(w, u, p, mesh.fractions)).ravel()


def _first_shape(model: Model, acc: _Accurate, u, p, max_index: int = 3) -> int:
    """Index into :data:`SHAPES` of the first mesh for a seed stance (see :data:`SEED_DEFECT`)."""
    for i, shape in enumerate(SHAPES[:max_index + 1]):
        mesh = mesh_from_stance(acc, *shape)
        if _defect(model, mesh, _guess(acc, mesh), u, p).max() <= SEED_DEFECT:
            return i
    return max_index


def _next_shape(index: int, residual: float, tol: float) -> int:
    """The next rung of :data:`SHAPES` after ``index``: one rung, two when the residual is more
    than 1e4 tol (rad) away, three beyond 1e6 tol; clipped to the last."""
    jump = 1 + (residual > 1e4 * tol) + (residual > 1e6 * tol)
    return min(len(SHAPES) - 1, index + jump)


def _guess(acc: _Accurate, mesh: Mesh) -> np.ndarray:
    """w from the accurate stride's dense stance: states at the mesh points, T_s and t_f."""
    tau = _problem_tau(mesh.degree)
    ts = acc.result.stance_time
    X = acc.sol(np.minimum(mesh.times(ts, tau), acc.sol.t_max)).T
    return np.concatenate([X.ravel(), [ts, acc.result.flight_time]])


@functools.cache
def _problem_tau(d: int) -> np.ndarray:
    return _collocation_matrices(d)[0]


@dataclass(frozen=True)
class Solution:
    """A fixed point with its diagnostics.

    Attributes:
        point: the fixed point (None when no method solved the seed).
        success: whether ``point`` is a fixed point.
        status: IPOPT's return status, or why the seed failed.
        iterations: IPOPT iterations summed over the refinements.
        w: the last NLP solution (stance states on ``mesh``, T_s, t_f), or None.
        eigenvalues: of the touchdown-velocity monodromy (collocation only).
        solve_seconds: IPOPT wall time of the last solve, s.
        mesh: the last mesh, or None.
        refinements: solves after the first: refinements, and retries on finer shapes when the
            first mesh gave no solution that re-simulates (see :data:`MAX_RETRIES`).
        seconds: wall time of the whole call, s; refine_seconds: the part spent after the
            first mesh's solve and check (refinement), s.
        history: (intervals, degree, re-simulation residual rad) per solve.
    """

    point: FixedPoint | None
    success: bool
    status: str
    iterations: int
    w: np.ndarray | None
    eigenvalues: tuple[complex, ...] = ()
    solve_seconds: float = math.nan
    mesh: Mesh | None = None
    refinements: int = 0
    seconds: float = math.nan
    refine_seconds: float = 0.0
    history: tuple = ()

    @property
    def method(self) -> str | None:
        return self.point.method if self.point is not None else None


def _ipopt(model: Model, free: str, mesh: Mesh, p, v, given, w0, a0):
    solver, lbg, ubg = _solver(model, free, *mesh.shape)
    x0 = np.concatenate([w0, [a0]])
    lbx = np.full(x0.size, -np.inf)
    ubx = np.full(x0.size, np.inf)
    lbx[-1], ubx[-1] = 1e-6, math.pi / 2 - 1e-6
    with _IPOPT_LOCK:  # IPOPT's default linear solver (MUMPS) is not thread-safe
        t0 = time.perf_counter()
        sol = solver(x0=x0, p=np.concatenate([p, [v, given], mesh.fractions]), lbg=lbg, ubg=ubg, lbx=lbx, ubx=ubx)
        seconds = time.perf_counter() - t0
        stats = solver.stats()
    xs = np.asarray(sol["x"]).ravel()
    return bool(stats["success"]), stats["return_status"], int(stats["iter_count"]), xs[:-1], float(xs[-1]), seconds


def solve(model: Model, params: Params, v: float, *, alpha: float | None = None, beta: float | None = None,
          guess_alpha: float | None = None, guess_beta: float | None = None, warm: Solution | None = None,
          mesh: Mesh | None = None, tol: float = TOL, max_refinements: int = MAX_REFINEMENTS) -> Solution:
    """One fixed point by collocation: given ``alpha`` find β, or given ``beta`` find α (rad).

    The first guess is the accurate stride at the guess angles (``guess_alpha``/``guess_beta``):
    its dense stance sampled at the mesh points, its T_s and t_f. The first mesh (unless
    ``mesh`` is given) is the smallest of :data:`SHAPES` on which that stance's collocation
    defect is below :data:`SEED_DEFECT`, equidistributed over the stance
    (:func:`mesh_from_stance`). With ``warm`` (a previous :class:`Solution`, e.g. of a
    continuation) the solve starts from its w on its mesh.

    After each solve the fixed point is re-simulated by the accurate stride from the same
    touchdown; while the residual |α'(α*, β*) − α*| or its effect on the free angle exceeds
    ``tol`` (rad), the mesh is refined (the next shapes of :data:`SHAPES`, more intervals and
    then a higher degree) and moved (equidistributed over the re-simulated stance), and the NLP
    is solved again, warm-started from that re-simulated stride; at most ``max_refinements``
    times. The fixed point is accepted when its re-simulation residual is at most
    :data:`ACCEPT`.
    """
    t_start = time.perf_counter()
    if (alpha is None) == (beta is None):
        raise ValueError("give exactly one of alpha and beta")
    free = "beta" if alpha is not None else "alpha"
    if warm is not None and warm.point is not None:
        guess_alpha = warm.point.alpha if guess_alpha is None else guess_alpha
        guess_beta = warm.point.beta if guess_beta is None else guess_beta
    a0 = guess_alpha if alpha is None else alpha
    b0 = guess_beta if beta is None else beta
    if a0 is None or b0 is None:
        raise ValueError(f"a guess for {free} is needed (guess_{free})")
    p = params.vector()
    given = alpha if alpha is not None else beta
    u0 = [v, a0, b0]
    seed = None                  # the accurate stride at the guess angles, when computed
    if warm is not None and warm.w is not None and warm.mesh is not None:
        mesh, w0 = warm.mesh, warm.w
        index = SHAPES.index(mesh.shape) if mesh.shape in SHAPES else 0
    else:
        seed = _accurate(model, params, v, a0, b0, dense=True)
        if not seed.result.ok:
            return Solution(None, False, f"initial guess: the simulated stride fails ({seed.result.status})", 0, None,
                            seconds=time.perf_counter() - t_start)
        if mesh is None:
            index = _first_shape(model, seed, u0, p)
            mesh = mesh_from_stance(seed, *SHAPES[index])
        else:
            index = SHAPES.index(mesh.shape) if mesh.shape in SHAPES else 0
        w0 = _guess(seed, mesh)
    a_seed = b0 if free == "beta" else a0
    a_guess = a_seed
    iters, history, t_first = 0, [], None
    best, fail_status, retries, rnd = None, None, 0, -1
    while rnd < max_refinements:
        rnd += 1
        ok, status, it, w, a_free, seconds = _ipopt(model, free, mesh, p, v, given, w0, a_guess)
        iters += it
        check = None
        if ok:
            a, b = (a_free, beta) if free == "alpha" else (alpha, a_free)
            assert a is not None and b is not None  # the given angle and the solved one
            check = _accurate(model, params, v, a, b, dense=False).result
        if not ok or not check.ok:  # type: ignore[union-attr]  # check is set when ok
            fail_status = (f"{status} on mesh {mesh.intervals}x{mesh.degree}" if not ok else
                           f"re-simulation fails ({check.status}) on mesh {mesh.intervals}x{mesh.degree}")  # type: ignore[union-attr]
            history.append((mesh.intervals, mesh.degree, math.inf))
            if best is not None:
                break      # keep the last mesh whose solution re-simulated
            if retries < MAX_RETRIES and index < len(SHAPES) - 1:
                # no solution yet: retry on the next, finer shape from the seed stance
                retries += 1
                seed = seed or _accurate(model, params, v, a0, b0, dense=True)
                if not seed.result.ok:
                    break
                index += 1
                mesh = mesh_from_stance(seed, *SHAPES[index])
                w0, a_guess = _guess(seed, mesh), a_seed
                continue
            return Solution(None, False, fail_status, iters, w, (), seconds, mesh, rnd,
                            time.perf_counter() - t_start, 0.0, tuple(history))
        assert check is not None and a is not None and b is not None  # solved and re-simulated
        residual = abs(check.alpha_next - a)
        slope, eig, d_free = sensitivities(model, params, v, a, b, w, mesh, free=free)
        history.append((mesh.intervals, mesh.degree, residual))
        best = (w, mesh, a, b, check, residual, slope, eig, seconds, status, rnd)
        if t_first is None:
            t_first = time.perf_counter()
        angle_err = residual / max(abs(d_free), 1e-300)
        if (residual <= tol and angle_err <= tol) or rnd == max_refinements:
            break
        nxt = _next_shape(index, max(residual, angle_err), tol)
        acc = _accurate(model, params, v, a, b, dense=True)
        if nxt == index and mesh == mesh_from_stance(acc, *SHAPES[index]):
            break
        index = nxt
        # refine and move the mesh: the next shape, equidistributed over the stance of the last
        # solution, warm-started from the accurate stride at that solution
        mesh = mesh_from_stance(acc, *SHAPES[index])
        w0, a_guess = _guess(acc, mesh), a_free
    if best is None:
        return Solution(None, False, fail_status or "no solve", iters, None, (), math.nan, mesh, rnd,
                        time.perf_counter() - t_start, 0.0, tuple(history))
    w, mesh, a, b, check, residual, slope, eig, seconds, status, rnd = best
    prob = _problem(model, *mesh.shape)
    o = np.asarray(prob.out(w, [v, a, b], p, mesh.fractions)).ravel()
    total = time.perf_counter() - t_start
    assert t_first is not None  # set with best
    refine_s = total - (t_first - t_start)
    fp = FixedPoint(a, b, slope, float(o[3]), float(o[4]), residual, "collocation", mesh.shape, rnd, v=float(v),
                    eigenvalues=eig)
    if residual > ACCEPT:
        why = (f"re-simulation disagrees (residual {residual:.1e} rad after {rnd} refinements, "
               f"mesh {mesh.intervals}x{mesh.degree})" + (f"; then {fail_status}" if fail_status else ""))
        return Solution(None, False, why, iters, w, eig, seconds, mesh, rnd, total, refine_s, tuple(history))
    return Solution(fp, True, status, iters, w, eig, seconds, mesh, rnd, total, refine_s, tuple(history))


def sensitivities(model: Model, params: Params, v: float, alpha: float, beta: float, w: np.ndarray,
                  mesh: Mesh, *, free: str = "alpha"):
    """Slope dα'/dα at fixed β, the eigenvalues of d(xd', zd')/d(xd, zd) at touchdown, and
    ∂(α' − α)/∂(free angle) (the residual's rate in the free angle, for the error estimate).

    Implicit-function theorem on the discretised stride G(w, u) = 0, u = (v, α, β):
    dw/du = −G_w⁻¹ G_u, d out/du = out_w dw/du + out_u.
    """
    prob = _problem(model, *mesh.shape)
    p = params.vector()
    Gw, Gu, Ow, Ou = prob.jac(w, [v, alpha, beta], p, mesh.fractions)
    Gu, Ow, Ou = np.asarray(Gu), np.asarray(Ow), np.asarray(Ou)
    dw_du = -np.asarray(spla.splu(Gw.sparse().tocsc()).solve(Gu))   # G_w is sparse, banded by interval
    dout_du = Ow @ dw_du + Ou              # rows: alpha', xd', zd', Ts, tf; columns: v, alpha, beta
    slope = float(dout_du[0, 1])
    d_free = slope - 1 if free == "alpha" else float(dout_du[0, 2])
    # touchdown velocity (xd, zd) = v (cos α, −sin α): du/d(xd, zd)
    dv = np.array([math.cos(alpha), -math.sin(alpha)])
    da = np.array([-math.sin(alpha), -math.cos(alpha)]) / v
    M = dout_du[1:3, :2] @ np.vstack([dv, da])
    return slope, tuple(complex(e) for e in np.linalg.eigvals(M)), d_free


#: a collocation fixed point may lie this far outside its seed's bracket (rad): the bracket comes
#: from the batched engine, within 1e-8 rad of the accurate stride
BRACKET_SLACK = 1e-6


def solve_seed(model: Model, params: Params, v: float, lo: float, hi: float, seed: float, *,
               alpha: float | None = None, beta: float | None = None) -> Solution:
    """The fixed point of one bracket [lo, hi] of the free angle (rad) with its seed inside.

    Collocation from the accurate stride at the seed; when collocation cannot solve it (or
    converges to a fixed point outside the bracket, another seed's), shooting
    (Brent's method on the accurate stride) on the same bracket, reported with method
    "shooting" and the collocation failure's reason. ``success`` is False only when both fail.
    """
    t0 = time.perf_counter()
    if alpha is not None:
        sol = solve(model, params, v, alpha=alpha, guess_beta=seed)
    else:
        sol = solve(model, params, v, beta=beta, guess_alpha=seed)
    if sol.success:
        assert sol.point is not None  # a successful solution has its point
        x = sol.point.beta if alpha is not None else sol.point.alpha
        if lo - BRACKET_SLACK <= x <= hi + BRACKET_SLACK:
            return sol
        sol = dataclasses.replace(sol, point=None, success=False,
                                  status=f"converged outside the bracket ({math.degrees(x):.4f}° not in "
                                         f"[{math.degrees(lo):.4f}°, {math.degrees(hi):.4f}°])")
    fp = shooting.solve_bracket(model, params, v, lo, hi, alpha=alpha, beta=beta)
    seconds = time.perf_counter() - t0
    if fp is None:
        return dataclasses.replace(sol, status=f"collocation: {sol.status}; shooting: no root on the bracket",
                                   seconds=seconds)
    fp = dataclasses.replace(fp, collocation_failure=sol.status)
    return dataclasses.replace(sol, point=fp, success=True, eigenvalues=(), seconds=seconds)


def fixed_points(model: Model, params: Params, v: float, *, alpha: float | None = None,
                 beta: float | None = None) -> list[Solution]:
    """All fixed points given α (find β) or given β (find α), one per bracket of a return-map
    scan (:func:`rslip.shooting.scan_brackets`), each by :func:`solve_seed`."""
    return [solve_seed(model, params, v, lo, hi, s, alpha=alpha, beta=beta)
            for lo, hi, s in shooting.scan_brackets(model, params, v, alpha=alpha, beta=beta)]


@dataclass(frozen=True)
class BranchPoint:
    """One point of a continuation branch: the parameter value (rad for ``alpha`` and ``beta``,
    else the parameter's unit), the fixed point there and its monodromy eigenvalues."""

    value: float
    point: FixedPoint
    eigenvalues: tuple[complex, ...]


@dataclass(frozen=True)
class Branch:
    """A followed branch of fixed points.

    Attributes:
        parameter: the continued parameter (``"beta"``, ``"alpha"``, ``"v"`` or a parameter or
            settable group of the model).
        points: the branch, one :class:`BranchPoint` per value reached.
        end: why it stopped (``"completed"``, or the failed solve).
        stability_changes: the parameter values where |slope| crosses 1 (midpoints).
        end_value: the value whose solve failed, or None.
    """

    parameter: str
    points: list[BranchPoint]
    end: str
    stability_changes: list[float]
    end_value: float | None = None

    def to_dict(self) -> dict:
        """JSON-ready: each point's :meth:`FixedPoint.to_dict` with its parameter value under
        ``value_deg`` for ``alpha``/``beta`` (degrees), else ``value`` (the parameter's unit)."""
        deg = self.parameter in ("alpha", "beta")
        key, conv = ("value_deg", math.degrees) if deg else ("value", float)
        return jsonable({
            "parameter": self.parameter, "end": self.end,
            ("end_value_deg" if deg else "end_value"): None if self.end_value is None else conv(self.end_value),
            ("stability_changes_deg" if deg else "stability_changes"): [conv(c) for c in self.stability_changes],
            "points": [{key: conv(p.value), **p.point.to_dict(),
                        "eigenvalues": [[e.real, e.imag] for e in p.eigenvalues]} for p in self.points]})


#: continuation: the most solves spent reaching one value of the parameter
MAX_SOLVES_PER_STEP = 30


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
    cur, w, end, end_value = start.point, start, "completed", None
    prev_val = pts[0].value
    for target in values:
        # towards the target, halving the step on a failed solve (at most 6 halvings per step,
        # at most MAX_SOLVES_PER_STEP solves in all: a fold slows the branch down geometrically)
        solves = 0
        while abs(target - prev_val) > 1e-12 * max(1.0, abs(target)):
            if solves >= MAX_SOLVES_PER_STEP:
                sol = Solution(None, False, "no progress towards the next value", 0, None)
                trial = prev_val
                end, end_value = f"solve failed ({sol.status}): a fold or the end of the region", trial
                if prev_val != pts[-1].value:
                    pts.append(BranchPoint(prev_val, cur, ()))
                break
            step = target - prev_val
            for _ in range(7):
                trial = prev_val + step
                sol = _solve_at(model, params, v, parameter, trial, cur, w)
                solves += 1
                if sol.success:
                    break
                step /= 2
            if not sol.success:
                end, end_value = f"solve failed ({sol.status}): a fold or the end of the region", trial
                if prev_val != pts[-1].value:
                    pts.append(BranchPoint(prev_val, cur, ()))
                break
            assert sol.point is not None  # a successful solution has its point
            cur, w, prev_val = sol.point, sol, trial
        if end != "completed":
            break
        pts.append(BranchPoint(target, cur, w.eigenvalues))
    changes = [0.5 * (a.value + b.value) for a, b in zip(pts, pts[1:]) if a.point.stable != b.point.stable]
    return Branch(parameter, pts, end, changes, end_value)


def _value(parameter, fp, v, params) -> float:
    if parameter in ("beta", "alpha"):
        return getattr(fp, parameter)
    return v if parameter == "v" else float(getattr(params, parameter))


def _solve_at(model, params, v, parameter, value, cur: FixedPoint, w: Solution) -> Solution:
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
