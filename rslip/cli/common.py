"""What every command shares: the parser, argument types with bounds, one-line errors, ``--json``
output, and the model setting (``--model``, ``--k``, ``--set``, ``--robot``, ``--v``/``--speed``).

Input is checked where it enters: an argument type rejects a bad value with the flag named
(argparse adds it), :func:`resolve` turns model options into :class:`rslip.params.Setting` and
names the flag of any library error, and :func:`output_path` refuses an unwritable output before
any work is done. This module imports nothing heavy: ``rslip --help`` starts at once.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
import tempfile
from pathlib import Path

import numpy as np

from rslip.model import available, available_legged, load
from rslip.params import MissingParameters, Params, Setting
from rslip.robot import ROBOTS, robot

#: the largest value a count option accepts unless its own cap is stated
MAX_COUNT = 10**6


class CliError(ValueError):
    """A bad argument; the message names the flag, file or field.

    ``missing``: the parameters without a value when that was the problem (``rslip params``
    shows the rest), else None."""

    missing: MissingParameters | None = None


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors (no usage dump), exit status 2, and negative numbers in
    any notation (``--k -1e5``) read as values, not flags."""

    def __init__(self, *a, **kw):
        super().__init__(*a, **kw)
        self._negative_number_matcher = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-(inf|nan)$", re.I)

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")

    def _get_values(self, action, arg_strings):
        # argparse drops a value "--" (``--v=--``) and passes an empty list on: refuse it here
        if action.option_strings and action.nargs is None and arg_strings == ["--"]:
            self.error(f"argument {'/'.join(action.option_strings)}: expected one argument, got '--'")
        return super()._get_values(action, arg_strings)


def finite(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"must be finite, got {text!r}")
    return v


def bounded(lo: float | None = None, hi: float | None = None, *, open_lo: bool = True, unit: str = ""):
    """An argparse type for a finite number in (lo, hi] (or [lo, hi] with ``open_lo=False``)."""
    u = f" {unit}" if unit else ""

    def parse(text: str) -> float:
        v = finite(text)
        if lo is not None and (v <= lo if open_lo else v < lo):
            raise argparse.ArgumentTypeError(f"must be {'above' if open_lo else 'at least'} {lo:g}{u}, got {text!r}")
        if hi is not None and v > hi:
            raise argparse.ArgumentTypeError(f"must be at most {hi:g}{u}, got {text!r}")
        return v

    parse.__name__ = "number"
    return parse


positive = bounded(0.0)
#: a dimensionless stiffness or speed: positive and at most 1e6 (beyond, integrators are meaningless)
positive_group = bounded(0.0, 1e6)
angle = bounded(0.0, 90.0, open_lo=False, unit="degrees")


def count(hi: int = MAX_COUNT, lo: int = 1):
    """An argparse type for a whole number in [lo, hi]."""

    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
        if v < lo:
            raise argparse.ArgumentTypeError(f"must be at least {lo}, got {text!r}")
        if v > hi:
            raise argparse.ArgumentTypeError(f"must be at most {hi} (a cap on work and memory), got {text!r}")
        return v

    parse.__name__ = "count"
    return parse


def assignment(text: str) -> tuple[str, float]:
    """``NAME=VALUE`` for ``--set``."""
    name, sep, value = text.partition("=")
    if not sep or not name.strip().isidentifier():
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE, got {text!r}")
    return name.strip(), finite(value)


def jsonable(obj):
    if isinstance(obj, dict):
        return {k: jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [jsonable(v) for v in obj]
    if isinstance(obj, (np.floating, float)):
        return None if not math.isfinite(obj) else float(obj)
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.ndarray):
        return jsonable(obj.tolist())
    return obj


def emit(args, data: dict, text: str) -> None:
    """Print ``data`` as JSON with ``--json``, else the human-readable ``text``."""
    if getattr(args, "json", False):
        print(json.dumps(jsonable(data), indent=2))
    else:
        print(text)


def add_json(p) -> None:
    p.add_argument("--json", action="store_true", help="print the result as JSON")


def output_path(path, flag: str, *, suffixes: tuple[str, ...] = ()) -> Path:
    """Check an output file before any work: the right suffix, not a folder, and a folder that
    can be created and written (a probe file is made and removed there)."""
    p = Path(path)
    if suffixes and p.suffix.lower() not in suffixes:
        raise CliError(f"{flag}: {path}: the file name must end in {' or '.join(suffixes)}")
    if p.is_dir():
        raise CliError(f"{flag}: {path} is a directory; give a file name")
    writable_dir(p.parent if str(p.parent) else Path("."), flag, what=str(path))
    if p.exists() and not os.access(p, os.W_OK):
        raise CliError(f"{flag}: {path} is not writable")
    return p


def writable_dir(path, flag: str, *, what: str | None = None) -> Path:
    """Create the folder ``path`` if needed and check that a file can be written in it."""
    p = Path(path)
    try:
        if p.exists() and not p.is_dir():
            raise CliError(f"{flag}: {what or path}: {p} is a file, not a folder")
        p.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=p):
            pass
    except OSError as e:
        raise CliError(f"{flag}: {what or path}: cannot write in {p} ({e.strerror or e})") from None
    return p


# --- the model setting ----------------------------------------------------------------------

def add_model_args(ap, *, speed: bool = True) -> None:
    """``--model``, ``--k``, ``--kt-tilde``, ``--l-over-r``, ``--set``, ``--robot`` (and speed)."""
    g = ap.add_argument_group("model and parameters (see `rslip models`)")
    g.add_argument("--model", default="rslip", metavar="NAME",
                   help=f"model: {', '.join(available())} (default rslip); legged models "
                        f"({', '.join(available_legged())}) run `stride`, `steps`, `trajectory`, `fixed-points`, "
                        f"`return-map`, `steps-to-fall` and `continue`")
    g.add_argument("--k", type=positive_group, metavar="K",
                   help="dimensionless stiffness on the paper's figure axes, the model's declared figure "
                        "stiffness (R-SLIP: k̃10%% = k10%% l0/(m g), eq. 18-20; SLIP: k̃ = k l0/(m g))")
    g.add_argument("--kt-tilde", type=positive_group, metavar="KT",
                   help="k̃_t = k_t/(m g l0) instead of --k, for models that declare kt_tilde (R-SLIP)")
    g.add_argument("--l-over-r", type=positive, metavar="X",
                   help="bar length over rim radius l/r, for models that declare l_over_r (R-SLIP; below 2; "
                        "default the robot's 0.082/0.075)")
    g.add_argument("--set", type=assignment, action="append", default=[], metavar="NAME=VALUE",
                   help="set a parameter or settable group in the model's declared units (repeatable); "
                        "dimensionless runs start from the declared defaults")
    g.add_argument("--robot", metavar="NAME", help=f"a robot preset in SI units instead: {', '.join(ROBOTS)}")
    if speed:
        g.add_argument("--v", type=positive_group, metavar="V",
                       help="touchdown speed: ṽ = v/sqrt(g L) with the declared defaults (L the model's length "
                            "unit, l0 for the R-SLIP and the SLIP; see `rslip models`), else in the parameters' "
                            "own units; where a non-conservative model's gait is sought, its first guess")
        g.add_argument("--speed", type=bounded(0.0, 1e3, unit="m/s"), metavar="M_PER_S",
                       help="touchdown speed in m/s (with --robot); a legged model: the forward speed on its "
                            "section in the parameters' unit (m/s with SI parameters), the setting instead of "
                            "--energy (a non-conservative one: fixed-points and continue take it as the first guess "
                            "of its free forward rate; the other commands refuse it)")


_SHORTHANDS = (("--kt-tilde", "kt_tilde"), ("--l-over-r", "l_over_r"))


def model_of(args):
    if args.model in available_legged():
        raise CliError(f"--model: {args.model} is a legged model (several legs): `rslip stride`, `steps`, "
                       "`trajectory`, `fixed-points`, `return-map`, `steps-to-fall` and `continue` run it (with "
                       "--energy and --beta); this command does not yet")
    if args.model not in available():
        raise CliError(f"--model: unknown model {args.model!r}; available: {', '.join(available())}")
    return load(args.model)


def ways_to_give(model, name: str) -> str:
    """The flags that give parameter ``name``: itself by --set, or a settable group that sets it."""
    flags = dict((group, flag) for flag, group in _SHORTHANDS)
    if model.figure_stiffness:
        flags[model.figure_stiffness] = "--k"
    ways = [f"--set {name}=VALUE"] + [f"{flags[g]} (sets {g})" if g in flags else f"--set {g}=VALUE"
                                      for g, p in model.settable.items() if p == name]
    return ", ".join(ways[:-1]) + " or " + ways[-1] if len(ways) > 1 else ways[0]


def resolve(args, *, need_speed: bool = True) -> Setting:
    """The model options as a :class:`rslip.params.Setting`; CliError naming the flag."""
    model = model_of(args)
    given = {}
    for flag, group in _SHORTHANDS:
        val = getattr(args, flag[2:].replace("-", "_"))
        if val is not None:
            if group not in model.settable:
                raise CliError(f"{flag}: model {model.name} declares no {group}; see `rslip models`")
            given[group] = val
    for name, value in args.set:
        if name in given:
            raise CliError(f"--set {name}: given twice")
        given[name] = value
    v = getattr(args, "v", None)
    if args.robot is not None:
        for flag, val in (("--k", args.k), ("--kt-tilde", args.kt_tilde), ("--l-over-r", args.l_over_r),
                          ("--v", v), ("--set", args.set or None)):
            if val is not None:
                raise CliError(f"{flag} cannot be combined with --robot (the robot fixes it; use --speed)")
        try:
            params = Params.from_robot(model, robot(args.robot))
        except ValueError as e:
            raise CliError(f"--robot: {e}") from None
        speed = getattr(args, "speed", None)
        if need_speed and speed is None:
            raise CliError("--speed (m/s) is required with --robot")
        return Setting(params, speed if speed is not None else math.nan, si=True)
    if getattr(args, "speed", None) is not None:
        raise CliError("--speed needs --robot; use --v for a dimensionless speed")
    try:
        params = Params.dimensionless(model, figure_k=args.k, **given)
    except ValueError as e:
        flags = [f for f, val in (("--k", args.k), ("--kt-tilde", args.kt_tilde), ("--l-over-r", args.l_over_r),
                                  ("--set", args.set or None)) if val is not None] or ["--set"]
        hint = (f" (--k sets {model.figure_stiffness})" if model.figure_stiffness and args.k is None else "")
        if isinstance(e, MissingParameters) and not given and args.k is None:
            # nothing was given that could set them: name the ways to give each
            first = ways_to_give(model, e.missing[0]).split(" or ")[-1].split(" ")[0]
            err = CliError(f"{first}: model {model.name}: " + "; ".join(
                f"{n} has no default: give {ways_to_give(model, n)}" for n in e.missing))
        else:
            err = CliError(f"{'/'.join(flags)}: {e}{hint}")
        err.missing = e if isinstance(e, MissingParameters) else None  # `rslip params` shows the rest
        raise err from None
    if need_speed and v is None:
        raise CliError("--v (dimensionless touchdown speed) is required")
    return Setting(params, v if v is not None else math.nan)


def params_summary(setting: Setting) -> dict:
    """Every parameter and derived group with its value, unit (SI for a robot) and description."""
    p = setting.params
    d = p.describe(si=setting.si)
    return {"model": p.model.name, "units": "SI" if setting.si else "dimensionless" if setting.dimensionless
            else "declared",
            "parameters": {n: d[n] for n in p.model.param_names},
            "groups": {n: d[n] for n in p.model.group_names}}


def fail(command: str, message: str, status: int = 2) -> int:
    print(f"rslip {command}: error: {message}", file=sys.stderr)
    return status
