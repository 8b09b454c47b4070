r"""The half-circular leg (section 2, tables 1 and 2) and the R-SLIP leg fit (section 7).

Geometry and units
------------------
Fixed axes as in eq. (4): the arc's center O at the origin, the hip P_H = (0, r) on top, the arc
on the +h side, h horizontal and v vertical (up). A point of the arc at angle ψ from P_H (about
O) is r (sin ψ, cos ψ); the contact point P_c is at ψ = θ_t (θ_t = π: the half circle's end P_E)::

        P_H  hip (clamped; the R-SLIP's mass)
        |'.
        |   * P_T  R-SLIP torsion spring on the rim, at ψ_T = 2 asin(l / 2r) (chord l from P_H)
        |    \
      O +     |
        |    /
        |   * P_c  contact point at ψ = θ_t, loaded by F
        |.'
        P_E  (θ_t = 180°)

* The **material** (a thin elastic arc, bending stiffness EI, clamped at P_H) has the compliance
  C(θ_t) of eq. (1)-(4), derived in derive/arc.py and read from generated/arc.py, in units of
  r³/(2 EI): the contact point moves by r³/(2 EI) C F. Its principal stiffnesses (eq. 5-7) are
  k_s = 1/λ_max (soft) and k_h = 1/λ_min (hard), in units of 2 EI / r³ (table 1).
* The **R-SLIP leg** is a torsion spring k_t at P_T on the rim, a rigid bar P_T→P_H of length l
  (the mass at P_H; with l/r = 0.082/0.075 by default) and a rigid arc P_T→P_c. With P_T held
  (the bar clamped at the hip) a small spring rotation Δφ moves P_c by a·Δφ perpendicular to
  the chord P_T P_c, of length a = 2 r sin((θ_t - ψ_T)/2). A force F along u, the unit vector
  P_c→P_H, has the moment arm h = l sin((θ_t - ψ_T)/2) about P_T (the distance of P_T from the
  line P_c P_H; inscribed-angle theorem), so the deflection along u is F h² / k_t.

Table 2, as read here (the paper does not spell out its construction)
--------------------------------------------------------------------
The force at the contact point points towards P_H (figure 2(e)). Columns computed by
:func:`table2`, all normalised at θ_t = 180°:

* ``ks_ratio`` k_s/k_s,180: the material's soft principal stiffness of table 1. This is the
  paper's column: it agrees to the printed digits except at 120°, where ours is 2.414989, 1.1e-5
  below the rounding boundary of the paper's 2.42.
* ``k_arc_ratio``: the material's linear stiffness along u, 1/(uᵀ C u).
* ``k_rslip_ratio``: the R-SLIP's linear stiffness along u, k_t/h² ∝ 1/a².
* ``kt_arm_ratio``: k_t/a ∝ 1/a, the force per radian of spring rotation. The paper's
  k_t/k_t,180 column is reproduced to its printed digits by this quantity (not by the linear
  stiffness k_t/a², which rises about four times faster), with P_T at ψ_T ≈ 69.0° (l/r ≈ 1.133)
  instead of the robot's 66.3° (l/r = 1.093): see :func:`paper_table2_spring_angle`.
* ``delta_deg`` δ: the direction of the material's deflection C u minus the direction of the
  R-SLIP's deflection (perpendicular to P_T P_c, taken with a positive component along u),
  degrees, positive counter-clockwise in the fixed axes. The paper prints the signed values
  under the heading |δ|. At the robot's l/r, δ is the paper's minus 1.4° (±0.1°) at every θ_t;
  with ψ_T = 69.0° it agrees to the printed digits.

Force-deflection data for :func:`fit_leg` (CSV)
-----------------------------------------------
A text file with a header row ``theta_t_deg,force_N,deflection_m`` and one measurement a row;
blank lines and lines starting with ``#`` are ignored. Columns:

* ``theta_t_deg``: contact position, the angle of the contact point from the hip P_H about the
  arc's center, degrees (180 = the leg's tip P_E; it must lie beyond the spring, ψ_T < θ_t < 360).
* ``force_N``: the force applied at the contact point, along the contact→hip direction u, N.
* ``deflection_m``: the measured displacement of the contact point (relative to the hip) along
  that direction, m, positive when the contact point approaches the hip.

Measurements at two contact positions at least are needed to separate k_t from l. The shipped
example ``rslip/data/leg_example.csv`` comes from :func:`write_example_csv` (``python -m rslip.leg``):
the forward model :func:`rslip_deflection` with r = 0.075 m, l = 0.082 m, k_t = 22.8/3 N m/rad
(table 3's tripod stiffness shared by three legs), θ_t = 90°…180° in 15° steps, forces 2.5-10 N,
and Gaussian deflection noise of 0.02 mm (seed 20140723).

CLI: :func:`register_cli` adds ``leg-compliance`` and ``fit-leg``. Library angles are radians,
CLI and table angles degrees.
"""
from __future__ import annotations

import argparse
import csv
import math
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import NamedTuple

import numpy as np
from scipy.optimize import least_squares, minimize_scalar

from rslip.model import generated_module
from rslip.params import DEFAULT_L_OVER_R

# generated/arc.py (written by `python -m derive` from derive/arc.py), through rslip.model
_arc = generated_module("arc")

#: the contact angles of tables 1 and 2, degrees
THETA_T_DEG = (180, 165, 150, 135, 120, 105, 90)

#: the paper's table 1: θ_t (deg) → (k_s, k_h, k_h/k_s), stiffness in units of 2EI/r³
PAPER_TABLE1 = {
    180: (0.09, 0.84, 9.49), 165: (0.10, 1.19, 11.51), 150: (0.13, 1.79, 14.18),
    135: (0.16, 2.85, 17.81), 120: (0.21, 4.86, 22.90), 105: (0.30, 9.03, 30.32),
    90: (0.45, 18.74, 41.77),
}

#: the paper's table 2: θ_t (deg) → (k_s/k_s,180, k_t/k_t,180, δ in degrees)
PAPER_TABLE2 = {
    180: (1.0, 1.0, -3.6), 165: (1.18, 1.11, -0.1), 150: (1.44, 1.27, 3.3), 135: (1.82, 1.51, 6.6),
    120: (2.42, 1.91, 9.9), 105: (3.39, 2.67, 13.1), 90: (5.10, 4.52, 16.2),
}

#: table 3's robot leg: radius and bar length (m); k_t per leg (the model's is three legs')
ROBOT_RADIUS = 0.075
ROBOT_BAR = 0.082
ROBOT_KT_PER_LEG = 22.8 / 3

EXAMPLE_CSV = Path(__file__).resolve().parent / "data" / "leg_example.csv"
CSV_COLUMNS = ("theta_t_deg", "force_N", "deflection_m")

STIFFNESS_UNIT = "2EI/r^3"
COMPLIANCE_UNIT = "r^3/(2EI)"


# --- validators ---------------------------------------------------------------------------

def _finite(name: str, value) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return v


def _positive(name: str, value) -> float:
    v = _finite(name, value)
    if v <= 0:
        raise ValueError(f"{name} must be positive, got {value!r}")
    return v


def _contact_angle(name: str, value) -> float:
    v = _finite(name, value)
    if not 0 < v <= math.pi + 1e-12:
        raise ValueError(f"{name} must lie in (0, π] rad (0-180°, a point of the half circle), got {value!r}")
    return v


# --- the material: compliance and principal stiffness (eq. 4-7, table 1) ---------------------

def arc_compliance(theta_t: float) -> np.ndarray:
    """Compliance C of the half-circular leg loaded at contact angle ``theta_t`` [rad], (2, 2).

    Fixed axes (h, v) of eq. (4), units r³/(2 EI): the contact point moves by r³/(2 EI) C F.
    ``theta_t`` in (0, π]; C(π) is eq. (4), [[3π, -4], [-4, π]].
    """
    t = _contact_angle("theta_t", theta_t)
    return np.array(_arc.compliance(t), dtype=float)


@dataclass(frozen=True)
class ArcStiffness:
    """Principal stiffnesses of the arc at one contact angle (eq. 5-7).

    k_s, k_h: soft and hard principal stiffness [2EI/r³]; dir_s, dir_h: their unit directions
    in the fixed axes (h, v), with a non-negative h component (a line has no sign).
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


class Table1Row(NamedTuple):
    """One column of table 1: θ_t [deg], k_s and k_h [2EI/r³], k_h/k_s."""

    theta_t_deg: float
    k_s: float
    k_h: float
    ratio: float


def table1(theta_t_deg=THETA_T_DEG) -> list[Table1Row]:
    """Table 1: principal stiffnesses of the arc at the contact angles ``theta_t_deg`` (degrees)."""
    rows = []
    for d in theta_t_deg:
        s = arc_stiffness(math.radians(_finite("theta_t_deg", d)))
        rows.append(Table1Row(float(d), s.k_s, s.k_h, s.ratio))
    return rows


def paper_rounded_ratio(row: Table1Row, digits: int = 4) -> float:
    """k_h/k_s from k_h and k_s first rounded to ``digits`` decimals.

    The paper's ratio row is reproduced to all its printed digits by this recipe (with four
    decimals); the exact ratio, rounded to two decimals, differs in the last digit at 180°,
    165°, 150°, 120° and 90°.
    """
    return round(row.k_h, digits) / round(row.k_s, digits)


# --- the R-SLIP leg: geometry, forward model ---------------------------------------------------

def spring_angle(l: float, r: float) -> float:
    """ψ_T: angle of the spring point P_T from the hip P_H about the center [rad], chord l.

    The mass (at P_H) and P_T both lie on the rim in the natural configuration, so
    ψ_T = 2 asin(l / 2r). Raises ValueError unless 0 < l < 2r.
    """
    l = _positive("l", l)
    r = _positive("r", r)
    if l >= 2 * r:
        raise ValueError(f"l must be below 2 r (a chord of the rim), got l/r = {l / r:.6g}")
    return 2 * math.asin(l / (2 * r))


def _rim(angle, r=1.0):
    angle = np.asarray(angle, dtype=float)
    return r * np.stack([np.sin(angle), np.cos(angle)], axis=-1)


def rslip_deflection(theta_t, force, k_t: float, l: float, r: float):
    """Small deflection of the R-SLIP leg along the contact→hip direction [length].

    Torsion spring ``k_t`` [torque/rad] at P_T on the rim, rigid arc P_T→P_c, rigid bar of
    length ``l`` P_T→P_H, the bar held at the hip; rim radius ``r``. ``force`` along u (P_c→P_H);
    ``theta_t`` [rad] the contact angle from P_H (scalar or array, broadcast with ``force``).
    Returns F h²/k_t with h = l sin((θ_t - ψ_T)/2), positive when P_c approaches P_H.
    """
    k_t = _positive("k_t", k_t)
    psi_t = spring_angle(l, r)
    t = np.asarray(theta_t, dtype=float)
    if not np.all(np.isfinite(t)) or np.any(t <= psi_t) or np.any(t >= 2 * math.pi):
        raise ValueError(f"theta_t must lie beyond the spring, in ({math.degrees(psi_t):.4g}°, 360°) "
                         f"for l/r = {l / r:.4g}")
    h = l * np.sin((t - psi_t) / 2)
    out = np.asarray(force, dtype=float) * h**2 / k_t
    return float(out) if out.ndim == 0 else out


def arc_deflection(theta_t, force, EI: float, r: float):
    """Deflection of the elastic arc (the material) along the contact→hip direction [length].

    ``EI`` bending stiffness [force length²], ``r`` radius, ``force`` along u (P_c→P_H),
    ``theta_t`` [rad] in (0, π] (scalar or array). Returns F uᵀCu r³/(2 EI).
    """
    EI = _positive("EI", EI)
    r = _positive("r", r)
    t = np.asarray(theta_t, dtype=float)
    uCu = np.vectorize(lambda x: _along_hip(x)[1], otypes=[float])(t)
    out = np.asarray(force, dtype=float) * uCu * r**3 / (2 * EI)
    return float(out) if out.ndim == 0 else out


def _along_hip(theta_t: float):
    """(u, uᵀ C u, C u) at one contact angle: u the unit vector P_c→P_H (fixed axes)."""
    C = arc_compliance(theta_t)
    pc = _rim(theta_t)
    u = _rim(0.0) - pc
    u = u / np.linalg.norm(u)
    D = C @ u
    return u, float(u @ D), D


# --- table 2 ---------------------------------------------------------------------------------

class Table2Row(NamedTuple):
    """One column of table 2, our construction (see the module docstring), normalised at 180°.

    theta_t_deg [deg]; ks_ratio: material soft principal stiffness; k_arc_ratio: material
    stiffness along u; k_rslip_ratio: R-SLIP linear stiffness along u (k_t/h²); kt_arm_ratio:
    R-SLIP k_t/a; delta_deg: material minus R-SLIP deflection direction [deg]; and the paper's
    three values.
    """

    theta_t_deg: float
    ks_ratio: float
    k_arc_ratio: float
    k_rslip_ratio: float
    kt_arm_ratio: float
    delta_deg: float
    paper_ks_ratio: float | None
    paper_kt_ratio: float | None
    paper_delta_deg: float | None


def _table2_raw(theta_t: float, psi_t: float):
    s = arc_stiffness(theta_t)
    u, uCu, D = _along_hip(theta_t)
    d = _rim(theta_t) - _rim(psi_t)  # P_T → P_c, the rigid arc's chord (unit radius)
    a = float(np.linalg.norm(d))
    h = abs(d[0] * u[1] - d[1] * u[0])  # moment arm of a force along u about P_T
    perp = np.array([-d[1], d[0]])  # R-SLIP deflection direction at P_c
    perp *= np.sign(perp @ u)
    delta = math.degrees(math.atan2(D[1], D[0]) - math.atan2(perp[1], perp[0]))
    delta = (delta + 180) % 360 - 180
    return s.k_s, 1 / uCu, float(1 / h**2), 1 / a, delta


def table2(l_over_r: float = DEFAULT_L_OVER_R, theta_t_deg=THETA_T_DEG) -> list[Table2Row]:
    """Table 2: stiffness trends of the material and the R-SLIP along the loading direction.

    ``l_over_r`` places the R-SLIP's spring P_T on the rim at the chord l from the hip (default:
    the robot's 0.082/0.075). Ratios are normalised at θ_t = 180°. Each row carries the
    paper's values (None at angles the paper does not list). See the module docstring for
    what each column means and how it compares with the paper.
    """
    psi_t = spring_angle(_positive("l_over_r", l_over_r), 1.0)
    ref = _table2_raw(math.pi, psi_t)
    rows = []
    for deg in theta_t_deg:
        t = math.radians(_finite("theta_t_deg", deg))
        if t <= psi_t:
            raise ValueError(f"theta_t_deg: {deg!r}° is not beyond the spring at {math.degrees(psi_t):.4g}°")
        raw = _table2_raw(t, psi_t)
        paper = PAPER_TABLE2.get(round(float(deg), 9), (None, None, None))
        rows.append(Table2Row(float(deg), *(float(raw[i] / ref[i]) for i in range(4)), float(raw[4]), *paper))
    return rows


def paper_table2_spring_angle() -> dict:
    """Where the paper's table 2 puts the spring: ψ_T fitted to its δ row and to its k_t row.

    A diagnosis of table 2, not used to compute it: each of the paper's two R-SLIP rows, on its
    own, is fitted by one angle ψ_T (P_T on the rim), reading the k_t row as k_t/a (see the
    module docstring). Returns ψ_T [deg] and l/r = 2 sin(ψ_T/2) of both fits and the rms misfit.
    """
    deg = np.array(THETA_T_DEG, dtype=float)
    paper = np.array([PAPER_TABLE2[int(d)] for d in deg])

    def cols(psi_deg):
        lr = 2 * math.sin(math.radians(psi_deg) / 2)
        rows = table2(lr, deg)
        return np.array([r.kt_arm_ratio for r in rows]), np.array([r.delta_deg for r in rows])

    out = {}
    for key, k, col in (("delta", 1, 2), ("kt", 0, 1)):
        res = minimize_scalar(lambda p: float(np.sum((cols(p)[k] - paper[:, col]) ** 2)),
                              bounds=(40.0, 85.0), method="bounded", options={"xatol": 1e-4})
        out[f"psi_t_deg_from_{key}"] = float(res.x)
        out[f"l_over_r_from_{key}"] = 2 * math.sin(math.radians(res.x) / 2)
        out[f"rms_{key}"] = math.sqrt(res.fun / len(deg))
    return out


# --- the leg fit of section 7 ------------------------------------------------------------------

def read_leg_csv(path) -> np.ndarray:
    """Read force-deflection data (format in the module docstring) → array (n, 3) in CSV units."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"data: no such file {str(path)!r}")
    with path.open(newline="") as f:
        lines = [ln for ln in f if ln.strip() and not ln.lstrip().startswith("#")]
    reader = csv.reader(lines)
    header = next(reader, None)
    if header is None or tuple(h.strip() for h in header) != CSV_COLUMNS:
        raise ValueError(f"data: {path.name} must start with the header {','.join(CSV_COLUMNS)}, got {header!r}")
    rows = []
    for i, rec in enumerate(reader, start=2):
        if len(rec) != 3:
            raise ValueError(f"data: {path.name} row {i} has {len(rec)} fields, expected 3")
        try:
            rows.append([float(x) for x in rec])
        except ValueError:
            raise ValueError(f"data: {path.name} row {i} is not numeric: {rec!r}") from None
    return _check_data(np.array(rows, dtype=float).reshape(-1, 3))


def _check_data(data) -> np.ndarray:
    try:
        a = np.asarray(data, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("data must be a CSV path or an (n, 3) array of theta_t_deg, force_N, deflection_m") from None
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"data must have 3 columns ({', '.join(CSV_COLUMNS)}), got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError("data: all values must be finite")
    if len(np.unique(a[:, 0])) < 2 or len(a) < 3:
        raise ValueError("data: need 3 measurements at 2 contact positions at least to separate k_t from l")
    if np.any(a[:, 1] == 0):
        raise ValueError("data: force_N must be non-zero")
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
        return self.l / self.radius

    def to_dict(self) -> dict:
        d = asdict(self)
        d["l_over_r"] = self.l_over_r
        d["units"] = {"k_t": "N m/rad", "k_t_std": "N m/rad", "l": "m", "l_std": "m", "radius": "m",
                      "rms_m": "m", "l_over_r": "1", "corr": "1"}
        return d


def fit_leg(data, radius: float) -> LegFit:
    """Fit k_t [N m/rad] and l [m] of the R-SLIP leg to force-deflection data (section 7).

    ``data``: a CSV path (format in the module docstring) or an (n, 3) array of theta_t_deg,
    force_N, deflection_m. ``radius``: leg radius r [m]. Minimises the deflection residuals of
    :func:`rslip_deflection` (scipy.optimize.least_squares, l bounded so that the spring lies
    before the first contact point); standard uncertainties are s·sqrt(diag((JᵀJ)⁻¹)) with
    s² = RSS/(n - 2).
    """
    r = _positive("radius", radius)
    a = read_leg_csv(data) if isinstance(data, (str, Path)) else _check_data(data)
    theta = np.radians(a[:, 0])
    force, meas = a[:, 1], a[:, 2]
    if np.any(theta <= 0) or np.any(theta >= 2 * math.pi):
        raise ValueError("data: theta_t_deg must lie in (0, 360)")
    l_max = 2 * r * math.sin(theta.min() / 2) if theta.min() < math.pi else 2 * r
    l_max *= 1 - 1e-9

    def shape(l):  # deflection per unit force times k_t
        return l**2 * np.sin((theta - 2 * np.arcsin(l / (2 * r))) / 2) ** 2

    # start: the best l on a grid, with its optimal k_t (linear in 1/k_t)
    best = None
    for l in np.linspace(0.02, 0.98, 49) * l_max:
        g = shape(l) * force
        inv_kt = float(g @ meas / (g @ g))
        if inv_kt <= 0:
            continue
        rss = float(np.sum((g * inv_kt - meas) ** 2))
        if best is None or rss < best[0]:
            best = (rss, 1 / inv_kt, l)
    if best is None:
        raise ValueError("data: the deflections do not increase with force along the contact→hip direction")
    _, kt0, l0 = best

    def residuals(x):
        return force * shape(x[1]) / x[0] - meas

    sol = least_squares(residuals, [kt0, l0], bounds=([1e-12 * kt0, 1e-9 * l_max], [np.inf, l_max]),
                        x_scale=[kt0, l0], xtol=1e-14, ftol=1e-14, gtol=1e-14)
    n = len(meas)
    dof = max(n - 2, 1)
    s2 = 2 * sol.cost / dof
    J = sol.jac
    try:
        cov = s2 * np.linalg.inv(J.T @ J)
    except np.linalg.LinAlgError:
        raise ValueError("data: k_t and l cannot be separated by these measurements (singular Jacobian)") from None
    std = np.sqrt(np.clip(np.diag(cov), 0, None))
    corr = float(cov[0, 1] / (std[0] * std[1])) if std[0] > 0 and std[1] > 0 else 0.0
    return LegFit(float(sol.x[0]), float(std[0]), float(sol.x[1]), float(std[1]), r, n,
                  math.sqrt(2 * sol.cost / n), corr)


def example_data(*, k_t: float = ROBOT_KT_PER_LEG, l: float = ROBOT_BAR, r: float = ROBOT_RADIUS,
                 theta_t_deg=THETA_T_DEG, forces=(2.5, 5.0, 7.5, 10.0), noise_m: float = 2e-5,
                 seed: int = 20140723) -> np.ndarray:
    """Synthetic force-deflection data (n, 3) from :func:`rslip_deflection` plus Gaussian noise.

    Defaults: the robot's leg (r = 0.075 m, l = 0.082 m, k_t = 22.8/3 N m/rad), 0.02 mm noise.
    """
    rng = np.random.default_rng(seed)
    th, f = np.meshgrid(np.asarray(theta_t_deg, dtype=float), np.asarray(forces, dtype=float), indexing="ij")
    th, f = th.ravel(), f.ravel()
    d = rslip_deflection(np.radians(th), f, k_t, l, r) + rng.normal(0.0, noise_m, th.shape)
    return np.column_stack([th, f, d])


def write_example_csv(path=EXAMPLE_CSV) -> Path:
    """Write :func:`example_data` as rslip/data/leg_example.csv (``python -m rslip.leg``)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    data = example_data()
    lines = [
        "# R-SLIP leg force-deflection data (format: rslip/leg.py docstring). Synthetic, written by",
        "# `python -m rslip.leg`: rslip_deflection with r = 0.075 m, l = 0.082 m, k_t = 22.8/3 N m/rad,",
        "# Gaussian deflection noise 0.02 mm, seed 20140723. Force along contact->hip, deflection along it.",
        ",".join(CSV_COLUMNS),
    ]
    lines += [f"{t:g},{f:g},{d:.6e}" for t, f, d in data]
    path.write_text("\n".join(lines) + "\n")
    return path


# --- CLI ------------------------------------------------------------------------------------------

def _table1_text(rows) -> str:
    head = "theta_t [deg] " + " ".join(f"{r.theta_t_deg:7.0f}" for r in rows)
    lines = [f"Table 1: principal stiffness of the half-circular leg [{STIFFNESS_UNIT}]", head]
    for name, key in (("k_s", "k_s"), ("k_h", "k_h"), ("k_h/k_s", "ratio")):
        lines.append(f"{name:13s} " + " ".join(f"{getattr(r, key):7.3f}" for r in rows))
        lines.append(f"{'  (paper)':13s} " + " ".join(
            f"{PAPER_TABLE1[int(r.theta_t_deg)][('k_s', 'k_h', 'ratio').index(key)]:7.2f}"
            if int(r.theta_t_deg) in PAPER_TABLE1 else "      -" for r in rows))
    return "\n".join(lines)


def _table2_text(rows, l_over_r) -> str:
    lines = [f"Table 2: stiffness trends along the contact->hip direction (normalised at 180°), "
             f"R-SLIP spring at l/r = {l_over_r:.4g}",
             "theta_t [deg]        " + " ".join(f"{r.theta_t_deg:7.0f}" for r in rows)]
    for label, key in (("k_s/k_s,180", "ks_ratio"), ("  (paper)", "paper_ks_ratio"),
                       ("arc along u", "k_arc_ratio"), ("R-SLIP k_t/h^2", "k_rslip_ratio"),
                       ("R-SLIP k_t/a", "kt_arm_ratio"), ("  (paper k_t)", "paper_kt_ratio"),
                       ("delta [deg]", "delta_deg"), ("  (paper)", "paper_delta_deg")):
        vals = [getattr(r, key) for r in rows]
        lines.append(f"{label:20s} " + " ".join("      -" if v is None else f"{v:7.2f}" for v in vals))
    return "\n".join(lines)


def leg_compliance_report(l_over_r: float = DEFAULT_L_OVER_R) -> tuple[dict, str]:
    """The data and text of ``rslip leg-compliance``: tables 1 and 2 beside the paper."""
    t1 = table1()
    t2 = table2(l_over_r)
    data = {
        "rows": [r._asdict() for r in t1],
        "units": {"theta_t_deg": "deg", "k_s": STIFFNESS_UNIT, "k_h": STIFFNESS_UNIT, "ratio": "1",
                  "table2": "ratios normalised at theta_t = 180 deg; delta_deg in deg"},
        "l_over_r": l_over_r,
        "table2": [r._asdict() for r in t2],
        "paper": {"table1": [{"theta_t_deg": k, "k_s": v[0], "k_h": v[1], "ratio": v[2]}
                             for k, v in PAPER_TABLE1.items()],
                  "table2": [{"theta_t_deg": k, "ks_ratio": v[0], "kt_ratio": v[1], "delta_deg": v[2]}
                             for k, v in PAPER_TABLE2.items()]},
    }
    return data, _table1_text(t1) + "\n\n" + _table2_text(t2, l_over_r)


def register_cli(sub, emit, positive_float) -> None:
    """Add ``leg-compliance`` and ``fit-leg`` to the argparse subparsers ``sub``.

    ``emit(args, data, text)`` prints JSON (with ``--json``) or text; ``positive_float`` is the
    argparse type for positive numbers. The commands raise ValueError naming the bad argument.
    """
    p = sub.add_parser("leg-compliance", help="tables 1 and 2: stiffness of the half-circular leg (section 2)",
                       description="Principal stiffness of the half-circular leg (table 1) and the stiffness "
                                   "trends of the leg and the R-SLIP along the loading direction (table 2), "
                                   "beside the paper's values.")
    p.add_argument("--l-over-r", type=positive_float, default=DEFAULT_L_OVER_R, metavar="X",
                   help=f"R-SLIP bar length over leg radius for table 2 (default {DEFAULT_L_OVER_R:.4g})")
    p.add_argument("--json", action="store_true", help="print the result as JSON")

    def cmd_leg_compliance(args):
        if not args.l_over_r < 2:
            raise ValueError(f"--l-over-r must be below 2 (the spring on the rim), got {args.l_over_r:g}")
        data, text = leg_compliance_report(args.l_over_r)
        emit(args, data, text)

    p.set_defaults(fn=cmd_leg_compliance)

    p = sub.add_parser("fit-leg", help="fit the R-SLIP leg's k_t and l to force-deflection data (section 7)",
                       description="Least-squares fit of the torsion stiffness k_t and bar length l of the "
                                   "R-SLIP leg to force-deflection measurements at several contact positions. "
                                   "CSV columns: theta_t_deg,force_N,deflection_m (see rslip/leg.py).")
    p.add_argument("data", metavar="DATA.csv", help="force-deflection measurements (CSV)")
    p.add_argument("--radius", type=positive_float, required=True, metavar="R", help="leg radius, m")
    p.add_argument("--json", action="store_true", help="print the result as JSON")

    def cmd_fit_leg(args):
        try:
            fit = fit_leg(Path(args.data), args.radius)
        except ValueError as e:
            msg = str(e)
            raise ValueError(msg.replace("data:", "DATA.csv:", 1) if msg.startswith("data") else msg) from None
        text = (f"k_t = {fit.k_t:.4g} ± {fit.k_t_std:.2g} N m/rad\n"
                f"l   = {fit.l:.5g} ± {fit.l_std:.2g} m (l/r = {fit.l_over_r:.4g})\n"
                f"{fit.n} measurements, rms residual {fit.rms_m:.3g} m, corr(k_t, l) = {fit.corr:.3f}")
        emit(args, fit.to_dict(), text)

    p.set_defaults(fn=cmd_fit_leg)


# --- reproduce --------------------------------------------------------------------------------

def _draw_figure2(out: Path, l_over_r: float) -> list[str]:
    """Figure 2(d)(e): principal axes, and the material's and R-SLIP's deflection directions."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    psi_t = spring_angle(l_over_r, 1.0)
    fig, axes = plt.subplots(1, 2, figsize=(8, 5), sharey=True)
    arc = _rim(np.linspace(0, math.pi, 200))
    for ax, title in zip(axes, ("(d) principal axes: soft (blue), hard (cyan)",
                                "(e) deflection, force towards P_H:\nmaterial (magenta), R-SLIP (green)")):
        ax.plot(arc[:, 0], arc[:, 1], "k-", lw=1.5)
        pt = _rim(psi_t)
        ax.plot(*pt, "ks", ms=6)
        ax.annotate("P_T", pt, textcoords="offset points", xytext=(6, 4))
        ax.annotate("P_H", _rim(0.0), textcoords="offset points", xytext=(-22, 0))
        ax.set_title(title, fontsize=9)
        ax.set_aspect("equal")
        ax.set_xlim(-0.4, 1.4)
    L = 0.25
    for deg in THETA_T_DEG:
        t = math.radians(deg)
        pc = _rim(t)
        s = arc_stiffness(t)
        for ax in axes:
            ax.plot(*pc, "o", color="red", ms=5)
        for d, c in ((s.dir_s, "tab:blue"), (s.dir_h, "c")):
            d = np.array(d)
            axes[0].plot(*np.column_stack([pc - L * d, pc + L * d]), "--", color=c, lw=1)
        u, _, D = _along_hip(t)
        D = D / np.linalg.norm(D)
        chord = pc - _rim(psi_t)
        perp = np.array([-chord[1], chord[0]]) / np.linalg.norm(chord)
        perp *= np.sign(perp @ u)
        axes[1].plot(*np.column_stack([pc, pc + L * D]), ":", color="m", lw=1.5)
        axes[1].plot(*np.column_stack([pc, pc + L * perp]), "-.", color="g", lw=1)
    fig.suptitle(f"Half-circular leg, contact points at θ_t = 180°…90° (R-SLIP l/r = {l_over_r:.4g})", fontsize=10)
    fig.tight_layout()
    written = []
    for fmt in ("png", "pdf"):
        path = out / f"figure2de.{fmt}"
        fig.savefig(path, dpi=150)
        written.append(str(path))
    plt.close(fig)
    return written


def reproduce_table1(out: Path, quick: bool):
    """Table 1 (and eq. 7) beside the paper: every number to the paper's two decimals."""
    from rslip.reproduce import Row, Section
    s = Section("Table 1: principal stiffness of the half-circular leg (section 2, eq. 5-7)",
                "rslip leg-compliance --json")
    for row in table1():
        pk_s, pk_h, p_ratio = PAPER_TABLE1[int(row.theta_t_deg)]
        tag = f"θ_t = {row.theta_t_deg:g}°"
        for name, paper, ours in (("k_s", pk_s, row.k_s), ("k_h", pk_h, row.k_h)):
            s.rows.append(Row(f"{name} at {tag}", f"{paper:.2f}", f"{ours:.4f}", STIFFNESS_UNIT,
                              round(ours, 2) == paper, "rounded to 2 decimals"))
        rr = paper_rounded_ratio(row)
        if round(row.ratio, 2) == p_ratio:
            note, holds = "rounded to 2 decimals", True
        else:
            note = (f"exact ratio rounds to {row.ratio:.2f}; the paper's {p_ratio:.2f} is the ratio of the "
                    f"stiffnesses rounded to 4 decimals ({round(row.k_h, 4):.4f}/{round(row.k_s, 4):.4f} "
                    f"= {rr:.4f})")
            if math.floor(row.ratio * 100) / 100 == p_ratio:
                note += "; truncating the exact ratio gives it too"
            holds = round(rr, 2) == p_ratio
        s.rows.append(Row(f"k_h/k_s at {tag}", f"{p_ratio:.2f}", f"{row.ratio:.4f}", "1", holds, note))
    s.text = ("The compliance C(θ_t) is derived by Castigliano's theorem in derive/arc.py (the loaded part of the "
              "arc only, moment written for the loaded point, force in the fixed axes of eq. (4)) and "
              "evaluated from generated/arc.py; k_s = 1/λ_max, k_h = 1/λ_min. All 14 stiffnesses round to the "
              "paper's values. Five of the seven printed ratios are not the exact ratio rounded (9.49, 11.51, "
              "14.18, 22.90, 41.77 against 9.50, 11.52, 14.19, 22.89, 41.78): four look truncated, but 22.90 "
              "is rounded up; all seven are reproduced when k_h and k_s are first rounded to four decimals. "
              "At 180° the exact ratio 9.4985 follows from eq. (4) alone.")
    return s


def reproduce_table2(out: Path, quick: bool):
    """Table 2 beside the paper, our construction and the explanation of the differences."""
    from rslip.reproduce import Row, Section
    lr = DEFAULT_L_OVER_R
    s = Section(f"Table 2: stiffness trends of the leg and the R-SLIP (section 2), l/r = {lr:.4g}",
                "rslip leg-compliance --json")
    for row in table2(lr):
        tag = f"θ_t = {row.theta_t_deg:g}°"
        ok = round(row.ks_ratio, 2) == round(row.paper_ks_ratio, 2)
        gap = abs(row.ks_ratio - row.paper_ks_ratio) - 0.005
        s.rows.append(Row(f"k_s/k_s,180 at {tag}", f"{row.paper_ks_ratio:g}", f"{row.ks_ratio:.5f}", "1", None,
                          "table 1's soft stiffness; " + ("agrees to the printed digits" if ok else
                                                          f"rounds differently, {gap:.1e} beyond the rounding "
                                                          "boundary")))
        s.rows.append(Row(f"k_t/k_t,180 at {tag}", f"{row.paper_kt_ratio:g}", f"{row.k_rslip_ratio:.3f}", "1",
                          None, f"R-SLIP linear stiffness along u, k_t/h²; k_t/a gives {row.kt_arm_ratio:.3f}; "
                                f"the material along u: {row.k_arc_ratio:.3f}"))
        s.rows.append(Row(f"δ at {tag}", f"{row.paper_delta_deg:g}", f"{row.delta_deg:.2f}", "deg", None,
                          f"ours − paper = {row.delta_deg - row.paper_delta_deg:+.2f}°"))
    fit = paper_table2_spring_angle()
    alt = table2(fit["l_over_r_from_delta"])
    t2 = table2(lr)
    s.text = (
        "Construction: force at the contact point along u, towards P_H; the R-SLIP's spring P_T on the rim at "
        f"the chord l = {lr:.4g} r from P_H (ψ_T = {math.degrees(spring_angle(lr, 1)):.2f}°), bar held at the "
        "hip. The paper's k_s/k_s,180 row is table 1's soft principal stiffness normalised and agrees to the "
        "printed digits (at 120° ours, 2.414989, is 1.1e-5 short of rounding to the paper's 2.42). Its "
        "k_t/k_t,180 row is not the R-SLIP's linear stiffness along u (k_t/h² ∝ 1/|P_T P_c|², "
        f"{t2[-1].k_rslip_ratio:.1f}× at 90°; the material's own stiffness along u rises to "
        f"{t2[-1].k_arc_ratio:.1f}×): no spring position on the rim makes that quantity fit the row. The row "
        "is reproduced by k_t/|P_T P_c| (force per radian of spring rotation) with the spring at "
        f"ψ_T = {fit['psi_t_deg_from_kt']:.2f}° (l/r = {fit['l_over_r_from_kt']:.4f}, rms {fit['rms_kt']:.4f}). "
        "The paper's δ row is ours shifted by a nearly constant 1.4°: fitting the spring angle to that row "
        f"alone gives ψ_T = {fit['psi_t_deg_from_delta']:.2f}° (l/r = {fit['l_over_r_from_delta']:.4f}, "
        f"rms {fit['rms_delta']:.3f}°), the same spring as the k_t row (e.g. l = 0.085 m for r = 0.075 m, "
        "not table 3's 0.082 m). With that spring: k_t/|P_T P_c| = "
        + " ".join(f"{r.kt_arm_ratio:.2f}" for r in alt) + "; δ = " + " ".join(f"{r.delta_deg:.1f}" for r in alt)
        + " (paper: 1 1.11 1.27 1.51 1.91 2.67 4.52; -3.6 -0.1 3.3 6.6 9.9 13.1 16.2). Compared like for like "
        "along u, the R-SLIP's stiffness also rises more slowly than the material's, as the paper says, but by "
        "more than its 20%. The paper prints the signed δ under the heading |δ|."
    )
    s.figures += _draw_figure2(out, lr)
    return s


def reproduce_sections() -> list:
    """The reproduce sections of this module: table 1 and table 2 (``f(out, quick) -> Section``)."""
    return [reproduce_table1, reproduce_table2]


def _main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m rslip.leg",
                                 description="write the synthetic example rslip/data/leg_example.csv")
    ap.add_argument("--out", type=Path, default=EXAMPLE_CSV, help="output file (default: the shipped example)")
    args = ap.parse_args(argv)
    print(f"wrote {write_example_csv(args.out)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(_main())
