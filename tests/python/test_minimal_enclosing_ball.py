"""minimal_enclosing_ball against brute force, closed forms, the optimality certificate and trimesh."""

from __future__ import annotations


import numpy as np
import pytest
import shapequery as sq
from conftest import random_rotation
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from oracles import assert_optimal, brute_force


def test_the_set_a_miniball_gets_wrong():
    points = np.array([(1, 0, 0), (0, 1, 0), (0, 0, 1), (0, 0, 0), (0, -2, 0)], dtype=np.float64)
    ball = sq.minimal_enclosing_ball(points)
    assert np.allclose(ball.center, [0, -0.5, 0], atol=1e-15)
    assert ball.radius == pytest.approx(1.5, rel=1e-15)
    assert ball.support.tolist() == [1, 4]
    assert_optimal(points, ball)


def test_regular_simplex_gives_its_circumsphere():
    tet = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], dtype=np.float64)
    moved = tet @ random_rotation(4).T + [2.0, -1.0, 0.5]
    ball = sq.minimal_enclosing_ball(moved)
    assert np.allclose(ball.center, [2.0, -1.0, 0.5], atol=1e-14)
    assert ball.radius == pytest.approx(np.sqrt(3), rel=1e-14)
    assert len(ball.support) == 4


def test_three_points_in_3d_right_triangle():
    # trimesh.nsphere.minimum_nsphere raised here in an earlier release (5.2.5 gives 2.5)
    p = np.array([[0, 0, 0], [3, 0, 0], [0, 4, 0]], dtype=np.float64) @ random_rotation(5).T
    ball = sq.minimal_enclosing_ball(p)
    assert ball.radius == pytest.approx(2.5, rel=1e-14)
    assert np.allclose(ball.center, (p[1] + p[2]) / 2, atol=1e-14)
    assert ball.support.tolist() == [1, 2]


def test_one_point_and_duplicates():
    ball = sq.minimal_enclosing_ball([[1.0, 2.0, 3.0]])
    assert ball.radius == 0 and ball.center.tolist() == [1, 2, 3] and ball.support.tolist() == [0]
    ball = sq.minimal_enclosing_ball([[1.0, 2.0, 3.0]] * 5 + [[1.0, 2.0, 5.0]] * 3)
    assert ball.radius == 1.0 and ball.center.tolist() == [1, 2, 4]


@pytest.mark.parametrize("seed", range(6))
def test_brute_force_and_trimesh_on_20_points(seed):
    points = np.random.default_rng(seed).random((20, 3))
    ball = sq.minimal_enclosing_ball(points)
    assert ball.radius == pytest.approx(brute_force(points), rel=1e-10)
    assert_optimal(points, ball)
    trimesh = pytest.importorskip("trimesh")
    _, radius = trimesh.nsphere.minimum_nsphere(points)
    assert ball.radius <= radius * (1 + 1e-12)


def test_never_larger_than_trimesh_and_optimal_on_30_point_clouds():
    # Our guarantee, whatever trimesh's answer: the optimality certificate holds and the
    # ball is never larger than trimesh's (trimesh's own answer has varied across releases;
    # benchmarks/README.md records what was measured).
    trimesh = pytest.importorskip("trimesh")
    for seed in range(20):
        points = np.random.default_rng(100 + seed).random((30, 3))
        ball = sq.minimal_enclosing_ball(points)
        assert_optimal(points, ball)
        _, radius = trimesh.nsphere.minimum_nsphere(points)
        assert ball.radius <= radius * (1 + 1e-12)


@pytest.mark.parametrize("n", [5000, 200000])
def test_large_clouds_stream(fresh_rng, n):
    # more points than the exact subset: the Clarkson rounds run
    points = fresh_rng.normal(size=(n, 3)) * [1, 2, 3]
    ball = sq.minimal_enclosing_ball(points)
    assert_optimal(points, ball)
    again = sq.minimal_enclosing_ball(points[fresh_rng.permutation(n)])
    assert again.radius == pytest.approx(ball.radius, rel=1e-12)


@given(arrays(np.float64, st.tuples(st.integers(1, 25), st.just(3)),
              elements=st.floats(-100, 100, allow_nan=False, width=32)))
def test_property_inside_and_optimal(points):
    ball = sq.minimal_enclosing_ball(points)
    assert_optimal(points, ball)
    if len(np.unique(points, axis=0)) >= 2:
        assert len(ball.support) >= 2


# -- balls ---------------------------------------------------------------------------


def test_balls_closed_forms():
    two = sq.minimal_enclosing_ball([[0, 0, 0], [4, 0, 0]], radii=[1, 2])
    assert two.radius == pytest.approx(3.5) and np.allclose(two.center, [2.5, 0, 0])
    nested = sq.minimal_enclosing_ball([[0, 0, 0], [0.5, 0, 0]], radii=[3, 1])
    assert nested.radius == pytest.approx(3) and np.allclose(nested.center, 0)
    assert nested.support.tolist() == [0]


def test_balls_with_zero_radii_match_points(fresh_rng):
    points = fresh_rng.normal(size=(300, 3))
    a = sq.minimal_enclosing_ball(points)
    b = sq.minimal_enclosing_ball(points, radii=np.zeros(300))
    assert b.radius == pytest.approx(a.radius, rel=1e-10)
    assert np.allclose(a.center, b.center, atol=1e-9)


def test_balls_contain_every_ball_and_are_minimal(fresh_rng):
    scipy_optimize = pytest.importorskip("scipy.optimize")
    centers = fresh_rng.normal(size=(40, 3))
    radii = fresh_rng.random(40) * 0.5
    ball = sq.minimal_enclosing_ball(centers, radii)
    reach = np.linalg.norm(centers - ball.center, axis=1) + radii
    assert reach.max() <= ball.radius * (1 + 1e-12)
    f = lambda c: np.max(np.linalg.norm(centers - c, axis=1) + radii)  # noqa: E731
    best = scipy_optimize.minimize(f, centers.mean(0), method="Nelder-Mead",
                                   options={"xatol": 1e-10, "fatol": 1e-12, "maxiter": 20000})
    assert ball.radius <= best.fun * (1 + 1e-9)


def test_bad_input():
    with pytest.raises(sq.InvalidInputError, match="at least 1"):
        sq.minimal_enclosing_ball(np.zeros((0, 3)))
    with pytest.raises(sq.InvalidInputError, match=r"points\[0\] is not finite"):
        sq.minimal_enclosing_ball([[np.nan, 0, 0]])
    with pytest.raises(sq.InvalidInputError, match=r"radii\[1\] must be finite and >= 0"):
        sq.minimal_enclosing_ball([[0, 0, 0], [1, 0, 0]], radii=[1, -1])
    with pytest.raises(sq.InvalidInputError, match="one entry per center"):
        sq.minimal_enclosing_ball([[0, 0, 0], [1, 0, 0]], radii=[1])
    with pytest.raises(sq.InvalidInputError, match=r"shape \(n, 3\)"):
        sq.minimal_enclosing_ball([[0, 0]])
