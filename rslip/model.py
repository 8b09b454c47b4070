"""The one door from rslip/ to generated/: load a generated model's CasADi functions and metadata.

A :class:`Model` is constant (the same for every simulation); parameters (:mod:`rslip.params`)
and states live elsewhere. Every model module in generated/ exposes the same functions with the
same argument order ``(x, p)`` and the declaration's metadata (docs/models.md, "The model
contract"). Models are found in the installed ``generated`` package, or in the folder named by
the environment variable ``RSLIP_GENERATED`` (the output of ``python -m derive --out DIR``).
"""
from __future__ import annotations

import functools
import hashlib
import importlib
import importlib.util
import os
import sys
import threading
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path

import casadi as ca

from rslip.compat import deprecated
from rslip.compiled import native

#: the functions every generated model provides
CONTRACT = ("stance_ode", "energy", "power", "work", "com", "contact", "touchdown", "touchdown_height",
            "velocity_jacobian", "liftoff_guard", "leg_guard", "grf", "mass_matrix")
#: environment variable naming a folder of generated modules that replaces the installed one
ENV = "RSLIP_GENERATED"


@dataclass(frozen=True)
class ParamSpec:
    """One declared parameter: name, unit (generic dimensions), bound, dimensionless default."""

    name: str
    unit: str
    bound: str | None
    default: float | None
    description: str


@dataclass(frozen=True)
class GroupSpec:
    """One declared derived group; ``sets`` names the parameter it determines, or None."""

    name: str
    unit: str
    description: str
    sets: str | None


class Functions(Mapping):
    """A model's generated CasADi functions, read-only: ``m.fn.stance_ode`` or ``m.fn["stance_ode"]``.

    Every model has the contract's functions (:data:`CONTRACT`: ``stance_ode(x, p)``,
    ``energy(x, p)``, ``touchdown(v, alpha, beta, p)``, …) and, by its declaration, ``scales(p)``,
    ``relations(p)``, ``groups(p)``, ``solve_<group>(value, p)``, ``from_robot(robot)``,
    ``hip(x, xdot, beta, robot)`` and ``anchor_landing_angle(beta, robot)`` (docs/models.md);
    a non-conservative model also ``liftoff_guards(x, p)``, the components of its lift-off
    guard (the leg force, the vertical ground force) with their rates.
    A name the model lacks is an AttributeError (a KeyError by subscript) naming it.
    """

    __slots__ = ("_model", "_functions")
    _model: str
    _functions: dict[str, ca.Function]

    def __init__(self, model: str, functions: dict):
        object.__setattr__(self, "_model", model)
        object.__setattr__(self, "_functions", dict(functions))

    def __getattr__(self, name: str) -> ca.Function:
        if name.startswith("_"):
            raise AttributeError(name)
        try:
            return self._functions[name]
        except KeyError:
            raise AttributeError(f"the {self._model!r} model has no generated function {name!r}; it has "
                                 f"{', '.join(self._functions)}") from None

    def __setattr__(self, name, value):
        raise AttributeError("a model's functions are read-only")

    def __getitem__(self, name: str) -> ca.Function:
        return self._functions[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._functions)

    def __len__(self) -> int:
        return len(self._functions)

    def __dir__(self):
        return sorted(self._functions)

    def __repr__(self):
        return f"<functions of the {self._model!r} model: {', '.join(self._functions)}>"


@dataclass(frozen=True, eq=False)
class Model:
    """A generated model: names, units, metadata and the contract's casadi.Functions.

    Attributes:
        name: model name, the file name in derive/models/.
        label: display name.
        state_names, state_units: the stance state x = (q, q̇), length ``nx`` = 2 ``nq``; for a
            non-conservative model x = (q, q̇, t, W), length 2 ``nq`` + 2: the time since
            touchdown and the work of the non-conservative forces since touchdown.
        n_coordinates: the number ``nq`` of generalized coordinates.
        conservative: False when the declaration has a dissipation function or generalized
            forces; its stance then changes the energy by ``fn.work(x, p)``.
        params: the parameter vector p in order, length ``np``.
        relations: descriptions of the conditions on p (``relations(p) > 0``).
        groups: the derived groups (``groups(p)``).
        figure_stiffness: the settable group on the paper's figure axes, or None.
        length_unit: the name of the dimensionless analysis's length unit (``l0``, ``l1 + l2``).
        hip_map: description of the template-to-anchor hip map, or None.
        robot_fields: (name, SI unit, description) of the robot quantities, empty without a
            robot mapping.
        leg_guards: descriptions of the leg guards.
        functions: function name → casadi.Function (prefer :attr:`fn`).
        doc: the generated module's docstring (ordering and units).
        source: SHA-256 of the generated module's file. Equality, hashing and every cache keyed
            by a model (compiled functions, kernels, solvers) use (name, source), so two models of
            one name from different folders are different models.
        folder: the ``RSLIP_GENERATED`` folder the model was loaded from, or None (the installed
            ``generated`` package); a pickled model loads the same file again (see ``__reduce__``).

    The generated functions are in :attr:`fn` (``m.fn.stance_ode(x, p)``), apart from the fields:
    ``m.groups`` is the declared groups, ``m.fn.groups(p)`` their values.
    """

    name: str
    label: str
    state_names: tuple[str, ...]
    state_units: tuple[str, ...]
    params: tuple[ParamSpec, ...]
    relations: tuple[str, ...]
    groups: tuple[GroupSpec, ...]
    figure_stiffness: str | None
    figure_stiffness_tex: str
    length_unit: str
    hip_map: str | None
    robot_fields: tuple[tuple[str, str, str], ...]
    leg_guards: tuple[str, ...]
    functions: dict
    doc: str
    source: str = ""
    folder: str | None = None
    n_coordinates: int = 0
    conservative: bool = True

    @property
    def nx(self) -> int:
        return len(self.state_names)

    @property
    def nq(self) -> int:
        """The number of generalized coordinates: x[:nq] is q, x[nq:2 nq] is q̇."""
        return self.n_coordinates or self.nx // 2

    @property
    def rates(self) -> slice:
        """The slice of the stance state that holds the generalized rates q̇."""
        return slice(self.nq, 2 * self.nq)

    @property
    def param_names(self) -> tuple[str, ...]:
        return tuple(s.name for s in self.params)

    @property
    def group_names(self) -> tuple[str, ...]:
        return tuple(g.name for g in self.groups)

    @property
    def settable(self) -> dict[str, str]:
        """Group name → the parameter it sets, for the groups that can be given."""
        return {g.name: g.sets for g in self.groups if g.sets is not None}

    @property
    def has_robot(self) -> bool:
        return bool(self.robot_fields)

    @functools.cached_property
    def fn(self) -> Functions:
        """The generated CasADi functions, by attribute or subscript (:class:`Functions`)."""
        return Functions(self.name, self.functions)

    def __getattr__(self, item) -> ca.Function:
        try:
            f = self.__dict__["functions"][item]
        except KeyError:
            raise AttributeError(item) from None
        deprecated(f"Model.{item} is deprecated for the generated functions; use model.fn.{item}", stacklevel=3)
        return f

    def native(self, name: str):
        """The contract function ``name`` compiled to native code (see :mod:`rslip.compiled`)."""
        return _native(self, name)

    @property
    def key(self) -> tuple[str, str]:
        """(name, source): what identifies a model, in equality, hashing and caches."""
        return self.name, self.source

    def __hash__(self):
        return hash(self.key)

    def __eq__(self, other):
        return isinstance(other, Model) and other.key == self.key

    def __repr__(self):
        return f"Model({self.name!r})"

    def __reduce__(self):
        # processes and Dask workers load the model themselves, from the same folder whatever their
        # RSLIP_GENERATED, and refuse a file that changed since (see _unpickle)
        return _unpickle, (self.name, self.folder, self.source)


_LOCK = threading.Lock()


@functools.cache
def _native(model: Model, fn: str):
    return native(model.fn[fn])


def _unpickle(name: str, folder: str | None, source: str) -> Model:
    """A pickled model in another process: the same file loaded again, which must be unchanged."""
    m = _load(name, None if folder is None else Path(folder))
    if source and m.source != source:
        where = f"{ENV}={folder}" if folder is not None else "the installed generated package"
        raise ValueError(f"model {name}: its generated file in {where} changed since the model was pickled "
                         f"(SHA-256 {m.source[:12]}…, expected {source[:12]}…); regenerate it in both places")
    return m


def _folder() -> Path | None:
    env = os.environ.get(ENV)
    return Path(env) if env else None


@functools.cache
def _package(folder: Path | None):
    """The generated package: the installed one, or the modules of ``folder``."""
    if folder is None:
        return importlib.import_module("generated")
    init = folder / "__init__.py"
    if not init.is_file():
        raise ValueError(f"{ENV}={folder}: no generated package there (run python -m derive --out {folder})")
    return _import_file(f"_rslip_generated_{abs(hash(folder))}", init)


def _import_file(name: str, path: Path):
    with _LOCK:
        if name in sys.modules:
            return sys.modules[name]
        spec = importlib.util.spec_from_file_location(name, path)
        assert spec is not None and spec.loader is not None  # a .py file has a loader
        mod = importlib.util.module_from_spec(spec)
        sys.modules[name] = mod
        spec.loader.exec_module(mod)
        return mod


def _module(name: str, folder: Path | None):
    pkg = _package(folder)
    if folder is None:
        return importlib.import_module(f"generated.{name}")
    return _import_file(f"{pkg.__name__}.{name}", folder / f"{name}.py")


def generated_module(name: str):
    """A generated module that is not a stance model (e.g. ``"arc"``, the half-circular leg)."""
    if name in available():
        raise ValueError(f"{name!r} is a stance model: use rslip.model.load({name!r})")
    return _module(name, _folder())


def available() -> tuple[str, ...]:
    """Names of the generated models."""
    return tuple(_package(_folder()).MODELS)


def available_legged() -> tuple[str, ...]:
    """Names of the generated models of a body on several legs (loaded by :mod:`rslip.legged`)."""
    return tuple(getattr(_package(_folder()), "LEGGED_MODELS", ()))


@functools.cache
def _load(name: str, folder: Path | None) -> Model:
    models = tuple(_package(folder).MODELS)
    if name not in models:
        if name in getattr(_package(folder), "LEGGED_MODELS", ()):
            raise ValueError(f"{name!r} is a legged model: use rslip.load_legged({name!r})")
        raise ValueError(f"unknown model {name!r}; available: {', '.join(models)}")
    mod = _module(name, folder)
    missing = [f for f in CONTRACT if not hasattr(mod, f)] + [c for c in ("PARAMS", "GROUPS") if not hasattr(mod, c)]
    if missing:
        raise ValueError(f"generated/{name}.py lacks contract functions {missing}; run python -m derive")
    return Model(name=mod.NAME, label=getattr(mod, "LABEL", mod.NAME), state_names=tuple(mod.STATE_NAMES),
                 state_units=tuple(mod.STATE_UNITS), params=tuple(ParamSpec(*row) for row in mod.PARAMS),
                 relations=tuple(mod.RELATIONS),
                 groups=tuple(GroupSpec(*row) for row in mod.GROUPS),
                 figure_stiffness=getattr(mod, "FIGURE_STIFFNESS", None),
                 figure_stiffness_tex=getattr(mod, "FIGURE_STIFFNESS_TEX", ""),
                 length_unit=getattr(mod, "LENGTH_UNIT", "length"),
                 hip_map=getattr(mod, "HIP_MAP", None), robot_fields=tuple(getattr(mod, "ROBOT_FIELDS", ())),
                 leg_guards=tuple(mod.LEG_GUARDS), functions={f: getattr(mod, f) for f in mod.FUNCTIONS},
                 doc=mod.__doc__ or "", source=hashlib.sha256(Path(mod.__file__).read_bytes()).hexdigest(),
                 folder=None if folder is None else str(folder), n_coordinates=int(getattr(mod, "NQ", 0)),
                 conservative=bool(getattr(mod, "CONSERVATIVE", True)))


def load(name: str) -> Model:
    """Load generated/<name>.py. Raises ValueError naming the model when it does not exist."""
    return _load(name, _folder())
