"""convex_hull against scipy's qhull, closed forms and invariants."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
import shapequery as sq
from conftest import data_path, load_data_mesh, random_rotation
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from oracles import Peer, edge_face_counts, euler_characteristic

scipy_spatial = Peer("scipy.spatial")  # only the tests that compare with scipy need it

CUBE = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=np.float64)


def ball(rng, n):
    p = rng.normal(size=(n, 3))
    return p / np.linalg.norm(p, axis=1, keepdims=True) * rng.random((n, 1)) ** (1 / 3)


def sphere(rng, n):
    p = rng.normal(size=(n, 3))
    return p / np.linalg.norm(p, axis=1, keepdims=True)


def assert_closed_outward(hull: sq.ConvexHull) -> None:
    v, t = hull.vertices, hull.triangles
    offsets = np.arange(0, 3 * len(t) + 1, 3)
    _, counts = edge_face_counts(offsets, t.reshape(-1))
    assert (counts == 2).all()
    assert euler_characteristic(offsets, t.reshape(-1)) == 2
    normals = np.cross(v[t[:, 1]] - v[t[:, 0]], v[t[:, 2]] - v[t[:, 0]])
    # every vertex is on the inner side of every face plane (convex, outward)
    sample = v[:: max(1, len(v) // 200)]  # every vertex on small hulls
    d = normals @ sample.T - np.einsum("fk,fk->f", normals, v[t[:, 0]])[:, None]
    assert (d <= 1e-9 * np.abs(normals).max()).all()
    assert len(np.unique(t)) == len(v)


@pytest.mark.parametrize("n", [4, 5, 20, 1000, 5000, 30000])
@pytest.mark.parametrize("cloud", ["normal", "ball", "sphere"])
def test_matches_qhull(fresh_rng, n, cloud):
    points = {"normal": fresh_rng.normal(size=(n, 3)), "ball": ball(fresh_rng, n),
              "sphere": sphere(fresh_rng, n)}[cloud]
    hull = sq.convex_hull(points)
    ref = scipy_spatial.ConvexHull(points)
    assert hull.vertex_indices.tolist() == sorted(ref.vertices.tolist())
    assert np.array_equal(hull.vertices, points[hull.vertex_indices])
    assert hull.volume == pytest.approx(ref.volume, rel=1e-12)
    assert hull.area == pytest.approx(ref.area, rel=1e-12)
    assert_closed_outward(hull)


@pytest.mark.parametrize("n", [30, 3000, 20000])
def test_delaunay_method_agrees(fresh_rng, n):
    points = ball(fresh_rng, n)
    a = sq.convex_hull(points)
    b = sq.convex_hull(points, method="delaunay")
    assert np.array_equal(a.vertex_indices, b.vertex_indices)
    assert b.volume == pytest.approx(a.volume, rel=1e-12)
    assert_closed_outward(b)


def test_delaunay_keeps_points_inside_faces():
    points = np.vstack([CUBE, [[0.5, 0.5, 0.0], [0.5, 0.5, 0.5]]])
    assert sq.convex_hull(points).vertex_indices.tolist() == list(range(8))
    d = sq.convex_hull(points, method="delaunay")
    assert d.vertex_indices.tolist() == list(range(9))
    assert d.volume == pytest.approx(1.0, rel=1e-14)


def test_cube_interior_face_and_edge_points_are_not_vertices(fresh_rng):
    extra = np.vstack([fresh_rng.random((500, 3)),  # interior
                       np.c_[fresh_rng.random((50, 2)), np.zeros(50)],  # on the face z = 0
                       np.c_[fresh_rng.random(20), np.ones((20, 2))]])  # on the edge y = z = 1
    points = np.vstack([extra, CUBE])
    hull = sq.convex_hull(points)
    assert hull.vertex_indices.tolist() == list(range(len(extra), len(points)))
    assert hull.volume == pytest.approx(1.0, rel=1e-14)
    assert hull.area == pytest.approx(6.0, rel=1e-14)
    merged = sq.convex_hull(points, merge_coplanar=True)
    assert merged.mesh.face_sizes.tolist() == [4] * 6
    normals = sq.face_normals(merged.mesh)
    assert sorted(map(tuple, normals.round(12) + 0.0)) == sorted(
        map(tuple, np.vstack([np.eye(3), -np.eye(3)]))
    )


def test_merged_faces_are_convex_planar_polygons(fresh_rng):
    # a cuboctahedron: 8 triangles and 6 squares
    v = np.array([p for i in range(3) for p in
                  [np.roll([a, b, 0], i) for a in (-1, 1) for b in (-1, 1)]], dtype=np.float64)
    # exact coplanarity: a rotation would round the squares off their planes
    hull = sq.convex_hull(v * 0.5 + [0.5, 0.25, 2.0], merge_coplanar=True)
    assert sorted(hull.mesh.face_sizes.tolist()) == [3] * 8 + [4] * 6
    verts = hull.vertices
    for face in hull.mesh.faces:
        p = verts[face]
        n = np.cross(p[1] - p[0], p[2] - p[0])
        assert np.abs((p - p[0]) @ n).max() < 1e-12
        turns = np.cross(np.roll(p, -1, 0) - p, np.roll(p, -2, 0) - np.roll(p, -1, 0))
        assert (turns @ n > 0).all()  # strictly convex, counter-clockwise seen from outside
        assert n @ (p.mean(0) - verts.mean(0)) > 0  # outward
    # cuboctahedron with edge sqrt(2) / 2: volume 5/3 * sqrt(2) * a^3 = 5/6
    assert hull.volume == pytest.approx(5 / 6, rel=1e-12)
    rotated = sq.convex_hull(v @ random_rotation(3).T, merge_coplanar=True)
    assert rotated.mesh.n_faces >= 14  # rounded off their planes: never merged wrongly


def test_invariant_under_permutation_and_rigid_motion(fresh_rng):
    points = fresh_rng.normal(size=(2000, 3))
    hull = sq.convex_hull(points)
    perm = fresh_rng.permutation(len(points))
    permuted = sq.convex_hull(points[perm])
    assert sorted(perm[permuted.vertex_indices].tolist()) == hull.vertex_indices.tolist()
    rot = random_rotation(7)
    moved = sq.convex_hull(points @ rot.T + [3.0, -2.0, 1.0])
    assert moved.vertex_indices.tolist() == hull.vertex_indices.tolist()
    assert moved.volume == pytest.approx(hull.volume, rel=1e-12)


def test_duplicates_are_one_vertex():
    points = np.vstack([CUBE, CUBE, CUBE[:3]])
    hull = sq.convex_hull(points)
    assert len(hull.vertex_indices) == 8
    assert sorted(map(tuple, hull.vertices)) == sorted(map(tuple, CUBE))


def test_mesh_and_trimesh_inputs():
    trimesh = pytest.importorskip("trimesh")
    tm = trimesh.creation.icosphere(subdivisions=2)
    noisy = tm.vertices * (1 + 0.1 * np.sin(7 * tm.vertices[:, :1]))
    shape = trimesh.Trimesh(noisy, tm.faces, process=False)
    hull = sq.convex_hull(shape)
    assert hull.volume == pytest.approx(shape.convex_hull.volume, rel=1e-9)
    assert sq.convex_hull(sq.Mesh(noisy, tm.faces)).vertex_indices.tolist() == hull.vertex_indices.tolist()


@pytest.mark.parametrize(
    "points, message",
    [
        (CUBE[:3], "at least 4 points, got 3"),
        (np.zeros((6, 3)), "coincide"),
        (np.outer(np.arange(7.0), [1, 2, 3]), "collinear"),
        (np.c_[np.random.default_rng(1).random((9, 2)), np.full(9, 2.0)], "coplanar"),
    ],
)
def test_degenerate_input_raises(points, message):
    for method in ("quickhull", "delaunay"):
        with pytest.raises(sq.DegenerateInputError, match=message):
            sq.convex_hull(points, method=method)


def test_bad_input_raises():
    with pytest.raises(sq.InvalidInputError, match=r"points\[1\] is not finite"):
        sq.convex_hull([[0, 0, 0], [np.nan, 0, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(sq.InvalidInputError, match=r"shape \(n, 3\)"):
        sq.convex_hull(np.zeros((5, 2)))
    with pytest.raises(sq.InvalidInputError, match="method must be one of"):
        sq.convex_hull(CUBE, method="gift_wrap")  # type: ignore[arg-type]


@given(arrays(np.float64, st.tuples(st.integers(4, 40), st.just(3)),
              elements=st.integers(-3, 3).map(float)))
def test_every_point_in_hull_and_vertices_are_input_points(points):
    try:
        hull = sq.convex_hull(points)
    except sq.DegenerateInputError:
        assert np.linalg.matrix_rank(points - points[0]) < 3
        return
    assert np.array_equal(hull.vertices, points[hull.vertex_indices])
    assert sq.in_convex_hull(hull, points, exact=True).all()
    ref = scipy_spatial.ConvexHull(points)
    assert hull.volume == pytest.approx(ref.volume, rel=1e-12)
    assert_closed_outward(hull)


REAL = ["libigl/armadillo.obj", "libigl/fandisk.off", "trimesh/box.STL",
        "trimesh/1002_tray_bottom.STL", "trimesh/points_agisoft.xyz"]


@pytest.mark.parametrize("name", REAL)
def test_real_meshes(name, fresh_rng):
    # real scans and CAD parts: float32 grids, many exactly coplanar and collinear
    # points (CGAL 5.5's indexed convex_hull_3 overload fails on such input)
    if name.endswith(".xyz"):  # photogrammetry points in UTM coordinates (~6e5, 5.6e6)
        points = np.ascontiguousarray(np.loadtxt(data_path(name))[:, :3])
    else:
        points = load_data_mesh(name).vertices
    hull = sq.convex_hull(points)
    ref = scipy_spatial.ConvexHull(points)
    assert hull.volume == pytest.approx(ref.volume, rel=1e-10)
    # qhull (inexact) keeps all of our vertices but may merge away nearly coplanar
    # ones, which are exact vertices: those lie on qhull's hull within its tolerance
    ours = {tuple(p) for p in hull.vertices}
    assert {tuple(p) for p in points[ref.vertices]} <= ours
    off = np.max(hull.vertices @ ref.equations[:, :3].T + ref.equations[:, 3], axis=1)
    assert off.max() <= 1e-9 * np.ptp(points, axis=0).max()
    assert_closed_outward(hull)
    merged = sq.convex_hull(points, merge_coplanar=True)
    assert merged.volume == pytest.approx(hull.volume, rel=1e-14)
    assert sq.topology(merged.mesh).is_closed
    lo, hi = points.min(0), points.max(0)
    queries = fresh_rng.uniform(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo), size=(4000, 3))
    exact = sq.in_convex_hull(hull, queries, exact=True)
    v, t = hull.vertices, hull.triangles
    n = np.cross(v[t[:, 1]] - v[t[:, 0]], v[t[:, 2]] - v[t[:, 0]])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    dist = np.max(queries @ n.T - np.einsum("fk,fk->f", n, v[t[:, 0]]), axis=1)
    clear = np.abs(dist) > 1e-9 * np.linalg.norm(hi - lo)
    assert np.array_equal(exact[clear], dist[clear] <= 0)
    assert np.array_equal(sq.in_convex_hull(hull, queries, tolerance=0.0)[clear], dist[clear] <= 0)
    assert sq.in_convex_hull(hull, points, exact=True).all()


def test_filter_keeps_every_vertex_on_large_balls(fresh_rng):
    # 10^5 points in a ball: both Akl-Toussaint stages run (26 then 160 directions)
    points = ball(fresh_rng, 100000)
    hull = sq.convex_hull(points)
    ref = scipy_spatial.ConvexHull(points)
    assert hull.vertex_indices.tolist() == sorted(ref.vertices.tolist())


def test_filter_on_a_grid_with_exact_degeneracies():
    # 21^3 grid points: the extreme points span the cube itself, every face point lies
    # exactly on the filter polytope's boundary, and only the 8 corners are vertices
    g = np.arange(21.0)
    grid = np.array(np.meshgrid(g, g, g, indexing="ij")).reshape(3, -1).T.copy()
    hull = sq.convex_hull(grid)
    corners = [i for i, p in enumerate(grid) if set(p) <= {0.0, 20.0}]
    assert hull.vertex_indices.tolist() == corners
    assert hull.volume == 8000.0
    assert sq.convex_hull(grid, merge_coplanar=True).mesh.face_sizes.tolist() == [4] * 6


def _exact_integers(points: np.ndarray) -> list[list[int]]:
    """The points times one power of two, as Python integers: exact, so that their
    determinants are exact."""
    scale = max(Fraction(float(x)).denominator for x in points.ravel())
    return [[int(Fraction(float(x)) * scale) for x in row] for row in points]


def _orientation(a: list[int], b: list[int], c: list[int], d: list[int]) -> int:
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    w = [d[i] - a[i] for i in range(3)]
    det = (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
           + u[2] * (v[0] * w[1] - v[1] * w[0]))
    return (det > 0) - (det < 0)


def _rotated_box_grid(n):
    """An n x n grid on each face of a 4 x 2 x 1 box after a random rigid motion: its
    face points are coplanar only up to the rotation's rounding."""
    u = np.linspace(-1, 1, n)
    a, b = (g.ravel() for g in np.meshgrid(u, u))
    faces = [np.column_stack(np.roll([a, b, np.full_like(a, side)], shift, axis=0))
             for shift in range(3) for side in (-1.0, 1.0)]
    box = np.unique(np.vstack(faces), axis=0) * [2.0, 1.0, 0.5]
    return np.ascontiguousarray(box @ random_rotation(3).T + [0.3, -2, 5])


def test_nearly_coplanar_faces_give_the_exact_hull():
    """A grid on the faces of a rotated box, as a subdivided CAD part after a rigid
    motion: its face points are coplanar only up to the rotation's rounding, where
    quickhull's choice of the farthest point is all ties. Oracle in exact integer
    arithmetic: every input point is on the inner side of every hull triangle, and every
    hull vertex is extreme (its triangles lie in at least three distinct planes)."""
    points = _rotated_box_grid(9)
    hull = sq.convex_hull(points)
    assert_closed_outward(hull)
    assert hull.volume == pytest.approx(8.0, rel=1e-12)
    exact = _exact_integers(points)
    corner = [exact[i] for i in hull.vertex_indices]
    for t in hull.triangles:
        a_, b_, c_ = (corner[i] for i in t)
        assert all(_orientation(a_, b_, c_, p) <= 0 for p in exact)
    incident: list[list[int]] = [[] for _ in corner]
    for f, t in enumerate(hull.triangles):
        for i in t:
            incident[i].append(f)
    for v, around in enumerate(incident):
        planes: list[int] = []
        for f in around:
            tri = [corner[i] for i in hull.triangles[f]]
            if not any(all(_orientation(*[corner[i] for i in hull.triangles[g]], p) == 0 for p in tri)
                       for g in planes):
                planes.append(f)
        assert len(planes) >= 3, f"hull vertex {v} is not extreme"
    assert len(hull.vertex_indices) > 8  # rounding makes more than the corners extreme


@pytest.mark.parametrize("exponent", [-300, -150, 150, 300])
def test_hull_is_invariant_under_power_of_two_scaling(exponent):
    """Scaling by 2^k is exact, so every orientation keeps its sign and the hull its
    vertices. Beyond 2^+-200 the hull's predicates are CGAL's (Shewchuk's orient3d
    could underflow or overflow there), within it Shewchuk's: both must give the hull
    of the unscaled, nearly coplanar points (a rotated, subdivided flat-faced part)."""
    points = _rotated_box_grid(7)
    hull = sq.convex_hull(points)
    scaled = sq.convex_hull(np.ldexp(points, exponent))
    assert scaled.vertex_indices.tolist() == hull.vertex_indices.tolist()
    assert len(hull.vertex_indices) > 8  # the rounding made face points extreme
    assert scaled.volume == pytest.approx(np.ldexp(hull.volume, 3 * exponent), rel=1e-12)
