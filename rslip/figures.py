"""The paper's figures from our computations: settings, data and files.

Each ``figureN`` computes its data (through :mod:`rslip.maps` and the sweep executor), draws
it (:mod:`rslip.plots`) and saves PNG and PDF into a folder, returning the data, the file paths
and the wall time. ``rslip figure N`` and ``rslip reproduce`` call these.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

from rslip import maps, plots
from rslip.params import params_for

#: figure 5: rows SLIP k̃ = 10, 20, 30 then R-SLIP k̃10% = 10, 20, 30; columns ṽ = 1, 1.5, 2, 2.5
FIG5_K, FIG5_V = (10.0, 20.0, 30.0), (1.0, 1.5, 2.0, 2.5)
#: figure 6: rows SLIP then R-SLIP; columns (k, ṽ) = (10, 1), (10, 2), (20, 1), (20, 2); β = 5°…85°
FIG6_PANELS = ((10.0, 1.0), (10.0, 2.0), (20.0, 1.0), (20.0, 2.0))
FIG6_BETAS = tuple(range(5, 90, 5))


@dataclass
class FigureResult:
    data: list
    files: list[str] = field(default_factory=list)
    seconds: float = 0.0
    settings: list = field(default_factory=list)


def figure5_settings() -> list[maps.Setting]:
    return [maps.Setting(m, params_for(m, k), v) for m in ("slip", "rslip") for k in FIG5_K for v in FIG5_V]


def figure5(out: Path, *, step: float = 1.0, cap: int = 24, workers=None, scheduler=None,
            progress: bool = True) -> FigureResult:
    """Figure 5: 24 steps-to-fall panels over α, β ∈ [0°, 90°] at ``step`` degrees."""
    t0 = time.perf_counter()
    settings = figure5_settings()
    grid = maps.grid_deg(step)
    data = maps.steps_to_fall_many(settings, alpha_deg=grid, beta_deg=grid, cap=cap, workers=workers,
                                   scheduler=scheduler, progress=progress)
    seconds = time.perf_counter() - t0
    out.mkdir(parents=True, exist_ok=True)
    files = plots.save(plots.figure5(data, cap=cap), out / "figure5")
    return FigureResult(data, files, seconds, settings)


def figure6_settings() -> list[maps.Setting]:
    return [maps.Setting(m, params_for(m, k), v) for m in ("slip", "rslip") for k, v in FIG6_PANELS]


def figure6(out: Path, *, step: float = 0.5, workers=None, scheduler=None, progress: bool = True) -> FigureResult:
    """Figure 6: return maps of both models, β = 5°…85° in 5° steps, α at ``step`` degrees."""
    t0 = time.perf_counter()
    settings = figure6_settings()
    alphas = maps.grid_deg(step)
    data = [maps.return_map(s.model, s.params, s.v, beta_deg=FIG6_BETAS, alpha_deg=alphas, workers=workers,
                            scheduler=scheduler, progress=progress) for s in settings]
    seconds = time.perf_counter() - t0
    out.mkdir(parents=True, exist_ok=True)
    files = plots.save(plots.figure6(data), out / "figure6")
    return FigureResult(data, files, seconds, settings)


FIGURES = {"5": figure5, "6": figure6}
