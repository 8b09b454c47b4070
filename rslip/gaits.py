"""Fixed-point sweeps behind figures 7, 9 and 11, and the robot gaits of section 7.

Each sweep cell is a picklable chunk for :mod:`rslip.sweep` (all cores, or Dask). Fixed points
are seeded by the batched return-map scan and solved by collocation (:mod:`rslip.collocation`);
figure 9 counts stable crossings of the scan itself at the paper's 2° precision.
"""
from __future__ import annotations

import math

import numpy as np

from rslip import collocation as co
from rslip import maps, sweep
from rslip.engine import BatchEngine
from rslip.params import Params, Robot, beta_slip_from_rslip

FIG7_K = (5.0, 10.0, 15.0, 20.0, 25.0, 30.0)
FIG7_V = (1.0, 2.0, 3.0)
FIG9_K = tuple(np.arange(5.0, 30.01, 2.5))
FIG9_V = tuple(np.arange(1.0, 3.01, 0.25))
FIG11_SPEEDS = (1.0, 1.25, 1.5, 1.75, 2.0)
#: section 7's five running conditions: (speed m/s, α deg) and the paper's measured periods (s)
SECTION7 = ((1.0, 20.0, 0.223), (1.25, 20.0, 0.225), (1.25, 10.0, 0.183), (1.5, 10.0, 0.180), (1.75, 10.0, 0.174))


def fixed_point_curve(model: str, params: Params, v: float, betas, alpha_step_deg: float = 1.0) -> dict:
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
    resid = np.where(r.status == 0, r.alpha_next - A.ravel(), np.nan).reshape(A.shape)
    rows, counts, secs = [], {"seeds": 0, "collocation": 0, "shooting": 0, "failed": 0}, [0.0, 0.0]
    for j, beta in enumerate(betas):
        f = resid[j]
        for i in range(alphas.size - 1):
            if np.isfinite(f[i]) and np.isfinite(f[i + 1]) and f[i] * f[i + 1] < 0:
                seed = alphas[i] - f[i] * (alphas[i + 1] - alphas[i]) / (f[i + 1] - f[i])
                sol = co.solve_seed(model, params, v, float(alphas[i]), float(alphas[i + 1]), float(seed),
                                    beta=float(beta))
                counts["seeds"] += 1
                secs[0] += sol.seconds
                secs[1] += sol.refine_seconds
                if sol.success:
                    p = sol.point
                    shoot = p.method == "shooting"
                    counts["shooting" if shoot else "collocation"] += 1
                    n, deg = p.mesh if p.mesh else (0, 0)
                    rows.append((p.beta, p.alpha, p.slope, p.residual, p.stance_time, p.flight_time, n, deg,
                                 p.refinements, float(shoot)))
                else:
                    counts["failed"] += 1
    keys = ("beta", "alpha", "slope", "residual", "stance_time", "flight_time", "intervals", "degree", "refinements",
            "method")
    arr = np.array(rows, dtype=float).reshape(-1, len(keys))
    out = {k: arr[:, i] for i, k in enumerate(keys)}
    out.update({k: np.array([n]) for k, n in counts.items()})
    out["seconds"], out["refine_seconds"] = np.array([secs[0]]), np.array([secs[1]])
    return out


def stable_count(model: str, params: Params, v: float, step_deg: float = 2.0, betas=None) -> dict:
    """Number of stable fixed points on a (β, α) return-map scan at step_deg precision (figure 9).

    α runs over 0…90° every step_deg; β over ``betas`` (rad, shape (nb,); default the same grid
    as α). A crossing of the identity line between neighbouring α counts when the secant slope
    has magnitude below 1."""
    grid = maps.grid_deg(step_deg)
    betas = np.radians(grid) if betas is None else np.asarray(betas, dtype=float)
    B, A = np.meshgrid(betas, np.radians(grid), indexing="ij")
    r = BatchEngine(model, params).strides(v, A.ravel(), B.ravel())
    nxt = np.where(r.status == 0, r.alpha_next, np.nan).reshape(A.shape)
    f = nxt - A
    n = 0
    for j in range(betas.size):
        for i in range(grid.size - 1):
            if np.isfinite(f[j, i]) and np.isfinite(f[j, i + 1]) and (f[j, i] == 0 or f[j, i] * f[j, i + 1] < 0):
                slope = (nxt[j, i + 1] - nxt[j, i]) / (A[j, i + 1] - A[j, i])
                n += abs(slope) < 1
    return {"stable": np.array([n])}


#: the landing-angle domain of figures 7 and 9, in the R-SLIP's notation: β_R-SLIP in (0°, 90°),
#: i.e. β_SLIP = π/4 + β_R-SLIP/2 in (45°, 90°) for the SLIP (section 4.2)
BETA_DOMAIN = "β_R-SLIP 0–90° (β_SLIP = 45° + β_R-SLIP/2: 45–90°)"


def landing_angles(model: str, betas_rslip) -> np.ndarray:
    """The landing angles (rad) a model is scanned at for R-SLIP-notation landing angles
    ``betas_rslip`` (rad): themselves for the R-SLIP, β_SLIP = π/4 + β_R-SLIP/2 for the SLIP."""
    b = np.asarray(betas_rslip, dtype=float)
    return beta_slip_from_rslip(b) if model == "slip" else b


def figure7_data(*, beta_step_deg: float = 1.0, alpha_step_deg: float = 1.0, workers=None, scheduler=None,
                 progress=True, settings=None):
    """Fixed points of both models for ṽ = 1, 2, 3 and k̃ = 5…30. SLIP landing angles are scanned
    in R-SLIP notation (β_SLIP = π/4 + β_RSLIP/2) so both share the figure's axis."""
    from rslip.params import params_for
    settings = settings or [(m, k, v) for m in ("slip", "rslip") for v in FIG7_V for k in FIG7_K]
    b_r = np.radians(np.arange(beta_step_deg, 90.0, beta_step_deg))
    chunks = []
    for i, (m, k, v) in enumerate(settings):
        betas = landing_angles(m, b_r)
        chunks.append(sweep.Chunk(i, fixed_point_curve, (m, params_for(m, k), v, betas, alpha_step_deg)))
    res = sweep.run(chunks, workers=workers, scheduler=scheduler, progress=progress, desc="figure 7 fixed points")
    return settings, res


def figure9_data(*, step_deg: float = 2.0, workers=None, scheduler=None, progress=True, ks=FIG9_K, vs=FIG9_V):
    """Stable fixed-point counts over the (k̃, ṽ) grid for both models: {model: array (k, v)}.

    Landing angles are scanned on figure 7's domain (:data:`BETA_DOMAIN`): β_R-SLIP = 0…90°
    every step_deg, mapped to β_SLIP = 45…90° for the SLIP."""
    from rslip.params import params_for
    cells = [(m, k, v) for m in ("rslip", "slip") for k in ks for v in vs]
    b_r = np.radians(maps.grid_deg(step_deg))
    chunks = [sweep.Chunk(i, stable_count, (m, params_for(m, k), v, step_deg, landing_angles(m, b_r)))
              for i, (m, k, v) in enumerate(cells)]
    res = sweep.run(chunks, workers=workers, scheduler=scheduler, progress=progress, desc="figure 9 counts")
    out = {m: np.zeros((len(ks), len(vs)), dtype=int) for m in ("rslip", "slip")}
    for (m, k, v), r in zip(cells, res):
        out[m][list(ks).index(k), list(vs).index(v)] = int(r["stable"][0])
    return out


def figure11_data(robot: Robot, *, speeds=FIG11_SPEEDS, beta_step_deg: float = 1.0, workers=None, scheduler=None,
                  progress=True):
    """Fixed points of the robot's R-SLIP (SI) at each touchdown speed (m/s)."""
    betas = np.radians(np.arange(beta_step_deg, 90.0, beta_step_deg))
    chunks = [sweep.Chunk(i, fixed_point_curve, ("rslip", robot.rslip(), s, betas, 1.0)) for i, s in enumerate(speeds)]
    return list(speeds), sweep.run(chunks, workers=workers, scheduler=scheduler, progress=progress,
                                   desc="figure 11 fixed points")


def robot_gait(robot: Robot, speed: float, alpha_deg: float, *, model: str = "rslip") -> list[co.Solution]:
    """Fixed points of the robot's template at ``speed`` (m/s) and touchdown angle α (deg): the
    landing angles β that make the gait periodic, with times in seconds."""
    return [s for s in co.fixed_points(model, robot.params(model), speed, alpha=math.radians(alpha_deg))]
