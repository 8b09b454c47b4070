"""The legged kernel: one generated C loop that runs whole section-to-section steps of a legged model.

:func:`source` writes the kernel's C for a legged model (:mod:`rslip.legged`): each generated
function the multi-phase stride calls -- ``ode_<mode>`` and ``energy_<mode>`` per contact mode,
``liftoff_<leg>`` and ``touchdown_<leg>`` per leg (a non-conservative model's
``liftoff_rates_<mode>`` per mode with a stance leg), ``fall``, and ``section_<instance>``,
``section_<instance>_state`` and ``section_<instance>_coords`` per section instance -- translated
by :mod:`rslip.csource` (parameter-only subexpressions hoisted, computed once per cell), small
C dispatchers over modes, legs and sections, the guard plan of each mode
(:func:`rslip.phases.guard_plan`), the DOP853 tableau of :mod:`rslip.dop853`, and the C driver
``rslip/legged_kernel.c.in`` (package data: the C twin of :func:`rslip.phases.simulate`, with
the rules and status codes of :mod:`rslip.rules`). :func:`load` compiles it with the system C
compiler (cached by content hash in :func:`rslip.compiled.cache_dir`) and returns a
:class:`LeggedKernel`, or None without a compiler.

The kernel supports the contract of today's legged models exactly: every function with the
inputs (x, p) (``section_<instance>_state``: (s, E, p)) and the outputs the stride reads, every
subset of the legs a contact mode; conservative, or non-conservative (legs with dampers,
actuators, hip torques, clock-driven forces: derive/legs.py) with, as
:func:`rslip.phases.simulate`, the work W in the hybrid state (the energy balance E − E0 =
W − W0 instead of conservation; a damped leg's spring energy at its lift-off taken from W),
each touchdown checked per component of the landing leg's lift-off guard from
``liftoff_rates_<mode>`` (the axial force: ``spring_tension``, then the vertical ground force:
``ground_pull``), each clock-driven leg's clock restarted at its touchdown, and free sections (the
energy input unused). :func:`unsupported` names what a model declares beyond that (e.g. a function
the kernel does not know, an ODE with another input, a non-conservative model without W), and
:func:`source` refuses such a model with that message rather than compute something else.

No ``-ffast-math`` and no contraction into fused multiply-adds: every operation is IEEE double
arithmetic in the order written.
"""
from __future__ import annotations

import ctypes
import importlib.resources
import logging
import re
import subprocess

import casadi as ca
import numpy as np

from rslip import compiled, dop853
from rslip.csource import emit
from rslip.legged import LeggedModel
from rslip.phases import guard_plan
from rslip.rules import (
    AT_ZERO,
    EVENT_PRIORITY,
    LEG_GUARD_EPS,
    MAX_EVENTS,
    MAX_STANCE_TIME,
    MIN_STEP,
    TENSION_EPS,
    kernel_codes,
)

log = logging.getLogger(__name__)

#: the C driver, a template with @-delimited fields (package data of rslip)
DRIVER = "legged_kernel.c.in"
FLAGS = ("-O2", "-fPIC", "-shared", "-fno-math-errno", "-ffp-contract=off")
#: the status code of a cell whose section state its energy cannot reach (below the potential energy)
UNREACHABLE = -1
#: phase ends recorded per cell (its first section map's)
RECORDED = 16
#: phase ends that are not a guard's event (``HybridRun`` phases' ``ended_by``)
END_STALL, END_TIME = -2, -3
#: counters returned per run: trial steps, accepted steps, right-hand-side evaluations, crossings located
COUNTERS = ("trial_steps", "accepted_steps", "rhs_evaluations", "crossings_located")
#: function name prefixes of a legged model's contract that the kernel does not call (parameters'
#: helpers and the figures' leg geometry)
_NOT_CALLED = ("leg_", "scales", "relations", "groups", "solve_", "power_")
_F64 = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")
_I64 = np.ctypeslib.ndpointer(dtype=np.int64, flags="C_CONTIGUOUS")
_LL = ctypes.c_longlong
#: the ctypes argument types of ``<model>_run`` in the C driver, in its order (see the template)
ARGTYPES = [_LL, _F64, _F64, _F64, _F64, _LL, _I64, _LL, _LL, ctypes.c_double, ctypes.c_double, _I64,
            _I64, _I64, _I64, _I64, _I64, _F64, _F64, _F64, _F64, _I64, _I64, _F64, _I64]


class Unsupported(ValueError):
    """A legged model declares something the kernel does not compute (the message says what)."""


def template() -> str:
    """The C driver's text (:data:`DRIVER`), its fields unfilled."""
    return importlib.resources.files(__name__.rpartition(".")[0]).joinpath(DRIVER).read_text(encoding="utf-8")


def _signature(m: LeggedModel) -> dict[str, tuple[tuple[tuple[str, int], ...], tuple[int, ...]]]:
    """The functions the kernel calls: name -> ((input name, size), ...), (output sizes the kernel
    reads, in order; any further outputs are refused)."""
    nx, npar = m.nx, len(m.param_names)
    xp = (("x", nx), ("p", npar))
    out: dict = {}
    for mode in m.modes:
        out[f"ode_{mode.name}"] = (xp, (nx,))
        out[f"energy_{mode.name}"] = (xp, (1, 1, 1))
    for leg in m.legs:
        # a conservative leg's lift-off (guard, rate); a non-conservative one's (guard, its two
        # components), their rates per mode in liftoff_rates_<mode>
        out[f"liftoff_{leg.name}"] = (xp, (1, 1) if m.conservative else (1, 2))
        out[f"touchdown_{leg.name}"] = (xp, (1, 1, 1))
    if not m.conservative:
        for mode in m.modes:
            if mode.legs:
                out[f"liftoff_rates_{mode.name}"] = (xp, (2 * len(mode.legs), 2 * len(mode.legs)))
    out["fall"] = (xp, (1,))
    for s in m.sections:
        ns = len(s.coordinates)
        out[f"section_{s.name}"] = (xp, (1, 1))
        out[f"section_{s.name}_state"] = ((("s", ns), ("E", 1), ("p", npar)), (nx,))
        out[f"section_{s.name}_coords"] = (xp, (ns,))
    return out


def unsupported(m: LeggedModel) -> str | None:
    """Why the kernel cannot run the legged model ``m`` (one line), or None when it can (under
    :data:`rslip.compiled.BUILD_LOCK`: it reads the CasADi functions, which threads may be building)."""
    with compiled.BUILD_LOCK:
        return _unsupported(m)


def _unsupported(m: LeggedModel) -> str | None:
    if not isinstance(m, LeggedModel):
        return f"model {m.name} is not a legged model"
    if not m.conservative and "W" not in m.state_names:
        return f"model {m.name} is not conservative but has no work W in its hybrid state"
    for leg, i in m.clocks:
        if not (0 <= leg < len(m.legs) and 2 * m.nq + len(m.legs) <= i < m.nx and m.state_names[i] != "W"):
            return f"model {m.name}: the clock of leg {leg} is not a state entry after the feet (index {i})"
    masks = {sum(1 << i for i in mode.legs) for mode in m.modes}
    if masks != set(range(1 << len(m.legs))):
        return f"model {m.name}: every set of legs in stance must be a contact mode"
    sig = _signature(m)
    for name in m.functions:
        if name not in sig and not name.startswith(_NOT_CALLED):
            return f"model {m.name} declares {name}, which the legged kernel does not know"
    for name, (ins, outs) in sig.items():
        if name not in m.functions:
            return f"model {m.name} has no {name}"
        f = m.functions[name]
        got = tuple((f.name_in(i), f.nnz_in(i)) for i in range(f.n_in()))
        if got != ins:
            return (f"model {m.name}: {name} takes {', '.join(f'{a}[{k}]' for a, k in got)}; the legged kernel "
                    f"calls it with {', '.join(f'{a}[{k}]' for a, k in ins)}")
        sizes = tuple(f.size1_out(j) * f.size2_out(j) for j in range(f.n_out()))
        if sizes != outs:
            return f"model {m.name}: {name} has outputs of sizes {sizes}; the legged kernel reads {outs}"
    first = {s.section: s for s in reversed(m.sections)}
    for s in m.sections:
        if s.symmetric and len(s.coordinates) != len(first[s.section].coordinates):
            return f"model {m.name}: the instances of section {s.section} have different coordinates"
    return None


def _reduced(m: LeggedModel) -> list[tuple[str, str, ca.Function]]:
    """(C name, what it is, SX function with the one output the kernel reads) of each function."""
    x, p = ca.SX.sym("x", m.nx), ca.SX.sym("p", len(m.param_names))
    F = ca.Function
    out = []
    for k, mode in enumerate(m.modes):
        out.append((f"ode_m{k}", f"ode_{mode.name}", F(f"ode_m{k}", [x, p], [m.fn[f"ode_{mode.name}"](x, p)])))
        energy = m.fn[f"energy_{mode.name}"](x, p)[0]
        out.append((f"en_m{k}", f"energy_{mode.name}: E", F(f"en_m{k}", [x, p], [energy])))
    if not m.conservative:  # the touchdown checks per component: (guards, rates) of each mode's stance legs
        for k, mode in enumerate(m.modes):
            if mode.legs:
                g, r = m.fn[f"liftoff_rates_{mode.name}"](x, p)
                out.append((f"lc_m{k}", f"liftoff_rates_{mode.name}: guards, rates",
                            F(f"lc_m{k}", [x, p], [ca.vertcat(g, r)])))
    for i, leg in enumerate(m.legs):
        g, r = m.fn[f"liftoff_{leg.name}"](x, p)
        out.append((f"lg_{i}", f"liftoff_{leg.name}: guard", F(f"lg_{i}", [x, p], [g])))
        if m.conservative:
            out.append((f"lr_{i}", f"liftoff_{leg.name}: rate", F(f"lr_{i}", [x, p], [r])))
        g, _, foot = m.fn[f"touchdown_{leg.name}"](x, p)
        out.append((f"tg_{i}", f"touchdown_{leg.name}: guard", F(f"tg_{i}", [x, p], [g])))
        out.append((f"tf_{i}", f"touchdown_{leg.name}: foot", F(f"tf_{i}", [x, p], [foot])))
    out.append(("fall_g", "fall", F("fall_g", [x, p], [m.fn.fall(x, p)])))
    for j, s in enumerate(m.sections):
        sv, e = ca.SX.sym("s", len(s.coordinates)), ca.SX.sym("E")
        out.append((f"sg_{j}", f"section_{s.name}: guard", F(f"sg_{j}", [x, p], [m.fn[f"section_{s.name}"](x, p)[0]])))
        out.append((f"ss_{j}", f"section_{s.name}_state",
                    F(f"ss_{j}", [sv, e, p], [m.fn[f"section_{s.name}_state"](sv, e, p)], ["s", "E", "p"], ["x"])))
        out.append((f"sc_{j}", f"section_{s.name}_coords",
                    F(f"sc_{j}", [x, p], [m.fn[f"section_{s.name}_coords"](x, p)])))
    # csource hoists the inputs named p
    return [(name, what, F(name, f.sx_in(), [ca.densify(o) for o in f.call(f.sx_in())],
                           ["s", "E", "p"] if f.n_in() == 3 else ["x", "p"], ["out"])) for name, what, f in out]


def _switch(signature: str, cases: list[str], default: str) -> str:
    body = "\n".join(f"  case {k}: {c}" for k, c in enumerate(cases))
    return f"{signature} {{\n  switch (which) {{\n{body}\n  default: {default}\n  }}\n}}"


def _dispatch(m: LeggedModel) -> str:
    """The C dispatchers over modes, guards, legs and section instances."""
    nl, ns = len(m.legs), len(m.sections)
    H = "const double* p, const hoisted* hc"
    ode = _switch(f"static void ode(int which, const double* x, {H}, double* f)",
                  [f"ode_m{k}(x, p, hc->c_ode_m{k}, f); return;  /* {mode.name} */" for k, mode in enumerate(m.modes)],
                  "for (int i = 0; i < NX; ++i) f[i] = NAN;")
    en = _switch(f"static double energy(int which, const double* x, {H})",
                 [f"{{ double e; en_m{k}(x, p, hc->c_en_m{k}, &e); return e; }}" for k in range(len(m.modes))],
                 "return NAN;")
    cases = [f"{{ double g; lg_{i}(x, p, hc->c_lg_{i}, &g); return g; }}  /* liftoff_{leg.name} */"
             for i, leg in enumerate(m.legs)]
    cases += [f"{{ double g; tg_{i}(x, p, hc->c_tg_{i}, &g); return g; }}  /* touchdown_{leg.name} */"
              for i, leg in enumerate(m.legs)]
    cases += [f"{{ double g; sg_{j}(x, p, hc->c_sg_{j}, &g); return g; }}  /* section_{s.name} */"
              for j, s in enumerate(m.sections)]
    cases += ["{ double h; fall_g(x, p, hc->c_fall_g, &h); return LEG_EPS - h; }  /* fall: rises at the ground */"]
    assert len(cases) == 2 * nl + ns + 1
    guard = _switch(f"/* guard ids: G_LIFTOFF + leg, G_TOUCHDOWN + leg, G_SECTION + instance, G_FALL */\n"
                    f"static double guard_value(int which, const double* x, {H})", cases, "return NAN;")
    if m.conservative:
        rate = _switch(f"static double liftoff_rate(int which, const double* x, {H})",
                       [f"{{ double r; lr_{i}(x, p, hc->c_lr_{i}, &r); return r; }}" for i in range(nl)],
                       "return NAN;")
    else:  # per mode: its stance legs' guard components (2 per leg), then their rates
        rate = _switch(f"static void liftoff_components(int which, const double* x, {H}, double* out)",
                       [f"lc_m{k}(x, p, hc->c_lc_m{k}, out); return;  /* {mode.name} */" if mode.legs else "return;"
                        for k, mode in enumerate(m.modes)], "return;")
    foot = _switch(f"static double touchdown_foot(int which, const double* x, {H})",
                   [f"{{ double f; tf_{i}(x, p, hc->c_tf_{i}, &f); return f; }}" for i in range(nl)], "return NAN;")
    state = _switch(f"static void section_state(int which, const double* s, double e, {H}, double* x)",
                    [f"ss_{j}(s, &e, p, hc->c_ss_{j}, x); return;  /* {sec.name} */"
                     for j, sec in enumerate(m.sections)], "for (int i = 0; i < NX; ++i) x[i] = NAN;")
    coords = _switch(f"static void section_coords(int which, const double* x, {H}, double* s)",
                     [f"sc_{j}(x, p, hc->c_sc_{j}, s); return;" for j in range(ns)], "return;")
    return "\n\n".join((ode, en, guard, rate, foot, state, coords))


def _c_array(a) -> str:
    a = np.asarray(a)
    if a.ndim == 1:
        return "{" + ", ".join(repr(float(v)) if a.dtype.kind == "f" else str(int(v)) for v in a) + "}"
    return "{" + ", ".join(_c_array(row) for row in a) + "}"


def source(m: LeggedModel) -> str:
    """The kernel's C source for the legged model ``m``; :class:`Unsupported` when the kernel cannot
    run it (:func:`unsupported`)."""
    why = unsupported(m)
    if why is not None:
        raise Unsupported(why)
    fns = [(name, what, emit(f, name)) for name, what, f in _reduced(m)]
    nl, nsec = len(m.legs), len(m.sections)
    gid = {"liftoff": lambda i: i, "touchdown": lambda i: nl + i, "section": lambda j: 2 * nl + j,
           "fall": lambda _: 2 * nl + nsec}
    plans = [[gid[kind](index) for _, kind, index in guard_plan(m, mode, m.sections)] for mode in m.modes]
    ngmax = max(len(pl) for pl in plans)
    masks = [sum(1 << i for i in mode.legs) for mode in m.modes]
    of_mask = [masks.index(k) for k in range(1 << nl)]
    codes = kernel_codes()
    pri = [EVENT_PRIORITY[k] for k in ("liftoff", "touchdown", "section", "fall")]
    fields = {
        "NAME": m.name, "NX": m.nx, "NQ": m.nq, "NP": len(m.param_names), "NLEG": nl, "NSEC": nsec,
        "NMODE": len(m.modes), "NS_MAX": max(len(s.coordinates) for s in m.sections), "NGMAX": ngmax,
        "REC": RECORDED, "ST_UNREACHABLE": UNREACHABLE, **{k: codes[k] for k in
                                                           ("ST_OK", "ST_TENSION", "ST_SINGULAR", "ST_NO_LIFTOFF",
                                                            "ST_BACKWARD", "ST_GROUND")},
        "NONCONS": int(not m.conservative), "WORK": -1 if m.work is None else m.work,
        "CLOCK": _c_array(np.array([-1 if m.clock(i) is None else m.clock(i) for i in range(nl)])),
        "LEG_EPS": repr(LEG_GUARD_EPS), "TENSION_EPS": repr(TENSION_EPS), "AT_ZERO": repr(AT_ZERO),
        "MIN_STEP": repr(MIN_STEP), "MAX_TIME": repr(float(MAX_STANCE_TIME)), "MAX_EVENTS": MAX_EVENTS,
        "PRIORITY": ", ".join(map(str, pri)),
        "A": _c_array(dop853.A), "B": _c_array(dop853.B), "E3": _c_array(dop853.E3), "E5": _c_array(dop853.E5),
        "D": _c_array(dop853.D), "SAFETY": repr(dop853.SAFETY), "MIN_FACTOR": repr(dop853.MIN_FACTOR),
        "MAX_FACTOR": repr(dop853.MAX_FACTOR), "ERROR_EXPONENT": repr(dop853.ERROR_EXPONENT),
        "MODE_MASK": _c_array(np.array(masks)), "MODE_OF_MASK": _c_array(np.array(of_mask)),
        "MODE_NG": _c_array(np.array([len(pl) for pl in plans])),
        "MODE_GUARDS": _c_array(np.array([pl + [-1] * (ngmax - len(pl)) for pl in plans])),
        "SEC_MODE": _c_array(np.array([m.modes.index(s.mode) for s in m.sections])),
        "SEC_NS": _c_array(np.array([len(s.coordinates) for s in m.sections])),
        "SEC_FIXED": _c_array(np.array([m.state_names.index(s.energy_fixes) for s in m.sections])),
        "FUNCTIONS": "\n".join(f"/* {what} */\n{cf.source}" for _, what, cf in fns),
        "HOISTED": "\n".join(f"  double c_{name}[{name.upper()}_NC];" for name, _, _ in fns),
        "HOIST": "\n".join(f"  {name}_hoist(p, hc->c_{name});" for name, _, _ in fns),
        "DISPATCH": _dispatch(m),
    }
    src = template()
    for k, val in fields.items():
        src = src.replace(f"@{k}@", str(val))
    if re.search(r"@[A-Z_0-9]+@", src):
        raise RuntimeError("legged kernel template has unfilled fields")
    return src


class LeggedKernel:
    """The compiled legged kernel of one model, called through ctypes (releases the GIL)."""

    def __init__(self, m: LeggedModel, lib_path):
        self.model = m
        self.lib = ctypes.CDLL(str(lib_path))
        self.fn = getattr(self.lib, f"{m.name}_run")
        self.fn.argtypes = ARGTYPES
        self.fn.restype = ctypes.c_int
        self.ns_max = max(len(s.coordinates) for s in m.sections)

    def run(self, s, energy, p, scales, *, first: int, stop, crossings: int, cap: int, rtol: float, atol: float,
            threads: int = 1) -> dict:
        """Run every cell to its fall or ``cap`` section maps.

        Args:
            s: section coordinates of the first instance, shape (n, ns) (ns ≤ the widest section).
            energy: the system energy per cell, shape (n,); p: parameters per cell, shape (n, np).
            scales: per cell (time unit, length unit, m g times the length unit), shape (n, 3).
            first: the index in ``model.sections`` of the instance each map starts on.
            stop: per section instance, whether a map stops there, shape (n_sections,).
            crossings: a map returns at this crossing; cap: the most maps per cell.
            rtol, atol: DOP853 tolerances; threads: threads sharing one queue of cells.

        Returns a dict of arrays (the template's outputs): steps, status, maps, status1, end1, s1
        (n, ns), period1, dx1, err1, ends1 (n, :data:`RECORDED`), n_ends1, s_last (n, ns), and
        ``counters`` (:data:`COUNTERS`, summed).
        """
        n, ns = s.shape
        s0 = np.full((n, self.ns_max), np.nan)
        s0[:, :ns] = s
        energy = np.ascontiguousarray(energy, dtype=float)
        p = np.ascontiguousarray(p, dtype=float)
        scales = np.ascontiguousarray(scales, dtype=float)
        stop = np.ascontiguousarray(stop, dtype=np.int64)
        i64 = {k: np.zeros(n, dtype=np.int64) for k in ("steps", "status", "maps", "status1", "n_ends1")}
        i64["end1"] = np.full(n, -1, dtype=np.int64)
        f64 = {k: np.full(n, np.nan) for k in ("period1", "dx1", "err1")}
        s1, s_last = np.full((n, self.ns_max), np.nan), np.full((n, self.ns_max), np.nan)
        ends = np.zeros((n, RECORDED), dtype=np.int64)
        nxt = np.zeros(1, dtype=np.int64)
        counters = np.zeros((max(threads, 1), len(COUNTERS)), dtype=np.int64)

        def work(t):
            rc = self.fn(n, s0, energy, p, scales, int(first), stop, int(crossings), int(cap), float(rtol), float(atol),
                         nxt, i64["steps"], i64["status"], i64["maps"], i64["status1"], i64["end1"], s1,
                         f64["period1"], f64["dx1"], f64["err1"], ends, i64["n_ends1"], s_last, counters[t])
            if rc:
                raise RuntimeError(f"{self.model.name} legged kernel failed ({rc})")

        compiled.on_threads(work, threads)
        return {**i64, **f64, "s1": s1[:, :ns], "s_last": s_last[:, :ns], "ends1": ends,
                "counters": dict(zip(COUNTERS, (int(c) for c in counters.sum(axis=0))))}


@compiled.built_once
def load(m: LeggedModel) -> LeggedKernel | None:
    """The compiled kernel of the legged model ``m`` (built once, cached on disk), or None without a
    compiler (or when the build fails: logged). :class:`Unsupported` when the kernel cannot run it."""
    cc = compiled.compiler()
    if cc is None:
        return None
    src = source(m)
    try:
        lib = compiled.build_source(f"{m.name}_legged_kernel", src, cc, flags=FLAGS, libs=("-lm",))
    except (OSError, subprocess.SubprocessError) as e:
        err = getattr(e, "stderr", b"") or b""
        log.warning("building the %s legged kernel failed: %s %s", m.name, e, err.decode(errors="replace")[-2000:])
        return None
    return LeggedKernel(m, lib)
