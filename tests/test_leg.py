"""The half-circular leg: rslip.leg (compliance, fit, example), rslip.paper.leg (tables 1-2,
figure 2, report sections) and rslip.cli.leg (leg-compliance, fit-leg)."""
import json
import math
import subprocess
import sys

import numpy as np
import pytest

from rslip.cli import leg as cli_leg
from rslip.cli.common import CliError, Parser
from rslip.leg import compliance, example, fit
from rslip.paper import leg as paper
from rslip.paper.report import Section

R, L, KT = 0.075, 0.082, 22.8 / 3  # table 3's leg, one leg's k_t


# --- the material: eq. (4)-(7) ----------------------------------------------------------------

def test_eq4_at_the_half_circle_end():
    C = compliance.arc_compliance(math.pi)
    assert C == pytest.approx(np.array([[3 * math.pi, -4], [-4, math.pi]]), abs=1e-13)
    s = compliance.arc_stiffness(math.pi)
    assert (round(s.k_h, 2), round(s.k_s, 2)) == (0.84, 0.09)  # eq. (7)
    # eq. (5)-(6): S^-1 M_c^-1 S is diagonal with the principal stiffnesses
    S = np.column_stack([s.dir_h, s.dir_s])
    assert np.linalg.inv(S) @ np.linalg.inv(C) @ S == pytest.approx(np.diag([s.k_h, s.k_s]), abs=1e-12)


def test_principal_directions_are_orthogonal_unit_vectors():
    for deg in paper.THETA_T_DEG:
        s = compliance.arc_stiffness(math.radians(deg))
        assert np.linalg.norm(s.dir_s) == pytest.approx(1) and np.dot(s.dir_s, s.dir_h) == pytest.approx(0, abs=1e-12)


def test_generated_compliance_equals_the_sympy_expression(rng):
    sp = pytest.importorskip("sympy")
    from derive import arc
    f = sp.lambdify(arc.theta_t, arc.compliance(), "numpy")
    for t in rng.uniform(0.05, math.pi, 25):
        assert compliance.arc_compliance(t) == pytest.approx(np.array(f(t), dtype=float), rel=1e-12, abs=1e-12)


@pytest.mark.parametrize("name, first", [("arc", "compliance"), ("rslip_leg", "spring_angle")])
def test_generated_leg_module_banner(name, first):
    import generated
    from rslip.model import generated_module
    g = generated_module(name)
    line = open(g.__file__).read().splitlines()[0]
    assert line.startswith(f"# generated from derive/{name}.py by `python -m derive` (sympy ")
    assert line.endswith("-- do not edit;")
    assert g.NAME == name and g.FUNCTIONS[0] == first and name not in generated.MODELS
    assert all(getattr(g, f).name() == f for f in g.FUNCTIONS)


def test_bad_contact_angle_names_the_argument():
    with pytest.raises(ValueError, match="theta_t"):
        compliance.arc_compliance(4.0)


def test_arc_deflection_is_the_compliance_along_u():
    t = math.radians(120)
    pc, ph = compliance.rim_point(t), compliance.rim_point(0.0)
    u = (ph - pc) / np.linalg.norm(ph - pc)
    expected = 2.0 * (u @ compliance.arc_compliance(t) @ u) * 0.1**3 / (2 * 3.0)
    assert compliance.arc_deflection(t, 2.0, 3.0, 0.1) == pytest.approx(expected, rel=1e-13)
    assert compliance.hip_direction(t) == pytest.approx(u, abs=1e-15)


# --- the R-SLIP leg: generated statics against the hand-written formulas and sympy -------------

def _old_statics(t, l, r):
    """The R-SLIP leg's statics as rslip/leg.py computed them by hand (geometry, numpy)."""
    psi = 2 * math.asin(l / (2 * r))
    pc, pt, ph = (r * np.array([math.sin(a), math.cos(a)]) for a in (t, psi, 0.0))
    u = (ph - pc) / np.linalg.norm(ph - pc)
    d = pc - pt
    h = abs(d[0] * u[1] - d[1] * u[0])
    perp = np.array([-d[1], d[0]])
    perp *= np.sign(perp @ u)
    return psi, float(np.linalg.norm(d)), h, perp / np.linalg.norm(perp), l * math.sin((t - psi) / 2)


def test_generated_rslip_leg_statics_equal_the_old_hand_written_numbers(rng):
    for _ in range(40):
        r = rng.uniform(0.02, 2.0)
        l = rng.uniform(0.02, 1.98) * r
        t = rng.uniform(2 * math.asin(l / (2 * r)) + 1e-3, 2 * math.pi - 1e-3)
        psi, a, h, n, h_closed = _old_statics(t, l, r)
        F, k_t = rng.uniform(-5, 10), rng.uniform(0.1, 30)
        st = compliance.rslip_statics(t, l, r)
        assert st.psi_t == pytest.approx(psi, rel=1e-13) == compliance.spring_angle(l, r)
        assert compliance.bar_length(psi, r) == pytest.approx(l, rel=1e-12)
        assert st.chord == pytest.approx(a, rel=1e-9, abs=1e-13)
        assert st.arm == pytest.approx(h, rel=1e-9, abs=1e-13) and h == pytest.approx(h_closed, rel=1e-9, abs=1e-13)
        assert st.direction == pytest.approx(n, abs=1e-9)
        assert compliance.rslip_deflection(t, F, k_t, l, r) == pytest.approx(F * h_closed**2 / k_t, rel=1e-12)


def test_generated_rslip_leg_functions_equal_sympy(rng):
    sp = pytest.importorskip("sympy")
    from derive import rslip_leg
    from rslip.model import generated_module
    g = generated_module("rslip_leg")
    for fn in rslip_leg.functions():
        syms = [s for _, group in fn.inputs for s in group]
        exprs = [mat for _, mat in fn.outputs]
        f = sp.lambdify(syms, exprs, "numpy")
        for _ in range(10):
            vals = {"theta_t": rng.uniform(2.0, 6.0), "psi_t": rng.uniform(0.1, 1.9), "l": rng.uniform(0.1, 0.9),
                    "r": rng.uniform(0.5, 2.0), "F": rng.uniform(0.1, 10), "k_t": rng.uniform(0.1, 10),
                    "q": rng.uniform(0.5, 2.5)}
            args = [vals[s.name] for s in syms]
            ours = getattr(g, fn.name)(*args)
            ours = ours if isinstance(ours, tuple) else (ours,)
            for o, ref in zip(ours, f(*args)):
                assert np.array(o, dtype=float).ravel() == pytest.approx(np.array(ref, dtype=float).ravel(),
                                                                        rel=1e-12, abs=1e-14), fn.name


def test_rslip_deflection_broadcasts_and_checks():
    t = np.radians([90, 120, 180])
    d = compliance.rslip_deflection(t, np.array([1.0, 2.0, 3.0]), KT, L, R)
    assert d.shape == (3,)
    assert d[1] == compliance.rslip_deflection(t[1], 2.0, KT, L, R)
    with pytest.raises(ValueError, match="theta_t"):
        compliance.rslip_deflection(math.radians(30), 1.0, KT, L, R)
    with pytest.raises(ValueError, match="l must be below 2 r"):
        compliance.spring_angle(0.2, 0.1)
    with pytest.raises(ValueError, match="k_t"):
        compliance.rslip_deflection(2.0, 1.0, -1.0, L, R)


# --- tables 1 and 2 (rslip.paper.leg) -----------------------------------------------------------

def test_table1_all_21_numbers_to_the_papers_two_decimals():
    rows = paper.table1()
    assert [r.theta_t_deg for r in rows] == list(paper.THETA_T_DEG)
    plain = []
    for r in rows:
        k_s, k_h, ratio = paper.PAPER_TABLE1[int(r.theta_t_deg)]
        assert round(r.k_s, 2) == k_s, r
        assert round(r.k_h, 2) == k_h, r
        # the paper's ratio is k_h/k_s of the stiffnesses rounded to 4 decimals: all seven
        assert round(paper.paper_rounded_ratio(r), 2) == ratio, r
        assert abs(r.ratio - ratio) < 0.01, r
        if round(r.ratio, 2) != ratio:
            plain.append(int(r.theta_t_deg))
    # the exact ratio rounded differs from the printed one in the last digit here (9.4985 -> 9.49 ...)
    assert plain == [180, 165, 150, 120, 90]


def test_table2_material_column_is_the_papers_and_delta_is_offset():
    assert paper.L_OVER_R == 0.082 / 0.075
    rows = paper.table2()
    for r in rows:
        # to the printed digits; at 120° ours (2.414989) is 1.1e-5 short of rounding to 2.42
        assert abs(r.ks_ratio - r.paper_ks_ratio) <= 0.005 + 3e-5, r
        assert r.delta_deg - r.paper_delta_deg == pytest.approx(-1.37, abs=0.1)
    assert rows[0].k_rslip_ratio == rows[0].kt_arm_ratio == 1
    # unchanged by the split: the numbers of the hand-written version
    r135 = rows[3]
    assert (r135.ks_ratio, r135.k_arc_ratio, r135.k_rslip_ratio, r135.kt_arm_ratio, r135.delta_deg) == pytest.approx(
        (1.8203525059690988, 3.3963621504765538, 2.201020777478103, 1.483583761530876, 5.254017630191385),
        rel=1e-12)


def test_table2_rows_match_the_paper_with_the_spring_the_paper_appears_to_use():
    fit_ = paper.paper_table2_spring_angle()
    assert fit_["psi_t_deg_from_delta"] == pytest.approx(69.0223205272706, abs=1e-6)
    assert fit_["psi_t_deg_from_kt"] == pytest.approx(68.98987505624275, abs=1e-6)
    for r in paper.table2(fit_["l_over_r_from_kt"]):
        assert abs(r.kt_arm_ratio - r.paper_kt_ratio) <= 0.006
        assert abs(r.delta_deg - r.paper_delta_deg) <= 0.06


def test_papers_kt_row_is_not_the_linear_stiffness_for_any_spring_on_the_rim():
    """(a_180/a)² with a = |P_T P_c| misses the paper's k_t row by > 0.05 rms wherever P_T sits."""
    table = np.array([paper.PAPER_TABLE2[d][1] for d in paper.THETA_T_DEG])
    t = np.radians(paper.THETA_T_DEG)
    best = min(np.sqrt(np.mean(((np.sin((np.pi - p) / 2) / np.sin((t - p) / 2)) ** 2 - table) ** 2))
               for p in np.radians(np.arange(1, 89, 0.25)))
    assert best > 0.05


def test_report_sections(tmp_path):
    assert len(paper.SECTIONS) == 2
    t1, t2 = (f(tmp_path, True) for f in paper.SECTIONS)
    assert isinstance(t1, Section) and len(t1.rows) == 21 and all(r.holds for r in t1.rows)
    assert isinstance(t2, Section) and all(r.holds is None for r in t2.rows) and "1.4°" in t2.text
    assert any(f.endswith(".png") for f in t2.figures)


# --- fit and example ---------------------------------------------------------------------------

def test_fit_leg_recovers_noise_free_parameters():
    got = fit.fit_leg(example.example_data(noise_m=0.0), R)
    assert got.k_t == pytest.approx(KT, rel=1e-8)
    assert got.l == pytest.approx(L, rel=1e-8)


def test_fit_leg_recovers_the_shipped_example_to_one_percent():
    got = fit.fit_leg(example.EXAMPLE_CSV, R)
    assert got.k_t == pytest.approx(KT, rel=0.01)
    assert got.l == pytest.approx(L, rel=0.01)
    assert abs(got.k_t - KT) < 4 * got.k_t_std and abs(got.l - L) < 4 * got.l_std
    assert got.rms_m == pytest.approx(2e-5, rel=0.3)
    # the number of the hand-written version (before the split)
    assert got.k_t == pytest.approx(7.634606716918563, rel=1e-9)


def test_shipped_example_is_what_the_generator_writes(tmp_path):
    path = example.write_example_csv(tmp_path / "leg.csv")
    assert path.read_text() == example.EXAMPLE_CSV.read_text()


def test_fit_leg_other_parameters():
    data = example.example_data(k_t=3.1, l=0.06, r=0.1, theta_t_deg=(100, 130, 160, 190), noise_m=1e-6, seed=1)
    got = fit.fit_leg(data, 0.1)
    assert got.k_t == pytest.approx(3.1, rel=0.01) and got.l == pytest.approx(0.06, rel=0.01)
    with pytest.raises(ValueError, match="radius"):
        fit.fit_leg(example.EXAMPLE_CSV, -1)


H = "theta_t_deg,force_N,deflection_m\n"
GOOD = "90,1,0.001\n120,2,0.002\n"


@pytest.mark.parametrize("text, message", [
    ("", "empty"),
    ("# a comment\n\n", "empty"),
    ("angle,F,d\n90,1,0.001\n", "line 1: the header must be theta_t_deg,force_N,deflection_m"),
    (H, "0 measurements"),
    (H + GOOD + "150,1\n", "line 4: 2 fields, expected 3"),
    (H + GOOD + "150,1,0.001,\n", "line 4: 4 fields"),
    (H + "# note\n" + GOOD + "150,x,0.001\n", "line 5, column force_N: not a number: 'x'"),
    (H + GOOD + "150,1,nan\n", "line 4, column deflection_m: not finite"),
    (H + "inf,1,0.001\n" + GOOD, "line 2, column theta_t_deg: not finite"),
    (H + GOOD + "360,1,0.001\n", "line 4, column theta_t_deg: must lie in \\(0, 360\\)"),
    (H + GOOD + "150,0,0.001\n", "line 4, column force_N: \\|force\\| must lie in"),
    (H + GOOD + "150,1e300,0.001\n", "line 4, column force_N: \\|force\\| must lie in"),
    (H + GOOD + "150,1,1e300\n", "line 4, column deflection_m: \\|deflection\\| must be below the leg radius"),
    (H + "90,1,0.001\n90,2,0.002\n90,3,0.003\n", "at 1 contact positions; need 3 at 2"),
    (H + "90,1,-0.001\n120,1,-0.002\n150,1,-0.001\n", "do not increase with force"),
], ids=["empty", "comments-only", "header", "no-rows", "short-row", "long-row", "not-a-number", "nan", "inf",
        "angle-range", "zero-force", "huge-force", "huge-deflection", "one-position", "negative-deflections"])
def test_csv_errors_name_the_file_line_and_column(tmp_path, text, message):
    path = tmp_path / "m.csv"
    path.write_text(text)
    with pytest.raises(ValueError, match=f"^{path}: .*{message}"):
        fit.fit_leg(path, R)


def test_csv_file_errors(tmp_path):
    with pytest.raises(ValueError, match="missing.csv: no such file"):
        fit.fit_leg(tmp_path / "missing.csv", R)
    with pytest.raises(ValueError, match=": not a file"):
        fit.fit_leg(tmp_path, R)
    binary = tmp_path / "b.csv"
    binary.write_bytes(b"\xff\xfe\x00bad")
    with pytest.raises(ValueError, match="b.csv: cannot read it as text"):
        fit.fit_leg(binary, R)


def test_array_errors_name_row_and_column():
    with pytest.raises(ValueError, match="^data: row 2, column force_N: not finite"):
        fit.fit_leg(np.array([[120, 1, 1e-3], [130, np.nan, 2e-3], [140, 3, 3e-3]]), R)
    with pytest.raises(ValueError, match="^data: must have 3 columns"):
        fit.fit_leg(np.ones((4, 2)), R)
    with pytest.raises(ValueError, match="^data: .*2 contact positions"):
        fit.fit_leg(np.array([[120, 1, 1e-3], [120, 2, 2e-3], [120, 3, 3e-3]]), R)


# --- CLI ---------------------------------------------------------------------------------------

def _cli(capsys, *argv):
    ap = Parser(prog="rslip")
    sub = ap.add_subparsers(dest="command", required=True)
    cli_leg.register(sub)
    args = ap.parse_args(list(argv))
    args.fn(args)
    out = capsys.readouterr().out
    return json.loads(out) if "--json" in argv else out


def test_cli_leg_compliance_json_keys(capsys):
    d = _cli(capsys, "leg-compliance", "--json")
    assert {"rows", "units", "table2", "paper"} <= set(d)
    assert len(d["rows"]) == 7 and set(d["rows"][0]) == {"theta_t_deg", "k_s", "k_h", "ratio"}
    assert d["rows"][0]["k_h"] == pytest.approx(0.8354, abs=1e-4)
    assert d["l_over_r"] == pytest.approx(0.082 / 0.075)
    assert {"theta_t_deg", "ks_ratio", "k_rslip_ratio", "delta_deg", "paper_kt_ratio"} <= set(d["table2"][0])
    assert "k_s/k_s,180" in _cli(capsys, "leg-compliance", "--l-over-r", "1.2")


def test_cli_fit_leg_json_keys(capsys):
    d = _cli(capsys, "fit-leg", str(example.EXAMPLE_CSV), "--radius", "0.075", "--json")
    assert {"k_t", "k_t_std", "l", "l_std", "units"} <= set(d)
    assert d["units"]["k_t"] == "N m/rad" and d["units"]["l"] == "m"
    assert d["k_t"] == pytest.approx(7.6, rel=0.01)


@pytest.mark.parametrize("argv, message", [
    (("leg-compliance", "--l-over-r", "2.5"), "argument --l-over-r: must be below 2"),
    (("leg-compliance", "--l-over-r", "-1"), "argument --l-over-r: must be above 0"),
    (("leg-compliance", "--l-over-r", "nan"), "argument --l-over-r: must be finite"),
    (("fit-leg", "x.csv", "--radius", "1e300"), "argument --radius: must be at most 10 m"),
    (("fit-leg", "x.csv", "--radius", "-0.1"), "argument --radius: must be at least"),
    (("fit-leg", "x.csv"), "--radius"),
], ids=["l-over-r-2.5", "l-over-r-negative", "l-over-r-nan", "radius-huge", "radius-negative", "radius-missing"])
def test_cli_argument_errors_are_one_line_naming_the_flag(capsys, argv, message):
    with pytest.raises(SystemExit) as e:
        _cli(capsys, *argv)
    err = capsys.readouterr().err
    assert e.value.code == 2 and message in err and err.count("\n") == 1


def test_cli_file_errors_name_the_file(tmp_path, capsys):
    with pytest.raises(CliError, match="^DATA.csv: .*missing.csv: no such file"):
        _cli(capsys, "fit-leg", str(tmp_path / "missing.csv"), "--radius", "0.075")
    bad = tmp_path / "bad.csv"
    bad.write_text(H + GOOD + "150,1,zz\n")
    with pytest.raises(CliError, match="^DATA.csv: .*bad.csv: line 4, column deflection_m: not a number"):
        _cli(capsys, "fit-leg", str(bad), "--radius", "0.075")


# --- layers ------------------------------------------------------------------------------------

def _modules_after(statement: str, prefixes: tuple[str, ...]) -> str:
    code = f"import sys; {statement}; print(sorted(m for m in sys.modules if m.startswith({prefixes!r})))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    return out.stdout.strip()


def test_leg_library_imports_neither_paper_nor_cli():
    assert _modules_after("import rslip.leg.compliance, rslip.leg.fit, rslip.leg.example",
                          ("rslip.paper", "rslip.cli")) == "[]"


def test_cli_module_starts_without_heavy_imports():
    assert _modules_after("import rslip.cli.leg", ("scipy", "matplotlib", "rslip.paper", "rslip.leg.fit")) == "[]"
