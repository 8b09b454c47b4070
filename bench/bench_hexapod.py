"""Benchmark: the simulated hexapod, today's code against the baseline, in one run.

The run of issue 17: the rslip gait at 1.5 m/s, α = 10° (``export_gait(..., cycles=2)``), 20 s
of simulated time, open loop (``rslip.feedback.simulate_open_loop``, as ``rslip control-hexapod``
runs it), on the flat floor and (``--terrain H --seed S``) on a rough floor; with ``--closed``
also the closed loop (deadbeat); ``--all`` runs every row (open and closed loop, flat and ±4 mm)
and says for each whether it reaches REAL_TIME_GOAL. Each code runs in its own worker process
(PYTHONPATH = its checkout), the two interleaved round by round (best of ``--rounds``: on a loaded machine the
best is the run least disturbed). The time is the worker's CPU time of the simulation alone
(one core: the simulator is single-threaded), so the real-time factor is simulated time / CPU
time; the wall time is printed beside it.

Baseline: ``git archive`` of BASELINE_REF (main before issue 17: 80 capsules per arc, a 0.2 ms
step, the hip command set from Python before every physics step) unpacked in a temporary
folder, or ``--baseline DIR``. Both codes get the same rough floor (the same seed and a 6 m
width: the baseline's default floor was 1 m wide, which its robot stepped off near 14 s).

The closed loop's controller changed after the speed-up (issue 17: the placeholder swing re-timed
to the robot's predicted flight, ``TemplateController.retime_placeholder``, docs/control.md
"Struck strides"): the summary against the baseline is checked on today's code with the old
timing (``new``: the same controller, faster), and today's default controller (``retimed``) is
timed beside it; a closed-loop row reaches the goal when both do.

Tolerance (stated in docs/control.md): the summary is unchanged when the fall verdict is the
same, the mean speed is within 1 % and the flight share within 0.02 (absolute; table 4's
robots: 0.242 ± 0.073).

    python bench/bench_hexapod.py [--duration 20] [--rounds 1] [--terrain 0.004 --seed 0] [--closed | --all]
                                  [--baseline DIR | --baseline-ref REF] [--json]
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BASELINE_REF = "c1b9476"
#: the stated tolerance: speed (relative), flight share (absolute)
SPEED_TOL, SHARE_TOL = 0.01, 0.02
#: the acceptance (issue 17): at least this many times real time on one core, every row
REAL_TIME_GOAL = 10.0
#: the rough floor of ``--all``, m
ALL_TERRAIN = 0.004
KEYS = ("fell", "fall_time", "mean_speed", "flight_share", "lateral_drift", "pitch_std_deg")

WORKER = r"""
import json, math, sys, time
from rslip import feedback as FB
from rslip.export import export_gait
from rslip.hexapod.terrain import rough_floor
from rslip.model import load
from rslip.robot import robot
dur, h, seed, loop, retime = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3]), sys.argv[4], sys.argv[5]
FB.TemplateController.retime_placeholder = retime == "1"   # an unused attribute on the baseline's code
gait = export_gait(load("rslip"), robot("rhex2014"), 1.5, math.radians(10), cycles=2)
floor = rough_floor(h, seed=seed, length=max(40.0, 2.5 * 1.5 * dur), width=6.0) if h > 0 else None
c0, w0 = time.process_time(), time.perf_counter()
if loop == "open":
    s = FB.simulate_open_loop(gait, dur, floor=floor).summary
else:
    s = FB.simulate_closed_loop(gait, dur, floor=floor).run.summary
cpu, wall = time.process_time() - c0, time.perf_counter() - w0
keys = ("fell", "fall_time", "left_floor", "duration", "mean_speed", "flight_share", "lateral_drift", "yaw_end_deg",
        "pitch_std_deg", "timestep")
out = {k: s.get(k) for k in keys}
out.update(cpu=cpu, wall=wall)
print(json.dumps(out, default=lambda x: None if x != x else x))
"""


def _baseline(args) -> tuple[Path, tempfile.TemporaryDirectory | None]:
    if args.baseline:
        return Path(args.baseline), None
    tmp = tempfile.TemporaryDirectory(prefix="rslip-hexapod-baseline-")
    arc = subprocess.run(["git", "-C", str(ROOT), "archive", args.baseline_ref], check=True, capture_output=True)
    subprocess.run(["tar", "-x", "-C", tmp.name], input=arc.stdout, check=True)
    return Path(tmp.name), tmp


def _work(checkout: Path, args, loop: str, terrain: float, retime: bool = False) -> dict:
    env = {**os.environ, "PYTHONPATH": str(checkout), "OMP_NUM_THREADS": "1"}
    r = subprocess.run([sys.executable, "-c", WORKER, str(args.duration), str(terrain), str(args.seed), loop,
                        "1" if retime else "0"],
                       env=env, capture_output=True, text=True, cwd=tempfile.gettempdir())
    if r.returncode:
        raise SystemExit(f"worker ({checkout}) failed:\n{r.stderr[-2000:]}")
    return json.loads(r.stdout.strip().splitlines()[-1])


def _same(old: dict, new: dict) -> bool:
    if old["fell"] != new["fell"]:
        return False
    if old["fell"]:
        return True
    return (abs(new["mean_speed"] / old["mean_speed"] - 1) <= SPEED_TOL
            and abs(new["flight_share"] - old["flight_share"]) <= SHARE_TOL)


def _row(args, base: Path, terrain: float, loop: str) -> dict:
    """One row: the baseline and today's code interleaved round by round, the best CPU time of each."""
    best: dict = {}
    runs = [("baseline", base, False), ("new", ROOT, False)] + ([("retimed", ROOT, True)] if loop == "closed" else [])
    for _ in range(args.rounds):
        for name, checkout, retime in runs:
            r = _work(checkout, args, loop, terrain, retime)
            if name not in best or r["cpu"] < best[name]["cpu"]:
                best[name] = r
    for r in best.values():
        r["real_time_factor"] = r["duration"] / r["cpu"]
    best["speedup"] = best["baseline"]["cpu"] / best["new"]["cpu"]
    best["within_tolerance"] = _same(best["baseline"], best["new"])
    best["real_time_goal"] = all(best[n]["real_time_factor"] >= REAL_TIME_GOAL for n, _, _ in runs if n != "baseline")
    return best


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=20.0, help="simulated time, s (default 20)")
    ap.add_argument("--rounds", type=int, default=1, help="rounds, best of (default 1)")
    ap.add_argument("--terrain", type=float, default=0.0, help="rough floor ±H m (default 0: flat)")
    ap.add_argument("--seed", type=int, default=0, help="floor seed")
    ap.add_argument("--closed", action="store_true", help="also the closed loop (deadbeat)")
    ap.add_argument("--all", action="store_true",
                    help=f"every row: open and closed loop, flat and rough (±{ALL_TERRAIN:g} m unless --terrain)")
    ap.add_argument("--baseline", metavar="DIR", help="a checkout of the baseline")
    ap.add_argument("--baseline-ref", default=BASELINE_REF, help=f"git ref of the baseline (default {BASELINE_REF})")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    if args.all:
        rough = args.terrain or ALL_TERRAIN
        rows = [(h, loop) for h in (0.0, rough) for loop in ("open", "closed")]
    else:
        rows = [(args.terrain, loop) for loop in (("open", "closed") if args.closed else ("open",))]
    base, tmp = _baseline(args)
    results: list = []
    try:
        for terrain, loop in rows:
            results.append({"terrain": terrain, "loop": loop, **_row(args, base, terrain, loop)})
    finally:
        if tmp is not None:
            tmp.cleanup()
    out = {"duration": args.duration, "seed": args.seed, "baseline_ref": args.baseline_ref,
           "tolerance": {"speed_rel": SPEED_TOL, "flight_share_abs": SHARE_TOL}, "real_time_goal": REAL_TIME_GOAL,
           "load": os.getloadavg(), "results": results}
    if args.json:
        print(json.dumps(out, indent=1))
        return 0
    print(f"hexapod, rslip gait 1.5 m/s, alpha 10°, {args.duration:g} s; load {os.getloadavg()[0]:.2f}")
    for best in results:
        floor = "flat" if not best["terrain"] else f"±{best['terrain']:g} m, seed {args.seed}"
        print(f"{best['loop']} loop, floor {floor}:")
        print(f"  {'':10s} {'cpu s':>7s} {'wall s':>7s} {'x real':>7s} " + " ".join(f"{k:>14s}" for k in KEYS))
        for name in ("baseline", "new", "retimed"):
            if name not in best:
                continue
            r = best[name]
            vals = " ".join(f"{'-' if r[k] is None else (f'{r[k]:.4f}' if isinstance(r[k], float) else str(r[k])):>14}"
                            for k in KEYS)
            print(f"  {name:10s} {r['cpu']:7.2f} {r['wall']:7.2f} {r['real_time_factor']:7.1f} {vals}")
        print(f"  speed-up {best['speedup']:.1f}x; summary within tolerance (fall same, speed ±{100 * SPEED_TOL:g} %, "
              f"flight share ±{SHARE_TOL:g}): {'yes' if best['within_tolerance'] else 'NO'}; "
              f"≥ {REAL_TIME_GOAL:g}x real time: {'yes' if best['real_time_goal'] else 'NO'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
