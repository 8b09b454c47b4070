"""Steps-to-fall over an (α, β) grid and return maps α_{i+1} = f(α_i; β) (sections 5–6).

A non-conservative model changes the speed every stride: its return map also reports the next
touchdown speed v_{i+1} (variable ``v_next``), and its steps-to-fall runs start from the given v
and carry each stride's landing speed to the next (a conservative model keeps v: the paper's map).

Both run on the batched engine (:mod:`rslip.engine`), chunk by chunk on every core or a Dask
cluster (:mod:`rslip.sweep`), and return labelled arrays (xarray) holding the grid, the
parameters, units, the rslip version and the failure reason per cell; ``save`` writes NetCDF.
Angles: radians in the arguments, degrees in the datasets' coordinates.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from rslip import __version__, sweep
from rslip.crossings import Crossing, crossings
from rslip.engine import BatchEngine
from rslip.params import Setting
from rslip.results import jsonable
from rslip.status import Status

CHUNK = 2048  # cells per chunk


def grid_deg(step: float, lo: float = 0.0, hi: float = 90.0) -> np.ndarray:
    """lo, lo+step, …, hi (degrees), validated."""
    if not (math.isfinite(step) and 0 < step <= hi - lo):
        raise ValueError(f"step must lie in (0, {hi - lo:g}] degrees, got {step!r}")
    n = int(round((hi - lo) / step))
    if n > 1800:
        raise ValueError(f"step {step:g}° gives {n + 1} points per axis; the finest grid is 0.05°")
    if abs(n * step - (hi - lo)) > 1e-9:
        raise ValueError(f"step {step:g}° does not divide [{lo:g}°, {hi:g}°]")
    return lo + step * np.arange(n + 1)


def _attrs(s: Setting) -> dict:
    """NetCDF attributes of a panel: the model, speed, units, every parameter and group with its unit."""
    u = s.units()
    a = {"model": s.model.name, "v": s.v, "v_unit": u["speed"], "rslip_version": __version__,
         "units": "SI" if s.si else (f"dimensionless (m = g = 1, lengths in {u['length']}, time in {u['time']})"
                                    if s.dimensionless else u["note"])}
    for name, d in s.params.describe(si=s.si).items():
        a[f"param_{name}"] = float(d["value"])
        a[f"param_{name}_unit"] = d["unit"]
    if s.model.figure_stiffness is not None:
        a["figure_k"] = float(s.params.figure_k)
        a["figure_k_name"] = s.model.figure_stiffness
    return a


def _reason_attrs() -> dict:
    return {"long_name": "why the run ended ('ok': the stride cap was reached)",
            "flag_values": np.array([int(s) for s in Status], dtype=np.int8),
            "flag_meanings": " ".join(Status.reasons())}


def _steps_chunk(model, params, v, alpha, beta, cap):
    r = BatchEngine(model, params).steps_to_fall(v, alpha, beta, cap=cap)
    out = {"steps": r.steps.astype(np.int16), "status": r.status.astype(np.int8),
           "stances": np.array([r.stances])}
    if not model.conservative:
        out["v_last"] = r.v_last
    return out


def steps_to_fall(setting: Setting, **kw) -> xr.Dataset:
    """Steps-to-fall of every (α, β) cell (dims beta × alpha); see :func:`steps_to_fall_many`. A non-conservative
    model's dataset also holds ``v_last``, the last touchdown speed each run reached (the speed's unit)."""
    return steps_to_fall_many([setting], **kw)[0]


def steps_to_fall_many(settings: list[Setting], *, alpha_deg, beta_deg, cap: int = 24, out: Path | None = None,
                       resume: bool = False, workers: int | None = None, scheduler=None, progress: bool = True,
                       chunk: int = CHUNK) -> list[xr.Dataset]:
    """Steps-to-fall grids for several settings in one sweep (one pool of workers).

    Cells are cut into chunks of ``chunk`` cells; with ``out``, part files are written beside
    it as chunks finish, and ``resume`` reuses them. Returns one dataset per setting (dims
    beta × alpha, degrees); save one with :func:`save`.
    """
    if int(cap) != cap or cap < 1:
        raise ValueError(f"cap must be a positive integer, got {cap!r}")
    a, b = np.asarray(alpha_deg, dtype=float), np.asarray(beta_deg, dtype=float)
    A, B = np.meshgrid(np.radians(a), np.radians(b))
    fa, fb = A.ravel(), B.ravel()
    chunks: list[sweep.Chunk] = []
    owner: list[int] = []
    for k, s in enumerate(settings):
        for start in range(0, fa.size, chunk):
            chunks.append(sweep.Chunk(len(chunks), _steps_chunk, (s.model, s.params, s.v, fa[start:start + chunk],
                                                                   fb[start:start + chunk], int(cap))))
            owner.append(k)
    store = None
    if out is not None:
        key = sweep.sweep_key({"kind": "steps_to_fall", "settings": [(*s.model.key, s.params.values, s.v)
                                                                      for s in settings],
                               "alpha": a.tolist(), "beta": b.tolist(), "cap": cap, "chunk": chunk,
                               "version": __version__})
        store = sweep.PartStore(Path(out), key)
    desc = f"{settings[0].model.name} steps-to-fall v={settings[0].v:g}" if len(settings) == 1 else "steps-to-fall"
    res = sweep.run(chunks, store=store, resume=resume, workers=workers, scheduler=scheduler, progress=progress,
                    desc=desc, threads=True)
    out_ds = []
    for k, s in enumerate(settings):
        mine = [r for r, o in zip(res, owner) if o == k]
        steps = np.concatenate([r["steps"] for r in mine]).reshape(B.shape)
        status = np.concatenate([r["status"] for r in mine]).reshape(B.shape)
        stances = int(sum(int(r["stances"][0]) for r in mine))
        data = {"steps": (("beta", "alpha"), steps, {"long_name": "steps-to-fall", "units": "strides",
                                                     "cap": int(cap)})}
        if not s.model.conservative:
            data["v_last"] = (("beta", "alpha"), np.concatenate([r["v_last"] for r in mine]).reshape(B.shape),
                              {"units": s.units()["speed"], "long_name": "last touchdown speed reached"})
        ds = xr.Dataset(
            {**data, "reason": (("beta", "alpha"), status, _reason_attrs())},
            coords={"alpha": ("alpha", a, {"units": "degree", "long_name": "touchdown angle α"}),
                    "beta": ("beta", b, {"units": "degree", "long_name": "landing angle β"})},
            attrs={**_attrs(s), "cap": int(cap), "strides_simulated": stances,
                   "title": f"steps-to-fall of the {s.model.label} model"})
        if store is not None:
            ds.attrs["parts"] = str(store.dir)
        out_ds.append(ds)
    return out_ds


def save(ds: xr.Dataset, path: Path) -> None:
    """Write NetCDF-4 (netCDF4) atomically and remove the sweep's part files."""
    path = Path(path)
    parts = ds.attrs.pop("parts", None)
    tmp = path.with_name(path.name + ".tmp")
    ds.to_netcdf(tmp, engine="netcdf4")
    tmp.replace(path)
    if parts:
        sweep.PartStore(Path(parts[: -len(".parts")]), "").remove()


def _return_chunk(model, params, v, alpha, beta):
    r = BatchEngine(model, params).strides(v, alpha, beta)
    out = {"alpha_next": r.alpha_next, "status": r.status.astype(np.int8), "stances": np.array([r.stances])}
    if not model.conservative:
        out["v_next"] = r.v_next
    return out


@dataclass(frozen=True)
class Candidate(Crossing):
    """A crossing of one β's return-map curve with the identity line (a :class:`~rslip.crossings.Crossing` on the
    α grid, degrees), at landing angle ``beta_deg``."""

    beta_deg: float = math.nan

    @property
    def alpha_deg(self) -> float:
        """α* by linear interpolation of the residual, degrees."""
        return self.seed


def return_map(setting: Setting, *, beta_deg, alpha_deg, workers: int | None = None,
               scheduler=None, progress: bool = True) -> xr.Dataset:
    """α_{i+1} for every α of ``alpha_deg`` and β of ``beta_deg`` (dims beta × alpha, degrees), and
    for a non-conservative model the next touchdown speed v_{i+1} (``v_next``, the speed's unit)."""
    a, b = np.asarray(alpha_deg, dtype=float), np.atleast_1d(np.asarray(beta_deg, dtype=float))
    A, B = np.meshgrid(np.radians(a), np.radians(b))
    fa, fb = A.ravel(), B.ravel()
    st = setting
    chunks = [sweep.Chunk(i, _return_chunk, (st.model, st.params, st.v, fa[s:s + CHUNK], fb[s:s + CHUNK]))
              for i, s in enumerate(range(0, fa.size, CHUNK))]
    res = sweep.run(chunks, workers=workers, scheduler=scheduler, progress=progress,
                    desc=f"{st.model.name} return map",
                    threads=True)
    nxt = np.degrees(np.concatenate([r["alpha_next"] for r in res])).reshape(B.shape)
    status = np.concatenate([r["status"] for r in res]).reshape(B.shape)
    data = {"alpha_next": (("beta", "alpha"), nxt, {"units": "degree", "long_name": "next touchdown angle α_{i+1}"})}
    if not st.model.conservative:
        v_next = np.concatenate([r["v_next"] for r in res]).reshape(B.shape)
        data["v_next"] = (("beta", "alpha"), v_next, {"units": st.units()["speed"],
                                                      "long_name": "next touchdown speed v_{i+1}"})
    return xr.Dataset(
        {**data, "reason": (("beta", "alpha"), status, _reason_attrs())},
        coords={"alpha": ("alpha", a, {"units": "degree", "long_name": "touchdown angle α_i"}),
                "beta": ("beta", b, {"units": "degree", "long_name": "landing angle β"})},
        attrs={**_attrs(st), "strides_simulated": int(sum(int(r["stances"][0]) for r in res)),
               "title": f"return map of the {st.model.label} model"})


@dataclass(frozen=True)
class Grid:
    """A labelled result over the (β, α) grid: an xarray Dataset (dims beta × alpha, degrees)
    with the model, speed, parameters, units and the rslip version in its attributes.

    Attributes:
        dataset: the Dataset (also :meth:`to_xarray`); save it as NetCDF with :meth:`save`.
    """

    dataset: xr.Dataset

    def to_xarray(self) -> xr.Dataset:
        """The labelled arrays (coordinates ``alpha``, ``beta`` in degrees)."""
        return self.dataset

    @property
    def alpha_deg(self) -> np.ndarray:
        """Touchdown angles of the grid, degrees, shape (n_alpha,)."""
        return self.dataset.alpha.values

    @property
    def beta_deg(self) -> np.ndarray:
        """Landing angles of the grid, degrees, shape (n_beta,)."""
        return self.dataset.beta.values

    @property
    def status(self) -> np.ndarray:
        """Why each cell's run ended: :class:`rslip.status.Status` codes, shape (n_beta, n_alpha)."""
        return self.dataset.reason.values

    def reasons(self) -> list[list[str]]:
        """:attr:`status` as reason strings (``"ok"``, ``"apex_too_low"``, …), rows by β."""
        names = Status.reasons()
        return [[names[int(c)] for c in row] for row in self.status]

    def save(self, path) -> None:
        """Write NetCDF-4 atomically (:func:`save`)."""
        save(self.dataset, Path(path))

    def _common(self) -> dict:
        a = self.dataset.attrs
        return {"model": a["model"], "v": a["v"], "v_unit": a["v_unit"], "units": a["units"],
                "params": {k[len("param_"):]: v for k, v in a.items()
                           if k.startswith("param_") and not k.endswith("_unit")},
                "alpha_deg": self.alpha_deg, "beta_deg": self.beta_deg}


@dataclass(frozen=True)
class StepsToFallGrid(Grid):
    """Steps-to-fall of every (α, β) cell (section 5, figure 5).

    ``steps`` counts the successful strides, at most ``cap``; ``status`` says why each cell's run
    ended (``Status.OK``: the cap was reached).
    """

    @property
    def steps(self) -> np.ndarray:
        """Successful strides per cell, shape (n_beta, n_alpha)."""
        return self.dataset.steps.values

    @property
    def cap(self) -> int:
        """The most strides counted per cell."""
        return int(self.dataset.attrs["cap"])

    def to_dict(self) -> dict:
        """JSON-ready: ``alpha_deg``, ``beta_deg``, ``steps`` and ``reason`` (rows by β), ``cap``,
        the model, speed and parameter values; for a non-conservative model also ``v_last`` (rows by β)."""
        last = {"v_last": self.dataset.v_last.values} if "v_last" in self.dataset else {}
        return jsonable({**self._common(), "cap": self.cap, "steps": self.steps, **last, "reason": self.reasons()})


@dataclass(frozen=True)
class ReturnMap(Grid):
    """The return map α_{i+1} = f(α_i; β) on a grid (section 6, figure 6), with its crossings of
    the identity line; for a non-conservative model also the next speed v_{i+1}."""

    @property
    def alpha_next_deg(self) -> np.ndarray:
        """Next touchdown angle per cell, degrees (NaN where the stride failed), (n_beta, n_alpha)."""
        return self.dataset.alpha_next.values

    @property
    def v_next(self) -> np.ndarray | None:
        """Next touchdown speed per cell (the speed's unit, NaN where the stride failed), shape
        (n_beta, n_alpha), for a non-conservative model; None for a conservative one (v' = v)."""
        return self.dataset.v_next.values if "v_next" in self.dataset else None

    def candidates(self) -> list[Candidate]:
        """Crossings with α_{i+1} = α_i per β, with the curve's slope there (fixed-point seeds)."""
        return candidates(self.dataset)

    def to_dict(self) -> dict:
        """JSON-ready: ``alpha_deg``, ``beta_deg``, ``alpha_next_deg`` (and ``v_next`` for a
        non-conservative model) and ``reason`` (rows by β; a failed stride's α_{i+1} is None) and
        ``crossings`` (``beta_deg``, ``alpha_deg``, slope, stable). A non-conservative model's
        crossings are α' = α at the given speed only, no gaits (v' ≠ v): they carry no ``stable``
        (its gaits and their stability are those of :func:`rslip.fixed_points`)."""
        speed = {} if self.v_next is None else {"v_next": self.v_next}
        cons = self.v_next is None
        return jsonable({**self._common(), "alpha_next_deg": self.alpha_next_deg, **speed, "reason": self.reasons(),
                         "crossings": [{"beta_deg": c.beta_deg, "alpha_deg": c.alpha_deg, "slope": c.slope,
                                        **({"stable": c.stable} if cons else {})} for c in self.candidates()]})


def candidates(ds: xr.Dataset) -> list[Candidate]:
    """Crossings of each β's curve with α_{i+1} = α_i, with the curve's slope there."""
    a = ds.alpha.values
    return [Candidate(**vars(c), beta_deg=float(beta))
            for j, beta in enumerate(ds.beta.values) for c in crossings(a, ds.alpha_next.values[j])]
