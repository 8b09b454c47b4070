r"""The gait file: a CSV of six hip commands and its JSON sidecar (schema ``rslip.gait`` v1).

Written by :mod:`rslip.export` (or by hand, or by another tool), read by :mod:`rslip.hexapod` and
by robot controllers. This module knows the format only: how the legs are named and grouped,
what the sidecar must hold, and how to write, read and validate both files. It knows nothing of
how a gait is made.

Files
-----
``NAME.csv``: a header row ``t, <joints>, <joints>_rate``, then one row per sample: time [s]
(strictly increasing, from 0), one hip angle per joint [rad], then their rates [rad/s], in the
order of the sidecar's ``joints``; every value finite, printed with 17 significant digits.

``NAME.json`` (the sidecar beside it): ``schema`` = ``"rslip.gait"``, ``schema_version`` = 1, and
at least the fields of :data:`REQUIRED` (``joints``; ``gait.period``, ``gait.cycle_time``, … ;
``robot.mass``, … ; ``initial_state.height``, …), each of its stated kind. Other fields are kept
and passed on (``meta``).

Hip angle convention: :data:`HIP_ANGLE_CONVENTION`.
"""
from __future__ import annotations

import csv
import json
import math
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

#: the format's name, the sidecar's ``schema`` field
SCHEMA = "rslip.gait"
SCHEMA_VERSION = 1

#: joint names in CSV column order
JOINTS = ("hip_front_left", "hip_middle_left", "hip_rear_left",
          "hip_front_right", "hip_middle_right", "hip_rear_right")
#: the two tripods of the alternating tripod gait; A touches down at t = 0, B one model period later
TRIPODS = {"A": ("hip_front_left", "hip_middle_right", "hip_rear_left"),
           "B": ("hip_front_right", "hip_middle_left", "hip_rear_right")}
#: joint name → its tripod
TRIPOD_OF = {j: name for name, js in TRIPODS.items() for j in js}

#: the hip angle q of the gait file's columns, as the sidecar states it
HIP_ANGLE_CONVENTION = (
    "q: angle of the bar from the spring point P_T to the hip, from the body's forward axis +x, "
    "counter-clockwise positive in a side view with x right and z up (right-handed about body -y); "
    "q = pi/2 with P_T straight below the hip; q decreases when running forward; R-SLIP stance: q = theta; "
    "no wrap: q(t + 2T) = q(t) - 2 pi; tripod B: q_B(t) = q_A(t - T)")

#: units of the files' quantities
UNITS = {"time": "s", "angle": "rad", "rate": "rad/s", "length": "m", "mass": "kg", "speed": "m/s",
         "torsion_stiffness": "N m/rad", "linear_stiffness": "N/m", "g": "m/s^2"}

#: required sidecar fields (dotted path) and their kind: "positive", "number" (finite),
#: "nonnegative", "string", "names" (non-empty list of distinct strings)
REQUIRED = {
    "joints": "names",
    "gait.template": "string", "gait.speed": "positive", "gait.alpha_deg": "number",
    "gait.beta_deg": "number", "gait.stance_time": "positive", "gait.flight_time": "nonnegative",
    "gait.period": "positive", "gait.cycle_time": "positive", "gait.flight_share": "nonnegative",
    "gait.mean_speed": "number",
    "robot.name": "string", "robot.mass": "positive", "robot.body_length": "positive",
    "robot.body_width": "positive", "robot.body_height": "positive", "robot.radius": "positive",
    "robot.bar": "positive", "robot.k_t": "positive", "robot.g": "positive",
    "initial_state.x": "number", "initial_state.y": "number", "initial_state.height": "positive",
    "initial_state.forward_velocity": "number", "initial_state.vertical_velocity": "number",
}


class GaitFileError(ValueError):
    """A gait file or sidecar that breaks the format; the message names the file, row, column or field."""


def sidecar_path(csv_path) -> Path:
    """The JSON sidecar beside a gait CSV: same name, suffix .json."""
    return Path(csv_path).with_suffix(".json")


def columns(joints=JOINTS) -> list[str]:
    """The CSV header for ``joints``: ``t``, the angles, then the rates."""
    return ["t", *joints, *(f"{j}_rate" for j in joints)]


@dataclass(frozen=True)
class GaitFile:
    """A gait read back from its CSV and sidecar.

    Attributes:
        path: the CSV.
        t: sample times, s, shape (N,), strictly increasing, N ≥ 2.
        q, qd: hip angles [rad] and rates [rad/s], shape (N, n) in ``joints`` order.
        joints: joint names, length n.
        meta: the sidecar (validated against :data:`REQUIRED`).
    """

    path: Path
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    joints: tuple[str, ...]
    meta: dict

    def field(self, dotted: str):
        """A sidecar field by dotted path (``"gait.period"``)."""
        return _get(self.meta, dotted)


#: the highest start of the body above the floor a gait file may ask for, m (the legs touch at ~0.15 m)
MAX_START_HEIGHT = 2.0


def _get(meta: dict, dotted: str):
    v = meta
    for part in dotted.split("."):
        if not isinstance(v, dict) or part not in v:
            raise KeyError(dotted)
        v = v[part]
    return v


def _check_field(where: str, dotted: str, kind: str, v) -> None:
    bad = f"{where}: field {dotted!r}"
    if kind == "string":
        if not isinstance(v, str) or not v:
            raise GaitFileError(f"{bad} must be a non-empty string, got {v!r}")
        return
    if kind == "names":
        if not isinstance(v, list) or not v or not all(isinstance(s, str) and s for s in v) or len(set(v)) != len(v):
            raise GaitFileError(f"{bad} must be a non-empty list of distinct names, got {v!r}")
        return
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise GaitFileError(f"{bad} must be a finite number, got {v!r}")
    if dotted == "initial_state.height" and v > MAX_START_HEIGHT:
        raise GaitFileError(f"{bad}: the body starts at most {MAX_START_HEIGHT:g} m above the floor, got {v!r}")
    if (kind == "positive" and v <= 0) or (kind == "nonnegative" and v < 0):
        raise GaitFileError(f"{bad} must be {kind}, got {v!r}")


def validate_meta(meta, where: str = "sidecar") -> dict:
    """Check a sidecar dict: schema, version and every :data:`REQUIRED` field. Returns it.

    Raises :class:`GaitFileError` naming ``where`` and the field.
    """
    if not isinstance(meta, dict):
        raise GaitFileError(f"{where}: not a JSON object")
    if meta.get("schema") != SCHEMA or meta.get("schema_version") != SCHEMA_VERSION:
        raise GaitFileError(f"{where}: not an {SCHEMA} v{SCHEMA_VERSION} sidecar (schema {meta.get('schema')!r}, "
                            f"version {meta.get('schema_version')!r})")
    for dotted, kind in REQUIRED.items():
        try:
            v = _get(meta, dotted)
        except KeyError:
            raise GaitFileError(f"{where}: required field {dotted!r} is missing") from None
        _check_field(where, dotted, kind, v)
    return meta


def _atomic_write(path: Path, write) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", newline="") as fh:
            write(fh)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write(path, t, q, qd, meta: dict) -> list[str]:
    """Write a gait: ``path`` (CSV) and its sidecar (``meta`` completed with the schema, the
    columns and the CSV name); returns both paths. Each file is written atomically.

    Args:
        path: the CSV, suffix .csv.
        t: sample times, s, shape (N,). q, qd: angles [rad] and rates [rad/s], shape (N, n) in
            the order of ``meta["joints"]``.
        meta: the sidecar's content (see :data:`REQUIRED`).

    Raises :class:`GaitFileError` for a wrong suffix, shapes, non-finite samples or a sidecar
    that breaks the schema (nothing is written then).
    """
    path = Path(path)
    if path.suffix.lower() != ".csv":
        raise GaitFileError(f"{path}: a gait file must end in .csv")
    meta = {"schema": SCHEMA, "schema_version": SCHEMA_VERSION, **meta}
    joints = meta.get("joints")
    meta["csv"] = path.name
    meta["columns"] = columns(joints) if isinstance(joints, list) else None
    validate_meta(meta, str(sidecar_path(path)))
    data = np.column_stack([np.asarray(t, dtype=float), np.asarray(q, dtype=float), np.asarray(qd, dtype=float)])
    _check_samples(str(path), data, meta["columns"])
    path.parent.mkdir(parents=True, exist_ok=True)

    def write_csv(fh):
        w = csv.writer(fh)
        w.writerow(meta["columns"])
        for row in data:
            w.writerow([repr(float(v)) for v in row])

    _atomic_write(path, write_csv)
    side = sidecar_path(path)
    _atomic_write(side, lambda fh: fh.write(json.dumps(meta, indent=2, allow_nan=False)))
    return [str(path), str(side)]


def _check_samples(where: str, a: np.ndarray, header: list[str]) -> None:
    if a.ndim != 2 or a.shape[1] != len(header):
        raise GaitFileError(f"{where}: samples must have {len(header)} columns ({', '.join(header)}), "
                            f"got shape {a.shape}")
    if a.shape[0] < 2:
        raise GaitFileError(f"{where}: needs at least two samples, got {a.shape[0]}")
    bad = np.argwhere(~np.isfinite(a))
    if bad.size:
        i, j = bad[0]
        raise GaitFileError(f"{where}: row {i + 2}, column {header[j]!r}: {float(a[i, j])!r} is not finite")
    steps = np.diff(a[:, 0])
    if np.any(steps <= 0):
        i = int(np.flatnonzero(steps <= 0)[0]) + 1
        raise GaitFileError(f"{where}: row {i + 2}, column 't': times must increase strictly "
                            f"({float(a[i - 1, 0])!r} then {float(a[i, 0])!r})")


def _read_meta(side: Path) -> dict:
    try:
        meta = json.loads(side.read_text())
    except json.JSONDecodeError as e:
        raise GaitFileError(f"{side}: not valid JSON (line {e.lineno}, column {e.colno}: {e.msg})") from None
    except (OSError, UnicodeDecodeError) as e:
        raise GaitFileError(f"{side}: cannot read it ({e})") from None
    return validate_meta(meta, str(side))


def _read_rows(path: Path, header: list[str]) -> np.ndarray:
    try:
        with open(path, newline="") as fh:
            rows = list(csv.reader(fh))
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise GaitFileError(f"{path}: cannot read it ({e})") from None
    if not rows:
        raise GaitFileError(f"{path}: the file is empty (expected the header {', '.join(header)})")
    if rows[0] != header:
        raise GaitFileError(f"{path}: row 1: the columns {rows[0]} differ from the sidecar's {header}")
    a = np.empty((len(rows) - 1, len(header)))
    for i, row in enumerate(rows[1:]):
        if len(row) != len(header):
            raise GaitFileError(f"{path}: row {i + 2}: {len(row)} values, expected {len(header)}")
        for j, text in enumerate(row):
            try:
                a[i, j] = float(text)
            except ValueError:
                raise GaitFileError(f"{path}: row {i + 2}, column {header[j]!r}: not a number: {text!r}") from None
    return a


def read(path) -> GaitFile:
    """Read and validate a gait CSV and its JSON sidecar.

    Raises :class:`GaitFileError` naming the file, and the row and column or the field, for a
    missing file or sidecar, invalid JSON, a sidecar that breaks :data:`REQUIRED`, an empty
    CSV, a header that differs from the sidecar's joints, a value that is not a finite number,
    fewer than two samples or times that do not increase.
    """
    path = Path(path)
    if not path.is_file():
        raise GaitFileError(f"{path}: gait file does not exist" if not path.exists() else f"{path}: not a file")
    side = sidecar_path(path)
    if not side.is_file():
        raise GaitFileError(f"{path}: no JSON sidecar {side.name!r} beside it (write both with rslip export)")
    meta = _read_meta(side)
    joints = tuple(meta["joints"])
    header = columns(joints)
    a = _read_rows(path, header)
    _check_samples(str(path), a, header)
    n = len(joints)
    return GaitFile(path, a[:, 0], a[:, 1:1 + n], a[:, 1 + n:1 + 2 * n], joints, meta)
