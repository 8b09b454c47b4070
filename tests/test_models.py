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


def isolated_gait(name):
    """:func:`gait`, but a non-conservative model's is a fixed point (v*, α*) of its section map,
    isolated only where its forces do work (without them the gaits are a family over the speed):
    the first stable gait of tests/forces_settings.py."""
    model = load(name)
    if model.conservative:
        return gait(name)
    from forces_settings import GAITS, SETTINGS
    for (m, kw, beta), (v, alpha, eig) in zip(SETTINGS, GAITS):
        if m == name and all(abs(e) < 1 for e in eig):
            return Params.dimensionless(model, **kw), v, beta, alpha
    pytest.fail(f"no stable gait of {name} in tests/forces_settings.py")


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
    p, v, beta, alpha = isolated_gait(name)
    sol = collocation.solve(p.model, p, v, beta=beta, guess_alpha=alpha)
    assert sol.success, sol.status
    assert abs(sol.point.alpha - alpha) < 1e-9
    sh = shooting.fixed_points_given_beta(p.model, p, v, beta)
    assert min(abs(s.slope - sol.point.slope) for s in sh) < 1e-6


@pytest.mark.parametrize("name", MODELS)
def test_the_cli_runs_on_every_model(name, capsys):
    from rslip.cli import main
    p, v, beta, alpha = isolated_gait(name)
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


def _two_slips(tmp_path):
    """Two generated folders whose slip.py differ: in B the stance ODE's gravity term is doubled."""
    import shutil
    from pathlib import Path

    import rslip.model as rm
    src = Path(rm.__file__).resolve().parent.parent / "generated"
    folders = []
    for name in ("A", "B"):
        shutil.copytree(src, tmp_path / name, ignore=shutil.ignore_patterns("__pycache__"))
        folders.append(tmp_path / name)
    path = folders[1] / "slip.py"
    text = path.read_text()
    assert text.count("- g*m*ca.sin(psi))") == 1
    path.write_text(text.replace("- g*m*ca.sin(psi))", "- 2*g*m*ca.sin(psi))"))
    return folders, rm._load("slip", folders[0]), rm._load("slip", folders[1])


def test_models_of_one_name_from_two_folders_are_different_models(tmp_path):
    """Equality, hashing and the caches keyed by a model include its generated file's hash."""
    from rslip import control, kernel
    _, a, b = _two_slips(tmp_path)
    assert a == load("slip") and hash(a) == hash(load("slip"))  # an unchanged copy is the same model
    assert a.name == b.name and a != b and len({a, b}) == 2 and a.source != b.source
    x, p = np.array([0.95, 1.0, -0.3, -1.2]), np.array([1.0, 1.0, 1.0, 20.0])
    fa, fb = a.native("stance_ode")(x, p)[0], b.native("stance_ode")(x, p)[0]
    np.testing.assert_allclose(fa.ravel(), np.asarray(a.fn.stance_ode(x, p)).ravel(), rtol=1e-12)
    np.testing.assert_allclose(fb.ravel(), np.asarray(b.fn.stance_ode(x, p)).ravel(), rtol=1e-12)
    assert not np.allclose(fa, fb)
    assert kernel.source(a)[0] != kernel.source(b)[0]
    assert control._pieces(a) is not control._pieces(b)


def test_a_pickled_model_loads_the_same_file_whatever_rslip_generated(tmp_path):
    import os
    import pickle
    import subprocess
    import sys
    from pathlib import Path
    (fa, fb), a, b = _two_slips(tmp_path)
    assert pickle.loads(pickle.dumps(b)) is b and pickle.loads(pickle.dumps(a)) is a
    (tmp_path / "b.pkl").write_bytes(pickle.dumps(b))
    code = ("import pickle, sys; m = pickle.load(open(sys.argv[1], 'rb')); "
            "print(m.source, m.folder, float(m.stance_ode([0.95, 1.0, -0.3, -1.2], [1, 1, 1, 20])[2]))")
    root = Path(__file__).resolve().parent.parent  # this checkout's rslip
    env = {**os.environ, "RSLIP_GENERATED": str(fa), "PYTHONPATH": str(root)}
    r = subprocess.run([sys.executable, "-c", code, str(tmp_path / "b.pkl")], env=env, capture_output=True,
                       text=True, timeout=300, check=True)
    src, folder, value = r.stdout.split()
    assert (src, folder) == (b.source, str(fb))
    assert float(value) == pytest.approx(float(b.fn.stance_ode([0.95, 1.0, -0.3, -1.2], [1, 1, 1, 20])[2]), rel=1e-12)
    (fb / "slip.py").write_text((fb / "slip.py").read_text() + "\n# changed\n")
    r = subprocess.run([sys.executable, "-c", code, str(tmp_path / "b.pkl")], env=env, capture_output=True,
                       text=True, timeout=300)
    assert r.returncode != 0 and "changed since the model was pickled" in r.stderr
