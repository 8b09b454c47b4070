"""The tilt a tripod's footholds give the body on the rough floor (docs/control.md, "The hips'
authority over the body's height and attitude").

Each tripod's three feet are put under their hips (:func:`rslip.hexapod.design.hip_positions`) at
random places of the floors of seeds 0-19 (:func:`rslip.hexapod.terrain.rough_floor`, 16 m wide),
and the plane through their floor heights gives a pitch and a roll: the body's attitude if it
followed its footholds rigidly. Not a command of rslip; run from the repository's root:

    python docs/experiments/foothold_tilt.py --height 0.0175

It prints the spread (standard deviation) of that pitch and roll and the 95th percentile of the
tilt, deg.
"""
from __future__ import annotations

import argparse
import math

import numpy as np

from rslip.hexapod.design import hip_positions
from rslip.hexapod.terrain import floor_height, rough_floor
from rslip.robot import robot

TRIPODS = (("hip_front_left", "hip_rear_left", "hip_middle_right"),
           ("hip_front_right", "hip_rear_right", "hip_middle_left"))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--height", type=float, default=0.0175, help="node heights uniform in ±H, m")
    ap.add_argument("--places", type=int, default=300, help="random places per floor")
    a = ap.parse_args()
    hips = hip_positions(robot("rhex2014"))
    rng = np.random.default_rng(0)
    pitch, roll = [], []
    for seed in range(20):
        floor = rough_floor(a.height, seed=seed, length=40.0, width=16.0)
        for _ in range(a.places):
            x0, y0 = rng.uniform(1.0, 30.0), rng.uniform(-1.0, 1.0)
            for tripod in TRIPODS:
                xy = np.array([hips[j][:2] + (x0, y0) for j in tripod])
                z = np.array([floor_height(floor, x, y) for x, y in xy])
                _, sx, sy = np.linalg.solve(np.c_[np.ones(3), xy], z)   # z = c + sx x + sy y
                pitch.append(math.degrees(math.atan(sx)))
                roll.append(math.degrees(math.atan(sy)))
    p, r = np.array(pitch), np.array(roll)
    print(f"±{a.height * 1e3:g} mm: the footholds' plane: pitch spread {p.std():.2f}°, roll spread {r.std():.2f}°, "
          f"tilt 95th percentile {np.percentile(np.hypot(p, r), 95):.2f}°")


if __name__ == "__main__":
    main()
