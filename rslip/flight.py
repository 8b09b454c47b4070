"""Ballistic flight (eq. 12) from lift-off to the next touchdown, and the lift-off checks.

Model-independent and vectorised: every argument may be a numpy array of the same shape.
Units: any consistent system (g in length/time²); angles in rad.
"""
from __future__ import annotations

import numpy as np

#: failure reasons of a stride, in the order they are checked
SINGULAR_LEG = "singular_leg"
NO_LIFTOFF = "no_liftoff"
BACKWARD_LIFTOFF = "backward_liftoff"
APEX_TOO_LOW = "apex_too_low"
SPRING_TENSION = "spring_tension"
OK = "ok"
REASONS = (OK, SPRING_TENSION, SINGULAR_LEG, NO_LIFTOFF, BACKWARD_LIFTOFF, APEX_TOO_LOW)


def ballistic(z, zd, g, t):
    """Height and vertical speed at time t after lift-off at height z with vertical speed zd
    (eq. 12). Plain arithmetic: numpy arrays and CasADi expressions alike."""
    return z + zd * t - 0.5 * g * t**2, zd - g * t


def descent(z, zd, g, h):
    """The descending crossing of height h by a flight from height z with vertical speed zd:
    (ok, t, zd_h), whether it exists (zd² + 2 g (z − h) > 0), its time and the vertical speed
    there (the descending root of eq. 12; t < 0 when the mass is already below h and falling).
    Vectorised."""
    z, zd = np.asarray(z, dtype=float), np.asarray(zd, dtype=float)
    disc = zd**2 + 2 * g * (z - h)
    ok = disc > 0
    zd_h = -np.sqrt(np.where(ok, disc, 0.0))
    return ok, (zd - zd_h) / g, zd_h


def apex_height(z, zd, g):
    """Highest mass height of the flight after lift-off at height z with vertical speed zd."""
    zd = np.asarray(zd, dtype=float)
    return np.asarray(z) + np.maximum(zd, 0.0) ** 2 / (2 * g)


def flight(z, xd, zd, g, h_td):
    """Flight from lift-off (height z, velocity (xd, zd)) down to the touchdown height h_td.

    Returns (flight_time, alpha_next, status): the time to the descending crossing of h_td
    (eq. 12), the next touchdown angle below the horizontal (eq. 17), and ``"ok"``,
    ``"backward_liftoff"`` (xd ≤ 0, eq. 15) or ``"apex_too_low"`` (eq. 16) per element.
    """
    z, xd, zd = (np.asarray(a, dtype=float) for a in (z, xd, zd))
    apex = apex_height(z, zd, g)
    ok_apex = apex > h_td
    _, t_down, zd_td = descent(z, zd, g, h_td)  # exists where the apex clears h_td
    t_f = np.where(ok_apex, t_down, np.nan)
    alpha = np.where(ok_apex, np.arctan2(-zd_td, xd), np.nan)
    status = np.where(xd <= 0, BACKWARD_LIFTOFF, np.where(ok_apex, OK, APEX_TOO_LOW))
    bad = status != OK
    return np.where(bad, np.nan, t_f), np.where(bad, np.nan, alpha), status
