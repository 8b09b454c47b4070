"""``rslip identify``: a template fitted to the simulated hexapod's own stride map.

The hexapod runs the gait of ``--model`` (the exported template, default rslip) under a
probing landing angle (β* ± ``--amplitude``, :mod:`rslip.robot_map`); its strides (touchdown
speed, α, β → next speed, α) are split into a fit set and a held-out set (every third stride),
and the parameters ``--free`` of ``--template`` (default the damped R-SLIP with a hip torque)
are fitted by least squares on the collocated stride map (:mod:`rslip.identify`), starting from
the nominal ones with ``--start`` on top. Struck strides (the landing tripod on the floor early:
:mod:`rslip.robot_map`) are left out of the fit; the held-out errors are given without and with
them. SI units (m/s, kg, m, N m, J); angles in degrees here.
"""
from __future__ import annotations

import math
import sys

import numpy as np

from rslip.cli.common import CliError, add_json, bounded, count, emit, output_path
from rslip.model import available, load
from rslip.robot import ROBOTS, robot

MAX_RUNS, MAX_DURATION, MAX_SPEED = 50, 120.0, 20.0
DEFAULT_TEMPLATE = "regulated_rslip"
DEFAULT_FREE = "k_t,c_t,kappa,E_ref"
#: first guesses (SI): the regulator on (its nominal gain is zero, with which E_ref does nothing)
DEFAULT_START = "kappa=0.05"


def _free(text: str) -> tuple[str, ...]:
    return tuple(n.strip() for n in text.split(",") if n.strip())


def parse_start(text: str, free: tuple[str, ...], *, strict: bool = True, flag: str = "--start") -> dict[str, float]:
    """``NAME=VALUE,...`` of ``--start``: first guesses of free parameters (SI); CliError naming the flag
    (``strict=False``: names that are not free are skipped, as for the default when ``--free`` omits them)."""
    out: dict[str, float] = {}
    for item in (t.strip() for t in text.split(",")):
        if not item:
            continue
        name, eq, value = item.partition("=")
        name = name.strip()
        try:
            x = float(value)
        except ValueError:
            x = math.nan
        if not eq or not math.isfinite(x):
            raise CliError(f"{flag}: expected NAME=VALUE with a finite number, got {item!r}")
        if name not in free:
            if not strict:
                continue
            raise CliError(f"{flag}: {name} is not among the {'free ' if flag == '--start' else ''}parameters "
                           f"({', '.join(free)})")
        out[name] = x
    return out


def cmd_identify(args) -> None:
    from rslip import identify as idf
    from rslip import robot_map as RM
    from rslip.export import ExportError, check_hip_map
    from rslip.params import Params
    for flag, name in (("--model", args.model), ("--template", args.template)):
        if name not in available():
            raise CliError(f"{flag}: unknown model {name!r}; available: {', '.join(available())}")
    if not args.alpha < 90:
        raise CliError(f"--alpha: must be below 90 degrees, got {args.alpha:g}")
    try:
        rob = robot(args.robot)
    except ValueError as e:
        raise CliError(f"--robot: {e}") from None
    model, template = load(args.model), load(args.template)
    try:
        check_hip_map(model)
    except ExportError as e:
        raise CliError(f"--model: {e}") from None
    if not template.has_robot:
        raise CliError(f"--template: model {template.name} declares no robot mapping")
    free = _free(args.free)
    fixed = parse_start(args.set, tuple(template.param_names), flag="--set") if args.set else {}
    clash = [n for n in fixed if n in free]
    if clash:
        raise CliError(f"--set: {', '.join(clash)} is also in --free")
    try:
        nominal = Params.of(template, **{**Params.from_robot(template, rob).as_dict(), **fixed})
    except ValueError as e:
        raise CliError(f"--set: {e}") from None
    try:
        idf.check_free(nominal, free)
    except ValueError as e:
        raise CliError(f"--free: {str(e).removeprefix('free: ')}") from None
    start = parse_start(args.start, free, strict=args.start != DEFAULT_START)
    try:
        Params.of(template, **{**nominal.as_dict(), **start})
    except ValueError as e:
        raise CliError(f"--start: {e}") from None
    out = output_path(args.out, "--out", suffixes=(".json",)) if args.out else None

    say = None if args.quiet else (lambda msg: print(msg, file=sys.stderr, flush=True))
    try:
        rf = RM.identify_robot(model, rob, args.speed, math.radians(args.alpha), template, free, runs=args.runs,
                               duration=args.duration, amplitude=math.radians(args.amplitude), seed=args.seed,
                               start=start, fixed=fixed,
                               center=None if args.probe_beta is None else math.radians(args.probe_beta),
                               progress=say)
    except ExportError as e:
        raise CliError(f"--speed/--alpha: {e}") from None
    except ValueError as e:
        if "its landing angle is not the gait's" in str(e):
            raise CliError(f"--template: {e}") from None
        raise
    fit, gait, runs, strides, held = rf.fit, rf.gait, rf.runs, rf.strides, rf.held
    base = rf.affine
    tg = rf.target
    data = {"robot": rob.name, "model": model.name, "speed": args.speed, "alpha_deg": args.alpha,
            "beta_star_deg": math.degrees(gait.beta), "probe": {
                "runs": args.runs, "duration": args.duration, "amplitude_deg": args.amplitude, "seed": args.seed,
                "center_deg": math.degrees(gait.beta) if args.probe_beta is None else args.probe_beta,
                "falls": sum(r.fell for r in runs), "strides": len(strides), "held_out": int(held.sum()),
                "struck": int(rf.struck.sum()), "struck_held_out": int((rf.struck & held).sum())},
            "start": start, "set": fixed, "touchdown_speed": rf.map_speed,
            "median_touchdown_speed": float(np.median(strides.v)),
            "identified_gait": None if tg is None else {
                "speed": tg.v, "alpha_deg": math.degrees(tg.alpha), "beta_deg": math.degrees(tg.beta),
                "eigenvalues": [[float(np.real(e)), float(np.imag(e))] for e in tg.eigenvalues]},
            **fit.to_dict(), "held_out_errors_with_struck": rf.held_out_all.to_dict(),
            "affine_held_out_errors": base.to_dict(),
            "units": {"speed": "m/s", "angles": "degree", "params": "SI (kg, m, s, rad)",
                      "errors": "alpha in degrees, v relative"}}
    if out is not None:
        RM.write_map(out, fit, rob.name, rf.map_speed)
        data["out"] = str(out)
    e_fit, e_held = fit.fit, fit.held_out
    assert e_held is not None
    lines = [f"{template.name} identified from {len(strides)} hexapod strides ({rob.name}, {args.speed:g} m/s, "
             f"alpha {args.alpha:g} deg; solver: {fit.status})"]
    for n in free:
        lines.append(f"  {n} = {fit.params.as_dict()[n]:.6g} (nominal {nominal.as_dict()[n]:.6g})")
    for name, err in (("fit", e_fit), ("held out", e_held), ("held out, struck strides in", rf.held_out_all)):
        lines.append(f"  {name}: next alpha rms {err.alpha_rms_deg:.3f} deg (max {err.alpha_max_deg:.3f}), "
                     f"next speed rms {100 * err.v_rms_rel:.2f} % (max {100 * err.v_max_rel:.2f} %), "
                     f"{err.failed} of {err.n} strides failed")
    lines.append(f"  yardstick, an affine map of (v, alpha, beta) on the same split: held-out next alpha rms "
                 f"{base.alpha_rms_deg:.3f} deg, next speed rms {100 * base.v_rms_rel:.2f} %")
    if tg is not None:
        lines.append(f"  identified gait at alpha {args.alpha:g} deg: beta* {math.degrees(tg.beta):.3f} deg, touchdown "
                     f"speed {tg.v:.4f} m/s")
    lines.append(f"  {int(rf.struck.sum())} of {len(strides)} strides struck (landing tripod on the floor early), "
                 "left out of the fit")
    if fit.excluded:
        lines.append(f"  {fit.excluded} fit strides left out: the template could not take them")
    emit(args, data, "\n".join(lines))


def register(sub) -> None:
    desc = ("fit a template to the simulated hexapod's own stride map: probing runs around a gait, then least "
            "squares on the collocated stride map (docs/control.md)")
    p = sub.add_parser("identify", help=desc, description=desc)
    p.add_argument("--robot", default="rhex2014", metavar="NAME", help=f"robot preset: {', '.join(ROBOTS)}")
    p.add_argument("--model", default="rslip", metavar="NAME",
                   help="the exported template the hexapod runs (a model with a hip map; default rslip)")
    p.add_argument("--template", default=DEFAULT_TEMPLATE, metavar="NAME",
                   help=f"the template to fit (a model with a robot mapping; default {DEFAULT_TEMPLATE})")
    p.add_argument("--free", default=DEFAULT_FREE, metavar="NAMES",
                   help=f"comma-separated parameters to fit, in SI (default {DEFAULT_FREE})")
    p.add_argument("--set", default="", metavar="NAME=VALUE,...",
                   help="template parameters held at these values (SI) instead of the robot's nominal ones, not fitted")
    p.add_argument("--start", default=DEFAULT_START, metavar="NAME=VALUE,...",
                   help=f"first guesses of free parameters, SI (default {DEFAULT_START}; '' for the nominal ones)")
    p.add_argument("--speed", type=bounded(0.0, MAX_SPEED, unit="m/s"), required=True, metavar="M_PER_S",
                   help="gait touchdown speed, m/s")
    p.add_argument("--alpha", type=bounded(0.0, 90.0, unit="degrees"), required=True, metavar="DEG",
                   help="gait touchdown angle, degrees")
    p.add_argument("--runs", type=count(MAX_RUNS), default=2, metavar="N",
                   help=f"probing runs (default 2, at most {MAX_RUNS}); the fit's time grows with the strides")
    p.add_argument("--duration", type=bounded(0.0, MAX_DURATION, unit="s"), default=10.0, metavar="S",
                   help="simulated time per run, s (default 10: about 50 strides)")
    p.add_argument("--amplitude", type=bounded(0.0, 10.0, unit="degrees"), default=1.0, metavar="DEG",
                   help="probe: beta uniform in the centre +- this, degrees (default 1)")
    p.add_argument("--probe-beta", type=bounded(0.0, 90.0, unit="degrees"), metavar="DEG",
                   help="probe centre, degrees (default the gait's beta*; e.g. the beta* a first identification "
                        "found, to probe where the robot runs at alpha)")
    p.add_argument("--seed", type=count(2**32 - 1, lo=0), default=0, metavar="S", help="first probe seed (default 0)")
    p.add_argument("--out", metavar="FILE.json", help="write the identified template's parameters here")
    p.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    add_json(p)
    p.set_defaults(fn=cmd_identify)


def read_identified(path, robot_name: str):
    """The :class:`~rslip.feedback.StrideMap` of an identified template file written by ``rslip
    identify --out`` (:func:`rslip.robot_map.read_map`); CliError naming ``--identified`` and the
    field when it is not one."""
    from rslip.robot_map import read_map
    try:
        return read_map(path, robot_name)
    except ValueError as e:
        raise CliError(f"--identified: {e}") from None
