"""Figures (matplotlib, Agg). Each function takes data and returns a Figure; saving is the caller's."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from rslip.stride import Trajectory  # noqa: E402


def stride_figure(traj: Trajectory, *, title: str = "", length_unit: str = "l0", time_unit: str = "sqrt(l0/g)",
                  force_unit: str = "mg"):
    """Figure 3(e)(f): (e) the mass path with stance in red and flight in blue; (f) the ground
    reaction force (forward fx, vertical fz) against time."""
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6.5), constrained_layout=True)
    stance = traj.phase == 0
    for k in np.unique(traj.stride):
        for ph, colour, label in ((0, "tab:red", "stance"), (1, "tab:blue", "flight")):
            sel = (traj.stride == k) & (traj.phase == ph)
            if sel.any():
                ax1.plot(traj.x[sel], traj.z[sel], color=colour, label=label if k == 0 else None)
    ax1.axhline(0.0, color="k", lw=0.8)
    ax1.set_xlabel(f"x [{length_unit}]")
    ax1.set_ylabel(f"z [{length_unit}]")
    ax1.set_aspect("equal", adjustable="box")
    ax1.set_ylim(-0.02 * np.nanmax(traj.z), 1.15 * np.nanmax(traj.z))
    ax1.set_title(f"(e) mass trajectory{': ' + title if title else ''}")
    ax1.legend(loc="lower right")
    ax2.plot(traj.t, np.where(stance, traj.fx, 0.0), color="tab:orange", label="$f_x$ (forward)")
    ax2.plot(traj.t, np.where(stance, traj.fz, 0.0), color="tab:green", label="$f_z$ (vertical)")
    ax2.axhline(0.0, color="k", lw=0.8)
    ax2.set_xlabel(f"t [{time_unit}]")
    ax2.set_ylabel(f"ground reaction force [{force_unit}]")
    ax2.set_title("(f) ground reaction force")
    ax2.legend()
    return fig


def save(fig, path_stem, formats=("png", "pdf")) -> list[str]:
    """Save ``fig`` as path_stem.<fmt> for each format; returns the paths written."""
    out = []
    for fmt in formats:
        path = f"{path_stem}.{fmt}"
        fig.savefig(path, dpi=150)
        out.append(path)
    plt.close(fig)
    return out


_LETTERS = "abcdefghijklmnopqrstuvwxyz"


def _label(model: str) -> str:
    from rslip.params import PARAMS
    return PARAMS[model].label if model in PARAMS else model


def _k_label(model: str) -> str:
    from rslip.params import PARAMS
    return PARAMS[model].figure_k_tex if model in PARAMS else "k"


def figure5(datasets, *, cap: int = 24):
    """Figure 5: steps-to-fall panels (rows: model × stiffness, columns: speed), α on x, β on y,
    with a discrete colour bar of steps at the bottom. ``datasets``: steps-to-fall datasets in
    panel order (row-major), each with attrs model, figure_k, v."""
    speeds = sorted({float(d.attrs["v"]) for d in datasets})
    ncol = len(speeds)
    nrow = int(np.ceil(len(datasets) / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(2.3 * ncol + 0.6, 2.2 * nrow + 1.0), sharex=True, sharey=True,
                             squeeze=False, constrained_layout=True)
    cmap = plt.get_cmap("jet", cap + 1)
    im = None
    for i, (ax, d) in enumerate(zip(axes.flat, datasets)):
        a, b = d.alpha.values, d.beta.values
        da, db = (a[1] - a[0]) / 2, (b[1] - b[0]) / 2
        im = ax.imshow(d.steps.values, origin="lower", extent=(a[0] - da, a[-1] + da, b[0] - db, b[-1] + db),
                       cmap=cmap, vmin=-0.5, vmax=cap + 0.5, aspect="auto", interpolation="nearest")
        m = d.attrs["model"]
        ax.set_title(f"({_LETTERS[i]}) {_label(m)} {_k_label(m)}={d.attrs['figure_k']:g}, "
                     rf"$\tilde v$={d.attrs['v']:g}", fontsize=8)
        ax.set_xticks([0, 30, 60, 90])
        ax.set_yticks([0, 30, 60, 90])
    for ax in axes[-1]:
        ax.set_xlabel(r"touchdown angle $\alpha$ [deg]")
    for ax in axes[:, 0]:
        ax.set_ylabel(r"landing angle $\beta$ [deg]")
    cb = fig.colorbar(im, ax=axes, location="bottom", shrink=0.6, aspect=40, ticks=range(0, cap + 1, 4))
    cb.set_label("steps before falling")
    return fig


def figure6(datasets):
    """Figure 6: return maps α_{i+1}(α_i), one curve per landing angle β, with the identity line.
    ``datasets``: return-map datasets in panel order (two rows: SLIP then R-SLIP)."""
    ncol = int(np.ceil(len(datasets) / 2))
    fig, axes = plt.subplots(2, ncol, figsize=(3.0 * ncol, 6.4), sharex=True, sharey=True, squeeze=False,
                             constrained_layout=True)
    betas = datasets[0].beta.values
    cmap = plt.get_cmap("viridis")
    norm = matplotlib.colors.Normalize(vmin=betas.min(), vmax=betas.max())
    for i, (ax, d) in enumerate(zip(axes.flat, datasets)):
        for j, beta in enumerate(d.beta.values):
            ax.plot(d.alpha.values, d.alpha_next.values[j], color=cmap(norm(beta)), lw=0.9)
        ax.plot([0, 90], [0, 90], color="red", lw=1.0)
        m = d.attrs["model"]
        ax.set_title(f"({_LETTERS[i]}) {_label(m)} {_k_label(m)}={d.attrs['figure_k']:g}, "
                     rf"$\tilde v$={d.attrs['v']:g}", fontsize=9)
        ax.set_xlim(0, 90)
        ax.set_ylim(0, 90)
        ax.set_aspect("equal")
    for ax in axes[-1]:
        ax.set_xlabel(r"$\alpha_i$ [deg]")
    for ax in axes[:, 0]:
        ax.set_ylabel(r"$\alpha_{i+1}$ [deg]")
    sm = matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(sm, ax=axes, location="right", shrink=0.7, label=r"landing angle $\beta$ [deg]")
    return fig


def steps_figure(d):
    """One steps-to-fall panel."""
    fig = figure5([d], cap=int(d.attrs["cap"]))
    return fig


_MARKERS = "osD^vph*"


def fixed_point_panel(ax, groups, *, label_fmt):
    """Scatter fixed points: x = β (deg), y = α (deg); filled = stable, hollow = unstable.
    ``groups``: list of (label value, dict with beta, alpha, slope arrays in rad)."""
    cmap = plt.get_cmap("tab10")
    for i, (val, r) in enumerate(groups):
        b, a, s = np.degrees(r["beta"]), np.degrees(r["alpha"]), r["slope"]
        st = np.abs(s) < 1
        c, mk = cmap(i % 10), _MARKERS[i % len(_MARKERS)]
        ax.scatter(b[st], a[st], s=14, marker=mk, color=c, label=label_fmt(val))
        ax.scatter(b[~st], a[~st], s=14, marker=mk, facecolors="none", edgecolors=c, linewidths=0.8)
    ax.set_xlim(0, 90)
    ax.set_ylim(0, 90)


def figure7(settings, results, *, speeds, stiffnesses, beta_slip_to_rslip, domain: str | None = None):
    """Figure 7: fixed points of the SLIP (a)-(c) and the R-SLIP (d)-(f) for each speed; markers
    by stiffness; SLIP landing angles shown in R-SLIP notation; ``domain`` (text) states the
    scanned landing-angle domain under the figure."""
    fig, axes = plt.subplots(2, len(speeds), figsize=(4.0 * len(speeds), 7.6), sharex=True, sharey=True,
                             squeeze=False, constrained_layout=True)
    for row, model in enumerate(("slip", "rslip")):
        for col, v in enumerate(speeds):
            ax = axes[row, col]
            groups = []
            for (m, k, vv), r in zip(settings, results):
                if m == model and vv == v:
                    rr = dict(r)
                    if m == "slip":
                        rr["beta"] = beta_slip_to_rslip(r["beta"])
                    groups.append((k, rr))
            fixed_point_panel(ax, groups, label_fmt=lambda k: f"{_k_label(model)}={k:g}")
            ax.set_title(f"({_LETTERS[row * len(speeds) + col]}) {_label(model)}, " rf"$\tilde v$={v:g}", fontsize=10)
            if row == 1:
                ax.set_xlabel(r"landing angle $\tilde\beta_{R-SLIP}$ [deg]")
            if col == 0:
                ax.set_ylabel(r"touchdown angle $\alpha$ [deg]")
            ax.legend(fontsize=7, loc="upper left", title="filled: stable", title_fontsize=7)
    if domain:
        fig.suptitle(f"landing angles scanned: {domain}", fontsize=9)
    return fig


def figure9(counts, *, ks, vs, domain: str | None = None, step_deg: float = 2.0):
    """Figure 9: number of stable fixed points of the R-SLIP (a) and the SLIP (b) over (ṽ, k̃);
    ``domain`` (text) states the scanned landing-angle domain."""
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), constrained_layout=True)
    vmax = max(int(c.max()) for c in counts.values()) or 1
    for i, model in enumerate(("rslip", "slip")):
        ax = axes[i]
        c = counts[model]
        dv, dk = (vs[1] - vs[0]) / 2, (ks[1] - ks[0]) / 2
        im = ax.imshow(c, origin="lower", extent=(vs[0] - dv, vs[-1] + dv, ks[0] - dk, ks[-1] + dk), aspect="auto",
                       cmap="viridis", vmin=0, vmax=vmax, interpolation="nearest")
        for a, k in enumerate(ks):
            for b, v in enumerate(vs):
                ax.text(v, k, str(c[a, b]), ha="center", va="center", fontsize=6,
                        color="w" if c[a, b] < 0.6 * vmax else "k")
        ax.set_title(f"({'ab'[i]}) {_label(model)}")
        ax.set_xlabel(r"touchdown speed $\tilde v$")
        ax.set_ylabel(_k_label(model))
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


def continuation_figure(points, parameter: str):
    """A continuation branch: α* and the slope against the parameter (dashed: |slope| = 1)."""
    x = [p["value"] for p in points]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6, 5), sharex=True, constrained_layout=True)
    a1.plot(x, [p["alpha_deg"] for p in points], "-o", ms=3)
    a1.set_ylabel(r"$\alpha^*$ [deg]")
    a2.plot(x, [p["slope"] for p in points], "-o", ms=3)
    for y in (-1, 1):
        a2.axhline(y, color="k", ls="--", lw=0.8)
    a2.set_ylabel(r"slope $d\alpha_{i+1}/d\alpha_i$")
    a2.set_xlabel({"beta": r"$\beta$ [deg]", "v": "touchdown speed", "k": "stiffness"}[parameter])
    return fig
