"""C source of CasADi SX functions for the stance kernel: straight-line code per lane, with the
parameter-only subexpressions hoisted into a separate function evaluated once per batch.

``emit(f, name, hoist=("p",))`` walks the SX algorithm of ``f`` (CasADi's instruction list) and
returns a :class:`CFunction` with two C functions::

    static void NAME_hoist(const double* restrict p, double* restrict c);   /* once per batch */
    static inline void NAME(const double* restrict in_0, ..., const double* restrict c,
                            double* restrict out_0, ...);                  /* per lane */

``c`` holds the ``n_hoisted`` values that depend on the hoisted inputs only (e.g.
``acos(l/(2 r))`` in the R-SLIP's ``stance_ode``). The per-lane function reads every input,
hoisted ones included, through its pointer, so it can be inlined into a vectorised loop over
lanes. Every operation keeps IEEE double semantics (no reassociation). Functions used by the
code are reported in ``math_functions`` so that the kernel can declare vector versions.
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca

_BINARY = {ca.OP_ADD: "({a} + {b})", ca.OP_SUB: "({a} - {b})", ca.OP_MUL: "({a} * {b})",
           ca.OP_DIV: "({a} / {b})", ca.OP_POW: "pow({a}, {b})", ca.OP_CONSTPOW: "pow({a}, {b})",
           ca.OP_LT: "(double)({a} < {b})", ca.OP_LE: "(double)({a} <= {b})", ca.OP_EQ: "(double)({a} == {b})",
           ca.OP_NE: "(double)({a} != {b})", ca.OP_AND: "(double)({a} && {b})", ca.OP_OR: "(double)({a} || {b})",
           ca.OP_FMIN: "fmin({a}, {b})", ca.OP_FMAX: "fmax({a}, {b})", ca.OP_ATAN2: "atan2({a}, {b})",
           ca.OP_COPYSIGN: "copysign({a}, {b})", ca.OP_FMOD: "fmod({a}, {b})", ca.OP_HYPOT: "hypot({a}, {b})",
           ca.OP_IF_ELSE_ZERO: "({a} ? {b} : 0.0)"}
_UNARY = {ca.OP_ASSIGN: "{a}", ca.OP_NEG: "(-{a})", ca.OP_SQ: "({a} * {a})", ca.OP_TWICE: "(2.0 * {a})",
          ca.OP_INV: "(1.0 / {a})", ca.OP_SQRT: "sqrt({a})", ca.OP_FABS: "fabs({a})", ca.OP_NOT: "(double)(!{a})",
          ca.OP_FLOOR: "floor({a})", ca.OP_CEIL: "ceil({a})",
          ca.OP_SIGN: "(({a}) > 0 ? 1.0 : (({a}) < 0 ? -1.0 : ({a})))"}
_MATH1 = {ca.OP_SIN: "sin", ca.OP_COS: "cos", ca.OP_TAN: "tan", ca.OP_EXP: "exp", ca.OP_LOG: "log",
          ca.OP_ASIN: "asin", ca.OP_ACOS: "acos", ca.OP_ATAN: "atan", ca.OP_SINH: "sinh", ca.OP_COSH: "cosh",
          ca.OP_TANH: "tanh", ca.OP_ASINH: "asinh", ca.OP_ACOSH: "acosh", ca.OP_ATANH: "atanh", ca.OP_ERF: "erf",
          ca.OP_LOG1P: "log1p", ca.OP_EXPM1: "expm1"}

#: binary operations that call libm: constant powers (x**2.5) are pow() calls as well
_LIBM2 = {ca.OP_POW: "pow", ca.OP_CONSTPOW: "pow", ca.OP_ATAN2: "atan2"}


@dataclass(frozen=True)
class CFunction:
    """C source of one function: ``hoist`` (once per batch) and ``lane`` (per lane) definitions."""

    name: str
    source: str
    n_hoisted: int
    n_in: int
    n_out: int
    in_sizes: tuple[int, ...]
    out_sizes: tuple[int, ...]
    math_functions: frozenset
    operations: int  # arithmetic and transcendental operations per lane call (after hoisting)
    transcendentals: int


def _literal(v: float) -> str:
    if v != v:
        return "NAN"
    if v in (float("inf"), float("-inf")):
        return "INFINITY" if v > 0 else "(-INFINITY)"
    return repr(float(v))


def emit(f: ca.Function, name: str, hoist: tuple[str, ...] = ("p",)) -> CFunction:
    """C code for the SX function ``f`` (dense inputs and outputs); see the module docstring."""
    if not f.is_a("SXFunction"):
        f = f.expand()
    names = [f.name_in(i) for i in range(f.n_in())]
    hoisted_in = {i for i, nm in enumerate(names) if nm in hoist}
    reg: dict[int, tuple[str, bool]] = {}  # work register -> (C expression or variable, depends on hoisted only)
    lane_lines, hoist_lines = [], []
    c_slots: dict[str, int] = {}
    outputs = {}
    used_math, ops, trans = set(), 0, 0
    n_var = 0
    for k in range(f.n_instructions()):
        op = f.instruction_id(k)
        ins, outs = f.instruction_input(k), f.instruction_output(k)
        if op == ca.OP_INPUT:
            i, nz = ins
            reg[outs[0]] = (f"in_{i}[{nz}]", i in hoisted_in)
            continue
        if op == ca.OP_CONST:
            reg[outs[0]] = (_literal(f.instruction_constant(k)), True)
            continue
        if op == ca.OP_OUTPUT:
            expr, pure = reg[ins[0]]
            if pure and not expr.startswith(("in_", "c[")) and not _is_literal(expr):
                expr = _hoisted(expr, c_slots)
            outputs[(outs[0], outs[1])] = expr
            continue
        args = [reg[a] for a in ins]
        if op in _BINARY:
            text = _BINARY[op].format(a=args[0][0], b=args[1][0])
        elif op in _UNARY:
            text = _UNARY[op].format(a=args[0][0])
        elif op in _MATH1:
            text = f"{_MATH1[op]}({args[0][0]})"
        else:
            raise NotImplementedError(f"{f.name()}: CasADi operation {op} has no C translation here")
        pure = all(p for _, p in args)
        var = f"v{n_var}"
        n_var += 1
        if pure:
            hoist_lines.append(f"  const double {var} = {text};")
            reg[outs[0]] = (var, True)
        else:
            # hoisted operands are read from c[] in the lane code
            text = _subst_hoisted(op, args, c_slots)
            lane_lines.append(f"  const double {var} = {text};")
            reg[outs[0]] = (var, False)
            ops += 1
            if op in _MATH1 or op in _LIBM2:
                trans += 1
                used_math.add(_MATH1.get(op) or _LIBM2[op])
    n_in = f.n_in()
    in_sizes = tuple(f.nnz_in(i) for i in range(n_in))
    out_sizes = tuple(f.nnz_out(j) for j in range(f.n_out()))
    lane_args = ", ".join([f"const double* restrict in_{i}" for i in range(n_in)] + ["const double* restrict c"]
                          + [f"double* restrict out_{j}" for j in range(f.n_out())])
    store = [f"  out_{j}[{nz}] = {outputs[(j, nz)]};" for j in range(f.n_out()) for nz in range(out_sizes[j])]
    # the hoist function recomputes the pure chain from the hoisted input (named in_<i> there too)
    hoist_params = ", ".join(f"const double* restrict in_{i}" for i in sorted(hoisted_in)) or "const double* unused"
    slot_lines = [f"  c[{s}] = {v};" for v, s in sorted(c_slots.items(), key=lambda t: t[1])]
    src = "\n".join([
        f"/* {name}: generated from the CasADi function {f.name()} by rslip.csource */",
        f"#define {name.upper()}_NC {max(len(c_slots), 1)}",
        f"static void {name}_hoist({hoist_params}, double* restrict c) {{",
        *hoist_lines, *slot_lines, "}",
        f"static inline __attribute__((always_inline)) void {name}({lane_args}) {{",
        *lane_lines, *store, "}", ""])
    return CFunction(name, src, len(c_slots), n_in, f.n_out(), in_sizes, out_sizes, frozenset(used_math), ops, trans)


def _is_literal(expr: str) -> bool:
    try:
        float(expr)
        return True
    except ValueError:
        return expr in ("NAN", "INFINITY", "(-INFINITY)")


def _hoisted(var: str, c_slots: dict) -> str:
    if var not in c_slots:
        c_slots[var] = len(c_slots)
    return f"c[{c_slots[var]}]"


def _subst_hoisted(op, args, c_slots) -> str:
    """The operation's C text with its hoisted (parameter-only) variable operands read from c[]."""
    texts = []
    for expr, pure in args:
        if pure and expr.startswith("v"):
            expr = _hoisted(expr, c_slots)
        texts.append(expr)
    if op in _BINARY:
        return _BINARY[op].format(a=texts[0], b=texts[1])
    if op in _UNARY:
        return _UNARY[op].format(a=texts[0])
    return f"{_MATH1[op]}({texts[0]})"
