"""``python -m derive [--check] [--out DIR]``: regenerate generated/ from derive/models/."""
from __future__ import annotations

import argparse
import difflib
import importlib
import sys
import time
from pathlib import Path

from derive import arc, rslip_leg
from derive.codegen import module_source, package_init
from derive.mechanics import derive

ROOT = Path(__file__).resolve().parent.parent
MODELS_DIR = ROOT / "derive" / "models"


def model_names() -> list[str]:
    """Names of the model files in derive/models/, sorted."""
    return sorted(p.stem for p in MODELS_DIR.glob("*.py") if not p.stem.startswith("_"))


def render() -> dict[str, str]:
    """File name → text of every file of generated/."""
    files = {}
    names = model_names()
    for name in names:
        model = importlib.import_module(f"derive.models.{name}").MODEL
        if model.name != name:
            raise SystemExit(f"derive/models/{name}.py declares model name {model.name!r}")
        files[f"{name}.py"] = module_source(derive(model), MODELS_DIR / f"{name}.py", ROOT)
    # the half-circular leg (section 2), not stance models
    files["arc.py"] = arc.module_source(ROOT)
    files["rslip_leg.py"] = rslip_leg.module_source(ROOT)
    files["__init__.py"] = package_init(names)
    return files


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m derive", description=__doc__)
    ap.add_argument("--check", action="store_true",
                    help="do not write; exit 1 with a unified diff if generated/ is stale")
    ap.add_argument("--out", type=Path, default=ROOT / "generated",
                    help="output folder (default: generated/ of this checkout)")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    files = render()
    if args.check:
        stale = False
        for fname, text in files.items():
            path = args.out / fname
            old = path.read_text() if path.exists() else ""
            if old != text:
                stale = True
                sys.stdout.writelines(difflib.unified_diff(
                    old.splitlines(keepends=True), text.splitlines(keepends=True),
                    f"{path} (committed)", f"{path} (from derive/models)"))
        extra = sorted(p.name for p in args.out.glob("*.py") if p.name not in files) if args.out.exists() else []
        for name in extra:
            stale = True
            print(f"{args.out / name}: no model file derive/models/{name} produces it")
        if stale:
            print("generated/ is stale: run `python -m derive`", file=sys.stderr)
            return 1
        print(f"generated/ is up to date ({len(files)} files, {time.perf_counter() - t0:.1f} s)")
        return 0
    args.out.mkdir(parents=True, exist_ok=True)
    for fname, text in files.items():
        (args.out / fname).write_text(text)
    print(f"wrote {len(files)} files to {args.out} in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
