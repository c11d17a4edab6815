"""regular_triangulation: equal weights give the Delaunay triangulation; the empty
orthosphere property by brute force; hidden points (a tiny ball inside a big one; the
lifting map: a point is hidden exactly when its lifted point lies above the lower hull
of the lifted weighted points, checked with scipy's ConvexHull); input checks."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from oracles import Peer, check_valid, simplex_set

scipy_spatial = Peer("scipy.spatial")  # only the tests that compare with scipy need it


def orthosphere_margin(points, weights, simplices, alive):
    """min over the other live points j of pow_j(c) - pow_simplex(c), c the weighted
    circumcentre: >= 0 for a regular triangulation."""
    p = points[simplices]
    w = weights[simplices]
    a = p[:, 0]
    m = 2 * (p[:, 1:] - a[:, None])
    rhs = np.sum(p[:, 1:] ** 2 - a[:, None] ** 2, axis=2) - (w[:, 1:] - w[:, :1])
    c = np.linalg.solve(m, rhs[..., None])[..., 0]
    own = np.sum((a - c) ** 2, axis=1) - w[:, 0]
    power = np.sum((points[None] - c[:, None]) ** 2, axis=2) - weights[None] - own[:, None]
    mine = np.zeros_like(power, dtype=bool)
    np.put_along_axis(mine, simplices, True, axis=1)
    power[mine | ~alive[None]] = np.inf
    scale = np.abs(own).max() + 1
    return power.min(axis=1) / scale


@pytest.mark.parametrize("dim", [2, 3])
def test_equal_weights_give_delaunay(fresh_rng, dim):
    p = fresh_rng.random((300, dim))
    for w in (0.0, 0.7):
        t = sq.regular_triangulation(p, np.full(len(p), w))
        check_valid(t)
        assert simplex_set(t.simplices) == simplex_set(sq.delaunay(p).simplices)
        assert len(t.hidden) == 0 and t.weights is not None


@pytest.mark.parametrize("dim", [2, 3])
def test_orthospheres_are_empty(fresh_rng, dim):
    p = fresh_rng.random((250, dim))
    w = fresh_rng.random(len(p)) * 0.01
    t = sq.regular_triangulation(p, w)
    check_valid(t)
    alive = t.vertex_map >= 0
    assert orthosphere_margin(p, w, t.simplices, alive).min() > -1e-9
    assert set(np.unique(t.simplices)) == set(np.flatnonzero(alive))


@pytest.mark.parametrize("dim", [2, 3])
def test_hidden_points_by_the_lifting_map(fresh_rng, dim):
    """(p, w) lifts to (p, |p|^2 - w); the regular triangulation is the lower hull, and
    the hidden points are the lifted points strictly above it."""
    p = fresh_rng.random((120, dim))
    w = fresh_rng.random(len(p)) * 0.05
    t = sq.regular_triangulation(p, w)
    lifted = np.column_stack([p, np.sum(p**2, axis=1) - w])
    hull = scipy_spatial.ConvexHull(lifted)
    lower = hull.simplices[hull.equations[:, dim] < 0]
    assert simplex_set(t.simplices) == simplex_set(lower)
    on_lower = np.unique(lower)
    hidden = np.setdiff1d(np.arange(len(p)), on_lower)
    np.testing.assert_array_equal(t.hidden, hidden)
    assert len(hidden) > 0  # the weights are large enough to hide some points


def test_tiny_ball_inside_a_big_ball_is_hidden(fresh_rng):
    p = fresh_rng.normal(size=(40, 3)) * 10
    p = np.concatenate([p, [[0.1, 0.2, 0.3]]])
    w = np.full(len(p), 1.0)
    w[0] = 100.0  # radius 10 around p[0]
    p[-1] = p[0] + [0.5, 0.5, 0.5]
    w[-1] = 1e-6
    t = sq.regular_triangulation(p, w)
    assert len(p) - 1 in t.hidden
    assert t.vertex_map[-1] == -1


def test_duplicates_and_weights():
    p = np.array([[0, 0], [1, 0], [0, 1], [1, 1.2], [0, 0], [0, 0]])
    # same point, same weight: merged; same point, smaller weight: hidden
    t = sq.regular_triangulation(p, [1.0, 0, 0, 0, 1.0, 0.5])
    assert t.vertex_map.tolist() == [0, 1, 2, 3, 0, -1]
    assert t.hidden.tolist() == [5]
    # the larger weight wins wherever it comes in the input
    t = sq.regular_triangulation(p, [0.5, 0, 0, 0, 1.0, 0.5])
    assert t.vertex_map.tolist() == [-1, 1, 2, 3, 4, -1]


def test_hull_points_are_never_hidden():
    """A hull point's power cell is unbounded, whatever the weights."""
    p = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0.2, 0.2, 0.2]])
    t = sq.regular_triangulation(p, [0, 0, 0, 0, 100.0])
    assert len(t.hidden) == 0 and t.n_simplices == 4


def test_coplanar_is_degenerate():
    p = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0.2, 0.2, 0]])
    with pytest.raises(sq.DegenerateInputError, match="regular.*coplanar"):
        sq.regular_triangulation(p, [0, 0, 0, 0, 1.0])


@pytest.mark.parametrize(
    ("weights", "match"),
    [
        ([1.0, 2.0], r"weights must have shape \(4,\)"),
        ([[1.0] * 4], r"weights must have shape \(4,\)"),
        ([0, np.nan, 0, 0], r"weights\[1\] is not finite"),
        (["a"] * 4, "real array"),
    ],
)
def test_bad_weights(weights, match):
    p = np.eye(4, 3)
    with pytest.raises(sq.InvalidInputError, match=match):
        sq.regular_triangulation(p, weights)


def test_parallel_equals_sequential(fresh_rng):
    p = fresh_rng.random((30000, 3))
    w = fresh_rng.random(len(p)) * 1e-4
    seq = sq.regular_triangulation(p, w, threads=1)
    par = sq.regular_triangulation(p, w, threads=2)
    assert simplex_set(seq.simplices) == simplex_set(par.simplices)
    np.testing.assert_array_equal(seq.vertex_map, par.vertex_map)
    assert len(seq.hidden) > 0
