"""vertex_areas and gaussian_curvature: sums, hand-checked triangles, the circumcentre
construction, libigl's mass matrices, analytic curvature of the sphere and the torus."""

from __future__ import annotations

import re

import numpy as np
import pytest
import shapequery as sq
from conftest import cube_quads, cube_triangles, data_files, load_data_mesh, perturbed_icosphere, random_rotation, tetrahedron
from hypothesis import given
from hypothesis import strategies as st
from oracles import shoelace

AREAS = ["voronoi", "barycentric"]
TRIANGLE_FILES = [
    "libigl/bunny.off",
    "libigl/fandisk.off",
    "libigl/fertility.off",
    "common3d/cow.obj",
    "trimesh/torus.STL",
    "common3d/stanford-bunny.obj",
    "trimesh/capsule.obj",
    "libigl/truck.obj",
    "cgal/fused_vertices.off",
]


# --------------------------------------------------------------------------------------
# vertex areas


@pytest.mark.parametrize("name", data_files())
@pytest.mark.parametrize("area", AREAS)
def test_vertex_areas_sum_to_the_total_area(name, area):
    d = load_data_mesh(name)
    m = d.mesh()
    if area == "voronoi" and not m.is_triangle_mesh:
        with pytest.raises(sq.NotSupportedError):
            sq.vertex_areas(m, area=area)
        return
    a = sq.vertex_areas(m, area=area)
    total = sq.face_areas(m).sum()
    assert a.sum() == pytest.approx(total, rel=1e-12)
    assert (a >= 0).all()
    used = np.zeros(len(a), dtype=bool)
    used[d.indices] = True
    np.testing.assert_array_equal(a[~used], 0.0)


@pytest.mark.parametrize("name", TRIANGLE_FILES)
@pytest.mark.parametrize("area", AREAS)
def test_vertex_areas_match_libigl_massmatrix(name, area):
    igl = pytest.importorskip("igl")
    d = load_data_mesh(name)
    kind = igl.MASSMATRIX_TYPE_VORONOI if area == "voronoi" else igl.MASSMATRIX_TYPE_BARYCENTRIC
    expected = igl.massmatrix(d.vertices, d.triangles, kind).diagonal()
    got = sq.vertex_areas(d.mesh(), area=area)
    # libigl's Voronoi areas are NaN at the vertices of zero-area triangles (0/0 in its
    # cosines); shapequery skips those triangles, which have no area to give.
    ok = np.isfinite(expected)
    assert ok.mean() > 0.5
    np.testing.assert_allclose(got[ok], expected[ok], rtol=1e-9, atol=1e-13 * expected[ok].max())
    assert np.isfinite(got).all()


def test_cube_vertex_areas_by_hand():
    # cube quads, barycentric: every vertex has a quarter of each of its 3 faces
    np.testing.assert_allclose(
        sq.vertex_areas(cube_quads(2.0), area="barycentric"), 3.0, rtol=1e-15
    )
    # cube triangles: the right isosceles halves give the right-angle corner 1/4 and each
    # acute corner 1/8 of the side squared, so every vertex again has 1/4 per face
    v, f = cube_triangles(2.0)
    np.testing.assert_allclose(sq.vertex_areas((v, f)), 3.0, rtol=1e-15)
    # barycentric: a third of each triangle; vertex i touches (count of i in f) triangles
    counts = np.bincount(f.ravel(), minlength=8)
    np.testing.assert_allclose(
        sq.vertex_areas((v, f), area="barycentric"), counts * 2.0 / 3, rtol=1e-15
    )


def test_equilateral_triangles_split_in_thirds():
    v, f = tetrahedron()
    for area in AREAS:
        np.testing.assert_allclose(
            sq.vertex_areas((v, f), area=area), 3 * 2 * np.sqrt(3) / 3, rtol=1e-14
        )


def test_obtuse_triangle_gets_the_mixed_rule():
    # obtuse at vertex 2: it gets half the area, the others a quarter (Meyer et al.)
    v = np.array([[0, 0, 0], [4, 0, 0], [1, 1, 0]], dtype=np.float64)
    np.testing.assert_allclose(sq.vertex_areas((v, [[0, 1, 2]])), [0.5, 0.5, 1.0], rtol=1e-15)
    np.testing.assert_allclose(sq.vertex_areas((v, [[1, 2, 0]])), [0.5, 0.5, 1.0], rtol=1e-15)


def test_right_triangle_by_hand():
    # legs 3 and 4 at vertex 0: cot = 3/4 and 4/3 at the acute corners, cot(90) = 0:
    # (16 * 3/4 + 9 * 4/3) / 8 = 3 at the right angle, 9 * 4/3 / 8 = 1.5 at each other
    v = np.array([[0, 0, 0], [3, 0, 0], [0, 4, 0]], dtype=np.float64)
    np.testing.assert_allclose(sq.vertex_areas((v, [[0, 1, 2]])), [3.0, 1.5, 1.5], rtol=1e-15)


def _circumcentre_areas(p: np.ndarray) -> np.ndarray:
    """Voronoi areas of a planar non-obtuse triangle (2-D points) from its circumcentre:
    the quadrilateral (p_i, mid_ij, circumcentre, mid_ik) by the shoelace formula."""
    (ax, ay), (bx, by), (cx, cy) = p
    d = 2 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by))
    ux = (
        (ax**2 + ay**2) * (by - cy) + (bx**2 + by**2) * (cy - ay) + (cx**2 + cy**2) * (ay - by)
    ) / d
    uy = (
        (ax**2 + ay**2) * (cx - bx) + (bx**2 + by**2) * (ax - cx) + (cx**2 + cy**2) * (bx - ax)
    ) / d
    o = np.array([ux, uy])
    out = []
    for i in range(3):
        j, k = (i + 1) % 3, (i + 2) % 3
        out.append(abs(shoelace(np.array([p[i], (p[i] + p[j]) / 2, o, (p[i] + p[k]) / 2]))))
    return np.array(out)


@given(st.integers(0, 2**32 - 1))
def test_voronoi_areas_are_the_circumcentre_regions(seed):
    rng = np.random.default_rng(seed)
    p = rng.uniform(-1, 1, (3, 2))
    e = [p[(i + 1) % 3] - p[i] for i in range(3)]
    dots = [-(e[i - 1] @ e[i]) for i in range(3)]  # at corner i
    area = abs(shoelace(p))
    if area < 1e-3:
        return
    r = random_rotation(seed)
    v = np.c_[p, np.zeros(3)] @ r.T
    got = sq.vertex_areas((v, [[0, 1, 2]]))
    if min(dots) >= 0:
        expected = _circumcentre_areas(p)
    else:
        obtuse = int(np.argmin(dots))
        expected = np.full(3, area / 4)
        expected[obtuse] = area / 2
    np.testing.assert_allclose(got, expected, rtol=1e-9)
    np.testing.assert_allclose(
        sq.vertex_areas((v, [[0, 1, 2]]), area="barycentric"), area / 3, rtol=1e-12
    )


def test_polygon_barycentric_areas():
    # an L-hexagon (area 3) and a unit square sharing two vertices: area / k per corner
    v = np.array(
        [[0, 0, 0], [2, 0, 0], [2, 1, 0], [1, 1, 0], [1, 2, 0], [0, 2, 0], [2, 2, 0]],
        dtype=np.float64,
    )
    a = sq.vertex_areas((v, [[0, 1, 2, 3, 4, 5], [3, 2, 6, 4]]), area="barycentric")
    np.testing.assert_allclose(a, [0.5, 0.5, 0.75, 0.75, 0.75, 0.5, 0.25], rtol=1e-15)


# --------------------------------------------------------------------------------------
# curvature


def test_gaussian_curvature_matches_libigl():
    igl = pytest.importorskip("igl")
    # the libigl tutorial's pointwise curvature: K = M^-1 (2 pi - angle sum)
    for name in ("libigl/bunny.off", "libigl/fertility.off", "trimesh/torus.STL"):
        d = load_data_mesh(name)
        m = igl.massmatrix(d.vertices, d.triangles, igl.MASSMATRIX_TYPE_VORONOI).diagonal()
        expected = igl.gaussian_curvature(d.vertices, d.triangles) / m
        np.testing.assert_allclose(sq.gaussian_curvature(d.mesh()), expected, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(
            sq.gaussian_curvature(d.mesh(), boundary="ignore"), expected, rtol=1e-9, atol=1e-9
        )


@pytest.mark.parametrize("area", AREAS)
@pytest.mark.parametrize("boundary", ["gauss_bonnet", "ignore"])
def test_curvature_is_deficit_over_area_on_an_open_mesh(area, boundary):
    igl = pytest.importorskip("igl")
    d = load_data_mesh("common3d/stanford-bunny.obj")
    kind = igl.MASSMATRIX_TYPE_VORONOI if area == "voronoi" else igl.MASSMATRIX_TYPE_BARYCENTRIC
    mass = igl.massmatrix(d.vertices, d.triangles, kind).diagonal()
    k = sq.gaussian_curvature(d.mesh(), area=area, boundary=boundary)
    used = mass > 0
    np.testing.assert_allclose(
        k[used], sq.angle_deficits(d.mesh(), boundary=boundary)[used] / mass[used], rtol=1e-9
    )
    assert np.isnan(k[~used]).all() and (~used).sum() == 35947 - 34834


def test_icosphere_curvature_converges_to_one():
    errors = []
    for n in range(1, 5):
        k = sq.gaussian_curvature(sq.primitives.icosphere(n))
        errors.append(np.abs(k - 1).max())
    assert all(b < 0.4 * a for a, b in zip(errors, errors[1:])), errors
    assert errors[-1] < 2e-3
    # mean error of the barycentric areas shrinks as well (their maximum does not: the
    # 12 vertices of valence 5 keep an error of about 0.15)
    means = [
        np.abs(sq.gaussian_curvature(sq.primitives.icosphere(n), area="barycentric") - 1).mean()
        for n in (1, 2, 3)
    ]
    assert means[0] > means[1] > means[2]


@pytest.mark.parametrize("radius", [0.5, 3.0])
def test_icosphere_curvature_scales_with_radius(radius):
    k = sq.gaussian_curvature(sq.primitives.icosphere(4, radius=radius))
    np.testing.assert_allclose(k, 1 / radius**2, rtol=2e-3)


def test_torus_curvature_converges_to_the_analytic_value():
    # on the torus of radii (R, r), K = cos(v) / (r (R + r cos(v))), v the tube angle
    big, small = 1.0, 0.4
    errors = []
    for segments in (24, 48, 96):
        m = sq.primitives.torus(big, small, major_segments=segments, minor_segments=segments // 2)
        v = m.vertices
        cos_v = (np.hypot(v[:, 0], v[:, 1]) - big) / small
        analytic = cos_v / (small * (big + small * cos_v))
        k = sq.gaussian_curvature(m, area="barycentric")
        errors.append(np.abs(k - analytic).max() / np.abs(analytic).max())
    assert errors[0] > 3 * errors[1] > 9 * errors[2], errors
    assert errors[-1] < 5e-3


def test_cube_curvature():
    np.testing.assert_allclose(
        sq.gaussian_curvature(cube_quads(), area="barycentric"), (np.pi / 2) / 0.75, rtol=1e-14
    )
    np.testing.assert_allclose(
        sq.gaussian_curvature(cube_triangles()), (np.pi / 2) / 0.75, rtol=1e-14
    )


def test_nan_where_the_vertex_area_is_zero():
    v, f = perturbed_icosphere(1)
    k = len(v)
    v = np.vstack([v, [[4.0, 4.0, 4.0]], v[f[0, 0]], v[f[0, 0]]])
    faces = np.vstack([f, [[f[0, 0], k + 1, k + 2]]])  # vertices k+1, k+2: zero-area face only
    for area in AREAS:
        c = sq.gaussian_curvature((v, faces), area=area)
        assert np.isnan(c[[k, k + 1, k + 2]]).all()
        assert np.isfinite(c[:k]).all()


# --------------------------------------------------------------------------------------
# invariances


@given(st.integers(0, 2**32 - 1), st.sampled_from(AREAS))
def test_rigid_motion_and_scaling(seed, area):
    v, f = perturbed_icosphere(1, seed=seed % 100)
    r = random_rotation(seed)
    t = np.random.default_rng(seed).normal(size=3) * 20
    a = sq.vertex_areas((v, f), area=area)
    k = sq.gaussian_curvature((v, f), area=area)
    np.testing.assert_allclose(sq.vertex_areas((v @ r.T + t, f), area=area), a, rtol=1e-11)
    np.testing.assert_allclose(
        sq.gaussian_curvature((v @ r.T + t, f), area=area), k, rtol=1e-10, atol=1e-10
    )
    np.testing.assert_allclose(sq.vertex_areas((3 * v, f), area=area), 9 * a, rtol=1e-13)
    np.testing.assert_allclose(sq.gaussian_curvature((3 * v, f), area=area), k / 9, rtol=1e-12)


@given(st.integers(0, 2**32 - 1), st.sampled_from(AREAS))
def test_permutations_permute_results(seed, area):
    rng = np.random.default_rng(seed)
    v, f = perturbed_icosphere(1, seed=seed % 50)
    vp = rng.permutation(len(v))
    faces = np.argsort(vp)[f[rng.permutation(len(f))]]
    np.testing.assert_allclose(
        sq.vertex_areas((v[vp], faces), area=area),
        sq.vertex_areas((v, f), area=area)[vp],
        rtol=1e-13,
    )
    np.testing.assert_allclose(
        sq.gaussian_curvature((v[vp], faces), area=area),
        sq.gaussian_curvature((v, f), area=area)[vp],
        rtol=1e-12,
    )


# --------------------------------------------------------------------------------------
# options and unsupported input


@pytest.mark.parametrize("query", [sq.vertex_areas, sq.gaussian_curvature])
def test_voronoi_is_not_supported_on_polygons(query):
    v, q = cube_quads()
    faces = [[0, 1, 3], [0, 3, 2]] + [list(f) for f in q[1:]]  # faces[2] is the first quad
    with pytest.raises(
        sq.NotSupportedError, match=r"area='voronoi'.*triangles only.*faces\[2\] has 4 vertices"
    ):
        query((v, faces))
    with pytest.raises(sq.NotSupportedError):
        query((v, faces), area="voronoi")
    try:
        query((v, faces))
    except sq.NotSupportedError as exc:
        assert not isinstance(exc, sq.InvalidInputError)
    assert np.isfinite(query((v, faces), area="barycentric")).all()


@pytest.mark.parametrize("query", [sq.vertex_areas, sq.gaussian_curvature])
@pytest.mark.parametrize("bad", ["Voronoi", "mixed", "", None, 1])
def test_unknown_area(query, bad):
    with pytest.raises(
        sq.InvalidInputError,
        match=r"area must be one of 'barycentric', 'voronoi'; got " + re.escape(repr(bad)) + "$",
    ):
        query(cube_triangles(), area=bad)


@pytest.mark.parametrize("bad", ["Ignore", "gauss-bonnet", None])
def test_unknown_boundary_rule(bad):
    with pytest.raises(
        sq.InvalidInputError,
        match=r"boundary must be one of 'gauss_bonnet', 'ignore'; got "
        + re.escape(repr(bad))
        + "$",
    ):
        sq.gaussian_curvature(cube_triangles(), boundary=bad)
