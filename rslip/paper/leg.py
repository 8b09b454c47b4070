r"""Section 2 of the paper: tables 1 and 2, figure 2(d)(e), and their report sections.

The half-circular leg's material (rslip.leg.compliance: the arc of eq. 1-7) and the R-SLIP leg
(a torsion spring on the rim) compared at the paper's contact angles, beside the paper's printed
values. Geometry and axes: see :mod:`rslip.leg`. Table angles are degrees.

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
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import NamedTuple

import numpy as np
from scipy.optimize import minimize_scalar

from rslip.leg.compliance import (
    STIFFNESS_UNIT,
    arc_along_hip,
    arc_stiffness,
    bar_length,
    finite,
    hip_direction,
    rim_point,
    rslip_statics,
    spring_angle,
)
from rslip.paper.constants import ROBOT as ROBOT_NAME
from rslip.paper.report import Row, Section
from rslip.robot import robot

#: the contact angles of tables 1 and 2, degrees
THETA_T_DEG = (180, 165, 150, 135, 120, 105, 90)

#: the paper's table 1: θ_t (deg) → (k_s, k_h, k_h/k_s), stiffness in units of 2EI/r³
PAPER_TABLE1 = {
    180: (0.09, 0.84, 9.49), 165: (0.10, 1.19, 11.51), 150: (0.13, 1.79, 14.18),
    135: (0.16, 2.85, 17.81), 120: (0.21, 4.86, 22.90), 105: (0.30, 9.03, 30.32),
    90: (0.45, 18.74, 41.77),
}

#: the paper's table 2: θ_t (deg) → (k_s/k_s,180, k_t/k_t,180, δ in degrees)
PAPER_TABLE2: dict[float, tuple[float, float, float]] = {
    180: (1.0, 1.0, -3.6), 165: (1.18, 1.11, -0.1), 150: (1.44, 1.27, 3.3), 135: (1.82, 1.51, 6.6),
    120: (2.42, 1.91, 9.9), 105: (3.39, 2.67, 13.1), 90: (5.10, 4.52, 16.2),
}

#: table 3's robot; its bar over rim radius places table 2's spring
ROBOT = robot(ROBOT_NAME)
L_OVER_R = ROBOT.bar / ROBOT.radius


# --- table 1 ---------------------------------------------------------------------------------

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
        s = arc_stiffness(math.radians(finite("theta_t_deg", d)))
        rows.append(Table1Row(float(d), s.k_s, s.k_h, s.ratio))
    return rows


def paper_rounded_ratio(row: Table1Row, digits: int = 4) -> float:
    """k_h/k_s from k_h and k_s first rounded to ``digits`` decimals.

    The paper's ratio row is reproduced to all its printed digits by this recipe (with four
    decimals); the exact ratio, rounded to two decimals, differs in the last digit at 180°,
    165°, 150°, 120° and 90°.
    """
    return round(row.k_h, digits) / round(row.k_s, digits)


# --- table 2 ---------------------------------------------------------------------------------

class Table2Row(NamedTuple):
    """One column of table 2, our construction (see the module docstring), normalised at 180°.

    theta_t_deg [deg]; ks_ratio: material soft principal stiffness; k_arc_ratio: material
    stiffness along u; k_rslip_ratio: R-SLIP linear stiffness along u (k_t/h²); kt_arm_ratio:
    R-SLIP k_t/a; delta_deg: material minus R-SLIP deflection direction [deg]; and the paper's
    three values (None at angles the paper does not list).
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


def _table2_raw(theta_t: float, l_over_r: float) -> tuple[float, float, float, float, float]:
    """k_s, 1/(uᵀCu), 1/h², 1/a and δ [deg] at ``theta_t`` [rad], unit radius, bar ``l_over_r``."""
    s = arc_stiffness(theta_t)
    D = arc_along_hip(theta_t)
    u_C_u = float(hip_direction(theta_t) @ D)
    leg = rslip_statics(theta_t, l_over_r, 1.0)
    n = leg.direction
    delta = math.degrees(math.atan2(D[1], D[0]) - math.atan2(n[1], n[0]))
    delta = (delta + 180) % 360 - 180
    return s.k_s, 1 / u_C_u, 1 / leg.arm**2, 1 / leg.chord, delta


def table2(l_over_r: float = L_OVER_R, theta_t_deg=THETA_T_DEG) -> list[Table2Row]:
    """Table 2: stiffness trends of the material and the R-SLIP along the loading direction.

    ``l_over_r`` places the R-SLIP's spring P_T on the rim at the chord l from the hip (default:
    the robot's 0.082/0.075); ``theta_t_deg`` the contact angles [deg]. Ratios are normalised at
    θ_t = 180°. Each row carries the paper's values (None at angles the paper does not list).
    See the module docstring for what each column means and how it compares with the paper.
    """
    psi_t = spring_angle(l_over_r, 1.0)
    ref = _table2_raw(math.pi, l_over_r)
    rows = []
    for deg in theta_t_deg:
        t = math.radians(finite("theta_t_deg", deg))
        if t <= psi_t:
            raise ValueError(f"theta_t_deg: {deg!r}° is not beyond the spring at {math.degrees(psi_t):.4g}°")
        raw = _table2_raw(t, l_over_r)
        paper = PAPER_TABLE2.get(round(float(deg), 9), (None, None, None))
        rows.append(Table2Row(float(deg), *(float(raw[i] / ref[i]) for i in range(4)), float(raw[4]), *paper))  # type: ignore[call-arg]  # starred generator
    return rows


def paper_table2_spring_angle() -> dict:
    """Where the paper's table 2 puts the spring: ψ_T fitted to its δ row and to its k_t row.

    A diagnosis of table 2, not used to compute it: each of the paper's two R-SLIP rows, on its
    own, is fitted by one angle ψ_T (P_T on the rim), reading the k_t row as k_t/a (see the
    module docstring). Returns ψ_T [deg] and l/r = 2 sin(ψ_T/2) of both fits and the rms misfit
    (``psi_t_deg_from_delta``, ``l_over_r_from_delta``, ``rms_delta`` [deg], and ``..._kt``).
    """
    deg = np.array(THETA_T_DEG, dtype=float)
    paper = np.array([PAPER_TABLE2[int(d)] for d in deg])

    def cols(psi_deg):
        rows = table2(bar_length(math.radians(psi_deg), 1.0), deg)
        return np.array([r.kt_arm_ratio for r in rows]), np.array([r.delta_deg for r in rows])

    out = {}
    for key, k, col in (("delta", 1, 2), ("kt", 0, 1)):
        res = minimize_scalar(lambda p: float(np.sum((cols(p)[k] - paper[:, col]) ** 2)),  # noqa: B023 called within its iteration
                              bounds=(40.0, 85.0), method="bounded", options={"xatol": 1e-4})
        out[f"psi_t_deg_from_{key}"] = float(res.x)
        out[f"l_over_r_from_{key}"] = bar_length(math.radians(res.x), 1.0)
        out[f"rms_{key}"] = math.sqrt(res.fun / len(deg))
    return out


# --- figure 2 --------------------------------------------------------------------------------

def draw_figure2(out: Path, l_over_r: float = L_OVER_R) -> list[str]:
    """Figure 2(d)(e): principal axes, and the material's and R-SLIP's deflection directions.

    Writes ``figure2de.png`` and ``.pdf`` into the folder ``out``; returns their paths.
    ``l_over_r``: the R-SLIP's bar over rim radius.
    """
    import matplotlib  # heavy: only when a figure is drawn
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    psi_t = spring_angle(l_over_r, 1.0)
    fig, axes = plt.subplots(1, 2, figsize=(8, 5), sharey=True)
    arc = rim_point(np.linspace(0, math.pi, 200))
    for ax, title in zip(axes, ("(d) principal axes: soft (blue), hard (cyan)",
                                "(e) deflection, force towards P_H:\nmaterial (magenta), R-SLIP (green)")):
        ax.plot(arc[:, 0], arc[:, 1], "k-", lw=1.5)
        pt = rim_point(psi_t)
        ax.plot(*pt, "ks", ms=6)
        ax.annotate("P_T", pt, textcoords="offset points", xytext=(6, 4))
        ax.annotate("P_H", rim_point(0.0), textcoords="offset points", xytext=(-22, 0))
        ax.set_title(title, fontsize=9)
        ax.set_aspect("equal")
        ax.set_xlim(-0.4, 1.4)
    L = 0.25
    for deg in THETA_T_DEG:
        t = math.radians(deg)
        pc = rim_point(t)
        s = arc_stiffness(t)
        for ax in axes:
            ax.plot(*pc, "o", color="red", ms=5)
        for d, c in ((np.array(s.dir_s), "tab:blue"), (np.array(s.dir_h), "c")):
            axes[0].plot(*np.column_stack([pc - L * d, pc + L * d]), "--", color=c, lw=1)
        D = arc_along_hip(t)
        D = D / np.linalg.norm(D)
        n = rslip_statics(t, l_over_r, 1.0).direction
        axes[1].plot(*np.column_stack([pc, pc + L * D]), ":", color="m", lw=1.5)
        axes[1].plot(*np.column_stack([pc, pc + L * n]), "-.", color="g", lw=1)
    fig.suptitle(f"Half-circular leg, contact points at θ_t = 180°…90° (R-SLIP l/r = {l_over_r:.4g})", fontsize=10)
    fig.tight_layout()
    written = []
    for fmt in ("png", "pdf"):
        path = out / f"figure2de.{fmt}"
        fig.savefig(path, dpi=150)
        written.append(str(path))
    plt.close(fig)
    return written


# --- report sections -------------------------------------------------------------------------

def table1_section(out: Path, quick: bool) -> Section:
    """Table 1 (and eq. 7) beside the paper: every number to the paper's two decimals."""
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


def table2_section(out: Path, quick: bool) -> Section:
    """Table 2 beside the paper, our construction and the explanation of the differences; figure 2."""
    lr = L_OVER_R
    s = Section(f"Table 2: stiffness trends of the leg and the R-SLIP (section 2), l/r = {lr:.4g}",
                "rslip leg-compliance --json")
    t2 = table2(lr)
    for row in t2:
        tag = f"θ_t = {row.theta_t_deg:g}°"
        assert row.paper_ks_ratio is not None and row.paper_delta_deg is not None  # the paper's angles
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
    s.figures += draw_figure2(out, lr)
    return s


#: the report sections of section 2, ``f(out, quick) -> Section``
SECTIONS = (table1_section, table2_section)
