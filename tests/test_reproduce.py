"""rslip reproduce: the report holds the paper's numbers beside ours, and the figures exist."""
import json

import numpy as np

from rslip import gaits
from rslip.model import load
from rslip.paper import sweeps
from rslip.paper.claims import section6_strides, table3
from rslip.paper.reproduce import reproduce


def test_reproduce_writes_report_with_table3_and_stride_figure(tmp_path):
    summary = reproduce(tmp_path, quick=True, sections=(table3, section6_strides))
    report = (tmp_path / "report.md").read_text()
    assert "Table 3" in report and "4276.6" in report
    assert (tmp_path / "figure3ef.png").stat().st_size > 10_000
    assert (tmp_path / "figure3ef.pdf").exists()
    data = json.loads((tmp_path / "report.json").read_text())
    rows = [r for s in data["sections"] for r in s["rows"]]
    assert rows and all(r["holds"] for r in rows)
    assert summary["all_hold"]
    # the total wall time, in the summary and the report: at least the sections' own times
    assert data["seconds"] == summary["seconds"] >= sum(s["seconds"] for s in data["sections"]) > 0
    assert f"Total: {summary['seconds']:.1f} s" in report


def test_fixed_point_curves_in_blocks_are_the_whole_curve():
    """sweeps.curves (β in consecutive blocks, merged) gives the curve computed at once, to the bit."""
    m, prm = load("rslip"), sweeps.dimensionless("rslip", 20.0)
    betas = np.radians(np.arange(50.0, 57.0, 1.0))
    whole = gaits.fixed_point_curve(m, prm, 2.0, betas)
    blocks = sweeps.curves([(m, prm, 2.0, betas, 1.0)], blocks=3, workers=1, progress=False)[0]
    assert whole["beta"].size >= 7                     # a fixed point or more per β
    for k in gaits.CURVE_KEYS:
        assert np.array_equal(whole[k], blocks[k]), k
    for k in ("seeds", "collocation", "shooting", "failed"):
        assert int(whole[k][0]) == int(blocks[k][0]), k
