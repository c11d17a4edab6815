"""The Examples blocks of the public docstrings run and print what they claim."""

from __future__ import annotations

import doctest
import importlib
import inspect
import io

import pytest
import shapequery as sq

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


def test_examples_of_every_public_name() -> None:
    # The API reference documents shapequery.__all__, whatever submodule defines each
    # name; doctest those objects (methods included) so that no example the docs show
    # goes untested, however the modules are laid out.
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    report = io.StringIO()
    seen: set[int] = set()
    for name in sq.__all__:
        obj = getattr(sq, name)
        module = obj if inspect.ismodule(obj) else False  # False: follow every member
        for test in finder.find(obj, f"shapequery.{name}", module=module, globs={}):
            if id(test.docstring) not in seen:  # a method reached twice runs once
                seen.add(id(test.docstring))
                runner.run(test, out=report.write)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, report.getvalue()
    assert result.attempted > 0
