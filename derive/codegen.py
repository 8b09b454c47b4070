"""Print derived contract functions as a readable Python module of CasADi functions.

The output is deterministic: the same model file and sympy version give byte-identical text.
"""
from __future__ import annotations

import hashlib
from pathlib import Path

import sympy as sp
from sympy.printing.str import StrPrinter

from derive.mechanics import Derived

_CASADI_FUNCTIONS = {
    "sin": "ca.sin", "cos": "ca.cos", "tan": "ca.tan", "asin": "ca.asin", "acos": "ca.acos",
    "atan": "ca.atan", "atan2": "ca.atan2", "exp": "ca.exp", "log": "ca.log", "sqrt": "ca.sqrt",
    "Abs": "ca.fabs", "sinh": "ca.sinh", "cosh": "ca.cosh", "tanh": "ca.tanh",
}


class CasadiPrinter(StrPrinter):
    """sympy → Python source using ``casadi as ca`` for elementary functions."""

    def _print_Function(self, expr):
        name = type(expr).__name__
        if name not in _CASADI_FUNCTIONS:
            raise ValueError(f"no CasADi equivalent for sympy function {name}")
        return f"{_CASADI_FUNCTIONS[name]}({', '.join(self._print(a) for a in expr.args)})"

    _print_Abs = _print_Function

    def _print_Max(self, expr):
        args = [self._print(a) for a in expr.args]
        out = args[0]
        for a in args[1:]:
            out = f"ca.fmax({out}, {a})"
        return out

    def _print_Piecewise(self, expr):
        *pieces, (last, cond) = expr.args
        if cond != sp.true:
            raise ValueError("a Piecewise needs a last piece for every other case (True)")
        out = self._print(last)
        for e, c in reversed(pieces):
            out = f"ca.if_else({self._print(c)}, {self._print(e)}, {out})"
        return out

    def _print_Relational(self, expr):
        return f"({self._print(expr.lhs)} {expr.rel_op} {self._print(expr.rhs)})"

    def _print_Pi(self, expr):
        return "ca.pi"

    def _print_Rational(self, expr):
        return f"({expr.p}/{expr.q})"

    def _print_Pow(self, expr, rational=False):
        if expr.exp == sp.Rational(1, 2):
            return f"ca.sqrt({self._print(expr.base)})"
        if expr.exp == -sp.Rational(1, 2):
            return f"(1/ca.sqrt({self._print(expr.base)}))"
        return super()._print_Pow(expr, rational)


def _code(expr) -> str:
    return CasadiPrinter({"order": "none"}).doprint(expr)


def _matrix(m: sp.Matrix) -> str:
    if len(m) == 0:
        return f"ca.SX({m.rows}, {m.cols})"
    if m.cols == 1:
        return "ca.vertcat(" + ", ".join(_code(e) for e in m) + ")"
    rows = ["ca.horzcat(" + ", ".join(_code(m[i, j]) for j in range(m.cols)) + ")" for i in range(m.rows)]
    return "ca.vertcat(" + ", ".join(rows) + ")"


def _function_source(fn) -> str:
    lines = [f"def _{fn.name}({', '.join(n for n, _ in fn.inputs)}):", f'    """{fn.doc}"""']
    for name, syms in fn.inputs:
        if len(syms) == 1 and syms[0].name == name:
            continue
        lines.append(f"    {', '.join(s.name for s in syms)}, = ca.vertsplit({name})")
    exprs = [e for _, mat in fn.outputs for e in mat]
    subs, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("w"), order="canonical")
    for sym, e in subs:
        lines.append(f"    {sym} = {_code(e)}")
    k = 0
    outs = []
    for name, mat in fn.outputs:
        red = sp.Matrix(mat.rows, mat.cols, reduced[k:k + len(mat)])
        k += len(mat)
        lines.append(f"    {name} = {_matrix(red)}")
        outs.append(name)
    lines.append(f"    return [{', '.join(outs)}]")
    ins = ", ".join(f'("{n}", {len(s)})' for n, s in fn.inputs)
    outn = ", ".join(f'"{n}"' for n, _ in fn.outputs)
    lines += ["", "", f"{fn.name} = _build(\"{fn.name}\", [{ins}], [{outn}], _{fn.name})"]
    return "\n".join(lines)


def _table(rows) -> str:
    return "\n".join(f"    {i:2d}  {q.name:<10s} [{q.unit}]  {q.description}" for i, q in enumerate(rows))


def _bound_text(b) -> str:
    return {"positive": "> 0", "nonnegative": ">= 0", None: "any"}[b]


def length_unit_name(model) -> str:
    """How outputs name the length unit: the group equal to the length scale (the R-SLIP's l0 =
    2r), else the length scale itself (``l0``, ``l1 + l2``); "length" for a scale of 1."""
    scale = sp.sympify(model.length_scale)
    if scale == 1:
        return "length"
    for g in model.groups:
        if sp.simplify(g.expr - scale) == 0:
            return g.name
    return _code(scale).replace("*", " ")


def metadata_lines(model) -> list[str]:
    """The declaration's metadata as Python constants of the generated module."""
    params = tuple((q.name, q.unit, q.effective_bound, None if q.default is None else float(q.default), q.description)
                   for q in model.params)
    groups = tuple((g.name, g.unit, g.description, None if g.sets is None else g.sets.name) for g in model.groups)
    robot = () if model.robot is None else tuple((q.name, q.unit, q.description) for q in model.robot.fields)
    return [
        f"LABEL = {(model.label or model.name)!r}",
        "#: (name, unit, bound, dimensionless default, description) per parameter, in p order",
        f"PARAMS = {params!r}",
        "#: conditions on p; relations(p) is positive where each holds",
        f"RELATIONS = {tuple(r.description for r in model.relations)!r}",
        "#: (name, unit, description, parameter it sets or None) per derived group; groups(p) in this order",
        f"GROUPS = {groups!r}",
        "#: the name of the length unit of the dimensionless analysis (a group or the length scale's expression)",
        f"LENGTH_UNIT = {length_unit_name(model)!r}",
        f"FIGURE_STIFFNESS = {model.figure_stiffness!r}",
        f"FIGURE_STIFFNESS_TEX = {model.figure_stiffness_tex!r}",
        f"HIP_MAP = {(None if model.hip is None else model.hip.description)!r}",
        "#: (name, SI unit, description) of the robot quantities from_robot(robot) takes",
        f"ROBOT_FIELDS = {robot!r}",
    ]


_BUILD = (
    "def _build(name, inputs, outputs, body):",
    "    syms = [ca.SX.sym(n, k) for n, k in inputs]",
    "    return ca.Function(name, syms, body(*syms), [n for n, _ in inputs], outputs)",
)


def _banner(source: Path, root: Path) -> list[str]:
    """The first two lines of a generated module: where it comes from and the source's hash."""
    try:
        rel = source.relative_to(root).as_posix()
    except ValueError:  # a model file outside this checkout (python -m derive --models DIR)
        rel = f"derive/models/{source.name}"
    digest = hashlib.sha256(source.read_bytes()).hexdigest()
    return [
        f"# generated from {rel} by `python -m derive` (sympy {sp.__version__}) -- do not edit;",
        f"# regenerate with `python -m derive`. Source sha256: {digest}",
    ]


def _signatures(functions) -> str:
    return "\n".join(
        f"    {fn.name}({', '.join(n for n, _ in fn.inputs)}) -> {', '.join(n for n, _ in fn.outputs)}: {fn.doc}"
        for fn in functions)


def _module(head: list[str], functions) -> str:
    body = "\n\n\n".join(_function_source(fn) for fn in functions)
    return "\n".join([*head, "", "", *_BUILD]) + "\n\n\n" + body + "\n"


def module_source(derived: Derived, source: Path, root: Path) -> str:
    """The text of ``generated/<name>.py`` for one derived model."""
    model = derived.model
    states = derived.states
    guards = "\n".join(f"    {i:2d}  {g.description}" for i, g in enumerate(model.leg_guards))
    bounds = "\n".join(f"    {q.name:<10s} {_bound_text(q.effective_bound):5s} default {q.default}"
                       for q in model.params)
    rels = "\n".join(f"    {r.description}" for r in model.relations) or "    (none)"
    grps = "\n".join(f"    {g.name:<10s} [{g.unit}]  {g.description}" + (f" (sets {g.sets})" if g.sets else "")
                      for g in model.groups) or "    (none)"
    doc = (
        f"{model.doc.strip()}\n\n"
        f"State vector x (STATE_NAMES):\n{_table(states)}\n\n"
        f"Parameter vector p (PARAM_NAMES):\n{_table(model.params)}\n\n"
        f"Parameter bounds and dimensionless defaults:\n{bounds}\n\n"
        f"Relations:\n{rels}\n\n"
        f"Derived groups (GROUPS):\n{grps}\n\n"
        f"Leg guards (positive while the leg carries load):\n{guards}\n\n"
        f"Functions (casadi.Function, named inputs and outputs):\n{_signatures(derived.functions)}\n"
    )
    head = [
        *_banner(source, root),
        f'r"""{doc}"""',
        "import casadi as ca",
        "",
        f'NAME = "{model.name}"',
        f"STATE_NAMES = {tuple(q.name for q in states)!r}",
        f"STATE_UNITS = {tuple(q.unit for q in states)!r}",
        "#: generalized coordinates: x = (q, q̇) or, for a non-conservative model, (q, q̇, t, W)",
        f"NQ = {len(model.coordinates)}",
        "#: no dissipation and no generalized force: energy is conserved in stance (else W balances it)",
        f"CONSERVATIVE = {model.conservative!r}",
        f"PARAM_NAMES = {tuple(q.name for q in model.params)!r}",
        f"PARAM_UNITS = {tuple(q.unit for q in model.params)!r}",
        f"LEG_GUARDS = {tuple(g.description for g in model.leg_guards)!r}",
        f"FUNCTIONS = {tuple(fn.name for fn in derived.functions)!r}",
        *metadata_lines(model),
    ]
    return _module(head, derived.functions)


def functions_module_source(name: str, doc: str, functions, units: dict[str, str], source: Path,
                            root: Path) -> str:
    """The text of a generated module of casadi.Functions that is not a stance model.

    ``name``: the module's ``NAME`` (its file name in generated/); ``doc``: its docstring, to
    which the list of functions is appended; ``functions``: :class:`derive.mechanics.Function`
    records, emitted in order as ``casadi.Function`` objects with named inputs and outputs;
    ``units``: input or output name → unit, written as ``UNITS``; ``source``: the derive/ file
    the module comes from (for the banner). Used for generated/arc.py and generated/rslip_leg.py.
    """
    text = f"{doc.strip()}\n\nFunctions (casadi.Function, named inputs and outputs):\n{_signatures(functions)}\n"
    head = [
        *_banner(source, root),
        f'r"""{text}"""',
        "import casadi as ca",
        "",
        f'NAME = "{name}"',
        f"UNITS = {units!r}",
        f"FUNCTIONS = {tuple(fn.name for fn in functions)!r}",
    ]
    return _module(head, functions)


def package_init(names: list[str]) -> str:
    """The text of ``generated/__init__.py``."""
    return (
        "# generated by `python -m derive` -- do not edit.\n"
        '"""CasADi functions generated from derive/models/ (one module per model)."""\n'
        f"MODELS = {tuple(names)!r}\n"
    )
