"""Maps at scale: self-describing files, resume after a kill, Dask, return-map crossings."""
import contextlib
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import xarray as xr

from rslip import maps
from rslip import sweep as S
from rslip.params import Setting

from support import dimensionless


def test_steps_to_fall_dataset_is_self_describing(tmp_path):
    ds = maps.steps_to_fall(Setting(dimensionless("slip", 10.0), 2.0), alpha_deg=maps.grid_deg(10),
                            beta_deg=[40.0, 50.0, 60.0], progress=False, workers=1)
    path = tmp_path / "s.nc"
    maps.save(ds, path)
    back = xr.open_dataset(path)
    assert back.steps.dims == ("beta", "alpha")
    assert back.alpha.attrs["units"] == "degree"
    assert back.attrs["model"] == "slip" and back.attrs["param_k"] == 10.0 and back.attrs["rslip_version"]
    assert back.reason.attrs["flag_meanings"].split()[0] == "ok"
    assert back.attrs["strides_simulated"] > 0
    # section 6: the SLIP at k̃ = 10, ṽ = 2 runs stably at β = 50°, α = 10°, and falls at β = 60°
    assert int(back.steps.sel(alpha=10.0, beta=50.0)) == 24
    assert int(back.steps.sel(alpha=10.0, beta=60.0)) < 24


def test_return_map_reports_the_section6_fixed_points():
    ds = maps.return_map(Setting(dimensionless("slip", 10.0), 2.0), beta_deg=[50.0], alpha_deg=maps.grid_deg(0.5),
                         progress=False, workers=1)
    c = [c for c in maps.candidates(ds) if c.stable]
    assert any(abs(x.alpha_deg - 10) < 2 for x in c)
    ds = maps.return_map(Setting(dimensionless("rslip", 20.0), 2.0), beta_deg=[55.0], alpha_deg=maps.grid_deg(0.5),
                         progress=False, workers=1)
    c = [c for c in maps.candidates(ds) if c.stable]
    assert any(abs(x.alpha_deg - 10) < 2 for x in c)


def _cli(*args, **kw):
    return [sys.executable, "-m", "rslip.cli", *args]


def _held(n):
    """The environment of a sweep that holds after its n-th part until a signal (rslip.sweep.HOLD)."""
    return {**os.environ, "RSLIP_TEST_HOLD_AFTER": str(n)}


def _ctrl_c_default():
    """In the child: SIGINT as at a terminal. A shell without job control starts background jobs
    with SIGINT ignored, and Python keeps an inherited SIG_IGN: without this, a test run from such a
    job (nohup, ``cmd &`` in a script) would send a Ctrl-C that the sweep never sees."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _wait_for_parts(parts, n, proc):
    """Wait until the sweep's sweep.json lists n parts (the sweep then holds; no race with its end)."""
    t0 = time.time()
    while time.time() - t0 < 300 and proc.poll() is None:
        try:
            if len(json.loads((parts / "sweep.json").read_text())["parts"]) >= n:
                return
        except (OSError, ValueError, KeyError):
            pass
        time.sleep(0.05)
    raise AssertionError(f"the sweep did not hold after {n} parts (exit code {proc.poll()})")


ARGS = ["steps-to-fall", "--model", "rslip", "--k", "20", "--v", "2", "--step", "3", "--chunk", "16",
        "--workers", "1", "--no-progress"]


def test_an_interrupted_run_resumes_to_the_same_file(tmp_path):
    full, part = tmp_path / "full.nc", tmp_path / "part.nc"
    subprocess.run(_cli(*ARGS, "--out", str(full)), check=True, timeout=600)
    proc = subprocess.Popen(_cli(*ARGS, "--out", str(part)), env=_held(6))
    parts = tmp_path / "part.nc.parts"
    _wait_for_parts(parts, 6, proc)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    done = len(list(parts.glob("chunk-*.npz")))
    assert done == 6 and not part.exists()
    r = subprocess.run(_cli(*ARGS, "--out", str(part), "--resume", "--json"), check=True, timeout=600,
                       capture_output=True, text=True)
    assert json.loads(r.stdout)["strides_simulated"] > 0
    assert part.read_bytes() == full.read_bytes()
    assert not parts.exists()


def test_resume_refuses_parts_of_another_sweep(tmp_path):
    out = tmp_path / "x.nc"
    (tmp_path / "x.nc.parts").mkdir()
    (tmp_path / "x.nc.parts" / "sweep.json").write_text('{"key": "other"}')
    r = subprocess.run(_cli(*ARGS, "--out", str(out), "--resume"), capture_output=True, text=True, timeout=300)
    assert r.returncode == 2 and "different sweep" in r.stderr


def test_dask_local_cluster_gives_the_local_result():
    distributed = pytest.importorskip("distributed")
    grid = maps.grid_deg(6)
    kw = dict(alpha_deg=grid, beta_deg=grid, progress=False, chunk=64)
    local = maps.steps_to_fall(Setting(dimensionless("rslip", 20.0), 2.0), workers=1, **kw)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        remote = maps.steps_to_fall(Setting(dimensionless("rslip", 20.0), 2.0), scheduler=client, **kw)
        addr = maps.steps_to_fall(Setting(dimensionless("rslip", 20.0), 2.0), scheduler=cluster.scheduler_address,
                                  **kw)
    xr.testing.assert_identical(local, remote)
    xr.testing.assert_identical(local, addr)


def test_steps_to_fall_cli_json(tmp_path):
    r = subprocess.run(_cli("steps-to-fall", "--model", "slip", "--k", "10", "--v", "2", "--step", "10", "--json",
                            "--workers", "1", "--plot", str(tmp_path / "p.png")), capture_output=True, text=True,
                       timeout=300, check=True)
    d = json.loads(r.stdout)
    assert d["alpha_deg"] == list(np.arange(0, 91, 10.0)) and len(d["steps"]) == 10 and len(d["steps"][0]) == 10
    assert d["strides_simulated"] > 0 and d["elapsed_s"] > 0
    assert (tmp_path / "p.png").stat().st_size > 5000


def test_return_map_cli_json():
    r = subprocess.run(_cli("return-map", "--model", "rslip", "--k", "20", "--v", "2", "--beta", "55", "60",
                            "--json", "--workers", "1"), capture_output=True, text=True, timeout=300, check=True)
    d = json.loads(r.stdout)
    assert [b["beta_deg"] for b in d["betas"]] == [55.0, 60.0]
    fp = d["betas"][0]["fixed_points"]
    assert fp and set(fp[0]) == {"alpha_deg", "slope", "stable"}


def _parts_run(tmp_path):
    """Steps-to-fall of a 6° SLIP panel in 16-cell chunks, with part files beside ``x.nc``."""
    grid = maps.grid_deg(6)
    return maps.steps_to_fall(Setting(dimensionless("slip", 10.0), 2.0), alpha_deg=grid, beta_deg=grid,
                              progress=False, workers=1, chunk=16, out=tmp_path / "x.nc", resume=True)


@pytest.mark.parametrize("tamper", ["numbers", "truncate", "empty", "garbage", "delete"])
def test_a_tampered_part_is_recomputed_never_merged(tmp_path, tamper):
    ref = _parts_run(tmp_path)  # leaves the parts (save() removes them)
    parts = sorted((tmp_path / "x.nc.parts").glob("chunk-*.npz"))
    victim = parts[3]
    if tamper == "numbers":  # a well-formed part with wrong numbers
        with np.load(victim) as z:
            d = {k: z[k] for k in z.files}
        d["steps"] = d["steps"] + 1
        np.savez(victim, **d)
    elif tamper == "truncate":
        victim.write_bytes(victim.read_bytes()[:40])
    elif tamper == "empty":
        victim.write_bytes(b"")
    elif tamper == "garbage":
        victim.write_bytes(b"not a part file" * 10)
    else:
        victim.unlink()
    again = _parts_run(tmp_path)
    np.testing.assert_array_equal(again.steps.values, ref.steps.values)
    np.testing.assert_array_equal(again.reason.values, ref.reason.values)


def test_a_rerun_without_resume_refuses_to_delete_parts(tmp_path):
    (tmp_path / "x.nc.parts").mkdir()
    r = subprocess.run(_cli(*ARGS, "--out", str(tmp_path / "x.nc")), capture_output=True, text=True, timeout=300)
    assert r.returncode == 2 and "--resume" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert (tmp_path / "x.nc.parts").exists()


def test_ctrl_c_ends_a_sweep_with_one_line_and_its_parts_kept(tmp_path):
    proc = subprocess.Popen(_cli(*ARGS, "--out", str(tmp_path / "x.nc")), stderr=subprocess.PIPE, text=True,
                            env=_held(3), preexec_fn=_ctrl_c_default)
    parts = tmp_path / "x.nc.parts"
    _wait_for_parts(parts, 3, proc)
    proc.send_signal(signal.SIGINT)
    err = proc.communicate(timeout=300)[1]
    assert proc.returncode == 130 and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1 and "--resume" in err and str(parts) in err
    assert len(list(parts.glob("chunk-*.npz"))) == 3


def test_the_hold_hook_stops_a_sweep_at_its_nth_part(tmp_path):
    """The hook the two tests above rely on: a sweep far shorter than any wait still holds at part 2."""
    proc = subprocess.Popen(_cli("steps-to-fall", "--model", "slip", "--k", "10", "--v", "2", "--step", "30",
                                 "--chunk", "2", "--workers", "1", "--no-progress", "--out", str(tmp_path / "y.nc")),
                            stderr=subprocess.PIPE, text=True, env=_held(2),
                            preexec_fn=_ctrl_c_default)
    _wait_for_parts(tmp_path / "y.nc.parts", 2, proc)
    time.sleep(3.0)  # 6 chunks of 2 cells would end well within this; held, nothing moves
    assert proc.poll() is None and len(list((tmp_path / "y.nc.parts").glob("chunk-*.npz"))) == 2
    proc.send_signal(signal.SIGINT)
    assert proc.communicate(timeout=300)[1].count("--resume") == 1 and proc.returncode == 130


def test_sweeps_in_a_shared_pool_run_on_its_workers():
    """Inside sweep.shared_pool every process sweep runs on the same worker processes (started
    once), and gets its results in chunk order; threads keep their own executor."""
    chunks = [S.Chunk(i, os.getpid, ()) for i in range(6)]
    with S.shared_pool(2) as pool:
        a = S.run(chunks, progress=False)
        b = S.run(chunks, progress=False)
        workers = set(pool._processes)          # the pool's worker pids
        c = S.run(chunks, progress=False, threads=True)
    assert len(a) == len(b) == 6
    assert set(a) | set(b) <= workers and len(workers) <= 2 and os.getpid() not in workers
    assert set(c) == {os.getpid()}              # threads run in this process
    assert S._SHARED.get() is None              # the block's pool is gone after it


@pytest.mark.parametrize("shared", [False, True])
@pytest.mark.skipif(S.default_workers() < 2, reason="on one core a shared-pool sweep runs in this process, "
                                                     "and the dying chunk would end the test run")
def test_a_worker_that_dies_ends_the_sweep_with_its_parts_named(tmp_path, shared):
    """A worker process killed mid-sweep (here it exits at once) breaks its pool: the sweep ends with
    sweep.WorkerDied naming the parts folder and --resume, not the pool's BrokenProcessPool; in a
    shared pool the block's next sweep says so too, instead of hanging."""
    store = S.PartStore(tmp_path / "x.nc", "k")
    chunks = [S.Chunk(0, os._exit, (3,)), S.Chunk(1, os._exit, (3,))]
    with S.shared_pool(2) if shared else contextlib.nullcontext():
        with pytest.raises(S.WorkerDied, match=r"worker process died .* parts kept in .*x\.nc\.parts.*--resume"):
            S.run(chunks, store=store, progress=False, workers=None if shared else 2)
        if shared:
            with pytest.raises(S.WorkerDied, match="worker process died"):
                S.run(chunks, progress=False)
