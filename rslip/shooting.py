"""Fixed points of the return map α_{i+1} = f(α_i; β) by shooting on the accurate stride.

A coarse scan (batched engine) brackets the crossings of the identity line; Brent's method on
the accurate stride (:func:`rslip.accurate.stride`) refines each one. Slopes are central finite
differences of the accurate stride map. Angles in rad; times in the parameters' unit.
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


@dataclass(frozen=True)
class FixedPoint:
    """A periodic stride: α' = α at landing angle β, found by collocation or by shooting.

    Attributes:
        alpha: touchdown angle α*, rad.
        beta: landing angle β, rad.
        slope: dα_{i+1}/dα_i at the fixed point; stable when |slope| < 1 (eq. 23).
        stance_time, flight_time: in the parameters' time unit.
        residual: |α' − α| of the accurate stride at the reported (α, β), rad (the
            re-simulation residual).
        method: ``"collocation"`` or ``"shooting"``.
        mesh: a collocation fixed point's final mesh (intervals, degree), else None.
        refinements: a collocation fixed point's mesh refinements.
        collocation_failure: for a shooting fixed point that stands in for a failed
            collocation solve, that failure's reason, else None.
        v: the touchdown speed (parameters' unit).
        eigenvalues: of the touchdown-velocity monodromy d(xd', zd')/d(xd, zd): {1 (energy),
            slope} (collocation only; empty for shooting).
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

    @property
    def resimulation_residual(self) -> float:
        """|α' − α| of the accurate stride at (α, β), rad."""
        return self.residual

    @property
    def stable(self) -> bool:
        return abs(self.slope) < 1

    @property
    def period(self) -> float:
        """Stance plus flight time (parameters' time unit)."""
        return self.stance_time + self.flight_time

    def to_dict(self) -> dict:
        """JSON-ready: angles in degrees (``alpha_deg``, ``beta_deg``), times in the parameters'
        unit, ``residual`` in rad, eigenvalues as [re, im] pairs."""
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


def slope(model, params, v, alpha, beta, *, h: float = 1e-4) -> float:
    """dα'/dα at (α, β): central differences at steps h and h/2 (rad) combined by Richardson
    extrapolation, (4 D(h/2) − D(h))/3, truncation error O(h⁴). (A plain central difference at
    h = 1e-5 is off by 2e-6 on a return map of slope 47, SLIP k̃ = 5, ṽ = 1.5, β = 60°.)"""
    def central(step):
        return (alpha_next(model, params, v, alpha + step, beta) - alpha_next(model, params, v, alpha - step, beta)) / (
            2 * step)
    return (4 * central(h / 2) - central(h)) / 3


def _finish(model, params, v, alpha, beta, method) -> FixedPoint:
    r = stride(model, params, v, alpha, beta)
    return FixedPoint(alpha, beta, slope(model, params, v, alpha, beta), r.stance_time, r.flight_time,
                      abs(r.alpha_next - alpha), method, v=float(v))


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
    accurate stride: β given ``alpha``, or α given ``beta``. None when the accurate stride does
    not change sign on the bracket (or fails at an end)."""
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


def fixed_points(model: Model, params: Params, v: float, *, alpha: float | None = None, beta: float | None = None,
                 scan: np.ndarray = SCAN) -> list[FixedPoint]:
    """All fixed points on the scan grid's brackets: β given ``alpha`` (sorted by β), or α given
    ``beta`` (sorted by α); rad."""
    found = (solve_bracket(model, params, v, lo, hi, alpha=alpha, beta=beta)
             for lo, hi, _ in scan_brackets(model, params, v, alpha=alpha, beta=beta, scan=scan))
    return [fp for fp in found if fp is not None]


def fixed_points_given_alpha(model: Model, params: Params, v: float, alpha: float, *,
                             scan: np.ndarray = SCAN) -> list[FixedPoint]:
    """All β with f(α; β) = α on the scan grid's brackets (sorted by β)."""
    return fixed_points(model, params, v, alpha=alpha, scan=scan)


def fixed_points_given_beta(model: Model, params: Params, v: float, beta: float, *,
                            scan: np.ndarray = SCAN) -> list[FixedPoint]:
    """All α with f(α; β) = α on the scan grid's brackets (sorted by α)."""
    return fixed_points(model, params, v, beta=beta, scan=scan)
