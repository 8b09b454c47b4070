"""Multi-phase collocation of a legged model's gait (rslip/multiphase.py) against shooting on the
accurate multi-phase stride (rslip/sections.py): the bipedal SLIP's walking gaits of issue 16."""
import math

import numpy as np
import pytest

from rslip import legged, multiphase, sections
from rslip.params import Params


def _params(alpha0_deg):
    m = legged.load("bipedal_slip")
    return m, Params.of(m, m=80, g=9.81, l0=1, k=2e4, alpha0=math.radians(alpha0_deg))


def _agree(m, p, gait, energy):
    col = multiphase.solve(m, p, "vlo", gait.state, energy)
    assert col.success and col.phases == gait.phases
    np.testing.assert_allclose(col.state, gait.state, atol=1e-9)
    np.testing.assert_allclose(np.sort_complex(col.eigenvalues), np.sort_complex(gait.eigenvalues), atol=1e-6)
    assert col.resimulation_residual < 1e-9
    return col


def test_collocation_finds_the_acceptance_gait_and_agrees_with_shooting():
    m, p = _params(69)
    shoot = sections.fixed_point(m, p, "vlo", [0.97, 0.05], 820.0)
    # from a guess away from the gait: the phase sequence and first guess are the accurate map's there
    col = multiphase.solve(m, p, "vlo", [0.975, 0.02], 820.0)
    assert col.success and col.phases == ("left", "left_right", "right")
    np.testing.assert_allclose(col.state, shoot.state, atol=1e-9)
    np.testing.assert_allclose(np.sort_complex(col.eigenvalues), np.sort_complex(shoot.eigenvalues), atol=1e-6)
    assert round(float(abs(col.eigenvalues[0])), 3) == 1.160
    assert col.period == pytest.approx(shoot.period, abs=1e-9)
    assert col.step_length == pytest.approx(shoot.step_length, abs=1e-9)
    assert col.double_support == pytest.approx(shoot.double_support, abs=1e-9)
    assert col.resimulation_residual < 1e-9


def test_a_stable_walking_gait_at_a_steeper_leg_and_more_energy():
    """α0 = 72°, E = 830 J: a stable walking gait (every multiplier inside the unit circle), found
    alike by both methods."""
    m, p = _params(72)
    shoot = sections.fixed_point(m, p, "vlo", [0.985, 0.0], 830.0)
    assert shoot.stable and np.abs(shoot.eigenvalues).max() == pytest.approx(0.8778, abs=1e-4)
    assert _agree(m, p, shoot, 830.0).stable


@pytest.mark.slow
def test_walking_gaits_over_a_grid_of_settings_agree():
    """α0 = 66…72°, E = 800…830 J at k = 20 kN/m (issue 16's 4 × 3 grid). Measured: from the seeds
    z = 0.93, 0.95, 0.97, 0.99 m shooting finds 13 symmetric walking gaits, at least one at each of
    the 12 settings (two at α0 = 68°, E = 800 J: z = 0.9277 m, stable, and 0.9785 m); collocation
    agrees with each, to 4e-11 in the state and 6e-8 in the eigenvalues."""
    found = 0
    for a in (66, 68, 70, 72):
        m, p = _params(a)
        for energy in (800.0, 815.0, 830.0):
            gaits = sections.fixed_points(m, p, "vlo", energy, seeds=[[z, 0.0] for z in (0.93, 0.95, 0.97, 0.99)])
            assert gaits, (a, energy)
            for g in gaits:
                _agree(m, p, g, energy)
            found += len(gaits)
    assert found == 13
