"""Landing-angle control: ``rslip control`` (the template, open loop against closed loop) and
``rslip control-hexapod`` (the simulated hexapod under the same feedback).

Angles are degrees here, heights in l0 (dimensionless) or metres (``--robot``). The library
(rslip.control, rslip.feedback) and the figures are imported inside the commands.
"""
from __future__ import annotations

import argparse
import math
from collections import Counter

import numpy as np

from rslip.cli.common import (
    CliError,
    add_json,
    add_model_args,
    bounded,
    count,
    emit,
    finite,
    model_of,
    output_path,
    params_summary,
    resolve,
)
from rslip.robot import ROBOTS, robot

#: caps on the run sizes of ``rslip control``
MAX_STRIDES, MAX_TRIALS, MAX_TRIAL_STRIDES = 1000, 1000, 100_000
#: caps of ``control-hexapod``: floor relief (m), simulated time (s), speed (m/s)
MAX_FLOOR, MAX_DURATION, MAX_SPEED = 0.05, 60.0, 20.0
PLOT_SUFFIXES = (".png", ".pdf", ".svg")
#: ``control-hexapod --policy`` → rslip.control.Policy kind
HEXAPOD_POLICIES = {"deadbeat": "deadbeat", "linear": "linear", "fixed-beta": "open"}


def _stride_lists(run, i: int = 0) -> dict:
    n = int(run.steps[i])
    deg = lambda a: [math.degrees(float(x)) for x in a]  # noqa: E731
    obs = run.observed[i, :n + 1]
    return {"alpha_deg": deg(run.alpha_td[i, :n]), "beta_deg": deg(run.beta[i, :n]),
            "observed_alpha_deg": deg(obs[np.isfinite(obs)]), "touchdown_speed": [float(x) for x in run.v_td[i, :n]],
            "strides": n, "status": str(run.status[i])}


def _summary(run) -> dict:
    return {"survival": run.survival, "mean_strides": run.mean_strides,
            "statuses": dict(Counter(str(s) for s in run.status))}


def _check_control(args) -> None:
    for flag, v in (("--target-alpha", args.target_alpha), ("--alpha0", args.alpha0)):
        if v is not None and not v < 90:
            raise CliError(f"{flag}: must be below 90 degrees, got {v:g}")
    if args.gain is not None and args.policy != "linear":
        raise CliError("--gain needs --policy linear")
    if args.terrain is None and (args.trials is not None or args.seed is not None or args.blind):
        raise CliError("--trials, --seed and --blind need --terrain")
    if args.terrain is not None and args.alpha0 is not None:
        raise CliError("--alpha0 cannot be combined with --terrain (terrain trials start on the target gait)")
    trials = 20 if args.trials is None else args.trials
    if args.terrain is not None and trials * args.strides > MAX_TRIAL_STRIDES:
        raise CliError(f"--trials/--strides: {trials} x {args.strides} strides is more than the cap of "
                       f"{MAX_TRIAL_STRIDES}")


def cmd_control(args) -> None:
    """``rslip control``: the target gait, then the open and the closed loop (from a disturbed start
    or over seeded rough-terrain trials)."""
    from rslip import control as C
    _check_control(args)
    plot = output_path(args.plot, "--plot", suffixes=PLOT_SUFFIXES) if args.plot else None
    s = resolve(args)
    model, prm = s.model, s.params
    try:
        target = C.target_gait(model, prm, s.v, math.radians(args.target_alpha))
    except ValueError as e:
        raise CliError(f"--target-alpha: {e}") from None
    unit = s.length_unit
    if args.terrain is not None and not args.terrain < 0.5 * target.height:
        raise CliError(f"--terrain: must be below {0.5 * target.height:.4g} {unit} (half the gait's touchdown "
                       f"height), got {args.terrain:g}")
    policy = C.Policy(args.policy, gain=args.gain, accurate=args.plant == "accurate")
    tgt = {"alpha_deg": math.degrees(target.alpha), "beta_deg": math.degrees(target.beta), "slope": target.slope,
           "stable": target.stable, "v": target.v, "touchdown_height": target.height,
           "dalpha_dbeta": target.dbeta, "deadbeat_gain": target.deadbeat_gain,
           "gain": target.deadbeat_gain if args.gain is None else args.gain}
    if not target.conservative:   # the gait's speed was found; its section map is (v, alpha) -> (v', alpha')
        tgt.update(eigenvalues=[[e.real, e.imag] for e in target.eigenvalues], dalpha_dv=target.dv,
                   speed_gain=target.speed_gain)
    data = {"model": model.name, "policy": args.policy, "plant": args.plant, "target": tgt, "units": s.units(),
            "params": params_summary(s)}
    pols = (("open_loop", C.Policy("open")), ("closed_loop", policy))
    if args.terrain is None:
        a0 = None if args.alpha0 is None else math.radians(args.alpha0)
        runs = {k: C.run(model, prm, target, pol, alpha0=a0, strides=args.strides, plant=args.plant) for k, pol in pols}
        for k, r in runs.items():
            data[k] = _stride_lists(r)
        cl = runs["closed_loop"]
        dev = np.abs(np.degrees(cl.alpha_td[0, 1:int(cl.steps[0])]) - args.target_alpha)
        data["closed_loop"]["max_deviation_from_stride_2_deg"] = float(dev.max()) if dev.size else None
        lines = [f"target: alpha {tgt['alpha_deg']:g}°, beta {tgt['beta_deg']:.4f}°, slope {target.slope:+.4f} "
                 f"({'stable' if target.stable else 'unstable'} open loop), deadbeat gain {target.deadbeat_gain:+.4f}"]
        if not target.conservative:
            lines.append(f"  speed {target.v:.6g} {s.units()['speed']} (found), eigenvalues "
                         + ", ".join(f"{e.real:.4f}{e.imag:+.4f}i" if e.imag else f"{e.real:.4f}"
                                     for e in target.eigenvalues))
        for k in ("open_loop", "closed_loop"):
            d = data[k]
            lines.append(f"{k.replace('_', ' ')}: {d['strides']} of {args.strides} strides ({d['status']}); "
                         "touchdown alpha " + " ".join(f"{a:.4f}" for a in d["alpha_deg"][:6])
                         + (" ..." if len(d["alpha_deg"]) > 6 else ""))
    else:
        trials, seed = (20 if args.trials is None else args.trials), (0 if args.seed is None else args.seed)
        G = C.rough_ground(trials, args.strides, args.terrain, seed=seed)
        terrain = "blind" if args.blind else "seen"
        runs = {k: C.run(model, prm, target, pol, strides=args.strides, trials=trials, ground=G, plant=args.plant,
                         terrain=terrain) for k, pol in pols}
        data["terrain"] = {"h": args.terrain, "unit": unit, "trials": trials, "strides": args.strides, "seed": seed,
                           "observation": terrain}
        for k, r in runs.items():
            data[k] = _summary(r)
        lines = [f"rough terrain ±{args.terrain:g} {unit}, {trials} trials of {args.strides} strides "
                 f"({terrain} next foothold)"]
        lines += [f"{k.replace('_', ' ')}: survival {data[k]['survival']:.2f}, mean strides "
                  f"{data[k]['mean_strides']:.1f}" for k in ("open_loop", "closed_loop")]
    if plot is not None:
        from rslip.paper import control as figs
        fig = (figs.convergence_figure(runs["open_loop"], runs["closed_loop"], target) if args.terrain is None
               else figs.survival_runs_figure(runs["open_loop"], runs["closed_loop"]))
        fig.savefig(plot, dpi=150)
        data["plot"] = str(plot)
        lines.append(f"wrote {plot}")
    emit(args, data, "\n".join(lines))


def cmd_control_hexapod(args) -> None:
    """``rslip control-hexapod``: the export and the feedback on the same floor."""
    from rslip import control as C
    from rslip.export import ExportError, check_hip_map
    from rslip.feedback import compare, run_pair, summary_text
    plot = output_path(args.plot, "--plot", suffixes=PLOT_SUFFIXES) if args.plot else None
    if args.perceive and args.terrain == 0:
        raise CliError("--perceive needs --terrain (a flat floor has nothing to perceive)")
    if args.floor_width is not None and args.terrain == 0:
        raise CliError("--floor-width needs --terrain (the flat floor is a plane without edges)")
    if not args.alpha < 90:
        raise CliError(f"--alpha: must be below 90 degrees, got {args.alpha:g}")
    model = model_of(args)
    try:
        rob = robot(args.robot)
        check_hip_map(model)
    except ExportError as e:
        raise CliError(f"--model: {e}") from None
    except ValueError as e:
        raise CliError(f"--robot: {e}") from None
    if args.identified is not None and args.map != "identified":
        raise CliError("--identified needs --map identified")
    stride_map = None
    if args.map == "identified":
        stride_map = _identified_map(args, model, rob)
    try:
        policy = C.Policy(HEXAPOD_POLICIES[args.policy], accurate=False)   # the engine's deadbeat root (feedback)
        rate = None if args.max_hip_rate is None else math.radians(args.max_hip_rate)
        kw = dict(duration=args.duration, terrain=args.terrain, seed=args.seed, open_loop=not args.closed_only,
                  policy=policy, perceive=args.perceive, max_hip_rate=rate, map=stride_map,
                  floor_width=args.floor_width)
        pair = run_pair(model, rob, args.speed, math.radians(args.alpha), **kw)
        out = compare(model, rob, args.speed, math.radians(args.alpha), pair=pair, **kw)
    except ExportError as e:
        raise CliError(f"--speed/--alpha: {e}") from None
    text = summary_text(out)
    if plot is not None:
        from rslip.paper import control as figs
        fig = figs.trace_figure(pair.open_loop, pair.closed_loop,
                                title=f"hexapod {args.speed:g} m/s, α = {args.alpha:g}°, floor ±{args.terrain:g} m, "
                                      f"seed {args.seed}, {args.policy}")
        fig.savefig(plot, dpi=130)
        out["plot"] = str(plot)
        text += f"\nwrote {plot}"
    emit(args, out, text)


def _rate(text: str) -> float:
    """A positive hip rate, deg/s, or ``inf``."""
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not v > 0:   # NaN fails too
        raise argparse.ArgumentTypeError(f"must be above 0 deg/s (or inf), got {text!r}")
    return v


def _float_list(flag: str, lo: float, hi: float, unit: str):
    def parse(text: str) -> list[float]:
        try:
            xs = [float(x) for x in text.split(",") if x.strip()]
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected comma-separated numbers ({unit}), got {text!r}") from None
        if not xs or any(not (math.isfinite(x) and lo <= x <= hi) for x in xs):
            raise argparse.ArgumentTypeError(f"each value must be in [{lo:g}, {hi:g}] {unit}, got {text!r}")
        return sorted(set(xs))
    return parse


def _seed_list(text: str) -> list[int]:
    """``0-19`` or ``0,3,5`` (or both: ``0-4,9``)."""
    out: list[int] = []
    try:
        for part in (p.strip() for p in text.split(",") if p.strip()):
            a, _, b = part.partition("-")
            lo, hi = int(a), int(b) if b else int(a)
            if lo < 0 or hi < lo or hi - lo > 10_000:
                raise ValueError
            out += range(lo, hi + 1)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected non-negative integers or ranges like 0-19, got {text!r}") from None
    if not out:
        raise argparse.ArgumentTypeError(f"expected at least one seed, got {text!r}")
    return sorted(set(out))


def cmd_survival_hexapod(args) -> None:
    """``rslip survival-hexapod``: survival over the run against the floor's height, per controller."""
    from rslip import survival as S
    if not args.alpha < 90:
        raise CliError(f"--alpha: must be below 90 degrees, got {args.alpha:g}")
    ctl = [c.strip() for c in args.controllers.split(",") if c.strip()]
    bad = [c for c in ctl if c not in S.CONTROLLERS]
    if args.map == "identified":   # each closed loop's entry on the identified map: NAME-identified
        ctl = [c if c == "export" or c.endswith("-identified") else f"{c}-identified" for c in ctl]
        missing = [c for c in ctl if c not in S.CONTROLLERS]
        if missing:
            raise CliError(f"--map identified: no controller {', '.join(missing)} in rslip.survival.CONTROLLERS "
                           "(the identified template's entries, issue 17 item 5)")
    if bad or not ctl:
        raise CliError(f"--controllers: each must be one of {', '.join(S.CONTROLLERS)}, got {args.controllers!r}")
    needs_map = any(S.CONTROLLERS[c].identified for c in ctl)
    if needs_map and args.identified is None:
        raise CliError("--map identified: give the identified template's file with --identified FILE.json "
                       "(`rslip identify --out`)")
    if args.identified is not None:
        if not needs_map:
            raise CliError("--identified needs a closed-loop controller on the identified map (--map identified "
                           "with a controller other than export, or a *-identified controller)")
        from rslip.cli.identify import read_identified
        read_identified(args.identified, args.robot)
    plot = output_path(args.plot, "--plot", suffixes=PLOT_SUFFIXES) if args.plot else None
    target = output_path(args.out, "--out", suffixes=(".json",)) if args.out else None
    if args.resume and target is None:
        raise CliError("--resume needs --out (its FILE.json.parts folder holds the finished runs)")
    try:
        res = S.survival(args.heights, args.seeds, model=args.model, speed=args.speed, alpha=math.radians(args.alpha),
                         duration=args.duration, controllers=ctl, workers=args.workers, progress=not args.json,
                         parts=target, resume=args.resume, identified=args.identified, robot=args.robot,
                         floor_width=args.floor_width)
    except ValueError as e:   # a part folder of another sweep, or one without --resume
        raise CliError(str(e)) from None
    out = res.to_dict()
    if target is not None:
        import json

        from rslip.results import jsonable
        target.write_text(json.dumps(jsonable(out), indent=1))
        out["out"] = str(target)
    lines = [f"hexapod at {args.speed:g} m/s, alpha {args.alpha:g}°, {args.duration:g} s, seeds "
             f"{args.seeds[0]}–{args.seeds[-1]} ({len(args.seeds)}): runs surviving per floor height ±h"]
    lines.append("  h [mm]  " + "  ".join(f"{c:>18}" for c in ctl))
    for i, h in enumerate(res.heights):
        lines.append(f"  {1000 * h:6.2f}  " + "  ".join(
            f"{out['controllers'][c]['rows'][i]['survived']:>13d} / {len(res.seeds):<2d}" for c in ctl))
    for c in ctl:
        hh = out["controllers"][c]["half_height"]
        lines.append(f"  {c}: h½ = " + ("not reached" if hh is None else f"{1000 * hh:.2f} mm"))
    if plot is not None:
        from rslip.paper import control as figs
        fig = figs.survival_figure(1000 * res.heights, {c: res.fraction(c) for c in ctl},
                                   title=f"hexapod {args.speed:g} m/s, α = {args.alpha:g}°, {args.duration:g} s, "
                                         f"{len(res.seeds)} seeds",
                                   xlabel="floor height h [mm] (height-field nodes uniform in ±h, 0.1 m grid)",
                                   ylabel=f"share of runs surviving {args.duration:g} s")
        fig.savefig(plot, dpi=150)
        out["plot"] = str(plot)
        lines.append(f"wrote {plot}")
    emit(args, out, "\n".join(lines))


def _identified_map(args, model, rob):
    """The identified template of ``--identified FILE``, or identified here (the defaults of
    ``rslip identify`` at this gait, with progress on stderr)."""
    import sys

    from rslip.cli.identify import DEFAULT_FREE, DEFAULT_START, DEFAULT_TEMPLATE, parse_start, read_identified
    from rslip.feedback import StrideMap
    from rslip.model import load
    from rslip.robot_map import identify_robot
    if args.identified is not None:
        from rslip import control as C
        from rslip.export import export_gait
        from rslip.feedback import check_map
        smap = read_identified(args.identified, rob.name)
        gait = export_gait(model, rob, args.speed, math.radians(args.alpha), cycles=2)
        try:   # the file's map must fit this gait before any run
            check_map(gait, smap.model, smap.params)
            C.target_at_speed(smap.model, smap.params, smap.speed, gait.alpha, gait.beta)
        except ValueError as e:
            raise CliError(f"--identified: {args.identified}: {e}") from None
        return smap
    template = load(DEFAULT_TEMPLATE)
    free = tuple(DEFAULT_FREE.split(","))
    rf = identify_robot(model, rob, args.speed, math.radians(args.alpha), template, free,
                        start=parse_start(DEFAULT_START, free),
                        progress=lambda msg: print(msg, file=sys.stderr, flush=True))
    return StrideMap(template, rf.fit.params, rf.map_speed)


def register(sub) -> None:
    """Add ``control`` and ``control-hexapod`` to an argparse subparsers object."""
    desc = ("landing-angle feedback of a periodic gait: deadbeat or linear policy against the open loop, "
            "from a disturbed start or over seeded rough-terrain trials (docs/control.md)")
    p = sub.add_parser("control", help=desc, description=desc)
    add_model_args(p)
    p.add_argument("--target-alpha", type=bounded(0.0, 90.0, unit="degrees"), required=True, metavar="DEG",
                   help="the target gait's touchdown angle α*, degrees (0 < α* < 90); a non-conservative "
                        "model's gait speed is found, starting from --v/--speed")
    p.add_argument("--alpha0", type=bounded(0.0, 90.0, unit="degrees"), metavar="DEG",
                   help="initial touchdown angle, degrees (default: the target's)")
    p.add_argument("--policy", choices=("deadbeat", "linear"), default="deadbeat", help="closed-loop policy")
    p.add_argument("--gain", type=finite, metavar="K",
                   help="linear gain dβ/dα (default: the one-stride deadbeat gain)")
    p.add_argument("--strides", type=count(MAX_STRIDES), default=50, metavar="N",
                   help=f"strides per run (default 50, at most {MAX_STRIDES})")
    p.add_argument("--terrain", type=bounded(0.0, open_lo=False), metavar="H",
                   help="rough terrain: the ground under each touchdown uniform in ±H (l0, or m with --robot)")
    p.add_argument("--trials", type=count(MAX_TRIALS), metavar="T",
                   help=f"terrain trials (default 20, at most {MAX_TRIALS}; trials x strides at most "
                        f"{MAX_TRIAL_STRIDES})")
    p.add_argument("--seed", type=count(2**32 - 1, lo=0), metavar="S", help="terrain seed (default 0)")
    p.add_argument("--blind", action="store_true",
                   help="the closed loop does not perceive the next foothold's height (default: it does)")
    p.add_argument("--plant", choices=("accurate", "engine"), default="accurate",
                   help="simulate strides with the accurate stride (default) or the batched engine")
    p.add_argument("--plot", metavar="FILE.png", help="draw α and β per stride (survival per stride with --terrain)")
    add_json(p)
    p.set_defaults(fn=cmd_control)

    desc = ("the simulated hexapod (MuJoCo) under per-stride landing-angle feedback against the open-loop "
            "export, on a flat or rough floor (a MuJoCo height field)")
    p = sub.add_parser("control-hexapod", help=desc, description=desc)
    p.add_argument("--model", "--template", dest="model", default="rslip", metavar="NAME",
                   help="the template: a model with a hip map and a robot mapping (default rslip)")
    p.add_argument("--robot", default="rhex2014", metavar="NAME", help=f"robot preset: {', '.join(ROBOTS)}")
    p.add_argument("--speed", type=bounded(0.0, MAX_SPEED, unit="m/s"), required=True, metavar="M_PER_S",
                   help="gait touchdown speed, m/s")
    p.add_argument("--alpha", type=bounded(0.0, 90.0, unit="degrees"), required=True, metavar="DEG",
                   help="gait touchdown angle, degrees")
    p.add_argument("--policy", choices=tuple(HEXAPOD_POLICIES), default="deadbeat",
                   help="the landing-angle policy (fixed-beta: β = β*, only the touchdown timing and the stance "
                        "re-planned)")
    p.add_argument("--duration", type=bounded(0.0, MAX_DURATION, unit="s"), default=20.0, metavar="S",
                   help=f"simulated time, s (default 20, at most {MAX_DURATION:g})")
    p.add_argument("--terrain", type=bounded(0.0, MAX_FLOOR, open_lo=False, unit="m"), default=0.0, metavar="H",
                   help=f"rough floor: node heights uniform in ±H m on a 0.1 m grid (default 0: flat; at most "
                        f"{MAX_FLOOR:g})")
    p.add_argument("--seed", type=count(2**32 - 1, lo=0), default=0, metavar="S", help="floor seed (default 0)")
    p.add_argument("--floor-width", type=bounded(1.0, 200.0, unit="m"), metavar="M",
                   help="the rough floor's width, m (default 6 m or a fifth of the run's distance, whichever is "
                        "more; another width is another floor for each seed); a run that reaches its edge reports "
                        "left_floor")
    p.add_argument("--perceive", action="store_true",
                   help="the controller knows the floor height under the next footholds (terrain map)")
    p.add_argument("--closed-only", action="store_true", help="skip the open-loop run")
    p.add_argument("--map", choices=("template", "identified"), default="template",
                   help="the stride map the policy inverts: the gait's template (default) or a template "
                        "(the energy-regulated R-SLIP) identified from the robot's own strides (`rslip identify`; "
                        "identified here unless --identified gives its file); the stances are planned on the "
                        "template either way")
    p.add_argument("--identified", metavar="FILE.json",
                   help="with --map identified: the identified template written by `rslip identify --out`")
    p.add_argument("--max-hip-rate", type=_rate, metavar="DEG_PER_S",
                   help="fastest hip rate a re-planned swing may command, deg/s; faster swings fall back to the "
                        "nominal stride (default 1.5 x the export's peak; inf: no limit)")
    p.add_argument("--plot", metavar="FILE.png", help="draw both runs' body height, attitude, speed and the closed "
                                                     "loop's decisions against time")
    add_json(p)
    p.set_defaults(fn=cmd_control_hexapod)

    desc = ("survival of the simulated hexapod over a run against the rough floor's height, per controller "
            "(the open-loop export and the closed loops), over seeded floors; runs in parallel")
    p = sub.add_parser("survival-hexapod", help=desc, description=desc)
    p.add_argument("--robot", default="rhex2014", choices=ROBOTS, metavar="NAME",
                   help=f"robot preset: {', '.join(ROBOTS)}")
    p.add_argument("--model", "--template", dest="model", default="rslip", metavar="NAME",
                   help="the template: a model with a hip map and a robot mapping (default rslip)")
    p.add_argument("--speed", type=bounded(0.0, MAX_SPEED, unit="m/s"), default=1.5, metavar="M_PER_S",
                   help="gait touchdown speed, m/s (default 1.5)")
    p.add_argument("--alpha", type=bounded(0.0, 90.0, unit="degrees"), default=10.0, metavar="DEG",
                   help="gait touchdown angle, degrees (default 10)")
    p.add_argument("--duration", type=bounded(0.0, MAX_DURATION, unit="s"), default=20.0, metavar="S",
                   help=f"simulated time per run, s (default 20, at most {MAX_DURATION:g})")
    p.add_argument("--heights", type=_float_list("--heights", 0.0, MAX_FLOOR, "m"), required=True, metavar="H,H,...",
                   help=f"floor heights h, m, comma-separated (node heights uniform in ±h; 0 the flat floor; at most "
                        f"{MAX_FLOOR:g})")
    p.add_argument("--seeds", type=_seed_list, default=list(range(20)), metavar="A-B",
                   help="floor seeds, e.g. 0-19 (default) or 0,3,5")
    p.add_argument("--controllers", default="export,deadbeat", metavar="NAMES",
                   help="comma-separated: export, deadbeat, deadbeat-perceive (the next footholds known), "
                        "deadbeat-unlimited (no swing rate limit), linear, fixed-beta (default export,deadbeat)")
    p.add_argument("--map", choices=("template", "identified"), default="template",
                   help="the closed loop's return map (default template; identified: each closed loop NAME runs as "
                        "NAME-identified on the map of --identified)")
    p.add_argument("--identified", metavar="FILE.json",
                   help="the identified template written by `rslip identify --out` (with --map identified)")
    p.add_argument("--floor-width", type=bounded(1.0, 200.0, unit="m"), metavar="M",
                   help="the rough floor's width, m (default 6 m or a fifth of the run's distance, whichever is "
                        "more); a run that reaches its edge counts as left_floor, not survived")
    p.add_argument("--workers", type=count(256), metavar="N", help="worker processes (default: every core)")
    p.add_argument("--plot", metavar="FILE.png", help="draw the survival share against h, one line per controller")
    p.add_argument("--out", metavar="FILE.json", help="write the result there; each finished run is kept in "
                                                     "FILE.json.parts/ as it arrives")
    p.add_argument("--resume", action="store_true", help="reuse the finished runs of an interrupted --out sweep")
    add_json(p)
    p.set_defaults(fn=cmd_survival_hexapod)
