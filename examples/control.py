"""Landing-angle control: a deadbeat policy holds a gait that is unstable open loop.

The table-3 robot's R-SLIP gait at 1 m/s and α* = 20° is periodic but unstable (slope +1.54:
the paper finds no stable gait at 1 m/s). Started 5° off, at α0 = 25°, the open loop (the same
landing angle β* every stride) drifts away and falls; the deadbeat policy picks each stride's
landing angle from the observed flight so that the next touchdown is at α*, and is there from
the second stride on (docs/control.md).

Run: ``python examples/control.py`` (writes docs/img/gallery/control.png).
"""
import argparse
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import rslip  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", type=Path, default=Path(__file__).resolve().parent.parent / "docs/img/gallery",
                    help="folder for the figure (default: docs/img/gallery)")
out = parser.parse_args().out

m = rslip.load("rslip")
p = rslip.Params.from_robot(m, rslip.Robot.preset("rhex2014"))   # SI units: m, kg, s
target = rslip.target_gait(m, p, 1.0, math.radians(20))          # speed 1 m/s, α* = 20°
print(f"target: β* = {math.degrees(target.beta):.3f}°, slope {target.slope:+.3f} "
      f"({'stable' if target.stable else 'unstable'} open loop)")

# alpha0 is the touchdown angle observed at the target's touchdown height; the first stride's actual
# touchdown angle differs where the policy's landing angle moves that height (the deadbeat: 23.2°)
runs = {kind: rslip.control_run(m, p, target, rslip.Policy(kind), alpha0=math.radians(25), strides=30)
        for kind in ("open", "deadbeat")}
fig, ax = plt.subplots(figsize=(6, 3.6), constrained_layout=True)
for kind, run in runs.items():
    a = np.degrees(run.alpha_td[0])
    print(f"{kind:>8}: {int(run.steps[0])} strides, ended {run.status[0]}; "
          f"last touchdown α = {a[np.isfinite(a)][-1]:.6f}°")
    ax.plot(np.arange(a.size), a, "-o", ms=3, label=f"{kind} ({run.status[0]})")
ax.axhline(20, color="k", ls="--", lw=0.8, label=r"target $\alpha^*$")
ax.set_xlabel("stride")
ax.set_ylabel(r"touchdown angle $\alpha$ [deg]")
ax.set_title("R-SLIP of the table-3 robot, 1 m/s: open loop vs deadbeat")
ax.legend()
out.mkdir(parents=True, exist_ok=True)
fig.savefig(out / "control.png", dpi=110)
print(f"wrote {out / 'control.png'}")
