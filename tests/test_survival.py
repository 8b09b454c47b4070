"""The hexapod's survival sweep (rslip.survival) and the closed loop's swing rate limit."""
import json
import math

import numpy as np
import pytest

from rslip import feedback as FB
from rslip import survival as S
from rslip.cli import main
from rslip.export import export_gait
from rslip.model import load
from rslip.robot import robot


def test_half_height_interpolates_the_first_crossing():
    assert S.half_height([0, 0.01, 0.02], [1.0, 0.7, 0.3]) == pytest.approx(0.015)
    assert S.half_height([0, 0.01], [1.0, 0.9]) is None
    assert S.half_height([0, 0.01], [0.5, 0.0]) == 0.0


def test_sweep_on_the_flat_floor_survives_and_reports_every_run():
    r = S.survival([0.0, 0.002], [0, 1], model="rslip", duration=0.5, controllers=("export", "deadbeat"), workers=1,
                   progress=False)
    assert r.heights.tolist() == [0.0, 0.002] and r.seeds.tolist() == [0, 1]
    for c in ("export", "deadbeat"):
        assert r.runs[c]["fell"].shape == (2, 2)
        assert np.all(r.survived(c)[0]), c                         # nothing falls on the flat floor in 0.5 s
        assert np.all(np.abs(r.runs[c]["mean_speed"][0] - 1.5) < 0.1)   # and it runs near the gait's speed
    d = json.loads(json.dumps(r.to_dict()))
    row = d["controllers"]["export"]["rows"][0]
    assert row["survived"] == row["n"] == 2 and row["fraction"] == 1.0 and row["fall_times"] == []
    assert d["controllers"]["export"]["half_height"] is None
    with pytest.raises(ValueError, match="controllers"):
        S.survival([0.0], [0], model="rslip", controllers=("nope",))
    with pytest.raises(ValueError, match="heights"):
        S.survival([-0.01], [0], model="rslip")


def test_sweep_counts_the_falls_at_a_touch_of_the_body_and_their_tilt():
    """±30 mm, seed 1, a 16 m floor for a run of 1 s: the export's body touches a bump within half a
    second, barely tilted; the row counts it among the falls as a body contact, with its tilt."""
    r = S.survival([0.03], [1], model="rslip", duration=1.0, controllers=("export",), workers=1, progress=False,
                   floor_width=16.0)
    row = r.to_dict()["controllers"]["export"]["rows"][0]
    assert row["fell"] == row["body_contact_falls"] == 1 and len(row["fall_tilts_deg"]) == 1
    assert 0 < row["fall_tilts_deg"][0] < 20
    assert "survived_only_export" not in row   # the export is not paired with itself


def test_rows_pair_each_closed_loop_with_the_export_seed_by_seed():
    """On the same floors, the seeds only one of the two survives: here the export falls on seeds
    1 and 2, the deadbeat on 2 and 3, and seed 4 reaches the floor's edge under the deadbeat."""
    seeds = np.arange(5)
    def runs(fell, left=()):
        r = {k: np.zeros((1, 5)) for k in S.RUN_KEYS}
        r["fell"][0, list(fell)] = 1
        r["left_floor"][0, list(left)] = 1
        return r
    res = S.Survival(np.array([0.01]), seeds, ("export", "deadbeat"),
                     {"export": runs((1, 2)), "deadbeat": runs((2, 3), left=(4,))}, {})
    rows = {c: v["rows"][0] for c, v in res.to_dict()["controllers"].items()}
    assert rows["deadbeat"]["survived_only_here"] == [1] and rows["deadbeat"]["survived_only_export"] == [3, 4]
    assert "survived_only_here" not in rows["export"]
    assert rows["export"]["survived"] == 3 and rows["deadbeat"]["survived"] == 2


def _closed(gait, floor, *, retime: bool, max_hip_rate=None):
    ctl = FB.TemplateController(gait, max_hip_rate=max_hip_rate)
    ctl.retime_placeholder = retime
    return FB.simulate_with(gait, 2.0, ctl, floor=floor)


def test_rate_limit_keeps_replanned_swings_within_reach():
    """On this ±1 cm floor, the closed loop without the limit (and with the placeholder swings at
    the nominal timing, as before their re-timing) re-plans a swing at 20,000 deg/s (ten times the
    export's peak) and its hips push hundreds of N m; with the limit, every swing it plans stays
    under it and the hip torque stays that of a trot. With the placeholders re-timed (the default)
    the unlimited closed loop plans no swing above the limit here: the extreme swings came from
    legs that had reached their touchdown angle too early (docs/control.md, "Struck strides")."""
    gait = export_gait(load("rslip"), robot("rhex2014"), 1.5, math.radians(10), cycles=2)
    floor = FB.floor_for(0.01, 0, 1.5, 2.0)
    peak = FB.peak_hip_rate(gait)
    free = _closed(gait, floor, retime=False, max_hip_rate=math.inf)
    lim = _closed(gait, floor, retime=False)
    assert max(d["swing_peak_rate_deg_s"] for d in free.decisions) > 5 * math.degrees(peak)
    assert not any(d["swing_limited"] for d in free.decisions)
    limit = math.degrees(FB.SWING_RATE_FACTOR * peak)
    assert any(d["swing_limited"] for d in lim.decisions)
    assert all(d["swing_peak_rate_deg_s"] <= limit for d in lim.decisions if not d["fallback"])
    assert lim.run.summary["hip_torque_max"] < free.run.summary["hip_torque_max"] / 5
    retimed = _closed(gait, floor, retime=True, max_hip_rate=math.inf)
    assert max(d["swing_peak_rate_deg_s"] for d in retimed.decisions) < limit
    assert retimed.run.summary["hip_torque_max"] < free.run.summary["hip_torque_max"] / 5


def test_cli_survival_hexapod_json(capsys, tmp_path):
    argv = ["survival-hexapod", "--heights", "0", "--seeds", "0-1", "--duration", "0.4", "--controllers", "export",
            "--workers", "1", "--floor-width", "8", "--json", "--out", str(tmp_path / "s.json")]
    code = main(argv)
    out = json.loads(capsys.readouterr().out)
    assert code in (0, None)
    assert out["floor_width"] == 8.0 and out["units"]["h"] == "m" and out["units"]["speed"] == "m/s"
    assert out["seeds"] == [0, 1] and out["controllers"]["export"]["rows"][0]["survived"] == 2
    assert json.loads((tmp_path / "s.json").read_text())["controllers"] == out["controllers"]
    assert main(argv + ["--resume"]) in (0, None)             # the kept run is reused
    assert json.loads(capsys.readouterr().out)["controllers"] == out["controllers"]


@pytest.mark.parametrize("argv, flag", [
    (("--heights", "0,-1"), "--heights"),
    (("--heights", "0", "--seeds", "3-1"), "--seeds"),
    (("--heights", "0", "--controllers", "export,nope"), "--controllers"),
    (("--heights", "0", "--map", "identified"), "--map"),
    (("--heights", "0", "--map", "identified", "--identified", "/nonexistent/map.json"), "--identified"),
    (("--heights", "0", "--identified", "/nonexistent/map.json"), "--identified"),
    (("--heights", "0", "--resume"), "--resume"),
    (("--heights", "0", "--floor-width", "0.5"), "--floor-width"),
])
def test_cli_survival_hexapod_errors(capsys, argv, flag):
    try:
        code = main(["survival-hexapod", *argv])
    except SystemExit as e:
        code = e.code
    _, err = capsys.readouterr()
    assert code == 2 and flag in err and len(err.strip().splitlines()) == 1


@pytest.mark.slow
def test_survival_sweep_full():
    """The documented sweeps (docs/control.md, "Survival against the floor's height" and "Struck
    strides"): the export survives every seed at ±5 mm; with the placeholder swing re-timed the
    deadbeat survives every seed at ±5 mm and 16 of 20 at ±10 mm (measured; 8 of 20 with the old
    timing, so at least 15 here). The rough closed loop is chaotic seed by seed (docs/control.md),
    hence a margin of one seed; the rate limit against no limit, measured with the old timing, is
    no longer asserted: with the re-timing the limit seldom binds and the two differ by a seed."""
    r = S.survival([0.005, 0.01], range(20), model="rslip", controllers=("export", "deadbeat"))
    assert r.fraction("export")[0] == 1.0
    assert r.fraction("deadbeat")[0] == 1.0 and r.fraction("deadbeat")[1] >= 0.75


def _own_map(tmp_path):
    """An identified-map file whose template is the gait's own R-SLIP at the gait's speed."""
    from rslip.params import Params
    m = load("rslip")
    path = tmp_path / "map.json"
    path.write_text(json.dumps({"template": "rslip", "source": m.source, "robot": "rhex2014", "touchdown_speed": 1.5,
                                "params": Params.from_robot(m, robot("rhex2014")).as_dict()}))
    return path


def test_the_identified_entries_run_on_the_map_of_their_file(tmp_path):
    """deadbeat-identified on a map that is the gait's own template decides as the deadbeat does."""
    path = _own_map(tmp_path)
    r = S.survival([0.0], [0], model="rslip", duration=0.4, controllers=("deadbeat", "deadbeat-identified"),
                   workers=1, progress=False, identified=path)
    a, b = r.runs["deadbeat"], r.runs["deadbeat-identified"]
    assert r.settings["map"]["template"] == "rslip" and r.settings["map"]["speed"] == 1.5
    for k in ("mean_speed", "flight_share", "decisions", "fallbacks"):
        assert a[k][0, 0] == pytest.approx(b[k][0, 0], rel=1e-6, abs=1e-9), k
    with pytest.raises(ValueError, match="identified"):
        S.survival([0.0], [0], model="rslip", duration=0.4, controllers=("deadbeat-identified",), workers=1,
                   progress=False)


def test_cli_survival_hexapod_map_identified_selects_the_identified_entries(capsys, tmp_path):
    path = _own_map(tmp_path)
    code = main(["survival-hexapod", "--heights", "0", "--seeds", "0", "--duration", "0.3", "--controllers",
                 "export,fixed-beta", "--map", "identified", "--identified", str(path), "--workers", "1", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code in (0, None) and set(out["controllers"]) == {"export", "fixed-beta-identified"}
