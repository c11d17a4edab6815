"""centroid: the lecture's four methods against numpy definitions, closed forms and each
other; Monte Carlo within 4 standard errors of the exact centroid, seeded; bad input."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from conftest import cube_quads, load_data_mesh, perturbed_icosphere
from oracles import fan_triangles, polyhedral_torus, prism_cylinder, tet_oracle


def surface_centroid(vertices, faces):
    """Area-weighted mean of the (fan) triangles' centroids."""
    fv, ft = fan_triangles(vertices, faces)
    p = fv[ft]
    area = 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1)
    return (area[:, None] * p.mean(axis=1)).sum(0) / area.sum()


@pytest.mark.parametrize("name", ["libigl/bunny.off", "common3d/beast.obj", "trimesh/rabbit.obj"])
def test_methods_against_their_definitions(name):
    data = load_data_mesh(name)
    mesh = data.mesh()
    faces = data.faces_list()
    used = np.unique(data.indices)
    np.testing.assert_allclose(
        sq.centroid(mesh, method="vertices").point, data.vertices[used].mean(0), atol=1e-12
    )
    np.testing.assert_allclose(
        sq.centroid(mesh, method="surface").point, surface_centroid(data.vertices, faces), atol=1e-11
    )
    exact = sq.centroid(mesh)  # method="volume"
    assert exact.method == "volume" and exact.samples == 0
    np.testing.assert_array_equal(exact.standard_error, 0)
    np.testing.assert_allclose(exact.point, tet_oracle(*fan_triangles(data.vertices, faces))[1], atol=1e-11)
    np.testing.assert_array_equal(exact.point, sq.mass_properties(mesh).center_of_mass)


@pytest.mark.parametrize("name", ["libigl/bunny.off", "libigl/fertility.off", "torus"])
def test_monte_carlo_within_four_standard_errors(name):
    if name == "torus":
        v, f = polyhedral_torus()
        mesh = sq.Mesh(v, f)
    else:
        mesh = load_data_mesh(name).mesh()
    exact = sq.centroid(mesh).point
    c = sq.centroid(mesh, method="monte_carlo", samples=40000, seed=7)
    assert c.samples == 40000 and 0 < c.inside < 40000
    assert np.all(c.standard_error > 0)
    assert np.all(np.abs(c.point - exact) < 4 * c.standard_error), (c.point - exact) / c.standard_error
    # the inside fraction estimates volume / box volume
    lo, hi = mesh.vertices.min(0), mesh.vertices.max(0)
    frac = c.inside / c.samples
    assert frac * np.prod(hi - lo) == pytest.approx(
        sq.mass_properties(mesh).volume, abs=4 * np.sqrt(frac * (1 - frac) / c.samples) * np.prod(hi - lo)
    )
    again = sq.centroid(mesh, method="monte_carlo", samples=40000, seed=7)
    np.testing.assert_array_equal(again.point, c.point)
    other = sq.centroid(mesh, method="monte_carlo", samples=40000, seed=8)
    assert not np.array_equal(other.point, c.point)
    # the error shrinks like 1 / sqrt(samples)
    big = sq.centroid(mesh, method="monte_carlo", samples=160000, seed=7)
    np.testing.assert_allclose(big.standard_error, c.standard_error / 2, rtol=0.1)


def test_the_lecture_comparison():
    """Dense vertices on one side drag method 1 (and 2 less so); the true centroid does not
    move: a prism whose top cap has many more vertices than its bottom."""
    v, f = prism_cylinder(n=17)
    exact = sq.centroid((v, f)).point
    np.testing.assert_allclose(exact, [0, 0, 1.0], atol=1e-14)
    np.testing.assert_allclose(sq.centroid((v, f), method="vertices").point, [0, 0, 1.0], atol=1e-14)
    # refine the upper half of a cube: vertices crowd at z = 1
    cv, cq = cube_quads()
    top = cq[5]
    extra = [cv[top].mean(0) + 0.4 * (cv[top[i]] - cv[top].mean(0)) for i in range(4)]
    V = np.concatenate([cv, extra])
    inner = [8, 9, 10, 11]
    faces = [list(q) for q in cq[:5]] + [
        [top[i], top[(i + 1) % 4], inner[(i + 1) % 4], inner[i]] for i in range(4)
    ] + [inner]
    assert sq.centroid((V, faces)).point[2] == pytest.approx(0.5, abs=1e-14)
    assert sq.centroid((V, faces), method="vertices").point[2] > 0.6
    assert sq.centroid((V, faces), method="surface").point[2] == pytest.approx(0.5, abs=1e-14)


def test_surface_and_vertices_work_on_open_meshes():
    data = load_data_mesh("common3d/stanford-bunny.obj")
    c = sq.centroid(data.mesh(), method="surface")
    np.testing.assert_allclose(c.point, surface_centroid(data.vertices, data.faces_list()), atol=1e-11)
    with pytest.raises(sq.NotClosedError):
        sq.centroid(data.mesh())
    with pytest.raises(sq.NotClosedError):
        sq.centroid(data.mesh(), method="monte_carlo")
    assert np.isfinite(sq.centroid(data.mesh(), closure="none").point).all()


def test_bad_input():
    v, f = perturbed_icosphere(1)
    with pytest.raises(sq.InvalidInputError, match="method must be one of"):
        sq.centroid((v, f), method="bbox")  # type: ignore[arg-type]
    for samples in (0, -5, 2.5, True):
        with pytest.raises(sq.InvalidInputError, match="samples must be"):
            sq.centroid((v, f), method="monte_carlo", samples=samples)  # type: ignore[arg-type]
    with pytest.raises(sq.InvalidInputError, match="seed must be"):
        sq.centroid((v, f), method="monte_carlo", seed=-1)
    empty = (v, np.zeros((0, 3), dtype=np.int64))
    for method in ("vertices", "surface", "volume"):
        with pytest.raises(sq.DegenerateInputError):
            sq.centroid(empty, method=method)  # type: ignore[arg-type]
    with pytest.raises(sq.NotClosedError):
        sq.centroid(empty, method="monte_carlo")
    bad = v.copy()
    bad[2] = np.nan
    with pytest.raises(sq.InvalidInputError, match=r"vertices\[2\] is not finite"):
        sq.centroid((bad, f), method="vertices")
