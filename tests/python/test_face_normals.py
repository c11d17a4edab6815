"""face_normals and face_areas (Newell's method) against closed forms, hand computations,
the textbook Newell formula, the shoelace formula, trimesh and libigl."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from conftest import CUBE_QUAD_NORMALS, cube_quads, cube_triangles, icosahedron, load_data_mesh, octahedron, perturbed_icosphere, random_rotation, tetrahedron
from hypothesis import given
from hypothesis import strategies as st
from oracles import newell_reference, scatter_add, shoelace

TRIANGLE_FILES = [
    "libigl/bunny.off",
    "libigl/fandisk.off",
    "common3d/cow.obj",
    "trimesh/torus.STL",
    "common3d/stanford-bunny.obj",
    "trimesh/cycloidal.ply",
]
POLYGON_FILES = [
    "common3d/spot_quadrangulated.obj",
    "common3d/beast.obj",
    "trimesh/wallhole.obj",
    "trimesh/rabbit.obj",
    "cgal/double-torus-example.off",
]


def _newell_csr(vertices, offsets, indices):
    """Textbook Newell vectors of every face of a CSR mesh, vectorised."""
    sizes = np.diff(offsets)
    face_of = np.repeat(np.arange(len(sizes)), sizes)
    pos = np.arange(len(indices))
    nxt = np.where(pos + 1 == offsets[face_of + 1], offsets[face_of], pos + 1)
    p, q = vertices[indices], vertices[indices[nxt]]
    terms = np.stack(
        [
            (p[:, 1] - q[:, 1]) * (p[:, 2] + q[:, 2]),
            (p[:, 2] - q[:, 2]) * (p[:, 0] + q[:, 0]),
            (p[:, 0] - q[:, 0]) * (p[:, 1] + q[:, 1]),
        ],
        axis=1,
    )
    return scatter_add(face_of, terms, len(sizes))


# --------------------------------------------------------------------------------------
# closed forms


@pytest.mark.parametrize("side", [1.0, 2.5])
def test_cube_quads(side):
    m = sq.Mesh(*cube_quads(side))
    np.testing.assert_allclose(sq.face_normals(m), CUBE_QUAD_NORMALS, atol=1e-15)
    np.testing.assert_allclose(sq.face_areas(m), side**2, rtol=1e-15)


def test_cube_triangles():
    m = sq.Mesh(*cube_triangles(3.0))
    np.testing.assert_allclose(
        sq.face_normals(m), np.repeat(CUBE_QUAD_NORMALS, 2, axis=0), atol=1e-15
    )
    np.testing.assert_allclose(sq.face_areas(m), 4.5, rtol=1e-15)
    assert sq.face_areas(m).sum() == pytest.approx(6 * 9.0, rel=1e-15)


def test_tetrahedron():
    v, f = tetrahedron()
    n = sq.face_normals((v, f))
    for i, face in enumerate(f):
        (opposite,) = set(range(4)) - set(face)
        np.testing.assert_allclose(n[i], -v[opposite] / np.sqrt(3), atol=1e-15)
    # edge 2*sqrt(2): area sqrt(3)/4 * 8
    np.testing.assert_allclose(sq.face_areas((v, f)), 2 * np.sqrt(3), rtol=1e-15)


@pytest.mark.parametrize(
    ("build", "area"), [(octahedron, np.sqrt(3) / 2), (icosahedron, np.sqrt(3))]
)
def test_octahedron_and_icosahedron(build, area):
    v, f = build()
    n = sq.face_normals((v, f))
    centroid = v[f].mean(axis=1)
    np.testing.assert_allclose(
        n, centroid / np.linalg.norm(centroid, axis=1, keepdims=True), atol=1e-14
    )
    np.testing.assert_allclose(sq.face_areas((v, f)), area, rtol=1e-14)


def test_reversed_winding_negates_normals():
    v, f = perturbed_icosphere(1)
    # same first corner: the cross product's terms swap, an exact negation
    swapped = np.ascontiguousarray(f[:, [0, 2, 1]])
    np.testing.assert_array_equal(sq.face_normals((v, swapped)), -sq.face_normals((v, f)))
    np.testing.assert_array_equal(sq.face_areas((v, swapped)), sq.face_areas((v, f)))
    reversed_ = np.ascontiguousarray(f[:, ::-1])
    np.testing.assert_allclose(
        sq.face_normals((v, reversed_)), -sq.face_normals((v, f)), atol=1e-15
    )
    np.testing.assert_allclose(sq.face_areas((v, reversed_)), sq.face_areas((v, f)), rtol=1e-14)


# --------------------------------------------------------------------------------------
# hand-checked polygons


@pytest.mark.parametrize("h", [0.0, 0.3, 1.0, -2.0])
def test_non_planar_quad_newell_by_hand(h):
    # (0,0,0), (1,0,0), (1,1,h), (0,1,0): the fan terms relative to v0 are
    # (1,0,0) x (1,1,h) = (0, -h, 1) and (1,1,h) x (0,1,0) = (-h, 0, 1), so N = (-h, -h, 2).
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, h], [0, 1, 0]], dtype=np.float64)
    n = np.array([-h, -h, 2.0])
    m = sq.Mesh(v, [[0, 1, 2, 3]])
    np.testing.assert_allclose(sq.face_normals(m)[0], n / np.linalg.norm(n), rtol=1e-15, atol=1e-16)
    assert sq.face_areas(m)[0] == pytest.approx(np.sqrt(2 * h * h + 4) / 2, rel=1e-15)
    # the vector area does not depend on the corner the face starts at
    for shift in range(1, 4):
        face = np.roll([0, 1, 2, 3], shift)
        np.testing.assert_allclose(
            sq.face_normals((v, [face]))[0], n / np.linalg.norm(n), atol=1e-15
        )


L_HEXAGON_2D = np.array([[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]], dtype=np.float64)
PENTAGON_2D = np.array([[0, 0], [4, 0], [5, 2.5], [2, 4], [-1, 2]], dtype=np.float64)
DART_2D = np.array([[0, 0], [3, 1], [6, 0], [3, 4.5], [3, 1.5]], dtype=np.float64)  # non-convex
STAR_2D = np.array(
    [
        [np.cos(a) * r, np.sin(a) * r]
        for a, r in zip(np.linspace(0, 2 * np.pi, 10, endpoint=False), [2, 0.7] * 5)
    ]
)


def _embed(xy: np.ndarray, rotation: np.ndarray, offset: np.ndarray) -> np.ndarray:
    return np.c_[xy, np.zeros(len(xy))] @ rotation.T + offset


@pytest.mark.parametrize(
    ("name", "xy"),
    [("L-hexagon", L_HEXAGON_2D), ("pentagon", PENTAGON_2D), ("dart", DART_2D), ("star", STAR_2D)],
)
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_planar_polygon_area_is_the_shoelace_area(name, xy, seed):
    area = shoelace(xy)
    assert area > 0
    if name == "L-hexagon":
        assert area == 3.0
    r = random_rotation(seed)
    v = _embed(xy, r, np.array([10.0, -3.0, 7.0]) * seed)
    m = sq.Mesh(v, [list(range(len(xy)))])
    assert sq.face_areas(m)[0] == pytest.approx(area, rel=1e-13)
    np.testing.assert_allclose(sq.face_normals(m)[0], r[:, 2], atol=1e-13)
    # clockwise: the same area, the opposite normal
    m = sq.Mesh(v, [list(range(len(xy)))[::-1]])
    assert sq.face_areas(m)[0] == pytest.approx(area, rel=1e-13)
    np.testing.assert_allclose(sq.face_normals(m)[0], -r[:, 2], atol=1e-13)


def test_zero_area_faces_get_zero_rows():
    v = np.array([[0, 0, 0], [1, 1, 1], [2, 2, 2], [3, 0, 0], [0, 3, 0]], dtype=np.float64)
    faces = [[0, 1, 2], [0, 0, 3], [3, 3, 3], [0, 3, 4], [0, 1, 2, 1]]
    m = sq.Mesh(v, faces)
    np.testing.assert_array_equal(sq.face_normals(m)[[0, 1, 2, 4]], np.zeros((4, 3)))
    np.testing.assert_array_equal(sq.face_areas(m)[[0, 1, 2, 4]], np.zeros(4))
    np.testing.assert_array_equal(sq.face_normals(m)[3], [0, 0, 1])
    assert sq.face_areas(m)[3] == 4.5


def test_repeated_vertex_face_equals_its_triangle():
    v = np.array([[0, 0, 0], [2, 0, 0], [0, 1, 1]], dtype=np.float64)
    triangle = sq.Mesh(v, [[0, 1, 2]])
    for face in ([0, 0, 1, 2], [0, 1, 1, 2], [0, 1, 2, 2], [0, 1, 2, 0, 0]):
        m = sq.Mesh(v, [face])
        np.testing.assert_allclose(sq.face_normals(m), sq.face_normals(triangle), atol=1e-15)
        np.testing.assert_allclose(sq.face_areas(m), sq.face_areas(triangle), rtol=1e-15)


def test_precision_far_from_the_origin():
    # unit right triangles at 1e9: every coordinate is exact, and Newell relative to v0
    # gives the exact area; the textbook formula (absolute coordinates, products ~1e18)
    # would lose every digit
    base = np.array([1e9, -2e9, 3e9])
    v = base + np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.0]])
    m = sq.Mesh(v, [[0, 1, 2], [1, 3, 2]])
    np.testing.assert_array_equal(sq.face_areas(m), [0.5, 0.5])
    np.testing.assert_array_equal(sq.face_normals(m), [[0, 0, 1], [0, 0, 1]])
    quad = sq.Mesh(v, [[0, 1, 3, 2]])
    assert sq.face_areas(quad)[0] == 1.0


# --------------------------------------------------------------------------------------
# properties


@st.composite
def polygons(draw):
    k = draw(st.integers(3, 9))
    seed = draw(st.integers(0, 2**32 - 1))
    return np.random.default_rng(seed).normal(size=(k, 3)) * draw(st.sampled_from([1e-3, 1.0, 1e3]))


@given(polygons())
def test_newell_matches_the_textbook_formula(points):
    n = newell_reference(points)
    m = sq.Mesh(points, [list(range(len(points)))])
    scale = np.abs(points).max() ** 2
    np.testing.assert_allclose(
        sq.face_areas(m)[0], np.linalg.norm(n) / 2, rtol=1e-10, atol=1e-12 * scale
    )
    if np.linalg.norm(n) > 1e-6 * scale:
        np.testing.assert_allclose(sq.face_normals(m)[0], n / np.linalg.norm(n), atol=1e-9)


@given(st.integers(0, 2**32 - 1), st.sampled_from(["icosphere", "cube_quads", "spiky"]))
def test_rigid_motion_rotates_normals_and_keeps_areas(seed, shape):
    if shape == "icosphere":
        v, f = perturbed_icosphere(1, seed=seed % 100)
        faces = f
    elif shape == "cube_quads":
        v, faces = cube_quads(1.7)
    else:  # non-planar polygons: the Newell vector still rotates with the mesh
        rng = np.random.default_rng(seed)
        v = rng.normal(size=(12, 3))
        faces = [list(range(0, 5)), list(range(4, 12)), [0, 5, 9, 2]]
    rng = np.random.default_rng(seed)
    r = random_rotation(seed)
    t = rng.normal(size=3) * 10
    moved = v @ r.T + t
    np.testing.assert_allclose(
        sq.face_normals((moved, faces)), sq.face_normals((v, faces)) @ r.T, atol=1e-12
    )
    np.testing.assert_allclose(sq.face_areas((moved, faces)), sq.face_areas((v, faces)), rtol=1e-12)
    # uniform scaling: areas scale by s^2, normals do not change
    s = 1 + rng.uniform(0, 3)
    np.testing.assert_allclose(
        sq.face_areas((v * s, faces)), sq.face_areas((v, faces)) * s * s, rtol=1e-12
    )
    np.testing.assert_allclose(
        sq.face_normals((v * s, faces)), sq.face_normals((v, faces)), atol=1e-13
    )


@given(st.integers(0, 2**32 - 1))
def test_permutations_permute_results(seed):
    rng = np.random.default_rng(seed)
    v, f = perturbed_icosphere(1, seed=seed % 50)
    vp = rng.permutation(len(v))  # new vertex i is old vertex vp[i]
    inverse = np.argsort(vp)
    fp = rng.permutation(len(f))
    relabelled = inverse[f[fp]]
    rolled = np.array([np.roll(face, s) for face, s in zip(relabelled, rng.integers(0, 3, len(f)))])
    expected_n, expected_a = sq.face_normals((v, f))[fp], sq.face_areas((v, f))[fp]
    np.testing.assert_allclose(sq.face_normals((v[vp], rolled)), expected_n, atol=1e-14)
    np.testing.assert_allclose(sq.face_areas((v[vp], rolled)), expected_a, rtol=1e-13)


# --------------------------------------------------------------------------------------
# other libraries and the textbook formula on real meshes


@pytest.mark.parametrize("name", TRIANGLE_FILES)
def test_triangle_meshes_match_trimesh_and_libigl(name):
    trimesh = pytest.importorskip("trimesh")
    igl = pytest.importorskip("igl")
    d = load_data_mesh(name)
    v, f = d.vertices, d.triangles
    m = d.mesh()
    normals, areas = sq.face_normals(m), sq.face_areas(m)
    tm = trimesh.Trimesh(v, f, process=False)
    np.testing.assert_allclose(areas, tm.area_faces, rtol=1e-10, atol=1e-14 * areas.max())
    np.testing.assert_allclose(
        2 * areas, igl.doublearea(v, f), rtol=1e-10, atol=1e-14 * areas.max()
    )
    ok = areas > 1e-12 * areas.max()  # libraries differ on (near) zero-area faces
    np.testing.assert_allclose(normals[ok], tm.face_normals[ok], atol=1e-9)
    np.testing.assert_allclose(normals[ok], igl.per_face_normals(v, f, np.zeros(3))[ok], atol=1e-9)
    np.testing.assert_array_equal(np.linalg.norm(normals[~ok], axis=1) <= 1 + 1e-12, True)


@pytest.mark.parametrize("name", TRIANGLE_FILES[:2] + POLYGON_FILES)
def test_polygon_meshes_match_the_textbook_formula(name):
    d = load_data_mesh(name)
    n = _newell_csr(d.vertices, d.offsets, d.indices)
    m = d.mesh()
    areas = sq.face_areas(m)
    lengths = np.linalg.norm(n, axis=1)
    np.testing.assert_allclose(areas, lengths / 2, rtol=1e-9, atol=1e-12 * areas.max())
    ok = lengths > 1e-9 * lengths.max()
    np.testing.assert_allclose(sq.face_normals(m)[ok], n[ok] / lengths[ok, None], atol=1e-7)
