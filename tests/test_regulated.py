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


def test_the_regulator_acts_through_the_loaded_leg_so_no_touchdown_is_refused():
    """The regulator's torque scales with the leg's load k_t (φ0 − φ), zero at touchdown: the
    touchdown's leg force and vertical ground force are the damped R-SLIP's whatever E_ref − E
    (the first law, −κ (E_ref − E) θ̇, made the ground pull at every touchdown below E_ref; the
    ground force's rate does carry the regulator, which grows with the load), and the hexapod's
    identified template (docs/data/identified.json, rounded) refuses no touchdown of 1.3–1.7 m/s at
    2–20° at its β*: the slowest and flattest fall short of the next touchdown (apex_too_low, a
    flight's failure), every other is a stride."""
    from rslip.rules import touchdown_guards
    d = Params.from_robot(DAMPED, ROB).replace(c_t=0.002)
    for e_ref in (5.0, 17.2, 40.0):
        r = Params.of(REG, **{**d.as_dict(), "kappa": 0.13, "E_ref": e_ref})
        for v in (1.3, 1.5, 1.7):
            x = REG.fn.touchdown(v, ALPHA, BETA, r.vector())
            xd = DAMPED.fn.touchdown(v, ALPHA, BETA, d.vector())
            (g, gr), (h, hr) = touchdown_guards(REG, r.vector(), x), touchdown_guards(DAMPED, d.vector(), xd)
            assert g == pytest.approx(h, abs=1e-12) and gr[0] == pytest.approx(hr[0], rel=1e-12)
    from rslip.status import Status
    p = Params.of(REG, **{**d.as_dict(), "k_t": 23.63, "c_t": 0.00025, "kappa": 0.134, "E_ref": 17.2})
    beta = math.radians(49.24)
    statuses = {(v, a): stride(REG, p, v, math.radians(a), beta).status
                for v in (1.3, 1.4, 1.5, 1.6, 1.7) for a in (2, 5, 10, 15, 20)}
    failed = {k: st for k, st in statuses.items() if st != Status.OK}
    assert set(failed) == {(1.3, 2), (1.3, 5), (1.4, 2)} and set(failed.values()) == {Status.APEX_TOO_LOW}
