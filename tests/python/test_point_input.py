"""Every point-set entry point refuses bad input with an InvalidInputError that
names the argument and the offending row (one table, so a new query joins it)."""

from __future__ import annotations

import numpy as np
import pytest

import shapequery as sq

RNG = np.random.default_rng(7)
P3 = RNG.random((20, 3))
P2 = RNG.random((20, 2))
HULL = sq.convex_hull(P3)

#: name -> (call, argument name in messages, dimension)
ENTRY_POINTS = {
    "convex_hull": (sq.convex_hull, "points", 3),
    "in_convex_hull[queries]": (lambda x: sq.in_convex_hull(HULL, x), "queries", 3),
    "in_convex_hull[points]": (lambda x: sq.in_convex_hull(x, P3), "points", 3),
    "aabb": (sq.aabb, "points", 3),
    "bounding_sphere": (sq.bounding_sphere, "points", 3),
    "minimal_enclosing_ball": (sq.minimal_enclosing_ball, "points", 3),
    "minimal_enclosing_ball[balls]": (
        lambda x: sq.minimal_enclosing_ball(x, np.ones(len(x))), "centers", 3),
    "minimal_enclosing_circle": (sq.minimal_enclosing_circle, "points", 2),
    "oriented_bounding_box": (sq.oriented_bounding_box, "points", 3),
    "bounding_cylinder": (sq.bounding_cylinder, "points", 3),
    "delaunay": (sq.delaunay, "points", 3),
    "voronoi": (sq.voronoi, "points", 3),
    "regular_triangulation": (
        lambda x: sq.regular_triangulation(x, np.full(len(x), 0.01)), "points", 3),
    "power_diagram": (lambda x: sq.power_diagram(x, np.full(len(x), 0.01)), "points", 3),
    "poles": (sq.poles, "points", 3),
    "label_poles": (sq.label_poles, "points", 3),
    "power_crust": (sq.power_crust, "points", 3),
    "polar_balls[normals]": (
        lambda x: sq.polar_balls(x, normals=np.ones((len(x), 3))), "points", 3),
    "union_volume": (lambda x: sq.union_volume(x, np.full(len(x), 0.1)), "centers", 3),
    "union_distance[centers]": (
        lambda x: sq.union_distance(x, np.full(len(x), 0.1), P3), "centers", 3),
    "union_distance[points]": (
        lambda x: sq.union_distance(P3, np.full(20, 0.1), x), "points", 3),
    "union_boundary_distance[samples]": (
        lambda x: sq.union_boundary_distance(P3, np.full(20, 0.1), x), "samples", 3),
    "dual_shape": (lambda x: sq.dual_shape(x, np.full(len(x), 0.1)), "centers", 3),
    "union_medial_axis": (lambda x: sq.union_medial_axis(x, np.full(len(x), 0.1)), "centers", 3),
}

#: entry points whose answer for empty input is documented (no balls: volume 0,
#: distance +inf; no points: no distances; no balls: an empty medial axis)
EMPTY_ALLOWED = {"in_convex_hull[queries]", "union_volume", "union_distance[centers]",
                 "union_distance[points]", "union_medial_axis"}


@pytest.mark.parametrize("name", ENTRY_POINTS)
@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_non_finite_rows_are_named(name, value):
    call, arg, dim = ENTRY_POINTS[name]
    x = (P3 if dim == 3 else P2).copy()
    x[5, dim - 1] = value
    with pytest.raises(sq.InvalidInputError, match=rf"^{arg}\[5\] is not finite"):
        call(x)


@pytest.mark.parametrize("name", ENTRY_POINTS)
def test_wrong_shapes_and_dtypes(name):
    call, arg, dim = ENTRY_POINTS[name]
    for bad in (np.zeros((5, 4)), np.zeros(6), np.zeros((2, 3, 3))):
        with pytest.raises(sq.InvalidInputError, match=rf"^{arg} must have shape"):
            call(bad)
    with pytest.raises(sq.InvalidInputError, match=rf"^{arg} must be a real array"):
        call((P3 if dim == 3 else P2).astype(complex))


@pytest.mark.parametrize("name", [n for n in ENTRY_POINTS if n not in EMPTY_ALLOWED])
def test_empty_input_is_refused(name):
    call, arg, dim = ENTRY_POINTS[name]
    with pytest.raises(sq.InvalidInputError, match=rf"^{arg}"):
        call(np.zeros((0, dim)))


def test_no_queries_give_an_empty_answer():
    inside = sq.in_convex_hull(HULL, np.zeros((0, 3)))
    assert inside.shape == (0,) and inside.dtype == bool
