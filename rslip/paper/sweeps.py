"""The fixed-point sweeps behind figures 7, 9 and 11, and the robot gaits of section 7.

Each sweep is cut into cells of :mod:`rslip.gaits` run by :mod:`rslip.sweep` (all cores, or
Dask). SLIP landing angles are scanned in R-SLIP notation (β_SLIP = π/4 + β_R/2, section 4.2)
so that both templates share one landing-angle domain on figures 7 and 9.
"""
from __future__ import annotations

import math

import numpy as np

from rslip import collocation as co
from rslip import gaits, maps, sweep
from rslip.model import load
from rslip.paper.constants import FIG7_K, FIG7_V, FIG9_K, FIG9_V, FIG11_SPEEDS, RSLIP, SLIP, beta_slip_from_rslip
from rslip.params import Params
from rslip.robot import Robot


def dimensionless(model: str, k: float) -> Params:
    """The paper's dimensionless parameters of ``model`` at figure stiffness ``k``."""
    return Params.dimensionless(load(model), figure_k=k)


#: the landing-angle domain of figures 7 and 9, in the R-SLIP's notation (section 4.2)
BETA_DOMAIN = "β_R-SLIP 0–90° (β_SLIP = 45° + β_R-SLIP/2: 45–90°)"


def landing_angles(model: str, betas_rslip):
    """The landing angles a sweep scans for ``model``: R-SLIP notation mapped for the SLIP, rad."""
    return beta_slip_from_rslip(betas_rslip) if model == SLIP else np.asarray(betas_rslip)


#: fixed-point curves are computed in this many consecutive blocks of their landing angles, each
#: its own sweep chunk (so that the cores stay busy to the end; :func:`curves`)
CURVE_BLOCKS = 4


def curves(cells, *, blocks: int = CURVE_BLOCKS, workers=None, scheduler=None, progress=True,
           desc: str = "fixed points") -> list[dict]:
    """:func:`rslip.gaits.fixed_point_curve` of each cell ``(model, params, v, betas, alpha_step_deg)``,
    computed in ``blocks`` consecutive blocks of its β as sweep chunks and merged
    (:func:`rslip.gaits.merge_curves`: the same curves), so that the last chunks to finish are small."""
    parts = [(i, b) for i, c in enumerate(cells) for b in np.array_split(np.asarray(c[3]), min(blocks, len(c[3])))]
    chunks = [sweep.Chunk(j, gaits.fixed_point_curve, (*cells[i][:3], b, *cells[i][4:]))
              for j, (i, b) in enumerate(parts)]
    res = sweep.run(chunks, workers=workers, scheduler=scheduler, progress=progress, desc=desc)
    return [gaits.merge_curves([r for (i, _), r in zip(parts, res) if i == n]) for n in range(len(cells))]


def figure7_data(*, beta_step_deg: float = 1.0, alpha_step_deg: float = 1.0, workers=None, scheduler=None,
                 progress=True, settings=None):
    """Fixed points of both models for ṽ = 1, 2, 3 and k̃ = 5…30: (settings, one curve per setting)."""
    settings = settings or [(m, k, v) for m in (SLIP, RSLIP) for v in FIG7_V for k in FIG7_K]
    b_r = np.radians(np.arange(beta_step_deg, 90.0, beta_step_deg))
    cells = [(load(m), dimensionless(m, k), v, landing_angles(m, b_r), alpha_step_deg) for m, k, v in settings]
    return settings, curves(cells, workers=workers, scheduler=scheduler, progress=progress,
                            desc="figure 7 fixed points")


def figure9_data(*, step_deg: float = 2.0, workers=None, scheduler=None, progress=True, ks=FIG9_K, vs=FIG9_V):
    """Stable fixed-point counts over the (k̃, ṽ) grid for both models: {model: array (k, v)}.

    The landing angles are figure 7's domain for both models (R-SLIP notation, every
    ``step_deg`` over [0°, 90°]; the SLIP's mapped to β_SLIP ∈ [45°, 90°])."""
    grid = maps.grid_deg(step_deg)
    cells = [(m, k, v) for m in (RSLIP, SLIP) for k in ks for v in vs]
    chunks = [sweep.Chunk(i, gaits.stable_count, (load(m), dimensionless(m, k), v, step_deg,
                                                  np.degrees(landing_angles(m, np.radians(grid)))))
              for i, (m, k, v) in enumerate(cells)]
    res = sweep.run(chunks, workers=workers, scheduler=scheduler, progress=progress, desc="figure 9 counts")
    out = {m: np.zeros((len(ks), len(vs)), dtype=int) for m in (RSLIP, SLIP)}
    for (m, k, v), r in zip(cells, res):
        out[m][list(ks).index(k), list(vs).index(v)] = int(r["stable"][0])
    return out


def figure11_data(robot: Robot, *, speeds=FIG11_SPEEDS, beta_step_deg: float = 1.0, workers=None, scheduler=None,
                  progress=True):
    """Fixed points of the robot's R-SLIP (SI) at each touchdown speed (m/s)."""
    model = load(RSLIP)
    params = Params.from_robot(model, robot)
    betas = np.radians(np.arange(beta_step_deg, 90.0, beta_step_deg))
    return list(speeds), curves([(model, params, s, betas, 1.0) for s in speeds], workers=workers,
                                scheduler=scheduler, progress=progress, desc="figure 11 fixed points")


def robot_gait(robot: Robot, speed: float, alpha_deg: float, *, model: str = RSLIP) -> list[co.Solution]:
    """Fixed points of the robot's template at ``speed`` (m/s) and touchdown angle α (deg): the
    landing angles β that make the gait periodic, with times in seconds."""
    m = load(model)
    return co.fixed_points(m, Params.from_robot(m, robot), speed, alpha=math.radians(alpha_deg))
