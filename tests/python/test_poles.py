"""poles: the Amenta-Bern rule checked by brute force against scipy's Voronoi diagram,
and the inner poles against the known medial axes of sphere, torus, ellipsoid, capsule
(the errors shrink as the sampling gets denser: Amenta & Kolluri, Theorem 16)."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial import Voronoi, cKDTree

# --------------------------------------------------------------------------------------
# samples of surfaces with known medial axes, area-uniform, a little radial noise


def unit_rows(x: np.ndarray) -> np.ndarray:
    return x / np.linalg.norm(x, axis=1, keepdims=True)


def thinned(p: np.ndarray, normals: np.ndarray, spacing: float):
    """Drops one sample of every pair closer than a third of the mean spacing: noise
    (needed against cospherical quintuples) must stay small against the squared
    distance of the closest pair, which uniform random samples do not bound."""
    pairs = cKDTree(p).query_pairs(spacing / 3, output_type="ndarray")
    keep = np.ones(len(p), bool)
    keep[pairs.max(axis=1)] = False
    return p[keep], normals[keep]


def sphere_samples(n: int, seed: int, radius: float = 1.0, noise: float = 1e-10):
    rng = np.random.default_rng(seed)
    normals = unit_rows(rng.normal(size=(n, 3)))
    p = normals * radius * (1 + noise * rng.uniform(-1, 1, (n, 1)))
    return thinned(p, normals, radius * np.sqrt(4 * np.pi / n))


def torus_samples(n: int, seed: int, big: float = 1.0, small: float = 0.35):
    """Area-uniform by rejection: the area element is proportional to big + small*cos(v)."""
    rng = np.random.default_rng(seed)
    out = []
    while sum(len(o) for o in out) < n:
        u, v = rng.uniform(0, 2 * np.pi, (2, 2 * n))
        keep = rng.uniform(0, big + small, 2 * n) < big + small * np.cos(v)
        out.append(np.stack([u[keep], v[keep]], 1))
    u, v = np.concatenate(out)[:n].T
    r = small * (1 + 1e-10 * rng.uniform(-1, 1, n))
    p = np.stack([(big + r * np.cos(v)) * np.cos(u), (big + r * np.cos(v)) * np.sin(u),
                  r * np.sin(v)], 1)
    normals = np.stack([np.cos(v) * np.cos(u), np.cos(v) * np.sin(u), np.sin(v)], 1)
    return thinned(p, normals, np.sqrt(4 * np.pi**2 * big * small / n))


def ellipsoid_samples(n: int, seed: int, axes=(1.0, 0.7, 0.5)):
    """Area-uniform by rejection on the gradient norm of the mapped sphere."""
    rng = np.random.default_rng(seed)
    a = np.asarray(axes)
    out = []
    while sum(len(o) for o in out) < n:
        d = unit_rows(rng.normal(size=(4 * n, 3)))
        g = np.linalg.norm(d / a, axis=1)  # surface element ~ |grad| of the mapped point
        keep = rng.uniform(0, (1 / a).max(), len(d)) < g
        out.append(d[keep])
    d = np.concatenate(out)[:n]
    p = d * a * (1 + 1e-10 * rng.uniform(-1, 1, (n, 1)))
    return thinned(p, unit_rows(p / a**2), np.sqrt(5.0 / n))


def capsule_samples(n: int, seed: int, half: float = 1.0, radius: float = 0.4):
    """Cylinder of half-length `half` along z with hemispherical caps."""
    rng = np.random.default_rng(seed)
    side, caps = 2 * np.pi * radius * 2 * half, 4 * np.pi * radius**2
    n_side = int(round(n * side / (side + caps)))
    phi = rng.uniform(0, 2 * np.pi, n_side)
    ring = np.stack([np.cos(phi), np.sin(phi), np.zeros(n_side)], 1)
    z = rng.uniform(-half, half, n_side)
    d = unit_rows(rng.normal(size=(n - n_side, 3)))
    axis_point = np.where(d[:, 2:] >= 0, [0, 0, half], [0, 0, -half])
    p = np.concatenate([ring * radius + np.stack([0 * z, 0 * z, z], 1), axis_point + d * radius])
    normals = np.concatenate([ring, d])
    p = p + normals * radius * 1e-10 * rng.uniform(-1, 1, (n, 1))
    return thinned(p, normals, np.sqrt((side + caps) / n))


def inner_of(poles: sq.Poles, normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per sample, the pole on the inner side of its (analytic) tangent plane."""
    first_inner = np.einsum("ij,ij->i", poles.first - poles.points, normals) < 0
    c = np.where(first_inner[:, None], poles.first, poles.second)
    r = np.where(first_inner, poles.first_radius, poles.second_radius)
    return c, r


def box_corners(points: np.ndarray, scale: float = 2.0) -> np.ndarray:
    lo, hi = points.min(0), points.max(0)
    mid, half = (lo + hi) / 2, scale * np.linalg.norm(hi - lo)
    signs = np.array([[(k >> i & 1) * 2 - 1 for i in range(3)] for k in range(8)], float)
    return mid + half * signs


# --------------------------------------------------------------------------------------
# the definitions, by brute force


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_poles_match_the_brute_force_rule_on_scipy_voronoi(seed):
    rng = np.random.default_rng(seed)
    s, _ = ellipsoid_samples(150, seed)
    s = s + 0.02 * rng.normal(size=s.shape)  # noisy: no cospherical quintuples
    p = sq.poles(s)
    vor = Voronoi(np.concatenate([s, box_corners(s)]))
    for i in range(len(s)):
        region = vor.regions[vor.point_region[i]]
        assert region and -1 not in region  # the box bounds every sample's cell
        v = vor.vertices[region]
        d = np.linalg.norm(v - s[i], axis=1)
        k1 = int(np.argmax(d))
        assert p.first_radius[i] == pytest.approx(d[k1], rel=1e-9)
        if np.sort(d)[-2] < d[k1] * (1 - 1e-6):  # no near tie: the same vertex
            np.testing.assert_allclose(p.first[i], v[k1], rtol=1e-7, atol=1e-9)
        other = (v - s[i]) @ (v[k1] - s[i]) < 0
        assert other.any()
        k2 = int(np.argmax(np.where(other, d, -1)))
        assert p.second_radius[i] == pytest.approx(d[k2], rel=1e-9)
        np.testing.assert_allclose(np.dot(p.second[i] - s[i], p.first[i] - s[i]) < 0, True)


def test_no_sample_strictly_inside_a_polar_ball_and_radii_are_distances(rng):
    s, _ = torus_samples(3000, 5)
    s = s + 1e-3 * rng.normal(size=s.shape)
    p = sq.poles(s)
    tree = cKDTree(s)
    nearest, _ = tree.query(p.centers)
    assert np.all(nearest >= p.radii * (1 - 1e-9))
    np.testing.assert_allclose(np.linalg.norm(p.first - s, axis=1), p.first_radius, rtol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(p.second - s, axis=1), p.second_radius, rtol=1e-9)
    # every pole is used, stored once, and the two poles of a sample differ
    assert np.array_equal(np.unique(p.sample_poles), np.arange(len(p)))
    assert len(np.unique(p.centers, axis=0)) == len(p)
    assert np.all(p.sample_poles[:, 0] != p.sample_poles[:, 1])
    assert np.all(np.einsum("ij,ij->i", p.first - s, p.second - s) < 0)


def test_nearly_flat_cells_of_grid_vertices_give_empty_polar_balls():
    # The vertices of a quad torus are cocircular in rings and coplanar in
    # quads: nearly flat Delaunay cells, whose circumcentres double arithmetic
    # misplaces (before the quadruple-precision fallback, 153 of these balls
    # held samples, up to 96 % of their radius deep).
    s = sq.primitives.torus(major_segments=96, minor_segments=48).vertices
    p = sq.poles(s)
    nearest, _ = cKDTree(s).query(p.centers)
    assert np.all(nearest >= p.radii * (1 - 1e-9))
    assert np.all(np.einsum("ij,ij->i", p.first - s, p.second - s) < 0)


def test_record_layout():
    s, _ = sphere_samples(400, 3)
    p = sq.poles(s)
    assert p.centers.dtype == np.float64 and p.centers.shape == (len(p), 3)
    assert p.radii.shape == (len(p),) and p.from_box.dtype == np.bool_
    assert p.sample_poles.dtype == np.int64 and p.sample_poles.shape == (len(s), 2)
    assert p.points is not None and p.points.shape == (len(s), 3)
    assert len(p.balls) == len(p)
    owner = p.owner  # brute force: the smallest sample listing each pole
    for j in range(0, len(p), 37):
        assert owner[j] == np.flatnonzero((p.sample_poles == j).any(axis=1)).min()
    # convex: every first pole is a stand-in for infinity, no second pole is
    assert p.from_box[p.sample_poles[:, 0]].all()
    assert not p.from_box[p.sample_poles[:, 1]].any()


def test_threads_do_not_change_the_poles():
    s, _ = torus_samples(4000, 9)
    a, b = sq.poles(s, threads=1), sq.poles(s, threads=2)

    def key(p):
        return np.round(np.concatenate([p.first, p.second], axis=1), 9)

    np.testing.assert_array_equal(key(a), key(b))


def test_larger_box_moves_the_infinite_poles_out():
    s, _ = sphere_samples(500, 4)
    near, far = sq.poles(s, box_scale=1.0), sq.poles(s, box_scale=10.0)
    assert far.first_radius.min() > near.first_radius.min()
    np.testing.assert_allclose(near.second, far.second)  # the inner poles do not depend on it


# --------------------------------------------------------------------------------------
# known medial axes; errors shrink with density


def medial_errors(kind: str, n: int, seed: int) -> tuple[float, float]:
    if kind == "sphere":
        s, nrm = sphere_samples(n, seed)
        c, r = inner_of(sq.poles(s), nrm)
        return float(np.linalg.norm(c, axis=1).max()), float(np.abs(r - 1).max())
    if kind == "torus":
        s, nrm = torus_samples(n, seed)
        c, r = inner_of(sq.poles(s), nrm)
        core = np.hypot(np.hypot(c[:, 0], c[:, 1]) - 1.0, c[:, 2])
        return float(core.max()), float(np.abs(r - 0.35).max())
    if kind == "capsule":
        s, nrm = capsule_samples(n, seed)
        c, r = inner_of(sq.poles(s), nrm)
        z = np.clip(c[:, 2], -1.0, 1.0)
        seg = np.linalg.norm(c - np.stack([0 * z, 0 * z, z], 1), axis=1)
        return float(seg.max()), float(np.abs(r - 0.4).max())
    # ellipsoid (1, 0.7, 0.5): the medial axis is the region of the plane z = 0 inside
    # the ellipse of semi-axes (a^2 - c^2) / a, (b^2 - c^2) / b; a medial ball touches
    # the surface, so its radius is the centre's distance to the surface.
    s, nrm = ellipsoid_samples(n, seed)
    c, r = inner_of(sq.poles(s), nrm)
    a, b, cc = 1.0, 0.7, 0.5
    ex, ey = (a * a - cc * cc) / a, (b * b - cc * cc) / b
    outside = np.maximum(np.hypot(c[:, 0] / ex, c[:, 1] / ey) - 1, 0) * ex
    plane = np.abs(c[:, 2]) + outside
    # distance to the surface ~ to a dense sample (a kd-tree query from deep inside
    # is slow: a random subset of the balls)
    dense = np.random.default_rng(seed).normal(size=(300_000, 3))
    dense = unit_rows(dense) * np.array([a, b, cc])
    pick = np.random.default_rng(seed).choice(len(c), 300, replace=False)
    surface, _ = cKDTree(dense).query(c[pick])
    return float(np.quantile(plane, 0.99)), float(np.quantile(np.abs(r[pick] - surface), 0.99))


@pytest.mark.parametrize("kind", ["torus", "capsule", "ellipsoid"])
def test_inner_poles_converge_to_the_medial_axis(kind):
    coarse = medial_errors(kind, 2000, 11)
    fine = medial_errors(kind, 16000, 12)
    assert fine[0] < 1e-3 and fine[1] < 1e-3, fine
    assert fine[0] < 0.5 * coarse[0], (coarse, fine)  # Theorem 16: the error shrinks
    assert fine[1] < 0.5 * coarse[1], (coarse, fine)


@pytest.mark.parametrize("n", [2000, 16000])
def test_sphere_inner_poles_are_the_centre(n):
    # The sphere's medial axis is a point: all inner poles sit at the centre up to the
    # effect of the 1e-10 radial noise (which grows as samples get closer).
    centre, radius = medial_errors("sphere", n, 13)
    assert centre < 1e-4 and radius < 1e-4


def test_points_exactly_on_one_sphere():
    # every integer point on the sphere of radius 27: exactly cospherical (degenerate
    # Delaunay input, resolved by symbolic perturbation); the inner poles are all the centre
    g = np.arange(-27, 28)
    x, y, z = np.meshgrid(g, g, g, indexing="ij")
    on = x**2 + y**2 + z**2 == 27**2
    s = np.stack([x[on], y[on], z[on]], 1).astype(np.float64)
    assert len(s) > 300
    p = sq.poles(s)
    c, r = inner_of(p, unit_rows(s))
    np.testing.assert_allclose(c, 0, atol=1e-9)
    np.testing.assert_allclose(r, 27, rtol=1e-12)
    assert p.from_box[p.sample_poles[:, 0]].all()


# --------------------------------------------------------------------------------------
# bad input


def test_too_few_points():
    with pytest.raises(sq.InvalidInputError, match=r"^points needs at least 5 points, got 4"):
        sq.poles(np.random.default_rng(0).random((4, 3)))


def test_coplanar_and_collinear_samples_name_the_rank():
    rng = np.random.default_rng(0)
    flat = np.c_[rng.random((30, 2)), np.zeros(30)]
    with pytest.raises(sq.DegenerateInputError, match=r"span 2 dimensions \(coplanar\)"):
        sq.poles(flat)
    line = np.outer(np.arange(10.0), [1.0, 2.0, 3.0])
    with pytest.raises(sq.DegenerateInputError, match=r"span 1 dimension \(collinear\)"):
        sq.poles(line)


def test_duplicates_name_both_indices():
    s = np.random.default_rng(0).random((30, 3))
    s[17] = s[3]
    with pytest.raises(sq.InvalidInputError, match=r"^points\[3\] and points\[17\] are equal"):
        sq.poles(s)


@pytest.mark.parametrize("bad", [0.5, np.nan, np.inf])
def test_bad_box_scale(bad):
    with pytest.raises(sq.InvalidInputError, match="box_scale"):
        sq.poles(np.random.default_rng(0).random((30, 3)), box_scale=bad)


def test_bad_threads():
    with pytest.raises(sq.InvalidInputError, match="threads"):
        sq.poles(np.random.default_rng(0).random((30, 3)), threads=-1)


def test_worker_count_and_python_threads_do_not_change_the_poles(monkeypatch):
    from concurrent.futures import ThreadPoolExecutor

    s, _ = torus_samples(30000, 21)  # about 190000 cells: several workers per pass
    results = {}
    for workers in ("1", "3"):
        monkeypatch.setenv("SHAPEQUERY_NUM_THREADS", workers)
        results[workers] = sq.poles(s, threads=1)
    a, b = results["1"], results["3"]
    for field in ("centers", "radii", "sample_poles", "from_box"):
        np.testing.assert_array_equal(getattr(a, field), getattr(b, field), err_msg=field)
    with ThreadPoolExecutor(max_workers=3) as pool:
        serial = sq.poles(s[:5000], threads=1)
        for p in pool.map(lambda _: sq.poles(s[:5000], threads=1), range(3)):
            np.testing.assert_array_equal(p.sample_poles, serial.sample_poles)


@given(seed=st.integers(0, 2**32 - 1), shift=st.floats(-100, 100))
@settings(max_examples=15)
def test_poles_are_invariant_under_reordering_and_translation(seed, shift):
    rng = np.random.default_rng(seed)
    s, _ = ellipsoid_samples(300, seed % 1000)
    s = s + 1e-3 * rng.normal(size=s.shape)
    perm = rng.permutation(len(s))
    a = sq.poles(s)
    b = sq.poles(s[perm] + shift)
    np.testing.assert_allclose(b.first_radius, a.first_radius[perm], rtol=1e-6)
    np.testing.assert_allclose(b.second_radius, a.second_radius[perm], rtol=1e-6)
    np.testing.assert_allclose(b.second - shift, a.second[perm], rtol=1e-6, atol=1e-6)
