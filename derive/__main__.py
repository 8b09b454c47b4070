"""``python -m derive [--check] [--models DIR] [--out DIR]``: regenerate generated/ from derive/models/.

``--models`` reads the model files of another folder (each ``<name>.py`` defining ``MODEL``);
``--out`` writes elsewhere than this checkout's generated/. rslip loads such a folder when the
environment variable RSLIP_GENERATED names it.
"""
from __future__ import annotations

import argparse
import difflib
import importlib
import importlib.util
import sys
import time
from pathlib import Path

from derive import arc, legs, rslip_leg
from derive.codegen import module_source, package_init
from derive.mechanics import derive

ROOT = Path(__file__).resolve().parent.parent
MODELS_DIR = ROOT / "derive" / "models"


def model_names(folder: Path = MODELS_DIR) -> list[str]:
    """Names of the model files in ``folder`` (default derive/models/), sorted."""
    return sorted(p.stem for p in folder.glob("*.py") if not p.stem.startswith("_"))


def _declaration(folder: Path, name: str):
    if folder == MODELS_DIR:
        return importlib.import_module(f"derive.models.{name}").MODEL
    spec = importlib.util.spec_from_file_location(f"_derive_user_models.{name}", folder / f"{name}.py")
    assert spec is not None and spec.loader is not None  # a .py file has a loader
    mod = importlib.util.module_from_spec(spec)
    try:
        spec.loader.exec_module(mod)
    except ValueError as e:  # a declaration that derive.model.Model refuses: one line naming the file
        raise SystemExit(f"{folder / name}.py: {e}") from None
    if not hasattr(mod, "MODEL"):
        raise SystemExit(f"{folder / name}.py defines no MODEL (a derive.model.Model)")
    return mod.MODEL


def render(folder: Path = MODELS_DIR) -> dict[str, str]:
    """File name → text of every file of generated/."""
    files = {}
    names, legged = [], []
    for name in model_names(folder):
        model = _declaration(folder, name)
        if model.name != name:
            raise SystemExit(f"{folder / name}.py declares model name {model.name!r}")
        try:
            if isinstance(model, legs.LeggedModel):  # a body on several legs (derive/legs.py)
                files[f"{name}.py"] = legs.module_source(model, folder / f"{name}.py", ROOT)
                legged.append(name)
            else:
                files[f"{name}.py"] = module_source(derive(model), folder / f"{name}.py", ROOT)
                names.append(name)
        except ValueError as e:
            raise SystemExit(f"{folder / name}.py: {e}") from None
    # the half-circular leg (section 2), not stance models
    files["arc.py"] = arc.module_source(ROOT)
    files["rslip_leg.py"] = rslip_leg.module_source(ROOT)
    files["__init__.py"] = package_init(names) + legs.package_line(legged)
    return files


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m derive", description=__doc__)
    ap.add_argument("--check", action="store_true",
                    help="do not write; exit 1 with a unified diff if generated/ is stale")
    ap.add_argument("--out", type=Path, default=ROOT / "generated",
                    help="output folder (default: generated/ of this checkout)")
    ap.add_argument("--models", type=Path, default=MODELS_DIR,
                    help="folder of model files (default: derive/models/ of this checkout)")
    args = ap.parse_args(argv)
    if not args.models.is_dir():
        ap.error(f"--models: {args.models} is not a folder")
    t0 = time.perf_counter()
    files = render(args.models.resolve())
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
    _note_installed(args.out)
    return 0


def _note_installed(out: Path) -> None:
    """Say so when the rslip that runs would not see what was written."""
    spec = importlib.util.find_spec("generated")
    seen = Path(spec.origin).parent.resolve() if spec and spec.origin else None
    if seen != out.resolve():
        where = f"the installed {seen}" if seen else "no installed generated package"
        also = (" or install this checkout with `python3 -m pip install -e .`"
                if out.resolve() == (ROOT / "generated").resolve() else "")
        print(f"note: rslip reads {where}; to use what was written here, run `RSLIP_GENERATED={out} rslip ...`"
              f"{also}", file=sys.stderr)


if __name__ == "__main__":
    sys.exit(main())
