"""Every model of the generated package, checked the day it is added (docs/models.md).

For each model: the generated functions equal the sympy derivation at random points; T equals
the one from the mass kinematics; a stance of the accurate stride conserves energy, its ground
force runs along the contact → mass line and vanishes at lift-off; the batched engine agrees
with the accurate stride; collocation agrees with shooting at one fixed point; the CLI runs.
"""
import functools
import importlib
import json
import math

import numpy as np
import pytest

from rslip import collocation, shooting
from rslip.accurate import stride
from rslip.engine import BatchEngine
from rslip.model import available, load
from rslip.params import Params
from rslip.status import Status

MODELS = available()


def _vec(fn, *args):
    return np.asarray(fn(*args), dtype=float).ravel()


@functools.cache
def gait(name):
    """A setting of ``name`` with a stable periodic gait: (params, v, beta, alpha*), by shooting."""
    model = load(name)
    for k in (20.0, 40.0):
        p = Params.dimensionless(model, figure_k=k)
        for v in (2.0, 1.2):
            for beta_deg in range(50, 86, 2):
                stable = [f for f in shooting.fixed_points_given_beta(model, p, v, math.radians(beta_deg)) if f.stable]
                if stable:
                    return p, v, stable[0].beta, stable[0].alpha
    pytest.fail(f"no stable periodic gait of {name} found at k = 20, 40, v = 2, 1.2, beta = 50..86°")


def _ok_strides(name, rng, n):
    p, v, beta, alpha = gait(name)
    out = []
    for _ in range(200 * n):
        a, b = alpha + rng.uniform(-0.3, 0.3), beta + rng.uniform(-0.2, 0.2)
        if not (0 < a < math.pi / 2 and 0 < b < math.pi / 2):
            continue
        r = stride(p.model, p, v * rng.uniform(0.9, 1.1), a, b)
        if r.ok:
            out.append(r)
            if len(out) == n:
                return p, out
    pytest.fail(f"{name}: fewer than {n} successful strides near its gait")


@pytest.mark.parametrize("name", MODELS)
def test_generated_functions_equal_sympy(name, rng):
    sp = pytest.importorskip("sympy")
    from derive.mechanics import derive
    decl = importlib.import_module(f"derive.models.{name}").MODEL
    derived = derive(decl)
    model = load(name)
    assert set(f.name for f in derived.functions) == set(model.fn)
    for fn in derived.functions:
        cas = model.fn[fn.name]
        assert cas.name_in() == [n for n, _ in fn.inputs] and cas.name_out() == [n for n, _ in fn.outputs]
        syms = [s for _, group in fn.inputs for s in group]
        lam = [sp.lambdify(syms, mat, "numpy") for _, mat in fn.outputs]
        for _ in range(5):
            vals = rng.uniform(0.4, 0.8, size=len(syms))  # keeps l < 2r and real knee angles
            groups, k = [], 0
            for _, group in fn.inputs:
                groups.append(vals[k:k + len(group)])
                k += len(group)
            outs = cas(*groups)
            outs = outs if isinstance(outs, (list, tuple)) else [outs]
            for got, f in zip(outs, lam):
                want = np.asarray(f(*vals), dtype=float)
                np.testing.assert_allclose(np.asarray(got).reshape(want.shape), want, rtol=1e-11, atol=1e-12,
                                           err_msg=fn.name)


@pytest.mark.parametrize("name", MODELS)
def test_kinetic_energy_is_the_one_of_the_kinematics(name, rng):
    sp = pytest.importorskip("sympy")
    from derive.mechanics import kinetic_energy_from_kinematics
    decl = importlib.import_module(f"derive.models.{name}").MODEL
    diff = sp.lambdify((*decl.q, *decl.qd, *decl.p), decl.kinetic_energy - kinetic_energy_from_kinematics(decl))
    for _ in range(20):
        assert abs(diff(*rng.uniform(0.2, 0.9, 4 + len(decl.params)))) < 1e-12


@pytest.mark.parametrize("name", MODELS)
def test_stance_conserves_energy_and_the_ground_force_runs_along_the_leg(name, rng):
    p, results = _ok_strides(name, rng, 5)
    m, pv = p.model, p.vector()
    for r in results:
        assert r.energy_rel_error < 1e-9
        assert abs(r.liftoff_guard) < 1e-10
        xs = [r.touchdown_state, r.liftoff_state]
        f_lo = _vec(m.fn.grf, r.liftoff_state, pv)
        assert np.linalg.norm(f_lo) < 1e-8 * p.mass * p.gravity  # zero ground force at lift-off (eq. 14)
        for x in xs + [0.5 * (r.touchdown_state + r.liftoff_state)]:
            f = _vec(m.fn.grf, x, pv)
            rr = _vec(m.fn.com, x, pv)[:2] - np.array([_vec(m.fn.contact, x, pv)[0], 0.0])
            assert abs(f[0] * rr[1] - f[1] * rr[0]) <= 1e-9 * (1 + np.linalg.norm(f)) * np.linalg.norm(rr)


@pytest.mark.parametrize("name", MODELS)
def test_batched_engine_agrees_with_the_accurate_stride(name, rng):
    p, v, beta, alpha = gait(name)
    a = alpha + rng.uniform(-0.1, 0.1, 60)
    b = beta + rng.uniform(-0.05, 0.05, 60)
    a, b = np.clip(a, 0.01, 1.56), np.clip(b, 0.01, 1.56)
    r = BatchEngine(p.model, p).strides(v, a, b)
    n_ok = same = 0
    for i in range(a.size):
        s = stride(p.model, p, v, a[i], b[i])
        same += s.status == r.status[i]
        if s.ok and r.status[i] == Status.OK:
            assert abs(r.alpha_next[i] - s.alpha_next) < 1e-8
            n_ok += 1
    assert n_ok >= 10 and same >= 0.95 * a.size


@pytest.mark.parametrize("name", MODELS)
def test_collocation_agrees_with_shooting_at_a_fixed_point(name):
    p, v, beta, alpha = gait(name)
    sol = collocation.solve(p.model, p, v, beta=beta, guess_alpha=alpha)
    assert sol.success, sol.status
    assert abs(sol.point.alpha - alpha) < 1e-9
    sh = shooting.fixed_points_given_beta(p.model, p, v, beta)
    assert min(abs(s.slope - sol.point.slope) for s in sh) < 1e-6


@pytest.mark.parametrize("name", MODELS)
def test_the_cli_runs_on_every_model(name, capsys):
    from rslip.cli import main
    p, v, beta, alpha = gait(name)
    sets = [f"--set={n}={x!r}" for n, x in p.as_dict().items()]
    common = ["--model", name, *sets, "--v", repr(v), "--json"]
    assert main(["stride", *common, "--alpha", f"{math.degrees(alpha):.12f}", "--beta",
                 f"{math.degrees(beta):.12f}"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["status"] == "ok" and abs(d["alpha_next_deg"] - math.degrees(alpha)) < 1e-6
    assert main(["fixed-points", *common, "--beta", f"{math.degrees(beta):.12f}"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert any(abs(f["alpha_deg"] - math.degrees(alpha)) < 1e-7 for f in d["fixed_points"])
    assert main(["params", "--model", name, *sets, "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert set(d["parameters"]) == set(p.model.param_names) and set(d["groups"]) == set(p.model.group_names)
