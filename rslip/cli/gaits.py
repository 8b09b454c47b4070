"""Commands on periodic gaits: ``fixed-points`` and ``continue``."""
from __future__ import annotations

import math

import numpy as np

from rslip.cli import legged as legged_cli
from rslip.cli.common import (
    CliError,
    add_json,
    add_model_args,
    angle,
    count,
    emit,
    finite,
    output_path,
    params_summary,
    resolve,
)


def fp_dict(fp, eig=None) -> dict:
    """A fixed point's JSON: ``v`` (the parameters' speed unit: ṽ, or m/s with --robot), the angles
    in degrees, and every eigenvalue of the section map as [re, im] (``eig``, default the fixed
    point's own)."""
    eig = fp.eigenvalues if eig is None else eig
    return {"v": fp.v, "alpha_deg": math.degrees(fp.alpha), "beta_deg": math.degrees(fp.beta), "slope": fp.slope,
            "stable": fp.stable, "stance_time": fp.stance_time, "flight_time": fp.flight_time, "period": fp.period,
            "residual": fp.residual, "resimulation_residual": fp.resimulation_residual, "method": fp.method,
            "mesh": None if fp.mesh is None else {"intervals": fp.mesh[0], "degree": fp.mesh[1]},
            "refinements": fp.refinements, "collocation_failure": fp.collocation_failure,
            "eigenvalues": [[e.real, e.imag] for e in eig]}


def cmd_fixed_points(args):
    if legged_cli.is_legged(args):  # a body on several legs: gaits on its declared section
        return legged_cli.cmd_fixed_points(args)
    from rslip import collocation, shooting
    args.method = args.method or "collocation"
    if (args.alpha is None) == (args.beta is None):
        raise CliError("--alpha/--beta: give exactly one of --alpha (find β) and --beta (find α)")
    s = resolve(args)
    a = None if args.alpha is None else math.radians(args.alpha)
    b = None if args.beta is None else math.radians(args.beta)
    failed = []
    if args.method == "collocation":
        sols = collocation.fixed_points(s.model, s.params, s.v, alpha=a, beta=b)
        fps = [fp_dict(x.point, x.eigenvalues if x.point.method == "collocation" else None)  # type: ignore[union-attr]
               for x in sols if x.success]
        failed = [x.status for x in sols if not x.success]
    else:
        found = (shooting.fixed_points_given_alpha(s.model, s.params, s.v, a) if a is not None else
                 shooting.fixed_points_given_beta(s.model, s.params, s.v, b))  # type: ignore[arg-type]  # b given
        fps = [fp_dict(x) for x in found]
    conservative = s.model.conservative
    speed = "m/s" if s.si else "ṽ"
    lines = [f"{f['alpha_deg']:.6f}° {f['beta_deg']:.6f}°  "
             + (f"slope {f['slope']:+.5f} " if conservative else
                f"v {f['v']:.8g} {speed}, |eigenvalues| "
                + ", ".join(f"{math.hypot(*e):.5f}" for e in f["eigenvalues"]) + " ")
             + f"({'stable' if f['stable'] else 'unstable'})  stance {f['stance_time']:.5g} {s.time_unit}, "
             f"flight {f['flight_time']:.5g} {s.time_unit}, residual {f['residual']:.1e}, {f['method']}"
             + (f" (mesh {f['mesh']['intervals']}x{f['mesh']['degree']}, {f['refinements']} refinements)" if f["mesh"]
                else f" (collocation failed: {f['collocation_failure']})" if f["collocation_failure"] else "")
             for f in fps]
    lines += [f"failed solve: {st}" for st in failed]
    emit(args, {"model": s.model.name, "method": args.method, "v": s.v, "fixed_points": fps, "failed_solves": failed,
                "units": s.units(), "params": params_summary(s)},
         "\n".join(["alpha       beta"] + lines) if fps or failed else "no fixed point found")


def _parameter(args, s) -> str:
    """The continued parameter's library name: a parameter or settable group by its name; ``k``
    is the figure stiffness unless the model has a parameter named k."""
    p = args.param
    if p == "k" and "k" not in s.model.param_names:
        if s.model.figure_stiffness is None:
            raise CliError(f"--param k: model {s.model.name} declares no figure stiffness; name a parameter")
        p = s.model.figure_stiffness
    names = ("beta", "alpha", "v", *s.model.param_names, *s.model.settable)
    if p not in names:
        raise CliError(f"--param: model {s.model.name} has no parameter {args.param!r}; choose from "
                       f"{', '.join(('k', *names))}")
    return p


def cmd_continue(args):
    from rslip import collocation
    if legged_cli.is_legged(args):  # pseudo-arclength on the section map of a legged model
        return legged_cli.cmd_continue(args)
    for flag, dest in (("--energy", "energy"), ("--section", "section"), ("--seed", "seed"),
                       ("--full-stride", "full_stride")):
        if getattr(args, dest, None):
            raise CliError(f"{flag}: only for a legged model ({', '.join(legged_cli.available())})")
    if args.alpha is None:
        raise CliError("--alpha: the guess of the start's touchdown angle is required, degrees")
    plot = output_path(args.plot, "--plot", suffixes=(".png", ".pdf", ".svg")) if args.plot else None
    s = resolve(args)
    param = _parameter(args, s)
    if param == "v" and not s.model.conservative:
        raise CliError(f"--param v: the speed of a gait of the non-conservative model {s.model.name} is found "
                       "(--v/--speed is its guess), not given; continue in beta, alpha or a parameter")
    if param in ("beta", "alpha") and not 0 < args.to < 90:
        raise CliError(f"--to: an angle must lie in (0, 90) degrees, got {args.to:g}")
    if param == "v" and args.to <= 0:
        raise CliError(f"--to: the speed must be positive, got {args.to:g}")
    if param not in ("beta", "alpha", "v"):
        try:
            s.params.replace(**{param: args.to})
        except ValueError as e:
            raise CliError(f"--to: {e}") from None
    start = collocation.solve(s.model, s.params, s.v, beta=math.radians(args.beta),
                              guess_alpha=math.radians(args.alpha))
    if not start.success:
        raise CliError(f"--alpha/--beta: no fixed point near α = {args.alpha}°, β = {args.beta}° ({start.status})")
    assert start.point is not None  # a successful solution has its point
    if param == "alpha":
        start = collocation.solve(s.model, s.params, s.v, alpha=start.point.alpha, guess_beta=start.point.beta,
                                  warm=start)
    deg = param in ("beta", "alpha")
    start_val = math.degrees(getattr(start.point, param)) if deg else (s.v if param == "v" else
                                                                        float(getattr(s.params, param)))
    # the reported values: the grid of --steps steps from the start to --to, extended as far
    # behind the start (where the branch comes back after a fold), inside the parameter's domain
    if args.to == start_val:
        raise CliError(f"--to: the start's {param} is already {args.to:g}")
    ahead = np.linspace(start_val, args.to, args.steps + 1)[1:]
    vals = np.concatenate([2 * start_val - ahead, ahead])
    vals = vals[(vals > 0) & (vals < 90) if deg else vals > 0 if param == "v" else np.ones(vals.size, bool)]
    values = np.radians(vals) if deg else vals
    to = math.radians(args.to) if deg else args.to
    br = collocation.continuation(s.model, s.params, s.v, start, parameter=param, values=values, to=to,
                                  max_steps=args.max_steps)
    conv = math.degrees if deg else float

    def rows(points):
        # the gait's speed (found, for a non-conservative model) and its stability from every eigenvalue
        return [{"value": conv(p.value), **fp_dict(p.point, p.eigenvalues), "v": p.point.v,
                 "stable": collocation.stable(s.model, p.point)} for p in points]

    pts, folds, path = rows(br.points), rows(br.folds), rows(br.path)
    changes = [conv(c) for c in br.stability_changes]
    if plot is not None:
        from rslip.plots import continuation_figure
        continuation_figure(pts, param, path, folds).savefig(plot, dpi=150)
    end_value = None if br.end_value is None else conv(br.end_value)
    end = br.end if end_value is None else f"{br.end}, near {param} = {end_value:.6g}"
    fold_ids = {id(f) for f in br.folds}
    speed = "m/s" if s.si else "ṽ"
    lines = [f"{p['value']:10.5g}  α {p['alpha_deg']:8.4f}°  β {p['beta_deg']:8.4f}°  "
             + (f"slope {p['slope']:+.4f}" if s.model.conservative else
                f"v {p['v']:.6f} {speed}  |eigenvalues| " + ", ".join(f"{math.hypot(*e):.4f}" for e in p["eigenvalues"])
                + f" ({'stable' if p['stable'] else 'unstable'})")
             + ("  fold" if id(q) in fold_ids else "") for p, q in zip(pts, br.points)]
    fold_lines = [f"fold at {param} = {f['value']:.7g}: α {f['alpha_deg']:.4f}°, β {f['beta_deg']:.4f}°" for f in folds]
    emit(args, {"model": s.model.name, "parameter": param, "branch": pts, "folds": folds, "end": end,
                "end_value": end_value, "stability_changes": changes, "steps": br.steps, "path": path,
                "units": s.units(), "params": params_summary(s)},
         "\n".join(lines + [f"end: {end}"] + (fold_lines or [f"no fold on the branch followed ({br.steps} steps)"])
                   + [f"stability changes near {param} = {', '.join(f'{c:.6g}' for c in changes)}" if changes
                      else "no stability change on the branch followed"]))


def register(sub) -> None:
    desc = ("periodic strides as NLPs solved by IPOPT (collocation), or by shooting on the accurate stride: "
            "fixed points α' = α at the given speed for a conservative model; for a non-conservative one "
            "(`rslip models`) fixed points (ṽ', α') = (ṽ, α) of the whole touchdown state, the speed found from "
            "--v/--speed as its first guess, with both eigenvalues")
    p = sub.add_parser("fixed-points", help=desc, description=desc)
    add_model_args(p)
    g = p.add_argument_group("the given angle (one of)")
    g.add_argument("--alpha", type=angle, metavar="DEG", help="given touchdown angle α (find β), degrees")
    g.add_argument("--beta", type=angle, metavar="DEG", help="given landing angle β (find α), degrees")
    p.add_argument("--method", choices=("collocation", "shooting"), default=None,
                   help="collocation NLP (default) or root-finding on the accurate stride (a legged model: "
                        "shooting, Newton on its section map at fixed --energy)")
    legged_cli.add_args(p, stride=False)
    add_json(p)
    p.set_defaults(fn=cmd_fixed_points)
    desc = ("follow a fixed point's branch as one parameter changes (β, α, ṽ or --speed, k, or any parameter or "
            "settable group of the model) by pseudo-arclength continuation, round folds (turning points, where the "
            "parameter's direction reverses: the branch comes back on its other side); report the folds and the "
            "stability changes. Points are reported at each value of the --steps grid the branch passes (again "
            "after a fold); it stops at --to, where a step fails at the smallest step length (the end of the "
            "feasible region), or after --max-steps steps")
    p = sub.add_parser("continue", help=desc, description=desc)
    add_model_args(p)
    p.add_argument("--alpha", type=angle, metavar="DEG",
                   help="guess of the start's α, degrees (required; not for a legged model: --seed)")
    p.add_argument("--beta", type=angle, required=True, metavar="DEG", help="the start's landing angle β, degrees")
    p.add_argument("--param", default="beta", metavar="NAME",
                   help="the parameter to vary: beta or alpha (degrees), v (ṽ, or m/s with --robot), or any "
                        "parameter or settable group of the model in its declared units (see `rslip models`; k is "
                        "the figure stiffness unless the model has a parameter named k); only that parameter "
                        "changes. A legged model: beta (every angle of attack, degrees), energy, or a parameter; its "
                        "gait starts from --seed on --section at --beta and --energy")
    p.add_argument("--to", type=finite, required=True, help="final value of the parameter (angles in degrees)")
    p.add_argument("--steps", type=count(1000), default=20,
                   help="the reported values: --steps equal steps from the start to --to (also behind the start, "
                        "where the branch returns after a fold); the continuation's step length is at most one "
                        "of them (default 20, at most 1000)")
    p.add_argument("--max-steps", type=count(100000), default=None, metavar="N",
                   help="the cap on continuation steps (default 8 --steps + 40)")
    p.add_argument("--plot", metavar="FILE.png", help="draw the branch (α and slope against the parameter)")
    legged_cli.add_args(p, stride=False)
    p.add_argument_group("legged models").add_argument(
        "--full-stride", action="store_true", help="a legged model: the stride map (back at the same leg's section)")
    add_json(p)
    p.set_defaults(fn=cmd_continue)
