r"""Compliance of the half-circular leg: the elastic arc (the material) and the R-SLIP leg.

* The **material** (a thin elastic arc, bending stiffness EI, clamped at P_H) has the compliance
  C(θ_t) of eq. (1)-(4), derived in derive/arc.py and read from generated/arc.py, in units of
  r³/(2 EI): the contact point moves by r³/(2 EI) C F. Its principal stiffnesses (eq. 5-7) are
  k_s = 1/λ_max (soft) and k_h = 1/λ_min (hard), in units of 2 EI / r³ (table 1).
* The **R-SLIP leg** is a torsion spring k_t at P_T on the rim, a rigid bar P_T→P_H of length l
  (the mass at P_H) and a rigid arc P_T→P_c, the bar held at the hip. Its statics are derived
  in derive/rslip_leg.py and read from generated/rslip_leg.py: a force F along u, the unit vector
  P_c→P_H, has the moment arm h = l sin((θ_t - ψ_T)/2) about P_T; the contact point moves
  perpendicular to the chord P_T P_c (length a), by F h²/k_t along u.

Geometry and axes: see :mod:`rslip.leg`. Angles in radians. Functions taking ``theta_t`` accept
a scalar or an array (broadcast with the other array arguments) where stated.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from rslip.compiled import mapped
from rslip.model import generated_module
from rslip.params import finite, positive

# generated/arc.py and generated/rslip_leg.py (written by `python -m derive`), through rslip.model
_arc = generated_module("arc")
_leg = generated_module("rslip_leg")

#: units of the arc's stiffness and compliance
STIFFNESS_UNIT = "2EI/r^3"
COMPLIANCE_UNIT = "r^3/(2EI)"


# --- validators ---------------------------------------------------------------------------

def contact_angle(name: str, value) -> float:
    """A contact angle of the half circle, in (0, π] rad; ValueError naming ``name`` otherwise."""
    v = finite(name, value)
    if not 0 < v <= math.pi + 1e-12:
        raise ValueError(f"{name} must lie in (0, π] rad (0-180°, a point of the half circle), got {value!r}")
    return v


# --- evaluation of the generated functions ------------------------------------------------

def _mapped(module, name: str, n: int):
    """The generated function ``name`` of ``module`` mapped over n columns (built once per size)."""
    return mapped(getattr(module, name), n)


def _evaluate(module, name: str, *args) -> np.ndarray:
    """A generated function of scalar inputs over broadcast arrays: shape (*broadcast, *out)."""
    arrays = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in args))
    shape, n = arrays[0].shape, arrays[0].size
    if n == 0:
        return np.zeros(shape)
    out = np.asarray(_mapped(module, name, n)(*(a.reshape(1, n) for a in arrays)), dtype=float)
    rows = out.size // n
    out = out.reshape(rows, n).T.reshape(*shape, rows)
    return out[..., 0] if rows == 1 else out


def _scalar_or_array(a: np.ndarray):
    return float(a) if a.ndim == 0 else a


# --- the material: compliance and principal stiffness (eq. 4-7, table 1) ---------------------

def arc_compliance(theta_t: float) -> np.ndarray:
    """Compliance C of the half-circular leg loaded at contact angle ``theta_t`` [rad], (2, 2).

    Fixed axes (h, v) of eq. (4), units r³/(2 EI): the contact point moves by r³/(2 EI) C F.
    ``theta_t`` in (0, π]; C(π) is eq. (4), [[3π, -4], [-4, π]].
    """
    t = contact_angle("theta_t", theta_t)
    return np.array(_arc.compliance(t), dtype=float)


@dataclass(frozen=True)
class ArcStiffness:
    """Principal stiffnesses of the arc at one contact angle (eq. 5-7).

    theta_t [rad]; k_s, k_h: soft and hard principal stiffness [2EI/r³]; dir_s, dir_h: their
    unit directions in the fixed axes (h, v), with a non-negative h component (a line has no sign).
    """

    theta_t: float
    k_s: float
    k_h: float
    dir_s: tuple[float, float]
    dir_h: tuple[float, float]

    @property
    def ratio(self) -> float:
        """k_h / k_s."""
        return self.k_h / self.k_s

    @property
    def soft_angle_deg(self) -> float:
        """Direction of the soft axis from the +h axis, degrees in (-90, 90]."""
        return math.degrees(math.atan2(self.dir_s[1], self.dir_s[0]))


def _line(v: np.ndarray) -> tuple[float, float]:
    v = v / np.linalg.norm(v)
    if v[0] < 0 or (v[0] == 0 and v[1] < 0):
        v = -v
    return float(v[0]), float(v[1])


def arc_stiffness(theta_t: float) -> ArcStiffness:
    """Eigendecomposition of the compliance, M_c = S Λ S⁻¹ (eq. 5-7), at ``theta_t`` [rad].

    The principal stiffness matrix is Λ⁻¹ = S⁻¹ M_c⁻¹ S; k_s = 1/λ_max (soft), k_h = 1/λ_min
    (hard), in units of 2EI/r³. At θ_t = π: k_h = 0.84, k_s = 0.09 (eq. 7).
    """
    C = arc_compliance(theta_t)
    lam, S = np.linalg.eigh(C)  # ascending: λ_min (hard), λ_max (soft)
    if lam[0] <= 0:
        raise ValueError(f"theta_t: the compliance is not positive definite at {theta_t!r} rad")
    return ArcStiffness(float(theta_t), float(1 / lam[1]), float(1 / lam[0]), _line(S[:, 1]), _line(S[:, 0]))


def rim_point(angle, r: float = 1.0) -> np.ndarray:
    """The rim's point at ``angle`` [rad] from P_H about the center, r (sin, cos): shape ``(*angle, 2)``."""
    angle = np.asarray(angle, dtype=float)
    return r * np.stack([np.sin(angle), np.cos(angle)], axis=-1)


def hip_direction(theta_t) -> np.ndarray:
    """u: the unit vector from the contact point at ``theta_t`` [rad] towards the hip P_H, ``(*theta_t, 2)``."""
    return _evaluate(_leg, "hip_direction", theta_t)


def arc_along_hip(theta_t: float) -> np.ndarray:
    """C u: the material's contact-point displacement per unit force along u [r³/(2EI)], (2,).

    ``theta_t`` [rad] in (0, π]; uᵀ C u (the compliance along u) is ``hip_direction(t) @ C u``.
    """
    return arc_compliance(theta_t) @ hip_direction(theta_t)


def arc_deflection(theta_t, force, EI: float, r: float):
    """Deflection of the elastic arc (the material) along the contact→hip direction [length].

    ``EI`` bending stiffness [force length²], ``r`` radius [length], ``force`` [force] along u
    (P_c→P_H), ``theta_t`` [rad] in (0, π] (scalar or array, broadcast with ``force``).
    Returns F uᵀCu r³/(2 EI), positive when the contact point approaches the hip.
    """
    EI = positive("EI", EI)
    r = positive("r", r)
    t = np.asarray(theta_t, dtype=float)
    uCu = np.vectorize(lambda x: float(hip_direction(x) @ arc_along_hip(x)), otypes=[float])(t)
    return _scalar_or_array(np.asarray(force, dtype=float) * uCu * r**3 / (2 * EI))


# --- the R-SLIP leg ------------------------------------------------------------------------

def spring_angle(l: float, r: float) -> float:
    """ψ_T: angle of the spring point P_T from the hip P_H about the center [rad], chord l.

    ``l`` bar length and ``r`` rim radius [length]. The mass (at P_H) and P_T both lie on the
    rim in the natural configuration, so ψ_T = 2 asin(l / 2r). Raises ValueError unless 0 < l < 2r.
    """
    l = positive("l", l)
    r = positive("r", r)
    if l >= 2 * r:
        raise ValueError(f"l must be below 2 r (a chord of the rim), got l/r = {l / r:.6g}")
    return float(_leg.spring_angle(l, r))


def bar_length(psi_t: float, r: float) -> float:
    """The bar length l [length] whose spring point lies at ``psi_t`` [rad] on a rim of radius ``r``.

    The inverse of :func:`spring_angle`, 2 r sin(ψ_T / 2); ``psi_t`` in (0, π].
    """
    psi_t = contact_angle("psi_t", psi_t)
    return float(_leg.bar_length(psi_t, positive("r", r)))


def _beyond_spring(theta_t, l: float, r: float) -> np.ndarray:
    psi_t = spring_angle(l, r)
    t = np.asarray(theta_t, dtype=float)
    if not np.all(np.isfinite(t)) or np.any(t <= psi_t) or np.any(t >= 2 * math.pi):
        raise ValueError(f"theta_t must lie beyond the spring, in ({math.degrees(psi_t):.4g}°, 360°) "
                         f"for l/r = {l / r:.4g}")
    return t


class RslipLegStatics(NamedTuple):
    """The R-SLIP leg under a force along u at one contact angle (lengths in the unit of l, r).

    psi_t: spring angle [rad]; chord: a = |P_T P_c|; arm: h, the moment arm of the force about
    P_T; direction: the unit direction (2,) of the contact point's displacement (perpendicular
    to P_T P_c, with a positive component along u).
    """

    psi_t: float
    chord: float
    arm: float
    direction: np.ndarray


def rslip_statics(theta_t: float, l: float, r: float) -> RslipLegStatics:
    """:class:`RslipLegStatics` at the contact angle ``theta_t`` [rad] for bar ``l`` and radius ``r``.

    ``theta_t`` must lie beyond the spring, ψ_T < θ_t < 2π; ValueError otherwise.
    """
    t = float(_beyond_spring(finite("theta_t", theta_t), l, r))
    return RslipLegStatics(spring_angle(l, r), float(_leg.chord(t, l, r)), float(_leg.moment_arm(t, l, r)),
                           np.array(_leg.deflection_direction(t, l, r), dtype=float).ravel())


def rslip_deflection(theta_t, force, k_t: float, l: float, r: float):
    """Small deflection of the R-SLIP leg along the contact→hip direction [length].

    Torsion spring ``k_t`` [force length/rad] at P_T on the rim, rigid arc P_T→P_c, rigid bar of
    length ``l`` [length] P_T→P_H, the bar held at the hip; rim radius ``r`` [length]. ``force``
    [force] along u (P_c→P_H); ``theta_t`` [rad] the contact angle from P_H (scalar or array,
    broadcast with ``force``). Returns F h²/k_t with h = l sin((θ_t - ψ_T)/2), positive when
    P_c approaches P_H; a float for scalar input, else an array of the broadcast shape.
    """
    k_t = positive("k_t", k_t)
    t = _beyond_spring(theta_t, l, r)
    return _scalar_or_array(deflection(t, force, k_t, l, r))


def deflection(theta_t, force, k_t, l, r) -> np.ndarray:
    """:func:`rslip_deflection` without the checks (for fitting loops): arrays broadcast, [length]."""
    return _evaluate(_leg, "deflection", theta_t, force, k_t, l, r)
