"""Fixed points of the section map by shooting on the accurate stride.

A conservative model keeps its touchdown speed, so its section map is the paper's return map
α_{i+1} = f(α_i; β) at the given ṽ: a coarse scan (batched engine) brackets the crossings of the
identity line, Brent's method on the accurate stride (:func:`rslip.accurate.stride`) refines
each one, and the slope is a Richardson-extrapolated central difference of the accurate stride.
Its eigenvalues are (1, slope): the multiplier along v is exactly 1 (energy is conserved).

A non-conservative model changes its speed every stride: its section map is
(v, α) → (v', α') at the given β (or given α, the free angle β), and its gaits (v*, α*) have a
free speed. The given v centres the search (:data:`SPEED_FACTORS`): on each speed of the grid
the batched engine brackets the crossings α' = α of the free angle (the 1-D scan of the paper),
the crossings are followed from speed to speed, and where v' − v changes sign along one of them
a 2-D Newton iteration on the accurate stride (Jacobian by Richardson-extrapolated central
differences) converges to the gait. Every eigenvalue of the 2×2 Jacobian d(v', α')/d(v, α) is
reported. Angles in rad; speeds and times in the parameters' units.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from rslip.accurate import stride
from rslip.crossings import crossings
from rslip.engine import BatchEngine
from rslip.model import Model
from rslip.params import Params
from rslip.results import jsonable
from rslip.status import Status

#: default scan grid for the free angle, rad (open interval: 0 and 90° are degenerate)
SCAN = np.radians(np.arange(0.5, 90.0, 0.5))
#: a non-conservative model's speed grid, as factors of the given speed (the given speed itself
#: among them): the gaits found are those whose speed lies in [v/2, 2 v] (and near it)
SPEED_FACTORS = np.geomspace(0.5, 2.0, 13)
#: the 2-D Newton's tolerances: |α' − α| (rad) and |v' − v| / v
NEWTON_TOL = 1e-12
#: Newton iterations at most
NEWTON_MAX = 40
#: the Newton step ignores the directions of singular values below RCOND times the largest (a
#: multiplier within ~1e-8 of 1: the speed of a family of gaits, which the residual cannot fix;
#: the finite-difference Jacobian is good to ~1e-9)
RCOND = 1e-8
#: two solutions closer than this (rad, and relative in v) are one gait
SAME_POINT = 1e-7
#: a crossing at the given speed whose |v' − v| / v is below this on the batched engine (whose
#: α' is good to ~1e-10) seeds a gait at that speed itself
SAME_SPEED = 1e-8
#: a gait with a multiplier this close to 1 lies on a family of gaits across speeds (a model
#: whose forces vanish conserves energy): of the family, only the member at the given speed is
#: reported
FAMILY = 1e-6


@dataclass(frozen=True)
class FixedPoint:
    """A periodic stride, found by collocation or by shooting: α' = α at landing angle β, and for
    a non-conservative model also v' = v (its speed v is then found, not given).

    Attributes:
        alpha: touchdown angle α*, rad.
        beta: landing angle β, rad.
        slope: ∂α_{i+1}/∂α_i at the fixed point (at fixed speed); a conservative model's
            gait is stable when |slope| < 1 (eq. 23).
        stance_time, flight_time: in the parameters' time unit.
        residual: |α' − α| of the accurate stride at the reported (v, α, β), rad (the
            re-simulation residual).
        method: ``"collocation"`` or ``"shooting"``.
        mesh: a collocation fixed point's final mesh (intervals, degree), else None.
        refinements: a collocation fixed point's mesh refinements.
        collocation_failure: for a shooting fixed point that stands in for a failed
            collocation solve, that failure's reason, else None.
        v: the touchdown speed v* (parameters' unit): the given one for a conservative model,
            the gait's (found) for a non-conservative one.
        eigenvalues: every eigenvalue of the section map (v, α) → (v', α') at the fixed point:
            exactly (1, slope) for a conservative model (the multiplier along v is 1: energy is
            conserved); a non-conservative one's two, by decreasing modulus.
        conservative: whether the model conserves energy (the stability rule below).
    """

    alpha: float
    beta: float
    slope: float
    stance_time: float
    flight_time: float
    residual: float
    method: str
    mesh: tuple[int, int] | None = None
    refinements: int = 0
    collocation_failure: str | None = None
    v: float = math.nan
    eigenvalues: tuple[complex, ...] = ()
    conservative: bool = True

    @property
    def resimulation_residual(self) -> float:
        """|α' − α| of the accurate stride at (α, β), rad."""
        return self.residual

    @property
    def stable(self) -> bool:
        """Conservative: |slope| < 1; non-conservative: every eigenvalue below 1 in modulus."""
        if self.conservative:
            return abs(self.slope) < 1
        return bool(self.eigenvalues) and all(abs(e) < 1 for e in self.eigenvalues)

    @property
    def period(self) -> float:
        """Stance plus flight time (parameters' time unit)."""
        return self.stance_time + self.flight_time

    def to_dict(self) -> dict:
        """JSON-ready: angles in degrees (``alpha_deg``, ``beta_deg``), speed and times in the
        parameters' units, ``residual`` in rad, eigenvalues as [re, im] pairs."""
        return jsonable({
            "v": self.v, "alpha_deg": math.degrees(self.alpha), "beta_deg": math.degrees(self.beta),
            "slope": self.slope, "stable": self.stable, "stance_time": self.stance_time,
            "flight_time": self.flight_time, "period": self.period, "residual": self.residual,
            "method": self.method,
            "mesh": None if self.mesh is None else {"intervals": self.mesh[0], "degree": self.mesh[1]},
            "refinements": self.refinements, "collocation_failure": self.collocation_failure,
            "eigenvalues": [[e.real, e.imag] for e in self.eigenvalues]})


def alpha_next(model, params, v, alpha, beta) -> float:
    """α' of the accurate stride, NaN when the stride fails."""
    r = stride(model, params, v, alpha, beta)
    return r.alpha_next if r.ok else math.nan


def _richardson(f, h: float):
    """(4 D(h/2) − D(h))/3 of the central differences D(s) = (f(s) − f(−s)) / (2 s)."""
    def central(step):
        return (np.asarray(f(step)) - np.asarray(f(-step))) / (2 * step)
    return (4 * central(h / 2) - central(h)) / 3


def slope(model, params, v, alpha, beta, *, h: float = 1e-4) -> float:
    """dα'/dα at (α, β): central differences at steps h and h/2 (rad) combined by Richardson
    extrapolation, (4 D(h/2) − D(h))/3, truncation error O(h⁴). (A plain central difference at
    h = 1e-5 is off by 2e-6 on a return map of slope 47, SLIP k̃ = 5, ṽ = 1.5, β = 60°.)"""
    return float(_richardson(lambda s: alpha_next(model, params, v, alpha + s, beta), h))


def section_map(model: Model, params: Params, v: float, alpha: float, beta: float) -> tuple[float, float]:
    """(v', α') of the accurate stride from the touchdown (v, α) at landing angle β; NaN when the
    stride fails or (v, α, β) lies outside the touchdown domain (v > 0, angles in [0, π/2])."""
    if not (v > 0 and 0 <= alpha <= math.pi / 2 and 0 <= beta <= math.pi / 2):
        return math.nan, math.nan
    r = stride(model, params, v, alpha, beta)
    return (r.v_next, r.alpha_next) if r.ok else (math.nan, math.nan)


def section_jacobian(model: Model, params: Params, v: float, alpha: float, beta: float, *,
                     h: float = 1e-4, columns=(0, 1, 2)) -> np.ndarray:
    """d(v', α')/d(v, α, β) of the accurate stride, shape (2, len(columns)): rows (v', α'),
    columns the derivatives by (v, α, β)[columns]; Richardson-extrapolated central differences
    (steps h v and h/2 v in v, h and h/2 rad in the angles; truncation error O(h⁴)). NaN where a
    stride of the stencil fails. (Measured on the gaits of tests/forces_settings.py: within 4e-10
    of the exact derivative of the variational equations, :func:`rslip.control.section_step`.)"""
    u0 = np.array([v, alpha, beta], dtype=float)
    cols = []
    for j in columns:
        step = (h * v, h, h)[j]
        e = np.zeros(3)
        e[j] = 1.0

        def f(s, e=e):
            u = u0 + s * e
            return np.array(section_map(model, params, u[0], u[1], u[2]))
        cols.append(_richardson(f, step))
    return np.column_stack(cols)


def _eigenvalues(J: np.ndarray) -> tuple[complex, ...]:
    ev = np.linalg.eigvals(J)
    return tuple(complex(e) for e in sorted(ev, key=lambda e: (-abs(e), -e.real, -e.imag)))


def _finish(model, params, v, alpha, beta, method) -> FixedPoint:
    r = stride(model, params, v, alpha, beta)
    s = slope(model, params, v, alpha, beta)
    return FixedPoint(alpha, beta, s, r.stance_time, r.flight_time, abs(r.alpha_next - alpha), method, v=float(v),
                      eigenvalues=(1.0 + 0j, complex(s)))


def scan_brackets(model: Model, params: Params, v: float, *, alpha: float | None = None, beta: float | None = None,
                  scan: np.ndarray = SCAN) -> list[tuple[float, float, float]]:
    """Brackets of the free angle where f(α; β) − α changes sign on the scan grid (batched engine).

    Give α (the free angle is β) or β (the free angle is α). Returns (lo, hi, seed) per bracket,
    rad, the seed by linear interpolation of the residual.
    """
    if (alpha is None) == (beta is None):
        raise ValueError("give exactly one of alpha and beta")
    eng = BatchEngine(model, params)
    r = eng.strides(v, alpha, scan) if alpha is not None else eng.strides(v, scan, beta)
    nxt = np.where(r.status == Status.OK, r.alpha_next, np.nan)
    return [(c.lo, c.hi, c.seed) for c in crossings(scan, nxt, nxt - (alpha if alpha is not None else scan))]


def solve_bracket(model: Model, params: Params, v: float, lo: float, hi: float, *,
                  alpha: float | None = None, beta: float | None = None) -> FixedPoint | None:
    """The fixed point on one bracket [lo, hi] (rad) of the free angle by Brent's method on the
    accurate stride at the speed v: β given ``alpha``, or α given ``beta``. None when the
    accurate stride does not change sign on the bracket (or fails at an end). For a conservative
    model (the paper's 1-D map at fixed v)."""
    if (alpha is None) == (beta is None):
        raise ValueError("give exactly one of alpha and beta")
    if alpha is not None:
        f = lambda b: alpha_next(model, params, v, alpha, b) - alpha  # noqa: E731
    else:
        f = lambda a: alpha_next(model, params, v, a, beta) - a  # noqa: E731
    try:
        x = brentq(f, lo, hi, xtol=1e-14)
    except ValueError:           # no sign change, or NaN (a failed stride) at an end
        return None
    if not math.isfinite(f(x)):
        return None
    a, b = (alpha, x) if alpha is not None else (x, beta)
    return _finish(model, params, v, a, b, "shooting")


# --- non-conservative models: the section map (v, α) → (v', α') --------------------------------

def newton(model: Model, params: Params, v: float, free: float, *, alpha: float | None = None,
           beta: float | None = None, tol: float = NEWTON_TOL, max_iter: int = NEWTON_MAX) -> FixedPoint | None:
    """The gait (v*, α*) of a non-conservative model near the seed (v, free) by a 2-D Newton
    iteration on the accurate stride: given ``beta`` the free angle is α, given ``alpha`` it is β.

    The residual is (v' − v, α' − α); its Jacobian is :func:`section_jacobian`'s; each step is
    the least-squares (minimum-norm) Newton step, halved until the scaled residual
    max(|α' − α|, |v' − v| / v) decreases. Converged when |α' − α| ≤ tol and |v' − v| ≤ tol v
    (accepted within 1000 tol when the accurate stride's own noise stops the decrease first).
    A model that conserves energy has a family of gaits (one per speed): the minimum-norm step
    then ends on the family near the seed. Returns None when it does not converge.
    """
    if (alpha is None) == (beta is None):
        raise ValueError("give exactly one of alpha and beta")
    col = 1 if beta is not None else 2   # the free angle's column of section_jacobian

    def angles(x: float) -> tuple[float, float]:
        return (x, float(beta)) if beta is not None else (float(alpha), x)  # type: ignore[arg-type]

    def residual(u) -> np.ndarray:
        a, b = angles(float(u[1]))
        vn, an = section_map(model, params, float(u[0]), a, b)
        return np.array([vn - u[0], an - a])

    def norm(r, u) -> float:
        return max(abs(r[1]), abs(r[0]) / u[0])

    def converged(r, u, scale=1.0) -> bool:
        return abs(r[1]) <= scale * tol and abs(r[0]) <= scale * tol * u[0]

    u = np.array([v, free], dtype=float)
    r = residual(u)
    if not np.all(np.isfinite(r)):
        return None
    for _ in range(max_iter):
        if converged(r, u):
            break
        J = section_jacobian(model, params, u[0], *angles(u[1]), columns=(0, col))
        if not np.all(np.isfinite(J)):
            return None
        # d(v' − v, α' − α)/d(v, free): the identity comes off the free angle's column only when it is α
        J = J - (np.eye(2) if beta is not None else np.diag([1.0, 0.0]))
        step = np.linalg.lstsq(J, -r, rcond=RCOND)[0]
        lam, n0 = 1.0, norm(r, u)
        for _ in range(30):
            un = u + lam * step
            rn = residual(un)
            if np.all(np.isfinite(rn)) and norm(rn, un) < n0:
                break
            lam /= 2
        else:
            break                          # no decrease: the residual's noise floor (or no convergence)
        u, r = un, rn
    # the noise floor of the accurate stride may stop it a little above tol
    if not converged(r, u, 1e3):
        return None
    return _finish_section(model, params, float(u[0]), *angles(float(u[1])))


def _finish_section(model, params, v, alpha, beta) -> FixedPoint:
    r = stride(model, params, v, alpha, beta)
    J = section_jacobian(model, params, v, alpha, beta, columns=(0, 1))
    return FixedPoint(alpha, beta, float(J[1, 1]), r.stance_time, r.flight_time, abs(r.alpha_next - alpha),
                      "shooting", v=v, eigenvalues=_eigenvalues(J), conservative=False)


def _speeds(v: float, factors) -> np.ndarray:
    return np.unique(np.concatenate([v * np.asarray(factors, dtype=float), [v]]))


def section_seeds(model: Model, params: Params, v: float, *, alpha: float | None = None,
                  beta: float | None = None, scan: np.ndarray = SCAN,
                  speed_factors=SPEED_FACTORS) -> list[tuple[float, float]]:
    """Seeds (v, free angle) of a non-conservative model's gaits near the speed v.

    On each speed v·``speed_factors`` (and v) the batched engine samples the free angle on
    ``scan``: the crossings of α' = α are bracketed as in the 1-D scan, and v' − v is read at
    each crossing (the next touchdown speed from the engine's lift-off state). A crossing is
    followed to the nearest crossing of the same direction at the next speed; where v' − v
    changes sign between them, the seed is the linear interpolation, and where a branch ends
    (its strides fail beyond a grid speed) v' − v is extrapolated from its last two speeds to
    zero within one grid step beyond its end. A crossing at v itself where v' = v to
    :data:`SAME_SPEED` is a seed too, refined at v (a gait at the given speed: a model without
    forces has one at every speed, a family the sign changes of v' − v cannot find). Rad; the
    parameters' speed unit.
    """
    if (alpha is None) == (beta is None):
        raise ValueError("give exactly one of alpha and beta")
    V = _speeds(v, speed_factors)
    n, m = V.size, scan.size
    eng = BatchEngine(model, params)
    if beta is not None:
        A, B = np.tile(scan, n), np.full(n * m, beta)
    else:
        A, B = np.full(n * m, alpha), np.tile(scan, n)
    r = eng.strides(np.repeat(V, m), A, B)
    ok = r.status == Status.OK
    vn = np.where(ok, r.v_next, np.nan)
    an = np.where(ok, r.alpha_next, np.nan)
    RA = (an - A).reshape(n, m)
    RV = (vn - np.repeat(V, m)).reshape(n, m)
    rows = []
    for i in range(n):
        row = []
        for c in crossings(scan, RA[i] + scan, RA[i]):
            w = (c.seed - c.lo) / (c.hi - c.lo)
            g = (1 - w) * RV[i, c.index] + w * RV[i, c.index + 1]
            row.append((c.seed, g, np.sign(RA[i, c.index + 1] - RA[i, c.index]), c.lo, c.hi))
        rows.append(row)
    seeds = []
    i0 = int(np.flatnonzero(V == v)[0])
    for s0, g0, _, lo_, hi_ in rows[i0]:
        if abs(g0) <= SAME_SPEED * v:   # refined at the speed v itself (Brent on α' = α, accurate stride)
            fp = solve_bracket(model, params, v, lo_, hi_, alpha=alpha, beta=beta)
            seeds.append((float(v), s0 if fp is None else (fp.alpha if beta is not None else fp.beta)))
    links = []                           # (i, j, k): crossing j at speed i followed by crossing k at speed i + 1
    for i in range(n - 1):
        for j, (s0, g0, d0, _, _) in enumerate(rows[i]):
            same = [k for k, c in enumerate(rows[i + 1]) if c[2] == d0]
            if same and math.isfinite(g0):
                k = min(same, key=lambda k: abs(rows[i + 1][k][0] - s0))
                if math.isfinite(rows[i + 1][k][1]):
                    links.append((i, j, k))
    has_prev = {(i + 1, k) for i, _, k in links}
    has_next = {(i, j) for i, j, _ in links}
    for i, j, k in links:
        (s0, g0), (s1, g1) = rows[i][j][:2], rows[i + 1][k][:2]
        dv = V[i + 1] - V[i]
        if g0 == 0 or g0 * g1 < 0:
            w = g0 / (g0 - g1) if g0 != g1 else 0.0
        elif g0 != g1:
            # a crossing whose branch ends (a failure boundary between two grid speeds): v' − v
            # extrapolated from its last two speeds, to zero within one grid step beyond the end
            w = g0 / (g0 - g1)
            if not ((-1 <= w < 0 and (i, j) not in has_prev) or (1 < w <= 2 and (i + 1, k) not in has_next)):
                continue
        else:
            continue
        seeds.append((V[i] + w * dv, s0 + w * (s1 - s0)))
    return seeds


def _section_fixed_points(model, params, v, *, alpha, beta, scan, speed_factors) -> list[FixedPoint]:
    found: list[FixedPoint] = []
    for sv, sf in section_seeds(model, params, v, alpha=alpha, beta=beta, scan=scan, speed_factors=speed_factors):
        fp = newton(model, params, sv, sf, alpha=alpha, beta=beta)
        if fp is None:
            continue
        if any(abs(fp.alpha - q.alpha) < SAME_POINT and abs(fp.beta - q.beta) < SAME_POINT
               and abs(fp.v - q.v) < SAME_POINT * q.v for q in found):
            continue
        if abs(fp.v - v) > SAME_POINT * v and any(abs(e - 1) < FAMILY for e in fp.eigenvalues):
            continue       # a member of a family of gaits across speeds: only the one at v is reported
        found.append(fp)
    key = (lambda f: (f.alpha, f.v)) if beta is not None else (lambda f: (f.beta, f.v))
    return sorted(found, key=key)


def fixed_points(model: Model, params: Params, v: float, *, alpha: float | None = None, beta: float | None = None,
                 scan: np.ndarray = SCAN, speed_factors=SPEED_FACTORS) -> list[FixedPoint]:
    """All fixed points found: β given ``alpha`` (sorted by β), or α given ``beta`` (sorted by α);
    rad.

    A conservative model: the fixed points of the 1-D map at the speed v, on the scan grid's
    brackets. A non-conservative model: the gaits (v*, α*) (or (v*, β*)) whose speed lies
    near v·``speed_factors`` (:func:`section_seeds`, :func:`newton`); sorted by the free angle,
    then v*.
    """
    if not model.conservative:
        if (alpha is None) == (beta is None):
            raise ValueError("give exactly one of alpha and beta")
        return _section_fixed_points(model, params, v, alpha=alpha, beta=beta, scan=scan, speed_factors=speed_factors)
    found = (solve_bracket(model, params, v, lo, hi, alpha=alpha, beta=beta)
             for lo, hi, _ in scan_brackets(model, params, v, alpha=alpha, beta=beta, scan=scan))
    return [fp for fp in found if fp is not None]


def fixed_points_given_alpha(model: Model, params: Params, v: float, alpha: float, *,
                             scan: np.ndarray = SCAN, speed_factors=SPEED_FACTORS) -> list[FixedPoint]:
    """All β with f(α; β) = α on the scan grid's brackets (sorted by β); a non-conservative
    model's gaits (v*, β*) at α with v* near v (:func:`fixed_points`)."""
    return fixed_points(model, params, v, alpha=alpha, scan=scan, speed_factors=speed_factors)


def fixed_points_given_beta(model: Model, params: Params, v: float, beta: float, *,
                            scan: np.ndarray = SCAN, speed_factors=SPEED_FACTORS) -> list[FixedPoint]:
    """All α with f(α; β) = α on the scan grid's brackets (sorted by α); a non-conservative
    model's gaits (v*, α*) at β with v* near v: the given v centres the speed grid
    v·``speed_factors`` on which the seeds are found (:func:`section_seeds`), and a 2-D Newton
    iteration on the accurate stride (:func:`newton`) converges to each."""
    return fixed_points(model, params, v, beta=beta, scan=scan, speed_factors=speed_factors)
