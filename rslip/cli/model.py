"""Commands on one model: ``models``, ``params``, ``stride``, ``steps``, ``trajectory``."""
from __future__ import annotations

import csv
import math

import casadi as ca
import numpy as np

from rslip import __version__
from rslip.cli import legged as legged_cli
from rslip.cli.common import (
    CliError,
    add_json,
    add_model_args,
    angle,
    count,
    emit,
    output_path,
    params_summary,
    resolve,
    ways_to_give,
)
from rslip.model import available, load
from rslip.params import MissingParameters

#: caps on the work of one command (overridable only by running the library)
MAX_STEPS_STRIDES = 10_000  # about 40 s of the accurate stride
MAX_TRAJ_STRIDES = 1_000
MAX_TRAJ_SAMPLES = 2_000_000  # strides × samples × 2 phases


def add_touchdown(p) -> None:
    g = p.add_argument_group("touchdown")
    g.add_argument("--alpha", type=angle, metavar="DEG",
                   help="touchdown angle α: the touchdown velocity's angle below the horizontal, degrees "
                        "(required, but for a legged model)")
    g.add_argument("--beta", type=angle, required=True, metavar="DEG",
                   help="landing angle β, degrees (R-SLIP: the mass on the rim β above the horizontal "
                        "behind the rim center; SLIP: the leg's angle from the horizontal)")


def model_entry(name: str) -> dict:
    """What ``rslip models`` says of one model: parameters, groups and what it supports."""
    m = load(name)
    return {
        "name": m.name, "label": m.label, "states": [{"name": n, "unit": u} for n, u in zip(m.state_names,
                                                                                            m.state_units)],
        "parameters": [{"name": s.name, "unit": s.unit, "bound": s.bound, "default": s.default,
                        "description": s.description} for s in m.params],
        "relations": list(m.relations),
        "groups": [{"name": g.name, "unit": g.unit, "description": g.description, "sets": g.sets}
                   for g in m.groups],
        "length_unit": m.length_unit,
        "supports": {"figure_stiffness": m.figure_stiffness, "hip_map": m.hip_map is not None,
                     "robot_mapping": m.has_robot},
        "hip_map": m.hip_map, "robot_fields": [{"name": n, "unit": u, "description": d} for n, u, d in m.robot_fields],
        "leg_guards": list(m.leg_guards),
        "conservative": m.conservative,
    }


def _models_text(entries) -> str:
    lines = []
    for e in entries:
        sup = e["supports"]
        lines.append(f"{e['name']} ({e['label']}): figure stiffness {sup['figure_stiffness'] or '-'}, "
                     f"hip map {'yes' if sup['hip_map'] else 'no'}, "
                     f"robot mapping {'yes' if sup['robot_mapping'] else 'no'}"
                     + ("" if e["conservative"] else "; non-conservative (damping, forces): gaits in (ṽ, α), "
                                                     "the stance state adds t and W"))
        for p in e["parameters"]:
            bound = {"positive": "> 0", "nonnegative": ">= 0"}.get(p["bound"], "")
            default = "-" if p["default"] is None else f"{p['default']:g}"
            lines.append(f"    {p['name']:<10s} [{p['unit']}] {bound:5s} default {default:8s} {p['description']}")
        for g in e["groups"]:
            sets = f" (sets {g['sets']})" if g["sets"] else ""
            lines.append(f"    = {g['name']:<8s} [{g['unit']}] {g['description']}{sets}")
        for r in e["relations"]:
            lines.append(f"    requires {r}")
    return "\n".join(lines)


def cmd_models(args):
    legged = legged_cli.available()
    if args.name is not None and args.name in legged:  # a body on several legs
        entry = legged_cli.model_entry(args.name)
        emit(args, {"models": [], "legged_models": [entry]}, legged_cli.entry_text(entry))
        return
    names = available() if args.name is None else (args.name,)
    if args.name is not None and args.name not in available():
        raise CliError(f"name: unknown model {args.name!r}; available: {', '.join(available() + legged)}")
    entries = [model_entry(n) for n in names]
    extra = [legged_cli.model_entry(n) for n in legged] if args.name is None else []
    emit(args, {"models": entries, "legged_models": extra},
         "\n".join([_models_text(entries)] + [legged_cli.entry_text(e) for e in extra]))


def missing_summary(e: MissingParameters) -> dict:
    """:func:`params_summary` of parameters some of which have no default and were not given:
    every parameter with its declared ``default`` (None: no default), ``value`` None where
    missing; each group with its value, or None and the missing parameters it ``needs``; the
    ``missing`` names and a ``note`` saying how to give them."""
    m = e.model
    names = m.param_names
    vals = [math.nan if e.values[n] is None else float(e.values[n]) for n in names]
    params = {s.name: {"value": e.values[s.name], "unit": s.unit, "description": s.description,
                       "default": s.default} for s in m.params}
    groups: dict[str, dict] = {}
    if m.groups:
        p = ca.SX.sym("p", len(names))
        expr = m.fn.groups(p)
        with np.errstate(all="ignore"):
            value = np.asarray(m.fn.groups(vals), dtype=float).ravel()
        for i, s in enumerate(m.groups):
            needs = [n for j, n in enumerate(names) if n in e.missing and ca.depends_on(expr[i], p[j])]
            groups[s.name] = {"value": None if needs or not math.isfinite(value[i]) else float(value[i]),
                              "unit": s.unit, "description": s.description}
            if needs:
                groups[s.name]["needs"] = needs
    with np.errstate(all="ignore"):
        scales = [float(np.asarray(x).ravel()[0]) for x in m.fn.scales(vals)]
    note = "; ".join(f"{n} has no default: give {ways_to_give(m, n)}" for n in e.missing)
    return {"model": m.name, "units": "dimensionless" if all(abs(x - 1) < 1e-12 for x in scales) else "declared",
            "parameters": params, "groups": groups, "missing": list(e.missing), "note": note}


def cmd_params(args):
    try:
        s = resolve(args, need_speed=False)
    except CliError as err:
        e = getattr(err, "missing", None)
        if e is None:
            raise
        d = missing_summary(e)
        m = e.model
        rows = [f"{m.name} ({m.label}), {d['units']}; no default for {', '.join(e.missing)}"]
        rows += [f"  {k:10s} {'no default' if v['value'] is None else format(v['value'], '.10g')} [{v['unit']}]"
                 f"  {v['description']}" for k, v in d["parameters"].items()]
        rows += [f"  {k:10s} {'needs ' + ', '.join(v['needs']) if 'needs' in v else format(v['value'], '.10g')}"
                 f" [{v['unit']}]  {v['description']}" for k, v in d["groups"].items()]
        emit(args, d, "\n".join(rows + [d["note"]]))
        return
    d = params_summary(s)
    rows = [f"{s.model.name} ({s.model.label}), {d['units']}"]
    rows += [f"  {k:10s} {v['value']:.10g} [{v['unit']}]  {v['description']}"
             for part in ("parameters", "groups") for k, v in d[part].items()]
    emit(args, d, "\n".join(rows))


def _ic(args):
    if args.alpha is None:
        raise CliError("--alpha: the touchdown angle (degrees) is required")
    return math.radians(args.alpha), math.radians(args.beta)


def stride_dict(s, res, alpha_deg, beta_deg) -> dict:
    lo = res.liftoff
    return {
        "model": s.model.name, "status": str(res.status), "alpha_deg": alpha_deg, "beta_deg": beta_deg,
        "v": s.v, "alpha_next_deg": math.degrees(res.alpha_next), "stance_time": res.stance_time,
        "flight_time": res.flight_time, "period": res.period, "apex_height": res.apex_height,
        "energy_rel_error": res.energy_rel_error,
        "liftoff": None if lo is None else {"x": lo.x, "z": lo.z, "xd": lo.xd, "zd": lo.zd},
        "units": s.units(), "params": params_summary(s),
    } | ({} if s.model.conservative else {"v_next": res.v_next, "work": res.work})


def cmd_stride(args):
    if legged_cli.is_legged(args):  # a body on several legs: a multi-phase stride between sections
        return legged_cli.cmd_stride(args)
    from rslip.accurate import stride
    s = resolve(args)
    a, b = _ic(args)
    res = stride(s.model, s.params, s.v, a, b)
    d = stride_dict(s, res, args.alpha, args.beta)
    if res.ok:
        text = (f"{s.model.name}: ok, alpha {args.alpha:g}° -> {d['alpha_next_deg']:.6f}° at beta {args.beta:g}°\n"
                f"stance {res.stance_time:.6g} {s.time_unit}, flight {res.flight_time:.6g} {s.time_unit}, "
                f"energy error {res.energy_rel_error:.2e}")
        if not s.model.conservative:
            text += f"\nspeed {s.v:g} -> {res.v_next:.6f}, work of the forces beyond springs {res.work:.6g}"
    else:
        text = f"{s.model.name}: {res.status} (alpha {args.alpha:g}°, beta {args.beta:g}°)"
    emit(args, d, text)


def cmd_steps(args):
    if legged_cli.is_legged(args):  # steps-to-fall on the model's section
        return legged_cli.cmd_steps(args)
    from rslip.accurate import steps_to_fall
    s = resolve(args)
    a, b = _ic(args)
    r = steps_to_fall(s.model, s.params, s.v, a, b, cap=args.strides)
    d = {"model": s.model.name, "steps": r.steps, "reason": None if r.reason is None else str(r.reason),
         "strides": args.strides,
         "alphas_deg": [math.degrees(x) for x in r.alphas], "params": params_summary(s),
         "units": {**s.units(), "steps": "strides"}}
    if not s.model.conservative:  # the speed each stride lands with
        d = {**d, "speeds": list(r.speeds)}
    fell = ", no fall" if r.reason is None else f", fell: {r.reason}"
    emit(args, d, f"{r.steps} of {args.strides} strides{fell}")


def cmd_trajectory(args):
    if legged_cli.is_legged(args):  # every leg, from a section state
        return legged_cli.cmd_trajectory(args)
    out = output_path(args.out, "--out", suffixes=(".csv",))
    plot = output_path(args.plot, "--plot", suffixes=(".png", ".pdf", ".svg")) if args.plot else None
    if args.strides * args.samples * 2 > MAX_TRAJ_SAMPLES:
        raise CliError(f"--strides × --samples: at most {MAX_TRAJ_SAMPLES // 2} samples in all, got "
                       f"{args.strides} × {args.samples}")
    s = resolve(args)
    from rslip.accurate import trajectory
    from rslip.plots import stride_figure
    a, b = _ic(args)
    tr = trajectory(s.model, s.params, s.v, a, b, strides=args.strides, samples=args.samples)
    force_unit = s.force_unit
    cols = ["t", "stride", "phase", *tr.state_names, "x", "z", "xd", "zd", "fx", "fz"]
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out, "w", newline="") as fh:
        fh.write(f"# rslip {__version__} trajectory: model {s.model.name}, v {s.v}, alpha {args.alpha} deg, "
                 f"beta {args.beta} deg; time [{s.time_unit}], length [{s.length_unit}], force [{force_unit}], "
                 "phase 0 stance 1 flight\n")
        fh.write("# parameters: " + ", ".join(f"{n} = {d['value']:.10g} [{d['unit']}]" for n, d in
                                              s.params.describe(si=s.si).items()) + "\n")
        w = csv.writer(fh)
        w.writerow(cols)
        data = np.column_stack([tr.t, tr.stride, tr.phase, tr.state, tr.x, tr.z, tr.xd, tr.zd, tr.fx, tr.fz])
        for row in data:
            w.writerow([f"{v:.10g}" for v in row])
    written = [str(out)]
    if plot is not None:
        fig = stride_figure(tr, title=f"{s.model.label}, alpha {args.alpha:g}°, beta {args.beta:g}°",
                            length_unit=s.length_unit, time_unit=s.time_unit, force_unit=force_unit)
        plot.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(plot, dpi=150)
        written.append(str(plot))
    statuses = [str(r.status) for r in tr.results]
    emit(args, {"files": written, "samples": len(tr.t), "strides": statuses},
         f"wrote {', '.join(written)} ({len(tr.t)} samples; strides: {', '.join(statuses)})")


def register(sub) -> None:
    p = sub.add_parser("models", help="list the models with their parameters, groups and capabilities",
                       description="Every generated model (derive/models/), with its parameters (name, unit, bound, "
                                   "dimensionless default, description), derived groups, relations and what it "
                                   "supports: a figure stiffness (--k), a hip map (export, hexapod), a robot "
                                   "mapping (--robot).")
    p.add_argument("name", nargs="?", help="one model only")
    add_json(p)
    p.set_defaults(fn=cmd_models)

    def command(name, fn, help_, *, speed=True, ic=True):
        p = sub.add_parser(name, help=help_, description=help_)
        add_model_args(p, speed=speed)
        if ic:
            add_touchdown(p)
        add_json(p)
        p.set_defaults(fn=fn)
        return p

    command("params", cmd_params, "print every parameter and derived group of a setting, with units",
            speed=False, ic=False)
    p = command("stride", cmd_stride, "simulate one stride: touchdown -> stance -> lift-off -> flight -> touchdown; "
                                      "for a legged model, from a section state to the next section crossing "
                                      "through its phases")
    legged_cli.add_args(p, stride=True)
    p = command("steps", cmd_steps, "steps-to-fall from one touchdown state (section 5); for a legged model, "
                                    "section-to-section steps from a section state")
    legged_cli.add_args(p, stride=True, full_stride=False)
    p.add_argument("--cap", "--strides", dest="strides", type=count(MAX_STEPS_STRIDES), default=24, metavar="N",
                   help=f"stride cap (default 24, as in the paper; at most {MAX_STEPS_STRIDES}; --strides is its "
                        f"old name)")
    p = command("trajectory", cmd_trajectory, "write the time series of one or more strides (CSV) and a figure "
                                              "like the paper's figure 3(e)(f); for a legged model, section-to-"
                                              "section steps from --state with every leg drawn")
    legged_cli.add_args(p, stride=True, full_stride=False)
    p.add_argument("--out", required=True, metavar="FILE.csv", help="CSV output file")
    p.add_argument("--plot", metavar="FILE.png", help="also draw the mass path and ground force")
    p.add_argument("--strides", type=count(MAX_TRAJ_STRIDES), default=1,
                   help=f"number of strides (default 1, at most {MAX_TRAJ_STRIDES})")
    p.add_argument("--samples", type=count(MAX_TRAJ_SAMPLES // 2), default=200,
                   help="samples per phase (default 200)")
