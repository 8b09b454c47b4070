"""The batched legged engine on non-conservative legged models (rslip/legged_kernel.py,
rslip/legged_kernel.c.in) against the accurate multi-phase stride (rslip/phases.py): the damped
and torqued bipedal SLIP walking (free VLO: z, ż, ẋ) and running (free apex: z, ẋ). The same
status and phase ends on every cell, the next section state and period to round-off, the energy
balance E − E0 = W − W0 held (W: the work of the dampers and torques, with a damped leg's spring
energy lost at its lift-off); the touchdown checks per component (``spring_tension`` from the
axial force, ``ground_pull`` from the vertical ground force, at the landing leg's place in the
mode); the grids on the engine equal the accurate grids. The clock-driven biped is in
tests/test_legged_clock.py."""
import dataclasses
import math

import casadi as ca
import numpy as np
import pytest

from rslip import legged, legged_kernel, phases, section_grids, sections
from rslip.compiled import compiler
from rslip.legged_engine import LeggedEngine
from rslip.params import Params
from rslip.status import Status

from support import assert_legged_engine_agrees

pytestmark = pytest.mark.skipif(compiler() is None, reason="the legged kernel needs a C compiler")

SI = dict(m=80.0, g=9.81, l0=1.0, k=2e4, alpha0=math.radians(69), c=50.0, tau_h=4.0)
#: the damped bipedal SLIP's walking gait at tau_h = 4 N m (tests/test_legged_forces.py), at VLO
GAIT = np.array([0.97931188, 0.02495813, 1.10951536])


def _walk():
    m = legged.load("damped_bipedal_slip")
    # backward cells (ẋ < 0) land the swing leg with its damper pulling: spring_tension at touchdown
    return m, Params.of(m, **SI), "vlo", lambda rng, n: np.c_[rng.uniform(0.95, 1.0, n), rng.uniform(-0.3, 0.3, n),
                                                               rng.uniform(-0.6, 1.4, n)]


def _run():
    m = legged.load("damped_bipedal_slip")
    p = Params.dimensionless(m, k_tilde=25.0, alpha0=math.radians(69), c_tilde=0.1, tau_tilde=0.02)
    return m, p, "apex", lambda rng, n: np.c_[rng.uniform(0.9, 1.4, n), rng.uniform(-0.5, 2.5, n)]


SETTINGS = {"walking": _walk, "running": _run}


def _scale(p, coords):
    return np.array([p.length_scale if c == "z" else p.speed_scale if c.endswith("_dot") else 1.0 for c in coords])


def _check(m, p, section, S, r, acc):
    """Same status, phase ends and phase count on every cell; next state to 1e-11 scales, period to
    1e-11 relative, the energy balance below 1e-9 and equal to the accurate stride's to 1e-12."""
    for i, a in enumerate(acc):
        assert r.first_status[i] == int(a.status), (i, S[i])
        assert r.ended_by[i] == tuple(ph.ended_by for ph in a.run.phases), (i, S[i])
        assert r.n_phases[i] == len(a.run.phases)
        assert r.period[i] == pytest.approx(a.period, rel=1e-11, abs=1e-12 * p.time_scale)
        if a.ok:
            assert r.end[i] == a.end.name
            np.testing.assert_array_less(np.abs(r.s_next[i] - a.s_next) / _scale(p, a.start.coordinates), 1e-11)
            assert r.step_length[i] == pytest.approx(a.step_length, abs=1e-11 * p.length_scale)
            assert 0 < r.energy_rel_error[i] < 1e-9
            assert r.energy_rel_error[i] == pytest.approx(a.run.energy_rel_error, abs=1e-12)
        else:
            assert r.end[i] is None and np.all(np.isnan(r.s_next[i]))


@pytest.mark.parametrize("name", list(SETTINGS))
def test_engine_follows_the_accurate_stride_of_the_damped_biped(name, rng):
    """30 random free section states: successes (walking: single and double support; running:
    flight) and failures of several kinds, each as on the accurate stride; the successful maps lose
    energy to the dampers at lift-off and in stance and the torques put some back (W ≠ 0)."""
    m, p, section, cells = SETTINGS[name]()
    S = cells(rng, 30)
    r = LeggedEngine(m).section_maps(p, section, S, None)
    acc = [sections.section_map(m, p, section, s, None) for s in S]
    statuses = {a.status for a in acc}
    assert sum(a.ok for a in acc) >= 8 and len(statuses) >= 3, statuses
    if name == "walking":
        assert Status.SPRING_TENSION in statuses  # the per-component touchdown check is exercised
        assert any(a.ok and "left_right" in a.run.sequence for a in acc)
    _check(m, p, section, S, r, acc)
    # the bookkeeping matters: the spring energy a damped leg takes away at its lift-off (W's jump there)
    # is far above the balance's 1e-9 on every successful map
    def stance(ph, leaving=None):
        return m.mode(tuple(i for i, leg in enumerate(m.legs) if leg.name in ph.legs and leg.name != leaving))

    for a in acc:
        if a.ok:
            lost = [phases.energy(m, p, ph.x_end, stance(ph))
                    - phases.energy(m, p, ph.x_end, stance(ph, ph.ended_by[8:]))
                    for ph in a.run.phases if ph.ended_by.startswith("liftoff_")]
            assert lost and min(lost) > 1e-6 * p.mass * p.gravity * p.length_scale


def test_a_free_section_takes_no_energy():
    m, p, section, _ = _walk()
    with pytest.raises(ValueError, match="energy: the model damped_bipedal_slip is non-conservative"):
        LeggedEngine(m).section_maps(p, section, [GAIT], 820.0)
    # None and NaN are the same (no energy); the fallback without the kernel agrees
    a = LeggedEngine(m).section_maps(p, section, [GAIT, GAIT + [0.01, 0, 0]], None)
    b = LeggedEngine(m, compiled=False).section_maps(p, section, [GAIT, GAIT + [0.01, 0, 0]], None)
    np.testing.assert_array_equal(a.first_status, b.first_status)
    assert np.all(a.first_status == 0)
    np.testing.assert_allclose(a.s_next, b.s_next, atol=1e-11)
    np.testing.assert_allclose(a.s_next[0], GAIT, atol=1e-7)  # the gait maps to itself


def _pulling(m, leg_pos: int, offset: float):
    """The damped biped with the vertical-ground-force component of the stance leg at place
    ``leg_pos`` in double support raised by ``offset`` in ``liftoff_rates_left_right`` (what the
    touchdown check reads): a landing leg there fails with ground_pull, the other lands as before.
    A model of its own (another source: its own native functions and kernel)."""
    x, q = ca.SX.sym("x", m.nx), ca.SX.sym("p", len(m.param_names))
    g, r = m.fn.liftoff_rates_left_right(x, q)
    shift = ca.DM.zeros(4)
    shift[2 * leg_pos + 1] = offset
    f = ca.Function("liftoff_rates_left_right", [x, q], [g + shift, r], ["x", "p"], ["guards", "rates"])
    return dataclasses.replace(m, functions={**m.functions, "liftoff_rates_left_right": f},
                               source=f"{m.source}+pull{leg_pos}")


@pytest.mark.parametrize("leg_pos, status", [(1, Status.GROUND_PULL), (0, Status.OK)])
def test_the_ground_force_check_reads_the_landing_legs_component(leg_pos, status):
    """From the left VLO of the walking gait the right leg lands in double support (its place 1):
    a vertical ground force component above zero there is ground_pull on both paths (after the
    axial force's check), one on the left leg's place is not the landing leg's and the step goes on."""
    base, _, section, _ = _walk()
    m = _pulling(base, leg_pos, 0.1)  # above the damper's push at touchdown (0.048 m g)
    p = Params.of(m, **SI)
    acc = sections.section_map(m, p, section, GAIT, None)
    r = LeggedEngine(m).section_maps(p, section, [GAIT], None)
    assert acc.status == status and r.first_status[0] == int(status)
    assert r.ended_by[0] == tuple(ph.ended_by for ph in acc.run.phases)
    assert acc.run.phases[0].ended_by == "touchdown_right"
    if status.ok:
        np.testing.assert_allclose(r.s_next[0], acc.s_next, atol=1e-11)


def test_steps_to_fall_grid_of_the_damped_biped_on_the_engine_equals_the_accurate_grid():
    """A VLO height × angle of attack grid around the damped walking gait (cap 6; ż, ẋ fixed): the
    grid runs on the engine now, with the accurate grid's steps, reasons and maps; a return map
    over ẋ likewise, every next coordinate to 1e-11."""
    m, p, *_ = _walk()
    assert legged_kernel.unsupported(m) is None and section_grids.uses_engine(m)
    kw = dict(axes={"z": [0.95, 0.97, 0.9793, 0.99], "beta": [68.0, 69.0, 70.0]},
              state={"z_dot": 0.025, "x_dot": 1.11}, cap=6, workers=1, progress=False)
    fast = section_grids.steps_to_fall(m, p, "vlo", None, **kw)
    ref = section_grids.steps_to_fall(m, p, "vlo", None, accurate=True, **kw)
    assert fast.attrs["engine"] == "batched" and ref.attrs["engine"] == "accurate"
    np.testing.assert_array_equal(fast.steps.values, ref.steps.values)
    np.testing.assert_array_equal(fast.reason.values, ref.reason.values)
    assert fast.attrs["maps_simulated"] == ref.attrs["maps_simulated"]
    assert fast.steps.values.max() == 6 and fast.steps.values.min() < 6
    kw = dict(axes={"x_dot": np.linspace(-0.4, 1.3, 6)}, state={"z": 0.9793, "z_dot": 0.025}, workers=1,
              progress=False)
    fast = section_grids.return_map(m, p, "vlo", None, **kw)
    ref = section_grids.return_map(m, p, "vlo", None, accurate=True, **kw)
    np.testing.assert_array_equal(fast.reason.values, ref.reason.values)
    assert len(set(fast.reason.values.tolist())) >= 2 and fast.attrs["engine"] == "batched"
    for c in ("z_next", "z_dot_next", "x_dot_next", "period"):
        np.testing.assert_allclose(fast[c].values, ref[c].values, rtol=0, atol=1e-11)


def test_a_non_conservative_model_without_its_work_is_refused_by_name():
    m = legged.load("damped_bipedal_slip")
    odd = dataclasses.replace(m, state_names=tuple("Q" if n == "W" else n for n in m.state_names),
                              source=m.source + "+noW")
    assert legged_kernel.unsupported(odd) == ("model damped_bipedal_slip is not conservative but has no work W in "
                                              "its hybrid state")
    assert not section_grids.uses_engine(odd)


@pytest.mark.slow
@pytest.mark.parametrize("name", list(SETTINGS))
def test_many_cells_and_their_steps_to_fall(name):
    """400 random cells: the same status on ≥ 99 % of the first maps; steps-to-fall (cap 24) from
    100 of them: the same steps on ≥ 99, the same reason on ≥ 97. (Measured: walking 398/400 --
    both apart a backward flight that starts with the swing foot below the ground, whose brief
    clearance one integrator's step sees and the other's passes over (docs/numerics.md) --
    steps and reasons 100/100; running 400/400, 100/100.)"""
    rng = np.random.default_rng(16)
    m, p, section, cells = SETTINGS[name]()
    S = cells(rng, 400)
    assert_legged_engine_agrees(m, p, section, S, None)
