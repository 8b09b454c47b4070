"""The batched engine against the accurate stride; the kernel against its Python mirror (tests/kernel_mirror.py);
the fallback without a compiler is the accurate stride."""
import math

import numpy as np
import pytest

from rslip import compiled
from rslip.accurate import steps_to_fall, stride
from rslip.engine import BatchEngine
from rslip.model import load
from rslip.status import Status

from kernel_mirror import interpreted_run
from support import dimensionless

d = math.radians


def _compare(model, k, n, rng):
    prm = dimensionless(model, k)
    v = rng.uniform(1.0, 3.0, n)
    a = rng.uniform(d(1), d(89), n)
    b = rng.uniform(d(1), d(89), n)
    r = BatchEngine(prm.model, prm).strides(v, a, b)
    acc = [stride(prm.model, prm, v[i], a[i], b[i]) for i in range(n)]
    status = np.array([x.status for x in acc])
    batch_status = np.array([Status(c) for c in r.status])
    ok = status == Status.OK
    return ok, status, batch_status, np.abs(r.alpha_next[ok] - np.array([x.alpha_next for x in acc])[ok]), r, acc


@pytest.mark.parametrize("model, k", [("rslip", 20.0), ("slip", 10.0)])
def test_batched_alpha_next_agrees_with_the_accurate_stride(model, k, rng):
    ok, status, batch_status, dalpha, r, acc = _compare(model, k, 250, rng)
    assert ok.sum() > 25
    assert (status == batch_status).mean() >= 0.99
    assert dalpha.max() < 1e-8
    st = np.array([x.stance_time for x in acc])[ok]
    assert np.abs(r.stance_time[ok] - st).max() < 1e-8
    assert np.nanmax(r.energy_rel_error) < 1e-9


@pytest.mark.slow
@pytest.mark.parametrize("model, k", [("rslip", 10.0), ("rslip", 20.0), ("slip", 10.0), ("slip", 20.0)])
def test_batched_agrees_on_1000_interior_initial_conditions(model, k, rng):
    total, worst, agree = 0, 0.0, []
    while total < 1000:
        ok, status, batch_status, dalpha, _, _ = _compare(model, k, 500, rng)
        total += int(ok.sum())
        worst = max(worst, float(dalpha.max()))
        agree.append((status == batch_status).mean())
    assert worst < 1e-8
    assert min(agree) >= 0.99


def _grid(model, k, step):
    prm = dimensionless(model, k)
    grid = np.arange(step, 90, step)  # interior cells: 0° and 90° are the grid's edges
    A, B = np.meshgrid(d(1) * grid, d(1) * grid)
    batch = BatchEngine(prm.model, prm).steps_to_fall(2.0, A.ravel(), B.ravel(), cap=24)
    accurate = [steps_to_fall(prm.model, prm, 2.0, a, b) for a, b in zip(A.ravel(), B.ravel())]
    steps = np.array([s.steps for s in accurate])
    reasons = np.array([Status.OK if s.reason is None else s.reason for s in accurate])
    return batch, steps, reasons


def _grid_agreement(model, k, step):
    batch, steps, _ = _grid(model, k, step)
    return (batch.steps == steps).mean()


def test_steps_to_fall_agrees_on_a_coarse_grid():
    assert _grid_agreement("rslip", 20.0, 15.0) >= 0.99
    assert _grid_agreement("slip", 10.0, 15.0) >= 0.99


@pytest.mark.slow
@pytest.mark.parametrize("model, k", [("rslip", 10.0), ("rslip", 20.0), ("slip", 10.0), ("slip", 20.0)])
def test_steps_to_fall_agrees_on_99_percent_of_a_5_degree_grid(model, k):
    batch, steps, reasons = _grid(model, k, 5.0)
    assert (batch.steps == steps).mean() >= 0.99
    # every cell's run ended for the same reason (the cap reached: "ok")
    batch_reasons = np.array([batch.reason(i) for i in range(steps.size)])
    bad = batch_reasons != reasons
    assert not bad.any(), list(zip(batch_reasons[bad], reasons[bad], batch.steps[bad], steps[bad]))


def test_failures_keep_their_reason():
    prm = dimensionless("rslip", 20.0)
    r = BatchEngine(load("rslip"), prm).strides(2.0, d(1) * np.array([0, 70, 10, 10]), d(1) * np.array([70, 30, 0, 55]))
    assert [r.reason(i) for i in range(4)] == [Status.APEX_TOO_LOW, Status.BACKWARD_LIFTOFF, Status.SINGULAR_LEG,
                                               Status.OK]


def test_steps_to_fall_counts_match_for_a_stable_and_an_unstable_gait():
    prm = dimensionless("rslip", 20.0)
    r = BatchEngine(load("rslip"), prm).steps_to_fall(2.0, d(10), d(1) * np.array([55.0, 65.0, 60.0]), cap=24)
    for i, beta in enumerate((55.0, 65.0, 60.0)):
        s = steps_to_fall(load("rslip"), prm, 2.0, d(10), d(beta))
        assert r.steps[i] == s.steps
        assert (Status.OK if s.reason is None else s.reason) == r.reason(i)


def test_interpreted_fallback_equals_compiled(monkeypatch):
    f = load("rslip").fn.stance_ode
    native = compiled.batched(f)
    monkeypatch.setattr(compiled, "compiler", lambda: None)
    interp = compiled.batched(f)
    assert native.native and not interp.native
    p = dimensionless("rslip", 20.0).vector()
    X = np.random.default_rng(1).uniform(0.5, 1.5, (7, 4))
    np.testing.assert_allclose(native(7, X, p)[0], interp(7, X, p)[0], rtol=1e-14, atol=1e-14)


def test_compiled_library_is_cached_by_content(tmp_path, monkeypatch):
    monkeypatch.setenv("RSLIP_CACHE", str(tmp_path))
    f = load("slip").fn.energy
    compiled.batched(f)
    libs = sorted(tmp_path.glob("*.so"))
    assert len(libs) == 1
    mtime = libs[0].stat().st_mtime_ns
    compiled.batched(f)
    assert sorted(tmp_path.glob("*.so")) == libs and libs[0].stat().st_mtime_ns == mtime


def test_engine_runs_interpreted_without_a_compiler(tmp_path):
    """RSLIP_NO_COMPILE=1 (or no cc on PATH): the engine runs the accurate stride per cell at its
    tolerance (bit for bit), which agrees with the kernel to the engine's accuracy."""
    import json
    import os
    import subprocess
    import sys
    code = ("import json, math; from rslip.engine import BatchEngine; from rslip.model import load; "
            "from rslip.params import Params; "
            "e = BatchEngine(load('rslip'), Params.dimensionless(load('rslip'), figure_k=20.0)); "
            "r = e.strides(2.0, math.radians(10), [math.radians(b) for b in (50, 55, 60)]); "
            "print(json.dumps([e.kernel is None, [float(x) for x in r.alpha_next], r.counters]))")
    env = {**os.environ, "RSLIP_NO_COMPILE": "1", "RSLIP_CACHE": str(tmp_path)}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=300, check=True)
    no_kernel, interp, counters = json.loads(out.stdout)
    assert no_kernel and not list(tmp_path.glob("*.so"))
    prm = dimensionless("rslip", 20.0)
    betas = d(1) * np.array([50.0, 55.0, 60.0])
    accurate = [stride(load("rslip"), prm, 2.0, d(10), b, rtol=1e-10, atol=1e-10).alpha_next for b in betas]
    np.testing.assert_array_equal(interp, accurate)  # NaN where the flight fails (β = 60°)
    assert counters["stances"] == counters["liftoffs_located"] == 3
    r = BatchEngine(load("rslip"), prm).strides(2.0, d(10), betas)
    np.testing.assert_allclose(interp, r.alpha_next, rtol=0, atol=1e-9, equal_nan=True)


def test_the_fallback_gives_the_kernels_outcomes_and_outputs(rng):
    """compiled=False (the accurate stride per cell) against the kernel on random strides and on
    steps-to-fall runs: the same statuses, steps and stances, α', times and lift-off states to the
    engine's accuracy."""
    prm = dimensionless("rslip", 20.0)
    n = 60
    v, a, b = rng.uniform(1.0, 3.0, n), rng.uniform(d(1), d(89), n), rng.uniform(d(1), d(89), n)
    for cap in (1, 4):
        k = BatchEngine(prm.model, prm).run(v, a, b, cap=cap)
        f = BatchEngine(prm.model, prm, compiled=False).run(v, a, b, cap=cap)
        assert f.counters["trial_steps"] == 0 and k.counters["trial_steps"] > 0
        assert (k.status == f.status).mean() >= 0.95 and (k.steps == f.steps).mean() >= 0.95
        same = (k.status == f.status) & (k.steps == f.steps)
        assert abs(k.stances - f.stances) <= n * cap * 0.05
        for name in ("alpha_next", "stance_time", "flight_time", "energy_rel_error", "alpha_last", "liftoff"):
            x, y = getattr(k, name)[same], getattr(f, name)[same]
            np.testing.assert_array_equal(np.isnan(x), np.isnan(y), err_msg=name)
            # STRIDE_TOL for one stride, the looser STEPS_TO_FALL_TOL for runs
            tol = 1e-8 if cap == 1 else 1e-6
            if name == "energy_rel_error":  # both the drift of an accurate integration at the run's tolerance
                bound = 100 * BatchEngine(prm.model, prm).tolerances(cap)[0]
                assert np.nanmax(x) < bound and np.nanmax(y) < bound
            else:
                np.testing.assert_allclose(x, y, rtol=tol, atol=tol, equal_nan=True, err_msg=name)


def test_leg_guard_wins_over_a_liftoff_in_the_same_step():
    """SLIP k̃ = 30, ṽ = 1.5, α = 67.5°, β = 37.5°: the mass reaches the ground (t = 0.50035) in the
    step that crosses lift-off; a lift-off below ground is a fall in stance."""
    prm = dimensionless("slip", 30.0)
    r = BatchEngine(load("slip"), prm).strides(1.5, d(67.5), d(37.5))
    assert r.reason(0) == Status.SINGULAR_LEG
    eng = BatchEngine(load("slip"), prm, compiled=False)
    assert eng.strides(1.5, d(67.5), d(37.5)).reason(0) == Status.SINGULAR_LEG
    mirror = interpreted_run(eng, np.array([1.5]), np.array([d(67.5)]), np.array([d(37.5)]), 1)
    assert Status(int(mirror["status"][0])) == Status.SINGULAR_LEG


@pytest.mark.parametrize("v", [1e200, 1e20, float("inf")])
def test_absurd_speeds_end_as_failures(v):
    """A touchdown whose rates are beyond the bound (or not finite) fails at once, never loops."""
    prm = dimensionless("rslip", 20.0)
    r = BatchEngine(load("rslip"), prm).strides(np.array([v, 2.0]), d(10), d(55))
    assert r.reason(0) == Status.SINGULAR_LEG and r.reason(1) == Status.OK


def test_the_kernels_python_mirror_takes_the_same_steps_as_the_kernel():
    prm = dimensionless("rslip", 20.0)
    a, b = d(1) * np.array([10.0, 30.0, 10.0, 45.0]), d(1) * np.array([55.0, 50.0, 0.0, 20.0])
    eng = BatchEngine(load("rslip"), prm)
    c = eng.steps_to_fall(2.0, a, b, cap=3)
    i = interpreted_run(eng, np.full(4, 2.0), a, b, 3)
    assert c.counters["rhs_evaluations"] == i["counters"]["rhs_evaluations"]
    np.testing.assert_array_equal(c.status, i["status"])
    np.testing.assert_array_equal(c.steps, i["steps"])
    np.testing.assert_allclose(c.alpha_last, i["alpha_last"], rtol=0, atol=1e-12)


def test_threads_share_one_batch_with_the_same_results():
    prm = dimensionless("slip", 10.0)
    A, B = np.meshgrid(d(1) * np.arange(5, 90, 10.0), d(1) * np.arange(5, 90, 10.0))
    one = BatchEngine(load("slip"), prm, threads=1).steps_to_fall(2.0, A.ravel(), B.ravel())
    two = BatchEngine(load("slip"), prm, threads=2).steps_to_fall(2.0, np.tile(A.ravel(), 3), np.tile(B.ravel(), 3))
    np.testing.assert_array_equal(np.tile(one.steps, 3), two.steps)
    np.testing.assert_array_equal(np.tile(one.status, 3), two.status)
    np.testing.assert_array_equal(np.tile(one.alpha_last, 3), two.alpha_last)


@pytest.mark.parametrize("model, k", [("rslip", 10.0), ("rslip", 20.0), ("slip", 10.0), ("slip", 20.0)])
def test_the_steps_to_fall_tolerance_leaves_the_reference_panels_unchanged(model, k):
    """STEPS_TO_FALL_TOL: the same steps-to-fall and reason as at STRIDE_TOL on every interior cell of
    the 5° reference panels (ṽ = 2), and α' within 1e-6 rad."""
    from rslip.engine import STEPS_TO_FALL_TOL, STRIDE_TOL
    prm = dimensionless(model, k)
    A, B = (x.ravel() for x in np.meshgrid(d(1) * np.arange(5, 90, 5.0), d(1) * np.arange(5, 90, 5.0)))
    loose = BatchEngine(prm.model, prm).steps_to_fall(2.0, A, B)
    assert BatchEngine(prm.model, prm).tolerances(24) == (STEPS_TO_FALL_TOL, STEPS_TO_FALL_TOL)
    tight = BatchEngine(prm.model, prm, rtol=STRIDE_TOL, atol=STRIDE_TOL).steps_to_fall(2.0, A, B)
    np.testing.assert_array_equal(loose.steps, tight.steps)
    np.testing.assert_array_equal(loose.status, tight.status)
    a_loose = BatchEngine(prm.model, prm, rtol=STEPS_TO_FALL_TOL, atol=STEPS_TO_FALL_TOL).strides(2.0, A, B)
    a_tight = BatchEngine(prm.model, prm).strides(2.0, A, B)
    np.testing.assert_array_equal(a_loose.status, a_tight.status)
    ok = a_tight.status == Status.OK
    assert ok.sum() > 30
    assert np.abs(a_loose.alpha_next[ok] - a_tight.alpha_next[ok]).max() < 1e-6


def test_parameter_only_terms_are_hoisted_out_of_the_lane_code():
    from rslip.csource import emit
    c = emit(load("rslip").fn.stance_ode, "ode")
    lane = c.source.split("void ode(")[1]
    assert "acos" in c.source and "acos" not in lane  # acos(l / (2 r)): once per batch
    assert c.n_hoisted > 0 and c.transcendentals == 6


def test_kernel_falls_back_to_scalar_math_when_the_vector_build_fails(tmp_path, monkeypatch):
    from rslip import kernel as kn
    monkeypatch.setenv("RSLIP_CACHE", str(tmp_path))
    monkeypatch.setattr(kn, "FLAGS", ("-fno-such-flag-rslip",))
    kn.load.cache_clear()
    try:
        k = kn.load(load("slip"))
        assert k is not None and not k.vectorised
        prm = dimensionless("slip", 10.0)
        eng = BatchEngine(load("slip"), prm)
        eng.kernel = k
        r = eng.strides(2.0, d(10), d(50))
        assert r.reason(0) == Status.OK
        assert abs(r.alpha_next[0] - stride(load("slip"), prm, 2.0, d(10), d(50)).alpha_next) < 1e-9
    finally:
        kn.load.cache_clear()


def test_a_constant_power_is_a_pow_call_the_kernel_declares(tmp_path, monkeypatch):
    """x**2.5 is CasADi's OP_CONSTPOW, emitted as pow(): reported in math_functions (so the vector
    declaration and -lmvec see it), counted, and compiled to the right value."""
    import ctypes

    import casadi as ca

    from rslip import compiled
    from rslip.csource import emit
    x, p = ca.SX.sym("x", 2), ca.SX.sym("p")
    f = ca.Function("f", [x, p], [ca.vertcat(x[0] ** 2.5 * p, x[1] * p)], ["x", "p"], ["y"])
    assert ca.OP_CONSTPOW in [f.instruction_id(k) for k in range(f.n_instructions())]
    c = emit(f, "fn")
    assert "pow(" in c.source.split("void fn(")[1]
    assert c.math_functions == {"pow"} and c.transcendentals == 1
    cc = compiled.compiler()
    if cc is None:
        pytest.skip("no C compiler")
    monkeypatch.setenv("RSLIP_CACHE", str(tmp_path))
    src = ("#include <math.h>\n" + c.source + "void call(const double* x, const double* p, double* y) {\n"
           "  double c[FN_NC];\n  fn_hoist(p, c);\n  fn(x, p, c, y);\n}\n")
    lib = ctypes.CDLL(str(compiled.build_source("constpow", src, cc)))
    xv, pv, y = (ctypes.c_double * 2)(1.7, 0.3), (ctypes.c_double * 1)(1.25), (ctypes.c_double * 2)()
    lib.call(xv, pv, y)
    np.testing.assert_allclose(list(y), np.asarray(f([1.7, 0.3], 1.25)).ravel(), rtol=1e-15)
    assert list(y)[0] == pytest.approx(1.7 ** 2.5 * 1.25, rel=1e-15)


def test_the_c_driver_is_package_data_with_declared_argument_types():
    """rslip/stance_kernel.c.in ships as package data (pyproject) and is what the kernel fills; the
    kernel's entry point has its ctypes argument types declared (a wrong array type is refused)."""
    import ctypes
    import importlib.resources
    import tomllib
    from pathlib import Path

    from rslip import kernel as kn
    root = Path(__file__).resolve().parents[1]
    data = tomllib.loads((root / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]
    assert kn.DRIVER in data["rslip"]
    assert importlib.resources.files("rslip").joinpath(kn.DRIVER).is_file()
    src, _ = kn.source(load("slip"))
    assert f"enum {{ ST_OK = {int(Status.OK)}, ST_TENSION = {int(Status.SPRING_TENSION)}" in src
    k = kn.load(load("slip"))
    if k is None:
        pytest.skip("no C compiler")
    assert k.fn.argtypes == kn.ARGTYPES and len(kn.ARGTYPES) == 19 and k.fn.restype is ctypes.c_int
    n = 1
    ok = np.zeros(n)
    with pytest.raises(ctypes.ArgumentError):
        k.fn(n, ok.astype(np.float32), ok, ok, ok, ok, 1, np.zeros(1, dtype=np.int64), *([ok] * 11))
