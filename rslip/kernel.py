"""The stance kernel: one generated C loop that runs whole strides of many lanes per call.

:func:`source` writes the kernel's C for a model: the model's generated functions translated by
:mod:`rslip.csource` (parameter-only subexpressions hoisted, computed once per call), the
DOP853 stages of :mod:`rslip.dop853` unrolled with their non-zero coefficients, and the C driver
``rslip/stance_kernel.c.in`` (package data; step control, the stride's rules of :mod:`rslip.rules`
with its status codes, lift-off on the dense output, flight, the next stride). :func:`load`
compiles it with the system C compiler (cached by content hash in :func:`rslip.compiled.cache_dir`)
and returns a :class:`Kernel`, or None without a compiler.

Vector math: where the C library has vector versions (glibc's libmvec: sin, cos, exp, log, pow,
at most 4 ulp from the correctly rounded result), the stage evaluations of many lanes run as
vector instructions; otherwise the same code runs with scalar libm. No ``-ffast-math``: every
other operation is IEEE double arithmetic in the order written.
"""
from __future__ import annotations

import ctypes
import functools
import hashlib
import importlib.resources
import logging
import platform
import re
import subprocess
from pathlib import Path

import casadi as ca
import numpy as np

from rslip import compiled, dop853
from rslip.csource import emit
from rslip.model import Model
from rslip.rules import kernel_codes
from rslip.status import Status

log = logging.getLogger(__name__)

#: lanes per block (a multiple of 8: whole AVX-512 vectors)
LANES = 64
#: functions libmvec has had since glibc 2.22
VECTOR_MATH = ("sin", "cos", "exp", "log", "pow")
#: -fno-builtin-sin/cos: gcc would fuse sin and cos of one argument into a scalar sincos call,
#: which has no vector version, and the lane loops would stay scalar
FLAGS = ("-O3", "-fPIC", "-shared", "-fno-math-errno", "-fopenmp-simd", "-march=native",
         "-mprefer-vector-width=512", "-fno-builtin-sin", "-fno-builtin-cos")
SCALAR_FLAGS = ("-O3", "-fPIC", "-shared", "-fno-math-errno")
#: the C driver, a template with @-delimited fields (package data of rslip)
DRIVER = "stance_kernel.c.in"
#: the order of the kernel's settings vector (``cfg`` in the template)
CFG = ("rtol", "atol", "h0", "h_max", "t_max", "min_step", "leg_eps", "max_rate", "g", "tension_eps",
       "energy_scale")
_F64 = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")
_I64 = np.ctypeslib.ndpointer(dtype=np.int64, flags="C_CONTIGUOUS")
#: the ctypes argument types of ``<model>_run`` in the C driver, in its order: n, v, alpha0, beta,
#: p, cfg, cap, next (the shared queue counter), steps, status, alpha_next, v_next, stance_time,
#: flight_time, liftoff, energy_err, alpha_last, v_last, counters (contiguous float64 / int64 arrays)
ARGTYPES = [ctypes.c_longlong, _F64, _F64, _F64, _F64, _F64, ctypes.c_longlong, _I64, _I64, _I64,
            _F64, _F64, _F64, _F64, _F64, _F64, _F64, _F64, _I64]
#: counters returned per run: stances started, trial steps, accepted steps, lift-offs located, RHS evaluations
COUNTERS = ("stances", "trial_steps", "accepted_steps", "liftoffs_located", "rhs_evaluations")


def template() -> str:
    """The C driver's text (:data:`DRIVER`), its fields unfilled."""
    return importlib.resources.files(__name__.rpartition(".")[0]).joinpath(DRIVER).read_text(encoding="utf-8")


def _reduced(m: Model) -> dict[str, ca.Function]:
    """The model's functions as the kernel calls them (SX, one argument order, the outputs used);
    ``work``, ``tdguards`` (the components of the lift-off guard) and ``guardv`` (the guard's
    value alone) for a non-conservative model only (a conservative one's work is 0, its guard has
    one component and its kernel stays the code it was)."""
    x, p = ca.SX.sym("x", m.nx), ca.SX.sym("p", len(m.param_names))
    v, a, b = ca.SX.sym("v"), ca.SX.sym("alpha"), ca.SX.sym("beta")
    g, gd = m.fn.liftoff_guard(x, p)
    pos, vel = m.fn.com(x, p)
    F = ca.Function
    # a non-conservative model's touchdown checks read each component of its guard
    # (rslip.rules.touchdown_guards); a conservative one's, the guard itself
    extra = {} if m.conservative else {
        "work": F("work", [x, p], [m.fn.work(x, p)], ["x", "p"], ["W"]),
        "tdguards": F("tdguards", [x, p], [ca.densify(a) for a in m.fn.liftoff_guards(x, p)], ["x", "p"], ["g", "gd"]),
        # the trial steps read the guard's value only: its rate (both components') costs twice an ODE call
        "guardv": F("guardv", [x, p], [g], ["x", "p"], ["g"])}
    return {"ode": F("ode", [x, p], [m.fn.stance_ode(x, p)], ["x", "p"], ["xdot"]),
            "guard": F("guard", [x, p], [g, gd], ["x", "p"], ["g", "gd"]),
            "leg_guard": F("leg_guard", [x, p], [ca.densify(m.fn.leg_guard(x, p))], ["x", "p"], ["leg"]),
            "com": F("com", [x, p], [ca.densify(pos), ca.densify(vel)], ["x", "p"], ["pos", "vel"]),
            "energy": F("energy", [x, p], [m.fn.energy(x, p)[0]], ["x", "p"], ["E"]),
            "contact": F("contact", [x, p], [ca.densify(m.fn.contact(x, p))], ["x", "p"], ["xc"]),
            "td": F("td", [v, a, b, p], [m.fn.touchdown(v, a, b, p)], ["v", "alpha", "beta", "p"], ["x"]),
            "htd": F("htd", [b, p], [m.fn.touchdown_height(b, p)], ["beta", "p"], ["z"]), **extra}


def _lin(coefs, term) -> str:
    """sum of c * term(j) over the non-zero c, as C (coefficients printed exactly)."""
    parts = [f"{float(c)!r} * {term(j)}" for j, c in enumerate(coefs) if c != 0]
    return "(" + " + ".join(parts) + ")" if parts else "0.0"


def _stages(nx: int, value_guard: bool = False) -> str:
    """The trial step of lanes [0, nv) as C: stages 1–11, the 8th-order solution, the error norm;
    the guard at the new state by ``guardv`` (its value only) when ``value_guard``, else by
    ``guard`` (value and rate; a conservative model's code as it was)."""
    A, B, E3, E5 = dop853.A, dop853.B, dop853.E3, dop853.E5
    out = ["int k;"]
    for s in range(1, dop853.N_STAGES):
        body = [f"y[{i}] = b->X[{i}][k] + b->HS[k] * {_lin(A[s, :s], lambda j: f'b->K[{j}][{i}][k]')};"
                for i in range(nx)]
        body += ["ode(y, p, hc->c_ode, f);"] + [f"b->K[{s}][{i}][k] = f[{i}];" for i in range(nx)]
        out += ["#pragma GCC ivdep", "for (k = 0; k < nv; ++k) {", "  double y[NX], f[NX];",
                *("  " + line for line in body), "}"]
    body = [f"yn[{i}] = b->X[{i}][k] + b->HS[k] * {_lin(B, lambda j: f'b->K[{j}][{i}][k]')};" for i in range(nx)]
    body += ["ode(yn, p, hc->c_ode, f);"] + [f"b->K[12][{i}][k] = f[{i}];" for i in range(nx)]
    for i in range(nx):
        body += [f"sc = atol + rtol * fmax(fabs(b->X[{i}][k]), fabs(yn[{i}]));",
                 f"e = {_lin(E5, lambda j: f'b->K[{j}][{i}][k]')} / sc; n5 += e * e;",
                 f"e = {_lin(E3, lambda j: f'b->K[{j}][{i}][k]')} / sc; n3 += e * e;"]
    body += ["b->ERR[k] = (n5 == 0.0 && n3 == 0.0) ? 0.0 : fabs(b->HS[k]) * n5 / sqrt((n5 + 0.01 * n3) * NX);",
             "guardv(yn, p, hc->c_guardv, gr);" if value_guard else "guard(yn, p, hc->c_guard, gr, gr + 1);",
             "b->GN[k] = gr[0];",
             "leg_guard(yn, p, hc->c_leg, leg);", "lm = leg[0];",
             "for (int j = 1; j < NL; ++j) lm = fmin(lm, leg[j]);", "b->LEGN[k] = lm;"]
    body += [f"b->XN[{i}][k] = yn[{i}];" for i in range(nx)]
    out += ["#pragma GCC ivdep", "for (k = 0; k < nv; ++k) {",
            "  double yn[NX], f[NX], gr[2], leg[NL], sc, e, n5 = 0.0, n3 = 0.0, lm;",
            *("  " + line for line in body), "}"]
    return "\n  ".join(out)


def _extra_stages(nx: int) -> str:
    """The dense output's three extra stages for one lane (scalar C)."""
    A = dop853.A
    out = []
    for s in range(dop853.N_STAGES + 1, dop853.N_STAGES_EXTENDED):
        out.append("{ double y[NX];")
        out += [f"  y[{i}] = y0[{i}] + hs * {_lin(A[s, :s], lambda j: f'K[{j}][{i}]')};" for i in range(nx)]
        out.append(f"  ode(y, p, hc.c_ode, K[{s}]); }}")
    return "\n          ".join(out)


def _restep(nx: int) -> str:
    """One DOP853 step of one lane (scalar C): the 8th-order solution only."""
    A, B = dop853.A, dop853.B
    out = ["static void restep(const double* y0, const double* f0, double h, const double* p, const hoisted* hc,",
           "                   double* yn) {", "  double K[12][NX], y[NX];", "  int i;",
           "  for (i = 0; i < NX; ++i) K[0][i] = f0[i];"]
    for s in range(1, dop853.N_STAGES):
        out += [f"  y[{i}] = y0[{i}] + h * {_lin(A[s, :s], lambda j: f'K[{j}][{i}]')};" for i in range(nx)]
        out.append(f"  ode(y, p, hc->c_ode, K[{s}]);")
    out += [f"  yn[{i}] = y0[{i}] + h * {_lin(B, lambda j: f'K[{j}][{i}]')};" for i in range(nx)]
    return "\n".join(out + ["}"])


def _dense_d() -> str:
    return "\n            ".join(f"F[{3 + r}][i] = hs * {_lin(dop853.D[r], lambda j: f'K[{j}][i]')};"
                                for r in range(dop853.D.shape[0]))


@functools.cache
def source(m: Model, vector_math: bool = True) -> tuple[str, dict]:
    """The kernel's C source for model ``m`` and facts about it (operation counts per RHS call)."""
    fns = {k: emit(f, k) for k, f in _reduced(m).items()}
    nl = fns["leg_guard"].out_sizes[0]
    ng = fns["tdguards"].out_sizes[0] if "tdguards" in fns else 1
    used = set().union(*(fns[k].math_functions for k in ("ode", "guard", "leg_guard")))
    decls = "\n".join(f"extern double {f}(double{', double' if f == 'pow' else ''}) "
                      f'__attribute__((__simd__("notinbranch"), __const__));'
                      for f in VECTOR_MATH if vector_math and f in used)
    codes = kernel_codes()
    fields = {"MATH_DECLS": decls, "NX": m.nx, "NQ": m.nq, "NL": nl, "NG": ng, "W": LANES,
              "CONSERVATIVE": int(m.conservative),
              "FUNCTIONS": "\n".join(fns[k].source for k in fns), "STAGES": _stages(m.nx, "guardv" in fns),
              "EXTRA_STAGES": _extra_stages(m.nx), "RESTEP": _restep(m.nx), "DENSE_D": _dense_d(), "NAME": m.name,
              "MAX_FACTOR": repr(dop853.MAX_FACTOR), "MIN_FACTOR": repr(dop853.MIN_FACTOR),
              "SAFETY": repr(dop853.SAFETY), "ERROR_EXPONENT": repr(dop853.ERROR_EXPONENT), **codes}
    src = template()
    for k, val in fields.items():
        src = src.replace(f"@{k}@", str(val))
    if re.search(r"@[A-Z_]+@", src):
        raise RuntimeError("kernel template has unfilled fields")
    facts = {"rhs_operations": fns["ode"].operations, "rhs_transcendentals": fns["ode"].transcendentals,
             "rhs_hoisted_values": fns["ode"].n_hoisted, "vector_math": sorted(used & set(VECTOR_MATH))
             if vector_math else []}
    return src, facts


def _host_tag() -> str:
    """The CPU the code is built for (-march=native): machine and instruction-set flags."""
    flags = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("flags"):
                flags = line
                break
    except OSError:
        pass
    return platform.machine() + hashlib.sha256(flags.encode()).hexdigest()[:16]


class Kernel:
    """The compiled stance kernel of one model, called through ctypes (releases the GIL).

    Attributes: ``facts`` (operation counts, vector math used), ``vectorised`` (bool).
    """

    def __init__(self, m: Model, lib_path: Path, facts: dict, vectorised: bool):
        self.model = m
        self.lib = ctypes.CDLL(str(lib_path))
        self.fn = getattr(self.lib, f"{m.name}_run")
        self.fn.argtypes = ARGTYPES
        self.fn.restype = ctypes.c_int
        self.facts, self.vectorised = facts, vectorised

    def run(self, v, alpha, beta, p, cfg, cap: int, *, threads: int = 1) -> dict:
        """Run every cell (arrays v, alpha, beta of shape (n,), rad) to its fall or ``cap`` strides.

        Returns a dict of arrays (n,): steps, status, alpha_next, v_next, stance_time,
        flight_time, energy_err, alpha_last, v_last; liftoff (n, 4); and ``counters`` (the
        :data:`COUNTERS`, summed). The first stride's outputs are alpha_next, v_next (the next
        touchdown speed), the times, liftoff and energy_err; alpha_last and v_last are the last
        touchdown reached (v_last = v for a conservative model, which keeps its speed; a
        non-conservative one carries the landing speed from stride to stride). ``threads``
        threads share one queue of cells.
        """
        n = v.size
        v, alpha, beta = (np.ascontiguousarray(a, dtype=float) for a in (v, alpha, beta))
        p, cfg = np.ascontiguousarray(p, dtype=float), np.ascontiguousarray(cfg, dtype=float)
        out = {"steps": np.zeros(n, dtype=np.int64), "status": np.full(n, Status.OK, dtype=np.int64),
               "alpha_next": np.full(n, np.nan), "stance_time": np.full(n, np.nan),
               "flight_time": np.full(n, np.nan), "liftoff": np.full((n, 4), np.nan),
               "energy_err": np.full(n, np.nan), "alpha_last": alpha.copy(), "v_next": np.full(n, np.nan),
               "v_last": v.copy()}
        nxt = np.zeros(1, dtype=np.int64)
        counters = np.zeros((max(threads, 1), len(COUNTERS)), dtype=np.int64)

        def work(t):
            rc = self.fn(n, v, alpha, beta, p, cfg, cap, nxt, out["steps"], out["status"], out["alpha_next"],
                         out["v_next"], out["stance_time"], out["flight_time"], out["liftoff"], out["energy_err"],
                         out["alpha_last"], out["v_last"], counters[t])
            if rc:
                raise RuntimeError(f"{self.model.name} stance kernel failed ({rc})")

        compiled.on_threads(work, threads)
        out["counters"] = dict(zip(COUNTERS, (int(c) for c in counters.sum(axis=0))))
        return out


@compiled.built_once
def load(m: Model) -> Kernel | None:
    """The compiled kernel of model ``m`` (built once, cached on disk), or None without a compiler."""
    cc = compiled.compiler()
    if cc is None:
        return None
    for vector in (True, False):
        src, facts = source(m, vector)
        try:
            lib = compiled.build_source(f"{m.name}_stance_kernel", src, cc,
                                        flags=FLAGS if vector else SCALAR_FLAGS,
                                        libs=("-lmvec", "-lm") if vector and facts["vector_math"] else ("-lm",),
                                        tag=_host_tag() if vector else "")
            return Kernel(m, lib, facts, vector and bool(facts["vector_math"]))
        except (OSError, subprocess.SubprocessError) as e:
            err = getattr(e, "stderr", b"") or b""
            log.warning("building the %s stance kernel (%s) failed: %s %s", m.name,
                        "vector math" if vector else "scalar", e, err.decode(errors="replace")[-2000:])
    return None
