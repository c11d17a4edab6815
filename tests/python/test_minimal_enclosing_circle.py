"""minimal_enclosing_circle: closed forms and brute force."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from oracles import assert_optimal, brute_force


def test_right_triangle_hypotenuse_is_a_diameter():
    c = sq.minimal_enclosing_circle([[1, 1], [5, 1], [1, 4]])
    assert c.radius == pytest.approx(2.5, rel=1e-15)
    assert np.allclose(c.center, [3, 2.5])
    assert c.support.tolist() == [1, 2]
    assert c.area == pytest.approx(np.pi * 6.25)


def test_obtuse_and_equilateral_triangles():
    obtuse = sq.minimal_enclosing_circle([[0, 0], [10, 0], [5, 1]])
    assert obtuse.radius == pytest.approx(5) and np.allclose(obtuse.center, [5, 0])
    t = np.linspace(0, 2 * np.pi, 3, endpoint=False)
    eq = sq.minimal_enclosing_circle(np.c_[np.cos(t), np.sin(t)] * 2 + 7)
    assert eq.radius == pytest.approx(2, rel=1e-14) and np.allclose(eq.center, 7)
    assert len(eq.support) == 3


@pytest.mark.parametrize("seed", range(5))
def test_brute_force(seed):
    points = np.random.default_rng(seed).normal(size=(30, 2))
    c = sq.minimal_enclosing_circle(points)
    assert c.radius == pytest.approx(brute_force(points), rel=1e-10)
    assert_optimal(points, c)
    assert c.contains(points).all()


def test_many_points_stream(fresh_rng):
    points = fresh_rng.random((100000, 2))
    c = sq.minimal_enclosing_circle(points)
    assert_optimal(points, c)


@given(arrays(np.float64, st.tuples(st.integers(1, 30), st.just(2)),
              elements=st.integers(-5, 5).map(float)))
def test_property(points):
    assert_optimal(points, sq.minimal_enclosing_circle(points))


def test_bad_input():
    with pytest.raises(sq.InvalidInputError, match=r"shape \(n, 2\)"):
        sq.minimal_enclosing_circle(np.zeros((3, 3)))
    with pytest.raises(sq.InvalidInputError, match="at least 1"):
        sq.minimal_enclosing_circle(np.zeros((0, 2)))
