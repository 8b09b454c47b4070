"""derive/: the symbolic model against the paper's equations, and determinism of generated/."""
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

sp = pytest.importorskip("sympy")

from derive.mechanics import derive, kinetic_energy_from_kinematics  # noqa: E402
from derive.models import rslip as rslip_model  # noqa: E402
from derive.models import slip as slip_model  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
MODELS = {"rslip": rslip_model, "slip": slip_model}


def test_eq9_kinetic_energy_equals_the_one_from_eq8_kinematics(rng):
    M = rslip_model.MODEL
    diff = M.kinetic_energy - kinetic_energy_from_kinematics(M)
    assert sp.simplify(sp.expand_trig(sp.expand(diff))) == 0
    # and numerically, at random points
    f = sp.lambdify((*M.q, *M.qd, *M.p), diff)
    for _ in range(20):
        args = rng.uniform(0.2, 2.0, size=9)
        assert abs(f(*args)) < 1e-12


def test_slip_kinetic_energy_matches_its_kinematics():
    M = slip_model.MODEL
    assert sp.simplify(M.kinetic_energy - kinetic_energy_from_kinematics(M)) == 0


def test_rslip_touchdown_geometry_is_the_papers():
    """At touchdown θ = π − φ0 − β, φ = φ0: mass on the rim, β above the horizontal, height r + r sin β."""
    M, m = rslip_model.MODEL, rslip_model
    td = dict(zip(M.q, M.touchdown_coordinates))
    z = M.mass_position[1].subs(td)
    vals = {m.r: 0.5, m.l: 0.55, m.beta: 0.7}
    assert float(z.subs(vals)) == pytest.approx(0.5 + 0.5 * np.sin(0.7), abs=1e-14)
    # distance from the rim's centre (contact_x, r) equals r: the mass lies on the rim
    cx = M.contact_x.subs(td)
    d2 = (M.mass_position[0].subs(td) - cx) ** 2 + (z - m.r) ** 2
    assert float(d2.subs(vals)) == pytest.approx(0.25, abs=1e-14)


def test_rslip_mass_matrix_determinant_vanishes_in_the_failure_configurations(rng):
    """det M = m² r² l² (sin φ + cos θ)²: zero with the spring point on the ground or P_T on the
    contact→mass line (figure 3(c)(d))."""
    d = derive(rslip_model.MODEL)
    m = rslip_model
    det = d.mass_matrix.det()
    expected = m.m**2 * m.r**2 * m.l**2 * (sp.sin(m.phi) + sp.cos(m.theta)) ** 2
    f = sp.lambdify((m.theta, m.phi, m.m, m.r, m.l), det - expected)
    for _ in range(20):
        assert abs(f(*rng.uniform(-3, 3, 2), *rng.uniform(0.3, 2, 3))) < 1e-12


def _copy_tree(tmp_path):
    for d in ("derive", "generated"):
        shutil.copytree(ROOT / d, tmp_path / d, ignore=shutil.ignore_patterns("__pycache__"))
    return tmp_path


def _run(cwd, *args):
    return subprocess.run([sys.executable, "-m", "derive", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=120)


def test_generated_is_in_sync_with_derive():
    """Regenerate into a temporary folder; generated/ must equal it byte for byte."""
    r = _run(ROOT, "--check")
    assert r.returncode == 0, r.stdout + r.stderr


def test_derive_is_deterministic(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    assert _run(ROOT, "--out", str(a)).returncode == 0
    assert _run(ROOT, "--out", str(b)).returncode == 0
    for f in sorted(a.iterdir()):
        assert f.read_bytes() == (b / f.name).read_bytes(), f.name
        assert f.read_bytes() == (ROOT / "generated" / f.name).read_bytes(), f.name


def test_check_fails_with_a_diff_after_a_one_character_model_change(tmp_path):
    tree = _copy_tree(tmp_path)
    model = tree / "derive" / "models" / "slip.py"
    text = model.read_text()
    assert "k * (L - l0) ** 2" in text
    model.write_text(text.replace("k * (L - l0) ** 2", "k * (L - l0) ** 3"))
    r = _run(tree, "--check")
    assert r.returncode != 0
    assert "---" in r.stdout and "+++" in r.stdout and "@@" in r.stdout
    assert "stale" in r.stderr


def test_a_refused_declaration_is_one_line_naming_its_file(tmp_path):
    """A force that uses the time without ``time=``: derive exits with one line, no traceback."""
    src = (ROOT / "tests" / "data" / "thrust_slip.py").read_text()
    assert "    forces=(f, sp.Integer(0))," in src
    (tmp_path / "thrust_slip.py").write_text(src.replace("    forces=(f, sp.Integer(0)),",
                                                         '    forces=(f * sp.Symbol("t"), sp.Integer(0)),'))
    out = subprocess.run([sys.executable, "-m", "derive", "--models", str(tmp_path), "--out", str(tmp_path / "gen")],
                         capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert out.returncode != 0 and "Traceback" not in out.stderr
    assert out.stderr.strip().splitlines() == [out.stderr.strip()] and "thrust_slip.py" in out.stderr
    assert "declare it as time=" in out.stderr
