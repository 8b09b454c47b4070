"""A legged model's gait as one multi-phase collocation NLP over its phase sequence, solved by IPOPT.

The gait's phase sequence (contact modes and the events between them: e.g. the bipedal SLIP's
walking step ``left`` →touchdown_right→ ``left_right`` →liftoff_left→ ``right`` →section_vlo_right)
comes from the accurate stride (:mod:`rslip.phases`); collocation then solves, at fixed system
energy E and fixed parameters:

* unknowns: the section coordinates s of the start, and for each phase its duration T_k and
  its hybrid state on a Legendre collocation grid (``intervals`` equal intervals of degree
  ``degree``);
* the start on the section: x_0(0) = ``section_<start>_state(s, E, p)``;
* collocation of each phase's generated ``ode_<mode>``, and continuity between its intervals;
* each phase ends at its event: the event's guard is zero at its end (``touchdown_<leg>``,
  ``liftoff_<leg>``, ``section_<end>``), and the next phase starts from the end state reset by
  the event (a touchdown places the foot where ``touchdown_<leg>`` puts it);
* periodicity: ``section_<end>_coords`` of the last state equals s.

The system is square (f = 0; the durations are kept positive). Energy fixes one rate on the
section, so the periodicity of the section coordinates closes the orbit (matching the fixed
rate too would over-determine it). A non-conservative model's section is free (its forward
rate is a coordinate, the energy E unused): the periodicity then matches every rate, and the
work W rides along in the state (no equation uses it). The section map's Jacobian DP = ∂s'/∂s comes from the
implicit-function theorem on the discretised step (the event equations pin the durations, so
the saltation at each event is included), and its eigenvalues are the gait's multipliers.
Every solution is re-simulated with the accurate section map (``resimulation_residual``).

Units are the parameters' (dimensionless, or SI); times in the parameters' time unit.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import casadi as ca
import numpy as np
import scipy.sparse.linalg as spla

from rslip import sections
from rslip.collocation import _IPOPT_LOCK, IPOPT, _collocation_matrices
from rslip.compiled import built_once
from rslip.legged import LeggedModel, Mode
from rslip.params import Params
from rslip.phases import HybridRun
from rslip.results import jsonable

#: the default mesh of each phase: equal intervals and the Legendre degree
INTERVALS, DEGREE = 8, 6


@dataclass(frozen=True)
class Plan:
    """The phase sequence to collocate: each phase's contact mode and the event that ends it
    (``touchdown_<leg>``, ``liftoff_<leg>`` or ``section_<instance>``, the last)."""

    section: str
    start: str
    modes: tuple[Mode, ...]
    events: tuple[str, ...]

    @staticmethod
    def of(run: HybridRun, model: LeggedModel, section: str) -> Plan:
        """The plan of an accurate run that reached a section."""
        if not run.ok:
            raise ValueError(f"the run did not reach the section ({run.status}): no phase sequence to collocate")
        modes = tuple(model.mode(tuple(model.legs.index(next(lg for lg in model.legs if lg.name == n))
                                       for n in ph.legs)) for ph in run.phases)
        return Plan(section, model.instances(section)[0].name, modes, tuple(ph.ended_by for ph in run.phases))


@dataclass(frozen=True)
class _Problem:
    nw: int
    G: ca.Function  # (w, s, p, E) -> the discretised step's equations (square in w)
    out: ca.Function  # (w, p) -> the end's section coordinates
    jac: ca.Function  # (w, s, p, E) -> dG/dw, dG/ds, d out/dw
    index: dict  # phase k -> (first state offset, number of points, duration offset)


@built_once
def _problem(model: LeggedModel, plan: Plan, N: int, d: int) -> _Problem:
    nx, npar = model.nx, len(model.param_names)
    tau, C, D = _collocation_matrices(d)
    npts = N * (d + 1) + 1
    K = len(plan.modes)
    nw = K * (npts * nx + 1)
    w = ca.SX.sym("w", nw)
    start = next(s for s in model.sections if s.name == plan.start)
    s = ca.SX.sym("s", len(start.coordinates))
    p, E = ca.SX.sym("p", npar), ca.SX.sym("E")
    fn = model.fn
    res = []
    index = {}
    nxt = fn[f"section_{plan.start}_state"](s, E, p)
    end = None
    for k, (mode, event) in enumerate(zip(plan.modes, plan.events)):
        off = k * (npts * nx + 1)
        X = [w[off + i * nx: off + (i + 1) * nx] for i in range(npts)]
        T = w[off + npts * nx]
        index[k] = (off, npts, off + npts * nx)
        res.append(X[0] - nxt)
        ode = fn[f"ode_{mode.name}"]
        h = T / N
        for i in range(N):
            Xi = X[i * (d + 1):(i + 1) * (d + 1) + 1]
            for r in range(1, d + 1):
                res.append(h * ode(Xi[r], p) - sum(C[j, r] * Xi[j] for j in range(d + 1)))
            res.append(Xi[d + 1] - sum(D[j] * Xi[j] for j in range(d + 1)))
        end = X[-1]
        kind, _, name = event.partition("_")
        if kind == "touchdown":
            g, _, foot = fn[f"touchdown_{name}"](end, p)
            res.append(g)
            i_foot = model.feet.start + [leg.name for leg in model.legs].index(name)
            e = np.zeros(nx)
            e[i_foot] = 1.0
            nxt = end + ca.DM(e) * (foot - end[i_foot])
            clock = model.clock([leg.name for leg in model.legs].index(name))
            if clock is not None:  # a clock-driven leg's time since touchdown restarts
                e = np.zeros(nx)
                e[clock] = 1.0
                nxt = nxt - ca.DM(e) * end[clock]
        elif kind == "liftoff":
            res.append(fn[f"liftoff_{name}"](end, p)[0])
            nxt = end
        elif kind == "section":  # the last, or a crossing on the way (an apex of each flight)
            res.append(fn[event](end, p)[0])
            nxt = end
        else:
            raise ValueError(f"a phase that ends by {event!r} cannot be collocated")
    if end is None or not plan.events[-1].startswith("section_"):
        raise ValueError("the plan must end on a section")
    outv = fn[f"{plan.events[-1]}_coords"](end, p)
    Gv = ca.vertcat(*res)
    args = [w, s, p, E]
    return _Problem(nw, ca.Function("G", args, [Gv]), ca.Function("out", [w, p], [outv]),
                    ca.Function("step_jacobians", args, [ca.jacobian(Gv, w), ca.jacobian(Gv, s), ca.jacobian(outv, w)]),
                    {**index, "tau": tau, "npts": npts, "nx": nx})


@built_once
def _solver(model: LeggedModel, plan: Plan, N: int, d: int):
    prob = _problem(model, plan, N, d)
    ns = prob.out.size1_out(0)
    npar = len(model.param_names)
    w, s = ca.SX.sym("w", prob.nw), ca.SX.sym("s", ns)
    P = ca.SX.sym("P", npar + 1)
    p, E = P[:npar], P[npar]
    g = ca.vertcat(prob.G(w, s, p, E), prob.out(w, p) - s)
    nlp = {"x": ca.vertcat(w, s), "p": P, "f": 0, "g": g}
    opts = {**IPOPT, "ipopt.max_iter": 100, "expand": True}
    return ca.nlpsol(f"multiphase_{model.name}_{len(plan.modes)}_{N}x{d}", "ipopt", nlp, opts), g.size1()


def _guess(prob: _Problem, run: HybridRun, N: int, d: int) -> np.ndarray:
    """The accurate run's dense solution sampled at each phase's collocation grid."""
    tau, npts, nx = prob.index["tau"], prob.index["npts"], prob.index["nx"]
    w0 = np.zeros(prob.nw)
    for k, (ph, sol) in enumerate(zip(run.phases, run.solutions)):
        off, _, it = prob.index[k]
        grid = np.concatenate([(i + np.append(tau, 1.0)[:-1]) / N for i in range(N)] + [[1.0]])
        ts = ph.t_start + grid * ph.duration
        w0[off:off + npts * nx] = np.asarray(sol(ts)).T.ravel()
        w0[it] = ph.duration
    return w0


@dataclass(frozen=True)
class CollocatedGait:
    """A gait of a legged model from the multi-phase NLP.

    Attributes:
        success: IPOPT converged.
        status: IPOPT's return status.
        state: the section coordinates s*, shape (n,).
        coordinates: their names.
        energy: the system energy E (at the start, for a free section).
        eigenvalues: every eigenvalue of the discretised section map DP(s*), largest modulus first.
        durations: each phase's duration, in the plan's order (a phase split by a section
            crossing on the way counts twice).
        phases: the phase sequence (:attr:`rslip.phases.HybridRun.sequence` of the plan).
        period, step_length, double_support: the step's time, the body's travel, the time with
            two legs in stance.
        resimulation_residual: |P(s*) − s*| of the accurate section map, relative to the scales.
        mesh: (intervals, degree) of each phase.
        iterations, seconds: IPOPT's.
    """

    success: bool
    status: str
    state: np.ndarray
    coordinates: tuple[str, ...]
    energy: float
    eigenvalues: np.ndarray
    durations: tuple[float, ...]
    phases: tuple[str, ...]
    period: float
    step_length: float
    double_support: float
    resimulation_residual: float
    mesh: tuple[int, int]
    iterations: int
    seconds: float = field(compare=False, default=math.nan)

    @property
    def stable(self) -> bool:
        return bool(np.all(np.abs(self.eigenvalues) < 1.0))

    def to_dict(self) -> dict:
        return jsonable({"success": self.success, "status": self.status,
                         "state": dict(zip(self.coordinates, self.state.tolist())), "energy": self.energy,
                         "eigenvalues": [[float(e.real), float(e.imag)] for e in self.eigenvalues],
                         "stable": self.stable, "durations": list(self.durations), "phases": list(self.phases),
                         "period": self.period, "step_length": self.step_length,
                         "double_support_time": self.double_support,
                         "resimulation_residual": self.resimulation_residual,
                         "mesh": {"intervals": self.mesh[0], "degree": self.mesh[1]}, "iterations": self.iterations})


def solve(model: LeggedModel, params: Params, section: str, s0, energy: float | None, *, intervals: int = INTERVALS,
          degree: int = DEGREE, stride: bool = False, crossings: int | None = None) -> CollocatedGait:
    """The gait near the section state s0 at energy E by multi-phase collocation.

    The phase sequence and the initial guess are the accurate section map's from s0
    (:func:`rslip.sections.section_map`); ``intervals`` × ``degree`` is each phase's mesh.
    ``stride``: collocate the full stride (back at the same leg's section), else a step;
    ``crossings``: the map returns at this crossing of the section, default its declared one
    (the earlier ones split a phase, their guard zero there). ``energy`` is None for a free
    section (a non-conservative model): its section state, the forward rate included, is free,
    and the gait's energy is that of its start.
    """
    first = sections.section_map(model, params, section, s0, energy, stride=stride, crossings=crossings,
                                 dense=True)
    plan = Plan.of(first.run, model, section)
    prob = _problem(model, plan, int(intervals), int(degree))
    solver, ng = _solver(model, plan, int(intervals), int(degree))
    s0 = np.asarray(s0, dtype=float).ravel()
    x0 = np.concatenate([_guess(prob, first.run, intervals, degree), s0])
    lbx, ubx = np.full(x0.size, -np.inf), np.full(x0.size, np.inf)
    for k in range(len(plan.modes)):
        lbx[prob.index[k][2]] = 0.0  # durations stay positive
    pv = params.vector()
    e_nlp = 0.0 if energy is None else float(energy)  # a free section's state does not use it
    with _IPOPT_LOCK:
        t0 = time.perf_counter()
        sol = solver(x0=x0, p=np.append(pv, e_nlp), lbg=np.zeros(ng), ubg=np.zeros(ng), lbx=lbx, ubx=ubx)
        seconds = time.perf_counter() - t0
        stats = solver.stats()
    xs = np.asarray(sol["x"]).ravel()
    w, s = xs[:prob.nw], xs[prob.nw:]
    Gw, Gs, Ow = prob.jac(w, s, pv, e_nlp)
    dw_ds = -np.asarray(spla.splu(Gw.sparse().tocsc()).solve(np.asarray(Gs)))
    J = np.asarray(Ow @ dw_ds)
    eig = np.linalg.eigvals(J)
    eig = eig[np.argsort(-np.abs(eig), kind="stable")]
    durations = tuple(float(w[prob.index[k][2]]) for k in range(len(plan.modes)))
    off_last, npts, _ = prob.index[len(plan.modes) - 1]
    nx = model.nx
    x_end = w[off_last + (npts - 1) * nx: off_last + npts * nx]
    x_start = w[:nx]
    start = model.instances(section)[0]
    scale = sections._scales(model, params, start.coordinates)
    try:
        re = sections.section_map(model, params, section, s, energy, stride=stride, crossings=crossings)
        resim = float(np.max(np.abs(re.s_next - s) / scale)) if re.ok and re.s_next is not None else math.inf
    except ValueError:
        resim = math.inf
    e_gait = sections.state_energy(model, params, start, x_start) if energy is None else float(energy)
    return CollocatedGait(bool(stats["success"]), str(stats["return_status"]), s, start.coordinates, e_gait,
                          eig, durations, first.run.sequence, float(sum(durations)),
                          float(x_end[0] - x_start[0]),
                          float(sum(T for T, m in zip(durations, plan.modes) if len(m.legs) == 2)), resim,
                          (int(intervals), int(degree)), int(stats["iter_count"]), seconds)
