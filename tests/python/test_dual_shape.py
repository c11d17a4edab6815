"""dual_shape: the nerve theorem (Euler characteristics of rings, blobs, shells,
a solid torus), a brute-force dual complex on tiny inputs, closure under faces."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import shapequery as sq
from oracles import inner_polar_balls


def brute_force_dual_complex(c: np.ndarray, r: np.ndarray) -> set[tuple[int, ...]]:
    """Simplices S with a point x where all balls of S have equal power <= 0 and
    no other ball has smaller power (a point of their cut balls' intersection).

    min over the power face of S of the (convex) common power: the minimum of
    |x - c_a|^2 over a polytope is the projection of c_a onto the affine hull of
    some face, so every active set of the inequalities is tried.
    """
    n = len(c)
    w = r**2
    out = set()
    for k in range(1, 5):
        for s in itertools.combinations(range(n), k):
            a = s[0]
            rows = [2 * (c[b] - c[a]) for b in s[1:]]
            rhs = [c[b] @ c[b] - c[a] @ c[a] - w[b] + w[a] for b in s[1:]]
            others = [l for l in range(n) if l not in s]
            g = np.array([2 * (c[l] - c[a]) for l in others]).reshape(-1, 3)
            h = np.array([c[l] @ c[l] - c[a] @ c[a] - w[l] + w[a] for l in others])
            best = np.inf
            for m in range(0, 4 - (k - 1) + 1):
                for active in itertools.combinations(range(len(others)), m):
                    e = np.array(rows + [g[i] for i in active]).reshape(-1, 3)
                    f = np.array(rhs + [h[i] for i in active])
                    if len(e):
                        if np.linalg.matrix_rank(e) < len(e):
                            continue
                        x = c[a] + e.T @ np.linalg.solve(e @ e.T, f - e @ c[a])
                    else:
                        x = c[a].copy()
                    if len(g) and np.any(g @ x - h > 1e-9):
                        continue
                    best = min(best, float((x - c[a]) @ (x - c[a]) - w[a]))
            if best <= 0:
                out.add(s)
    return out


def simplices(k: sq.SimplicialComplex) -> set[tuple[int, ...]]:
    s: set[tuple[int, ...]] = {(int(v),) for v in k.vertices}
    for arr in (k.edges, k.triangles, k.tetrahedra):
        s |= {tuple(int(i) for i in row) for row in arr}
    return s


@pytest.mark.parametrize("seed", range(8))
def test_equals_brute_force_on_tiny_inputs(seed):
    rng = np.random.default_rng(seed)
    n = 7
    c = rng.random((n, 3))
    r = rng.uniform(0.15, 0.45, n)
    k = sq.dual_shape(c, r)
    assert simplices(k) == brute_force_dual_complex(c, r)


def test_closed_under_faces_and_sorted():
    rng = np.random.default_rng(11)
    c = rng.random((300, 3))
    k = sq.dual_shape(c, rng.uniform(0.03, 0.1, 300))
    s = simplices(k)
    for t in s:
        for m in range(1, len(t)):
            for f in itertools.combinations(t, m):
                assert f in s
    for arr in (k.edges, k.triangles, k.tetrahedra):
        assert np.all(np.diff(arr, axis=1) > 0)
        assert [tuple(x) for x in arr] == sorted(tuple(x) for x in arr)
    assert k.points.shape == (300, 3)


def ring(n: int, big: float, small: float, rng: np.random.Generator) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.column_stack([big * np.cos(t), big * np.sin(t), rng.uniform(-0.05, 0.05, n)])


def test_euler_characteristic_by_the_nerve_theorem():
    rng = np.random.default_rng(4)
    # A ring: neighbours overlap (1.55 apart, radius 1), next neighbours do not (3 apart).
    c = ring(12, 3.0, 1.0, rng)
    assert sq.dual_shape(c, np.ones(12)).euler_characteristic == 0
    # A blob: many big balls in a unit cube.
    blob = rng.random((200, 3))
    assert sq.dual_shape(blob, np.full(200, 0.3)).euler_characteristic == 1
    # Two blobs far apart.
    two = np.vstack([blob, blob + 10])
    assert sq.dual_shape(two, np.full(400, 0.3)).euler_characteristic == 2
    # A hollow shell: overlapping balls on a sphere of radius 5 (a 2-sphere: chi 2).
    m = 400
    i = np.arange(m) + 0.5
    phi, theta = np.arccos(1 - 2 * i / m), np.pi * (1 + 5**0.5) * i
    shell = 5 * np.column_stack([np.cos(theta) * np.sin(phi), np.sin(theta) * np.sin(phi),
                                 np.cos(phi)])
    assert sq.dual_shape(shell, np.full(m, 0.8)).euler_characteristic == 2


def test_solid_torus_of_balls():
    # Balls filling a solid torus (R = 3, r = 1): chi = 0, and connected pieces
    # only where balls overlap.
    rng = np.random.default_rng(6)
    u, v = rng.uniform(0, 2 * np.pi, (2, 3000))
    s = np.sqrt(rng.random(3000)) * 0.7
    c = np.column_stack([(3 + s * np.cos(v)) * np.cos(u), (3 + s * np.cos(v)) * np.sin(u),
                         s * np.sin(v)])
    k = sq.dual_shape(c, np.full(3000, 0.35))
    assert k.euler_characteristic == 0


def test_hidden_and_identical_balls():
    rng = np.random.default_rng(8)
    c = rng.random((20, 3))
    r = np.full(20, 0.3)
    cc = np.vstack([c, c[:1] + 0.001, c[:3]])  # a tiny ball inside ball 0 (hidden), 3 repeats
    rr = np.concatenate([r, [0.01], r[:3]])
    k = sq.dual_shape(cc, rr)
    ref = sq.dual_shape(c, r)
    assert simplices(k) == simplices(ref)


def test_degenerate_and_bad_input():
    with pytest.raises(sq.DegenerateInputError):
        sq.dual_shape(np.c_[np.random.default_rng(0).random((10, 2)), np.zeros(10)], np.ones(10))
    with pytest.raises(sq.DegenerateInputError):
        sq.dual_shape(np.eye(3), np.ones(3))
    flat = np.c_[np.random.default_rng(1).random((5, 2)), np.zeros(5)]
    with pytest.raises(sq.DegenerateInputError, match=r"^centers: the dual shape needs balls "
                       r"whose centres span 3-D; got 5 balls \(5 after hidden and identical "
                       r"ones\) spanning 2 dimensions"):
        sq.dual_shape(flat, np.ones(5))
    with pytest.raises(sq.InvalidInputError, match=r"^radii\[0\] must be finite and >= 0"):
        sq.dual_shape(np.random.default_rng(0).random((10, 3)), -np.ones(10))


@pytest.mark.parametrize("query", [sq.dual_shape, sq.union_volume, sq.minimal_enclosing_ball,
                                   lambda c, r: sq.union_distance(c, r, c),
                                   lambda c, r: sq.union_boundary_distance(c, r, c)])
def test_radii_whose_square_overflows_are_refused_by_every_ball_query(query):
    # 1e155 is finite, but its square (the power weight) is inf: in dual_shape it reached
    # GMP (SIGFPE). One rule for every radius: the square must be a finite double.
    centers = np.random.default_rng(0).random((10, 3))
    radii = np.ones(10)
    top = np.sqrt(np.finfo(np.float64).max)
    with np.errstate(over="ignore"):
        assert np.isfinite(top * top) and not np.isfinite(np.nextafter(top, np.inf) ** 2)
    for bad in (1e155, np.nextafter(top, np.inf)):
        radii[3] = bad
        with pytest.raises(sq.InvalidInputError, match=r"^radii\[3\] must be finite and >= 0, "
                           r"got [0-9.e+]+; its square is a power weight, so a radius is at "
                           r"most 1\.3407807929942596e\+154$"):
            query(centers, radii)


@pytest.mark.parametrize("shape, chi", [("torus", 0), ("sphere", 1)])
def test_dual_shape_of_inner_polar_balls_is_the_solid(shape, chi):
    # Amenta & Kolluri, Theorem 14: the dual shape of the inner polar balls of a dense
    # sample is homotopy equivalent to the solid (solid torus: chi 0; ball: chi 1).
    rng = np.random.default_rng(12)
    n = 3000
    if shape == "sphere":
        normals = rng.normal(size=(n, 3))
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        p = normals * 1.0
    else:
        big, small = 1.0, 0.4
        u, v = rng.random((2, 4 * n)) * 2 * np.pi
        keep = rng.random(4 * n) < (big + small * np.cos(v)) / (big + small)
        u, v = u[keep][:n], v[keep][:n]
        normals = np.column_stack([np.cos(v) * np.cos(u), np.cos(v) * np.sin(u), np.sin(v)])
        ring = big + small * np.cos(v)
        p = np.column_stack([ring * np.cos(u), ring * np.sin(u), small * np.sin(v)])
    p = p + rng.normal(scale=1e-4, size=p.shape)  # off the exact surface (no cospherical input)
    c, r = inner_polar_balls(p, normals)
    assert sq.dual_shape(c, r).euler_characteristic == chi
