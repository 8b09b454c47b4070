"""What the result types' ``to_dict()`` share: plain JSON values.

:func:`jsonable` turns numpy scalars and arrays, tuples, :class:`rslip.status.Status` members
and complex numbers into JSON types, and NaN or infinite floats into ``None`` (strict JSON:
``json.dumps(..., allow_nan=False)`` accepts the result).
"""
from __future__ import annotations

import enum
import math

import numpy as np


def jsonable(value):
    """``value`` as JSON types (dict, list, str, int, float, bool, None), recursively.

    Enum members become their ``str()`` (a :class:`~rslip.status.Status` its reason), complex
    numbers ``[re, im]`` pairs, non-finite floats ``None``.
    """
    if isinstance(value, enum.Enum):
        return str(value)
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [jsonable(v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, (complex, np.complexfloating)):
        return [jsonable(value.real), jsonable(value.imag)]
    if value is None or isinstance(value, str):
        return value
    raise TypeError(f"no JSON form for {type(value).__name__}")
