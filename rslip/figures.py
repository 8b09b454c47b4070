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


def figure7(out: Path, *, step: float = 1.0, workers=None, scheduler=None, progress: bool = True) -> FigureResult:
    """Figure 7: fixed points of both models, ṽ = 1, 2, 3, k̃ = 5…30, β every ``step`` degrees."""
    from rslip import gaits
    from rslip.params import beta_rslip_from_slip
    t0 = time.perf_counter()
    settings, res = gaits.figure7_data(beta_step_deg=step, workers=workers, scheduler=scheduler, progress=progress)
    seconds = time.perf_counter() - t0
    out.mkdir(parents=True, exist_ok=True)
    fig = plots.figure7(settings, res, speeds=gaits.FIG7_V, stiffnesses=gaits.FIG7_K,
                        beta_slip_to_rslip=beta_rslip_from_slip, domain=gaits.BETA_DOMAIN)
    return FigureResult(res, plots.save(fig, out / "figure7"), seconds, settings)


def figure9(out: Path, *, step: float = 2.0, workers=None, scheduler=None, progress: bool = True) -> FigureResult:
    """Figure 9: stable fixed points over the (k̃, ṽ) grid at ``step``-degree precision (paper: 2°),
    landing angles on figure 7's domain (:data:`rslip.gaits.BETA_DOMAIN`)."""
    from rslip import gaits
    t0 = time.perf_counter()
    counts = gaits.figure9_data(step_deg=step, workers=workers, scheduler=scheduler, progress=progress)
    seconds = time.perf_counter() - t0
    out.mkdir(parents=True, exist_ok=True)
    fig = plots.figure9(counts, ks=gaits.FIG9_K, vs=gaits.FIG9_V, domain=gaits.BETA_DOMAIN, step_deg=step)
    return FigureResult([counts], plots.save(fig, out / "figure9"), seconds, [gaits.FIG9_K, gaits.FIG9_V])


def figure11(out: Path, *, step: float = 1.0, workers=None, scheduler=None, progress: bool = True) -> FigureResult:
    """Figure 11: fixed points of the table-3 robot's R-SLIP at 1–2 m/s in 0.25 m/s steps."""
    from rslip import gaits
    from rslip.params import robot
    t0 = time.perf_counter()
    speeds, res = gaits.figure11_data(robot("rhex2014"), beta_step_deg=step, workers=workers, scheduler=scheduler,
                                      progress=progress)
    seconds = time.perf_counter() - t0
    out.mkdir(parents=True, exist_ok=True)
    return FigureResult(res, plots.save(plots.figure11(speeds, res), out / "figure11"), seconds, speeds)


def _from_section(section):
    def make(out: Path, *, quick: bool = False, **_ignored) -> FigureResult:
        t0 = time.perf_counter()
        out.mkdir(parents=True, exist_ok=True)
        sec = section(out, quick)
        return FigureResult([sec], [f for f in sec.figures if Path(f).stem.startswith("figure")],
                            time.perf_counter() - t0)
    make.__doc__ = section.__doc__
    return make


def figure12(out: Path, **kw) -> FigureResult:
    """Figure 12: the five section-7 gaits on the simulated hexapod (MuJoCo) against the model."""
    from rslip.anchor_figures import section7_gaits
    return _from_section(section7_gaits)(out, **kw)


def figure13(out: Path, **kw) -> FigureResult:
    """Figure 13: stance leg-driving profiles of the R-SLIP and SLIP templates and a Buehler clock."""
    from rslip.anchor_figures import section7_figure13
    return _from_section(section7_figure13)(out, **kw)


def figure8(out: Path, *, step: float = 1.0, **_ignored) -> FigureResult:
    """Figure 8: the rolling-back stance of a stable R-SLIP gait at high touchdown and landing
    angles (:mod:`rslip.figure8`; β scanned every ``step`` degrees from 60° at ṽ = 3, k̃10% = 20).
    ``data`` holds the :class:`rslip.figure8.RollingBack` (None when no such gait is found)."""
    from rslip import figure8 as f8
    t0 = time.perf_counter()
    prm = params_for("rslip", f8.K10)
    rb = f8.rolling_back(prm, f8.V, beta_step_deg=step)
    out.mkdir(parents=True, exist_ok=True)
    files = [] if rb is None else plots.save(f8.figure(rb, prm), out / "figure8")
    return FigureResult([rb], files, time.perf_counter() - t0, [("rslip", f8.K10, f8.V)])


FIGURES = {"5": figure5, "6": figure6, "7": figure7, "8": figure8, "9": figure9, "11": figure11, "12": figure12,
           "13": figure13}
