"""Commands over grids of touchdown states: ``steps-to-fall`` and ``return-map``."""
from __future__ import annotations

import time

from rslip.cli import legged as legged_cli
from rslip.cli.common import (
    CliError,
    add_json,
    add_model_args,
    angle,
    bounded,
    count,
    emit,
    output_path,
    params_summary,
    resolve,
)

MAX_WORKERS = 256
#: cells × stride cap of one steps-to-fall run
MAX_WORK = 2 * 10**9


def add_sweep_opts(p) -> None:
    g = p.add_argument_group("execution")
    g.add_argument("--workers", type=count(MAX_WORKERS), default=None,
                   help="local workers (default: every core)")
    g.add_argument("--scheduler", metavar="ADDRESS", default=None,
                   help="run on a dask.distributed cluster at ADDRESS (e.g. tcp://host:8786) instead")
    g.add_argument("--no-progress", action="store_true", help="no progress bar")


def check_scheduler(args) -> None:
    """``--scheduler`` must be a dask.distributed address (``tcp://host:port``, ``tls://…``)."""
    addr = getattr(args, "scheduler", None)
    if addr is not None and ("://" not in addr or not addr.split("://", 1)[1]):
        raise CliError(f"--scheduler: expected an address such as tcp://host:8786, got {addr!r}")


def refuse_legged_options(args) -> None:
    """A one-leg model's grid takes none of the legged models' options."""
    for flag, dest in (("--energy", "energy"), ("--section", "section"), ("--grid", "grid"), ("--state", "state"),
                       ("--full-stride", "full_stride")):
        if getattr(args, dest, None):
            raise CliError(f"{flag}: only for a legged model ({', '.join(legged_cli.available())}); "
                           f"model {args.model} spans the (alpha, beta) grid")
    if getattr(args, "beta", None) is not None and args.command == "steps-to-fall":
        raise CliError(f"--beta: model {args.model}'s steps-to-fall spans the (alpha, beta) grid itself "
                       "(--beta is for a legged model)")


def run_sweep(args, fn, *a, **kw):
    """``fn(*a, **kw)``, with a cluster that cannot be reached named as ``--scheduler``."""
    try:
        return fn(*a, **kw)
    except (OSError, TimeoutError) as e:
        if getattr(args, "scheduler", None) is None:
            raise
        raise CliError(f"--scheduler: {args.scheduler}: {e}") from None


def cmd_steps_to_fall(args):
    from rslip import maps
    if legged_cli.is_legged(args):  # a grid over section states and settings
        return legged_cli.cmd_steps_to_fall(args)
    refuse_legged_options(args)
    if args.resume and not args.out:
        raise CliError("--resume needs --out (the part files live beside it)")
    out = output_path(args.out, "--out", suffixes=(".nc",)) if args.out else None
    plot = output_path(args.plot, "--plot", suffixes=(".png", ".pdf", ".svg")) if args.plot else None
    try:
        grid = maps.grid_deg(args.step)
    except ValueError as e:
        raise CliError(f"--step: {e}") from None
    if grid.size**2 * args.strides > MAX_WORK:
        raise CliError(f"--step/--strides: {grid.size ** 2} cells × {args.strides} strides exceeds the cap of "
                       f"{MAX_WORK:.0e} strides")
    check_scheduler(args)
    s = resolve(args)
    t0 = time.perf_counter()
    try:
        ds = run_sweep(args, maps.steps_to_fall, s, alpha_deg=grid, beta_deg=grid, cap=args.strides, out=out,
                       resume=args.resume, workers=args.workers, scheduler=args.scheduler,
                       progress=not args.no_progress, chunk=args.chunk or maps.CHUNK)
    except ValueError as e:
        msg = str(e)
        raise CliError(msg if msg.startswith("--") else f"--out: {msg}") from None
    elapsed = time.perf_counter() - t0
    written = []
    if out is not None:
        maps.save(ds, out)
        written.append(str(out))
    if plot is not None:
        from rslip.plots import steps_figure
        steps_figure(ds).savefig(plot, dpi=150)
        written.append(str(plot))
    steps = ds.steps.values
    d = {"model": s.model.name, "alpha_deg": grid.tolist(), "beta_deg": grid.tolist(), "steps": steps.tolist(),
         "strides": args.strides, "strides_simulated": ds.attrs["strides_simulated"], "elapsed_s": elapsed,
         "cells_at_cap": int((steps >= args.strides).sum()), "files": written, "params": params_summary(s),
         "units": {"alpha": "deg", "beta": "deg", "steps": "strides", "elapsed": "s"}}
    emit(args, d, f"{steps.size} cells, {d['cells_at_cap']} reach {args.strides} strides; "
                  f"{d['strides_simulated']} stances in {elapsed:.1f} s" + (f"; wrote {', '.join(written)}" if written
                                                                            else ""))


def cmd_return_map(args):
    import numpy as np

    from rslip import maps
    if legged_cli.is_legged(args):  # the section map on a grid of its coordinates
        return legged_cli.cmd_return_map(args)
    refuse_legged_options(args)
    if args.beta is None:
        raise CliError("--beta: give the landing angles, degrees")
    plot = output_path(args.plot, "--plot", suffixes=(".png", ".pdf", ".svg")) if args.plot else None
    try:
        alphas = maps.grid_deg(args.step)
    except ValueError as e:
        raise CliError(f"--step: {e}") from None
    if len(args.beta) > 1000:
        raise CliError(f"--beta: at most 1000 landing angles, got {len(args.beta)}")
    check_scheduler(args)
    s = resolve(args)
    ds = run_sweep(args, maps.return_map, s, beta_deg=args.beta, alpha_deg=alphas, workers=args.workers,
                   scheduler=args.scheduler, progress=not args.no_progress)
    cands = maps.candidates(ds)
    per_beta = []
    lines = []
    for j, b in enumerate(ds.beta.values):
        mine = [c for c in cands if c.beta_deg == b]
        row = {"beta_deg": float(b), "alpha_deg": alphas.tolist(), "alpha_next_deg": ds.alpha_next.values[j].tolist()}
        if "v_next" in ds:
            # a non-conservative stance changes the speed: α' = α at the given v is no gait unless v' = v too
            # (the gaits are those of `rslip fixed-points`), so its crossings carry v' and no stability
            vn = ds.v_next.values[j]
            ok = np.isfinite(vn)
            row["v_next"] = vn.tolist()
            row["crossings_at_this_speed"] = [
                {"alpha_deg": c.alpha_deg, "slope": c.slope,
                 "v_next": float(np.interp(c.alpha_deg, alphas[ok], vn[ok])) if ok.any() else None} for c in mine]
            text = ", ".join(f"α' = α at α ≈ {d['alpha_deg']:.2f}° with v' = {d['v_next']:.4g}"
                             for d in row["crossings_at_this_speed"])
            text = (text + " (a gait needs v' = v too: rslip fixed-points)") if text else "no crossing"
        else:
            row["fixed_points"] = [{"alpha_deg": c.alpha_deg, "slope": c.slope, "stable": c.stable} for c in mine]
            text = ", ".join(f"α* ≈ {c.alpha_deg:.2f}° slope {c.slope:+.3f} ({'stable' if c.stable else 'unstable'})"
                             for c in mine) or "no crossing"
        per_beta.append(row)
        lines.append(f"beta {b:g}°: {text}")
    if plot is not None:
        from rslip.plots import return_map_panels
        return_map_panels([ds]).savefig(plot, dpi=150)
    units = {**s.units(), **({"v_next": s.units()["speed"]} if "v_next" in ds else {})}
    emit(args, {"model": s.model.name, "betas": per_beta, "units": units, "params": params_summary(s)},
         "\n".join(lines))


def register(sub) -> None:
    desc = "steps-to-fall over the (α, β) grid, 0°..90° (figure 5)"
    p = sub.add_parser("steps-to-fall", help=desc, description=desc)
    add_model_args(p)
    p.add_argument("--step", type=bounded(0.0, 90.0, unit="degrees"), default=1.0,
                   help="grid step in degrees, dividing 90 (default 1; the finest is 0.05)")
    p.add_argument("--cap", "--strides", dest="strides", type=count(1000), default=24, metavar="N",
                   help="stride cap: the most strides counted per cell (default 24, at most 1000; --strides is its "
                        "old name)")
    p.add_argument("--out", metavar="FILE.nc", help="write the labelled result (NetCDF); part files go beside it")
    p.add_argument("--resume", action="store_true", help="continue an interrupted run with the same --out")
    p.add_argument("--plot", metavar="FILE.png", help="draw the panel")
    p.add_argument("--chunk", type=count(10**6), default=None,
                   help="cells per work unit (default 2048; a legged model: 256 on the batched engine, 8 on the "
                        "accurate stride)")
    legged_cli.add_grid_args(p, beta=True)
    add_sweep_opts(p)
    add_json(p)
    p.set_defaults(fn=cmd_steps_to_fall)
    desc = ("return maps α_{i+1}(α_i) for landing angles β, with the crossings of the identity line (figure 6); for a "
            "non-conservative model also the next speed v_{i+1} (v_next), and its crossings α' = α at the given speed "
            "with their v' (crossings_at_this_speed: no gaits unless v' = v, see fixed-points)")
    p = sub.add_parser("return-map", help=desc, description=desc)
    add_model_args(p)
    p.add_argument("--beta", type=angle, nargs="+", metavar="DEG",
                   help="landing angles, degrees (required; a legged model: its angle of attack, several: a beta axis)")
    p.add_argument("--step", type=bounded(0.0, 90.0, unit="degrees"), default=0.5,
                   help="α step in degrees, dividing 90 (default 0.5)")
    p.add_argument("--plot", metavar="FILE.png", help="draw the curves")
    legged_cli.add_grid_args(p, beta=False)
    add_sweep_opts(p)
    add_json(p)
    p.set_defaults(fn=cmd_return_map)
