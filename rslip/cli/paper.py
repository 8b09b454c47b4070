"""Commands that reproduce the paper: ``figure`` and ``reproduce``."""
from __future__ import annotations

import sys

from rslip.cli.common import CliError, add_json, bounded, emit, writable_dir
from rslip.cli.maps import add_sweep_opts, check_scheduler, run_sweep

#: figure numbers and what they show (the figures themselves live in rslip.paper.figures)
FIGURES = {"5": "steps-to-fall", "6": "return maps", "7": "fixed points", "8": "the rolling-back stance",
           "9": "stable fixed-point counts",
           "11": "robot fixed points", "12": "the simulated hexapod against the model",
           "13": "leg-driving profiles"}
STEP_DEFAULTS = {"5": 1.0, "6": 0.5, "7": 1.0, "8": 1.0, "9": 2.0, "11": 1.0}


def cmd_figure(args):
    if args.number not in FIGURES:
        raise CliError(f"number: no figure {args.number!r}; available: {', '.join(FIGURES)}")
    if args.step is not None and args.number not in STEP_DEFAULTS:
        raise CliError(f"--step: figure {args.number} has no angle grid (figures with one: "
                       f"{', '.join(STEP_DEFAULTS)})")
    check_scheduler(args)
    out = writable_dir(args.out, "--out")
    from rslip.paper.figures import FIGURES as DRAW
    kw = {"workers": args.workers, "scheduler": args.scheduler, "progress": not args.no_progress}
    if args.step is not None:
        kw["step"] = args.step
    try:
        res = run_sweep(args, DRAW[args.number], out, **kw)
    except ValueError as e:
        raise CliError(f"--step: {e}" if args.step is not None else str(e)) from None
    emit(args, {"figure": args.number, "files": res.files, "elapsed_s": res.seconds},
         f"figure {args.number}: computed in {res.seconds:.1f} s (plotting and start-up not counted); wrote "
         f"{', '.join(res.files)}")


def cmd_reproduce(args):
    out = writable_dir(args.out, "--out")
    from rslip.paper.reproduce import reproduce

    def progress(title, seconds):
        if not args.json:
            print(f"  {title} ({seconds:.1f} s)", file=sys.stderr, flush=True)

    report = reproduce(out, quick=args.quick, progress=progress)
    emit(args, report, f"wrote {report['report']} in {report['seconds']:.1f} s "
                       f"({int(report['seconds'] // 60)} min {report['seconds'] % 60:.0f} s)")


def register(sub) -> None:
    listing = ", ".join(f"{n} ({w})" for n, w in FIGURES.items())
    p = sub.add_parser("figure", help="draw one of the paper's figures (PNG and PDF)",
                       description=f"Compute and draw one of the paper's figures: {listing}.")
    p.add_argument("number", help=f"figure number: {', '.join(FIGURES)}")
    p.add_argument("--out", default="figures", metavar="DIR", help="output folder (default ./figures)")
    p.add_argument("--step", type=bounded(0.0, 90.0, unit="degrees"), default=None,
                   help="grid step in degrees (defaults: " + ", ".join(f"figure {n}: {v:g}" for n, v in
                                                                         STEP_DEFAULTS.items()) + ")")
    add_json(p)
    add_sweep_opts(p)
    p.set_defaults(fn=cmd_figure)
    p = sub.add_parser("reproduce", help="reproduce the paper's numbers and figures into a folder",
                       description="Write a Markdown report with the paper's numbers beside ours, and the figures.")
    p.add_argument("--out", default="reproduce", metavar="DIR", help="output folder (default ./reproduce)")
    p.add_argument("--quick", action="store_true", help="coarser grids for a fast check")
    add_json(p)
    p.set_defaults(fn=cmd_reproduce)
