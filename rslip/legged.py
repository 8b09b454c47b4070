"""A generated model of a body on several legs (derive/legs.py): its legs, contact modes and sections.

:class:`LeggedModel` is a :class:`rslip.model.Model` (names, units, parameters, groups and the
generated CasADi functions, so :class:`rslip.params.Params` builds and validates its
parameters) with what a hybrid multi-phase stride needs: the legs in foot order, the contact
modes (the legs in stance; ``ode_<mode>``, ``energy_<mode>``) and the Poincaré sections the
model declares. Its hybrid state is x = (q, q̇, one foot x per leg) (``state_names``); a
non-conservative model (legs with dampers, actuators or hip torques) adds the work W of those
forces (``work``), and its sections are free (:attr:`SectionSpec.free`); a leg whose forces
are clock-driven has its clock, the time since its touchdown, in the state (``clocks``).

Load one with :func:`load`; :func:`available` names them. The modules come through
:func:`rslip.model.generated_module`, the one door to generated/.
"""
from __future__ import annotations

import functools
import hashlib
import os
from dataclasses import dataclass
from pathlib import Path

from rslip.model import ENV, GroupSpec, Model, ParamSpec, available_legged, generated_module


@dataclass(frozen=True)
class Leg:
    """One leg: its name, description and the frame of its angle of attack (``world``/``body``)."""

    name: str
    description: str
    frame: str


@dataclass(frozen=True)
class Mode:
    """A contact mode: its name (``flight``, ``left``, ``left_right``) and the indices of its
    stance legs in foot order."""

    name: str
    legs: tuple[int, ...]

    @property
    def flight(self) -> bool:
        return not self.legs


@dataclass(frozen=True)
class SectionSpec:
    """One generated Poincaré section (an instance of a declared section: a VLO per leg).

    Attributes:
        name: the instance's name (``vlo_left``); its functions are ``section_<name>``
            (guard, rising through zero on the section), ``section_<name>_state(s, E, p)`` and
            ``section_<name>_coords(x, p)``.
        section: the declared section it belongs to (``vlo``).
        kind: ``vlo`` or ``apex``.
        mode: the contact mode in which it is crossed (the VLO's single support; flight).
        coordinates: the names of the free section coordinates s, in order.
        energy_fixes: the name of the rate the energy fixes (the forward rate: positive on the
            section); in a free section (non-conservative model) it is the last coordinate.
        symmetric: the section's legs are identical: its map may return at any of its instances.
        description: one line.
        crossings: its map returns at this crossing (2 for a bounding stride's two apexes).
    """

    name: str
    section: str
    kind: str
    mode: Mode
    coordinates: tuple[str, ...]
    energy_fixes: str
    symmetric: bool
    description: str
    crossings: int = 1

    @property
    def free(self) -> bool:
        """The energy fixes no coordinate (a non-conservative model: the energy changes from step
        to step, so the rate it would fix is a coordinate of the section state)."""
        return self.energy_fixes in self.coordinates


@dataclass(frozen=True, eq=False)
class LeggedModel(Model):
    """A generated legged model (module docstring).

    Attributes (beyond :class:`rslip.model.Model`'s):
        legs: the legs, in foot order of the state.
        modes: every contact mode, flight first.
        sections: the generated section instances.
        landing_angles: the parameters that are angles of attack (set from a landing angle β).
        clocks: (leg index, state index) of each clock-driven leg's clock.
    """

    legs: tuple[Leg, ...] = ()
    modes: tuple[Mode, ...] = ()
    sections: tuple[SectionSpec, ...] = ()
    landing_angles: tuple[str, ...] = ()
    clocks: tuple[tuple[int, int], ...] = ()

    def clock(self, leg: int) -> int | None:
        """The state index of leg ``leg``'s clock (the time since its touchdown, reset to 0 there),
        or None: its forces are not clock-driven."""
        return next((i for j, i in self.clocks if j == leg), None)

    @property
    def feet(self) -> slice:
        """The slice of the hybrid state that holds the feet's ground x."""
        return slice(2 * self.nq, 2 * self.nq + len(self.legs))

    @property
    def work(self) -> int | None:
        """The index of the work W in the hybrid state (a non-conservative model), else None."""
        return None if self.conservative else self.state_names.index("W")

    def mode(self, legs) -> Mode:
        """The contact mode with the legs ``legs`` (indices, any order) in stance."""
        key = tuple(sorted(legs))
        for m in self.modes:
            if m.legs == key:
                return m
        raise ValueError(f"model {self.name}: no contact mode with legs {key}")

    def section_names(self) -> tuple[str, ...]:
        """The declared sections (``vlo``, ``apex``), in order."""
        return tuple(dict.fromkeys(s.section for s in self.sections))

    def instances(self, section: str) -> tuple[SectionSpec, ...]:
        """The generated instances of the declared section ``section`` (``vlo`` → one per leg)."""
        out = tuple(s for s in self.sections if s.section == section)
        if not out:
            raise ValueError(f"model {self.name} has no section {section!r}; it has {', '.join(self.section_names())}")
        return out

    def __reduce__(self):
        return load, (self.name,)


def available() -> tuple[str, ...]:
    """Names of the generated legged models."""
    return available_legged()


def load(name: str) -> LeggedModel:
    """Load the legged model ``generated/<name>.py``; ValueError naming it when there is none."""
    return _load(name, os.environ.get(ENV))


@functools.cache
def _load(name: str, folder: str | None) -> LeggedModel:
    names = available_legged()
    if name not in names:
        raise ValueError(f"unknown legged model {name!r}; available: {', '.join(names) or '(none)'}")
    mod = generated_module(name)
    legs = tuple(Leg(*row) for row in mod.LEGS)
    index = {leg.name: i for i, leg in enumerate(legs)}
    modes = tuple(Mode(n, tuple(index[leg] for leg in ls)) for n, ls in mod.MODES)
    by_legs = {m.legs: m for m in modes}
    sections = tuple(SectionSpec(n, sec, kind, by_legs[tuple(index[leg] for leg in ls)], tuple(coords), fixed,
                                 bool(sym), desc, int(crossings))
                     for n, sec, kind, ls, coords, fixed, sym, desc, crossings in mod.SECTIONS)
    return LeggedModel(
        name=mod.NAME, label=getattr(mod, "LABEL", mod.NAME), state_names=tuple(mod.STATE_NAMES),
        state_units=tuple(mod.STATE_UNITS), params=tuple(ParamSpec(*row) for row in mod.PARAMS),
        relations=tuple(mod.RELATIONS), groups=tuple(GroupSpec(*row) for row in mod.GROUPS),
        figure_stiffness=mod.FIGURE_STIFFNESS, figure_stiffness_tex=mod.FIGURE_STIFFNESS_TEX,
        length_unit=mod.LENGTH_UNIT, hip_map=None, robot_fields=(), leg_guards=(),
        functions={f: getattr(mod, f) for f in mod.FUNCTIONS}, doc=mod.__doc__ or "",
        source=hashlib.sha256(Path(mod.__file__).read_bytes()).hexdigest(), folder=folder,
        n_coordinates=int(mod.NQ), conservative=bool(getattr(mod, "CONSERVATIVE", True)), legs=legs, modes=modes,
        sections=sections,
        landing_angles=tuple(mod.LANDING_ANGLES),
        clocks=tuple((index[leg], int(i)) for leg, i in getattr(mod, "CLOCKS", ())))
