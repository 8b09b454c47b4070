"""Run many independent chunks of work on every core, or on a Dask cluster, with resume.

A sweep is a list of chunks, each a picklable call ``fn(*args) -> dict of numpy arrays``.
:func:`run` executes the chunks not yet done, writes each result to a part file as soon as it
arrives (``<out>.parts/chunk-NNNNNN.npz``), shows a progress bar, and returns all results in
chunk order. With ``resume=True`` the part files of an interrupted run are reused (after
checking that they belong to the same sweep), so no chunk is lost or computed twice. The
sweep's metadata ``sweep.json`` (written atomically) holds the SHA-256 of every part: a part
that is missing, unreadable or altered is recomputed, never merged. Without ``resume`` an
existing part folder is refused rather than deleted. Ctrl-C ends a run with
:class:`Interrupted`, its finished parts kept; so does a worker process that dies (killed, out of
memory, a crash in compiled code), with :class:`WorkerDied` instead of the pool's own error.

Executors: ``workers=N`` local workers (default: every core) — processes, or threads with
``threads=True`` for chunks whose work runs in compiled code that releases the GIL (the batched
engine; no process start-up cost) — or ``scheduler=ADDRESS`` for a ``dask.distributed`` cluster
(``tcp://host:8786``, or a ``distributed.Client``).

Inside ``with shared_pool():`` every local process sweep (``workers`` left at its default) runs
on one pool of worker processes, started once: a run of many sweeps (``rslip reproduce``) then
starts, imports and warms its workers (compiled kernels, cached NLP solvers) once, not per sweep.

For tests: with the environment variable ``RSLIP_TEST_HOLD_AFTER=N`` a sweep holds after it has
written its N-th part (and its ``sweep.json``) until a signal ends it — Ctrl-C then raises
:class:`Interrupted` as usual — so a test can interrupt a sweep at a known point however loaded
the machine is. The hold gives up after 10 minutes and the sweep goes on.
"""
from __future__ import annotations

import contextlib
import contextvars
import hashlib
import io
import json
import logging
import multiprocessing as mp
import os
import shutil
import tempfile
import time
from collections.abc import Callable
from concurrent.futures import BrokenExecutor, ProcessPoolExecutor, ThreadPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm.auto import tqdm

log = logging.getLogger(__name__)

#: environment variable: hold a sweep after this many parts written, until a signal (tests only)
HOLD = "RSLIP_TEST_HOLD_AFTER"


@dataclass(frozen=True)
class Chunk:
    """One unit of work: ``fn(*args)`` returns a dict name → numpy array."""

    index: int
    fn: Callable
    args: tuple


def default_workers() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


class Interrupted(KeyboardInterrupt):
    """Ctrl-C during a sweep; ``parts`` is the folder holding the finished chunks (or None)."""

    def __init__(self, parts: Path | None, done: int, total: int):
        super().__init__(f"interrupted after {done} of {total} chunks")
        self.parts, self.done, self.total = parts, done, total


class WorkerDied(RuntimeError):
    """A worker process of a sweep died (killed, out of memory, a crash in compiled code), so its pool
    can run nothing more; ``parts`` is the folder holding the finished chunks (or None)."""

    def __init__(self, parts: Path | None, done: int, total: int):
        kept = f"; finished parts kept in {parts} (rerun with --resume)" if parts is not None else ""
        super().__init__(f"a worker process died (killed, out of memory or crashed) after {done} of {total} "
                         f"chunks{kept}")
        self.parts, self.done, self.total = parts, done, total


def _atomic_write(path: Path, data: bytes) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
    with os.fdopen(fd, "wb") as fh:
        fh.write(data)
    os.replace(tmp, path)  # atomic: a killed run leaves no half file


class PartStore:
    """Part files of one sweep, in ``<target>.parts/`` beside the final output, with the
    checksum of each part in ``sweep.json``."""

    def __init__(self, target: Path, key: str):
        self.dir = Path(str(target) + ".parts")
        self.key = key
        self.sums: dict[str, str] = {}
        self.rejected: list[str] = []

    @property
    def meta(self) -> Path:
        return self.dir / "sweep.json"

    def _path(self, index: int) -> Path:
        return self.dir / f"chunk-{index:06d}.npz"

    def open(self, resume: bool) -> set[int]:
        """Prepare the folder; returns the chunk indices already done and intact (resume only)."""
        if self.dir.exists() and resume:
            try:
                meta = json.loads(self.meta.read_text())
            except (OSError, ValueError):
                raise ValueError(f"--resume: {self.meta} is missing or unreadable; remove {self.dir} "
                                 "and run without --resume") from None
            if meta.get("key") != self.key:
                raise ValueError(f"--resume: {self.dir} belongs to a different sweep (other parameters or "
                                 "grid); remove it or run without --resume")
            self.sums = dict(meta.get("parts", {}))
            done = set()
            for p in sorted(self.dir.glob("chunk-*.npz")):
                if self.sums.get(p.name) == _sha256(p):
                    done.add(int(p.stem.split("-")[1]))
                else:
                    self.rejected.append(p.name)
                    log.warning("part %s does not match its checksum in %s: recomputed", p, self.meta)
            self.sums = {n: h for n, h in self.sums.items() if int(n[6:12]) in done}
            return done
        if self.dir.exists():
            raise ValueError(f"--out: {self.dir} holds the parts of an earlier run; continue it with --resume, "
                             "or remove the folder")
        self.dir.mkdir(parents=True)
        self._save_meta()
        return set()

    def _save_meta(self) -> None:
        _atomic_write(self.meta, json.dumps({"key": self.key, "parts": self.sums}, sort_keys=True).encode())

    def write(self, index: int, result: dict) -> None:
        buf = io.BytesIO()
        np.savez(buf, **result)
        data = buf.getvalue()
        path = self._path(index)
        _atomic_write(path, data)
        self.sums[path.name] = hashlib.sha256(data).hexdigest()
        self._save_meta()

    def read(self, index: int) -> dict:
        with np.load(self._path(index)) as z:
            return {k: z[k] for k in z.files}

    def remove(self) -> None:
        shutil.rmtree(self.dir, ignore_errors=True)


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def sweep_key(spec: dict) -> str:
    """A stable hash of a sweep's definition (parameters, grid, chunking)."""
    return hashlib.sha256(json.dumps(spec, sort_keys=True, default=str).encode()).hexdigest()


def _hold(written: int) -> None:
    """Wait for a signal once ``written`` parts reach ``$RSLIP_TEST_HOLD_AFTER`` (see the module docstring)."""
    n = os.environ.get(HOLD, "")
    if n.isdigit() and written == int(n):
        deadline = time.monotonic() + 600.0
        while time.monotonic() < deadline:
            time.sleep(0.05)  # SIGINT raises KeyboardInterrupt here; SIGKILL ends the process


def _call(fn, args):
    return fn(*args)


#: the pool of :func:`shared_pool` in effect, or None
_SHARED: contextvars.ContextVar[ProcessPoolExecutor | None] = contextvars.ContextVar("rslip_sweep_pool", default=None)


@contextlib.contextmanager
def shared_pool(workers: int | None = None):
    """A block in which local process sweeps share one pool of ``workers`` worker processes
    (default: every core), started once and shut down at the block's end. Sweeps that ask for
    threads, a Dask scheduler or their own ``workers`` keep their own executors. Yields the pool."""
    n = workers or default_workers()
    pool = ProcessPoolExecutor(max_workers=n, mp_context=mp.get_context("spawn"))
    token = _SHARED.set(pool)
    try:
        yield pool
    finally:
        _SHARED.reset(token)
        pool.shutdown(wait=True, cancel_futures=True)


def run(chunks: list[Chunk], *, store: PartStore | None = None, resume: bool = False, workers: int | None = None,
        scheduler=None, progress: bool = True, desc: str = "chunks", threads: bool = False) -> list[dict]:
    """Execute ``chunks``; returns their results in chunk order (see the module docstring)."""
    done = store.open(resume) if store is not None else set()
    todo = [c for c in chunks if c.index not in done]
    results: dict[int, dict] = {i: store.read(i) for i in done} if store is not None else {}
    bar = tqdm(total=len(chunks), initial=len(chunks) - len(todo), desc=desc, unit="chunk",
               disable=None if progress else True, leave=False)

    written = 0

    def finish(index, res):
        nonlocal written
        if store is not None:
            store.write(index, res)
            written += 1
        results[index] = res
        bar.update(1)
        _hold(written)

    try:
        if scheduler is not None:
            _run_dask(todo, scheduler, finish)
        else:
            n = workers or default_workers()
            shared = _SHARED.get() if workers is None and not threads else None
            if n <= 1 or len(todo) <= 1:
                for c in todo:
                    finish(c.index, c.fn(*c.args))
            else:
                pool = shared or (ThreadPoolExecutor(max_workers=n) if threads else
                                  ProcessPoolExecutor(max_workers=n, mp_context=mp.get_context("spawn")))
                futs = {}
                try:
                    futs = {pool.submit(_call, c.fn, c.args): c.index for c in todo}
                    for f in as_completed(futs):
                        finish(futs[f], f.result())
                finally:
                    if shared is None:
                        pool.shutdown(wait=True, cancel_futures=True)
                    else:        # the shared pool lives on: this sweep's queued chunks end here
                        for f in futs:
                            f.cancel()
    except KeyboardInterrupt:
        raise Interrupted(None if store is None else store.dir, len(results), len(chunks)) from None
    except BrokenExecutor:   # the pool is unusable: the shared one too, for every later sweep of its block
        raise WorkerDied(None if store is None else store.dir, len(results), len(chunks)) from None
    finally:
        bar.close()
    return [results[c.index] for c in chunks]


def _run_dask(todo: list[Chunk], scheduler, finish) -> None:
    from distributed import Client
    from distributed import as_completed as dask_completed

    client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
    try:
        futs = {client.submit(_call, c.fn, c.args, pure=False): c.index for c in todo}
        for f in dask_completed(list(futs)):
            finish(futs[f], f.result())
    finally:
        if client is not scheduler:
            client.close()
