"""Statistics of a simulated run: attitude, flight phases, the summary, profiles over model periods.

Units: SI (s, m, m/s, N, rad); summary keys ending in ``_deg`` are degrees. Pitch is positive
nose-up, roll positive right side down (rotation about +x, the forward axis).
"""
from __future__ import annotations

import math

import numpy as np

#: the units of a run's summary (the ``units`` block of the hexapod commands' JSON)
UNITS = {"time": "s", "length": "m", "speed": "m/s", "force": "N", "torque": "N m",
         "angle": "deg (keys ending _deg)", "rate": "deg/s (keys ending _deg_s)", "shares": "1"}


def euler(quat: np.ndarray):
    """(pitch nose-up, roll right-side-down, yaw left), rad, each shape (N,), from MuJoCo
    quaternions (w, x, y, z), shape (N, 4)."""
    w, x, y, z = np.asarray(quat, dtype=float).T
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch_about_y = np.arcsin(np.clip(2 * (w * y - z * x), -1, 1))
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return -pitch_about_y, roll, yaw


def intervals(mask: np.ndarray, t: np.ndarray) -> list[tuple[float, float]]:
    """Start and end times [s] of the runs of True in ``mask`` (shape (N,), like t)."""
    m = np.concatenate([[False], mask, [False]]).astype(int)
    d = np.diff(m)
    s, e = np.flatnonzero(d == 1), np.flatnonzero(d == -1) - 1
    return [(float(t[a]), float(t[b])) for a, b in zip(s, e)]


def _periods(t: np.ndarray, period: float, settle_periods: int) -> range:
    """Indices k of the whole model periods [kT, (k+1)T) after the settling within the run."""
    k0 = int(math.ceil(settle_periods - 1e-9))
    k1 = int(math.floor(t[-1] / period + 1e-9)) if t.size else k0
    return range(k0, k1)


def flight_periods(run, period: float, settle_periods: int, min_flight: float) -> tuple[list[bool], list[float]]:
    """Per whole model period after the settling: whether it holds a flight phase of at least
    ``min_flight`` s, and its flight time share."""
    flights = [(a, b) for a, b in run.flights if b - a >= min_flight - 1e-12]
    with_flight, shares = [], []
    for k in _periods(run.t, period, settle_periods):
        a, b = k * period, (k + 1) * period
        with_flight.append(any(fa < b and fb > a for fa, fb in flights))
        m = (run.t >= a) & (run.t < b)
        if m.any():
            shares.append(float(run.flight[m].mean()))
    return with_flight, shares


def _deg_stats(name: str, x: np.ndarray) -> dict:
    return {f"{name}_mean_deg": math.degrees(float(np.mean(x))), f"{name}_std_deg": math.degrees(float(np.std(x)))}


def summary(run, *, period: float, settle_periods: int, min_flight: float, weight: float) -> dict:
    """The run's statistics after ``settle_periods`` model periods (``period`` s each).

    Keys: ``mean_speed`` (forward distance / time, m/s), ``flight_share`` (time share with no leg
    on the floor), ``flight_share_per_period_std``, ``periods_with_flight`` (share of whole model
    periods holding a flight phase of at least ``min_flight`` s), ``periods_counted``,
    ``pitch_mean_deg``, ``pitch_std_deg``, ``roll_mean_deg``, ``roll_std_deg``, ``yaw_end_deg``,
    ``lateral_drift`` [m], ``height_mean`` [m], ``mean_vertical_force_over_weight`` (``weight`` in
    N), ``hip_torque_max`` [N m], ``hip_tracking_error_max_deg``, ``spring_deflection_max_deg``,
    ``settle_time`` [s], the time left out. A run shorter than the settling is summarised whole
    (``settle_time`` 0).
    """
    t = run.t
    t_settle = settle_periods * period
    sel = t >= t_settle
    if sel.sum() < 2:
        sel, t_settle = np.ones_like(t, dtype=bool), 0.0
    ts, x = t[sel], run.pos[sel, 0]
    mean_speed = (x[-1] - x[0]) / (ts[-1] - ts[0]) if ts.size > 1 else math.nan
    with_flight, shares = flight_periods(run, period, settle_periods, min_flight)
    deg = math.degrees
    return {
        "mean_speed": float(mean_speed),
        "flight_share": float(run.flight[sel].mean()),
        "flight_share_per_period_std": float(np.std(shares)) if shares else math.nan,
        "periods_with_flight": float(np.mean(with_flight)) if with_flight else math.nan,
        "periods_counted": len(with_flight),
        **_deg_stats("pitch", run.pitch[sel]), **_deg_stats("roll", run.roll[sel]),
        "yaw_end_deg": deg(float(run.yaw[-1])),
        "lateral_drift": float(run.pos[-1, 1] - run.pos[0, 1]),
        "height_mean": float(np.mean(run.pos[sel, 2])),
        "mean_vertical_force_over_weight": float(np.mean(run.grf[sel, 2]) / weight),
        "hip_torque_max": float(np.max(np.abs(run.torque[sel]))),
        "hip_tracking_error_max_deg": deg(float(np.max(np.abs(run.q[sel] - run.q_cmd[sel])))),
        "spring_deflection_max_deg": deg(float(np.max(np.abs(run.spring[sel])))),
        "settle_time": t_settle, "min_flight": min_flight,
    }


def period_profiles(run, period: float, *, settle_periods: int = 2, bins: int = 100):
    """Mean and std over whole model periods (after ``settle_periods``) of the robot's forward and
    vertical velocity and ground force, on a normalised time grid s = t/T − k in [0, 1).

    Within a period each bin holds the average of the samples in it (like a force plate's
    low-pass: the stiff contacts and, with ``rim="capsules"``, the chain's facets make the raw
    contact force ripple). Returns (s, mean, std, count): s, the bin centres, shape (bins,);
    mean and std shape (4, bins) for (v_x [m/s], v_z [m/s], f_x [N], f_z [N]); count, the
    periods averaged.
    """
    s = (np.arange(bins) + 0.5) / bins
    t = run.t
    series = np.vstack([run.vel[:, 0], run.vel[:, 2], run.grf[:, 0], run.grf[:, 2]])
    stacks = []
    for k in _periods(t, period, settle_periods):
        sel = (t >= k * period) & (t < (k + 1) * period)
        idx = np.minimum(((t[sel] / period - k) * bins).astype(int), bins - 1)
        n = np.bincount(idx, minlength=bins)
        if np.any(n == 0):
            continue
        stacks.append(np.vstack([np.bincount(idx, weights=y[sel], minlength=bins) / n for y in series]))
    if not stacks:
        nan = np.full((4, bins), np.nan)
        return s, nan, nan, 0
    a = np.stack(stacks)
    return s, a.mean(axis=0), a.std(axis=0), len(stacks)
