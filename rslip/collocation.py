"""Periodic strides as nonlinear programs: direct collocation of the stance, solved by IPOPT.

Unknowns: the stance state on a Legendre collocation grid (``N`` intervals of degree ``d``,
free stance duration T_s), the flight time t_f and the free angle of the fixed point (β given
α, or α given β). Constraints (paper equations in brackets):

* the touchdown state from (ṽ, α, β) [13]; collocation of the generated ``stance_ode`` [11];
* the lift-off guard zero at the end of stance [14] and non-positive inside (spring compressed;
  for a torqued model each of its components, the leg force and the vertical ground force, is
  non-positive inside and the larger is zero at the end), the leg guards positive (no singular leg);
* forward lift-off [15]; ballistic flight to the touchdown height with t_f a variable and the
  descending branch required [12, 16] (a closed-form flight time with a square root gives IPOPT
  invalid numbers, docs/numerics.md);
* periodicity: the next touchdown velocity has angle α [17] (a conservative model's speed
  follows from energy). A non-conservative model (a damper, a hip torque: its stance state
  carries the time since touchdown and the work, x = (q, q̇, t, W)) has the touchdown speed as
  an unknown too, and its periodicity v' = v: its gaits are fixed points of the section map
  (ṽ, α) → (ṽ', α') at the given β, the given speed only their first guess.

The slope dα_{i+1}/dα_i comes from the implicit-function theorem on the discretised stride
(the collocation equations with the lift-off guard pin the stance duration, so the lift-off
time correction, the saltation, is included exactly), and so does the Jacobian of the section
map: the eigenvalues are exactly (1, slope) for a conservative model (the multiplier along ṽ
is 1, energy), both eigenvalues of d(ṽ', α')/d(ṽ, α) for a non-conservative one. Every solution
is checked by re-simulating it with the accurate stride.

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
from rslip.crossings import illinois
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
    out: ca.Function         # (alpha_next, xd_next, zd_next, T_s, t_f), and v_next when non-conservative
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
    # inside the stance every component of the lift-off guard stays non-positive (a torqued model's:
    # the leg force and the vertical ground force, each smooth; their max, the guard, is kinked)
    inside = (lambda x: m.fn.liftoff_guards(x, p)[0]) if "liftoff_guards" in m.fn else \
        (lambda x: m.fn.liftoff_guard(x, p)[0])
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
                ineq.append(-inside(Xk[r]))                        # the ground pushes inside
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
    outs = [alpha_next, xd, zd_next, Ts, tf]
    if not m.conservative:
        outs.append(ca.sqrt(xd**2 + zd_next**2))    # the next touchdown speed v' (flight at h_td)
    outv = ca.vertcat(*outs)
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
    NLP parameters, so a moved mesh of the same shape reuses the solver.

    A non-conservative model's touchdown speed is an unknown too (after the free angle), with
    the periodicity of the speed, v' = v, beside that of the angle, and the objective
    ((v − v_given) / v_given)² (the given speed is its parameter): a gait isolated in (v, α) is
    the constraints' solution whatever it is, and of a family of gaits across speeds (a model
    whose forces do no work) the member nearest the given speed is found. A conservative
    model's speed is the given one; its NLP has no objective."""
    prob = _problem(m, N, d)
    npar = len(m.param_names)
    w, a_free = ca.SX.sym("w", prob.nw), ca.SX.sym("a")
    P = ca.SX.sym("P", npar + 2 + N)          # p, v (a non-conservative model's: unused), the given angle, fractions
    p, v, given, hf = P[:npar], P[npar], P[npar + 1], P[npar + 2:]
    x = ca.vertcat(w, a_free)
    if not m.conservative:
        v = ca.SX.sym("v")
        x = ca.vertcat(x, v)
    alpha, beta = (a_free, given) if free == "alpha" else (given, a_free)
    u = ca.vertcat(v, alpha, beta)
    outv = prob.out(w, u, p, hf)
    periodic = [ca.sin(outv[0] - alpha)] + ([] if m.conservative else [outv[5] - v])
    g = ca.vertcat(prob.G(w, u, p, hf), *periodic, prob.H(w, u, p, hf))
    objective = 0 if m.conservative else ((v - P[npar]) / P[npar]) ** 2
    nlp = {"x": x, "p": P, "f": objective, "g": g}
    solver = ca.nlpsol(f"fixed_point_{m.name}_{free}_{N}x{d}", "ipopt", nlp, {**IPOPT, "expand": True})
    n_eq = prob.G.size1_out(0) + len(periodic)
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
        eigenvalues: every eigenvalue of the section map (v, α) → (v', α') at the fixed point
            (collocation only): (1, slope) for a conservative model.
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


def _ipopt(model: Model, free: str, mesh: Mesh, p, v, given, w0, a0, v_given=None):
    """One IPOPT solve from (w0, a0) (and the speed v, a non-conservative model's first guess;
    ``v_given`` its objective's speed, default v): (success, status, iterations, w, free
    angle, v, seconds)."""
    solver, lbg, ubg = _solver(model, free, *mesh.shape)
    x0 = np.concatenate([w0, [a0]] + ([] if model.conservative else [[v]]))
    lbx = np.full(x0.size, -np.inf)
    ubx = np.full(x0.size, np.inf)
    ia = w0.size
    lbx[ia], ubx[ia] = 1e-6, math.pi / 2 - 1e-6
    if not model.conservative:
        lbx[ia + 1] = 1e-6 * v            # a positive speed
    with _IPOPT_LOCK:  # IPOPT's default linear solver (MUMPS) is not thread-safe
        t0 = time.perf_counter()
        sol = solver(x0=x0, p=np.concatenate([p, [v if v_given is None else v_given, given], mesh.fractions]),
                     lbg=lbg, ubg=ubg, lbx=lbx, ubx=ubx)
        seconds = time.perf_counter() - t0
        stats = solver.stats()
    xs = np.asarray(sol["x"]).ravel()
    v_out = float(v) if model.conservative else float(xs[ia + 1])
    return (bool(stats["success"]), stats["return_status"], int(stats["iter_count"]), xs[:ia], float(xs[ia]), v_out,
            seconds)


def solve(model: Model, params: Params, v: float, *, alpha: float | None = None, beta: float | None = None,
          guess_alpha: float | None = None, guess_beta: float | None = None, warm: Solution | None = None,
          mesh: Mesh | None = None, tol: float = TOL, max_refinements: int = MAX_REFINEMENTS) -> Solution:
    """One fixed point by collocation: given ``alpha`` find β, or given ``beta`` find α (rad).

    A conservative model's touchdown speed is ``v``; a non-conservative model's is an unknown
    too, ``v`` its first guess: the NLP asks for the periodicity of the section state (ṽ, α),
    v' = v beside α' = α, and the fixed point's ``v`` is the speed found.

    The first guess is the accurate stride at the guess angles (``guess_alpha``/``guess_beta``):
    its dense stance sampled at the mesh points, its T_s and t_f. The first mesh (unless
    ``mesh`` is given) is the smallest of :data:`SHAPES` on which that stance's collocation
    defect is below :data:`SEED_DEFECT`, equidistributed over the stance
    (:func:`mesh_from_stance`). With ``warm`` (a previous :class:`Solution`, e.g. of a
    continuation) the solve starts from its w on its mesh (and its speed).

    After each solve the fixed point is re-simulated by the accurate stride from the same
    touchdown; while the residual |α'(α*, β*) − α*| (and, non-conservative, |v' − v| / v) or its
    effect on the unknowns exceeds ``tol`` (rad; relative in v), the mesh is refined (the next
    shapes of :data:`SHAPES`, more intervals and then a higher degree) and moved (equidistributed
    over the re-simulated stance), and the NLP is solved again, warm-started from that
    re-simulated stride; at most ``max_refinements`` times. The fixed point is accepted when its
    re-simulation residuals are at most :data:`ACCEPT`.
    """
    t_start = time.perf_counter()
    if (alpha is None) == (beta is None):
        raise ValueError("give exactly one of alpha and beta")
    free = "beta" if alpha is not None else "alpha"
    if warm is not None and warm.point is not None:
        guess_alpha = warm.point.alpha if guess_alpha is None else guess_alpha
        guess_beta = warm.point.beta if guess_beta is None else guess_beta
        if not model.conservative and math.isfinite(warm.point.v):
            v = warm.point.v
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
    a_guess, v_guess = a_seed, v
    iters, history, t_first = 0, [], None
    best, fail_status, retries, rnd = None, None, 0, -1
    while rnd < max_refinements:
        rnd += 1
        ok, status, it, w, a_free, v_sol, seconds = _ipopt(model, free, mesh, p, v_guess, given, w0, a_guess, v)
        iters += it
        check = None
        if ok:
            a, b = (a_free, beta) if free == "alpha" else (alpha, a_free)
            assert a is not None and b is not None  # the given angle and the solved one
            check = _accurate(model, params, v_sol, a, b, dense=False).result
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
                w0, a_guess, v_guess = _guess(seed, mesh), a_seed, v
                continue
            return Solution(None, False, fail_status, iters, w, (), seconds, mesh, rnd,
                            time.perf_counter() - t_start, 0.0, tuple(history))
        assert check is not None and a is not None and b is not None  # solved and re-simulated
        residual = abs(check.alpha_next - a)
        slope, eig, d_free = sensitivities(model, params, v_sol, a, b, w, mesh, free=free)
        errs: tuple[float, ...]
        if model.conservative:
            v_res, errs = 0.0, (residual / max(abs(d_free), 1e-300),)
        else:
            # the residuals' effect on the unknowns (v, free angle): Newton's step on the section
            # map, least-norm (a model whose forces do no work has a family of gaits over v)
            v_res = abs(check.v_next - v_sol) / v_sol
            J = section_jacobian(model, params, v_sol, a, b, w, mesh)
            J = (J[:, [0, 1 if free == "alpha" else 2]] - np.eye(2)) * np.array([v_sol, 1.0])
            r = np.array([check.v_next - v_sol, check.alpha_next - a])
            dv, da = np.linalg.lstsq(J, r, rcond=1e-8)[0]      # dv relative
            errs = (abs(dv), abs(da))
        history.append((mesh.intervals, mesh.degree, max(residual, v_res)))
        best = (w, mesh, a, b, v_sol, check, residual, v_res, slope, eig, seconds, status, rnd)
        if t_first is None:
            t_first = time.perf_counter()
        err = max(residual, v_res, *errs)
        if err <= tol or rnd == max_refinements:
            break
        nxt = _next_shape(index, err, tol)
        acc = _accurate(model, params, v_sol, a, b, dense=True)
        if nxt == index and mesh == mesh_from_stance(acc, *SHAPES[index]):
            break
        index = nxt
        # refine and move the mesh: the next shape, equidistributed over the stance of the last
        # solution, warm-started from the accurate stride at that solution
        mesh = mesh_from_stance(acc, *SHAPES[index])
        w0, a_guess, v_guess = _guess(acc, mesh), a_free, v_sol
    if best is None:
        return Solution(None, False, fail_status or "no solve", iters, None, (), math.nan, mesh, rnd,
                        time.perf_counter() - t_start, 0.0, tuple(history))
    w, mesh, a, b, v_sol, check, residual, v_res, slope, eig, seconds, status, rnd = best
    prob = _problem(model, *mesh.shape)
    o = np.asarray(prob.out(w, [v_sol, a, b], p, mesh.fractions)).ravel()
    total = time.perf_counter() - t_start
    assert t_first is not None  # set with best
    refine_s = total - (t_first - t_start)
    fp = FixedPoint(a, b, slope, float(o[3]), float(o[4]), residual, "collocation", mesh.shape, rnd, v=float(v_sol),
                    eigenvalues=eig, conservative=model.conservative)
    if residual > ACCEPT or v_res > ACCEPT:
        what = (f"residual {residual:.1e} rad" if model.conservative else
                f"residuals {residual:.1e} rad, {v_res:.1e} relative in v")
        why = (f"re-simulation disagrees ({what} after {rnd} refinements, "
               f"mesh {mesh.intervals}x{mesh.degree})" + (f"; then {fail_status}" if fail_status else ""))
        return Solution(None, False, why, iters, w, eig, seconds, mesh, rnd, total, refine_s, tuple(history))
    return Solution(fp, True, status, iters, w, eig, seconds, mesh, rnd, total, refine_s, tuple(history))


def section_jacobian(model: Model, params: Params, v: float, alpha: float, beta: float, w: np.ndarray,
                     mesh: Mesh) -> np.ndarray:
    """d(v', α')/d(v, α, β) of the discretised stride at w, shape (2, 3) (rows v', α'; columns
    v, α, β); a conservative model's v' = v (row (1, 0, 0)).

    Implicit-function theorem on the discretised stride G(w, u) = 0, u = (v, α, β):
    dw/du = −G_w⁻¹ G_u, d out/du = out_w dw/du + out_u.
    """
    dout_du = _dout_du(model, params, v, alpha, beta, w, mesh)
    return np.vstack([[1.0, 0.0, 0.0] if model.conservative else dout_du[5], dout_du[0]])


def _dout_du(model: Model, params: Params, v: float, alpha: float, beta: float, w: np.ndarray,
             mesh: Mesh) -> np.ndarray:
    prob = _problem(model, *mesh.shape)
    Gw, Gu, Ow, Ou = prob.jac(w, [v, alpha, beta], params.vector(), mesh.fractions)
    Gu, Ow, Ou = np.asarray(Gu), np.asarray(Ow), np.asarray(Ou)
    dw_du = -np.asarray(spla.splu(Gw.sparse().tocsc()).solve(Gu))   # G_w is sparse, banded by interval
    return Ow @ dw_du + Ou      # rows: alpha', xd', zd', Ts, tf (, v'); columns: v, alpha, beta


def sensitivities(model: Model, params: Params, v: float, alpha: float, beta: float, w: np.ndarray,
                  mesh: Mesh, *, free: str = "alpha"):
    """Slope dα'/dα at fixed (v, β), the eigenvalues of the section map (v, α) → (v', α') at
    fixed β, and ∂(α' − α)/∂(free angle) (the residual's rate in the free angle at fixed v, for
    the error estimate).

    The eigenvalues: a conservative model's are exactly (1.0, slope) (v' = v: the multiplier
    along v is 1); a non-conservative model's are both eigenvalues of the 2 × 2 Jacobian
    d(v', α')/d(v, α) (:func:`section_jacobian`), by decreasing modulus.
    """
    dout_du = _dout_du(model, params, v, alpha, beta, w, mesh)
    slope = float(dout_du[0, 1])
    d_free = slope - 1 if free == "alpha" else float(dout_du[0, 2])
    if model.conservative:
        eig: tuple[complex, ...] = (complex(1.0), complex(slope))
    else:
        A = np.array([[dout_du[5, 0], dout_du[5, 1]], [dout_du[0, 0], dout_du[0, 1]]])
        eig = tuple(sorted((complex(e) for e in np.linalg.eigvals(A)), key=lambda e: -abs(e)))
    return slope, eig, d_free


def stable(model: Model, fp: FixedPoint) -> bool:
    """Whether a fixed point is stable: a conservative model's when |slope| < 1 (eq. 23), a
    non-conservative model's when every eigenvalue of its section map lies inside the unit circle."""
    if model.conservative:
        return abs(fp.slope) < 1
    return bool(fp.eigenvalues) and all(abs(e) < 1 for e in fp.eigenvalues)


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

    A non-conservative model's bracket is one of the return map at the speed ``v``: the gait's
    speed is free, so (``v``, seed) is only its seed (:func:`solve_section_seed`).
    """
    if not model.conservative:
        return solve_section_seed(model, params, v, seed, alpha=alpha, beta=beta)
    t0 = time.perf_counter()
    sol = _solve_from(model, params, v, seed, alpha=alpha, beta=beta)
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


def _solve_from(model: Model, params: Params, v: float, seed: float, *, alpha: float | None,
                beta: float | None) -> Solution:
    """:func:`solve` with the free angle's guess ``seed`` (rad): β given ``alpha``, or α given ``beta``."""
    if alpha is not None:
        return solve(model, params, v, alpha=alpha, guess_beta=seed)
    return solve(model, params, v, beta=beta, guess_alpha=seed)


def solve_section_seed(model: Model, params: Params, v: float, seed: float, *, alpha: float | None = None,
                       beta: float | None = None) -> Solution:
    """A non-conservative model's gait from the seed (v, free angle) (rad; the speed free):
    collocation, or when it fails the 2-D Newton iteration on the accurate stride
    (:func:`rslip.shooting.newton`), reported with method "shooting" and the collocation
    failure's reason. ``success`` is False only when both fail."""
    t0 = time.perf_counter()
    sol = _solve_from(model, params, v, seed, alpha=alpha, beta=beta)
    if sol.success:
        return sol
    fp = shooting.newton(model, params, v, seed, alpha=alpha, beta=beta)
    seconds = time.perf_counter() - t0
    if fp is None:
        return dataclasses.replace(sol, status=f"collocation: {sol.status}; shooting: Newton does not converge",
                                   seconds=seconds)
    fp = dataclasses.replace(fp, collocation_failure=sol.status)
    return dataclasses.replace(sol, point=fp, success=True, eigenvalues=fp.eigenvalues, seconds=seconds)


#: two fixed points of a non-conservative model found from different seeds are one when their
#: free angles (rad) and speeds (relative) agree to this
SAME_POINT = 1e-7


def fixed_points(model: Model, params: Params, v: float, *, alpha: float | None = None,
                 beta: float | None = None) -> list[Solution]:
    """All fixed points given α (find β) or given β (find α).

    A conservative model's: one per bracket of a return-map scan at the speed ``v``
    (:func:`rslip.shooting.scan_brackets`), each by :func:`solve_seed`. A non-conservative
    model's gaits (v*, α*) (or (v*, β*)): one per seed of the section map near the speed ``v``
    (:func:`rslip.shooting.section_seeds`), each by :func:`solve_section_seed`; seeds that reach
    the same gait (:data:`SAME_POINT`) give it once, sorted by the free angle, then v* (the
    failed solves after them)."""
    if model.conservative:
        return [solve_seed(model, params, v, lo, hi, s, alpha=alpha, beta=beta)
                for lo, hi, s in shooting.scan_brackets(model, params, v, alpha=alpha, beta=beta)]
    if (alpha is None) == (beta is None):
        raise ValueError("give exactly one of alpha and beta")
    sols = [solve_section_seed(model, params, vs, x, alpha=alpha, beta=beta)
            for vs, x in shooting.section_seeds(model, params, v, alpha=alpha, beta=beta)]

    def key(fp: FixedPoint | None) -> tuple[float, float]:
        assert fp is not None  # a successful solution's
        return (fp.beta if alpha is not None else fp.alpha), fp.v

    found: list[Solution] = []
    for sol in sols:
        if sol.point is not None and not any(abs(key(sol.point)[0] - key(o.point)[0]) <= SAME_POINT
                                             and abs(key(sol.point)[1] - key(o.point)[1]) <= SAME_POINT * sol.point.v
                                             for o in found):
            found.append(sol)
    found.sort(key=lambda s: key(s.point))
    return found + [s for s in sols if not s.success]


@dataclass(frozen=True)
class BranchPoint:
    """One point of a continuation branch: the parameter value (rad for ``alpha`` and ``beta``,
    else the parameter's unit), the fixed point there (with its speed, found for a
    non-conservative model) and the eigenvalues of its section map."""

    value: float
    point: FixedPoint
    eigenvalues: tuple[complex, ...]


@dataclass(frozen=True)
class Branch:
    """A followed branch of fixed points.

    Attributes:
        parameter: the continued parameter (``"beta"``, ``"alpha"``, ``"v"`` or a parameter or
            settable group of the model).
        points: the branch in its order: a point at each requested value it passes (again after
            a fold, on the other side) and at each fold.
        end: why it stopped: ``"completed"`` (the final value reached), the step cap, or the
            failed step (the branch leaves the feasible region).
        stability_changes: the parameter values where the stability changes (conservative:
            |slope| crosses 1; non-conservative: an eigenvalue crosses the unit circle): located
            between the two points around it where the margin (|slope| − 1, or the largest
            eigenvalue modulus − 1) is zero, to 1e-6 (:data:`MARGIN_TOL`), or the fold's value
            when a fold lies between them.
        end_value: the last value reached when not completed, else None.
        folds: the turning points (the parameter's direction along the branch reverses; for a
            parameter at fixed β, slope = 1 there), each with its fixed point.
        steps: pseudo-arclength steps tried, the refused ones among them (the located points not
            counted).
        path: every accepted pseudo-arclength point from the start, and the folds (the branch's
            shape between the reported points, e.g. for a plot).
    """

    parameter: str
    points: list[BranchPoint]
    end: str
    stability_changes: list[float]
    end_value: float | None = None
    folds: list[BranchPoint] = dataclasses.field(default_factory=list)
    steps: int = 0
    path: list[BranchPoint] = dataclasses.field(default_factory=list)

    def to_dict(self) -> dict:
        """JSON-ready: each point's :meth:`FixedPoint.to_dict` with its parameter value under
        ``value_deg`` for ``alpha``/``beta`` (degrees), else ``value`` (the parameter's unit);
        the folds the same way."""
        deg = self.parameter in ("alpha", "beta")
        key, conv = ("value_deg", math.degrees) if deg else ("value", float)

        def row(p: BranchPoint) -> dict:
            return {key: conv(p.value), **p.point.to_dict(), "eigenvalues": [[e.real, e.imag] for e in p.eigenvalues]}

        return jsonable({
            "parameter": self.parameter, "end": self.end, "steps": self.steps,
            ("end_value_deg" if deg else "end_value"): None if self.end_value is None else conv(self.end_value),
            ("stability_changes_deg" if deg else "stability_changes"): [conv(c) for c in self.stability_changes],
            "folds": [row(p) for p in self.folds],
            "points": [row(p) for p in self.points], "path": [row(p) for p in self.path]})


# --- continuation: pseudo-arclength ----------------------------------------------------------
#
# The branch is the zero set of F(y) = α'(y) − α in the plane of the two unknown scalars
# y = (α, b): b is β (continuation in β or in α), ṽ, or a parameter or settable group λ of the
# model (β kept); every other unknown (the collocation variables w) is a function of y by the
# discretised stride G(w, y) = 0. The corrector is the fixed-point NLP with y free and the
# pseudo-arclength equation n·(ŷ − ŷ_pred) = 0 added (ŷ = y / scale), n the unit tangent at the
# last point (n = e_λ gives the point at a given parameter value). Near a fold the equations
# stay regular (the fold is where the tangent's λ component changes sign, slope = 1 for a fold
# in a parameter at fixed β), so the branch goes round it.


@dataclass(frozen=True)
class _Kind:
    """What the continuation varies: ``parameter``, the unknowns y = (α, b) with b named by
    ``second`` (``"beta"``, ``"v"`` or the parameter), the parameter's index ``ip`` in y, and how
    the parameter vector depends on b (``target``: the index of the parameter that b sets,
    directly (``group`` None) or through a settable group)."""

    parameter: str
    second: str
    ip: int
    target: int | None = None
    group: str | None = None

    @staticmethod
    def of(model: Model, parameter: str) -> _Kind:
        if parameter in ("beta", "alpha"):
            return _Kind(parameter, "beta", 0 if parameter == "alpha" else 1)
        if parameter == "v":
            return _Kind(parameter, "v", 1)
        if parameter in model.param_names:
            return _Kind(parameter, parameter, 1, model.param_names.index(parameter))
        return _Kind(parameter, parameter, 1, model.param_names.index(model.settable[parameter]), parameter)


def _kind_inputs(m: Model, kind: _Kind, y, p0, v0, beta0):
    """(u = (v, α, β), p) of the unknowns y = (α, b), symbolic or numeric, the others fixed."""
    alpha, b = y[0], y[1]
    if kind.second == "beta":
        return ca.vertcat(v0, alpha, b), p0
    if kind.second == "v":
        return ca.vertcat(b, alpha, beta0), p0
    assert kind.target is not None  # a parameter or settable group
    val = b if kind.group is None else m.fn[f"solve_{kind.group}"](b, p0)
    p = ca.vertcat(p0[:kind.target], val, p0[kind.target + 1:]) if kind.target + 1 < p0.numel() else \
        ca.vertcat(p0[:kind.target], val)
    return ca.vertcat(v0, alpha, beta0), p


@built_once
def _arc_functions(m: Model, kind: _Kind, N: int, d: int):
    """The branch's NLP solver on an (N, d) mesh shape and the Jacobians of (G, α' − α) in (w, y).

    NLP parameters: (p0, v0, β0, ŷ_pred (2), n (2), scale (2), interval fractions). A
    non-conservative model's touchdown speed is an unknown of the discretised stride: w ends
    with it, and G with the speed's periodicity v' − v (v0 unused)."""
    prob = _problem(m, N, d)
    npar = len(m.param_names)
    w, y = ca.SX.sym("w", prob.nw + (0 if m.conservative else 1)), ca.SX.sym("y", 2)
    P = ca.SX.sym("P", npar + 8 + N)
    p0, v0, beta0 = P[:npar], P[npar], P[npar + 1]
    ypred, n, scale, hf = P[npar + 2:npar + 4], P[npar + 4:npar + 6], P[npar + 6:npar + 8], P[npar + 8:]
    ws = w if m.conservative else w[:prob.nw]
    u, p = _kind_inputs(m, kind, y, p0, v0 if m.conservative else w[prob.nw], beta0)
    Gv = prob.G(ws, u, p, hf)
    outv = prob.out(ws, u, p, hf)
    if not m.conservative:
        Gv = ca.vertcat(Gv, outv[5] - w[prob.nw])
    res = outv[0] - y[0]
    arc = ca.dot(n, y / scale - ypred)
    g = ca.vertcat(Gv, ca.sin(res), arc, prob.H(ws, u, p, hf))
    name = f"branch_{m.name}_{kind.parameter}_{N}x{d}"
    solver = ca.nlpsol(name, "ipopt", {"x": ca.vertcat(w, y), "p": P, "f": 0, "g": g}, {**IPOPT, "expand": True})
    n_eq, n_in = Gv.numel() + 2, prob.H.size1_out(0)
    lbg = np.zeros(n_eq + n_in)
    ubg = np.concatenate([np.zeros(n_eq), np.full(n_in, np.inf)])
    jac = ca.Function(f"{name}_jac", [w, y, P], [ca.jacobian(Gv, w), ca.jacobian(Gv, y), ca.jacobian(res, w),
                                                 ca.jacobian(res, y)])
    return solver, lbg, ubg, jac


def _branch_distance(jac, w, y, P, r, scale) -> float:
    """A non-conservative branch point's distance (scaled) to the branch from the accurate
    stride's residuals r = (v' − v, α' − α): the least-norm Newton step J⁺ r of the section
    map's periodicity Φ(v, y) = (v' − v, α' − α) = 0, a curve in (v, y), with the stance w
    eliminated by the discretised stride (J = dΦ/d(v, y), 2 × 3, v scaled by itself); regular
    round a fold."""
    Gw, Gy, rw, ry = jac(w, y, P)
    Gw, Gy, rw, ry = Gw.sparse().tocsc(), np.asarray(Gy), np.asarray(rw), np.asarray(ry)
    nw = w.size - 1                      # the stance unknowns; w[-1] is the speed, the last row of G its periodicity
    Gs = Gw[:nw, :nw]
    Gz = np.hstack([Gw[:nw, nw:].toarray(), Gy[:nw]])
    dw = -np.asarray(spla.splu(Gs.tocsc()).solve(Gz))
    phi_v = Gw[nw:, :nw].toarray() @ dw + np.hstack([Gw[nw:, nw:].toarray(), Gy[nw:]])
    phi_a = rw[:, :nw] @ dw + np.hstack([rw[:, nw:], ry])
    J = np.vstack([phi_v, phi_a]) * np.concatenate([[w[-1]], scale])[None, :]
    return float(np.linalg.norm(np.linalg.lstsq(J, np.asarray(r, dtype=float), rcond=None)[0]))


@dataclass(frozen=True)
class _Point:
    """A point of the branch on its mesh: y = (α, b), the NLP solution w, the re-simulation
    residual, the gradient ∇F of α' − α in y, the parameters there and the fixed point."""

    y: np.ndarray
    w: np.ndarray
    mesh: Mesh
    grad: np.ndarray
    params: Params
    point: FixedPoint
    eigenvalues: tuple[complex, ...]
    iterations: int
    dw_dy: np.ndarray | None = None    # a non-conservative branch's dw/dy (w with the speed), for the predictor


class _Tracer:
    """One branch's corrector (:meth:`correct`), tangents and located points."""

    def __init__(self, model: Model, params: Params, v: float, beta: float, kind: _Kind, scale):
        self.model, self.params, self.v, self.beta, self.kind = model, params, v, beta, kind
        self.scale = np.asarray(scale, dtype=float)
        self.p0 = params.vector()

    def inputs(self, y):
        """(v, α, β, Params) at y; ValueError when the parameter is out of its range."""
        k, (alpha, b) = self.kind, (float(y[0]), float(y[1]))
        if k.second == "beta":
            return self.v, alpha, b, self.params
        if k.second == "v":
            return b, alpha, self.beta, self.params
        return self.v, alpha, self.beta, self.params.replace(**{k.parameter: b})

    def value(self, y) -> float:
        return float(y[self.kind.ip])

    def _P(self, ypred, n, mesh: Mesh) -> np.ndarray:
        return np.concatenate([self.p0, [self.v, self.beta], ypred, n, self.scale, mesh.fractions])

    def tangent(self, pt: _Point, orient) -> np.ndarray:
        """The unit tangent (scaled coordinates) at ``pt``: orthogonal to ∇F, on the side of ``orient``."""
        g = pt.grad * self.scale
        t = np.array([-g[1], g[0]]) / np.hypot(*g)
        return t if np.dot(t, orient) >= 0 else -t

    def correct(self, y0, w0, mesh: Mesh, ypred, n, *, tol: float = TOL) -> _Point | str:
        """The branch point on the line n·(ŷ − ŷ_pred) = 0 from the guess (y0, w0 on ``mesh``),
        the mesh refined until the accurate stride re-simulates it to ``tol`` (as :func:`solve`:
        the residual |α' − α| and its distance to the branch, residual / |∇F|); the reason
        (str) when it does not solve or re-simulate to :data:`ACCEPT`."""
        model, kind = self.model, self.kind
        nc = not model.conservative
        index = SHAPES.index(mesh.shape) if mesh.shape in SHAPES else 0
        best, why, iters = None, "no solve", 0
        lbx = np.array([1e-6, 1e-6 if kind.second == "beta" else -np.inf])
        ubx = np.array([math.pi / 2 - 1e-6, math.pi / 2 - 1e-6 if kind.second == "beta" else np.inf])
        for rnd in range(MAX_REFINEMENTS + 1):
            solver, lbg, ubg, jac = _arc_functions(model, kind, *mesh.shape)
            x0 = np.concatenate([w0, y0])
            P = self._P(ypred, n, mesh)
            lbw = np.full(w0.size, -np.inf)
            if nc:
                lbw[-1] = 1e-6 * w0[-1]          # a positive speed
            with _IPOPT_LOCK:
                sol = solver(x0=x0, p=P, lbg=lbg, ubg=ubg, lbx=np.concatenate([lbw, lbx]),
                             ubx=np.concatenate([np.full(w0.size, np.inf), ubx]))
                stats = solver.stats()
            iters += int(stats["iter_count"])
            xs = np.asarray(sol["x"]).ravel()
            w, y = xs[:-2], xs[-2:]
            if not stats["success"]:
                why = f"{stats['return_status']} on mesh {mesh.intervals}x{mesh.degree}"
                break
            try:
                v, a, b, prm = self.inputs(y)
            except ValueError as e:
                why = f"parameter out of range: {e}"
                break
            if nc:
                v = float(w[-1])
            check = _accurate(model, prm, v, a, b, dense=False).result
            if not check.ok:
                why = f"re-simulation fails ({check.status}) on mesh {mesh.intervals}x{mesh.degree}"
                break
            Gw, Gy, rw, ry = jac(w, y, P)
            dw = -np.asarray(spla.splu(Gw.sparse().tocsc()).solve(np.asarray(Gy)))
            rw, ry = np.asarray(rw), np.asarray(ry)
            grad = (rw @ dw + ry).ravel()
            residual = abs(check.alpha_next - a)
            v_res = abs(check.v_next - v) / v if nc else 0.0
            best = (w, y, mesh, grad, prm, residual, v_res, rnd, (v, a, b), dw)
            if nc:
                err = _branch_distance(jac, w, y, P, (check.v_next - v, check.alpha_next - a), self.scale)
            else:
                err = residual / max(float(np.hypot(*(grad * self.scale))), 1e-300)
            if (max(residual, v_res) <= tol and err <= tol) or rnd == MAX_REFINEMENTS:
                break
            acc = _accurate(model, prm, v, a, b, dense=True)
            nxt = _next_shape(index, max(residual, v_res, err), tol)
            if not acc.result.ok or (nxt == index and mesh == mesh_from_stance(acc, *SHAPES[index])):
                break
            index = nxt
            mesh = mesh_from_stance(acc, *SHAPES[index])
            w0, y0 = _guess(acc, mesh), y
            if nc:
                w0 = np.append(w0, v)
        if best is None:
            return why
        w, y, mesh, grad, prm, residual, v_res, rnd, (v, a, b), dw = best
        if residual > ACCEPT or v_res > ACCEPT:
            what = f"residual {residual:.1e} rad" + (f", {v_res:.1e} relative in v" if nc else "")
            return f"re-simulation disagrees ({what}, mesh {mesh.intervals}x{mesh.degree})"
        ws = w[:-1] if nc else w
        slope, eig, _ = sensitivities(model, prm, v, a, b, ws, mesh)
        o = np.asarray(_problem(model, *mesh.shape).out(ws, [v, a, b], prm.vector(), mesh.fractions)).ravel()
        fp = FixedPoint(a, b, slope, float(o[3]), float(o[4]), residual, "collocation", mesh.shape, rnd, v=float(v),
                        eigenvalues=eig, conservative=model.conservative)
        return _Point(y, w, mesh, grad, prm, fp, eig, iters, dw if nc else None)

    def at_value(self, pt: _Point, value: float, y0=None) -> _Point | str:
        """The branch point at parameter ``value`` from the nearby ``pt`` (n = e_λ), the
        guess ``y0`` (default: ``pt``'s free angle)."""
        n = np.zeros(2)
        n[self.kind.ip] = 1.0
        y0 = pt.y.copy() if y0 is None else np.array(y0, dtype=float)
        y0[self.kind.ip] = value
        return self.correct(y0, self._predict(pt, y0), pt.mesh, y0 / self.scale, n)

    def step(self, pt: _Point, t, s: float) -> _Point | str:
        """The point at pseudo-arclength ``s`` (scaled) from ``pt`` along its tangent ``t``."""
        ypred = pt.y / self.scale + s * t
        return self.correct(ypred * self.scale, self._predict(pt, ypred * self.scale), pt.mesh, ypred, t)

    @staticmethod
    def _predict(pt: _Point, y) -> np.ndarray:
        """The corrector's first w at y: a conservative branch's last w; a non-conservative
        one's to first order in y (its speed may change fast along the branch, beyond the plane
        of y that the steps are measured in)."""
        if pt.dw_dy is None:
            return pt.w
        return pt.w + pt.dw_dy @ (np.asarray(y, dtype=float) - pt.y)

    def locate(self, a: _Point, t, lo: float, hi: float, h, f_lo: float, f_hi: float, *,
               tol: float) -> _Point | str:
        """The point of the steps from ``a`` along ``t`` with s in (lo, hi) where h(point) = 0,
        by the Illinois variant of regula falsi on s (h = ``f_lo`` at lo and ``f_hi`` at hi, of
        opposite signs); the last iterate after :data:`MAX_LOCATE` steps."""
        def at(s: float):
            q = self.step(a, t, s)
            return (None, q) if isinstance(q, str) else (h(q), q)

        return illinois(at, lo, hi, f_lo, f_hi, tol=tol, steps=MAX_LOCATE)[1]


#: continuation: the most regula-falsi steps that locate one fold or parameter value
MAX_LOCATE = 12
#: continuation: a fold is located to |dλ/ds| below this (scaled tangent component)
FOLD_TOL = 1e-7
#: continuation: a step is refused (and halved) when its tangent turns by more than this (rad),
#: or its corrector lands farther than STEP_DRIFT step lengths from the predictor
MAX_TURN, STEP_DRIFT = math.radians(20.0), 0.5
#: continuation: the step length shrinks at most this many halvings below the first step
MAX_HALVINGS = 10


def continuation(model: Model, params: Params, v: float, start: Solution, *, parameter: str,
                 values, to: float | None = None, max_steps: int | None = None,
                 max_step: float | None = None) -> Branch:
    """Follow the fixed point ``start`` along its branch as ``parameter`` changes, round folds.

    ``parameter``: ``"beta"`` (α and β on the branch, rad), ``"alpha"`` (the same branch,
    parametrised by α), ``"v"`` (keep β), or any parameter or settable group of the model
    (``params.replace``: e.g. ``"k10_tilde"`` changes k_t alone, ``"l_over_r"`` changes l alone;
    keep β). Pseudo-arclength continuation in the plane of the two unknown scalars (the free
    angle and the parameter, scaled): a tangent step, the corrector NLP (:func:`solve`'s with the
    parameter free and the arclength equation added), warm-started from the last point, each
    point refined until it re-simulates on the accurate stride; the step length adapts (halved
    on a failed or sharply turning step, grown after easy ones, at most the spacing of
    ``values``). Folds are located where the tangent's parameter component changes sign.

    A non-conservative model's gait speed is free along the branch (one of the collocation
    variables, with its periodicity v' = v; ``v`` is ignored, the start's speed is used), its
    stability is judged from every eigenvalue, and ``"v"`` is refused (the speed is found).

    ``values``: the parameter values (rad for angles, shape (n,)) at which the branch reports
    a point each time it passes one (the start's value too, when it comes back). It stops at
    ``to`` (default ``values[-1]``), when a step cannot be taken at the smallest step length
    (the end of the feasible region), or after ``max_steps`` steps (default 4 n + 40).
    ``max_step``: the longest step, in the parameter's units (default: the smallest spacing of
    the start and ``values``), measured along the branch in the plane (free angle rad,
    parameter / its scale: 1 rad for an angle, else |its start value|).
    """
    names = ("beta", "alpha", "v", *model.param_names, *model.settable)
    if parameter not in names:
        raise ValueError(f"parameter must be one of {', '.join(names)}, got {parameter!r}")
    if start.point is None:
        raise ValueError("the starting fixed point did not solve")
    values = np.atleast_1d(np.asarray(values, dtype=float))
    if values.size == 0:
        raise ValueError("values: give at least one parameter value")
    target = float(values[-1] if to is None else to)
    max_steps = 4 * values.size + 40 if max_steps is None else int(max_steps)
    if parameter == "v" and not model.conservative:
        raise ValueError(f"parameter: the speed is an unknown of a gait of the non-conservative model {model.name}, "
                         "not a parameter; choose beta, alpha or a parameter of the model")
    kind = _Kind.of(model, parameter)
    fp0 = start.point
    if not model.conservative:
        v = fp0.v                  # the gait's speed (the branch's speed is free)
    lam0 = _value(parameter, fp0, v, params)
    b0 = {"beta": fp0.beta, "v": v}.get(kind.second, lam0)
    y0 = np.array([fp0.alpha, b0])
    lam_scale = 1.0 if kind.second == "beta" else (abs(lam0) or abs(target - lam0) or 1.0)
    tr = _Tracer(model, params, v, fp0.beta, kind, (1.0, lam_scale))
    if start.w is not None and start.mesh is not None:
        w0, mesh = start.w, start.mesh
    else:
        acc = _accurate(model, params, v, fp0.alpha, fp0.beta, dense=True)
        mesh = mesh_from_stance(acc, *SHAPES[_first_shape(model, acc, [v, fp0.alpha, fp0.beta], params.vector())])
        w0 = _guess(acc, mesh)
    if not model.conservative:
        w0 = np.append(w0, v)      # the speed, an unknown of the branch's NLP
    n = np.zeros(2)
    n[kind.ip] = 1.0
    first = tr.correct(y0, w0, mesh, y0 / tr.scale, n)
    if isinstance(first, str):
        raise ValueError(f"start: the branch's corrector does not solve the starting point ({first})")
    ip = kind.ip
    values = np.append(values, lam0)      # the start's value too: the branch may pass it again after a fold
    toward = 1.0 if target >= lam0 else -1.0
    cur = first
    t = tr.tangent(cur, n * toward)
    spacing = np.diff(np.unique(np.concatenate([[lam0], values])))
    spacing = spacing[spacing > 0]
    if max_step is None:
        max_step = float(spacing.min() if spacing.size else abs(target - lam0) or 1.0)
    elif not max_step > 0:
        raise ValueError(f"max_step must be positive, got {max_step!r}")
    ds_max = max_step / tr.scale[ip]
    ds = ds_max
    points = [BranchPoint(lam0, first.point, first.eigenvalues)]
    solved = {id(points[0]): first}       # each reported point's branch point (to locate between them)
    folds: list[BranchPoint] = []
    path = [points[0]]
    end, end_value, steps, halvings = "", None, 0, 0
    lam_tol = 1e-7 * tr.scale[ip]

    def lam(q: _Point) -> float:
        return tr.value(q.y)

    def report(a: _Point, ta, s_lo, s_hi, p_lo: _Point, p_hi: _Point) -> bool:
        """Report the values passed between p_lo (s_lo) and p_hi (s_hi); True when ``target`` is."""
        l_lo, l_hi = lam(p_lo), lam(p_hi)
        inside = sorted((r for r in values if (l_lo < r <= l_hi) or (l_hi <= r < l_lo)),
                        key=lambda r: abs(r - l_lo))
        if min(l_lo, l_hi) <= target <= max(l_lo, l_hi) and target != l_lo and target not in inside:
            inside.append(target)
        for r in inside:
            # the value's point from the nearer end, the free angle interpolated; it must lie
            # between the ends (else, near a fold, it is located along the step)
            f = (r - l_lo) / (l_hi - l_lo)
            q = tr.at_value(p_lo if f <= 0.5 else p_hi, r, (1 - f) * p_lo.y + f * p_hi.y)
            if isinstance(q, str) or not (min(p_lo.y[1 - ip], p_hi.y[1 - ip]) - 1e-6 <= q.y[1 - ip]
                                          <= max(p_lo.y[1 - ip], p_hi.y[1 - ip]) + 1e-6):
                q = tr.locate(a, ta, s_lo, s_hi, lambda x, r=r: lam(x) - r, l_lo - r, l_hi - r, tol=lam_tol)
                if not isinstance(q, str):
                    q = tr.at_value(q, r)
            if isinstance(q, str):
                continue   # the step's end points stand; a value that does not solve is skipped
            points.append(BranchPoint(r, q.point, q.eigenvalues))
            solved[id(points[-1])] = q
            if r == target:
                return True
        return False

    while True:
        if steps >= max_steps:
            end, end_value = f"step cap ({max_steps} steps) reached", lam(cur)
            break
        q = tr.step(cur, t, ds)
        steps += 1
        why = q if isinstance(q, str) else None
        if isinstance(q, _Point):
            t_new = tr.tangent(q, q.y / tr.scale - cur.y / tr.scale)
            drift = float(np.linalg.norm(q.y / tr.scale - (cur.y / tr.scale + ds * t)))
            turn = math.acos(max(-1.0, min(1.0, float(np.dot(t, t_new)))))
            at_bound = min(abs(q.y[0] - 1e-6), abs(q.y[0] - math.pi / 2 + 1e-6)) < 1e-9 or (
                kind.second == "beta" and min(abs(q.y[1] - 1e-6), abs(q.y[1] - math.pi / 2 + 1e-6)) < 1e-9)
            if at_bound:
                why = "an angle reaches 0° or 90°"
            elif drift > STEP_DRIFT * ds or turn > MAX_TURN:
                why = f"the step turns by {math.degrees(turn):.1f}° (drift {drift / ds:.2f} steps)"
        if why is not None:
            if halvings >= MAX_HALVINGS:
                edge = [f"{name} reaches {0 if x < 1 else 90}°" for name, x in
                        (("α", cur.y[0]), ("β", cur.y[1] if kind.second == "beta" else 1.0))
                        if min(x, math.pi / 2 - x) < 1e-3]
                end = "the branch leaves the feasible region (" + (edge[0] if edge else f"the step fails: {why}") + ")"
                end_value = lam(cur)
                break
            ds, halvings = ds / 2, halvings + 1
            continue
        assert isinstance(q, _Point)
        done = False
        if t[ip] * t_new[ip] < 0:    # the parameter turns back: a fold in (cur, q)
            f = tr.locate(cur, t, 0.0, ds, lambda x, t=t: tr.tangent(x, t)[ip], t[ip], t_new[ip], tol=FOLD_TOL)
            if isinstance(f, str):
                ds, halvings = ds / 2, halvings + 1
                continue
            s_f = float(np.dot(f.y / tr.scale - cur.y / tr.scale, t))
            fold = BranchPoint(lam(f), f.point, f.eigenvalues)
            done = report(cur, t, 0.0, s_f, cur, f)
            if not done:
                folds.append(fold)
                points.append(fold)
                path.append(fold)
                done = report(cur, t, s_f, ds, f, q)
        else:
            done = report(cur, t, 0.0, ds, cur, q)
        if done:
            end = "completed"
            break
        cur, t = q, t_new
        path.append(BranchPoint(lam(q), q.point, q.eigenvalues))
        halvings = max(0, halvings - 1)
        if q.iterations <= 30:
            ds = min(ds * 1.5, ds_max)
    if end != "completed" and cur is not first and not any(p.point is cur.point for p in points):
        points.append(BranchPoint(lam(cur), cur.point, cur.eigenvalues))   # where it ended
        solved[id(points[-1])] = cur
    # the stability changes between two points (conservative: |slope| crosses 1; else an
    # eigenvalue crosses the unit circle): located where the margin is zero, or at the fold
    # between them
    changes, last, fold_between = [], None, None
    for p in points:
        if any(p is f for f in folds):
            fold_between = fold_between or p
            continue
        if last is not None and stable(model, last.point) != stable(model, p.point):
            changes.append(fold_between.value if fold_between is not None else
                           _crossing(model, tr, solved.get(id(last)), solved.get(id(p)), last, p))
        last, fold_between = p, None
    return Branch(parameter, points, end, changes, end_value, folds, steps, path)


#: a stability change is located to this margin (|slope| − 1, or the largest eigenvalue modulus − 1)
MARGIN_TOL = 1e-6
#: regula falsi steps that locate a stability change
MAX_CROSSING_STEPS = 12


def _margin(model: Model, point: FixedPoint, eigenvalues) -> float:
    """How far a fixed point is from a stability change: |slope| − 1 (conservative) or the
    largest eigenvalue modulus − 1; NaN without eigenvalues."""
    if model.conservative:
        return abs(point.slope) - 1
    return max((abs(e) for e in eigenvalues), default=math.nan) - 1


def _crossing(model: Model, tr: _Tracer, pa: _Point | None, pb: _Point | None, a: BranchPoint,
              b: BranchPoint) -> float:
    """The parameter value between two branch points of opposite stability (no fold between)
    where the margin (:func:`_margin`) is zero: regula falsi in the parameter
    (:func:`rslip.crossings.illinois`), each iterate solved on the branch from the nearer point
    (``pa``, ``pb``), to :data:`MARGIN_TOL`. Where an iterate does not solve, that iterate (at
    first linear between the two points); the midpoint if the margins do not straddle zero."""
    f_lo, f_hi = _margin(model, a.point, a.eigenvalues), _margin(model, b.point, b.eigenvalues)
    if not (f_lo * f_hi <= 0 and f_lo != f_hi):
        return 0.5 * (a.value + b.value)

    def at(r: float):
        f = (r - a.value) / (b.value - a.value)
        near = pa if f <= 0.5 else pb
        if near is None or pa is None or pb is None:
            return None, None
        q = tr.at_value(near, r, (1 - f) * pa.y + f * pb.y)
        return (None, q) if isinstance(q, str) else (_margin(model, q.point, q.eigenvalues), q)

    return illinois(at, a.value, b.value, f_lo, f_hi, tol=MARGIN_TOL, steps=MAX_CROSSING_STEPS)[0]


def _value(parameter, fp, v, params) -> float:
    if parameter in ("beta", "alpha"):
        return getattr(fp, parameter)
    return v if parameter == "v" else float(getattr(params, parameter))
