"""`rslip stride` and `rslip fixed-points` on a legged model (rslip/cli/legged.py): issue 16's
acceptance command, its JSON, and one-line errors."""
import json

import numpy as np
import pytest

from rslip.cli import main

SETTING = ("--model", "bipedal_slip", "--set", "k=20000", "--set", "m=80", "--set", "l0=1", "--set", "g=9.81")


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_fixed_points_lists_the_walking_gait_with_its_section_state_and_eigenvalues(capsys):
    code, out, _ = run(capsys, "fixed-points", *SETTING, "--energy", "820", "--beta", "69", "--json")
    d = json.loads(out)
    assert code == 0 and d["method"] == "shooting" and d["section"] == "vlo"
    (fp,) = d["fixed_points"]
    assert fp["section"]["name"] == "vlo" and set(fp["section"]["state"]) == {"z", "z_dot", "x_dot"}
    assert round(fp["section"]["state"]["z"], 4) == 0.9782 and round(fp["section"]["state"]["x_dot"], 3) == 1.090
    assert len(fp["eigenvalues"]) == 2 and all(len(e) == 2 for e in fp["eigenvalues"])
    assert round(abs(complex(*fp["eigenvalues"][0])), 3) == 1.160 and fp["stable"] is False
    assert fp["phases"] == ["left", "left_right", "right"]
    assert round(fp["period"], 3) == 0.475 and round(fp["step_length"], 3) == 0.561
    assert d["params"]["parameters"]["alpha0"]["value"] == pytest.approx(1.2042771838760873)


def test_fixed_points_by_collocation_agrees_with_shooting(capsys):
    code, out, _ = run(capsys, "fixed-points", *SETTING, "--energy", "820", "--beta", "69", "--method",
                       "collocation", "--json")
    d = json.loads(out)
    (fp,) = d["fixed_points"]
    assert code == 0 and d["method"] == fp["method"] == "collocation" and fp["shooting_difference"] < 1e-9
    assert round(fp["section"]["state"]["z"], 4) == 0.9782 and round(abs(complex(*fp["eigenvalues"][0])), 3) == 1.160
    assert fp["resimulation_residual"] < 1e-9


def test_stride_runs_through_the_phases_to_the_next_section(capsys):
    code, out, _ = run(capsys, "stride", *SETTING, "--energy", "820", "--beta", "69", "--state", "z=0.9782346411",
                       "--state", "z_dot=0", "--json")
    d = json.loads(out)
    assert code == 0 and d["ok"] and d["end"]["instance"] == "vlo_right"
    assert [ph["mode"] for ph in d["phases"]] == ["left", "left_right", "right"]
    assert d["end"]["state"]["z"] == pytest.approx(0.9782346411, abs=1e-8) and d["energy_rel_error"] < 1e-9
    code, out, _ = run(capsys, "stride", *SETTING, "--energy", "820", "--beta", "69", "--state", "z=0.9782346411",
                       "--state", "z_dot=0", "--full-stride", "--json")
    assert [ph["mode"] for ph in json.loads(out)["phases"]] == ["left", "left_right", "right", "left_right", "left"]


def test_steps_counts_section_to_section_steps_to_a_fall(capsys):
    code, out, _ = run(capsys, "steps", *SETTING, "--energy", "820", "--beta", "69", "--state", "z=0.975", "--state",
                       "z_dot=0", "--json")
    d = json.loads(out)
    assert code == 0 and 0 < d["steps"] < d["cap"] == 24 and d["reason"] == "singular_leg"
    assert len(d["states"]) == d["steps"] + 1 and d["states"][0] == {"z": 0.975, "z_dot": 0.0}


@pytest.mark.parametrize("argv, message", [
    (("stride", *SETTING, "--beta", "69", "--state", "z=0.97", "--state", "z_dot=0"),
     "--energy/--speed: the legged model bipedal_slip needs the system energy (--energy"),
    (("fixed-points", *SETTING, "--beta", "69", "--energy", "820", "--speed", "1.09"),
     "--energy/--speed: give one setting"),
    (("steps-to-fall", *SETTING, "--beta", "69", "--speed", "1.09", "--grid", "energy=800,820", "--state", "z=0.97",
      "--state", "z_dot=0"), "--grid energy/--speed: the setting is the speed"),
    (("fixed-points", "--model", "damped_bipedal_slip", *SETTING[2:], "--beta", "69", "--energy", "820"),
     "--energy: the legged model damped_bipedal_slip is non-conservative: its section state is free"),
    (("fixed-points", "--model", "damped_bipedal_slip", *SETTING[2:], "--beta", "69"),
     "--speed/--seed: the non-conservative model damped_bipedal_slip needs a first guess"),
    (("stride", "--model", "damped_bipedal_slip", *SETTING[2:], "--beta", "69", "--state", "z=0.97",
      "--state", "z_dot=0"), "--state: section vlo of damped_bipedal_slip takes z, z_dot, x_dot"),
    (("stride", *SETTING, "--energy", "820", "--beta", "69", "--state", "z=0.97"), "--state: section vlo of "
                                                                                   "bipedal_slip takes z, z_dot"),
    (("stride", *SETTING, "--energy", "100", "--beta", "69", "--state", "z=0.97", "--state", "z_dot=0"),
     "--state/--energy/--speed: section vlo: the energy E = 100 is below"),
    (("stride", *SETTING, "--energy", "820", "--beta", "69", "--alpha", "20", "--state", "z=0.97"), "--alpha: "),
    (("fixed-points", *SETTING, "--energy", "820", "--beta", "69", "--section", "hop"), "--section: model "
                                                                                         "bipedal_slip has no section"),
    (("fixed-points", *SETTING, "--energy", "820", "--beta", "69", "--v", "1"), "--v: the legged model"),
    (("params", *SETTING), "--model: bipedal_slip is a legged model"),
    (("stride", "--model", "slip", "--k", "20", "--v", "2", "--beta", "60"), "--alpha: the touchdown angle"),
])
def test_bad_input_is_one_line_naming_the_flag(capsys, argv, message):
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == "" and message in err and err.count("\n") == 1


def test_fixed_points_of_the_bounding_quadruped_from_a_seed(capsys):
    code, out, _ = run(capsys, "fixed-points", "--model", "bounding_quadruped", "--k", "20", "--set", "d=0.85",
                       "--set", "J_tilde=0.8", "--beta", "72.0546", "--energy", "2.2", "--seed", "z=1", "--seed",
                       "pitch_dot=-0.44", "--json")
    (fp,) = json.loads(out)["fixed_points"]
    assert code == 0 and set(fp["section"]["state"]) == {"z", "pitch", "pitch_dot", "x_dot"}
    assert len(fp["eigenvalues"]) == 3 and fp["stable"] and fp["crossings"] == 2
    assert fp["phases"] == ["flight", "front", "flight", "hind", "flight"]
    code, _, err = run(capsys, "fixed-points", "--model", "bounding_quadruped", "--k", "20", "--set", "d=0.85",
                       "--set", "J_tilde=0.8", "--beta", "72", "--energy", "2.2", "--seed", "roll=1")
    assert code == 2 and "--seed: section apex of bounding_quadruped has the coordinates z, pitch, pitch_dot" in err


def test_trajectory_writes_every_leg_and_its_ground_force(capsys, tmp_path):
    import csv
    out, plot = tmp_path / "walk.csv", tmp_path / "walk.png"
    code, text, _ = run(capsys, "trajectory", *SETTING, "--energy", "820", "--beta", "69", "--state", "z=0.9782346411",
                        "--state", "z_dot=0", "--strides", "2", "--samples", "50", "--out", str(out), "--plot",
                        str(plot), "--json")
    d = json.loads(text)
    assert code == 0 and d["steps"] == ["ok", "ok"] and plot.stat().st_size > 0
    assert d["phases"] == [["left", "left_right", "right"], ["right", "left_right", "left"]]  # the legs alternate
    rows = list(csv.DictReader(line for line in out.read_text().splitlines() if not line.startswith("#")))
    assert len(rows) == d["samples"] == 2 * 3 * 50
    for r in rows:  # a leg out of stance has no contact and no force; the energy is the setting's
        for leg in ("left", "right"):
            if r[f"contact_x_{leg}"] == "nan":
                assert float(r[f"fz_{leg}"]) == 0.0
        assert abs(float(r["energy"]) - 820.0) < 1e-6
    assert float(rows[-1]["x"]) == pytest.approx(2 * 0.5606888, abs=1e-6)  # two steps, the legs keep their names


def test_models_lists_the_legged_models_apart(capsys):
    from rslip.model import available
    code, out, _ = run(capsys, "models", "--json")
    d = json.loads(out)
    assert code == 0 and {m["name"] for m in d["models"]} == set(available())
    legged = {m["name"]: m for m in d["legged_models"]}
    assert set(legged) == {"bipedal_slip", "bounding_quadruped", "damped_bipedal_slip"}
    assert legged["bipedal_slip"]["conservative"] and not legged["damped_bipedal_slip"]["conservative"]
    assert legged["damped_bipedal_slip"]["sections"][0]["coordinates"] == ["z", "z_dot", "x_dot"]
    q = legged["bounding_quadruped"]
    assert [leg["name"] for leg in q["legs"]] == ["hind", "front"] and q["landing_angles"] == ["alpha_hind",
                                                                                                "alpha_front"]
    assert q["sections"] == [{"name": "apex", "kind": "apex", "instances": ["apex"],
                              "coordinates": ["z", "pitch", "pitch_dot"], "energy_fixes": "x_dot", "crossings": 2,
                              "description": q["sections"][0]["description"]}]
    code, out, _ = run(capsys, "models", "bipedal_slip", "--json")
    assert code == 0 and json.loads(out)["legged_models"][0]["sections"][0]["instances"] == ["vlo_left", "vlo_right"]


# --- return-map, steps-to-fall and continue (issue 16, item 5) -------------------------------

def test_return_map_of_the_bounding_quadruped_returns_its_gait_in_all_three_apex_coordinates(capsys):
    """The bounding gait's apex (z, pitch, pitch rate) maps to itself: a return map in the
    section's own state, of dimension 3, at the second apex (a whole stride)."""
    gait = {"z": 0.9999916197302312, "pitch": 0.0, "pitch_dot": -0.4414971640010871}
    code, out, _ = run(capsys, "return-map", "--model", "bounding_quadruped", "--k", "20", "--set", "d=0.85",
                       "--set", "J_tilde=0.8", "--beta", "72.0546", "--energy", "2.2",
                       "--grid", f"pitch_dot={gait['pitch_dot']!r}", "--state", f"z={gait['z']!r}", "--state",
                       "pitch=0", "--workers", "1", "--no-progress", "--json")
    d = json.loads(out)
    assert code == 0 and d["reason"] == ["ok"] and set(d["next"]) == {"z", "pitch", "pitch_dot"}
    for c, v in gait.items():
        assert d["next"][c][0] == pytest.approx(v, abs=1e-7)


def test_steps_to_fall_grid_over_vlo_height_and_angle_of_attack(capsys):
    code, out, _ = run(capsys, "steps-to-fall", *SETTING, "--energy", "820", "--grid", "z=0.9782346411,0.995",
                       "--grid", "beta=69", "--state", "z_dot=0", "--cap", "4", "--workers", "1", "--no-progress",
                       "--json")
    d = json.loads(out)
    assert code == 0 and d["axes"] == {"z": [0.9782346411, 0.995], "beta": [69.0]}
    assert d["steps"][0] == [4] and d["reason"][0] == ["ok"]  # the gait walks the cap
    assert d["steps"][1][0] < 4 and d["reason"][1][0] != "ok"  # 17 mm higher it falls
    assert d["cells_at_cap"] == 1


def test_continue_a_walking_gait_in_energy_reports_its_branch(capsys):
    """From the stable walking gait at α0 = 72°, E = 830 J (largest modulus 0.8778) down in energy
    the multipliers grow; every point is a walking gait with ż = 0 at VLO."""
    code, out, _ = run(capsys, "continue", *SETTING, "--energy", "830", "--beta", "72", "--seed", "z=0.985",
                       "--param", "energy", "--to", "828", "--steps", "2", "--json")
    d = json.loads(out)
    assert code == 0 and d["end"] == "reached" and d["parameter"] == "energy"
    vals = [p["value"] for p in d["branch"]]
    assert vals[0] == 830 and vals[-1] == 828 and all(a > b for a, b in zip(vals, vals[1:]))
    assert d["branch"][0]["multipliers"][0] == pytest.approx(0.8778, abs=1e-4)
    assert all(abs(p["section"]["state"]["z_dot"]) < 1e-9 and p["phases"] == ["left", "left_right", "right"]
               for p in d["branch"])


@pytest.mark.parametrize("argv, message", [
    (("return-map", *SETTING, "--energy", "820", "--beta", "69", "--state", "z_dot=0"), "--grid: give at least one"),
    (("return-map", *SETTING, "--energy", "820", "--beta", "69", "--grid", "snail=1:2:3"), "--grid: axis snail"),
    (("return-map", *SETTING, "--energy", "820", "--beta", "69", "--grid", "z=0.97:0.98:2"), "--state: .*give z_dot"),
    (("steps-to-fall", "--model", "slip", "--k", "10", "--v", "2", "--energy", "2"), "--energy: only for a legged"),
    (("steps-to-fall", *SETTING, "--energy", "820", "--grid", "z=0.97", "--state", "z_dot=0"), "--beta: the legged"),
    (("continue", *SETTING, "--energy", "820", "--beta", "69", "--param", "alpha0", "--to", "1.2"),
     "--param: .*continued as beta"),
    (("continue", "--model", "slip", "--k", "10", "--v", "2", "--beta", "60", "--to", "62"), "--alpha: the guess"),
    (("steps-to-fall", *SETTING, "--energy", "820", "--beta", "69", "--grid", "z=-0.5,0.97", "--state", "z_dot=0"),
     "--grid: section vlo: z = -0.5 puts the body on or below the ground"),
    (("stride", *SETTING, "--energy", "820", "--beta", "69", "--state", "z=-1", "--state", "z_dot=0"),
     "--state.*z = -1 puts the body on or below the ground"),
    (("steps", *SETTING, "--energy", "820", "--beta", "69", "--state", "z=0", "--state", "z_dot=0"),
     "--state.*z = 0 puts the body on or below the ground"),
    (("return-map", *SETTING, "--energy", "820", "--beta", "69", "--grid", "z_dot=0,0.1", "--state", "z=-1"),
     "^rslip return-map: error: --state: section vlo: z = -1 puts the body on or below the ground"),
])
def test_grid_and_branch_bad_input_is_one_line_naming_the_flag(capsys, argv, message):
    import re
    code, _, err = run(capsys, *argv)
    assert code == 2 and len(err.strip().splitlines()) == 1 and re.search(message, err), err


def test_the_speed_is_a_setting_like_the_energy(capsys):
    """The walking gait found at E = 820 J is, at --speed equal to its forward speed at VLO, the same
    gait (to 1e-9), with the same energy and eigenvalues, by shooting and by collocation."""
    code, out, _ = run(capsys, "fixed-points", *SETTING, "--energy", "820", "--beta", "69", "--json")
    (at_e,) = json.loads(out)["fixed_points"]
    speed = at_e["speed"]
    assert code == 0 and at_e["setting"] == "energy" and speed == at_e["section"]["state"]["x_dot"]
    for method in ("shooting", "collocation"):
        code, out, _ = run(capsys, "fixed-points", *SETTING, "--speed", repr(speed), "--beta", "69", "--method",
                           method, "--json")
        d = json.loads(out)
        (at_v,) = d["fixed_points"]
        assert code == 0 and d["energy"] is None and d["speed"] == speed
        for c in ("z", "z_dot", "x_dot"):
            assert at_v["section"]["state"][c] == pytest.approx(at_e["section"]["state"][c], abs=1e-9)
        assert at_v["energy"] == pytest.approx(820.0, abs=1e-8)
        assert at_v["phases"] == at_e["phases"] and at_v["period"] == pytest.approx(at_e["period"], abs=1e-9)
        assert np.allclose(at_v["eigenvalues"], at_e["eigenvalues"], atol=1e-6)


def test_a_step_at_a_given_speed_is_the_step_at_that_states_energy(capsys):
    code, out, _ = run(capsys, "stride", *SETTING, "--speed", "1.05", "--beta", "69", "--state", "z=0.975",
                       "--state", "z_dot=0.01", "--json")
    d = json.loads(out)
    e = 0.5 * 80 * (1.05**2 + 0.01**2) + 80 * 9.81 * 0.975 + 0.5 * 2e4 * 0.025**2  # T + V at the VLO
    assert code == 0 and d["speed"] == 1.05 and d["energy"] == pytest.approx(e, rel=1e-13)
    code, out, _ = run(capsys, "stride", *SETTING, "--energy", repr(d["energy"]), "--beta", "69", "--state",
                       "z=0.975", "--state", "z_dot=0.01", "--json")
    same = json.loads(out)
    assert same["end"]["state"] == pytest.approx(d["end"]["state"], abs=1e-12)


def test_the_damped_biped_walks_from_the_cli(capsys):
    code, out, _ = run(capsys, "fixed-points", "--model", "damped_bipedal_slip", *SETTING[2:], "--set", "c=50",
                       "--set", "tau_h=4", "--beta", "69", "--speed", "1.09", "--json")
    d = json.loads(out)
    (fp,) = d["fixed_points"]
    assert code == 0 and d["energy"] is None and d["speed"] is None and fp["setting"] == "free"
    assert set(fp["section"]["state"]) == {"z", "z_dot", "x_dot"} and len(fp["eigenvalues"]) == 3 and fp["stable"]
    assert fp["section"]["state"]["x_dot"] == pytest.approx(1.1095154, abs=1e-6)
