"""power_diagram: equal weights give the Voronoi diagram; vertices have equal power
distance to their simplex; clipped cells sum to the box and match a Monte Carlo estimate
of the power cells; hidden points have empty cells."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from hypothesis import given
from hypothesis import strategies as st
from oracles import check_closed_cells


@pytest.mark.parametrize("dim", [2, 3])
def test_equal_weights_give_voronoi(fresh_rng, dim):
    p = fresh_rng.random((200, dim))
    box = (np.zeros(dim), np.ones(dim))
    v = sq.voronoi(p, bounds=box)
    pd = sq.power_diagram(p, np.full(len(p), 0.3), bounds=box)
    # identical triangulations (same insertion order), so arrays match index for index
    np.testing.assert_array_equal(pd.triangulation.simplices, v.triangulation.simplices)
    np.testing.assert_allclose(pd.vertices, v.vertices, rtol=1e-9, atol=1e-12)
    np.testing.assert_array_equal(pd.ridge_points, v.ridge_points)
    np.testing.assert_array_equal(pd.cell_vertices, v.cell_vertices)
    np.testing.assert_allclose(pd.cells.volumes, v.cells.volumes, rtol=1e-9, atol=1e-15)


@pytest.mark.parametrize("dim", [2, 3])
def test_vertices_have_equal_power(fresh_rng, dim):
    p = fresh_rng.random((150, dim))
    w = fresh_rng.random(len(p)) * 0.01
    pd = sq.power_diagram(p, w)
    s = pd.triangulation.simplices
    power = np.sum((pd.vertices[:, None] - p[s]) ** 2, axis=2) - w[s]
    np.testing.assert_allclose(power - power[:, :1], 0, atol=1e-12)
    # and no live point has smaller power at a vertex
    alive = pd.triangulation.vertex_map >= 0
    allpow = np.sum((pd.vertices[:, None] - p[None]) ** 2, axis=2) - w[None]
    assert np.all(allpow[:, alive].min(axis=1) >= power[:, 0] - 1e-12)


@pytest.mark.parametrize("dim", [2, 3])
def test_clipped_power_cells(dim):
    rng = np.random.default_rng(5)
    p = rng.random((15, dim))
    w = rng.random(len(p)) * 0.05
    pd = sq.power_diagram(p, w, bounds=(np.zeros(dim), np.ones(dim)))
    c = pd.cells
    assert c.volumes.sum() == pytest.approx(1.0, rel=1e-12)
    check_closed_cells(pd)
    samples = rng.random((200_000, dim))
    power = np.sum((samples[:, None] - p[None]) ** 2, axis=2) - w[None]
    owner = power.argmin(axis=1)
    fraction = np.bincount(owner, minlength=len(p)) / len(samples)
    sigma = np.sqrt(fraction * (1 - fraction) / len(samples))
    assert np.all(np.abs(fraction - c.volumes) < 5 * sigma + 1e-12)
    hidden = pd.triangulation.hidden
    assert np.all(c.volumes[hidden] == 0)
    assert np.all(fraction[hidden] == 0)


def test_hidden_point_has_empty_cell():
    p = np.array([[0, 0, 0], [4, 0, 0], [0, 4, 0], [0, 0, 4], [0.5, 0.5, 0.5], [3, 3, 3]])
    w = np.array([9, 9, 9, 9, 0.01, 1.0])
    pd = sq.power_diagram(p, w, bounds=([-1, -1, -1], [5, 5, 5]))
    assert pd.triangulation.hidden.tolist() == [4]
    assert len(pd.cell(4)) == 0 and pd.cells.volumes[4] == 0
    assert pd.cells.volumes.sum() == pytest.approx(216.0)


def test_concurrent_calls_match_serial():
    """The four queries from 4 Python threads at once give the serial answers."""
    from concurrent.futures import ThreadPoolExecutor

    rng = np.random.default_rng(8)
    p = rng.random((3000, 3))
    w = rng.random(len(p)) * 1e-3
    box = ([0, 0, 0], [1, 1, 1])
    calls = {
        "delaunay": lambda: sq.delaunay(p).simplices,
        "regular": lambda: sq.regular_triangulation(p, w).simplices,
        "voronoi": lambda: sq.voronoi(p, bounds=box).cells.volumes,
        "power": lambda: sq.power_diagram(p, w, bounds=box).cells.volumes,
    }
    serial = {k: f() for k, f in calls.items()}
    with ThreadPoolExecutor(4) as pool:
        results = list(pool.map(lambda k: (k, calls[k]()), list(calls) * 3))
    for k, r in results:
        np.testing.assert_array_equal(r, serial[k])


@given(seed=st.integers(0, 10_000))
def test_power_cells_permute_with_the_points(seed):
    rng = np.random.default_rng(seed)
    p = rng.random((30, 3))
    w = rng.random(len(p)) * 0.01
    perm = rng.permutation(len(p))
    box = ([0, 0, 0], [1, 1, 1])
    a = sq.power_diagram(p, w, bounds=box).cells
    b = sq.power_diagram(p[perm], w[perm], bounds=box).cells
    np.testing.assert_allclose(b.volumes, a.volumes[perm], rtol=1e-9, atol=1e-14)
    np.testing.assert_allclose(b.centroids, a.centroids[perm], rtol=1e-9, atol=1e-12)
