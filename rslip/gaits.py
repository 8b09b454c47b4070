"""Fixed-point sweeps: every periodic gait along a range of landing angles, and stable counts.

Each function is one picklable cell for :mod:`rslip.sweep` (all cores, or Dask). Fixed points
are seeded by the batched return-map scan (:mod:`rslip.crossings`) and solved by collocation
(:mod:`rslip.collocation`); :func:`stable_count` counts stable crossings of the scan itself.
Angles in rad unless the name says deg.
"""
from __future__ import annotations

import math

import numpy as np

from rslip import collocation as co
from rslip import maps
from rslip.crossings import crossings
from rslip.engine import BatchEngine
from rslip.model import Model
from rslip.params import Params


def fixed_point_curve(model: Model, params: Params, v: float, betas, alpha_step_deg: float = 1.0) -> dict:
    """Fixed points (α given β) for every β of ``betas`` (rad): arrays beta, alpha, slope, residual,
    stance_time, flight_time (one entry per fixed point found), and the number of failed solves."""
    alphas = np.radians(np.arange(alpha_step_deg / 2, 90.0, alpha_step_deg))
    eng = BatchEngine(model, params)
    B, A = np.meshgrid(betas, alphas, indexing="ij")
    r = eng.strides(v, A.ravel(), B.ravel())
    resid = np.where(r.status == 0, r.alpha_next - A.ravel(), np.nan).reshape(A.shape)
    rows, failed = [], 0
    for j, beta in enumerate(betas):
        for c in crossings(alphas, resid[j] + alphas, resid[j]):
            sol = co.solve(model, params, v, beta=float(beta), guess_alpha=c.seed)
            if sol.success:
                p = sol.point
                rows.append((p.beta, p.alpha, p.slope, p.residual, p.stance_time, p.flight_time))
            else:
                failed += 1
    arr = np.array(rows, dtype=float).reshape(-1, 6)
    keys = ("beta", "alpha", "slope", "residual", "stance_time", "flight_time")
    out = {k: arr[:, i] for i, k in enumerate(keys)}
    out["failed"] = np.array([failed])
    return out


def stable_count(model: Model, params: Params, v: float, step_deg: float = 2.0, betas_deg=None) -> dict:
    """Number of stable fixed points on a return-map scan (figure 9): α every ``step_deg`` over
    [0°, 90°], β over ``betas_deg`` (default the same grid), degrees."""
    grid = maps.grid_deg(step_deg)
    bgrid = grid if betas_deg is None else np.asarray(betas_deg, dtype=float)
    B, A = np.meshgrid(np.radians(bgrid), np.radians(grid), indexing="ij")
    r = BatchEngine(model, params).strides(v, A.ravel(), B.ravel())
    nxt = np.where(r.status == 0, r.alpha_next, np.nan).reshape(A.shape)
    n = sum(c.stable for j in range(bgrid.size) for c in crossings(A[j], nxt[j]))
    return {"stable": np.array([n])}
