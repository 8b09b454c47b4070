"""The batched engine of legged models (rslip/legged_engine.py, rslip/legged_kernel.py) against the
accurate multi-phase stride (rslip/phases.py via rslip/sections.py): over random section states of
the bipedal SLIP walking (VLO) and running (apex) and of the bounding quadruped (apex), the same
status and phase sequence on every cell, the next section state to round-off, energy held; the
steps-to-fall grids on the engine equal those on the accurate stride; a model beyond the kernel's
contract is refused by name."""
import dataclasses
import math

import casadi as ca
import numpy as np
import pytest

from rslip import legged, legged_kernel, section_grids, sections
from rslip.compiled import compiler
from rslip.legged_engine import UNREACHABLE, LeggedEngine, Unsupported
from rslip.params import Params
from rslip.status import Status

from support import assert_legged_engine_agrees

ALPHA_BOUND = math.radians(72.0546)
#: the tests that compare the compiled kernel with the accurate stride: without a C compiler the engine
#: is the accurate stride itself, and they would compare it with itself
needs_compiler = pytest.mark.skipif(compiler() is None, reason="the legged kernel needs a C compiler")


def _walk():
    m = legged.load("bipedal_slip")
    p = Params.of(m, m=80, g=9.81, l0=1, k=2e4, alpha0=math.radians(69))
    return m, p, "vlo", 820.0, lambda rng, n: np.c_[rng.uniform(0.95, 1.0, n), rng.uniform(-0.3, 0.3, n)]


def _run():
    m = legged.load("bipedal_slip")
    p = Params.dimensionless(m, k_tilde=25.0, alpha0=math.radians(69))
    return m, p, "apex", 2.0, lambda rng, n: np.c_[rng.uniform(0.9, 1.4, n)]


def _bound():
    m = legged.load("bounding_quadruped")
    p = Params.dimensionless(m, k_tilde=20.0, d=0.85, J_tilde=0.8, alpha_hind=ALPHA_BOUND, alpha_front=ALPHA_BOUND)
    return m, p, "apex", 2.2, lambda rng, n: np.c_[rng.uniform(0.95, 1.1, n), rng.uniform(-0.1, 0.1, n),
                                                   rng.uniform(-0.8, 0.0, n)]


SETTINGS = {"walking": _walk, "running": _run, "bounding": _bound}
#: the phase each setting's successful maps must pass through (double support; flight; a flight)
PHASE = {"walking": "left_right", "running": "flight", "bounding": "flight"}


def _compare(name, n, rng):
    m, p, section, energy, cells = SETTINGS[name]()
    S = cells(rng, n)
    r = LeggedEngine(m).section_maps(p, section, S, energy)
    acc = [sections.section_map(m, p, section, s, energy) for s in S]
    return m, p, S, r, acc


@needs_compiler
@pytest.mark.parametrize("name", list(SETTINGS))
def test_engine_follows_the_accurate_stride_over_random_section_states(name, rng):
    """Same status and phase ends on every cell; the next section state to 1e-11 (length scales, speed
    scales, rad) and the period to 1e-11 relative: at the accurate stride's tolerance (1e-12) the
    engine takes the same DOP853 steps (measured: 4e-14 walking, 6e-15 running, 2e-14 bounding)."""
    m, p, S, r, acc = _compare(name, 30, rng)
    statuses = {int(a.status) for a in acc}
    n_ok = sum(a.ok for a in acc)
    assert n_ok >= 10 and len(statuses) >= 2  # successes and failures both checked
    for i, a in enumerate(acc):
        assert r.first_status[i] == int(a.status), (i, S[i])
        assert r.ended_by[i] == tuple(ph.ended_by for ph in a.run.phases), (i, S[i])
        assert r.n_phases[i] == len(a.run.phases)
        assert r.period[i] == pytest.approx(a.period, rel=1e-11, abs=1e-12 * p.time_scale)
        if a.ok:
            assert r.end[i] == a.end.name
            scale = np.array([p.length_scale if c == "z" else p.speed_scale if c.endswith("_dot") else 1.0
                              for c in a.start.coordinates])
            np.testing.assert_array_less(np.abs(r.s_next[i] - a.s_next) / scale, 1e-11)
            assert r.step_length[i] == pytest.approx(a.step_length, abs=1e-11 * p.length_scale)
            assert PHASE[name] in a.run.sequence
        else:
            assert r.end[i] is None and np.all(np.isnan(r.s_next[i]))


@needs_compiler
@pytest.mark.parametrize("name", list(SETTINGS))
def test_energy_is_held_over_every_map(name, rng):
    """The engine's largest |E − E0| / (m g ℓ) at the events of each successful map is below 1e-9 and
    equals the accurate stride's to 1e-12 (it is measured, not a constant zero)."""
    m, p, S, r, acc = _compare(name, 12, rng)
    ok = [i for i, a in enumerate(acc) if a.ok]
    assert ok
    for i in ok:
        assert 0 < r.energy_rel_error[i] < 1e-9
        assert r.energy_rel_error[i] == pytest.approx(acc[i].run.energy_rel_error, abs=1e-12)


@needs_compiler
def test_steps_to_fall_grid_on_the_engine_equals_the_accurate_grid():
    """A VLO height × angle of attack grid around the walking gait (cap 6): identical steps and reasons
    on the engine and cell by cell on the accurate stride, the unreachable cell marked in both."""
    m, p, *_ = _walk()
    kw = dict(axes={"z": [0.95, 0.975, 0.9782346411, 0.99], "beta": [68.0, 69.0, 70.0]}, state={"z_dot": 0.0},
              cap=6, workers=1, progress=False)
    fast = section_grids.steps_to_fall(m, p, "vlo", 820.0, **kw)
    ref = section_grids.steps_to_fall(m, p, "vlo", 820.0, accurate=True, **kw)
    assert fast.attrs["engine"] == "batched" and ref.attrs["engine"] == "accurate"
    np.testing.assert_array_equal(fast.steps.values, ref.steps.values)
    np.testing.assert_array_equal(fast.reason.values, ref.reason.values)
    assert fast.attrs["maps_simulated"] == ref.attrs["maps_simulated"]
    assert fast.steps.values.max() == 6 and fast.steps.values.min() < 6  # the gait walks the cap, others fall
    low = section_grids.steps_to_fall(m, p, "vlo", 700.0, axes={"z": [0.978]}, state={"z_dot": 0.0}, cap=2,
                                      workers=1, progress=False)
    assert low.reason.values[0] == UNREACHABLE and low.steps.values[0] == 0


@needs_compiler
def test_return_map_grid_on_the_engine_equals_the_accurate_grid():
    m, p, *_ = _bound()
    kw = dict(axes={"pitch_dot": np.linspace(-0.6, -0.3, 4)}, state={"z": 1.0, "pitch": 0.0}, workers=1,
              progress=False)
    fast = section_grids.return_map(m, p, "apex", 2.2, **kw)
    ref = section_grids.return_map(m, p, "apex", 2.2, accurate=True, **kw)
    np.testing.assert_array_equal(fast.reason.values, ref.reason.values)
    assert np.all(fast.reason.values == int(Status.OK))
    for c in ("z_next", "pitch_next", "pitch_dot_next", "period"):
        np.testing.assert_allclose(fast[c].values, ref[c].values, rtol=0, atol=1e-11)


@needs_compiler
def test_steps_to_fall_carries_each_state_on_as_the_accurate_stride(rng):
    """Steps-to-fall from cells near the walking gait (cap 24), with per-cell energies and parameters:
    the same steps and last section state as rslip.sections.steps_to_fall on every cell, the same
    reason on all but at most one. (Measured: one cell's last map lands its swing foot in tension
    on the accurate stride and falls on the engine: in flight the swing foot starts below the
    ground, rises above it and comes back down within about one step, and whether a step end falls
    in between depends on round-off in the ballistic flight's step sizes -- in both integrators.)"""
    m, p, *_ = _walk()
    S = np.c_[0.9782346411 + rng.uniform(-0.004, 0.004, 4), rng.uniform(-0.01, 0.01, 4)]
    P = [p, p.replace(alpha0=math.radians(70)), p, p.replace(k=2.1e4)]
    E = np.array([820.0, 820.0, 825.0, 820.0])
    r = LeggedEngine(m).steps_to_fall(P, "vlo", S, E, cap=24)
    same_reason = 0
    for i in range(4):
        one = sections.steps_to_fall(m, P[i], "vlo", S[i], E[i], cap=24)
        assert r.steps[i] == one.steps
        np.testing.assert_allclose(r.s_last[i], one.states[-1], atol=1e-9)
        same_reason += r.reason(i) == (one.reason or Status.OK)
    assert same_reason >= 3
    assert r.steps.min() < 24 and r.steps.max() > 10  # off the unstable gait, cells fall after a while


@needs_compiler
def test_the_fallback_without_a_compiler_gives_the_kernels_outputs(rng):
    m, p, section, energy, cells = _walk()
    S = cells(rng, 4)
    a = LeggedEngine(m).section_maps(p, section, S, energy)
    b = LeggedEngine(m, compiled=False).section_maps(p, section, S, energy)
    assert not LeggedEngine(m, compiled=False).compiled
    np.testing.assert_array_equal(a.first_status, b.first_status)
    np.testing.assert_allclose(a.s_next, b.s_next, atol=1e-11)
    assert a.ended_by == b.ended_by and a.end == b.end
    with pytest.raises(ValueError, match="cap must be"):
        LeggedEngine(m).run(p, section, S, energy, cap=0)
    with pytest.raises(ValueError, match=r"give its coordinates \(z, z_dot\)"):
        LeggedEngine(m).section_maps(p, section, S[:, :1], energy)


def test_a_model_beyond_the_kernels_contract_is_refused_by_name():
    """A model with a function the kernel does not know (a damped leg's work, say), or an ODE with
    another input (time since touchdown), is refused with a message naming it -- and its grids
    run on the accurate stride instead."""
    m = legged.load("bipedal_slip")
    x, p = ca.SX.sym("x", m.nx), ca.SX.sym("p", len(m.param_names))
    work = ca.Function("work_left", [x, p], [x[0]], ["x", "p"], ["W"])
    extra = dataclasses.replace(m, functions={**m.functions, "work_left": work})
    assert "work_left" in legged_kernel.unsupported(extra)
    with pytest.raises(Unsupported, match="declares work_left"):
        LeggedEngine(extra)
    t = ca.SX.sym("t")
    timed = ca.Function("ode_left", [x, t, p], [m.fn.ode_left(x, p) * t], ["x", "t", "p"], ["xdot"])
    other = dataclasses.replace(m, functions={**m.functions, "ode_left": timed})
    assert legged_kernel.unsupported(other) == ("model bipedal_slip: ode_left takes x[6], t[1], p[5]; the legged "
                                                "kernel calls it with x[6], p[5]")
    assert not section_grids.uses_engine(other) and section_grids.uses_engine(m) == (compiler() is not None)
    assert legged_kernel.unsupported(m) is None


def test_grids_run_on_the_accurate_stride_without_a_compiler(tmp_path):
    """RSLIP_NO_COMPILE=1: no kernel is built, the engine is the accurate stride per cell, and a grid
    says it ran on the accurate stride -- with the outcome the kernel gives."""
    import json
    import os
    import subprocess
    import sys
    code = ("import json, math; from rslip import legged, section_grids; from rslip.legged_engine import LeggedEngine; "
            "from rslip.params import Params; m = legged.load('bipedal_slip'); "
            "p = Params.of(m, m=80, g=9.81, l0=1, k=2e4, alpha0=math.radians(69)); "
            "ds = section_grids.steps_to_fall(m, p, 'vlo', 820.0, axes={'z': [0.96, 0.9782346411]}, "
            "state={'z_dot': 0.0}, cap=3, workers=1, progress=False); "
            "print(json.dumps([LeggedEngine(m).kernel is None, ds.attrs['engine'], ds.steps.values.tolist(), "
            "ds.reason.values.tolist()]))")
    env = {**os.environ, "RSLIP_NO_COMPILE": "1", "RSLIP_CACHE": str(tmp_path)}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=300, check=True)
    no_kernel, engine, steps, reason = json.loads(out.stdout.strip().splitlines()[-1])
    assert no_kernel and engine == "accurate" and not list(tmp_path.glob("*.so"))
    m, p, *_ = _walk()
    r = LeggedEngine(m).steps_to_fall(p, "vlo", [[0.96, 0.0], [0.9782346411, 0.0]], 820.0, cap=3)
    assert steps == r.steps.tolist() and reason == r.status.tolist() and steps[1] == 3


@needs_compiler
@pytest.mark.slow
@pytest.mark.parametrize("name", list(SETTINGS))
def test_engine_and_accurate_stride_agree_on_many_cells_and_their_steps_to_fall(name):
    """400 random cells per setting: the same status on ≥ 99 % of the first maps, and the same
    steps-to-fall (cap 24) on ≥ 99 % of 100 cells, the same reason on ≥ 97 % (measured: walking
    59/60 -- the swing foot's round-off-dependent touchdown of the test above -- running and
    bounding 60/60)."""
    rng = np.random.default_rng(16)
    m, p, section, energy, cells = SETTINGS[name]()
    S = cells(rng, 400)
    assert_legged_engine_agrees(m, p, section, S, energy)
