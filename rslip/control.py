r"""Stride-to-stride landing-angle control of a template gait (any generated model).

The controlled quantity is the touchdown angle α of a target periodic gait (α*, β*) at its
touchdown height h* = ``touchdown_height(β*)``. Between two stances the mass flies ballistically;
the robot reads its flight (IMU and leg encoders give the lift-off state relative to the ground
it left) as the *observed touchdown state* (ṽ, α): the speed and angle below the horizontal with
which the mass crosses the height h* above that ground, descending. On the target gait and flat
ground that is the touchdown state itself. A policy maps it to the landing angle β of the next
touchdown; the leg then meets the ground when the mass is at ``touchdown_height(β)`` above the
ground actually there (rough terrain: an unknown offset), which fixes the actual touchdown
speed and angle. So a different β changes the touchdown height, angle and speed together. For
a conservative model energy is conserved throughout: with the observed state at h* the stride
map is the paper's return map f(α; β*) when β = β*, and the observed speed at h* is v*.

A non-conservative model (damping, torques: ``Model.conservative`` False) changes the energy in
stance, so the observed speed changes from stride to stride: the plant carries it (each stride
lands with the speed the last one's flight gives), the target gait is a fixed point of the
section map (v, α) → (v', α') whose speed is found (:func:`target_gait`), its stability every
eigenvalue of that map (:attr:`Target.eigenvalues`). The policies still set one landing angle,
from the map at the current observed (v, α): the deadbeat holds the next observed α at α*; the
speed then follows the closed loop's own dynamics.

Policies (:class:`Policy`):

* ``open``: β = β* always (the exported open-loop gait).
* ``deadbeat``: β such that the next observed α equals the target α* on flat ground; a β table
  of the batched engine (:mod:`rslip.engine`) brackets the roots (the bracket nearest the last
  β is taken), Illinois regula falsi on the engine refines it, and with ``accurate`` Newton on
  the accurate stride finishes it with the exact dα'/dβ (variational equations of the stance
  integrated with it, :func:`section_step`). When no β reaches α*, the β whose next α is
  nearest α* is taken and the reachable interval is reported (:class:`Choice`).
* ``linear``: β = β* + K (α − α*) with the one-stride deadbeat gain K = −(∂f/∂α)/(∂f/∂β) from
  the exact derivatives at the fixed point (:attr:`Target.deadbeat_gain`), or a user gain; for a
  non-conservative model plus K_v (v − v*), K_v = −(∂f/∂v)/(∂f/∂β) (:attr:`Target.speed_gain`),
  v the observed speed.

Disturbances (:func:`run`): per-touchdown ground heights (rough terrain: independent uniform in
±h, in the parameters' length unit, metres for a robot) and horizontal speed kicks in flight.

Units: the parameters' (dimensionless m = g = l0 = 1, or SI); angles in rad; heights above the
ground of the current stance.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np
from scipy.optimize import brentq

from rslip import flight as fl
from rslip.accurate import integrate_stance, stride
from rslip.compiled import built_once, mapped, native
from rslip.engine import BatchEngine
from rslip.model import Model
from rslip.params import Params
from rslip.results import jsonable
from rslip.rules import MAX_STANCE_TIME, touchdown_status
from rslip.shooting import fixed_points_given_alpha
from rslip.status import Status

#: landing angles of the deadbeat table, rad (0 and 90° are degenerate touchdowns)
BETA_TABLE = np.radians(np.arange(1.0, 90.0, 1.0))
#: the deadbeat's tolerance on the next observed α, rad
DEADBEAT_TOL = 1e-12
#: a windowed deadbeat (:attr:`Policy.window`) evaluates its β table within this of its guess first, rad
DEADBEAT_WINDOW = math.radians(6.0)
#: a deadbeat whose predicted next α is this close to the target (rad) reached it
REACHED_TOL = 1e-9
#: caps of the simulation helpers
MAX_STRIDES, MAX_TRIALS = 10_000, 10_000


# --- the CasADi pieces of the exact derivative ------------------------------------------------

@dataclass(frozen=True)
class _Pieces:
    aug: object      # (xa, p) -> xa': stance ODE with its variational equations, xa = (x, vec S), S (nx, 3)
    td: object       # (v, alpha, beta, p) -> x_td, dx_td/d(v, alpha, beta)
    guard: object    # (x, p) -> g, dg/dx (1, nx)
    ode: object      # (x, p) -> f
    post: object     # (x_lo, H, p) -> (alpha', v', z, xd, zd), d(alpha', v')/dx_lo (2, nx)
    pre: object      # (v, alpha, H, beta, p) -> (v_td, alpha_td, h_td), d(v_td, alpha_td)/d(v, alpha, beta) (2, 3)


@built_once
def _pieces(model: Model) -> _Pieces:
    m = model
    nx, npar = m.nx, len(m.param_names)
    x, p = ca.SX.sym("x", nx), ca.SX.sym("p", npar)
    S = ca.SX.sym("S", nx, 3)
    f = m.fn.stance_ode(x, p)
    aug = ca.Function(f"{m.name}_variational", [ca.vertcat(x, ca.vec(S)), p],
                      [ca.vertcat(f, ca.vec(ca.jacobian(f, x) @ S))])
    u = ca.SX.sym("u", 3)
    xtd = m.fn.touchdown(u[0], u[1], u[2], p)
    td = ca.Function(f"{m.name}_td_jac", [u, p], [xtd, ca.jacobian(xtd, u)])
    gx = m.fn.liftoff_guard(x, p)[0]
    guard = ca.Function(f"{m.name}_guard_grad", [x, p], [gx, ca.jacobian(gx, x)])
    H = ca.SX.sym("H")
    pos, vel = m.fn.com(x, p)
    grav = m.fn.scales(p)[1]   # (mass, gravity, length scale) of p
    zd_h = -ca.sqrt(ca.fmax(vel[1] ** 2 + 2 * grav * (pos[1] - H), 0))
    out = ca.vertcat(ca.atan2(-zd_h, vel[0]), ca.sqrt(vel[0] ** 2 + zd_h ** 2))
    post = ca.Function(f"{m.name}_post", [x, H, p], [ca.vertcat(out, pos[1], vel[0], vel[1]), ca.jacobian(out, x)])
    s = ca.SX.sym("s", 3)   # section state (v, alpha) and beta
    h_td = m.fn.touchdown_height(s[2], p)
    xd, zd = s[0] * ca.cos(s[1]), -s[0] * ca.sin(s[1])
    zd_td = -ca.sqrt(ca.fmax(zd ** 2 + 2 * grav * (H - h_td), 0))
    o = ca.vertcat(ca.sqrt(xd ** 2 + zd_td ** 2), ca.atan2(-zd_td, xd))
    pre = ca.Function(f"{m.name}_pre", [s, H, p], [ca.vertcat(o, h_td), ca.jacobian(o, s)])
    return _Pieces(native(aug), native(td), native(guard), model.native("stance_ode"), native(post), native(pre))


@dataclass(frozen=True)
class SectionStep:
    """One stride between two crossings of the section height (see :func:`section_step`).

    Attributes:
        status: ``Status.OK`` or the failure (:class:`rslip.status.Status`).
        alpha, v: the next crossing's angle (rad) and speed (NaN unless ok).
        jacobian: d(alpha, v)/d(v0, alpha0, beta), shape (2, 3) (NaN unless ok).
        alpha_td, v_td: the actual touchdown angle (rad) and speed of this stride.
    """

    status: Status
    alpha: float
    v: float
    jacobian: np.ndarray = field(repr=False)
    alpha_td: float = math.nan
    v_td: float = math.nan


def section_step(model: Model, params: Params, v: float, alpha: float, beta: float, height: float, *,
                 next_height: float | None = None, rtol: float = 1e-12, atol: float = 1e-12) -> SectionStep:
    """From crossing the height ``height`` (descending, speed v, angle alpha) to the next crossing
    of ``next_height`` (default ``height``) after one stance at landing angle beta, with its exact
    derivative.

    The stance is integrated with DOP853 together with its variational equations S' = f_x S,
    S(0) = ∂x_td/∂(v, α, β); at the located lift-off the lift-off-time correction (saltation)
    dx_lo = S − f (g_x S)/(g_x f) is applied; the ballistic pieces are differentiated by CasADi.
    The failure rules are those of :func:`rslip.accurate.stride`. Heights in the parameters' length
    unit above the stance ground; angles rad.
    """
    pc = _pieces(model)
    p = params.vector()
    nx = model.nx
    H1 = height if next_height is None else next_height
    pre, dpre = pc.pre(np.array([v, alpha, beta]), height, p)
    pre = pre.ravel()
    v_td, a_td, h_td = float(pre[0]), float(pre[1]), float(pre[2])
    nan2 = np.full((2, 3), np.nan)
    # the flight from the observed crossing (descending at ``height``) down to touchdown_height(beta)
    if not bool(fl.descent(height, -v * math.sin(alpha), params.gravity, h_td)[0]):
        return SectionStep(Status.APEX_TOO_LOW, math.nan, math.nan, nan2, math.nan, math.nan)
    x_td, dx_du = pc.td(np.array([v_td, a_td, beta]), p)
    x_td = x_td.ravel()
    tu = params.time_scale
    status = touchdown_status(model, p, x_td, tu)
    if status != Status.OK:
        return SectionStep(status, math.nan, math.nan, nan2, a_td, v_td)
    # chain: d u_td/d(v, alpha, beta) where u_td = (v_td, alpha_td, beta)
    S0 = dx_du @ np.vstack([dpre, [0.0, 0.0, 1.0]])
    status, _, xa_lo, _ = integrate_stance(model, p, np.concatenate([x_td, S0.ravel(order="F")]),
                                           t_max=MAX_STANCE_TIME * tu, time_unit=tu, rtol=rtol, atol=atol,
                                           augmented=lambda xa: pc.aug(xa, p)[0].ravel())
    if status != Status.OK:
        return SectionStep(status, math.nan, math.nan, nan2, a_td, v_td)
    x_lo, S = xa_lo[:nx], xa_lo[nx:].reshape(nx, 3, order="F")
    f_lo = pc.ode(x_lo, p)[0].ravel()
    _, gx = pc.guard(x_lo, p)
    gx = gx.ravel()
    dt_du = -(gx @ S) / (gx @ f_lo)
    dxlo = S + np.outer(f_lo, dt_du)
    out, dout = pc.post(x_lo, H1, p)
    out = out.ravel()
    z, xd, zd = out[2], out[3], out[4]
    status = Status(int(fl.flight(z, xd, zd, params.gravity, H1)[2]))  # to the next crossing, at H1
    if status != Status.OK:
        return SectionStep(status, math.nan, math.nan, nan2, a_td, v_td)
    return SectionStep(Status.OK, float(out[0]), float(out[1]), dout @ dxlo, a_td, v_td)


# --- the target gait ---------------------------------------------------------------------------

@dataclass(frozen=True)
class Target:
    """A target periodic gait with the derivatives of its stride map.

    Attributes:
        alpha, beta: fixed point α* = f(α*; β*), rad.
        v: touchdown speed ṽ* (parameters' unit).
        height: its touchdown height h* = touchdown_height(β*), the section of the observed state.
        energy: specific energy v*²/2 + g h* (per unit mass).
        slope: ∂f/∂α at the fixed point (exact; |slope| < 1 is open-loop stable).
        dbeta: ∂f/∂β of the controlled map at the fixed point (exact; the touchdown height moves with β).
        stance_time, flight_time: the gait's phases, parameters' time unit.
        jacobian: d(α', v')/d(v, α, β) of the stride at the target's section (exact, shape (2, 3)),
            or None.
        conservative: the section map keeps the speed (a conservative model, or forces that do no
            net work there, :func:`_neutral`): the map is the paper's α → α' and the stability
            |slope| < 1. Else the gait is a fixed point of (v, α) → (v', α') and the linear policy
            also corrects the observed speed (:attr:`speed_gain`).
    """

    alpha: float
    beta: float
    v: float
    height: float
    energy: float
    slope: float
    dbeta: float
    stance_time: float
    flight_time: float
    jacobian: np.ndarray | None = field(default=None, repr=False, compare=False)
    conservative: bool = True

    @property
    def deadbeat_gain(self) -> float:
        """K = −(∂f/∂α)/(∂f/∂β): the linear policy that is deadbeat to first order."""
        return -self.slope / self.dbeta

    @property
    def dv(self) -> float:
        """∂α'/∂v at the fixed point (exact; NaN without the section map's Jacobian)."""
        return math.nan if self.jacobian is None else float(self.jacobian[0, 0])

    @property
    def speed_gain(self) -> float:
        """K_v = −(∂α'/∂v)/(∂α'/∂β): the linear policy's speed term, deadbeat to first order
        (used for a non-conservative model, whose observed speed changes from stride to stride)."""
        return -self.dv / self.dbeta

    @property
    def eigenvalues(self) -> tuple[complex, ...]:
        """All eigenvalues of the open-loop section map (v, α) → (v', α') at the fixed point:
        exactly (1, slope) for a conservative model (energy is conserved)."""
        if self.conservative or self.jacobian is None:
            return (1.0 + 0j, complex(self.slope))
        J = self.jacobian   # d(α', v')/d(v, α, β)
        M = np.array([[J[1, 0], J[1, 1]], [J[0, 0], J[0, 1]]])
        return tuple(complex(e) for e in np.linalg.eigvals(M))

    @property
    def stable(self) -> bool:
        """Open-loop stable: |slope| < 1 (conservative); every |eigenvalue| < 1 (non-conservative)."""
        if self.conservative:
            return abs(self.slope) < 1
        return all(abs(e) < 1 for e in self.eigenvalues)

    def to_dict(self) -> dict:
        """JSON-ready: angles in degrees (``alpha_deg``, ``beta_deg``), the rest in the parameters'
        units (``dbeta`` per rad); a non-conservative model's target adds ``eigenvalues`` as
        [re, im] pairs, ``dalpha_dv`` and ``speed_gain``."""
        d: dict[str, Any] = {
            "alpha_deg": math.degrees(self.alpha), "beta_deg": math.degrees(self.beta), "v": self.v,
            "height": self.height, "energy": self.energy, "slope": self.slope, "dbeta": self.dbeta,
            "deadbeat_gain": self.deadbeat_gain, "stable": self.stable,
            "stance_time": self.stance_time, "flight_time": self.flight_time}
        if not self.conservative:
            d.update(eigenvalues=[[e.real, e.imag] for e in self.eigenvalues], dalpha_dv=self.dv,
                     speed_gain=self.speed_gain)
        return jsonable(d)


def touchdown_heights(model: Model, params: Params, beta) -> np.ndarray:
    """touchdown_height(β) for landing angles β (rad, any shape), shape (n,), the parameters' length unit."""
    p = params.vector()
    return np.asarray(mapped(model.fn.touchdown_height, np.size(beta))(np.atleast_1d(beta), p), dtype=float).ravel()


def target_from_fixed_point(model: Model, params: Params, v: float, alpha: float, beta: float) -> Target:
    """The :class:`Target` of a known fixed point (α, β) at touchdown speed v (for a
    non-conservative model a fixed point of (v, α) → (v', α'), the speed v included)."""
    h = float(touchdown_heights(model, params, beta)[0])
    st = section_step(model, params, v, alpha, beta, h)
    if st.status != Status.OK:
        raise ValueError(f"the stride at the target (alpha {math.degrees(alpha):.4g} deg, beta "
                         f"{math.degrees(beta):.4g} deg) fails: {st.status}")
    res = stride(model, params, v, alpha, beta)
    return Target(alpha, beta, v, h, 0.5 * v * v + params.gravity * h, float(st.jacobian[0, 1]),
                  float(st.jacobian[0, 2]), res.stance_time, res.flight_time, jacobian=st.jacobian,
                  conservative=model.conservative or _neutral(st.v, v, st.jacobian))


def _neutral(v_next: float, v: float, jacobian: np.ndarray) -> bool:
    """The speed map is neutral at this stride: v' = v and dv'/d(v, α, β) = (1, 0, 0) to
    :data:`NEUTRAL_TOL` (relative to v; no net work: a non-conservative model with its forces off)."""
    dv = np.abs(jacobian[1] - (1, 0, 0)) / (1.0, v, v)
    return abs(v_next - v) <= NEUTRAL_TOL * v and float(dv.max()) <= NEUTRAL_TOL


#: the speed-free gait's Newton: its tolerance on |α' − α| (rad) and |v' − v| / v, and its iterations
GAIT_TOL, GAIT_ITERATIONS = 1e-13, 40
#: the residual accepted when no Newton step shrinks it further (the accurate stride's round-off)
GAIT_NOISE = 1e-11
#: the step of the β column's central difference, rad
BETA_STEP = 1e-6
#: a speed map d v'/d(v, α, β) within this of (1, 0, 0), and |v' − v| / v within it, is neutral: no net work
NEUTRAL_TOL = 1e-9


def _gait_in_speed(model: Model, params: Params, v: float, alpha: float, beta: float) -> tuple[float, float] | None:
    """The fixed point (v*, β*) of the touchdown map (v, α) → (v', α') at touchdown angle alpha, by
    Newton on (v, β) from (v, β), each step halved until the residual shrinks. The speed column
    of the Jacobian is exact (:func:`section_step` at the touchdown height); the β column is a
    central difference of the accurate stride (β moves the touchdown height, the section, too).
    None when it does not converge."""
    def resid(v, b):
        h = float(touchdown_heights(model, params, b)[0])
        st = section_step(model, params, v, alpha, b, h)
        if st.status != Status.OK:
            return None, None
        return np.array([st.alpha - alpha, (st.v - v) / v]), st.jacobian

    def dbeta(v, b):
        rs = [stride(model, params, v, alpha, b + s * BETA_STEP) for s in (1, -1)]
        if not all(r.ok for r in rs):
            return None
        return np.array([rs[0].alpha_next - rs[1].alpha_next, (rs[0].v_next - rs[1].v_next) / v]) / (2 * BETA_STEP)

    r, J = resid(v, beta)
    if r is None:
        return None
    if _neutral(v * (1 + r[1]), v, J):
        return v, beta   # the speed returns whatever v and β: no net work (the forces off), the gait at v
    for _ in range(GAIT_ITERATIONS):
        if np.abs(r).max() <= GAIT_TOL:
            return v, beta
        db = dbeta(v, beta)
        if db is None:
            return None
        A = np.array([[J[0, 0], db[0]], [(J[1, 0] - 1) / v, db[1]]])
        try:
            d = np.linalg.solve(A, -r)
        except np.linalg.LinAlgError:
            return None
        for lam in 0.5 ** np.arange(12):
            vn, bn = v + lam * d[0], beta + lam * d[1]
            if not (vn > 0 and 0 < bn < math.pi / 2):
                continue
            rn, Jn = resid(vn, bn)
            if rn is not None and np.linalg.norm(rn) < np.linalg.norm(r):
                break
        else:
            return (v, beta) if np.abs(r).max() <= GAIT_NOISE else None   # no step shrinks it: the noise floor
        v, beta, r, J = vn, bn, rn, Jn
    return (v, beta) if np.abs(r).max() <= GAIT_NOISE else None


#: the speeds, relative to the given one, where a non-conservative gait's seeds are looked for
SPEED_SCAN = np.linspace(0.5, 2.0, 31)


def _speed_seeds(model: Model, params: Params, v: float, alpha: float, *, keep: int = 8) -> list[tuple[float, float]]:
    """Seeds (v, β) of the gaits with touchdown angle alpha when the speed is free: on the batched
    engine over :data:`SPEED_SCAN` × the β table, the crossings of α' = α in β at each speed (by
    linear interpolation), the ``keep`` with the smallest |v' − v| / v."""
    V = v * SPEED_SCAN
    vv, bb = np.repeat(V, BETA_TABLE.size), np.tile(BETA_TABLE, V.size)
    r = BatchEngine(model, params).strides(vv, alpha, bb)
    ok = r.status == Status.OK
    vn = r.v_next
    ra = np.where(ok, r.alpha_next - alpha, np.nan).reshape(V.size, -1)
    rv = np.where(ok, (vn - vv) / vv, np.nan).reshape(V.size, -1)
    seeds = []
    for i in range(V.size):
        a = ra[i]
        for j in np.flatnonzero(np.isfinite(a[:-1]) & np.isfinite(a[1:]) & (a[:-1] * a[1:] <= 0)):
            w = a[j] / (a[j] - a[j + 1]) if a[j] != a[j + 1] else 0.5
            seeds.append((abs((1 - w) * rv[i, j] + w * rv[i, j + 1]), V[i],
                          float((1 - w) * BETA_TABLE[j] + w * BETA_TABLE[j + 1])))
    seeds.sort()
    return [(u, b) for _, u, b in seeds[:keep]]


def target_gait(model: Model, params: Params, v: float, alpha: float, *, beta_guess: float | None = None) -> Target:
    """The periodic gait with touchdown angle alpha at speed v (rad; v in the parameters' unit).

    Of several fixed points the one nearest ``beta_guess`` is taken, else the first stable one
    by β, else the first. ValueError when there is none.

    A non-conservative model's gait is a fixed point of (v, α) → (v', α'): its speed is found.
    The fixed points in β at the given speed v start Newton on (v, β) (:func:`_gait_in_speed`);
    where the speed map is neutral (v' = v and dv'/d(v, α, β) = (1, 0, 0) to :data:`NEUTRAL_TOL`:
    no net work, e.g. the forces off) the gait is the one at v itself, as for a conservative model.
    Without a gait through them, seeds over a range of speeds (:func:`_speed_seeds`) start it.
    The gaits are ordered by β.
    """
    fps = fixed_points_given_alpha(model, params, v, alpha)
    found = [(v, f.beta, f.stable) for f in fps]
    if not model.conservative:
        found = []

        def newton(seeds):
            for u0, b0 in seeds:
                g = _gait_in_speed(model, params, u0, alpha, b0)
                if g is not None and not any(abs(g[0] - u) <= 1e-9 * u and abs(g[1] - b) <= 1e-9 for u, b, _ in found):
                    found.append((g[0], g[1], target_from_fixed_point(model, params, g[0], alpha, g[1]).stable))

        newton([(f.v if math.isfinite(f.v) else v, f.beta) for f in fps])   # shooting's gaits, their speed found
        if not found:   # no gait through the fixed points at v: seeds over a range of speeds
            newton(_speed_seeds(model, params, v, alpha))
        found.sort(key=lambda f: f[1])
    if not found:
        raise ValueError(f"no periodic gait at v = {v:g}, alpha = {math.degrees(alpha):g} deg" +
                         ("" if model.conservative else " (the speed free, from v)"))
    if beta_guess is not None:
        u, b, _ = min(found, key=lambda f: abs(f[1] - beta_guess))
    else:
        u, b, _ = next((f for f in found if f[2]), found[0])
    return target_from_fixed_point(model, params, u, alpha, b)


def target_at_speed(model: Model, params: Params, v: float, alpha: float, beta_guess: float, *,
                    span: float = math.radians(10.0), step: float = math.radians(0.25)) -> Target:
    """The target whose stride returns α at the touchdown speed v: the β in ``beta_guess`` ± ``span``
    (rad) with α'(v, α, β) = α nearest ``beta_guess`` (a crossing of the return map at this speed,
    by a scan of ``step`` and Brent's method on the accurate stride). For a non-conservative map
    whose own gaits are at other speeds (a template identified from a robot, whose speed dynamics
    it matches only near the robot's speed) this is the target at the robot's speed; for a
    conservative one it is a fixed point. ValueError when there is none."""
    import scipy.optimize as so

    def resid(b):
        r = stride(model, params, v, alpha, b)
        return r.alpha_next - alpha if r.ok else math.nan

    bs = np.arange(beta_guess - span, beta_guess + span + step / 2, step)
    bs = bs[(bs > 0) & (bs < math.pi / 2)]
    fs = np.array([resid(b) for b in bs])
    brackets = [(bs[i], bs[i + 1]) for i in range(bs.size - 1)
                if np.isfinite(fs[i]) and np.isfinite(fs[i + 1]) and fs[i] * fs[i + 1] <= 0]
    if not brackets:
        raise ValueError(f"no landing angle within {math.degrees(span):g} deg of {math.degrees(beta_guess):.4g} deg "
                         f"returns alpha = {math.degrees(alpha):g} deg at v = {v:g}")
    lo, hi = min(brackets, key=lambda ab: abs(0.5 * (ab[0] + ab[1]) - beta_guess))
    f_lo, f_hi = resid(lo), resid(hi)
    beta = (float(so.brentq(resid, lo, hi, xtol=1e-13, rtol=1e-13)) if f_lo * f_hi < 0
            else float(lo) if f_lo == 0 else float(hi))
    return target_from_fixed_point(model, params, v, alpha, beta)


def target_at_energy(model: Model, params: Params, energy: float, alpha: float, *,
                     beta_guess: float | None = None) -> Target:
    """The periodic gait with touchdown angle alpha at specific energy v²/2 + g h_td(β).

    A transition between gaits of a conservative model keeps the energy, so its targets are
    fixed points at one energy: β solves f(α; β, v(β)) = α with v(β) = sqrt(2 (E − g h_td(β))),
    bracketed on the batched engine and refined by Brent's method on the accurate stride.
    ValueError for a non-conservative model (its strides change the energy).
    """
    if not model.conservative:
        raise ValueError(f"model {model.name} is not conservative: its gaits are not at one energy "
                         "(use target_gait)")
    h = touchdown_heights(model, params, BETA_TABLE)
    v2 = 2 * (energy - params.gravity * h)
    ok = v2 > 0
    eng = BatchEngine(model, params)
    r = eng.strides(np.sqrt(np.where(ok, v2, 1.0)), alpha, BETA_TABLE)
    res = np.where(ok & (r.status == Status.OK), r.alpha_next - alpha, np.nan)
    br = [i for i in range(res.size - 1) if np.isfinite(res[i]) and np.isfinite(res[i + 1])
          and res[i] * res[i + 1] < 0]
    if not br:
        raise ValueError(f"no periodic gait at energy {energy:g} with alpha = {math.degrees(alpha):g} deg")
    guess = BETA_TABLE[br[0]] if beta_guess is None else beta_guess
    i = min(br, key=lambda j: abs(BETA_TABLE[j] - guess))

    def resid(b):
        vb = math.sqrt(2 * (energy - params.gravity * float(touchdown_heights(model, params, b)[0])))
        s = stride(model, params, vb, alpha, b)
        return s.alpha_next - alpha if s.ok else math.nan

    b = brentq(resid, BETA_TABLE[i], BETA_TABLE[i + 1], xtol=1e-14)
    vb = math.sqrt(2 * (energy - params.gravity * float(touchdown_heights(model, params, b)[0])))
    return target_from_fixed_point(model, params, vb, alpha, b)


# --- policies ----------------------------------------------------------------------------------

@dataclass(frozen=True)
class Policy:
    """A landing-angle policy: ``kind`` ``"open"``, ``"deadbeat"`` or ``"linear"``.

    ``gain``: the linear policy's K (dimensionless, dβ/dα); None means the deadbeat gain.
    ``accurate``: the deadbeat finishes with Newton on the accurate stride (else the engine's root).
    ``table``: the deadbeat's β table, rad.
    ``window``: the deadbeat searches the table within this many rad of its guess first, and the
    whole table only for the flights the window cannot decide (:func:`deadbeat`; the same β);
    None: the whole table for every flight. A windowed search reports no reachable hull.
    """

    kind: str = "deadbeat"
    gain: float | None = None
    accurate: bool = True
    table: np.ndarray = field(default_factory=lambda: BETA_TABLE, repr=False)
    window: float | None = None

    def __post_init__(self):
        if self.kind not in ("open", "deadbeat", "linear"):
            raise ValueError(f"policy must be 'open', 'deadbeat' or 'linear', got {self.kind!r}")
        if self.gain is not None and not math.isfinite(self.gain):
            raise ValueError(f"gain must be finite, got {self.gain!r}")
        if self.window is not None and not (math.isfinite(self.window) and self.window > 0):
            raise ValueError(f"window must be a positive angle in rad, got {self.window!r}")


@dataclass(frozen=True)
class Choice:
    """The landing angles chosen for a batch of observed states, arrays of shape (n,).

    beta: rad. predicted: the next observed α on flat ground (rad; NaN if the stride fails).
    reached: the deadbeat reached its target (|predicted − α*| ≤ tol). reach_lo, reach_hi: the
    smallest and largest next α over the β table's successful strides (the one-stride reachable
    set's hull, rad; NaN for the other policies and for a windowed deadbeat, which does not
    evaluate the whole table).
    """

    beta: np.ndarray
    predicted: np.ndarray
    reached: np.ndarray
    reach_lo: np.ndarray
    reach_hi: np.ndarray


def descending_crossing(g, z, xd, zd, tmin, height):
    """Descending crossing of ``height`` by flights (z, xd, zd; arrays) at times ≥ tmin after
    them: (ok, v, alpha), the crossing's speed and angle below the horizontal (rad)."""
    ok, t, zdt = fl.descent(z, zd, g, height)
    ok &= t >= tmin
    return ok, np.hypot(xd, zdt), np.arctan2(-zdt, xd)


def _next_alpha_engine(eng: BatchEngine, g, z, xd, zd, tmin, beta, height_beta, section):
    """Next observed α (at ``section`` above the same ground) per flight and β, on the engine."""
    ok, v, a = descending_crossing(g, z, xd, zd, tmin, height_beta)
    out = np.full(z.shape, np.nan)
    idx = np.flatnonzero(ok & (a <= math.pi / 2))  # ok: descending, so a > 0
    if idx.size:
        r = eng.strides(v[idx], a[idx], beta[idx])
        lo = r.liftoff
        _, a_next, st = fl.flight(lo[:, 1], lo[:, 2], lo[:, 3], g, section[idx] if np.ndim(section) else section)
        good = (r.status == Status.OK) & (st == Status.OK)
        out[idx[good]] = a_next[good]
    return out


def table_window(table: np.ndarray, guess: float, window: float) -> tuple[int, int] | None:
    """The index range (i0, i1) of the entries of ``table`` (rad, ascending) within ``window`` of
    ``guess`` (rad), when they are at least two consecutive entries; otherwise None."""
    near = np.flatnonzero(np.abs(table - guess) <= window)
    if near.size < 2 or np.any(np.diff(near) != 1):
        return None
    return int(near[0]), int(near[-1])


def nearest_bracket(table: np.ndarray, r: np.ndarray, guess: float, i0: int = 0) -> int | None:
    """The deadbeat's bracket among residuals ``r`` of the table entries ``i0 … i0 + r.size − 1``:
    the index j of the sign change r_j r_{j+1} ≤ 0 (both finite) whose midpoint is nearest
    ``guess`` (rad; the first on ties), which is the whole table's when no sign change outside
    those entries can be as near. None when there is no sign change, or when one left out (the
    pairs across the entries' ends and beyond) might be nearer: the whole table decides then."""
    fin = np.isfinite(r)
    br = np.flatnonzero(fin[:-1] & fin[1:] & (r[:-1] * r[1:] <= 0)) + i0
    if not br.size:
        return None
    dist = np.abs(0.5 * (table[br] + table[br + 1]) - guess)
    k = int(np.argmin(dist))
    i1 = i0 + r.size - 1
    outside = [abs(0.5 * (table[i0 - 1] + table[i0]) - guess)] if i0 > 0 else []
    outside += [abs(0.5 * (table[i1] + table[i1 + 1]) - guess)] if i1 + 1 < table.size else []
    if outside and not dist[k] < min(outside):
        return None
    return int(br[k])


def deadbeat(model: Model, params: Params, target: Target, flights: np.ndarray, *, guess=None,
             accurate: bool = True, table: np.ndarray = BETA_TABLE, engine: BatchEngine | None = None,
             window: float | None = None) -> Choice:
    """Deadbeat landing angles for flights (shape (n, 4): z, xd, zd above the current ground,
    t_min the earliest admissible touchdown time, −inf for a flight given by its state there).

    The next observed α (at ``target.height`` on flat ground) equals ``target.alpha`` to
    :data:`DEADBEAT_TOL` where reachable; otherwise the table's β nearest the target is taken.
    ``guess``: β per flight (rad) whose bracket is preferred (default β*).

    ``window`` (rad): the table is first evaluated within ``window`` of each flight's guess
    (:func:`table_window`); a flight whose bracket there is the whole table's
    (:func:`nearest_bracket`) is refined from it, and the whole table is evaluated only for the
    others. The brackets, and so the β, are those of the whole-table search; ``reach_lo`` and
    ``reach_hi`` are then NaN (the whole table is not evaluated).
    """
    eng = engine or BatchEngine(model, params)
    F = np.atleast_2d(np.asarray(flights, dtype=float))
    n, m = F.shape[0], table.size
    g = params.gravity
    guess = np.full(n, target.beta) if guess is None else np.broadcast_to(np.asarray(guess, dtype=float), (n,))
    hb = touchdown_heights(model, params, table)
    beta = np.full(n, np.nan)
    lo_b, hi_b, r_lo, r_hi = (np.full(n, np.nan) for _ in range(4))
    reached = np.zeros(n, dtype=bool)

    def take(i, j, r):                  # flight i's bracket: table entries j, j + 1 (residuals r of the table)
        lo_b[i], hi_b[i], r_lo[i], r_hi[i] = table[j], table[j + 1], r[j], r[j + 1]
        reached[i] = True

    A = np.full((n, m), np.nan)          # the next α of each flight (row) and table entry (column)
    done = np.zeros((n, m), dtype=bool)   # entries evaluated
    full = np.arange(n)                   # the flights the whole table decides
    if window is not None:
        wins = [table_window(table, float(guess[i]), window) for i in range(n)]
        first = np.ones((n, m), dtype=bool)
        for i, w in enumerate(wins):
            if w is not None:
                first[i, :w[0]] = first[i, w[1] + 1:] = False
        rows, cols = np.nonzero(first)
        A[rows, cols] = _next_alpha_engine(eng, g, F[rows, 0], F[rows, 1], F[rows, 2], F[rows, 3], table[cols],
                                           hb[cols], target.height)
        done |= first
        R = A - target.alpha
        decided = np.zeros(n, dtype=bool)
        for i, w in enumerate(wins):
            j = None if w is None else nearest_bracket(table, R[i, w[0]:w[1] + 1], float(guess[i]), w[0])
            if j is not None:
                take(i, j, R[i])
                decided[i] = True
        full = np.flatnonzero(~decided)
    rest = ~done
    rest[np.setdiff1d(np.arange(n), full)] = False
    rows, cols = np.nonzero(rest)         # the rest of the table, for the flights it decides
    if rows.size:
        A[rows, cols] = _next_alpha_engine(eng, g, F[rows, 0], F[rows, 1], F[rows, 2], F[rows, 3], table[cols],
                                           hb[cols], target.height)
    R = A - target.alpha
    reach_lo, reach_hi = np.full(n, np.nan), np.full(n, np.nan)
    if window is None:
        with np.errstate(invalid="ignore"):
            reach_lo, reach_hi = np.nanmin(np.where(np.isfinite(A), A, np.inf), axis=1), np.nanmax(
                np.where(np.isfinite(A), A, -np.inf), axis=1)
        reach_lo[~np.isfinite(reach_lo)] = np.nan
        reach_hi[~np.isfinite(reach_hi)] = np.nan
    for i in full.tolist():
        r = R[i]
        j = nearest_bracket(table, r, float(guess[i]))   # the whole table: no sign change is left out
        if j is not None:
            take(i, j, r)
        elif np.isfinite(r).any():
            beta[i] = table[np.nanargmin(np.abs(r))]
    # Illinois regula falsi on the engine, all bracketed flights at once
    act = np.flatnonzero(reached)
    b_cur = np.where(reached, lo_b, beta)
    if act.size:
        a, b, fa, fb = lo_b[act], hi_b[act], r_lo[act], r_hi[act]
        side = np.zeros(act.size)
        x = a.copy()
        for _ in range(60):
            with np.errstate(invalid="ignore", divide="ignore"):
                x = np.where(fb != fa, b - fb * (b - a) / (fb - fa), 0.5 * (a + b))
            x = np.where((x > np.minimum(a, b)) & (x < np.maximum(a, b)), x, 0.5 * (a + b))
            fx = _next_alpha_engine(eng, g, F[act, 0], F[act, 1], F[act, 2], F[act, 3], x,
                                    touchdown_heights(model, params, x), target.height) - target.alpha
            fx = np.where(np.isfinite(fx), fx, 0.0)  # a failing interior point: stop there (rare)
            left = fx * fb < 0            # root in [x, b]
            a, fa, b, fb = (np.where(left, b, a), np.where(left, fb, fa), x, fx)
            fa = np.where(~left & (side == -1), fa / 2, fa)
            side = np.where(left, 1, -1)
            if np.all(np.abs(fx) <= DEADBEAT_TOL):
                break
        b_cur[act] = x
    pred = np.full(n, np.nan)
    newton = np.isfinite(b_cur) & reached & accurate
    for i in np.flatnonzero(newton).tolist():
        b_cur[i], pred[i] = _newton_accurate(model, params, target, F[i], b_cur[i], lo_b[i], hi_b[i])
    eng_pred = np.flatnonzero(np.isfinite(b_cur) & ~newton)   # the others' prediction on the engine, at once
    if eng_pred.size:
        bi = b_cur[eng_pred]
        pred[eng_pred] = _next_alpha_engine(eng, g, F[eng_pred, 0], F[eng_pred, 1], F[eng_pred, 2], F[eng_pred, 3],
                                            bi, touchdown_heights(model, params, bi), target.height)
    reached &= np.abs(pred - target.alpha) <= REACHED_TOL
    return Choice(b_cur, pred, reached, reach_lo, reach_hi)


def observed_next(model: Model, params: Params, target: Target, v: float, alpha: float, beta: float, *,
                  step: float = 0.0):
    """The accurate stride from the touchdown (v, alpha, beta) with its flight ending at the
    target's height above the next ground, ``step`` higher than this one: its ``alpha_next`` is
    the next observed touchdown angle (rad). Returns the :class:`rslip.accurate.StrideResult`."""
    h = float(touchdown_heights(model, params, beta)[0])
    return stride(model, params, v, alpha, beta, ground_step=target.height + step - h)


def _section_of(g, flight, height):
    z, xd, zd, tmin = flight
    ok, v, a = descending_crossing(g, np.array([z]), np.array([xd]), np.array([zd]), np.array([tmin]), height)
    return bool(ok[0]), float(v[0]), float(a[0])


def _newton_accurate(model, params, target, flight, beta, lo, hi):
    """Newton on the accurate stride with the exact dα'/dβ, kept inside [lo, hi].

    The flight enters :func:`section_step` as its crossing of ``touchdown_height(beta)`` at the
    starting β (a height it reaches, unlike h* after a large rise of the ground)."""
    h_s = float(touchdown_heights(model, params, np.array([beta]))[0])
    ok, v, a = _section_of(params.gravity, flight, h_s)
    if not ok:
        return beta, math.nan
    best = (beta, math.nan)
    for _ in range(8):
        st = section_step(model, params, v, a, beta, h_s, next_height=target.height)
        if st.status != Status.OK:
            break
        r = st.alpha - target.alpha
        best = (beta, st.alpha)
        if abs(r) <= DEADBEAT_TOL:
            break
        nb = beta - r / st.jacobian[0, 2]
        if not (min(lo, hi) - 1e-9 <= nb <= max(lo, hi) + 1e-9):
            break
        beta = nb
    return best


def choose(model: Model, params: Params, target: Target, policy: Policy, flights: np.ndarray, *,
           guess=None, engine: BatchEngine | None = None) -> Choice:
    """Apply ``policy`` to flights (shape (n, 4), see :func:`deadbeat`)."""
    F = np.atleast_2d(np.asarray(flights, dtype=float))
    n = F.shape[0]
    nan = np.full(n, np.nan)
    if policy.kind == "deadbeat":
        return deadbeat(model, params, target, F, guess=guess, accurate=policy.accurate, table=policy.table,
                        engine=engine, window=policy.window)
    if policy.kind == "open":
        return Choice(np.full(n, target.beta), nan, np.zeros(n, dtype=bool), nan, nan)
    ok, v, a = descending_crossing(params.gravity, F[:, 0], F[:, 1], F[:, 2], F[:, 3], target.height)
    k = target.deadbeat_gain if policy.gain is None else policy.gain
    beta = target.beta + k * (np.where(ok, a, target.alpha) - target.alpha)
    if not target.conservative:   # the observed speed changes from stride to stride: its first-order deadbeat term
        beta = beta + target.speed_gain * (np.where(ok, v, target.v) - target.v)
    beta = np.clip(beta, 1e-6, math.pi / 2 - 1e-6)
    return Choice(beta, nan, np.zeros(n, dtype=bool), nan, nan)


# --- closed-loop runs --------------------------------------------------------------------------

@dataclass(frozen=True)
class Run:
    """Strides of n trials, stride index i = 0 … N−1 (arrays NaN after a trial's fall).

    Attributes:
        observed: observed touchdown angle before stride i (at stride i's target height above
            the ground it will land on, or with ``terrain="blind"`` the ground it left; the last
            entry at the last target's), rad, shape (n, N + 1).
        alpha_td, v_td: actual touchdown angle (rad) and speed of stride i, (n, N).
        beta: landing angle of stride i, rad, (n, N).
        ground: ground height under touchdown i, (n, N + 1) (length unit of the parameters); the
            ground of the last entry is never stood on.
        steps: successful strides per trial, (n,); status: why each trial ended
            (:class:`rslip.status.Status`; ``Status.OK``: all N).
        reached: the deadbeat reached its target at stride i, (n, N); reach_lo, reach_hi: its
            reachable hull, rad, (n, N).
    """

    observed: np.ndarray
    alpha_td: np.ndarray
    v_td: np.ndarray
    beta: np.ndarray
    ground: np.ndarray
    steps: np.ndarray
    status: tuple[Status, ...]
    reached: np.ndarray
    reach_lo: np.ndarray
    reach_hi: np.ndarray

    @property
    def survival(self) -> float:
        """Share of trials that completed every stride."""
        return float(np.mean(self.steps == self.beta.shape[1]))

    @property
    def mean_strides(self) -> float:
        """Mean successful strides per trial."""
        return float(np.mean(self.steps))

    def to_dict(self) -> dict:
        """JSON-ready: ``survival``, ``mean_strides``, per trial ``steps`` and ``status``, and the
        per-stride arrays (trials × strides; angles in degrees, ``*_deg``; NaN after a fall as None)."""
        return jsonable({
            "survival": self.survival, "mean_strides": self.mean_strides, "steps": self.steps,
            "status": self.status, "observed_alpha_deg": np.degrees(self.observed),
            "alpha_td_deg": np.degrees(self.alpha_td), "v_td": self.v_td, "beta_deg": np.degrees(self.beta),
            "ground": self.ground, "reached": self.reached})


def rough_ground(n: int, strides: int, h: float, seed: int) -> np.ndarray:
    """Ground heights under touchdowns 0 … strides, shape (n, strides + 1): the first is 0, the
    others independent uniform in [−h, h] (a seeded numpy Generator)."""
    if not (math.isfinite(h) and h >= 0):
        raise ValueError(f"terrain height h must be non-negative, got {h!r}")
    G = np.random.default_rng(seed).uniform(-h, h, size=(n, strides + 1))
    G[:, 0] = 0.0
    return G


def run(model: Model, params: Params, target: Target, policy: Policy, *, alpha0: float | None = None,
        v0: float | None = None, strides: int = 50, trials: int = 1, ground: np.ndarray | None = None,
        kicks: np.ndarray | None = None, plant: str = "accurate", targets=None, terrain: str = "seen") -> Run:
    """Simulate ``trials`` runs of ``strides`` strides under ``policy``.

    Args:
        model, params: the model and its parameters.
        target: the target gait (:class:`Target`); ``targets`` optionally gives one per stride
            (a planned sequence, length ``strides``), each observed at its own height.
        alpha0, v0: the initial observed touchdown state at the (first) target's height (rad;
            parameters' speed unit); defaults α*, v*.
        ground: ground heights under touchdowns 0 … N, shape (trials, N + 1) (default flat).
        kicks: horizontal speed added in the flight before touchdown i, shape (trials, N)
            (parameters' speed unit; the first is applied to the initial flight).
        plant: ``"accurate"`` (:func:`rslip.accurate.stride` per stride) or ``"engine"`` (the
            batched engine for all trials at once, within ~1e-10 rad of it).
        terrain: ``"seen"``: the policy observes its flight above the ground it will land on (the
            next foothold's height is perceived, e.g. by a range sensor or a terrain map);
            ``"blind"``: above the ground it left (IMU and encoders only). The open loop is
            blind either way.

    Stride i succeeds when its stance lifts off with forward speed and its flight reaches its
    real next touchdown: touchdown_height(β_{i+1}) above the next foothold G_{i+1}, with β_{i+1}
    the policy's choice from that flight (for the last stride, the choice a stride N would get).
    The flight is not judged against touchdown_height(β_i) above the ground it left: an apex
    below that still lands on a lower foothold or at a lower touchdown height.
    """
    if terrain not in ("seen", "blind"):
        raise ValueError(f"terrain must be 'seen' or 'blind', got {terrain!r}")
    strides, trials = _count("strides", strides, MAX_STRIDES), _count("trials", trials, MAX_TRIALS)
    if plant not in ("accurate", "engine"):
        raise ValueError(f"plant must be 'accurate' or 'engine', got {plant!r}")
    tg = list(targets) if targets is not None else [target] * strides
    if len(tg) != strides:
        raise ValueError(f"targets: need one per stride ({strides}), got {len(tg)}")
    G = np.zeros((trials, strides + 1)) if ground is None else np.asarray(ground, dtype=float)
    K = np.zeros((trials, strides)) if kicks is None else np.asarray(kicks, dtype=float)
    if G.shape != (trials, strides + 1):
        raise ValueError(f"ground must have shape ({trials}, {strides + 1}), got {G.shape}")
    if K.shape != (trials, strides):
        raise ValueError(f"kicks must have shape ({trials}, {strides}), got {K.shape}")
    a0 = tg[0].alpha if alpha0 is None else float(alpha0)
    s0 = tg[0].v if v0 is None else float(v0)
    g = params.gravity
    eng = BatchEngine(model, params)
    # flights relative to the current ground: (z, xd, zd, t_min)
    F = np.tile([tg[0].height, s0 * math.cos(a0), -s0 * math.sin(a0), -np.inf], (trials, 1))
    nanN = lambda: np.full((trials, strides), np.nan)  # noqa: E731
    obs = np.full((trials, strides + 1), np.nan)
    a_td, v_td, betas, lo_r, hi_r = nanN(), nanN(), nanN(), nanN(), nanN()
    reached = np.zeros((trials, strides), dtype=bool)
    alive = np.ones(trials, dtype=bool)
    steps = np.zeros(trials, dtype=np.int64)
    status = [Status.OK] * trials
    # Stride i runs from touchdown i to touchdown i + 1: its flight is judged when touchdown i + 1
    # is chosen (β_{i+1} from the flight above G_{i+1}), against touchdown_height(β_{i+1}) above
    # G_{i+1}, not against touchdown_height(β_i) above the ground it left. So the stride's own
    # flight verdict is set aside (an apex below h_td(β_i) may still land on a lower foothold or a
    # shorter leg); a backward lift-off is still a fall. Iteration N only judges the last flight.
    for i in range(strides + 1):
        t = tg[min(i, strides - 1)]
        idx = np.flatnonzero(alive)
        if not idx.size:
            break
        if i < strides:
            F[idx, 1] += K[idx, i]
        Fn = F[idx].copy()                      # the flight above the ground it will land on
        if i:
            Fn[:, 0] -= G[idx, i] - G[idx, i - 1]
        seen = Fn if terrain == "seen" else F[idx]
        ok_s, _, a_s = descending_crossing(g, seen[:, 0], seen[:, 1], seen[:, 2], seen[:, 3], t.height)
        obs[idx, i] = np.where(ok_s, a_s, np.nan)
        ch = choose(model, params, t, policy, seen, engine=eng)
        hb = touchdown_heights(model, params, np.where(np.isfinite(ch.beta), ch.beta, t.beta))
        ok, v, a = descending_crossing(g, Fn[:, 0], Fn[:, 1], Fn[:, 2], Fn[:, 3], hb)
        ok &= np.isfinite(ch.beta)
        for k, j in enumerate(idx):             # stride i − 1 ends at this touchdown, or its flight fails
            if not ok[k]:
                alive[j], status[j] = False, Status.APEX_TOO_LOW
            elif i:
                steps[j] += 1
        if i == strides:
            break
        betas[idx, i] = ch.beta
        reached[idx, i] = ch.reached
        lo_r[idx, i], hi_r[idx, i] = ch.reach_lo, ch.reach_hi
        a_td[idx, i], v_td[idx, i] = np.where(ok, a, np.nan), np.where(ok, v, np.nan)
        lift = np.full((idx.size, 3), np.nan)
        st = np.array([Status.APEX_TOO_LOW] * idx.size, dtype=object)
        go = np.flatnonzero(ok)
        if plant == "engine" and go.size:
            r = eng.strides(v[go], a[go], ch.beta[go])
            for k, j in enumerate(go):
                st[j] = Status(int(r.status[k]))
            lift[go] = r.liftoff[:, 1:]
        else:
            for j in go:
                res = stride(model, params, float(v[j]), float(a[j]), float(ch.beta[j]))
                st[j] = res.status
                if res.liftoff is not None:
                    lift[j] = (res.liftoff.z, res.liftoff.xd, res.liftoff.zd)
        for k, j in enumerate(idx):
            if not ok[k]:
                continue
            if st[k] not in (Status.OK, Status.APEX_TOO_LOW) or not np.all(np.isfinite(lift[k])):
                alive[j], status[j] = False, st[k]
                continue
            F[j] = (lift[k, 0], lift[k, 1], lift[k, 2], 0.0)
    return Run(obs, a_td, v_td, betas, G, steps, tuple(status), reached, lo_r, hi_r)


def _count(name: str, value, cap: int) -> int:
    if int(value) != value or not 1 <= int(value) <= cap:
        raise ValueError(f"{name} must be a whole number in [1, {cap}], got {value!r}")
    return int(value)
