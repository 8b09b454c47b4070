r"""Survival of the simulated hexapod against the rough floor's height, per controller (issue 17 item 6).

For each controller, floor height h and seed, one run of ``duration`` s from the gait's initial
state on the floor of :func:`rslip.feedback.floor_for` (node heights uniform in ±h m, h = 0 the
flat plane). A run **survives** when it runs the whole duration without a fall and on the floor;
a run that reaches the floor's edge is counted apart (``left_floor``), never as a fall.

Controllers are entries of :data:`CONTROLLERS`, name → :class:`Controller`, whose ``run(gait,
floor, duration)`` returns the run's summary (:data:`rslip.feedback.KEYS` and more). A new
controller is one more entry. The closed loops on an identified map (a template fitted to the
robot's own strides, ``rslip identify --out FILE``) are the entries ``NAME-identified`` (e.g.
``deadbeat-identified``), which ``rslip survival-hexapod --map identified --identified FILE``
selects for each closed-loop NAME; their ``run`` takes the map as ``stride_map``. The
runs are independent chunks of :func:`rslip.sweep.run` (processes over the cores, a progress
bar). Units: SI (m, s, m/s); angles rad in the library, ``_deg`` keys in degrees.
"""
from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from rslip import sweep
from rslip.hexapod.stats import UNITS

#: per-run quantities kept by the sweep (all floats; booleans as 0/1)
RUN_KEYS = ("fell", "fall_time", "fell_body_contact", "fall_tilt_deg", "left_floor", "left_floor_time", "duration",
            "mean_speed", "flight_share", "lateral_drift", "yaw_end_deg", "hip_torque_max", "decisions", "fallbacks",
            "swing_limited", "swing_peak_rate_deg_s", "wall_time")


@dataclass(frozen=True)
class Controller:
    """A controller of the sweep: ``run(gait, floor, duration) -> summary dict`` (keys of
    :data:`RUN_KEYS` where it has them), and a one-line description."""

    run: Callable[..., dict]
    description: str
    #: the controller inverts an identified stride map (``run(..., stride_map=...)``)
    identified: bool = False


def _export(gait, floor, duration) -> dict:
    from rslip import feedback as FB
    return dict(FB.simulate_open_loop(gait, duration, floor=floor).summary)


def _closed(kind: str, max_hip_rate: float | None = None, perceive: bool = False) -> Callable[..., dict]:
    def run(gait, floor, duration, stride_map=None) -> dict:
        from rslip import control as C
        from rslip import feedback as FB
        cl = FB.simulate_closed_loop(gait, duration, floor=floor, policy=C.Policy(kind, accurate=False),
                                     max_hip_rate=max_hip_rate, perceive=perceive and floor is not None,
                                     map=stride_map)
        s = dict(cl.run.summary)
        s.update(decisions=len(cl.decisions), fallbacks=sum(d["fallback"] for d in cl.decisions),
                 swing_limited=sum(d.get("swing_limited", False) for d in cl.decisions),
                 swing_peak_rate_deg_s=max((d.get("swing_peak_rate_deg_s", math.nan) for d in cl.decisions),
                                           default=math.nan))
        return s
    return run


#: the sweep's controllers, by name (``--controllers``); ``deadbeat-unlimited`` is the closed loop
#: before issue 17 item 6 (its re-planned swings unlimited in hip rate)
CONTROLLERS: dict[str, Controller] = {
    "export": Controller(_export, "the open-loop export (β = β*, the fixed schedule)"),
    "deadbeat": Controller(_closed("deadbeat"), "closed loop, deadbeat on the template's map, swings rate-limited"),
    "deadbeat-unlimited": Controller(_closed("deadbeat", math.inf),
                                     "closed loop, deadbeat on the template's map, swings not rate-limited"),
    "deadbeat-perceive": Controller(_closed("deadbeat", perceive=True),
                                    "closed loop, deadbeat on the template's map, the next footholds' heights "
                                    "known (terrain map), swings rate-limited"),
    "linear": Controller(_closed("linear"), "closed loop, linear policy on the template's map, swings rate-limited"),
    "fixed-beta": Controller(_closed("open"), "closed loop, β = β* (only the touchdown timing and the stance "
                                              "re-planned), swings rate-limited"),
    "deadbeat-identified": Controller(_closed("deadbeat"), "closed loop, deadbeat on the identified map, swings "
                                                           "rate-limited", identified=True),
    "linear-identified": Controller(_closed("linear"), "closed loop, linear policy on the identified map, swings "
                                                       "rate-limited", identified=True),
    "fixed-beta-identified": Controller(_closed("open"), "closed loop, β = the identified map's β* (the touchdown "
                                                         "timing and the stance re-planned), swings rate-limited",
                                        identified=True),
}


def _chunk(model_name: str, robot_name: str, speed: float, alpha: float, duration: float, controller: str,
           h: float, seed: int, floor_width: float | None = None, stride_map=None) -> dict:
    """One run (a picklable sweep chunk): the summary's :data:`RUN_KEYS` as 0-d float arrays;
    ``stride_map``: the identified map (:class:`rslip.feedback.StrideMap`), for the entries that
    invert it."""
    from rslip import feedback as FB
    from rslip.export import export_gait
    from rslip.model import load
    from rslip.robot import robot
    gait = export_gait(load(model_name), robot(robot_name), speed, alpha, cycles=2)
    entry = CONTROLLERS[controller]
    floor = FB.floor_for(h, seed, speed, duration, floor_width)
    if entry.identified:
        assert stride_map is not None  # checked by survival()
        s = entry.run(gait, floor, duration, stride_map=stride_map)
    else:
        s = entry.run(gait, floor, duration)
    s["fell_body_contact"] = s.get("fall_cause") == "body_contact"   # a fall at a touch of the body, not a tip-over
    return {k: np.array(float(s[k]) if s.get(k) is not None else math.nan) for k in RUN_KEYS}


@dataclass
class Survival:
    """A survival sweep's result.

    Attributes:
        heights: floor heights h, m, shape (H,). seeds: shape (S,). controllers: names (C).
        runs: per controller, RUN_KEYS → array (H, S).
        settings: the sweep's settings (model, robot, speed m/s, alpha_deg, duration s).
    """

    heights: np.ndarray
    seeds: np.ndarray
    controllers: tuple[str, ...]
    runs: dict[str, dict[str, np.ndarray]]
    settings: dict

    def survived(self, controller: str) -> np.ndarray:
        """Runs that ran the whole duration without a fall and on the floor, bool (H, S)."""
        r = self.runs[controller]
        return (r["fell"] == 0) & (r["left_floor"] == 0)

    def fraction(self, controller: str) -> np.ndarray:
        """Share of seeds surviving per height, shape (H,)."""
        return self.survived(controller).mean(axis=1)

    def half_height(self, controller: str = "export") -> float | None:
        """h½, m: where the survival share first falls to 0.5 or below, linear between the heights
        measured (None if it never does; the first height if it starts there)."""
        return half_height(self.heights, self.fraction(controller))

    def _paired(self, controller: str, here: np.ndarray, ex: np.ndarray | None) -> dict:
        """The seeds of a row on which ``controller`` and the export part ways (the same floor, one
        survives; ``here``, ``ex``: their survivors, bool (S,), ``ex`` None without the export in
        the sweep): ``survived_only_here`` and ``survived_only_export`` (nothing for the export
        itself, or without it). Counts of 20 seeds at a height where some fall are samples of a
        chaotic closed loop (docs/control.md); the seeds where two controllers differ say how much
        of a count's difference is the floor and how much the controller."""
        if controller == "export" or ex is None:
            return {}
        return {"survived_only_here": [int(s) for s in self.seeds[here & ~ex]],
                "survived_only_export": [int(s) for s in self.seeds[ex & ~here]]}

    def to_dict(self) -> dict:
        """JSON-ready: settings, and per controller the survivors, fall times and drifts per height."""
        out: dict[str, Any] = {**self.settings, "heights": [float(h) for h in self.heights],
                               "seeds": [int(s) for s in self.seeds], "unit": "m", "units": {**UNITS, "h": "m"},
                               "controllers": {}}
        ex = self.survived("export") if "export" in self.runs else None
        for c in self.controllers:
            r, ok = self.runs[c], self.survived(c)
            rows = []
            for i, h in enumerate(self.heights):
                fell = r["fell"][i] > 0
                rows.append({"h": float(h), "survived": int(ok[i].sum()), "n": int(ok[i].size),
                             "fraction": float(ok[i].mean()), "fell": int(fell.sum()),
                             "left_floor": int((r["left_floor"][i] > 0).sum()),
                             "fall_times": [round(float(t), 3) for t in r["fall_time"][i][fell]],
                             "body_contact_falls": int((r["fell_body_contact"][i] > 0).sum()),
                             "fall_tilts_deg": [round(float(t), 1) for t in r["fall_tilt_deg"][i][fell]],
                             "fallen_seeds": [int(s) for s in self.seeds[fell]],
                             **self._paired(c, ok[i], None if ex is None else ex[i]),
                             "median_fall_time": float(np.median(r["fall_time"][i][fell])) if fell.any() else None,
                             "mean_speed": float(np.nanmean(r["mean_speed"][i])),
                             "max_abs_lateral_drift": float(np.nanmax(np.abs(r["lateral_drift"][i]))),
                             "hip_torque_max": float(np.nanmax(r["hip_torque_max"][i])),
                             "swing_limited": float(np.nansum(r["swing_limited"][i])),
                             "wall_time": float(np.nansum(r["wall_time"][i]))})
            out["controllers"][c] = {"description": CONTROLLERS[c].description, "rows": rows,
                                     "half_height": self.half_height(c)}
        return out


def half_height(heights, fraction) -> float | None:
    """Where ``fraction`` (per height, heights ascending) first reaches 0.5 or below, linear
    between neighbours, m; None if it never does."""
    h, f = np.asarray(heights, dtype=float), np.asarray(fraction, dtype=float)
    below = np.flatnonzero(f <= 0.5)
    if not below.size:
        return None
    i = int(below[0])
    if i == 0 or f[i] == f[i - 1]:
        return float(h[i])
    return float(h[i - 1] + (f[i - 1] - 0.5) / (f[i - 1] - f[i]) * (h[i] - h[i - 1]))


def survival(heights: Sequence[float], seeds: Sequence[int], *, model: str, speed: float = 1.5,
             alpha: float = math.radians(10), duration: float = 20.0,
             controllers: Sequence[str] = ("export", "deadbeat"),
             robot: str = "rhex2014", workers: int | None = None, progress: bool = True, parts=None,
             resume: bool = False, floor_width: float | None = None, identified=None) -> Survival:
    """Run every controller on every (height, seed) of the template ``model`` (a model name with a
    hip map, e.g. the R-SLIP's): ``heights`` m (≥ 0), ``seeds`` of
    :func:`rslip.hexapod.terrain.rough_floor`, the gait at ``speed`` m/s and ``alpha`` rad,
    ``duration`` s per run; ``workers`` processes (default every core). ``parts``: a path whose
    ``<parts>.parts/`` folder keeps each finished run (:class:`rslip.sweep.PartStore`;
    ``resume=True`` reuses them). ``floor_width``: the rough floor's width, m (default that of
    :func:`rslip.feedback.floor_for`; another width is another floor for each seed).
    ``identified``: the file of an identified template (``rslip identify --out``), needed by the
    ``*-identified`` controllers. ValueError names a bad argument."""
    hs = np.asarray([float(h) for h in heights])
    if hs.size == 0 or not np.all(np.isfinite(hs)) or np.any(hs < 0):
        raise ValueError(f"heights must be one or more non-negative numbers (m), got {list(heights)!r}")
    sd = np.asarray([int(s) for s in seeds])
    if sd.size == 0 or np.any(sd < 0):
        raise ValueError(f"seeds must be one or more non-negative integers, got {list(seeds)!r}")
    bad = [c for c in controllers if c not in CONTROLLERS]
    if bad or not controllers:
        raise ValueError(f"controllers must be among {', '.join(CONTROLLERS)}, got {list(controllers)!r}")
    if not (math.isfinite(duration) and duration > 0):
        raise ValueError(f"duration must be positive (s), got {duration!r}")
    map_params = None
    if any(CONTROLLERS[c].identified for c in controllers):
        if identified is None:
            raise ValueError("identified: the *-identified controllers need the identified template's file")
        from rslip.robot_map import read_map
        smap = read_map(identified, robot)   # read and checked once, handed to the chunks
        map_params = {"template": smap.model.name, "source": smap.model.source, "params": smap.params.as_dict(),
                      "speed": smap.speed}
    else:
        smap = None
    # the flat floor (h = 0) is the same for every seed: one run stands for all of them
    jobs = [(c, float(h), int(s)) for c in controllers for h in hs for s in (sd[:1] if h == 0 else sd)]
    chunks = [sweep.Chunk(k, _chunk, (model, robot, float(speed), float(alpha), float(duration), c, h, s,
                                      floor_width, smap if CONTROLLERS[c].identified else None))
              for k, (c, h, s) in enumerate(jobs)]
    store = None
    if parts is not None:
        key = {"jobs": jobs, "keys": RUN_KEYS, "model": model, "robot": robot, "speed": speed, "alpha": alpha,
               "duration": duration, "floor_width": floor_width,
               **({"map": map_params} if map_params is not None else {})}
        store = sweep.PartStore(parts, sweep.sweep_key(key))
    res = sweep.run(chunks, store=store, resume=resume, workers=workers, progress=progress, desc="hexapod runs")
    runs = {c: {k: np.full((hs.size, sd.size), np.nan) for k in RUN_KEYS} for c in controllers}
    for (c, h, s), r in zip(jobs, res):
        i = int(np.flatnonzero(hs == h)[0])
        j = slice(None) if h == 0 else int(np.flatnonzero(sd == s)[0])
        for k in RUN_KEYS:
            runs[c][k][i, j] = float(r[k])
    return Survival(hs, sd, tuple(controllers), runs,
                    {"model": model, "robot": robot, "speed": float(speed), "alpha_deg": math.degrees(alpha),
                     "duration": float(duration), "floor_width": floor_width, "map": map_params})
