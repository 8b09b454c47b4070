"""The paper's fixed-point figures 7, 9 and 11 (matplotlib, Agg); each returns a Figure."""
from __future__ import annotations

from rslip.paper.constants import RSLIP, SLIP
from rslip.plots import LETTERS, fixed_point_panel, k_label, model_label, plt


def figure7(settings, results, *, speeds, stiffnesses, beta_slip_to_rslip, domain: str | None = None):
    """Figure 7: fixed points of the SLIP (a)-(c) and the R-SLIP (d)-(f) for each speed; markers
    by stiffness; SLIP landing angles shown in R-SLIP notation (β_SLIP = 45° + β_R/2)."""
    fig, axes = plt.subplots(2, len(speeds), figsize=(4.0 * len(speeds), 7.6), sharex=True, sharey=True,
                             squeeze=False, constrained_layout=True)
    for row, model in enumerate((SLIP, RSLIP)):
        for col, v in enumerate(speeds):
            ax = axes[row, col]
            groups = []
            for (m, k, vv), r in zip(settings, results):
                if m == model and vv == v:
                    rr = dict(r)
                    if m == SLIP:
                        rr["beta"] = beta_slip_to_rslip(r["beta"])
                    groups.append((k, rr))
            fixed_point_panel(ax, groups, label_fmt=lambda k: f"{k_label(model)}={k:g}")  # noqa: B023 called within its iteration
            ax.set_title(f"({LETTERS[row * len(speeds) + col]}) {model_label(model)}, " rf"$\tilde v$={v:g}",
                         fontsize=10)
            if row == 1:
                ax.set_xlabel(r"landing angle $\tilde\beta_{R-SLIP}$ [deg]")
            if col == 0:
                ax.set_ylabel(r"touchdown angle $\alpha$ [deg]")
            ax.legend(fontsize=7, loc="upper left", title="filled: stable", title_fontsize=7)
    if domain:
        fig.suptitle(f"landing angles scanned: {domain}", fontsize=9)
    return fig


def figure9(counts, *, ks, vs, step_deg: float = 2.0, domain: str | None = None):
    """Figure 9: number of stable fixed points of the R-SLIP (a) and the SLIP (b) over (ṽ, k̃)."""
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), constrained_layout=True)
    vmax = max(int(c.max()) for c in counts.values()) or 1
    for i, model in enumerate((RSLIP, SLIP)):
        ax = axes[i]
        c = counts[model]
        dv, dk = (vs[1] - vs[0]) / 2, (ks[1] - ks[0]) / 2
        im = ax.imshow(c, origin="lower", extent=(vs[0] - dv, vs[-1] + dv, ks[0] - dk, ks[-1] + dk), aspect="auto",
                       cmap="viridis", vmin=0, vmax=vmax, interpolation="nearest")
        for a, k in enumerate(ks):
            for b, v in enumerate(vs):
                ax.text(v, k, str(c[a, b]), ha="center", va="center", fontsize=6,
                        color="w" if c[a, b] < 0.6 * vmax else "k")
        ax.set_title(f"({'ab'[i]}) {model_label(model)}")
        ax.set_xlabel(r"touchdown speed $\tilde v$")
        ax.set_ylabel(k_label(model))
    fig.colorbar(im, ax=axes, label=f"stable fixed points ({step_deg:g}° precision)")
    if domain:
        fig.suptitle(f"landing angles scanned: {domain}", fontsize=9)
    return fig


def figure11(speeds, results):
    """Figure 11: fixed points of the robot's R-SLIP at each touchdown speed (m/s)."""
    fig, ax = plt.subplots(figsize=(6, 5), constrained_layout=True)
    fixed_point_panel(ax, list(zip(speeds, results)), label_fmt=lambda s: f"v = {s:g} m/s")
    ax.set_xlabel(r"landing angle $\beta$ [deg]")
    ax.set_ylabel(r"touchdown angle $\alpha$ [deg]")
    ax.set_title("R-SLIP fixed points, table-3 robot (filled: stable, hollow: unstable)", fontsize=9)
    ax.legend(fontsize=8)
    return fig
