"""``rslip reproduce``: every section of the report, in the paper's order, into one folder."""
from __future__ import annotations

from pathlib import Path

from rslip import sweep
from rslip.paper import anchor, claims, control, leg, report

#: the report's sections in order
SECTIONS = (*claims.SECTIONS, *leg.SECTIONS, *anchor.SECTIONS, *control.SECTIONS)


def reproduce(out: Path, *, quick: bool = False, sections=SECTIONS, progress=None) -> dict:
    """Run every section into ``out``; returns the JSON summary (also written to report.json).

    ``progress(title, seconds)`` is called after each section when given. The sections' process
    sweeps share one pool of worker processes (:func:`rslip.sweep.shared_pool`).
    """
    with sweep.shared_pool():
        return report.write(Path(out), sections, quick=quick, progress=progress)
