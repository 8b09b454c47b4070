"""rslip reproduce: the report holds the paper's numbers beside ours, and the figures exist."""
import json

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
