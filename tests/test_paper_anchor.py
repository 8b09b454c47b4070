"""rslip.paper.anchor: section 7's figures and report sections."""
import pytest

from rslip.paper import anchor
from rslip.paper.report import Section


def test_figure_options_are_checked_before_any_work(tmp_path):
    with pytest.raises(ValueError, match="figure 13 has no option step"):
        anchor.figure13(tmp_path, step=2.0)
    with pytest.raises(ValueError, match="figure 12 has no option workers"):
        anchor.figure12(tmp_path, workers=4)
    assert list(tmp_path.iterdir()) == []
    assert all(callable(s) for s in anchor.SECTIONS) and len(anchor.SECTIONS) == 3


def test_figure13_section_holds_and_the_figure_is_written(tmp_path):
    sec = anchor.section7_figure13(tmp_path, True)
    assert isinstance(sec, Section) and len(sec.rows) == 8 and all(r.holds for r in sec.rows)
    files = anchor.figure13(tmp_path / "direct", quick=True, step=None)
    assert [f.rsplit(".", 1)[1] for f in files] == ["png", "pdf"]
    assert all((tmp_path / "direct" / f.rsplit("/", 1)[1]).stat().st_size > 10_000 for f in files)
