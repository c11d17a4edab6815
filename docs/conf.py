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
    text = (Path(__file__).parent / "api.rst").read_text()
    listed = set(re.findall(r"^   ([A-Za-z_][A-Za-z0-9_]*)$", text, flags=re.MULTILINE))
    public = set(shapequery.__all__)
    missing, extra = sorted(public - listed), sorted(listed - public)
    if missing or extra:
        raise RuntimeError(
            f"docs/api.rst must list shapequery.__all__: missing {missing}, not public {extra}"
        )


def setup(app: object) -> None:
    app.connect("builder-inited", _check_api_lists_every_public_name)  # type: ignore[attr-defined]
