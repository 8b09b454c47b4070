"""The top-level analyses of :mod:`rslip` with one argument order, ``(model, params, v, ...)``,
and one result type each (with ``to_dict()``).

These put together the lower modules: the batched grids of :mod:`rslip.maps`, the fixed points
of :mod:`rslip.collocation` and :mod:`rslip.shooting`, the continuation. Angles are radians,
except the grid axes, which are degrees as the names say (``alpha_deg``, ``beta_deg``); speeds,
times and lengths are in the parameters' units.
"""
from __future__ import annotations

import math

import numpy as np

from rslip import collocation, maps, shooting
from rslip.accurate import STRIDE_CAP
from rslip.collocation import Branch
from rslip.maps import ReturnMap, StepsToFallGrid
from rslip.model import Model
from rslip.params import Params, Setting, check_angle
from rslip.shooting import FixedPoint

#: the fixed-point methods of :func:`fixed_points`
METHODS = ("collocation", "shooting")


def _setting(model: Model, params: Params, v: float) -> Setting:
    if not isinstance(model, Model):
        raise TypeError(f"model must be a rslip.Model (rslip.load(name)), got {type(model).__name__}")
    if not isinstance(params, Params):
        raise TypeError(f"params must be a rslip.Params (rslip.Params.dimensionless(model, ...)), got "
                        f"{type(params).__name__}")
    if params.model != model:
        raise ValueError(f"parameters are for the {params.model.name!r} model, not {model.name!r}")
    if not (math.isfinite(v) and v > 0):
        raise ValueError(f"touchdown speed v must be positive, got {v!r}")
    return Setting(params, float(v))


def _angle(name: str, value: float | None) -> float | None:
    """A given angle in radians, checked: [0, π/2] (a value in degrees is the usual mistake)."""
    return None if value is None else check_angle(name, value)


def _axis(name: str, values) -> np.ndarray:
    a = np.atleast_1d(np.asarray(values, dtype=float))
    if a.ndim != 1 or not a.size or not np.all(np.isfinite(a)) or a.min() < 0 or a.max() > 90:
        raise ValueError(f"{name} must be a non-empty sequence of angles in [0, 90] degrees")
    return a


def steps_to_fall(model: Model, params: Params, v: float, *, alpha_deg, beta_deg, cap: int = STRIDE_CAP,
                  workers: int | None = None, scheduler=None, progress: bool = False) -> StepsToFallGrid:
    """Steps-to-fall of every (α, β) cell of a grid (section 5, figure 5), on the batched engine.

    From each cell's touchdown (speed v, angle α) the strides at landing angle β are counted
    until one fails or ``cap`` are done.

    Args:
        model: a loaded model (:func:`rslip.model.load`).
        params: its parameters.
        v: touchdown speed (parameters' unit).
        alpha_deg: touchdown angles, degrees, shape (n_alpha,) (a scalar is one angle).
        beta_deg: landing angles, degrees, shape (n_beta,).
        cap: the most strides counted per cell (section 5: 24).
        workers: processes or threads (default: every core).
        scheduler: a Dask scheduler address, to run on a cluster.
        progress: show a progress bar.

    Returns:
        StepsToFallGrid: ``steps`` and ``status`` of shape (n_beta, n_alpha); ``to_xarray()``.
    """
    s = _setting(model, params, v)
    a, b = _axis("alpha_deg", alpha_deg), _axis("beta_deg", beta_deg)
    ds = maps.steps_to_fall(s, alpha_deg=a, beta_deg=b, cap=cap, workers=workers, scheduler=scheduler,
                            progress=progress)
    return StepsToFallGrid(ds)


def return_map(model: Model, params: Params, v: float, *, beta_deg, alpha_deg=None, workers: int | None = None,
               scheduler=None, progress: bool = False) -> ReturnMap:
    """The return map α_{i+1} = f(α_i; β) for each landing angle (section 6, figure 6).

    Args:
        model: a loaded model.
        params: its parameters.
        v: touchdown speed (parameters' unit).
        beta_deg: landing angles, degrees, shape (n_beta,) (a scalar is one angle).
        alpha_deg: touchdown angles, degrees, shape (n_alpha,) (default 0°, 0.5°, …, 90°).
        workers: processes or threads (default: every core).
        scheduler: a Dask scheduler address.
        progress: show a progress bar.

    Returns:
        ReturnMap: ``alpha_next_deg`` and ``status`` of shape (n_beta, n_alpha) (and ``v_next``,
        the next touchdown speed, for a non-conservative model), the crossings of the identity
        line (``candidates()``), ``to_xarray()``.
    """
    s = _setting(model, params, v)
    a = maps.grid_deg(0.5) if alpha_deg is None else _axis("alpha_deg", alpha_deg)
    ds = maps.return_map(s, beta_deg=_axis("beta_deg", beta_deg), alpha_deg=a, workers=workers,
                         scheduler=scheduler, progress=progress)
    return ReturnMap(ds)


class FixedPoints(list):
    """The fixed points found (a list of :class:`~rslip.shooting.FixedPoint`, sorted by the free
    angle), with the reasons of the brackets that no method solved in ``failed``."""

    def __init__(self, points=(), failed=()):
        super().__init__(points)
        #: why each unsolved bracket failed (collocation, then shooting on its bracket)
        self.failed: tuple[str, ...] = tuple(failed)

    def to_dict(self) -> dict:
        """JSON-ready: ``fixed_points`` (each :meth:`FixedPoint.to_dict`) and ``failed_solves``."""
        return {"fixed_points": [fp.to_dict() for fp in self], "failed_solves": list(self.failed)}


def fixed_points(model: Model, params: Params, v: float, *, alpha: float | None = None,
                 beta: float | None = None, method: str = "collocation") -> FixedPoints:
    """Every periodic stride (α' = α) at speed v: given ``alpha`` find β, or given ``beta`` find α.

    A scan of the return map on the batched engine brackets the crossings (α every 0.5°); each
    bracket is solved by ``method``:

    * ``"collocation"``: an NLP of the stance (IPOPT) with mesh refinement until the accurate
      stride re-simulates it to 1e-10 rad, exact slope and monodromy eigenvalues; a bracket it
      cannot solve is solved by shooting (``FixedPoint.method`` says which).
    * ``"shooting"``: Brent's method on the accurate stride, slope by finite differences. For a
      non-conservative model (a damper, a hip torque) the gaits (v*, α*) have a free speed:
      v centres the search, a 2-D Newton iteration on the accurate stride solves
      (v', α') = (v, α), and every eigenvalue of the section map is reported
      (:func:`rslip.shooting.fixed_points`).

    The two agree to ~1e-10 rad in the angles (tests/test_collocation.py).

    Args:
        model: a loaded model.
        params: its parameters.
        v: touchdown speed (parameters' unit).
        alpha: the given touchdown angle, rad (then β is found).
        beta: the given landing angle, rad (then α is found).
        method: ``"collocation"`` or ``"shooting"``.

    Returns:
        FixedPoints: a list of :class:`~rslip.shooting.FixedPoint` sorted by the free angle, with
        ``failed`` (the unsolved brackets' reasons) and ``to_dict()``.
    """
    if (alpha is None) == (beta is None):
        raise ValueError("give exactly one of alpha (find beta) and beta (find alpha)")
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    _setting(model, params, v)
    alpha, beta = _angle("alpha", alpha), _angle("beta", beta)
    if method == "shooting":
        return FixedPoints(shooting.fixed_points(model, params, v, alpha=alpha, beta=beta))
    sols = collocation.fixed_points(model, params, v, alpha=alpha, beta=beta)
    return FixedPoints([s.point for s in sols if s.success], [s.status for s in sols if not s.success])


def continuation(model: Model, params: Params, v: float, start: FixedPoint, *, parameter: str = "beta",
                 values, to: float | None = None, max_steps: int | None = None,
                 max_step: float | None = None) -> Branch:
    """Follow the fixed point ``start`` along its branch as ``parameter`` changes, round folds
    (pseudo-arclength continuation on the collocation NLP; :func:`rslip.collocation.continuation`).

    Args:
        model: a loaded model.
        params: its parameters.
        v: touchdown speed of ``start`` (parameters' unit).
        start: a fixed point of (model, params, v), e.g. from :func:`fixed_points`.
        parameter: ``"beta"`` (α and β on the branch), ``"alpha"`` (the same, parametrised by
            α), ``"v"`` (keep β), or any parameter or settable group of the model (only that
            parameter changes; keep β).
        values: parameter values at which to report a point each time the branch passes one,
            shape (n,): rad for ``alpha``/``beta``, else the parameter's unit.
        to: where to stop (default ``values[-1]``).
        max_steps: the cap on continuation steps (default 4 n + 40).
        max_step: the longest step, the parameter's units (default: the smallest spacing of
            the start and ``values``).

    Returns:
        Branch: the points reached (at the values passed, and the folds), the folds, why it
        ended, where |slope| crosses 1, every step (``path``); ``to_dict()``.
    """
    _setting(model, params, v)
    sol = collocation.solve(model, params, v, beta=start.beta, guess_alpha=start.alpha)
    if not sol.success:
        raise ValueError(f"start: collocation does not solve the fixed point α = {math.degrees(start.alpha):.6f}°, "
                         f"β = {math.degrees(start.beta):.6f}° ({sol.status})")
    assert sol.point is not None  # success implies a point
    if parameter == "alpha":
        sol = collocation.solve(model, params, v, alpha=sol.point.alpha, guess_beta=sol.point.beta, warm=sol)
    return collocation.continuation(model, params, v, sol, parameter=parameter, values=np.asarray(values, float),
                                    to=to, max_steps=max_steps, max_step=max_step)
