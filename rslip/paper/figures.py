"""The paper's figures from our computations: settings, data and files.

Each ``figureN(out, **options)`` computes its data (through :mod:`rslip.maps` and the sweep
executor), draws it and saves PNG and PDF into the folder ``out``, returning the data, the
file paths and the wall time. ``rslip figure N`` and ``rslip reproduce`` call these.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

from rslip import maps, plots
from rslip.paper import anchor, sweeps
from rslip.paper import figure8 as f8
from rslip.paper import plots as paper_plots
from rslip.paper.constants import (
    FIG5_K,
    FIG5_V,
    FIG6_BETAS,
    FIG6_PANELS,
    FIG7_K,
    FIG7_V,
    FIG9_K,
    FIG9_V,
    ROBOT,
    RSLIP,
    SLIP,
    beta_rslip_from_slip,
)
from rslip.params import Setting
from rslip.robot import robot


@dataclass
class FigureResult:
    """A drawn figure: its data, the files written, the wall time (s) and the settings."""

    data: list
    files: list[str] = field(default_factory=list)
    seconds: float = 0.0
    settings: list = field(default_factory=list)


def figure5_settings() -> list[Setting]:
    return [Setting(sweeps.dimensionless(m, k), v) for m in (SLIP, RSLIP) for k in FIG5_K for v in FIG5_V]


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
    files = plots.save(plots.steps_panels(data, cap=cap), out / "figure5")
    return FigureResult(data, files, seconds, settings)


def figure6_settings() -> list[Setting]:
    return [Setting(sweeps.dimensionless(m, k), v) for m in (SLIP, RSLIP) for k, v in FIG6_PANELS]


def figure6(out: Path, *, step: float = 0.5, workers=None, scheduler=None, progress: bool = True) -> FigureResult:
    """Figure 6: return maps of both models, β = 5°…85° in 5° steps, α at ``step`` degrees."""
    t0 = time.perf_counter()
    settings = figure6_settings()
    alphas = maps.grid_deg(step)
    data = [maps.return_map(s, beta_deg=FIG6_BETAS, alpha_deg=alphas, workers=workers, scheduler=scheduler,
                            progress=progress) for s in settings]
    seconds = time.perf_counter() - t0
    out.mkdir(parents=True, exist_ok=True)
    files = plots.save(plots.return_map_panels(data, rows=2), out / "figure6")
    return FigureResult(data, files, seconds, settings)


def figure7(out: Path, *, step: float = 1.0, workers=None, scheduler=None, progress: bool = True) -> FigureResult:
    """Figure 7: fixed points of both models, ṽ = 1, 2, 3, k̃ = 5…30, β every ``step`` degrees."""
    t0 = time.perf_counter()
    settings, res = sweeps.figure7_data(beta_step_deg=step, workers=workers, scheduler=scheduler, progress=progress)
    seconds = time.perf_counter() - t0
    out.mkdir(parents=True, exist_ok=True)
    fig = paper_plots.figure7(settings, res, speeds=FIG7_V, stiffnesses=FIG7_K,
                              beta_slip_to_rslip=beta_rslip_from_slip, domain=sweeps.BETA_DOMAIN)
    return FigureResult(res, plots.save(fig, out / "figure7"), seconds, settings)


def figure8(out: Path, *, step: float = 1.0, **_sweep) -> FigureResult:
    """Figure 8: the rolling-back stance of a stable R-SLIP gait at high touchdown and landing
    angles (:mod:`rslip.paper.figure8`; β scanned every ``step`` degrees from 60° at ṽ = 3,
    k̃10% = 20). ``data`` holds the :class:`rslip.paper.figure8.RollingBack` (None when no such
    gait is found)."""
    t0 = time.perf_counter()
    prm = sweeps.dimensionless(RSLIP, f8.K10)
    rb = f8.rolling_back(prm, f8.V, beta_step_deg=step)
    out.mkdir(parents=True, exist_ok=True)
    files = [] if rb is None else plots.save(f8.figure(rb, prm), out / "figure8")
    return FigureResult([rb], files, time.perf_counter() - t0, [(RSLIP, f8.K10, f8.V)])


def figure9(out: Path, *, step: float = 2.0, workers=None, scheduler=None, progress: bool = True) -> FigureResult:
    """Figure 9: stable fixed points over the (k̃, ṽ) grid at ``step``-degree precision (paper: 2°),
    landing angles on figure 7's domain (:data:`rslip.paper.sweeps.BETA_DOMAIN`)."""
    t0 = time.perf_counter()
    counts = sweeps.figure9_data(step_deg=step, workers=workers, scheduler=scheduler, progress=progress)
    seconds = time.perf_counter() - t0
    out.mkdir(parents=True, exist_ok=True)
    fig = paper_plots.figure9(counts, ks=FIG9_K, vs=FIG9_V, step_deg=step, domain=sweeps.BETA_DOMAIN)
    return FigureResult([counts], plots.save(fig, out / "figure9"), seconds, [FIG9_K, FIG9_V])


def figure11(out: Path, *, step: float = 1.0, workers=None, scheduler=None, progress: bool = True) -> FigureResult:
    """Figure 11: fixed points of the table-3 robot's R-SLIP at 1–2 m/s in 0.25 m/s steps."""
    t0 = time.perf_counter()
    speeds, res = sweeps.figure11_data(robot(ROBOT), beta_step_deg=step, workers=workers, scheduler=scheduler,
                                       progress=progress)
    seconds = time.perf_counter() - t0
    out.mkdir(parents=True, exist_ok=True)
    return FigureResult(res, plots.save(paper_plots.figure11(speeds, res), out / "figure11"), seconds, speeds)


def figure12(out: Path, *, quick: bool = False, **_sweep) -> FigureResult:
    """Figure 12: the five section-7 gaits on the simulated hexapod (MuJoCo) against the model."""
    t0 = time.perf_counter()
    files = anchor.figure12(out, quick=quick)
    return FigureResult([], files, time.perf_counter() - t0)


def figure13(out: Path, *, quick: bool = False, **_sweep) -> FigureResult:
    """Figure 13: stance leg-driving profiles of the R-SLIP and SLIP templates and a Buehler clock."""
    t0 = time.perf_counter()
    files = anchor.figure13(out, quick=quick)
    return FigureResult([], files, time.perf_counter() - t0)


#: figure number → function; a figure without a grid takes no --step
FIGURES = {"5": figure5, "6": figure6, "7": figure7, "8": figure8, "9": figure9, "11": figure11, "12": figure12,
           "13": figure13}
