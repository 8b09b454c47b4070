"""A model file nobody on the project wrote, with today's declaration fields only, runs every tool.

The toy is a SLIP whose leg spring hardens with a cubic force term, F = k δ + k3 δ³ (δ the
compression): V = ½ k δ² + ¼ k3 δ⁴ + m g z. It declares no bounds, defaults, groups, hip map or
robot mapping. It is written into a temporary models folder beside copies of the project's
models, generated into a temporary folder (``python -m derive --models DIR --out GEN``), and run
through the CLI with ``RSLIP_GENERATED=GEN``. With k3 = 0 it is the SLIP: its stride equals the
SLIP's to 1e-9 rad.
"""
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("sympy")

ROOT = Path(__file__).resolve().parent.parent

TOY = r'''"""Hardening SLIP: a point mass on a leg spring with force k d + k3 d^3 (d the compression).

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
    params=(Quantity(m, "mass", "mass"), Quantity(g, "gravity", "length/time^2"),
            Quantity(l0, "leg rest length", "length"), Quantity(k, "linear stiffness", "mass/time^2"),
            Quantity(k3, "cubic stiffness", "mass/(length^2 time^2)")),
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

SETS = ["--set", "m=1", "--set", "g=1", "--set", "l0=1", "--set", "k=10"]


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("toy")
    models, gen = tmp / "models", tmp / "generated"
    shutil.copytree(ROOT / "derive" / "models", models, ignore=shutil.ignore_patterns("__pycache__", "__init__.py"))
    (models / "hardening_slip.py").write_text(TOY)
    r = subprocess.run([sys.executable, "-m", "derive", "--models", str(models), "--out", str(gen)], cwd=ROOT,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    return gen


def rslip(gen, *args, ok=True):
    env = dict(os.environ, RSLIP_GENERATED=str(gen))
    r = subprocess.run([sys.executable, "-m", "rslip.cli", *args], cwd=ROOT, env=env, capture_output=True,
                       text=True, timeout=600)
    if ok:
        assert r.returncode == 0, r.stderr
        return json.loads(r.stdout) if "--json" in args else r.stdout
    return r


def test_the_toy_is_listed_with_its_parameters(generated):
    d = rslip(generated, "models", "--json")
    toy = next(m for m in d["models"] if m["name"] == "hardening_slip")
    assert [p["name"] for p in toy["parameters"]] == ["m", "g", "l0", "k", "k3"]
    assert toy["parameters"][3]["bound"] == "positive" and toy["parameters"][4]["bound"] == "nonnegative"
    assert all(p["default"] is None for p in toy["parameters"])
    assert toy["supports"] == {"figure_stiffness": None, "hip_map": False, "robot_mapping": False}


def test_a_missing_parameter_is_named_in_one_line(generated):
    r = rslip(generated, "stride", "--model", "hardening_slip", *SETS, "--v", "2", "--alpha", "10", "--beta", "50",
              ok=False)
    assert r.returncode == 2 and "k3" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    r = rslip(generated, "stride", "--model", "hardening_slip", "--k", "10", "--v", "2", "--alpha", "10",
              "--beta", "50", ok=False)
    assert r.returncode == 2 and "figure stiffness" in r.stderr


def test_every_map_and_gait_command_runs_on_the_toy(generated):
    toy = ["--model", "hardening_slip", *SETS, "--set", "k3=5", "--v", "2"]
    s = rslip(generated, "stride", *toy, "--alpha", "10", "--beta", "50", "--json")
    assert s["status"] == "ok" and s["params"]["parameters"]["k3"]["value"] == 5
    st = rslip(generated, "steps", *toy, "--alpha", "10", "--beta", "50", "--json")
    assert st["steps"] >= 1
    grid = rslip(generated, "steps-to-fall", *toy, "--step", "10", "--no-progress", "--json")
    assert len(grid["steps"]) == 10 and max(max(r) for r in grid["steps"]) > 0
    rm = rslip(generated, "return-map", *toy, "--beta", "50", "--step", "2", "--no-progress", "--json")
    crossings = rm["betas"][0]["fixed_points"]
    assert crossings
    fp = rslip(generated, "fixed-points", *toy, "--beta", "50", "--json")
    assert fp["fixed_points"], fp["failed_solves"]
    a = fp["fixed_points"][0]["alpha_deg"]
    br = rslip(generated, "continue", *toy, "--alpha", f"{a:.6f}", "--beta", "50", "--param", "k3", "--to", "7",
               "--steps", "2", "--json")
    assert [round(p["value"], 9) for p in br["branch"]] == [5.0, 6.0, 7.0]
    assert all(p["beta_deg"] == pytest.approx(50) for p in br["branch"])


def test_the_toy_with_k3_zero_is_the_slip(generated):
    args = ["--v", "2", "--alpha", "10", "--beta", "50", "--json"]
    toy = rslip(generated, "stride", "--model", "hardening_slip", *SETS, "--set", "k3=0", *args)
    slip = rslip(generated, "stride", "--model", "slip", "--k", "10", *args)
    assert toy["status"] == slip["status"] == "ok"
    assert abs(toy["alpha_next_deg"] - slip["alpha_next_deg"]) < 1e-9 * 180 / 3.141592653589793
    assert abs(toy["stance_time"] - slip["stance_time"]) < 1e-9
    r = rslip(generated, "stride", "--model", "hardening_slip", *SETS, "--set", "k3=-1", *args, ok=False)
    assert r.returncode == 2 and "k3" in r.stderr and "nonnegative" in r.stderr
