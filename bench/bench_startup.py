"""Start-up of the command line against its floor: ``python -c "import numpy, casadi"``.

Runs the baseline and each command alternately (the machine is shared and noisy), ``--repeat``
times, and reports the median wall time of each and the ratio of medians. Target: at most 1.5.

    python bench/bench_startup.py [--repeat 15] [--json]
"""
from __future__ import annotations

import argparse
import json
import shutil
import statistics
import subprocess
import sys
import time

BASELINE = [sys.executable, "-c", "import numpy, casadi"]
RSLIP = shutil.which("rslip")
COMMANDS = {
    "rslip --help": ["--help"],
    "rslip params --model slip --k 10 --json": ["params", "--model", "slip", "--k", "10", "--json"],
}


def wall(cmd) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=15, help="runs of each command (default 15)")
    ap.add_argument("--json", action="store_true", help="print the result as JSON")
    args = ap.parse_args()
    prefix = [RSLIP] if RSLIP else [sys.executable, "-m", "rslip.cli"]
    for cmd in [BASELINE, *(prefix + a for a in COMMANDS.values())]:
        wall(cmd)  # warm the file cache and the compile cache
    times = {"baseline": [], **{k: [] for k in COMMANDS}}
    for _ in range(args.repeat):
        times["baseline"].append(wall(BASELINE))
        for name, a in COMMANDS.items():
            times[name].append(wall(prefix + a))
    base = statistics.median(times["baseline"])
    rows = {name: {"median_s": statistics.median(t), "ratio": statistics.median(t) / base}
            for name, t in times.items()}
    if args.json:
        print(json.dumps({"baseline": " ".join(BASELINE[1:]), "repeat": args.repeat, "results": rows}, indent=2))
    else:
        print(f"baseline `python -c \"import numpy, casadi\"`: {1e3 * base:.0f} ms (median of {args.repeat})")
        for name, r in rows.items():
            if name != "baseline":
                print(f"{name:45s} {1e3 * r['median_s']:6.0f} ms  {r['ratio']:.2f}x the baseline")
    return 0


if __name__ == "__main__":
    sys.exit(main())
