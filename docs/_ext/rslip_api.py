"""Sphinx extension for rslip's API reference.

* ``.. rslip-api::`` renders the package's top-level API from ``rslip.__all__``: one table row per
  name, linked to where the name is documented (the module that defines it), and the full
  documentation of the names that ``rslip`` itself (or a private module) defines. Lazily loaded
  attributes (module ``__getattr__``) are fetched by name, so they need not be in ``dir(rslip)``.
* On every build, each public module of the library (``rslip`` and its subpackages, not the
  application layers ``rslip.cli`` and ``rslip.paper``, not ``_private`` ones) and ``derive.model``
  must be documented by a page of docs/reference/; a missing one is a warning (an error under -W).
* In the docstrings, ``|x|`` is an absolute value in plain-text math (``|slope| < 1``), never a
  reST substitution: a substitution reference that no page defines is kept as that text.
* napoleon reads the Google sections of every docstring, but not the first line of a constant's
  or a property's docstring as ``type: description``: the library writes ``#: the smallest mesh:
  intervals and degree``, where the text before the colon is no type. A class may split its
  attributes into blocks (``Required attributes:``, ``Optional attributes:``): each is an
  Attributes section under its own heading.
* ``Bases: object`` is not shown.
"""
from __future__ import annotations

import importlib
import inspect
import pkgutil

from docutils import nodes
from docutils.statemachine import StringList
from sphinx import addnodes
from sphinx.ext import napoleon
from sphinx.locale import _
from sphinx.pycode import ModuleAnalyzer
from sphinx.transforms import SphinxTransform
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective

logger = logging.getLogger(__name__)

PACKAGE = "rslip"
#: subpackages that are applications of the library, not part of its reference
APPLICATIONS = ("rslip.cli", "rslip.paper")
#: public modules outside the package that the reference documents
EXTRA_MODULES = ("derive.model",)


def _private(dotted: str) -> bool:
    return any(part.startswith("_") for part in dotted.split("."))


def _summary(obj) -> str:
    """The first paragraph of ``obj``'s docstring, on one line ('' without a docstring)."""
    doc = inspect.getdoc(obj) or ""
    return " ".join(doc.strip().split("\n\n", 1)[0].split())


def _defined_at(obj) -> str | None:
    """The dotted name under which ``obj`` is documented in its module, or None."""
    if inspect.ismodule(obj):
        return obj.__name__
    module, qualname = getattr(obj, "__module__", None), getattr(obj, "__qualname__", None)
    if not isinstance(module, str) or not isinstance(qualname, str) or "<locals>" in qualname:
        return None
    if module == PACKAGE or _private(module) or _private(qualname):
        return None
    return f"{module}.{qualname}"


class RslipApi(SphinxDirective):
    """``.. rslip-api::``: the table of ``rslip.__all__`` and the names defined in ``rslip``."""

    has_content = False

    def run(self) -> list[nodes.Node]:
        package = importlib.import_module(PACKAGE)
        self.env.note_dependency(inspect.getfile(package))
        names = getattr(package, "__all__", None)
        if names is None:
            table, docs = [f"``{PACKAGE}`` declares no ``__all__``: its API is the modules of this reference."], []
        else:
            table, docs = self._render(package, list(names))
        table_node, docs_node = nodes.container(), nodes.container()
        self._parse(table, table_node)
        for ref in table_node.findall(addnodes.pending_xref):
            ref["refwarn"] = True  # a name of __all__ that links nowhere is an error, nitpicky or not
        self._parse(docs, docs_node)
        return table_node.children + docs_node.children

    def _parse(self, text: list[str], node: nodes.Element) -> None:
        self.state.nested_parse(StringList(text, source=self.get_source_info()[0]), self.content_offset, node)

    def _render(self, package, names: list[str]) -> tuple[list[str], list[str]]:
        """The table's reST and that of the names documented on this page."""
        comments = ModuleAnalyzer.for_module(PACKAGE).find_attr_docs()  # the ``#:`` comments
        rows, here = [], []
        for name in names:
            try:
                obj = getattr(package, name)
            except AttributeError:
                logger.warning("%s.__all__ names %r, which the package does not define", PACKAGE, name,
                               location=self.get_location())
                continue
            comment = list(comments.get(("", name), []))
            target = _defined_at(obj)
            role = "py:mod" if inspect.ismodule(obj) else "py:obj"
            if target is None:
                target = f"{PACKAGE}.{name}"
                here.append((name, obj, comment))
            summary = _summary(obj) if _documented(obj) else " ".join(" ".join(comment).split())
            rows += [f"   * - :{role}:`{PACKAGE}.{name} <{target}>`", f"     - {summary or '..'}"]
        table = [".. list-table::", "   :widths: 30 70", ""] + rows + [""]
        text = []
        for name, obj, comment in here:
            if inspect.isclass(obj):
                text += [f".. autoclass:: {PACKAGE}.{name}", "   :members:", ""]
            elif _documented(obj):
                text += [f".. autofunction:: {PACKAGE}.{name}", ""]
            else:  # a value: its ``#:`` comment, not its type's docstring
                text += [f".. py:data:: {PACKAGE}.{name}", f"   :value: {_value(obj)}", ""]
                text += ["   " + line for line in comment] + [""]
        return table, text


def _documented(obj) -> bool:
    """Whether ``obj`` carries its own docstring (a module, class or function), not its type's."""
    return inspect.ismodule(obj) or inspect.isclass(obj) or inspect.isroutine(obj) or callable(obj)


def _value(obj) -> str:
    text = " ".join(repr(obj).split())
    return text if len(text) <= 80 else text[:77] + "..."


class AbsoluteValues(SphinxTransform):
    """``|x|`` without a substitution definition is the text ``|x|`` (an absolute value)."""

    # after Sphinx's |version|, |release|, |today| (210), before docutils' Substitutions (220)
    default_priority = 215

    def apply(self, **kwargs) -> None:
        defined = set(self.document.substitution_defs) | set(self.document.substitution_names)
        for ref in list(self.document.findall(nodes.substitution_reference)):
            if ref["refname"] not in defined:
                ref.replace_self(nodes.Text(f"|{ref.astext()}|"))


def _library_modules() -> list[str]:
    package = importlib.import_module(PACKAGE)
    found = [PACKAGE]
    for info in pkgutil.walk_packages(package.__path__, PACKAGE + ".", onerror=lambda name: None):
        name = info.name
        if _private(name) or name.endswith("__main__") or name.startswith(tuple(a + "." for a in APPLICATIONS)):
            continue
        if name in APPLICATIONS:
            continue
        found.append(name)
    return sorted(found) + list(EXTRA_MODULES)


def _check_reference(app, env) -> None:
    documented = set(env.get_domain("py").modules)
    for name in _library_modules():
        if name not in documented:
            logger.warning("module %s is public but not in the API reference: add it to a page of "
                           "docs/reference/", name, type="rslip", subtype="reference")


#: headings of attribute blocks in class docstrings, each read as an Attributes section
ATTRIBUTE_BLOCKS = ("Required attributes:", "Optional attributes:")


def _napoleon(app, what, name, obj, options, lines) -> None:
    """napoleon's docstring processing, with constants and properties read as plain docstrings."""
    if what in ("attribute", "data", "property"):
        what = "object"
    for i in reversed(range(len(lines))):
        if lines[i] in ATTRIBUTE_BLOCKS:
            lines[i:i + 1] = [f".. rubric:: {lines[i][:-1]}", "", "Attributes:"]
    napoleon._process_docstring(app, what, name, obj, options, lines)


def _no_object_base(app, name, obj, options, bases: list) -> None:
    if bases == [object]:
        bases.clear()  # autodoc still writes "Bases:" with nothing after it: removed below


def _no_empty_bases(app, doctree) -> None:
    empty = _("Bases: %s") % ""
    for content in doctree.findall(addnodes.desc_content):
        for paragraph in content.findall(nodes.paragraph):
            if paragraph.astext().strip() == empty.strip():
                paragraph.parent.remove(paragraph)
            break  # only the first paragraph is autodoc's "Bases:" line


def setup(app):
    app.setup_extension("sphinx.ext.napoleon")
    for listener in list(app.events.listeners["autodoc-process-docstring"]):
        if listener.handler is napoleon._process_docstring:
            app.disconnect(listener.id)
            app.connect("autodoc-process-docstring", _napoleon, priority=listener.priority)
    app.connect("autodoc-process-bases", _no_object_base)
    app.connect("doctree-read", _no_empty_bases)
    app.add_directive("rslip-api", RslipApi)
    app.add_transform(AbsoluteValues)
    app.connect("env-check-consistency", _check_reference)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
