"""Figures (matplotlib, Agg). Each function takes data and returns a Figure; saving is the caller's."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from rslip.accurate import Trajectory  # noqa: E402
from rslip.model import available, load  # noqa: E402
from rslip.phases import Samples  # noqa: E402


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


def legged_figure(smp: Samples, legs: tuple[str, ...], *, title: str = "", length_unit: str = "l0",
                  time_unit: str = "sqrt(l0/g)", force_unit: str = "mg", snapshots: int = 24):
    """A legged model's runs: (a) the body's path with every leg in stance drawn from its hip to
    its foot (and a rigid body's axis through its hips) at ``snapshots`` instants; (b) each leg's
    vertical ground force and their sum against time (walking's two humps, double support where
    two legs carry load)."""
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6.5), constrained_layout=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    ax1.plot(smp.state[:, 0], smp.state[:, 1], color="k", lw=1.2, label="body", zorder=3)
    for j in np.linspace(0, smp.t.size - 1, int(snapshots)).astype(int):
        hips = smp.hip[j]
        if np.ptp(hips[:, 0]) > 0:  # a rigid body: its axis through the hips
            ax1.plot(hips[:, 0], hips[:, 1], color="0.6", lw=0.8, alpha=0.6)
        for i in range(len(legs)):
            if np.isfinite(smp.foot[j, i]):
                ax1.plot([smp.hip[j, i, 0], smp.foot[j, i]], [smp.hip[j, i, 1], 0.0],
                         color=colours[i % len(colours)], lw=0.9, alpha=0.8)
    for i, name in enumerate(legs):
        ax1.plot([], [], color=colours[i % len(colours)], label=f"{name} leg")
    ax1.axhline(0.0, color="k", lw=0.8)
    ax1.set_xlabel(f"x [{length_unit}]")
    ax1.set_ylabel(f"z [{length_unit}]")
    ax1.set_aspect("equal", adjustable="box")
    ax1.set_title(f"(a) body and legs in stance{': ' + title if title else ''}")
    ax1.legend(loc="lower right", fontsize="small")
    for i, name in enumerate(legs):
        ax2.plot(smp.t, smp.grf[:, i, 1], color=colours[i % len(colours)], label=f"$f_z$ {name}")
    ax2.plot(smp.t, smp.grf[:, :, 1].sum(axis=1), color="k", lw=0.8, ls="--", label="$f_z$ sum")
    ax2.axhline(0.0, color="k", lw=0.8)
    ax2.set_xlabel(f"t [{time_unit}]")
    ax2.set_ylabel(f"vertical ground force [{force_unit}]")
    ax2.set_title("(b) vertical ground force of each leg")
    ax2.legend(fontsize="small")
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


LETTERS = "abcdefghijklmnopqrstuvwxyz"


def model_label(name: str) -> str:
    """The model's display name (its declared label)."""
    return load(name).label if name in available() else name


def k_label(name: str) -> str:
    """The model's figure-stiffness axis label (declared TeX), or "k"."""
    m = load(name) if name in available() else None
    return (m.figure_stiffness_tex or m.figure_stiffness or "k") if m is not None else "k"


def _title(i: int, d) -> str:
    m = d.attrs["model"]
    k = f" {k_label(m)}={d.attrs['figure_k']:g}" if "figure_k" in d.attrs else ""
    return f"({LETTERS[i]}) {model_label(m)}{k}, " rf"$\tilde v$={d.attrs['v']:g}"


def steps_panels(datasets, *, cap: int = 24):
    """Steps-to-fall panels (figure 5's layout: rows of speeds), α on x, β on y, with a discrete
    colour bar of steps at the bottom. ``datasets``: steps-to-fall datasets in panel order
    (row-major), each with attrs model, v (and figure_k where the model declares one)."""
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
        ax.set_title(_title(i, d), fontsize=8)
        ax.set_xticks([0, 30, 60, 90])
        ax.set_yticks([0, 30, 60, 90])
    for ax in axes[-1]:
        ax.set_xlabel(r"touchdown angle $\alpha$ [deg]")
    for ax in axes[:, 0]:
        ax.set_ylabel(r"landing angle $\beta$ [deg]")
    assert im is not None  # at least one dataset
    cb = fig.colorbar(im, ax=axes, location="bottom", shrink=0.6, aspect=40, ticks=range(0, cap + 1, 4))
    cb.set_label("steps before falling")
    return fig


def return_map_panels(datasets, *, rows: int = 1):
    """Return maps α_{i+1}(α_i), one curve per landing angle β, with the identity line (figure
    6's layout). ``datasets``: return-map datasets in panel order, on ``rows`` rows."""
    ncol = int(np.ceil(len(datasets) / rows))
    fig, axes = plt.subplots(rows, ncol, figsize=(3.0 * ncol + 0.8, 3.2 * rows), sharex=True, sharey=True,
                             squeeze=False, constrained_layout=True)
    betas = datasets[0].beta.values
    cmap = plt.get_cmap("viridis")
    norm = matplotlib.colors.Normalize(vmin=betas.min(), vmax=betas.max())
    for i, (ax, d) in enumerate(zip(axes.flat, datasets)):
        for j, beta in enumerate(d.beta.values):
            ax.plot(d.alpha.values, d.alpha_next.values[j], color=cmap(norm(beta)), lw=0.9)
        ax.plot([0, 90], [0, 90], color="red", lw=1.0)
        ax.set_title(_title(i, d), fontsize=9)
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
    return steps_panels([d], cap=int(d.attrs["cap"]))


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


def continuation_figure(points, parameter: str, path=(), folds=()):
    """A continuation branch: α* and the slope against the parameter (dashed: |slope| = 1); the
    reported points as markers on the line through ``path`` (every continuation step, when
    given), the folds as crosses."""
    line = list(path) or list(points)
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6, 5), sharex=True, constrained_layout=True)
    for ax, key in ((a1, "alpha_deg"), (a2, "slope")):
        ax.plot([p["value"] for p in line], [p[key] for p in line], "-", lw=1)
        ax.plot([p["value"] for p in points], [p[key] for p in points], "o", ms=3, color="C0")
        if folds:
            ax.plot([p["value"] for p in folds], [p[key] for p in folds], "x", ms=7, color="C3", label="fold")
    if folds:
        a1.legend()
    a1.set_ylabel(r"$\alpha^*$ [deg]")
    for y in (-1, 1):
        a2.axhline(y, color="k", ls="--", lw=0.8)
    a2.set_ylabel(r"slope $d\alpha_{i+1}/d\alpha_i$")
    a2.set_xlabel({"beta": r"$\beta$ [deg]", "alpha": r"$\alpha$ [deg]", "v": "touchdown speed"}.get(parameter,
                                                                                                    parameter))
    return fig


def section_grid_figure(ds, variables):
    """A legged model's grid (:mod:`rslip.section_grids`): each variable of ``variables`` against
    a one-axis grid (with the identity line for ``<c>_next`` on axis c), or as a coloured map over
    the first two axes (the others at their first value)."""
    dims = list(ds[variables[0]].dims)
    fig, axes = plt.subplots(1, len(variables), figsize=(4.5 * len(variables), 3.8), constrained_layout=True,
                             squeeze=False)
    for ax, var in zip(axes[0], variables):
        da = ds[var]
        if len(dims) == 1:
            x = ds[dims[0]].values
            ax.plot(x, da.values, ".-", ms=3)
            if var == f"{dims[0]}_next":
                ax.plot(x, x, "k--", lw=0.8, label="identity")
                ax.legend()
            ax.set_xlabel(f"{dims[0]} [{ds[dims[0]].attrs.get('units', '')}]")
        else:
            da = da.isel({d: 0 for d in dims[2:]})
            m = ax.pcolormesh(ds[dims[1]].values, ds[dims[0]].values, da.values, shading="nearest")
            fig.colorbar(m, ax=ax, label=var)
            ax.set_xlabel(f"{dims[1]} [{ds[dims[1]].attrs.get('units', '')}]")
            ax.set_ylabel(f"{dims[0]} [{ds[dims[0]].attrs.get('units', '')}]")
        ax.set_title(f"{ds.attrs.get('model', '')} {var}")
    return fig


def section_branch_figure(points, folds, changes, coordinates, parameter: str):
    """A legged gait's branch (:mod:`rslip.section_branch`): its first section coordinate and the
    largest multiplier's modulus against the parameter (dashed: 1), the folds as crosses and the
    stability changes as circles."""
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6, 5), sharex=True, constrained_layout=True)
    c = coordinates[0]
    x = [p["value"] for p in points]
    a1.plot(x, [p["section"]["state"][c] for p in points], ".-")
    a2.plot(x, [p["multipliers"][0] for p in points], ".-")
    for f in folds:
        a1.plot(f["value"], f["state"][0], "x", ms=8, color="C3")
    for ch in changes:
        a1.plot(ch["value"], ch["state"][0], "o", mfc="none", ms=8, color="C2")
        a2.plot(ch["value"], 1.0, "o", mfc="none", ms=8, color="C2")
    a2.axhline(1, color="k", ls="--", lw=0.8)
    a1.set_ylabel(c)
    a2.set_ylabel("largest |multiplier|")
    a2.set_xlabel(parameter + (" [deg]" if parameter == "beta" else ""))
    return fig
