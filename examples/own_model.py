"""Your own model in one file: a SLIP whose leg spring hardens, derived and run like the zoo's.

A model is one declaration (derive/models/<name>.py in the project, or any folder of yours):
coordinates, parameters with units, the mass's position, the kinetic and potential energy, the
touchdown geometry, the lift-off guard and the leg guards. ``python -m derive --models DIR
--out GEN`` derives the equations of motion, the touchdown Jacobian and the ground force with
sympy and writes CasADi functions into GEN; ``RSLIP_GENERATED=GEN`` points rslip at them, and
every tool (the CLI included) runs on the new model. Here: the leg force is k δ + k3 δ³ for a
compression δ, with defaults and a bound declared, and its steps-to-fall panel at ṽ = 2.

Needs the derive extra (sympy): ``python3 -m pip install ".[derive]"``.
Run: ``python examples/own_model.py`` (writes docs/img/gallery/own_model.png).
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

MODEL = r'''"""Hardening SLIP: a point mass on a leg spring with force k d + k3 d^3 (d the compression).

              m
               \   L: leg length, psi: leg angle from the horizontal
                \
        ------ * ------ ground
"""
import sympy as sp

from derive.model import Guard, Model, Quantity

L, psi, L_dot, psi_dot = sp.symbols("L psi L_dot psi_dot")
m, g, l0, k = sp.symbols("m g l0 k", positive=True)
k3 = sp.Symbol("k3", nonnegative=True)
beta = sp.Symbol("beta")
d = l0 - L

MODEL = Model(
    name="hardening_slip",
    doc=__doc__,
    coordinates=(Quantity(L, "leg length", "length"), Quantity(psi, "leg angle", "rad")),
    rates=(Quantity(L_dot, "rate of L", "length/time"), Quantity(psi_dot, "rate of psi", "rad/time")),
    params=(Quantity(m, "mass", "mass", default=1), Quantity(g, "gravity", "length/time^2", default=1),
            Quantity(l0, "leg rest length", "length", default=1),
            Quantity(k, "linear stiffness", "mass/time^2", default=10),
            Quantity(k3, "cubic stiffness", "mass/(length^2 time^2)", default=100)),
    mass=m,
    gravity=g,
    mass_position=(-L * sp.cos(psi), L * sp.sin(psi)),
    contact_x=sp.Integer(0),
    kinetic_energy=sp.Rational(1, 2) * m * (L_dot**2 + L**2 * psi_dot**2),
    potential_energy=sp.Rational(1, 2) * k * d**2 + sp.Rational(1, 4) * k3 * d**4 + m * g * L * sp.sin(psi),
    landing_angle=beta,
    touchdown_coordinates=(l0, beta),
    liftoff_guard=L - l0,
    leg_guards=(Guard(L * sp.sin(psi) / l0, "mass height / l0"),),
)
'''

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", type=Path, default=Path(__file__).resolve().parent.parent / "docs/img/gallery",
                    help="folder for the figure (default: docs/img/gallery)")
out = parser.parse_args().out

work = Path(tempfile.mkdtemp(prefix="rslip-own-model-"))
(work / "models").mkdir()
(work / "models" / "hardening_slip.py").write_text(MODEL)
# derive it: sympy runs here, once; rslip itself never imports sympy
done = subprocess.run([sys.executable, "-m", "derive", "--models", str(work / "models"), "--out",
                       str(work / "generated")], check=True, capture_output=True, text=True)
print(done.stdout.splitlines()[0])                       # "wrote 4 files to ... in ... s"
os.environ["RSLIP_GENERATED"] = str(work / "generated")   # before the first rslip.load

import numpy as np  # noqa: E402

import rslip  # noqa: E402
from rslip import plots  # noqa: E402

m = rslip.load("hardening_slip")
p = rslip.Params.dimensionless(m)                        # the declared defaults: k = 10, k3 = 100
print(m.label, "parameters:", {n: float(x) for n, x in zip(m.param_names, p.vector())})
fps = rslip.fixed_points(m, p, 2.0, alpha=math.radians(10))
for fp in fps:
    print(f"periodic at ṽ = 2, α = 10°: β* = {math.degrees(fp.beta):.3f}°, slope {fp.slope:+.3f}, stable: {fp.stable}")
r = rslip.stride(m, p, 2.0, math.radians(10), fps[0].beta)
print(f"its stride: {r.status}, α' = {math.degrees(r.alpha_next):.9f}°, period {r.period:.4f}")

angles = np.arange(0.0, 90.1, 1.0)
grid = rslip.steps_to_fall(m, p, 2.0, alpha_deg=angles, beta_deg=angles)
fig = plots.steps_figure(grid.to_xarray())
out.mkdir(parents=True, exist_ok=True)
fig.savefig(out / "own_model.png", dpi=110)
print(f"wrote {out / 'own_model.png'}")
shutil.rmtree(work)
