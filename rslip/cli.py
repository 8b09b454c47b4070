"""The ``rslip`` command line. Angles are in degrees here (radians in the library).

Every command that reports numbers takes ``--json``. Dimensionless runs (``--k``, ``--v``) use
m = g = l0 = 1 and report times in units of sqrt(l0/g); robot runs (``--robot NAME --speed V``)
use SI and report seconds.
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rslip import __version__
from rslip import params as P
from rslip.model import available


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (no usage dump) and exit status 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


def _finite(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"must be finite, got {text!r}")
    return v


def _positive(text: str) -> float:
    v = _finite(text)
    if v <= 0:
        raise argparse.ArgumentTypeError(f"must be positive, got {text!r}")
    return v


def _angle(text: str) -> float:
    v = _finite(text)
    if not 0 <= v <= 90:
        raise argparse.ArgumentTypeError(f"must lie in [0, 90] degrees, got {text!r}")
    return v


def _count(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {text!r}")
    return v


def _jsonable(obj):
    if isinstance(obj, dict):
        return {k: _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, (np.floating, float)):
        return None if not math.isfinite(obj) else float(obj)
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.ndarray):
        return _jsonable(obj.tolist())
    return obj


def emit(args, data: dict, text: str) -> None:
    """Print ``data`` as JSON with ``--json``, else the human-readable ``text``."""
    if getattr(args, "json", False):
        print(json.dumps(_jsonable(data), indent=2))
    else:
        print(text)


# --- settings: model, parameters, speed -------------------------------------------------

@dataclass(frozen=True)
class Setting:
    """A resolved model setting: parameters, touchdown speed and the units of results."""

    model: str
    params: P.Params
    v: float
    si: bool

    @property
    def time_unit(self) -> str:
        return "s" if self.si else "sqrt(l0/g)"

    @property
    def length_unit(self) -> str:
        return "m" if self.si else "l0"

    def units(self) -> dict:
        return {"time": self.time_unit, "length": self.length_unit,
                "speed": "m/s" if self.si else "sqrt(g l0)", "angle": "deg"}


def add_setting_args(ap, *, speed: bool = True) -> None:
    g = ap.add_argument_group("model and parameters")
    g.add_argument("--model", default="rslip", help=f"model: {', '.join(available())} (default rslip)")
    g.add_argument("--k", type=_positive, metavar="K",
                   help="dimensionless stiffness as on the paper's figure axes: k̃10%% = k10%% l0/(m g) "
                        "for the R-SLIP (eq. 18-20), k̃ = k l0/(m g) for the SLIP")
    g.add_argument("--kt-tilde", type=_positive, metavar="KT",
                   help="R-SLIP torsion stiffness k̃_t = k_t/(m g l0) instead of --k")
    g.add_argument("--l-over-r", type=_positive, metavar="X", default=None,
                   help=f"R-SLIP bar length over rim radius l/r, below 2 (default {P.DEFAULT_L_OVER_R:.4f}, the robot's)")
    g.add_argument("--robot", metavar="NAME",
                   help=f"use a robot preset in SI units instead of --k/--v: {', '.join(P.ROBOTS)}")
    if speed:
        g.add_argument("--v", type=_positive, metavar="V", help="dimensionless touchdown speed ṽ = v/sqrt(g l0)")
        g.add_argument("--speed", type=_positive, metavar="M_PER_S", help="touchdown speed in m/s (with --robot)")


def resolve(args, *, need_speed: bool = True) -> Setting:
    """Turn the setting arguments into parameters; ValueError naming the bad argument."""
    if args.model not in available():
        raise ValueError(f"--model: unknown model {args.model!r}; available: {', '.join(available())}")
    if args.robot is not None:
        for flag, val in (("--k", args.k), ("--kt-tilde", args.kt_tilde), ("--l-over-r", args.l_over_r),
                          ("--v", getattr(args, "v", None))):
            if val is not None:
                raise ValueError(f"{flag} cannot be combined with --robot (the robot fixes it; use --speed)")
        try:
            rob = P.robot(args.robot)
        except ValueError as e:
            raise ValueError(f"--robot: {e}") from None
        params = rob.params(args.model)
        v = getattr(args, "speed", None)
        if need_speed and v is None:
            raise ValueError("--speed (m/s) is required with --robot")
        return Setting(args.model, params, v if v is not None else math.nan, True)
    if getattr(args, "speed", None) is not None:
        raise ValueError("--speed needs --robot; use --v for a dimensionless speed")
    if args.l_over_r is not None and args.l_over_r >= 2:
        raise ValueError(f"--l-over-r must be below 2 (no natural configuration otherwise), got {args.l_over_r:g}")
    if args.k is None and args.kt_tilde is None:
        raise ValueError("--k (dimensionless stiffness) is required, or --robot")
    try:
        params = P.params_for(args.model, args.k, kt_tilde=args.kt_tilde, l_over_r=args.l_over_r)
    except ValueError as e:
        raise ValueError(f"--k/--kt-tilde/--l-over-r: {e}") from None
    v = getattr(args, "v", None)
    if need_speed and v is None:
        raise ValueError("--v (dimensionless touchdown speed) is required")
    return Setting(args.model, params, v if v is not None else math.nan, False)


def params_summary(setting: Setting) -> dict:
    """Parameter report: dimensionless groups, plus SI values for a robot."""
    p = setting.params
    out = {"model": setting.model}
    if isinstance(p, P.RSlipParams):
        out.update(kt_tilde=p.kt_tilde, k10_tilde=p.k10_tilde, l_over_r=p.l_over_r, phi0_deg=math.degrees(p.phi0))
        if setting.si:
            out.update(mass=p.m, radius=p.r, bar=p.l, kt=p.k_t, k10=p.k10, g=p.g,
                       units={"mass": "kg", "radius": "m", "bar": "m", "kt": "N m/rad", "k10": "N/m", "g": "m/s^2"})
    else:
        out.update(k_tilde=p.k_tilde)
        if setting.si:
            out.update(mass=p.m, l0=p.l0, k=p.k, g=p.g, units={"mass": "kg", "l0": "m", "k": "N/m", "g": "m/s^2"})
    return out


# --- commands ------------------------------------------------------------------------------

def cmd_params(args):
    s = resolve(args, need_speed=False)
    d = params_summary(s)
    emit(args, d, "\n".join(f"{k:10s} {v}" for k, v in d.items() if k != "units"))


def _ic(args):
    return math.radians(args.alpha), math.radians(args.beta)


def stride_dict(s: Setting, res, alpha_deg, beta_deg) -> dict:
    lo = res.liftoff
    return {
        "model": s.model, "status": res.status, "alpha_deg": alpha_deg, "beta_deg": beta_deg,
        "v": s.v, "alpha_next_deg": math.degrees(res.alpha_next), "stance_time": res.stance_time,
        "flight_time": res.flight_time, "period": res.period, "apex_height": res.apex_height,
        "energy_rel_error": res.energy_rel_error,
        "liftoff": None if lo is None else {"x": lo.x, "z": lo.z, "xd": lo.xd, "zd": lo.zd},
        "units": s.units(), "params": params_summary(s),
    }


def cmd_stride(args):
    from rslip.stride import stride
    s = resolve(args)
    a, b = _ic(args)
    res = stride(s.model, s.params, s.v, a, b)
    d = stride_dict(s, res, args.alpha, args.beta)
    if res.ok:
        text = (f"{s.model}: ok, alpha {args.alpha:g}° -> {d['alpha_next_deg']:.6f}° at beta {args.beta:g}°\n"
                f"stance {res.stance_time:.6g} {s.time_unit}, flight {res.flight_time:.6g} {s.time_unit}, "
                f"energy error {res.energy_rel_error:.2e}")
    else:
        text = f"{s.model}: {res.status} (alpha {args.alpha:g}°, beta {args.beta:g}°)"
    emit(args, d, text)


def cmd_steps(args):
    from rslip.stride import steps_to_fall
    s = resolve(args)
    a, b = _ic(args)
    r = steps_to_fall(s.model, s.params, s.v, a, b, strides=args.strides)
    d = {"model": s.model, "steps": r.steps, "reason": r.reason, "strides": args.strides,
         "alphas_deg": [math.degrees(x) for x in r.alphas], "params": params_summary(s)}
    emit(args, d, f"{r.steps} of {args.strides} strides" + (f", fell: {r.reason}" if r.reason else ", no fall"))


def cmd_trajectory(args):
    from rslip.plots import stride_figure, save
    from rslip.stride import trajectory
    s = resolve(args)
    a, b = _ic(args)
    tr = trajectory(s.model, s.params, s.v, a, b, strides=args.strides, samples=args.samples)
    force_unit = "N" if s.si else "mg"
    cols = ["t", "stride", "phase", *tr.state_names, "x", "z", "xd", "zd", "fx", "fz"]
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    with open(args.out, "w", newline="") as fh:
        fh.write(f"# rslip {__version__} trajectory: model {s.model}, v {s.v}, alpha {args.alpha} deg, beta {args.beta} deg; "
                 f"time [{s.time_unit}], length [{s.length_unit}], force [{force_unit}], phase 0 stance 1 flight\n")
        w = csv.writer(fh)
        w.writerow(cols)
        data = np.column_stack([tr.t, tr.stride, tr.phase, tr.state, tr.x, tr.z, tr.xd, tr.zd, tr.fx, tr.fz])
        for row in data:
            w.writerow([f"{v:.10g}" for v in row])
    written = [args.out]
    if args.plot:
        fig = stride_figure(tr, title=f"{s.model}, alpha {args.alpha:g}°, beta {args.beta:g}°",
                            length_unit=s.length_unit, time_unit=s.time_unit, force_unit=force_unit)
        fig.savefig(args.plot, dpi=150)
        written.append(args.plot)
    statuses = [r.status for r in tr.results]
    emit(args, {"files": written, "samples": len(tr.t), "strides": statuses},
         f"wrote {', '.join(written)} ({len(tr.t)} samples; strides: {', '.join(statuses)})")


def _sweep_opts(p):
    g = p.add_argument_group("execution")
    g.add_argument("--workers", type=_count, default=None,
                   help="local worker processes (default: every core)")
    g.add_argument("--scheduler", metavar="ADDRESS", default=None,
                   help="run on a dask.distributed cluster at ADDRESS (e.g. tcp://host:8786) instead")
    g.add_argument("--no-progress", action="store_true", help="no progress bar")


def cmd_steps_to_fall(args):
    import time
    from rslip import maps
    s = resolve(args)
    grid = maps.grid_deg(args.step)
    if args.resume and not args.out:
        raise ValueError("--resume needs --out (the part files live beside it)")
    t0 = time.perf_counter()
    ds = maps.steps_to_fall(s.model, s.params, s.v, alpha_deg=grid, beta_deg=grid, cap=args.strides,
                            out=Path(args.out) if args.out else None, resume=args.resume, workers=args.workers,
                            scheduler=args.scheduler, progress=not args.no_progress, chunk=args.chunk)
    elapsed = time.perf_counter() - t0
    if args.out:
        maps.save(ds, Path(args.out))
    written = [args.out] if args.out else []
    if args.plot:
        from rslip.plots import steps_figure
        steps_figure(ds).savefig(args.plot, dpi=150)
        written.append(args.plot)
    steps = ds.steps.values
    d = {"model": s.model, "alpha_deg": grid.tolist(), "beta_deg": grid.tolist(), "steps": steps.tolist(),
         "strides": args.strides, "strides_simulated": ds.attrs["strides_simulated"], "elapsed_s": elapsed,
         "cells_at_cap": int((steps >= args.strides).sum()), "files": written, "params": params_summary(s)}
    emit(args, d, f"{steps.size} cells, {d['cells_at_cap']} reach {args.strides} strides; "
                  f"{d['strides_simulated']} stances in {elapsed:.1f} s" + (f"; wrote {', '.join(written)}" if written
                                                                            else ""))


def cmd_return_map(args):
    from rslip import maps
    s = resolve(args)
    alphas = maps.grid_deg(args.step)
    ds = maps.return_map(s.model, s.params, s.v, beta_deg=args.beta, alpha_deg=alphas, workers=args.workers,
                         scheduler=args.scheduler, progress=not args.no_progress)
    cands = maps.candidates(ds)
    per_beta = []
    lines = []
    for j, b in enumerate(ds.beta.values):
        mine = [c for c in cands if c.beta_deg == b]
        per_beta.append({"beta_deg": float(b), "alpha_deg": alphas.tolist(),
                         "alpha_next_deg": ds.alpha_next.values[j].tolist(),
                         "fixed_points": [{"alpha_deg": c.alpha_deg, "slope": c.slope, "stable": c.stable}
                                          for c in mine]})
        lines.append(f"beta {b:g}°: " + (", ".join(f"α* ≈ {c.alpha_deg:.2f}° slope {c.slope:+.3f} "
                                                   f"({'stable' if c.stable else 'unstable'})" for c in mine)
                                          or "no crossing"))
    if args.plot:
        from rslip.plots import figure6
        figure6([ds]).savefig(args.plot, dpi=150)
    emit(args, {"model": s.model, "betas": per_beta, "params": params_summary(s)}, "\n".join(lines))


def cmd_figure(args):
    from rslip.figures import FIGURES
    if args.number not in FIGURES:
        raise ValueError(f"figure: no figure {args.number!r}; available: {', '.join(sorted(FIGURES))}")
    kw = {"workers": args.workers, "scheduler": args.scheduler, "progress": not args.no_progress}
    if args.step is not None:
        kw["step"] = args.step
    res = FIGURES[args.number](Path(args.out), **kw)
    emit(args, {"figure": args.number, "files": res.files, "elapsed_s": res.seconds},
         f"figure {args.number}: wrote {', '.join(res.files)} in {res.seconds:.1f} s")


def _fp_dict(fp, eig=()) -> dict:
    return {"alpha_deg": math.degrees(fp.alpha), "beta_deg": math.degrees(fp.beta), "slope": fp.slope,
            "stable": fp.stable, "stance_time": fp.stance_time, "flight_time": fp.flight_time, "period": fp.period,
            "residual": fp.residual, "resimulation_residual": fp.resimulation_residual, "method": fp.method,
            "mesh": None if fp.mesh is None else {"intervals": fp.mesh[0], "degree": fp.mesh[1]},
            "refinements": fp.refinements, "collocation_failure": fp.collocation_failure,
            "eigenvalues": [[e.real, e.imag] for e in eig]}


def cmd_fixed_points(args):
    from rslip import collocation, shooting
    s = resolve(args)
    if (args.alpha is None) == (args.beta is None):
        raise ValueError("give exactly one of --alpha (find β) and --beta (find α)")
    a = None if args.alpha is None else math.radians(args.alpha)
    b = None if args.beta is None else math.radians(args.beta)
    failed = []
    if args.method == "collocation":
        sols = collocation.fixed_points(s.model, s.params, s.v, alpha=a, beta=b)
        fps = [_fp_dict(x.point, x.eigenvalues if x.point.method == "collocation" else ()) for x in sols if x.success]
        failed = [x.status for x in sols if not x.success]
    else:
        found = (shooting.fixed_points_given_alpha(s.model, s.params, s.v, a) if a is not None else
                 shooting.fixed_points_given_beta(s.model, s.params, s.v, b))
        fps = [_fp_dict(x) for x in found]
    lines = [f"{f['alpha_deg']:.6f}° {f['beta_deg']:.6f}°  slope {f['slope']:+.5f} "
             f"({'stable' if f['stable'] else 'unstable'})  stance {f['stance_time']:.5g} {s.time_unit}, "
             f"flight {f['flight_time']:.5g} {s.time_unit}, residual {f['residual']:.1e}, {f['method']}"
             + (f" (mesh {f['mesh']['intervals']}x{f['mesh']['degree']}, {f['refinements']} refinements)" if f["mesh"]
                else f" (collocation failed: {f['collocation_failure']})" if f["collocation_failure"] else "")
             for f in fps]
    lines += [f"failed solve: {st}" for st in failed]
    emit(args, {"model": s.model, "method": args.method, "v": s.v, "fixed_points": fps, "failed_solves": failed,
                "units": s.units(), "params": params_summary(s)},
         "\n".join(["alpha       beta"] + lines) if fps or failed else "no fixed point found")


def cmd_continue(args):
    from rslip import collocation
    s = resolve(args)
    start = collocation.solve(s.model, s.params, s.v, beta=math.radians(args.beta),
                              guess_alpha=math.radians(args.alpha))
    if not start.success:
        raise ValueError(f"--alpha/--beta: no fixed point near α = {args.alpha}°, β = {args.beta}° ({start.status})")
    if args.param == "beta":
        start_val, values = math.degrees(start.point.beta), None
    elif args.param == "v":
        start_val = s.v
    else:
        if s.si:
            raise ValueError("--param k needs a dimensionless setting (--k), not --robot")
        start_val = s.params.figure_k
    if args.param == "beta" and not 0 < args.to < 90:
        raise ValueError(f"--to: a landing angle must lie in (0, 90) degrees, got {args.to:g}")
    if args.param in ("v", "k") and args.to <= 0:
        raise ValueError(f"--to: {'the speed' if args.param == 'v' else 'the stiffness'} must be positive, "
                         f"got {args.to:g}")
    vals = np.linspace(start_val, args.to, args.steps + 1)[1:]
    values = np.radians(vals) if args.param == "beta" else vals
    make = None if s.si else (lambda k: P.params_for(s.model, k, l_over_r=args.l_over_r))
    br = collocation.continuation(s.model, s.params, s.v, start, parameter=args.param, values=values,
                                  make_params=make)
    conv = math.degrees if args.param == "beta" else float
    pts = [{"value": conv(p.value), **_fp_dict(p.point, p.eigenvalues)} for p in br.points]
    changes = [conv(c) for c in br.stability_changes]
    if args.plot:
        from rslip.plots import continuation_figure
        continuation_figure(pts, args.param).savefig(args.plot, dpi=150)
    end_value = None if br.end_value is None else conv(br.end_value)
    end = br.end if end_value is None else f"{br.end}, near {args.param} = {end_value:.6g}"
    emit(args, {"model": s.model, "parameter": args.param, "branch": pts, "end": end, "end_value": end_value,
                "stability_changes": changes, "units": s.units()},
         "\n".join([f"{p['value']:10.5g}  α {p['alpha_deg']:8.4f}°  β {p['beta_deg']:8.4f}°  slope {p['slope']:+.4f}"
                    for p in pts] + [f"end: {end}", f"stability changes near {args.param} = {changes}"]))


def cmd_reproduce(args):
    from rslip.reproduce import reproduce
    report = reproduce(Path(args.out), quick=args.quick)
    emit(args, report, f"wrote {report['report']}")


def build_parser() -> argparse.ArgumentParser:
    ap = _Parser(prog="rslip", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--version", action="version", version=f"rslip {__version__}")
    sub = ap.add_subparsers(dest="command", required=True, parser_class=_Parser)

    def command(name, fn, help_, *, speed=True, ic=True):
        p = sub.add_parser(name, help=help_, description=help_)
        add_setting_args(p, speed=speed)
        if ic:
            g = p.add_argument_group("touchdown")
            g.add_argument("--alpha", type=_angle, required=True, metavar="DEG",
                           help="touchdown angle α: the touchdown velocity's angle below the horizontal, degrees")
            g.add_argument("--beta", type=_angle, required=True, metavar="DEG",
                           help="landing angle β, degrees (R-SLIP: the mass on the rim β above the horizontal "
                                "behind the rim center; SLIP: the leg's angle from the horizontal)")
        p.add_argument("--json", action="store_true", help="print the result as JSON")
        p.set_defaults(fn=fn)
        return p

    command("params", cmd_params, "print the model's dimensionless groups (and SI values of a robot)",
            speed=False, ic=False)
    command("stride", cmd_stride, "simulate one stride: touchdown -> stance -> lift-off -> flight -> touchdown")
    p = command("steps", cmd_steps, "steps-to-fall from one touchdown state (section 5)")
    p.add_argument("--strides", type=_count, default=24, help="stride cap (default 24, as in the paper)")
    p = command("trajectory", cmd_trajectory, "write the time series of one or more strides (CSV) and a figure "
                                              "like the paper's figure 3(e)(f)")
    p.add_argument("--out", required=True, metavar="FILE.csv", help="CSV output file")
    p.add_argument("--plot", metavar="FILE.png", help="also draw the mass path and ground force")
    p.add_argument("--strides", type=_count, default=1, help="number of strides (default 1)")
    p.add_argument("--samples", type=_count, default=200, help="samples per phase (default 200)")

    p = command("steps-to-fall", cmd_steps_to_fall, "steps-to-fall over the (α, β) grid, 0°..90° (figure 5)", ic=False)
    p.add_argument("--step", type=_positive, default=1.0, help="grid step in degrees (default 1)")
    p.add_argument("--strides", type=_count, default=24, help="stride cap (default 24)")
    p.add_argument("--out", metavar="FILE.nc", help="write the labelled result (NetCDF); part files go beside it")
    p.add_argument("--resume", action="store_true", help="continue an interrupted run with the same --out")
    p.add_argument("--plot", metavar="FILE.png", help="draw the panel")
    p.add_argument("--chunk", type=_count, default=2048, help="cells per work unit (default 2048)")
    _sweep_opts(p)
    p = command("return-map", cmd_return_map, "return maps α_{i+1}(α_i) for landing angles β, with the crossings "
                                              "of the identity line (figure 6)", ic=False)
    p.add_argument("--beta", type=_angle, nargs="+", required=True, metavar="DEG", help="landing angles, degrees")
    p.add_argument("--step", type=_positive, default=0.5, help="α step in degrees (default 0.5)")
    p.add_argument("--plot", metavar="FILE.png", help="draw the curves")
    _sweep_opts(p)
    p = sub.add_parser("figure", help="draw one of the paper's figures (PNG and PDF)",
                       description="Compute and draw one of the paper's figures: 5 (steps-to-fall), 6 (return "
                                   "maps), 7 (fixed points), 9 (stable fixed-point counts), 11 (robot fixed points), "
                                   "12 (the simulated hexapod against the model), 13 (leg-driving profiles).")
    p.add_argument("number", help="figure number: 5, 6, 7, 9, 11, 12 or 13")
    p.add_argument("--out", default="figures", metavar="DIR", help="output folder (default ./figures)")
    p.add_argument("--step", type=_positive, default=None,
                   help="grid step in degrees (defaults: figure 5: 1, 6: 0.5 (α), 7 and 11: 1 (β), 9: 2)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    _sweep_opts(p)
    p.set_defaults(fn=cmd_figure)

    p = command("fixed-points", cmd_fixed_points, "periodic strides (fixed points α' = α) as NLPs solved by IPOPT "
                                                  "(collocation), or by shooting on the accurate stride", ic=False)
    g = p.add_argument_group("the given angle (one of)")
    g.add_argument("--alpha", type=_angle, metavar="DEG", help="given touchdown angle α (find β), degrees")
    g.add_argument("--beta", type=_angle, metavar="DEG", help="given landing angle β (find α), degrees")
    p.add_argument("--method", choices=("collocation", "shooting"), default="collocation",
                   help="collocation NLP (default) or root-finding on the accurate stride")
    p = command("continue", cmd_continue, "follow a fixed point as β, ṽ (or --speed) or k changes; report folds and "
                                          "stability changes", ic=False)
    p.add_argument("--alpha", type=_angle, required=True, metavar="DEG", help="guess of the start's α, degrees")
    p.add_argument("--beta", type=_angle, required=True, metavar="DEG", help="the start's landing angle β, degrees")
    p.add_argument("--param", choices=("beta", "v", "k"), default="beta",
                   help="the parameter to vary: beta (deg), v (ṽ, or m/s with --robot) or k (figure-axis stiffness)")
    p.add_argument("--to", type=_finite, required=True, help="final value of the parameter (β in degrees)")
    p.add_argument("--steps", type=_count, default=20, help="continuation steps (default 20)")
    p.add_argument("--plot", metavar="FILE.png", help="draw the branch (α and slope against the parameter)")

    from rslip import export, hexapod, leg
    leg.register_cli(sub, emit, _positive)
    export.register_cli(sub, emit, _positive)
    hexapod.register_cli(sub, emit, _positive)

    p = sub.add_parser("reproduce", help="reproduce the paper's numbers and figures into a folder",
                       description="Write a Markdown report with the paper's numbers beside ours, and the figures.")
    p.add_argument("--out", default="reproduce", metavar="DIR", help="output folder (default ./reproduce)")
    p.add_argument("--quick", action="store_true", help="coarser grids for a fast check")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(fn=cmd_reproduce)
    return ap


def main(argv=None) -> int:
    ap = build_parser()
    args = ap.parse_args(argv)
    try:
        args.fn(args)
    except ValueError as e:
        print(f"rslip {args.command}: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"rslip {args.command}: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
