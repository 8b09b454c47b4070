"""The `rslip` command line. Angles are in degrees here (radians in the library).

Every command that reports numbers takes `--json`. Dimensionless runs (`--k`, `--set`,
`--v`) start from the model's declared defaults (m = g = 1, length scale 1) and report times
in units of sqrt(l0/g); robot runs (`--robot NAME --speed V`) use SI and report seconds.
`rslip models` lists the models and their parameters.

Errors are one line naming the flag, file or field, with exit status 2 (bad input) or 1
(a file system or internal error); Ctrl-C ends a sweep with its parts kept (status 130).
"""
from __future__ import annotations

import argparse
import os
import sys

from rslip import __version__, sweep
from rslip.cli import control, gaits, identify, leg, maps, model, paper, robot
from rslip.cli.common import Parser, fail

#: command modules, each with ``register(subparsers)``
GROUPS = (model, maps, gaits, leg, robot, control, identify, paper)


def build_parser() -> argparse.ArgumentParser:
    ap = Parser(prog="rslip", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--version", action="version", version=f"rslip {__version__}")
    sub = ap.add_subparsers(dest="command", required=True, parser_class=Parser)
    for group in GROUPS:
        group.register(sub)
    return ap


def main(argv=None) -> int:
    try:
        parser = build_parser()   # it lists the models: a bad RSLIP_GENERATED folder fails here
    except ValueError as e:
        print(f"rslip: error: {e}", file=sys.stderr)
        return 2
    args, extra = parser.parse_known_args(argv)
    if extra:   # named by the command they were given to (argparse's top-level parser says only "rslip")
        return fail(args.command, f"unrecognized arguments: {' '.join(extra)}", 2)
    try:
        args.fn(args)
    except BrokenPipeError:  # the reader went away (`rslip ... | head`): no traceback, no more output
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    except KeyboardInterrupt as e:
        parts = getattr(e, "parts", None)
        kept = f"; finished parts kept in {parts} (rerun with --resume)" if parts else ""
        return fail(args.command, f"interrupted{kept}", 130)
    except ValueError as e:
        return fail(args.command, str(e), 2)
    except sweep.WorkerDied as e:
        return fail(args.command, str(e), 1)
    except MemoryError:
        return fail(args.command, "out of memory: use a coarser grid or fewer strides", 1)
    except OSError as e:
        return fail(args.command, str(e), 1)
    except Exception as e:  # noqa: BLE001 - the CLI never prints a traceback (RSLIP_DEBUG=1 shows it)
        if os.environ.get("RSLIP_DEBUG"):
            raise
        return fail(args.command, f"internal error: {type(e).__name__}: {e} (RSLIP_DEBUG=1 shows the traceback)", 1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
