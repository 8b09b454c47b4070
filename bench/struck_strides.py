"""Struck strides of the hexapod's closed loop: the re-planned swing's overshoot and first contact.

One probing run (rslip.robot_map.ProbeController: β = β* + U(±1°) at each decision, flat floor,
1.5 m/s, α = 10°) per placeholder timing, the same seed: the nominal timing (the controller
before the fix, ``retime_placeholder = False``) and the re-timed one (the default). Per run: the strides, how
many are struck (first contact more than robot_map.STRIKE_MARGIN before the predicted touchdown),
the largest swing overshoot past the touchdown angle, and per struck or overshooting decision its
hip angle at the decision, its touchdown angle, the overshoot and the contact lead.

    PYTHONPATH=$PWD python3 bench/struck_strides.py --duration 10 --seed 0 [--json]
"""
from __future__ import annotations

import argparse
import json
import math

import numpy as np

from rslip import feedback as F
from rslip import robot_map as RM
from rslip.export import export_gait
from rslip.model import load
from rslip.robot import robot


def run(gait, duration: float, seed: int, retime: bool) -> dict:
    ctl = RM.ProbeController(gait, RM.AMPLITUDE, seed)
    ctl.retime_placeholder = retime
    r = F.simulate_with(gait, duration, ctl, log_every=1).run
    lead = RM.touchdown_lead(ctl.decisions, r.t, r.contact)
    strides, struck = RM.strides_of(ctl.decisions, gait.model, gait.params, lead=lead)
    rows = []
    for i, d in enumerate(ctl.decisions):
        if (np.isfinite(lead[i]) and lead[i] > RM.STRIKE_MARGIN) or d["swing_overshoot_deg"] > 0.5:
            rows.append({"t": round(d["t"], 4), "tripod": d["tripod"], "beta_deg": d["beta_deg"],
                         "flight_time_ms": None if d.get("flight_time") is None else 1e3 * d["flight_time"],
                         "overshoot_deg": d["swing_overshoot_deg"], "lead_ms": 1e3 * float(lead[i])})
    ok = lead[np.isfinite(lead)]
    return {"retime_placeholder": retime, "fell": bool(r.summary["fell"]), "decisions": len(ctl.decisions),
            "strides": 0 if strides is None else len(strides), "struck": int(struck.sum()),
            "early_contacts": int(np.sum(ok > RM.STRIKE_MARGIN)),
            "max_lead_ms": 1e3 * float(np.max(ok)) if ok.size else None,
            "max_overshoot_deg": max(d["swing_overshoot_deg"] for d in ctl.decisions),
            "mean_speed": float(r.summary["mean_speed"]), "events": rows}


#: retime_placeholder: the controller before the fix (False), the default (True)
VARIANTS = (False, True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=10.0, help="run length, s")
    ap.add_argument("--seed", type=int, default=0, help="the probe's seed")
    ap.add_argument("--json", action="store_true", help="print JSON")
    a = ap.parse_args()
    gait = export_gait(load("rslip"), robot("rhex2014"), 1.5, math.radians(10.0), cycles=2)
    out = [run(gait, a.duration, a.seed, r) for r in VARIANTS]
    if a.json:
        print(json.dumps(out, indent=1))
        return
    for o in out:
        name = "re-timed placeholder" if o["retime_placeholder"] else "nominal placeholder "
        print(f"{name}: {o['strides']} strides, {o['struck']} struck, "
              f"{o['early_contacts']} early contacts (max lead {o['max_lead_ms']:.1f} ms), max overshoot "
              f"{o['max_overshoot_deg']:.2f} deg, mean speed {o['mean_speed']:.4f} m/s, fell {o['fell']}")
        for e in o["events"]:
            print(f"   t {e['t']:.3f} s {e['tripod']} beta {e['beta_deg']:.3f} flight {e['flight_time_ms']:.1f} ms "
                  f"overshoot {e['overshoot_deg']:.2f} deg lead {e['lead_ms']:.1f} ms")


if __name__ == "__main__":
    main()
