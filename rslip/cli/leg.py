"""``rslip leg-compliance`` and ``rslip fit-leg``: the half-circular leg (sections 2 and 7).

:func:`register` adds both commands to the CLI's subparsers. Every bad input ends in one line
naming the flag or the file (with its line and column) and a nonzero exit: argument types reject
bad numbers while parsing, the commands raise :class:`rslip.cli.common.CliError`. The numerical
modules (rslip.leg.fit with scipy, rslip.paper.leg) are imported by the command that needs them,
so that building the parser stays light.
"""
from __future__ import annotations

import argparse

from rslip.cli.common import CliError, add_json, bounded, emit
from rslip.robot import robot

_ROBOT = robot("rhex2014")
#: table 2's default R-SLIP bar over rim radius: table 3's robot
DEFAULT_L_OVER_R = _ROBOT.bar / _ROBOT.radius
#: the leg radius fit-leg accepts, m
RADIUS_RANGE_M = (1e-3, 10.0)

_positive_ratio = bounded(0.0)


def l_over_r(text: str) -> float:
    """An argparse type for the bar length over the rim radius: in (0, 2) (the spring on the rim)."""
    v = _positive_ratio(text)
    if v >= 2:
        raise argparse.ArgumentTypeError(f"must be below 2 (the spring point on the rim), got {text!r}")
    return v


l_over_r.__name__ = "number"
radius = bounded(*RADIUS_RANGE_M, open_lo=False, unit="m")


def _row_text(label: str, values, fmt: str) -> str:
    return f"{label:20s} " + " ".join("      -" if v is None else format(v, fmt) for v in values)


def table1_text(rows, paper: dict, unit: str) -> str:
    """Table 1 (rows of :class:`rslip.paper.leg.Table1Row`) beside ``paper`` (θ_t → k_s, k_h, ratio)."""
    lines = [f"Table 1: principal stiffness of the half-circular leg [{unit}]",
             _row_text("theta_t [deg]", (r.theta_t_deg for r in rows), "7.0f")]
    for i, (name, key) in enumerate((("k_s", "k_s"), ("k_h", "k_h"), ("k_h/k_s", "ratio"))):
        lines.append(_row_text(name, (getattr(r, key) for r in rows), "7.3f"))
        lines.append(_row_text("  (paper)", (paper[int(r.theta_t_deg)][i] if int(r.theta_t_deg) in paper else None
                                             for r in rows), "7.2f"))
    return "\n".join(lines)


def table2_text(rows, l_over_r_value: float) -> str:
    """Table 2 (rows of :class:`rslip.paper.leg.Table2Row`) with the paper's values, as text."""
    lines = [f"Table 2: stiffness trends along the contact->hip direction (normalised at 180°), "
             f"R-SLIP spring at l/r = {l_over_r_value:.4g}",
             _row_text("theta_t [deg]", (r.theta_t_deg for r in rows), "7.0f")]
    for label, key in (("k_s/k_s,180", "ks_ratio"), ("  (paper)", "paper_ks_ratio"),
                       ("arc along u", "k_arc_ratio"), ("R-SLIP k_t/h^2", "k_rslip_ratio"),
                       ("R-SLIP k_t/a", "kt_arm_ratio"), ("  (paper k_t)", "paper_kt_ratio"),
                       ("delta [deg]", "delta_deg"), ("  (paper)", "paper_delta_deg")):
        lines.append(_row_text(label, (getattr(r, key) for r in rows), "7.2f"))
    return "\n".join(lines)


def leg_compliance_report(l_over_r_value: float = DEFAULT_L_OVER_R) -> tuple[dict, str]:
    """The data and text of ``rslip leg-compliance``: tables 1 and 2 beside the paper.

    ``l_over_r_value``: the R-SLIP's bar over rim radius for table 2, in (0, 2).
    """
    from rslip.paper import leg as paper  # heavy (scipy): only when the command runs

    t1 = paper.table1()
    t2 = paper.table2(l_over_r_value)
    unit = paper.STIFFNESS_UNIT
    data = {
        "rows": [r._asdict() for r in t1],
        "units": {"theta_t_deg": "deg", "k_s": unit, "k_h": unit, "ratio": "1",
                  "table2": "ratios normalised at theta_t = 180 deg; delta_deg in deg"},
        "l_over_r": l_over_r_value,
        "table2": [r._asdict() for r in t2],
        "paper": {"table1": [{"theta_t_deg": k, "k_s": v[0], "k_h": v[1], "ratio": v[2]}
                             for k, v in paper.PAPER_TABLE1.items()],
                  "table2": [{"theta_t_deg": k, "ks_ratio": v[0], "kt_ratio": v[1], "delta_deg": v[2]}
                             for k, v in paper.PAPER_TABLE2.items()]},
    }
    return data, table1_text(t1, paper.PAPER_TABLE1, unit) + "\n\n" + table2_text(t2, l_over_r_value)


def cmd_leg_compliance(args) -> None:
    """Print tables 1 and 2 (``--json``: numbers with units)."""
    try:
        data, text = leg_compliance_report(args.l_over_r)
    except ValueError as e:
        raise CliError(f"--l-over-r: {e}") from None
    emit(args, data, text)


def cmd_fit_leg(args) -> None:
    """Fit k_t and l to the CSV file ``args.data`` for the leg radius ``args.radius`` [m]."""
    from rslip.leg.fit import fit_leg  # heavy (scipy): only when the command runs

    try:
        fit = fit_leg(str(args.data), args.radius)
    except ValueError as e:
        raise CliError(f"DATA.csv: {e}") from None
    text = (f"k_t = {fit.k_t:.4g} ± {fit.k_t_std:.2g} N m/rad\n"
            f"l   = {fit.l:.5g} ± {fit.l_std:.2g} m (l/r = {fit.l_over_r:.4g})\n"
            f"{fit.n} measurements, rms residual {fit.rms_m:.3g} m, corr(k_t, l) = {fit.corr:.3f}")
    emit(args, fit.to_dict(), text)


def register(sub) -> None:
    """Add ``leg-compliance`` and ``fit-leg`` to the argparse subparsers ``sub``."""
    p = sub.add_parser("leg-compliance", help="tables 1 and 2: stiffness of the half-circular leg (section 2)",
                       description="Principal stiffness of the half-circular leg (table 1) and the stiffness "
                                   "trends of the leg and the R-SLIP along the loading direction (table 2), "
                                   "beside the paper's values.")
    p.add_argument("--l-over-r", type=l_over_r, default=DEFAULT_L_OVER_R, metavar="X",
                   help=f"R-SLIP bar length over leg radius for table 2, below 2 (default the robot's "
                        f"{DEFAULT_L_OVER_R:.4g})")
    add_json(p)
    p.set_defaults(fn=cmd_leg_compliance)

    p = sub.add_parser("fit-leg", help="fit the R-SLIP leg's k_t and l to force-deflection data (section 7)",
                       description="Least-squares fit of the torsion stiffness k_t and bar length l of the "
                                   "R-SLIP leg to force-deflection measurements at several contact positions. "
                                   "CSV columns: theta_t_deg,force_N,deflection_m (see rslip/leg/fit.py).")
    p.add_argument("data", metavar="DATA.csv", help="force-deflection measurements (CSV)")
    p.add_argument("--radius", type=radius, required=True, metavar="R",
                   help=f"leg radius, m (in [{RADIUS_RANGE_M[0]:g}, {RADIUS_RANGE_M[1]:g}])")
    add_json(p)
    p.set_defaults(fn=cmd_fit_leg)
