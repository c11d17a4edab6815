"""winding_number: a brute-force sum of exact solid angles in numpy, closed forms (1 inside,
0 outside, -1 inside an inward mesh, 5/6 at the centre of a cube missing a face), libigl's
fast winding number, contains' graceful fallback on open meshes, bad input."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from conftest import cube_triangles, load_data_mesh, perturbed_icosphere
from oracles import brute_force_parity, fan_triangles, prism_cylinder


def reference_winding_numbers(vertices, triangles, points):
    """Van Oosterom-Strackee solid angles summed over every triangle, over 4 pi."""
    v = np.asarray(vertices, dtype=np.float64)
    out = np.empty(len(points))
    for i, q in enumerate(np.asarray(points, dtype=np.float64)):
        a, b, c = (v[triangles[:, k]] - q for k in range(3))
        la, lb, lc = (np.linalg.norm(x, axis=1) for x in (a, b, c))
        num = np.einsum("ij,ij->i", a, np.cross(b, c))
        dot = lambda x, y: np.einsum("ij,ij->i", x, y)  # noqa: E731
        den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la
        out[i] = 2 * np.arctan2(num, den).sum() / (4 * np.pi)
    return out


@pytest.mark.parametrize(
    "shape", ["icosphere", "prism_polygons", "common3d/stanford-bunny.obj", "trimesh/capsule.obj"]
)
def test_against_the_exact_sum(shape, fresh_rng):
    # the two files are open meshes: a scan with holes, a capsule open along a seam
    if shape == "icosphere":
        v, f = perturbed_icosphere(2, noise=0.2)
    elif shape == "prism_polygons":
        v, f = prism_cylinder(n=9)
    else:
        data = load_data_mesh(shape)
        v, f = data.vertices, data.triangles
    v = np.asarray(v)
    lo, hi = v.min(0), v.max(0)
    points = lo - 0.2 * (hi - lo) + 1.4 * (hi - lo) * fresh_rng.random((150, 3))
    fv, ft = fan_triangles(v, f)
    exact = reference_winding_numbers(fv, ft, points)
    np.testing.assert_allclose(sq.winding_number((v, f), points, beta=0), exact, atol=1e-10)
    approx = sq.winding_number((v, f), points)
    # second-order clusters at beta = 2: about 1e-2 at worst (near the surface), 1e-3 typically
    assert np.abs(approx - exact).max() < 0.02
    assert np.median(np.abs(approx - exact)) < 2e-3
    assert np.abs(sq.winding_number((v, f), points, beta=4) - exact).max() < 2e-3


def test_closed_forms():
    v, f = perturbed_icosphere(3)
    points = np.array([[0, 0, 0], [0.3, -0.2, 0.1], [3, 0, 0], [0, 0, -5]])
    np.testing.assert_allclose(sq.winding_number((v, f), points, beta=0), [1, 1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(sq.winding_number((v, f[:, ::-1]), points), [-1, -1, 0, 0], atol=0.02)
    cv, cf = cube_triangles()
    w = sq.winding_number((cv, cf[2:]), [[0.5, 0.5, 0.5]], beta=0)  # face x = 0 removed
    assert w[0] == pytest.approx(5 / 6, abs=1e-12)


@pytest.mark.parametrize("name", ["libigl/fertility.off", "trimesh/torus.STL"])
def test_against_libigl(name, fresh_rng):
    igl = pytest.importorskip("igl")
    data = load_data_mesh(name)
    lo, hi = data.vertices.min(0), data.vertices.max(0)
    points = lo + (hi - lo) * fresh_rng.random((5000, 3))
    ours = sq.winding_number(data.mesh(), points)
    theirs = igl.fast_winding_number(data.vertices, data.triangles, points)
    assert np.abs(ours - theirs).max() < 0.02
    np.testing.assert_array_equal(np.abs(ours) >= 0.5, sq.contains(data.mesh(), points))


def test_contains_degrades_gracefully_on_a_holed_mesh(fresh_rng):
    """An icosphere with a few faces removed: away from the holes, the winding-number answer
    is the closed mesh's."""
    v, f = perturbed_icosphere(3, noise=0.0)
    holed = np.delete(f, [0, 1, 500], axis=0)
    points = fresh_rng.uniform(-1.2, 1.2, (5000, 3))
    closed = sq.contains((v, f), points)
    got = sq.contains((v, holed), points)  # "auto" -> winding number
    np.testing.assert_array_equal(got, sq.contains((v, holed), points, method="winding_number"))
    r = np.linalg.norm(points, axis=1)
    far = (r < 0.8) | (r > 1.1)
    np.testing.assert_array_equal(got[far], closed[far])
    # parity on the closed mesh agrees with the brute-force count
    np.testing.assert_array_equal(closed[:300], brute_force_parity(v, f, points[:300]))


def test_bad_input():
    v, f = cube_triangles()
    with pytest.raises(sq.InvalidInputError, match=r"points must have shape"):
        sq.winding_number((v, f), np.zeros((2, 2)))
    with pytest.raises(sq.InvalidInputError, match=r"points\[0\] is not finite"):
        sq.winding_number((v, f), [[np.inf, 0, 0]])
    for beta in (-1, np.nan, "2"):
        with pytest.raises(sq.InvalidInputError, match="beta must be finite and >= 0"):
            sq.winding_number((v, f), [[0, 0, 0]], beta=beta)  # type: ignore[arg-type]
    assert sq.winding_number((v, np.zeros((0, 3), dtype=np.int64)), [[0, 0, 0]]).tolist() == [0.0]
    g = f.copy()
    g[3, 0] = -1
    with pytest.raises(sq.InvalidInputError, match=r"faces\[3\] has a negative vertex index"):
        sq.winding_number((v, g), [[0, 0, 0]])
