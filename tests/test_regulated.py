"""The energy-regulated R-SLIP (derive/models/regulated_rslip.py): its regulator pulls the stance's
energy towards E_ref, and with the regulator off it is the damped R-SLIP."""
import math

import pytest

from rslip.accurate import stride
from rslip.model import load
from rslip.params import Params
from rslip.robot import robot

REG, DAMPED = load("regulated_rslip"), load("damped_rslip")
ROB = robot("rhex2014")
V, ALPHA, BETA = 1.565, math.radians(12.3), math.radians(49.09)


def _energy(model, p, v, beta):
    """The touchdown energy ½ m v² + m g h_td(β) (J)."""
    x = model.fn.touchdown(v, ALPHA, beta, p.vector())
    return float(model.fn.energy(x, p.vector())[0])


def test_with_the_regulator_off_it_is_the_damped_rslip():
    d = Params.from_robot(DAMPED, ROB).replace(c_t=0.02, tau_0=0.05)
    r = Params.of(REG, **{**d.as_dict(), "kappa": 0.0, "E_ref": 30.0})
    a, b = stride(DAMPED, d, V, ALPHA, BETA), stride(REG, r, V, ALPHA, BETA)
    assert a.ok and b.ok
    assert b.alpha_next == pytest.approx(a.alpha_next, abs=1e-12) and b.v_next == pytest.approx(a.v_next, rel=1e-12)


@pytest.mark.parametrize("offset, sign", [(+0.5, +1), (-0.5, -1)])
def test_the_regulator_fills_or_drains_the_stance_towards_its_reference(offset, sign):
    """No damper, no clock torque: the regulator's work has the sign of E_ref − E at touchdown, and
    the touchdown speed's change follows it (the R-SLIP's stride alone keeps it)."""
    base = Params.from_robot(REG, ROB)
    e0 = _energy(REG, base, V, BETA)
    p = base.replace(kappa=0.05, E_ref=e0 + offset, c_t=0.02)   # a small damper holds the foot at touchdown
    r = stride(REG, p, V, ALPHA, BETA)
    off = stride(REG, p.replace(kappa=0.0), V, ALPHA, BETA)
    assert r.ok and off.ok
    assert sign * (r.v_next - off.v_next) > 1e-3
    assert sign * (r.work - off.work) > 1e-2
