"""A steps-to-fall panel: where the R-SLIP survives 24 strides (figure 5 of the paper).

Every cell of a grid of touchdown angles α and landing angles β starts from a touchdown at
ṽ = 2 (k̃10% = 20) and counts the strides, at landing angle β, until one fails or 24 are done.
The batched engine runs the whole grid in compiled C; the result is an xarray Dataset.

Run: ``python examples/steps_to_fall.py`` (writes docs/img/gallery/steps_to_fall.png).
"""
import argparse
from pathlib import Path

import numpy as np

import rslip
from rslip import plots

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", type=Path, default=Path(__file__).resolve().parent.parent / "docs/img/gallery",
                    help="folder for the figure (default: docs/img/gallery)")
parser.add_argument("--step", type=float, default=1.0, help="grid step, degrees (default 1)")
args = parser.parse_args()

m = rslip.load("rslip")
p = rslip.Params.dimensionless(m, figure_k=20)
angles = np.arange(0.0, 90.0 + 1e-9, args.step)
grid = rslip.steps_to_fall(m, p, 2.0, alpha_deg=angles, beta_deg=angles)

ds = grid.to_xarray()                                  # dims (beta, alpha), degrees
survivors = int((ds.steps == grid.cap).sum())
print(f"{ds.steps.size} cells, {survivors} survive {grid.cap} strides")
reasons = ds.reason.values.ravel()
for status in rslip.Status:
    print(f"  {status}: {int((reasons == int(status)).sum())} cells")

fig = plots.steps_figure(ds)
args.out.mkdir(parents=True, exist_ok=True)
fig.savefig(args.out / "steps_to_fall.png", dpi=110)
print(f"wrote {args.out / 'steps_to_fall.png'}")
