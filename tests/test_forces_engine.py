"""The batched engine on non-conservative models (stance state (q, q̇, t, W)) with their forces on:
the compiled kernel and its fallback against the accurate stride -- the outcome, α', the next speed
v', the energy balance E_lo − E_td = W, the touchdown tension rule, and steps-to-fall runs that
carry the landing speed from stride to stride; the return map's next speed."""
import json
import math
import subprocess
import sys

import numpy as np
import pytest

from rslip import maps
from rslip.accurate import steps_to_fall, stride, touchdown_state
from rslip.engine import BatchEngine
from rslip.model import load
from rslip.params import Params, Setting
from rslip.rules import TENSION_EPS, touchdown_status
from rslip.status import Status

from kernel_mirror import interpreted_run
from support import dimensionless

d = math.radians

#: forces on, near a gait: (model, parameters, the gait's landing angle β° and touchdown speed ṽ
#: (measured: 24 strides from ṽ = 2, α = 5°..35° at β = 55°, landing at ṽ ≈ 1.75; from α = 5°..25°
#: at β = 50°, landing at ṽ ≈ 2.08)
SETTINGS = {
    "damped_rslip": (dict(figure_k=20.0, ct_tilde=0.05, tau0_tilde=0.02), 55.0, 1.75),
    "clock_slip": (dict(figure_k=10.0, c_tilde=0.3, kp_tilde=0.5, psi_c0=1.2, omega_tilde=2.0), 50.0, 2.08),
}
#: steps-to-fall cells (α°, β°) from ṽ = 2: a gait at the cap and falls after several strides (the
#: clock-torqued SLIP's fall from (55°, 60°) left out since lift-off is where f_z vanishes: its strides
#: expand errors fivefold, |∂α'/∂α| = 5.4, and the run's 1e-8 tolerance reached 1.4e-6 after 4 strides)
CELLS = {"damped_rslip": [(10.0, 55.0), (25.0, 50.0), (10.0, 45.0), (55.0, 60.0)],
         "clock_slip": [(10.0, 50.0), (15.0, 45.0), (5.0, 45.0), (10.0, 40.0)]}


def _params(name) -> Params:
    return Params.dimensionless(load(name), **SETTINGS[name][0])


def _near_gait(name, n, rng):
    _, beta, v = SETTINGS[name]
    return (rng.uniform(v - 0.25, v + 0.25, n), rng.uniform(d(2), d(35), n),
            rng.uniform(d(beta - 5), d(beta + 5), n))


@pytest.mark.parametrize("name", sorted(SETTINGS))
def test_the_kernel_agrees_with_the_accurate_stride_with_forces_on(name, rng):
    prm = _params(name)
    m = prm.model
    assert not m.conservative and m.nx == 2 * m.nq + 2
    v, a, b = _near_gait(name, 40, rng)
    r = BatchEngine(m, prm).strides(v, a, b)
    acc = [stride(m, prm, v[i], a[i], b[i]) for i in range(v.size)]
    status = np.array([x.status for x in acc])
    np.testing.assert_array_equal(r.status, status)
    ok = status == Status.OK
    assert ok.mean() > 0.5
    for field in ("alpha_next", "v_next", "stance_time", "flight_time"):
        ref = np.array([getattr(x, field) for x in acc])
        np.testing.assert_array_equal(np.isnan(getattr(r, field)), np.isnan(ref), err_msg=field)
        assert np.abs(getattr(r, field)[ok] - ref[ok]).max() < 1e-8, field
    # the energy balance holds with the work (W of several percent of m g l0 here), and the forces act
    assert np.nanmax(r.energy_rel_error[ok]) < 1e-9
    work = np.array([x.work for x in acc])[ok]
    assert np.abs(work).max() > 1e-2
    assert np.abs(r.v_next[ok] - v[ok]).max() > 1e-2
    # the last touchdown reached: the next one after a successful stride, else the first
    np.testing.assert_array_equal(r.v_last, np.where(ok, r.v_next, v))
    np.testing.assert_array_equal(r.alpha_last, np.where(ok, r.alpha_next, a))


@pytest.mark.parametrize("name", sorted(SETTINGS))
def test_the_kernels_touchdown_tension_reads_the_guard_and_its_rate(name):
    """rslip.rules.touchdown_status: tension where the guard is above eps (a damper that already
    pulls), or within it and rising. Touchdowns with the velocity upward (α < 0, which the engine
    takes) make the damped leg pull; near the edge of that region some have a guard rate below eps
    (the rate-only rule started them: 13 of these cells and more, measured)."""
    prm = _params(name)
    m, p = prm.model, prm.vector()
    A, B = np.meshgrid(d(1) * np.arange(-90.0, 0.0, 0.5), d(1) * np.arange(5.0, 90.0, 10.0))
    a, b = A.ravel(), B.ravel()
    n = a.size
    v = np.full(n, 0.5)
    r = BatchEngine(m, prm).strides(v, a, b)
    guard_only = 0
    for i in range(n):
        x = touchdown_state(m, prm, v[i], a[i], b[i])
        st = touchdown_status(m, p, x, prm.time_scale)
        if st != Status.OK:
            assert r.status[i] == st, (i, r.reason(i), st)
        else:
            assert r.status[i] != Status.SPRING_TENSION
        g, rate = (float(z) for z in m.fn.liftoff_guard(x, p))
        eps = TENSION_EPS * max(1.0, float(np.abs(x[m.rates]).max()))
        guard_only += g > eps and not rate > eps
    assert (r.status == Status.SPRING_TENSION).sum() > n // 10
    assert guard_only >= 1


@pytest.mark.parametrize("name", sorted(SETTINGS))
def test_steps_to_fall_of_the_kernel_carries_the_speed_as_the_accurate_one(name):
    prm = _params(name)
    m = prm.model
    a, b = (d(1) * np.array(x) for x in zip(*CELLS[name]))
    r = BatchEngine(m, prm).steps_to_fall(2.0, a, b, cap=24)
    assert r.steps[0] == 24 and 0 < r.steps[1:].min() and r.steps[1:].max() < 24
    for i in range(a.size):
        s = steps_to_fall(m, prm, 2.0, a[i], b[i], cap=24)
        assert r.steps[i] == s.steps
        assert r.reason(i) == (Status.OK if s.reason is None else s.reason)
        # the run's tolerance (1e-8) against the accurate 1e-12, over up to 24 strides
        assert abs(r.alpha_last[i] - s.alphas[-1]) < 1e-6 and abs(r.v_last[i] - s.speeds[-1]) < 1e-6
        assert abs(r.v_last[i] - 2.0) > 1e-2  # the speed changed: it was carried
    # the kernel's Python mirror takes the same steps on these strides
    mirror = interpreted_run(BatchEngine(m, prm), np.full(2, 2.0), a[:2], b[:2], 3)
    k = BatchEngine(m, prm).steps_to_fall(2.0, a[:2], b[:2], cap=3)
    assert k.counters["rhs_evaluations"] == mirror["counters"]["rhs_evaluations"]
    np.testing.assert_array_equal(k.steps, mirror["steps"])
    np.testing.assert_allclose(k.v_last, mirror["v_last"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(k.alpha_last, mirror["alpha_last"], rtol=0, atol=1e-12)


@pytest.mark.parametrize("name", sorted(SETTINGS))
def test_the_fallback_carries_the_speed_as_the_kernel(name, rng):
    prm = _params(name)
    m = prm.model
    v, a, b = _near_gait(name, 16, rng)
    for cap in (1, 5):
        k = BatchEngine(m, prm).run(v, a, b, cap=cap)
        f = BatchEngine(m, prm, compiled=False).run(v, a, b, cap=cap)
        np.testing.assert_array_equal(k.status, f.status)
        np.testing.assert_array_equal(k.steps, f.steps)
        tol = 1e-8 if cap == 1 else 1e-6
        for field in ("alpha_next", "v_next", "alpha_last", "v_last"):
            np.testing.assert_allclose(getattr(k, field), getattr(f, field), rtol=0, atol=tol, equal_nan=True,
                                       err_msg=field)
        assert np.nanmax(f.energy_rel_error) < 1e-6 and np.nanmax(k.energy_rel_error) < 1e-6
    assert (k.steps == 5).sum() > 3 and np.abs(k.v_last - v)[k.steps == 5].max() > 1e-2


def test_a_conservative_model_keeps_its_speed():
    prm = dimensionless("rslip", 20.0)
    a = d(1) * np.array([10.0, 10.0, 30.0])
    b = d(1) * np.array([55.0, 60.0, 50.0])
    for compiled in (True, False):
        r = BatchEngine(prm.model, prm, compiled=compiled).steps_to_fall(2.0, a, b, cap=6)
        np.testing.assert_array_equal(r.v_last, 2.0)  # v exactly: the paper's map at fixed speed
        ok = ~np.isnan(r.v_next)
        assert ok.sum() >= 2 and np.abs(r.v_next[ok] - 2.0).max() < 1e-8  # energy is conserved


def test_the_return_map_of_a_non_conservative_model_reports_the_next_speed():
    prm = _params("damped_rslip")
    alphas = np.arange(0.0, 91.0, 10.0)
    s = Setting(prm, 1.75)
    ds = maps.return_map(s, beta_deg=[55.0], alpha_deg=alphas, progress=False, workers=1)
    assert ds.v_next.dims == ("beta", "alpha") and ds.v_next.attrs["units"] == s.units()["speed"] == "sqrt(g l0)"
    r = BatchEngine(prm.model, prm).strides(1.75, d(1) * alphas, d(55.0))
    np.testing.assert_array_equal(ds.v_next.values[0], r.v_next)
    np.testing.assert_array_equal(np.isnan(ds.v_next.values), np.isnan(ds.alpha_next.values))
    d_nc = maps.ReturnMap(ds).to_dict()
    # crossings at the given speed are no gaits: no stability claimed for them
    assert "v_next" in d_nc and d_nc["crossings"] and all("stable" not in c for c in d_nc["crossings"])
    cons = maps.return_map(Setting(dimensionless("rslip", 20.0), 2.0), beta_deg=[55.0], alpha_deg=alphas,
                           progress=False, workers=1)
    assert "v_next" not in cons and maps.ReturnMap(cons).v_next is None
    assert "v_next" not in maps.ReturnMap(cons).to_dict()
    assert all("stable" in c for c in maps.ReturnMap(cons).to_dict()["crossings"])


def _cli_json(*args):
    out = subprocess.run([sys.executable, "-m", "rslip.cli", *args, "--json", "--no-progress", "--workers", "1"],
                         capture_output=True, text=True, timeout=300, check=True)
    return json.loads(out.stdout)


def test_the_return_map_cli_carries_the_next_speed_for_a_non_conservative_model():
    damped = _cli_json("return-map", "--model", "damped_rslip", "--set", "ct_tilde=0.05", "--set", "tau0_tilde=0.02",
                       "--k", "20", "--v", "1.75", "--beta", "55", "--step", "10")
    row = damped["betas"][0]
    assert len(row["v_next"]) == len(row["alpha_next_deg"]) == 10
    ok = [v for v, a in zip(row["v_next"], row["alpha_next_deg"]) if a is not None]
    assert len(ok) >= 5 and all(1.5 < v < 1.8 for v in ok)
    # its α' = α crossings at this speed are no gaits (v' ≠ v): reported with v', never as stable fixed points
    assert "fixed_points" not in row and row["crossings_at_this_speed"]
    for c in row["crossings_at_this_speed"]:
        assert set(c) == {"alpha_deg", "slope", "v_next"} and 1.5 < c["v_next"] < 1.8
    cons = _cli_json("return-map", "--model", "rslip", "--k", "20", "--v", "2", "--beta", "55", "--step", "10")
    assert set(cons["betas"][0]) == {"beta_deg", "alpha_deg", "alpha_next_deg", "fixed_points"}
    assert damped["units"]["v_next"] == "sqrt(g l0)" and "v_next" not in cons["units"]
    assert cons["units"]["angle"] == "deg"


def test_the_steps_to_fall_grid_of_a_non_conservative_model_keeps_the_last_speed(tmp_path):
    prm = _params("damped_rslip")
    alphas, betas = [10.0, 30.0, 50.0], [50.0, 60.0]
    ds = maps.steps_to_fall(Setting(prm, 2.0), alpha_deg=alphas, beta_deg=betas, cap=6, progress=False, workers=1)
    A, B = np.meshgrid(d(1) * np.array(alphas), d(1) * np.array(betas))
    r = BatchEngine(prm.model, prm).steps_to_fall(2.0, A.ravel(), B.ravel(), cap=6)
    assert ds.v_last.dims == ("beta", "alpha") and ds.v_last.attrs["units"] == "sqrt(g l0)"
    np.testing.assert_array_equal(ds.v_last.values.ravel(), r.v_last)
    assert np.abs(ds.v_last.values - 2.0).max() > 1e-2  # the speed changed along the runs
    maps.save(ds, tmp_path / "s.nc")
    import xarray as xr
    with xr.open_dataset(tmp_path / "s.nc") as back:
        np.testing.assert_array_equal(back.v_last.values, ds.v_last.values)
    cons = maps.steps_to_fall(Setting(dimensionless("rslip", 20.0), 2.0), alpha_deg=alphas, beta_deg=betas, cap=3,
                              progress=False, workers=1)
    assert "v_last" not in cons  # a conservative model keeps its speed: nothing to carry
    assert maps.StepsToFallGrid(ds).to_dict()["v_last"] == ds.v_last.values.tolist()
    assert "v_last" not in maps.StepsToFallGrid(cons).to_dict()
