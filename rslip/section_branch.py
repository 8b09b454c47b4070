"""Continuation of a legged model's gait in one parameter: pseudo-arclength on the section map.

A gait of a legged model is a fixed point s* = P(s*; λ) of its section map at fixed energy
(:mod:`rslip.sections`). :func:`continuation` follows the branch (s*(λ), λ) as one setting λ
changes — every angle of attack (``beta``, radians), the system energy (``energy``), or a
parameter or settable group — by pseudo-arclength continuation in the scaled variables
u = s / scale (the coordinates' length or speed scales) and μ = (λ − λ0) / (λ_to − λ0):

* the tangent t is the null vector of [DP − I, ∂P/∂μ] (central differences of the accurate
  map), oriented along the last one (at the start, towards λ_to);
* a predictor steps h along t; a chord-Newton corrector (that Jacobian) solves
  P(s; λ) − s = 0 with t · (y − y_pred) = 0, so the branch is followed round a fold (a turning
  point, where λ's direction reverses);
* a failed corrector halves h; one below :data:`MIN_STEP` of the step ends the branch (the end
  of the feasible region, or a fall of the map); an easy one grows h up to one step.

Each point carries every eigenvalue of DP(s*) (the gait's multipliers; the energy is fixed).
With ``speed`` the branch stays at that forward speed on the section (each gait's energy
follows: :mod:`rslip.sections`, "The setting").
A **fold** lies where the tangent's μ component changes sign; a **stability change** where the
largest multiplier's modulus crosses 1, with how it crosses: a real multiplier through +1, one
through −1 (period doubling), or a complex pair (Neimark–Sacker). Both are located by linear
interpolation between the two points that bracket them (to the step's accuracy). When the
branch passes λ_to, its last point is the gait at λ_to exactly (Newton on the map there).

Units are the parameters' (dimensionless, or SI); angles in radians.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from rslip.crossings import illinois
from rslip.legged import LeggedModel
from rslip.params import Params
from rslip.results import jsonable
from rslip.sections import (
    FD_STEP,
    NoConvergence,
    SectionGait,
    _scales,
    fixed_point,
    jacobian,
    landing_angle_params,
    section_map,
)

#: the smallest step (of one reported step's length) before the branch is given up
MIN_STEP = 1e-3
#: the corrector stops when |P(s) − s| relative to the scales is below this
TOL = 1e-11
#: the most chord-Newton iterations of one corrector
MAX_CORRECTOR = 12
#: a stability change between two branch points is located to this |largest multiplier| − 1
MULTIPLIER_TOL = 1e-8
#: regula falsi steps that locate a stability change
MAX_LOCATE = 12


@dataclass(frozen=True)
class BranchPoint:
    """One gait on a branch: the parameter's ``value`` and the :class:`rslip.sections.SectionGait`."""

    value: float
    gait: SectionGait = field(repr=False)
    tangent_mu: float = math.nan

    @property
    def stable(self) -> bool:
        return self.gait.stable


@dataclass(frozen=True)
class Crossing1:
    """A fold or a stability change between two branch points: the parameter's ``value`` and
    the section state ``state`` there (a fold's linear between the points; a stability change's
    the located gait's, see :attr:`SectionBranch.stability_changes`), and for a stability change
    its ``kind`` (``+1``, ``-1`` or ``complex``)."""

    value: float
    state: np.ndarray
    kind: str = ""


@dataclass(frozen=True)
class SectionBranch:
    """The outcome of :func:`continuation`.

    Attributes:
        parameter: the continued setting (``beta``, ``energy`` or a parameter name).
        points: the branch's gaits in order.
        folds: where the parameter's direction reverses.
        stability_changes: where the largest multiplier's modulus crosses 1: located on the
            branch between the two points around it (to :data:`MULTIPLIER_TOL`), or linear
            between them where a fold lies between them or the location fails.
        end: why it stopped: ``reached`` (at ``to``), ``feasible region ends`` (the step fell
            below its least length) or ``max steps``.
        steps: the continuation steps taken.
    """

    parameter: str
    points: tuple[BranchPoint, ...]
    folds: tuple[Crossing1, ...]
    stability_changes: tuple[Crossing1, ...]
    end: str
    steps: int

    def to_dict(self, convert=float) -> dict:
        """JSON-ready; ``convert`` maps the parameter's library value to the reported one
        (``math.degrees`` for beta)."""
        def cross(c: Crossing1) -> dict:
            return {"value": convert(c.value), "state": c.state.tolist(), **({"kind": c.kind} if c.kind else {})}
        return jsonable({"parameter": self.parameter, "end": self.end, "steps": self.steps,
                         "branch": [{"value": convert(p.value), **p.gait.to_dict()} for p in self.points],
                         "folds": [cross(c) for c in self.folds],
                         "stability_changes": [cross(c) for c in self.stability_changes]})


def _setting(model: LeggedModel, params: Params, parameter: str, value: float, energy: float | None):
    """(params, energy) with the continued setting at ``value`` (energy None: at a given speed,
    or a free section)."""
    if parameter == "energy":
        return params, float(value)
    if parameter == "beta":
        return landing_angle_params(model, params, float(value)), energy
    return params.replace(**{parameter: float(value)}), energy


def start_value(model: LeggedModel, params: Params, parameter: str, energy: float | None) -> float:
    """The continued setting's value in ``params``/``energy`` (library units)."""
    if parameter == "energy":
        if energy is None:
            raise ValueError("parameter energy: the setting is not the energy (a given speed, or a free section)")
        return float(energy)
    if parameter == "beta":
        if not model.landing_angles:
            raise ValueError(f"model {model.name} declares no angle of attack")
        return float(getattr(params, model.landing_angles[0]))
    if parameter in model.landing_angles:
        raise ValueError(f"parameter {parameter}: an angle of attack is continued as beta")
    if parameter not in model.param_names and parameter not in model.settable:
        names = [n for n in (*model.param_names, *model.settable) if n not in model.landing_angles]
        raise ValueError(f"parameter {parameter!r}: model {model.name} has none; choose beta, energy or one of "
                         f"{', '.join(names)}")
    return float(getattr(params, parameter))


def _kind(eig: np.ndarray) -> str:
    lead = eig[0]
    if abs(lead.imag) > 1e-9:
        return "complex"
    return "+1" if lead.real > 0 else "-1"


def _correct(F, A, t, yp, n):
    """Chord-Newton on (F(y), t · (y − yp)) = 0 from yp with the matrix A: (converged, y)."""
    yc = yp.copy()
    for _ in range(MAX_CORRECTOR):
        Fc = F(yc[:n], yc[n])
        if Fc is None or not np.all(np.isfinite(yc)):
            return False, yc
        if np.max(np.abs(Fc)) < TOL:
            return True, yc
        try:
            yc = yc - np.linalg.solve(A, np.append(Fc, t @ (yc - yp)))
        except np.linalg.LinAlgError:
            return False, yc
    return False, yc


def continuation(model: LeggedModel, params: Params, section: str, energy: float | None, s0, *, parameter: str,
                 to: float, steps: int = 20, max_steps: int | None = None, stride: bool = False,
                 speed: float | None = None) -> SectionBranch:
    """Follow the gait near s0 (at ``params``/``energy``, or at ``speed``) as ``parameter`` goes to ``to``.

    Args:
        model, params, section, energy, speed, stride: as :func:`rslip.sections.section_map`
            (with ``speed`` the branch is at that forward speed: each gait's energy follows).
        s0: a first guess of the start gait's section coordinates, shape (n,).
        parameter: ``beta`` (every angle of attack, radians), ``energy``, or a parameter or
            settable group (its declared units).
        to: the parameter's final value.
        steps: the longest step is 1/steps of the way from the start's value to ``to`` (in μ).
        max_steps: the cap on continuation steps (default 8 steps + 40).

    Raises:
        ValueError: a bad parameter or value; :class:`rslip.sections.NoConvergence` when there
        is no gait near s0.
    """
    lam0 = start_value(model, params, parameter, energy)
    span = float(to) - lam0
    if not math.isfinite(span) or span == 0:
        raise ValueError(f"to: the start's {parameter} is already {to!r}")
    _setting(model, params, parameter, float(to), energy)  # a bad final value names the parameter
    scale = _scales(model, params, model.instances(section)[0].coordinates)
    n = scale.size
    max_steps = 8 * int(steps) + 40 if max_steps is None else int(max_steps)
    h_max = 1.0 / int(steps)

    def lam(mu):
        return lam0 + mu * span

    def F(u, mu):
        """(P(s) − s)/scale at (u, μ), or None where the map fails."""
        try:
            p, e = _setting(model, params, parameter, lam(mu), energy)
            st = section_map(model, p, section, u * scale, e, speed=speed, stride=stride)
        except ValueError:
            return None
        if not st.ok or st.s_next is None:
            return None
        return (st.s_next - u * scale) / scale

    def full_jacobian(u, mu):
        """[DP − I, ∂F/∂μ] in the scaled variables, shape (n, n + 1); ValueError where a map fails."""
        p, e = _setting(model, params, parameter, lam(mu), energy)
        J = np.empty((n, n + 1))
        J[:, :n] = jacobian(model, p, section, u * scale, e, speed=speed, stride=stride) * scale[None, :] \
            / scale[:, None] \
            - np.eye(n)
        d = FD_STEP
        fp, fm = F(u, mu + d), F(u, mu - d)
        if fp is None or fm is None:
            raise ValueError("the section map fails next to the branch point")
        J[:, n] = (fp - fm) / (2 * d)
        return J

    def gait_at(mu, s_guess) -> SectionGait:
        p, e = _setting(model, params, parameter, lam(mu), energy)
        return fixed_point(model, p, section, s_guess, e, speed=speed, stride=stride)

    g = gait_at(0.0, s0)
    u, mu = g.state / scale, 0.0
    J = full_jacobian(u, mu)
    t = np.linalg.svd(J)[2][-1]
    t = t if t[n] > 0 else -t
    points = [BranchPoint(lam0, g, float(t[n]))]
    h = h_max
    end = "max steps"
    taken = 0
    while taken < max_steps:
        y = np.append(u, mu)
        yp = y + h * t
        ok, yc = _correct(F, np.vstack([J, t]), t, yp, n)
        if not ok:  # once more with the Jacobian at the predictor (Newton's, not the chord's)
            try:
                ok, yc = _correct(F, np.vstack([full_jacobian(yp[:n], float(yp[n])), t]), t, yp, n)
            except ValueError:
                ok = False
        if not ok:
            h /= 2
            if h < MIN_STEP * h_max:
                end = "feasible region ends"
                break
            continue
        taken += 1
        u_new, mu_new = yc[:n], float(yc[n])
        if mu_new >= 1.0 - MIN_STEP * h_max and mu < 1.0:  # at or past `to`: the gait there exactly
            w = (1.0 - mu) / (mu_new - mu)
            try:
                last = gait_at(1.0, (u + w * (u_new - u)) * scale)
            except NoConvergence:
                last = None
            if last is not None:
                points.append(BranchPoint(float(to), last, math.nan))
                end = "reached"
                break
        try:
            J_new = full_jacobian(u_new, mu_new)
            p, e = _setting(model, params, parameter, lam(mu_new), energy)
            g_new = fixed_point(model, p, section, u_new * scale, e, speed=speed, stride=stride)
        except (ValueError, NoConvergence):
            h /= 2
            if h < MIN_STEP * h_max:
                end = "feasible region ends"
                break
            continue
        t_new = np.linalg.svd(J_new)[2][-1]
        t_new = t_new if t_new @ t > 0 else -t_new
        points.append(BranchPoint(lam(mu_new), g_new, float(t_new[n])))
        u, mu, J, t = g_new.state / scale, mu_new, J_new, t_new
        h = min(h_max, 1.5 * h)
        if mu < -1.0:  # turned back past the start as far again: followed far enough
            end = "turned back"
            break
    def locate(a: BranchPoint, b: BranchPoint, f_lo: float, f_hi: float) -> Crossing1 | None:
        """Where the largest multiplier's modulus is 1 between a and b (no fold between them):
        regula falsi in μ (:func:`rslip.crossings.illinois`), each iterate the gait at its μ from
        the state interpolated between theirs, to :data:`MULTIPLIER_TOL`; None where an iterate
        does not solve or leaves the two gaits' span (another branch)."""
        mu_a, mu_b = (a.value - lam0) / span, (b.value - lam0) / span
        sa, sb = a.gait.state, b.gait.state
        slack = 1e-6 * scale + 0.1 * np.abs(sb - sa)

        def at(m: float):
            w = (m - mu_a) / (mu_b - mu_a)
            try:
                g = gait_at(m, sa + w * (sb - sa))
            except (ValueError, NoConvergence):
                return None, None
            if np.any(g.state < np.minimum(sa, sb) - slack) or np.any(g.state > np.maximum(sa, sb) + slack):
                return None, None
            return float(np.max(g.multipliers)) - 1, Crossing1(lam(m), g.state, _kind(g.eigenvalues))

        return illinois(at, mu_a, mu_b, f_lo, f_hi, tol=MULTIPLIER_TOL, steps=MAX_LOCATE)[1]

    folds, changes = [], []
    for a, b in zip(points, points[1:]):
        ta, tb = a.tangent_mu, b.tangent_mu
        fold = math.isfinite(ta) and math.isfinite(tb) and ta * tb < 0
        if fold:
            w = ta / (ta - tb)
            folds.append(Crossing1(a.value + w * (b.value - a.value), a.gait.state + w * (b.gait.state - a.gait.state)))
        ma, mb = float(np.max(a.gait.multipliers)), float(np.max(b.gait.multipliers))
        if (ma - 1) * (mb - 1) < 0:
            w = (ma - 1) / (ma - mb)
            linear = Crossing1(a.value + w * (b.value - a.value), a.gait.state + w * (b.gait.state - a.gait.state),
                               _kind(a.gait.eigenvalues if ma > mb else b.gait.eigenvalues))
            changes.append((None if fold else locate(a, b, ma - 1, mb - 1)) or linear)
    return SectionBranch(parameter, tuple(points), tuple(folds), tuple(changes), end, taken)
