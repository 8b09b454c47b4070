"""Figure 8 (section 6 (v)): the R-SLIP's rolling-back motion at high touchdown and landing angles.

At large landing angles β and touchdown angles α the R-SLIP has scattered stable fixed points
that the SLIP lacks. In their stances the rim first rolls *backward* while the torsion spring
compresses (the mass keeps moving forward), then the mass's momentum rolls it forward again.

:func:`rolling_back` finds such a gait: the fixed points (α given β) of a β range by
collocation (:func:`rslip.gaits.fixed_point_curve`, in blocks of β on every core:
:func:`rslip.paper.sweeps.curves`), keeps the stable ones with α and β above
the given thresholds, samples each stance with the accurate stride and measures how far the
contact point travels backward; the gait with the largest backward travel is the figure's.
:func:`figure` draws (a) the stance sequence — rim, spring point on the rim, torsion spring,
bar and mass at several instants — and (b) the mass trajectory of a few strides with the
contact points. Everything comes from the generated functions through :mod:`rslip.model`
(``com``, ``contact``, the stance state); no equation of motion is written here.

Units: dimensionless (m = g = l0 = 2r = 1); lengths in l0, times in sqrt(l0/g); angles in rad
in the data, degrees on the figure.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rslip.accurate import Trajectory, trajectory
from rslip.compiled import mapped
from rslip.model import Model, load
from rslip.paper.constants import RSLIP
from rslip.paper.sweeps import curves, dimensionless
from rslip.params import Params
from rslip.plots import plt

#: the search setting: the paper's high-speed R-SLIP example (section 6 (iii), figure 7(f))
K10, V = 20.0, 3.0
#: "high" touchdown and landing angles, deg
ALPHA_MIN_DEG, BETA_MIN_DEG = 60.0, 60.0


@dataclass(frozen=True)
class RollingBack:
    """A stable R-SLIP fixed point whose contact point rolls backward in stance.

    Attributes:
        alpha, beta: the fixed point's touchdown and landing angles, rad.
        slope: dα_{i+1}/dα_i (|slope| < 1: stable).
        v: touchdown speed (ṽ); k: stiffness on the figure axis (k̃10%).
        backward: how far the contact point travels backward from touchdown, l0 (≥ 0).
        backward_time: when the contact point is furthest back, sqrt(l0/g) after touchdown.
        net_roll: the contact point's net travel over the stance (lift-off minus touchdown), l0.
        stance: one sampled stance (the stride's first stance, to lift-off), a Trajectory.
        contact: contact-point x over that stance from the touchdown contact point, shape (samples,).
        candidates: (α, β, slope, backward) of every stable high-angle fixed point examined, rad/l0.
    """

    alpha: float
    beta: float
    slope: float
    v: float
    k: float
    backward: float
    backward_time: float
    net_roll: float
    stance: Trajectory
    contact: np.ndarray
    candidates: tuple


def stance_contact(model: Model, params: Params, v: float, alpha: float, beta: float, *,
                   samples: int = 400) -> tuple[Trajectory, np.ndarray]:
    """The stance of one stride (accurate stride, ``samples`` points to lift-off) and its contact
    point's ground x relative to the touchdown contact point, shape (samples,), l0."""
    tr = trajectory(model, params, v, alpha, beta, strides=1, samples=samples)
    st = tr.phase == 0
    X = tr.state[st]
    p = params.vector()
    xc = np.asarray(mapped(model.fn.contact, X.shape[0])(X.T, p)).ravel()
    return _slice(tr, st), xc - xc[0]


def _slice(tr: Trajectory, sel: np.ndarray) -> Trajectory:
    return Trajectory(tr.t[sel], tr.phase[sel], tr.stride[sel], tr.state[sel], tr.x[sel], tr.z[sel], tr.xd[sel],
                      tr.zd[sel], tr.fx[sel], tr.fz[sel], tr.state_names, tr.results)


def rolling_back(params: Params | None = None, v: float = V, *, beta_step_deg: float = 1.0,
                 alpha_min_deg: float = ALPHA_MIN_DEG, beta_min_deg: float = BETA_MIN_DEG,
                 model: str = RSLIP) -> RollingBack | None:
    """The stable fixed point with α ≥ alpha_min_deg and β ≥ beta_min_deg (deg) whose contact
    point travels furthest backward in stance, among β = beta_min_deg … 89° every
    ``beta_step_deg``; None when no stable fixed point there rolls back."""
    m = load(model)
    params = params or dimensionless(model, K10)
    betas = np.radians(np.arange(beta_min_deg, 90.0, beta_step_deg))
    fp = curves([(m, params, v, betas, 1.0)], progress=False)[0]   # blocks of β on every core
    keep = (np.abs(fp["slope"]) < 1) & (fp["alpha"] >= math.radians(alpha_min_deg))
    cands, best = [], None
    for a, b, s in zip(fp["alpha"][keep], fp["beta"][keep], fp["slope"][keep]):
        st, xc = stance_contact(m, params, v, float(a), float(b))
        back = float(max(0.0, -xc.min()))
        cands.append((float(a), float(b), float(s), back))
        if back > 0 and (best is None or back > best[3]):
            best = (float(a), float(b), float(s), back, st, xc)
    if best is None:
        return None
    a, b, s, back, st, xc = best
    i = int(np.argmin(xc))
    return RollingBack(a, b, s, v, params.figure_k, back, float(st.t[i] - st.t[0]), float(xc[-1]), st, xc,
                       tuple(cands))


def _rig(model: Model, params: Params, x: np.ndarray) -> dict:
    """Drawing points of one stance state x (shape (nx,)): mass, rim centre, spring point, contact.

    The mass and contact come from the generated ``com`` and ``contact``; the rim rolls, so its
    centre is one radius above the contact; the spring point is one bar length behind the mass
    along the bar angle θ (checked to lie on the rim)."""
    p = params.vector()
    mass = np.asarray(model.fn.com(x, p)[0], dtype=float).ravel()
    xc = float(model.fn.contact(x, p))
    centre = np.array([xc, params.r])
    theta = x[model.state_names.index("theta")]
    spring = mass - params.l * np.array([math.cos(theta), math.sin(theta)])
    gap = abs(np.hypot(*(spring - centre)) - params.r)
    if gap > 1e-9 * params.r:
        raise ValueError(f"the spring point is {gap:.2e} off the rim: the model's geometry is not the R-SLIP's")
    return {"mass": mass, "centre": centre, "spring": spring, "contact": np.array([xc, 0.0])}


def figure(rb: RollingBack, params: Params, *, instants: int = 7, strides: int = 3, model: str = RSLIP):
    """Figure 8: (a) the stance sequence at ``instants`` evenly spaced times (drawn side by side,
    each shifted right by one rim diameter and a gap; the contact point marked, its
    touchdown position dashed); (b) the mass trajectory of ``strides`` strides (stance red,
    flight blue) with each stance's contact-point path."""
    m = load(model)
    st = rb.stance
    idx = np.unique(np.linspace(0, st.t.size - 1, instants).round().astype(int))
    i_back = int(np.argmin(rb.contact))
    idx = np.unique(np.append(idx, i_back))
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(10, 7.5), constrained_layout=True,
                                   gridspec_kw={"height_ratios": [1.1, 1]})
    shift = 2 * params.r + 0.35
    phi = np.linspace(0, 2 * np.pi, 120)
    x0 = None
    for n, i in enumerate(idx):
        g = _rig(m, params, st.state[i])
        x0 = g["contact"][0] if x0 is None else x0
        dx = n * shift - x0
        c, s, ms, ct = g["centre"] + [dx, 0], g["spring"] + [dx, 0], g["mass"] + [dx, 0], g["contact"] + [dx, 0]
        back = i == i_back
        col = "tab:red" if back else "k"
        ax1.plot(c[0] + params.r * np.cos(phi), c[1] + params.r * np.sin(phi), color="0.35", lw=1.2)
        ax1.plot([c[0], s[0]], [c[1], s[1]], color="0.6", lw=0.8, ls=":")           # rim radius to P_T
        ax1.plot([s[0], ms[0]], [s[1], ms[1]], color=col, lw=2.2)                   # the bar
        coil = 0.04 * np.array([np.cos(np.linspace(0, 5 * np.pi, 60)), np.sin(np.linspace(0, 5 * np.pi, 60))])
        ax1.plot(s[0] + coil[0] * np.linspace(0.3, 1, 60), s[1] + coil[1] * np.linspace(0.3, 1, 60),
                 color="tab:green", lw=1.0)                                          # the torsion spring
        ax1.plot(*ms, "o", color=col, ms=9)                                          # the mass
        ax1.plot(ct[0], 0, "^", color="tab:blue", ms=7)                              # contact point
        ax1.plot([n * shift, n * shift], [-0.05, 0.0], color="tab:blue", lw=1.0)     # touchdown contact
        ax1.text(n * shift, -0.08, f"t = {st.t[i] - st.t[0]:.3f}\nΔx_c = {rb.contact[i]:+.4f}", ha="center",
                 va="top", fontsize=7, color=col)
    ax1.axhline(0, color="k", lw=0.8)
    ax1.set_aspect("equal")
    ax1.set_ylim(-0.36, 1.25)
    ax1.set_xticks([])
    ax1.set_ylabel("z [l0]")
    ax1.set_title(f"(a) stance sequence, R-SLIP k̃10% = {rb.k:g}, ṽ = {rb.v:g}, α* = {math.degrees(rb.alpha):.2f}°, "
                  f"β = {math.degrees(rb.beta):.0f}° (slope {rb.slope:+.2f})\nthe contact point (triangle; tick: at "
                  f"touchdown) rolls back {rb.backward:.4f} l0 (red, t = {rb.backward_time:.3f} sqrt(l0/g)), then "
                  f"forward ({rb.net_roll:+.4f} l0 at lift-off)", fontsize=9)
    tr = trajectory(m, params, rb.v, rb.alpha, rb.beta, strides=strides, samples=200)
    p = params.vector()
    for k in np.unique(tr.stride):
        for ph, colour, label in ((0, "tab:red", "stance"), (1, "tab:blue", "flight")):
            sel = (tr.stride == k) & (tr.phase == ph)
            if sel.any():
                ax2.plot(tr.x[sel], tr.z[sel], color=colour, label=label if k == 0 else None)
        sel = (tr.stride == k) & (tr.phase == 0)
        X = tr.state[sel]
        xc = np.asarray(mapped(m.fn.contact, X.shape[0])(X.T, p)).ravel()
        com_x = np.asarray(mapped(m.fn.com, X.shape[0])(X.T, p)[0])[0]
        off = tr.x[sel] - com_x            # this stance's frame offset
        ax2.plot(xc + off, np.zeros_like(xc), color="k", lw=3, solid_capstyle="butt",
                 label="contact-point path" if k == 0 else None)
    ax2.axhline(0.0, color="k", lw=0.6)
    ax2.set_aspect("equal", adjustable="datalim")
    ax2.set_xlabel("x [l0]")
    ax2.set_ylabel("z [l0]")
    ax2.set_title(f"(b) mass trajectory, {strides} strides (period {tr.results[0].period:.3f} sqrt(l0/g))",
                  fontsize=9)
    ax2.legend(fontsize=8, loc="upper left")
    return fig
