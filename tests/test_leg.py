"""rslip.leg: the half-circular leg of section 2 (tables 1, 2) and the R-SLIP leg fit of section 7."""
import argparse
import json
import math

import numpy as np
import pytest

from rslip import leg
from rslip.reproduce import Section


# --- table 1 / eq. (4)-(7) -------------------------------------------------------------------

def test_eq4_at_the_half_circle_end():
    C = leg.arc_compliance(math.pi)
    assert C == pytest.approx(np.array([[3 * math.pi, -4], [-4, math.pi]]), abs=1e-13)
    s = leg.arc_stiffness(math.pi)
    assert (round(s.k_h, 2), round(s.k_s, 2)) == (0.84, 0.09)  # eq. (7)
    # eq. (5)-(6): S^-1 M_c^-1 S is diagonal with the principal stiffnesses
    S = np.column_stack([s.dir_h, s.dir_s])
    assert np.linalg.inv(S) @ np.linalg.inv(C) @ S == pytest.approx(np.diag([s.k_h, s.k_s]), abs=1e-12)


def test_table1_all_21_numbers_to_the_papers_two_decimals():
    rows = leg.table1()
    assert [r.theta_t_deg for r in rows] == list(leg.THETA_T_DEG)
    plain = []
    for r in rows:
        k_s, k_h, ratio = leg.PAPER_TABLE1[int(r.theta_t_deg)]
        assert round(r.k_s, 2) == k_s, r
        assert round(r.k_h, 2) == k_h, r
        # the paper's ratio is k_h/k_s of the stiffnesses rounded to 4 decimals: all seven
        assert round(leg.paper_rounded_ratio(r), 2) == ratio, r
        assert abs(r.ratio - ratio) < 0.01, r
        if round(r.ratio, 2) != ratio:
            plain.append(int(r.theta_t_deg))
    # the exact ratio rounded differs from the printed one in the last digit here (9.4985 -> 9.49 ...)
    assert plain == [180, 165, 150, 120, 90]


def test_principal_directions_are_orthogonal_unit_vectors():
    for deg in leg.THETA_T_DEG:
        s = leg.arc_stiffness(math.radians(deg))
        assert np.linalg.norm(s.dir_s) == pytest.approx(1) and np.dot(s.dir_s, s.dir_h) == pytest.approx(0, abs=1e-12)


def test_generated_compliance_equals_the_sympy_expression(rng):
    sp = pytest.importorskip("sympy")
    from derive import arc
    f = sp.lambdify(arc.theta_t, arc.compliance(), "numpy")
    for t in rng.uniform(0.05, math.pi, 25):
        assert leg.arc_compliance(t) == pytest.approx(np.array(f(t), dtype=float), rel=1e-12, abs=1e-12)


def test_generated_arc_module_banner():
    import generated
    import generated.arc as g
    first = open(g.__file__).read().splitlines()[0]
    assert first.startswith("# generated from derive/arc.py by `python -m derive` (sympy ")
    assert first.endswith("-- do not edit;")
    assert g.compliance.name_in() == ["theta_t"] and g.compliance.name_out() == ["C"]
    assert "arc" not in generated.MODELS


def test_bad_contact_angle_names_the_argument():
    with pytest.raises(ValueError, match="theta_t"):
        leg.arc_compliance(4.0)


# --- table 2 ---------------------------------------------------------------------------------

def test_table2_material_column_is_the_papers_and_delta_is_offset():
    rows = leg.table2()
    for r in rows:
        # to the printed digits; at 120° ours (2.414989) is 1.1e-5 short of rounding to 2.42
        assert abs(r.ks_ratio - r.paper_ks_ratio) <= 0.005 + 3e-5, r
        assert r.delta_deg - r.paper_delta_deg == pytest.approx(-1.37, abs=0.1)
    assert rows[0].k_rslip_ratio == rows[0].kt_arm_ratio == 1


def test_table2_rows_match_the_paper_with_the_spring_the_paper_appears_to_use():
    fit = leg.paper_table2_spring_angle()
    assert fit["psi_t_deg_from_delta"] == pytest.approx(fit["psi_t_deg_from_kt"], abs=0.1)
    for r in leg.table2(fit["l_over_r_from_kt"]):
        assert abs(r.kt_arm_ratio - r.paper_kt_ratio) <= 0.006
        assert abs(r.delta_deg - r.paper_delta_deg) <= 0.06


def test_rslip_stiffness_along_u_is_kt_over_h2():
    """The closed-form moment arm h = l sin((θ_t − ψ_T)/2) equals the geometric one."""
    r, l, k_t = 0.075, 0.082, 7.6
    psi = leg.spring_angle(l, r)
    for deg in (90, 120, 180, 200):
        t = math.radians(deg)
        pc, pt, ph = (r * np.array([math.sin(a), math.cos(a)]) for a in (t, psi, 0.0))
        u = (ph - pc) / np.linalg.norm(ph - pc)
        d = pc - pt
        h = abs(d[0] * u[1] - d[1] * u[0])
        assert leg.rslip_deflection(t, 3.0, k_t, l, r) == pytest.approx(3.0 * h**2 / k_t, rel=1e-12)
    with pytest.raises(ValueError, match="theta_t"):
        leg.rslip_deflection(math.radians(30), 1.0, k_t, l, r)


# --- fit_leg -----------------------------------------------------------------------------------

def test_fit_leg_recovers_noise_free_parameters():
    data = leg.example_data(noise_m=0.0)
    fit = leg.fit_leg(data, 0.075)
    assert fit.k_t == pytest.approx(22.8 / 3, rel=1e-8)
    assert fit.l == pytest.approx(0.082, rel=1e-8)


def test_fit_leg_recovers_the_shipped_example_to_one_percent():
    fit = leg.fit_leg(leg.EXAMPLE_CSV, 0.075)
    assert fit.k_t == pytest.approx(22.8 / 3, rel=0.01)
    assert fit.l == pytest.approx(0.082, rel=0.01)
    assert abs(fit.k_t - 22.8 / 3) < 4 * fit.k_t_std and abs(fit.l - 0.082) < 4 * fit.l_std
    assert fit.rms_m == pytest.approx(2e-5, rel=0.3)


def test_shipped_example_is_what_the_generator_writes(tmp_path):
    path = leg.write_example_csv(tmp_path / "leg.csv")
    assert path.read_text() == leg.EXAMPLE_CSV.read_text()


def test_fit_leg_other_parameters_and_a_bad_file(tmp_path):
    data = leg.example_data(k_t=3.1, l=0.06, r=0.1, theta_t_deg=(100, 130, 160, 190), noise_m=1e-6, seed=1)
    fit = leg.fit_leg(data, 0.1)
    assert fit.k_t == pytest.approx(3.1, rel=0.01) and fit.l == pytest.approx(0.06, rel=0.01)
    bad = tmp_path / "bad.csv"
    bad.write_text("angle,F,d\n90,1,0.001\n")
    with pytest.raises(ValueError, match="^data: .*header"):
        leg.fit_leg(bad, 0.075)
    with pytest.raises(ValueError, match="radius"):
        leg.fit_leg(leg.EXAMPLE_CSV, -1)
    with pytest.raises(ValueError, match="^data: .*2 contact positions"):
        leg.fit_leg(np.array([[120, 1, 1e-3], [120, 2, 2e-3], [120, 3, 3e-3]]), 0.075)


# --- CLI and reproduce ---------------------------------------------------------------------------

def _cli(*argv):
    def positive(text):
        v = float(text)
        if v <= 0:
            raise argparse.ArgumentTypeError(f"must be positive, got {text!r}")
        return v

    printed = []

    def emit(args, data, text):
        printed.append(json.loads(json.dumps(data)) if args.json else text)

    ap = argparse.ArgumentParser(prog="rslip")
    sub = ap.add_subparsers(dest="command", required=True)
    leg.register_cli(sub, emit, positive)
    args = ap.parse_args(list(argv))
    args.fn(args)
    return printed[0]


def test_cli_leg_compliance_json_keys():
    d = _cli("leg-compliance", "--json")
    assert {"rows", "units", "table2"} <= set(d)
    assert len(d["rows"]) == 7 and set(d["rows"][0]) == {"theta_t_deg", "k_s", "k_h", "ratio"}
    assert d["rows"][0]["k_h"] == pytest.approx(0.8354, abs=1e-4)
    assert {"theta_t_deg", "ks_ratio", "k_rslip_ratio", "delta_deg", "paper_kt_ratio"} <= set(d["table2"][0])
    assert "k_s/k_s,180" in _cli("leg-compliance")


def test_cli_fit_leg_json_keys():
    d = _cli("fit-leg", str(leg.EXAMPLE_CSV), "--radius", "0.075", "--json")
    assert {"k_t", "k_t_std", "l", "l_std", "units"} <= set(d)
    assert d["units"]["k_t"] == "N m/rad" and d["units"]["l"] == "m"
    assert d["k_t"] == pytest.approx(7.6, rel=0.01)


def test_cli_errors_name_the_argument(tmp_path):
    with pytest.raises(ValueError, match="DATA.csv"):
        _cli("fit-leg", str(tmp_path / "missing.csv"), "--radius", "0.075")
    with pytest.raises(ValueError, match="--l-over-r"):
        _cli("leg-compliance", "--l-over-r", "2.5")


def test_reproduce_sections(tmp_path):
    fns = leg.reproduce_sections()
    assert len(fns) == 2
    t1, t2 = (f(tmp_path, True) for f in fns)
    assert isinstance(t1, Section) and len(t1.rows) == 21 and all(r.holds for r in t1.rows)
    assert isinstance(t2, Section) and all(r.holds is None for r in t2.rows) and "1.4°" in t2.text
    assert any(f.endswith(".png") for f in t2.figures)


def test_papers_kt_row_is_not_the_linear_stiffness_for_any_spring_on_the_rim():
    """(a_180/a)² with a = |P_T P_c| misses the paper's k_t row by > 0.05 rms wherever P_T sits."""
    paper = np.array([leg.PAPER_TABLE2[d][1] for d in leg.THETA_T_DEG])
    t = np.radians(leg.THETA_T_DEG)
    best = min(np.sqrt(np.mean(((np.sin((np.pi - p) / 2) / np.sin((t - p) / 2)) ** 2 - paper) ** 2))
               for p in np.radians(np.arange(1, 89, 0.25)))
    assert best > 0.05
