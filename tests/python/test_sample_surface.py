"""sample_surface: area-uniform samples, checked by chi-square against the face areas,
against trimesh's sampler, and for determinism."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from conftest import cube_quads, load_data_mesh, perturbed_icosphere, subdivide
from scipy import stats


def _areas(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    a, b, c = (vertices[triangles[:, i]] for i in range(3))
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


def test_counts_per_face_follow_the_area_fractions() -> None:
    v, f = perturbed_icosphere(subdivisions=1, noise=0.3, seed=3)
    area = _areas(v, f)
    points, face = sq.sample_surface((v, f), 200_000, seed=11)
    counts = np.bincount(face, minlength=len(f))
    expected = area / area.sum() * len(face)
    assert stats.chisquare(counts, expected).pvalue > 1e-3
    # a wrong sampler (uniform by face) is refused by the same test
    uniform = np.bincount(np.random.default_rng(0).integers(0, len(f), len(face)), minlength=len(f))
    assert stats.chisquare(uniform, expected).pvalue < 1e-6


def test_samples_lie_inside_their_triangle_uniformly() -> None:
    v = np.array([[0.0, 0, 0], [3, 0, 0], [0, 1, 0], [0, 0, 5]])
    f = np.array([[0, 1, 2], [0, 2, 3]])
    points, face = sq.sample_surface((v, f), 100_000, seed=2)
    for k, tri in enumerate(f):
        p = points[face == k]
        a, b, c = v[tri]
        # barycentric coordinates from the plane of the triangle
        m = np.column_stack([b - a, c - a])
        uv, *_ = np.linalg.lstsq(m, (p - a).T, rcond=None)
        np.testing.assert_allclose(m @ uv, (p - a).T, atol=1e-12)  # in the plane
        u, w = uv
        assert (u >= -1e-12).all() and (w >= -1e-12).all() and (u + w <= 1 + 1e-12).all()
        # the four midpoint sub-triangles take a quarter each
        corner = np.select([u > 0.5, w > 0.5, u + w < 0.5], [0, 1, 2], 3)
        assert stats.chisquare(np.bincount(corner, minlength=4)).pvalue > 1e-3
        np.testing.assert_allclose(p.mean(axis=0), (a + b + c) / 3, atol=0.02)


def test_polygons_are_sampled_by_area() -> None:
    # a 1 x 2 x 3 box of six quads: face areas 6, 6, 3, 3, 2, 2 (in cube_quads' order)
    v, quads = cube_quads()
    v = v * [1.0, 2.0, 3.0]
    points, face = sq.sample_surface((v, quads), 120_000, seed=5)
    counts = np.bincount(face, minlength=6)
    areas = np.array([6, 6, 3, 3, 2, 2], dtype=np.float64)
    assert stats.chisquare(counts, areas / areas.sum() * len(face)).pvalue > 1e-3
    # each point on its face's plane and within the box
    normals = np.abs(sq.face_normals((v, quads)))
    axis = np.argmax(normals, axis=1)[face]
    plane = v[quads[face, 0], axis]
    np.testing.assert_allclose(points[np.arange(len(face)), axis], plane, atol=1e-12)
    assert (points >= -1e-12).all() and (points <= np.array([1, 2, 3]) + 1e-12).all()
    # uniform within a face: the x-coordinate on the quads normal to y is uniform on [0, 1]
    x = points[np.isin(face, [2, 3]), 0]
    assert stats.kstest(x, "uniform").pvalue > 1e-3


def test_a_regular_hexagon_is_sampled_uniformly() -> None:
    angles = np.arange(6) * np.pi / 3
    v = np.column_stack([np.cos(angles), np.sin(angles), np.zeros(6)])
    points, face = sq.sample_surface(sq.Mesh(v, [list(range(6))]), 60_000, seed=9)
    assert (face == 0).all()
    # distance from the centre: P(|p| < t * apothem-scaled hexagon) = t^2
    apothems = np.column_stack([np.cos(angles + np.pi / 6), np.sin(angles + np.pi / 6)])
    r = np.max(points[:, :2] @ apothems.T, axis=1)
    t = r / np.cos(np.pi / 6)
    assert t.max() <= 1 + 1e-12
    assert stats.kstest(t**2, "uniform").pvalue > 1e-3


def test_density_matches_trimesh_on_a_real_mesh() -> None:
    trimesh = pytest.importorskip("trimesh")
    data = load_data_mesh("libigl/bunny.off")
    tm = trimesh.Trimesh(data.vertices, data.triangles, process=False)
    n = 100_000
    ours, _ = sq.sample_surface(data.mesh(), n, seed=0)
    theirs, _ = trimesh.sample.sample_surface(tm, n, seed=0)
    # the first and second moments agree within a few standard errors
    for f in (lambda p: p, lambda p: p**2):
        a, b = f(ours), f(theirs)
        se = np.sqrt(a.var(axis=0) / n + b.var(axis=0) / n)
        assert (np.abs(a.mean(axis=0) - b.mean(axis=0)) < 5 * se).all()
    # and the counts on a coarse grid of cells agree (two-sample chi-square)
    lo, hi = data.vertices.min(axis=0), data.vertices.max(axis=0)
    def cells(p):
        c = np.minimum(((p - lo) / (hi - lo) * 4).astype(int), 3)
        return np.bincount(c[:, 0] * 16 + c[:, 1] * 4 + c[:, 2], minlength=64)
    ca, cb = cells(ours), cells(theirs)
    keep = (ca + cb) > 0
    assert stats.chi2_contingency(np.stack([ca[keep], cb[keep]])).pvalue > 1e-3


def test_deterministic_and_independent_of_threads(monkeypatch) -> None:
    v, f = subdivide(*perturbed_icosphere(1), times=1)
    a = sq.sample_surface((v, f), 200_000, seed=4)
    b = sq.sample_surface((v, f), 200_000, seed=4)
    np.testing.assert_array_equal(a.points, b.points)
    np.testing.assert_array_equal(a.face_index, b.face_index)
    monkeypatch.setenv("SHAPEQUERY_NUM_THREADS", "1")
    c = sq.sample_surface((v, f), 200_000, seed=4)
    np.testing.assert_array_equal(a.points, c.points)
    d = sq.sample_surface((v, f), 200_000, seed=5)
    assert not np.array_equal(a.points, d.points)
    # a prefix of the samples does not depend on the count
    e = sq.sample_surface((v, f), 1000, seed=4)
    np.testing.assert_array_equal(e.points, a.points[:1000])


def test_result_arrays() -> None:
    points, face = sq.sample_surface(sq.primitives.torus(), 10)
    assert points.shape == (10, 3) and points.dtype == np.float64 and points.flags.c_contiguous
    assert face.shape == (10,) and face.dtype == np.int64
    empty = sq.sample_surface(sq.primitives.torus(), 0)
    assert empty.points.shape == (0, 3) and empty.face_index.shape == (0,)


def test_bad_input() -> None:
    torus = sq.primitives.torus()
    with pytest.raises(sq.InvalidInputError, match="^count must be an integer >= 0"):
        sq.sample_surface(torus, -1)
    with pytest.raises(sq.InvalidInputError, match="^count must be an integer"):
        sq.sample_surface(torus, 10.0)  # type: ignore[arg-type]
    with pytest.raises(sq.InvalidInputError, match="^seed must be"):
        sq.sample_surface(torus, 10, seed=-1)
    flat = ([[0, 0, 0], [1, 0, 0], [2, 0, 0]], [[0, 1, 2]])
    with pytest.raises(sq.DegenerateInputError, match="surface area 0"):
        sq.sample_surface(flat, 10)
    with pytest.raises(sq.DegenerateInputError, match="0 faces"):
        sq.sample_surface(sq.Mesh(np.zeros((3, 3)), np.zeros((0, 3), np.int64)), 10)


def test_from_four_threads() -> None:
    from concurrent.futures import ThreadPoolExecutor

    mesh = load_data_mesh("common3d/spot_quadrangulated.obj").mesh()  # quads
    serial = sq.sample_surface(mesh, 100_000, seed=8)
    with ThreadPoolExecutor(4) as pool:
        results = list(pool.map(lambda _: sq.sample_surface(mesh, 100_000, seed=8), range(8)))
    for r in results:
        np.testing.assert_array_equal(r.points, serial.points)
        np.testing.assert_array_equal(r.face_index, serial.face_index)
