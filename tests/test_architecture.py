"""The layers of docs/architecture.md, as import-linter contracts and source checks."""
import ast
import subprocess
import sys
from pathlib import Path

import pytest

from rslip.model import available

ROOT = Path(__file__).resolve().parent.parent
LIBRARY = [p for p in (ROOT / "rslip").rglob("*.py") if not {"cli", "paper"} & set(p.relative_to(ROOT / "rslip").parts)]


def test_import_linter_contracts_hold():
    pytest.importorskip("importlinter")
    r = subprocess.run([sys.executable, "-c", "import sys; from importlinter.cli import lint_imports_command; "
                        "sys.exit(lint_imports_command())"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr


def _strings(path: Path):
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            yield node.lineno, node.value


def test_no_model_name_in_library_modules():
    """The library knows models by their declarations only (docs/models.md)."""
    names = set(available())
    hits = [f"{p.relative_to(ROOT)}:{line}: {s!r}" for p in LIBRARY for line, s in _strings(p) if s in names]
    assert not hits, "\n".join(hits)


def test_no_document_outside_the_repository_is_cited():
    bad = []
    for p in [*ROOT.glob("rslip/**/*.py"), *ROOT.glob("derive/**/*.py"), *ROOT.glob("tests/*.py"),
              *ROOT.glob("bench/*.py"), *ROOT.glob("docs/*.md"), ROOT / "README.md"]:
        if p.name != "test_architecture.py" and "DESIGN.md" in p.read_text():
            bad.append(str(p.relative_to(ROOT)))
    assert not bad, bad


def test_docs_exist_and_the_readme_links_them():
    docs = sorted(p.name for p in (ROOT / "docs").glob("*.md"))
    assert {"architecture.md", "models.md", "conventions.md", "numerics.md"} <= set(docs)
    readme = (ROOT / "README.md").read_text()
    for d in docs:
        assert f"docs/{d}" in readme, d
