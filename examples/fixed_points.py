"""Periodic gaits: fixed points of the return map, and a branch of them followed in β.

A fixed point is a stride that repeats itself: α' = α (section 6). At k̃10% = 20 and ṽ = 2 the
R-SLIP has, at each landing angle β, a set of periodic touchdown angles α*; the stable ones
(|slope| < 1, eq. 23) are the gaits a robot can run open loop. Here: the fixed points at
β = 55° by collocation (an NLP solved by IPOPT) and by shooting on the accurate stride, then the
low-α branch followed by continuation from β = 55° to 62°, with where it loses stability.

Run: ``python examples/fixed_points.py`` (writes docs/img/gallery/fixed_points.png).
"""
import argparse
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import rslip  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", type=Path, default=Path(__file__).resolve().parent.parent / "docs/img/gallery",
                    help="folder for the figure (default: docs/img/gallery)")
out = parser.parse_args().out

m = rslip.load("rslip")
p = rslip.Params.dimensionless(m, figure_k=20)
v, beta = 2.0, math.radians(55)

by_collocation = rslip.fixed_points(m, p, v, beta=beta)
by_shooting = rslip.fixed_points(m, p, v, beta=beta, method="shooting")
assert len(by_collocation) == len(by_shooting)           # the same gaits, by two methods
for c, s in zip(by_collocation, by_shooting):
    print(f"α* = {math.degrees(c.alpha):.6f}° (shooting {math.degrees(s.alpha):.6f}°), slope {c.slope:+.4f}, "
          f"{'stable' if c.stable else 'unstable'}")

start = min(by_collocation, key=lambda f: f.alpha)     # the low-α branch
branch = rslip.continuation(m, p, v, start, parameter="beta", values=np.radians(np.arange(55.5, 62.01, 0.5)))
last = math.degrees(branch.points[-1].value)
print(f"branch over β = 55…62°: {len(branch.points)} points, the last at β = {last:.2f}°, where the gait "
      f"leaves the feasible region")
for b in branch.stability_changes:
    print(f"  |slope| crosses 1 near β = {math.degrees(b):.2f}°")

pts = sorted(branch.points, key=lambda q: q.value)
b_deg = np.degrees([q.value for q in pts])
a_deg = np.degrees([q.point.alpha for q in pts])
slope = np.array([q.point.slope for q in pts])
fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(6, 5), sharex=True, constrained_layout=True)
stable = np.abs(slope) < 1
ax1.plot(b_deg, a_deg, color="0.6", lw=1)
ax1.scatter(b_deg[stable], a_deg[stable], s=14, color="tab:blue", label="stable")
ax1.scatter(b_deg[~stable], a_deg[~stable], s=14, facecolors="none", edgecolors="tab:red", label="unstable")
ax1.set_ylabel(r"$\alpha^*$ [deg]")
ax1.legend()
ax1.set_title(r"R-SLIP, $\tilde k_{10\%}$ = 20, $\tilde v$ = 2: the low-$\alpha$ branch")
ax2.plot(b_deg, slope, "-o", ms=3)
for y in (-1, 1):
    ax2.axhline(y, color="k", ls="--", lw=0.8)
ax2.set_ylabel(r"slope $d\alpha_{i+1}/d\alpha_i$")
ax2.set_xlabel(r"landing angle $\beta$ [deg]")
out.mkdir(parents=True, exist_ok=True)
fig.savefig(out / "fixed_points.png", dpi=110)
print(f"wrote {out / 'fixed_points.png'}")
