"""The gallery (examples/, docs/gallery.md): every script runs as written and prints its numbers.

Each script runs in a fresh interpreter from the repository root with ``--out`` pointing at a
temporary folder (the committed figures in docs/img/gallery/ are left alone); the test checks the
figure was written and the printed numbers are the physics the gallery states.
"""
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"

#: script -> lines (regular expressions) its output must contain
EXPECTED = {
    "stride": [r"periodic landing angle β\* = 54\.659°, slope \+0\.286",
               r"one stride: ok, α' = 10\.00000000\d°"],
    "steps_to_fall": [r"8281 cells, \d+ survive 24 strides", r"singular_leg: \d+ cells"],
    "fixed_points": [r"α\* = 9\.2377\d+° \(shooting 9\.2377\d+°\), slope \+0\.229\d, stable",
                     r"α\* = 63\.911\d+° \(shooting 63\.911\d+°\), slope \+1\.265\d, unstable",
                     r"\|slope\| crosses 1 near β = 58\.57°"],
    "control": [r"target: β\* = 56\.890°, slope \+1\.542 \(unstable open loop\)",
                r"open: 7 strides, ended backward_liftoff",
                r"deadbeat: 30 strides, ended ok; last touchdown α = 20\.000000°"],
    "hexapod": [r"template gait: β\* = 49\.057°", r"hexapod, 3 s: fell False"],
    "own_model": [r"periodic at ṽ = 2, α = 10°: β\* = 56\.310°, slope \+0\.813, stable: True",
                  r"its stride: ok, α' = 10\.00000000\d°"],
    "walking_region": [r"81 cells \(alpha0 66-74 deg, k 14-30 kN/m, E = 820 J\): 65 walk, 6 of them stable",
                       r"k   20 kN/m  uuuuuuuu\."],
    "walking_gait": [r"z = 0\.9782 m, x_dot = 1\.090 m/s; step 0\.561 m in 0\.475 s, double support 0\.120 s "
                     r"\(25\.2% of the step\); \|multipliers\| 1\.160, 1\.160",
                     r"right leg: contact 0\.595 s; vertical force humps 1\.116 and 1\.116 body weights, 0\.555 at",
                     r"correlation -0\.979 \(out of phase\)"],
    "biped_running": [r"120 apex heights, largest difference in alpha' \d\.\de-(09|1\d) deg",
                      r"alpha\* = 5\.2789106 deg, multiplier -0\.0606; SLIP fixed point alpha\* = 5\.2789106 deg",
                      r"alpha\* = 29\.4164601 deg, multiplier \+1\.5358; SLIP fixed point alpha\* = 29\.4164601 deg"],
}
SLOW = {"own_model", "walking_region", "biped_running"}  # derives a model with sympy first; 81 walking gaits (2 min);
# 120 apex maps (the running gaits = the SLIP's fixed points is also tests/test_sections.py's)


def test_every_script_is_in_the_gallery_and_tested():
    scripts = {p.stem for p in EXAMPLES.glob("*.py")}
    assert scripts == set(EXPECTED)
    page = (ROOT / "docs" / "gallery.md").read_text()
    for name in scripts:
        assert f"../examples/{name}.py" in page and f"img/gallery/{name}.png" in page, name
        assert (ROOT / "docs" / "img" / "gallery" / f"{name}.png").is_file(), name


@pytest.mark.parametrize("name", [pytest.param(n, marks=pytest.mark.slow) if n in SLOW else n for n in EXPECTED])
def test_example_runs_as_written(name, tmp_path):
    r = subprocess.run([sys.executable, str(EXAMPLES / f"{name}.py"), "--out", str(tmp_path)], cwd=ROOT,
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stdout + r.stderr
    for pattern in EXPECTED[name]:
        assert re.search(pattern, r.stdout), f"{name}: {pattern!r} not in\n{r.stdout}"
    png = tmp_path / f"{name}.png"
    assert png.is_file() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
