"""bounding_cylinder: exact for a given axis, a searched axis otherwise."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from conftest import random_rotation
from oracles import brute_force


def test_given_axis_is_exact(fresh_rng):
    points = fresh_rng.normal(size=(25, 3))
    rot = random_rotation(2)
    axis = rot[:, 2]
    c = sq.bounding_cylinder(points, axis=axis * 3)
    local = points @ rot
    assert c.radius == pytest.approx(brute_force(local[:, :2]), rel=1e-10)
    assert c.height == pytest.approx(np.ptp(local[:, 2]), rel=1e-12)
    assert np.allclose(c.axis, axis)
    assert c.contains(points).all()
    assert c.volume == pytest.approx(np.pi * c.radius**2 * c.height)


def test_search_finds_a_rotated_cylinder(fresh_rng):
    t = fresh_rng.uniform(0, 2 * np.pi, 3000)
    r = np.sqrt(fresh_rng.random(3000))
    h = fresh_rng.uniform(0, 5, 3000)
    rim = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    solid = np.c_[r * np.cos(t), r * np.sin(t), h]
    caps = np.vstack([np.c_[np.cos(rim), np.sin(rim), np.full(64, z)] for z in (0.0, 5.0)])
    rot = random_rotation(6)
    points = np.vstack([solid, caps]) @ rot.T
    c = sq.bounding_cylinder(points)
    assert c.contains(points).all()
    assert c.volume <= np.pi * 5 * (1 + 1e-6)
    assert abs(c.axis @ rot[:, 2]) == pytest.approx(1, abs=1e-6)


def test_search_beats_every_candidate_axis(fresh_rng):
    points = fresh_rng.normal(size=(500, 3)) * [3, 1, 1]
    c = sq.bounding_cylinder(points)
    assert c.contains(points).all()
    box = sq.oriented_bounding_box(points)
    for k in range(3):
        assert c.volume <= sq.bounding_cylinder(points, axis=box.axes[:, k]).volume * (1 + 1e-12)
    for axis in np.eye(3):
        assert c.volume <= sq.bounding_cylinder(points, axis=axis).volume * (1 + 1e-12)


def test_bad_input():
    with pytest.raises(sq.InvalidInputError, match="finite, non-zero"):
        sq.bounding_cylinder(np.eye(3), axis=[0, 0, 0])
    with pytest.raises(sq.InvalidInputError, match=r"axis must have shape \(3,\)"):
        sq.bounding_cylinder(np.eye(3), axis=[0, 1])
    with pytest.raises(sq.DegenerateInputError, match="coplanar"):
        sq.bounding_cylinder(np.c_[np.random.default_rng(0).random((10, 2)), np.zeros(10)])
