"""The rslip command line: JSON keys, units, and one-line errors on bad input."""
import json
import subprocess
import sys

import pytest

from rslip.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_params_json(capsys):
    code, out, _ = run(capsys, "params", "--model", "rslip", "--k", "20", "--json")
    d = json.loads(out)
    assert code == 0
    assert set(d) >= {"model", "kt_tilde", "k10_tilde", "l_over_r", "phi0_deg"}
    assert d["k10_tilde"] == pytest.approx(20)


def test_params_robot_json_has_si_keys(capsys):
    code, out, _ = run(capsys, "params", "--robot", "rhex2014", "--json")
    d = json.loads(out)
    assert {"mass", "radius", "bar", "kt", "k10"} <= set(d)
    assert d["kt_tilde"] == pytest.approx(2.25, rel=0.01)
    assert d["k10"] == pytest.approx(4276.6, rel=0.01)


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


def test_trajectory_writes_csv_and_plot(capsys, tmp_path):
    csv_path, png = tmp_path / "t.csv", tmp_path / "t.png"
    code, out, _ = run(capsys, "trajectory", "--model", "slip", "--k", "10", "--v", "2", "--alpha", "10",
                       "--beta", "50", "--strides", "2", "--out", str(csv_path), "--plot", str(png))
    assert code == 0 and png.stat().st_size > 10_000
    lines = csv_path.read_text().splitlines()
    assert lines[0].startswith("#") and lines[1].split(",")[:3] == ["t", "stride", "phase"]
    assert len(lines) == 2 + 4 * 200


@pytest.mark.parametrize("argv, word", [
    (["params", "--model", "rslip", "--k", "20", "--l-over-r", "2"], "--l-over-r"),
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
])
def test_bad_input_is_a_one_line_error(argv, word):
    r = subprocess.run([sys.executable, "-m", "rslip.cli", *argv], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and word in lines[0], r.stderr


def test_help_explains_units():
    r = subprocess.run([sys.executable, "-m", "rslip.cli", "stride", "--help"], capture_output=True, text=True)
    assert r.returncode == 0
    assert "degrees" in r.stdout and "k10%" in r.stdout and "m/s" in r.stdout
