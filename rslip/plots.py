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
