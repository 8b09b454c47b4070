"""Poincaré sections of a legged model: the section map at fixed energy, its fixed points and
every eigenvalue.

A legged model declares its sections (:class:`rslip.legged.SectionSpec`): the vertical leg
orientation (VLO: the body above a stance foot in single support) or the apex. A section state
is its free coordinates s (the bipedal SLIP's VLO: s = (z, ż)); the energy E fixes one more
rate (ẋ > 0), the section's kind the rest (x above the stance foot; ż = 0 at the apex).

The **section map** P(s) runs the accurate hybrid stride (:func:`rslip.phases.simulate`) from
the section's first instance to the next crossing of the section: at any of its instances
when its legs are identical (``symmetric``: a step, VLO of one leg to VLO of the other), else
at the same instance (a stride). ``stride=True`` always returns at the same instance (two
steps of a symmetric gait).

A **gait** is a fixed point s* = P(s*), found by Newton's method on P(s) − s with the Jacobian
DP from central differences of the accurate map; its stability is every eigenvalue of DP(s*)
(the energy is fixed, so its multiplier 1 is not among them): stable when all lie inside the
unit circle.

**The setting: energy or speed.** A conservative model's gaits are sought at a given system
energy E (``energy``) or at a given forward speed on the section (``speed``: the rate the
energy fixes, ẋ at the VLO and the apex). At a given speed v, the energy of a section state s
is that of its state with ẋ = v (:func:`energy_at_speed`), and the gait is the fixed point of
s ↦ P(s; E(s, v)): on it the map returns ẋ' = v (the energy is conserved and s' = s), so it is
the gait of the fixed-energy map at E* = E(s*, v), and its eigenvalues are that map's at E*
(the stability of the orbit does not depend on how the setting is named).

A **non-conservative** model (legs with dampers, actuators or hip torques) has free sections
(:attr:`rslip.legged.SectionSpec.free`): the energy changes from step to step, so the rate it
would fix is a coordinate (the VLO's s = (z, ż, ẋ)), and there is no setting: ``energy`` and
``speed`` are None (:func:`fixed_points` takes ``speed`` as the first guess of the forward
rate). Its runs balance the energy with the work of those forces (``energy_rel_error``).

Units are the parameters' (dimensionless, or SI); times in the parameters' time unit.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from rslip.legged import LeggedModel, SectionSpec
from rslip.params import Params
from rslip.phases import HybridRun, sample, simulate
from rslip.results import jsonable
from rslip.status import Status

#: central-difference step of the section map's Jacobian, relative to the coordinate's scale
#: (the length scale, or the speed scale sqrt(g ℓ)). Measured on the bipedal SLIP's walking gait
#: against the multi-phase collocation's exact Jacobian: the eigenvalues' error is ~1.2e3 h²
#: (1.2e-7 at h = 1e-5) down to 2e-9 at h = 1e-6, where the integrator's noise begins
FD_STEP = 1e-6
#: Newton stops when |P(s) − s| (relative to the coordinates' scales) is below this
NEWTON_TOL = 1e-12
#: two fixed points closer than this (relative to the scales) are one
SAME_GAIT = 1e-7
#: the most halvings of one Newton step (backtracking)
MAX_HALVINGS = 12


@dataclass(frozen=True)
class SectionStep:
    """One application of the section map.

    Attributes:
        start: the section instance the map starts on.
        s: the start's section coordinates, shape (n,).
        energy: the system energy E at the start (parameters' unit).
        run: the hybrid run (:class:`rslip.phases.HybridRun`), its phases and states.
        end: the section instance it reached, or None (the run failed: ``run.status``).
        s_next: the section coordinates there, shape (n,), or None.
    """

    start: SectionSpec
    s: np.ndarray
    energy: float
    run: HybridRun = field(repr=False)
    end: SectionSpec | None
    s_next: np.ndarray | None

    @property
    def ok(self) -> bool:
        return self.run.ok

    @property
    def status(self) -> Status:
        return self.run.status

    @property
    def period(self) -> float:
        """The time from section to section."""
        return self.run.t_end

    @property
    def step_length(self) -> float:
        """The body's horizontal travel from section to section (parameters' length unit)."""
        return float(self.run.x_end[0] - self.run.x0[0])


def _scales(model: LeggedModel, params: Params, names) -> np.ndarray:
    """The scale of each named state entry: ℓ for a length or angle, sqrt(g ℓ) for a rate,
    sqrt(ℓ/g) for a time (a clock-driven leg's clock)."""
    out = []
    for n in names:
        unit = model.state_units[model.state_names.index(n)]
        out.append(params.speed_scale if "/time" in unit else params.length_scale if unit == "length"
                   else params.time_scale if unit == "time" else 1.0)
    return np.array(out)


def _first(model: LeggedModel, section: str) -> SectionSpec:
    return model.instances(section)[0]


def check_height(instance: SectionSpec, s) -> None:
    """ValueError when a section state's body height ``z`` (a coordinate of the section, the point
    mass above the ground at z = 0) is not positive. ``s``: coordinates, shape (n,) or (cells, n)."""
    if "z" in instance.coordinates:
        check_heights(instance.section, np.atleast_2d(np.asarray(s, dtype=float))[:, instance.coordinates.index("z")])


def check_heights(section: str, z) -> None:
    """ValueError naming the section when a body height of ``z`` (any shape) is not positive."""
    z = np.asarray(z, dtype=float).ravel()
    bad = z[~(z > 0)]
    if bad.size:
        raise ValueError(f"section {section}: z = {float(bad[0]):g} puts the body on or below the ground "
                         f"(the height z must be positive)")


def section_state(model: LeggedModel, params: Params, instance: SectionSpec, s, energy: float | None) -> np.ndarray:
    """The hybrid state on the section instance from its coordinates s and the energy E, shape
    (nx,). ValueError when E cannot reach s (the fixed rate would be imaginary). A free section
    (non-conservative model) takes no energy (None)."""
    s = np.asarray(s, dtype=float).ravel()
    if s.shape != (len(instance.coordinates),):
        raise ValueError(f"section {instance.section}: give its coordinates ({', '.join(instance.coordinates)}), "
                         f"got {s.size} values")
    check_height(instance, s)
    if instance.free and energy is not None:
        raise ValueError(f"section {instance.section}: the model is non-conservative, its section state is free "
                         f"({', '.join(instance.coordinates)}): no energy or speed sets it")
    if not instance.free and (energy is None or not math.isfinite(energy)):
        raise ValueError(f"section {instance.section}: give the energy or the speed")
    x = np.asarray(model.native(f"section_{instance.name}_state")(s, 0.0 if energy is None else float(energy),
                                                                  params.vector())[0], dtype=float).ravel()
    if not np.all(np.isfinite(x)):
        raise ValueError(f"section {instance.section}: the energy E = {energy:.10g} is below the potential energy at "
                         f"{dict(zip(instance.coordinates, s.tolist()))} (no real {instance.energy_fixes})")
    return x


def state_energy(model: LeggedModel, params: Params, instance: SectionSpec, x) -> float:
    """The system energy of a hybrid state x on the section instance (in its mode)."""
    return float(np.asarray(model.native(f"energy_{instance.mode.name}")(np.asarray(x, dtype=float),
                                                                         params.vector())[0]).ravel()[0])


def energy_at_speed(model: LeggedModel, params: Params, instance: SectionSpec, s, speed: float) -> float:
    """The system energy of the state on a conservative model's section instance with
    coordinates s and its forward rate (the rate the energy fixes, ẋ) at ``speed`` (parameters'
    unit, > 0)."""
    if instance.free:
        raise ValueError(f"section {instance.section}: the model is non-conservative; {instance.energy_fixes} is a "
                         "coordinate of its free section state, not a setting")
    if not (math.isfinite(speed) and speed > 0):
        raise ValueError(f"speed: the forward speed {instance.energy_fixes} on the section must be positive, got "
                         f"{speed!r}")
    s = np.asarray(s, dtype=float).ravel()
    if s.shape != (len(instance.coordinates),):
        raise ValueError(f"section {instance.section}: give its coordinates ({', '.join(instance.coordinates)}), "
                         f"got {s.size} values")
    # the section's kind and coordinates fix every entry but the forward rate; any energy above the
    # potential gives them (the forward rate is then replaced by the speed)
    x = np.asarray(model.native(f"section_{instance.name}_state")(s, 1e300, params.vector())[0],
                   dtype=float).ravel()
    x[model.state_names.index(instance.energy_fixes)] = float(speed)
    return state_energy(model, params, instance, x)


def _setting_energy(model: LeggedModel, params: Params, start: SectionSpec, s, energy: float | None,
                    speed: float | None) -> float | None:
    """The energy of a map from s: ``energy``, or that of s at ``speed`` (one of them; neither
    for a free section)."""
    if speed is None:
        return energy
    if energy is not None:
        raise ValueError("give the energy or the speed, not both")
    return energy_at_speed(model, params, start, s, speed)


def section_coords(model: LeggedModel, params: Params, instance: SectionSpec, x) -> np.ndarray:
    """The coordinates s of the section instance of the hybrid state x, shape (n,)."""
    return np.asarray(model.native(f"section_{instance.name}_coords")(np.asarray(x, dtype=float),
                                                                       params.vector())[0], dtype=float).ravel()


def section_map(model: LeggedModel, params: Params, section: str, s, energy: float | None, *,
                speed: float | None = None, stride: bool = False, crossings: int | None = None,
                dense: bool = False, rtol: float = 1e-12, atol: float = 1e-12) -> SectionStep:
    """P(s): from the section's first instance at coordinates s and energy E to its next crossing.

    Args:
        model, params: the legged model and its parameters.
        section: the declared section's name (``vlo``, ``apex``).
        s: the section coordinates (:attr:`rslip.legged.SectionSpec.coordinates`), shape (n,).
        energy: the system energy E (parameters' unit); None with ``speed``, or for a free
            section (a non-conservative model).
        speed: instead of ``energy``, the forward speed on the section (the rate the energy
            fixes, parameters' unit): the energy is that of s at this speed
            (:func:`energy_at_speed`).
        stride: return at the same instance (a full stride), also for a symmetric section.
        crossings: return at this crossing; default the section's declared one (2 for a bounding
            stride from apex to apex: it has two flights, each with its apex).
        dense, rtol, atol: as :func:`rslip.phases.simulate`.
    """
    start = _first(model, section)
    crossings = start.crossings if crossings is None else crossings
    stops = model.instances(section) if start.symmetric and not stride else (start,)
    energy = _setting_energy(model, params, start, s, energy, speed)
    x0 = section_state(model, params, start, s, energy)
    run = simulate(model, params, x0, start.mode, stop=stops, dense=dense, rtol=rtol, atol=atol,
                   started_on=(f"section_{start.name}",), crossings=crossings)
    end = run.section
    s_next = section_coords(model, params, end, run.x_end) if end is not None else None
    e0 = state_energy(model, params, start, x0) if energy is None else float(energy)
    return SectionStep(start, np.asarray(s, dtype=float).ravel(), e0, run, end, s_next)


def jacobian(model: LeggedModel, params: Params, section: str, s, energy: float | None, *,
             speed: float | None = None, stride: bool = False, crossings: int | None = None,
             step: float = FD_STEP) -> np.ndarray:
    """DP(s), shape (n, n), by central differences of the accurate section map (steps ``step``
    times each coordinate's scale), at fixed ``energy`` or, with ``speed``, of s ↦ P(s; E(s, v)).
    ValueError when a perturbed map fails."""
    s = np.asarray(s, dtype=float).ravel()
    h = step * _scales(model, params, _first(model, section).coordinates)
    J = np.empty((s.size, s.size))
    for j in range(s.size):
        e = np.zeros(s.size)
        e[j] = h[j]
        plus, minus = (section_map(model, params, section, s + d, energy, speed=speed, stride=stride,
                                   crossings=crossings) for d in (e, -e))
        if not (plus.ok and minus.ok):
            bad = plus if not plus.ok else minus
            raise ValueError(f"the section map fails next to s = {s.tolist()} ({bad.status})")
        assert plus.s_next is not None and minus.s_next is not None  # an ok map reached the section
        J[:, j] = (plus.s_next - minus.s_next) / (2 * h[j])
    return J


@dataclass(frozen=True)
class SectionGait:
    """A periodic gait: a fixed point of a section map, with every eigenvalue of the map there.

    Attributes:
        model: the model's name.
        section: the declared section (``vlo``).
        coordinates: the section coordinates' names.
        state: s*, shape (n,).
        energy: the system energy E (at the section: a non-conservative gait's energy is that of
            its section state).
        fixed_rate: (name, value) of the rate the energy fixes on the section (ẋ at VLO: the
            gait's forward speed, :attr:`speed`; a coordinate of a free section).
        eigenvalues: every eigenvalue of DP(s*), complex, shape (n,), largest modulus first.
        phases: the phase sequence from section to section (mode names).
        period: the time from section to section.
        step_length: the body's travel from section to section.
        double_support: the time with two legs in stance.
        residual: |P(s*) − s*| relative to the scales.
        stride: whether the map is the full stride (else a step of a symmetric section).
        energy_rel_error: the run's largest |ΔE − W| / (m g ℓ) (W = 0 for a conservative model).
        crossings: the map returns at this crossing of the section.
        setting: how the gait was sought: ``energy`` (at a given energy), ``speed`` (at a given
            forward speed) or ``free`` (a non-conservative model: no setting).
    """

    model: str
    section: str
    coordinates: tuple[str, ...]
    state: np.ndarray
    energy: float
    fixed_rate: tuple[str, float]
    eigenvalues: np.ndarray
    phases: tuple[str, ...]
    period: float
    step_length: float
    double_support: float
    residual: float
    stride: bool
    energy_rel_error: float
    crossings: int = 1
    setting: str = "energy"

    @property
    def speed(self) -> float:
        """The forward speed on the section (the rate the energy fixes: ẋ)."""
        return self.fixed_rate[1]

    @property
    def stable(self) -> bool:
        """Every eigenvalue strictly inside the unit circle."""
        return bool(np.all(np.abs(self.eigenvalues) < 1.0))

    @property
    def multipliers(self) -> np.ndarray:
        """|λ| of each eigenvalue, largest first."""
        return np.abs(self.eigenvalues)

    def to_dict(self) -> dict:
        """JSON-ready: ``section`` (its name and state {name: value} with the energy-fixed rate),
        ``eigenvalues`` as [re, im] pairs, ``stable``, ``phases``, ``period``, ``step_length``,
        ``double_support_time``, ``energy`` and ``speed`` (the forward rate on the section),
        ``setting``, ``residual``, ``map`` (``step`` or ``stride``)."""
        state = dict(zip(self.coordinates, self.state.tolist()))
        state[self.fixed_rate[0]] = self.fixed_rate[1]
        return jsonable({"model": self.model, "section": {"name": self.section, "state": state},
                         "eigenvalues": [[float(e.real), float(e.imag)] for e in self.eigenvalues],
                         "multipliers": self.multipliers, "stable": self.stable, "phases": list(self.phases),
                         "period": self.period, "step_length": self.step_length,
                         "double_support_time": self.double_support, "energy": self.energy,
                         "speed": self.speed, "setting": self.setting, "residual": self.residual,
                         "map": "stride" if self.stride else "step",
                         "crossings": self.crossings,
                         "energy_rel_error": self.energy_rel_error})


class NoConvergence(ValueError):
    """Newton's method on the section map did not converge (the message says why)."""


def fixed_point(model: LeggedModel, params: Params, section: str, s0, energy: float | None, *,
                speed: float | None = None, stride: bool = False, crossings: int | None = None,
                tol: float = NEWTON_TOL, max_iter: int = 30) -> SectionGait:
    """The gait s* = P(s*) near s0 by Newton's method on P(s) − s at fixed energy (or speed), each
    step halved (at most :data:`rslip.sections.MAX_HALVINGS` times) until the map succeeds and
    |P(s) − s| decreases. With ``speed``, the map is s ↦ P(s; E(s, v)) (module docstring) and the
    gait's eigenvalues are the fixed-energy map's at its energy.

    Args:
        model, params, section, energy, speed, stride, crossings: as :func:`rslip.sections.section_map`.
        s0: the first guess of the section coordinates, shape (n,).
        tol: convergence on |P(s) − s| relative to the coordinates' scales.
        max_iter: the most Newton steps.

    Raises:
        NoConvergence: the map failed on the way, or Newton did not converge.
    """
    start = _first(model, section)
    scale = _scales(model, params, start.coordinates)
    s = np.asarray(s0, dtype=float).ravel().copy()

    def residual(s):
        """(step, F) of the map at s, or (None, None) where it fails."""
        try:
            st = section_map(model, params, section, s, energy, speed=speed, stride=stride, crossings=crossings)
        except ValueError:
            return None, None
        if not st.ok or st.s_next is None:
            return st, None
        return st, st.s_next - s

    step, F = residual(s)
    if F is None:
        why = "no section state there" if step is None else str(step.status)
        raise NoConvergence(f"the section map fails at s0 = {s.tolist()} ({why})")
    for _ in range(int(max_iter)):
        assert step is not None
        size = float(np.max(np.abs(F) / scale))
        if size < tol:
            setting = "free" if start.free else "speed" if speed is not None else "energy"
            return _gait(model, params, section, s, None if start.free else step.energy, step, stride, crossings,
                         size, setting)
        try:
            J = jacobian(model, params, section, s, energy, speed=speed, stride=stride, crossings=crossings)
            ds = np.linalg.solve(J - np.eye(s.size), -F)
        except (ValueError, np.linalg.LinAlgError) as e:
            raise NoConvergence(str(e)) from None
        # backtracking: halve the step until the map succeeds and the residual decreases
        for _ in range(MAX_HALVINGS):
            st, Fc = residual(s + ds)
            if Fc is not None and float(np.max(np.abs(Fc) / scale)) < size:
                break
            ds = ds / 2
        else:
            raise NoConvergence(f"no Newton step from s = {s.tolist()} decreases |P(s) - s| = {size:.3g}")
        s, step, F = s + ds, st, Fc
    raise NoConvergence(f"Newton on the {section} map did not converge in {max_iter} steps from s0 = "
                        f"{np.asarray(s0).tolist()}")


def _gait(model, params, section, s, energy, step: SectionStep, stride, crossings, residual,
          setting: str = "energy") -> SectionGait:
    start = step.start
    J = jacobian(model, params, section, s, energy, stride=stride, crossings=crossings)
    eig = np.linalg.eigvals(J)
    eig = eig[np.argsort(-np.abs(eig), kind="stable")]
    x0 = step.run.x0
    fixed = start.energy_fixes
    return SectionGait(model.name, start.section, start.coordinates, s.copy(), float(step.energy),
                       (fixed, float(x0[model.state_names.index(fixed)])), eig, step.run.sequence,
                       step.period, step.step_length, step.run.time_in(2), residual, bool(stride),
                       step.run.energy_rel_error, int(start.crossings if crossings is None else crossings), setting)


#: the range of the length coordinates of :func:`default_seeds`, in length scales, per section kind:
#: a VLO has its stance leg compressed (below ℓ = l0), an apex in flight rises above the touchdown
SEED_RANGE = {"vlo": (0.85, 0.99), "apex": (0.9, 1.3)}


def default_seeds(model: LeggedModel, params: Params, section: str, n: int = 7, *,
                  speed: float | None = None) -> list[np.ndarray]:
    """First guesses for :func:`fixed_points`: each length coordinate over its kind's
    :data:`SEED_RANGE` in ``n`` values, each rate 0 (the symmetric gaits have none at the VLO and
    the apex), but the forward rate of a free section: ``speed`` (required there)."""
    start = _first(model, section)
    if start.free and speed is None:
        raise ValueError(f"section {section}: the model is non-conservative; give a first guess of its forward speed "
                         f"{start.energy_fixes} (speed) or the seeds")
    lo, hi = SEED_RANGE[start.kind]
    axes = []
    for name in start.coordinates:
        unit = model.state_units[model.state_names.index(name)]
        if start.free and name == start.energy_fixes:
            axes.append(np.array([float(speed)]))  # type: ignore[arg-type]
            continue
        axes.append(np.linspace(lo, hi, n) * params.length_scale if unit == "length" else np.zeros(1))
    return [np.array(c) for c in np.array(np.meshgrid(*axes, indexing="ij")).reshape(len(axes), -1).T]


def fixed_points(model: LeggedModel, params: Params, section: str, energy: float | None, *, seeds=None,
                 speed: float | None = None, stride: bool = False,
                 crossings: int | None = None) -> list[SectionGait]:
    """Every gait Newton finds from ``seeds`` (default :func:`default_seeds`), one per fixed
    point, ordered by their first coordinate; at ``energy`` or ``speed`` (for a free section,
    ``speed`` is only the first guess of the forward rate)."""
    start = _first(model, section)
    scale = _scales(model, params, start.coordinates)
    found: list[SectionGait] = []
    if seeds is None:
        seeds = default_seeds(model, params, section, speed=speed if start.free else None)
    for s0 in seeds:
        try:
            gait = fixed_point(model, params, section, s0, energy, speed=None if start.free else speed,
                               stride=stride, crossings=crossings)
        except NoConvergence:
            continue
        if all(np.max(np.abs(gait.state - f.state) / scale) > SAME_GAIT for f in found):
            found.append(gait)
    return sorted(found, key=lambda f: tuple(f.state))


def landing_angle_params(model: LeggedModel, params: Params, beta: float) -> Params:
    """``params`` with every angle of attack of the model set to the landing angle β (rad)."""
    if not model.landing_angles:
        raise ValueError(f"model {model.name} declares no angle of attack")
    if not (math.isfinite(beta) and 0 < beta < math.pi / 2):
        raise ValueError(f"the landing angle beta must lie in (0, 90)°, got {math.degrees(beta):g}°")
    return params.replace(**{name: float(beta) for name in model.landing_angles})


#: the default cap on the steps counted by :func:`steps_to_fall` (section 5 of the paper: 24)
STEP_CAP = 24


@dataclass(frozen=True)
class SectionSteps:
    """Steps-to-fall of a legged model from one section state.

    Attributes:
        steps: successful section-to-section maps before the fall (≤ the cap).
        reason: why the last map failed (:class:`rslip.status.Status`: a fall or a stall is
            ``singular_leg``, turning back ``backward_liftoff``, no section ``no_liftoff``), or
            None at the cap.
        states: the section states visited, the first the given one, shape (steps + 1, n).
        cap: the most steps counted.
    """

    steps: int
    reason: Status | None
    states: np.ndarray
    cap: int

    def to_dict(self) -> dict:
        return jsonable({"steps": self.steps, "reason": self.reason, "states": self.states, "cap": self.cap})


def steps_to_fall(model: LeggedModel, params: Params, section: str, s, energy: float | None, *, cap: int = STEP_CAP,
                  speed: float | None = None, stride: bool = False, crossings: int | None = None) -> SectionSteps:
    """Apply the section map from s at energy E until it fails (a fall: the body on the ground or
    a failed leg event) or ``cap`` maps succeed; arguments as :func:`section_map` (with ``speed``,
    the energy is that of the start at that speed, and it is conserved)."""
    if int(cap) != cap or cap < 1:
        raise ValueError(f"cap must be a positive whole number, got {cap!r}")
    energy = _setting_energy(model, params, _first(model, section), s, energy, speed)
    states = [np.asarray(s, dtype=float).ravel()]
    for _ in range(int(cap)):
        step = section_map(model, params, section, states[-1], energy, stride=stride, crossings=crossings)
        if not step.ok or step.s_next is None:
            return SectionSteps(len(states) - 1, step.status, np.array(states), int(cap))
        states.append(step.s_next)
    return SectionSteps(len(states) - 1, None, np.array(states), int(cap))


def trajectory(model: LeggedModel, params: Params, section: str, s, energy: float | None, *, steps: int = 1,
               samples: int = 100, speed: float | None = None, stride: bool = False,
               crossings: int | None = None):
    """Up to ``steps`` consecutive section maps from s, sampled (:func:`rslip.phases.sample`):
    ``(samples, runs)``, the :class:`rslip.phases.HybridRun` of each (the last may have failed).

    Each map after the first goes on from the last one's end state (its legs as they are: the
    next step of a symmetric gait starts on the other leg), so the legs keep their names."""
    first = section_map(model, params, section, s, energy, speed=speed, stride=stride, crossings=crossings,
                        dense=True)
    start = first.start
    crossings = start.crossings if crossings is None else crossings
    stops = model.instances(section) if start.symmetric and not stride else (start,)
    runs = [first.run]
    while len(runs) < int(steps) and runs[-1].ok:
        last = runs[-1]
        assert last.section is not None  # an ok run reached a section
        runs.append(simulate(model, params, last.x_end, last.mode_end, stop=stops, dense=True,
                             started_on=(f"section_{last.section.name}",), crossings=crossings))
    return sample(model, params, runs, samples, shift_x=False), runs
