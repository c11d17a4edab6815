"""vertex_normals with the four weightings, against libigl, trimesh, numpy references built
from the documented definitions, hand computations and the fan-splitting argument."""

from __future__ import annotations

import re

import numpy as np
import pytest
import shapequery as sq
from conftest import (
    cube_quads,
    cube_triangles,
    load_data_mesh,
    perturbed_icosphere,
    random_rotation,
    shuffled_vertices,
    subdivide,
)
from hypothesis import given
from hypothesis import strategies as st
from oracles import reference_vertex_normals, unit

WEIGHTINGS = ["angle", "uniform", "area", "area_per_vertex"]
TRIANGLE_FILES = [
    "libigl/bunny.off",
    "libigl/fandisk.off",
    "libigl/3holes.off",
    "common3d/cow.obj",
    "trimesh/torus.STL",
    "common3d/stanford-bunny.obj",
    "trimesh/capsule.obj",
    "libigl/truck.obj",
    "cgal/fused_vertices.off",
]
POLYGON_FILES = [
    "common3d/spot_quadrangulated.obj",
    "common3d/beast.obj",
    "trimesh/wallhole.obj",
    "trimesh/rabbit.obj",
    "cgal/double-torus-example.off",
    "libigl/halftunnel.off",
    "trimesh/target.obj",
]


# --------------------------------------------------------------------------------------
# other libraries


@pytest.mark.parametrize("name", TRIANGLE_FILES)
@pytest.mark.parametrize("weighting", ["uniform", "area", "angle"])
def test_matches_libigl(name, weighting):
    igl = pytest.importorskip("igl")
    d = load_data_mesh(name)
    v, f = d.vertices, d.triangles
    kind = getattr(igl, f"PER_VERTEX_NORMALS_WEIGHTING_TYPE_{weighting.upper()}")
    expected = igl.per_vertex_normals(v, f, kind)
    got = sq.vertex_normals(d.mesh(), weighting=weighting)
    used = np.zeros(len(v), dtype=bool)
    used[f.ravel()] = True
    # libigl gives NaN where a zero-length edge makes an angle undefined and at vertices in
    # no face; shapequery gives a zero row to the latter (checked below) and shares the
    # angle out (see test_angle_deficits). Compare everywhere libigl has a value.
    ok = used & np.isfinite(expected).all(axis=1)
    assert ok.sum() > 0.7 * used.sum()
    np.testing.assert_allclose(got[ok], expected[ok], atol=1e-9)
    assert np.isfinite(got).all()
    np.testing.assert_array_equal(got[~used], 0.0)


@pytest.mark.parametrize("name", TRIANGLE_FILES)
def test_angle_weighting_matches_trimesh(name):
    # trimesh.Trimesh.vertex_normals is geometry.weighted_vertex_normals: face normals
    # weighted by the corner angle (Thuermer & Wuethrich), i.e. weighting="angle".
    trimesh = pytest.importorskip("trimesh")
    d = load_data_mesh(name)
    v, f = d.vertices, d.triangles
    tm = trimesh.Trimesh(v, f, process=False)
    got = sq.vertex_normals(d.mesh(), weighting="angle")
    # trimesh drops faces whose normal is not unit and gives thin faces with all-zero
    # angles a weight of 1: compare away from vertices of degenerate faces
    areas = sq.face_areas(d.mesh())
    edges = np.linalg.norm(v[f] - v[np.roll(f, 1, axis=1)], axis=2)
    bad = (areas <= 1e-12 * areas.max()) | (edges.min(axis=1) == 0)
    ok = np.zeros(len(v), dtype=bool)
    ok[f.ravel()] = True
    ok[f[bad].ravel()] = False
    np.testing.assert_allclose(got[ok], tm.vertex_normals[ok], atol=1e-9)


@pytest.mark.parametrize("name", TRIANGLE_FILES[:3] + POLYGON_FILES)
@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_matches_the_numpy_reference(name, weighting):
    d = load_data_mesh(name)
    expected = reference_vertex_normals(d.vertices, d.offsets, d.indices, weighting)
    got = sq.vertex_normals(d.mesh(), weighting=weighting)
    np.testing.assert_allclose(got, expected, atol=1e-8)


@pytest.fixture(scope="module")
def large_mesh():
    """Two shells of 163,842 vertices: per-vertex rows of 7.5 MiB, past the size from which
    the scatter accumulates in scratch (huge pages) and writes the result in one pass."""
    v, f = subdivide(*perturbed_icosphere(6), 1)
    v, f = np.concatenate([v, 0.5 * v]), np.concatenate([f, f[:, ::-1] + len(v)])
    return v, f, np.arange(0, 3 * len(f) + 1, 3), f.ravel()


@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_large_mesh_matches_the_reference_in_any_vertex_order(large_mesh, weighting):
    v, f, offsets, indices = large_mesh
    got = sq.vertex_normals((v, f), weighting=weighting)
    np.testing.assert_allclose(got, reference_vertex_normals(v, offsets, indices, weighting),
                               atol=1e-8)
    vs, fs, perm = shuffled_vertices(v, f, seed=4)  # new vertex i = old vertex perm[i]
    np.testing.assert_allclose(sq.vertex_normals((vs, fs), weighting=weighting), got[perm],
                               rtol=0, atol=1e-15)


def test_area_per_vertex_equals_area_on_triangle_meshes():
    d = load_data_mesh("libigl/fandisk.off")
    np.testing.assert_allclose(
        sq.vertex_normals(d.mesh(), weighting="area_per_vertex"),
        sq.vertex_normals(d.mesh(), weighting="area"),
        atol=1e-15,
    )


@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_rows_are_unit_or_zero(weighting):
    d = load_data_mesh("common3d/stanford-bunny.obj")
    n = np.linalg.norm(sq.vertex_normals(d.mesh(), weighting=weighting), axis=1)
    used = np.zeros(len(n), dtype=bool)
    used[d.indices] = True
    np.testing.assert_allclose(n[used], 1.0, rtol=1e-14)
    np.testing.assert_array_equal(n[~used], 0.0)
    assert (~used).sum() == 35947 - 34834  # MANIFEST: unreferenced vertices of the scan


# --------------------------------------------------------------------------------------
# closed forms and hand computations


def _cube_diagonals(v):
    return (2 * v - 1) / np.sqrt(3)


@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_cube_quads_give_the_diagonals(weighting):
    v, q = cube_quads()
    np.testing.assert_allclose(
        sq.vertex_normals((v, q), weighting=weighting), _cube_diagonals(v), atol=1e-15
    )


def test_cube_triangles_only_angle_weighting_gives_the_diagonals():
    # The triangulated cube: a corner touches one or two triangles of each face. Angle
    # weighting (pi/2 per face either way) still gives the diagonal; counting triangles
    # (uniform) or their areas (area) does not: the lecture's argument for method 3.
    v, f = cube_triangles()
    diag = _cube_diagonals(v)
    np.testing.assert_allclose(sq.vertex_normals((v, f), weighting="angle"), diag, atol=1e-15)
    for weighting in ("uniform", "area", "area_per_vertex"):
        n = sq.vertex_normals((v, f), weighting=weighting)
        assert np.abs(n - diag).max() > 0.1, weighting
    # vertex 0 touches triangles (0,1,3), (0,3,2) of x=0; (0,4,5), (0,5,1) of y=0;
    # (0,2,6), (0,6,4) of z=0: two of each, so it keeps the diagonal under every weighting
    for weighting in WEIGHTINGS:
        np.testing.assert_allclose(
            sq.vertex_normals((v, f), weighting=weighting)[0], diag[0], atol=1e-15
        )
    # vertex 3 = (0,1,1) touches (0,1,3), (0,3,2) of x=0, (2,3,7) of y=1, (1,7,3) of z=1:
    # uniform: (-2 x + y + z) / sqrt(6); area: the same (all triangles have area 1/2)
    np.testing.assert_allclose(
        sq.vertex_normals((v, f), weighting="uniform")[3],
        np.array([-2, 1, 1]) / np.sqrt(6),
        atol=1e-15,
    )
    np.testing.assert_allclose(
        sq.vertex_normals((v, f), weighting="area")[3],
        np.array([-2, 1, 1]) / np.sqrt(6),
        atol=1e-15,
    )


def test_reflex_corner_of_an_l_hexagon_weighs_three_halves_pi():
    # The flat L-shaped hexagon (normal +z) has a reflex corner at vertex 3 = (1, 1, 0).
    # A wall triangle (3, 2, 6) in the plane y = 1 (normal -y) shares vertex 3, where its
    # angle is atan2(1, 0.5). The angle-weighted normal at vertex 3 is therefore
    # normalize(3*pi/2 * z - atan2(1, 0.5) * y); with pi/2 (the convex angle) it would differ.
    v = np.array([[0, 0, 0], [2, 0, 0], [2, 1, 0], [1, 1, 0], [1, 2, 0], [0, 2, 0], [1.5, 1, 1]])
    faces = [[0, 1, 2, 3, 4, 5], [3, 2, 6]]
    z, y = np.array([0, 0, 1.0]), np.array([0, 1.0, 0])
    wall_angle = np.arctan2(1, 0.5)
    expected = {
        "angle": unit(3 * np.pi / 2 * z - wall_angle * y),
        "uniform": unit(z - y),
        "area": unit(3.0 * z - 0.5 * y),  # L has area 3, the wall 1/2
        "area_per_vertex": unit(3.0 / 6 * z - 0.5 / 3 * y),
    }
    for weighting, n in expected.items():
        got = sq.vertex_normals((v, faces), weighting=weighting)
        np.testing.assert_allclose(got[3], n, atol=1e-15, err_msg=weighting)
        np.testing.assert_allclose(got[[0, 1, 4, 5]], np.tile(z, (4, 1)), atol=1e-15)
    wrong = unit(np.pi / 2 * z - wall_angle * y)
    assert np.abs(sq.vertex_normals((v, faces))[3] - wrong).max() > 0.1


def test_non_planar_quad_uses_its_newell_normal():
    h = 0.5
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, h], [0, 1, 0]], dtype=np.float64)
    n = unit([-h, -h, 2.0])
    for weighting in WEIGHTINGS:
        np.testing.assert_allclose(
            sq.vertex_normals((v, [[0, 1, 2, 3]]), weighting=weighting),
            np.tile(n, (4, 1)),
            atol=1e-15,
        )


# --------------------------------------------------------------------------------------
# degenerate faces and unused vertices


@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_unreferenced_vertex_gets_a_zero_normal(weighting):
    v, f = perturbed_icosphere(1)
    v = np.vstack([v, [[5.0, 5.0, 5.0]]])
    n = sq.vertex_normals((v, f), weighting=weighting)
    np.testing.assert_array_equal(n[-1], 0.0)
    np.testing.assert_array_equal(n[:-1], sq.vertex_normals((v[:-1], f), weighting=weighting))


@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_zero_area_faces_contribute_nothing(weighting):
    v, f = perturbed_icosphere(1)
    n0 = sq.vertex_normals((v, f), weighting=weighting)
    a, b = f[0, 0], f[0, 1]
    k = len(v)
    extra = np.vstack([v, v[a], v[a]])  # vertices k and k + 1 sit exactly on vertex a
    degenerate = np.array([[a, b, a], [a, k, b], [k, k + 1, k], [k, k + 1, a]])
    n1 = sq.vertex_normals((extra, np.vstack([f, degenerate])), weighting=weighting)
    np.testing.assert_array_equal(n1[:k], n0)
    # vertices touched only by zero-area faces get a zero row
    np.testing.assert_array_equal(n1[[k, k + 1]], 0.0)


@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_collinear_triangle_contributes_nothing(weighting):
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0]], dtype=np.float64)
    base = sq.vertex_normals((v, [[0, 1, 2]]), weighting=weighting)
    n = sq.vertex_normals(
        (v, [[0, 1, 2], [0, 3, 1]]), weighting=weighting
    )  # (0,0), (2,0), (1,0): flat
    np.testing.assert_array_equal(n[:3], base[:3])
    np.testing.assert_array_equal(n[3], 0.0)


@pytest.mark.parametrize("weighting", ["angle", "uniform", "area"])
def test_repeated_vertex_face_leaves_its_other_vertices_alone(weighting):
    # Triangle (a, b, c) of a closed mesh replaced by the quad (a, a, b, c): same Newell
    # vector and the same angles at b and c, so the normals at every vertex except a are
    # unchanged. (Not so for "area_per_vertex": the quad has 4 corners, so b and c get
    # area / 4 instead of area / 3.)
    v, f = perturbed_icosphere(1)
    a, b, c = f[0]
    faces = [list(t) for t in f[1:]] + [[a, a, b, c]]
    n0 = sq.vertex_normals((v, f), weighting=weighting)
    n1 = sq.vertex_normals((v, faces), weighting=weighting)
    others = np.setdiff1d(np.arange(len(v)), [a])
    np.testing.assert_allclose(n1[others], n0[others], atol=1e-14)
    # At a itself the face has two corners, so it is counted twice (and, under "angle",
    # with pi + its angle, the share the zero-length edge's corners get); only a unit
    # normal is asserted there.
    np.testing.assert_allclose(np.linalg.norm(n1[a]), 1.0)


# --------------------------------------------------------------------------------------
# fan splitting (the lecture's argument for method 3)


def _pyramid(base: np.ndarray, apex: np.ndarray):
    """A convex planar base polygon (counter-clockwise seen from the apex side), its fan
    triangulations, and the side triangles to the apex. The base faces away from the apex."""
    k = len(base)
    centroid = base.mean(axis=0)
    v = np.vstack([base, apex, centroid])
    top, mid = k, k + 1
    sides = [[i, (i + 1) % k, top] for i in range(k)]
    polygon = [list(range(k))[::-1]]
    fan_first = [[0, i + 1, i] for i in range(1, k - 1)]
    fan_centroid = [[mid, (i + 1) % k, i] for i in range(k)]
    return v, sides, polygon, fan_first, fan_centroid


@st.composite
def convex_pyramids(draw):
    k = draw(st.integers(3, 10))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    # distinct angles at least 0.1 apart on an ellipse: a strictly convex polygon
    gaps = rng.uniform(0.1, 1.0, k)
    angles = np.cumsum(gaps / gaps.sum() * 2 * np.pi)
    xy = np.c_[np.cos(angles) * rng.uniform(0.5, 3), np.sin(angles) * rng.uniform(0.5, 3)]
    base = np.c_[xy, np.zeros(k)]
    apex = np.array([*rng.uniform(-0.5, 0.5, 2), rng.uniform(0.3, 2)])
    r = random_rotation(seed)
    t = rng.normal(size=3)
    return base @ r.T + t, apex @ r.T + t


@given(convex_pyramids())
def test_fan_splitting_keeps_angle_weighted_normals(pyramid):
    base, apex = pyramid
    v, sides, polygon, fan_first, fan_centroid = _pyramid(base, apex)
    original = np.arange(len(base) + 1)
    n_polygon = sq.vertex_normals((v, polygon + sides))[original]
    for fan in (fan_first, fan_centroid):
        np.testing.assert_allclose(
            sq.vertex_normals((v, fan + sides))[original], n_polygon, atol=1e-12
        )


def test_fan_splitting_changes_uniform_and_area_weighted_normals():
    k = 6
    t = 2 * np.pi * np.arange(k) / k
    base = np.c_[np.cos(t), np.sin(t), np.zeros(k)]
    v, sides, polygon, fan_first, fan_centroid = _pyramid(base, np.array([0.2, 0.1, 1.0]))
    original = np.arange(k + 1)
    n = {w: sq.vertex_normals((v, polygon + sides), weighting=w)[original] for w in WEIGHTINGS}
    for fan, name in ((fan_first, "first vertex"), (fan_centroid, "centroid")):
        m = (v, fan + sides)
        np.testing.assert_allclose(
            sq.vertex_normals(m, weighting="angle")[original], n["angle"], atol=1e-14
        )
        for w in ("uniform", "area", "area_per_vertex"):
            change = np.abs(sq.vertex_normals(m, weighting=w)[original] - n[w]).max()
            assert change > 0.3, (w, name)
    # where it must change, by hand: about the centroid every base vertex sees the base
    # normal (-z) twice under "uniform" instead of once
    m = sq.vertex_normals((v, fan_centroid + sides), weighting="uniform")
    side_normals = sq.face_normals((v, sides))
    for i in range(k):
        expected = unit(2 * np.array([0, 0, -1.0]) + side_normals[i] + side_normals[i - 1])
        np.testing.assert_allclose(m[i], expected, atol=1e-14)
        expected = unit(np.array([0, 0, -1.0]) + side_normals[i] + side_normals[i - 1])
        np.testing.assert_allclose(n["uniform"][i], expected, atol=1e-14)


# --------------------------------------------------------------------------------------
# rigid motions and relabelling


@given(st.integers(0, 2**32 - 1), st.sampled_from(WEIGHTINGS), st.booleans())
def test_rigid_motion_rotates_normals(seed, weighting, polygons):
    if polygons:
        m = sq.primitives.torus(major_segments=12, minor_segments=8)
        v, faces = m.vertices, m.faces
        v = v + np.random.default_rng(seed).normal(scale=0.02, size=v.shape)  # non-planar quads
    else:
        v, faces = perturbed_icosphere(1, seed=seed % 100)
    r = random_rotation(seed)
    t = np.random.default_rng(seed).normal(size=3) * 100
    n = sq.vertex_normals((v, faces), weighting=weighting)
    np.testing.assert_allclose(
        sq.vertex_normals((v @ r.T + t, faces), weighting=weighting), n @ r.T, atol=1e-11
    )
    np.testing.assert_allclose(
        sq.vertex_normals((v * 7.5, faces), weighting=weighting), n, atol=1e-13
    )


@given(st.integers(0, 2**32 - 1), st.sampled_from(WEIGHTINGS))
def test_permutations_permute_results(seed, weighting):
    rng = np.random.default_rng(seed)
    v, f = perturbed_icosphere(1, seed=seed % 50)
    vp = rng.permutation(len(v))
    inverse = np.argsort(vp)
    faces = inverse[f[rng.permutation(len(f))]]
    expected = sq.vertex_normals((v, f), weighting=weighting)[vp]
    np.testing.assert_allclose(
        sq.vertex_normals((v[vp], faces), weighting=weighting), expected, atol=1e-14
    )


# --------------------------------------------------------------------------------------
# options


@pytest.mark.parametrize("bad", ["Angle", "", "cotangent", None, 3, "area "])
def test_unknown_weighting(bad):
    with pytest.raises(
        sq.InvalidInputError,
        match=r"weighting must be one of 'uniform', 'area', 'area_per_vertex', 'angle'; got "
        + re.escape(repr(bad))
        + "$",
    ):
        sq.vertex_normals(cube_quads(), weighting=bad)


def test_weighting_is_keyword_only():
    with pytest.raises(TypeError):
        sq.vertex_normals(cube_quads(), "angle")
