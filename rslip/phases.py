"""The accurate hybrid multi-phase stride of a legged model: phases follow from the events.

A legged model (:mod:`rslip.legged`) moves in one contact mode at a time (flight, single
support, double support, …) under its generated ``ode_<mode>``. From a hybrid state x = (q,
q̇, feet) and a mode, :func:`simulate` integrates with DOP853 (scipy's, the accurate stride's
integrator, rtol = atol = 1e-12 by default) and watches, after each step, every guard of the
mode; each guard rises through zero at its event:

* ``liftoff_<leg>`` of each stance leg: its force back at zero — the leg leaves the mode (a
  damped leg leaves before its spring is at rest: the energy its spring holds then is lost, as
  the massless leg's damper relaxes it, and the work W of a non-conservative model counts it);
* ``touchdown_<leg>`` of each swing leg: its foot, held at the angle of attack, reaches the
  ground — the foot is placed where the generated function puts it (a clock-driven leg's clock
  restarts at 0) and the leg joins the
  mode (a leg that would land in tension, its force falling at once, is ``spring_tension``; a
  leg with forces beyond its spring is checked as a one-leg model's touchdown, rslip/rules.py:
  its axial force, then its vertical ground force, ``ground_pull``);
* ``section_<name>`` of each section to stop at that is crossed in this mode (VLO, apex); a
  crossing with the section's energy-fixed rate not positive (moving backward) is
  ``backward_liftoff``;
* the fall: the body's height (``fall``) down to :data:`rslip.rules.LEG_GUARD_EPS` times the
  length scale is ``singular_leg``.

A crossing is located by Brent's method on the step's dense output (never the nearest step);
when several guards cross in one step, the earliest wins. The run stops at a section, at a
fall, at a step below :data:`rslip.rules.MIN_STEP` (a stall, ``singular_leg``), after
``max_events`` events, or at ``t_max`` (``no_liftoff``: no section reached).

Units are those of the parameters (dimensionless, or SI); times in the parameters' time unit.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.integrate import DOP853, OdeSolution
from scipy.optimize import brentq

from rslip.legged import LeggedModel, Mode, SectionSpec
from rslip.params import Params
from rslip.results import jsonable
from rslip.rules import (
    AT_ZERO,
    EVENT_PRIORITY,
    LEG_GUARD_EPS,
    MAX_EVENTS,
    MAX_STANCE_TIME,
    MIN_STEP,
    lands_in_tension,
    turned_back,
)
from rslip.status import Status


@dataclass(frozen=True)
class Phase:
    """One phase of a run: a contact mode over [t_start, t_end], and the event that ended it.

    Attributes:
        mode: the contact mode's name (``flight``, ``left``, ``left_right``).
        legs: the names of its stance legs.
        t_start, t_end: its times (parameters' time unit).
        ended_by: ``touchdown_<leg>``, ``liftoff_<leg>``, ``section_<name>``, ``fall``,
            ``stall`` or ``time``.
        x_end: the hybrid state at its end (at the located event, before the event's reset),
            shape (nx,).
    """

    mode: str
    legs: tuple[str, ...]
    t_start: float
    t_end: float
    ended_by: str
    x_end: np.ndarray = field(repr=False, compare=False, default_factory=lambda: np.zeros(0))

    @property
    def duration(self) -> float:
        return self.t_end - self.t_start

    def to_dict(self) -> dict:
        return jsonable({"mode": self.mode, "legs": list(self.legs), "t_start": self.t_start, "t_end": self.t_end,
                         "duration": self.duration, "ended_by": self.ended_by})


@dataclass(frozen=True)
class HybridRun:
    """The outcome of :func:`rslip.phases.simulate`.

    Attributes:
        status: ``Status.OK`` (a section reached), ``SINGULAR_LEG`` (a fall or a stall),
            ``SPRING_TENSION`` (a leg that would land in tension, or a stance leg of x0 that
            pulls: no phase is run), ``GROUND_PULL`` (a leg whose vertical ground force would
            pull at its touchdown), ``BACKWARD_LIFTOFF`` (the
            section crossed moving backward: the body turned back) or ``NO_LIFTOFF`` (no section
            within ``t_max`` or ``max_events``).
        phases: the phases in order.
        x0: the initial hybrid state, shape (nx,).
        x_end: the state where the run ended (at the located event), shape (nx,).
        mode_end: the contact mode there.
        section: the section instance reached (``Status.OK``), else None.
        energy_rel_error: the largest |E − E(x0) − (W − W(x0))| / (m g ℓ) at the run's events and
            end: the energy balance (W, the work of the legs' forces beyond their springs, is 0 for
            a conservative model: the energy's conservation).
        solutions: with ``dense``, each phase's dense solution x(t) (scipy OdeSolution), else ().
    """

    status: Status
    phases: tuple[Phase, ...]
    x0: np.ndarray = field(repr=False)
    x_end: np.ndarray = field(repr=False)
    mode_end: Mode
    section: SectionSpec | None
    energy_rel_error: float
    solutions: tuple[Any, ...] = field(default=(), repr=False, compare=False)

    @property
    def ok(self) -> bool:
        return self.status == Status.OK

    @property
    def t_end(self) -> float:
        return self.phases[-1].t_end if self.phases else 0.0

    @property
    def sequence(self) -> tuple[str, ...]:
        """The phase sequence: each phase's mode name (a phase split by a section crossing on the
        way, such as the apex of a flight, once)."""
        out: list[str] = []
        for ph, prev in zip(self.phases, (None,) + self.phases[:-1]):
            if not (prev is not None and prev.mode == ph.mode and prev.ended_by.startswith("section_")):
                out.append(ph.mode)
        return tuple(out)

    def time_in(self, n_legs: int) -> float:
        """The time spent with exactly ``n_legs`` legs in stance (2: double support)."""
        return sum(ph.duration for ph in self.phases if len(ph.legs) == n_legs)


def _scalar(a) -> float:
    return float(np.asarray(a, dtype=float).ravel()[0])


@dataclass(frozen=True)
class _Guard:
    name: str
    fn: Any  # x -> float, rises through zero at the event
    kind: str  # "touchdown", "liftoff", "section", "fall"
    index: int  # leg index (touchdown, lift-off) or section index in ``stop``


def guard_plan(model: LeggedModel, mode: Mode, stop: Sequence[SectionSpec]) -> list[tuple[str, str, int]]:
    """The guards watched in ``mode``, in their order (ties at one instant and equal priority go to
    the earlier): each leg's lift-off (a stance leg) or touchdown (a swing leg) in foot order, the
    sections of ``stop`` crossed in this mode, and the fall. Each is (name, kind, index): the leg's
    index, the section's index in ``stop``, or -1 (the fall). The legged kernel
    (:mod:`rslip.legged_kernel`) builds its guard tables from this plan."""
    out = []
    for i, leg in enumerate(model.legs):
        kind = "liftoff" if i in mode.legs else "touchdown"
        out.append((f"{kind}_{leg.name}", kind, i))
    out += [(f"section_{s.name}", "section", j) for j, s in enumerate(stop) if s.mode == mode]
    out.append(("fall", "fall", -1))
    return out


def _guards(model: LeggedModel, p, mode: Mode, stop: Sequence[SectionSpec]) -> list[_Guard]:
    """The guards of :func:`guard_plan` with their functions x -> float (the fall's is
    LEG_GUARD_EPS minus the body's height in length scales: it rises through zero at the fall)."""
    out = []
    for name, kind, index in guard_plan(model, mode, stop):
        f = model.native(name)
        if kind == "fall":
            out.append(_Guard(name, lambda x, f=f: LEG_GUARD_EPS - float(f(x, p)[0][0, 0]), kind, index))
        else:
            out.append(_Guard(name, lambda x, f=f: float(f(x, p)[0][0, 0]), kind, index))
    return out


def _integrate(model: LeggedModel, p, mode: Mode, t0: float, x0: np.ndarray, guards: list[_Guard],
               started_on: set[str], t_max: float, *, min_step: float, rtol: float, atol: float, dense: bool,
               swing_since: dict[int, float], tie: float):
    """One phase from (t0, x0) until a guard crosses: (guard or None, t, x, reason, OdeSolution)."""
    ode = model.native(f"ode_{mode.name}")

    def rhs(t, x):
        return ode(x, p)[0].ravel()

    # a guard that is zero where the phase starts (the event that began it, the section it starts
    # on) must first leave zero: it is not crossing
    prev = [max(g.fn(x0), 0.0) if g.name in started_on else g.fn(x0) for g in guards]
    ts: list[float] = [t0]
    pieces: list[Any] = []
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        solver = DOP853(rhs, t0, x0, t_max, rtol=rtol, atol=atol)
        while solver.status == "running":
            solver.step()
            if solver.status == "failed" or (solver.status == "running" and solver.step_size < min_step):
                return None, solver.t, solver.y, "stall", _solution(ts, pieces, dense)
            interp = solver.dense_output()
            if dense:
                ts.append(solver.t)
                pieces.append(interp)
            new = [g.fn(solver.y) for g in guards]
            crossed = [i for i, (a, b) in enumerate(zip(prev, new)) if a < 0 <= b]
            if crossed:
                roots = [(brentq(lambda t, g=guards[i], f=interp: g.fn(f(t)), solver.t_old, solver.t, xtol=1e-15,
                                 rtol=4 * np.finfo(float).eps), i) for i in crossed]
                t_first = min(t for t, _ in roots)
                # events at one instant in the order of rslip.rules.EVENT_PRIORITY (touchdowns: the
                # leg longest in swing first), then in the guards' order
                tied = [(EVENT_PRIORITY[guards[i].kind], _since(guards[i], swing_since), i, t)
                        for t, i in roots if t - t_first <= tie]
                *_, i, t_ev = min(tied)
                return guards[i], t_ev, interp(t_ev), guards[i].kind, _solution(ts, pieces, dense)
            if not np.all(np.isfinite(solver.y)):
                return None, solver.t, solver.y, "stall", _solution(ts, pieces, dense)
            prev = new
    return None, solver.t, solver.y, "time", _solution(ts, pieces, dense)


def _since(g: _Guard, swing_since: dict[int, float]) -> float:
    """A touchdown guard's leg's lift-off time (-inf: in swing from the start); -inf for the others."""
    return swing_since.get(g.index, -np.inf) if g.kind == "touchdown" else -np.inf


def _solution(ts, pieces, dense):
    return OdeSolution(ts, pieces) if dense and pieces else None


def _work(model: LeggedModel, x: np.ndarray) -> float:
    return 0.0 if model.work is None else float(x[model.work])


def _landing(model: LeggedModel, p, x: np.ndarray, mode: Mode, leg: int, time_unit: float,
             length: float) -> Status | None:
    """The touchdown check of leg ``leg`` just placed (x in ``mode``, which has it in stance):
    None when it may land, else ``SPRING_TENSION`` (its guard rising above zero: a spring at
    rest about to stretch; for a damped leg, a force that pulls) or ``GROUND_PULL`` (its vertical
    ground force below, or at zero and falling: a hip torque's reaction would pull the foot).
    A rise is round-off below :func:`rslip.rules.lands_in_tension`'s threshold (``time_unit``,
    ``length``: the model's scales). A spring leg's guard is zero at touchdown, so only its rate
    counts (the guard against round-off alone)."""
    name = model.legs[leg].name
    max_rate = float(np.abs(x[model.rates]).max())
    if model.conservative:
        rate = _scalar(model.native(f"liftoff_{name}")(x, p)[1])
        return Status.SPRING_TENSION if lands_in_tension(rate, max_rate, time_unit, length) else None
    g, r = (np.asarray(a, dtype=float).ravel() for a in model.native(f"liftoff_rates_{mode.name}")(x, p))
    j = 2 * mode.legs.index(leg)
    for guard, rate, status in zip(g[j:j + 2], r[j:j + 2], (Status.SPRING_TENSION, Status.GROUND_PULL)):
        if guard > AT_ZERO or (guard >= -AT_ZERO and lands_in_tension(rate, max_rate, time_unit, length)):
            return status
    return None


def energy(model: LeggedModel, params: Params, x: np.ndarray, mode: Mode) -> float:
    """The total energy of the hybrid state x in contact mode ``mode`` (parameters' unit)."""
    return _scalar(model.native(f"energy_{mode.name}")(np.asarray(x, dtype=float), params.vector())[0])


def simulate(model: LeggedModel, params: Params, x0, mode: Mode, *, stop: Sequence[SectionSpec] = (),
             t_max: float | None = None, max_events: int = MAX_EVENTS, rtol: float = 1e-12, atol: float = 1e-12,
             dense: bool = False, started_on: Sequence[str] = (), crossings: int = 1) -> HybridRun:
    """Run a legged model from the hybrid state x0 (shape (nx,)) in contact mode ``mode``.

    Args:
        model, params: the legged model and its parameters.
        x0: the initial hybrid state (q, q̇, feet); the feet of the legs not in stance are unused.
        mode: the initial contact mode (:meth:`rslip.legged.LeggedModel.mode`).
        stop: the section instances at which the run stops (each crossed in its own mode).
        t_max: the run's time limit (parameters' time unit); default
            :data:`rslip.rules.MAX_STANCE_TIME` time units sqrt(ℓ/g).
        max_events: the most touchdowns and lift-offs handled.
        rtol, atol: DOP853 tolerances.
        dense: keep each phase's dense solution (``HybridRun.solutions``).
        started_on: names of guards that are zero at x0 and must leave zero before they count
            (``section_vlo_left`` when x0 lies on that section).
        crossings: stop at this crossing of a section of ``stop`` (the earlier ones end a phase
            and the run goes on in the same mode).

    Returns:
        HybridRun: the status, the phases and the final state (module docstring).
    """
    if params.model != model:
        raise ValueError(f"parameters are for the {params.model.name!r} model, not {model.name!r}")
    p = params.vector()
    tu = params.time_scale
    length = params.length_scale
    t_limit = MAX_STANCE_TIME * tu if t_max is None else float(t_max)
    x = np.array(x0, dtype=float)
    if x.shape != (model.nx,):
        raise ValueError(f"model {model.name}: the hybrid state has {model.nx} entries "
                         f"({', '.join(model.state_names)}), got shape {x.shape}")
    e0, w0 = energy(model, params, x, mode), _work(model, x)
    e_scale = params.mass * params.gravity * length
    for i in mode.legs:  # a stance leg must push (or be unloaded): one that pulls has lifted off already
        if _scalar(model.native(f"liftoff_{model.legs[i].name}")(x, p)[0]) > AT_ZERO:
            return HybridRun(Status.SPRING_TENSION, (), x.copy(), x.copy(), mode, None, 0.0)
    err = 0.0
    t = 0.0
    phases: list[Phase] = []
    sols: list[Any] = []
    zero = set(started_on)
    swing_since = {i: -np.inf for i in range(len(model.legs)) if i not in mode.legs}
    status, section = Status.NO_LIFTOFF, None
    n_crossed = 0
    if int(crossings) != crossings or crossings < 1:
        raise ValueError(f"crossings must be a positive whole number, got {crossings!r}")
    for n in range(int(max_events) + int(crossings)):
        guards = _guards(model, p, mode, stop)
        if n > 0:
            zero = {gd.name for gd in guards if abs(gd.fn(x)) <= AT_ZERO} | zero
        g, t_ev, x_ev, reason, sol = _integrate(model, p, mode, t, x, guards, zero, t_limit,
                                                min_step=MIN_STEP * tu, rtol=rtol, atol=atol, dense=dense,
                                                swing_since=swing_since, tie=AT_ZERO * tu)
        legs = tuple(model.legs[i].name for i in mode.legs)
        t, x = float(t_ev), np.array(x_ev, dtype=float)
        phases.append(Phase(mode.name, legs, phases[-1].t_end if phases else 0.0, t,
                            g.name if g is not None else reason, x.copy()))
        sols.append(sol)
        if np.all(np.isfinite(x)):  # E(t) − E(0) = W(t) − W(0); W = 0 for a conservative model
            err = max(err, abs(energy(model, params, x, mode) - e0 - _work(model, x) + w0) / e_scale)
        if g is None:
            status = Status.SINGULAR_LEG if reason == "stall" else Status.NO_LIFTOFF
            break
        if g.kind == "fall":
            status = Status.SINGULAR_LEG
            break
        if g.kind == "section":
            spec = stop[g.index]
            # the section's states have the energy-fixed rate positive (moving forward): a crossing
            # moving backward is not on it, and the body has turned back
            if turned_back(float(x[model.state_names.index(spec.energy_fixes)])):
                status = Status.BACKWARD_LIFTOFF
                break
            n_crossed += 1
            if n_crossed >= crossings:
                status, section = Status.OK, spec
                break
            zero = {g.name}  # on through the section, in the same mode
            continue
        leg = model.legs[g.index]
        if g.kind == "touchdown":
            foot = _scalar(model.native(f"touchdown_{leg.name}")(x, p)[2])
            x[model.feet.start + g.index] = foot
            if (clock := model.clock(g.index)) is not None:  # a clock-driven leg's time since touchdown
                x[clock] = 0.0
            mode = model.mode(mode.legs + (g.index,))
            bad = _landing(model, p, x, mode, g.index, tu, length)
            if bad is not None:
                status = bad
                break
            zero = {f"liftoff_{leg.name}"}
            swing_since.pop(g.index, None)
        else:  # lift-off
            left = model.mode(tuple(i for i in mode.legs if i != g.index))
            if model.work is not None:  # a damped leg leaves with its spring not at rest: the massless leg's
                # damper takes what the spring holds as it relaxes to its rest length (a loss in W)
                x[model.work] -= energy(model, params, x, mode) - energy(model, params, x, left)
            mode = left
            zero = {f"touchdown_{leg.name}"}
            swing_since[g.index] = t
    return HybridRun(status, tuple(phases), np.array(x0, dtype=float), x, mode, section, err,
                     tuple(sols) if dense else ())


@dataclass(frozen=True)
class Samples:
    """Runs of a legged model sampled in time (for figures and files).

    Attributes (N samples, n legs; the parameters' units):
        t: time, shape (N,).
        mode: the contact mode's index in ``model.modes``, shape (N,).
        step: the index of the run (section-to-section step) each sample belongs to, shape (N,).
        state: the hybrid state, shape (N, nx); x measured from the first run's start.
        hip: each leg's hip position (x, z), shape (N, n, 2).
        foot: each leg's foot x on the ground while in stance, NaN out of it, shape (N, n).
        grf: each leg's ground force (fx, fz), zero out of stance, shape (N, n, 2).
        energy: the total energy, shape (N,).
    """

    t: np.ndarray
    mode: np.ndarray
    step: np.ndarray
    state: np.ndarray
    hip: np.ndarray
    foot: np.ndarray
    grf: np.ndarray
    energy: np.ndarray


def sample(model: LeggedModel, params: Params, runs: Sequence[HybridRun], samples: int = 100, *,
           shift_x: bool = True) -> Samples:
    """Sample consecutive runs (each with ``dense=True``) at ``samples`` times per phase; each run
    follows the last (its times shifted so; with ``shift_x`` its x too, for runs that each start
    at x = 0, else their own x is kept: runs continued from the last one's end state)."""
    p = params.vector()
    n = len(model.legs)
    parts: dict[str, list] = {k: [] for k in ("t", "mode", "step", "state", "hip", "foot", "grf", "energy")}
    t0, x0 = 0.0, 0.0
    for k, run in enumerate(runs):
        if not run.solutions:
            raise ValueError("sample needs runs simulated with dense=True")
        for ph, sol in zip(run.phases, run.solutions):
            if sol is None:
                continue
            mode = model.mode(tuple(i for i, leg in enumerate(model.legs) if leg.name in ph.legs))
            ts = np.linspace(ph.t_start, ph.t_end, int(samples))
            X = np.asarray(sol(ts)).T
            legs = [[np.asarray(a, dtype=float).ravel() for a in model.native(f"leg_{leg.name}")(x, p)] for x in X
                    for leg in model.legs]
            hip = np.array([out[3] for out in legs]).reshape(len(ts), n, 2)
            grf = np.array([out[2] for out in legs]).reshape(len(ts), n, 2)
            stance = np.array([i in mode.legs for i in range(n)])
            grf[:, ~stance] = 0.0
            foot = np.where(stance, X[:, model.feet], np.nan)
            shift = np.zeros(model.nx)
            shift[0] = x0
            shift[model.feet] = x0
            parts["t"].append(t0 + ts)
            parts["mode"].append(np.full(len(ts), model.modes.index(mode)))
            parts["step"].append(np.full(len(ts), k))
            parts["state"].append(X + shift)
            parts["hip"].append(hip + np.array([x0, 0.0]))
            parts["foot"].append(foot + x0)
            parts["grf"].append(grf)
            parts["energy"].append(np.array([energy(model, params, x, mode) for x in X]))
        t0 += run.t_end
        x0 += float(run.x_end[0] - run.x0[0]) if shift_x else 0.0
    if not parts["t"]:
        raise ValueError("no phase to sample")
    return Samples(**{key: np.concatenate(v) for key, v in parts.items()})
