"""Grids over a legged model's section states and settings: return maps and steps-to-fall.

A legged model's section map (:mod:`rslip.sections`) acts on the section's coordinates s (the
bipedal SLIP's VLO: s = (z, ż); the bounding quadruped's apex: (z, pitch, pitch rate)) at a
fixed system energy E, or at a fixed forward speed (``speed``: each cell's energy is that of its
section state at that speed); a non-conservative model's free section (the damped bipedal
SLIP's VLO: (z, ż, ẋ)) takes neither. A grid here has one axis per varied quantity, each one of:

* a section coordinate (its name, in the parameters' units);
* ``beta``: every angle of attack of the model (degrees, as the one-leg maps' β axis);
* ``energy``: the system energy E (the parameters' energy unit);
* a parameter or settable group of the model (its declared units; not an angle of attack).

The section coordinates not on an axis are fixed (``state``). :func:`return_map` gives, per
cell, the next section state ``<coordinate>_next`` (every coordinate: the map of whatever
dimension); :func:`steps_to_fall` counts section-to-section maps to a fall (the body at the
ground, or a failed leg event), capped. Both return labelled xarray datasets like the one-leg
grids (:mod:`rslip.maps`): the axes as coordinates with units, a ``reason`` per cell
(:class:`rslip.status.Status` codes, and ``-1`` where the energy cannot reach the cell's
section state), the model, parameters, energy, section, rslip version and ``engine``
(``batched`` or ``accurate``) in the attributes.
Cells run in chunks on every core or a Dask cluster (:mod:`rslip.sweep`): on the batched legged
engine (:mod:`rslip.legged_engine`, compiled C, chunks on threads) where it runs the model, else
(no C compiler, a model the engine refuses, or ``accurate=True``) on the accurate stride cell by
cell (processes: it is Python-level). Both give the same steps and reasons on the test grids
(tests/test_legged_engine.py: the engine follows the accurate stride's steps to ~1e-13).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import xarray as xr

from rslip import __version__, sweep
from rslip import legged_kernel as lk
from rslip.crossings import crossings
from rslip.legged import LeggedModel
from rslip.legged_engine import LeggedEngine
from rslip.params import Params
from rslip.sections import STEP_CAP, check_heights, energy_at_speed, landing_angle_params, section_map
from rslip.status import Status

#: the reason code of a cell whose section state the energy cannot reach (below the potential energy)
UNREACHABLE = lk.UNREACHABLE
#: cells per chunk of work on the accurate stride
CHUNK = 8
#: cells per chunk of work on the batched engine
ENGINE_CHUNK = 256


def uses_engine(model: LeggedModel, accurate: bool = False) -> bool:
    """Whether grids of ``model`` run on the batched engine: a C compiler, a model the kernel runs
    (:func:`rslip.legged_kernel.unsupported`), and not ``accurate``."""
    return not accurate and lk.unsupported(model) is None and lk.load(model) is not None


@dataclass(frozen=True)
class Axis:
    """One axis of a grid: its ``name`` (a section coordinate, ``beta``, ``energy`` or a
    parameter), its values (degrees for ``beta``), ``kind`` and ``unit``."""

    name: str
    values: np.ndarray
    kind: str  # "coordinate", "beta", "energy", "parameter"
    unit: str


def axes_of(model: LeggedModel, params: Params, section: str, axes: dict) -> list[Axis]:
    """Validate ``axes`` (name → values) for the model's section; ValueError naming the axis."""
    coords = model.instances(section)[0].coordinates
    out = []
    for name, vals in axes.items():
        v = np.atleast_1d(np.asarray(vals, dtype=float))
        if v.ndim != 1 or v.size < 1 or not np.all(np.isfinite(v)):
            raise ValueError(f"axis {name}: give finite values")
        if name in coords:
            unit = model.state_units[model.state_names.index(name)]
            out.append(Axis(name, v, "coordinate", unit))
        elif name == "beta":
            if not np.all((v > 0) & (v < 90)):
                raise ValueError("axis beta: the angle of attack must lie in (0, 90) degrees")
            out.append(Axis(name, v, "beta", "degree"))
        elif name == "energy":
            out.append(Axis(name, v, "energy", "energy"))
        elif name in model.landing_angles:
            raise ValueError(f"axis {name}: an angle of attack is the beta axis (degrees)")
        elif name in model.param_names or name in model.settable:
            spec = next((s for s in model.params if s.name == name), None)
            unit = spec.unit if spec is not None else next(g.unit for g in model.groups if g.name == name)
            params.replace(**{name: float(v[0])})  # a bad value names the parameter
            out.append(Axis(name, v, "parameter", unit))
        else:
            raise ValueError(f"axis {name}: section {section} of {model.name} has the coordinates "
                             f"{', '.join(coords)}; or give beta, energy or a parameter "
                             f"({', '.join(n for n in model.param_names if n not in model.landing_angles)})")
    names = [a.name for a in out]
    if len(set(names)) != len(names):
        raise ValueError("axes: each axis once")
    return out


def _cells(model, params, section, energy, axes: list[Axis], state: dict, speed: float | None = None):
    """Each cell's (parameter changes, energy, s), C order over the axes; at a given ``speed``,
    each cell's energy is that of its section state at that forward speed (None for a free
    section: a non-conservative model's)."""
    start = model.instances(section)[0]
    coords = start.coordinates
    if any(a.kind == "energy" for a in axes) and (speed is not None or start.free):
        raise ValueError("axis energy: " + ("the setting is the speed" if speed is not None else
                                            "the model is non-conservative: its section state is free"))
    on_axis = {a.name for a in axes if a.kind == "coordinate"}
    missing = [c for c in coords if c not in on_axis and c not in state]
    extra = sorted(set(state) - set(coords))
    if missing or extra:
        raise ValueError(f"state: section {section} of {model.name} has the coordinates {', '.join(coords)}; "
                         + (f"give {', '.join(missing)} (a value or an axis)" if missing else
                            f"not {', '.join(extra)}"))
    both = sorted(on_axis & set(state))
    if both:
        raise ValueError(f"state: {', '.join(both)} is an axis already")
    # before any work (the engine refuses a chunk, the accurate maps a cell): no grid has a body on
    # or below the ground
    if "z" in state:
        try:
            check_heights(section, state["z"])
        except ValueError as err:
            raise ValueError(f"state: {err}") from None
    for a in axes:
        if a.kind == "coordinate" and a.name == "z":
            check_heights(section, a.values)
    out = []
    for idx in np.ndindex(*(a.values.size for a in axes)):
        vals = {a.name: float(a.values[i]) for a, i in zip(axes, idx)}
        changes = {a.name: vals[a.name] for a in axes if a.kind == "parameter"}
        if "beta" in vals:
            changes.update({n: math.radians(vals["beta"]) for n in model.landing_angles})
        s = [vals[c] if c in on_axis else float(state[c]) for c in coords]
        if speed is not None:
            try:
                e: float | None = energy_at_speed(model, _params(params, changes), start, s, float(speed))
            except ValueError:   # the cell's parameters are invalid: unreachable, as with an energy
                e = math.nan
        else:
            e = vals.get("energy", None if energy is None else float(energy))
        out.append((changes, e, s))
    return out


def _params(params: Params, changes: dict) -> Params:
    return params.replace(**changes) if changes else params


def _steps_chunk(model, params, section, cells, cap, stride):
    from rslip.sections import steps_to_fall as one
    steps = np.zeros(len(cells), dtype=np.int16)
    reason = np.zeros(len(cells), dtype=np.int8)
    maps = 0
    for i, (changes, e, s) in enumerate(cells):
        try:
            r = one(model, _params(params, changes), section, s, e, cap=cap, stride=stride)
        except ValueError:
            reason[i] = UNREACHABLE
            continue
        steps[i] = r.steps
        reason[i] = int(Status.OK if r.reason is None else r.reason)
        maps += r.steps + (r.reason is not None)
    return {"steps": steps, "status": reason, "maps": np.array([maps])}


def _engine_cells(params, cells):
    """(index, Params, energy, s) of the cells whose parameters are valid (the others are unreachable)."""
    ok = []
    for i, (changes, e, s) in enumerate(cells):
        try:
            ok.append((i, _params(params, changes), e, s))
        except ValueError:
            continue
    return ok


def _steps_chunk_engine(model, params, section, cells, cap, stride):
    """The chunk of :func:`_steps_chunk` on the batched engine (one thread: the sweep's pool runs chunks
    on every core); a cell unreachable at any step reports 0 steps, as the accurate stride's."""
    steps = np.zeros(len(cells), dtype=np.int16)
    reason = np.full(len(cells), UNREACHABLE, dtype=np.int8)
    ok = _engine_cells(params, cells)
    maps = 0
    if ok:
        idx = np.array([c[0] for c in ok])
        r = LeggedEngine(model, threads=1).steps_to_fall([c[1] for c in ok], section, np.array([c[3] for c in ok]),
                                                         np.array([c[2] for c in ok]), cap=cap, stride=stride)
        reason[idx] = r.status
        steps[idx] = np.where(r.status == UNREACHABLE, 0, r.steps)
        maps = int(r.maps.sum())
    return {"steps": steps, "status": reason, "maps": np.array([maps])}


def _return_chunk_engine(model, params, section, cells, stride):
    """The chunk of :func:`_return_chunk` on the batched engine."""
    n = len(model.instances(section)[0].coordinates)
    nxt = np.full((len(cells), n), np.nan)
    period = np.full(len(cells), np.nan)
    reason = np.full(len(cells), UNREACHABLE, dtype=np.int8)
    ok = _engine_cells(params, cells)
    if ok:
        idx = np.array([c[0] for c in ok])
        r = LeggedEngine(model, threads=1).section_maps([c[1] for c in ok], section, np.array([c[3] for c in ok]),
                                                        np.array([c[2] for c in ok]), stride=stride)
        reason[idx] = r.first_status
        good = r.first_status == int(Status.OK)
        nxt[idx[good]] = r.s_next[good]
        period[idx[good]] = r.period[good]
    return {"next": nxt, "period": period, "status": reason}


def _return_chunk(model, params, section, cells, stride):
    n = len(model.instances(section)[0].coordinates)
    nxt = np.full((len(cells), n), np.nan)
    period = np.full(len(cells), np.nan)
    reason = np.zeros(len(cells), dtype=np.int8)
    for i, (changes, e, s) in enumerate(cells):
        try:
            st = section_map(model, _params(params, changes), section, s, e, stride=stride)
        except ValueError:
            reason[i] = UNREACHABLE
            continue
        reason[i] = int(st.status)
        if st.ok and st.s_next is not None:
            nxt[i] = st.s_next
            period[i] = st.period
    return {"next": nxt, "period": period, "status": reason}


def _reason_attrs() -> dict:
    return {"long_name": "why the run ended ('ok': the cap was reached, or the map succeeded; 'unreachable': the "
                         "energy is below the potential energy of the cell's section state)",
            "flag_values": np.array([UNREACHABLE] + [int(s) for s in Status], dtype=np.int8),
            "flag_meanings": " ".join(["unreachable", *Status.reasons()])}


def _attrs(model: LeggedModel, params: Params, section: str, energy: float | None, state: dict, title: str,
           speed: float | None = None) -> dict:
    a = {"model": model.name, "section": section, "energy": math.nan if energy is None else float(energy),
         "speed": math.nan if speed is None else float(speed), "rslip_version": __version__,
         "title": title, "beta_deg": math.degrees(float(getattr(params, model.landing_angles[0])))
         if model.landing_angles else math.nan}
    for name in model.param_names:
        spec = next(s for s in model.params if s.name == name)
        a[f"param_{name}"] = float(getattr(params, name))
        a[f"param_{name}_unit"] = spec.unit
    for name, v in state.items():
        a[f"state_{name}"] = float(v)
    return a


def _coords(axes: list[Axis]) -> dict:
    long = {"coordinate": "section coordinate", "beta": "angle of attack (every leg's)", "energy": "system energy E",
            "parameter": "parameter"}
    return {a.name: (a.name, a.values, {"units": a.unit, "long_name": f"{long[a.kind]} {a.name}"}) for a in axes}


def _run(model, params, section, energy, axes, state, fn, extra, *, workers, scheduler, progress, desc,
         store=None, resume=False, chunk=CHUNK, threads=False, speed=None):
    ax = axes_of(model, params, section, axes)
    if not ax:
        raise ValueError("axes: give at least one axis")
    cells = _cells(model, params, section, energy, ax, dict(state), speed)
    chunks = [sweep.Chunk(i, fn, (model, params, section, cells[c:c + chunk], *extra))
              for i, c in enumerate(range(0, len(cells), chunk))]
    res = sweep.run(chunks, store=store, resume=resume, workers=workers, scheduler=scheduler, progress=progress,
                    desc=desc, threads=threads)
    return ax, res


def return_map(model: LeggedModel, params: Params, section: str, energy: float | None, *, axes: dict,
               state: dict | None = None, speed: float | None = None, stride: bool = False,
               workers: int | None = None, scheduler=None, progress: bool = True,
               accurate: bool = False) -> xr.Dataset:
    """The section map P(s) on a grid: per cell, every next section coordinate.

    Args:
        model, params, section, energy, speed, stride: as :func:`rslip.sections.section_map`
            (with ``speed``, each cell's energy is that of its section state at that speed).
        axes: name → values (module docstring), e.g. ``{"z": np.linspace(0.96, 0.99, 31)}``.
        state: the section coordinates not on an axis (name → value).
        workers, scheduler, progress: as :func:`rslip.sweep.run`.
        accurate: run every cell on the accurate stride, not the batched engine (module docstring).

    Returns:
        Dataset with dims the axes' names in order: ``<c>_next`` for each section coordinate c
        (NaN where the map failed), ``period`` (section to section, the time unit) and ``reason``.
    """
    state = dict(state or {})
    coords = model.instances(section)[0].coordinates
    engine = uses_engine(model, accurate)
    ax, res = _run(model, params, section, energy, axes, state, _return_chunk_engine if engine else _return_chunk,
                   (bool(stride),), workers=workers, scheduler=scheduler, progress=progress,
                   desc=f"{model.name} return map", chunk=ENGINE_CHUNK if engine else CHUNK, threads=engine,
                   speed=speed)
    shape = tuple(a.values.size for a in ax)
    dims = tuple(a.name for a in ax)
    nxt = np.concatenate([r["next"] for r in res]).reshape(*shape, len(coords))
    data = {f"{c}_next": (dims, nxt[..., j], {"units": model.state_units[model.state_names.index(c)],
                                              "long_name": f"{c} at the next section crossing"})
            for j, c in enumerate(coords)}
    data["period"] = (dims, np.concatenate([r["period"] for r in res]).reshape(shape),
                      {"units": "time", "long_name": "time from section to section"})
    data["reason"] = (dims, np.concatenate([r["status"] for r in res]).reshape(shape), _reason_attrs())
    return xr.Dataset(data, coords=_coords(ax),
                      attrs={**_attrs(model, params, section, energy, state, f"return map of the {model.label} "
                                      f"model on its {section} section", speed), "map": "stride" if stride else "step",
                             "engine": "batched" if engine else "accurate"})


def return_map_crossings(ds: xr.Dataset) -> list[dict]:
    """Where a one-axis return map along a section coordinate c crosses c_next = c: the fixed
    point of that slice (on a slice through a gait, the gait), with the slope dc_next/dc there.
    Each: ``{axis: value, "slope": ...}`` (by linear interpolation on the grid; the gait's
    stability is every eigenvalue of the map, ``rslip fixed-points``, not this slope unless the
    section has one coordinate); [] unless the dataset has one axis and it is a section coordinate."""
    dims = list(ds.reason.dims)
    if len(dims) != 1 or f"{dims[0]}_next" not in ds:
        return []
    c = dims[0]
    return [{c: x.seed, "slope": x.slope}
            for x in crossings(ds[c].values, ds[f"{c}_next"].values)]


def steps_to_fall(model: LeggedModel, params: Params, section: str, energy: float | None, *, axes: dict,
                  state: dict | None = None, cap: int = STEP_CAP, speed: float | None = None, stride: bool = False,
                  workers: int | None = None, scheduler=None, progress: bool = True, out=None, resume: bool = False,
                  chunk: int | None = None, accurate: bool = False) -> xr.Dataset:
    """Steps-to-fall from every cell of a grid of section states and settings.

    Each cell applies the section map from its section state until it fails (a fall: the body
    on the ground or a failed leg event) or ``cap`` maps succeed (:func:`rslip.sections.steps_to_fall`).

    Args:
        model, params, section, energy, speed, stride: as :func:`return_map`.
        axes: name → values (module docstring), e.g. ``{"z": ..., "beta": ...}`` (VLO height × angle of attack).
        state: the section coordinates not on an axis.
        cap: the most maps counted per cell.
        workers, scheduler, progress: as :func:`rslip.sweep.run`; ``out``/``resume``: part files
            beside ``out`` (:class:`rslip.sweep.PartStore`), reused with ``resume``.
        chunk: cells per work unit (default :data:`ENGINE_CHUNK` on the engine, :data:`CHUNK` on the
            accurate stride).
        accurate: run every cell on the accurate stride, not the batched engine (module docstring).

    Returns:
        Dataset with dims the axes' names in order: ``steps`` (maps before the fall, ≤ cap) and
        ``reason``; attributes as :func:`return_map`'s, with ``cap`` and ``maps_simulated``.
    """
    if int(cap) != cap or cap < 1:
        raise ValueError(f"cap must be a positive whole number, got {cap!r}")
    state = dict(state or {})
    engine = uses_engine(model, accurate)
    chunk = int(chunk) if chunk is not None else ENGINE_CHUNK if engine else CHUNK
    store = None
    if out is not None:
        from pathlib import Path
        key = sweep.sweep_key({"kind": "section_steps_to_fall", "model": model.name, "params": params.values,
                               "section": section, "energy": energy, **({"speed": speed} if speed is not None else {}),
                               "axes": {k: np.asarray(v, dtype=float).tolist() for k, v in axes.items()},
                               "state": state, "cap": int(cap), "stride": bool(stride), "chunk": chunk,
                               "engine": engine, "version": __version__})
        store = sweep.PartStore(Path(out), key)
    ax, res = _run(model, params, section, energy, axes, state, _steps_chunk_engine if engine else _steps_chunk,
                   (int(cap), bool(stride)), workers=workers, scheduler=scheduler, progress=progress,
                   desc=f"{model.name} steps-to-fall", store=store, resume=resume, chunk=chunk, threads=engine,
                   speed=speed)
    shape = tuple(a.values.size for a in ax)
    dims = tuple(a.name for a in ax)
    ds = xr.Dataset(
        {"steps": (dims, np.concatenate([r["steps"] for r in res]).reshape(shape),
                   {"long_name": "steps-to-fall", "units": "section maps", "cap": int(cap)}),
         "reason": (dims, np.concatenate([r["status"] for r in res]).reshape(shape), _reason_attrs())},
        coords=_coords(ax),
        attrs={**_attrs(model, params, section, energy, state, f"steps-to-fall of the {model.label} model from "
                        f"its {section} section", speed), "cap": int(cap), "map": "stride" if stride else "step",
               "maps_simulated": int(sum(int(r["maps"][0]) for r in res)),
               "engine": "batched" if engine else "accurate"})
    if store is not None:
        ds.attrs["parts"] = str(store.dir)
    return ds


def with_beta(model: LeggedModel, params: Params, beta_deg: float) -> Params:
    """``params`` with every angle of attack at ``beta_deg`` degrees."""
    return landing_angle_params(model, params, math.radians(beta_deg))
