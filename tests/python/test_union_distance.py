"""union_distance and union_boundary_distance: closed forms (one and two balls),
brute force (dense boundary samples, all pairs), a Lipschitz invariant, and the
ties (queries at centres, on lines of centres, on circles' axes)."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial import cKDTree
from oracles import inner_polar_balls


def boundary_samples(c: np.ndarray, r: np.ndarray, per: int, seed: int) -> np.ndarray:
    """Dense points of the union's boundary: sphere points inside no other ball."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(len(c)):
        d = rng.normal(size=(per, 3))
        p = c[i] + r[i] * d / np.linalg.norm(d, axis=1, keepdims=True)
        gap = np.linalg.norm(p[:, None] - c[None], axis=2) - r
        gap[:, i] = np.inf
        out.append(p[gap.min(1) >= 0])
    return np.vstack(out)


def test_one_ball_closed_form():
    rng = np.random.default_rng(0)
    x = rng.normal(size=(500, 3)) * 2
    d = sq.union_distance([[1, 2, 3]], [1.5], x)
    assert d == pytest.approx(np.linalg.norm(x - [1, 2, 3], axis=1) - 1.5, abs=1e-12)


def test_two_balls_on_the_axis():
    # Unit balls at 0 and 1: from (t, 0, 0) inside, the nearest boundary point is
    # the crease circle (x = 1/2, radius sqrt(3)/2) or a far pole of a sphere.
    t = np.linspace(-0.9, 1.9, 57)
    x = np.column_stack([t, np.zeros_like(t), np.zeros_like(t)])
    d = sq.union_distance([[0, 0, 0], [1, 0, 0]], [1, 1], x)
    crease = np.sqrt((t - 0.5) ** 2 + 0.75)
    pole = np.minimum(t + 1, 2 - t)
    assert d == pytest.approx(-np.minimum(crease, pole), abs=1e-12)


def test_outside_is_the_nearest_ball():
    rng = np.random.default_rng(1)
    c = rng.random((200, 3))
    r = rng.uniform(0.01, 0.05, 200)
    x = rng.random((2000, 3)) * 1.4 - 0.2
    d = sq.union_distance(c, r, x)
    brute = (np.linalg.norm(x[:, None] - c[None], axis=2) - r).min(1)
    out = brute >= 0
    assert out.sum() > 1000
    assert d[out] == pytest.approx(brute[out], abs=1e-12)
    assert np.all(d[~out] < 0)
    assert np.all(d[~out] <= brute[~out] + 1e-12)  # at least as deep as the deepest ball


@pytest.mark.parametrize("seed, n, per", [(0, 8, 60000), (1, 8, 60000), (2, 8, 60000),
                                          (3, 40, 15000)])
def test_inside_against_dense_boundary_samples(seed, n, per):
    rng = np.random.default_rng(seed)
    c = rng.random((n, 3))
    r = rng.uniform(0.3, 0.5, n) * (8 / n) ** (1 / 3)
    x = c[rng.integers(0, n, 300)] + rng.normal(size=(300, 3)) * 0.15 * (8 / n) ** (1 / 3)
    d = sq.union_distance(c, r, x)
    inside = (np.linalg.norm(x[:, None] - c[None], axis=2) - r).min(1) < 0
    assert inside.sum() > 100
    b = boundary_samples(c, r, per, seed)
    sampled = cKDTree(b).query(x[inside])[0]
    exact = -d[inside]
    # samples overestimate the distance, by at most their spacing (~0.005 here)
    assert np.all(exact <= sampled + 1e-9)
    assert np.all(sampled - exact < 0.01)


@given(st.integers(0, 2**32 - 1))
def test_one_lipschitz(seed):
    rng = np.random.default_rng(seed)
    c = rng.random((10, 3))
    r = rng.uniform(0.1, 0.4, 10)
    x = rng.random((50, 3))
    y = x + rng.normal(size=(50, 3)) * 0.05
    dx, dy = sq.union_distance(c, r, x), sq.union_distance(c, r, y)
    assert np.all(np.abs(dx - dy) <= np.linalg.norm(x - y, axis=1) + 1e-12)


def test_two_equal_balls_at_their_centres_and_midpoint():
    # Balls of radius 1 whose centres are d apart, on an axis that is not a
    # coordinate axis: from either centre every point of the boundary is 1 away
    # (the union's boundary is parts of the two spheres); from the midpoint the
    # nearest is the crease circle, sqrt(1 - d^2 / 4) away.
    c = np.array([[0.0, 0.0, 0.0], [0.8, 0.3, 0.1]])
    d = np.linalg.norm(c[1])
    x = np.vstack([c, c.mean(0), [[1e-310, 0, 0]]])  # the last a subnormal step off c[0]
    got = sq.union_distance(c, [1.0, 1.0], x)
    assert got == pytest.approx([-1, -1, -np.sqrt(1 - d * d / 4), -1], abs=1e-12)


def test_at_every_centre_at_least_its_radius_deep():
    # The ball is inside the union, so from its centre the boundary is at least
    # its radius away; the case gave -0.3248 where -r = -0.5894.
    rng = np.random.default_rng(3)
    c = rng.random((7, 3))
    r = rng.random(7) * 0.4 + 0.2
    d = sq.union_distance(c, r, c)
    assert np.all(d <= -r + 1e-12)
    sampled = cKDTree(boundary_samples(c, r, 60000, 3)).query(c)[0]
    assert np.all(-d <= sampled + 1e-9) and np.all(sampled + d < 0.01)


def tie_queries(c: np.ndarray, r: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Points where the nearest point of a sphere or a circle is not unique, or
    nearly so: the centres, points on the lines of two centres (their midpoints
    among them), the centres of the circles where two spheres cross and points
    on those circles' axes."""
    i, j = np.triu_indices(len(c), 1)
    t = rng.uniform(-0.5, 1.5, len(i))
    dist = np.linalg.norm(c[j] - c[i], axis=1)
    # the circle's centre: along = (d^2 + ri^2 - rj^2) / 2d from c_i
    along = (dist**2 + r[i] ** 2 - r[j] ** 2) / (2 * dist) / dist
    lines = [c[i] + (c[j] - c[i]) * s[:, None] for s in (np.full(len(i), 0.5), t, along)]
    return np.vstack([c, *lines])


@settings(max_examples=25)
@given(st.integers(0, 2**32 - 1))
def test_ties_against_dense_boundary_samples(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 7))
    c = rng.random((n, 3))
    r = rng.uniform(0.3, 0.5, n)
    x = tie_queries(c, r, rng)
    d = sq.union_distance(c, r, x)
    assert np.all(d[:n] <= -r + 1e-12)
    sampled = cKDTree(boundary_samples(c, r, 30000, seed)).query(x)[0]
    inside = d < 0
    # the union's boundary holds the samples, so it is no farther than they are,
    # and they cover it to within ~0.01 (their spacing)
    assert np.all(np.abs(d) <= sampled + 1e-9)
    assert np.all(sampled[inside] + d[inside] < 0.02)
    brute = (np.linalg.norm(x[:, None] - c[None], axis=2) - r).min(1)
    assert d[~inside] == pytest.approx(brute[~inside], abs=1e-12)


def test_no_balls_and_no_points():
    assert np.all(np.isinf(sq.union_distance(np.zeros((0, 3)), np.zeros(0), np.eye(3))))
    assert sq.union_distance(np.eye(3), np.ones(3), np.zeros((0, 3))).shape == (0,)


def test_boundary_distance_single_ball():
    u = sq.union_boundary_distance([[0, 0, 0]], [2.0], [[0, 0, 0]], per_ball=50, seed=3)
    assert u.max == pytest.approx(2.0) and u.mean == pytest.approx(2.0)
    assert u.points.shape == (50, 3) and np.all(u.ball == 0)
    assert np.linalg.norm(u.points, axis=1) == pytest.approx(2.0)


def test_boundary_distance_against_brute_force():
    rng = np.random.default_rng(4)
    c = rng.random((40, 3))
    r = rng.uniform(0.1, 0.2, 40)
    samples = rng.random((500, 3))
    u = sq.union_boundary_distance(c, r, samples, per_ball=100, seed=5)
    # every point is on its sphere and inside no other ball
    assert np.linalg.norm(u.points - c[u.ball], axis=1) == pytest.approx(r[u.ball])
    gap = np.linalg.norm(u.points[:, None] - c[None], axis=2) - r
    gap[np.arange(len(u.points)), u.ball] = np.inf
    assert np.all(gap.min(1) >= -1e-9)
    # and the points dropped are inside another ball: the kept share is that of
    # brute-force boundary samples
    kept = len(u.points) / (40 * 100)
    ref = len(boundary_samples(c, r, 2000, 6)) / (40 * 2000)
    assert kept == pytest.approx(ref, abs=0.03)
    brute = np.linalg.norm(u.points[:, None] - samples[None], axis=2).min(1)
    assert u.distances == pytest.approx(brute, abs=1e-12)
    assert u.max == pytest.approx(brute.max()) and u.mean == pytest.approx(brute.mean())
    # determinism
    again = sq.union_boundary_distance(c, r, samples, per_ball=100, seed=5)
    assert np.array_equal(again.points, u.points)


def test_boundary_distance_shrinks_with_denser_samples():
    # A unit ball and samples of its sphere: the boundary-to-sample distance is the
    # sample's covering radius, ~ sqrt(log n / n); 16x the samples, ~1/3.4 of it.
    rng = np.random.default_rng(7)
    maxima = []
    for n in (1000, 16000):
        s = rng.normal(size=(n, 3))
        s /= np.linalg.norm(s, axis=1, keepdims=True)
        u = sq.union_boundary_distance(np.zeros((1, 3)), [1.0], s, per_ball=4000)
        assert u.max == pytest.approx(cKDTree(s).query(u.points)[0].max(), abs=1e-12)
        maxima.append(u.max)
        assert np.abs(sq.union_distance(np.zeros((1, 3)), [1.0], s)).max() < 1e-12
    assert maxima[0] / maxima[1] > 2


def test_bad_input():
    c = np.eye(3)
    with pytest.raises(sq.InvalidInputError, match=r"^per_ball must be an integer >= 1"):
        sq.union_boundary_distance(c, np.ones(3), c, per_ball=0)
    with pytest.raises(sq.InvalidInputError, match=r"^samples needs at least 1"):
        sq.union_boundary_distance(c, np.ones(3), np.zeros((0, 3)))
    with pytest.raises(sq.InvalidInputError, match=r"^points\[1\] is not finite"):
        sq.union_distance(c, np.ones(3), [[0, 0, 0], [np.nan, 0, 0]])
    with pytest.raises(sq.InvalidInputError, match=r"^radii\[2\] must be finite"):
        sq.union_distance(c, [1, 1, np.inf], c)


def test_union_queries_from_four_threads():
    from concurrent.futures import ThreadPoolExecutor

    rng = np.random.default_rng(10)
    c = rng.random((500, 3))
    r = rng.uniform(0.05, 0.1, 500)
    x = rng.random((500, 3))
    calls = {
        "volume": lambda: sq.union_volume(c, r).volume,
        "monte_carlo": lambda: sq.union_volume(c, r, method="monte_carlo", samples=20000).volume,
        "distance": lambda: sq.union_distance(c, r, x),
        "boundary": lambda: sq.union_boundary_distance(c, r, x, per_ball=8).distances,
        "dual": lambda: sq.dual_shape(c, r).triangles,
    }
    serial = {k: f() for k, f in calls.items()}
    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(lambda k: (k, calls[k]()), list(calls) * 3))
    for k, value in results:
        np.testing.assert_array_equal(value, serial[k], err_msg=k)


def test_inner_polar_balls_hug_the_samples_closer_when_denser():
    # Amenta & Kolluri: every sample lies on the union's boundary (Observation 1), and
    # the boundary converges to the surface (Theorem 16): its distance to the samples
    # shrinks with 8x the samples of a unit sphere.

    rng = np.random.default_rng(13)
    far, near = [], []
    for n in (1000, 8000):
        s = rng.normal(size=(n, 3))
        s /= np.linalg.norm(s, axis=1, keepdims=True)
        s += rng.normal(scale=1e-4, size=s.shape)
        c, r = inner_polar_balls(s, s / np.linalg.norm(s, axis=1, keepdims=True))
        far.append(sq.union_boundary_distance(c, r, s, per_ball=16).max)
        near.append(np.abs(sq.union_distance(c, r, s)).max())
    assert far[1] < far[0] / 2
    assert max(near) < 1e-9
