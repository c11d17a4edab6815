"""delaunay: scipy.spatial.Delaunay on points in general position, the empty-circumsphere
property by brute force (floating point with a margin, and exact rationals on tiny sets),
the lifting map (2-D Delaunay = lower hull of the points lifted to the paraboloid), counts
(2n - 2 - h triangles; V - E + F - T = 1), cospherical and grid input by invariants,
duplicates, point location, and invariance under permutations and rigid motions."""

from __future__ import annotations

import os
import platform
import shutil
import subprocess
import sys
from fractions import Fraction
from itertools import combinations

import numpy as np
import pytest
import shapequery as sq
from hypothesis import given
from hypothesis import strategies as st
from oracles import Peer, check_valid, simplex_set, volumes

scipy_spatial = Peer("scipy.spatial")  # only the tests that compare with scipy need it


def insphere_margin(points: np.ndarray, simplices: np.ndarray) -> np.ndarray:
    """For every simplex, min over the other points of (|x - c|^2 - r^2) / r^2."""
    d = points.shape[1]
    p = points[simplices]
    a = p[:, 0]
    m = 2 * (p[:, 1:] - a[:, None])
    rhs = np.sum(p[:, 1:] ** 2 - a[:, None] ** 2, axis=2)
    centre = np.linalg.solve(m, rhs[..., None])[..., 0]
    r2 = np.sum((a - centre) ** 2, axis=1)
    dist = np.sum((points[None] - centre[:, None]) ** 2, axis=2) - r2[:, None]
    mine = np.zeros_like(dist, dtype=bool)
    np.put_along_axis(mine, simplices, True, axis=1)
    dist[mine] = np.inf
    assert d in (2, 3)
    return dist.min(axis=1) / r2


def exact_insphere(simplex: list[list[Fraction]], x: list[Fraction]) -> int:
    """Sign of the in-sphere determinant (positive: x strictly inside), exact, for a
    positively oriented simplex: det of rows (p - x, |p - x|^2)."""
    rows = [[*[pi - xi for pi, xi in zip(p, x)]] for p in simplex]
    rows = [r + [sum(c * c for c in r)] for r in rows]
    return _sign(_det(rows)) * (1 if len(x) == 2 else -1)


def _det(m: list[list[Fraction]]) -> Fraction:
    if len(m) == 1:
        return m[0][0]
    return sum(
        (-1) ** j * m[0][j] * _det([row[:j] + row[j + 1 :] for row in m[1:]])
        for j in range(len(m))
    )


def _sign(x: Fraction) -> int:
    return (x > 0) - (x < 0)


def edges_of(simplices: np.ndarray) -> np.ndarray:
    k = simplices.shape[1]
    pairs = np.concatenate([simplices[:, [i, j]] for i, j in combinations(range(k), 2)])
    return np.unique(np.sort(pairs, axis=1), axis=0)


def faces_of(simplices: np.ndarray) -> np.ndarray:
    tris = np.concatenate([simplices[:, list(c)] for c in combinations(range(4), 3)])
    return np.unique(np.sort(tris, axis=1), axis=0)


@pytest.mark.parametrize("dim", [2, 3])
def test_matches_scipy_on_random_points(fresh_rng, dim):
    p = fresh_rng.random((400, dim))
    t = sq.delaunay(p)
    check_valid(t)
    ref = scipy_spatial.Delaunay(p)
    assert simplex_set(t.simplices) == simplex_set(ref.simplices)
    hull = scipy_spatial.ConvexHull(p)
    assert simplex_set(t.hull_facets) == simplex_set(hull.simplices)


@pytest.mark.parametrize("dim", [2, 3])
def test_empty_circumspheres_brute_force(fresh_rng, dim):
    p = fresh_rng.normal(size=(300, dim))
    t = sq.delaunay(p)
    margin = insphere_margin(p, t.simplices)
    assert margin.min() > -1e-9


@pytest.mark.parametrize("dim", [2, 3])
def test_empty_circumspheres_exact_on_tiny_sets(dim):
    rng = np.random.default_rng(7)
    for trial in range(4):
        # small integer coordinates: many cocircular / cospherical configurations
        p = rng.integers(0, 4, size=(9 if dim == 2 else 8, dim)).astype(np.float64)
        p = np.unique(p, axis=0)
        t = sq.delaunay(p)
        check_valid(t)
        exact = [[Fraction(x) for x in row] for row in p]
        for s in t.simplices:
            simplex = [exact[i] for i in s]
            for j in range(len(p)):
                if j not in s:
                    assert exact_insphere(simplex, exact[j]) <= 0, (trial, s, j)


def test_exact_insphere_sign_convention():
    tri = [[Fraction(0), Fraction(0)], [Fraction(1), Fraction(0)], [Fraction(0), Fraction(1)]]
    assert exact_insphere(tri, [Fraction(1, 4), Fraction(1, 4)]) == 1
    assert exact_insphere(tri, [Fraction(1), Fraction(1)]) == 0
    assert exact_insphere(tri, [Fraction(3), Fraction(3)]) == -1
    tet = [[Fraction(c) for c in v] for v in ([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1])]
    assert exact_insphere(tet, [Fraction(1, 4)] * 3) == 1
    assert exact_insphere(tet, [Fraction(1)] * 3) == 0
    assert exact_insphere(tet, [Fraction(3)] * 3) == -1


def test_lifting_map_2d(fresh_rng):
    """The lecture: 2-D Delaunay = the lower hull of the points lifted onto z = x^2 + y^2."""
    p = fresh_rng.random((300, 2))
    lifted = np.column_stack([p, np.sum(p**2, axis=1)])
    hull = scipy_spatial.ConvexHull(lifted)
    lower = hull.simplices[hull.equations[:, 2] < 0]
    assert simplex_set(sq.delaunay(p).simplices) == simplex_set(lower)


def test_triangle_count_2d(fresh_rng):
    p = fresh_rng.normal(size=(500, 2))
    t = sq.delaunay(p)
    h = len(scipy_spatial.ConvexHull(p).vertices)
    assert t.n_simplices == 2 * len(p) - 2 - h
    assert len(t.hull_facets) == h


@pytest.mark.parametrize(
    "name", ["uniform", "cube_corners", "grid", "sphere"]
)
def test_euler_relation_3d(fresh_rng, name):
    if name == "uniform":
        p = fresh_rng.random((500, 3))
    elif name == "cube_corners":
        p = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    elif name == "grid":
        g = np.arange(10.0)
        p = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
    else:  # points exactly on one sphere: degenerate everywhere
        p = fresh_rng.normal(size=(200, 3))
        p /= np.linalg.norm(p, axis=1)[:, None]
    t = sq.delaunay(p)
    check_valid(t)
    v = len(np.unique(t.simplices))
    e, f, tets = len(edges_of(t.simplices)), len(faces_of(t.simplices)), t.n_simplices
    assert v - e + f - tets == 1
    # the tetrahedra fill the hull exactly
    hull = scipy_spatial.ConvexHull(p)
    assert np.sum(volumes(p, t.simplices)) / 6 == pytest.approx(hull.volume, rel=1e-12)
    if name in ("cube_corners", "grid"):
        assert v == len(p)
        # every hull facet lies in a face of the cube
        h = p[t.hull_facets]
        assert np.all(np.any(np.ptp(h, axis=1) == 0, axis=1))
    if name == "grid":
        # a grid's Delaunay cells are exactly the 6 * 9^3 unit-cube tetrahedra (volume 1/6)
        assert tets == 6 * 9**3
        np.testing.assert_allclose(volumes(p, t.simplices), 1.0)


def test_cospherical_2d_square_grid():
    g = np.arange(6.0)
    p = np.stack(np.meshgrid(g, g, indexing="ij"), axis=-1).reshape(-1, 2)
    t = sq.delaunay(p)
    check_valid(t)
    assert t.n_simplices == 2 * 25
    np.testing.assert_allclose(volumes(p, t.simplices), 1.0)


def test_duplicates_are_merged_to_the_smallest_index(fresh_rng):
    p = fresh_rng.random((60, 3))
    q = np.concatenate([p, p[[5, 7, 5]], p[:1]])  # 60..63 repeat 5, 7, 5, 0
    q = q[[60, *range(60), 61, 62, 63]]  # a duplicate of 5 first
    t = sq.delaunay(q)
    check_valid(t)
    assert t.n_vertices == 60
    expected = np.arange(len(q))
    # q[0] is p[5] (= q[6]), q[61] is p[7] (= q[8]), q[62] is p[5], q[63] is p[0] (= q[1])
    expected[[0, 6, 62]] = 0
    expected[[8, 61]] = 8
    expected[[1, 63]] = 1
    np.testing.assert_array_equal(t.vertex_map, expected)
    used = np.unique(t.simplices)
    assert set(used) == set(np.unique(expected))
    # the same triangulation as of the distinct points (q[i] is p[i - 1], q[0] is p[5])
    to_p = np.arange(len(q)) - 1
    to_p[0] = 5
    assert simplex_set(to_p[t.simplices]) == simplex_set(sq.delaunay(p).simplices)


@pytest.mark.parametrize(
    ("points", "match"),
    [
        (np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [2, 3, 0.0]]), "coplanar"),
        (np.array([[0, 0], [1, 1], [2, 2], [5, 5.0]]), "collinear"),
        (np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])[:3], "spanning 2"),
        (np.zeros((5, 3)), "1 distinct"),
        (np.zeros((0, 2)), "got 0 points"),
    ],
)
def test_degenerate_input(points, match):
    with pytest.raises(sq.DegenerateInputError, match=match):
        sq.delaunay(points)


@pytest.mark.parametrize(
    ("points", "error", "match"),
    [
        (np.zeros((4, 4)), sq.InvalidInputError, r"shape \(n, 2\) or \(n, 3\)"),
        (np.array([[0, 0, 0], [1, 0, np.nan], [0, 1, 0], [0, 0, 1]]), sq.InvalidInputError,
         r"points\[1\] is not finite"),
        (np.array([["a", "b"]]), sq.InvalidInputError, "real array"),
    ],
)
def test_bad_input(points, error, match):
    with pytest.raises(error, match=match):
        sq.delaunay(points)


def test_bad_threads():
    p = np.random.default_rng(0).random((10, 3))
    for bad in (0, -1, 1.5, True):
        with pytest.raises(sq.InvalidInputError, match="threads"):
            sq.delaunay(p, threads=bad)


@pytest.mark.parametrize("dim", [2, 3])
def test_find_simplex_matches_scipy(fresh_rng, dim):
    p = fresh_rng.random((300, dim))
    t = sq.delaunay(p)
    q = fresh_rng.random((2000, dim)) * 1.4 - 0.2
    found = t.find_simplex(q)
    ref = scipy_spatial.Delaunay(p)
    inside = ref.find_simplex(q) >= 0
    np.testing.assert_array_equal(found >= 0, inside)
    # the simplex found contains the point (barycentric coordinates >= 0)
    s = t.simplices[found[inside]]
    corners = p[s]
    bary = np.linalg.solve(
        np.swapaxes(corners[:, 1:] - corners[:, :1], 1, 2), (q[inside] - corners[:, 0])[..., None]
    )[..., 0]
    assert bary.min() > -1e-12 and bary.sum(axis=1).max() < 1 + 1e-12
    assert t.locate(q[:5]).tolist() == found[:5].tolist()


def test_find_simplex_at_vertices_and_bad_queries(fresh_rng):
    p = fresh_rng.random((50, 3))
    t = sq.delaunay(p)
    found = t.find_simplex(p)
    assert np.all(found >= 0)
    assert all(i in t.simplices[s] for i, s in enumerate(found))
    with pytest.raises(sq.InvalidInputError, match=r"queries must have shape \(n, 3\)"):
        t.find_simplex(np.zeros((2, 2)))
    with pytest.raises(sq.InvalidInputError, match="not finite"):
        t.find_simplex([[np.inf, 0, 0]])
    # corrupted neighbours: an error for out-of-range, a correct (scanned) answer otherwise
    bad = np.array(t.neighbors)
    bad[0, 0] = 10**6
    with pytest.raises(sq.InvalidInputError, match=r"neighbors\[0\]"):
        sq._core.locate(t.points, t.simplices, bad, p[:3])
    cyclic = np.zeros_like(t.neighbors)  # every neighbour is simplex 0: the walk cannot end
    got = sq._core.locate(t.points, t.simplices, cyclic, p[:20])
    assert all(i in t.simplices[s] for i, s in enumerate(got))


def test_parallel_equals_sequential(fresh_rng):
    p = fresh_rng.random((30000, 3))
    seq = sq.delaunay(p, threads=1)
    par = sq.delaunay(p, threads=2)
    assert simplex_set(seq.simplices) == simplex_set(par.simplices)
    check_valid(par)
    assert simplex_set(par.hull_facets) == simplex_set(seq.hull_facets)


def test_output_is_zero_copy_and_nbytes(fresh_rng):
    p = fresh_rng.random((100, 3))
    t = sq.delaunay(p)
    # the record's points are its own frozen copy (the caller may write p); an array no
    # one can write, such as a record's, is kept as it is
    assert not np.shares_memory(t.points, p) and not t.points.flags.writeable
    assert sq.delaunay(t.points).points is t.points
    for a in (t.simplices, t.neighbors, t.hull_facets, t.vertex_map):
        assert a.base is not None and not a.flags.writeable and a.flags.c_contiguous
    assert t.nbytes == 8 * (2 * t.simplices.size + t.hull_facets.size + len(p))


point_sets = st.integers(min_value=0, max_value=10_000).map(
    lambda seed: np.random.default_rng(seed).normal(size=(40, 3))
)


@given(p=point_sets, seed=st.integers(0, 1000))
def test_permutation_invariance(p, seed):
    perm = np.random.default_rng(seed).permutation(len(p))
    a = sq.delaunay(p)
    b = sq.delaunay(p[perm])
    assert simplex_set(perm[b.simplices]) == simplex_set(a.simplices)


@given(p=point_sets, seed=st.integers(0, 1000))
def test_rigid_motion_invariance(p, seed):
    rng = np.random.default_rng(seed)
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    rotation = q * np.sign(np.diag(r))
    if np.linalg.det(rotation) < 0:
        rotation[:, 0] *= -1
    moved = p @ rotation.T + rng.normal(size=3) * 10
    a = sq.delaunay(p)
    b = sq.delaunay(moved)
    # rounding can flip only near-degenerate configurations; random normals are far from them
    assert simplex_set(b.simplices) == simplex_set(a.simplices)


def core_library() -> str:
    """The mapped file that holds the compiled core: libshapequery.so (a build with a
    shared library) or the extension itself (a wheel, where the library is static)."""
    import shapequery._core as core

    with open("/proc/self/maps") as maps:
        mapped = {line.split()[-1] for line in maps if "/" in line}
    shared = sorted(m for m in mapped if m.rsplit("/", 1)[-1].startswith("libshapequery.so"))
    return shared[0] if shared else str(core.__file__)


@pytest.mark.skipif(
    not (sys.platform == "linux" and platform.machine() == "x86_64" and shutil.which("readelf")),
    reason="TLS descriptors: x86-64 Linux, with readelf",
)
def test_the_core_reads_thread_locals_through_tls_descriptors():
    # CGAL's 3-D insertion reads a thread_local map several times per point; in a
    # dlopen-ed library the classic dialect calls __tls_get_addr for each (4% of a
    # sequential delaunay), descriptors do not. Builds under a sanitizer leave them out.
    if any(s in os.environ.get("LD_PRELOAD", "") for s in ("libasan", "libtsan")):
        pytest.skip("sanitizer build: the TLS dialect is left at its default")
    relocations = subprocess.run(["readelf", "-rW", core_library()], check=True,
                                 capture_output=True, text=True).stdout
    assert "R_X86_64_TLSDESC" in relocations
