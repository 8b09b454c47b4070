"""Model parameters: one frozen, validated type for every model, built from its declaration.

:class:`Params` holds a model (:class:`rslip.model.Model`) and the values of its parameter
vector p in the generated order. Everything model-specific — bounds, relations, dimensionless
defaults, derived groups and which parameter each settable group determines, the mass, gravity
and length scales, the robot mapping — comes from the generated metadata, so a new model file
gets a parameter type without a line of code here (docs/models.md).

Units: values are in any consistent unit system. The dimensionless analysis (section 4.3) is
the declared defaults: m = g = 1 and a length scale of 1 (R-SLIP: l0 = 2r = 1; SLIP: l0 = 1);
speeds are then in sqrt(g l0) and times in sqrt(l0/g) (:meth:`Setting.units`). Robot
parameters are SI.
"""
from __future__ import annotations

import functools
import math
import re
from dataclasses import dataclass

import numpy as np

from rslip.model import Model

_SI = {"mass": "kg", "length": "m", "time": "s"}


def si_unit(unit: str) -> str:
    """A declared unit in SI: ``"mass length^2/time^2/rad"`` → ``"kg m^2/s^2/rad"``."""
    return re.sub(r"\b(mass|length|time)\b", lambda m: _SI[m.group(1)], unit)


def finite(name: str, value) -> float:
    """``value`` as a finite float; ValueError naming ``name`` otherwise."""
    try:
        v = float(value)
        ok = math.isfinite(v)
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise ValueError(f"{name} must be a finite number, got {value!r}")
    return v


def check_angle(name: str, value: float, *, degrees: bool = False) -> float:
    """Validate a touchdown or landing angle in [0, π/2] (or [0°, 90°] with ``degrees``)."""
    v = finite(name, value)
    hi = 90.0 if degrees else math.pi / 2
    unit = "°" if degrees else " rad"
    if v < 0 or v > hi + 1e-12:
        hint = "" if degrees else " (angles are radians here: math.radians(degrees))"
        raise ValueError(f"{name} must lie in [0, {hi:g}]{unit}, got {value!r}{hint}")
    return v


def positive(name: str, value) -> float:
    """``value`` as a positive finite float; ValueError naming ``name`` otherwise."""
    v = finite(name, value)
    if v <= 0:
        raise ValueError(f"{name} must be a positive finite number, got {value!r}")
    return v


def _number(model: Model, name: str, value) -> float:
    return finite(f"model {model.name}: {name}", value)


def _vec(fn, *args) -> np.ndarray:
    return np.asarray(fn(*args), dtype=float).ravel()


def _check_bound(model: Model, spec, v: float) -> None:
    if (spec.bound == "positive" and v <= 0) or (spec.bound == "nonnegative" and v < 0):
        what = f" ({spec.description})" if spec.description else ""
        raise ValueError(f"model {model.name}: parameter {spec.name}{what} must be {spec.bound}, got {v:.10g}")


class MissingParameters(ValueError):
    """Parameters without a default, not given: ``missing`` names them (declared order), ``values``
    holds every parameter's value otherwise (parameter name → value, None where missing)."""

    def __init__(self, message: str, model: Model, values: dict, missing: tuple[str, ...]):
        super().__init__(message)
        self.model, self.values, self.missing = model, values, missing


def _apply(model: Model, base: dict, given: dict) -> dict:
    """``base`` (parameter name → value or None) changed by ``given`` (parameters and settable
    groups): parameters first, checked against their bounds and the relations, then settable
    groups in declared order. Returns every parameter's value (None where still unknown is a
    :class:`MissingParameters` error naming it)."""
    settable = model.settable
    unknown = sorted(set(given) - set(model.param_names) - set(settable))
    if unknown:
        names = ", ".join(list(model.param_names) + list(settable))
        raise ValueError(f"model {model.name} has no parameter or settable group {', '.join(unknown)}; "
                         f"it has: {names}")
    sets: dict[str, str] = {}
    for g, p in settable.items():
        if g in given:
            if p in given:
                raise ValueError(f"model {model.name}: {g} sets {p}; give one of them")
            if p in sets:
                raise ValueError(f"model {model.name}: {sets[p]} and {g} both set {p}; give one of them")
            sets[p] = g
    vals = dict(base)
    for spec in model.params:
        if spec.name in given:
            vals[spec.name] = _number(model, f"parameter {spec.name}", given[spec.name])
            _check_bound(model, spec, vals[spec.name])
    _check_relations(model, [math.nan if sets.get(n) or vals[n] is None else float(vals[n])
                             for n in model.param_names])
    for g in settable:  # declared order
        if g in given:
            vals[settable[g]] = Params._solve(model, g, given[g], vals)
    missing = [n for n, v in vals.items() if v is None]
    if missing:
        hint: dict[str, list[str]] = {}
        for g, p in settable.items():
            hint.setdefault(p, []).append(g)
        parts = [n + (f" (or {', '.join(hint[n])})" if n in hint else "") for n in missing]
        raise MissingParameters(f"model {model.name}: parameter {', '.join(parts)} has no default; give it",
                                model, vals, tuple(missing))
    return vals


def _check_relations(model: Model, vals) -> None:
    """ValueError naming the first declared relation that ``vals`` break (NaN entries: unknown,
    and a relation that depends on them is not judged)."""
    if not model.relations:
        return
    with np.errstate(all="ignore"):
        c = _vec(model.fn.relations, [float(v) for v in vals])
    for desc, ci in zip(model.relations, c):
        if math.isfinite(ci) and not ci > 0:
            now = ", ".join(f"{n} = {v:.10g}" for n, v in zip(model.param_names, vals) if math.isfinite(v))
            raise ValueError(f"model {model.name}: the parameters must satisfy {desc}; got {now}")


@dataclass(frozen=True)
class Params:
    """The parameters of one model, validated at construction.

    Build with :meth:`of` (every parameter by name), :meth:`dimensionless` (declared defaults,
    settable groups such as the figure stiffness) or :meth:`from_robot`; change with
    :meth:`replace`. Parameters and derived groups read as attributes (``p.k_t``, ``p.phi0``).

    Attributes:
        model: the model.
        values: the parameter vector p in generated order, shape (np,).
    """

    model: Model
    values: tuple[float, ...]

    def __repr__(self):
        return f"Params({self.model.name}: " + ", ".join(f"{n}={v:.10g}" for n, v in self.as_dict().items()) + ")"

    def __post_init__(self):
        m = self.model
        if len(self.values) != len(m.params):
            raise ValueError(f"model {m.name}: {len(m.params)} parameters ({', '.join(m.param_names)}), "
                             f"got {len(self.values)} values")
        vals = tuple(_number(m, f"parameter {s.name}", v) for s, v in zip(m.params, self.values))
        object.__setattr__(self, "values", vals)
        for s, v in zip(m.params, vals):
            _check_bound(m, s, v)
        _check_relations(m, vals)

    # --- construction ---------------------------------------------------------------------

    @classmethod
    def of(cls, model: Model, **values) -> Params:
        """Every parameter of ``model`` by name, in its declared units."""
        unknown = sorted(set(values) - set(model.param_names))
        if unknown:
            raise ValueError(f"model {model.name} has no parameter {', '.join(unknown)}; "
                             f"its parameters: {', '.join(model.param_names)}")
        missing = [n for n in model.param_names if n not in values]
        if missing:
            raise ValueError(f"model {model.name}: give parameter {', '.join(missing)}")
        return cls(model, tuple(values[n] for n in model.param_names))

    @classmethod
    def dimensionless(cls, model: Model, *, figure_k: float | None = None, **given) -> Params:
        """The declared dimensionless defaults, changed by ``given`` and the figure stiffness ``figure_k``.

        ``given`` holds parameters and settable groups by name (R-SLIP: ``l_over_r``,
        ``kt_tilde``, ``k10_tilde``; SLIP: ``k_tilde``). Parameters are applied first, then
        settable groups in their declared order (the figure stiffness among them). A parameter
        without a default must be given, directly or by a group.
        """
        given = {n: v for n, v in given.items() if v is not None}
        if figure_k is not None:
            if model.figure_stiffness is None:
                raise ValueError(f"model {model.name} declares no figure stiffness; give its parameters "
                                 f"({', '.join(model.param_names)}) instead")
            if model.figure_stiffness in given:
                raise ValueError(f"model {model.name}: the figure stiffness is {model.figure_stiffness}; give it once")
            given[model.figure_stiffness] = figure_k
        base = {s.name: s.default for s in model.params}
        return cls.of(model, **_apply(model, base, given))

    @staticmethod
    def _solve(model: Model, group: str, value, vals: dict) -> float:
        v = _number(model, group, value)
        p = [math.nan if vals[n] is None else float(vals[n]) for n in model.param_names]
        with np.errstate(all="ignore"):
            out = float(_vec(model.fn[f"solve_{group}"], v, p)[0])
        if not math.isfinite(out):
            _check_relations(model, p)  # a relation the other values break names itself
            now = ", ".join(f"{n} = {x:.10g}" for n, x in vals.items() if x is not None and n != model.settable[group])
            raise ValueError(f"model {model.name}: {group} = {v:g} does not determine {model.settable[group]} "
                             f"with {now}")
        target = model.params[model.param_names.index(model.settable[group])]
        if (target.bound == "positive" and out <= 0) or (target.bound == "nonnegative" and out < 0):
            raise ValueError(f"model {model.name}: {group} = {v:g} gives {target.name} = {out:g}, but {target.name} "
                             f"must be {target.bound}")
        return out

    @classmethod
    def from_robot(cls, model: Model, robot) -> Params:
        """The model's parameters of a physical robot (SI), by the declared robot mapping."""
        if not model.has_robot:
            raise ValueError(f"model {model.name} declares no robot mapping; robots run on models with one")
        try:
            r = [float(getattr(robot, name)) for name, _, _ in model.robot_fields]
        except AttributeError as e:
            raise ValueError(f"model {model.name}: the robot has no quantity {e.name!r}") from None
        return cls(model, tuple(_vec(model.fn.from_robot, r)))

    def replace(self, **changes) -> Params:
        """A copy with parameters or settable groups changed, the others kept as they are.

        The same rules as :meth:`dimensionless`: parameters first, then settable groups in their
        declared order; a group and the parameter it sets, or two groups setting one parameter,
        are refused.
        """
        return Params.of(self.model, **_apply(self.model, self.as_dict(), changes))

    # --- reading ------------------------------------------------------------------------------

    def vector(self, names=None) -> np.ndarray:
        """The parameter vector p in generated order, shape (np,). ``names``, when given, must be
        the model's parameter names (a check for callers that hold a model of their own)."""
        if names is not None and tuple(names) != self.model.param_names:
            raise ValueError(f"parameters of model {self.model.name} ({', '.join(self.model.param_names)}) "
                             f"asked for {', '.join(names)}")
        return np.array(self.values, dtype=float)

    def as_dict(self) -> dict[str, float]:
        return dict(zip(self.model.param_names, self.values))

    @functools.cached_property
    def groups(self) -> dict[str, float]:
        """Derived group name → value."""
        g = _vec(self.model.fn.groups, self.values) if self.model.groups else ()
        return {s.name: float(v) for s, v in zip(self.model.groups, g)}

    @functools.cached_property
    def _scales(self) -> tuple[float, float, float]:
        m, g, length = (float(np.asarray(v).ravel()[0]) for v in self.model.fn.scales(self.values))
        return m, g, length

    def __getattr__(self, item):
        if item.startswith("_") or item in ("model", "values"):
            raise AttributeError(item)
        d = self.__dict__
        names = d["model"].param_names
        if item in names:
            return d["values"][names.index(item)]
        groups = self.groups
        if item in groups:
            return groups[item]
        raise AttributeError(f"model {d['model'].name} has no parameter or group {item!r}")

    @property
    def mass(self) -> float:
        return self._scales[0]

    @property
    def gravity(self) -> float:
        return self._scales[1]

    @property
    def length_scale(self) -> float:
        """The length unit of the dimensionless analysis (R-SLIP 2r, SLIP l0)."""
        return self._scales[2]

    @property
    def time_scale(self) -> float:
        """sqrt(L/g): the time unit of the dimensionless analysis."""
        return math.sqrt(self.length_scale / self.gravity)

    @property
    def speed_scale(self) -> float:
        """sqrt(g L): the speed unit of ṽ."""
        return math.sqrt(self.gravity * self.length_scale)

    @property
    def figure_k(self) -> float:
        """The stiffness on the paper's figure axes (the model's declared figure stiffness)."""
        if self.model.figure_stiffness is None:
            raise ValueError(f"model {self.model.name} declares no figure stiffness")
        return self.groups[self.model.figure_stiffness]

    def describe(self, *, si: bool = False) -> dict:
        """Every parameter and derived group: ``{name: {"value", "unit", "description"}}``.

        Units are the declared ones (generic mass, length, time), or SI with ``si``.
        """
        unit = si_unit if si else (lambda u: u)
        out = {s.name: {"value": v, "unit": unit(s.unit), "description": s.description}
               for s, v in zip(self.model.params, self.values)}
        for s in self.model.groups:
            out[s.name] = {"value": self.groups[s.name], "unit": unit(s.unit), "description": s.description}
        return out


@dataclass(frozen=True)
class Setting:
    """A model setting shared by every tool: parameters, touchdown speed, and the units of results.

    Attributes:
        params: the model's parameters (``params.model`` is the model).
        v: touchdown speed in the parameters' speed unit (NaN where a tool needs none).
        si: True for a robot in SI units (seconds, metres), False for the dimensionless analysis.
    """

    params: Params
    v: float
    si: bool = False

    @property
    def model(self) -> Model:
        return self.params.model

    @property
    def dimensionless(self) -> bool:
        """True when the parameters are the dimensionless analysis's (m = g = 1, length scale 1)."""
        p = self.params
        return not self.si and all(abs(x - 1) < 1e-12 for x in (p.mass, p.gravity, p.length_scale))

    def units(self) -> dict:
        """The units of results: SI for a robot; the model's scales in the dimensionless analysis
        (``l0``, ``sqrt(l0/g)``, ``mg``); else the parameters' own units."""
        if self.si:
            return {"time": "s", "length": "m", "speed": "m/s", "force": "N", "angle": "deg"}
        if self.dimensionless:
            L = self.model.length_unit
            L = f"({L})" if " " in L else L
            return {"time": f"sqrt({L}/g)", "length": L, "speed": f"sqrt(g {L})", "force": "mg", "angle": "deg"}
        return {"time": "time", "length": "length", "speed": "length/time", "force": "mass length/time^2",
                "angle": "deg", "note": "the parameters' own units (m, g or the length scale set away from 1)"}

    @property
    def time_unit(self) -> str:
        return self.units()["time"]

    @property
    def length_unit(self) -> str:
        return self.units()["length"]

    @property
    def force_unit(self) -> str:
        return self.units()["force"]
