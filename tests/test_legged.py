"""Legged models (derive/legs.py → generated/ → rslip/legged.py): the generated functions equal
the sympy derivation at random points, the declaration refuses what it cannot derive, and the
loader reads the legs, modes and sections."""
import math

import numpy as np
import pytest

from rslip import legged
from rslip.model import available

LEGGED = legged.available()


def test_legged_models_are_listed_apart_from_the_one_leg_models():
    assert "bipedal_slip" in LEGGED
    assert not set(LEGGED) & set(available())  # the one-leg tools never see them


def test_the_loader_reads_legs_modes_and_sections():
    m = legged.load("bipedal_slip")
    assert m.state_names == ("x", "z", "x_dot", "z_dot", "foot_left", "foot_right")
    assert [leg.name for leg in m.legs] == ["left", "right"] and m.nq == 2 and m.feet == slice(4, 6)
    assert [(md.name, md.legs) for md in m.modes] == [("flight", ()), ("left", (0,)), ("right", (1,)),
                                                       ("left_right", (0, 1))]
    assert m.mode((1, 0)).name == "left_right"
    vlo = m.instances("vlo")
    assert [s.name for s in vlo] == ["vlo_left", "vlo_right"] and vlo[1].mode.name == "right"
    assert vlo[0].coordinates == ("z", "z_dot") and vlo[0].energy_fixes == "x_dot" and vlo[0].symmetric
    assert m.instances("apex")[0].mode.flight
    with pytest.raises(ValueError, match="no section 'hop'.*vlo, apex"):
        m.instances("hop")
    with pytest.raises(ValueError, match="unknown legged model 'slip'"):
        legged.load("slip")


@pytest.mark.parametrize("name", LEGGED)
def test_generated_functions_equal_sympy(name, rng):
    sp = pytest.importorskip("sympy")
    import importlib

    from derive.legs import derive_legged
    decl = importlib.import_module(f"derive.models.{name}").MODEL
    model = legged.load(name)
    functions = derive_legged(decl)
    assert [f.name for f in functions] == list(model.fn)
    for fn in functions:
        cas = model.fn[fn.name]
        assert cas.name_in() == [n for n, _ in fn.inputs] and cas.name_out() == [n for n, _ in fn.outputs]
        syms = [s for _, group in fn.inputs for s in group]
        lam = [sp.lambdify(syms, mat, "numpy") for _, mat in fn.outputs]
        for _ in range(5):
            vals = rng.uniform(0.4, 0.8, size=len(syms))
            if "E" in [s.name for s in syms]:  # an energy above the potential: a real section state
                vals[[s.name for s in syms].index("E")] = 30.0
            groups, k = [], 0
            for _, group in fn.inputs:
                groups.append(vals[k:k + len(group)])
                k += len(group)
            outs = cas(*groups)
            outs = outs if isinstance(outs, (list, tuple)) else [outs]
            for got, f in zip(outs, lam):
                want = np.asarray(f(*vals), dtype=float)
                np.testing.assert_allclose(np.asarray(got).reshape(want.shape), want, rtol=1e-11, atol=1e-12,
                                           err_msg=fn.name)


def test_each_mode_is_gravity_plus_its_legs_ground_forces(rng):
    """m q̈ = Σ (stance legs' ground forces) + m g: the modes' equations against the legs' forces,
    and each leg's force along the foot → mass line with magnitude k (l0 − L)."""
    m = legged.load("bipedal_slip")
    mass, g, l0, k = 80.0, 9.81, 1.0, 2e4
    p = [mass, g, l0, k, math.radians(69)]
    for _ in range(5):
        x = np.array([rng.uniform(-0.2, 0.2), rng.uniform(0.85, 0.99), rng.uniform(0.5, 1.5),
                      rng.uniform(-0.3, 0.3), rng.uniform(-0.4, -0.1), rng.uniform(0.1, 0.4)])
        for mode in m.modes:
            acc = np.asarray(m.fn[f"ode_{mode.name}"](x, p), dtype=float).ravel()
            np.testing.assert_allclose(acc[:2], x[2:4])
            assert np.all(acc[4:] == 0)  # the feet stay put
            force = np.array([0.0, -mass * g])
            for i in mode.legs:
                leg = m.legs[i].name
                length, f, grf, hip = (np.asarray(a, dtype=float).ravel() for a in m.fn[f"leg_{leg}"](x, p))
                np.testing.assert_allclose(hip, x[:2])  # a point mass: the hip is the mass
                d = np.array([x[0] - x[4 + i], x[1]])
                np.testing.assert_allclose(length[0], np.hypot(*d), rtol=1e-14)
                np.testing.assert_allclose(f[0], k * (l0 - length[0]), rtol=1e-12)
                np.testing.assert_allclose(grf, f[0] * d / length[0], rtol=1e-12)
                force += grf
            np.testing.assert_allclose(mass * acc[2:4], force, rtol=1e-12, atol=1e-9)


def test_a_legged_declaration_refuses_what_it_cannot_derive():
    sp = pytest.importorskip("sympy")
    import dataclasses

    from derive.legs import SpringLeg
    from derive.models import bipedal_slip as b
    decl = b.MODEL
    L = sp.Symbol("L")
    loaded = SpringLeg("left", "a leg loaded at rest", L, b.k * (b.l0 - L) + b.m * b.g, b.l0, b.alpha0)
    with pytest.raises(ValueError, match="leg left: the force must vanish at the rest length"):
        dataclasses.replace(decl, legs=(loaded, decl.legs[1]))
    with pytest.raises(ValueError, match="leg names must be unique"):
        dataclasses.replace(decl, legs=(decl.legs[0], decl.legs[0]))
    damped = dataclasses.replace(decl.legs[0], force=decl.legs[0].force - b.x_dot)
    with pytest.raises(ValueError, match="force law may use its length"):
        dataclasses.replace(decl, legs=(damped, decl.legs[1]))
    open_section = dataclasses.replace(decl.sections[0], coordinates=(b.z,))
    with pytest.raises(ValueError, match=r"section vlo leaves \['z_dot'\] undetermined"):
        dataclasses.replace(decl, sections=(open_section,))


def test_a_body_frame_angle_of_attack_turns_with_the_pitch():
    """A leg declared with frame="body" lands at α from the body's axis: its foot, held at l0
    from the hip, points α − pitch below the horizontal."""
    sp = pytest.importorskip("sympy")
    import dataclasses

    from derive.legs import derive_legged
    from derive.models import bounding_quadruped as q
    decl = q.MODEL
    body = dataclasses.replace(decl, legs=tuple(dataclasses.replace(leg, frame="body") for leg in decl.legs))
    fn = {f.name: f for f in derive_legged(body)}["touchdown_front"]
    syms = [s for _, group in fn.inputs for s in group]
    guard, _, foot = (sp.lambdify(syms, mat, "numpy") for _, mat in fn.outputs)
    x = dict(x=0.1, z=0.9, pitch=0.2, x_dot=1, z_dot=0, pitch_dot=0, foot_hind=0, foot_front=0)
    p = dict(m=1, g=1, l0=1, k=20, J=0.5, d=0.85, alpha_hind=1.2, alpha_front=1.2)
    vals = [x.get(s.name, p.get(s.name)) for s in syms]
    hip = np.array([0.1 + 0.85 * math.cos(0.2), 0.9 + 0.85 * math.sin(0.2)])
    world = 1.2 - 0.2
    assert float(foot(*vals)[0, 0]) == pytest.approx(hip[0] + math.cos(world), abs=1e-14)
    assert float(guard(*vals)[0, 0]) == pytest.approx(-(hip[1] - math.sin(world)), abs=1e-14)
