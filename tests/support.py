"""Helpers shared by the tests: the paper's dimensionless settings by model name; the damper's work and the
vertical ground force along a forced stance."""
from rslip.model import load
from rslip.params import Params


def dimensionless(name: str, k=None, **given) -> Params:
    """``Params.dimensionless`` of the model ``name`` at figure stiffness ``k``."""
    return Params.dimensionless(load(name), figure_k=k, **given)


#: the leg damper of each damped zoo model: (its parameter, the rate it damps); D = ½ c rate²
DAMPERS = {"damped_rslip": ("c_t", "phi_dot"), "regulated_rslip": ("c_t", "phi_dot"), "clock_slip": ("c", "L_dot")}


def damper_work(model, params, r, nodes: int = 8) -> float:
    """The damper's work −∫ c rate² dt over the dense stance of the stride ``r`` (``dense=True``):
    Gauss–Legendre with ``nodes`` points on every solver step (the last one cut at lift-off).
    With the generated power's work W, W − damper_work is the hip torque's work."""
    import numpy as np
    c_name, rate = DAMPERS[model.name]
    c, i = params.as_dict()[c_name], model.state_names.index(rate)
    sol = r.stance
    ts = np.append(sol.ts[sol.ts < r.stance_time], r.stance_time)
    x, w = np.polynomial.legendre.leggauss(nodes)
    total = 0.0
    for a, b in zip(ts[:-1], ts[1:]):
        t = 0.5 * (a + b) + 0.5 * (b - a) * x
        total += 0.5 * (b - a) * float(w @ (sol(t)[i] ** 2))
    return -c * total


def vertical_ground_force(model, params, r, n: int = 400):
    """The vertical ground force f_z (generated ``grf``) on n evenly spaced times of the dense
    stance of ``r`` (touchdown to lift-off), shape (n,), in the parameters' force unit."""
    import numpy as np
    X = r.stance(np.linspace(0.0, r.stance_time, n))
    p = params.vector()
    return np.array([float(np.asarray(model.fn.grf(X[:, j], p)).ravel()[1]) for j in range(n)])


def assert_legged_engine_agrees(m, p, section, S, energy) -> None:
    """The batched legged engine against the accurate stride on the section states ``S`` (n, ns):
    the same first-map status on ≥ 99 % of them, and on the first 100 the same steps-to-fall
    (cap 24) on ≥ 99 and the same reason on ≥ 97."""
    from rslip import sections
    from rslip.legged_engine import LeggedEngine
    from rslip.status import Status
    r = LeggedEngine(m).section_maps(p, section, S, energy)
    same = sum(int(sections.section_map(m, p, section, s, energy).status) == r.first_status[i]
               for i, s in enumerate(S))
    assert same >= 0.99 * len(S)
    T = S[:100]
    st = LeggedEngine(m).steps_to_fall(p, section, T, energy, cap=24)
    ref = [sections.steps_to_fall(m, p, section, s, energy, cap=24) for s in T]
    assert sum(a.steps == st.steps[i] for i, a in enumerate(ref)) >= 99
    assert sum(int(a.reason or Status.OK) == st.status[i] for i, a in enumerate(ref)) >= 97
