"""An attitude reflex on the hexapod's stance legs: can the hips keep the body off the bumps?

The experiment of docs/control.md, "The hips' authority over the body's height and attitude"
(issue 17): each leg on the floor gets a hip-angle offset δq_i = const + K e_i + D ė_i on top of
the export's command (``--controller export``) or the closed loop's (``deadbeat`` or ``linear`` on
the identified map ``--identified``), where e_i [m] is the height of hip i above the body's centre
(world z; 0 for a level body) and ė_i its rate [m/s]. The offset goes through a first-order filter
of time constant ``--tau`` and is zero for a leg off the floor. ``--const`` alone measures how
much a hip-angle offset moves the body (the flat floor, ``--height 0``).

``--scheduled S`` replaces the law by one scheduled on each leg's phase: the hip's height error is
divided by the rigid leg's ∂h/∂q = S ρ cos β_i (ρ the hip's distance from its rim centre, β_i the
hip's angle on it above the horizontal, seen along the body's heading: about 49° at touchdown, 90°
at mid-stance), δq_i = −K e_i / (∂h/∂q), only where |∂h/∂q| ≥ ``--min-authority`` and at most
``--clip`` in size; K is then the share of the error corrected. S = +1 levels the body on the flat
floor (its pitch and roll spreads fall), S = −1 tilts it.

Not a command of rslip: a script for the docs' numbers, run from the repository's root, e.g.

    python docs/experiments/attitude_reflex.py --height 0.0175 --seeds 0-19 --K -3

It prints survival of the seeds, mean speed [m/s], flight share, the body's mean and lowest
height [m] (after the first fifth of the run) and the mean pitch and roll spread [deg].
"""
from __future__ import annotations

import argparse
import math
import multiprocessing as mp
import sys
import tempfile
from pathlib import Path

import numpy as np


class Reflex:
    """A feedback command (``block(times, model, data)``, :func:`rslip.hexapod.simulate.simulate`)
    adding the stance legs' offsets to an inner command, one control period at a time."""

    def __init__(self, inner, K: float, D: float, const: float, tau: float, period: float,
                 scheduled: float = 0.0, min_authority: float = 0.0, clip: float = math.inf):
        self.inner, self.K, self.D, self.const = inner, K, D, const
        self.scheduled, self.min_authority, self.clip = scheduled, min_authority, clip
        self.blend = min(1.0, period / tau) if tau > 0 else 1.0
        self.cache, self.i, self.off, self.ready = None, 0, np.zeros(6), False

    def _setup(self, model) -> None:
        from rslip.gaitfile import JOINTS
        from rslip.hexapod.design import LEG_TAGS
        self.legs = np.array([model.body(f"leg_{LEG_TAGS[j]}").id for j in JOINTS])
        self.torso = model.body("torso").id
        self.hips = model.body_pos[self.legs].copy()   # the hips in the body frame, (6, 3)
        index = {LEG_TAGS[j]: k for k, j in enumerate(JOINTS)}
        self.leg_of = np.full(model.ngeom, -1)
        for g in range(model.ngeom):
            parts = (model.geom(g).name or "").split("_")
            if parts[0] in ("rim", "arc") and len(parts) > 1 and parts[1] in index and model.geom_contype[g]:
                self.leg_of[g] = index[parts[1]]
        from rslip.hexapod.design import rim_center
        from rslip.robot import robot
        cx, cz = rim_center(robot("rhex2014"))
        self.centre = np.array([cx, 0.0, cz])            # the rim centre in its arc body's frame
        self.arcs = np.array([model.body(f"arc_{LEG_TAGS[j]}").id for j in JOINTS])
        self.ready = True

    def block(self, times, model, data) -> np.ndarray:
        if not self.ready:
            self._setup(model)
        if self.cache is None or self.i >= len(self.cache):   # the inner command's next samples
            self.cache, self.i = np.atleast_2d(self.inner(times, model, data)), 0
        q = self.cache[self.i].copy()
        self.i += 1
        R = data.xmat[self.torso].reshape(3, 3)
        e = (self.hips @ R.T)[:, 2]
        e_rate = (np.cross(data.qvel[3:6], self.hips) @ R.T)[:, 2]   # free joint: ω in the body frame
        on = np.zeros(6, dtype=bool)
        for c in range(data.ncon):
            k = max(self.leg_of[data.contact[c].geom1], self.leg_of[data.contact[c].geom2])
            if k >= 0:
                on[k] = True
        if self.scheduled:
            ahead = R[:, 0] * [1.0, 1.0, 0.0]
            ahead /= np.linalg.norm(ahead)                  # the body's heading, horizontal
            d = data.xpos[self.legs] - np.array([data.xpos[a] + data.xmat[a].reshape(3, 3) @ self.centre
                                                 for a in self.arcs])   # hip − rim centre, world
            beta = np.arctan2(d[:, 2], -(d @ ahead))
            J = self.scheduled * np.linalg.norm(d, axis=1) * np.cos(beta)   # ∂h/∂q, m/rad
            ok = np.abs(J) >= self.min_authority
            dq = np.clip(np.where(ok, -self.K * e / np.where(ok, J, 1.0), 0.0), -self.clip, self.clip)
            target = np.where(on, dq, 0.0)
        else:
            target = np.where(on, self.const + self.K * e + self.D * e_rate, 0.0)
        self.off += (target - self.off) * self.blend
        return (q + self.off)[None]


def one(job: tuple) -> dict:
    controller, h, seed, K, D, const, tau, width, identified, sched = job
    from rslip import control as C
    from rslip import feedback as FB
    from rslip import gaitfile
    from rslip.export import export_gait, write_gait
    from rslip.hexapod.command import command_at
    from rslip.hexapod.design import HexapodSpec
    from rslip.hexapod.simulate import simulate
    from rslip.model import load
    from rslip.robot import robot
    from rslip.robot_map import read_map

    gait = export_gait(load("rslip"), robot("rhex2014"), 1.5, math.radians(10), cycles=2)
    floor = FB.floor_for(h, seed, 1.5, 20.0, width)
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "gait.csv"
        write_gait(gait, path)
        if controller == "export":
            file = gaitfile.read(path)
            def inner(times, model, data):
                return command_at(file, times)[0]
        else:
            inner = FB.TemplateController(gait, C.Policy(controller, accurate=False),
                                          map=read_map(identified, "rhex2014")).block
        run = simulate(path, 20.0, floor=floor, log_every=3,
                       command=Reflex(inner, K, D, const, tau, HexapodSpec().control_period, *sched))
    s, later = run.summary, slice(len(run.pos) // 5, None)
    return {"seed": seed, "fell": bool(s["fell"]), "left_floor": bool(s["left_floor"]),
            "mean_speed": s["mean_speed"], "flight_share": s["flight_share"],
            "z_mean": float(run.pos[later, 2].mean()), "z_min": float(run.pos[later, 2].min()),
            "pitch_std_deg": s["pitch_std_deg"], "roll_std_deg": s["roll_std_deg"]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--controller", default="export", choices=("export", "deadbeat", "linear"))
    ap.add_argument("--height", type=float, default=0.0175, help="floor node heights uniform in ±H, m (0: flat)")
    ap.add_argument("--seeds", default="0-19", help="A-B, inclusive")
    ap.add_argument("--K", type=float, default=0.0, help="offset per height of the hip above the centre, rad/m")
    ap.add_argument("--D", type=float, default=0.0, help="offset per rate of that height, rad s/m")
    ap.add_argument("--const", type=float, default=0.0, help="constant offset of every stance leg, rad")
    ap.add_argument("--tau", type=float, default=0.01, help="the offset's filter time constant, s")
    ap.add_argument("--floor-width", type=float, default=16.0, help="m")
    ap.add_argument("--scheduled", type=float, default=0.0, choices=(-1.0, 0.0, 1.0),
                    help="the phase-scheduled law with this sign of ∂h/∂q (0: the plain law)")
    ap.add_argument("--min-authority", type=float, default=0.6, help="scheduled law: least |∂h/∂q|, mm/deg")
    ap.add_argument("--clip", type=float, default=4.0, help="scheduled law: largest offset, deg")
    ap.add_argument("--identified", default="docs/data/identified.json", help="the closed loop's identified map")
    a = ap.parse_args(argv)
    try:
        lo, hi = (int(x) for x in a.seeds.split("-"))
    except ValueError:
        print(f"--seeds: expected A-B, got {a.seeds!r}", file=sys.stderr)
        return 2
    sched = (a.scheduled, a.min_authority * 1e-3 * 180 / math.pi, math.radians(a.clip))
    jobs = [(a.controller, a.height, s, a.K, a.D, a.const, a.tau, a.floor_width, a.identified, sched)
            for s in range(lo, hi + 1)]
    with mp.get_context("fork").Pool(2) as pool:
        res = pool.map(one, jobs, chunksize=1)
    fell, left = sum(r["fell"] for r in res), sum(r["left_floor"] for r in res)
    mean = {k: float(np.mean([r[k] for r in res])) for k in ("mean_speed", "flight_share", "z_mean",
                                                             "pitch_std_deg", "roll_std_deg")}
    law = (f"scheduled S={a.scheduled:+g} K={a.K:g} (min {a.min_authority:g} mm/deg, clip {a.clip:g}°)"
           if a.scheduled else f"K={a.K:g} rad/m D={a.D:g} rad s/m const={a.const:g} rad")
    print(f"{a.controller} ±{a.height * 1e3:g} mm {law}: "
          f"survived {len(res) - fell - left}/{len(res)} (fell {fell}, left the floor {left}); "
          f"speed {mean['mean_speed']:.3f} m/s, flight share {mean['flight_share']:.3f}, "
          f"body height {mean['z_mean']:.4f} m (lowest {min(r['z_min'] for r in res):.4f} m), "
          f"pitch spread {mean['pitch_std_deg']:.2f}°, roll spread {mean['roll_std_deg']:.2f}°")
    return 0


if __name__ == "__main__":
    sys.exit(main())
