"""Legs with forces beyond their springs (derive/legs.py: a damper and a hip torque per leg): the
damped bipedal SLIP against its conservative base, its equations against the legs' ground forces,
the energy balance E(t1) − E(t0) = ∫ P dt over a step (lift-off losses included), the ground force
at lift-off, and its walking gait by shooting and by collocation (issue 16, item 1)."""
import math

import numpy as np
import pytest
from scipy.integrate import simpson

from rslip import legged, multiphase, sections
from rslip.params import Params
from rslip.status import Status

SI = dict(m=80.0, g=9.81, l0=1.0, k=2e4)
#: the damped walking gait of the README: c = 50 N s/m, tau_h = 4 N m, alpha0 = 69 degrees, at VLO
GAIT = np.array([0.97931188, 0.02495813, 1.10951536])


@pytest.fixture(scope="module")
def damped():
    m = legged.load("damped_bipedal_slip")
    return m, Params.of(m, **SI, alpha0=math.radians(69), c=50.0, tau_h=4.0)


@pytest.fixture(scope="module")
def gait(damped):
    m, p = damped
    return sections.fixed_point(m, p, "vlo", GAIT, None)


def test_the_damped_model_is_non_conservative_with_a_free_section():
    m = legged.load("damped_bipedal_slip")
    assert not m.conservative and m.state_names[-1] == "W" and m.work == m.nx - 1
    vlo = m.instances("vlo")[0]
    assert vlo.free and vlo.coordinates == ("z", "z_dot", "x_dot") and vlo.energy_fixes == "x_dot"
    base = legged.load("bipedal_slip")
    assert base.conservative and base.work is None and not base.instances("vlo")[0].free


@pytest.mark.parametrize("section, s, energy", [("vlo", [0.975, -0.03], 820.0), ("vlo", [0.97, 0.02], 805.0),
                                                ("apex", [1.0], 2.0 * 80 * 9.81 * 1.1)])
def test_with_the_forces_off_it_is_the_bipedal_slip(section, s, energy):
    """c = tau_h = 0: every step (walking from a VLO, running from an apex) is the conservative
    model's, from the same state (the free section given the rate the energy fixes there), to
    1e-9: the next section state, the phases, the period and the step length."""
    base, m = legged.load("bipedal_slip"), legged.load("damped_bipedal_slip")
    beta = math.radians(69) if section == "vlo" else math.radians(72)
    k = 2e4 if section == "vlo" else 25 * 80 * 9.81
    pb = Params.of(base, **{**SI, "k": k}, alpha0=beta)
    pd = Params.of(m, **{**SI, "k": k}, alpha0=beta, c=0.0, tau_h=0.0)
    one = sections.section_map(base, pb, section, s, energy)
    speed = float(one.run.x0[base.state_names.index("x_dot")])
    two = sections.section_map(m, pd, section, [*s, speed], None)
    assert one.ok and two.ok and one.run.sequence == two.run.sequence
    assert len(one.run.sequence) >= 3  # a real step: touchdowns and lift-offs on the way
    assert one.s_next is not None and two.s_next is not None
    np.testing.assert_allclose(two.s_next[:-1], one.s_next, atol=1e-9)
    assert two.s_next[-1] == pytest.approx(float(one.run.x_end[2]), abs=1e-9)
    assert two.period == pytest.approx(one.period, abs=1e-9)
    assert two.step_length == pytest.approx(one.step_length, abs=1e-9)
    assert abs(two.run.x_end[m.work]) < 1e-12  # no work without forces


def test_each_mode_is_gravity_plus_its_legs_ground_forces_and_the_power_is_theirs(damped, rng):
    """m (ẍ, z̈) = Σ (stance legs' ground forces) + m g, each ground force the axial force
    k (l0 − L) − c L̇ along foot → mass plus tau_h / L across the leg (forward: (sin ψ, cos ψ));
    the power is the damper's and the torque's, −c L̇² + tau_h ψ̇ per leg, and the work's rate."""
    m, p = damped
    mass, g, l0, k, c, tau = 80.0, 9.81, 1.0, 2e4, 50.0, 4.0
    pv = p.vector()
    for _ in range(5):
        x = np.array([rng.uniform(-0.2, 0.2), rng.uniform(0.85, 0.99), rng.uniform(0.5, 1.5),
                      rng.uniform(-0.3, 0.3), rng.uniform(-0.4, -0.1), rng.uniform(0.1, 0.4), 0.0])
        v = x[2:4]
        for mode in m.modes:
            xdot = np.asarray(m.fn[f"ode_{mode.name}"](x, pv), dtype=float).ravel()
            force, power = np.array([0.0, -mass * g]), 0.0
            for i in mode.legs:
                leg = m.legs[i].name
                length, f, grf, _ = (np.asarray(a, dtype=float).ravel() for a in m.fn[f"leg_{leg}"](x, pv))
                d = np.array([x[0] - x[4 + i], x[1]])
                L = np.hypot(*d)
                L_dot = d @ v / L
                psi = math.atan2(d[1], -d[0])
                psi_dot = (np.array([math.sin(psi), math.cos(psi)]) / L) @ v
                assert f[0] == pytest.approx(k * (l0 - L) - c * L_dot, rel=1e-12)
                want = f[0] * d / L + tau / L * np.array([math.sin(psi), math.cos(psi)])
                np.testing.assert_allclose(grf, want, rtol=1e-12, atol=1e-9)
                force += grf
                power += -c * L_dot**2 + tau * psi_dot
            np.testing.assert_allclose(mass * xdot[2:4], force, rtol=1e-12, atol=1e-9)
            P = float(np.asarray(m.fn[f"power_{mode.name}"](x, pv)).ravel()[0])
            assert P == pytest.approx(power, rel=1e-12, abs=1e-12) and xdot[-1] == pytest.approx(P, abs=1e-12)


def test_the_energy_balance_over_a_step_is_the_integrated_power(damped, gait):
    """E(t1) − E(t0) = ∫ P dt − Σ (spring energy a damped leg still holds at its lift-off), with
    P from power_<mode> along the accurate step (Simpson's rule on each phase), independent of
    the work W the run integrates; and both to 1e-9 of m g l0."""
    m, p = damped
    step = sections.section_map(m, p, "vlo", gait.state, None, dense=True)
    run = step.run
    pv = p.vector()
    assert run.ok and run.energy_rel_error < 1e-9
    work, lost = 0.0, 0.0
    for ph, sol in zip(run.phases, run.solutions):
        mode = m.mode(tuple(m.legs.index(next(lg for lg in m.legs if lg.name == n)) for n in ph.legs))
        ts = np.linspace(ph.t_start, ph.t_end, 2001)
        P = [float(np.asarray(m.fn[f"power_{mode.name}"](sol(t), pv)).ravel()[0]) for t in ts]
        work += simpson(P, x=ts)
        if ph.ended_by.startswith("liftoff_"):
            L = float(np.asarray(m.fn[f"leg_{ph.ended_by[8:]}"](ph.x_end, pv)[0]).ravel()[0])
            lost += 0.5 * 2e4 * (1.0 - L) ** 2
    e0 = sections.state_energy(m, p, step.start, run.x0)
    e1 = sections.state_energy(m, p, step.end, run.x_end)
    scale = 80 * 9.81 * 1.0
    assert abs(work) > 1e-3 and lost > 1e-6  # the forces do work, and a damped leg leaves loaded
    assert abs((e1 - e0) - (work - lost)) / scale < 1e-9
    assert abs((e1 - e0) - run.x_end[m.work]) / scale < 1e-12
    assert abs(e1 - e0) / scale < 1e-9  # a gait: what the dampers take, the torques put back


def test_at_lift_off_the_ground_stops_pushing_and_it_never_pulls(damped, gait):
    """At each lift-off the larger guard component is zero: here the trailing leg's vertical
    ground force, with its axial force (spring, damper, torque's reaction) still pushing; over
    every stance the vertical ground force stays ≥ 0 and the axial force ≥ 0."""
    m, p = damped
    run = sections.section_map(m, p, "vlo", gait.state, None, dense=True).run
    pv = p.vector()
    ended = [ph for ph in run.phases if ph.ended_by.startswith("liftoff_")]
    assert ended
    for ph in ended:
        leg = ph.ended_by[8:]
        g_F, g_fz = np.asarray(m.fn[f"liftoff_{leg}"](ph.x_end, pv)[1], dtype=float).ravel()
        assert abs(g_fz) < 1e-9 and g_F < -1e-4  # the ground force's zero, not the axial force's
    for ph, sol in zip(run.phases, run.solutions):
        for leg in ph.legs:
            for t in np.linspace(ph.t_start, ph.t_end, 200):
                _, f, grf, _ = (np.asarray(a, dtype=float).ravel() for a in m.fn[f"leg_{leg}"](sol(t), pv))
                assert grf[1] >= -1e-9 * 80 * 9.81 and f[0] >= -1e-9 * 80 * 9.81


def test_a_leg_that_would_land_pulling_is_refused(damped):
    """The right leg lands (its foot l0 ahead of the mass, in double support): moving away from
    the foot (L̇ > 0) its damper would pull, spring tension; moving towards it, it lands."""
    from rslip.phases import _landing
    m, p = damped
    z = 0.95
    x = np.array([0.0, z, 1.0, 0.5, -0.3, math.sqrt(1.0 - z**2), 0.0])  # L̇ = d·v/L = 0.163 > 0
    assert _landing(m, p.vector(), x, m.mode((0, 1)), 1, 1.0, 1.0) == Status.SPRING_TENSION
    x[3] = -0.5  # descending: L̇ < 0, the damper pushes
    assert _landing(m, p.vector(), x, m.mode((0, 1)), 1, 1.0, 1.0) is None


def test_the_damped_walking_gait_by_shooting_and_by_collocation(damped, gait):
    """A stable walking gait where the torques put back what the dampers take: every eigenvalue of
    the 3-D VLO map (z, ż, ẋ: the speed is free) inside the unit circle; collocation over its phase
    sequence agrees with shooting to 1e-9 in the section state and 1e-6 in the eigenvalues."""
    m, p = damped
    assert gait.setting == "free" and gait.phases == ("left", "left_right", "right")
    assert gait.eigenvalues.shape == (3,) and gait.stable and gait.residual < 1e-12
    np.testing.assert_allclose(gait.state, GAIT, atol=1e-7)
    col = multiphase.solve(m, p, "vlo", gait.state + [0.002, -0.005, 0.01], None)
    assert col.success and col.phases == gait.phases
    np.testing.assert_allclose(col.state, gait.state, atol=1e-9)
    np.testing.assert_allclose(np.sort_complex(col.eigenvalues), np.sort_complex(gait.eigenvalues), atol=1e-6)
    assert col.resimulation_residual < 1e-9
    assert col.energy == pytest.approx(gait.energy, abs=1e-6)


def test_a_legged_declaration_refuses_bad_forces():
    sp = pytest.importorskip("sympy")
    import dataclasses

    from derive.models import damped_bipedal_slip as d
    decl = d.MODEL
    leg = decl.legs[0]
    with pytest.raises(ValueError, match="leg left: forces is \\(axial force, hip torque\\)"):
        dataclasses.replace(decl, legs=(dataclasses.replace(leg, forces=(0, 0, 1)), decl.legs[1]))
    with pytest.raises(ValueError, match="leg left: dissipation may use the leg's declared"):
        dataclasses.replace(decl, legs=(dataclasses.replace(leg, dissipation=sp.Symbol("x_dot") ** 2),
                                        decl.legs[1]))
    with pytest.raises(ValueError, match="leg left: its length, rate and angle symbols must be distinct"):
        dataclasses.replace(decl, legs=(dataclasses.replace(leg, rate=d.k), decl.legs[1]))
    assert not decl.conservative and d.base.MODEL.conservative


def test_a_rigid_body_takes_the_hip_torques_reaction(rng):
    """The bounding quadruped's legs given a damper and a hip torque (declared in the test): in every
    mode, Newton–Euler holds for the rigid body, m (ẍ, z̈ + g) = Σ f and J θ̈ = Σ (hip − com) × f
    + Σ τ_h (each stance leg's torque reacts on the body), f each leg's ground force; and the
    power of the forces beyond the springs is Σ (f · v_hip + τ_h θ̇) − Σ F_spring L̇."""
    sp = pytest.importorskip("sympy")
    import dataclasses

    from derive.legs import derive_legged
    from derive.model import Quantity
    from derive.models import bounding_quadruped as q
    c, tau = sp.symbols("c tau_h", nonnegative=True)
    legs = []
    for leg in q.MODEL.legs:
        L_dot = sp.Symbol(f"L_dot_{leg.name}")
        legs.append(dataclasses.replace(leg, rate=L_dot, dissipation=c * L_dot**2 / 2, forces=(0, tau)))
    decl = dataclasses.replace(q.MODEL, name="damped_bound", legs=tuple(legs), params=q.MODEL.params + (
        Quantity(c, "leg damping", "mass/time"), Quantity(tau, "hip torque", "mass length^2/time^2")))
    fns = {f.name: f for f in derive_legged(decl)}
    lam: dict = {}

    def call(name, *vals):
        if name not in lam:
            fn = fns[name]
            syms = [s for _, group in fn.inputs for s in group]
            lam[name] = [sp.lambdify(syms, mat, "numpy") for _, mat in fn.outputs]
        flat = [v for group in vals for v in group]
        return [np.asarray(f(*flat), dtype=float).ravel() for f in lam[name]]

    mass, g, l0, k, J, d, cv, tv = 1.0, 1.0, 1.0, 20.0, 0.58, 0.85, 0.3, 0.07
    p = [mass, g, l0, k, J, d, 1.2, 1.25, cv, tv]
    for _ in range(3):
        x = np.array([rng.uniform(-0.1, 0.1), rng.uniform(0.85, 0.95), rng.uniform(-0.1, 0.1), rng.uniform(0.8, 1.2),
                      rng.uniform(-0.2, 0.2), rng.uniform(-0.4, 0.4), 0.0, 0.0, 0.0])
        x[6], x[7] = x[0] - d * math.cos(x[2]) + 0.3, x[0] + d * math.cos(x[2]) + 0.3  # feet ahead of the hips
        for mode in ("hind", "front", "hind_front"):
            (xdot,) = call(f"ode_{mode}", x, p)
            (P,) = call(f"power_{mode}", x, p)
            force, moment, power = np.array([0.0, -mass * g]), 0.0, 0.0
            for i, leg in enumerate(("hind", "front")):
                if leg not in mode.split("_"):
                    continue
                length, f, grf, hip = call(f"leg_{leg}", x, p)
                r = hip - x[:2]
                v_hip = x[3:5] + x[5] * np.array([-r[1], r[0]])
                rel = hip - np.array([x[6 + i], 0.0])
                L_dot = rel @ v_hip / length[0]
                force += grf
                moment += r[0] * grf[1] - r[1] * grf[0] + tv
                power += grf @ v_hip + tv * x[5] - k * (l0 - length[0]) * L_dot
            np.testing.assert_allclose(mass * (xdot[3:5] + [0, 0]), force, rtol=1e-11, atol=1e-12)
            assert J * xdot[5] == pytest.approx(moment, rel=1e-11, abs=1e-12)
            assert P[0] == pytest.approx(power, rel=1e-11, abs=1e-12) and xdot[-1] == pytest.approx(P[0], abs=1e-12)
