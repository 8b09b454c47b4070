"""The simulated hexapod's own stride map: strides measured under a probing landing angle.

The robot runs under the feedback controller (:class:`rslip.feedback.TemplateController`), but
instead of a policy each landing angle is the gait's β* plus a seeded uniform probe in
±``amplitude``, so the touchdown states spread around the gait. Every decision of the
controller is made at a tripod's lift-off from the estimated flight state (hip height above the
stance feet, body velocity); a stride is the pair of consecutive decisions i, i+1:

* its touchdown (v, α) is decision i's flight carried ballistically to ``touchdown_height(β_i)``;
* its next touchdown (v', α') is decision i+1's flight carried to the same height (the
  template's stride map compares touchdowns at one β, as :func:`rslip.accurate.stride` does).

Strides next to a fallback decision (the controller played the nominal stride) and the first
``settle`` decisions (the start from the template's state) are left out. Units SI (m/s, rad).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rslip import control as C
from rslip import feedback as F
from rslip import identify
from rslip.export import Gait, export_gait
from rslip.identify import Identified, Strides
from rslip.model import Model
from rslip.params import Params
from rslip.robot import Robot

#: default probe: β* ± 1 degree (± 2 degrees makes the robot stumble within seconds)
AMPLITUDE = math.radians(1.0)
#: decisions left out at the start of each run
SETTLE = 3


class ProbeController(F.TemplateController):
    """The feedback controller with β = β* + U(−amplitude, amplitude) at every decision (seeded)."""

    def __init__(self, gait: Gait, amplitude: float, seed: int, **kw):
        super().__init__(gait, C.Policy("open"), **kw)
        self.amplitude = float(amplitude)
        self.rng = np.random.default_rng(seed)

    def _choose(self, flight) -> float:
        return self.gait.beta + float(self.rng.uniform(-self.amplitude, self.amplitude))


@dataclass(frozen=True)
class ProbeRun:
    """One probing run: its seed, whether the robot fell (and when, s) and the strides it gave."""

    seed: int
    fell: bool
    fall_time: float
    strides: Strides | None


def strides_of(decisions: list[dict], model: Model, params: Params, *, settle: int = SETTLE) -> Strides | None:
    """The strides of a run's decisions (see the module docstring), or None when there are none."""
    g = params.gravity
    rows = []
    for a, b in zip(decisions[settle:-1], decisions[settle + 1:]):
        if a["fallback"] or b["fallback"] or a["beta_deg"] is None:
            continue
        beta = math.radians(a["beta_deg"])
        h = float(C.touchdown_heights(model, params, beta)[0])
        ok1, v1, a1 = C.descending_crossing(g, a["z"], a["xd"], a["zd"], 0.0, h)
        ok2, v2, a2 = C.descending_crossing(g, b["z"], b["xd"], b["zd"], 0.0, h)
        if ok1 and ok2:
            rows.append((float(v1), float(a1), beta, float(v2), float(a2)))
    return Strides(*np.array(rows).T) if rows else None


def probe(gait: Gait, *, duration: float, amplitude: float = AMPLITUDE, seed: int = 0,
          template: tuple[Model, Params] | None = None) -> ProbeRun:
    """One probing run of ``duration`` s on a flat floor; strides read with ``template``'s
    touchdown heights (default: the gait's own template)."""
    ctl = ProbeController(gait, amplitude, seed)
    run = F.simulate_with(gait, duration, ctl).run
    model, params = template or (gait.model, gait.params)
    s = run.summary
    return ProbeRun(seed, bool(s["fell"]), float(s["fall_time"]), strides_of(ctl.decisions, model, params))


def measure(gait: Gait, *, template: tuple[Model, Params], runs: int = 3, duration: float = 20.0,
            amplitude: float = AMPLITUDE, seed: int = 0, progress=None) -> list[ProbeRun]:
    """Probing runs of ``gait`` (an exported gait), seeds ``seed`` … ``seed + runs − 1``.
    ``progress(i, run)`` is called after each run."""
    out = []
    for i in range(runs):
        r = probe(gait, duration=duration, amplitude=amplitude, seed=seed + i, template=template)
        out.append(r)
        if progress is not None:
            progress(i, r)
    return out


def concatenate(parts: list[Strides]) -> Strides:
    """One :class:`Strides` of several."""
    f = ("v", "alpha", "beta", "v_next", "alpha_next")
    return Strides(*(np.concatenate([getattr(p, k) for p in parts]) for k in f))


@dataclass(frozen=True)
class RobotFit:
    """A template identified from the hexapod: the fit, the gait the robot ran, the probing runs,
    all their strides and which of them were held out of the fit (every third one)."""

    fit: Identified
    gait: Gait
    runs: list[ProbeRun]
    strides: Strides
    held: np.ndarray


def identify_robot(model: Model, robot: Robot, speed: float, alpha: float, template: Model, free, *,
                   runs: int = 2, duration: float = 10.0, amplitude: float = AMPLITUDE, seed: int = 0,
                   progress=None) -> RobotFit:
    """Probe the hexapod around the gait of ``model`` at (speed m/s, alpha rad) and fit the
    parameters ``free`` of ``template`` (from the robot's nominal ones) to its strides; every third
    stride is held out. ``progress(message)`` is called with a line per stage."""
    nominal = Params.from_robot(template, robot)
    say = progress or (lambda _m: None)

    def each(i, r):
        n = 0 if r.strides is None else len(r.strides)
        fell = f"fell at {r.fall_time:.2f} s" if r.fell else "no fall"
        say(f"probe run {i + 1}/{runs} (seed {r.seed}): {n} strides, {fell}")

    gait = export_gait(model, robot, speed, alpha, cycles=2)
    F.check_map(gait, template, nominal)
    probes = measure(gait, template=(template, nominal), runs=runs, duration=duration, amplitude=amplitude,
                     seed=seed, progress=each)
    parts = [r.strides for r in probes if r.strides is not None]
    if not parts:
        raise ValueError("the probing runs gave no strides")
    strides = concatenate(parts)
    held = np.arange(len(strides)) % 3 == 2
    say(f"fitting {', '.join(free)} of {template.name} on {int((~held).sum())} strides ({int(held.sum())} held out)")
    fit = identify.fit(nominal, strides.take(~held), free, held_out=strides.take(held))
    return RobotFit(fit, gait, probes, strides, held)
