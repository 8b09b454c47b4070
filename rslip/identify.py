"""A template identified from strides: the parameters of a model whose stride map matches
measured strides, by least squares on the stride map (docs/control.md, "A template identified
from the robot").

A measured stride is a touchdown (v, α, β) and the next touchdown it reached (v', α'). The fit
is one nonlinear program solved by IPOPT: every stride's stance is an unknown, collocated on
its own mesh exactly as a fixed point's stance is (:mod:`rslip.collocation`: the touchdown
state from (v, α, β), the generated ``stance_ode``, lift-off at the guard's zero, the ballistic
flight to the next touchdown height), and the free parameters are unknowns shared by all the
strides. The objective is

    Σ_i ((α'_i − α̂'_i) / σ_α)² + ((v'_i − v̂'_i) / (σ_v v̂'_i))²

(hats: measured). The collocation equations pin each stance, so the objective is the stride
map's misfit; after the solve every stride is re-simulated by the accurate stride at the
fitted parameters, and the reported errors are those of the accurate stride, not of the
discretisation. Strides left out of the fit (``held_out``) are predicted the same way.

Free parameters are scaled by their nominal value, or, when that is zero (a damper or a torque
switched off), by the model's units (mass m, length L and time sqrt(L/g) of the dimensionless
analysis): the NLP's unknowns are of order one either way.
"""
from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from rslip import collocation as col
from rslip.accurate import stride
from rslip.params import Params
from rslip.results import jsonable
from rslip.rules import TENSION_EPS

#: default misfit scales: 0.1 degree of touchdown angle, 1 % of speed
SIGMA_ALPHA = math.radians(0.1)
SIGMA_V = 0.01
#: the stance mesh of every stride (intervals, degree)
SHAPE = (24, 4)
IPOPT: dict[str, Any] = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.tol": 1e-12,
         "ipopt.acceptable_tol": 1e-9, "ipopt.max_iter": 300, "ipopt.mu_strategy": "adaptive"}
#: options for many measured strides: IPOPT's exact Hessian of the misfit is indefinite there (it
#: regularised it by ~1e5 and crawled: 6 hexapod strides of the energy-regulated R-SLIP took 293
#: iterations on a 24 x 4 mesh); a limited-memory Hessian reaches the same parameters (to 1e-6
#: relative) in about 100 iterations, to a looser tolerance
LIMITED_MEMORY: dict[str, Any] = {"ipopt.hessian_approximation": "limited-memory", "ipopt.tol": 1e-9,
                                  "ipopt.acceptable_tol": 1e-6, "ipopt.max_iter": 1000}


@dataclass(frozen=True)
class Strides:
    """Measured strides, each a touchdown and the next touchdown it reached.

    Attributes, arrays of shape (n,):
        v: touchdown speed (the parameters' speed unit).
        alpha: touchdown angle α (rad).
        beta: landing angle β (rad).
        v_next: the next touchdown's speed.
        alpha_next: the next touchdown's angle (rad).
    """

    v: np.ndarray
    alpha: np.ndarray
    beta: np.ndarray
    v_next: np.ndarray
    alpha_next: np.ndarray

    def __post_init__(self):
        arrays = {f: np.atleast_1d(np.asarray(getattr(self, f), dtype=float)) for f in
                  ("v", "alpha", "beta", "v_next", "alpha_next")}
        n = {a.shape for a in arrays.values()}
        if len(n) != 1 or len(next(iter(n))) != 1:
            raise ValueError(f"strides: v, alpha, beta, v_next, alpha_next must be 1-D of one length, got shapes "
                             f"{ {k: a.shape for k, a in arrays.items()} }")
        for k, a in arrays.items():
            if not np.isfinite(a).all():
                raise ValueError(f"strides: {k} has non-finite values")
            object.__setattr__(self, k, a)
        if (self.v <= 0).any() or (self.v_next <= 0).any():
            raise ValueError("strides: speeds must be positive")

    def __len__(self) -> int:
        return int(self.v.size)

    def take(self, index) -> Strides:
        """The strides at ``index`` (an index array or mask)."""
        return Strides(*(getattr(self, f)[index] for f in ("v", "alpha", "beta", "v_next", "alpha_next")))


@dataclass(frozen=True)
class Errors:
    """The accurate stride's prediction errors on a set of strides: next touchdown angle (deg)
    and relative next speed, as root mean square and maximum; ``failed``: strides the template
    could not take (no lift-off, a fall) at these parameters."""

    n: int
    alpha_rms_deg: float
    alpha_max_deg: float
    v_rms_rel: float
    v_max_rel: float
    failed: int

    def to_dict(self) -> dict:
        return jsonable(dict(vars(self)))


@dataclass(frozen=True)
class Identified:
    """A fitted template.

    Attributes:
        params: the fitted parameters (the nominal ones with the free ones replaced).
        nominal: the parameters the fit started from.
        free: the fitted parameters' names.
        fit: the errors on the strides the fit used; held_out: on the strides it did not
            (None without any).
        status: IPOPT's return status of the last solve; iterations: summed over the solves.
        excluded: strides dropped because the template could not take them at a round's
            starting parameters (no first guess): the nominal ones, then each round's fit.
        nominal_fit: the nominal parameters' errors on the strides the fit used.
    """

    params: Params
    nominal: Params
    free: tuple[str, ...]
    fit: Errors
    held_out: Errors | None
    status: str
    iterations: int
    excluded: int = 0
    history: tuple = field(default=())
    nominal_fit: Errors | None = None

    @property
    def success(self) -> bool:
        return self.status in ("Solve_Succeeded", "Solved_To_Acceptable_Level")

    def to_dict(self) -> dict:
        """JSON-ready: the fitted and nominal values of every free parameter (the model's units), all
        fitted parameters (``params``, for ``--set``), the errors and the solver's status."""
        nom, fit = self.nominal.as_dict(), self.params.as_dict()
        units = {s.name: s.unit for s in self.params.model.params}
        return jsonable({
            "model": self.params.model.name, "free": list(self.free),
            "fitted": {n: {"value": fit[n], "nominal": nom[n], "unit": units[n]} for n in self.free},
            "params": fit, "fit_errors": self.fit.to_dict(),
            "held_out_errors": None if self.held_out is None else self.held_out.to_dict(),
            "nominal_fit_errors": None if self.nominal_fit is None else self.nominal_fit.to_dict(),
            "status": self.status, "iterations": self.iterations, "excluded": self.excluded})


def predict(params: Params, strides: Strides) -> tuple[np.ndarray, np.ndarray]:
    """The accurate stride's next touchdown (α', v') of every stride, shape (n,) each (NaN where the
    template fails)."""
    a, v = np.full(len(strides), np.nan), np.full(len(strides), np.nan)
    for i in range(len(strides)):
        r = stride(params.model, params, strides.v[i], strides.alpha[i], strides.beta[i])
        if r.ok:
            a[i], v[i] = r.alpha_next, r.v_next
    return a, v


def errors(params: Params, strides: Strides) -> Errors:
    """The accurate stride's prediction errors on ``strides`` at ``params``."""
    return _errors_of(strides, *predict(params, strides))


def _errors_of(strides: Strides, a: np.ndarray, v: np.ndarray) -> Errors:
    ok = np.isfinite(a) & np.isfinite(v)
    da = np.degrees(np.abs(a[ok] - strides.alpha_next[ok]))
    dv = np.abs(v[ok] - strides.v_next[ok]) / strides.v_next[ok]

    def rms(x):
        return float(np.sqrt(np.mean(x**2))) if x.size else math.nan

    return Errors(len(strides), rms(da), float(da.max()) if da.size else math.nan, rms(dv),
                  float(dv.max()) if dv.size else math.nan, int((~ok).sum()))


def affine_errors(train: Strides, test: Strides) -> Errors:
    """The errors on ``test`` of the affine map (α', v') = A (1, v, α, β) fitted by least squares on
    ``train``: what any smooth map of the touchdown (v, α, β) can reach near a gait, the yardstick
    of a template's fit (strides it cannot predict carry state the touchdown does not hold)."""
    def design(s):
        return np.column_stack([np.ones(len(s)), s.v, s.alpha, s.beta])

    coef, *_ = np.linalg.lstsq(design(train), np.column_stack([train.alpha_next, train.v_next]), rcond=None)
    pred = design(test) @ coef
    return _errors_of(test, pred[:, 0], pred[:, 1])


_UNIT = re.compile(r"^(mass|length|time|rad)(?:\^(-?\d+))?$")


def unit_scale(unit: str, params: Params) -> float:
    """The size of one ``unit`` (a declared unit such as ``mass length^2/time^2``) in the
    dimensionless analysis's scales of ``params`` (m, L, sqrt(L/g); rad = 1)."""
    base = {"mass": params.mass, "length": params.length_scale, "time": params.time_scale, "rad": 1.0}
    parts = unit.split("/")
    scale = 1.0
    for k, part in enumerate(parts):
        for tok in part.split():
            if tok == "1":
                continue
            mt = _UNIT.match(tok)
            if mt is None:
                raise ValueError(f"unit {unit!r}: cannot read {tok!r}")
            e = int(mt.group(2) or 1)
            scale *= base[mt.group(1)] ** (e if k == 0 else -e)
    return scale


def check_free(nominal: Params, free: Sequence[str]) -> tuple[str, ...]:
    m = nominal.model
    free = tuple(free)
    if not free:
        raise ValueError("free: give at least one parameter to fit")
    unknown = [n for n in free if n not in m.param_names]
    if unknown:
        raise ValueError(f"free: model {m.name} has no parameter {', '.join(unknown)}; its parameters: "
                         f"{', '.join(m.param_names)}")
    if len(set(free)) != len(free):
        raise ValueError("free: a parameter is named twice")
    return free


def fit(nominal: Params, strides: Strides, free: Sequence[str], *, held_out: Strides | None = None,
        sigma_alpha: float = SIGMA_ALPHA, sigma_v: float = SIGMA_V, rounds: int = 2,
        shape: tuple[int, int] = SHAPE, start: Params | None = None,
        options: dict[str, Any] | None = None) -> Identified:
    """Fit the parameters ``free`` of ``nominal``'s model so that its stride map matches ``strides``.

    Args:
        nominal: the parameters the fit starts from; the others stay at their values.
        strides: the measured strides to fit.
        free: names of the parameters to fit.
        held_out: strides to predict with the fitted template (not fitted).
        sigma_alpha: misfit scale of the next touchdown angle, rad; sigma_v: of the next speed,
            relative.
        rounds: solves; after the first, every stride's mesh is moved onto its accurate stance at
            the parameters found and the NLP is solved again from there.
        shape: (intervals, degree) of every stance mesh.
        start: where the fit starts (default ``nominal``): the same model, the free parameters
            at their first guesses and the others as in ``nominal`` (a gain whose nominal value
            is zero, with which the other free parameters have no effect, needs a start off zero).
        options: IPOPT options on top of :data:`IPOPT` (e.g. :data:`LIMITED_MEMORY`).

    Returns:
        the :class:`Identified` template, with the accurate stride's errors.
    """
    model = nominal.model
    free = check_free(nominal, free)
    if len(strides) < len(free):
        raise ValueError(f"strides: {len(strides)} strides cannot fit {len(free)} parameters")
    p0 = nominal.vector()
    idx = [model.param_names.index(n) for n in free]
    if start is None:
        start = nominal
    if start.model.name != model.name:
        raise ValueError(f"start: parameters of model {start.model.name}, not {model.name}")
    p_start = start.vector()
    if any(p_start[i] != p0[i] for i in range(p0.size) if i not in idx):
        raise ValueError("start: only the free parameters may differ from the nominal ones")
    scale = np.array([abs(p0[i]) if p0[i] != 0 else
                      unit_scale(model.params[i].unit, nominal) for i in idx])
    lb = np.array([(1e-9 if model.params[i].bound == "positive" else 0.0)
                   if model.params[i].bound in ("positive", "nonnegative") else -np.inf for i in idx])
    theta = p_start[idx] / scale
    current, status, iterations, excluded, history = start, "not solved", 0, 0, []
    keep = np.ones(len(strides), dtype=bool)
    for rnd in range(max(1, rounds)):
        guesses = []
        for i in np.flatnonzero(keep):
            acc = col._accurate(model, current, strides.v[i], strides.alpha[i], strides.beta[i], dense=True)
            if not acc.result.ok:   # the template cannot take this stride (at the start, or at a round's fit)
                keep[i] = False
                excluded += 1
                continue
            mesh = col.mesh_from_stance(acc, *shape)
            guesses.append((col._guess(acc, mesh), mesh))
        used = strides.take(keep)
        if len(used) < len(free):
            raise ValueError(f"strides: only {len(used)} strides can be taken by the template")
        theta, st, it = _solve(model, p0, idx, scale, lb, theta, used, guesses, shape, sigma_alpha, sigma_v,
                               {**IPOPT, **(options or {})})
        status, iterations = st, iterations + it
        pv = p0.copy()
        pv[idx] = theta * scale
        current = Params(model, tuple(pv))
        history.append({"round": rnd, "status": st, "iterations": it, **dict(zip(free, theta * scale))})
    used = strides.take(keep)
    return Identified(current, nominal, free, errors(current, used),
                      None if held_out is None else errors(current, held_out), status, iterations, excluded,
                      tuple(history), errors(nominal, used))


def _touchdown_rule(model, W, p, n: int):
    """Inequalities (≥ 0) that every stride's touchdown may start its stance: each component of the
    lift-off guard non-positive there (a torque whose reaction would lift the foot at touchdown
    fails the stride, which the collocation of the stance alone does not see). The accurate
    stride (:func:`rslip.rules.touchdown_status`) also refuses a component at zero that rises;
    that case is not constrained here (it is an equality's edge, rare on measured strides), and
    every fitted stride is re-simulated by the accurate stride, whose failures are counted."""
    fn = model.fn.liftoff_guards if "liftoff_guards" in model.fn else model.fn.liftoff_guard
    X0 = W[:model.nx, :]
    g = ca.densify(fn.map(n)(X0, ca.repmat(p, 1, n))[0])
    return ca.vec(TENSION_EPS - g)   # round-off is not tension (a component at rest is exactly zero)


def _solve(model, p0, idx, scale, lb, theta0, strides: Strides, guesses, shape, sigma_alpha, sigma_v, options):
    """One IPOPT solve of the fit: (θ, status, iterations)."""
    prob = col._problem(model, *shape)
    n, k = len(strides), len(idx)
    th = ca.SX.sym("theta", k)
    pe = [ca.SX(float(x)) for x in p0]
    for j, i in enumerate(idx):
        pe[i] = th[j] * scale[j]
    p = ca.vertcat(*pe)
    W = ca.SX.sym("W", prob.nw, n)
    U = np.vstack([strides.v, strides.alpha, strides.beta])
    Hf = np.column_stack([np.asarray(m.fractions) for _, m in guesses])
    P = ca.repmat(p, 1, n)
    G = prob.G.map(n)(W, U, P, Hf)
    Hq = ca.vertcat(ca.vec(prob.H.map(n)(W, U, P, Hf)), _touchdown_rule(model, W, p, n))
    out = prob.out.map(n)(W, U, P, Hf)
    a_next = out[0, :]
    v_next = ca.sqrt(out[1, :] ** 2 + out[2, :] ** 2)
    ra = (a_next - strides.alpha_next.reshape(1, -1)) / sigma_alpha
    rv = (v_next - strides.v_next.reshape(1, -1)) / (sigma_v * strides.v_next.reshape(1, -1))
    f = ca.sumsqr(ra) + ca.sumsqr(rv)
    x = ca.vertcat(th, ca.vec(W))
    g = ca.vertcat(ca.vec(G), ca.vec(Hq))
    solver = ca.nlpsol("identify", "ipopt", {"x": x, "f": f, "g": g}, options)
    n_eq, n_in = G.numel(), Hq.numel()
    x0 = np.concatenate([theta0, np.column_stack([w for w, _ in guesses]).ravel(order="F")])
    lbx = np.full(x0.size, -np.inf)
    lbx[:k] = lb / scale
    with col._IPOPT_LOCK:
        sol = solver(x0=x0, lbx=lbx, ubx=np.inf, lbg=np.concatenate([np.zeros(n_eq), np.zeros(n_in)]),
                     ubg=np.concatenate([np.zeros(n_eq), np.full(n_in, np.inf)]))
    st = solver.stats()
    # IPOPT may end a hair outside a bound (its bound relaxation): clip onto the bounds
    theta = np.maximum(np.asarray(sol["x"]).ravel()[:k], lb / scale)
    return theta, st["return_status"], int(st["iter_count"])
