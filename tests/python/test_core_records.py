"""The _core boundary: results cross as bound record classes whose array fields are
read-only numpy views of the record's own storage (no copy), never as dicts or tuples."""

from __future__ import annotations

import gc
import inspect

import numpy as np
import pytest
import shapequery as sq
from shapequery import _core


def test_no_bound_function_returns_a_dict_or_a_tuple():
    functions = [f for _, f in inspect.getmembers(_core, inspect.isbuiltin)]
    assert len(functions) >= 30
    # pybind11 writes each signature as the first line of the docstring.
    returns = {f.__name__: f.__doc__.splitlines()[0].rsplit("->", 1)[1].strip() for f in functions}
    assert not {name: r for name, r in returns.items() if r.startswith(("dict", "tuple"))}


def _cube_points(rng):
    return np.vstack([np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float),
                      rng.random((20, 3))])


def test_array_fields_are_views_of_the_record(fresh_rng):
    hull = _core.convex_hull(_cube_points(fresh_rng), _core.HullMethod.quickhull, False)
    first, second = hull.vertices, hull.vertices
    assert first is not second and np.shares_memory(first, second)  # one storage, no copy
    assert type(first.base).__name__ == "PyCapsule"  # it holds the record
    assert first.shape == (8, 3) and first.dtype == np.float64 and first.flags.c_contiguous
    # read-only, for good: a query that takes the record back reads it without a copy
    assert not first.flags.writeable
    with pytest.raises(ValueError, match="WRITEABLE"):
        first.flags.writeable = True
    with pytest.raises(AttributeError):
        hull.vertices = np.zeros((8, 3))


def test_a_view_keeps_its_record_alive(fresh_rng):
    g = fresh_rng.normal(size=(200, 3))
    samples = g / np.linalg.norm(g, axis=1, keepdims=True)
    centers = _core.poles(samples, 1, 2.0).centers  # the record itself is dropped
    gc.collect()
    np.testing.assert_array_equal(centers, sq.poles(samples, threads=1).centers)


def test_nested_records_and_lists_keep_their_parent_alive():
    cube = sq.Mesh(
        np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float),
        [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]])
    r = _core.mass_properties(*cube._core_args, 1.0, _core.Closure.manifold, True)
    components, total = r.components, r.total
    del r
    gc.collect()
    assert len(components) == 1
    assert components[0].volume == pytest.approx(1.0) and total.volume == pytest.approx(1.0)
    # about the centre (1/2, 1/2, 1/2): I_xx = (1 + 1) / 12 for the unit cube
    np.testing.assert_allclose(total.inertia, np.eye(3) / 6, atol=1e-14)


def test_enums_cross_as_enums():
    u = _core.union_volume(np.zeros((1, 3)), np.ones(1), _core.UnionVolumeMethod.exact, 2, 0, 1)
    assert u.volume == pytest.approx(4 / 3 * np.pi, rel=1e-12)
    with pytest.raises(TypeError):
        _core.union_volume(np.zeros((1, 3)), np.ones(1), 0, 2, 0, 1)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: _core.dual_shape(np.zeros((4, 3)), np.ones(3)),
         r"^radii must have shape \(4,\): one entry per center, got 3$"),
        (lambda: _core.minimal_enclosing_ball_of_balls(np.zeros((2, 3)), np.ones((2, 1))),
         r"^radii must have shape \(2,\): one entry per center, got 2 dimensions$"),
        (lambda: _core.regular_triangulation(np.zeros((4, 3)), np.ones(5), 1),
         r"^weights must have shape \(4,\): one entry per point, got 5$"),
    ],
)
def test_lengths_are_checked_in_one_voice(call, message):
    with pytest.raises(sq.InvalidInputError, match=message):
        call()


@pytest.mark.parametrize(
    ("query", "kept"),
    [
        (lambda p, w: sq.delaunay(p), lambda r: [r.points]),
        (lambda p, w: sq.regular_triangulation(p, w), lambda r: [r.points, r.weights]),
        (lambda p, w: sq.voronoi(p), lambda r: [r.triangulation.points]),
        (lambda p, w: sq.power_diagram(p, w),
         lambda r: [r.triangulation.points, r.triangulation.weights]),
        (lambda p, w: sq.poles(p), lambda r: [r.points]),
    ],
    ids=["delaunay", "regular_triangulation", "voronoi", "power_diagram", "poles"],
)
def test_records_keep_frozen_copies_of_the_callers_arrays(fresh_rng, query, kept):
    # The README's contract: a record's arrays are its own, read-only. Writing the caller's
    # arrays afterwards changes nothing the record holds, and the queries that take the
    # record back (find_simplex, power_crust) read it in place, without a copy.
    points = fresh_rng.random((60, 3))
    weights = fresh_rng.random(60) * 0.01
    record = query(points, weights)
    before = [a.copy() for a in kept(record)]
    points[:] = np.nan
    weights[:] = -1.0
    for array, old in zip(kept(record), before, strict=True):
        assert not array.flags.writeable
        np.testing.assert_array_equal(array, old)
        assert _core.freeze(array, array.dtype) is array  # frozen: no copy when read again
