"""The batched engine of legged models: many section states advanced at once through whole steps.

A cell is a section state (the section's coordinates s on its first instance), a system energy
E and a parameter set. Each of its section maps runs the multi-phase stride (touchdowns,
lift-offs, section crossings, the fall) from the section to its next crossing, as
:func:`rslip.sections.section_map`; a steps-to-fall run applies the map until it fails or the
cap is reached, as :func:`rslip.sections.steps_to_fall`. Cells run in one generated C loop per
call (:mod:`rslip.legged_kernel`, the C twin of :func:`rslip.phases.simulate`: the same DOP853
step control, dense-output event location, guard plan, rules and status codes), on threads
that share one queue of cells and release the GIL.

Agreement with the accurate stride, measured in tests/test_legged_engine.py over random section
states of the bipedal SLIP (walking and running) and the bounding quadruped: the same status
and phase sequence, and the next section state within 4e-14 at the same tolerance
(:data:`MAP_TOL`, the accurate stride's 1e-12: the two follow one step sequence up to round-off);
likewise on non-conservative models (tests/test_legged_engine_forces.py: the damped and torqued
bipedal SLIP walking and running, within 5e-14; tests/test_legged_clock.py: a clock-driven biped),
whose free sections take no energy (None) and whose energy error is the balance with the work W.

Without a C compiler (or with ``compiled=False``) each cell runs on the accurate stride
(:func:`rslip.sections.section_map` at the engine's tolerances), one cell at a time. A model the
kernel cannot run (:func:`rslip.legged_kernel.unsupported`: e.g. a function it does not know)
is refused with :class:`rslip.legged_kernel.Unsupported` when the engine is built compiled.

Units are the parameters' (dimensionless, or SI); times in the parameters' time unit.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from rslip import legged_kernel as lk
from rslip.compiled import cores
from rslip.legged import LeggedModel
from rslip.legged_kernel import END_STALL, END_TIME, RECORDED, UNREACHABLE, Unsupported
from rslip.params import Params
from rslip.sections import STEP_CAP, check_height, section_map
from rslip.status import Status

__all__ = ["LeggedEngine", "SectionBatch", "MAP_TOL", "UNREACHABLE", "Unsupported"]

#: DOP853 rtol = atol of the engine unless given: the accurate stride's (rslip.phases.simulate's
#: default), so the engine follows its steps (its cost is small beside the accurate stride's)
MAP_TOL = 1e-12


@dataclass(frozen=True)
class SectionBatch:
    """Per-cell results of :meth:`LeggedEngine.run`, arrays of shape (n,) unless said.

    Attributes:
        steps: successful section maps (steps-to-fall, ≤ the cap).
        status: why the run ended: a :class:`rslip.status.Status` code (``Status.OK`` at the cap),
            or :data:`UNREACHABLE` (-1) where the energy cannot reach the section state it would
            start from (below its potential energy).
        maps: section maps run (the failed one included).
        first_status: the first map's status (as ``status``).
        s_next: the first map's section coordinates at its end, shape (n, ns) (NaN unless it
            succeeded).
        end: the section instance the first map reached (its name), or None.
        period: the first map's time from section to section (NaN where it could not start).
        step_length: the body's horizontal travel over the first map.
        energy_rel_error: the first map's largest |E − E0 − (W − W0)| / (m g ℓ) at its events and end
            (W, the work of a non-conservative model's forces; 0 for a conservative one).
        ended_by: the first map's phase ends (``HybridRun.phases[k].ended_by``: ``touchdown_<leg>``,
            ``liftoff_<leg>``, ``section_<instance>``, ``fall``, ``stall``, ``time``), a tuple per cell;
            at most :data:`rslip.legged_kernel.RECORDED` from the compiled kernel (``n_phases`` counts
            them all).
        n_phases: the first map's number of phases.
        s_last: the last section state reached, shape (n, ns) (the start at a failed first map).
        counters: work done (:data:`rslip.legged_kernel.COUNTERS`; empty for the fallback).
    """

    steps: np.ndarray
    status: np.ndarray
    maps: np.ndarray
    first_status: np.ndarray
    s_next: np.ndarray
    end: tuple
    period: np.ndarray
    step_length: np.ndarray
    energy_rel_error: np.ndarray
    ended_by: tuple
    n_phases: np.ndarray
    s_last: np.ndarray
    counters: dict = field(default_factory=dict)

    def reason(self, i: int) -> Status | None:
        """The :class:`rslip.status.Status` that ended cell ``i``'s run, or None where it was unreachable."""
        return None if int(self.status[i]) == UNREACHABLE else Status(int(self.status[i]))


class LeggedEngine:
    """Advance many section states of one legged model at once.

    Args:
        model: the legged model.
        rtol, atol: DOP853 tolerances (default :data:`MAP_TOL`).
        threads: threads sharing one call's cells (default: every core, at most one per 16 cells).
        compiled: False forces the fallback: the accurate stride per cell at the engine's tolerances.

    Raises:
        Unsupported: ``compiled`` and the kernel cannot run the model (the message says why).
    """

    def __init__(self, model: LeggedModel, *, rtol: float | None = None, atol: float | None = None,
                 threads: int | None = None, compiled: bool = True):
        if not isinstance(model, LeggedModel):
            raise ValueError(f"model {getattr(model, 'name', model)!r} is not a legged model")
        for name, tol in (("rtol", rtol), ("atol", atol)):
            if tol is not None and not (math.isfinite(tol) and tol > 0):
                raise ValueError(f"{name} must be a positive number, got {tol!r}")
        self.model = model
        self.rtol = MAP_TOL if rtol is None else float(rtol)
        self.atol = MAP_TOL if atol is None else float(atol)
        self.threads = threads
        if compiled and (why := lk.unsupported(model)) is not None:
            raise Unsupported(why)
        self.kernel = lk.load(model) if compiled else None

    @property
    def compiled(self) -> bool:
        return self.kernel is not None

    def section_maps(self, params, section: str, s, energy, *, stride: bool = False,
                     crossings: int | None = None) -> SectionBatch:
        """One section map from each cell (arguments as :meth:`run`)."""
        return self.run(params, section, s, energy, cap=1, stride=stride, crossings=crossings)

    def steps_to_fall(self, params, section: str, s, energy, *, cap: int = STEP_CAP, stride: bool = False,
                      crossings: int | None = None) -> SectionBatch:
        """Steps-to-fall from each cell, at most ``cap`` maps (arguments as :meth:`run`)."""
        return self.run(params, section, s, energy, cap=cap, stride=stride, crossings=crossings)

    def run(self, params: Params | Sequence[Params], section: str, s, energy, *, cap: int, stride: bool = False,
            crossings: int | None = None) -> SectionBatch:
        """Every cell to its fall or ``cap`` section maps.

        Args:
            params: one parameter set for every cell, or one per cell (a sequence of n).
            section: the declared section (``vlo``, ``apex``); each map starts on its first instance
                and stops at any instance of a symmetric section (unless ``stride``), as
                :func:`rslip.sections.section_map`.
            s: section coordinates, shape (n, ns) (or (ns,) for one cell).
            energy: the system energy E, a number or shape (n,); None (or NaN) for a free section
                (a non-conservative model: ValueError otherwise).
            cap: the most maps per cell; stride, crossings: as :func:`rslip.sections.section_map`.
        """
        m = self.model
        if int(cap) != cap or cap < 1:
            raise ValueError(f"cap must be a positive whole number, got {cap!r}")
        first = m.instances(section)[0]
        crossings = first.crossings if crossings is None else int(crossings)
        if crossings < 1:
            raise ValueError(f"crossings must be a positive whole number, got {crossings!r}")
        stops = m.instances(section) if first.symmetric and not stride else (first,)
        s = np.atleast_2d(np.asarray(s, dtype=float))
        ns = len(first.coordinates)
        if s.shape[1] != ns:
            raise ValueError(f"section {section}: give its coordinates ({', '.join(first.coordinates)}) per cell, "
                             f"got shape {s.shape}")
        check_height(first, s)
        n = s.shape[0]
        energy = np.broadcast_to(np.asarray(energy, dtype=float), (n,)).copy()  # None: NaN
        if not first.free and np.isnan(energy).any():
            raise ValueError(f"energy: the model {m.name} is conservative: give the system energy of every cell")
        if first.free and not np.all(np.isnan(energy)):
            raise ValueError(f"energy: the model {m.name} is non-conservative, its section state is free "
                             f"({', '.join(first.coordinates)}): give no energy (None)")
        plist = [params] * n if isinstance(params, Params) else list(params)
        if len(plist) != n:
            raise ValueError(f"params: give one parameter set or one per cell ({n}), got {len(plist)}")
        for q in plist:
            if q.model != m:
                raise ValueError(f"parameters are for the {q.model.name!r} model, not {m.name!r}")
        if self.kernel is None:
            return self._run_accurate(plist, section, s, energy, int(cap), bool(stride), crossings)
        P = np.array([q.vector() for q in plist], dtype=float).reshape(n, len(m.param_names))
        scales = np.array([(q.time_scale, q.length_scale, q.mass * q.gravity * q.length_scale) for q in plist],
                          dtype=float).reshape(n, 3)
        stop = np.array([sec in stops for sec in m.sections], dtype=np.int64)
        threads = max(1, min(self.threads or cores(), -(-n // 16)))
        out = self.kernel.run(s, energy, P, scales, first=m.sections.index(first), stop=stop, crossings=crossings,
                              cap=int(cap), rtol=self.rtol, atol=self.atol, threads=threads)
        names = self._end_names()
        ended = tuple(tuple(names[int(e)] for e in row[:min(int(k), RECORDED)])
                      for row, k in zip(out["ends1"], out["n_ends1"]))
        end = tuple(m.sections[int(j)].name if j >= 0 else None for j in out["end1"])
        return SectionBatch(steps=out["steps"], status=out["status"], maps=out["maps"],
                            first_status=out["status1"], s_next=out["s1"], end=end, period=out["period1"],
                            step_length=out["dx1"], energy_rel_error=out["err1"], ended_by=ended,
                            n_phases=out["n_ends1"], s_last=out["s_last"], counters=out["counters"])

    def _end_names(self) -> dict[int, str]:
        """The kernel's phase-end codes by their ``ended_by`` names."""
        m = self.model
        nl, nsec = len(m.legs), len(m.sections)
        names = {i: f"liftoff_{leg.name}" for i, leg in enumerate(m.legs)}
        names.update({nl + i: f"touchdown_{leg.name}" for i, leg in enumerate(m.legs)})
        names.update({2 * nl + j: f"section_{s.name}" for j, s in enumerate(m.sections)})
        names.update({2 * nl + nsec: "fall", END_STALL: "stall", END_TIME: "time"})
        return names

    def _run_accurate(self, plist, section, s, energy, cap, stride, crossings) -> SectionBatch:
        """The fallback: each cell's maps on the accurate stride (:func:`rslip.sections.section_map`)
        at the engine's tolerances, with the kernel's outputs."""
        m = self.model
        n, ns = s.shape
        steps, maps, n_phases = (np.zeros(n, dtype=np.int64) for _ in range(3))
        status, first = np.full(n, int(Status.OK), dtype=np.int64), np.zeros(n, dtype=np.int64)
        s_next, s_last = np.full((n, ns), np.nan), s.copy()
        period, dx, err = np.full(n, np.nan), np.full(n, np.nan), np.full(n, np.nan)
        end: list = [None] * n
        ended: list = [()] * n
        for c in range(n):
            cur = s[c].copy()
            for k in range(cap):
                try:
                    st = section_map(m, plist[c], section, cur, None if math.isnan(energy[c]) else float(energy[c]),
                                     stride=stride, crossings=crossings, rtol=self.rtol, atol=self.atol)
                except ValueError:  # no section state at this energy
                    status[c] = UNREACHABLE
                    if k == 0:
                        first[c] = UNREACHABLE
                    break
                maps[c] += 1
                if k == 0:
                    first[c] = int(st.status)
                    period[c], dx[c], err[c] = st.period, st.step_length, st.run.energy_rel_error
                    ended[c] = tuple(ph.ended_by for ph in st.run.phases)
                    n_phases[c] = len(st.run.phases)
                    end[c] = st.end.name if st.end is not None else None
                if not st.ok or st.s_next is None:
                    status[c] = int(st.status)
                    break
                cur = st.s_next
                if k == 0:
                    s_next[c] = cur
                steps[c] += 1
            s_last[c] = cur
        return SectionBatch(steps=steps, status=status, maps=maps, first_status=first, s_next=s_next,
                            end=tuple(end), period=period, step_length=dx, energy_rel_error=err,
                            ended_by=tuple(ended), n_phases=n_phases, s_last=s_last)
