"""Fixed-point sweeps: every periodic gait along a range of landing angles, and stable counts.

Each function is one picklable cell for :mod:`rslip.sweep` (all cores, or Dask). Fixed points
are seeded by the batched return-map scan (:mod:`rslip.crossings`) and solved by collocation
(:mod:`rslip.collocation`); :func:`stable_count` counts stable crossings of the scan itself.
Angles in rad unless the name says deg.
"""
from __future__ import annotations

import numpy as np

from rslip import collocation as co
from rslip import maps
from rslip.crossings import crossings
from rslip.engine import BatchEngine
from rslip.model import Model
from rslip.params import Params
from rslip.status import Status


def fixed_point_curve(model: Model, params: Params, v: float, betas, alpha_step_deg: float = 1.0) -> dict:
    """Fixed points (α given β) for every β of ``betas`` (rad), one per bracket of a batched
    return-map scan over α at ``alpha_step_deg``.

    Each seed is solved by collocation with mesh refinement, and by shooting on the same bracket
    when collocation fails (:func:`rslip.collocation.solve_seed`). Returns arrays (one entry per
    fixed point) beta, alpha (rad), slope, residual (rad), stance_time, flight_time, intervals,
    degree, refinements, method (0 collocation, 1 shooting fallback); and one-element arrays
    seeds, collocation, shooting, failed (counts), seconds (solver wall time, s),
    refine_seconds (the part spent refining meshes, s).
    """
    alphas = np.radians(np.arange(alpha_step_deg / 2, 90.0, alpha_step_deg))
    eng = BatchEngine(model, params)
    B, A = np.meshgrid(betas, alphas, indexing="ij")
    r = eng.strides(v, A.ravel(), B.ravel())
    resid = np.where(r.status == Status.OK, r.alpha_next - A.ravel(), np.nan).reshape(A.shape)
    rows, counts, secs = [], {"seeds": 0, "collocation": 0, "shooting": 0, "failed": 0}, [0.0, 0.0]
    for j, beta in enumerate(betas):
        for c in crossings(alphas, resid[j] + alphas, resid[j]):
            sol = co.solve_seed(model, params, v, c.lo, c.hi, c.seed, beta=float(beta))
            counts["seeds"] += 1
            secs[0] += sol.seconds
            secs[1] += sol.refine_seconds
            if not sol.success:
                counts["failed"] += 1
                continue
            p = sol.point
            assert p is not None  # a successful solution has its point
            shoot = p.method == "shooting"
            counts["shooting" if shoot else "collocation"] += 1
            n, deg = p.mesh if p.mesh else (0, 0)
            rows.append((p.beta, p.alpha, p.slope, p.residual, p.stance_time, p.flight_time, n, deg,
                         p.refinements, float(shoot)))
    arr = np.array(rows, dtype=float).reshape(-1, len(CURVE_KEYS))
    out = {k: arr[:, i] for i, k in enumerate(CURVE_KEYS)}
    out.update({k: np.array([n]) for k, n in counts.items()})
    out["seconds"], out["refine_seconds"] = np.array([secs[0]]), np.array([secs[1]])
    return out


#: the keys of :func:`fixed_point_curve`'s result with one entry per fixed point (the others are
#: one-element counts and times)
CURVE_KEYS = ("beta", "alpha", "slope", "residual", "stance_time", "flight_time", "intervals", "degree", "refinements",
              "method")


def merge_curves(parts: list[dict]) -> dict:
    """The :func:`fixed_point_curve` results of consecutive blocks of one β range as one result:
    the fixed points concatenated in the blocks' order, the counts and the times summed. Each β
    is solved on its own, so the merge equals the curve computed over the whole range at once
    (apart from its times)."""
    out = {k: np.concatenate([p[k] for p in parts]) for k in CURVE_KEYS}
    out.update({k: np.array([sum(p[k][0] for p in parts)]) for k in parts[0] if k not in CURVE_KEYS})
    return out


def stable_count(model: Model, params: Params, v: float, step_deg: float = 2.0, betas_deg=None) -> dict:
    """Number of stable fixed points on a return-map scan (figure 9): α every ``step_deg`` over
    [0°, 90°], β over ``betas_deg`` (default the same grid), degrees."""
    grid = maps.grid_deg(step_deg)
    bgrid = grid if betas_deg is None else np.asarray(betas_deg, dtype=float)
    B, A = np.meshgrid(np.radians(bgrid), np.radians(grid), indexing="ij")
    r = BatchEngine(model, params).strides(v, A.ravel(), B.ravel())
    nxt = np.where(r.status == Status.OK, r.alpha_next, np.nan).reshape(A.shape)
    n = sum(c.stable for j in range(bgrid.size) for c in crossings(A[j], nxt[j]))
    return {"stable": np.array([n])}
