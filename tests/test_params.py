"""Parameters: one generic type from the declarations; table 3, the k10% rule (eq. 18-20),
validation naming the parameter, and the landing-angle map of section 4.2."""
import dataclasses
import math

import numpy as np
import pytest

from rslip.model import available, load
from rslip.paper.constants import beta_rslip_from_slip, beta_slip_from_rslip
from rslip.params import Params, si_unit
from rslip.robot import robot

from support import dimensionless

RSLIP = load("rslip")


def test_table3_dimensionless_groups_of_the_robot():
    p = Params.from_robot(RSLIP, robot("rhex2014"))
    assert p.kt_tilde == pytest.approx(2.25, rel=0.01)
    assert p.k10_tilde == pytest.approx(9.50, rel=0.01)
    assert p.k10 == pytest.approx(4276.6, rel=0.01)
    assert (p.m, p.r, p.l, p.k_t) == (6.884, 0.075, 0.082, 22.8)


def test_k10_rule_by_geometry():
    """Rebuild eq. (18)-(20) from figure 4's triangle: compress the contact→mass distance from l0
    to 0.9 l0 about the contact point and measure the force needed by moment balance."""
    r, l, kt = 0.5, 0.55, 3.0
    l0 = 2 * r
    la = math.sqrt(l0**2 - l**2)  # spring point to contact (Thales: right angle at P_T)
    # angle at P_T between bar and P_T->contact when |mass-contact| = 0.9 l0 (law of cosines)
    phi = math.acos((l**2 + la**2 - (0.9 * l0) ** 2) / (2 * l * la))
    torque = kt * (math.pi / 2 - phi)
    arm = l * la * math.sin(phi) / (0.9 * l0)  # distance of P_T from the contact-mass line
    k10 = torque / arm / (0.1 * l0)
    prm = Params.of(RSLIP, m=1, g=1, r=r, l=l, k_t=kt)
    assert prm.k10 == pytest.approx(k10, rel=1e-12)


def test_dimensionless_round_trip():
    p = dimensionless("rslip", 20)
    assert (p.m, p.g, p.l0, p.length_scale, p.time_scale, p.speed_scale) == (1, 1, 1, 1, 1, 1)
    assert p.k10_tilde == pytest.approx(20, rel=1e-12)
    assert p.l_over_r == pytest.approx(0.082 / 0.075)
    assert math.cos(p.phi0) == pytest.approx(p.l / (2 * p.r))
    q = dimensionless("rslip", kt_tilde=p.kt_tilde)
    assert q.k10_tilde == pytest.approx(20, rel=1e-12)
    assert dimensionless("slip", 10).k_tilde == pytest.approx(10)


def test_settable_groups_apply_in_declared_order_and_replace_changes_one_parameter():
    p = dimensionless("rslip", 20, l_over_r=1.5)
    assert p.l_over_r == pytest.approx(1.5) and p.k10_tilde == pytest.approx(20)
    q = p.replace(l_over_r=1.2)  # l alone changes: k_t is kept, so k10% moves
    assert q.l_over_r == pytest.approx(1.2) and q.k_t == p.k_t and q.k10_tilde != pytest.approx(20)
    r = p.replace(k10_tilde=25)  # k_t alone changes
    assert r.l == p.l and r.k10_tilde == pytest.approx(25)
    assert p.replace(m=2.0).vector().tolist() == [2.0, *p.vector()[1:]]


def test_robot_slip_template_has_the_rslip_k10():
    rob = robot("rhex2014")
    s = Params.from_robot(load("slip"), rob)
    assert s.k == pytest.approx(Params.from_robot(RSLIP, rob).k10, rel=1e-12)
    assert s.l0 == pytest.approx(0.15)
    assert s.time_scale == pytest.approx(math.sqrt(0.15 / 9.81))


def test_landing_angle_map_section_4_2():
    b = np.radians([0.0, 30.0, 90.0])
    bs = beta_slip_from_rslip(b)
    np.testing.assert_allclose(np.degrees(bs), [45.0, 60.0, 90.0])
    np.testing.assert_allclose(beta_rslip_from_slip(bs), b)


@pytest.mark.parametrize("kw, words", [
    (dict(figure_k=20, l_over_r=2.0), ("l < 2 r", "rslip")),
    (dict(figure_k=20, l_over_r=2.5), ("l < 2 r",)),
    (dict(figure_k=-1), ("k10_tilde", "k_t", "positive")),
    (dict(figure_k=float("nan")), ("k10_tilde", "finite")),
    (dict(kt_tilde=0.0), ("kt_tilde", "k_t", "positive")),
    (dict(), ("k_t", "no default")),
    (dict(figure_k=20, kt_tilde=2.0), ("k_t",)),
    (dict(figure_k=20, snail=1.0), ("snail",)),
])
def test_bad_rslip_parameters_name_the_parameter_and_the_model(kw, words):
    with pytest.raises(ValueError) as e:
        Params.dimensionless(RSLIP, **kw)
    for w in words:
        assert w in str(e.value)


def test_bad_physical_parameters_and_presets():
    with pytest.raises(ValueError, match="l < 2 r"):
        Params.of(RSLIP, m=1, g=1, r=0.5, l=1.0, k_t=1)
    with pytest.raises(ValueError, match="parameter k .*positive"):
        Params.of(load("slip"), m=1, g=1, l0=1, k=0)
    with pytest.raises(ValueError, match="give parameter k_t"):
        Params.of(RSLIP, m=1, g=1, r=0.5, l=0.5)
    with pytest.raises(ValueError, match="nope"):
        robot("nope")
    with pytest.raises(ValueError, match="unknown model"):
        load("snail")
    with pytest.raises(ValueError, match=r"'bipedal_slip' is a legged model: use rslip.load_legged"):
        load("bipedal_slip")
    with pytest.raises(ValueError, match="kt_tilde"):
        dimensionless("slip", 10, kt_tilde=3.0)


def test_params_are_frozen_and_hashable():
    p = dimensionless("slip", 10)
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.values = (1.0,)
    assert hash(p) == hash(dimensionless("slip", 10)) and p == dimensionless("slip", 10)


def test_si_units_and_description():
    assert si_unit("mass length^2/time^2/rad") == "kg m^2/s^2/rad"
    d = Params.from_robot(RSLIP, robot("rhex2014")).describe(si=True)
    assert d["k_t"]["unit"] == "kg m^2/s^2/rad" and d["k10"]["unit"] == "kg/s^2" and d["phi0"]["unit"] == "rad"


@pytest.mark.parametrize("name", available())
def test_every_model_builds_from_its_defaults_and_figure_stiffness(name):
    m = load(name)
    if m.figure_stiffness is None:
        pytest.skip(f"{name} declares no figure stiffness")
    p = Params.dimensionless(m, figure_k=7.5)
    assert p.figure_k == pytest.approx(7.5, rel=1e-12)
    assert p.vector().shape == (len(m.param_names),)
    assert p.time_scale > 0 and p.speed_scale > 0


def test_replace_applies_parameters_then_groups_in_declared_order_and_refuses_conflicts():
    p = dimensionless("rslip", 20)
    a, b = p.replace(k10_tilde=20, l_over_r=1.5), p.replace(l_over_r=1.5, k10_tilde=20)
    assert a == b and a.l_over_r == pytest.approx(1.5) and a.k10_tilde == pytest.approx(20)
    with pytest.raises(ValueError, match="kt_tilde sets k_t"):
        p.replace(k_t=1, kt_tilde=3)
    with pytest.raises(ValueError, match="parameter g .*positive"):  # the bad value is named, not the group
        dimensionless("slip", 10, g=-1)
