"""rslip: reduced-order running models of legged robots (R-SLIP and SLIP).

The curated API, one name per concept (angles in radians unless a name ends in ``_deg``)::

    import math, rslip
    m = rslip.load(name)                                  # name: one of rslip.available()
    p = rslip.Params.dimensionless(m, figure_k=20)        # the model's figure stiffness
    r = rslip.stride(m, p, 2.0, math.radians(10), math.radians(55))     # a StrideResult
    grid = rslip.steps_to_fall(m, p, 2.0, alpha_deg=range(0, 91, 5), beta_deg=range(0, 91, 5))
    fps = rslip.fixed_points(m, p, 2.0, alpha=math.radians(10))          # FixedPoint list
    b = rslip.load_legged("bipedal_slip")                 # a body on several legs
    q = rslip.Params.of(b, m=80, g=9.81, l0=1, k=2e4, alpha0=math.radians(69))
    walk = rslip.section_gait(b, q, "vlo", [0.97, 0.0], 820.0)           # a SectionGait (VLO, E = 820 J)

Every name of ``__all__`` is loaded on first use (PEP 562), so ``import rslip`` and
``rslip --help`` stay light; the modules (``rslip.accurate``, ``rslip.engine``, ``rslip.maps``,
…) stay importable for lower-level use (docs/architecture.md).
"""
from __future__ import annotations

import importlib
import sys
import types
import warnings

from rslip.compat import RslipDeprecationWarning

__version__ = "0.1.0"

#: public name -> (module, attribute)
_EXPORTS = {
    # models and parameters
    "load": ("rslip.model", "load"),
    "available": ("rslip.model", "available"),
    "Model": ("rslip.model", "Model"),
    "Params": ("rslip.params", "Params"),
    "Setting": ("rslip.params", "Setting"),
    "Robot": ("rslip.robot", "Robot"),
    "Status": ("rslip.status", "Status"),
    # the accurate stride
    "stride": ("rslip.accurate", "stride"),
    "StrideResult": ("rslip.accurate", "StrideResult"),
    "trajectory": ("rslip.accurate", "trajectory"),
    "Trajectory": ("rslip.accurate", "Trajectory"),
    # grids on the batched engine
    "steps_to_fall": ("rslip.api", "steps_to_fall"),
    "StepsToFallGrid": ("rslip.maps", "StepsToFallGrid"),
    "return_map": ("rslip.api", "return_map"),
    "ReturnMap": ("rslip.maps", "ReturnMap"),
    # periodic gaits
    "fixed_points": ("rslip.api", "fixed_points"),
    "FixedPoints": ("rslip.api", "FixedPoints"),
    "FixedPoint": ("rslip.shooting", "FixedPoint"),
    "continuation": ("rslip.api", "continuation"),
    "Branch": ("rslip.collocation", "Branch"),
    # robot gaits, the hexapod, control
    "export_gait": ("rslip.export", "export_gait"),
    "write_gait": ("rslip.export", "write_gait"),
    "Gait": ("rslip.export", "Gait"),
    "simulate_hexapod": ("rslip.hexapod.simulate", "simulate"),
    "HexapodRun": ("rslip.hexapod.simulate", "HexapodRun"),
    "target_gait": ("rslip.control", "target_gait"),
    "Target": ("rslip.control", "Target"),
    "Policy": ("rslip.control", "Policy"),
    "control_run": ("rslip.control", "run"),
    "Strides": ("rslip.identify", "Strides"),
    "identify_template": ("rslip.identify", "fit"),
    "identify_robot": ("rslip.robot_map", "identify_robot"),
    # bodies on several legs: multi-phase strides and section maps
    "load_legged": ("rslip.legged", "load"),
    "LeggedModel": ("rslip.legged", "LeggedModel"),
    "simulate_phases": ("rslip.phases", "simulate"),
    "HybridRun": ("rslip.phases", "HybridRun"),
    "section_map": ("rslip.sections", "section_map"),
    "section_gait": ("rslip.sections", "fixed_point"),
    "SectionGait": ("rslip.sections", "SectionGait"),
    "collocate_gait": ("rslip.multiphase", "solve"),
    "LeggedEngine": ("rslip.legged_engine", "LeggedEngine"),
}

#: submodules reachable as attributes of the package without an import statement
_SUBMODULES = ("accurate", "api", "collocation", "compiled", "control", "crossings", "engine", "export", "feedback",
               "flight", "gaitfile", "gaits", "hexapod", "identify", "kernel", "leg", "legged", "legged_engine",
               "legged_kernel", "maps", "model",
               "multiphase", "params", "phases", "plots", "robot", "robot_map", "section_branch", "section_grids",
               "sections", "shooting", "status", "sweep")

__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    if name in _EXPORTS:
        module, attr = _EXPORTS[name]
        value = getattr(importlib.import_module(module), attr)
        globals()[name] = value
        return value
    if name in _SUBMODULES:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted({"__version__", *__all__, *_SUBMODULES})


def _moved_module(old: str, new: str) -> types.ModuleType:
    """A module ``old`` that forwards every attribute to ``new`` with a DeprecationWarning.

    It is put in sys.modules only (never set on the package): ``from rslip.stride import
    stride`` keeps working for one release while ``rslip.stride`` is the function."""
    mod = types.ModuleType(old, f"Deprecated: moved to {new}.")

    def forward(name):
        if name.startswith("__"):
            raise AttributeError(name)
        warnings.warn(f"{old} is deprecated: it moved to {new}", RslipDeprecationWarning, stacklevel=2)
        return getattr(importlib.import_module(new), name)

    mod.__getattr__ = forward  # type: ignore[method-assign]  # a module-level __getattr__
    return mod


# rslip.stride (the module) became rslip.accurate, so that rslip.stride is the stride function
sys.modules.setdefault(f"{__name__}.stride", _moved_module(f"{__name__}.stride", f"{__name__}.accurate"))
