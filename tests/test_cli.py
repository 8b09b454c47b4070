"""The rslip command line: JSON keys, units, and one-line errors on bad input."""
import json
import subprocess
import sys

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rslip.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_params_json_has_every_parameter_and_group_with_units(capsys):
    code, out, _ = run(capsys, "params", "--model", "rslip", "--k", "20", "--json")
    d = json.loads(out)
    assert code == 0 and d["units"] == "dimensionless"
    assert set(d["parameters"]) == {"m", "g", "r", "l", "k_t"}
    assert set(d["groups"]) >= {"kt_tilde", "k10_tilde", "l_over_r", "phi0", "k10"}
    assert d["groups"]["k10_tilde"]["value"] == pytest.approx(20)
    assert d["groups"]["phi0"]["unit"] == "rad" and d["parameters"]["k_t"]["unit"] == "mass length^2/time^2/rad"


def test_params_robot_json_is_si(capsys):
    code, out, _ = run(capsys, "params", "--robot", "rhex2014", "--json")
    d = json.loads(out)
    assert d["units"] == "SI" and d["parameters"]["m"] == {"value": 6.884, "unit": "kg", "description": "point mass"}
    assert d["groups"]["kt_tilde"]["value"] == pytest.approx(2.25, rel=0.01)
    assert d["groups"]["k10"]["value"] == pytest.approx(4276.6, rel=0.01) and d["groups"]["k10"]["unit"] == "kg/s^2"


def test_models_lists_every_model_with_parameters_and_capabilities(capsys):
    from rslip.model import available
    code, out, _ = run(capsys, "models", "--json")
    d = {m["name"]: m for m in json.loads(out)["models"]}
    assert code == 0 and set(d) == set(available())
    assert d["rslip"]["supports"] == {"figure_stiffness": "k10_tilde", "hip_map": True, "robot_mapping": True}
    k_t = next(p for p in d["rslip"]["parameters"] if p["name"] == "k_t")
    assert k_t["unit"] and k_t["bound"] == "positive" and k_t["default"] is None and k_t["description"]


def test_set_changes_one_parameter_in_declared_units(capsys):
    code, out, _ = run(capsys, "params", "--model", "rslip", "--k", "20", "--set", "m=2", "--json")
    d = json.loads(out)
    assert d["parameters"]["m"]["value"] == 2 and d["groups"]["k10_tilde"]["value"] == pytest.approx(20)


@pytest.mark.parametrize("model, k, beta", [("rslip", "20", "55"), ("slip", "10", "50")])
def test_stride_json(capsys, model, k, beta):
    code, out, _ = run(capsys, "stride", "--model", model, "--k", k, "--v", "2", "--alpha", "10", "--beta", beta,
                       "--json")
    d = json.loads(out)
    assert code == 0 and d["status"] == "ok"
    assert abs(d["alpha_next_deg"] - 10) < 1.5
    assert set(d["liftoff"]) == {"x", "z", "xd", "zd"}
    assert d["energy_rel_error"] < 1e-9
    assert d["stance_time"] > 0 and d["flight_time"] > 0


def test_stride_robot_reports_seconds(capsys):
    code, out, _ = run(capsys, "stride", "--robot", "rhex2014", "--speed", "1.5", "--alpha", "10", "--beta", "40",
                       "--json")
    d = json.loads(out)
    assert d["units"]["time"] == "s"
    if d["status"] == "ok":
        assert 0.01 < d["stance_time"] < 1.0


def test_steps_json(capsys):
    code, out, _ = run(capsys, "steps", "--model", "rslip", "--k", "20", "--v", "2", "--alpha", "10", "--beta", "55",
                       "--strides", "5", "--json")
    d = json.loads(out)
    assert d["steps"] == 5 and d["reason"] is None and len(d["alphas_deg"]) == 6
    assert d["units"]["angle"] == "deg" and d["units"]["steps"] == "strides"


def test_trajectory_writes_csv_and_plot(capsys, tmp_path):
    csv_path, png = tmp_path / "t.csv", tmp_path / "t.png"
    code, out, _ = run(capsys, "trajectory", "--model", "slip", "--k", "10", "--v", "2", "--alpha", "10",
                       "--beta", "50", "--strides", "2", "--out", str(csv_path), "--plot", str(png))
    assert code == 0 and png.stat().st_size > 10_000
    lines = csv_path.read_text().splitlines()
    assert lines[0].startswith("#") and lines[2].split(",")[:3] == ["t", "stride", "phase"]
    assert lines[1].startswith("# parameters: m = 1 [mass]") and "k_tilde = 10 [1]" in lines[1]
    assert len(lines) == 3 + 4 * 200


BAD = [
    (["params", "--model", "rslip", "--k", "20", "--l-over-r", "2"], "l < 2 r"),
    (["params", "--model", "rslip", "--k", "-1e5"], "--k"),
    (["params", "--model", "slip", "--kt-tilde", "2"], "--kt-tilde"),
    (["params", "--model", "slip", "--k", "10", "--set", "snail=1"], "snail"),
    (["params", "--model", "slip", "--k", "10", "--set", "k"], "--set"),
    (["params", "--model", "slip", "--set", "k=-2"], "k"),
    (["stride", "--k", "20", "--v", "1e200", "--alpha", "10", "--beta", "55"], "--v"),
    (["steps", "--k", "20", "--v", "2", "--alpha", "10", "--beta", "55", "--strides", "1e9"], "--strides"),
    (["steps", "--k", "20", "--v", "2", "--alpha", "10", "--beta", "55", "--strides", "99999999999"], "--strides"),
    (["trajectory", "--k", "20", "--v", "2", "--alpha", "10", "--beta", "55", "--out", "/", "--strides", "1"],
     "--out"),
    (["trajectory", "--k", "20", "--v", "2", "--alpha", "10", "--beta", "55", "--out", "t.csv", "--samples",
      "1000000", "--strides", "1000"], "--samples"),
    (["steps-to-fall", "--k", "20", "--v", "2", "--step", "7"], "--step"),
    (["steps-to-fall", "--k", "20", "--v", "2", "--out", "/proc/x.nc"], "--out"),
    (["return-map", "--k", "20", "--v", "2", "--beta", "50", "--plot", "/"], "--plot"),
    (["figure", "13", "--step", "2"], "--step"),
    (["steps-to-fall", "--k", "20", "--v", "2", "--scheduler", "localhost"], "--scheduler"),
    (["return-map", "--k", "20", "--v", "2", "--beta", *["50"] * 1001], "--beta"),
    (["figure", "4"], "figure"),
    (["continue", "--k", "20", "--v", "2", "--alpha", "10", "--beta", "55", "--param", "snail", "--to", "1"],
     "--param"),
    (["continue", "--k", "20", "--v", "2", "--alpha", "10", "--beta", "55", "--param", "l_over_r", "--to", "3"],
     "--to"),
    (["fixed-points", "--k", "20", "--v", "2"], "--alpha"),
    (["params", "--model", "rslip", "--k", "-3"], "--k"),
    (["params", "--model", "rslip", "--k", "-3"], "--k"),
    (["params", "--model", "rslip", "--k", "0"], "--k"),
    (["stride", "--k", "20", "--v", "0", "--alpha", "10", "--beta", "55"], "--v"),
    (["stride", "--k", "20", "--v", "2", "--alpha", "91", "--beta", "55"], "--alpha"),
    (["stride", "--k", "20", "--v", "2", "--alpha", "10", "--beta", "-1"], "--beta"),
    (["stride", "--k", "nan", "--v", "2", "--alpha", "10", "--beta", "55"], "--k"),
    (["stride", "--k", "20", "--v", "2", "--alpha", "nan", "--beta", "55"], "--alpha"),
    (["params", "--model", "hopper", "--k", "20"], "--model"),
    (["params", "--robot", "rhex1999"], "--robot"),
    (["stride", "--robot", "rhex2014", "--alpha", "10", "--beta", "55"], "--speed"),
    (["stride", "--robot", "rhex2014", "--k", "3", "--speed", "1", "--alpha", "10", "--beta", "55"], "--k"),
    (["steps", "--k", "20", "--v", "2", "--alpha", "10", "--beta", "55", "--strides", "0"], "--strides"),
]


def status(argv) -> int:
    """main's exit status, argparse's own refusals (SystemExit) included."""
    try:
        return main(argv)
    except SystemExit as e:
        return e.code


@pytest.mark.parametrize("argv, word", BAD)
def test_bad_input_is_a_one_line_error(argv, word, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert status(argv) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and word in lines[0], err


def test_a_bad_input_from_the_shell_is_one_line_with_status_2():
    r = subprocess.run([sys.executable, "-m", "rslip.cli", "stride", "--k", "20", "--v", "2", "--alpha", "91",
                        "--beta", "55"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and "--alpha" in r.stderr


NUMBERS = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**30, 10**30),
                    st.sampled_from(["", "x", "1e999", "-0", "0x10", "1_0", "nan", "inf", "--", "3e-400"]))
FLAGS = {"stride": ["--k", "--v", "--alpha", "--beta"], "steps": ["--k", "--v", "--alpha", "--beta", "--strides"],
         "params": ["--k", "--kt-tilde", "--l-over-r"]}


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(command=st.sampled_from(sorted(FLAGS)), data=st.data())
def test_generated_bad_values_never_crash_or_hang(command, data, capsys):
    """A property: any value of any numeric option either runs or gives one line and status 2."""
    flag = data.draw(st.sampled_from(FLAGS[command]))
    value = str(data.draw(NUMBERS))
    good = {"--k": "20", "--v": "2", "--alpha": "10", "--beta": "55", "--strides": "3", "--kt-tilde": None,
            "--l-over-r": None}
    argv = [command]
    for f in FLAGS[command]:
        v = value if f == flag else good[f]
        if v is not None:
            argv += [f, v] if not v.startswith("-") or f != flag else [f"{f}={v}"]
    if command == "params" and flag != "--k":
        argv += ["--model", "rslip"]
    code = status(argv + ["--json"])
    out, err = capsys.readouterr()
    assert code in (0, 2), err
    assert "Traceback" not in err
    if code == 2:
        assert len(err.strip().splitlines()) == 1 and err.startswith("rslip")
    else:
        json.loads(out)


def test_help_explains_units():
    r = subprocess.run([sys.executable, "-m", "rslip.cli", "stride", "--help"], capture_output=True, text=True)
    assert r.returncode == 0
    assert "degrees" in r.stdout and "k10%" in r.stdout and "m/s" in r.stdout and "--set" in r.stdout


def test_help_starts_without_the_heavy_libraries():
    code = ("import sys; from rslip.cli import build_parser; build_parser(); "
            "print(sorted(m for m in ('scipy', 'matplotlib', 'mujoco', 'xarray', 'distributed') if m in sys.modules))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stdout.strip() == "[]", r.stdout + r.stderr


def test_continue_in_alpha_solves_for_beta(capsys):
    code, out, _ = run(capsys, "continue", "--model", "rslip", "--k", "20", "--v", "2", "--alpha", "10", "--beta", "55",
                       "--param", "alpha", "--to", "12", "--steps", "2", "--json")
    d = json.loads(out)
    assert code == 0 and d["end"] == "completed"
    alphas = [p["alpha_deg"] for p in d["branch"]]  # from the fixed point at β = 55° (α* = 9.24°) to 12°
    assert len(alphas) == 3 and alphas[-1] == pytest.approx(12) and alphas[0] == pytest.approx(9.2377, abs=1e-3)
    assert d["branch"][0]["beta_deg"] == pytest.approx(55) and len({round(p["beta_deg"], 6) for p in d["branch"]}) == 3


def test_units_say_what_the_numbers_are_in(capsys):
    args = ["stride", "--k", "10", "--v", "2", "--alpha", "10", "--beta", "50", "--json", "--model", "slip"]
    d = json.loads(run(capsys, *args)[1])
    assert d["units"]["time"] == "sqrt(l0/g)" and d["params"]["units"] == "dimensionless"
    d = json.loads(run(capsys, *args, "--set", "g=4")[1])
    assert d["units"]["time"] == "time" and d["params"]["units"] == "declared"
    d = json.loads(run(capsys, "stride", "--model", "segmented_slip", "--k", "40", "--v", "1.2", "--alpha", "16.49",
                       "--beta", "64", "--json")[1])
    assert d["units"]["length"] == "(l1 + l2)" and d["units"]["speed"] == "sqrt(g (l1 + l2))"


OVERFLOWING = ("stride", "--model", "slip", "--set", "k=1e300", "--v", "2", "--alpha", "10", "--beta", "50")


def test_the_cli_leaves_the_processs_warning_filters_alone(capsys):
    """A run in-process adds no global RuntimeWarning filter: a RuntimeWarning afterwards is seen."""
    import warnings

    import numpy as np
    code, out, _ = run(capsys, *OVERFLOWING)
    assert code == 0 and "singular_leg" in out
    assert not [f for f in warnings.filters if f[0] == "ignore" and f[1] is None and issubclass(RuntimeWarning, f[2])]
    with pytest.warns(RuntimeWarning, match="overflow"):
        np.float64(1e300) * np.float64(1e300)


def test_an_overflowing_stance_prints_no_warning():
    """k = 1e300 overflows the stance: a singular_leg failure, reported without a RuntimeWarning."""
    r = subprocess.run([sys.executable, "-W", "default", "-m", "rslip.cli", *OVERFLOWING], capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0 and "singular_leg" in r.stdout and r.stderr == ""


def test_params_without_a_stiffness_lists_the_defaults_and_names_the_missing_one(capsys):
    code, out, err = run(capsys, "params", "--model", "slip", "--json")
    d = json.loads(out)
    assert code == 0 and err == ""
    assert list(d["parameters"]) == ["m", "g", "l0", "k"] and d["missing"] == ["k"]
    assert d["parameters"]["k"]["default"] is None and d["parameters"]["k"]["value"] is None
    assert d["parameters"]["l0"] == {"value": 1.0, "unit": "length", "description": "leg rest length",
                                     "default": 1.0}
    assert d["groups"]["k_tilde"]["value"] is None and d["groups"]["k_tilde"]["needs"] == ["k"]
    assert "--k" in d["note"] and "--set k=" in d["note"]
    code, out, _ = run(capsys, "params", "--model", "slip")
    assert code == 0 and "no default for k" in out and "k          no default" in out
    # the R-SLIP: the geometry's groups are computed, the stiffness groups need k_t
    d = json.loads(run(capsys, "params", "--model", "rslip", "--json")[1])
    assert d["missing"] == ["k_t"] and abs(d["groups"]["l_over_r"]["value"] - 0.546666666667 / 0.5) < 1e-9
    assert d["groups"]["k10_tilde"] == {"value": None, "unit": "1", "needs": ["k_t"],
                                        "description": d["groups"]["k10_tilde"]["description"]}
    # everything given: the keys as before
    d = json.loads(run(capsys, "params", "--model", "slip", "--k", "10", "--json")[1])
    assert "missing" not in d and set(d["parameters"]["k"]) == {"value", "unit", "description"}


def test_commands_that_need_the_stiffness_still_refuse_with_one_line_naming_the_flag(capsys):
    code, out, err = run(capsys, "stride", "--model", "slip", "--v", "2", "--alpha", "10", "--beta", "50")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "k" in err and "--k" in err and "no default" in err


def test_a_missing_stiffness_names_the_flags_that_give_it():
    r = subprocess.run([sys.executable, "-m", "rslip.cli", "stride", "--model", "slip", "--v", "2", "--alpha", "10",
                        "--beta", "50"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr.strip() == ("rslip stride: error: --k: model slip: k has no default: give --set k=VALUE or --k "
                                "(sets k_tilde)")


def test_the_stride_cap_is_cap_with_strides_as_its_old_name():
    for flag in ("--cap", "--strides"):
        r = subprocess.run([sys.executable, "-m", "rslip.cli", "steps", "--model", "slip", "--k", "10", "--v", "2",
                            "--alpha", "10", "--beta", "50", flag, "5", "--json"], capture_output=True, text=True,
                           timeout=120)
        assert r.returncode == 0, r.stderr
        assert json.loads(r.stdout)["steps"] == 5


@pytest.mark.parametrize("args", [["models"], ["--help"]])
def test_a_bad_generated_folder_is_one_line_on_every_command(tmp_path, args):
    """RSLIP_GENERATED naming a folder without generated models: one line naming the variable and
    exit 2, before any command runs (the parser lists the models)."""
    import os
    r = subprocess.run([sys.executable, "-m", "rslip.cli", *args], capture_output=True, text=True, timeout=120,
                       env={**os.environ, "RSLIP_GENERATED": str(tmp_path)})
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr.count("\n") == 1 and r.stderr.startswith("rslip: error: RSLIP_GENERATED=")


def test_an_unknown_flag_is_named_with_its_command(capsys):
    code, out, err = run(capsys, "steps-to-fall", "--k", "20", "--v", "2", "--bogus", "1")
    assert code == 2 and out == "" and err == "rslip steps-to-fall: error: unrecognized arguments: --bogus 1\n"
