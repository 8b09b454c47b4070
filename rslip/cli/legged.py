"""``stride``, ``steps``, ``trajectory``, ``fixed-points``, ``return-map``, ``steps-to-fall`` and
``continue`` on a legged model (a body on several legs: ``--model bipedal_slip``).

The model's setting is its parameters (``--set``, ``--k``), the landing angle ``--beta`` (every
angle of attack the model declares) and the system energy ``--energy`` (the model's energy
unit: J with SI parameters). The gaits are fixed points of a section map the model declares
(``--section``, default its first: the VLO), found by shooting on the accurate multi-phase
stride, with every eigenvalue of the section map.
"""
from __future__ import annotations

import math

import numpy as np

from rslip import legged
from rslip.cli.common import CliError, assignment, emit, finite, params_summary
from rslip.params import MissingParameters, Params, Setting


def available() -> tuple[str, ...]:
    """The legged models' names."""
    return legged.available()


def model_entry(name: str) -> dict:
    """What ``rslip models`` says of a legged model: states, parameters, groups, legs, contact
    modes and sections."""
    m = legged.load(name)
    return {"name": m.name, "label": m.label, "kind": "legged",
            "states": [{"name": n, "unit": u} for n, u in zip(m.state_names, m.state_units)],
            "parameters": [{"name": s.name, "unit": s.unit, "bound": s.bound, "default": s.default,
                            "description": s.description} for s in m.params],
            "groups": [{"name": g.name, "unit": g.unit, "description": g.description, "sets": g.sets}
                       for g in m.groups],
            "length_unit": m.length_unit,
            "legs": [{"name": leg.name, "description": leg.description, "frame": leg.frame} for leg in m.legs],
            "modes": [{"name": md.name, "legs": [m.legs[i].name for i in md.legs]} for md in m.modes],
            "sections": [{"name": sec, "kind": m.instances(sec)[0].kind,
                          "instances": [i.name for i in m.instances(sec)],
                          "coordinates": list(m.instances(sec)[0].coordinates),
                          "energy_fixes": m.instances(sec)[0].energy_fixes,
                          "crossings": m.instances(sec)[0].crossings,
                          "description": m.instances(sec)[0].description} for sec in m.section_names()],
            "landing_angles": list(m.landing_angles), "conservative": m.conservative}


def entry_text(e: dict) -> str:
    params = ", ".join(f"{p['name']} [{p['unit']}]" + (f" = {p['default']:g}" if p["default"] is not None else "")
                       for p in e["parameters"])
    secs = "; ".join(f"{s['name']} ({', '.join(s['coordinates'])}; "
                     + (f"{s['energy_fixes']} from E)" if e["conservative"] else "free: non-conservative)")
                     for s in e["sections"])
    return (f"{e['name']} ({e['label']}, legged: legs {', '.join(leg['name'] for leg in e['legs'])}; "
            f"modes {', '.join(md['name'] for md in e['modes'])})\n  parameters: {params}\n  sections: {secs}\n"
            f"  --beta sets {', '.join(e['landing_angles'])}; runs: stride, steps, trajectory, fixed-points, "
            f"return-map, steps-to-fall, continue")


def is_legged(args) -> bool:
    """Whether ``--model`` names a legged model."""
    return args.model in legged.available()


def resolve(args, *, speed_seed: bool = False) -> tuple[Setting, str, float | None, float | None]:
    """(setting, section name, energy, speed) of a legged model's options; CliError naming the flag.

    A conservative model takes one setting, ``--energy`` (the system energy) or ``--speed`` (the
    forward speed on the section: the energy then follows from each section state, see
    :mod:`rslip.sections`); the other is None. A non-conservative model's section state is free:
    it takes neither (``speed_seed``: ``--speed`` is the first guess of the forward rate)."""
    model = legged.load(args.model)
    setting_flags = "--energy" if model.conservative else "--state/--seed (its section state is free)"
    for flag, dest in (("--v", "v"), ("--robot", "robot"), ("--kt-tilde", "kt_tilde"), ("--l-over-r", "l_over_r")):
        if getattr(args, dest, None) is not None:
            raise CliError(f"{flag}: the legged model {model.name} takes {setting_flags} (and --set), not {flag}")
    given: dict[str, float] = {}
    for name, value in args.set:
        if name in given:
            raise CliError(f"--set {name}: given twice")
        if name in model.landing_angles:
            raise CliError(f"--set {name}: the angle of attack is --beta (degrees)")
        given[name] = value
    if args.beta is None or not 0 < args.beta < 90:
        raise CliError("--beta: the legged model's angle of attack is required, in (0, 90) degrees")
    given.update({name: math.radians(args.beta) for name in model.landing_angles})
    try:
        params = Params.dimensionless(model, figure_k=args.k, **given)
    except MissingParameters as e:
        raise CliError(f"--set: {e}") from None
    except ValueError as e:
        raise CliError(f"--set/--k: {e}") from None
    energy, speed = getattr(args, "energy", None), getattr(args, "speed", None)
    if energy is not None and speed is not None:
        raise CliError("--energy/--speed: give one setting, the system energy or the section's forward speed, not both")
    section = args.section or model.section_names()[0]
    if section not in model.section_names():
        raise CliError(f"--section: model {model.name} has no section {section!r}; it has "
                       f"{', '.join(model.section_names())}")
    fixes = model.instances(section)[0].energy_fixes
    if not model.conservative:
        if energy is not None or (speed is not None and not speed_seed):
            flag = "--energy" if energy is not None else "--speed"
            raise CliError(f"{flag}: the legged model {model.name} is non-conservative: its section state is free "
                           f"(give {fixes} with the other coordinates: "
                           f"{'--seed NAME=VALUE' if speed_seed else '--state NAME=VALUE'})")
        return Setting(params, math.nan), section, None, None if speed is None else float(speed)
    if energy is None and speed is None:
        raise CliError(f"--energy/--speed: the legged model {model.name} needs the system energy (--energy, its energy "
                       f"unit) or the forward speed {fixes} on its section (--speed, its speed unit)")
    return (Setting(params, math.nan), section, None if energy is None else float(energy),
            None if speed is None else float(speed))


def _setting_text(energy: float | None, speed: float | None, e: str = "E = ") -> str:
    """The setting in a message: ``{e}{energy}``, ``speed {speed}`` or ``its free section``."""
    return (f"{e}{energy:g}" if energy is not None else f"speed {speed:g}" if speed is not None
            else "its free section")


def _setting_json(energy: float | None, speed: float | None) -> dict:
    """The setting in a command's JSON: the ``energy`` (None at a given speed or for a
    non-conservative model) and the ``speed`` (None at a given energy)."""
    return {"energy": energy, "speed": speed}


def _units(setting: Setting) -> dict:
    u = setting.units()
    return {**u, "energy": "mg " + u["length"] if setting.dimensionless else "mass length^2/time^2"}


def cmd_fixed_points(args) -> None:
    if args.alpha is not None:
        raise CliError("--alpha: a legged model's gaits are found at a given --beta and --energy")
    from rslip import sections  # scipy: loaded by the command, not by `rslip --help`
    s, section, energy, speed = resolve(args, speed_seed=True)
    model = s.model
    assert isinstance(model, legged.LeggedModel)
    method = args.method or "shooting"
    seeds = None
    start = model.instances(section)[0]
    if args.seed:  # one first guess: the given coordinates, the others 0 (a free forward rate: --speed)
        coords = start.coordinates
        given = dict(args.seed)
        unknown = sorted(set(given) - set(coords))
        if unknown:
            raise CliError(f"--seed: section {section} of {model.name} has the coordinates {', '.join(coords)}; "
                           f"not {', '.join(unknown)}")
        if start.free and start.energy_fixes not in given:
            if speed is None:
                raise CliError(f"--seed/--speed: the non-conservative model {model.name} needs a first guess of its "
                               f"forward speed ({start.energy_fixes}=... in --seed, or --speed)")
            given[start.energy_fixes] = speed
        seeds = [[given.get(c, 0.0) for c in coords]]
    elif start.free and speed is None:
        raise CliError(f"--speed/--seed: the non-conservative model {model.name} needs a first guess of its forward "
                       f"speed {start.energy_fixes} (--speed, or --seed {start.energy_fixes}=...)")
    found = sections.fixed_points(model, s.params, section, energy, seeds=seeds, speed=speed)
    fps = [{**g.to_dict(), "method": "shooting"} for g in found]
    if method == "collocation":  # each gait again as one multi-phase NLP over its phase sequence
        from rslip import multiphase
        for fp, g in zip(fps, found):
            # at the gait's energy (at a given speed too: the gait of speed v is the one of energy E(s*, v))
            col = multiphase.solve(model, s.params, section, g.state, None if start.free else g.energy)
            if not col.success:
                fp["collocation_failure"] = col.status
                continue
            state = dict(zip(col.coordinates, col.state.tolist()))
            if not start.free:  # the rate the energy fixes (a free section's is the collocation's own)
                state[g.fixed_rate[0]] = fp["section"]["state"][g.fixed_rate[0]]
            fp.update({"method": "collocation", "section": {"name": section, "state": state},
                       "eigenvalues": [[float(e.real), float(e.imag)] for e in col.eigenvalues],
                       "multipliers": [abs(e) for e in col.eigenvalues], "stable": col.stable,
                       "period": col.period, "step_length": col.step_length,
                       "double_support_time": col.double_support,
                       "resimulation_residual": col.resimulation_residual,
                       "mesh": {"intervals": col.mesh[0], "degree": col.mesh[1]},
                       "energy": col.energy, "shooting_difference": float(max(abs(col.state - g.state)))})
    lines = []
    for d in fps:
        text = ", ".join(f"{k} {v:.6g}" for k, v in d["section"]["state"].items()) + f", energy {d['energy']:.6g}"
        lines.append(f"{section}: {text}; |eigenvalues| " + ", ".join(f"{m:.5f}" for m in d["multipliers"])
                     + f" ({'stable' if d['stable'] else 'unstable'}); phases {' > '.join(d['phases'])}; "
                       f"period {d['period']:.6g} {s.time_unit}, step length {d['step_length']:.6g} "
                       f"{s.length_unit}; {d['method']}"
                     + (f" (collocation failed: {d['collocation_failure']})" if "collocation_failure" in d else ""))
    emit(args, {"model": model.name, "method": method, "section": section,
                **_setting_json(energy, None if start.free else speed),
                "beta_deg": args.beta, "fixed_points": fps, "units": _units(s), "params": params_summary(s)},
         "\n".join(lines) if lines else f"no fixed point found on {section} at {_setting_text(energy, speed)}")


def _start(args, command: str):
    """(setting, section, energy, speed, model, start instance, start coordinates) of ``stride``/``steps``."""
    if args.alpha is not None:
        raise CliError(f"--alpha: a legged model's {command} starts from a section state (--state NAME=VALUE)")
    s, section, energy, speed = resolve(args)
    model = s.model
    assert isinstance(model, legged.LeggedModel)
    start = model.instances(section)[0]
    given = dict(args.state)
    unknown = sorted(set(given) - set(start.coordinates))
    missing = [c for c in start.coordinates if c not in given]
    if unknown or missing:
        raise CliError(f"--state: section {section} of {model.name} takes {', '.join(start.coordinates)} "
                       f"(NAME=VALUE each); " + (f"unknown {', '.join(unknown)}" if unknown else
                                                 f"missing {', '.join(missing)}"))
    return s, section, energy, speed, model, start, [given[c] for c in start.coordinates]


def cmd_steps(args) -> None:
    from rslip import sections
    s, section, energy, speed, model, start, s0 = _start(args, "steps")
    try:
        r = sections.steps_to_fall(model, s.params, section, s0, energy, speed=speed, cap=args.strides)
    except ValueError as e:
        raise CliError(f"--state/--energy/--speed: {e}") from None
    d = {"model": model.name, "section": section, **_setting_json(energy, speed), "beta_deg": args.beta,
         "steps": r.steps,
         "cap": r.cap, "reason": None if r.reason is None else str(r.reason),
         "states": [dict(zip(start.coordinates, row)) for row in r.states.tolist()], "units": _units(s),
         "params": params_summary(s)}
    fell = ", no fall" if r.reason is None else f", fell: {r.reason}"
    emit(args, d, f"{r.steps} of {r.cap} section-to-section steps on {section}{fell}")


def cmd_trajectory(args) -> None:
    import csv

    from rslip import __version__, sections
    from rslip.cli.common import output_path
    out = output_path(args.out, "--out", suffixes=(".csv",))
    plot = output_path(args.plot, "--plot", suffixes=(".png", ".pdf", ".svg")) if args.plot else None
    s, section, energy, speed, model, start, s0 = _start(args, "trajectory")
    try:
        smp, runs = sections.trajectory(model, s.params, section, s0, energy, speed=speed, steps=args.strides,
                                        samples=args.samples)
    except ValueError as e:
        raise CliError(f"--state/--energy/--speed: {e}") from None
    legs = tuple(leg.name for leg in model.legs)
    u = _units(s)
    cols = ["t", "step", "mode", *model.state_names, *(f"{c}_{leg}" for leg in legs
                                                       for c in ("hip_x", "hip_z", "contact_x", "fx", "fz")), "energy"]
    with open(out, "w", newline="") as fh:
        fh.write(f"# rslip {__version__} trajectory: model {model.name}, section {section}, start "
                 + ", ".join(f"{c} = {v:g}" for c, v in zip(start.coordinates, s0))
                 + f", {_setting_text(energy, speed, 'energy ')}, beta {args.beta:g} deg; time [{u['time']}], "
                 f"length [{u['length']}], "
                 f"force [{u['force']}]; mode: "
                 + ", ".join(f"{i} {m.name}" for i, m in enumerate(model.modes)) + "; contact_x NaN out of stance\n")
        w = csv.writer(fh)
        w.writerow(cols)
        per_leg = np.concatenate([np.column_stack([smp.hip[:, i, 0], smp.hip[:, i, 1], smp.foot[:, i],
                                                   smp.grf[:, i, 0], smp.grf[:, i, 1]]) for i in range(len(legs))],
                                 axis=1)
        data = np.column_stack([smp.t, smp.step, smp.mode, smp.state, per_leg, smp.energy])
        for row in data:
            w.writerow([f"{v:.10g}" for v in row])
    written = [str(out)]
    if plot is not None:
        from rslip.plots import legged_figure
        title = f"{model.label}, {_setting_text(energy, speed, 'E ')}, beta {args.beta:g}°"
        fig = legged_figure(smp, legs, title=title,
                            length_unit=u["length"], time_unit=u["time"], force_unit=u["force"])
        fig.savefig(plot, dpi=150)
        written.append(str(plot))
    statuses = [str(r.status) for r in runs]
    emit(args, {"files": written, "samples": int(smp.t.size), "steps": statuses,
                "phases": [list(r.sequence) for r in runs]},
         f"wrote {', '.join(written)} ({smp.t.size} samples; steps: {', '.join(statuses)})")


def cmd_stride(args) -> None:
    from rslip import sections
    s, section, energy, speed, model, start, s0 = _start(args, "stride")
    try:
        step = sections.section_map(model, s.params, section, s0, energy, speed=speed, stride=args.full_stride)
    except ValueError as e:
        raise CliError(f"--state/--energy/--speed: {e}") from None
    run = step.run
    d = {"model": model.name, "status": str(run.status), "ok": step.ok, "section": section, "energy": step.energy,
         "speed": speed,
         "beta_deg": args.beta, "start": {"instance": start.name, "state": dict(zip(start.coordinates, s0))},
         "end": None if step.end is None else {
             "instance": step.end.name,
             "state": dict(zip(step.end.coordinates, [] if step.s_next is None else step.s_next.tolist()))},
         "phases": [ph.to_dict() for ph in run.phases], "period": step.period,
         "step_length": step.step_length if step.ok else None, "double_support_time": run.time_in(2),
         "energy_rel_error": run.energy_rel_error, "units": _units(s), "params": params_summary(s)}
    if step.ok:
        end = ", ".join(f"{k} {v:.8g}" for k, v in d["end"]["state"].items())  # type: ignore[index]
        text = (f"{model.name}: ok, {start.name} -> {step.end.name if step.end else ''}: {end}\n"
                f"phases {' > '.join(run.sequence)}; period {step.period:.6g} {s.time_unit}, step length "
                f"{step.step_length:.6g} {s.length_unit}, double support {run.time_in(2):.6g} {s.time_unit}, "
                f"energy error {run.energy_rel_error:.2e}")
    else:
        text = f"{model.name}: {run.status} after phases {' > '.join(run.sequence)}"
    emit(args, d, text)


def add_args(p, *, stride: bool, full_stride: bool = True) -> None:
    """The legged models' options of ``stride``, ``steps`` (``stride=True``: a start state) and
    ``fixed-points``."""
    g = p.add_argument_group("legged models (--model " + (", ".join(legged.available()) or "none") + ")")
    g.add_argument("--energy", type=finite, metavar="E",
                   help="the system energy E in the parameters' energy unit (J with SI parameters; m g l0 in the "
                        "dimensionless analysis), or --speed: the forward speed on the section (the energy then "
                        "follows from the section state); the angle of attack is --beta (degrees). A "
                        "non-conservative model takes neither: its section state is free")
    g.add_argument("--section", metavar="NAME",
                   help="the Poincaré section the model declares (bipedal_slip: vlo, apex; default the first)")
    if not stride:
        g.add_argument("--seed", type=assignment, action="append", default=[], metavar="NAME=VALUE",
                       help="a first guess of a section coordinate (repeatable; the others 0); default a grid of "
                            "heights with no rates (bounding_quadruped's apex: z=1 --seed pitch_dot=-0.44)")
    if stride:
        g.add_argument("--state", type=assignment, action="append", default=[], metavar="NAME=VALUE",
                       help="a coordinate of the start on the section (bipedal_slip's VLO: z=..., z_dot=...), in "
                            "the parameters' units (repeatable)")
        if full_stride:
            g.add_argument("--full-stride", action="store_true",
                           help="run to the same leg's section (two steps of a symmetric gait), not the next leg's")


# --- grids and branches: return-map, steps-to-fall, continue ----------------------------------

#: the most cells of one legged grid (each runs the accurate multi-phase stride)
MAX_CELLS = 100_000


def grid_axis(text: str) -> tuple[str, list[float]]:
    """``NAME=LO:HI:N`` (N equal values from LO to HI) or ``NAME=V1,V2,...`` for ``--grid``."""
    import argparse
    name, sep, spec = text.partition("=")
    if not sep or not name.strip().isidentifier():
        raise argparse.ArgumentTypeError(f"expected NAME=LO:HI:N or NAME=V1,V2,..., got {text!r}")
    try:
        if ":" in spec:
            lo, hi, n = spec.split(":")
            count_ = int(n)
            if not 1 <= count_ <= 10_000:
                raise argparse.ArgumentTypeError(f"{name}: N must lie in [1, 10000], got {n}")
            vals = np.linspace(finite(lo), finite(hi), count_).tolist()
        else:
            vals = [finite(v) for v in spec.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected NAME=LO:HI:N or NAME=V1,V2,..., got {text!r}") from None
    return name.strip(), vals


def add_grid_args(p, *, beta: bool) -> None:
    """The legged models' options of ``return-map`` and ``steps-to-fall`` (``beta``: add ``--beta``)."""
    g = p.add_argument_group("legged models (--model " + (", ".join(legged.available()) or "none") + ")")
    g.add_argument("--energy", type=finite, metavar="E",
                   help="the system energy E in the parameters' energy unit (J with SI parameters; m g l0 in the "
                        "dimensionless analysis), or --speed: the forward speed on the section, each cell's energy "
                        "that of its section state at that speed")
    g.add_argument("--section", metavar="NAME", help="the Poincaré section the model declares (default the first)")
    g.add_argument("--grid", type=grid_axis, action="append", default=[], metavar="NAME=LO:HI:N",
                   help="an axis of the grid (repeatable): a section coordinate (bipedal_slip's VLO: z, z_dot), "
                        "beta (every angle of attack, degrees), energy, or a parameter in its declared units; "
                        "NAME=LO:HI:N for N equal values, or NAME=V1,V2,...")
    g.add_argument("--state", type=assignment, action="append", default=[], metavar="NAME=VALUE",
                   help="a section coordinate held fixed over the grid (repeatable; those not on an axis)")
    g.add_argument("--full-stride", action="store_true",
                   help="each map runs to the same leg's section (two steps of a symmetric gait)")
    if beta:
        g.add_argument("--beta", type=finite, metavar="DEG",
                       help="the angle of attack, degrees (every leg's), unless beta is an axis")


def _grid_setting(args, betas: list[float] | None):
    """(setting, section, energy, speed, model, axes, state) of a legged grid command; CliError naming the flag."""
    import argparse
    axes = {}
    for name, vals in args.grid:
        if name in axes:
            raise CliError(f"--grid {name}: given twice")
        axes[name] = vals
    if betas and len(betas) > 1:
        if "beta" in axes:
            raise CliError("--beta/--grid beta: give the angles of attack once")
        axes["beta"] = list(betas)
    ns = argparse.Namespace(**vars(args))
    ns.beta = axes["beta"][0] if "beta" in axes else (betas[0] if betas else None)
    s, section, energy, speed = resolve(ns)
    model = s.model
    assert isinstance(model, legged.LeggedModel)
    if speed is not None and "energy" in axes:
        raise CliError("--grid energy/--speed: the setting is the speed; an energy axis needs --energy's setting")
    if not axes:
        raise CliError(f"--grid: give at least one axis (NAME=LO:HI:N): a coordinate of section {section} "
                       f"({', '.join(model.instances(section)[0].coordinates)}), beta, energy or a parameter")
    cells = int(np.prod([len(v) for v in axes.values()]))
    if cells > MAX_CELLS:
        raise CliError(f"--grid: {cells} cells exceed the cap of {MAX_CELLS}")
    state = dict(args.state)
    if len(state) != len(args.state):
        raise CliError("--state: each coordinate once")
    return s, section, energy, speed, model, axes, state


def _grid_error(e: ValueError) -> CliError:
    msg = str(e)
    flag = "--state" if msg.startswith("state") else "--out" if "--out" in msg or "parts" in msg else "--grid"
    if msg.startswith("state: "):   # the library's name of the fixed coordinates: the flag says it
        msg = msg[len("state: "):]
    return CliError(msg if msg.startswith("--") else f"{flag}: {msg}")


def _sweep_kw(args) -> dict:
    return {"workers": args.workers, "scheduler": args.scheduler, "progress": not args.no_progress}


def cmd_return_map(args) -> None:
    from rslip import section_grids
    from rslip.cli.common import output_path
    plot = output_path(args.plot, "--plot", suffixes=(".png", ".pdf", ".svg")) if args.plot else None
    s, section, energy, speed, model, axes, state = _grid_setting(args, args.beta)
    try:
        ds = section_grids.return_map(model, s.params, section, energy, axes=axes, state=state, speed=speed,
                                      stride=args.full_stride, **_sweep_kw(args))
    except ValueError as e:
        raise _grid_error(e) from None
    coords = model.instances(section)[0].coordinates
    cross = section_grids.return_map_crossings(ds)
    names = section_grids_reasons(ds)
    d = {"model": model.name, "section": section, **_setting_json(energy, speed), "map": ds.attrs["map"],
         "axes": {a: ds[a].values.tolist() for a in ds.reason.dims},
         "state": state, "next": {c: ds[f"{c}_next"].values.tolist() for c in coords},
         "period": ds.period.values.tolist(), "reason": names, "crossings": cross, "units": _units(s),
         "params": params_summary(s)}
    if plot is not None:
        from rslip.plots import section_grid_figure
        section_grid_figure(ds, [f"{c}_next" for c in coords]).savefig(plot, dpi=150)
    ok = int((ds.reason.values == 0).sum())
    text = f"{ds.reason.size} cells on {section}, {ok} maps succeed"
    if cross:
        c = ds.reason.dims[0]
        text += "; " + ", ".join(f"{c}_next = {c} at {c} ≈ {x[c]:.6g} (slope {x['slope']:+.4f})" for x in cross)
    emit(args, d, text)


def section_grids_reasons(ds) -> list:
    """The ``reason`` codes as strings (``unreachable`` for −1), nested like the grid."""
    from rslip.status import Status
    names = {-1: "unreachable", **{int(st): str(st) for st in Status}}
    return np.vectorize(lambda c: names[int(c)], otypes=[object])(ds.reason.values).tolist()


def cmd_steps_to_fall(args) -> None:
    import time

    from rslip import section_grids
    from rslip.cli.common import output_path
    if args.resume and not args.out:
        raise CliError("--resume needs --out (the part files live beside it)")
    out = output_path(args.out, "--out", suffixes=(".nc",)) if args.out else None
    plot = output_path(args.plot, "--plot", suffixes=(".png", ".pdf", ".svg")) if args.plot else None
    s, section, energy, speed, model, axes, state = _grid_setting(args, None if args.beta is None else [args.beta])
    t0 = time.perf_counter()
    try:
        ds = section_grids.steps_to_fall(model, s.params, section, energy, axes=axes, state=state, cap=args.strides,
                                         speed=speed,
                                         stride=args.full_stride, out=out, resume=args.resume,
                                         chunk=args.chunk, **_sweep_kw(args))
    except ValueError as e:
        raise _grid_error(e) from None
    elapsed = time.perf_counter() - t0
    written = []
    if out is not None:
        from rslip import maps
        maps.save(ds, out)
        written.append(str(out))
    if plot is not None:
        from rslip.plots import section_grid_figure
        section_grid_figure(ds, ["steps"]).savefig(plot, dpi=150)
        written.append(str(plot))
    steps = ds.steps.values
    d = {"model": model.name, "section": section, **_setting_json(energy, speed), "map": ds.attrs["map"],
         "axes": {a: ds[a].values.tolist() for a in ds.steps.dims}, "state": state, "steps": steps.tolist(),
         "reason": section_grids_reasons(ds), "cap": args.strides, "cells_at_cap": int((steps >= args.strides).sum()),
         "maps_simulated": ds.attrs["maps_simulated"], "elapsed_s": elapsed, "files": written,
         "units": {**_units(s), "steps": "section maps", "elapsed": "s"}, "params": params_summary(s)}
    emit(args, d, f"{steps.size} cells on {section}, {d['cells_at_cap']} reach {args.strides} steps; "
                  f"{d['maps_simulated']} section maps in {elapsed:.1f} s"
                  + (f"; wrote {', '.join(written)}" if written else ""))


def cmd_continue(args) -> None:
    from rslip import section_branch, sections
    from rslip.cli.common import output_path
    plot = output_path(args.plot, "--plot", suffixes=(".png", ".pdf", ".svg")) if args.plot else None
    if args.alpha is not None:
        raise CliError("--alpha: a legged model's gait starts from --seed NAME=VALUE on its section (and --beta)")
    s, section, energy, speed = resolve(args, speed_seed=True)
    model = s.model
    assert isinstance(model, legged.LeggedModel)
    start = model.instances(section)[0]
    seed_speed = speed if start.free else None  # a free section: --speed guesses its forward rate
    if start.free:
        speed = None
    param = args.param
    if param == "energy" and (speed is not None or start.free):
        raise CliError("--param energy: the setting is " + ("the speed (--speed)" if speed is not None else
                                                             "none: the model's section state is free"))
    if param == "k" and "k" not in model.param_names and model.figure_stiffness:
        param = model.figure_stiffness
    deg = param == "beta"
    to = math.radians(args.to) if deg else float(args.to)
    if deg and not 0 < args.to < 90:
        raise CliError(f"--to: an angle of attack must lie in (0, 90) degrees, got {args.to:g}")
    try:
        section_branch.start_value(model, s.params, param, energy)
    except ValueError as e:
        raise CliError(f"--param: {e}") from None
    try:
        section_branch._setting(model, s.params, param, to, energy)  # type: ignore[arg-type]
    except ValueError as e:
        raise CliError(f"--to: {e}") from None
    coords = model.instances(section)[0].coordinates
    given = dict(args.seed)
    unknown = sorted(set(given) - set(coords))
    if unknown:
        raise CliError(f"--seed: section {section} of {model.name} has the coordinates {', '.join(coords)}; "
                       f"not {', '.join(unknown)}")
    if start.free and start.energy_fixes not in given and seed_speed is None:
        raise CliError(f"--seed/--speed: the non-conservative model {model.name} needs a first guess of its forward "
                       f"speed ({start.energy_fixes}=... in --seed, or --speed)")
    if given:
        if start.free and start.energy_fixes not in given:
            given[start.energy_fixes] = seed_speed
        s0 = [given.get(c, 0.0) for c in coords]
    else:  # the gait the default seeds find first (the lowest)
        found = sections.fixed_points(model, s.params, section, energy, speed=seed_speed if start.free else speed)
        if not found:
            raise CliError(f"--seed: no gait on {section} at {_setting_text(energy, speed)} from the default seeds; "
                           "give --seed")
        s0 = found[0].state.tolist()
    try:
        br = section_branch.continuation(model, s.params, section, energy, s0, parameter=param, to=to,
                                         steps=args.steps, max_steps=args.max_steps, stride=args.full_stride,
                                         speed=speed)
    except sections.NoConvergence as e:
        raise CliError(f"--seed: no gait near {dict(zip(coords, s0))}: {e}") from None
    except ValueError as e:
        raise CliError(f"--param/--to: {e}") from None
    conv = math.degrees if deg else float
    d = {"model": model.name, "section": section, **_setting_json(energy, speed), **br.to_dict(conv),
         "units": _units(s),
         "params": params_summary(s)}
    d["parameter"] = args.param
    if plot is not None:
        from rslip.plots import section_branch_figure
        fig = section_branch_figure(d["branch"], d["folds"], d["stability_changes"], coords, args.param)
        fig.savefig(plot, dpi=150)
    lines = [f"{p['value']:10.6g}  " + ", ".join(f"{c} {p['section']['state'][c]:.6g}" for c in coords)
             + "  |eigenvalues| " + ", ".join(f"{m:.4f}" for m in p["multipliers"])
             + f" ({'stable' if p['stable'] else 'unstable'})" for p in d["branch"]]
    lines.append(f"end: {br.end} after {br.steps} steps")
    lines += [f"fold at {args.param} ≈ {f['value']:.6g}" for f in d["folds"]] or ["no fold on the branch followed"]
    lines += [f"stability change at {args.param} ≈ {c['value']:.6g} ({c['kind']})" for c in d["stability_changes"]]
    emit(args, d, "\n".join(lines))
