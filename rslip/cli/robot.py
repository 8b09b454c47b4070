"""The robot commands: ``rslip export`` (a template gait as six hip commands) and ``rslip hexapod``
(the simulated RHex-style robot on a gait file).

Every bad input ends in one :class:`~rslip.cli.common.CliError` line naming the flag, file or
field; output paths are checked before any work. The library (export, gaitfile, hexapod) is
imported inside the commands, so building the parser stays light (mujoco, scipy, casadi's
solvers load only when a command runs).
"""
from __future__ import annotations

import math
from pathlib import Path

from rslip.cli.common import CliError, add_json, bounded, count, emit, model_of, output_path
from rslip.robot import ROBOTS, robot

#: caps on work and memory of the robot commands (the library's own caps stand behind them)
MAX_CYCLES = 1000
MAX_RATE_HZ = 100_000.0
MAX_SPEED = 20.0
MAX_SETTLE = 1000
#: the longest --max-duration, s (at the default 1 ms control period: 600,000 log samples, about 300 MB)
DURATION_CEILING = 600.0

#: the library's argument names (rslip.export.ExportError.argument) as flags
_EXPORT_FLAGS = {"model": "--model", "speed/alpha": "--speed/--alpha", "rate": "--rate",
                 "cycles/rate": "--cycles/--rate"}


def register(sub) -> None:
    """Add ``export`` and ``hexapod`` to an argparse subparsers object; each sets ``fn(args)``."""
    _register_export(sub)
    _register_hexapod(sub)


def _register_export(sub) -> None:
    desc = ("export a periodic template gait as six hip-angle commands of a tripod gait "
            "(CSV: t [s], angles [rad], rates [rad/s]; JSON sidecar with the gait and initial state)")
    p = sub.add_parser("export", help=desc, description=desc)
    p.add_argument("--model", "--template", dest="model", default="rslip", metavar="NAME",
                   help="the template: any model that declares a hip map and a robot mapping (see `rslip models`; "
                        "default rslip). --template is the old name")
    p.add_argument("--robot", default="rhex2014", metavar="NAME",
                   help=f"robot preset: {', '.join(ROBOTS)} (default rhex2014)")
    p.add_argument("--speed", type=bounded(0.0, MAX_SPEED, unit="m/s"), required=True, metavar="M_PER_S",
                   help=f"touchdown speed, m/s (at most {MAX_SPEED:g})")
    p.add_argument("--alpha", type=bounded(0.0, 90.0, unit="degrees"), required=True, metavar="DEG",
                   help="touchdown angle α below the horizontal, degrees (0 < α < 90)")
    p.add_argument("--out", required=True, metavar="FILE.csv", help="CSV output; the sidecar is FILE.json")
    p.add_argument("--cycles", type=count(MAX_CYCLES), default=10, metavar="N",
                   help=f"leg cycles (two model periods each) in the file (default 10, at most {MAX_CYCLES})")
    p.add_argument("--rate", type=bounded(0.0, MAX_RATE_HZ, unit="Hz"), default=1000.0, metavar="HZ",
                   help=f"samples per second (default 1000, at most {MAX_RATE_HZ:g})")
    add_json(p)
    p.set_defaults(fn=cmd_export)


def _register_hexapod(sub) -> None:
    desc = ("simulate the RHex-style hexapod (MuJoCo) open-loop on a gait CSV written by `rslip export`; "
            "reports speed, flight phases, pitch and roll")
    p = sub.add_parser("hexapod", help=desc, description=desc)
    p.add_argument("gait", metavar="GAIT.csv", help="gait CSV (with its JSON sidecar beside it)")
    p.add_argument("--duration", type=bounded(0.0, DURATION_CEILING, unit="s"), default=5.0, metavar="S",
                   help="simulated time, s (default 5; at most --max-duration)")
    p.add_argument("--max-duration", type=bounded(0.0, DURATION_CEILING, unit="s"), default=None, metavar="S",
                   help="the cap on --duration, s (default 60: 60,000 log samples, about 30 MB)")
    p.add_argument("--settle", type=count(MAX_SETTLE, lo=0), default=2, metavar="N",
                   help=f"model periods left out of the statistics at the start (default 2, at most {MAX_SETTLE})")
    p.add_argument("--video", metavar="OUT.mp4|OUT.gif",
                   help="also render a video (needs OpenGL: MUJOCO_GL=egl or osmesa; .mp4 needs imageio-ffmpeg)")
    add_json(p)
    p.set_defaults(fn=cmd_hexapod)


# --- export ---------------------------------------------------------------------------------------

def cmd_export(args) -> None:
    """``rslip export``: check every input, build the gait, write CSV and sidecar, report."""
    from rslip import export, gaitfile
    if not args.alpha < 90:
        raise CliError(f"--alpha: must be below 90 degrees, got {args.alpha:g}")
    out = output_path(args.out, "--out", suffixes=(".csv",))
    output_path(gaitfile.sidecar_path(out), "--out (its sidecar)")
    model = model_of(args)
    try:
        rob = robot(args.robot)
    except ValueError as e:
        raise CliError(f"--robot: {e}") from None
    try:
        export.check_hip_map(model)
        gait = export.export_gait(model, rob, args.speed, math.radians(args.alpha), cycles=args.cycles, rate=args.rate)
    except export.ExportError as e:
        raise CliError(f"{_EXPORT_FLAGS[e.argument]}: {e}") from None
    try:
        files = export.write_gait(gait, out)
    except OSError as e:
        raise CliError(f"--out: {out}: cannot write it ({e.strerror or e})") from None
    side = export.sidecar(gait)
    g = side["gait"]
    data = {"files": files, "model": model.name, "template": model.name, "speed": gait.speed, "alpha_deg": args.alpha,
            "beta_deg": g["beta_deg"], "beta_anchor_deg": g["beta_anchor_deg"],
            "stance_time": gait.stance_time, "flight_time": gait.flight_time, "period": gait.period,
            "mean_speed": gait.mean_speed, "flight_share": gait.flight_share,
            "fixed_point": g["fixed_point"], "samples": int(gait.t.size), "duration": float(gait.t[-1]),
            "initial_state": side["initial_state"],
            "units": {"time": "s", "speed": "m/s", "angle": "deg (gait), rad (files)"}}
    text = (f"{model.label} gait at {gait.speed:g} m/s, alpha {args.alpha:g}°: beta {g['beta_deg']:.4f}° "
            f"({gait.choice}); stance {gait.stance_time:.4f} s, flight {gait.flight_time:.4f} s, "
            f"period {gait.period:.4f} s\nwrote {', '.join(files)} ({gait.t.size} samples, {float(gait.t[-1]):.3f} s)")
    emit(args, data, text)


# --- hexapod --------------------------------------------------------------------------------------

SUMMARY_TEXT = (("fell", "fell", "{}"), ("fall_cause", "fall: its cause", "{}"),
                ("fall_tilt_deg", "fall: the body's tilt", "{:.1f}°"), ("left_floor", "left the floor", "{}"),
                ("mean_speed", "mean speed", "{:.3f} m/s"),
                ("model_speed", "model speed", "{:.3f} m/s"), ("flight_share", "flight share", "{:.3f}"),
                ("model_flight_share", "model flight share", "{:.3f}"),
                ("periods_with_flight", "periods with a flight phase", "{:.3f}"),
                ("pitch_mean_deg", "pitch mean", "{:+.2f}°"), ("pitch_std_deg", "pitch std", "{:.2f}°"),
                ("roll_mean_deg", "roll mean", "{:+.2f}°"), ("roll_std_deg", "roll std", "{:.2f}°"),
                ("lateral_drift", "lateral drift", "{:+.3f} m"), ("yaw_end_deg", "yaw at the end", "{:+.2f}°"),
                ("wall_time", "wall time of the physics", "{:.1f} s"))


def summary_text(s: dict) -> str:
    """The run's summary as a few lines of text."""
    lines = [f"{s['template']} gait, {s['speed_command']:g} m/s, alpha {s['alpha_deg']:g}°: "
             f"{s['duration']:.2f} s simulated"]
    for key, label, fmt in SUMMARY_TEXT:
        v = s.get(key)
        missing = v is None or (isinstance(v, float) and math.isnan(v))
        lines.append(f"  {label:28s} " + ("-" if missing else fmt.format(v)))
    if s.get("video"):
        lines.append(f"  {'video written':28s} {s['video']} ({s['video_frames']} frames, rendered in "
                     f"{s['render_time']:.1f} s)")
    return "\n".join(lines)


def cmd_hexapod(args) -> None:
    """``rslip hexapod``: check the gait file and the options, simulate, report."""
    from rslip import gaitfile
    from rslip.gaitfile import GaitFileError
    from rslip.hexapod.simulate import MAX_DURATION, simulate
    from rslip.hexapod.stats import UNITS
    from rslip.hexapod.video import VideoError, check_video_path
    from rslip.hexapod.warn import MujocoWarning
    if str(args.gait).lower().endswith(".json"):
        raise CliError(f"GAIT.csv: {args.gait} is a sidecar; give the gait CSV beside it")
    cap = args.max_duration if args.max_duration is not None else MAX_DURATION
    if args.duration > cap:
        raise CliError(f"--duration: must be at most {cap:g} s (the cap on work and memory; raise it with "
                       f"--max-duration), got {args.duration:g}")
    if args.video is not None:
        output_path(args.video, "--video", suffixes=(".mp4", ".gif"))
        try:
            check_video_path(args.video)
        except VideoError as e:
            raise CliError(f"--video: {e}") from None
    try:
        period = float(gaitfile.read(Path(args.gait)).field("gait.period"))
    except GaitFileError as e:  # names the file and the row, column or field
        raise CliError(str(e)) from None
    if args.settle * period >= args.duration:
        raise CliError(f"--settle: {args.settle} model periods ({args.settle * period:.4g} s) leave nothing of the "
                       f"{args.duration:g} s run to summarise; give fewer or a longer --duration")
    try:
        run = simulate(Path(args.gait), args.duration, settle_periods=args.settle, video=args.video,
                       max_duration=cap)
    except GaitFileError as e:  # names the file and the row, column or field
        raise CliError(str(e)) from None
    except VideoError as e:
        raise CliError(f"--video: {e}") from None
    except MujocoWarning as e:  # names the gait file
        raise CliError(str(e)) from None
    except ValueError as e:  # the command does not continue past the file's end
        raise CliError(f"--duration: {e}") from None
    emit(args, {**run.summary, "units": UNITS}, summary_text(run.summary))
