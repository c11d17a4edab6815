"""angle_deficits: closed forms, Descartes / discrete Gauss-Bonnet on every data mesh (open
and non-manifold ones included), trimesh, libigl, a numpy reference of the documented rule,
hand-checked polygons, and invariances."""

from __future__ import annotations

import re

import numpy as np
import pytest
import shapequery as sq
from conftest import (
    cube_quads,
    data_files,
    load_data_mesh,
    perturbed_icosphere,
    random_rotation,
    shuffled_vertices,
    subdivide,
)
from hypothesis import given
from hypothesis import strategies as st
from oracles import edge_face_counts, euler_characteristic, reference_corner_angles, reference_deficits

RULES = ["gauss_bonnet", "ignore"]
TRIANGLE_FILES = [
    "libigl/bunny.off",
    "libigl/fandisk.off",
    "libigl/3holes.off",
    "libigl/fertility.off",
    "common3d/cow.obj",
    "trimesh/torus.STL",
    "common3d/stanford-bunny.obj",
    "trimesh/capsule.obj",
    "libigl/truck.obj",
    "trimesh/cycloidal.ply",
    "cgal/fused_vertices.off",
]


def _face_planarity(d) -> float:
    """Largest distance of a face vertex from its face's mean plane, relative to the face size."""
    worst = 0.0
    if d.is_triangles:
        return worst
    for face in d.faces_list():
        if len(face) == 3:
            continue
        p = d.vertices[face]
        c = p - p.mean(axis=0)
        size = np.abs(c).max()
        if size == 0:
            continue
        worst = max(worst, np.linalg.svd(c, compute_uv=False)[-1] / size)
    return worst


# --------------------------------------------------------------------------------------
# closed forms


@pytest.mark.parametrize("rule", RULES)
def test_platonic_solids(platonic, rule):
    name, v, f, deficit = platonic
    np.testing.assert_allclose(sq.angle_deficits((v, f), boundary=rule), deficit, rtol=1e-14)
    # Descartes: the total is 4 pi
    assert sq.angle_deficits((v, f), boundary=rule).sum() == pytest.approx(4 * np.pi, rel=1e-14)


@pytest.mark.parametrize("rule", RULES)
def test_torus_primitive_sums_to_zero(rule):
    m = sq.primitives.torus()
    d = sq.angle_deficits(m, boundary=rule)
    assert abs(d.sum()) < 1e-10
    # outer equator positive, inner equator negative curvature
    assert d.max() > 0 > d.min()
    np.testing.assert_allclose(
        d, reference_deficits(m.vertices, m.offsets, m.indices, rule), atol=1e-13
    )


@pytest.mark.parametrize("subdivisions", [0, 1, 3])
def test_icosphere_primitive(subdivisions):
    m = sq.primitives.icosphere(subdivisions)
    d = sq.angle_deficits(m)
    assert d.sum() == pytest.approx(4 * np.pi, rel=1e-13)
    assert (d > 0).all()
    if subdivisions == 0:
        np.testing.assert_allclose(d, np.pi / 3, rtol=1e-14)


# --------------------------------------------------------------------------------------
# the theorem on every data mesh


@pytest.mark.parametrize("name", data_files())
def test_descartes_gauss_bonnet_on_data_meshes(name):
    """sum of deficits (default rule) = 2 pi chi, for planar faces, closed or not,
    manifold or not. For non-planar polygons the corner angles need not sum to (k-2) pi
    and the docs promise the theorem only approximately: there the exact statement is
    sum = 2 pi chi - sum over faces of (angle sum - (k - 2) pi), checked with the angles
    of the numpy reference."""
    d = load_data_mesh(name)
    chi = euler_characteristic(d.offsets, d.indices)
    total = sq.angle_deficits(d.mesh()).sum()
    tol = 1e-9 + 1e-12 * len(d.indices)
    sizes = np.diff(d.offsets)
    excess = (
        reference_corner_angles(d.vertices, d.offsets, d.indices).sum()
        - ((sizes - 2) * np.pi).sum()
    )
    assert total == pytest.approx(2 * np.pi * chi - excess, abs=tol)
    planarity = _face_planarity(d)
    if planarity < 1e-12:  # every triangle mesh, and planar polygon meshes (wallhole, rabbit)
        assert abs(excess) < tol
        assert total == pytest.approx(2 * np.pi * chi, abs=tol)
    elif planarity < 1e-3:  # nearly planar polygons (halftunnel, double-torus): a loose bound
        assert total == pytest.approx(2 * np.pi * chi, abs=1e-4)
    else:  # spot, quadknot, target, beast: non-planar quads, the theorem does not apply
        assert abs(excess) > 1e-3


@pytest.mark.parametrize("name", data_files())
@pytest.mark.parametrize("rule", RULES)
def test_matches_the_numpy_reference_on_data_meshes(name, rule):
    # The reference states the rule as the header does: every edge at v with c faces adds
    # (c - 2) * pi / 2 to v ("gauss_bonnet"); nothing is added under "ignore".
    d = load_data_mesh(name)
    expected = reference_deficits(d.vertices, d.offsets, d.indices, rule)
    np.testing.assert_allclose(sq.angle_deficits(d.mesh(), boundary=rule), expected, atol=1e-11)


@pytest.mark.parametrize("rule", RULES)
def test_large_open_mesh_matches_the_reference_in_any_vertex_order(rule):
    """Two shells of 163,842 vertices (the per-vertex arrays past the size from which the
    passes use huge-page scratch), one with a hole so that the rules differ: the numpy
    reference, and the same deficits in shuffled vertex order."""
    v, f = subdivide(*perturbed_icosphere(6), 1)
    v, f = np.concatenate([v, 0.5 * v]), np.concatenate([f, f[:, ::-1] + len(v)])
    f = f[v[f].mean(axis=1)[:, 2] < 0.9]  # cut a cap off the outer shell: a boundary loop
    offsets, indices = np.arange(0, 3 * len(f) + 1, 3), f.ravel()
    got = sq.angle_deficits((v, f), boundary=rule)
    np.testing.assert_allclose(got, reference_deficits(v, offsets, indices, rule), atol=1e-11)
    vs, fs, perm = shuffled_vertices(v, f, seed=6)
    np.testing.assert_allclose(sq.angle_deficits((vs, fs), boundary=rule), got[perm],
                               rtol=0, atol=1e-14)


def test_closed_manifold_meshes_do_not_depend_on_the_rule():
    for name in ("libigl/bunny.off", "trimesh/torus.STL", "common3d/spot_quadrangulated.obj"):
        m = load_data_mesh(name).mesh()
        np.testing.assert_allclose(
            sq.angle_deficits(m, boundary="gauss_bonnet"),
            sq.angle_deficits(m, boundary="ignore"),
            atol=1e-12,
        )


def test_simple_boundary_vertices_lose_pi():
    d = load_data_mesh("common3d/stanford-bunny.obj")
    m = d.mesh()
    edges, counts = edge_face_counts(d.offsets, d.indices)
    boundary = np.zeros(len(d.vertices), dtype=bool)
    boundary[edges[counts == 1].ravel()] = True
    assert boundary.sum() > 100
    diff = sq.angle_deficits(m, boundary="gauss_bonnet") - sq.angle_deficits(m, boundary="ignore")
    np.testing.assert_allclose(diff[boundary], -np.pi, atol=1e-12)
    np.testing.assert_allclose(diff[~boundary], 0.0, atol=1e-12)


# --------------------------------------------------------------------------------------
# other libraries (their rule is "ignore")


@pytest.mark.parametrize("name", TRIANGLE_FILES)
def test_ignore_rule_matches_trimesh_and_libigl(name):
    trimesh = pytest.importorskip("trimesh")
    igl = pytest.importorskip("igl")
    d = load_data_mesh(name)
    v, f = d.vertices, d.triangles
    got = sq.angle_deficits(d.mesh(), boundary="ignore")
    # Both libraries give 2 pi to a vertex in no face (shapequery: 0, checked below) and
    # differ on corners with a zero-length edge (libigl NaN, trimesh 0; shapequery shares
    # out what the other corners leave): compare at the other vertices.
    used = np.zeros(len(v), dtype=bool)
    used[f.ravel()] = True
    edges = np.linalg.norm(v[f] - v[np.roll(f, 1, axis=1)], axis=2)
    ok = used.copy()
    ok[f[edges.min(axis=1) == 0].ravel()] = False
    assert ok.sum() > 0.5 * used.sum()
    tm = trimesh.Trimesh(v, f, process=False)
    np.testing.assert_allclose(got[ok], tm.vertex_defects[ok], atol=1e-10)
    np.testing.assert_allclose(got[ok], igl.gaussian_curvature(v, f)[ok], atol=1e-10)
    np.testing.assert_array_equal(got[~used], 0.0)


# --------------------------------------------------------------------------------------
# hand-checked cases


L_HEXAGON = np.array(
    [[0, 0, 0], [2, 0, 0], [2, 1, 0], [1, 1, 0], [1, 2, 0], [0, 2, 0], [2, 2, 0]], dtype=np.float64
)


def test_l_hexagon_has_a_reflex_angle_of_three_halves_pi():
    m = sq.Mesh(L_HEXAGON[:6], [[0, 1, 2, 3, 4, 5]])
    # interior angles pi/2 everywhere except the reflex corner 3: 3 pi / 2
    ignore = 2 * np.pi - np.array([1, 1, 1, 3, 1, 1]) * np.pi / 2
    np.testing.assert_allclose(sq.angle_deficits(m, boundary="ignore"), ignore, rtol=1e-15)
    # every vertex is on the boundary: pi minus the angle, the turning angle of the outline
    gauss_bonnet = np.pi - np.array([1, 1, 1, 3, 1, 1]) * np.pi / 2
    np.testing.assert_allclose(sq.angle_deficits(m), gauss_bonnet, rtol=1e-15)
    assert sq.angle_deficits(m).sum() == pytest.approx(2 * np.pi)  # chi = 6 - 6 + 1


def test_flat_mesh_with_the_l_hexagon_around_an_interior_vertex():
    # the L's notch filled by a unit square: vertex 3 = (1, 1) becomes interior, with
    # angles 3 pi / 2 (L) + pi / 2 (square) = 2 pi, so its deficit is 0 under either rule
    m = sq.Mesh(L_HEXAGON, [[0, 1, 2, 3, 4, 5], [3, 2, 6, 4]])
    for rule in RULES:
        assert sq.angle_deficits(m, boundary=rule)[3] == pytest.approx(0, abs=1e-15)
    # boundary: four corners of the 2 x 2 square turn by pi / 2, the others go straight
    np.testing.assert_allclose(
        sq.angle_deficits(m), [np.pi / 2, np.pi / 2, 0, 0, 0, np.pi / 2, np.pi / 2], atol=1e-15
    )


@pytest.mark.parametrize("seed", range(3))
def test_flat_delaunay_disc(seed):
    spatial = pytest.importorskip("scipy.spatial")
    rng = np.random.default_rng(seed)
    xy = rng.uniform(-1, 1, (200, 2))
    tri = spatial.Delaunay(xy)
    r = random_rotation(seed)
    v = np.c_[xy, np.zeros(len(xy))] @ r.T
    f = tri.simplices.astype(np.int64)
    hull = np.unique(tri.convex_hull)
    interior = np.setdiff1d(np.arange(len(xy)), hull)
    for rule in RULES:
        d = sq.angle_deficits((v, f), boundary=rule)
        np.testing.assert_allclose(d[interior], 0, atol=1e-12)
    d = sq.angle_deficits((v, f))
    # boundary vertices: the turning angle of the convex hull, positive, summing to 2 pi
    assert d.sum() == pytest.approx(2 * np.pi, abs=1e-11)
    assert (d[hull] > -1e-12).all()


def test_three_pages_on_one_edge():
    # three right triangles (a, b, p_i) sharing the edge ab (c = 3 faces): angles pi/2 at
    # a, pi/4 at b and p_i. The edge ab adds (3 - 2) pi / 2 to a and b, each boundary edge
    # end takes pi / 2.
    v = np.array(
        [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -0.5, np.sqrt(3) / 2], [0, -0.5, -np.sqrt(3) / 2]]
    )
    f = np.array([[0, 1, 2], [0, 1, 3], [0, 1, 4]])
    d = sq.angle_deficits((v, f))
    a = 2 * np.pi - 3 * np.pi / 2 + np.pi / 2 - 3 * np.pi / 2
    b = 2 * np.pi - 3 * np.pi / 4 + np.pi / 2 - 3 * np.pi / 2
    p = 2 * np.pi - np.pi / 4 - np.pi
    np.testing.assert_allclose(d, [a, b, p, p, p], atol=1e-14)
    assert d.sum() == pytest.approx(2 * np.pi)  # chi = 5 - 7 + 3
    angle_sums = np.array([3 * np.pi / 2, 3 * np.pi / 4, np.pi / 4, np.pi / 4, np.pi / 4])
    np.testing.assert_allclose(
        sq.angle_deficits((v, f), boundary="ignore"), 2 * np.pi - angle_sums, atol=1e-14
    )


def test_zero_length_edge_corners_share_the_rest():
    # the documented limit: a face (p, p, q) gets pi/2, pi/2, 0
    v = np.array([[0, 0, 0], [1, 2, 3]], dtype=np.float64)
    d = sq.angle_deficits((v, [[0, 0, 1]]), boundary="ignore")
    np.testing.assert_allclose(d, [2 * np.pi - np.pi, 2 * np.pi], atol=1e-15)
    # a quad with a repeated vertex: the two corners at the repeated vertex share
    # 2 pi minus the triangle's other two angles (pi/4 each here)
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float64)
    d = sq.angle_deficits((v, [[0, 0, 1, 2]]), boundary="ignore")
    np.testing.assert_allclose(
        d, [2 * np.pi - 3 * np.pi / 2, 2 * np.pi - np.pi / 4, 2 * np.pi - np.pi / 4], atol=1e-15
    )


def test_degenerate_faces_keep_the_theorem():
    # zero-area faces, repeated vertices (an edge (a, a)), coincident positions, a
    # collinear triangle: chi counts the edge (a, a), and the sum still equals 2 pi chi
    v, f = perturbed_icosphere(1)
    a, b, c = f[0]
    k = len(v)
    v = np.vstack([v, v[a], (v[a] + v[b]) / 2])
    faces = [list(t) for t in f[1:]] + [[a, a, b, c], [a, k, b], [a, b, k + 1], [k, k, k]]
    m = sq.Mesh(v, faces)
    offsets, indices = m.offsets, m.indices
    chi = euler_characteristic(offsets, indices)
    assert chi == sq.topology((v, faces)).euler_characteristic
    assert sq.angle_deficits((v, faces)).sum() == pytest.approx(2 * np.pi * chi, abs=1e-11)
    np.testing.assert_allclose(
        sq.angle_deficits((v, faces)), reference_deficits(v, offsets, indices), atol=1e-12
    )


@pytest.mark.parametrize("rule", RULES)
def test_unreferenced_vertex_gets_zero(rule):
    v, f = perturbed_icosphere(1)
    v = np.vstack([v, [[3.0, 3.0, 3.0]]])
    d = sq.angle_deficits((v, f), boundary=rule)
    assert d[-1] == 0.0
    np.testing.assert_array_equal(d[:-1], sq.angle_deficits((v[:-1], f), boundary=rule))


# --------------------------------------------------------------------------------------
# invariances


@given(
    st.integers(0, 2**32 - 1), st.sampled_from(RULES), st.sampled_from(["sphere", "open", "quads"])
)
def test_rigid_motion_and_scaling_leave_deficits_unchanged(seed, rule, shape):
    if shape == "quads":
        m = sq.primitives.torus(major_segments=10, minor_segments=6)
        v, faces = (
            m.vertices + np.random.default_rng(seed).normal(scale=0.02, size=(60, 3)),
            m.faces,
        )
    else:
        v, faces = perturbed_icosphere(1, seed=seed % 100)
        if shape == "open":
            faces = faces[: len(faces) // 2]
    r = random_rotation(seed)
    t = np.random.default_rng(seed).normal(size=3) * 50
    d = sq.angle_deficits((v, faces), boundary=rule)
    np.testing.assert_allclose(
        sq.angle_deficits((v @ r.T + t, faces), boundary=rule), d, atol=1e-11
    )
    np.testing.assert_allclose(sq.angle_deficits((v * 0.01, faces), boundary=rule), d, atol=1e-12)


@given(st.integers(0, 2**32 - 1), st.sampled_from(RULES))
def test_permutations_permute_deficits(seed, rule):
    rng = np.random.default_rng(seed)
    v, f = perturbed_icosphere(1, seed=seed % 50)
    f = f[: len(f) * 2 // 3]  # open, so the rules differ
    vp = rng.permutation(len(v))
    inverse = np.argsort(vp)
    faces = inverse[f[rng.permutation(len(f))]]
    faces = np.array([np.roll(t, s) for t, s in zip(faces, rng.integers(0, 3, len(faces)))])
    expected = sq.angle_deficits((v, f), boundary=rule)[vp]
    np.testing.assert_allclose(
        sq.angle_deficits((v[vp], faces), boundary=rule), expected, atol=1e-13
    )


# --------------------------------------------------------------------------------------
# options


@pytest.mark.parametrize("bad", ["Gauss_Bonnet", "closed", "", None, 0])
def test_unknown_boundary_rule(bad):
    with pytest.raises(
        sq.InvalidInputError,
        match=r"boundary must be one of 'gauss_bonnet', 'ignore'; got "
        + re.escape(repr(bad))
        + "$",
    ):
        sq.angle_deficits(cube_quads(), boundary=bad)
