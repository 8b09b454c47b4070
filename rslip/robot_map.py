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
``settle`` decisions (the start from the template's state) are left out. A stride whose landing
tripod touches the floor more than :data:`STRIKE_MARGIN` before its predicted touchdown is
**struck**: its re-planned swing (a quintic from a leg already near its touchdown angle and
still turning fast) overshot the touchdown angle and put the rim on the floor early, at another
landing angle and time than the stride's β (about 5 % of the strides at β* ± 1°; each loses 6–9 %
of its speed). A struck stride is not a stride of the map (its β is not the one it landed at);
:class:`RobotFit` keeps it out of the fit and reports the held-out errors with and without the
struck ones (docs/control.md). The cause, the placeholder swing timed for the template's
flight rather than the robot's, is fixed in :class:`rslip.feedback.TemplateController`
(``retime_placeholder``): four 20 s probing runs measured with it have no struck stride (docs/control.md,
"Struck strides"). Units SI (m/s, rad, s).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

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
#: the fit's stance mesh (intervals, degree) and IPOPT options for the robot's strides (the 24 x 4
#: default mesh gave the same parameters to 1e-5 relative at 12 times the cost per iteration)
FIT_SHAPE = (12, 3)
FIT_OPTIONS = identify.LIMITED_MEMORY
#: a landing tripod's first floor contact this much before its predicted touchdown makes the stride
#: struck, s (the measured struck strides touch 38-56 ms early, every other stride within 4 ms)
STRIKE_MARGIN = 0.010


class ProbeController(F.TemplateController):
    """The feedback controller with β = centre + U(−amplitude, amplitude) at every decision (seeded);
    the centre defaults to the gait's β*."""

    def __init__(self, gait: Gait, amplitude: float, seed: int, *, center: float | None = None, **kw):
        super().__init__(gait, C.Policy("open"), **kw)
        self.amplitude = float(amplitude)
        self.center = gait.beta if center is None else float(center)
        self.rng = np.random.default_rng(seed)

    def _choose(self, flight) -> float:
        return self.center + float(self.rng.uniform(-self.amplitude, self.amplitude))


@dataclass(frozen=True)
class ProbeRun:
    """One probing run: its seed, whether the robot fell (and when, s), the strides it gave and
    which of them were struck (bool, one per stride; see the module docstring)."""

    seed: int
    fell: bool
    fall_time: float
    strides: Strides | None
    struck: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))


def touchdown_lead(decisions: list[dict], t: np.ndarray, contact: np.ndarray) -> np.ndarray:
    """Per decision, how long before its predicted touchdown the landing tripod first touched the
    floor, s (negative: after it; NaN without a prediction or a contact in the run): ``t`` the
    run's sample times, s, shape (N,), ``contact`` its legs' floor contacts, bool (N, 6) in
    :data:`rslip.gaitfile.JOINTS` order."""
    out = np.full(len(decisions), np.nan)
    for i, d in enumerate(decisions):
        if d.get("flight_time") is None:
            continue
        k = int(np.searchsorted(t, d["t"], side="left"))
        on = np.flatnonzero(contact[k:, F.TRIPOD_INDEX[d["tripod"]]].any(axis=1))
        if on.size:
            out[i] = d["t"] + d["flight_time"] - t[k + on[0]]
    return out


def strides_of(decisions: list[dict], model: Model, params: Params, *, settle: int = SETTLE,
               lead: np.ndarray | None = None, margin: float = STRIKE_MARGIN) -> tuple[Strides | None, np.ndarray]:
    """The strides of a run's decisions (see the module docstring), or None when there are none,
    and which are struck (bool, one per stride): the landing tripod's ``lead`` (s, one per
    decision, :func:`touchdown_lead`; None: none struck) above ``margin`` s."""
    g = params.gravity
    rows, struck = [], []
    for i in range(settle, len(decisions) - 1):
        a, b = decisions[i], decisions[i + 1]
        if a["fallback"] or b["fallback"] or a["beta_deg"] is None:
            continue
        beta = math.radians(a["beta_deg"])
        h = float(C.touchdown_heights(model, params, beta)[0])
        ok1, v1, a1 = C.descending_crossing(g, a["z"], a["xd"], a["zd"], 0.0, h)
        ok2, v2, a2 = C.descending_crossing(g, b["z"], b["xd"], b["zd"], 0.0, h)
        if ok1 and ok2:
            rows.append((float(v1), float(a1), beta, float(v2), float(a2)))
            struck.append(bool(lead is not None and lead[i] > margin))
    return (Strides(*np.array(rows).T) if rows else None), np.array(struck, dtype=bool)


def probe(gait: Gait, *, duration: float, amplitude: float = AMPLITUDE, seed: int = 0,
          template: tuple[Model, Params] | None = None, center: float | None = None) -> ProbeRun:
    """One probing run of ``duration`` s on a flat floor around the landing angle ``center`` (rad,
    default the gait's β*); strides read with ``template``'s touchdown heights (default: the gait's
    own template)."""
    ctl = ProbeController(gait, amplitude, seed, center=center)
    run = F.simulate_with(gait, duration, ctl, log_every=1).run
    model, params = template or (gait.model, gait.params)
    s = run.summary
    lead = touchdown_lead(ctl.decisions, run.t, run.contact)
    strides, struck = strides_of(ctl.decisions, model, params, lead=lead)
    return ProbeRun(seed, bool(s["fell"]), float(s["fall_time"]), strides, struck)


def measure(gait: Gait, *, template: tuple[Model, Params], runs: int = 3, duration: float = 20.0,
            amplitude: float = AMPLITUDE, seed: int = 0, center: float | None = None, progress=None) -> list[ProbeRun]:
    """Probing runs of ``gait`` (an exported gait) around ``center`` (rad, default β*), seeds
    ``seed`` … ``seed + runs − 1``. ``progress(i, run)`` is called after each run."""
    out = []
    for i in range(runs):
        r = probe(gait, duration=duration, amplitude=amplitude, seed=seed + i, template=template, center=center)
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
    all their strides, which of them were held out of the fit (every third one) and which were
    struck (module docstring; kept out of the fit and of ``fit.held_out``).

    Attributes beyond those: ``held_out_all``: the held-out errors with the struck strides
    counted; ``affine``: the yardstick's held-out errors (:func:`rslip.identify.affine_errors` on
    the same split, struck strides out); ``target``: the identified template's gait at the
    gait's α (:func:`rslip.control.target_gait` from the robot's median touchdown speed; None
    when it has none), whose speed and β the policy's map targets."""

    fit: Identified
    gait: Gait
    runs: list[ProbeRun]
    strides: Strides
    held: np.ndarray
    struck: np.ndarray
    held_out_all: identify.Errors
    affine: identify.Errors
    target: C.Target | None

    @property
    def map_speed(self) -> float:
        """The touchdown speed the policy's map targets, m/s: the identified gait's, else the
        robot's median touchdown speed over the strides."""
        return float(self.target.v) if self.target is not None else float(np.median(self.strides.v))


def identify_robot(model: Model, robot: Robot, speed: float, alpha: float, template: Model, free, *,
                   runs: int = 2, duration: float = 10.0, amplitude: float = AMPLITUDE, seed: int = 0,
                   start: dict[str, float] | None = None, center: float | None = None,
                   fixed: dict[str, float] | None = None, progress=None) -> RobotFit:
    """Probe the hexapod around the gait of ``model`` at (speed m/s, alpha rad), β around ``center``
    (rad; default the gait's β*, e.g. the β* of a first identification), and fit the
    parameters ``free`` of ``template`` (from the robot's nominal ones; ``start``: first guesses of
    some of them, SI) to its strides; every third stride is held out, struck strides are left out.
    ``fixed``: parameters of the template set (SI) on top of the robot's nominal ones and not fitted.
    ``progress(message)`` is called with a line per stage."""
    nominal = Params.from_robot(template, robot)
    if fixed:
        bad = [n for n in fixed if n in free]
        if bad:
            raise ValueError(f"fixed: {', '.join(bad)} also free")
        nominal = Params.of(template, **{**nominal.as_dict(), **fixed})
    say = progress or (lambda _m: None)
    start = dict(start or {})
    bad = [n for n in start if n not in free]
    if bad:
        raise ValueError(f"start: {', '.join(bad)} not among the free parameters {', '.join(free)}")
    first = Params.of(template, **{**nominal.as_dict(), **start}) if start else nominal

    def each(i, r):
        n = 0 if r.strides is None else len(r.strides)
        fell = f"fell at {r.fall_time:.2f} s" if r.fell else "no fall"
        say(f"probe run {i + 1}/{runs} (seed {r.seed}): {n} strides ({int(r.struck.sum())} struck), {fell}")

    gait = export_gait(model, robot, speed, alpha, cycles=2)
    F.check_map(gait, template, nominal)
    probes = measure(gait, template=(template, nominal), runs=runs, duration=duration, amplitude=amplitude,
                     seed=seed, center=center, progress=each)
    parts = [(r.strides, r.struck) for r in probes if r.strides is not None]
    if not parts:
        raise ValueError("the probing runs gave no strides")
    strides = concatenate([s for s, _ in parts])
    struck = np.concatenate([k for _, k in parts])
    held = np.arange(len(strides)) % 3 == 2
    train, test = strides.take(~held & ~struck), strides.take(held & ~struck)
    say(f"fitting {', '.join(free)} of {template.name} on {len(train)} strides ({len(test)} held out, "
        f"{int(struck.sum())} struck left out)")
    fit = identify.fit(nominal, train, free, held_out=test, start=first, shape=FIT_SHAPE, options=FIT_OPTIONS)
    held_all = identify.errors(fit.params, strides.take(held))
    affine = identify.affine_errors(train, test)
    try:
        target = C.target_gait(template, fit.params, float(np.median(strides.v)), alpha, beta_guess=gait.beta)
    except ValueError:
        target = None
    return RobotFit(fit, gait, probes, strides, held, struck, held_all, affine, target)


def write_map(path, fit: Identified, robot_name: str, speed: float) -> None:
    """The identified template as the JSON :func:`read_map` reads: its model and the SHA-256 of its
    generated file (``source``: the same name with other equations is another template), the
    robot, the fitted names, every parameter (SI), the robot's median touchdown speed over the
    strides (m/s, the policy's target speed) and IPOPT's status of the fit."""
    import json
    from pathlib import Path

    from rslip.results import jsonable
    model = fit.params.model
    Path(path).write_text(json.dumps(jsonable({"template": model.name, "source": model.source, "robot": robot_name,
                                               "free": list(fit.free), "params": fit.params.as_dict(),
                                               "touchdown_speed": speed, "solver_status": fit.status,
                                               "units": "SI (kg, m, s, rad)"}),
                                     indent=2) + "\n")


def read_map(path, robot_name: str) -> F.StrideMap:
    """The :class:`~rslip.feedback.StrideMap` of an identified template file written by ``rslip
    identify --out`` (template, source, robot, params SI, touchdown_speed m/s); ValueError naming
    the file and the field when it is not one, was identified on another robot, or on another
    version of the template's equations (``source``, the SHA-256 of its generated file)."""
    import json
    from pathlib import Path

    from rslip.model import available, load
    try:
        d = json.loads(Path(path).read_text())
    except OSError as e:
        raise ValueError(f"{path}: {e.strerror or e}") from None
    except json.JSONDecodeError as e:
        raise ValueError(f"{path}: not JSON ({e.msg}, line {e.lineno})") from None
    if not isinstance(d, dict) or not isinstance(d.get("params"), dict) or d.get("template") not in available():
        raise ValueError(f"{path}: expected the JSON of `rslip identify --out` (template, params)")
    if d.get("robot") != robot_name:
        raise ValueError(f"{path}: identified on robot {d.get('robot')!r}, not {robot_name!r}")
    speed = d.get("touchdown_speed")
    if not isinstance(speed, (int, float)) or not math.isfinite(speed) or speed <= 0:
        raise ValueError(f"{path}: touchdown_speed must be a positive number (m/s)")
    model = load(d["template"])
    if d.get("source") != model.source:   # the template's equations changed since (or an unversioned file)
        got = d.get("source")
        raise ValueError(f"{path}: field 'source': identified on "
                         + (f"another version of model {model.name} (SHA-256 {str(got)[:12]}…)" if got else
                            "a model file of unknown version")
                         + f", not today's generated/{model.name}.py ({model.source[:12]}…): identify it again")
    try:
        return F.StrideMap(model, Params.of(model, **d["params"]), float(speed))
    except (TypeError, ValueError) as e:
        raise ValueError(f"{path}: params: {e}") from None
