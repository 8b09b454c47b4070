"""The hip command of a gait file at any time: cubic Hermite inside it, periodic past its end."""
from __future__ import annotations

import math

import numpy as np

from rslip.gaitfile import GaitFile


def hermite(t, tk, qk, qdk):
    """Cubic Hermite interpolation of samples at times t.

    Args:
        t: query times, s, shape (M,), inside [tk[0], tk[-1]].
        tk: sample times, s, shape (N,), increasing. qk, qdk: values and rates, shape (N, n).

    Returns (q, q̇), each shape (M, n).
    """
    i = np.clip(np.searchsorted(tk, t, side="right") - 1, 0, len(tk) - 2)
    h = (tk[i + 1] - tk[i])[:, None]
    s = ((t - tk[i])[:, None]) / h
    q0, q1, v0, v1 = qk[i], qk[i + 1], qdk[i] * h, qdk[i + 1] * h
    s2, s3 = s * s, s * s * s
    q = (2 * s3 - 3 * s2 + 1) * q0 + (s3 - 2 * s2 + s) * v0 + (-2 * s3 + 3 * s2) * q1 + (s3 - s2) * v1
    qd = ((6 * s2 - 6 * s) * q0 + (3 * s2 - 4 * s + 1) * v0 + (-6 * s2 + 6 * s) * q1 + (3 * s2 - 2 * s) * v1) / h
    return q, qd


def command_at(gait: GaitFile, t) -> tuple[np.ndarray, np.ndarray]:
    """The hip command (q [rad], q̇ [rad/s]) of a gait file at times t [s], each shape (len(t), n).

    Inside the file: cubic Hermite from the samples' angles and rates. Past its end: the periodic
    continuation q(t + 2T) = q(t) − 2π with 2T the sidecar's ``gait.cycle_time``. ValueError for
    t before the file's start, or past its end when the file spans less than one leg cycle.
    """
    t = np.atleast_1d(np.asarray(t, dtype=float))
    cyc = float(gait.field("gait.cycle_time"))
    t0, t1 = float(gait.t[0]), float(gait.t[-1])
    if np.any(t < t0 - 1e-12):
        raise ValueError(f"t: the gait file starts at {t0:g} s")
    k = np.where(t > t1, np.ceil((t - t1) / cyc - 1e-12), 0.0)
    tt = t - k * cyc
    if np.any(tt < t0 - 1e-12):
        raise ValueError(f"the gait file {gait.path} spans less than one leg cycle ({cyc:.4g} s), so it cannot be "
                         f"continued past its end ({t1:.4g} s); export more cycles or simulate at most {t1:.4g} s")
    q, qd = hermite(np.clip(tt, t0, t1), gait.t, gait.q, gait.qd)
    return q - 2 * math.pi * k[:, None], qd
