"""Section maps and gaits of a legged model (rslip/sections.py): the bipedal SLIP's symmetric
walking gait of issue 16's acceptance, found by Newton on the VLO map at fixed energy."""
import math

import numpy as np
import pytest

from rslip import legged, sections
from rslip.params import Params


@pytest.fixture(scope="module")
def biped():
    m = legged.load("bipedal_slip")
    return m, Params.of(m, m=80, g=9.81, l0=1, k=2e4, alpha0=math.radians(69))


@pytest.fixture(scope="module")
def walk(biped):
    m, p = biped
    return sections.fixed_point(m, p, "vlo", [0.97, 0.05], 820.0)


def test_the_acceptance_walking_gait(walk):
    """k = 20 kN/m, α0 = 69°, E = 820 J, m = 80 kg, l0 = 1 m: at VLO height 0.9782 m and speed
    1.090 m/s; step length 0.561 m, step time 0.475 s, 0.120 s of it double support; unstable,
    a complex pair of multipliers of modulus 1.160 (issue 16)."""
    state = walk.to_dict()["section"]["state"]
    assert round(state["z"], 4) == 0.9782
    assert round(state["x_dot"], 3) == 1.090
    assert abs(state["z_dot"]) < 1e-9  # symmetric about VLO
    assert round(walk.step_length, 3) == 0.561
    assert round(walk.period, 3) == 0.475
    assert round(walk.double_support, 3) == 0.120
    assert walk.phases == ("left", "left_right", "right")
    lam = walk.eigenvalues
    assert lam.shape == (2,) and abs(lam[0].imag) > 0.1 and lam[1] == pytest.approx(np.conj(lam[0]), abs=1e-9)
    assert round(float(abs(lam[0])), 3) == 1.160 and not walk.stable
    assert walk.residual < 1e-12 and walk.energy_rel_error < 1e-9


def test_the_full_stride_map_is_the_step_map_twice(biped, walk):
    """The legs are identical, so the stride (VLO left → VLO left) is the step (VLO left → VLO
    right) applied twice: the same fixed point, its multipliers the squares of the step's."""
    m, p = biped
    stride = sections.fixed_point(m, p, "vlo", walk.state, 820.0, stride=True)
    np.testing.assert_allclose(stride.state, walk.state, atol=1e-10)
    assert stride.period == pytest.approx(2 * walk.period, rel=1e-10)
    assert stride.phases == ("left", "left_right", "right", "left_right", "left")
    np.testing.assert_allclose(np.sort_complex(stride.eigenvalues), np.sort_complex(walk.eigenvalues**2), atol=1e-6)


def test_fixed_points_finds_the_walking_gait_from_its_default_seeds(biped, walk):
    m, p = biped
    found = sections.fixed_points(m, p, "vlo", 820.0, seeds=sections.default_seeds(m, p, "vlo", n=3))
    assert any(np.max(np.abs(f.state - walk.state)) < 1e-9 for f in found)


def test_an_unreachable_section_state_names_the_energy(biped):
    m, p = biped
    with pytest.raises(ValueError, match="energy E = 100 is below the potential energy"):
        sections.section_map(m, p, "vlo", [0.97, 0.0], 100.0)
    with pytest.raises(ValueError, match=r"give its coordinates \(z, z_dot\)"):
        sections.section_map(m, p, "vlo", [0.97], 820.0)


def test_a_running_gait_of_the_biped_is_the_slip_fixed_point():
    """The same model runs (single stance and flight, the legs alternating): its apex gaits at
    k̃ = 25, α0 = β = 69° are the one-leg SLIP's fixed points at the same touchdown speed and
    landing angle (issue 16), multipliers included (a 1-D section map: its one eigenvalue is the
    SLIP's slope dα'/dα)."""
    from rslip import shooting
    from rslip.model import load
    beta = math.radians(69)
    m = legged.load("bipedal_slip")
    p = Params.dimensionless(m, k_tilde=25.0, alpha0=beta)
    gaits = sections.fixed_points(m, p, "apex", 2.0, seeds=[[0.95], [1.2]])  # E = 2 m g l0
    assert len(gaits) == 2 and all(g.phases == ("flight", "left", "flight") for g in gaits)
    slip = load("slip")
    ps = Params.dimensionless(slip, figure_k=25.0)
    zd = [math.sqrt(2 * (g.state[0] - math.sin(beta))) for g in gaits]  # falling to the touchdown height
    speeds = [math.hypot(g.fixed_rate[1], w) for g, w in zip(gaits, zd)]
    assert speeds[1] == pytest.approx(speeds[0], rel=1e-12)  # one energy, one touchdown speed
    fps = shooting.fixed_points_given_beta(slip, ps, speeds[0], beta)
    assert len(fps) == 2
    for g, w, f in zip(gaits, zd, sorted(fps, key=lambda f: f.alpha)):
        assert math.atan2(w, g.fixed_rate[1]) == pytest.approx(f.alpha, abs=1e-9)
        assert g.eigenvalues[0].real == pytest.approx(f.slope, abs=1e-6) and g.eigenvalues[0].imag == 0


def test_steps_to_fall_from_the_unstable_and_a_stable_walking_gait(biped, walk):
    """Off the unstable gait (|λ| = 1.16 per step) the biped falls; off the stable one at α0 = 72°,
    E = 830 J it walks the 24 steps."""
    m, p = biped
    off = sections.steps_to_fall(m, p, "vlo", walk.state + [0.003, 0.0], 820.0)
    assert off.reason is not None and 0 < off.steps < off.cap and off.states.shape == (off.steps + 1, 2)
    # the deviation grows by about the multipliers' modulus per step before the fall
    dev = np.abs(off.states[: off.steps] - walk.state).max(axis=1)
    assert dev[-1] > 3 * dev[0]
    p72 = p.replace(alpha0=math.radians(72))
    stable = sections.fixed_point(m, p72, "vlo", [0.985, 0.0], 830.0)
    on = sections.steps_to_fall(m, p72, "vlo", stable.state + [0.003, 0.0], 830.0)
    assert on.reason is None and on.steps == on.cap == 24
    # the deviation turns with the complex pair and shrinks by its modulus 0.878 per step
    # (0.878^24 = 0.04): after 24 steps it is below a tenth of its size over the first steps
    dev = np.abs(on.states - stable.state).max(axis=1)
    assert dev[-1] < 0.1 * dev[:4].max()


def test_at_a_given_speed_the_gait_is_the_fixed_energy_gait_of_its_energy(biped, walk):
    """--speed as the setting: Newton on s ↦ P(s; E(s, v)) at v = the gait's ẋ finds the same gait
    (to 1e-9) with E = 820 J, and the fixed-energy map's eigenvalues; a branch in β at that speed
    keeps ẋ = v at every point while its energy changes."""
    from rslip import section_branch
    m, p = biped
    at_v = sections.fixed_point(m, p, "vlo", [0.975, 0.02], None, speed=walk.speed)
    assert at_v.setting == "speed" and walk.setting == "energy"
    np.testing.assert_allclose(at_v.state, walk.state, atol=1e-9)
    assert at_v.energy == pytest.approx(820.0, abs=1e-8) and at_v.speed == walk.speed
    np.testing.assert_allclose(at_v.eigenvalues, walk.eigenvalues, atol=1e-6)
    e = sections.energy_at_speed(m, p, m.instances("vlo")[0], [0.975, 0.01], 1.05)
    assert e == pytest.approx(0.5 * 80 * (1.05**2 + 0.01**2) + 80 * 9.81 * 0.975 + 0.5 * 2e4 * 0.025**2, rel=1e-14)
    with pytest.raises(ValueError, match="give the energy or the speed, not both"):
        sections.section_map(m, p, "vlo", [0.975, 0.0], 820.0, speed=1.0)
    br = section_branch.continuation(m, p, "vlo", None, walk.state, parameter="beta", to=math.radians(69.4),
                                     steps=2, speed=1.09)
    assert br.end == "reached" and len(br.points) >= 3
    assert all(pt.gait.speed == 1.09 and pt.gait.residual < 1e-10 for pt in br.points)
    energies = [pt.gait.energy for pt in br.points]
    assert np.all(np.diff(energies) < 0)  # at a fixed speed, a steeper leg walks on less energy here
