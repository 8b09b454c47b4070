"""The paper's quantitative claims beside ours: the report sections of ``rslip reproduce``.

Each section function ``(out, quick) -> Section`` computes what one table, figure or statement
of the paper says, through the library and :mod:`rslip.paper.figures`, and states whether it
holds. Tables 1-2 live in :mod:`rslip.paper.leg`, section 7's anchor runs in
:mod:`rslip.paper.anchor`.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from rslip import collocation, maps, shooting
from rslip.accurate import stride, trajectory
from rslip.model import load
from rslip.paper.constants import (
    FIG5_K,
    FIG5_V,
    FIG7_K,
    FIG9_K,
    FIG9_V,
    FLIGHT_SHARE_MODEL,
    ROBOT,
    RSLIP,
    SECTION7,
    SLIP,
    TABLE3,
)
from rslip.paper.figures import FIGURES
from rslip.paper.report import Row, Section
from rslip.paper.sweeps import BETA_DOMAIN, dimensionless, robot_gait
from rslip.params import Params
from rslip.plots import save, stride_figure
from rslip.robot import robot


def _figure(number: str, out: Path, quick: bool, steps: tuple[float, float], title: str, **kw):
    """Run figure ``number`` at its quick or full grid step (degrees); the section that reports it,
    with the command that reproduces it. ``title`` is formatted with ``step``."""
    step = steps[0] if quick else steps[1]
    res = FIGURES[number](out, step=step, **kw)
    s = Section(f"Figure {number}: " + title.format(step=step), f"rslip figure {number} --step {step:g}")
    s.figures += res.files
    return step, res, s


def _k(setting) -> float:
    """A panel's figure stiffness, rounded as the paper prints it (the key of the paper's settings)."""
    return round(float(setting.params.figure_k), 9)


def _rel(a: float, b: float) -> float:
    return abs(a - b) / abs(b)


def table3(out: Path, quick: bool) -> Section:
    """Table 3: the robot's R-SLIP parameters and their dimensionless groups."""
    rob = robot(ROBOT)
    p = Params.from_robot(load(RSLIP), rob)
    s = Section("Table 3: R-SLIP parameters of the RHex-style robot", "rslip params --robot rhex2014 --json")
    for name, paper, ours, unit in (
        ("k̃_t = k_t/(m g l0)", TABLE3["kt_tilde"], p.kt_tilde, ""),
        ("k10% (eq. 18-20)", TABLE3["k10"], p.k10, "N/m"),
        ("k̃10% = k10% l0/(m g)", TABLE3["k10_tilde"], p.k10_tilde, ""),
    ):
        d = _rel(ours, paper)
        s.rows.append(Row(name, f"{paper:g}", f"{ours:.4g}", unit, d < 0.01, f"{100 * d:.2f}% off"))
    s.text = (f"From m = {rob.mass} kg, r = {rob.radius} m, l = {rob.bar} m, k_t = {rob.k_t} N m/rad, "
              f"g = {rob.g} m/s². The paper prints k_t rounded to 22.8 N m/rad; k_t = "
              f"{p.k_t * TABLE3['k10'] / p.k10:.2f} N m/rad reproduces its k10% exactly.")
    return s


def section6_strides(out: Path, quick: bool) -> Section:
    """Section 6's examples as single strides near their fixed points, and figure 3(e)(f)."""
    s = Section("Section 6 examples as strides, and figure 3(e)(f)",
                "rslip stride --model slip --k 10 --v 2 --alpha 10 --beta 50 --json; "
                "rslip stride --model rslip --k 20 --v 2 --alpha 10 --beta 55 --json")
    for model, k, beta in ((SLIP, 10, 50), (RSLIP, 20, 55)):
        prm = dimensionless(model, k)
        r = stride(load(model), prm, 2.0, math.radians(10), math.radians(beta))
        nxt = math.degrees(r.alpha_next)
        s.rows.append(Row(f"{model}, k̃ = {k}, ṽ = 2, β = {beta}°: α = 10° → α'", "≈ 10 (fixed point)",
                          f"{nxt:.3f}", "deg", r.ok and abs(nxt - 10) < 1.5,
                          f"{r.status}, energy error {r.energy_rel_error:.1e}"))
    prm = dimensionless(RSLIP, 20)
    tr = trajectory(load(RSLIP), prm, 2.0, math.radians(10), math.radians(55), strides=3)
    fig = stride_figure(tr, title="R-SLIP, k̃10% = 20, ṽ = 2, α = 10°, β = 55°")
    s.figures += save(fig, out / "figure3ef")
    s.text = ("Figure 3(e)(f): three strides of the R-SLIP from the section 6 example "
              "(`rslip trajectory --model rslip --k 20 --v 2 --alpha 10 --beta 55 --strides 3 "
              "--out traj.csv --plot traj.png`).")
    return s


def _stable_cells(d) -> int:
    return int((d.steps.values >= int(d.attrs["cap"])).sum())


def figure5_section(out: Path, quick: bool) -> Section:
    """Figure 5 and section 5's statements, checked on our steps-to-fall grids."""
    step, res, s = _figure("5", out, quick, (5.0, 1.0), "steps-to-fall ({step:g}° grid)", progress=False)
    panels = {(st.model.name, _k(st), st.v): d for st, d in zip(res.settings, res.data)}
    # (v) the R-SLIP's region is larger than the SLIP's at the same settings
    bigger = [(k, v) for k in FIG5_K for v in FIG5_V
              if _stable_cells(panels[(RSLIP, k, v)]) > _stable_cells(panels[(SLIP, k, v)])]
    s.rows.append(Row("(v) R-SLIP stable region larger than SLIP's, same (k̃, ṽ)", "all 12 settings",
                      f"{len(bigger)} of 12", "", len(bigger) == 12))
    # (i) the stable region grows with the touchdown speed
    grows = []
    for m in (SLIP, RSLIP):
        for k in FIG5_K:
            n = [_stable_cells(panels[(m, k, v)]) for v in FIG5_V]
            grows.append(all(b >= a for a, b in zip(n, n[1:])))
            s.rows.append(Row(f"(i) {m} k̃ = {k:g}: cells with 24 strides at ṽ = {', '.join(f'{v:g}' for v in FIG5_V)}",
                              "grows with ṽ", " / ".join(map(str, n)), "cells", grows[-1]))
    # (ii) the suitable landing angle decreases with ṽ (at the highest stiffness, where all speeds run)
    for m in (SLIP, RSLIP):
        mb = []
        for v in FIG5_V[1:]:
            d = panels[(m, FIG5_K[-1], v)]
            stable = d.steps.values >= int(d.attrs["cap"])
            bb = np.broadcast_to(d.beta.values[:, None], stable.shape)
            mb.append(float(bb[stable].mean()) if stable.any() else float("nan"))
        s.rows.append(Row(f"(ii) {m} k̃ = {FIG5_K[-1]:g}: mean β of 24-stride cells at ṽ = "
                          f"{', '.join(f'{v:g}' for v in FIG5_V[1:])}", "decreases with ṽ",
                          " / ".join(f"{x:.1f}" for x in mb), "deg", all(b < a for a, b in zip(mb, mb[1:]))))
    # large touchdown angles: the R-SLIP runs there, the SLIP does not
    big_alpha = {m: sum(int((d.steps.values[:, d.alpha.values >= 60] >= 24).sum())
                        for (mm, _, _), d in panels.items() if mm == m) for m in (SLIP, RSLIP)}
    s.rows.append(Row("R-SLIP has stable cells with α ≥ 60°, SLIP not", "yes / no",
                      f"R-SLIP {big_alpha[RSLIP]}, SLIP {big_alpha[SLIP]} cells", "",
                      big_alpha[RSLIP] > 0 and big_alpha[SLIP] == 0))
    stances = sum(d.attrs["strides_simulated"] for d in res.data)
    s.text = (f"{len(res.data)} panels, {sum(d.steps.size for d in res.data)} cells, {stances} stance integrations "
              f"in {res.seconds:.1f} s.")
    return s


def figure6_section(out: Path, quick: bool) -> Section:
    """Figure 6 and section 6's return-map statements."""
    step, res, s = _figure("6", out, quick, (1.0, 0.5), "return maps (α step {step:g}°)", progress=False)
    panels = {(st.model.name, _k(st), st.v): d for st, d in zip(res.settings, res.data)}

    def near(model, k, beta, alpha=10.0, tol=3.0):
        c = [c for c in maps.candidates(panels[(model, k, 2.0)].sel(beta=[beta]))]
        return [c for c in c if abs(c.alpha_deg - alpha) < tol]

    for model, k, beta in ((SLIP, 10.0, 50.0), (RSLIP, 20.0, 55.0)):
        c = near(model, k, beta)
        ours = ", ".join(f"α* = {x.alpha_deg:.2f}°, slope {x.slope:+.2f}" for x in c) or "none"
        s.rows.append(Row(f"{model} k̃ = {k:g}, ṽ = 2, β = {beta:g}°: stable fixed point near α = 10°",
                          "yes", ours, "", any(x.stable for x in c)))
    c = [x for x in maps.candidates(panels[(RSLIP, 20.0, 2.0)].sel(beta=[65.0])) if x.alpha_deg < 30]
    s.rows.append(Row("rslip k̃ = 20, ṽ = 2, β = 65°: unstable (no stable fixed point at small α)", "unstable",
                      ", ".join(f"α* = {x.alpha_deg:.2f}°, slope {x.slope:+.2f}" for x in c) or "no crossing",
                      "", not any(x.stable for x in c)))
    s.text = f"{len(res.data)} panels in {res.seconds:.1f} s."
    return s


def fixed_points_section(out: Path, quick: bool) -> Section:
    """Section 6's fixed points as NLPs, with exact slopes, beside shooting."""
    s = Section("Section 6: fixed points as NLPs (collocation) and by shooting",
                "rslip fixed-points --model slip --k 10 --v 2 --alpha 10 --json; "
                "rslip fixed-points --model rslip --k 20 --v 2 --alpha 10 --json")
    for model, k, beta_paper in ((SLIP, 10.0, 50.0), (RSLIP, 20.0, 55.0)):
        prm = dimensionless(model, k)
        col = [x for x in collocation.fixed_points(load(model), prm, 2.0, alpha=math.radians(10)) if x.success]
        sh = shooting.fixed_points_given_alpha(load(model), prm, 2.0, math.radians(10))
        near = [x for x in col if abs(math.degrees(x.point.beta) - beta_paper) < 3]  # type: ignore[union-attr]
        ours = "; ".join(f"β = {math.degrees(x.point.beta):.4f}°, slope {x.point.slope:+.4f}" for x in near) or "none"  # type: ignore[union-attr]
        s.rows.append(Row(f"{model} k̃ = {k:g}, ṽ = 2, α = 10°: stable fixed point near β = {beta_paper:g}°",
                          f"β ≈ {beta_paper:g}°, stable", ours, "", any(x.point.stable for x in near)))  # type: ignore[union-attr]
        for x in near:
            assert x.point is not None  # near holds successful solutions
            m = [y for y in sh if abs(y.beta - x.point.beta) < 1e-3]
            if m:
                s.rows.append(Row(f"{model}: collocation − shooting (β, slope)", "—",
                                  f"{abs(m[0].beta - x.point.beta):.1e} rad, {abs(m[0].slope - x.point.slope):.1e}",
                                  "", abs(m[0].beta - x.point.beta) < 1e-6 and abs(m[0].slope - x.point.slope) < 1e-4))
            eig = ", ".join(f"{e.real:.6f}" for e in x.eigenvalues)
            s.rows.append(Row(f"{model}: monodromy eigenvalues of (xd, zd) at touchdown", "{1 (energy), slope}", eig,
                              "", any(abs(e - 1) < 1e-6 for e in x.eigenvalues)))
    return s


def robot_gaits_section(out: Path, quick: bool) -> Section:
    """Section 7: the five running conditions of the table-3 robot."""
    rob = robot(ROBOT)
    s = Section("Section 7: robot gaits (table-3 robot, SI)",
                "rslip fixed-points --robot rhex2014 --speed 1.5 --alpha 10 --json")
    shares = []
    lines = ["| v [m/s] | α [deg] | β [deg] | stance [s] | flight [s] | period [s] | paper period [s] | "
             "flight share | slope | stable |", "|---|---|---|---|---|---|---|---|---|---|"]
    for v, a, period in SECTION7:
        sols = [x for x in robot_gait(rob, v, a) if x.success]
        if not sols:
            s.rows.append(Row(f"{v} m/s, α = {a:g}°: period", f"{period}", "no fixed point", "s", False))
            continue
        fp = min(sols, key=lambda x: abs(x.point.period - period)).point  # type: ignore[union-attr]
        assert fp is not None  # sols holds successful solutions
        share = fp.flight_time / fp.period
        shares.append(share)
        lines.append(f"| {v} | {a:g} | {math.degrees(fp.beta):.3f} | {fp.stance_time:.4f} | {fp.flight_time:.4f} | "
                     f"{fp.period:.4f} | {period} | {share:.3f} | {fp.slope:+.3f} | {'yes' if fp.stable else 'no'} |")
        s.rows.append(Row(f"{v} m/s, α = {a:g}°: period", f"{period}", f"{fp.period:.4f}", "s",
                          abs(fp.period - period) / period < 0.05, f"{100 * (fp.period / period - 1):+.1f}%"))
        expect_stable = v >= 1.5
        s.rows.append(Row(f"{v} m/s, α = {a:g}°: stable", "yes" if expect_stable else "no (no stable fixed point)",
                          f"{'yes' if fp.stable else 'no'} (slope {fp.slope:+.3f})", "", fp.stable == expect_stable))
    if shares:
        sd = float(np.std(shares, ddof=1)) if len(shares) > 1 else float("nan")
        s.rows.append(Row("flight-time share of one model period, mean (sample std) over the five gaits",
                          f"{FLIGHT_SHARE_MODEL[0]} ({FLIGHT_SHARE_MODEL[1]})", f"{np.mean(shares):.3f} ({sd:.3f})", "",
                          bool(abs(np.mean(shares) - FLIGHT_SHARE_MODEL[0]) < 0.02
                               and abs(sd - FLIGHT_SHARE_MODEL[1]) < 0.02)))
    s.text = "\n".join(lines)
    return s


def figure7_section(out: Path, quick: bool) -> Section:
    step, res, s = _figure("7", out, quick, (3.0, 1.0), "fixed points (β every {step:g}°)", progress=False)
    by = {st: r for st, r in zip(res.settings, res.data)}

    def n_stable(model, k, v):
        return int((abs(by[(model, k, v)]["slope"]) < 1).sum())

    s.rows.append(Row("(i) SLIP at ṽ = 1: stable fixed points", "none",
                      str(sum(n_stable(SLIP, k, 1.0) for k in FIG7_K)), "", sum(n_stable(SLIP, k, 1.0)
                                                                                  for k in FIG7_K) == 0))
    s.rows.append(Row("(ii) SLIP at ṽ = 2, k̃ = 5 and ṽ = 3, k̃ = 5, 10: stable fixed points", "none",
                      f"{n_stable(SLIP, 5.0, 2.0)}, {n_stable(SLIP, 5.0, 3.0)}, {n_stable(SLIP, 10.0, 3.0)}", "",
                      n_stable(SLIP, 5.0, 2.0) + n_stable(SLIP, 5.0, 3.0) + n_stable(SLIP, 10.0, 3.0) == 0))
    rs = [n_stable(RSLIP, k, v) for v in (2.0, 3.0) for k in FIG7_K]
    s.rows.append(Row("(ii) R-SLIP at ṽ = 2, 3: stable fixed points at every stiffness", "all 12 settings",
                      f"{sum(x > 0 for x in rs)} of 12", "", all(x > 0 for x in rs)))
    r20 = by[(RSLIP, 20.0, 3.0)]
    st_alpha = np.sort(np.degrees(r20["alpha"][np.abs(r20["slope"]) < 1]))
    gap = 4 * step                       # α moves a few degrees per β step along a branch
    cuts: np.ndarray | list[int] = np.flatnonzero(np.diff(st_alpha) > gap) if st_alpha.size else []
    clusters = [(c[0], c[-1]) for c in np.split(st_alpha, np.asarray(cuts) + 1)] if st_alpha.size else []
    s.rows.append(Row("(iii) R-SLIP k̃10% = 20, ṽ = 3: clusters of stable touchdown angles "
                      f"(gaps > {gap:g}°)",
                      "5–56° and 60–78°", ", ".join(f"{a:.0f}–{b:.0f}°" for a, b in clusters) or "none", "deg"))
    tot = {k: sum(int(r[k][0]) for r in res.data) for k in ("seeds", "collocation", "shooting", "failed")}
    share = tot["collocation"] / max(tot["seeds"], 1)
    s.rows.append(Row("every bracketed seed gives a fixed point; collocation alone solves ≥ 99.5%", "—",
                      f"{tot['seeds']} seeds: {tot['collocation']} collocation ({100 * share:.2f}%), "
                      f"{tot['shooting']} shooting fallback, {tot['failed']} failed", "",
                      tot["failed"] == 0 and share >= 0.995))
    solver_s = sum(float(r["seconds"][0]) for r in res.data)
    refine_s = sum(float(r["refine_seconds"][0]) for r in res.data)
    refined = sum(int((r["refinements"] > 0).sum()) for r in res.data)
    worst = max((float(r["residual"].max()) for r in res.data if r["residual"].size), default=0.0)
    s.text = (f"{sum(len(r['beta']) for r in res.data)} fixed points in {res.seconds:.1f} s wall: {tot['collocation']} "
              f"by collocation with mesh refinement ({refined} of them refined), {tot['shooting']} by the shooting "
              f"fallback, {tot['failed']} seeds failed both. Largest re-simulation residual {worst:.1e} rad. Solver "
              f"time {solver_s:.1f} s summed over workers, of which mesh refinement {refine_s:.1f} s. Landing angles: "
              f"{BETA_DOMAIN} (the SLIP's axis shown in R-SLIP notation).")
    return s


def figure8_section(out: Path, quick: bool) -> Section:
    """Figure 8 and section 6 (v): a stable R-SLIP gait at high α and β whose contact point rolls back."""
    step, res, s = _figure("8", out, quick, (3.0, 1.0), "the rolling-back stance (β from 60° every {step:g}°, "
                           "ṽ = 3, k̃10% = 20)")
    rb = res.data[0]
    ours = ("none found" if rb is None else
            f"α* = {math.degrees(rb.alpha):.3f}°, β = {math.degrees(rb.beta):.0f}°, slope {rb.slope:+.3f}")
    s.rows.append(Row("(v) stable R-SLIP fixed points at high landing and touchdown angles (α, β ≥ 60°)", "yes",
                      ours, "", rb is not None and abs(rb.slope) < 1))
    if rb is not None:
        s.rows.append(Row("the ground contact point moves backward in stance while the mass moves forward",
                          "yes (figure 8(a))", f"{rb.backward:.4f} (at t = {rb.backward_time:.3f} after touchdown); "
                          f"net roll over the stance {rb.net_roll:+.4f}", "l0", rb.backward > 0))
        n_back = sum(c[3] > 0 for c in rb.candidates)
        s.text = (f"{len(rb.candidates)} stable fixed points with α, β ≥ 60° at ṽ = 3, k̃10% = 20; {n_back} of them "
                  f"roll back; the figure shows the one that rolls back furthest. {res.seconds:.1f} s.")
    return s


def figure9_section(out: Path, quick: bool) -> Section:
    step, res, s = _figure("9", out, quick, (6.0, 2.0), "stable fixed points over (k̃, ṽ), {step:g}° precision",
                           progress=False)
    c = res.data[0]
    s.rows.append(Row("(iii) R-SLIP has more stable fixed points than the SLIP (sum over the grid)", "larger",
                      f"{int(c[RSLIP].sum())} vs {int(c[SLIP].sum())}", "", c[RSLIP].sum() > c[SLIP].sum()))
    for model in (RSLIP, SLIP):
        low, high = int(c[model][:, 0].sum()), int(c[model][:, -1].sum())
        s.rows.append(Row(f"(i) {model}: a lower speed limit — stable points (all k̃) at ṽ = {FIG9_V[0]:g} "
                          f"vs ṽ = {FIG9_V[-1]:g}", "few at low speed", f"{low} vs {high}", "", low <= 0.1 * high))
    ks, vs = list(FIG9_K), list(FIG9_V)
    cells = [(5.0, 2.0), (5.0, 3.0), (10.0, 3.0)]
    slip = [int(c[SLIP][ks.index(k), vs.index(v)]) for k, v in cells]
    s.rows.append(Row("(7 ii) SLIP at ṽ = 2, k̃ = 5 and ṽ = 3, k̃ = 5, 10: stable fixed points (figure 9's counts, "
                      "figure 7's domain)", "none", ", ".join(map(str, slip)), "", sum(slip) == 0))
    s.text = (f"{len(FIG9_K)} × {len(FIG9_V)} settings per model in {res.seconds:.1f} s (wall). Landing angles: "
              f"{BETA_DOMAIN}, every {step:g}°, the same domain as figure 7.")
    return s


def figure11_section(out: Path, quick: bool) -> Section:
    step, res, s = _figure("11", out, quick, (3.0, 1.0), "robot fixed points (β every {step:g}°)",
                           progress=False)
    for v, r in zip(res.settings, res.data):
        n = int((abs(r["slope"]) < 1).sum())
        want = v >= 1.5
        s.rows.append(Row(f"{v} m/s: stable fixed points", "yes" if want else "none", str(n), "", (n > 0) == want))
    return s


SECTIONS = (table3, section6_strides, figure5_section, figure6_section, fixed_points_section, figure7_section,
            figure8_section, figure9_section, robot_gaits_section, figure11_section)
