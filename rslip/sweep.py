"""Run many independent chunks of work on every core, or on a Dask cluster, with resume.

A sweep is a list of chunks, each a picklable call ``fn(*args) -> dict of numpy arrays``.
:func:`run` executes the chunks not yet done, writes each result to a part file as soon as it
arrives (``<out>.parts/chunk-NNNNNN.npz``), shows a progress bar, and returns all results in
chunk order. With ``resume=True`` the part files of an interrupted run are reused (after
checking that they belong to the same sweep), so no chunk is lost or computed twice.

Executors: ``workers=N`` local workers (default: every core) — processes, or threads with
``threads=True`` for chunks whose work runs in compiled code that releases the GIL (the batched
engine; no process start-up cost) — or ``scheduler=ADDRESS`` for a ``dask.distributed`` cluster
(``tcp://host:8786``, or a ``distributed.Client``).
"""
from __future__ import annotations

import hashlib
import json
import logging
import os
import shutil
import tempfile
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import multiprocessing as mp
import numpy as np
from tqdm.auto import tqdm

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Chunk:
    """One unit of work: ``fn(*args)`` returns a dict name → numpy array."""

    index: int
    fn: Callable
    args: tuple


def default_workers() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


class PartStore:
    """Part files of one sweep, in ``<target>.parts/`` beside the final output."""

    def __init__(self, target: Path, key: str):
        self.dir = Path(str(target) + ".parts")
        self.key = key

    def open(self, resume: bool) -> set[int]:
        """Prepare the folder; returns the chunk indices already done (resume only)."""
        meta = self.dir / "sweep.json"
        if self.dir.exists() and resume:
            if not meta.exists() or json.loads(meta.read_text()).get("key") != self.key:
                raise ValueError(f"--resume: {self.dir} belongs to a different sweep (other parameters or "
                                 "grid); remove it or run without --resume")
            return {int(p.stem.split("-")[1]) for p in self.dir.glob("chunk-*.npz")}
        if self.dir.exists():
            shutil.rmtree(self.dir)
        self.dir.mkdir(parents=True)
        meta.write_text(json.dumps({"key": self.key}))
        return set()

    def write(self, index: int, result: dict) -> None:
        fd, tmp = tempfile.mkstemp(dir=self.dir, suffix=".tmp")
        with os.fdopen(fd, "wb") as fh:
            np.savez(fh, **result)
        os.replace(tmp, self.dir / f"chunk-{index:06d}.npz")  # atomic: a killed run leaves no half file

    def read(self, index: int) -> dict:
        with np.load(self.dir / f"chunk-{index:06d}.npz") as z:
            return {k: z[k] for k in z.files}

    def remove(self) -> None:
        shutil.rmtree(self.dir, ignore_errors=True)


def sweep_key(spec: dict) -> str:
    """A stable hash of a sweep's definition (parameters, grid, chunking)."""
    return hashlib.sha256(json.dumps(spec, sort_keys=True, default=str).encode()).hexdigest()


def _call(fn, args):
    return fn(*args)


def run(chunks: list[Chunk], *, store: PartStore | None = None, resume: bool = False, workers: int | None = None,
        scheduler=None, progress: bool = True, desc: str = "chunks", threads: bool = False) -> list[dict]:
    """Execute ``chunks``; returns their results in chunk order (see the module docstring)."""
    done = store.open(resume) if store is not None else set()
    todo = [c for c in chunks if c.index not in done]
    results: dict[int, dict] = {i: store.read(i) for i in done} if store is not None else {}
    bar = tqdm(total=len(chunks), initial=len(chunks) - len(todo), desc=desc, unit="chunk",
               disable=None if progress else True, leave=False)

    def finish(index, res):
        if store is not None:
            store.write(index, res)
        results[index] = res
        bar.update(1)

    try:
        if scheduler is not None:
            _run_dask(todo, scheduler, finish)
        else:
            n = workers or default_workers()
            if n <= 1 or len(todo) <= 1:
                for c in todo:
                    finish(c.index, c.fn(*c.args))
            else:
                pool_cm = (ThreadPoolExecutor(max_workers=n) if threads else
                           ProcessPoolExecutor(max_workers=n, mp_context=mp.get_context("spawn")))
                with pool_cm as pool:
                    futs = {pool.submit(_call, c.fn, c.args): c.index for c in todo}
                    for f in as_completed(futs):
                        finish(futs[f], f.result())
    finally:
        bar.close()
    return [results[c.index] for c in chunks]


def _run_dask(todo: list[Chunk], scheduler, finish) -> None:
    from distributed import Client, as_completed as dask_completed

    client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
    try:
        futs = {client.submit(_call, c.fn, c.args, pure=False): c.index for c in todo}
        for f in dask_completed(list(futs)):
            finish(futs[f], f.result())
    finally:
        if client is not scheduler:
            client.close()
