"""A stride and its figure: the R-SLIP's mass path and ground force over three strides.

The R-SLIP at k̃10% = 20, ṽ = 2 and touchdown angle α = 10° (dimensionless: m = g = l0 = 1),
landing at its stable periodic landing angle β* ≈ 54.66° (section 6 of the paper), so every
stride repeats the first: figure 3(e)(f)'s picture of a periodic gait.

Run: ``python examples/stride.py`` (writes docs/img/gallery/stride.png; ``--out DIR`` elsewhere).
"""
import argparse
import math
from pathlib import Path

import rslip
from rslip import plots

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", type=Path, default=Path(__file__).resolve().parent.parent / "docs/img/gallery",
                    help="folder for the figure (default: docs/img/gallery)")
out = parser.parse_args().out

m = rslip.load("rslip")
p = rslip.Params.dimensionless(m, figure_k=20)
v, alpha = 2.0, math.radians(10)

(fp,) = [f for f in rslip.fixed_points(m, p, v, alpha=alpha) if f.stable]
print(f"periodic landing angle β* = {math.degrees(fp.beta):.3f}°, slope {fp.slope:+.3f}")

r = rslip.stride(m, p, v, alpha, fp.beta)
print(f"one stride: {r.status}, α' = {math.degrees(r.alpha_next):.9f}°, stance {r.stance_time:.4f}, "
      f"flight {r.flight_time:.4f} (time unit sqrt(l0/g))")

traj = rslip.trajectory(m, p, v, alpha, fp.beta, strides=3)
fig = plots.stride_figure(traj, title=f"ṽ = 2, α = 10°, β* = {math.degrees(fp.beta):.2f}°")
out.mkdir(parents=True, exist_ok=True)
fig.savefig(out / "stride.png", dpi=110)
print(f"wrote {out / 'stride.png'}")
