"""Crossings of a sampled return map with the identity line: the one bracket scan, and the one
bracketed root refinement.

Every fixed-point search (shooting, collocation seeds, return-map candidates, the fixed-point
sweeps) starts from the same scan: f(α_i) sampled on a grid, and the grid intervals where the
residual f(α) − α changes sign (or is exactly zero at the interval's start). A residual whose
every evaluation is a solve (a continuation's fold, a parameter value, a stability change) is
refined inside its bracket by :func:`illinois`.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class Crossing:
    """One bracket [lo, hi] of the grid with the residual's sign change.

    Attributes:
        index: i, the bracket is (grid[i], grid[i + 1]).
        lo, hi: the bracket's ends (the grid's unit).
        seed: the crossing by linear interpolation of the residual.
        slope: the sampled map's slope (f[i+1] − f[i]) / (grid[i+1] − grid[i]).
    """

    index: int
    lo: float
    hi: float
    seed: float
    slope: float

    @property
    def stable(self) -> bool:
        return abs(self.slope) < 1


def crossings(grid, values, residual=None) -> list[Crossing]:
    """The brackets of ``grid`` (shape (n,)) where ``residual`` changes sign.

    ``values`` are the sampled map (shape (n,), NaN where the stride fails); ``residual``
    defaults to ``values − grid`` (a return map's α' − α). Intervals touching a NaN are skipped.
    """
    x = np.asarray(grid, dtype=float)
    f = np.asarray(values, dtype=float)
    r = f - x if residual is None else np.asarray(residual, dtype=float)
    ok = np.isfinite(r[:-1]) & np.isfinite(r[1:])
    with np.errstate(invalid="ignore"):
        hit = ok & ((r[:-1] == 0) | (r[:-1] * r[1:] < 0))
    out = []
    for i in np.flatnonzero(hit):
        dx = x[i + 1] - x[i]
        seed = x[i] - r[i] * dx / (r[i + 1] - r[i]) if r[i] != r[i + 1] else x[i]
        out.append(Crossing(int(i), float(x[i]), float(x[i + 1]), float(seed), float((f[i + 1] - f[i]) / dx)))
    return out


def illinois(evaluate: Callable[[float], tuple[float | None, Any]], lo: float, hi: float, f_lo: float, f_hi: float,
             *, tol: float, steps: int) -> tuple[float, Any]:
    """The root in (lo, hi) of a residual of opposite signs ``f_lo`` and ``f_hi`` at the ends, by
    the Illinois variant of regula falsi. ``evaluate(x)`` returns (the residual at x, a result), or
    (None, why) where x cannot be evaluated. It stops at |residual| ≤ ``tol``, at a failed or
    non-finite evaluation, or after ``steps`` iterates, and returns the last iterate x with its
    result (its ``why`` when it failed; None when ``steps`` < 1)."""
    side, x, out = 0, lo, None
    for _ in range(steps):
        x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        f, out = evaluate(x)
        if f is None or not math.isfinite(f) or abs(f) <= tol:
            break
        if (f > 0) == (f_hi > 0):
            hi, f_hi = x, f
            if side == 1:
                f_lo /= 2
            side = 1
        else:
            lo, f_lo = x, f
            if side == -1:
                f_hi /= 2
            side = -1
    return x, out
