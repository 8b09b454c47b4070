"""From template to robot: export a periodic R-SLIP gait as hip commands and run the hexapod.

The table-3 robot's R-SLIP has a stable periodic gait at 1.5 m/s and α = 10° (section 6). The
export maps its stance to the six hips of a tripod gait (each tripod one stance of the model,
the swing a quintic) and writes a gait CSV with a JSON sidecar; the MuJoCo hexapod (an
RHex-style body with half-circular compliant legs) runs those commands open loop. The figure
shows the body's height and the vertical ground force with the flight phases shaded.

Run: ``python examples/hexapod.py`` (writes docs/img/gallery/hexapod.png; about 10 s).
"""
import argparse
import math
import shutil
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import rslip  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", type=Path, default=Path(__file__).resolve().parent.parent / "docs/img/gallery",
                    help="folder for the figure (default: docs/img/gallery)")
parser.add_argument("--duration", type=float, default=3.0, help="simulated time, s (default 3)")
args = parser.parse_args()

m = rslip.load("rslip")
robot = rslip.Robot.preset("rhex2014")
gait = rslip.export_gait(m, robot, 1.5, math.radians(10), cycles=10)
print(f"template gait: β* = {math.degrees(gait.beta):.3f}°, period {gait.period:.4f} s, "
      f"flight share {gait.flight_share:.3f}, mean speed {gait.mean_speed:.3f} m/s")

csv = Path(tempfile.mkdtemp(prefix="rslip-gait-")) / "gait.csv"
rslip.write_gait(gait, csv)                              # gait.csv and its sidecar gait.json
run = rslip.simulate_hexapod(csv, args.duration)
s = run.summary
print(f"hexapod, {args.duration:g} s: fell {s['fell']}, mean speed {s['mean_speed']:.3f} m/s "
      f"({100 * s['speed_ratio']:.1f}% of the template's), flight share {s['flight_share']:.3f}")

fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 4.8), sharex=True, constrained_layout=True)
ax1.plot(run.t, 100 * run.pos[:, 2], lw=0.9)
ax1.set_ylabel("body height [cm]")
ax2.plot(run.t, run.grf[:, 2], lw=0.6, color="tab:green")
ax2.axhline(robot.mass * 9.81, color="k", ls="--", lw=0.8, label="weight")
for a, b in run.flights:
    for ax in (ax1, ax2):
        ax.axvspan(a, b, color="tab:blue", alpha=0.15, lw=0)
ax2.set_ylabel("vertical ground force [N]")
ax2.set_xlabel("t [s]")
ax2.legend(loc="upper right")
ax1.set_title("simulated hexapod on the exported 1.5 m/s gait (shaded: flight)")
args.out.mkdir(parents=True, exist_ok=True)
fig.savefig(args.out / "hexapod.png", dpi=110)
print(f"wrote {args.out / 'hexapod.png'}")
shutil.rmtree(csv.parent)
