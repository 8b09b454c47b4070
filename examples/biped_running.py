"""The bipedal SLIP also runs: its apex-to-apex map is the one-leg SLIP's return map at the same
leg stiffness k̃ and landing angle (after Geyer, Seyfarth & Blickhan 2006, who obtain walking
and running from one model).

Dimensionless (m = g = l0 = 1): k̃ = 25, α0 = β = 69°, system energy E = 2 m g l0. The biped's
map runs on its flight apex (the body's height z; ẋ from E) with the legs alternating; each
apex height is the touchdown angle α = atan(ż_td / ẋ) at the SLIP's touchdown speed
v = sqrt(2 (E − sin β)), so both maps are drawn as α_{i+1}(α_i). The biped's running gaits
(Newton on the apex map) are the SLIP's fixed points (shooting on the accurate stride).

    python examples/biped_running.py [--out DIR]
"""
import argparse
import math
from pathlib import Path

import numpy as np

from rslip import legged, maps, section_grids, sections, shooting
from rslip.model import load
from rslip.params import Params, Setting

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--out", type=Path, default=Path("docs/img/gallery"), help="folder of the figure")
args = ap.parse_args()

K, BETA, ENERGY = 25.0, math.radians(69.0), 2.0
biped = legged.load("bipedal_slip")
pb = Params.dimensionless(biped, k_tilde=K, alpha0=BETA)
slip = load("slip")
ps = Params.dimensionless(slip, figure_k=K)
v = math.sqrt(2 * (ENERGY - math.sin(BETA)))


def alpha_of(z):
    """The touchdown angle (rad) after the apex at height z (flight: ẋ² = 2 (E − z))."""
    return np.arctan2(np.sqrt(2 * (z - math.sin(BETA))), np.sqrt(2 * (ENERGY - z)))


z = np.linspace(math.sin(BETA) + 1e-3, 1.6, 120)
ds = section_grids.return_map(biped, pb, "apex", ENERGY, axes={"z": z}, workers=1, progress=False)
ok = ds.reason.values == 0
a, a_next = np.degrees(alpha_of(z[ok])), np.degrees(alpha_of(ds.z_next.values[ok]))
ref = maps.return_map(Setting(ps, v), beta_deg=[69.0], alpha_deg=a, workers=1, progress=False)
diff = np.nanmax(np.abs(ref.alpha_next.values[0] - a_next))
print(f"apex map of the biped vs the SLIP's return map at k = {K:g}, beta = 69 deg, v = {v:.6f}: "
      f"{ok.sum()} apex heights, largest difference in alpha' {diff:.1e} deg")

gaits = sections.fixed_points(biped, pb, "apex", ENERGY, seeds=[[0.95], [1.2]])
fps = sorted(shooting.fixed_points_given_beta(slip, ps, v, BETA), key=lambda f: f.alpha)
for g, f in zip(gaits, fps):
    print(f"running gait: apex z = {g.state[0]:.6f}, alpha* = {math.degrees(alpha_of(g.state[0])):.7f} deg, "
          f"multiplier {g.eigenvalues[0].real:+.4f}; SLIP fixed point alpha* = {math.degrees(f.alpha):.7f} deg, "
          f"slope {f.slope:+.4f}; phases {' > '.join(g.phases)}")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

fig, ax = plt.subplots(figsize=(5.5, 4.5), constrained_layout=True)
ax.plot(a, ref.alpha_next.values[0], "-", lw=3, color="0.7", label="one-leg SLIP return map")
ax.plot(a, a_next, ".", ms=3, color="C0", label="bipedal SLIP, apex to apex")
ax.plot([0, 90], [0, 90], "k--", lw=0.8)
for g in gaits:
    s = math.degrees(alpha_of(g.state[0]))
    ax.plot(s, s, "o", mfc="none", color="C3", ms=8)
ax.set_xlim(0, a.max())
ax.set_ylim(0, 90)
ax.set_xlabel(r"touchdown angle $\alpha_i$ [deg]")
ax.set_ylabel(r"$\alpha_{i+1}$ [deg]")
ax.set_title(r"running: $\tilde k$ = 25, $\beta = \alpha_0$ = 69°, E = 2 m g $l_0$")
ax.legend(fontsize="small")
args.out.mkdir(parents=True, exist_ok=True)
fig.savefig(args.out / "biped_running.png", dpi=120)
print(f"wrote {args.out / 'biped_running.png'}")
