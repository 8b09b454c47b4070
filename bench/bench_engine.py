"""Benchmark: the batched stride engine against a careful scipy baseline, in one run.

Baseline: a hand-written float right-hand side (no CasADi), scipy ``solve_ivp`` with DOP853,
rtol = atol = 1e-10 and a terminal lift-off event, one stride at a time. The engine runs the
same strides (repeated ``--repeat`` times so that it works on a batch of realistic size). Both
give α' for every stride; the script checks they agree and prints the per-stride cost ratio,
then, in the same run: the end-to-end CLI ratio (``rslip steps-to-fall --model rslip --k 20 --v 2
--step 0.5 --json`` as a subprocess: wall time per simulated stride against the baseline's time
per stride, measured on the panel's own cells and on the random set), the wall time of
``rslip figure 5`` at 1° (24 panels, 198,744 cells, ≤ 24 strides each) and an estimate of the
machine's limit from the kernel's step counts and the right-hand side's operation count.

Side by side with a baseline checkout (default: ``git archive`` of BASELINE_REF, main before
issue 15, unpacked in a temporary folder; or ``--baseline DIR``, a checkout such as
``git worktree add /tmp/oldmain 7bb72e8``): the engine's CPU time per stance of this code and of
the baseline, each in its own worker process (PYTHONPATH = its checkout), on the same cells --
single strides at the stride tolerance and the steps-to-fall panel (k = 20 / 10, ṽ = 2, 1° grid,
cap 24) -- the two codes' runs interleaved round by round, best of ``--rounds`` (the median
too: on a loaded machine the best is the run least disturbed); the outputs are
checked byte for byte (a conservative model's results must not change). The non-conservative
models with their forces on (damped_rslip, clock_slip) are measured in this code beside them.

    python bench/bench_engine.py [--strides 400] [--repeat 50] [--no-cli] [--no-figure5] [--json]
                                 [--baseline DIR | --baseline-ref REF | --no-baseline] [--rounds 21]
"""
from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from rslip import maps
from rslip.engine import BatchEngine
from rslip.model import load
from rslip.paper.figures import figure5_settings
from rslip.params import Params
from rslip.status import Status

# --- the baseline: hand-written equations, independent of derive/ and generated/ ---------------


def rslip_rhs(p):
    m, g, r, l, kt = p
    phi0 = math.acos(l / (2 * r))

    def f(t, y):
        th, ph, thd, phd = y
        s, c = math.sin(ph - th), math.cos(ph - th)
        S, W = 1 + s, math.cos(ph) - math.sin(th)
        u = phd - thd
        Wd = -math.sin(ph) * phd - math.cos(th) * thd
        # T = m (r² S u² + r l W θ̇ u + ½ l² θ̇²) with u = φ̇ − θ̇ (eq. 9)
        Mpp = 2 * m * r * r * S
        Mpt = m * (-2 * r * r * S + r * l * W)
        Mtt = m * (2 * r * r * S - 2 * r * l * W + l * l)
        T_th = m * (-r * r * c * u * u - r * l * math.cos(th) * thd * u)
        T_ph = m * (r * r * c * u * u - r * l * math.sin(ph) * thd * u)
        V_th = m * g * (-r * c + l * math.cos(th))
        V_ph = -kt * (phi0 - ph) + m * g * r * c
        c_ph = m * (2 * r * r * c * u * u + r * l * Wd * thd)
        c_th = m * (-2 * r * r * c * u * u + r * l * Wd * (u - thd))
        b_th, b_ph = T_th - V_th - c_th, T_ph - V_ph - c_ph
        det = Mtt * Mpp - Mpt * Mpt
        return [thd, phd, (b_th * Mpp - Mpt * b_ph) / det, (Mtt * b_ph - Mpt * b_th) / det]

    def touchdown(v, a, b):
        th, ph = math.pi - phi0 - b, phi0
        s, c = math.sin(ph - th), math.cos(ph - th)
        J = np.array([[-r * (1 + s) - l * math.sin(th), r * (1 + s)], [-r * c + l * math.cos(th), r * c]])
        qd = np.linalg.solve(J, [v * math.cos(a), -v * math.sin(a)])
        return [th, ph, qd[0], qd[1]]

    def com(y):
        th, ph, thd, phd = y
        s, c = math.sin(ph - th), math.cos(ph - th)
        z = r + r * s + l * math.sin(th)
        xd = (-r * (1 + s) - l * math.sin(th)) * thd + r * (1 + s) * phd
        zd = (-r * c + l * math.cos(th)) * thd + r * c * phd
        return z, xd, zd

    def liftoff(t, y):
        return y[1] - phi0

    def legs(t, y):
        return min(1 + math.sin(y[1] - y[0]), math.sin(y[1]) + math.cos(y[0])) - 1e-7

    return f, touchdown, com, liftoff, legs, lambda b: r + r * math.sin(b)


def slip_rhs(p):
    m, g, l0, k = p

    def f(t, y):
        L, ps, Ld, psd = y
        return [Ld, psd, L * psd * psd - k / m * (L - l0) - g * math.sin(ps), -(2 * Ld * psd + g * math.cos(ps)) / L]

    def touchdown(v, a, b):
        # mass at (-l0 cos b, l0 sin b): L̇ = v·e_L, ψ̇ = v·e_ψ / l0
        vx, vz = v * math.cos(a), -v * math.sin(a)
        return [l0, b, -vx * math.cos(b) + vz * math.sin(b), (vx * math.sin(b) + vz * math.cos(b)) / l0]

    def com(y):
        L, ps, Ld, psd = y
        return (L * math.sin(ps), -Ld * math.cos(ps) + L * math.sin(ps) * psd,
                Ld * math.sin(ps) + L * math.cos(ps) * psd)

    def liftoff(t, y):
        return y[0] - l0

    def legs(t, y):
        return y[0] * math.sin(y[1]) / l0 - 1e-7

    return f, touchdown, com, liftoff, legs, lambda b: l0 * math.sin(b)


def dimensionless(name: str, k: float) -> Params:
    return Params.dimensionless(load(name), figure_k=k)


def baseline_stride(name, params, v, a, b):
    """α' of one stride (NaN on failure) by solve_ivp DOP853, rtol = atol = 1e-10."""
    p = params.vector(("m", "g", "r", "l", "k_t") if name == "rslip" else ("m", "g", "l0", "k"))
    f, touchdown, com, liftoff, legs, h_td = (rslip_rhs if name == "rslip" else slip_rhs)(p)
    liftoff.terminal, liftoff.direction = True, 1
    legs.terminal, legs.direction = True, -1
    sol = solve_ivp(f, (0, 10), touchdown(v, a, b), method="DOP853", rtol=1e-10, atol=1e-10,
                    events=[liftoff, legs])
    if not len(sol.t_events[0]):
        return math.nan
    z, xd, zd = com(sol.y_events[0][0])
    g = params.gravity
    h = h_td(b)
    if xd <= 0 or z + max(zd, 0) ** 2 / (2 * g) <= h:
        return math.nan
    return math.atan2(math.sqrt(zd * zd + 2 * g * (z - h)), xd)


def bench_model(name, k, n, repeat, rng):
    model, params = load(name), dimensionless(name, k)
    v = rng.uniform(1.5, 2.5, n)
    a = np.radians(rng.uniform(5, 85, n))
    b = np.radians(rng.uniform(5, 85, n))
    t0, c0 = time.perf_counter(), time.process_time()
    base = np.array([baseline_stride(name, params, v[i], a[i], b[i]) for i in range(n)])
    t_base, c_base = (time.perf_counter() - t0) / n, (time.process_time() - c0) / n
    eng = BatchEngine(model, params, threads=1)
    eng.strides(v[:4], a[:4], b[:4])  # load the compiled kernel before timing
    V, A, B = np.tile(v, repeat), np.tile(a, repeat), np.tile(b, repeat)
    t0, c0 = time.perf_counter(), time.process_time()
    r = eng.strides(V, A, B)
    t_eng, c_eng = (time.perf_counter() - t0) / V.size, (time.process_time() - c0) / V.size
    # every core: threads over lane blocks of one batch (the compiled call releases the GIL)
    t0 = time.perf_counter()
    r_all = BatchEngine(model, params).strides(V, A, B)
    t_all = (time.perf_counter() - t0) / V.size
    assert np.array_equal(r.status, r_all.status)
    ours = np.where(r.status == Status.OK, r.alpha_next, np.nan)[:n]
    both = np.isfinite(base) & np.isfinite(ours)
    same_outcome = float(np.mean(np.isfinite(base) == np.isfinite(ours)))
    c = r.counters
    return {"model": name, "k": k, "strides": n, "ok_strides": int(both.sum()),
            "max_alpha_difference_rad": float(np.abs(base[both] - ours[both]).max()),
            "same_outcome_share": same_outcome,
            "baseline_us_per_stride": t_base * 1e6, "engine_us_per_stride_one_core": t_eng * 1e6,
            "engine_us_per_stride_all_cores": t_all * 1e6, "ratio_one_core": t_base / t_eng,
            "ratio_all_cores": t_base / t_all, "baseline_cpu_us_per_stride": c_base * 1e6,
            "engine_cpu_us_per_stride_one_core": c_eng * 1e6, "ratio_cpu_one_core": c_base / c_eng,
            "rhs_evaluations_per_stance": c["rhs_evaluations"] / max(c["stances"], 1),
            "trial_steps_per_stance": c["trial_steps"] / max(c["stances"], 1),
            "accepted_steps_per_stance": c["accepted_steps"] / max(c["stances"], 1),
            "kernel": dict(eng.kernel.facts) if eng.kernel else None}


CLI = [sys.executable, "-m", "rslip.cli"]


def bench_cli(step, rng, n_base):
    """Wall time of the CLI panel (a subprocess) per simulated stride, and the baseline per stride
    on ``n_base`` random interior cells of the same panel (its first strides)."""
    args = ["steps-to-fall", "--model", "rslip", "--k", "20", "--v", "2", "--step", str(step), "--json",
            "--no-progress"]
    subprocess.run(CLI + args, capture_output=True, check=True)  # warm: the kernel's build is cached
    t0 = time.perf_counter()
    out = subprocess.run(CLI + args, capture_output=True, check=True, text=True)
    wall = time.perf_counter() - t0
    d = json.loads(out.stdout)
    t0 = time.perf_counter()
    subprocess.run(CLI + ["steps-to-fall", "--model", "rslip", "--k", "20", "--v", "2", "--step", "45", "--json",
                          "--no-progress"], capture_output=True, check=True)
    fixed = time.perf_counter() - t0
    params = dimensionless("rslip", 20.0)
    grid = np.radians(np.arange(step, 90, step))
    a, b = rng.choice(grid, n_base), rng.choice(grid, n_base)
    times = np.empty(n_base)
    for i in range(n_base):
        t0 = time.perf_counter()
        baseline_stride("rslip", params, 2.0, a[i], b[i])
        times[i] = time.perf_counter() - t0
    ok = BatchEngine(load("rslip"), params).strides(2.0, a, b).status == Status.OK
    t_base, t_easy = times.mean(), times[ok].mean()  # easy: the strides that lift off and fly
    per = wall / d["strides_simulated"]
    return {"step_deg": step, "wall_s": wall, "strides_simulated": d["strides_simulated"],
            "solver_s_reported": d["elapsed_s"], "cli_fixed_cost_s": fixed, "us_per_stride": per * 1e6,
            "baseline_us_per_stride_panel_cells": t_base * 1e6, "ratio_panel_cells": t_base / per,
            "baseline_us_per_stride_easy_cells": t_easy * 1e6, "ratio_easy_cells": t_easy / per,
            "easy_cells_sampled": int(ok.sum())}


def bench_vector_math(name, k, n=20000):
    """CPU time per stride of the kernel with vector math against the same kernel built scalar
    (plain libm, no -march=native), single strides at 1e-10, one thread, best of 3."""
    from rslip import compiled
    from rslip import kernel as kn
    m, params = load(name), dimensionless(name, k)
    eng = BatchEngine(m, params, threads=1)
    src, facts = kn.source(m, False)
    scalar = kn.Kernel(m, compiled.build_source(f"{name}_stance_kernel", src, compiled.compiler(),
                                                flags=kn.SCALAR_FLAGS, libs=("-lm",)), facts, False)
    rng = np.random.default_rng(5)
    v, a, b = rng.uniform(1.5, 2.5, n), np.radians(rng.uniform(5, 85, n)), np.radians(rng.uniform(5, 85, n))
    res = {}
    for build, ker in (("vector", eng.kernel), ("scalar", scalar)):
        best = math.inf
        for _ in range(3):
            c0 = time.process_time()
            out = ker.run(v, a, b, eng.p, eng.cfg(1), 1, threads=1)
            best = min(best, time.process_time() - c0)
        res[build] = (best / n * 1e6, out)
    ok = (res["vector"][1]["status"] == 0) & (res["scalar"][1]["status"] == 0)
    return {"model": name, "vectorised": bool(eng.kernel.vectorised), "vector_cpu_us": res["vector"][0],
            "scalar_cpu_us": res["scalar"][0], "speedup": res["scalar"][0] / res["vector"][0],
            "same_status": bool((res["vector"][1]["status"] == res["scalar"][1]["status"]).all()),
            "max_alpha_difference_rad": float(np.abs(res["vector"][1]["alpha_next"]
                                                     - res["scalar"][1]["alpha_next"])[ok].max())}


def bench_figure5():
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        subprocess.run(CLI + ["figure", "5", "--out", tmp, "--json", "--no-progress"], capture_output=True,
                       check=True)
        wall = time.perf_counter() - t0
    t0 = time.perf_counter()
    grid = maps.grid_deg(1.0)
    data = maps.steps_to_fall_many(figure5_settings(), alpha_deg=grid, beta_deg=grid, progress=False)
    compute = time.perf_counter() - t0
    return {"wall_s_cli": wall, "compute_s_in_process": compute,
            "stances": int(sum(d.attrs["strides_simulated"] for d in data))}


def limit(row, ghz=3.0, lanes=8):
    """Lower bound on the time per stride from the step counts and the RHS's operation count.

    Per lane and RHS evaluation: arithmetic at one 8-lane vector operation per cycle, each
    transcendental as a vector call of ~20 cycles per 8 lanes, the two divisions ~16 cycles per
    8 lanes (AVX-512 on this Xeon; stated, not measured); the DOP853 linear combinations
    (~66 multiply-adds per state component per step) are added per step.
    """
    f = row["kernel"]
    ops, trans = f["rhs_operations"], f["rhs_transcendentals"]
    cyc_rhs = (ops - trans) / lanes + trans * 20 / lanes + 2 * 16 / lanes
    cyc_step = 4 * 90 / lanes  # stage combinations and error norm, nx = 4
    cycles = row["rhs_evaluations_per_stance"] * cyc_rhs + row["trial_steps_per_stance"] * cyc_step
    return {"cycles_per_stance": cycles, "us_per_stance_one_core": cycles / (ghz * 1e3),
            "assumed_ghz": ghz, "vector_lanes": lanes}


# --- this code against a baseline checkout, side by side -----------------------------------------

#: main before issue 15 (forces beyond springs): the throughput the engine must keep within 10%
BASELINE_REF = "7bb72e8"
ROOT = Path(__file__).resolve().parent.parent
#: (label, model, dimensionless settings) of the side-by-side workloads; the last two: forces on
WORKLOADS = [("R-SLIP k̃10%=20", "rslip", {"figure_k": 20.0}), ("SLIP k̃=10", "slip", {"figure_k": 10.0})]
FORCED = [("damped R-SLIP k̃10%=20 c̃t=0.05 τ̃0=0.02", "damped_rslip",
           {"figure_k": 20.0, "ct_tilde": 0.05, "tau0_tilde": 0.02}),
          ("clock SLIP k̃=10 c̃=0.3 k̃p=0.5 ψc0=1.2 ω̃=2", "clock_slip",
           {"figure_k": 10.0, "c_tilde": 0.3, "kp_tilde": 0.5, "psi_c0": 1.2, "omega_tilde": 2.0})]


def _cells(kind: str, n: int):
    """The cells of a side-by-side job: ``strides``, n random single strides (seeded: the same in
    every worker), or ``panel``, the interior of the 1° (α, β) grid at ṽ = 2."""
    if kind == "strides":
        rng = np.random.default_rng(15)
        return (rng.uniform(1.5, 2.5, n), np.radians(rng.uniform(5, 85, n)), np.radians(rng.uniform(5, 85, n)), 1)
    A, B = np.meshgrid(np.radians(np.arange(1.0, 90.0)), np.radians(np.arange(1.0, 90.0)))
    return np.full(A.size, 2.0), A.ravel(), B.ravel(), 24


def worker() -> None:
    """A side-by-side worker: the rslip on its PYTHONPATH runs the jobs read from stdin (one JSON
    line each: model, params, kind, n), one thread; answers one JSON line per job with the CPU time,
    the stances and a SHA-256 of the outputs."""
    engines = {}
    for line in sys.stdin:
        job = json.loads(line)
        key = (job["model"], json.dumps(job["params"], sort_keys=True))
        if key not in engines:
            m = load(job["model"])
            engines[key] = BatchEngine(m, Params.dimensionless(m, **job["params"]), threads=1)
            engines[key].strides(2.0, np.radians([10.0, 30.0]), np.radians([55.0, 50.0]))  # build / load the kernel
        eng = engines[key]
        v, a, b, cap = _cells(job["kind"], job["n"])
        c0, t0 = time.process_time(), time.perf_counter()
        r = eng.run(v, a, b, cap=cap)
        cpu, wall = time.process_time() - c0, time.perf_counter() - t0
        digest = hashlib.sha256()
        for f in ("steps", "status", "alpha_next", "stance_time", "flight_time", "liftoff", "energy_rel_error",
                  "alpha_last"):
            digest.update(np.ascontiguousarray(getattr(r, f)).tobytes())
        print(json.dumps({"cpu_s": cpu, "wall_s": wall, "stances": int(r.stances), "cells": int(v.size),
                          "sha256": digest.hexdigest(), "rhs_evaluations": int(r.counters["rhs_evaluations"])}),
              flush=True)


class _Worker:
    """A worker process on the checkout ``root`` (its rslip and generated/ first on the path)."""

    def __init__(self, root: Path):
        env = {k: v for k, v in os.environ.items() if k != "RSLIP_GENERATED"}
        env["PYTHONPATH"] = str(root)
        self.root = root
        self.proc = subprocess.Popen([sys.executable, str(Path(__file__).resolve()), "--worker"], cwd=str(root),
                                     env=env, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)

    def run(self, job: dict) -> dict:
        assert self.proc.stdin is not None and self.proc.stdout is not None
        self.proc.stdin.write(json.dumps(job) + "\n")
        self.proc.stdin.flush()
        line = self.proc.stdout.readline()
        if not line:
            raise RuntimeError(f"the benchmark worker on {self.root} ended (exit {self.proc.wait()})")
        return json.loads(line)

    def close(self) -> None:
        assert self.proc.stdin is not None
        self.proc.stdin.close()
        self.proc.wait(timeout=60)


def _baseline_checkout(args, tmp: str) -> Path | None:
    """The baseline's folder: ``--baseline DIR``, or ``git archive`` of ``--baseline-ref`` in tmp."""
    if args.baseline:
        root = Path(args.baseline).resolve()
        if not (root / "rslip" / "engine.py").is_file():
            raise SystemExit(f"--baseline: {root} is not an rslip checkout (no rslip/engine.py)")
        return root
    root = Path(tmp) / "baseline"
    root.mkdir()
    try:
        archive = subprocess.run(["git", "-C", str(ROOT), "archive", args.baseline_ref], capture_output=True,
                                 check=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        raise SystemExit(f"--baseline-ref: cannot archive {args.baseline_ref!r} from {ROOT}: {e}") from None
    subprocess.run(["tar", "-x", "-C", str(root)], input=archive, check=True)
    return root


def side_by_side(args) -> dict:
    """CPU µs per stance of this code and of the baseline on the same jobs, interleaved, best of
    ``args.rounds``; then the forced models on this code."""
    jobs = [(label, {"model": m, "params": prm, "kind": kind, "n": args.side_strides})
            for label, m, prm in WORKLOADS for kind in ("strides", "panel")]
    forced = [(label, {"model": m, "params": prm, "kind": kind, "n": args.side_strides})
              for label, m, prm in FORCED for kind in ("strides", "panel")]
    with tempfile.TemporaryDirectory() as tmp:
        base_root = _baseline_checkout(args, tmp)
        new, old = _Worker(ROOT), _Worker(base_root)
        try:
            rows = []
            for label, job in jobs:
                times: dict[str, list[float]] = {"this": [], "baseline": []}
                res = {}
                for rnd in range(args.rounds):
                    # alternate which code runs first, so that neither always follows the other
                    order = (("this", new), ("baseline", old)) if rnd % 2 == 0 else (("baseline", old), ("this", new))
                    for who, w in order:
                        res[who] = w.run(job)
                        times[who].append(res[who]["cpu_s"] / res[who]["stances"])
                best = {k: min(t) for k, t in times.items()}
                med = {k: float(np.median(t)) for k, t in times.items()}
                rows.append({"workload": label, "kind": job["kind"], "cells": res["this"]["cells"],
                             "stances": res["this"]["stances"], "this_cpu_us_per_stance": best["this"] * 1e6,
                             "baseline_cpu_us_per_stance": best["baseline"] * 1e6,
                             "ratio_this_over_baseline": best["this"] / best["baseline"],
                             "median_ratio_this_over_baseline": med["this"] / med["baseline"],
                             "identical_outputs": res["this"]["sha256"] == res["baseline"]["sha256"],
                             "same_rhs_evaluations": (res["this"]["rhs_evaluations"]
                                                      == res["baseline"]["rhs_evaluations"])})
            forced_rows = []
            for label, job in forced:
                best_cpu, r = math.inf, {}
                for _ in range(args.rounds):
                    r = new.run(job)
                    best_cpu = min(best_cpu, r["cpu_s"] / r["stances"])
                forced_rows.append({"workload": label, "kind": job["kind"], "cells": r["cells"],
                                    "stances": r["stances"], "this_cpu_us_per_stance": best_cpu * 1e6,
                                    "rhs_evaluations_per_stance": r["rhs_evaluations"] / r["stances"]})
        finally:
            new.close()
            old.close()
    return {"baseline": args.baseline or f"git archive {args.baseline_ref}", "rounds": args.rounds,
            "conservative": rows, "forced": forced_rows}


def print_side_by_side(sb: dict) -> None:
    print(f"this code against the baseline ({sb['baseline']}), CPU µs per stance, one thread, best of "
          f"{sb['rounds']} interleaved rounds:")
    print(f"  {'workload':20s} {'job':8s} {'stances':>8s} {'this':>8s} {'baseline':>9s} {'ratio':>6s} "
          f"{'(medians)':>9s}  outputs")
    for r in sb["conservative"]:
        print(f"  {r['workload']:20s} {r['kind']:8s} {r['stances']:8d} {r['this_cpu_us_per_stance']:8.2f} "
              f"{r['baseline_cpu_us_per_stance']:9.2f} {r['ratio_this_over_baseline']:6.3f} "
              f"{r['median_ratio_this_over_baseline']:9.3f}  "
              f"{'identical' if r['identical_outputs'] else 'DIFFERENT'}")
    print("  forces on (this code only):")
    for r in sb["forced"]:
        print(f"  {r['workload']:42s} {r['kind']:8s} {r['stances']:8d} {r['this_cpu_us_per_stance']:8.2f} µs/stance, "
              f"{r['rhs_evaluations_per_stance']:.0f} RHS/stance")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--strides", type=int, default=400, help="strides per model for the baseline (default 400)")
    ap.add_argument("--repeat", type=int, default=50, help="engine batch = strides × repeat (default 50)")
    ap.add_argument("--no-figure5", action="store_true", help="skip the figure-5 wall time")
    ap.add_argument("--no-cli", action="store_true", help="skip the end-to-end CLI panel")
    ap.add_argument("--json", action="store_true")
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--baseline", metavar="DIR", help="a baseline checkout to run side by side (default: git archive "
                                                     "of --baseline-ref in a temporary folder)")
    g.add_argument("--baseline-ref", default=BASELINE_REF, metavar="REF",
                   help=f"the git revision of the baseline (default {BASELINE_REF}: main before issue 15)")
    g.add_argument("--no-baseline", action="store_true", help="skip the side-by-side comparison")
    ap.add_argument("--rounds", type=int, default=21, help="interleaved rounds of the side-by-side jobs (default 21)")
    ap.add_argument("--side-strides", type=int, default=20000,
                    help="random single strides per side-by-side job (default 20000)")
    ap.add_argument("--side-only", action="store_true", help="only the side-by-side comparison")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        worker()
        return 0
    if args.side_only:
        sb = side_by_side(args)
        print(json.dumps(sb, indent=2)) if args.json else print_side_by_side(sb)
        return _side_by_side_status(sb)
    rng = np.random.default_rng(2014)
    rows = [bench_model(m, k, args.strides, args.repeat, rng) for m, k in (("rslip", 20.0), ("slip", 10.0))]
    out = {"machine_cores": os.cpu_count(), "per_stride": rows, "limit": [limit(r) for r in rows],
           "vector_math": [bench_vector_math(m, k) for m, k in (("rslip", 20.0), ("slip", 10.0))]}
    if not args.no_cli:
        out["cli"] = [bench_cli(s, rng, args.strides) for s in (0.5, 1.0)]
        for c in out["cli"]:
            c["ratio_random_set"] = rows[0]["baseline_us_per_stride"] / c["us_per_stride"]
    if not args.no_figure5:
        out["figure5_1deg"] = bench_figure5()
    if not args.no_baseline:
        out["side_by_side"] = side_by_side(args)
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(f"{'model':6s} {'strides':>7s} {'scipy µs':>9s} {'engine µs 1 core':>17s} {'ratio':>6s} "
              f"{'engine µs all cores':>20s} {'ratio':>6s} {'max |Δα|':>9s} {'RHS/stance':>10s} {'limit µs':>8s}")
        for r, lim in zip(rows, out["limit"]):
            print(f"{r['model']:6s} {r['strides']:7d} {r['baseline_us_per_stride']:9.0f} "
                  f"{r['engine_us_per_stride_one_core']:17.2f} {r['ratio_one_core']:6.0f} "
                  f"{r['engine_us_per_stride_all_cores']:20.2f} {r['ratio_all_cores']:6.0f} "
                  f"{r['max_alpha_difference_rad']:9.1e} {r['rhs_evaluations_per_stance']:10.0f} "
                  f"{lim['us_per_stance_one_core']:8.2f}")
            print(f"{'':6s} CPU time: scipy {r['baseline_cpu_us_per_stride']:.0f} µs, engine 1 core "
                  f"{r['engine_cpu_us_per_stride_one_core']:.2f} µs: {r['ratio_cpu_one_core']:.0f}x; "
                  f"{r['accepted_steps_per_stance']:.1f} accepted of {r['trial_steps_per_stance']:.1f} trial steps "
                  f"per stance; RHS {r['kernel']['rhs_operations']} operations, "
                  f"{r['kernel']['rhs_transcendentals']} transcendental, {r['kernel']['rhs_hoisted_values']} hoisted")
        for vm in out["vector_math"]:
            print(f"{vm['model']:6s} kernel with vector math {vm['vector_cpu_us']:.2f} µs, scalar libm "
                  f"{vm['scalar_cpu_us']:.2f} µs CPU per stride: {vm['speedup']:.1f}x (same outcomes: "
                  f"{vm['same_status']}, max |Δα| {vm['max_alpha_difference_rad']:.1e})")
        for c in out.get("cli", []):
            print(f"CLI rslip k=20 v=2 step {c['step_deg']}°: {c['wall_s']:.2f} s wall ({c['cli_fixed_cost_s']:.2f} s "
                  f"for a 3x3 grid), {c['strides_simulated']} strides, {c['us_per_stride']:.2f} µs/stride; "
                  f"scipy on the panel's cells {c['baseline_us_per_stride_panel_cells']:.0f} µs: "
                  f"{c['ratio_panel_cells']:.0f}x; on its easy cells (lift-off and flight) "
                  f"{c['baseline_us_per_stride_easy_cells']:.0f} µs: {c['ratio_easy_cells']:.0f}x; "
                  f"on the random set: {c['ratio_random_set']:.0f}x")
        if "figure5_1deg" in out:
            f5 = out["figure5_1deg"]
            print(f"figure 5 at 1°: {f5['wall_s_cli']:.1f} s wall (rslip figure 5, with plots), "
                  f"{f5['compute_s_in_process']:.1f} s computing in process, {f5['stances']} stances, "
                  f"{os.cpu_count()} cores")
        if "side_by_side" in out:
            print_side_by_side(out["side_by_side"])
    bad = [r for r in rows if r["max_alpha_difference_rad"] > 1e-7 or r["same_outcome_share"] < 0.98]
    return 1 if bad or ("side_by_side" in out and _side_by_side_status(out["side_by_side"])) else 0


def _side_by_side_status(sb: dict) -> int:
    """1 when a conservative model's outputs changed or its throughput is more than 10% below the baseline's."""
    return int(any(not r["identical_outputs"] or r["ratio_this_over_baseline"] > 1.1 for r in sb["conservative"]))


if __name__ == "__main__":
    sys.exit(main())
