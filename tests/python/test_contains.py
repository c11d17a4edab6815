"""contains: a brute-force ray-parity count in numpy on small meshes, closed forms (cube,
ball), trimesh.contains on closed data meshes, surface points, nested shells, orientation,
polygons, open meshes and bad input."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
import shapequery as sq
from conftest import cube_quads, cube_triangles, load_data_mesh, perturbed_icosphere
from oracles import brute_force_parity, fan_triangles, polyhedral_torus, prism_cylinder


def _points_in_box(vertices, n, rng, pad=0.1):
    lo, hi = vertices.min(0), vertices.max(0)
    span = hi - lo
    return lo - pad * span + (1 + 2 * pad) * span * rng.random((n, 3))


@pytest.mark.parametrize(
    "shape", ["icosphere", "torus_quads", "prism_polygons", "cube_quads", "spot_nonplanar_quads"]
)
def test_against_brute_force_parity(shape, fresh_rng):
    if shape == "icosphere":
        v, f = perturbed_icosphere(2, noise=0.2)
    elif shape == "torus_quads":
        v, f = polyhedral_torus(n=12, k=7)
    elif shape == "prism_polygons":
        v, f = prism_cylinder(n=9)
    elif shape == "cube_quads":
        v, f = cube_quads()
    else:
        data = load_data_mesh("common3d/spot_quadrangulated.obj")
        v, f = data.vertices, data.faces_list()
    points = _points_in_box(np.asarray(v), 300, fresh_rng)
    got = sq.contains((v, f), points)
    fv, ft = fan_triangles(v, f)
    np.testing.assert_array_equal(got, brute_force_parity(fv, ft, points))
    assert 0 < got.sum() < len(points)


def test_ball_closed_form(fresh_rng):
    """Points clearly inside / outside an inscribed/circumscribed sphere of an icosphere."""
    v, f = perturbed_icosphere(3, noise=0.0)  # vertices on the unit sphere
    points = fresh_rng.uniform(-1.2, 1.2, (20000, 3))
    r = np.linalg.norm(points, axis=1)
    inner = np.cos(0.1)  # the faces of icosphere(3) stay outside this radius
    got = sq.contains((v, f), points)
    assert np.all(got[r < inner]) and not np.any(got[r > 1])
    frac = got.mean()
    volume = sq.mass_properties((v, f)).volume
    assert frac == pytest.approx(volume / 2.4**3, abs=4 * np.sqrt(frac * (1 - frac) / len(points)))


def test_surface_points_count_as_inside():
    for build in (cube_quads, cube_triangles):
        v, f = build()
        on = np.array(
            [
                [0.5, 0.5, 0.0],  # face centre (on the quad diagonal for triangles)
                [1.0, 0.3, 0.7],  # on a face
                [0.0, 0.0, 0.0],  # a vertex
                [1.0, 1.0, 0.5],  # an edge
                [0.25, 0.25, 1.0],
            ]
        )
        assert sq.contains((v, f), on).all()
        off = on + [[0, 0, -1e-9], [1e-9, 0, 0], [-1e-9, -1e-9, -1e-9], [1e-9, 1e-9, 0], [0, 0, 1e-9]]
        assert not sq.contains((v, f), off).any()


def test_orientation_does_not_matter_and_nested_shells_alternate(fresh_rng):
    v, f = perturbed_icosphere(2, noise=0.0)
    points = fresh_rng.uniform(-1.1, 1.1, (3000, 3))
    a = sq.contains((v, f), points)
    np.testing.assert_array_equal(sq.contains((v, f[:, ::-1]), points), a)
    # a shell inside: the cavity is outside (parity)
    V = np.concatenate([v, 0.5 * v])
    F = np.concatenate([f, f[:, ::-1] + len(v)])
    inside_small = sq.contains((0.5 * v, f), points)
    np.testing.assert_array_equal(sq.contains((V, F), points), a & ~inside_small)


@pytest.mark.parametrize("name", ["libigl/bunny.off", "libigl/fertility.off", "trimesh/torus.STL"])
def test_against_trimesh_contains(name, fresh_rng):
    trimesh = pytest.importorskip("trimesh")
    pytest.importorskip("rtree")  # trimesh's ray test needs rtree (or embreex)
    data = load_data_mesh(name)
    tm = trimesh.Trimesh(data.vertices, data.triangles, process=False)
    points = _points_in_box(data.vertices, 3000, fresh_rng)
    ours = sq.contains(data.mesh(), points)
    theirs = tm.contains(points)
    # trimesh's ray test (rtree/embree, float tolerances) is right almost everywhere; where it
    # disagrees, however often, the brute-force parity arbitrates: ours must equal it there
    differ = np.flatnonzero(ours != theirs)
    if len(differ):
        np.testing.assert_array_equal(
            ours[differ], brute_force_parity(data.vertices, data.triangles, points[differ])
        )


def test_non_manifold_closed_mesh(fresh_rng):
    """Two cubes sharing an edge: every edge has an even number of faces, parity is exact."""
    data = load_data_mesh("trimesh/shared.STL")
    points = _points_in_box(data.vertices, 500, fresh_rng)
    np.testing.assert_array_equal(
        sq.contains(data.mesh(), points),
        brute_force_parity(data.vertices, data.triangles, points),
    )


def test_open_mesh_raises_unless_told():
    v, f = cube_triangles()
    with pytest.raises(sq.NotClosedError, match=r"3 boundary edges"):
        sq.contains((v, f[1:]), [[0.5, 0.5, 0.5]], method="parity")
    with pytest.raises(sq.NotClosedError):
        sq.contains(load_data_mesh("common3d/stanford-bunny.obj").mesh(), np.zeros((1, 3)), method="parity")
    # "auto" falls back to the winding number: the centre of the cube without its face x = 0
    # sees 5/6 of the sphere of directions covered
    assert sq.contains((v, f[2:]), [[0.5, 0.5, 0.5], [-0.5, 0.5, 0.5]]).tolist() == [True, False]


def test_many_points_on_all_cores_and_threads(fresh_rng):
    v, f = perturbed_icosphere(3)
    points = fresh_rng.uniform(-1.2, 1.2, (50000, 3))
    serial = sq.contains((v, f), points)
    with ThreadPoolExecutor(4) as pool:
        for r in pool.map(lambda _: sq.contains((v, f), points), range(4)):
            np.testing.assert_array_equal(r, serial)
    assert serial.dtype == np.bool_ and serial.shape == (50000,)


def test_bad_input():
    v, f = cube_triangles()
    assert sq.contains((v, f), np.zeros((0, 3))).shape == (0,)
    with pytest.raises(sq.InvalidInputError, match=r"points must have shape \(n, 3\)"):
        sq.contains((v, f), [[0.5, 0.5]])
    with pytest.raises(sq.InvalidInputError, match=r"points\[1\] is not finite"):
        sq.contains((v, f), [[0.5, 0.5, 0.5], [np.nan, 0, 0]])
    with pytest.raises(sq.NotClosedError, match="no faces"):
        sq.contains((v, np.zeros((0, 3), dtype=np.int64)), [[0.5, 0.5, 0.5]], method="parity")
    assert sq.contains((v, np.zeros((0, 3), dtype=np.int64)), [[0.5, 0.5, 0.5]]).tolist() == [False]
    with pytest.raises(sq.InvalidInputError, match="method must be one of"):
        sq.contains((v, f), [[0.5, 0.5, 0.5]], method="ray")  # type: ignore[arg-type]
    with pytest.raises(sq.InvalidInputError, match="beta must be finite and >= 0"):
        sq.contains((v, f), [[0.5, 0.5, 0.5]], method="winding_number", beta=-1)
    bad = v.copy()
    bad[0, 0] = np.inf
    with pytest.raises(sq.InvalidInputError, match=r"vertices\[0\] is not finite"):
        sq.contains((bad, f), [[0.5, 0.5, 0.5]])
    # zero-area faces are ignored by the ray test (segments on the other faces)
    degenerate = np.concatenate([f, [[0, 1, 1], [0, 1, 1]]])
    assert sq.contains((v, degenerate), [[0.5, 0.5, 0.5], [2, 2, 2]]).tolist() == [True, False]


def test_rays_through_edges_and_vertices():
    """Vertical rays through an edge or a vertex of the projection take the fallback (CGAL's
    ray cast with random rays): still exact, against |x| + |y| + |z| <= 1."""
    from conftest import octahedron

    v, f = octahedron()
    pts = np.array(
        [[0.1, 0.0, 0.5], [0.1, 0.0, 0.95], [0.0, 0.0, 0.3], [0.0, 0.0, -0.99], [0.0, 0.2, -0.9],
         [0.25, 0.25, 0.49], [0.25, 0.25, 0.51], [0.0, 0.0, 1.0]]
    )
    expected = np.abs(pts).sum(axis=1) <= 1
    np.testing.assert_array_equal(sq.contains((v, f), pts), expected)
    np.testing.assert_array_equal(sq.centroid((v, f)).point, sq.mass_properties((v, f)).center_of_mass)


def test_fallback_from_several_workers_at_once():
    """Every query a vertex: every vertical ray meets a vertex, so all workers need the
    fallback tree at once (built once, under std::call_once); all count as inside."""
    v, f = perturbed_icosphere(3)
    points = np.tile(v, (8, 1))  # 5136 points: several workers
    assert sq.contains((v, f), points).all()
    inside = 0.999 * points  # just inside, rays through vertices of the projection
    assert sq.contains((v, f), inside).all()
    assert not sq.contains((v, f), 1.001 * points).any()


@pytest.mark.parametrize("scale, offset", [(1e40, 0.0), (1e-40, 0.0), (1e-3, 1e7), (1.0, 3e6)])
def test_float_boxes_reject_safely(scale, offset):
    """The candidates' rejection boxes are floats rounded outward: beyond float range
    (1e40), below it (1e-40), and features far smaller than a float's spacing at their
    coordinates (a 1e-3 octahedron at 1e7, where floats are 1 apart), points just inside and
    just outside each face (by 1e-5 of the size) stay exact, against |x| + |y| + |z| <= scale."""
    from conftest import octahedron

    v, f = octahedron()
    rng = np.random.default_rng(5)
    d = rng.normal(size=(400, 3))
    d /= np.abs(d).sum(axis=1, keepdims=True)  # on the unit octahedron's surface
    pts = np.concatenate([d * (1 - 1e-5), d * (1 + 1e-5), rng.uniform(-1.5, 1.5, (400, 3))])
    expected = np.abs(pts).sum(axis=1) <= 1
    V = v * scale + offset
    P = pts * scale + offset
    # moving the points rounds them by far less than their distance to the surface
    keep = (np.abs(P - offset).sum(axis=1) <= scale) == expected
    assert keep.all()
    np.testing.assert_array_equal(sq.contains((V, f), P[keep]), expected[keep])
