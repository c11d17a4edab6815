"""polar_balls / inner_balls / voronoi_balls: labels by a mesh and by normals against each
other and against libigl's winding number, on samples of closed data meshes; the voting
rule by brute force; B_V against B_I (Amenta & Kolluri, Figure 1)."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from conftest import load_data_mesh
from oracles import Peer

trimesh = Peer("trimesh")  # samples the meshes; the other tests run without it

#: closed, smooth data meshes (sharp CAD features such as fandisk's break the
#: sampling conditions near the edges)
CLOSED = ["libigl/bunny.off", "trimesh/torus.STL", "libigl/3holes.off", "libigl/fertility.off"]


def surface_samples(name: str, count: int = 6000, seed: int = 0):
    dm = load_data_mesh(name)
    tm = trimesh.Trimesh(dm.vertices, dm.triangles, process=False)
    points, face = trimesh.sample.sample_surface(tm, count, seed=seed)
    return dm, np.ascontiguousarray(points), np.ascontiguousarray(tm.face_normals[face])


def sphere(n: int, seed: int):
    g = np.random.default_rng(seed).normal(size=(n, 3))
    s = g / np.linalg.norm(g, axis=1, keepdims=True)
    return s * (1 + 1e-10 * np.random.default_rng(seed + 1).uniform(-1, 1, (n, 1))), s


@pytest.mark.parametrize("name", CLOSED)
def test_mesh_and_normal_labels_agree_and_poles_of_a_sample_are_opposite(name):
    dm, points, normals = surface_samples(name)
    by_mesh = sq.polar_balls(points, mesh=dm.mesh())
    by_normals = sq.polar_balls(points, normals=normals, poles=by_mesh.poles)
    assert by_mesh.method == "mesh" and by_normals.method == "normals"
    assert by_mesh.n_unlabeled == 0
    agreement = np.mean(by_mesh.labels == by_normals.labels)
    assert agreement > 0.985, agreement
    for b in (by_mesh, by_normals):
        pair = b.labels[b.poles.sample_poles]
        assert np.mean(pair[:, 0] == -pair[:, 1]) > 0.98
    assert not np.any(by_mesh.labels[by_mesh.poles.from_box] == 1)


def test_mesh_labels_are_libigl_winding_numbers():
    igl = pytest.importorskip("igl")
    dm, points, _ = surface_samples("libigl/bunny.off", 3000, seed=1)
    b = sq.polar_balls(points, mesh=dm.mesh())
    w = igl.winding_number(dm.vertices, dm.triangles, b.poles.centers)
    expected = np.where(w > 0.5, 1, -1)
    assert np.array_equal(b.labels, expected)
    np.testing.assert_array_equal(b.confidence, 1.0)


def test_normal_votes_by_brute_force():
    rng = np.random.default_rng(4)
    s, n = sphere(300, 4)
    n = n + 0.8 * rng.normal(size=n.shape)  # bad normals: votes disagree
    b = sq.polar_balls(s, normals=n)
    p = b.poles
    votes: dict[int, list[float]] = {}
    for i in range(len(s)):
        for j in p.sample_poles[i]:
            d = p.centers[j] - s[i]
            votes.setdefault(int(j), []).append(
                -float(d @ n[i]) / (np.linalg.norm(d) * np.linalg.norm(n[i])))
    for j, v in votes.items():
        mean = np.mean(v)
        assert b.labels[j] == np.sign(mean)
        assert b.confidence[j] == pytest.approx(abs(mean), abs=1e-12)
    assert np.all((b.confidence >= 0) & (b.confidence <= 1))
    assert b.labels.dtype == np.int8 and b.confidence.dtype == np.float64


def test_sphere_inner_and_outer_balls():
    s, n = sphere(3000, 5)
    b = sq.polar_balls(s, normals=n)
    assert b.n_unlabeled == 0
    inner = b.inner
    np.testing.assert_allclose(inner.radii, 1, atol=1e-4)
    np.testing.assert_allclose(inner.centers, 0, atol=1e-4)
    assert len(inner) + len(b.outer) == len(b.poles)
    # the outer poles of a convex surface are the stand-ins for infinity
    assert np.array_equal(b.labels == -1, b.poles.from_box)
    same = sq.inner_balls(s, normals=n, poles=b.poles)
    np.testing.assert_array_equal(same.centers, inner.centers)


def test_voronoi_balls_outnumber_polar_balls_on_a_real_mesh():
    dm, points, _ = surface_samples("libigl/bunny.off", 4000, seed=2)
    mesh = dm.mesh()
    bi = sq.inner_balls(points, mesh=mesh)
    bv = sq.voronoi_balls(points, mesh)
    assert len(bv) > 2 * len(bi)
    # B_I is a subset of B_V: every inner pole is an interior Voronoi vertex
    key = {tuple(np.round(c, 9)) for c in bv.centers}
    assert all(tuple(np.round(c, 9)) in key for c in bi.centers)
    # every Voronoi ball is empty of samples, and inside
    from scipy.spatial import cKDTree

    nearest, _ = cKDTree(points).query(bv.centers)
    np.testing.assert_allclose(nearest, bv.radii, rtol=1e-7)
    assert sq.contains(mesh, bv.centers).all()


def test_power_crust_labels_when_available():
    pytest.importorskip("shapequery.crust")
    dm, points, _ = surface_samples("trimesh/torus.STL", 4000, seed=3)
    by_mesh = sq.polar_balls(points, mesh=dm.mesh())
    b = sq.polar_balls(points, poles=by_mesh.poles)
    assert b.method == "power_crust"
    assert np.all(np.isin(b.labels, [-1, 0, 1]))
    assert np.all((b.confidence >= 0) & (b.confidence <= 1))
    assert np.mean(b.labels == by_mesh.labels) > 0.95


def test_bad_arguments():
    s, n = sphere(100, 6)
    ball = sq.primitives.icosphere(2)
    with pytest.raises(sq.InvalidInputError, match="mesh or normals, not both"):
        sq.polar_balls(s, mesh=ball, normals=n)
    with pytest.raises(sq.InvalidInputError, match=r"^normals must have shape \(100, 3\)"):
        sq.polar_balls(s, normals=n[:50])
    zero = n.copy()
    zero[7] = 0
    with pytest.raises(sq.InvalidInputError, match=r"^normals\[7\] is not a finite nonzero"):
        sq.polar_balls(s, normals=zero)
    with pytest.raises(sq.InvalidInputError, match="poles must be a Poles record"):
        sq.polar_balls(s, normals=n, poles="no")
    other = sq.poles(s[:50])
    with pytest.raises(sq.InvalidInputError, match="poles are of 50 samples"):
        sq.polar_balls(s, normals=n, poles=other)
    with pytest.raises(sq.InvalidInputError, match="computed for other points"):
        sq.polar_balls(s[::-1], normals=n, poles=sq.poles(s))
    with pytest.raises(sq.NotClosedError):
        open_mesh = sq.Mesh(ball.vertices, ball.faces[1:])
        sq.polar_balls(s, mesh=open_mesh)  # contains() needs a closed mesh
