"""The bipedal SLIP's walking gaits over (angle of attack, leg stiffness) at one system energy,
stable and unstable marked (after Geyer, Seyfarth & Blickhan 2006, figure 3).

Each cell holds the symmetric walking gaits at VLO (z, ż = 0, ẋ from E) found by Newton on the
section map from a few heights (and the neighbouring cell's gait), with every eigenvalue of the
map: a gait is stable when both lie inside the unit circle, a cell when one of its gaits is.
SI units: m = 80 kg, l0 = 1 m, g = 9.81 m/s², E = 820 J.

    python examples/walking_region.py [--out DIR]
"""
import argparse
import math
from pathlib import Path

import numpy as np

from rslip import legged, sections
from rslip.params import Params

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--out", type=Path, default=Path("docs/img/gallery"), help="folder of the figure")
args = ap.parse_args()

model = legged.load("bipedal_slip")
ENERGY = 820.0
alphas = np.arange(66.0, 74.01, 1.0)   # degrees
ks = np.arange(14e3, 30.01e3, 2e3)     # N/m
# 0: no walking gait found, 1: unstable, 2: stable
verdict = np.zeros((ks.size, alphas.size), dtype=int)
for i, k in enumerate(ks):
    last = None
    for j, a in enumerate(alphas):
        p = Params.of(model, m=80, g=9.81, l0=1, k=float(k), alpha0=math.radians(a))
        seeds = ([last] if last is not None else []) + [np.array([z, 0.0]) for z in (0.93, 0.95, 0.97, 0.99)]
        found = [g for g in sections.fixed_points(model, p, "vlo", ENERGY, seeds=seeds)
                 if abs(g.state[1]) < 1e-6 and g.phases == ("left", "left_right", "right")]
        if found:  # a cell with a stable gait among its gaits is stable
            verdict[i, j] = 2 if any(g.stable for g in found) else 1
            last = max(found, key=lambda g: (g.stable, g.state[0])).state
        else:
            last = None
print(f"{verdict.size} cells (alpha0 {alphas[0]:g}-{alphas[-1]:g} deg, k {ks[0] / 1e3:g}-{ks[-1] / 1e3:g} kN/m, "
      f"E = {ENERGY:g} J): {np.sum(verdict > 0)} walk, {np.sum(verdict == 2)} of them stable")
for k, row in zip(ks, verdict):
    print(f"k {k / 1e3:4.0f} kN/m  " + "".join(".us"[v] for v in row))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

fig, ax = plt.subplots(figsize=(6, 4.5), constrained_layout=True)
for v, marker, colour, label in ((1, "o", "tab:red", "walking, unstable"), (2, "s", "tab:green", "walking, stable")):
    jj, ii = np.nonzero(verdict.T == v)
    ax.scatter(alphas[jj], ks[ii] / 1e3, marker=marker, color=colour, label=label)
ax.set_xlabel(r"angle of attack $\alpha_0$ [deg]")
ax.set_ylabel("leg stiffness k [kN/m]")
ax.set_title(f"bipedal SLIP walking at E = {ENERGY:g} J (m = 80 kg, l0 = 1 m)")
ax.legend()
args.out.mkdir(parents=True, exist_ok=True)
fig.savefig(args.out / "walking_region.png", dpi=120)
print(f"wrote {args.out / 'walking_region.png'}")
