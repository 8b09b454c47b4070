"""Grids and branches over a legged model's section (rslip/section_grids.py, rslip/section_branch.py):
return maps in the section's state, steps-to-fall over section states × settings, and the
continuation of a walking gait with its stability change (issue 16, item 5)."""
import math

import numpy as np
import pytest

from rslip import legged, section_branch, section_grids, sections
from rslip.params import Params
from rslip.status import Status

#: the acceptance walking gait's VLO height (k = 20 kN/m, α0 = 69°, E = 820 J, m = 80 kg, l0 = 1 m)
Z_WALK = 0.9782346411


@pytest.fixture(scope="module")
def biped():
    m = legged.load("bipedal_slip")
    return m, Params.of(m, m=80, g=9.81, l0=1, k=2e4, alpha0=math.radians(69))


@pytest.fixture(scope="module")
def walk(biped):
    m, p = biped
    return sections.fixed_point(m, p, "vlo", [Z_WALK, 0.0], 820.0)


def test_the_return_map_returns_the_gait_to_itself_and_crosses_the_identity_there(biped, walk):
    """On the slice ż = 0 through the walking gait, the map's z' − z changes sign at the gait's
    height, and the gait's own cell maps to itself in every coordinate (z and ż)."""
    m, p = biped
    zs = np.array([walk.state[0] - 0.004, walk.state[0], walk.state[0] + 0.004])
    ds = section_grids.return_map(m, p, "vlo", 820.0, axes={"z": zs}, state={"z_dot": 0.0}, workers=1,
                                  progress=False)
    assert ds.z_next.dims == ("z",) and set(ds.data_vars) == {"z_next", "z_dot_next", "period", "reason"}
    assert np.all(ds.reason.values == int(Status.OK))
    assert ds.z_next.values[1] == pytest.approx(walk.state[0], abs=1e-9)
    assert ds.z_dot_next.values[1] == pytest.approx(0.0, abs=1e-9)
    assert ds.period.values[1] == pytest.approx(walk.period, rel=1e-9)
    (cross,) = section_grids.return_map_crossings(ds)
    assert cross["z"] == pytest.approx(walk.state[0], abs=1e-4)  # linear interpolation over 4 mm
    # the slice's central difference over the gait is DP's (z, z) entry
    J = sections.jacobian(m, p, "vlo", walk.state, 820.0)
    assert (ds.z_next.values[2] - ds.z_next.values[0]) / 0.008 == pytest.approx(J[0, 0], abs=0.05)  # O(h²)
    assert -1 < cross["slope"] < 0
    assert ds.attrs["model"] == "bipedal_slip" and ds.attrs["param_k"] == 2e4 and ds.z.attrs["units"] == "length"


def test_steps_to_fall_over_vlo_height_and_angle_of_attack(biped, walk):
    """A cell at the gait walks the cap, a cell far above it falls at once, and each cell counts
    what the one-state steps-to-fall counts; a state the energy cannot reach is marked so."""
    m, p = biped
    ds = section_grids.steps_to_fall(m, p, "vlo", 820.0, axes={"z": [0.96, walk.state[0], 0.99], "beta": [69.0]},
                                     state={"z_dot": 0.0}, cap=5, workers=1, progress=False)
    assert ds.steps.dims == ("z", "beta") and ds.beta.attrs["units"] == "degree"
    steps = ds.steps.values[:, 0]
    assert steps[1] == 5 and ds.reason.values[1, 0] == int(Status.OK)
    assert steps[2] < 5 and ds.reason.values[2, 0] != int(Status.OK)
    one = sections.steps_to_fall(m, p, "vlo", [0.96, 0.0], 820.0, cap=5)
    assert steps[0] == one.steps and ds.reason.values[0, 0] == int(one.reason if one.reason is not None else Status.OK)
    low = section_grids.steps_to_fall(m, p, "vlo", 820.0, axes={"energy": [700.0]}, state={"z": 0.978, "z_dot": 0.0},
                                      cap=2, workers=1, progress=False)
    # 700 J < m g z = 767 J: no real horizontal speed
    assert low.reason.values[0] == section_grids.UNREACHABLE and low.steps.values[0] == 0


def test_grid_axes_are_checked_by_name(biped):
    m, p = biped
    with pytest.raises(ValueError, match="axis snail"):
        section_grids.return_map(m, p, "vlo", 820.0, axes={"snail": [1.0]}, state={"z_dot": 0.0}, progress=False)
    with pytest.raises(ValueError, match="give z_dot"):
        section_grids.return_map(m, p, "vlo", 820.0, axes={"z": [0.97]}, progress=False)
    with pytest.raises(ValueError, match="beta axis"):
        section_grids.return_map(m, p, "vlo", 820.0, axes={"alpha0": [1.2]}, state={"z_dot": 0.0}, progress=False)


def test_continuation_in_the_angle_of_attack_finds_the_walking_gait_turning_stable(biped):
    """At E = 830 J the walking gait is unstable at α0 = 69° and stable at 72° (largest modulus
    0.8778, docs/models.md): the branch between them has one stability change, a complex pair
    leaving the unit circle (Neimark–Sacker), and its last point is the gait at 72°."""
    m, p = biped
    br = section_branch.continuation(m, p, "vlo", 830.0, [0.98, 0.0], parameter="beta", to=math.radians(72),
                                     steps=3)
    assert br.end == "reached" and br.points[-1].value == math.radians(72)
    assert not br.points[0].stable and br.points[-1].stable
    assert float(br.points[-1].gait.multipliers[0]) == pytest.approx(0.8778, abs=1e-4)
    at72 = sections.fixed_point(m, p.replace(alpha0=math.radians(72)), "vlo", [0.985, 0.0], 830.0)
    np.testing.assert_allclose(br.points[-1].gait.state, at72.state, atol=1e-9)
    (ch,) = br.stability_changes
    assert ch.kind == "complex" and not br.folds
    before = [q for q in br.points if q.value < ch.value]
    after = [q for q in br.points if q.value > ch.value]
    assert all(not q.stable for q in before) and all(q.stable for q in after)
    assert math.radians(69) < ch.value < math.radians(72)
    # located: the gait there has its complex pair on the unit circle (linear between the branch's
    # points it was 1.8e-5 off, at 69.94662° against 69.94698°)
    there = sections.fixed_point(m, p.replace(alpha0=ch.value), "vlo", ch.state, 830.0)
    assert abs(float(max(there.multipliers)) - 1) < 1e-7
    # every point on the branch is a gait of its own setting
    for q in br.points[1:-1]:
        st = sections.section_map(m, p.replace(alpha0=q.value), "vlo", q.gait.state, 830.0)
        np.testing.assert_allclose(st.s_next, q.gait.state, atol=1e-10)


def test_continuation_refuses_an_angle_of_attack_by_its_name(biped):
    m, p = biped
    with pytest.raises(ValueError, match="continued as beta"):
        section_branch.continuation(m, p, "vlo", 820.0, [Z_WALK, 0.0], parameter="alpha0", to=1.2)


def test_continuation_rounds_the_fold_where_the_running_gaits_meet():
    """The biped's running gaits (apex section, k̃ = 25, α0 = 69°) come in a pair, the SLIP's two
    fixed points: followed down in energy from the stable one (E = 2 m g l0), the branch turns at
    a fold (E ≈ 1.8444) onto the unstable one, the multiplier passing +1 there (a saddle-node).
    The one-leg SLIP agrees: two fixed points just above the fold's energy, none just below."""
    from rslip import shooting
    from rslip.model import load
    m = legged.load("bipedal_slip")
    beta = math.radians(69)
    p = Params.dimensionless(m, k_tilde=25.0, alpha0=beta)
    br = section_branch.continuation(m, p, "apex", 2.0, [0.95], parameter="energy", to=1.8, steps=2, max_steps=8)
    (fold,) = br.folds
    (ch,) = br.stability_changes
    assert ch.kind == "+1" and abs(ch.value - fold.value) < 1e-3
    assert 1.843 < fold.value < 1.846
    turn = next(i for i, q in enumerate(br.points) if q.tangent_mu < 0)
    assert all(q.stable for q in br.points[:turn - 1]) and not any(q.stable for q in br.points[turn:])
    assert br.points[-1].value > fold.value and br.points[-1].gait.state[0] > fold.state[0]  # on the other gait
    slip = load("slip")
    ps = Params.dimensionless(slip, figure_k=25.0)
    def n_fixed(e):
        return len(shooting.fixed_points_given_beta(slip, ps, math.sqrt(2 * (e - math.sin(beta))), beta))
    assert n_fixed(fold.value + 3e-3) == 2 and n_fixed(fold.value - 3e-3) == 0


def test_a_return_map_at_a_given_speed_is_each_cells_map_at_its_energy():
    m = legged.load("bipedal_slip")
    p = Params.of(m, m=80, g=9.81, l0=1, k=2e4, alpha0=math.radians(69))
    ds = section_grids.return_map(m, p, "vlo", None, axes={"z": [0.975, 0.978]}, state={"z_dot": 0.0}, speed=1.09,
                                  workers=1, progress=False)
    assert ds.attrs["speed"] == 1.09 and math.isnan(ds.attrs["energy"])
    for i, z in enumerate((0.975, 0.978)):
        e = sections.energy_at_speed(m, p, m.instances("vlo")[0], [z, 0.0], 1.09)
        one = sections.section_map(m, p, "vlo", [z, 0.0], e)
        assert one.s_next is not None
        # the grid runs on the batched engine: the accurate map's to round-off
        assert abs(float(ds.z_next[i]) - one.s_next[0]) < 1e-10 and abs(float(ds.z_dot_next[i]) - one.s_next[1]) < 1e-10
