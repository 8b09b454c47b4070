r"""Fit the R-SLIP leg's torsion stiffness k_t and bar length l to force-deflection data (section 7).

Force-deflection data (CSV)
---------------------------
A text file with a header row ``theta_t_deg,force_N,deflection_m`` and one measurement a row;
blank lines and lines starting with ``#`` are ignored. Columns:

* ``theta_t_deg``: contact position, the angle of the contact point from the hip P_H about the
  arc's center, degrees (180 = the leg's tip P_E; it must lie beyond the spring, ψ_T < θ_t < 360).
* ``force_N``: the force applied at the contact point, along the contact→hip direction u, N
  (non-zero).
* ``deflection_m``: the measured displacement of the contact point (relative to the hip) along
  that direction, m, positive when the contact point approaches the hip.

Every value must be a finite number, |force_N| within :data:`FORCE_RANGE_N` and, given the leg
radius, |deflection_m| below it (small deflections). Measurements at two contact positions at
least (three rows at least) are needed to separate k_t from l; at most :data:`MAX_ROWS` rows
and :data:`MAX_BYTES` bytes are read. Errors are
ValueError naming the file, its line and the column. The shipped example
``rslip/data/leg_example.csv`` comes from :mod:`rslip.leg.example`.
"""
from __future__ import annotations

import csv
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

from rslip.leg.compliance import bar_length, deflection
from rslip.params import positive

#: the CSV header, in column order
CSV_COLUMNS = ("theta_t_deg", "force_N", "deflection_m")
#: the most measurements read from one file (a cap on memory and work)
MAX_ROWS = 100_000
#: the largest file read, in bytes (a cap on memory and work)
MAX_BYTES = 16 * 2**20
#: the range of |force_N| accepted, N
FORCE_RANGE_N = (1e-6, 1e6)


def read_leg_csv(path, radius: float | None = None) -> np.ndarray:
    """Read force-deflection data (format in the module docstring) → array (n, 3) in CSV units.

    ``path``: the CSV file; ``radius``: the leg radius [m] bounding the deflections, or None.
    ValueError naming the file, the line and the column of a bad value (shape, numbers,
    finiteness, ranges: see :func:`check_data`).
    """
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"{path}: no such file" if not path.exists() else f"{path}: not a file")
    if path.stat().st_size > MAX_BYTES:
        raise ValueError(f"{path}: {path.stat().st_size} bytes, more than the {MAX_BYTES} read from one file")
    try:
        with path.open(newline="", encoding="utf-8") as f:
            numbered = [(i, ln) for i, ln in enumerate(f, start=1)
                        if ln.strip() and not ln.lstrip().startswith("#")]
    except (OSError, UnicodeDecodeError) as e:
        raise ValueError(f"{path}: cannot read it as text ({e.__class__.__name__}: {e})") from None
    if not numbered:
        raise ValueError(f"{path}: empty; expected the header {','.join(CSV_COLUMNS)} and measurements")
    line, text = numbered[0]
    header = next(csv.reader([text]))
    if tuple(h.strip() for h in header) != CSV_COLUMNS:
        raise ValueError(f"{path}: line {line}: the header must be {','.join(CSV_COLUMNS)}, got {text.strip()!r}")
    if len(numbered) - 1 > MAX_ROWS:
        raise ValueError(f"{path}: {len(numbered) - 1} measurements, more than the {MAX_ROWS} read from one file")
    rows, lines = [], []
    for line, text in numbered[1:]:
        rec = next(csv.reader([text]))
        if len(rec) != len(CSV_COLUMNS):
            raise ValueError(f"{path}: line {line}: {len(rec)} fields, expected {len(CSV_COLUMNS)} "
                             f"({','.join(CSV_COLUMNS)})")
        values = []
        for col, field in zip(CSV_COLUMNS, rec):
            try:
                values.append(float(field))
            except ValueError:
                raise ValueError(f"{path}: line {line}, column {col}: not a number: {field.strip()!r}") from None
        rows.append(values)
        lines.append(line)
    return check_data(np.array(rows, dtype=float).reshape(-1, 3), source=str(path), lines=lines, radius=radius)


def check_data(data, *, source: str = "data", lines=None, radius: float | None = None) -> np.ndarray:
    """Validate force-deflection measurements → float array (n, 3) of theta_t_deg, force_N, deflection_m.

    ``data``: anything numpy reads as an (n, 3) array. ``source`` names it in errors and
    ``lines`` (n line numbers of a file) locate a row; without them rows are counted from 1.
    Checks: the shape, finiteness, 0 < theta_t_deg < 360, |force_N| in :data:`FORCE_RANGE_N`,
    |deflection_m| < ``radius`` [m] when given, three rows at two contact positions at least.
    ValueError naming the source, row and column otherwise.
    """
    try:
        a = np.asarray(data, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{source}: not an (n, 3) array of {', '.join(CSV_COLUMNS)}") from None
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"{source}: must have 3 columns ({', '.join(CSV_COLUMNS)}), got shape {a.shape}")
    where = (lambda i: f"line {lines[i]}") if lines is not None else (lambda i: f"row {i + 1}")
    bad = {what: np.zeros(a.shape, dtype=bool) for what in ("range", "force", "deflection")}
    bad["range"][:, 0] = (a[:, 0] <= 0) | (a[:, 0] >= 360)
    bad["force"][:, 1] = (np.abs(a[:, 1]) < FORCE_RANGE_N[0]) | (np.abs(a[:, 1]) > FORCE_RANGE_N[1])
    if radius is not None:
        bad["deflection"][:, 2] = np.abs(a[:, 2]) >= radius
    for mask, what in ((~np.isfinite(a), "not finite"), (bad["range"], "must lie in (0, 360) degrees"),
                       (bad["force"], f"|force| must lie in [{FORCE_RANGE_N[0]:g}, {FORCE_RANGE_N[1]:g}] N"),
                       (bad["deflection"], f"|deflection| must be below the leg radius {radius} m")):
        if mask.any():
            i, j = np.argwhere(mask)[0]
            raise ValueError(f"{source}: {where(i)}, column {CSV_COLUMNS[j]}: {what}, got {a[i, j]:g}")
    if len(np.unique(a[:, 0])) < 2 or len(a) < 3:
        raise ValueError(f"{source}: {len(a)} measurements at {len(np.unique(a[:, 0]))} contact positions; "
                         "need 3 at 2 contact positions at least to separate k_t from l")
    return a


@dataclass(frozen=True)
class LegFit:
    """Least-squares R-SLIP leg parameters with standard uncertainties (from the Jacobian).

    k_t [N m/rad], l [m], radius [m]; rms_m: rms deflection residual [m]; n: measurements;
    corr: correlation of the k_t and l estimates.
    """

    k_t: float
    k_t_std: float
    l: float
    l_std: float
    radius: float
    n: int
    rms_m: float
    corr: float

    @property
    def l_over_r(self) -> float:
        """l / radius."""
        return self.l / self.radius

    def to_dict(self) -> dict:
        """The fields, l_over_r and the unit of each."""
        d = asdict(self)
        d["l_over_r"] = self.l_over_r
        d["units"] = {"k_t": "N m/rad", "k_t_std": "N m/rad", "l": "m", "l_std": "m", "radius": "m",
                      "rms_m": "m", "l_over_r": "1", "corr": "1"}
        return d


def _start(theta, force, meas, r: float, l_max: float, source: str) -> tuple[float, float]:
    """The start of the fit: the best l on a grid, with its optimal k_t (linear in 1/k_t)."""
    best = None
    for l in np.linspace(0.02, 0.98, 49) * l_max:
        g = deflection(theta, force, 1.0, l, r)
        inv_kt = float(g @ meas / (g @ g))
        if inv_kt <= 0:
            continue
        rss = float(np.sum((g * inv_kt - meas) ** 2))
        if best is None or rss < best[0]:
            best = (rss, 1 / inv_kt, l)
    if best is None:
        raise ValueError(f"{source}: the deflections do not increase with force along the contact→hip direction")
    return best[1], best[2]


def fit_leg(data, radius: float) -> LegFit:
    """Fit k_t [N m/rad] and l [m] of the R-SLIP leg to force-deflection data (section 7).

    ``data``: a CSV path (format in the module docstring) or an (n, 3) array of theta_t_deg,
    force_N, deflection_m. ``radius``: leg radius r [m]. Minimises the deflection residuals of
    :func:`rslip.leg.compliance.rslip_deflection` (scipy.optimize.least_squares, l bounded so
    that the spring lies before the first contact point); standard uncertainties are
    s·sqrt(diag((JᵀJ)⁻¹)) with s² = RSS/(n - 2). ValueError naming the bad input.
    """
    r = positive("radius", radius)
    from_file = isinstance(data, (str, Path))
    source = str(data) if from_file else "data"
    a = read_leg_csv(data, r) if from_file else check_data(data, radius=r)
    theta = np.radians(a[:, 0])
    force, meas = a[:, 1], a[:, 2]
    l_max = bar_length(min(float(theta.min()), math.pi), r) * (1 - 1e-9)

    try:
        with np.errstate(over="raise", invalid="raise", divide="raise"):
            kt0, l0 = _start(theta, force, meas, r, l_max, source)
            sol = least_squares(lambda x: deflection(theta, force, x[0], x[1], r) - meas, [kt0, l0],
                                bounds=([1e-12 * kt0, 1e-9 * l_max], [np.inf, l_max]),
                                x_scale=[kt0, l0], xtol=1e-14, ftol=1e-14, gtol=1e-14)
    except FloatingPointError as e:
        raise ValueError(f"{source}: the fit left the range of floating point numbers ({e})") from None
    n = len(meas)
    s2 = 2 * sol.cost / max(n - 2, 1)
    J = sol.jac
    try:
        cov = s2 * np.linalg.inv(J.T @ J)
    except np.linalg.LinAlgError:
        raise ValueError(f"{source}: k_t and l cannot be separated by these measurements (singular Jacobian)") from None
    std = np.sqrt(np.clip(np.diag(cov), 0, None))
    corr = float(cov[0, 1] / (std[0] * std[1])) if std[0] > 0 and std[1] > 0 else 0.0
    return LegFit(float(sol.x[0]), float(std[0]), float(sol.x[1]), float(std[1]), r, n,
                  math.sqrt(2 * sol.cost / n), corr)
