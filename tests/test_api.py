"""The curated Python API: the README's example as written, the top-level names, one Status, the
model's function namespace, JSON-ready results, one FixedPoint type from both methods, and the
deprecated spellings of the last release."""
import contextlib
import importlib
import io
import json
import math
import re
import subprocess
import sys
import warnings
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

import rslip
from rslip import engine, flight, maps
from rslip.params import Setting

ROOT = Path(__file__).resolve().parents[1]
d = math.radians
#: the reasons in code order as files and JSON of earlier releases wrote them
REASONS = ("ok", "spring_tension", "singular_leg", "no_liftoff", "backward_liftoff", "apex_too_low", "ground_pull")


@pytest.fixture(scope="module")
def m():
    return rslip.load("rslip")


@pytest.fixture(scope="module")
def p(m):
    return rslip.Params.dimensionless(m, figure_k=20)


def _python_blocks(text: str) -> list[str]:
    return re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)


def test_the_readme_python_example_runs_as_written_and_prints_what_it_says():
    blocks = _python_blocks((ROOT / "README.md").read_text())
    assert blocks, "README.md has no ```python block"
    for code in blocks:
        out = io.StringIO()
        with warnings.catch_warnings(), contextlib.redirect_stdout(out):
            warnings.simplefilter("error", DeprecationWarning)   # the example uses no old spelling
            exec(compile(code, "README.md", "exec"), {"__name__": "readme"})
        # every "# ..." line at the start of a line is the output of the print above it
        expected = [line[2:] for line in code.splitlines() if line.startswith("# ")]
        assert out.getvalue().splitlines() == expected


REQUIRED = {"load", "available", "Model", "Params", "Status", "stride", "StrideResult", "trajectory",
            "steps_to_fall", "return_map", "fixed_points", "FixedPoint", "continuation", "export_gait",
            "control_run", "simulate_hexapod"}


def test_the_top_level_names_resolve_and_import_rslip_stays_light():
    assert REQUIRED <= set(rslip.__all__) and REQUIRED <= set(dir(rslip))
    assert rslip.stride is importlib.import_module("rslip.accurate").stride
    assert rslip.FixedPoint is importlib.import_module("rslip.shooting").FixedPoint
    assert rslip.StrideResult.__module__ == "rslip.accurate"
    with pytest.raises(AttributeError, match="no_such_name"):
        rslip.no_such_name  # noqa: B018 the access is the test
    # `import rslip` loads none of the heavy packages; every name loads neither the CLI nor the paper
    code = ("import sys, rslip; heavy = ('casadi', 'scipy', 'xarray', 'matplotlib');"
            "print(sorted(h for h in heavy if h in sys.modules));"
            "[getattr(rslip, n) for n in rslip.__all__];"
            "print(sorted(n for n in sys.modules if n.startswith(('rslip.cli', 'rslip.paper'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.splitlines() == ["[]", "[]"]


def test_status_round_trips_through_codes_and_reasons():
    Status = rslip.Status
    assert [int(s) for s in Status] == list(range(7)) and Status.reasons() == REASONS
    for code, reason in enumerate(REASONS):
        s = Status(code)
        assert Status(reason) is s and Status[reason.upper()] is s
        assert str(s) == s.reason == f"{s}" == reason and json.dumps(str(s)) == f'"{reason}"'
        assert s.ok == (code == 0)
    with pytest.raises(ValueError):
        Status("fell_over")
    # the engine's integer arrays compare with the members; the NetCDF flags keep their meaning
    codes = np.array([0, 2, 5])
    assert list(codes == Status.SINGULAR_LEG) == [False, True, False]
    attrs = maps._reason_attrs()
    assert list(attrs["flag_values"]) == list(range(7)) and attrs["flag_meanings"].split() == list(REASONS)


def test_every_layer_reports_one_status(m, p):
    r = rslip.stride(m, p, 2.0, d(0), d(70))
    assert r.status is rslip.Status.APEX_TOO_LOW and not r.ok
    batch = engine.BatchEngine(m, p).strides(2.0, np.array([d(0), d(10)]), np.array([d(70), d(55)]))
    assert batch.reason(0) is rslip.Status.APEX_TOO_LOW and batch.reason(1) is rslip.Status.OK
    s = importlib.import_module("rslip.accurate").steps_to_fall(m, p, 2.0, d(10), d(65))
    assert isinstance(s.reason, rslip.Status)


def test_old_spellings_warn_and_still_work(m, p):
    with pytest.warns(DeprecationWarning, match="REASONS"):
        assert flight.REASONS == REASONS
    with pytest.warns(DeprecationWarning, match="Status.SINGULAR_LEG"):
        assert flight.SINGULAR_LEG is rslip.Status.SINGULAR_LEG
    with pytest.warns(DeprecationWarning, match="CODES"):
        assert engine.CODES == {r: i for i, r in enumerate(REASONS)}
    with pytest.warns(DeprecationWarning, match="compare with Status.OK"):
        assert rslip.Status.OK == "ok"
    with pytest.warns(DeprecationWarning, match="moved to rslip.accurate"):
        from rslip.stride import stride as old_stride
    assert old_stride is rslip.stride and callable(rslip.stride)   # the package name stays the function
    accurate = importlib.import_module("rslip.accurate")
    with pytest.warns(DeprecationWarning, match=r"steps_to_fall\(strides=...\) is deprecated; use cap"):
        assert accurate.steps_to_fall(m, p, 2.0, d(10), d(55), strides=3).steps == 3
    with pytest.raises(TypeError, match="not both"), warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        accurate.steps_to_fall(m, p, 2.0, d(10), d(55), strides=3, cap=4)
    with pytest.warns(DeprecationWarning, match="use model.fn.energy"):
        assert m.energy is m.fn.energy


def test_model_functions_live_in_their_own_namespace(m):
    assert isinstance(m.fn.groups, ca.Function) and m.fn.groups is m.fn["groups"]
    assert isinstance(m.groups, tuple) and m.groups[0].name == "l_over_r"    # the field, not the function
    assert isinstance(m.fn.relations, ca.Function) and isinstance(m.relations, tuple)
    assert list(m.fn) == list(m.functions) and "stance_ode" in m.fn and len(m.fn) == len(m.functions)
    with pytest.raises(AttributeError, match="no generated function 'nope'"):
        m.fn.nope  # noqa: B018 the access is the test
    with pytest.raises(AttributeError, match="read-only"):
        m.fn.energy = None
    p = rslip.Params.dimensionless(m, figure_k=20).vector()
    assert float(m.fn.scales(p)[1]) == 1.0       # gravity of the dimensionless analysis


def _json(d: dict) -> dict:
    return json.loads(json.dumps(d, allow_nan=False))


def test_results_are_json_ready_with_units_in_the_keys(m, p):
    r = rslip.stride(m, p, 2.0, d(10), d(55))
    rd = _json(r.to_dict())
    assert rd["status"] == "ok" and rd["alpha_deg"] == pytest.approx(10) and rd["beta_deg"] == pytest.approx(55)
    assert rd["alpha_next_deg"] == pytest.approx(math.degrees(r.alpha_next)) and len(rd["touchdown_state"]) == m.nx
    bad = _json(rslip.stride(m, p, 2.0, d(0), d(70)).to_dict())
    assert bad["status"] == "apex_too_low" and bad["alpha_next_deg"] is None
    assert bad["liftoff"]["zd"] < 0    # it lifted off, falling: the apex is below the next touchdown
    grid = rslip.steps_to_fall(m, p, 2.0, alpha_deg=[10, 40], beta_deg=[30, 55, 80], cap=5)
    gd = _json(grid.to_dict())
    assert gd["alpha_deg"] == [10, 40] and gd["beta_deg"] == [30, 55, 80] and gd["cap"] == 5
    assert np.shape(gd["steps"]) == (3, 2) and gd["steps"][1][0] == 5 and gd["reason"][1][0] == "ok"
    assert set(np.ravel(gd["reason"])) <= set(REASONS)
    assert grid.to_xarray().steps.sel(alpha=10, beta=55) == 5 and grid.to_xarray().attrs["cap"] == 5
    rm = rslip.return_map(m, p, 2.0, beta_deg=55, alpha_deg=np.arange(1, 90, 1.0))
    rmd = _json(rm.to_dict())
    assert [c["alpha_deg"] for c in rmd["crossings"]] == pytest.approx([9.24, 63.91], abs=0.05)
    tr = rslip.trajectory(m, p, 2.0, d(10), d(55), strides=2, samples=5)
    td = _json(tr.to_dict())
    assert len(td["t"]) == 20 and [s["status"] for s in td["strides"]] == ["ok", "ok"]
    steps = importlib.import_module("rslip.accurate").steps_to_fall(m, p, 2.0, d(10), d(55), cap=2)
    assert _json(steps.to_dict()) == {"steps": 2, "cap": 2, "reason": None,
                                      "alphas_deg": pytest.approx([math.degrees(a) for a in steps.alphas]),
                                      "speeds": [2.0, 2.0, 2.0]}  # a conservative model keeps its speed


def test_bad_arguments_get_an_error_naming_them(m, p):
    with pytest.raises(ValueError, match="method must be one of collocation, shooting"):
        rslip.fixed_points(m, p, 2.0, alpha=d(10), method="newton")
    with pytest.raises(ValueError, match="exactly one of alpha"):
        rslip.fixed_points(m, p, 2.0, alpha=d(10), beta=d(55))
    with pytest.raises(ValueError, match="cap must be a positive integer"):
        rslip.steps_to_fall(m, p, 2.0, alpha_deg=[10], beta_deg=[55], cap=0)
    with pytest.raises(ValueError, match="cap must be a positive integer"):   # maps names the keyword it takes
        maps.steps_to_fall(Setting(p, 2.0), alpha_deg=[10], beta_deg=[55], cap=0, progress=False)
    with pytest.raises(ValueError, match="beta_deg must be"):
        rslip.steps_to_fall(m, p, 2.0, alpha_deg=[10], beta_deg=[95])
    with pytest.raises(ValueError, match="'slip' model, not 'rslip'"):
        rslip.fixed_points(m, rslip.Params.dimensionless(rslip.load("slip"), figure_k=10), 2.0, alpha=d(10))


def test_fixed_points_agree_between_collocation_and_shooting(m, p):
    """R-SLIP k̃10% = 20, ṽ = 2, α = 10°: β* = 54.659° (slope +0.286) by both methods."""
    col = rslip.fixed_points(m, p, 2.0, alpha=d(10))
    sh = rslip.fixed_points(m, p, 2.0, alpha=d(10), method="shooting")
    assert len(col) == len(sh) == 1 and not col.failed
    c, s = col[0], sh[0]
    assert type(c) is type(s) is rslip.FixedPoint
    assert (c.method, s.method) == ("collocation", "shooting")
    assert abs(c.beta - s.beta) < 1e-9 and c.alpha == s.alpha == d(10)
    assert math.degrees(c.beta) == pytest.approx(54.659, abs=5e-4) and c.slope == pytest.approx(0.286, abs=5e-4)
    assert abs(c.slope - s.slope) < 1e-6 and c.stable and s.stable and c.v == s.v == 2.0
    assert sorted(abs(e) for e in c.eigenvalues) == pytest.approx(sorted([c.slope, 1.0]), abs=1e-8)
    assert s.eigenvalues == (1.0, s.slope)  # the multiplier along v is exactly 1 (energy conserved)
    cd, sd = _json(col.to_dict()), _json(sh.to_dict())
    assert cd["fixed_points"][0]["beta_deg"] == pytest.approx(sd["fixed_points"][0]["beta_deg"], abs=1e-7)
    assert cd["fixed_points"][0]["mesh"] is not None and sd["fixed_points"][0]["mesh"] is None
    assert cd["failed_solves"] == []


def test_continuation_from_a_fixed_point(m, p):
    start = rslip.fixed_points(m, p, 2.0, beta=d(55))[0]
    br = rslip.continuation(m, p, 2.0, start, parameter="beta", values=[d(56), d(57)])
    bd = _json(br.to_dict())
    assert bd["end"] == "completed" and [pt["value_deg"] for pt in bd["points"]] == pytest.approx([55, 56, 57])
    assert bd["points"][0]["alpha_deg"] == pytest.approx(math.degrees(start.alpha), abs=1e-8)


def test_the_robot_entry_points_return_json_ready_results():
    """The export and the control at the table-3 robot, 1.5 m/s, α = 10° (SI units)."""
    m, rob = rslip.load("rslip"), rslip.Robot.preset("rhex2014")
    params = rslip.Params.from_robot(m, rob)
    gait = rslip.export_gait(m, rob, 1.5, d(10), cycles=1)
    gd = _json(gait.to_dict())
    assert gd["gait"]["alpha_deg"] == pytest.approx(10) and gd["robot"]["name"] == "rhex2014"
    target = rslip.target_gait(m, params, 1.5, d(10))
    assert _json(target.to_dict())["beta_deg"] == pytest.approx(math.degrees(gait.beta), abs=1e-9)
    run = rslip.control_run(m, params, target, rslip.Policy("deadbeat"), alpha0=d(11), strides=3, plant="engine")
    rd = _json(run.to_dict())
    assert rd["status"] == ["ok"] and rd["steps"] == [3] and np.shape(rd["alpha_td_deg"]) == (1, 3)
    assert rd["alpha_td_deg"][0][-1] == pytest.approx(10, abs=1e-3)


def test_the_analyses_refuse_degrees_and_wrong_types_naming_the_argument():
    m = rslip.load("rslip")
    p = rslip.Params.dimensionless(m, figure_k=20)
    with pytest.raises(ValueError, match=r"beta must lie in \[0, 1.5708\] rad, got 55 .*math.radians"):
        rslip.fixed_points(m, p, 2.0, beta=55)
    with pytest.raises(TypeError, match="model must be a rslip.Model"):
        rslip.steps_to_fall("rslip", p, 2.0, alpha_deg=10, beta_deg=55)
    with pytest.raises(TypeError, match="params must be a rslip.Params"):
        rslip.fixed_points(m, {"k10_tilde": 20}, 2.0, alpha=0.2)
    # the stride too (it was an AttributeError on the string, and the hint was the fixed points' alone)
    with pytest.raises(TypeError, match="model must be a rslip.Model"):
        rslip.stride("rslip", p, 2.0, 0.2, 0.9)
    with pytest.raises(ValueError, match=r"alpha must lie in \[0, 1.5708\] rad, got 10 .*math.radians"):
        rslip.stride(m, p, 2.0, 10, 0.9)


def test_complex_numbers_are_re_im_pairs_in_json():
    from rslip.results import jsonable
    assert jsonable({"e": (1 + 2j, np.complex128(3 - 0.5j))}) == {"e": [[1.0, 2.0], [3.0, -0.5]]}
