"""The hybrid multi-phase stride (rslip/phases.py) on the bipedal SLIP: the phases follow from the
events, energy is conserved across every phase and event, each leg lands at its angle of attack
unloaded and lifts off with its ground force at zero, and a fall is a failure."""
import math

import numpy as np
import pytest

from rslip import legged, phases, sections
from rslip.params import Params
from rslip.status import Status

ALPHA0 = math.radians(69)
WALK = np.array([0.97823464112627, 0.0])  # the acceptance gait's VLO (z, z_dot), SI, E = 820 J


@pytest.fixture(scope="module")
def biped():
    m = legged.load("bipedal_slip")
    return m, Params.of(m, m=80, g=9.81, l0=1, k=2e4, alpha0=ALPHA0)


def _walk(biped, s=WALK, energy=820.0, **kw):
    m, p = biped
    return sections.section_map(m, p, "vlo", s, energy, dense=True, **kw)


def test_a_walking_step_is_single_double_single_support(biped):
    step = _walk(biped)
    run = step.run
    assert step.ok and run.sequence == ("left", "left_right", "right")
    assert [ph.ended_by for ph in run.phases] == ["touchdown_right", "liftoff_left", "section_vlo_right"]
    assert step.end is not None and step.end.name == "vlo_right"
    assert run.time_in(2) > 0.1 and run.time_in(0) == 0  # double support, no flight: walking


def test_energy_is_conserved_over_the_stride_to_1e_9(biped):
    m, p = biped
    step = _walk(biped, stride=True)  # both steps, back at the left leg's VLO
    run = step.run
    assert run.sequence == ("left", "left_right", "right", "left_right", "left")
    e0 = phases.energy(m, p, run.x0, run.phases[0] and m.mode((0,)))
    scale = p.mass * p.gravity * p.length_scale
    worst = 0.0
    for ph, sol in zip(run.phases, run.solutions):
        mode = m.mode(tuple(m.legs.index(next(leg for leg in m.legs if leg.name == n)) for n in ph.legs))
        ts = np.linspace(ph.t_start, ph.t_end, 50)
        for x in sol(ts).T:
            worst = max(worst, abs(phases.energy(m, p, x, mode) - e0) / scale)
    assert worst < 1e-9 and run.energy_rel_error < 1e-9
    assert worst > 0  # measured along the dense output, not a constant


def test_legs_land_at_the_angle_of_attack_and_lift_off_with_zero_ground_force(biped):
    m, p = biped
    pv = p.vector()
    run = _walk(biped, stride=True).run
    weight = p.mass * p.gravity
    lifts = touchdowns = 0
    for ph in run.phases:
        kind, _, leg = ph.ended_by.partition("_")
        if kind == "touchdown":
            touchdowns += 1
            i = [lg.name for lg in m.legs].index(leg)
            foot = float(m.fn[f"touchdown_{leg}"](ph.x_end, pv)[2])
            x = ph.x_end.copy()
            x[4 + i] = foot
            length, force, _, _ = (np.asarray(a, dtype=float).ravel() for a in m.fn[f"leg_{leg}"](x, pv))
            assert abs(length[0] - 1.0) < 1e-12 and abs(force[0]) < 1e-8 * weight
            assert math.atan2(x[1], foot - x[0]) == pytest.approx(ALPHA0, abs=1e-12)
        elif kind == "liftoff":
            lifts += 1
            _, _, grf, _ = (np.asarray(a, dtype=float).ravel() for a in m.fn[f"leg_{leg}"](ph.x_end, pv))
            assert np.abs(grf).max() < 1e-9 * weight
    assert touchdowns == lifts == 2


def test_the_vertical_ground_force_has_two_humps(biped):
    """Walking's double-humped vertical ground force (Geyer et al. 2006, figure 1): the stance
    leg's force over one full contact, from its touchdown to its lift-off."""
    m, p = biped
    pv = p.vector()
    run = _walk(biped, stride=True).run
    # the right leg's contact: touchdown (end of phase 0) to lift-off (end of phase 3)
    ts, fz = [], []
    for j, (ph, sol) in enumerate(zip(run.phases[1:4], run.solutions[1:4])):
        t = np.linspace(ph.t_start, ph.t_end, 200)[(j > 0):]  # each phase boundary once
        ts.append(t)
        fz.append([float(np.asarray(m.fn.leg_right(x, pv)[2])[1, 0]) for x in sol(t).T])
    f = np.concatenate(fz) / (p.mass * p.gravity)
    peaks = [i for i in range(1, f.size - 1) if f[i] > f[i - 1] and f[i] >= f[i + 1]]
    assert len(peaks) == 2 and f[peaks].min() > 1.0 and f[peaks[0]:peaks[1]].min() < 1.0


def test_a_body_that_reaches_the_ground_is_a_fall(biped):
    m, p = biped
    # falling fast at VLO with little forward speed: it stumbles through the legs to the ground
    run = sections.section_map(m, p, "vlo", [0.95, -1.0], 812.0).run
    assert run.status == Status.SINGULAR_LEG and run.phases[-1].ended_by == "fall"


def test_a_bad_state_names_its_shape(biped):
    m, p = biped
    with pytest.raises(ValueError, match="hybrid state has 6 entries"):
        phases.simulate(m, p, np.zeros(4), m.mode(()))


def test_kinetic_and_gravitational_potential_energy_exchange_out_of_phase(biped):
    """Walking exchanges kinetic and gravitational potential energy like a pendulum (their
    correlation over the stride is −0.998, measured); the springs hold the rest."""
    m, p = biped
    pv = p.vector()
    run = _walk(biped, stride=True).run
    T, Vg = [], []
    for ph, sol in zip(run.phases, run.solutions):
        mode = m.mode(tuple(i for i, leg in enumerate(m.legs) if leg.name in ph.legs))
        for x in sol(np.linspace(ph.t_start, ph.t_end, 50)).T:
            T.append(float(m.fn[f"energy_{mode.name}"](x, pv)[1]))
            Vg.append(p.mass * p.gravity * x[1])
    assert np.corrcoef(T, Vg)[0, 1] < -0.99


def test_a_stance_leg_that_would_pull_is_spring_tension(biped):
    """A VLO above the leg's rest length would start the stance leg in tension: refused, no phase run."""
    m, p = biped
    run = sections.section_map(m, p, "vlo", [1.01, 0.0], 820.0).run
    assert run.status == Status.SPRING_TENSION and run.phases == () and run.t_end == 0.0
