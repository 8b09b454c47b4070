"""The one door from rslip/ to generated/: load a generated model's CasADi functions.

A :class:`Model` is constant (the same for every simulation); parameters and states live
elsewhere. Every model module in generated/ exposes the same functions with the same
argument order ``(x, p)`` (see DESIGN.md, "What a model provides").
"""
from __future__ import annotations

import functools
import importlib
from dataclasses import dataclass

import casadi as ca

import generated

CONTRACT = ("stance_ode", "energy", "com", "contact", "touchdown", "touchdown_height",
            "velocity_jacobian", "liftoff_guard", "leg_guard", "grf", "mass_matrix")


@dataclass(frozen=True)
class Model:
    """A generated model: names, units and the contract's casadi.Functions.

    Attributes:
        name: model name (``"rslip"``, ``"slip"``, …).
        state_names: names of the state vector x = (q, q̇), length ``nx``.
        param_names: names of the parameter vector p, length ``np``.
        functions: contract function name → casadi.Function.
        doc: the generated module's docstring (ordering and units).
    """

    name: str
    state_names: tuple[str, ...]
    state_units: tuple[str, ...]
    param_names: tuple[str, ...]
    leg_guards: tuple[str, ...]
    functions: dict
    doc: str

    @property
    def nx(self) -> int:
        return len(self.state_names)

    @property
    def nq(self) -> int:
        return self.nx // 2

    def __getattr__(self, item) -> ca.Function:
        try:
            return self.__dict__["functions"][item]
        except KeyError:
            raise AttributeError(item) from None

    def native(self, name: str):
        """The contract function ``name`` compiled to native code (see :mod:`rslip.compiled`)."""
        return _native(self.name, name)

    def __hash__(self):
        return hash(self.name)

    def __eq__(self, other):
        return isinstance(other, Model) and other.name == self.name


@functools.cache
def _native(model: str, fn: str):
    from rslip.compiled import native
    return native(load(model).functions[fn])


@functools.cache
def generated_module(name: str):
    """A generated module that is not a stance model (e.g. ``"arc"``, the half-circular leg)."""
    if name in generated.MODELS:
        raise ValueError(f"{name!r} is a stance model: use rslip.model.load({name!r})")
    return importlib.import_module(f"generated.{name}")


def available() -> tuple[str, ...]:
    """Names of the generated models."""
    return tuple(generated.MODELS)


@functools.cache
def load(name: str) -> Model:
    """Load generated/<name>.py. Raises ValueError naming the model when it does not exist."""
    if name not in generated.MODELS:
        raise ValueError(f"unknown model {name!r}; available: {', '.join(generated.MODELS)}")
    mod = importlib.import_module(f"generated.{name}")
    missing = [f for f in CONTRACT if not hasattr(mod, f)]
    if missing:
        raise ValueError(f"generated/{name}.py lacks contract functions {missing}; run python -m derive")
    return Model(name=mod.NAME, state_names=tuple(mod.STATE_NAMES), state_units=tuple(mod.STATE_UNITS),
                 param_names=tuple(mod.PARAM_NAMES), leg_guards=tuple(mod.LEG_GUARDS),
                 functions={f: getattr(mod, f) for f in mod.FUNCTIONS}, doc=mod.__doc__ or "")
