"""Section 7 ('template and anchor'): the simulated hexapod beside the paper's robot.

The paper's constants of section 7 are in :mod:`rslip.paper.constants`; here our acceptance
thresholds (:data:`ACCEPT`);
figures 12 and 13 (:func:`figure12`, :func:`figure13`: compute, draw and save, returning the
files) and the report sections of ``rslip reproduce`` (:data:`SECTIONS`, each
``(out: Path, quick: bool) -> Section``).

Units: SI (s, m/s, N, rad/s); gait angles in degrees where the name says so.
"""
from __future__ import annotations

import math
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rslip.accurate import Trajectory, trajectory
from rslip.export import Gait, export_gait, write_gait
from rslip.hexapod.design import HexapodSpec
from rslip.hexapod.simulate import HexapodRun, simulate
from rslip.hexapod.stats import period_profiles
from rslip.model import load
from rslip.paper.constants import FIGURE13, GAITS, PAPER_FLIGHT_SHARE, PAPER_PERIODS, PAPER_TABLE4, ROBOT, RSLIP, SLIP
from rslip.paper.report import Row, Section
from rslip.plots import plt, save
from rslip.robot import robot

#: acceptance thresholds of the simulated gait
ACCEPT = {"periods_with_flight": 0.9, "flight_share_diff": 0.05, "speed_ratio": 0.85, "pitch_std_deg": 5.0}
#: the paper's template on the robot
TEMPLATE = RSLIP
#: simulated seconds per gait: full and quick
DURATION, QUICK_DURATION = 5.0, 1.5


@dataclass
class AnchorRun:
    """One gait pushed onto the simulated robot: the exported gait, the run and the model's stride."""

    gait: Gait
    run: HexapodRun
    model: Trajectory

    @property
    def label(self) -> str:
        return f"v = {self.gait.speed:g} m/s, α = {math.degrees(self.gait.alpha):g}°"


def run_gait(speed: float, alpha_deg: float, *, template: str = TEMPLATE, duration: float = DURATION,
             folder: Path | None = None, robot_name: str = ROBOT, spec: HexapodSpec = HexapodSpec()) -> AnchorRun:
    """Export the gait (CSV + sidecar in ``folder``, else a temporary one), simulate it for
    ``duration`` s and take the model's stride for comparison."""
    model, rob = load(template), robot(robot_name)
    gait = export_gait(model, rob, speed, math.radians(alpha_deg), cycles=max(1, math.ceil(duration / (2 * 0.17)) + 1))
    with tempfile.TemporaryDirectory() as tmp:
        base = Path(folder) if folder is not None else Path(tmp)
        csv = base / f"gait_{template}_{speed:g}_{alpha_deg:g}.csv"
        write_gait(gait, csv)
        run = simulate(csv, duration, spec=spec)
    stride = trajectory(model, gait.params, speed, gait.alpha, gait.beta, strides=1, samples=300)
    return AnchorRun(gait, run, stride)


def stance_profile(gait: Gait, samples: int = 200):
    """The commanded hip rate over one stance: (u/T_s, q̇ [rad/s]), each shape (samples,)."""
    u = np.linspace(0.0, gait.stance_time, samples)
    _, qd = gait.leg(u)
    return u / gait.stance_time, qd


def buehler_profile(gait: Gait, samples: int = 200):
    """A Buehler clock with the same stance sweep and stance time as ``gait``: a constant rate
    (u/T_s, q̇ [rad/s])."""
    sweep = float(gait.leg(0.0)[0][0] - gait.leg(gait.stance_time)[0][0])
    return np.linspace(0.0, 1.0, samples), np.full(samples, -sweep / gait.stance_time)


# --- drawing ----------------------------------------------------------------------------------

def draw_figure12(results):
    """Figure 12: v_x, v_z, f_x, f_z of the simulated robot (mean, ± std band over model
    periods) and the model (dashed) against time normalised to one model period; one column
    per gait. ``results``: a sequence of :class:`AnchorRun`. Returns the matplotlib figure."""
    n = len(results)
    fig, axes = plt.subplots(4, n, figsize=(3.0 * n + 0.6, 8.5), sharex=True, squeeze=False, constrained_layout=True)
    names = (("$v_x$ [m/s]", "xd", 0), ("$v_z$ [m/s]", "zd", 1), ("$f_x$ [N]", "fx", 2), ("$f_z$ [N]", "fz", 3))
    for c, res in enumerate(results):
        T = res.gait.period
        s, mean, std, count = period_profiles(res.run, T)
        mt = res.model.t / T
        for r, (ylabel, key, i) in enumerate(names):
            ax = axes[r, c]
            ax.fill_between(s, mean[i] - std[i], mean[i] + std[i], color="tab:blue", alpha=0.25, lw=0)
            ax.plot(s, mean[i], color="tab:blue", label=f"simulated robot (n = {count})")
            ax.plot(mt, getattr(res.model, key), "--", color="tab:red", label=f"{res.gait.model.label} model")
            ax.axhline(0.0, color="k", lw=0.5)
            if c == 0:
                ax.set_ylabel(ylabel)
            if r == 0:
                ax.set_title(f"({'abcde'[c] if c < 5 else c}) {res.label}\nT = {T:.3f} s", fontsize=9)
            if r == 3:
                ax.set_xlabel("t / T")
        if c == 0:
            axes[0, 0].legend(fontsize=7, loc="lower left")
    fig.suptitle("Figure 12: simulated hexapod vs. the model over one model period (mean ± std)", fontsize=10)
    return fig


def draw_figure13(pairs):
    """Figure 13: stance-phase leg-driving profiles. ``pairs``: a sequence of (R-SLIP gait, SLIP
    gait) at one condition each; one panel per pair, with the R-SLIP's, the SLIP's and a Buehler
    clock's hip angular speed (the clock has the R-SLIP's stance sweep and time) against
    normalised stance time. Returns the matplotlib figure."""
    n = len(pairs)
    fig, axes = plt.subplots(1, n, figsize=(5.0 * n, 3.8), squeeze=False, constrained_layout=True)
    for c, (rg, sg) in enumerate(pairs):
        ax = axes[0, c]
        for g, colour in ((rg, "tab:red"), (sg, "tab:blue")):
            s, qd = stance_profile(g)
            ax.plot(s, -qd, color=colour, label=f"{g.model.label} (stance {g.stance_time:.3f} s)")
        s, qd = buehler_profile(rg)
        ax.plot(s, -qd, "--", color="k", label=f"Buehler clock ({rg.model.label} sweep and time)")
        ax.set_xlabel("normalised stance time")
        ax.set_ylabel("hip angular speed −q̇ [rad/s]")
        ax.set_ylim(bottom=0)
        ax.set_title(f"({'ab'[c] if c < 2 else c}) v = {rg.speed:g} m/s, α = {math.degrees(rg.alpha):g}°", fontsize=10)
        ax.legend(fontsize=8)
    fig.suptitle("Figure 13: stance leg-driving profiles (legs turn forward: q decreases)", fontsize=10)
    return fig


# --- the figures' data and files ------------------------------------------------------------------

def gait_runs(duration: float, *, template: str = TEMPLATE, gaits=GAITS) -> list[AnchorRun]:
    """Section 7's gaits of ``template`` on the simulated robot, ``duration`` s each."""
    return [run_gait(v, a, template=template, duration=duration) for v, a in gaits]


def figure13_pairs() -> list[tuple[Gait, Gait]]:
    """(R-SLIP gait, SLIP gait) on the paper's robot at each condition of :data:`FIGURE13`."""
    rob, rs, sl = robot(ROBOT), load(TEMPLATE), load(SLIP)
    return [(export_gait(rs, rob, v, math.radians(a), cycles=1), export_gait(sl, rob, v, math.radians(a), cycles=1))
            for (v, a), _ in FIGURE13]


def _save(fig, out: Path, stem: str) -> list[str]:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    return save(fig, out / stem)


def _options(figure: str, kw: dict, allowed: tuple[str, ...]) -> dict:
    """The given (non-None) options of a figure; ValueError naming any it does not take."""
    given = {k: v for k, v in kw.items() if v is not None}
    extra = sorted(set(given) - set(allowed))
    if extra:
        takes = f"it takes only {', '.join(allowed)}" if allowed else "it takes none"
        raise ValueError(f"figure {figure} has no option {', '.join(extra)} ({takes})")
    return given


def figure12(out: Path, **kw) -> list[str]:
    """Figure 12 into ``out`` (PNG and PDF): the five gaits on the simulated hexapod.

    Options: ``quick`` (1.5 s per gait instead of 5), ``duration`` (s per gait). None values are
    ignored; any other option is a ValueError naming it. Returns the written files.
    """
    opts = _options("12", kw, ("quick", "duration"))
    duration = opts.get("duration", QUICK_DURATION if opts.get("quick") else DURATION)
    return _save(draw_figure12(gait_runs(duration)), out, "figure12")


def figure13(out: Path, **kw) -> list[str]:
    """Figure 13 into ``out`` (PNG and PDF). Options: ``quick`` (no effect: the figure has no
    grid); None values are ignored; any other option is a ValueError naming it (figure 13 has
    no ``step``). Returns the written files."""
    _options("13", kw, ("quick",))
    return _save(draw_figure13(figure13_pairs()), out, "figure13")


# --- report sections ---------------------------------------------------------------------------

def _fmt(x, spec=".3f"):
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, spec)


def acceptance(summary: dict) -> dict:
    """The acceptance checks of a simulated gait: name → (holds, text)."""
    s = summary
    d = abs(s["flight_share"] - s["model_flight_share"])
    pwf = s["periods_with_flight"]
    return {
        "no fall": (not s["fell"], "fell" if s["fell"] else "no fall"),
        "periods with a flight phase ≥ 0.9": (pwf is not None and math.isfinite(pwf)
                                              and pwf >= ACCEPT["periods_with_flight"], _fmt(pwf)),
        "|flight share − model's| ≤ 0.05": (d <= ACCEPT["flight_share_diff"], f"{d:.3f}"),
        "mean speed ≥ 85% of the model's": (s["speed_ratio"] >= ACCEPT["speed_ratio"],
                                            f"{100 * s['speed_ratio']:.1f}%"),
        "pitch std < 5°": (s["pitch_std_deg"] < ACCEPT["pitch_std_deg"], f"{s['pitch_std_deg']:.2f}°"),
    }


def _table(runs) -> str:
    head = ("| template | v [m/s] | α [°] | fell | mean speed | model speed | flight share | model flight share | "
            "periods with flight | pitch mean ± std [°] | roll mean ± std [°] | wall [s] |")
    lines = [head, "|" + "---|" * 12]
    for res in runs:
        s = res.run.summary
        lines.append(f"| {res.gait.model.name} | {res.gait.speed:g} | {math.degrees(res.gait.alpha):g} | {s['fell']} | "
                     f"{_fmt(s['mean_speed'])} | {_fmt(s['model_speed'])} | {_fmt(s['flight_share'])} | "
                     f"{_fmt(s['model_flight_share'])} | {_fmt(s['periods_with_flight'], '.2f')} | "
                     f"{s['pitch_mean_deg']:+.2f} ± {s['pitch_std_deg']:.2f} | "
                     f"{s['roll_mean_deg']:+.2f} ± {s['roll_std_deg']:.2f} | {s['wall_time']:.1f} |")
    return "\n".join(lines)


def _acceptance_rows(sec: Section, summary: dict, prefix: str, note: str = "") -> None:
    for name, (ok, text) in acceptance(summary).items():
        sec.rows.append(Row(f"{prefix}: {name}", "-", text, "", ok, note))


def section7_gaits(out: Path, quick: bool) -> Section:
    """The five gaits of section 7 on the simulated hexapod: table 4, flight share, figure 12."""
    duration = QUICK_DURATION if quick else DURATION
    sec = Section("Section 7: the five R-SLIP gaits on a simulated RHex-style hexapod (table 4, figure 12)",
                  f"rslip export --robot {ROBOT} --speed 1.5 --alpha 10 --out gait.csv && "
                  f"rslip hexapod gait.csv --duration {duration:g} --json (and the other four gaits)")
    runs = gait_runs(duration)
    for (v, a), res, T_paper, tab in zip(GAITS, runs, PAPER_PERIODS, PAPER_TABLE4):
        s = res.run.summary
        g = f"v = {v:g} m/s, α = {a:g}°"
        d = abs(res.gait.period - T_paper) / T_paper
        sec.rows.append(Row(f"{g}: model period", f"{T_paper:.3f}", f"{res.gait.period:.3f}", "s", d < 0.05,
                            f"{100 * d:.1f}% off; β = {math.degrees(res.gait.beta):.2f}° ({res.gait.choice})"))
        for name, paper, ours in (("roll mean", tab[0], s["roll_mean_deg"]),
                                  ("roll std", tab[1], s["roll_std_deg"]),
                                  ("pitch mean", tab[2], s["pitch_mean_deg"]),
                                  ("pitch std", tab[3], s["pitch_std_deg"])):
            holds = abs(ours) < 0.6 if name.endswith("mean") else ours < 2.2
            sec.rows.append(Row(f"{g}: {name} (table 4)", f"{paper:+.2f}", f"{ours:+.2f}", "deg", holds,
                                "paper's bound: |mean| < 0.6°, std < 2.2°"))
        fs, mfs = s["flight_share"], s["model_flight_share"]
        robot_fs = PAPER_FLIGHT_SHARE["robot"]
        sec.rows.append(Row(f"{g}: flight share (robot)", f"{robot_fs[0]} ± {robot_fs[1]} (all runs)", f"{fs:.3f}", "",
                            abs(fs - robot_fs[0]) <= 2 * robot_fs[1], f"model's {mfs:.3f}; periods with flight "
                                                                     f"{_fmt(s['periods_with_flight'], '.2f')}"))
        sec.rows.append(Row(f"{g}: mean speed", "model's at low speed, ≈ 0.1 m/s below at higher (slippage)",
                            f"{s['mean_speed']:.3f}", "m/s", None,
                            f"model {s['model_speed']:.3f} m/s ({100 * s['speed_ratio']:.1f}%); no slip at friction "
                            f"{HexapodSpec().friction:g} in the simulation"))
    for who, key in (("model", "model_flight_share"), ("robot", "flight_share")):
        shares = np.array([r.run.summary[key] for r in runs])
        mean, std = PAPER_FLIGHT_SHARE[who]
        sec.rows.append(Row(f"flight share over the five gaits, {who}", f"{mean} ± {std}",
                            f"{shares.mean():.3f} ± {shares.std():.3f}", "", abs(shares.mean() - mean) < std))
    ref = runs[GAITS.index((1.5, 10.0))]
    _acceptance_rows(sec, ref.run.summary, f"acceptance at 1.5 m/s, α = 10°, {duration:g} s")
    sec.figures += _save(draw_figure12(runs), out, "figure12")
    sec.text = (f"Simulated for {duration:g} s each (MuJoCo, {ref.run.summary['timestep'] * 1e3:.3g} ms step), "
                "open-loop on the exported hip commands, statistics after the first two model periods. Flight share = "
                "time share with no leg on the floor (the paper: force plates, zero vertical force). The simulated "
                "body is far steadier than the robot of table 4 (pitch and roll stds of tenths of a degree against "
                "1-2°): identical legs, "
                "flat rigid floor, exact timing, no slip.\n\n" + _table(runs))
    return sec


def section7_slip_template(out: Path, quick: bool) -> Section:
    """The SLIP template's gaits on the same simulated robot (the paper: walking, no flight, pitching)."""
    duration = QUICK_DURATION if quick else DURATION
    gaits = ((1.5, 10.0),) if quick else GAITS
    sec = Section("Section 7: the SLIP template on the simulated hexapod",
                  f"rslip export --robot {ROBOT} --speed 1.5 --alpha 10 --model {SLIP} --out slip.csv && "
                  f"rslip hexapod slip.csv --duration {duration:g} --json")
    runs = gait_runs(duration, template=SLIP, gaits=gaits)
    for (v, a), res in zip(gaits, runs):
        s = res.run.summary
        g = f"v = {v:g} m/s, α = {a:g}°"
        sec.rows.append(Row(f"SLIP template, {g}: flight share", "0 (walking: no moment with all legs in the air)",
                            f"{s['flight_share']:.3f}", "", s["flight_share"] < 0.02,
                            f"SLIP model's {s['model_flight_share']:.3f}; fell: {s['fell']}"))
        sec.rows.append(Row(f"SLIP template, {g}: pitch std", "considerable pitch variation",
                            f"{s['pitch_std_deg']:.2f}", "deg", None, f"pitch mean {s['pitch_mean_deg']:+.2f}°, "
                            f"roll {s['roll_mean_deg']:+.2f} ± {s['roll_std_deg']:.2f}°"))
        sec.rows.append(Row(f"SLIP template, {g}: mean speed", "-", f"{s['mean_speed']:.3f}", "m/s", None,
                            f"SLIP model {s['model_speed']:.3f} m/s ({100 * s['speed_ratio']:.1f}%)"))
    res = runs[gaits.index((1.5, 10.0))]
    _acceptance_rows(sec, res.run.summary, f"SLIP template at 1.5 m/s, α = 10°, {duration:g} s",
                     "the R-SLIP acceptance checks, applied to the SLIP template")
    sec.text = ("The SLIP gait (l0 = 2r, k = k10%) at the same speed and α, played on the same R-SLIP legs: the hip "
                "follows the SLIP leg angle one to one from the touchdown angle of equal touchdown geometry "
                "(β_SLIP = π/4 + β_R/2); see rslip.export.\n\n" + _table(runs))
    return sec


def section7_figure13(out: Path, quick: bool) -> Section:
    """Figure 13: stance leg-driving profiles of the R-SLIP and SLIP templates and a Buehler clock."""
    sec = Section("Figure 13: stance leg-driving profiles (R-SLIP, SLIP, Buehler clock)",
                  f"rslip export --robot {ROBOT} --speed 1.25 --alpha 20 --out r.csv; ... --model {SLIP} --out s.csv")
    pairs = figure13_pairs()
    for ((v, a), (t_slip, t_rslip)), (rg, sg) in zip(FIGURE13, pairs):
        cond = f"v = {v:g} m/s, α = {a:g}°"
        for paper, g in ((t_slip, sg), (t_rslip, rg)):
            d = abs(g.stance_time - paper) / paper
            sec.rows.append(Row(f"{cond}: {g.model.label} stance time", f"{paper:.3f}", f"{g.stance_time:.4f}", "s",
                                d < 0.05, f"{100 * d:.1f}% off (the caption's 'actual periods', read as stance times; "
                                          f"the full period is {g.period:.4f} s)"))
        _, qr = stance_profile(rg)
        sp = np.abs(qr)
        i_min = int(np.argmin(sp))
        dec = np.all(np.diff(sp[:i_min + 1]) <= 0)
        sec.rows.append(Row(f"{cond}: R-SLIP stance hip speed decreases monotonically", "yes",
                            f"{sp[0]:.1f} → {sp[-1]:.1f} rad/s", "", bool(dec and i_min >= 0.9 * (sp.size - 1)),
                            f"decreasing over the first {100 * i_min / (sp.size - 1):.0f}% of the stance, min "
                            f"{sp[i_min]:.2f} rad/s"))
        _, qs = stance_profile(sg)
        ss = np.abs(qs)
        var_s, var_r = (ss.max() - ss.min()) / ss.mean(), (sp.max() - sp.min()) / sp.mean()
        sec.rows.append(Row(f"{cond}: SLIP stance hip speed close to constant (like a Buehler clock)", "yes",
                            f"{ss.min():.1f}–{ss.max():.1f} rad/s", "", bool(var_s < var_r),
                            f"(max − min)/mean {var_s:.2f} against the R-SLIP's {var_r:.2f}"))
    sec.figures += _save(draw_figure13(pairs), out, "figure13")
    sec.text = ("Commanded hip angular speed over the stance (rslip.export). The conditions of the paper's panels are "
                "not printed; (1.25 m/s, 20°) and (1.5 m/s, 10°) reproduce the caption's durations as the templates' "
                "stance times. The Buehler clock turns the leg at a constant rate through the R-SLIP's stance sweep.")
    return sec


#: the section-7 report sections, each ``(out: Path, quick: bool) -> Section``
SECTIONS = (section7_gaits, section7_slip_template, section7_figure13)
