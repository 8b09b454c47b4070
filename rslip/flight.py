"""Ballistic flight (eq. 12) from lift-off to the next touchdown, and the lift-off checks.

Model-independent and vectorised: every argument may be a numpy array of the same shape.
Units: any consistent system (g in length/time²); angles in rad.
"""
from __future__ import annotations

import warnings

import numpy as np

from rslip.compat import RslipDeprecationWarning
from rslip.status import Status

#: names of earlier releases, deprecated: the reasons are :class:`rslip.status.Status` members
_DEPRECATED = {"OK": Status.OK, "SPRING_TENSION": Status.SPRING_TENSION, "SINGULAR_LEG": Status.SINGULAR_LEG,
               "NO_LIFTOFF": Status.NO_LIFTOFF, "BACKWARD_LIFTOFF": Status.BACKWARD_LIFTOFF,
               "APEX_TOO_LOW": Status.APEX_TOO_LOW}


def __getattr__(name):
    if name == "REASONS":
        warnings.warn("rslip.flight.REASONS is deprecated; use rslip.Status.reasons() (or Status(code).reason)",
                      RslipDeprecationWarning, stacklevel=2)
        return Status.reasons()
    if name in _DEPRECATED:
        warnings.warn(f"rslip.flight.{name} is deprecated; use rslip.Status.{name}", RslipDeprecationWarning,
                      stacklevel=2)
        return _DEPRECATED[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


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


def touchdown_speed(z, xd, zd, g, h_td):
    """The mass speed at the next touchdown, height h_td, of a flight from lift-off at height z
    with velocity (xd, zd): sqrt(xd² + zd² + 2 g (z − h_td)) (energy is conserved in flight).
    NaN where the flight does not reach h_td. Vectorised."""
    s2 = np.asarray(xd, dtype=float) ** 2 + np.asarray(zd, dtype=float) ** 2 + 2 * g * (np.asarray(z) - h_td)
    return np.sqrt(np.where(s2 >= 0, s2, np.nan))


def flight(z, xd, zd, g, h_td):
    """Flight from lift-off (height z, velocity (xd, zd)) down to the touchdown height h_td.

    Returns (flight_time, alpha_next, status): the time to the descending crossing of h_td
    (eq. 12), the next touchdown angle below the horizontal (eq. 17), and the
    :class:`~rslip.status.Status` code per element (an integer array): ``OK``,
    ``BACKWARD_LIFTOFF`` (xd ≤ 0, eq. 15) or ``APEX_TOO_LOW`` (eq. 16).
    """
    z, xd, zd = (np.asarray(a, dtype=float) for a in (z, xd, zd))
    apex = apex_height(z, zd, g)
    ok_apex = apex > h_td
    _, t_down, zd_td = descent(z, zd, g, h_td)  # exists where the apex clears h_td
    t_f = np.where(ok_apex, t_down, np.nan)
    alpha = np.where(ok_apex, np.arctan2(-zd_td, xd), np.nan)
    status = np.where(xd <= 0, int(Status.BACKWARD_LIFTOFF),
                      np.where(ok_apex, int(Status.OK), int(Status.APEX_TOO_LOW)))
    bad = status != Status.OK
    return np.where(bad, np.nan, t_f), np.where(bad, np.nan, alpha), status
