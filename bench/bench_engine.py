"""Benchmark: the batched stride engine against a careful scipy baseline, in one run.

Baseline: a hand-written float right-hand side (no CasADi), scipy ``solve_ivp`` with DOP853,
rtol = atol = 1e-10 and a terminal lift-off event, one stride at a time. The engine runs the
same strides (repeated ``--repeat`` times so that it works on a batch of realistic size). Both
give α' for every stride; the script checks they agree and prints the per-stride cost ratio,
then the wall time of the whole figure-5 set at 1° (24 panels, 198,744 cells, ≤ 24 strides
each) on every core.

    python bench/bench_engine.py [--strides 400] [--repeat 25] [--no-figure5] [--json]
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

from rslip.engine import BatchEngine
from rslip.model import load
from rslip.params import Params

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
    model = load(name)
    params = Params.dimensionless(model, figure_k=k)
    v = rng.uniform(1.5, 2.5, n)
    a = np.radians(rng.uniform(5, 85, n))
    b = np.radians(rng.uniform(5, 85, n))
    t0 = time.perf_counter()
    base = np.array([baseline_stride(name, params, v[i], a[i], b[i]) for i in range(n)])
    t_base = (time.perf_counter() - t0) / n
    eng = BatchEngine(model, params)
    eng.strides(v[:4], a[:4], b[:4])  # load the compiled kernels before timing
    t0 = time.perf_counter()
    r = eng.strides(np.tile(v, repeat), np.tile(a, repeat), np.tile(b, repeat))
    t_eng = (time.perf_counter() - t0) / (n * repeat)
    # every core, as the maps run it by default (threads: the compiled kernels release the GIL)
    from rslip import sweep
    V, A, B = np.tile(v, repeat), np.tile(a, repeat), np.tile(b, repeat)
    step = int(math.ceil(V.size / sweep.default_workers()))  # one chunk per core
    chunks = [sweep.Chunk(i, _engine_chunk, (model, params, V[s:s + step], A[s:s + step], B[s:s + step]))
              for i, s in enumerate(range(0, V.size, step))]
    t0 = time.perf_counter()
    sweep.run(chunks, threads=True, progress=False)
    t_all = (time.perf_counter() - t0) / V.size
    ours = np.where(r.status == 0, r.alpha_next, np.nan)[:n]
    both = np.isfinite(base) & np.isfinite(ours)
    same_outcome = float(np.mean(np.isfinite(base) == np.isfinite(ours)))
    return {"model": name, "k": k, "strides": n, "ok_strides": int(both.sum()),
            "max_alpha_difference_rad": float(np.abs(base[both] - ours[both]).max()),
            "same_outcome_share": same_outcome,
            "baseline_us_per_stride": t_base * 1e6, "engine_us_per_stride_one_core": t_eng * 1e6,
            "engine_us_per_stride_all_cores": t_all * 1e6, "ratio_one_core": t_base / t_eng,
            "ratio_all_cores": t_base / t_all}


def _engine_chunk(model, params, v, a, b):
    return {"status": BatchEngine(model, params).strides(v, a, b).status}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--strides", type=int, default=400, help="strides per model for the baseline (default 400)")
    ap.add_argument("--repeat", type=int, default=50, help="engine batch = strides × repeat (default 50)")
    ap.add_argument("--no-figure5", action="store_true", help="skip the figure-5 wall time")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    rng = np.random.default_rng(2014)
    rows = [bench_model(m, k, args.strides, args.repeat, rng) for m, k in (("rslip", 20.0), ("slip", 10.0))]
    out = {"machine_cores": os.cpu_count(), "per_stride": rows}
    if not args.no_figure5:
        from pathlib import Path
        import tempfile
        from rslip.figures import figure5
        with tempfile.TemporaryDirectory() as tmp:
            res = figure5(Path(tmp), step=1.0, progress=False)
        out["figure5_1deg_seconds"] = res.seconds
        out["figure5_stances"] = int(sum(d.attrs["strides_simulated"] for d in res.data))
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(f"{'model':6s} {'strides':>7s} {'scipy µs':>9s} {'engine µs 1 core':>17s} {'ratio':>6s} "
              f"{'engine µs all cores':>20s} {'ratio':>6s} {'max |Δα|':>9s}")
        for r in rows:
            print(f"{r['model']:6s} {r['strides']:7d} {r['baseline_us_per_stride']:9.0f} "
                  f"{r['engine_us_per_stride_one_core']:17.1f} {r['ratio_one_core']:6.0f} "
                  f"{r['engine_us_per_stride_all_cores']:20.1f} {r['ratio_all_cores']:6.0f} "
                  f"{r['max_alpha_difference_rad']:9.1e}")
        if "figure5_1deg_seconds" in out:
            print(f"figure 5 at 1°: {out['figure5_1deg_seconds']:.1f} s wall, {out['figure5_stances']} stances, "
                  f"{os.cpu_count()} cores")
    bad = [r for r in rows if r["max_alpha_difference_rad"] > 1e-7 or r["same_outcome_share"] < 0.98]
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
