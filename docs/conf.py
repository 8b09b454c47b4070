"""Sphinx configuration of rslip's documentation.

Build (from the repository root, warnings as errors):

    python3 -m sphinx -W --keep-going -b html docs docs/_build/html

The design notes (docs/*.md) are Markdown read by myst-parser, so their relative links work on
GitHub and here; the API reference (docs/reference/) is autodoc over the library's docstrings
(Google style, read by napoleon). The build writes only under docs/_build: it imports the library
(no compilation: RSLIP_NO_COMPILE) and keeps Matplotlib's cache there.
"""
import os
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent

# Document this checkout's code, not an installed copy; write nothing outside docs/_build.
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(DOCS / "_ext"))
sys.dont_write_bytecode = True
os.environ["RSLIP_NO_COMPILE"] = "1"
os.environ.setdefault("MPLCONFIGDIR", str(DOCS / "_build" / ".matplotlib"))
os.environ.setdefault("MPLBACKEND", "Agg")

project = "rslip"
author = "the rslip authors"
copyright = "the rslip authors"
release = version = __import__("rslip").__version__

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "rslip_api",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "_ext", "Thumbs.db", ".DS_Store"]
# No date or build-dependent text in the pages: two builds of one checkout are identical.
html_last_updated_fmt = None
today_fmt = ""

# Markdown: heading anchors so that links such as models.md#what-a-declaration-says resolve.
myst_heading_anchors = 3
myst_enable_extensions = ["dollarmath"]

# The reference: each page lists its modules with :members: (public names with a docstring, never
# _private ones), in source order.
autodoc_default_options = {
    "member-order": "bysource",
    "show-inheritance": True,
}
autodoc_typehints = "signature"
autodoc_preserve_defaults = True
autoclass_content = "class"
napoleon_google_docstring = True
napoleon_numpy_docstring = False
napoleon_use_rtype = False
python_display_short_literal_types = True

html_theme = "alabaster"
html_title = "rslip"
html_static_path: list[str] = []
html_theme_options = {"description": "Reduced-order running models of legged robots"}

# Nitpicky builds (-n): no intersphinx (the build is offline and deterministic), so the types of
# other packages and the library's private helpers in signatures have no target.
nitpick_ignore_regex = [
    ("py:.*", r"(numpy|np|scipy|sympy|casadi|xarray|mujoco|matplotlib|pathlib|enum|collections|typing)\..*"),
    ("py:.*", r"(.*\.)?_[A-Za-z]\w*"),
]
