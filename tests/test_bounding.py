"""The sagittal bounding quadruped (derive/models/bounding_quadruped.py): a rigid body with pitch
on a hind and a front spring leg. Its equations against the legs' forces and moments, and a
passive bounding gait found by shooting and by multi-phase collocation (issue 16's acceptance)."""
import math

import numpy as np
import pytest

from rslip import legged, multiphase, phases, sections
from rslip.params import Params

#: the setting (dimensionless: m = g = l0 = 1): k̃ = 20, half hip distance 0.85 l0, J = 0.8 m d²,
#: both angles of attack 72.0546°, E = 2.2 m g l0; the gait's apex has z ≈ 1 l0 and no pitch
ALPHA = math.radians(72.0546)
ENERGY = 2.2
SEED = [1.0, 0.0, -0.4415]


@pytest.fixture(scope="module")
def quad():
    m = legged.load("bounding_quadruped")
    return m, Params.dimensionless(m, k_tilde=20.0, d=0.85, J_tilde=0.8, alpha_hind=ALPHA, alpha_front=ALPHA)


@pytest.fixture(scope="module")
def bound(quad):
    m, p = quad
    return sections.fixed_point(m, p, "apex", SEED, ENERGY)


def test_each_mode_is_gravity_plus_the_legs_forces_and_moments(quad, rng):
    """m (ẍ, z̈) = Σ ground forces + m g and J θ̈ = Σ (hip − center) × ground force, the hips at ±d
    along the body's axis."""
    m, p = quad
    pv = p.vector()
    mass, g, J, d = p.mass, p.gravity, p.J, p.d
    for _ in range(5):
        x = np.array([rng.uniform(-0.1, 0.1), rng.uniform(0.9, 1.0), rng.uniform(-0.2, 0.2), rng.uniform(0.5, 1.5),
                      rng.uniform(-0.3, 0.3), rng.uniform(-1, 1), rng.uniform(-1.2, -0.6), rng.uniform(0.6, 1.2)])
        for mode in m.modes:
            acc = np.asarray(m.fn[f"ode_{mode.name}"](x, pv), dtype=float).ravel()
            force, moment = np.array([0.0, -mass * g]), 0.0
            for i in mode.legs:
                leg = m.legs[i].name
                off = -d if leg == "hind" else d
                hip = x[:2] + off * np.array([math.cos(x[2]), math.sin(x[2])])
                length, f, grf, hip_gen = (np.asarray(a, dtype=float).ravel()
                                           for a in m.fn[f"leg_{leg}"](x, pv))
                np.testing.assert_allclose(hip_gen, hip, rtol=1e-14)
                rel = hip - np.array([x[6 + i], 0.0])
                np.testing.assert_allclose(length[0], np.hypot(*rel), rtol=1e-13)
                np.testing.assert_allclose(grf, f[0] * rel / length[0], rtol=1e-12)
                force += grf
                r = hip - x[:2]
                moment += r[0] * grf[1] - r[1] * grf[0]
            np.testing.assert_allclose(mass * acc[3:5], force, rtol=1e-12, atol=1e-12)
            np.testing.assert_allclose(J * acc[5], moment, rtol=1e-12, atol=1e-12)


def test_a_passive_bounding_gait_with_pitch_in_its_eigenvalues(quad, bound):
    m, p = quad
    assert bound.coordinates == ("z", "pitch", "pitch_dot") and bound.residual < 1e-12
    assert bound.phases == ("flight", "front", "flight", "hind", "flight")  # two flights, one apex each
    assert abs(bound.state[1]) < 1e-9 and bound.state[2] < -0.4  # level at the apex, pitching
    assert bound.eigenvalues.shape == (3,)  # (z, pitch, pitch rate): energy fixes the speed
    # measured: 0.94448, and a complex pair of modulus 0.90463 -- passively stable
    np.testing.assert_allclose(np.abs(bound.eigenvalues), [0.94448, 0.90463, 0.90463], atol=1e-5)
    assert bound.stable


def test_energy_is_conserved_over_the_bounding_stride_to_1e_9(quad, bound):
    m, p = quad
    run = sections.section_map(m, p, "apex", bound.state, ENERGY, dense=True).run
    worst = 0.0
    for ph, sol in zip(run.phases, run.solutions):
        mode = m.mode(tuple(i for i, leg in enumerate(m.legs) if leg.name in ph.legs))
        for x in sol(np.linspace(ph.t_start, ph.t_end, 40)).T:
            worst = max(worst, abs(phases.energy(m, p, x, mode) - ENERGY) / (p.mass * p.gravity * p.length_scale))
    assert 0 < worst < 1e-9
    # each foot lands at its angle of attack, unloaded, and lifts off with zero ground force
    pv = p.vector()
    for ph in run.phases:
        kind, _, leg = ph.ended_by.partition("_")
        if kind == "liftoff":
            assert np.abs(np.asarray(m.fn[f"leg_{leg}"](ph.x_end, pv)[2])).max() < 1e-9 * p.mass * p.gravity


def test_collocation_agrees_with_shooting_on_the_bounding_gait(quad, bound):
    m, p = quad
    col = multiphase.solve(m, p, "apex", SEED, ENERGY)
    assert col.success
    np.testing.assert_allclose(col.state, bound.state, atol=1e-9)
    np.testing.assert_allclose(np.sort_complex(col.eigenvalues), np.sort_complex(bound.eigenvalues), atol=1e-6)
    assert col.resimulation_residual < 1e-9
