"""The Examples blocks of the public docstrings run and print what they claim."""

from __future__ import annotations

import doctest
import importlib

import pytest

MODULES = [
    "shapequery._mesh",
    "shapequery.normals",
    "shapequery.curvature",
    "shapequery.topology",
    "shapequery.primitives",
    "shapequery.io.read",
    "shapequery.io.write",
    "shapequery.mass",
    "shapequery.hull",
    "shapequery.bounds",
    "shapequery.diagrams",
    "shapequery._shapes",
    "shapequery.sampling",
    "shapequery.poles",
    "shapequery.medial",
    "shapequery.medial_axis",
    "shapequery.union",
    "shapequery.crust",
]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name: str) -> None:
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0
    if name not in ("shapequery._mesh", "shapequery.primitives"):
        assert result.attempted > 0, f"{name} has no examples"
