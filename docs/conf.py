"""Sphinx configuration of the shapequery documentation (docs/build.sh builds it)."""

from __future__ import annotations

import re
from pathlib import Path

import shapequery

project = "shapequery"
author = "shapequery developers"
copyright = "shapequery developers, GPL-3.0-or-later"
release = version = shapequery.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "numpydoc",
    "myst_parser",
]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build"]
templates_path = ["_templates"]

# The reference documents the top-level names (shapequery.vertex_normals), whatever
# submodule defines them; signatures stay short, the numpydoc sections carry the types.
autosummary_generate = True
autosummary_imported_members = True
autodoc_typehints = "none"
autodoc_default_options = {"member-order": "bysource"}
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
add_module_names = False

myst_enable_extensions = ["dollarmath"]
myst_heading_anchors = 3

html_theme = "furo"
html_title = f"shapequery {release}"
html_static_path = ["_static"]


def _check_api_lists_every_public_name(app: object) -> None:
    """api.rst must list exactly shapequery.__all__: a new query cannot go undocumented."""
    text = (DOCS / "api.rst").read_text()
    listed = set(re.findall(r"^   ([A-Za-z_][A-Za-z0-9_]*)$", text, flags=re.MULTILINE))
    public = set(shapequery.__all__)
    missing, extra = sorted(public - listed), sorted(listed - public)
    if missing or extra:
        raise RuntimeError(
            f"docs/api.rst must list shapequery.__all__: missing {missing}, not public {extra}"
        )


DOCS = Path(__file__).resolve().parent
HEADERS = DOCS.parent / "cpp" / "include" / "shapequery"


def _write_cpp_reference(app: object) -> None:
    """generated/cpp_headers.rst: every public header, verbatim (their comments are the docs)."""
    lines = [
        "C++ headers",
        "===========",
        "",
        "The public headers of the C++ package, as installed: each query's ``Options``",
        "struct, result and free function, documented in its comments. See",
        ":doc:`../guide/cpp` for the package and the shape of the API.",
        "",
    ]
    for header in sorted(HEADERS.glob("*.hpp")):
        title = f"shapequery/{header.name}"
        lines += [title, "-" * len(title), "",
                  f".. literalinclude:: ../../cpp/include/shapequery/{header.name}",
                  "   :language: cpp", ""]
    out = DOCS / "generated" / "cpp_headers.rst"
    out.parent.mkdir(exist_ok=True)
    text = "\n".join(lines)
    if not out.is_file() or out.read_text() != text:  # unchanged: no rebuild
        out.write_text(text)


def setup(app: object) -> None:
    app.connect("builder-inited", _check_api_lists_every_public_name)  # type: ignore[attr-defined]
    app.connect("builder-inited", _write_cpp_reference)  # type: ignore[attr-defined]
