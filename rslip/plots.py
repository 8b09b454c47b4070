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
    return {"rslip": "R-SLIP", "slip": "SLIP"}.get(model, model)


def _k_label(model: str) -> str:
    return r"$\tilde k_{10\%}$" if model == "rslip" else r"$\tilde k$"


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
