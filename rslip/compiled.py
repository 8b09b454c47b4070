"""Compile CasADi functions to native code with the system C compiler, cached by content hash.

``native(f)`` returns a callable with the same inputs and outputs as the casadi.Function ``f``
(dense float64 numpy arrays in, dense arrays out, in CasADi's column-major layout), backed by
CasADi's generated C compiled with ``cc``/``gcc`` and loaded with ctypes. The shared object is
cached under ``$RSLIP_CACHE`` (default ``~/.cache/rslip``) by the SHA-256 of the C source and
flags, so a changed model recompiles and an unchanged one loads in milliseconds. When no
compiler is found, or ``RSLIP_NO_COMPILE=1``, the interpreted casadi.Function is used instead
(same results, slower).
"""
from __future__ import annotations

import ctypes
import functools
import hashlib
import logging
import os
import shutil
import subprocess
import tempfile
import threading
from pathlib import Path

import casadi as ca
import numpy as np

log = logging.getLogger(__name__)
CFLAGS = ("-O3", "-fPIC", "-shared", "-fno-math-errno")


def cache_dir() -> Path:
    """The folder of the compiled libraries: ``$RSLIP_CACHE``, default ``~/.cache/rslip``."""
    return Path(os.environ.get("RSLIP_CACHE", Path.home() / ".cache" / __name__.partition(".")[0]))


def compiler() -> str | None:
    """The C compiler to use, or None (then functions run interpreted)."""
    if os.environ.get("RSLIP_NO_COMPILE", "") not in ("", "0"):
        return None
    return os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")


def _dense(f: ca.Function) -> ca.Function:
    """The same function with dense inputs and outputs (codegen keeps structural zeros out)."""
    ins = [ca.SX.sym(f.name_in(i), f.size_in(i)) for i in range(f.n_in())] if f.is_a("SXFunction") else \
        [ca.MX.sym(f.name_in(i), f.size_in(i)) for i in range(f.n_in())]
    outs = f(*ins)
    outs = outs if isinstance(outs, (list, tuple)) else [outs]  # type: ignore[assignment]  # stub: __call__ -> DM
    return ca.Function(f.name(), ins, [ca.densify(o) for o in outs], f.name_in(), f.name_out())


class _Interpreted:
    """Fallback: the casadi.Function itself, with numpy outputs."""

    def __init__(self, f: ca.Function):
        self.f = f
        self.shapes = [f.size_out(i) for i in range(f.n_out())]
        self.native = False

    def __call__(self, *args):
        out = self.f.call([np.asarray(a, dtype=float) for a in args])
        return [np.asarray(o, dtype=float).reshape(s, order="F") for o, s in zip(out, self.shapes)]


class Native:
    """A casadi.Function compiled to a shared object and called through ctypes.

    Work buffers are per thread, so one object may be shared by threads: each thread's inputs
    are copied into its own fixed buffers, whose addresses are set up once, and its outputs
    copied out of them (a call allocates only the arrays it returns).
    Call with one array per input (any shape with the right number of elements, column-major
    as CasADi); returns a list of float64 arrays shaped like the outputs.
    """

    native = True

    def __init__(self, f: ca.Function, lib_path: Path):
        self.f = f
        self.lib = ctypes.CDLL(str(lib_path))
        self.fn = getattr(self.lib, f.name())
        self.fn.restype = ctypes.c_int
        self.n_in, self.n_out = f.n_in(), f.n_out()
        self.in_sizes = [f.nnz_in(i) for i in range(self.n_in)]
        self.shapes = [f.size_out(i) for i in range(self.n_out)]
        self._local = threading.local()

    def _buffers(self):
        b = getattr(self._local, "buffers", None)
        if b is None:
            f = self.f
            iw, w = np.zeros(max(f.sz_iw(), 1), dtype=np.int64), np.zeros(max(f.sz_w(), 1))
            ins = [np.zeros(n) for n in self.in_sizes]
            outs = [np.zeros(s[0] * s[1]) for s in self.shapes]
            arg, res = (ctypes.c_void_p * max(f.sz_arg(), 1))(), (ctypes.c_void_p * max(f.sz_res(), 1))()
            for i, a in enumerate(ins):
                arg[i] = a.ctypes.data
            for i, o in enumerate(outs):
                res[i] = o.ctypes.data
            b = (arg, res, ctypes.c_void_p(iw.ctypes.data), ctypes.c_void_p(w.ctypes.data), ins, outs, iw, w)
            self._local.buffers = b
        return b

    def __call__(self, *args):
        if len(args) != self.n_in:
            raise ValueError(f"{self.f.name()} takes {self.n_in} inputs, got {len(args)}")
        arg, res, c_iw, c_w, ins, outs, _, _ = self._buffers()
        for i, a in enumerate(args):
            a = np.asarray(a, dtype=float)
            if a.size != self.in_sizes[i]:
                raise ValueError(f"{self.f.name()}: input {self.f.name_in(i)} needs {self.in_sizes[i]} values, "
                                 f"got {a.size}")
            ins[i][:] = a.ravel(order="F")  # column-major, as CasADi
        if self.fn(arg, res, c_iw, c_w, 0) != 0:
            raise RuntimeError(f"native {self.f.name()} failed")
        return [o.reshape(s, order="F").copy(order="F") for o, s in zip(outs, self.shapes)]


def build_source(name: str, source: str, cc: str, *, flags=CFLAGS, libs=("-lm",), tag: str = "") -> Path:
    """Compile the C ``source`` to a shared object, cached under :func:`cache_dir` by the SHA-256
    of the source, the compiler, the flags, the libraries and ``tag`` (e.g. the host's CPU for
    ``-march=native``). Raises OSError or subprocess.SubprocessError when the build fails."""
    src = source.encode()
    key = hashlib.sha256(src + " ".join((cc, *flags, *libs, tag)).encode()).hexdigest()[:24]
    out = cache_dir() / f"{name}-{key}.so"
    if out.exists():
        return out
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        src_path, tmp_so = Path(tmp) / f"{name}.c", Path(tmp) / "lib.so"
        src_path.write_bytes(src)
        res = subprocess.run([cc, *flags, str(src_path), "-o", str(tmp_so), *libs], capture_output=True,
                             timeout=600)
        if res.returncode != 0:
            raise subprocess.CalledProcessError(res.returncode, cc, res.stdout, res.stderr)
        fd, part = tempfile.mkstemp(dir=out.parent, suffix=".part")
        os.close(fd)
        shutil.copyfile(tmp_so, part)
        os.replace(part, out)  # atomic: concurrent builders never see a half-written file
    return out


def _build(f: ca.Function, cc: str, extra: str = "") -> Path:
    with tempfile.TemporaryDirectory() as tmp:
        cg = ca.CodeGenerator(f"{f.name()}.c", {"with_header": False, "casadi_int": "long long int"})
        cg.add(f)
        src_path = Path(cg.generate(tmp + os.sep))
        source = src_path.read_text() + extra
    return build_source(f"{f.name()}{'-batch' if extra else ''}", source, cc)


#: CasADi's symbolic graph construction is not thread-safe: builds take this lock
#:
#: :meta hide-value:
BUILD_LOCK = threading.RLock()


def built_once(fn=None, *, maxsize: int | None = None):
    """Decorate a builder: its result is cached per arguments, and built under :data:`BUILD_LOCK`
    (so threads that ask at once build it once, and never build CasADi graphs concurrently).
    ``@built_once(maxsize=N)`` keeps only the N most recently used results."""
    if fn is None:
        return functools.partial(built_once, maxsize=maxsize)
    cached = functools.lru_cache(maxsize=maxsize)(fn)

    @functools.wraps(fn)
    def build(*args):
        with BUILD_LOCK:
            return cached(*args)

    build.cache_clear = cached.cache_clear  # type: ignore[attr-defined]  # a function attribute
    build.cache_info = cached.cache_info  # type: ignore[attr-defined]
    return build


@built_once(maxsize=256)
def mapped(f: ca.Function, n: int) -> ca.Function:
    """``f.map(n)``: ``f`` evaluated on n columns at once, built once per function and size under
    :data:`BUILD_LOCK` (keyed by the function object, so a model's functions map once)."""
    return f.map(int(n))


def native(f: ca.Function):
    """``f`` compiled and loaded (the library cached on disk), or interpreted when no compiler is
    available."""
    with BUILD_LOCK:
        return _load(_dense(f), Native, _Interpreted)


def _load(f: ca.Function, compiled, interpreted, driver: str = ""):
    """``compiled(f, library)`` from a cached build, or ``interpreted(f)`` without a compiler."""
    cc = compiler()
    if cc is None:
        return interpreted(f)
    try:
        return compiled(f, _build(f, cc, extra=driver))
    except (OSError, subprocess.SubprocessError) as e:
        log.warning("compiling %s failed (%s); running it interpreted", f.name(), e)
        return interpreted(f)


_DRIVER = r"""
/* rslip batch driver: evaluate the CasADi function {name} for n lanes. Input i of lane k is
   in[i] + k * in_stride[i] (stride 0: shared by all lanes); output j of lane k is
   out[j] + k * out_stride[j]. */
int {name}_batch(long long n, const double** in, const long long* in_stride,
                 double** out, const long long* out_stride, long long* iw, double* w) {{
  const double* arg[{sz_arg}] = {{0}};
  double* res[{sz_res}] = {{0}};
  long long k;
  int i;
  for (k = 0; k < n; ++k) {{
    for (i = 0; i < {n_in}; ++i) arg[i] = in[i] + k * in_stride[i];
    for (i = 0; i < {n_out}; ++i) res[i] = out[i] + k * out_stride[i];
    if ({name}(arg, res, iw, w, 0)) return 1;
  }}
  return 0;
}}
"""


class _InterpretedBatch:
    """Fallback for :func:`batched`: the casadi.Function evaluated on column-stacked inputs."""

    native = False

    def __init__(self, f: ca.Function):
        self.f = f
        self.in_sizes = [f.nnz_in(i) for i in range(f.n_in())]
        self.out_sizes = [f.nnz_out(i) for i in range(f.n_out())]

    def __call__(self, n, *args):
        cols = []
        for a, m in zip(args, self.in_sizes):
            a = np.asarray(a, dtype=float)
            shared = a.ndim == 1 and a.size == m  # the same rule as NativeBatch
            cols.append(np.tile(a.reshape(m, 1), (1, n)) if shared else a.reshape(n, m).T)
        with BUILD_LOCK:  # casadi graph construction and evaluation here are not thread-safe
            fm = mapped(self.f, n) if n > 1 else self.f
            out = fm.call(cols)
        return [np.asarray(o, dtype=float).reshape(m, n).T.copy() for o, m in zip(out, self.out_sizes)]


class NativeBatch:
    """A casadi.Function evaluated over n lanes by a compiled C loop (no Python per lane).

    Call as ``fb(n, *inputs)``: each input is either an (n, nnz) C-contiguous array (one row per
    lane) or a 1-D array of nnz values shared by every lane. Returns one (n, nnz) array per
    output. Matrices are flattened column-major, as in CasADi.
    """

    native = True

    def __init__(self, f: ca.Function, lib_path: Path):
        self.f = f
        self.lib = ctypes.CDLL(str(lib_path))
        self.fn = getattr(self.lib, f.name() + "_batch")
        self.fn.restype = ctypes.c_int
        self.n_in, self.n_out = f.n_in(), f.n_out()
        self.in_sizes = [f.nnz_in(i) for i in range(self.n_in)]
        self.out_sizes = [f.nnz_out(i) for i in range(self.n_out)]
        self.sz_iw, self.sz_w = max(f.sz_iw(), 1), max(f.sz_w(), 1)
        self._out_stride = np.array(self.out_sizes, dtype=np.int64)

    def __call__(self, n: int, *args):
        # everything a call writes is allocated here, so threads may share this object
        c_in = (ctypes.c_void_p * self.n_in)()
        c_out = (ctypes.c_void_p * self.n_out)()
        in_stride = np.zeros(self.n_in, dtype=np.int64)
        keep = []
        for i, (a, m) in enumerate(zip(args, self.in_sizes)):
            a = np.ascontiguousarray(a, dtype=float)
            if a.ndim == 1 and a.size == m:
                in_stride[i] = 0
            elif a.size == n * m:
                in_stride[i] = m
            else:
                raise ValueError(f"{self.f.name()}: input {self.f.name_in(i)} needs {m} or {n}x{m} values, "
                                 f"got shape {a.shape}")
            keep.append(a)
            c_in[i] = a.ctypes.data
        outs = [np.empty((n, m)) for m in self.out_sizes]
        for j, o in enumerate(outs):
            c_out[j] = o.ctypes.data
        iw, w = np.zeros(self.sz_iw, dtype=np.int64), np.zeros(self.sz_w)
        if n and self.fn(ctypes.c_longlong(n), c_in, in_stride.ctypes.data_as(ctypes.c_void_p),
                         c_out, self._out_stride.ctypes.data_as(ctypes.c_void_p),
                         iw.ctypes.data_as(ctypes.c_void_p), w.ctypes.data_as(ctypes.c_void_p)):
            raise RuntimeError(f"native {self.f.name()} failed")
        return outs


def batched(f: ca.Function):
    """``f`` evaluated over many lanes per call: compiled C loop (the library cached on disk) or
    interpreted map."""
    with BUILD_LOCK:
        f = _dense(f)
        driver = _DRIVER.format(name=f.name(), sz_arg=max(f.sz_arg(), 1), sz_res=max(f.sz_res(), 1),
                                n_in=f.n_in(), n_out=f.n_out())
        return _load(f, NativeBatch, _InterpretedBatch, driver)


def cores() -> int:
    """The cores this process may run on (its CPU affinity, else the machine's count): the default
    number of threads of the batched engines."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def on_threads(work, threads: int) -> None:
    """Run ``work(t)`` for t = 0 … threads − 1, each on its own thread (one call in this thread
    when ``threads`` ≤ 1); the first exception of any thread is re-raised here, after all have
    finished. For compiled calls that release the GIL (each ``t`` owns its buffers and counters)."""
    if threads <= 1:
        work(0)
        return
    errors: list[Exception] = []

    def guarded(t):
        try:
            work(t)
        except Exception as e:  # re-raised below, in the caller's thread
            errors.append(e)

    pool = [threading.Thread(target=guarded, args=(t,)) for t in range(threads)]
    for th in pool:
        th.start()
    for th in pool:
        th.join()
    if errors:
        raise errors[0]
