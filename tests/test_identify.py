"""Identification: a template fitted on strides of a known template recovers its parameters."""
import json
import math

import numpy as np
import pytest

from rslip import identify as idf
from rslip.accurate import stride
from rslip.model import load
from rslip.params import Params
from rslip.robot import Robot


@pytest.fixture(scope="module")
def strides():
    m = load("damped_rslip")
    true = Params.dimensionless(m, figure_k=30, ct_tilde=0.3, tau0_tilde=0.3)
    rng = np.random.default_rng(0)
    rows = []
    while len(rows) < 10:
        v, a, b = rng.uniform(1.3, 1.7), math.radians(rng.uniform(15, 35)), math.radians(rng.uniform(38, 50))
        r = stride(m, true, v, a, b)
        if r.ok:
            rows.append((v, a, b, r.v_next, r.alpha_next))
    return true, idf.Strides(*np.array(rows).T)


def test_a_template_fitted_on_its_own_strides_recovers_its_parameters(strides):
    true, s = strides
    nominal = Params.dimensionless(true.model, figure_k=25, ct_tilde=0.2, tau0_tilde=0.2)
    got = idf.fit(nominal, s.take(slice(0, 7)), ["k_t", "c_t", "tau_0"], held_out=s.take(slice(7, 10)), rounds=1)
    assert got.success and got.excluded == 0
    for n in got.free:
        assert got.params.as_dict()[n] == pytest.approx(true.as_dict()[n], rel=1e-7), n
    # the nominal template mispredicts the strides; the fitted one predicts them, held-out ones too
    assert idf.errors(nominal, s).alpha_max_deg > 0.5
    assert got.fit.alpha_max_deg < 1e-6 and got.fit.v_max_rel < 1e-8
    assert got.held_out is not None and got.held_out.alpha_max_deg < 1e-6 and got.held_out.v_max_rel < 1e-8
    d = got.to_dict()
    assert d["fitted"]["c_t"]["nominal"] == nominal.c_t and d["params"]["k_t"] == got.params.k_t


def test_the_fit_refuses_bad_input(strides):
    true, s = strides
    with pytest.raises(ValueError, match="free: model damped_rslip has no parameter k;"):
        idf.fit(true, s, ["k"])
    with pytest.raises(ValueError, match="cannot fit 3 parameters"):
        idf.fit(true, s.take(slice(0, 2)), ["k_t", "c_t", "tau_0"])
    with pytest.raises(ValueError, match="alpha_next has non-finite"):
        idf.Strides(s.v, s.alpha, s.beta, s.v_next, s.alpha_next * np.nan)


def test_unit_scales_are_those_of_the_dimensionless_analysis():
    from rslip.robot import robot
    p = Params.from_robot(load("damped_rslip"), robot("rhex2014"))
    mass, length, time = p.mass, p.length_scale, p.time_scale
    assert idf.unit_scale("mass length^2/time/rad", p) == pytest.approx(mass * length**2 / time)
    assert idf.unit_scale("rad/time", p) == pytest.approx(1 / time)
    assert idf.unit_scale("1", p) == 1.0
    with pytest.raises(ValueError, match="cannot read 'furlong'"):
        idf.unit_scale("furlong/time", p)


@pytest.mark.parametrize("argv, flag", [
    (["--free", "k_t,spring"], "--free: model regulated_rslip has no parameter spring"),
    (["--template", "slip"], "--free: model slip has no parameter k_t, c_t, kappa, E_ref"),
    (["--start", "kappa"], "--start: expected NAME=VALUE"),
    (["--start", "kappa=abc"], "--start: expected NAME=VALUE"),
    (["--free", "k_t", "--start", "kappa=0.1"], "--start: kappa is not among the free parameters"),
    (["--start", "kappa=-1"], "--start: "),
    (["--template", "segmented_slip"], "--template: model segmented_slip declares no robot mapping"),
    (["--template", "nope"], "--template: unknown model 'nope'"),
    (["--out", "fit.txt"], "--out: fit.txt: the file name must end in .json"),
    (["--robot", "atlas"], "--robot: unknown robot preset 'atlas'"),
])
def test_the_identify_command_refuses_bad_input_in_one_line(capsys, argv, flag):
    from rslip.cli import main
    code = main(["identify", "--speed", "1.5", "--alpha", "10", *argv])
    out, err = capsys.readouterr()
    assert code == 2 and flag in err and len(err.strip().splitlines()) == 1, err


@pytest.mark.slow
def test_the_identify_command_fits_the_hexapods_strides(capsys, tmp_path):
    """A short probing run end to end: strides measured, a fit that predicts them better than the nominal."""
    import json

    from rslip.cli import main
    code = main(["identify", "--speed", "1.5", "--alpha", "10", "--runs", "1", "--duration", "4", "--free", "k_t",
                 "--out", str(tmp_path / "id.json"), "--json", "--quiet"])
    out, _ = capsys.readouterr()
    d = json.loads(out)
    assert code == 0 and d["probe"]["strides"] >= 10 and d["probe"]["falls"] == 0
    assert d["fitted"]["k_t"]["nominal"] == pytest.approx(22.8)
    assert d["status"] in ("Solve_Succeeded", "Solved_To_Acceptable_Level")
    # the fitted template predicts the strides it was fitted on better than the nominal one
    assert d["fit_errors"]["alpha_rms_deg"] < d["nominal_fit_errors"]["alpha_rms_deg"]
    saved = json.loads((tmp_path / "id.json").read_text())
    assert saved["params"]["k_t"] == d["params"]["k_t"] and saved["template"] == "regulated_rslip"
    assert saved["source"] == load("regulated_rslip").source and saved["solver_status"] == d["status"]


def test_the_target_at_a_speed_of_a_conservative_map_is_its_fixed_point():
    from rslip import control as C
    from rslip.robot import robot
    m = load("rslip")
    p = Params.from_robot(m, robot("rhex2014"))
    a = math.radians(10.0)
    fp = min(C.fixed_points_given_alpha(m, p, 1.5, a), key=lambda f: abs(f.beta - math.radians(49)))
    t = C.target_at_speed(m, p, 1.5, a, fp.beta + math.radians(0.7))
    assert t.beta == pytest.approx(fp.beta, abs=1e-10) and t.v == 1.5
    r = stride(m, p, 1.5, a, t.beta)
    assert abs(r.alpha_next - a) < 1e-11
    with pytest.raises(ValueError, match="no landing angle within 1 deg"):
        C.target_at_speed(m, p, 1.5, a, fp.beta + math.radians(5), span=math.radians(1))


SOURCE = load("damped_rslip").source


@pytest.mark.parametrize("content, message", [
    ("{", "not JSON"),
    ('{"template": "damped_rslip", "robot": "other", "params": {}}', "identified on robot 'other'"),
    (json.dumps({"template": "damped_rslip", "source": SOURCE, "robot": "rhex2014", "params": {"k_t": 1},
                 "touchdown_speed": 1.5}), "params: model damped_rslip: give parameter"),
    ('{"template": "damped_rslip", "robot": "rhex2014", "params": {}, "touchdown_speed": -1}',
     "touchdown_speed must be a positive number"),
    # a map of the template's equations before a change (or of unknown version) is another template
    ('{"template": "damped_rslip", "source": "0123456789abcdef", "robot": "rhex2014", "params": {}, '
     '"touchdown_speed": 1.5}', "field 'source': identified on another version of model damped_rslip (SHA-256 0123"),
    ('{"template": "damped_rslip", "robot": "rhex2014", "params": {}, "touchdown_speed": 1.5}',
     "field 'source': identified on a model file of unknown version"),
])
def test_control_hexapod_refuses_a_bad_identified_file_in_one_line(capsys, tmp_path, content, message):
    from rslip.cli import main
    f = tmp_path / "id.json"
    f.write_text(content)
    code = main(["control-hexapod", "--speed", "1.5", "--alpha", "10", "--map", "identified", "--identified", str(f)])
    err = capsys.readouterr().err
    assert code == 2 and "--identified" in err and message in err and len(err.strip().splitlines()) == 1, err
    code = main(["control-hexapod", "--speed", "1.5", "--alpha", "10", "--identified", str(f)])
    assert code == 2 and "--identified needs --map identified" in capsys.readouterr().err


def test_a_controller_on_its_own_templates_map_has_the_gaits_target():
    from rslip.export import export_gait
    from rslip.feedback import StrideMap, TemplateController
    from rslip.robot import robot
    gait = export_gait(load("rslip"), robot("rhex2014"), 1.5, math.radians(10), cycles=2)
    own = TemplateController(gait)
    mapped = TemplateController(gait, map=StrideMap(gait.model, gait.params, gait.speed))
    assert mapped.map_target.beta == pytest.approx(own.target.beta, abs=1e-10)
    assert mapped.map_target.alpha == own.target.alpha and mapped.map_target.v == own.target.v
    # on a map the deadbeat searches only near the map's beta*, which the table holds exactly
    from rslip.feedback import MAP_BETA_SPAN
    table = mapped.policy.table
    assert np.all(np.abs(table - mapped.map_target.beta) <= MAP_BETA_SPAN) and mapped.map_target.beta in table
    assert table.size >= 10 and own.policy.table.size > 80


def test_the_affine_yardstick_is_exact_on_an_affine_map():
    rng = np.random.default_rng(3)
    v, a, b = rng.uniform(1, 2, 20), rng.uniform(0.1, 0.3, 20), rng.uniform(0.8, 0.9, 20)
    s = idf.Strides(v, a, b, 0.5 + 0.4 * v - 0.1 * b, 2.0 + 0.7 * a - 3.0 * b + 0.01 * v)
    e = idf.affine_errors(s.take(slice(0, 12)), s.take(slice(12, 20)))
    assert e.alpha_max_deg < 1e-9 and e.v_max_rel < 1e-12
    bent = idf.Strides(v, a, b, s.v_next, s.alpha_next + 0.05 * np.sin(40 * v))
    assert idf.affine_errors(bent.take(slice(0, 12)), bent.take(slice(12, 20))).alpha_max_deg > 0.1


def test_a_map_with_another_landing_angle_is_refused(capsys, tmp_path):
    import json

    from rslip.cli import main
    from rslip.robot import robot
    p = Params.from_robot(load("clock_slip"), robot("rhex2014"))
    f = tmp_path / "slip.json"
    f.write_text(json.dumps({"template": "clock_slip", "source": p.model.source, "robot": "rhex2014",
                             "params": p.as_dict(), "touchdown_speed": 1.57}))
    code = main(["control-hexapod", "--speed", "1.5", "--alpha", "10", "--map", "identified", "--identified", str(f)])
    err = capsys.readouterr().err
    assert code == 2 and "--identified" in err and "its landing angle is not the gait's" in err, err
    code = main(["identify", "--speed", "1.5", "--alpha", "10", "--template", "clock_slip", "--free", "k"])
    err = capsys.readouterr().err
    assert code == 2 and "--template: model clock_slip" in err and len(err.strip().splitlines()) == 1, err


def test_a_struck_stride_is_the_one_whose_tripod_lands_early():
    """touchdown_lead: the landing tripod's first contact against the predicted touchdown; a stride
    whose tripod lands more than STRIKE_MARGIN early is struck, the others are not."""
    from rslip import robot_map as RM
    from rslip.gaitfile import JOINTS, TRIPODS
    t = np.arange(0.0, 1.0, 1e-3)
    contact = np.zeros((t.size, 6), dtype=bool)
    b_legs = [JOINTS.index(j) for j in TRIPODS["B"]]
    a_legs = [JOINTS.index(j) for j in TRIPODS["A"]]
    contact[np.ix_((t >= 0.180) & (t < 0.3), b_legs)] = True
    contact[(t >= 0.140) & (t < 0.3), b_legs[1]] = True      # one leg of B down 40 ms before the others
    contact[np.ix_((t >= 0.452) & (t < 0.6), a_legs)] = True  # A lands 2 ms late
    decisions = [{"t": 0.1, "tripod": "B", "flight_time": 0.08}, {"t": 0.4, "tripod": "A", "flight_time": 0.05},
                 {"t": 0.7, "tripod": "B", "flight_time": None}]
    lead = RM.touchdown_lead(decisions, t, contact)
    assert lead[0] == pytest.approx(0.040, abs=1e-9) and lead[1] == pytest.approx(-0.002, abs=1e-9)
    assert np.isnan(lead[2])
    # the same decisions as strides (a flat flight each): only the first is struck
    m = load("rslip")
    p = Params.from_robot(m, Robot.preset("rhex2014"))
    rows = [dict(d, z=0.137, xd=1.5, zd=0.1, beta_deg=49.0, fallback=False) for d in decisions]
    s, struck = RM.strides_of(rows, m, p, settle=0, lead=lead)
    assert len(s) == 2 and struck.tolist() == [True, False]
    s2, struck2 = RM.strides_of(rows, m, p, settle=0)
    assert len(s2) == 2 and not struck2.any()


def test_the_fit_starts_where_it_is_told_and_refuses_a_foreign_start(strides):
    true, s = strides
    nominal = true.replace(c_t=0.0)
    # from a zero damper the fit still finds it when started off zero
    start = nominal.replace(c_t=0.5 * true.c_t)
    got = idf.fit(nominal, s.take(slice(0, 2)), ["c_t"], rounds=1, start=start)
    assert got.success and got.params.c_t == pytest.approx(true.c_t, rel=1e-7)
    assert got.nominal.c_t == 0.0
    with pytest.raises(ValueError, match="start: only the free parameters"):
        idf.fit(nominal, s, ["k_t"], start=start)
    with pytest.raises(ValueError, match="start: parameters of model rslip"):
        idf.fit(nominal, s, ["k_t"], start=Params.from_robot(load("rslip"), Robot.preset("rhex2014")))
