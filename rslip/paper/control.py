"""Beyond the paper: template-based closed-loop control (issue 11; the paper proposes it in
sections 6 and 8). Figures of :mod:`rslip.control` and :mod:`rslip.feedback` runs, and the
report section :func:`section_control` of ``rslip reproduce``.

Each figure function takes results and returns a Figure (saving is the caller's). The settings
and acceptance thresholds of the section are the constants below. Angles are drawn in degrees;
robot quantities in SI.
"""
from __future__ import annotations

import math
from collections import Counter
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np

from rslip import control as C
from rslip import feedback as FB
from rslip import sweep
from rslip.model import load
from rslip.paper.constants import PAPER_FLIGHT_SHARE, ROBOT, RSLIP
from rslip.paper.report import Row, Section
from rslip.params import Params
from rslip.plots import plt, save
from rslip.robot import robot
from rslip.status import Status

#: the deadbeat case: the robot's open-loop unstable gait (m/s, deg), the start (deg), strides, tolerance (deg)
DEADBEAT: dict[str, Any] = {"speed": 1.0, "alpha": 20.0, "alpha0": 25.0, "strides": 50, "tol_deg": 1e-6}
#: rough terrain: gait (m/s, deg), h (m), seed; trials × strides (full, quick); survival required
TERRAIN: dict[str, Any] = {"speed": 1.5, "alpha": 10.0, "h": 0.01, "seed": 1, "full": (50, 100), "quick": (20, 50),
                           "survival": 0.95}
#: the figure-7(f) transition: k̃10%, ṽ at the running gait, the two clusters (deg), β guess of the
#: hopping gait (deg), strides at each target, the stated bound (strides)
TRANSITION: dict[str, Any] = {"k": 20.0, "v": 3.0, "running": 10.0, "hopping": 70.0, "hopping_beta_guess": 60.0,
                              "dwell": 10, "bound": 6}
#: the hexapod: gait (m/s, deg), rough floor ±h (m), seeds and durations (s), full and quick
HEXAPOD: dict[str, Any] = {"speed": 1.5, "alpha": 10.0, "h": 0.004, "seeds": tuple(range(9)), "quick_seeds": (0,),
                           "duration": 20.0, "quick_duration": 3.0}
#: the hexapod's survival against the floor's height (a reduced sweep; the full one, 20 seeds, is
#: the command of docs/control.md): heights (m), seeds and durations (s), full and quick
HEXAPOD_SURVIVAL: dict[str, Any] = {"heights": (0.01, 0.015), "seeds": tuple(range(4)),
                                    "quick_heights": (0.01,), "quick_seeds": (0, 1), "duration": 20.0,
                                    "quick_duration": 3.0, "controllers": ("export", "deadbeat")}


# --- figures ---------------------------------------------------------------------------------------

def convergence_figure(open_run, closed_run, target, *, title: str = ""):
    """Touchdown angle per stride from a disturbed start, open loop (β = β*) against closed loop,
    with the landing angles below (``*_run``: :class:`rslip.control.Run`, trial 0)."""
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True, constrained_layout=True)
    for run, label, colour in ((open_run, "open loop (β = β*)", "tab:red"), (closed_run, "closed loop", "tab:blue")):
        n = max(int(run.steps[0]), 1)
        k = np.arange(n)
        ax1.plot(k, np.degrees(run.alpha_td[0, :n]), "o-", ms=3, color=colour,
                 label=f"{label}: {int(run.steps[0])} strides, {run.status[0]}")
        ax2.plot(k, np.degrees(run.beta[0, :n]), "o-", ms=3, color=colour)
    ax1.axhline(np.degrees(target.alpha), color="k", lw=0.8, ls="--", label="target α*")
    ax1.set_ylabel("touchdown angle α [deg]")
    ax1.legend()
    ax1.set_title(title or f"α* = {np.degrees(target.alpha):g}°, slope {target.slope:+.3f}")
    ax2.axhline(np.degrees(target.beta), color="k", lw=0.8, ls="--")
    ax2.set_ylabel("landing angle β [deg]")
    ax2.set_xlabel("stride")
    return fig


def survival_runs_figure(open_run, closed_run, *, title: str = ""):
    """Share of trials still running after each stride, open and closed loop."""
    fig, ax = plt.subplots(figsize=(6.5, 4), constrained_layout=True)
    for run, label, colour in ((open_run, "open loop", "tab:red"), (closed_run, "closed loop", "tab:blue")):
        N = run.beta.shape[1]
        alive = [(run.steps >= k).mean() for k in range(N + 1)]
        ax.step(np.arange(N + 1), alive, where="post", color=colour, label=f"{label}: survival {run.survival:.2f}")
    return _share_axes(fig, ax, "stride", "share of trials running", title)


def _share_axes(fig, ax, xlabel: str, ylabel: str, title: str):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_ylim(-0.02, 1.02)
    ax.legend()
    ax.set_title(title)
    return fig


def survival_figure(heights_mm, curves: dict, *, title: str = "",
                    xlabel: str = "terrain height h [mm] (ground under each touchdown uniform in ±h)",
                    ylabel: str = "survival"):
    """Survival (share of trials completing every stride) against the terrain height h (mm);
    ``curves``: label → survival per height."""
    fig, ax = plt.subplots(figsize=(6.5, 4), constrained_layout=True)
    for (label, surv), style in zip(curves.items(), ("o-", "s-", "^-", "v-", "d-")):
        ax.plot(heights_mm, surv, style, label=label)
    ax.axhline(0.5, color="k", lw=0.6, ls=":")
    return _share_axes(fig, ax, xlabel, ylabel, title)


def transition_figure(run, targets, *, title: str = ""):
    """A planned gait transition: touchdown α and β per stride, with the targets'."""
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True, constrained_layout=True)
    n = int(run.steps[0])
    k = np.arange(n)
    for ax, got, want, name in ((ax1, run.alpha_td, [t.alpha for t in targets[:n]], "α"),
                                (ax2, run.beta, [t.beta for t in targets[:n]], "β")):
        ax.plot(k, np.degrees(got[0, :n]), "o-", ms=3, label=f"touchdown {name}" if name == "α" else name)
        ax.step(k, np.degrees(want), where="mid", color="k", ls="--", lw=0.8, label=f"target {name}")
        ax.set_ylabel(f"{name} [deg]")
        ax.legend()
    ax1.set_title(title)
    ax2.set_xlabel("stride")
    return fig


def hexapod_figure(runs: dict, *, title: str = ""):
    """Hexapod runs: body height and forward speed against time, one line per run
    (``runs``: label → a :class:`rslip.hexapod.simulate.HexapodRun`, or anything with its ``t``,
    ``pos`` and ``vel``)."""
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True, constrained_layout=True)
    for label, r in runs.items():
        ax1.plot(r.t, r.pos[:, 2], lw=0.8, label=label)
        ax2.plot(r.t, r.vel[:, 0], lw=0.5, label=label)
    ax1.set_ylabel("body height [m]")
    ax1.legend()
    ax1.set_title(title)
    ax2.set_ylabel("forward speed [m/s]")
    ax2.set_xlabel("t [s]")
    return fig


def trace_figure(open_run, closed, *, title: str = ""):
    """Raw trajectories of the export (``open_run``: a :class:`rslip.hexapod.simulate.HexapodRun`,
    or None) and the closed loop (``closed``: a :class:`rslip.feedback.ControlRun`) on one floor:
    body height, pitch and roll, forward speed against time, and the closed loop's decisions (β
    chosen, the observed α, the re-planned swing's peak hip rate; open markers: fallbacks to the
    nominal stride, crosses: the deadbeat could not reach α* and took the table's nearest β)."""
    fig, axs = plt.subplots(5, 1, figsize=(8, 11), sharex=True, constrained_layout=True)
    runs = ([("export", open_run, "tab:red")] if open_run is not None else []) + [("closed loop", closed.run,
                                                                                  "tab:blue")]
    for label, r, col in runs:
        end = (f", fell at {r.summary['fall_time']:.2f} s" if r.summary.get("fell") else "")
        axs[0].plot(r.t, r.pos[:, 2], lw=0.7, color=col, label=label + end)
        axs[1].plot(r.t, np.degrees(r.pitch), lw=0.7, color=col, label=f"{label}: pitch")
        axs[1].plot(r.t, np.degrees(r.roll), lw=0.7, color=col, ls=":", label=f"{label}: roll")
        axs[2].plot(r.t, r.vel[:, 0], lw=0.5, color=col, label=label)
    dec = closed.decisions
    t = np.array([d["t"] for d in dec])
    beta = np.array([np.nan if d["beta_deg"] is None else d["beta_deg"] for d in dec])
    obs = np.array([np.nan if d["observed_alpha_deg"] is None else d["observed_alpha_deg"] for d in dec])
    fb = np.array([d["fallback"] for d in dec], dtype=bool)
    table = np.isclose(beta, np.round(beta), atol=1e-9)     # an integer β: the table's nearest (target unreached)
    rate = np.array([d.get("swing_peak_rate_deg_s", np.nan) for d in dec])
    axs[3].plot(t[~fb], beta[~fb], "o", ms=3, color="tab:blue", label="β chosen")
    axs[3].plot(t[fb], beta[fb], "o", ms=5, mfc="none", color="k", label="fallback to the nominal stride")
    axs[3].plot(t[table & ~fb], beta[table & ~fb], "x", ms=6, color="tab:orange", label="α* unreachable: table's β")
    axs[3].plot(t, obs, ".", ms=4, color="tab:green", label="observed α")
    axs[4].semilogy(t, rate, "o", ms=3, color="tab:blue", label="re-planned swing's peak hip rate")
    axs[4].axhline(math.degrees(FB.peak_hip_rate(closed.gait)), color="tab:red", lw=0.8,
                   label="the export's peak hip rate")
    axs[0].set_ylabel("body height [m]")
    axs[1].set_ylabel("attitude [deg]")
    axs[2].set_ylabel("forward speed [m/s]")
    axs[3].set_ylabel("angle [deg]")
    axs[4].set_ylabel("hip rate [deg/s]")
    axs[4].set_xlabel("t [s]")
    for ax in axs:
        ax.legend(fontsize=7, loc="best")
    axs[0].set_title(title)
    if closed.run.summary.get("fell") and closed.run.t.size:   # the closed loop's run, and a little after
        axs[0].set_xlim(0, closed.run.t[-1] + 0.5)
    return fig


# --- the report section --------------------------------------------------------------------------

def _half_survival(f, lo: float, hi: float, iterations: int) -> float:
    """The h in [lo, hi] where the decreasing survival f(h) crosses 0.5, by bisection."""
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) >= 0.5 else (lo, mid)
    return 0.5 * (lo + hi)


def _deadbeat_rows(sec: Section, out: Path, model, rob) -> None:
    d = DEADBEAT
    t = C.target_gait(model, rob, d["speed"], math.radians(d["alpha"]))
    a0 = math.radians(d["alpha0"])
    runs = {k: C.run(model, rob, t, C.Policy(k), alpha0=a0, strides=d["strides"])
            for k in ("deadbeat", "open", "linear")}
    cl, op, li = runs["deadbeat"], runs["open"], runs["linear"]
    dev = float(np.max(np.abs(np.degrees(cl.alpha_td[0, 1:]) - d["alpha"])))
    sec.rows.append(Row(f"{d['speed']:g} m/s, α* = {d['alpha']:g}° (slope {t.slope:+.3f}): deadbeat from α0 = "
                        f"{d['alpha0']:g}°, max |α − α*| from stride 2 on, {d['strides']} strides",
                        f"< {d['tol_deg']:g} (issue 11)", f"{dev:.1e}", "deg",
                        cl.status == (Status.OK,) and dev < d["tol_deg"],
                        f"{int(cl.steps[0])} strides, {cl.status[0]}"))
    n = int(op.steps[0])
    sec.rows.append(Row("same start, open loop (β = β*)", "leaves the gait", f"{n} strides", "", n < d["strides"],
                        f"ends {op.status[0]}; α {math.degrees(op.alpha_td[0, 0]):.1f}° → "
                        f"{math.degrees(op.alpha_td[0, max(n - 1, 0)]):.1f}°"))
    sec.rows.append(Row(f"same start, linear policy K = −f_α/f_β = {t.deadbeat_gain:+.4f}", "converges",
                        f"{abs(math.degrees(li.alpha_td[0, -1]) - d['alpha']):.1e}", "deg", li.status == (Status.OK,),
                        f"|α − α*| at stride {d['strides']}"))
    sec.figures += save(convergence_figure(op, cl, t, title=f"robot {d['speed']:g} m/s, α* = {d['alpha']:g}°: "
                                                            "open loop vs deadbeat"), out / "control_convergence")


def _terrain_chunk(model_name: str, robot_name: str, target: C.Target, trials: int, strides: int, h: float,
                   seed: int, policy: str, terrain: str) -> dict:
    """One survival run of :func:`_terrain_rows` as a sweep chunk: the template on the batched
    engine's plant about ``target`` over ``C.rough_ground(trials, strides, h, seed=seed)`` under
    the open loop (``policy="open"``) or the engine's deadbeat (``"deadbeat"``; its table
    searched within :data:`rslip.control.DEADBEAT_WINDOW` of β* first, the whole table's β); its
    survival and each trial's status code."""
    model = load(model_name)
    rob = Params.from_robot(model, robot(robot_name))
    pol = C.Policy("open") if policy == "open" else C.Policy("deadbeat", accurate=False, window=C.DEADBEAT_WINDOW)
    G = C.rough_ground(trials, strides, h, seed=seed)
    r = C.run(model, rob, target, pol, strides=strides, trials=trials, ground=G, terrain=terrain, plant="engine")
    return {"survival": np.asarray(r.survival), "status": np.array([int(x) for x in r.status])}


def _half_chunk(model_name: str, robot_name: str, target: C.Target, trials: int, strides: int, h_max: float,
                seed: int, iterations: int) -> dict:
    """The bisection of :func:`_terrain_rows` as a sweep chunk (sequential in itself, beside the
    other runs): the terrain height in [0, ``h_max``] where the open loop survives half the trials."""
    def open_survival(h):   # the open loop's run of _terrain_chunk (it observes nothing: "seen" is C.run's default)
        run = _terrain_chunk(model_name, robot_name, target, trials, strides, h, seed, "open", "seen")
        return float(run["survival"])

    return {"h_half": np.asarray(_half_survival(open_survival, 0.0, h_max, iterations))}


def _terrain_rows(sec: Section, out: Path, model, rob, quick: bool) -> None:
    d = TERRAIN
    t = C.target_gait(model, rob, d["speed"], math.radians(d["alpha"]))
    trials, strides = d["quick"] if quick else d["full"]
    runs = [("open", "seen"), ("deadbeat", "seen"), ("deadbeat", "blind")]
    hs = [0.002, 0.005, 0.01] if quick else [0.001, 0.002, 0.003, 0.005, 0.01, 0.015]
    jobs = list(dict.fromkeys([(d["h"], *r) for r in runs] + [(h, *r) for h in hs for r in runs]))
    # the independent runs and the (sequential) bisection in worker processes on every core,
    # about the target gait computed once here
    chunks = [sweep.Chunk(0, _half_chunk, (model.name, ROBOT, t, trials, strides, d["h"], d["seed"],
                                           6 if quick else 9))]
    chunks += [sweep.Chunk(1 + i, _terrain_chunk, (model.name, ROBOT, t, trials, strides, h, d["seed"], pol, terrain))
               for i, (h, pol, terrain) in enumerate(jobs)]
    res = sweep.run(chunks, progress=False, desc="terrain runs")
    h_half = float(res[0]["h_half"])
    by = {job: r for job, r in zip(jobs, res[1:])}

    def survival(h, policy, terrain="seen"):
        return float(by[(h, policy, terrain)]["survival"])

    op_status = [str(Status(int(c))) for c in by[(d["h"], "open", "seen")]["status"]]
    seen, blind, op = survival(d["h"], "deadbeat"), survival(d["h"], "deadbeat", "blind"), survival(d["h"], "open")
    sec.rows.append(Row(f"{d['speed']:g} m/s, α* = {d['alpha']:g}°, h = {100 * d['h']:g} cm, {trials} trials of "
                        f"{strides} strides: closed-loop survival (next foothold perceived)",
                        f"≥ {d['survival']:g} (issue 11)", f"{seen:.2f}", "",
                        seen >= d["survival"] and seen > op,
                        f"open loop {op:.2f} ({dict(Counter(op_status))}); blind closed loop {blind:.2f}"))

    apex = (t.v * math.sin(t.alpha)) ** 2 / (2 * rob.gravity)
    sec.rows.append(Row("terrain height where the open loop survives half the trials", "", f"{1000 * h_half:.2f}",
                        "mm", None, f"bisection, seed {d['seed']}; the gait's flight apex is {1000 * apex:.1f} mm "
                                    "above its touchdown height"))
    curves = {"open loop (β = β*)": [survival(h, "open") for h in hs],
              "closed loop, foothold perceived": [survival(h, "deadbeat") for h in hs],
              "closed loop, blind": [survival(h, "deadbeat", "blind") for h in hs]}
    sec.figures += save(survival_figure([1000 * h for h in hs], curves, title=f"{d['speed']:g} m/s, α* = "
                                        f"{d['alpha']:g}°: {trials} trials of {strides} strides"),
                        out / "control_survival")


def _transition_rows(sec: Section, out: Path, model) -> None:
    d = TRANSITION
    prm = Params.dimensionless(model, figure_k=d["k"])
    A = C.target_gait(model, prm, d["v"], math.radians(d["running"]))
    B = C.target_at_energy(model, prm, A.energy, math.radians(d["hopping"]),
                           beta_guess=math.radians(d["hopping_beta_guess"]))
    n = d["dwell"]
    plan = [A] * 3 + [B] * n + [A] * n
    tr = C.run(model, prm, A, C.Policy("deadbeat"), strides=len(plan), targets=plan)
    obs = np.degrees(tr.observed[0])  # obs[k]: observed at target k's height (B's for k = 3 … n + 2)
    on_b = next((k - 3 for k in range(3, n + 3) if np.all(np.abs(obs[k:n + 3] - d["hopping"]) < 1e-6)), None)
    on_a = next((k - n - 3 for k in range(n + 3, len(plan) + 1) if np.all(np.abs(obs[k:] - d["running"]) < 1e-6)),
                None)
    ok = tr.status == (Status.OK,)
    sec.rows.append(Row(f"R-SLIP k̃10% = {d['k']:g}, ṽ = {d['v']:g}: running (α = {d['running']:g}°) → hopping "
                        f"(α = {d['hopping']:g}°) at one energy, strides to reach it", f"≤ {d['bound']} (stated)",
                        f"{on_b}", "strides", ok and on_b is not None and on_b <= d["bound"],
                        f"β* {math.degrees(A.beta):.2f}° → {math.degrees(B.beta):.2f}° (ṽ {B.v:.4f}); all "
                        f"{int(tr.steps[0])} strides {'ok' if ok else tr.status[0]}"))
    sec.rows.append(Row("hopping → running, strides to reach it", f"≤ {d['bound']} (stated)", f"{on_a}", "strides",
                        ok and on_a is not None and on_a <= d["bound"], "within 1e-6° of the target from then on"))
    sec.figures += save(transition_figure(tr, plan, title=f"k̃10% = {d['k']:g}, the energy of ṽ = {d['v']:g} at "
                                          f"α = {d['running']:g}°: {d['running']:g}° → {d['hopping']:g}° → "
                                          f"{d['running']:g}°"), out / "control_transition")


#: summary keys of a hexapod run carried back from a worker (:func:`_hexapod_chunk`)
_RUN_KEYS = ("fell", "fall_time", "left_floor", "left_floor_time", "mean_speed", "model_speed", "speed_ratio",
             "flight_share", "model_flight_share", "pitch_std_deg", "roll_std_deg")


def _hexapod_chunk(model_name: str, robot_name: str, speed: float, alpha: float, duration: float, terrain: float,
                   seed: int, trace: bool) -> dict:
    """One :func:`rslip.feedback.run_pair` (open loop and closed loop on one floor) as a sweep chunk:
    each run's summary numbers (``open_<key>``, ``closed_<key>``, 0-d arrays) and with ``trace``
    its time, body position and velocity (``<loop>_t``, ``_pos``, ``_vel``; s, m, m/s)."""
    pair = FB.run_pair(load(model_name), robot(robot_name), speed, alpha, duration=duration, terrain=terrain,
                       seed=seed)
    assert pair.open_loop is not None  # run_pair runs the open loop by default
    out = {}
    for k, run in (("open", pair.open_loop), ("closed", pair.closed_loop.run)):
        out.update({f"{k}_{key}": np.asarray(float(run.summary[key])) for key in _RUN_KEYS})
        if trace:
            out.update({f"{k}_t": run.t, f"{k}_pos": run.pos, f"{k}_vel": run.vel})
    return out


def _summary_of(res: dict, loop: str) -> dict:
    s: dict[str, Any] = {key: float(res[f"{loop}_{key}"]) for key in _RUN_KEYS}
    s["fell"], s["left_floor"] = bool(s["fell"]), bool(s["left_floor"])
    return s


def _hexapod_rows(sec: Section, out: Path, model, quick: bool) -> None:
    d = HEXAPOD
    dur = d["quick_duration"] if quick else d["duration"]
    gait = (d["speed"], math.radians(d["alpha"]))
    seeds = d["quick_seeds"] if quick else d["seeds"]
    # the flat pair and one pair per seed, independent: in worker processes on every core
    chunks = [sweep.Chunk(0, _hexapod_chunk, (model.name, ROBOT, *gait, dur, 0.0, 0, False))]
    chunks += [sweep.Chunk(1 + i, _hexapod_chunk, (model.name, ROBOT, *gait, dur, d["h"], sd, i == 0))
               for i, sd in enumerate(seeds)]
    res = sweep.run(chunks, progress=False, desc="hexapod runs")
    c, o = _summary_of(res[0], "closed"), _summary_of(res[0], "open")
    share, share_std = PAPER_FLIGHT_SHARE["robot"]
    sec.rows.append(Row(f"hexapod {d['speed']:g} m/s, α = {d['alpha']:g}°, flat floor, {dur:g} s: closed loop "
                        "runs without a fall", "yes", "no" if c["fell"] else "yes", "", not c["fell"],
                        f"open loop: {'fell' if o['fell'] else 'no fall'}"))
    sec.rows.append(Row("  hexapod closed loop on the flat floor: speed ratio, flight share",
                        f"1 ± 0.05; table 4's robots {share} ± {share_std}",
                        f"{c['speed_ratio']:.3f}, {c['flight_share']:.3f}", "",
                        abs(c["flight_share"] - share) <= 2 * share_std and abs(c["speed_ratio"] - 1) < 0.05,
                        f"{c['mean_speed']:.3f} m/s (model {c['model_speed']:.3f}), model share "
                        f"{c['model_flight_share']:.3f}; open loop {o['mean_speed']:.3f} m/s, {o['flight_share']:.3f}; "
                        f"pitch/roll std {c['pitch_std_deg']:.2f}°/{c['roll_std_deg']:.2f}°"))
    ends: dict[str, list[str | None]] = {"open": [], "closed": []}   # None: ran the whole run on the floor
    for r in res[1:]:
        for k in ("open", "closed"):
            s = _summary_of(r, k)
            ends[k].append(f"{s['fall_time']:.1f} s" if s["fell"] else
                           f"left the floor at {s['left_floor_time']:.1f} s" if s["left_floor"] else None)
    first = res[1]
    shown = {f"{label}, seed {seeds[0]}": SimpleNamespace(t=first[f"{k}_t"], pos=first[f"{k}_pos"],
                                                          vel=first[f"{k}_vel"])
             for k, label in (("open", "open loop"), ("closed", "closed loop"))}
    fmt = lambda xs: ", ".join("—" if x is None else x for x in xs)  # noqa: E731
    n_o, n_c = (sum(x is None for x in ends[k]) for k in ("open", "closed"))
    only_closed = [sd for sd, a, b in zip(seeds, ends["open"], ends["closed"]) if a is not None and b is None]
    left = sum(x is not None and x.startswith("left") for k in ends for x in ends[k])
    sec.rows.append(Row(f"hexapod on a rough floor ±{1000 * d['h']:g} mm (0.1 m grid), {dur:g} s, seeds "
                        f"{seeds[0]}–{seeds[-1]}: runs without a fall, closed loop (open loop)",
                        "all, where the export falls (issue 11)", f"{n_c} of {len(seeds)} ({n_o} of {len(seeds)})", "",
                        n_c == len(seeds) and n_c > n_o,
                        f"falls per seed, closed: {fmt(ends['closed'])}; open: {fmt(ends['open'])} (— no fall); "
                        f"the closed loop survives where the export falls on seeds {only_closed or 'none'}; "
                        f"runs that left the floor: {left}"))
    sec.figures += save(hexapod_figure(shown, title=f"hexapod {d['speed']:g} m/s, α = {d['alpha']:g}°, floor "
                                                    f"±{1000 * d['h']:g} mm"), out / "control_hexapod")


def _survival_rows(sec: Section, out: Path, quick: bool) -> None:
    from rslip import survival as S
    d, g = HEXAPOD_SURVIVAL, HEXAPOD
    hs, seeds = (d["quick_heights"], d["quick_seeds"]) if quick else (d["heights"], d["seeds"])
    dur = d["quick_duration"] if quick else d["duration"]
    res = S.survival(hs, seeds, model=RSLIP, speed=g["speed"], alpha=math.radians(g["alpha"]), duration=dur,
                     controllers=d["controllers"], progress=False)
    js = res.to_dict()["controllers"]
    for i, h in enumerate(res.heights):
        cells = {c: js[c]["rows"][i] for c in d["controllers"]}
        ex, db = cells["export"], cells["deadbeat"]
        sec.rows.append(Row(f"hexapod survival over {dur:g} s at ±{1000 * h:g} mm, seeds {seeds[0]}–{seeds[-1]}: "
                            "closed loop (deadbeat, template map), export",
                            "reported (issue 17 asks closed ≥ export of the identified map)",
                            f"{db['survived']} of {db['n']}, {ex['survived']} of {ex['n']}", "", None,
                            "fall times, closed: " + (", ".join(f"{t:.2f}" for t in db["fall_times"]) or "—")
                            + "; export: " + (", ".join(f"{t:.2f}" for t in ex["fall_times"]) or "—")
                            + f"; left the floor: {db['left_floor']}, {ex['left_floor']}; the 20-seed sweep: "
                              "docs/control.md"))
    sec.figures += save(survival_figure(1000 * res.heights, {S.CONTROLLERS[c].description: res.fraction(c)
                                                             for c in d["controllers"]},
                                        title=f"hexapod {g['speed']:g} m/s, α = {g['alpha']:g}°, {dur:g} s, seeds "
                                              f"{seeds[0]}–{seeds[-1]}",
                                        xlabel="floor height h [mm] (height-field nodes uniform in ±h)",
                                        ylabel=f"share of runs surviving {dur:g} s"), out / "control_hexapod_survival")


def section_control(out: Path, quick: bool) -> Section:
    """Landing-angle control: deadbeat on an unstable gait, rough terrain, a gait transition, the hexapod."""
    sec = Section("Template-based closed-loop control (beyond the paper: its sections 6 and 8 propose it)",
                  "rslip control --robot rhex2014 --speed 1 --target-alpha 20 --alpha0 25 --json; "
                  "rslip control --robot rhex2014 --speed 1.5 --target-alpha 10 --strides 100 --terrain 0.01 "
                  "--trials 50 --seed 1 --json; rslip control-hexapod --speed 1.5 --alpha 10 --terrain 0.004 "
                  "--seed S --json; rslip survival-hexapod --heights 0.01,0.015 --seeds 0-3 --json")
    model, rob = load(RSLIP), Params.from_robot(load(RSLIP), robot(ROBOT))
    _deadbeat_rows(sec, out, model, rob)
    _terrain_rows(sec, out, model, rob, quick)
    _transition_rows(sec, out, model)
    _hexapod_rows(sec, out, model, quick)
    _survival_rows(sec, out, quick)
    sec.text = ("The policy observes the touchdown state at the target's touchdown height h* above the ground; "
                "the deadbeat β makes the next observed α equal α* on flat ground (engine table, regula falsi, "
                "Newton on the accurate stride with the exact dα'/dβ of the stance's variational equations). On "
                "rough terrain the perceiving closed loop knows the next foothold's height; blind, it cannot clear "
                "a rise of the ground above the flight's apex, like the open loop. Terrain rows use the batched "
                "engine as the plant (the accurate stride gives the same survival: `python -m pytest -m slow "
                "tests/test_control.py`). The plant judges each stride against its real next touchdown "
                "(touchdown_height(β_{i+1}) above the next foothold). The hexapod's rough floor is 6 m wide and "
                "2.5 times the run long; a run that reaches its edge is reported as left_floor, not as a fall (the "
                "1 m floor of before was left near 14 s, which counted as falls). With it, neither the closed loop "
                "nor the export falls at ±4 mm, so the rough-floor row's acceptance (the closed loop survives where "
                "the export falls) cannot be shown there. The robot's own α at β* differs from the template's "
                "(the flat-floor row above), so each one-stride correction acts on a mismatched map "
                "(docs/control.md). The survival rows run 4 seeds; the 20-seed sweeps and the export's h½ are in "
                "docs/control.md (\"Survival against the floor's height\", \"Struck strides\"); the closed loop's "
                "re-planned swing is rate-limited and its placeholder swing timed to the robot's predicted flight "
                "(without the limit it whipped the legs at up to 110,000°/s and fell on every ±1 cm seed).")
    return sec


#: the report sections of this module
SECTIONS = (section_control,)
