"""voronoi: scipy.spatial.Voronoi on points in general position (same vertices, same
ridges, same cells), nearest-point checks by brute force, unbounded cells = hull points,
and the clipped cells: closed, outward-oriented polyhedra whose volumes sum to the box's
(or polytope's), equal to the convex hull of scipy's bounded regions, symmetric
neighbours, and a Monte Carlo estimate of the volumes."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from oracles import Peer, check_closed_cells

scipy_spatial = Peer("scipy.spatial")  # only the tests that compare with scipy need it


def match_rows(a: np.ndarray, b: np.ndarray, tol: float = 1e-9) -> np.ndarray:
    """Index into b of the row equal (within tol) to each row of a."""
    tree = scipy_spatial.cKDTree(b)
    d, i = tree.query(a)
    assert d.max() < tol
    return i


@pytest.mark.parametrize("dim", [2, 3])
def test_matches_scipy_voronoi(fresh_rng, dim):
    p = fresh_rng.random((200, dim))
    v = sq.voronoi(p)
    ref = scipy_spatial.Voronoi(p)
    # same vertices (one per Delaunay simplex in general position)
    assert len(v.vertices) == len(ref.vertices)
    to_ref = match_rows(v.vertices, ref.vertices, 1e-8)
    assert len(set(to_ref)) == len(to_ref)
    # same ridges: point pairs and their vertices
    ours = {tuple(r): i for i, r in enumerate(v.ridge_points.tolist())}
    theirs = {tuple(sorted(r)): i for i, r in enumerate(ref.ridge_points.tolist())}
    # qhull leaves out the ridges of hull edges in a single tetrahedron (one finite
    # vertex); every other ridge is the same
    assert set(theirs) <= set(ours)
    for pair in set(ours) - set(theirs):
        assert dim == 3 and len(v.ridge(ours[pair])) == 2 and v.ridge(ours[pair])[0] == -1
    for pair, i in ours.items():
        if pair not in theirs:
            continue
        mine = v.ridge(i)
        expected = ref.ridge_vertices[theirs[pair]]
        mapped = sorted(int(to_ref[x]) if x >= 0 else -1 for x in mine)
        assert mapped == sorted(expected)
    # same cells (region vertex sets), unbounded exactly on the hull
    hull = set(scipy_spatial.ConvexHull(p).vertices.tolist())
    for i in range(len(p)):
        region = ref.regions[ref.point_region[i]]
        assert set(to_ref[v.cell(i)].tolist()) == {x for x in region if x >= 0}
        assert bool(v.cell_unbounded[i]) == (i in hull) == (-1 in region)


@pytest.mark.parametrize("dim", [2, 3])
def test_cell_vertices_are_nearest_to_their_points(fresh_rng, dim):
    p = fresh_rng.normal(size=(150, dim))
    v = sq.voronoi(p)
    d = np.linalg.norm(v.vertices[:, None] - p[None], axis=2)
    nearest = d.min(axis=1)
    for i in range(len(p)):
        cell = v.cell(i)
        np.testing.assert_allclose(d[cell, i], nearest[cell], rtol=1e-9, atol=1e-12)
    # each ridge's vertices are equidistant from its two points
    for r in range(0, len(v.ridge_points), 7):
        a, b = v.ridge_points[r]
        x = v.ridge(r)
        x = x[x >= 0]
        np.testing.assert_allclose(d[x, a], d[x, b], rtol=1e-9)


def test_2d_cells_are_counter_clockwise(fresh_rng):
    p = fresh_rng.random((100, 2))
    v = sq.voronoi(p)
    for i in np.flatnonzero(~v.cell_unbounded):
        x, y = v.vertices[v.cell(i)].T
        assert 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) > 0


@pytest.mark.parametrize("dim", [2, 3])
def test_clipped_volumes_sum_to_the_box(fresh_rng, dim):
    p = fresh_rng.random((300, dim))
    lo, hi = np.full(dim, 0.1), np.array([0.9, 0.8, 1.0][:dim])
    v = sq.voronoi(p, bounds=(lo, hi))
    assert v.cells.volumes.sum() == pytest.approx(np.prod(hi - lo), rel=1e-12)
    outside = np.any((p < lo) | (p > hi), axis=1)
    assert outside.any()  # points outside the box keep the part of their cell inside
    check_closed_cells(v)
    # centroids inside the box; cells of the bounded interior equal scipy's regions
    ok = v.cells.volumes > 0
    assert np.all(v.cells.centroids[ok] >= lo - 1e-12) and np.all(v.cells.centroids[ok] <= hi + 1e-12)
    ref = scipy_spatial.Voronoi(p)
    checked = 0
    for i in range(len(p)):
        region = ref.regions[ref.point_region[i]]
        if -1 in region or not region:
            continue
        corners = ref.vertices[region]
        if np.all(corners > lo) and np.all(corners < hi):
            hull = scipy_spatial.ConvexHull(corners)
            assert v.cells.volumes[i] == pytest.approx(hull.volume, rel=1e-9)
            checked += 1
    assert checked > 20


def test_clipped_neighbours_are_symmetric(fresh_rng):
    p = fresh_rng.random((200, 3))
    v = sq.voronoi(p, bounds=([0, 0, 0], [1, 1, 1]))
    c = v.cells
    pairs = set()
    for i in range(len(p)):
        for f, nb in zip(c.faces(i), c.face_neighbors[c.cell_face_offsets[i] : c.cell_face_offsets[i + 1]]):
            x = c.vertices[f]
            area = 0.5 * np.linalg.norm(sum(np.cross(x[0] - x[k], x[0] - x[k + 1]) for k in range(1, len(f) - 1)))
            if nb >= 0 and area > 1e-9:
                pairs.add((i, int(nb)))
    assert pairs == {(b, a) for a, b in pairs}
    assert {tuple(sorted(x)) for x in pairs} <= set(map(tuple, v.ridge_points.tolist()))


@pytest.mark.parametrize("dim", [2, 3])
def test_clipped_volumes_against_monte_carlo(dim):
    rng = np.random.default_rng(3)
    p = rng.random((12, dim))
    v = sq.voronoi(p, bounds=(np.zeros(dim), np.ones(dim)))
    samples = rng.random((200_000, dim))
    nearest = scipy_spatial.cKDTree(p).query(samples)[1]
    fraction = np.bincount(nearest, minlength=len(p)) / len(samples)
    sigma = np.sqrt(fraction * (1 - fraction) / len(samples))
    assert np.all(np.abs(fraction - v.cells.volumes) < 5 * sigma + 1e-12)
    centroids = np.array([samples[nearest == i].mean(axis=0) for i in range(len(p))])
    np.testing.assert_allclose(v.cells.centroids, centroids, atol=5e-3)


def test_polytope_bounds():
    rng = np.random.default_rng(4)
    p = rng.random((100, 3))
    # the unit cube cut by x + y + z <= 1.5: half the cube by symmetry
    v = sq.voronoi(p, bounds=([0, 0, 0], [1, 1, 1]), halfspaces=[[1, 1, 1, 1.5]])
    assert v.cells.volumes.sum() == pytest.approx(0.5, rel=1e-12)
    check_closed_cells(v)
    assert np.all(v.cells.centroids[v.cells.volumes > 0].sum(axis=1) <= 1.5 + 1e-12)


def test_grid_cells_are_unit_cubes():
    g = np.arange(5.0)
    p = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
    v = sq.voronoi(p, bounds=([-0.5] * 3, [4.5] * 3))
    np.testing.assert_allclose(v.cells.volumes, 1.0, rtol=1e-12)
    np.testing.assert_allclose(v.cells.centroids, p, atol=1e-12)
    check_closed_cells(v)


def test_duplicates_get_empty_cells(fresh_rng):
    p = fresh_rng.random((30, 2))
    q = np.concatenate([p, p[:2]])
    v = sq.voronoi(q, bounds=([0, 0], [1, 1]))
    assert v.cells.volumes.sum() == pytest.approx(1.0)
    assert np.all(v.cells.volumes[30:] == 0) and len(v.cell(30)) == 0
    ref = sq.voronoi(p, bounds=([0, 0], [1, 1]))
    np.testing.assert_allclose(v.cells.volumes[:30], ref.cells.volumes, rtol=1e-12)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"bounds": ([0, 0, 0], [1, 1])}, "3 coordinates"),
        ({"bounds": ([0, 0, 1], [1, 1, 1])}, "lo < hi"),
        ({"bounds": ([0, 0, 0], [1, 1, np.inf])}, "finite"),
        ({"bounds": 5}, "pair"),
        ({"halfspaces": [[1, 0, 0, 1]]}, "need bounds"),
        ({"bounds": ([0, 0, 0], [1, 1, 1]), "halfspaces": [[1, 0, 1]]}, r"\(n, 4\)"),
        ({"bounds": ([0, 0, 0], [1, 1, 1]), "halfspaces": [[0, 0, 0, 1]]}, "zero normal"),
    ],
)
def test_bad_bounds(kwargs, match):
    p = np.random.default_rng(0).random((10, 3))
    with pytest.raises(sq.InvalidInputError, match=match):
        sq.voronoi(p, **kwargs)


def test_nbytes_and_zero_copy(fresh_rng):
    v = sq.voronoi(fresh_rng.random((100, 3)), bounds=([0, 0, 0], [1, 1, 1]))
    assert v.nbytes > v.triangulation.nbytes + v.cells.nbytes
    assert v.cell_unbounded.dtype == np.bool_ and v.vertices.base is not None


@pytest.mark.parametrize("noise", [1e-13, 1e-12, 1e-9])
def test_nearly_degenerate_grid_cells_stay_closed(noise):
    """A grid shaken by rounding-sized noise: nearly coincident cut points must not
    leave a cell open (the caps are chained from the cut faces, not sorted)."""
    g = np.arange(5.0)
    p = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
    p = p + np.random.default_rng(1).normal(size=p.shape) * noise
    v = sq.voronoi(p, bounds=([-0.5] * 3, [4.5] * 3))
    assert v.cells.volumes.sum() == pytest.approx(125.0, rel=1e-13)
    np.testing.assert_allclose(v.cells.volumes, 1.0, rtol=1e-6)
    check_closed_cells(v)


def test_3d_ridges_turn_counter_clockwise_about_their_points(fresh_rng):
    """Ridge r's polygon has its normal (right-hand rule) along p[b] - p[a], (a, b) =
    ridge_points[r]: counter-clockwise seen from b, outward for the cell of a."""
    p = fresh_rng.random((500, 3))
    v = sq.voronoi(p)
    checked = 0
    for r in range(len(v.ridge_points)):
        x = v.ridge(r)
        if x[0] < 0:
            continue
        q = v.vertices[x]
        normal = np.cross(q, np.roll(q, -1, axis=0)).sum(axis=0)
        a, b = v.ridge_points[r]
        assert np.dot(normal, p[b] - p[a]) > -1e-12
        checked += 1
    assert checked > 1000


def test_nearly_flat_cells_have_empty_voronoi_balls():
    # Exact surface samples of a planar-quad torus: many nearly flat Delaunay
    # cells, whose circumcentres double-precision Cramer put at infinity or far
    # off (quadruple precision since); every Voronoi ball must be empty.
    from scipy.spatial import cKDTree

    torus = sq.primitives.torus()
    p = sq.sample_surface(torus, 20000, seed=0).points
    d, v = sq.delaunay(p), sq.voronoi(p)
    assert np.isfinite(v.vertices).all()
    r = np.linalg.norm(v.vertices - p[d.simplices[:, 0]], axis=1)
    nearest, _ = cKDTree(p).query(v.vertices)
    assert np.all(nearest >= r * (1 - 1e-9))
