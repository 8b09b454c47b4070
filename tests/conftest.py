import json
import math

import numpy as np
import pytest


@pytest.fixture
def rng():
    return np.random.default_rng(20140723)


def deg(x):
    return math.radians(x)


def set_cell(row: int, col: int, value: str):
    """An edit of CSV lines: the cell at (row, col) of the file (row 0 is the header) becomes ``value``."""
    def edit(lines):
        cells = lines[row].split(",")
        cells[col] = value
        return lines[:row] + [",".join(cells)] + lines[row + 1:]
    return edit


@pytest.fixture
def bad_gait(tmp_path):
    """``bad_gait(src, name, rows=edit, meta=edit) -> path``: a copy of the gait file ``src`` (CSV and
    sidecar) in tmp_path as ``name``.csv, its CSV lines and sidecar dict passed through the edits."""
    def make(src, name, rows=None, meta=None):
        lines = src.read_text().splitlines()
        m = json.loads(src.with_suffix(".json").read_text())
        if rows is not None:
            lines = rows(lines)
        if meta is not None:
            meta(m)
        path = tmp_path / f"{name}.csv"
        path.write_text("\n".join(lines) + "\n" if lines else "")
        path.with_suffix(".json").write_text(json.dumps(m))
        return path
    return make
