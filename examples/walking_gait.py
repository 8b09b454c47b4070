"""The bipedal SLIP's walking gait (after Geyer, Seyfarth & Blickhan 2006, figure 2): each leg's
vertical ground force with two humps, the double support, and the forward kinetic and the
gravitational potential energy changing out of phase.

The symmetric walking gait at k = 20 kN/m, α0 = 69°, E = 820 J, m = 80 kg, l0 = 1 m (SI) is the
fixed point of the VLO step map (Newton, rslip.sections); three steps from the left leg's VLO
hold the right leg's whole stance, from its touchdown (double support) through its single
support to its lift-off (double support again).

    python examples/walking_gait.py [--out DIR]
"""
import argparse
import math
from pathlib import Path

import numpy as np

from rslip import legged, sections
from rslip.params import Params

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--out", type=Path, default=Path("docs/img/gallery"), help="folder of the figure")
args = ap.parse_args()

model = legged.load("bipedal_slip")
M, G, ENERGY = 80.0, 9.81, 820.0
p = Params.of(model, m=M, g=G, l0=1.0, k=2e4, alpha0=math.radians(69))
gait = sections.fixed_point(model, p, "vlo", [0.978, 0.0], ENERGY)
smp, runs = sections.trajectory(model, p, "vlo", gait.state, ENERGY, steps=3, samples=400)
print(f"walking gait at VLO: z = {gait.state[0]:.4f} m, x_dot = {gait.fixed_rate[1]:.3f} m/s; step "
      f"{gait.step_length:.3f} m in {gait.period:.3f} s, double support {gait.double_support:.3f} s "
      f"({100 * gait.double_support / gait.period:.1f}% of the step); |multipliers| "
      + ", ".join(f"{m:.3f}" for m in gait.multipliers))

# the right leg's whole stance: its vertical force has two humps and a dip at mid-stance
right = [leg.name for leg in model.legs].index("right")
fz = smp.grf[:, right, 1] / (M * G)
down = np.isfinite(smp.foot[:, right])
start = int(np.argmax(down))  # its first stance: from its first touchdown to the next sample out of stance
end = start + int(np.argmin(down[start:]))
on = np.zeros_like(down)
on[start:end] = True
t_on = smp.t[on]
mid = t_on[0] + 0.5 * (t_on[-1] - t_on[0])
first, second = fz[on & (smp.t < mid)].max(), fz[on & (smp.t >= mid)].max()
dip = fz[on & (np.abs(smp.t - mid) < 0.02)].min()
print(f"right leg: contact {t_on[-1] - t_on[0]:.3f} s; vertical force humps {first:.3f} and {second:.3f} "
      f"body weights, {dip:.3f} at mid-stance")

# over one step (VLO to VLO): forward kinetic and gravitational potential energy
one = smp.step == 1
ke = 0.5 * M * smp.state[one, 2] ** 2
pe = M * G * smp.state[one, 1]
r = float(np.corrcoef(ke, pe)[0, 1])
print(f"forward kinetic vs gravitational potential energy over a step: correlation {r:+.3f} (out of phase); "
      f"the body rises and falls {1000 * np.ptp(smp.state[one, 1]):.1f} mm")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True, constrained_layout=True)
double = np.array([len(model.modes[i].legs) == 2 for i in smp.mode])
for ax in (a1, a2):
    ax.fill_between(smp.t, 0, 1, where=double, transform=ax.get_xaxis_transform(), color="0.9",
                    label="double support")
for i, leg in enumerate(model.legs):
    a1.plot(smp.t, smp.grf[:, i, 1] / (M * G), label=f"{leg.name} leg")
a1.plot(smp.t, smp.grf[:, :, 1].sum(axis=1) / (M * G), "k--", lw=0.8, label="sum")
a1.set_ylabel("vertical ground force [body weights]")
a1.set_title(f"bipedal SLIP walking: k = 20 kN/m, α0 = 69°, E = {ENERGY:g} J")
a1.legend(fontsize="small", loc="upper right")
ke_all, pe_all = 0.5 * M * smp.state[:, 2] ** 2, M * G * smp.state[:, 1]
a2.plot(smp.t, ke_all - ke_all.mean(), label=r"forward kinetic $\frac{1}{2} m \dot x^2$")
a2.plot(smp.t, pe_all - pe_all.mean(), label="gravitational potential $m g z$")
a2.set_ylabel("energy about its mean [J]")
a2.set_xlabel("t [s]")
a2.legend(fontsize="small", loc="upper right")
args.out.mkdir(parents=True, exist_ok=True)
fig.savefig(args.out / "walking_gait.png", dpi=120)
print(f"wrote {args.out / 'walking_gait.png'}")
