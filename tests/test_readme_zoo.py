"""The README's gaits of the non-conservative zoo models: each command, run as written, prints the
gait the README states (ṽ*, α*, the eigenvalues' moduli and the verdict)."""
import json
import math
import re
import shlex
from pathlib import Path

import pytest

README = Path(__file__).resolve().parent.parent / "README.md"
#: a README cell: `rslip fixed-points ...`: ṽ* = V, α* = A°, ...
CELL = re.compile(r"`(rslip fixed-points --model (?:damped_rslip|clock_slip)[^`]*)`: ṽ\* = ([0-9.]+), α\* = ([0-9.]+)°")


def _cells():
    cells = [(m.group(1), float(m.group(2)), float(m.group(3))) for m in CELL.finditer(README.read_text())]
    assert len(cells) == 2, "the README states one gait command per non-conservative zoo model"
    return cells


@pytest.mark.parametrize("command, v, alpha_deg", _cells())
def test_the_readme_gait_is_what_the_command_finds(command, v, alpha_deg, capsys):
    from rslip.cli import main
    assert main([*shlex.split(command)[1:], "--json"]) == 0
    found = json.loads(capsys.readouterr().out)["fixed_points"]
    near = min(found, key=lambda f: abs(f["alpha_deg"] - alpha_deg))
    assert near["v"] == pytest.approx(v, abs=1e-7) and near["alpha_deg"] == pytest.approx(alpha_deg, abs=1e-6)
    assert near["stable"] and all(math.hypot(*e) < 1 for e in near["eigenvalues"]) and len(near["eigenvalues"]) == 2
