"""Benchmark: warm-started fixed-point solves (collocation NLP, IPOPT) against shooting, and the
wall time of figure 9's sweep (and, with --figure7, figure 7's full sweep with what mesh
refinement costs), in one run.

A warm start re-solves the fixed point after a small change of the given angle, from the last
solution and its mesh (the continuation use case). The baseline is shooting: Brent's method on
the accurate stride over a ±3° bracket around the known solution (a favourable baseline: no
scan). "NLP ms" is IPOPT's time; "+checks ms" adds the re-simulation with the accurate stride,
the exact slope and any refinement.

    python bench/bench_fixedpoints.py [--solves 40] [--no-figure9] [--figure7] [--json]
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

from rslip import collocation as co
from rslip.model import load
from rslip.paper.figures import figure7, figure9
from rslip.params import Params
from rslip.shooting import alpha_next


def bench(name, k, v, beta_deg, alpha_guess_deg, n):
    model = load(name)
    prm = Params.dimensionless(model, figure_k=k)
    start = co.solve(model, prm, v, beta=math.radians(beta_deg), guess_alpha=math.radians(alpha_guess_deg))
    assert start.success, start.status
    cur, nlp_times, total_times, iters = start, [], [], []
    betas = math.radians(beta_deg) + np.radians(np.linspace(0.01, 0.4, n))
    for b in betas:
        t0 = time.perf_counter()
        sol = co.solve(model, prm, v, beta=b, guess_alpha=cur.point.alpha, warm=cur)
        total_times.append(time.perf_counter() - t0)
        assert sol.success, sol.status
        nlp_times.append(sol.solve_seconds)
        iters.append(sol.iterations)
        cur = sol
    t0 = time.perf_counter()
    for b in betas[: max(5, n // 4)]:
        a0 = cur.point.alpha
        brentq(lambda a: alpha_next(model, prm, v, a, b) - a, a0 - math.radians(3), a0 + math.radians(3), xtol=1e-12)  # noqa: B023 called within its iteration
    shoot = (time.perf_counter() - t0) / max(5, n // 4)
    return {"model": name, "k": k, "v": v, "solves": n, "nlp_ms_median": 1e3 * float(np.median(nlp_times)),
            "nlp_ms_max": 1e3 * float(np.max(nlp_times)), "with_checks_ms_median": 1e3 * float(np.median(total_times)),
            "iterations_median": float(np.median(iters)), "shooting_ms": 1e3 * shoot,
            "ratio_shooting_over_nlp": shoot / float(np.median(nlp_times))}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--solves", type=int, default=40)
    ap.add_argument("--no-figure9", action="store_true")
    ap.add_argument("--figure7", action="store_true", help="also time figure 7's sweep (β every 1°, minutes)")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    rows = [bench("rslip", 20.0, 2.0, 55.0, 9.3, args.solves), bench("slip", 10.0, 2.0, 50.0, 9.3, args.solves)]
    out = {"warm_started": rows}
    if not args.no_figure9:
        with tempfile.TemporaryDirectory() as tmp:
            out["figure9_seconds"] = figure9(Path(tmp), step=2.0, progress=False).seconds
    if args.figure7:
        with tempfile.TemporaryDirectory() as tmp:
            res = figure7(Path(tmp), step=1.0, progress=False)
        tot = {k: int(sum(int(r[k][0]) for r in res.data)) for k in ("seeds", "collocation", "shooting", "failed")}
        out["figure7"] = {"seconds": res.seconds, **tot,
                          "solver_seconds": float(sum(r["seconds"][0] for r in res.data)),
                          "refine_seconds": float(sum(r["refine_seconds"][0] for r in res.data))}
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(f"{'model':6s} {'NLP ms (median/max)':>20s} {'+checks ms':>11s} {'iters':>6s} "
              f"{'shooting ms':>12s} {'ratio':>6s}")
        for r in rows:
            print(f"{r['model']:6s} {r['nlp_ms_median']:9.1f} / {r['nlp_ms_max']:7.1f} "
                  f"{r['with_checks_ms_median']:11.1f} "
                  f"{r['iterations_median']:6.0f} {r['shooting_ms']:12.1f} {r['ratio_shooting_over_nlp']:6.1f}")
        if "figure9_seconds" in out:
            print(f"figure 9 sweep (2° precision, 2 × 99 settings): {out['figure9_seconds']:.1f} s wall")
        if "figure7" in out:
            f7 = out["figure7"]
            print(f"figure 7 sweep (β every 1°, 36 settings): {f7['seconds']:.1f} s wall; {f7['seeds']} seeds: "
                  f"{f7['collocation']} collocation, {f7['shooting']} shooting fallback, {f7['failed']} failed; "
                  f"solver {f7['solver_seconds']:.1f} s of which refinement {f7['refine_seconds']:.1f} s "
                  "(summed over workers)")
    return 0 if all(r["nlp_ms_median"] < 20 for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
