"""Benchmark: a legged model's steps-to-fall grid on the batched legged engine against the accurate
multi-phase stride, in one run.

The grid: the bipedal SLIP walking (k = 20 kN/m, m = 80 kg, l0 = 1 m, E = 820 J; issue 16's
example) over VLO height z × angle of attack α0 at ż = 0, cap 24 steps; the damped and torqued
bipedal SLIP walking (the same legs with c = 50 N s/m and τ_h = 4 N m; a free VLO, no energy)
over the same axes at ż = 0.025 m/s, ẋ = 1.11 m/s (near its gait); and the bounding
quadruped's apex (k̃ = 20, d = 0.85, J̃ = 0.8, E = 2.2) over pitch rate × angle of attack. All
through :func:`rslip.section_grids.steps_to_fall` on one worker: the engine (``workers=1``, its
chunks on one thread) on the whole grid, the accurate stride (``accurate=True``) on every
``--every``-th cell of it (the same cells). The script checks that the steps and reasons agree on
the common cells and prints each path's CPU time per cell and their ratio (cells per second,
engine / accurate), best of ``--rounds`` for the engine.

Then the accuracy of single section maps: ``--cells`` random section states per setting (the
walking biped's VLO, the running biped's apex at k̃ = 25, E = 2 m g l0, the quadruped's apex, the
damped walking biped's free VLO; the ranges of tests/test_legged_engine.py and
tests/test_legged_engine_forces.py), each on the engine and on the accurate stride: the share
with the same status and the same phase ends, and the largest difference of the next section
state (in length scales, speed scales and rad) and of the period (relative); the engine at
``--tol`` (default its own, rtol = atol = 1e-12). With ``--steps-cells N``, also steps-to-fall
(cap 24) from the first N of those states on both: the shares with the same steps and reason.

    python bench/bench_legged_engine.py [--every 5] [--rounds 3] [--cells 60] [--tol 1e-12]
                                        [--steps-cells 0] [--json]
"""
from __future__ import annotations

import argparse
import json
import math
import time

import numpy as np

from rslip import legged, section_grids, sections
from rslip.legged_engine import LeggedEngine
from rslip.params import Params


def settings():
    b = legged.load("bipedal_slip")
    q = legged.load("bounding_quadruped")
    d = legged.load("damped_bipedal_slip")
    return {
        "bipedal_slip walking (vlo: z x beta)": (
            b, Params.of(b, m=80, g=9.81, l0=1, k=2e4, alpha0=math.radians(69)), "vlo", 820.0,
            {"z": np.linspace(0.95, 1.0, 26), "beta": np.linspace(66.0, 72.0, 7)}, {"z_dot": 0.0}),
        "damped_bipedal_slip walking (free vlo: z x beta)": (
            d, Params.of(d, m=80, g=9.81, l0=1, k=2e4, alpha0=math.radians(69), c=50.0, tau_h=4.0), "vlo", None,
            {"z": np.linspace(0.95, 1.0, 26), "beta": np.linspace(66.0, 72.0, 7)}, {"z_dot": 0.025, "x_dot": 1.11}),
        "bounding_quadruped (apex: pitch_dot x beta)": (
            q, Params.dimensionless(q, k_tilde=20.0, d=0.85, J_tilde=0.8, alpha_hind=math.radians(72.0546),
                                    alpha_front=math.radians(72.0546)), "apex", 2.2,
            {"pitch_dot": np.linspace(-0.8, 0.0, 26), "beta": np.linspace(70.0, 74.0, 5)}, {"z": 1.0, "pitch": 0.0}),
    }


def cpu(fn):
    t0 = time.process_time()
    out = fn()
    return time.process_time() - t0, out


def bench(name, model, params, section, energy, axes, state, every: int, rounds: int) -> dict:
    kw = dict(state=state, cap=24, workers=1, progress=False)
    times = []
    for _ in range(rounds):
        t, fast = cpu(lambda: section_grids.steps_to_fall(model, params, section, energy, axes=axes, **kw))
        times.append(t)
    t_fast = min(times)
    n_fast = fast.steps.size
    # the accurate stride on every `every`-th cell along the first axis, all of the second
    first, second = list(axes)
    sub = {first: axes[first][::every], second: axes[second]}
    t_acc, ref = cpu(lambda: section_grids.steps_to_fall(model, params, section, energy, axes=sub, accurate=True,
                                                         **kw))
    n_acc = ref.steps.size
    common = fast.isel({first: slice(None, None, every)})
    same_steps = int((common.steps.values == ref.steps.values).sum())
    same_reason = int((common.reason.values == ref.reason.values).sum())
    per_fast, per_acc = t_fast / n_fast, t_acc / n_acc
    return {"grid": name, "cells_engine": n_fast, "cells_accurate": n_acc, "engine_cpu_s": t_fast,
            "accurate_cpu_s": t_acc, "engine_ms_per_cell": 1e3 * per_fast, "accurate_ms_per_cell": 1e3 * per_acc,
            "ratio_cells_per_s": per_acc / per_fast, "same_steps": same_steps, "same_reason": same_reason,
            "maps_engine": int(fast.attrs["maps_simulated"]),
            "mean_steps_engine": float(fast.steps.values.mean())}


def random_settings():
    b = legged.load("bipedal_slip")
    q = legged.load("bounding_quadruped")
    d = legged.load("damped_bipedal_slip")
    a = math.radians(72.0546)
    return {
        "walking biped (vlo)": (b, Params.of(b, m=80, g=9.81, l0=1, k=2e4, alpha0=math.radians(69)), "vlo", 820.0,
                                lambda rng, n: np.c_[rng.uniform(0.95, 1.0, n), rng.uniform(-0.3, 0.3, n)]),
        "running biped (apex)": (b, Params.dimensionless(b, k_tilde=25.0, alpha0=math.radians(69)), "apex", 2.0,
                                 lambda rng, n: np.c_[rng.uniform(0.9, 1.4, n)]),
        "bounding quadruped (apex)": (
            q, Params.dimensionless(q, k_tilde=20.0, d=0.85, J_tilde=0.8, alpha_hind=a, alpha_front=a), "apex", 2.2,
            lambda rng, n: np.c_[rng.uniform(0.95, 1.1, n), rng.uniform(-0.1, 0.1, n), rng.uniform(-0.8, 0.0, n)]),
        "damped walking biped (free vlo)": (
            d, Params.of(d, m=80, g=9.81, l0=1, k=2e4, alpha0=math.radians(69), c=50.0, tau_h=4.0), "vlo", None,
            lambda rng, n: np.c_[rng.uniform(0.95, 1.0, n), rng.uniform(-0.3, 0.3, n), rng.uniform(-0.6, 1.4, n)]),
    }


def accuracy(name, model, params, section, energy, cells, n: int, tol: float | None, steps_cells: int) -> dict:
    S = cells(np.random.default_rng(16), n)
    engine = LeggedEngine(model, rtol=tol, atol=tol)
    r = engine.section_maps(params, section, S, energy)
    acc = [sections.section_map(model, params, section, s, energy) for s in S]
    coords = model.instances(section)[0].coordinates
    scale = np.array([params.length_scale if c == "z" else params.speed_scale if c.endswith("_dot") else 1.0
                      for c in coords])
    ds = [float(np.max(np.abs(r.s_next[i] - a.s_next) / scale)) for i, a in enumerate(acc) if a.ok]
    dt = [abs(r.period[i] - a.period) / a.period for i, a in enumerate(acc) if a.ok]
    out = {}
    if steps_cells > 0:
        T = S[:steps_cells]
        st = engine.steps_to_fall(params, section, T, energy, cap=24)
        ref = [sections.steps_to_fall(model, params, section, s, energy, cap=24) for s in T]
        out = {"steps_cells": len(T), "same_steps": sum(a.steps == st.steps[i] for i, a in enumerate(ref)),
               "same_steps_reason": sum(int(a.reason or 0) == st.status[i] for i, a in enumerate(ref))}
    return {"setting": name, "cells": n, "ok": len(ds), "tol": engine.rtol, **out,
            "same_status": sum(int(a.status) == r.first_status[i] for i, a in enumerate(acc)),
            "same_phases": sum(tuple(ph.ended_by for ph in a.run.phases) == r.ended_by[i] for i, a in enumerate(acc)),
            "max_state_error": max(ds, default=0.0), "max_period_rel_error": max(dt, default=0.0),
            "max_energy_rel_error": float(np.nanmax(np.where(r.first_status == 0, r.energy_rel_error, np.nan)))}


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--every", type=int, default=5, help="the accurate stride runs every N-th cell of the first "
                                                         "axis (default 5)")
    ap.add_argument("--rounds", type=int, default=3, help="engine runs, best taken (default 3)")
    ap.add_argument("--cells", type=int, default=60, help="random section states per setting for the accuracy "
                                                          "(default 60; 0 skips it)")
    ap.add_argument("--tol", type=float, default=None, help="the engine's rtol = atol for the accuracy "
                                                               "(default its own, 1e-12)")
    ap.add_argument("--steps-cells", type=int, default=0, help="steps-to-fall (cap 24) from this many of the random "
                                                               "states on both (default 0: skip)")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    rows = [bench(name, *s, every=args.every, rounds=args.rounds) for name, s in settings().items()]
    acc = ([accuracy(name, *s, n=args.cells, tol=args.tol, steps_cells=args.steps_cells)
            for name, s in random_settings().items()] if args.cells > 0 else [])
    if args.json:
        print(json.dumps({"grids": rows, "accuracy": acc}, indent=2, default=lambda v: v.item()))  # numpy scalars
        return
    for r in rows:
        print(f"{r['grid']}: engine {r['cells_engine']} cells in {r['engine_cpu_s']:.3f} s CPU "
              f"({r['engine_ms_per_cell']:.2f} ms/cell), accurate {r['cells_accurate']} cells in "
              f"{r['accurate_cpu_s']:.1f} s ({r['accurate_ms_per_cell']:.0f} ms/cell): "
              f"ratio {r['ratio_cells_per_s']:.0f}x cells/s; same steps {r['same_steps']}/{r['cells_accurate']}, "
              f"same reason {r['same_reason']}/{r['cells_accurate']}")
    for a in acc:
        print(f"{a['setting']}: {a['cells']} random section states ({a['ok']} maps succeed): same status "
              f"{a['same_status']}, same phase ends {a['same_phases']}; next section state within "
              f"{a['max_state_error']:.1e}, period within {a['max_period_rel_error']:.1e} (relative); energy "
              f"balance error at most {a['max_energy_rel_error']:.1e} m g l (engine tolerance {a['tol']:g})")
        if "steps_cells" in a:
            print(f"  steps-to-fall (cap 24) from {a['steps_cells']} of them: same steps {a['same_steps']}, same "
                  f"reason {a['same_steps_reason']}")


if __name__ == "__main__":
    main()
