"""Parameters: table 3, the k10% rule (eq. 18-20), validation, and the landing-angle map."""
import math

import numpy as np
import pytest

from rslip import params as P


def test_table3_dimensionless_groups_of_the_robot():
    p = P.robot("rhex2014").rslip()
    assert p.kt_tilde == pytest.approx(2.25, rel=0.01)
    assert p.k10_tilde == pytest.approx(9.50, rel=0.01)
    assert p.k10 == pytest.approx(4276.6, rel=0.01)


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
    prm = P.RSlipParams(m=1, g=1, r=r, l=l, k_t=kt)
    assert prm.k10 == pytest.approx(k10, rel=1e-12)


def test_dimensionless_round_trip():
    p = P.RSlipParams.dimensionless(k10_tilde=20)
    assert (p.m, p.g, p.l0) == (1, 1, 1)
    assert p.k10_tilde == pytest.approx(20, rel=1e-12)
    assert p.l_over_r == pytest.approx(P.DEFAULT_L_OVER_R)
    assert math.cos(p.phi0) == pytest.approx(p.l / (2 * p.r))
    q = P.RSlipParams.dimensionless(kt_tilde=p.kt_tilde)
    assert q.k10_tilde == pytest.approx(20, rel=1e-12)
    s = P.SlipParams.dimensionless(k_tilde=10)
    assert s.k_tilde == 10


def test_robot_slip_template_has_the_rslip_k10():
    rob = P.robot("rhex2014")
    assert rob.slip().k == pytest.approx(rob.rslip().k10)
    assert rob.slip().l0 == pytest.approx(0.15)


def test_landing_angle_map_section_4_2():
    b = np.radians([0.0, 30.0, 90.0])
    bs = P.beta_slip_from_rslip(b)
    np.testing.assert_allclose(np.degrees(bs), [45.0, 60.0, 90.0])
    np.testing.assert_allclose(P.beta_rslip_from_slip(bs), b)


@pytest.mark.parametrize("kw, word", [
    (dict(k10_tilde=20, l_over_r=2.0), "l_over_r"),
    (dict(k10_tilde=20, l_over_r=2.5), "l_over_r"),
    (dict(k10_tilde=-1), "k10_tilde"),
    (dict(k10_tilde=float("nan")), "k10_tilde"),
    (dict(kt_tilde=0.0), "kt_tilde"),
    (dict(), "stiffness"),
])
def test_bad_rslip_parameters_name_the_argument(kw, word):
    with pytest.raises(ValueError, match=word):
        P.RSlipParams.dimensionless(**kw)


def test_bad_physical_parameters_and_presets():
    with pytest.raises(ValueError, match="l/r"):
        P.RSlipParams(m=1, g=1, r=0.5, l=1.0, k_t=1)
    with pytest.raises(ValueError, match="k"):
        P.SlipParams(m=1, g=1, l0=1, k=0)
    with pytest.raises(ValueError, match="nope"):
        P.robot("nope")
    with pytest.raises(ValueError, match="unknown model"):
        P.params_for("snail", 10)
    with pytest.raises(ValueError, match="kt_tilde"):
        P.params_for("slip", 10, kt_tilde=3.0)
    with pytest.raises(ValueError, match="beta"):
        P.check_angle("beta", 2.0)


def test_params_are_frozen():
    p = P.SlipParams.dimensionless(k_tilde=10)
    with pytest.raises(Exception):
        p.k = 3
