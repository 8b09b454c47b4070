"""The stride's rules, written once: the touchdown checks, the leg guards, the lift-off, the
flight, the apex and the failure reasons in their order.

Every stride of rslip is judged here:

* the accurate stride (:func:`rslip.accurate.stride`, :func:`rslip.accurate.integrate_stance`)
  and the control plant (:func:`rslip.control.section_step`) call these functions;
* the batched C kernel (``rslip/stance_kernel.c.in``, filled by :func:`rslip.kernel.source`)
  runs the same checks in the same order, with its thresholds and status codes taken from this
  module (:func:`kernel_settings`, :func:`kernel_codes`) and its flight rule the C twin of
  :func:`rslip.flight.flight`; tests/test_engine.py holds the kernel to the accurate stride.
* a legged model's multi-phase stride (:func:`rslip.phases.simulate`) and its C twin, the legged
  kernel (``rslip/legged_kernel.c.in``, filled by :func:`rslip.legged_kernel.source`), take their
  event rules from here: AT_ZERO, EVENT_PRIORITY, MAX_EVENTS, :func:`lands_in_tension`,
  :func:`turned_back`, with LEG_GUARD_EPS, MIN_STEP, MAX_STANCE_TIME and the status codes;
  tests/test_legged_engine.py holds the kernel to the accurate multi-phase stride.

The order (docs/numerics.md, "The stride's rules"):

1. touchdown (:func:`touchdown_status`): the lift-off guard above TENSION_EPS (relative to
   max(1, the largest generalized rate): a damped leg whose damper pulls), or within it and its
   rate above TENSION_EPS (a spring at rest about to stretch), is ``spring_tension``; for a
   non-conservative model each component of the guard is checked so (``liftoff_guards``: the
   leg force, then the vertical ground force), and the vertical ground force's is
   ``ground_pull`` (a hip torque's reaction would make the ground pull on the foot); a leg
   guard at or below LEG_GUARD_EPS, a non-finite state or derivative, or a rate above MAX_RATE
   is ``singular_leg``;
2. stance, after each accepted step: a step below MIN_STEP is ``singular_leg`` (a stall); a step
   that crosses lift-off is judged at the located lift-off state with :func:`singular` (the leg
   guard wins over the lift-off: a lift-off below ground is a fall in stance); otherwise
   :func:`singular` at the step's end; a stance longer than MAX_STANCE_TIME is ``no_liftoff``;
3. flight (:func:`rslip.flight.flight`): no forward speed at lift-off is ``backward_liftoff``
   (eq. 15); an apex at or below the next touchdown height is ``apex_too_low`` (eq. 16);
   otherwise the next touchdown angle α' = atan2(−ż_td, ẋ) lies in [0, π/2) (ẋ > 0, ż_td ≤ 0),
   so it needs no check.

Times are in units of sqrt(l0/g) (``time_unit``: the parameters' time scale), rates per time unit.
"""
from __future__ import annotations

import numpy as np

from rslip.model import Model
from rslip.status import Status

#: a leg guard at or below this value is the singular-leg failure (docs/numerics.md, "Pitfalls")
LEG_GUARD_EPS = 1e-7
#: a stance longer than this many time units sqrt(l0/g) is the no-lift-off failure
MAX_STANCE_TIME = 10.0
#: a step below this many time units sqrt(l0/g) is a stall at a singular leg: approaching
#: figure 3(d) the rates grow without bound while the guards stay ~1e-4 (measured: steps of
#: 1e-13 there, against >1e-5 for a stance that grazes figure 3(c) and lifts off normally)
MIN_STEP = 1e-9
#: generalized rates above this many rad (or lengths) per time unit are the singular-leg failure:
#: approaching figure 3(d) the rates grow like 1/(leg guard) while the mass velocity stays finite
#: (measured: 3e4-7e4 at the stalls, at most 31 in a stance that grazes figure 3(c) and lifts off)
MAX_RATE = 1e3
#: a touchdown whose lift-off guard rate is above this, relative to max(1, the largest generalized
#: rate), would start the spring in tension (below it: round-off) -- the spring-tension failure
TENSION_EPS = 1e-12


def _flat(a) -> np.ndarray:
    return np.asarray(a, dtype=float).ravel()


def singular(model: Model, p, x: np.ndarray, time_unit: float = 1.0) -> bool:
    """The singular-leg test of a stance state x (shape (nx,)): not finite, a leg guard at or
    below LEG_GUARD_EPS, or a generalized rate above MAX_RATE per time unit."""
    return bool(not np.all(np.isfinite(x)) or np.min(model.native("leg_guard")(x, p)[0]) <= LEG_GUARD_EPS
                or np.abs(x[model.rates]).max() > MAX_RATE / time_unit)


#: the touchdown failure of each component of the lift-off guard, in the order of ``liftoff_guards``
#: (a conservative model's guard is its first component only)
GUARD_STATUS = (Status.SPRING_TENSION, Status.GROUND_PULL)


def touchdown_guards(model: Model, p, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The components of the lift-off guard at the stance state x (shape (nx,)) and their rates,
    each shape (n,): for a non-conservative model ``liftoff_guards`` (the leg force, −f_z/(m g);
    n = 2), for a conservative one the lift-off guard itself (n = 1). Each is negative while the
    ground pushes on the foot."""
    fn = model.fn.liftoff_guards if "liftoff_guards" in model.fn else model.fn.liftoff_guard
    g, r = fn(x, p)
    return _flat(g), _flat(r)


def touchdown_status(model: Model, p, x_td: np.ndarray, time_unit: float = 1.0) -> Status:
    """The touchdown checks of a stance state x_td, in their order: ``Status.OK`` when the stance
    may start, else ``SPRING_TENSION``, ``GROUND_PULL`` or ``SINGULAR_LEG``."""
    guards, rates = touchdown_guards(model, p, x_td)
    max_rate = float(np.abs(x_td[model.rates]).max())
    eps = TENSION_EPS * max(1.0, max_rate)  # round-off is not tension
    # a spring at rest whose guard rises, or a damped leg whose damper already pulls; then a
    # vertical ground force that is, or is about to turn, negative: the ground would pull
    for guard, rate, status in zip(guards, rates, GUARD_STATUS):
        if guard > eps or (guard >= -eps and rate > eps):
            return status
    if np.min(_flat(model.fn.leg_guard(x_td, p))) <= LEG_GUARD_EPS:
        return Status.SINGULAR_LEG
    # a touchdown already beyond the rate bound (or not finite) is singular: it would not integrate
    if not (np.all(np.isfinite(x_td)) and np.all(np.isfinite(_flat(model.fn.stance_ode(x_td, p))))
            and max_rate <= MAX_RATE / time_unit):
        return Status.SINGULAR_LEG
    return Status.OK


#: a guard of a legged model within this of zero where a phase starts is at its event already: it
#: must leave zero before it counts (the other leg's identical touchdown guard at a touchdown, a
#: start on a section) -- rslip.phases and the legged kernel (rslip/legged_kernel.c.in)
AT_ZERO = 1e-12
#: a legged model's events at one instant (within AT_ZERO time units) are taken in this order: the
#: fall first, then lift-offs, then touchdowns (of the leg longest in swing first: identical legs
#: alternate), then sections
EVENT_PRIORITY = {"fall": 0, "liftoff": 1, "touchdown": 2, "section": 3}
#: the most events (touchdowns, lift-offs) one run of a legged model handles before it stops
MAX_EVENTS = 64


def lands_in_tension(rate: float, max_rate: float, time_unit: float, length: float) -> bool:
    """Whether a leg of a legged model that has just landed starts in tension: its lift-off guard's
    rate (per time unit) above TENSION_EPS relative to max(1, the largest generalized rate in
    length scales per time unit) -- the spring-tension failure (below it: round-off)."""
    return rate * time_unit > TENSION_EPS * max(1.0, max_rate * time_unit / length)


def turned_back(fixed_rate: float) -> bool:
    """Whether a section crossing of a legged model is moving backward: the rate the energy fixes on
    the section (ẋ) not positive -- the backward-lift-off failure (the body has turned back)."""
    return fixed_rate <= 0


#: the kernel's status codes (the ``ST_*`` fields of the C driver) by their C names
KERNEL_CODES = {"ST_OK": Status.OK, "ST_TENSION": Status.SPRING_TENSION, "ST_SINGULAR": Status.SINGULAR_LEG,
                "ST_NO_LIFTOFF": Status.NO_LIFTOFF, "ST_BACKWARD": Status.BACKWARD_LIFTOFF,
                "ST_APEX": Status.APEX_TOO_LOW, "ST_GROUND": Status.GROUND_PULL}


def kernel_codes() -> dict[str, int]:
    """The C driver's ``@ST_*@`` fields: the integer codes of :class:`rslip.status.Status`."""
    return {k: int(v) for k, v in KERNEL_CODES.items()}


def kernel_settings(time_unit: float) -> dict[str, float]:
    """The thresholds of the C driver's settings vector (``cfg``: ``t_max``, ``min_step``,
    ``leg_eps``, ``max_rate``, ``tension_eps``) in the parameters' time unit."""
    return {"t_max": MAX_STANCE_TIME * time_unit, "min_step": MIN_STEP * time_unit, "leg_eps": LEG_GUARD_EPS,
            "max_rate": MAX_RATE / time_unit, "tension_eps": TENSION_EPS}
