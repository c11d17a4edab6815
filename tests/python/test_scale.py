"""Input scaled by a power of two far from 1 (2**512, 2**-500) gives the unscaled
answer scaled back, or a clear refusal where that answer is beyond float64.

Oracle: multiplying by a power of two is exact in floating point, so for input
whose largest magnitude lies in [0.5, 1) the query of ``x * 2**e`` must equal the
query of ``x`` with lengths times ``2**e``, areas ``2**2e``, volumes ``2**3e``
and normals, angles, winding numbers, indices and booleans unchanged, bit for bit.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
import shapequery as sq

SPHERE = sq.primitives.icosphere(2, radius=0.75)  # largest coordinate in [0.5, 1)
V, F = SPHERE.vertices, SPHERE.faces
POINTS = np.random.default_rng(0).uniform(-1, 1, size=(300, 3))
QUERIES = np.vstack([POINTS[:20] * 0.5, POINTS[:20] * 1.5, V[:5]])
BIG, SMALL = 512, -500
RADII = np.abs(POINTS[:100, 0]) / 4 + 0.1

assert 0.5 <= np.abs(V).max() < 1 and 0.5 <= np.abs(POINTS).max() < 1


def s(x: Any, e: int) -> Any:
    return np.ldexp(np.asarray(x, dtype=np.float64), e)


def same(a: Any, b: Any) -> None:
    np.testing.assert_array_equal(np.asarray(a), np.asarray(b))


# query of the input scaled by 2**e -> what it must equal, from the unscaled query
INVARIANT: dict[str, Callable[[int], Any]] = {
    "face_normals": lambda e: sq.face_normals((s(V, e), F)),
    "vertex_normals angle": lambda e: sq.vertex_normals((s(V, e), F)),
    "vertex_normals area": lambda e: sq.vertex_normals((s(V, e), F), weighting="area"),
    "vertex_normals uniform": lambda e: sq.vertex_normals((s(V, e), F), weighting="uniform"),
    "angle_deficits": lambda e: sq.angle_deficits((s(V, e), F)),
    "winding_number": lambda e: sq.winding_number((s(V, e), F), s(QUERIES, e)),
    "winding_number exact": lambda e: sq.winding_number((s(V, e), F), s(QUERIES, e), beta=0),
    "contains": lambda e: sq.contains((s(V, e), F), s(QUERIES, e)),
    "contains winding": lambda e: sq.contains((s(V, e), F), s(QUERIES, e),
                                              method="winding_number"),
    "in_convex_hull": lambda e: sq.in_convex_hull(s(POINTS, e), s(QUERIES, e)),
    "in_convex_hull exact": lambda e: sq.in_convex_hull(s(POINTS, e), s(QUERIES, e), exact=True),
    "in_convex_hull tolerance": lambda e: sq.in_convex_hull(s(POINTS, e), s(QUERIES, e),
                                                            tolerance=s(0.01, e)),
    "delaunay": lambda e: sq.delaunay(s(POINTS, e)).simplices,
    "delaunay neighbours": lambda e: sq.delaunay(s(POINTS, e)).neighbors,
    "dual_shape tetrahedra": lambda e: sq.dual_shape(s(POINTS[:100], e), s(RADII, e)).tetrahedra,
    "dual_shape triangles": lambda e: sq.dual_shape(s(POINTS[:100], e), s(RADII, e)).triangles,
    "sample_surface faces": lambda e: sq.sample_surface((s(V, e), F), 500, seed=3).face_index,
}


@pytest.mark.parametrize("e", [BIG, SMALL])
@pytest.mark.parametrize("query", sorted(INVARIANT))
def test_scale_free_answers_do_not_change(query: str, e: int) -> None:
    same(INVARIANT[query](e), INVARIANT[query](0))


def _ball(b: Any) -> tuple[Any, ...]:
    return b.center, b.radius, b.support


# query of the input scaled by 2**e -> its lengths, areas, ... divided back, and exact data
EQUIVARIANT: dict[str, Callable[[int], tuple[Any, ...]]] = {
    "minimal_enclosing_ball": lambda e: (
        lambda b: (s(b.center, -e), s(b.radius, -e), b.support))(
            sq.minimal_enclosing_ball(s(POINTS, e))),
    "minimal_enclosing_ball of balls": lambda e: (
        lambda b: (s(b.center, -e), s(b.radius, -e), b.support))(
            sq.minimal_enclosing_ball(s(POINTS[:50], e), s(np.abs(POINTS[:50, 0]) / 4, e))),
    "minimal_enclosing_circle": lambda e: (
        lambda b: (s(b.center, -e), s(b.radius, -e), b.support))(
            sq.minimal_enclosing_circle(s(POINTS[:, :2], e))),
    "bounding_sphere": lambda e: (
        lambda b: (s(b.center, -e), s(b.radius, -e)))(sq.bounding_sphere(s(POINTS, e))),
    "bounding_cylinder": lambda e: (
        lambda c: (s(c.center, -e), c.axis, s(c.radius, -e), s(c.height, -e)))(
            sq.bounding_cylinder(s(POINTS, e), axis=[0, 0, 1])),
    "oriented_bounding_box pca": lambda e: _box(e, "pca"),
    "oriented_bounding_box exact": lambda e: _box(e, "exact"),
    "face_areas": lambda e: (s(sq.face_areas((s(V, e), F)), -2 * e),),
    "poles": lambda e: (
        lambda p: (s(p.centers, -e), s(p.radii, -e), p.sample_poles, p.from_box))(
            sq.poles(s(POINTS, e))),
    "centroid volume": lambda e: (s(sq.centroid((s(V, e), F)).point, -e),),
    "centroid surface": lambda e: (s(sq.centroid((s(V, e), F), method="surface").point, -e),),
    "centroid monte_carlo": lambda e: (
        lambda c: (s(c.point, -e), s(c.standard_error, -e), c.inside))(
            sq.centroid((s(V, e), F), method="monte_carlo", samples=2000, seed=1)),
    "voronoi": lambda e: (s(sq.voronoi(s(POINTS, e)).vertices, -e),),
    "power_diagram": lambda e: (
        s(sq.power_diagram(s(POINTS[:100], e), s(RADII**2, 2 * e)).vertices, -e),),
    "union_distance": lambda e: (
        s(sq.union_distance(s(POINTS, e), s(np.abs(POINTS[:, 0]) / 4 + 0.1, e),
                            s(QUERIES, e)), -e),),
    "sample_surface": lambda e: (s(sq.sample_surface((s(V, e), F), 500, seed=3).points, -e),),
}


def _box(e: int, method: Any) -> tuple[Any, ...]:
    b = sq.oriented_bounding_box(s(POINTS, e), method=method)
    return s(b.center, -e), b.axes, s(b.extents, -e), s(b.volume, -3 * e)


# volumes (2**3e) and curvatures (2**-2e) of 2**512 input leave float64: 2**300 instead
VOLUMES = {"oriented_bounding_box pca", "oriented_bounding_box exact"}


@pytest.mark.parametrize("e", [BIG, SMALL, 300, -300])
@pytest.mark.parametrize("query", sorted(EQUIVARIANT))
def test_lengths_scale_back_exactly(query: str, e: int) -> None:
    if query in VOLUMES and abs(e) > 300:
        pytest.skip("the volume is beyond float64: test_unrepresentable_answers_are_refused")
    for got, want in zip(EQUIVARIANT[query](e), EQUIVARIANT[query](0), strict=True):
        same(got, want)


@pytest.mark.parametrize("e", [300, -300])
def test_areas_volumes_and_curvatures_scale_back_exactly(e: int) -> None:
    hull, hull0 = sq.convex_hull(s(POINTS, e)), sq.convex_hull(POINTS)
    same(hull.vertex_indices, hull0.vertex_indices)
    same(hull.triangles, hull0.triangles)
    same(hull.vertices, s(POINTS, e)[hull0.vertex_indices])  # the input rows themselves
    same(s(hull.volume, -3 * e), hull0.volume)
    same(s(hull.area, -2 * e), hull0.area)
    same(s(sq.vertex_areas((s(V, e), F)), -2 * e), sq.vertex_areas(SPHERE))
    same(s(sq.gaussian_curvature((s(V, e), F)), 2 * e), sq.gaussian_curvature(SPHERE))


@pytest.mark.parametrize("e", [300, -300])
def test_diagram_cells_and_union_volumes_scale_back_exactly(e: int) -> None:
    box = (np.full(3, -1.0), np.full(3, 1.0))
    cut = np.array([[1.0, 1.0, 1.0, 0.5]])  # x + y + z <= 0.5: b scales, a does not
    got = sq.voronoi(s(POINTS, e), bounds=(s(box[0], e), s(box[1], e)),
                     halfspaces=np.hstack([cut[:, :3], s(cut[:, 3:], e)])).cells
    want = sq.voronoi(POINTS, bounds=box, halfspaces=cut).cells
    same(s(got.volumes, -3 * e), want.volumes)
    same(s(got.centroids, -e), want.centroids)
    same(s(got.vertices, -e), want.vertices)
    same(got.face_vertices, want.face_vertices)
    w = s(RADII**2, 2 * e)
    same(sq.regular_triangulation(s(POINTS[:100], e), w).simplices,
         sq.regular_triangulation(POINTS[:100], RADII**2).simplices)
    got_u, want_u = sq.union_volume(s(POINTS[:100], e), s(RADII, e)), sq.union_volume(POINTS[:100], RADII)
    same(s(got_u.volume, -3 * e), want_u.volume)
    same(s(got_u.ball_volumes, -3 * e), want_u.ball_volumes)


@pytest.mark.parametrize("per_component", [False, True])
@pytest.mark.parametrize("e", [200, -150])
def test_mass_properties_scale_back_exactly(e: int, per_component: bool) -> None:
    # inertia goes as length**5: 2**1000 is the furthest a 2**200 input can go, and
    # its entries near 0 (1e-17) are subnormal, so rounded, below 2**-150 input
    got = sq.mass_properties((s(V, e), F), density=3.0, per_component=per_component)
    want = sq.mass_properties(SPHERE, density=3.0, per_component=per_component)
    for g, w in zip([got, *(got.components or ())], [want, *(want.components or ())],
                    strict=True):
        for name, power in [("volume", 3), ("mass", 3), ("area", 2), ("center_of_mass", 1),
                            ("surface_centroid", 1), ("inertia", 5), ("principal_moments", 5)]:
            same(s(getattr(g, name), -power * e), getattr(w, name))
        same(g.principal_axes, w.principal_axes)
        assert (g.inverted, g.is_solid) == (w.inverted, w.is_solid)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: sq.oriented_bounding_box(s(POINTS, BIG), method="pca"),
         r"the box's volume exceeds the float64 range"),
        (lambda: sq.oriented_bounding_box(s(POINTS, BIG)), r"the box's volume exceeds"),
        (lambda: sq.oriented_bounding_box(s(POINTS, SMALL), method="pca"),
         r"the box's volume is below the float64 range"),
        (lambda: sq.convex_hull(s(POINTS, BIG)), r"the hull's volume exceeds"),
        (lambda: sq.convex_hull(s(POINTS, SMALL)), r"the hull's volume is below"),
        (lambda: sq.mass_properties((s(V, BIG), F)), r"the volume exceeds the float64 range"),
        (lambda: sq.mass_properties((s(V, SMALL), F)), r"the volume is below the float64 range"),
        (lambda: sq.mass_properties((s(V, 250), F)), r"the inertia exceeds"),
        (lambda: sq.union_volume(s(POINTS[:100], BIG), s(RADII, BIG)),
         r"the union's volume exceeds the float64 range"),
        (lambda: sq.union_volume(s(POINTS[:100], SMALL), s(RADII, SMALL)),
         r"the union's volume is below the float64 range"),
        (lambda: sq.voronoi(s(POINTS, BIG), bounds=(s(np.full(3, -1.0), BIG),
                                                    s(np.ones(3), BIG))),
         r"a cell's volume exceeds"),
        (lambda: sq.face_areas((s(V, 600), F)), r"a face area exceeds"),
        (lambda: sq.face_areas((s(V, -600), F)), r"a face area is below"),
    ],
)
def test_unrepresentable_answers_are_refused(call: Callable[[], Any], message: str) -> None:
    with pytest.raises(sq.InvalidInputError, match=message):
        call()


def test_input_within_the_normal_range_is_passed_through() -> None:
    # 2**60 is inside [2**-64, 2**64]: computed as given, and still exact here
    same(sq.minimal_enclosing_ball(s(POINTS, 60)).radius,
         s(sq.minimal_enclosing_ball(POINTS).radius, 60))
    assert sq._scale.exponent(s(POINTS, 60)) == 0
    assert sq._scale.exponent(s(POINTS, 65)) == 65
    assert sq._scale.exponent(s(POINTS, -70)) == -70
    assert sq._scale.exponent(np.array([[np.nan, 1e300, 0]])) == 0  # the core names the NaN
