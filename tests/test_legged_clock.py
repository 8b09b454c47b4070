"""A clock-driven leg force (derive/legs.py, ``SpringLeg.time``): a legged model file written outside
the zoo, tests/data/clock_biped.py (the damped bipedal SLIP with a hip torque
tau_0 + tau_1 sin(omega t), t the time since each leg's own touchdown), derived into a temporary
folder (``python -m derive --models DIR --out GEN``) and loaded with ``RSLIP_GENERATED=GEN``.

Each leg's clock is in the hybrid state, restarts at its touchdown, and the VLO of each leg
carries its own; with tau_1 = 0 it is the damped bipedal SLIP; its gaits by shooting and by
collocation agree.
"""
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("sympy")

from rslip import legged, sections  # noqa: E402
from rslip.model import ENV  # noqa: E402
from rslip.params import Params  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
SI = dict(m=80.0, g=9.81, l0=1.0, k=2e4, alpha0=math.radians(69), c=50.0)
#: the damped bipedal SLIP's walking gait at tau_h = 4 N m (tests/test_legged_forces.py), at VLO
DAMPED = np.array([0.97931188, 0.02495813, 1.10951536])


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("clock")
    models, gen = tmp / "models", tmp / "generated"
    models.mkdir()
    shutil.copy(ROOT / "tests" / "data" / "clock_biped.py", models / "clock_biped.py")
    r = subprocess.run([sys.executable, "-m", "derive", "--models", str(models), "--out", str(gen)], cwd=ROOT,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    return gen


@pytest.fixture
def clock(generated, monkeypatch):
    monkeypatch.setenv(ENV, str(generated))
    return legged.load("clock_biped")


def test_each_leg_has_its_clock_restarted_at_its_touchdown(clock, monkeypatch):
    """The clocks t_left, t_right are state entries and the VLO's coordinates carry the stance leg's;
    from the left VLO at t_left = 0.1 s the step returns at the right VLO with t_right the time since
    the right leg's touchdown (double support plus its single support to the VLO), and with
    tau_1 = 0 the step is the damped bipedal SLIP's at tau_h = tau_0 (to 1e-9), energy balanced."""
    m = clock
    assert m.clocks == ((0, 6), (1, 7)) and m.clock(1) == 7 and m.state_names[6:] == ("t_left", "t_right", "W")
    assert [s.coordinates for s in m.instances("vlo")] == [("z", "z_dot", "x_dot", "t_left"),
                                                           ("z", "z_dot", "x_dot", "t_right")]
    p = Params.of(m, **SI, tau_0=4.0, tau_1=0.0, omega=math.pi / 0.47)
    step = sections.section_map(m, p, "vlo", [*DAMPED, 0.1], None)
    run = step.run
    assert step.ok and run.sequence == ("left", "left_right", "right") and step.end is not None
    assert step.end.name == "vlo_right" and step.s_next is not None
    assert step.s_next[3] == pytest.approx(run.phases[1].duration + run.phases[2].duration, abs=1e-12)
    assert run.x_end[6] == pytest.approx(0.1 + run.t_end, abs=1e-12)  # the left clock ran on
    monkeypatch.delenv(ENV)  # the zoo's damped bipedal SLIP
    d = legged.load("damped_bipedal_slip")
    same = sections.section_map(d, Params.of(d, **SI, tau_h=4.0), "vlo", DAMPED, None)
    assert same.s_next is not None
    np.testing.assert_allclose(step.s_next[:3], same.s_next, atol=1e-9)
    assert step.period == pytest.approx(same.period, abs=1e-9) and run.energy_rel_error < 1e-9
    # a clock-driven torque: the step depends on the stance leg's clock at the VLO, energy balanced
    p1 = p.replace(tau_0=2.0, tau_1=3.0)
    a, b = (sections.section_map(m, p1, "vlo", [*DAMPED, t], None) for t in (0.1, 0.12))
    assert a.s_next is not None and b.s_next is not None and abs(a.s_next[2] - b.s_next[2]) > 1e-4
    assert a.run.energy_rel_error < 1e-9 and abs(a.run.x_end[m.work]) > 1e-2


@pytest.mark.slow
def test_a_clock_driven_gait_by_shooting_and_by_collocation(clock):
    from rslip import multiphase
    m = clock
    p = Params.of(m, **SI, tau_0=2.0, tau_1=3.0, omega=math.pi / 0.47)
    gait = sections.fixed_point(m, p, "vlo", [*DAMPED, 0.29], None)
    assert gait.eigenvalues.shape == (4,) and gait.residual < 1e-12 and gait.energy_rel_error < 1e-9
    col = multiphase.solve(m, p, "vlo", gait.state, None)
    assert col.success and col.phases == gait.phases
    np.testing.assert_allclose(col.state, gait.state, atol=1e-9)
    np.testing.assert_allclose(np.sort_complex(col.eigenvalues), np.sort_complex(gait.eigenvalues), atol=1e-6)


def test_the_legged_engine_runs_the_clock_biped_as_the_accurate_stride(clock, rng):
    """The engine (rslip/legged_kernel.c.in) on the clock-driven biped: each leg's clock restarted
    at its touchdown, a VLO coordinate of its own. Over 20 random section states (z, ż, ẋ, the
    stance leg's clock) the same status and phase ends as the accurate stride, the next section
    state -- the new stance leg's clock included -- to 1e-11, the energy balance to 1e-9."""
    from rslip.compiled import compiler
    from rslip.legged_engine import LeggedEngine
    if compiler() is None:
        pytest.skip("the legged kernel needs a C compiler")
    m = clock
    p = Params.of(m, **SI, tau_0=2.0, tau_1=3.0, omega=math.pi / 0.47)
    S = np.c_[rng.uniform(0.95, 1.0, 20), rng.uniform(-0.3, 0.3, 20), rng.uniform(0.8, 1.4, 20),
              rng.uniform(0.0, 0.3, 20)]
    r = LeggedEngine(m).section_maps(p, "vlo", S, None)
    acc = [sections.section_map(m, p, "vlo", s, None) for s in S]
    assert sum(a.ok for a in acc) >= 8 and len({a.status for a in acc}) >= 2
    for i, a in enumerate(acc):
        assert r.first_status[i] == int(a.status) and r.ended_by[i] == tuple(ph.ended_by for ph in a.run.phases)
        if a.ok:
            assert r.end[i] == a.end.name
            np.testing.assert_allclose(r.s_next[i], a.s_next, rtol=0, atol=1e-11)
            assert 0 < r.energy_rel_error[i] < 1e-9
            # the new stance leg's clock: its time since touchdown, not the time since the start
            assert r.s_next[i][3] < r.period[i] - 0.01
