"""mass_properties: closed forms, an independent tetrahedral decomposition in numpy, rigid
motions and far translations, quads against their triangulations, trimesh and libigl on the
closed data meshes, orientation and closure, components, bad input."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
import shapequery as sq
from conftest import (
    cube_quads,
    cube_triangles,
    load_data_mesh,
    perturbed_icosphere,
    random_rotation,
    shuffled_vertices,
    subdivide,
    tetrahedron,
)
from hypothesis import given
from hypothesis import strategies as st
from oracles import fan_triangles, polyhedral_torus, prism_cylinder, tet_oracle

# --------------------------------------------------------------------------------------
# independent oracle: signed tetrahedra (apex, a, b, c) with the closed-form integrals
#   integral of 1 = det / 6, integral of r = V * (sum of corners) / 4,
#   integral of r_i r_j = V / 20 * (sum_k p_ki p_kj + S_i S_j), S = sum of corners
# (e.g. Tonon 2004), nothing of Mirtich's projections or Green's theorem.


def assert_matches_oracle(props, oracle, rtol=1e-10):
    V, com, inertia, area = oracle
    scale = np.abs(inertia).max()
    assert props.volume == pytest.approx(V, rel=rtol)
    assert props.area == pytest.approx(area, rel=rtol)
    extent = V ** (1 / 3)
    np.testing.assert_allclose(props.center_of_mass, com, rtol=0, atol=rtol * extent + 1e-300)
    np.testing.assert_allclose(props.inertia, inertia, rtol=0, atol=rtol * scale)


# --------------------------------------------------------------------------------------
# closed forms


@pytest.mark.parametrize("build", [cube_quads, cube_triangles])
def test_unit_cube(build):
    v, f = build()
    p = sq.mass_properties((v, f))
    assert p.volume == pytest.approx(1, rel=1e-14) and p.mass == p.volume
    assert p.area == pytest.approx(6, rel=1e-14)
    np.testing.assert_allclose(p.center_of_mass, 0.5, atol=1e-15)
    np.testing.assert_allclose(p.inertia, np.eye(3) / 6, atol=1e-15)
    np.testing.assert_allclose(p.surface_centroid, 0.5, atol=1e-15)
    assert not p.inverted and p.is_solid
    assert (p.boundary_edges, p.non_manifold_edges) == (0, 0)


@pytest.mark.parametrize("build", [cube_quads, cube_triangles])
def test_box_1x2x3_with_density(build):
    v, f = build()
    v = v * [1.0, 2.0, 3.0]
    p = sq.mass_properties((v, f))
    np.testing.assert_allclose(p.inertia, np.diag([6.5, 5.0, 2.5]), atol=1e-13)
    np.testing.assert_allclose(p.principal_moments, [2.5, 5.0, 6.5], rtol=1e-14)
    np.testing.assert_allclose(np.abs(p.principal_axes), np.eye(3)[::-1], atol=1e-14)
    q = sq.mass_properties((v, f), density=2.5)
    assert q.mass == pytest.approx(15.0) and q.volume == pytest.approx(6.0) and q.density == 2.5
    np.testing.assert_allclose(q.inertia, 2.5 * p.inertia, rtol=1e-14)


def test_unit_right_tetrahedron_sign_convention():
    """I = integral of (|r|^2 E - r r^T) dV about the COM: I_xx = 1/80 and I_xy = +1/480,
    i.e. the off-diagonal entries are minus the products of inertia (integral of x y dV
    about the COM is -1/480)."""
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64)
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    p = sq.mass_properties((v, f))
    assert p.volume == pytest.approx(1 / 6, rel=1e-14)
    np.testing.assert_allclose(p.center_of_mass, 0.25, atol=1e-15)
    expected = np.full((3, 3), 1 / 480) + np.eye(3) * (1 / 80 - 1 / 480)
    np.testing.assert_allclose(p.inertia, expected, atol=1e-16)
    # the product of inertia itself, by Monte Carlo-free arithmetic: 1/120 - V * (1/4)^2
    assert -p.inertia[0, 1] == pytest.approx(1 / 120 - (1 / 6) / 16, rel=1e-12)


def test_regular_tetrahedron():
    v, f = tetrahedron()  # edge a = 2 sqrt 2, centred at 0
    p = sq.mass_properties((v, f))
    a = 2 * np.sqrt(2)
    assert p.volume == pytest.approx(a**3 / (6 * np.sqrt(2)), rel=1e-14)
    np.testing.assert_allclose(p.center_of_mass, 0, atol=1e-15)
    np.testing.assert_allclose(p.inertia, np.eye(3) * p.mass * a**2 / 20, atol=1e-14)
    assert np.linalg.det(p.principal_axes) == pytest.approx(1)


@pytest.mark.parametrize(
    "shape", ["torus", "cylinder", "icosphere"], ids=["quad_torus", "prism_polygons", "icosphere"]
)
def test_against_tetrahedral_decomposition(shape):
    if shape == "torus":
        v, f = polyhedral_torus()
    elif shape == "cylinder":
        v, f = prism_cylinder()
    else:
        v, f = perturbed_icosphere(2)
    p = sq.mass_properties((v, f))
    assert_matches_oracle(p, tet_oracle(*fan_triangles(v, f)), rtol=1e-12)
    if shape == "cylinder":  # and the closed form of a prism
        n, r, h = 17, 1.5, 2.0
        assert p.volume == pytest.approx(0.5 * n * r * r * np.sin(2 * np.pi / n) * h, rel=1e-13)
        np.testing.assert_allclose(p.center_of_mass, [0, 0, 1.0], atol=1e-14)


def test_planar_quads_equal_their_triangulations():
    v, q = polyhedral_torus()
    a = sq.mass_properties((v, q))
    for split in ([0, 1, 2, 0, 2, 3], [0, 1, 3, 1, 2, 3]):
        t = q[:, split].reshape(-1, 3)
        b = sq.mass_properties((v, t))
        assert a.volume == pytest.approx(b.volume, rel=1e-13)
        np.testing.assert_allclose(a.inertia, b.inertia, atol=1e-13 * np.abs(b.inertia).max())
        np.testing.assert_allclose(a.center_of_mass, b.center_of_mass, atol=1e-14)


def test_nonplanar_quads_equal_their_centroid_fans():
    data = load_data_mesh("common3d/spot_quadrangulated.obj")
    faces = data.faces_list()
    p = sq.mass_properties(data.mesh())
    fv, ft = fan_triangles(data.vertices, faces)
    q = sq.mass_properties((fv, ft))
    assert p.volume == pytest.approx(q.volume, rel=1e-13)
    np.testing.assert_allclose(p.inertia, q.inertia, atol=1e-12 * np.abs(q.inertia).max())
    assert_matches_oracle(p, tet_oracle(fv, ft), rtol=1e-11)


# --------------------------------------------------------------------------------------
# rigid motions, far translations


@pytest.mark.parametrize("seed", [1, 2])
def test_rigid_motion(seed):
    v, f = polyhedral_torus()
    p = sq.mass_properties((v, f))
    R = random_rotation(seed)
    t = np.random.default_rng(seed).normal(size=3) * 10
    q = sq.mass_properties((v @ R.T + t, f))
    assert q.volume == pytest.approx(p.volume, rel=1e-12)
    np.testing.assert_allclose(q.center_of_mass, R @ p.center_of_mass + t, atol=1e-12)
    np.testing.assert_allclose(q.inertia, R @ p.inertia @ R.T, atol=1e-12 * np.abs(p.inertia).max())
    # parallel-axis theorem: about the origin, then back
    about_origin = q.inertia_about([0, 0, 0])
    d = q.center_of_mass
    np.testing.assert_allclose(
        about_origin, q.inertia + q.mass * (d @ d * np.eye(3) - np.outer(d, d)), rtol=1e-14
    )
    np.testing.assert_allclose(q.inertia_about(q.center_of_mass), q.inertia, atol=1e-15)


@pytest.mark.parametrize("offset", [1e6, -3e6])
def test_far_from_the_origin_keeps_relative_accuracy(offset):
    v, f = perturbed_icosphere(2)
    p = sq.mass_properties((v, f))
    shift = np.array([offset, -0.7 * offset, 0.3 * offset])
    q = sq.mass_properties((v + shift, f))
    # the translated coordinates are rounded to ~1e-10 (ulp of 1e6): that bounds the agreement
    assert q.volume == pytest.approx(p.volume, rel=1e-8)
    np.testing.assert_allclose(q.center_of_mass - shift, p.center_of_mass, atol=1e-8)
    np.testing.assert_allclose(q.inertia, p.inertia, atol=1e-8 * np.abs(p.inertia).max())


@given(seed=st.integers(0, 2**32 - 1), scale=st.floats(0.01, 100))
def test_invariances(seed, scale):
    """Relabelled vertices, shuffled faces and rotated face corners: same answer; uniform
    scale s: volume s^3, inertia s^5."""
    v, f = perturbed_icosphere(1, seed=seed % 7)
    rng = np.random.default_rng(seed)
    p = sq.mass_properties((v, f))
    perm = rng.permutation(len(v))
    inverse = np.argsort(perm)
    f2 = inverse[f][rng.permutation(len(f))]
    f2 = np.roll(f2, rng.integers(3), axis=1)
    q = sq.mass_properties((v[perm] * scale, f2))
    assert q.volume == pytest.approx(p.volume * scale**3, rel=1e-12)
    np.testing.assert_allclose(q.center_of_mass, p.center_of_mass * scale, atol=1e-12 * scale)
    np.testing.assert_allclose(
        q.inertia, p.inertia * scale**5, atol=1e-12 * scale**5 * np.abs(p.inertia).max()
    )


# --------------------------------------------------------------------------------------
# peers on the closed data meshes

CLOSED = [
    "libigl/bunny.off",
    "libigl/fandisk.off",
    "libigl/3holes.off",
    "libigl/fertility.off",
    "trimesh/torus.STL",
    "trimesh/fixed_top.ply",
    "trimesh/1002_tray_bottom.STL",
    "common3d/spot_quadrangulated.obj",
    "common3d/beast.obj",
    "cgal/double-torus-example.off",
    "trimesh/quadknot.obj",
]


@pytest.mark.parametrize("name", CLOSED)
def test_closed_data_meshes_against_peers(name):
    data = load_data_mesh(name)
    p = sq.mass_properties(data.mesh())
    fv, ft = fan_triangles(data.vertices, data.faces_list())
    oracle = tet_oracle(fv, ft)
    assert_matches_oracle(p, oracle, rtol=1e-9)
    trimesh = pytest.importorskip("trimesh")
    tm = trimesh.Trimesh(fv, ft, process=False)
    mp = tm.mass_properties
    assert p.volume == pytest.approx(abs(mp["volume"]), rel=1e-9)
    np.testing.assert_allclose(p.center_of_mass, mp["center_mass"], atol=1e-9 * p.volume ** (1 / 3))
    if mp["volume"] > 0:  # trimesh's inertia is garbage for inward meshes
        np.testing.assert_allclose(p.inertia, mp["inertia"], atol=1e-8 * np.abs(p.inertia).max())
    igl = pytest.importorskip("igl")
    m0, m1, m2 = igl.moments(fv, ft)
    assert p.volume == pytest.approx(abs(m0), rel=1e-9)
    np.testing.assert_allclose(p.center_of_mass, m1 / m0, atol=1e-9 * p.volume ** (1 / 3))
    if m0 > 0:
        np.testing.assert_allclose(p.inertia, m2, atol=1e-8 * np.abs(p.inertia).max())


# --------------------------------------------------------------------------------------
# orientation and closure


def test_inward_mesh_gives_positive_volume_and_says_inverted():
    v, f = perturbed_icosphere(2)
    p = sq.mass_properties((v, f))
    q = sq.mass_properties((v, f[:, ::-1]))
    assert q.inverted and not p.inverted
    assert q.volume == pytest.approx(p.volume, rel=1e-14) and q.volume > 0
    np.testing.assert_allclose(q.center_of_mass, p.center_of_mass, atol=1e-15)
    np.testing.assert_allclose(q.inertia, p.inertia, atol=1e-15)
    assert np.all(q.principal_moments > 0)


def test_open_mesh_raises_with_the_boundary_count():
    v, f = cube_triangles()
    with pytest.raises(sq.NotClosedError, match=r"mesh is not closed: 3 boundary edges;") as info:
        sq.mass_properties((v, f[1:]))  # one triangle missing
    assert isinstance(info.value, sq.InvalidInputError)
    vq, q = cube_quads()
    with pytest.raises(sq.NotClosedError, match=r"4 boundary edges"):
        sq.mass_properties((vq, q[1:]), closure="cycle")


def test_open_data_mesh_counts_and_the_option():
    data = load_data_mesh("common3d/stanford-bunny.obj")
    t = sq.topology(data.mesh())
    for closure in ("manifold", "cycle"):
        with pytest.raises(sq.NotClosedError, match=rf"\b{t.boundary_edges} boundary edges"):
            sq.mass_properties(data.mesh(), closure=closure)
    p = sq.mass_properties(data.mesh(), closure="none")
    assert not p.is_solid and p.volume > 0
    # An open surface bounds nothing: its "volume" depends on the origin and on the vector
    # field of the divergence theorem. Ours: the first vertex of the first face, and
    # Mirtich's field (x, 0, 0): V = sum over faces of (vector area)_x * (mean x).
    t = data.triangles
    p3 = data.vertices[t] - data.vertices[t[0, 0]]
    vector_area = 0.5 * np.cross(p3[:, 1] - p3[:, 0], p3[:, 2] - p3[:, 0])
    assert p.volume == pytest.approx(abs(np.sum(vector_area[:, 0] * p3[:, :, 0].mean(1))), rel=1e-9)


def test_non_manifold_edge():
    """Two cubes sharing an edge: refused by default, accepted by the fingerprint
    ("cycle"), where the integrals are exactly the two cubes'."""
    data = load_data_mesh("trimesh/shared.STL")
    with pytest.raises(sq.NotClosedError, match=r"1 non-manifold edge \(of 3 or more faces\)"):
        sq.mass_properties(data.mesh())
    p = sq.mass_properties(data.mesh(), closure="cycle")
    assert p.is_solid and p.boundary_edges is None
    assert_matches_oracle(p, tet_oracle(data.vertices, data.triangles), rtol=1e-12)
    q = sq.mass_properties(data.mesh(), closure="none")
    assert q.is_solid and q.volume == pytest.approx(p.volume, rel=1e-15)


def test_inconsistent_orientation_is_refused():
    data = load_data_mesh("trimesh/multibody.stl")
    for closure in ("manifold", "cycle"):
        with pytest.raises(sq.NotClosedError, match="inconsistent orientation"):
            sq.mass_properties(data.mesh(), closure=closure)
    assert not sq.mass_properties(data.mesh(), closure="none").is_solid


def test_joined_tetrahedra_duplicate_face():
    data = load_data_mesh("trimesh/joined_tetrahedra.obj")
    with pytest.raises(sq.NotClosedError, match="non-manifold"):
        sq.mass_properties(data.mesh())
    p = sq.mass_properties(data.mesh(), closure="cycle")
    assert_matches_oracle(p, tet_oracle(data.vertices, data.triangles), rtol=1e-12)


def test_fingerprint_catches_what_the_count_catches():
    """Remove one face, or flip one face, of many closed meshes: the cheap check refuses
    every time."""
    v, f = perturbed_icosphere(2)
    rng = np.random.default_rng(3)
    for i in rng.choice(len(f), 20, replace=False):
        with pytest.raises(sq.NotClosedError):
            sq.mass_properties((v, np.delete(f, i, axis=0)), closure="cycle")
        g = f.copy()
        g[i] = g[i, ::-1]
        with pytest.raises(sq.NotClosedError, match="inconsistent orientation"):
            sq.mass_properties((v, g), closure="cycle")
        assert not sq.mass_properties((v, g), closure="none").is_solid


def _exact_verdict(v, f):
    """The exact count's verdict (topology): closed, edge-manifold, consistently oriented."""
    t = sq.topology((v, f))
    return t.boundary_edges == 0 and t.non_manifold_edges == 0 and t.is_oriented


def _default_accepts(v, f):
    try:
        sq.mass_properties((v, f))
    except sq.NotClosedError:
        return False
    return True


def bipyramid(k=40):
    """Two apexes (vertices 0 and 1) over a k-gon: vertex 0 has k larger neighbours, more
    than the short-list path of the default check holds."""
    a = 2 * np.pi * np.arange(k) / k
    v = np.concatenate([[[0, 0, 1], [0, 0, -1]], np.stack([np.cos(a), np.sin(a), 0 * a], 1)])
    i = np.arange(k)
    top = np.stack([np.zeros(k, int), 2 + i, 2 + (i + 1) % k], 1)
    bottom = np.stack([np.ones(k, int), 2 + (i + 1) % k, 2 + i], 1)
    return v.astype(np.float64), np.concatenate([top, bottom]).astype(np.int64)


def test_default_check_agrees_with_the_exact_count():
    """The default closure check (fingerprint, then no directed edge used twice) against
    topology's exact edge count on random defects: removed, flipped, duplicated faces,
    a face with its reverse (balanced: only the duplicate scan sees it), whole copies,
    loops, on triangles, quads and a vertex of high degree."""
    rng = np.random.default_rng(11)
    v, f = perturbed_icosphere(2)
    vq, q = polyhedral_torus()
    vb, b = bipyramid()
    cases = []
    for verts, faces in ((v, f), (vq, q), (vb, b)):
        cases.append((verts, faces, True))
        cases.append((verts, np.concatenate([faces, faces]), False))  # balanced, doubled
        cases.append((verts, np.concatenate([faces, faces[:, ::-1]]), False))
        for i in rng.choice(len(faces), 6, replace=False):
            cases.append((verts, np.delete(faces, i, axis=0), False))
            g = faces.copy()
            g[i] = g[i, ::-1]
            cases.append((verts, g, False))
            cases.append((verts, np.concatenate([faces, faces[i : i + 1]]), False))
            cases.append((verts, np.concatenate([faces, faces[i : i + 1], faces[i : i + 1, ::-1]]), False))
    cases.append((vb, np.concatenate([b, b[:1], b[:1, ::-1]]), False))  # at the apex's long list
    a, c = f[0, 0], f[0, 1]
    cases.append((v, np.concatenate([f, [[a, a, c]]]), False))  # a loop (a, a): balanced
    for verts, faces, closed in cases:
        assert _exact_verdict(verts, faces) == closed
        assert _default_accepts(verts, faces) == closed
    for name, closed in (("trimesh/shared.STL", False), ("trimesh/joined_tetrahedra.obj", False),
                         ("trimesh/multibody.stl", False), ("libigl/fandisk.off", True)):
        data = load_data_mesh(name)
        assert _exact_verdict(data.vertices, data.triangles) == closed
        assert _default_accepts(data.vertices, data.triangles) == closed
        if not closed:  # the exact count names the edges
            with pytest.raises(sq.NotClosedError, match="non-manifold|inconsistent"):
                sq.mass_properties(data.mesh())
    p = sq.mass_properties((v, f))
    assert p.boundary_edges == 0 and p.non_manifold_edges == 0


def test_default_check_in_every_source_block_of_a_large_mesh():
    """The default check groups the edges by blocks of 4096 source vertices, on several
    workers: defects that only the duplicate scan sees (a face with its reverse, a loop),
    placed in the first, middle and last blocks, in subdivision's vertex order and
    shuffled, are refused with the exact count's numbers; the closed mesh is accepted."""
    v, f = subdivide(*perturbed_icosphere(6), 1)  # 327680 faces, 163842 vertices: 41 blocks
    for verts, faces in ((v, f), shuffled_vertices(v, f, seed=5)[:2]):
        p = sq.mass_properties((verts, faces))
        assert p.boundary_edges == 0 and p.non_manifold_edges == 0
        lowest = faces.min(axis=1)
        for i in (int(np.argmin(lowest)), int(np.argsort(lowest)[len(faces) // 2]),
                  int(np.argmax(lowest))):
            pair = np.concatenate([faces, faces[i : i + 1], faces[i : i + 1, ::-1]])
            assert not _exact_verdict(verts, pair)
            with pytest.raises(sq.NotClosedError,
                               match=r"mesh is not closed: 3 non-manifold edges \(of 3 or more faces\)"):
                sq.mass_properties((verts, pair))
            a, c = faces[i, 0], faces[i, 1]
            loop = np.concatenate([faces, [[a, a, c]]])  # balanced: h(a, a) = 0
            assert not _exact_verdict(verts, loop) and not _default_accepts(verts, loop)


def test_shuffled_vertex_order_gives_the_same_solid():
    """The vertex order changes where the rows sit in memory, not the answer."""
    v, f = subdivide(*perturbed_icosphere(6), 1)
    vs, fs, _ = shuffled_vertices(v, f, seed=2)
    p, q = sq.mass_properties((v, f)), sq.mass_properties((vs, fs))
    assert_matches_oracle(q, tet_oracle(v, f), rtol=1e-11)
    assert q.volume == pytest.approx(p.volume, rel=1e-13)
    np.testing.assert_allclose(q.inertia, p.inertia, rtol=0, atol=1e-13 * np.abs(p.inertia).max())


def test_default_check_on_a_cavity():
    """Two shells (one inward) are closed, manifold and oriented: the default accepts."""
    v, f = perturbed_icosphere(2, noise=0.0)
    V = np.concatenate([v, 0.5 * v])
    F = np.concatenate([f, f[:, ::-1] + len(v)])
    assert _exact_verdict(V, F) and _default_accepts(V, F)
    G = np.concatenate([F, F[:1] + 0])  # a duplicated face on the outer shell
    assert not _exact_verdict(V, G) and not _default_accepts(V, G)


# --------------------------------------------------------------------------------------
# components


def test_cavity_and_per_component():
    """A ball with a spherical cavity (inner shell wound inward): the union subtracts it."""
    v, f = perturbed_icosphere(2, noise=0.0)
    inner_v, inner_f = 0.5 * v + [0.1, 0, 0], f[:, ::-1] + len(v)
    V, F = np.concatenate([v, inner_v]), np.concatenate([f, inner_f])
    p = sq.mass_properties((V, F), per_component=True)
    outer, inner = p.components
    assert not outer.inverted and inner.inverted
    assert inner.volume == pytest.approx(outer.volume / 8, rel=1e-13)
    assert p.volume == pytest.approx(outer.volume - inner.volume, rel=1e-13)
    assert_matches_oracle(p, tet_oracle(V, F), rtol=1e-12)
    expected = (outer.center_of_mass * outer.volume - inner.center_of_mass * inner.volume) / p.volume
    np.testing.assert_allclose(p.center_of_mass, expected, atol=1e-14)
    np.testing.assert_allclose(
        p.inertia,
        outer.inertia_about(p.center_of_mass) - inner.inertia_about(p.center_of_mass),
        atol=1e-13,
    )
    assert sq.mass_properties((V, F)).components is None


@pytest.mark.parametrize("name", ["trimesh/box.STL", "trimesh/rabbit.obj"])
def test_components_of_data_meshes(name):
    data = load_data_mesh(name)
    mesh = data.mesh()
    p = sq.mass_properties(mesh, per_component=True)
    labels = sq.topology(mesh).face_components
    faces = data.faces_list()
    assert len(p.components) == labels.max() + 1
    signed = 0.0
    for c, props in enumerate(p.components):
        fv, ft = fan_triangles(data.vertices, [faces[i] for i in np.flatnonzero(labels == c)])
        oracle = tet_oracle(fv, ft)
        assert_matches_oracle(props, oracle, rtol=1e-9)
        signed += -props.volume if props.inverted else props.volume
    assert p.volume == pytest.approx(abs(signed), rel=1e-12)
    fv, ft = fan_triangles(data.vertices, faces)
    assert_matches_oracle(p, tet_oracle(fv, ft), rtol=1e-9)


# --------------------------------------------------------------------------------------
# record, threads, bad input


def test_record_is_frozen_and_read_only():
    p = sq.mass_properties(cube_quads())
    with pytest.raises(AttributeError):
        p.volume = 2.0  # type: ignore[misc]
    with pytest.raises(ValueError):
        p.center_of_mass[0] = 1.0
    np.testing.assert_allclose(
        p.principal_axes.T @ np.diag(p.principal_moments) @ p.principal_axes, p.inertia, atol=1e-15
    )


def test_threads_give_the_serial_answer():
    data = load_data_mesh("libigl/fandisk.off")
    mesh = data.mesh()
    serial = sq.mass_properties(mesh)
    with ThreadPoolExecutor(4) as pool:
        results = list(pool.map(lambda _: sq.mass_properties(mesh), range(8)))
    for r in results:
        assert r.volume == serial.volume
        np.testing.assert_array_equal(r.inertia, serial.inertia)


def test_large_mesh_runs_the_parallel_path_and_agrees():
    v, f = perturbed_icosphere(6)  # 81920 faces
    v, f = subdivide(v, f, 1)  # 327680 faces: several workers
    p = sq.mass_properties((v, f))
    assert_matches_oracle(p, tet_oracle(v, f), rtol=1e-11)


def test_bad_input():
    v, f = cube_triangles()
    with pytest.raises(sq.DegenerateInputError, match="no faces"):
        sq.mass_properties((v, np.zeros((0, 3), dtype=np.int64)))
    bad = v.copy()
    bad[3, 1] = np.nan
    with pytest.raises(sq.InvalidInputError, match=r"vertices\[3\] is not finite"):
        sq.mass_properties((bad, f))
    with pytest.raises(sq.InvalidInputError, match=r"shape \(n, 3\)"):
        sq.mass_properties((v[:, :2], f))
    with pytest.raises(sq.InvalidInputError, match=r"faces\[2\] refers to vertex 8"):
        g = f.copy()
        g[2, 1] = 8
        sq.mass_properties((v, g))
    for density in (0.0, -1.0, np.nan, np.inf):
        with pytest.raises(sq.InvalidInputError, match="density must be finite and > 0"):
            sq.mass_properties((v, f), density=density)
    with pytest.raises(sq.InvalidInputError, match="closure must be one of"):
        sq.mass_properties((v, f), closure="watertight")  # type: ignore[arg-type]
    with pytest.raises(sq.InvalidInputError, match="per_component must be a bool"):
        sq.mass_properties((v, f), per_component="yes")  # type: ignore[arg-type]
    # closed but flat: two copies of a triangle, opposite windings
    flat = (np.eye(3), [[0, 1, 2], [0, 2, 1]])
    with pytest.raises(sq.DegenerateInputError, match="encloses no volume"):
        sq.mass_properties(flat)
    with pytest.raises(sq.InvalidInputError, match="point must have shape"):
        sq.mass_properties((v, f)).inertia_about([0, 0])


def test_report_section():
    """`shapequery report` prints the mass properties and the centroid comparison, with
    numbers that agree with the tetrahedral oracle; an open mesh says it is no solid."""
    import re

    from conftest import data_path
    from oracles import run_cli

    data = load_data_mesh("libigl/bunny.off")
    out = run_cli("report", str(data_path("libigl/bunny.off")))
    assert out.returncode == 0, out.stderr
    V, com, _, _ = tet_oracle(data.vertices, data.triangles)
    volume = float(re.search(r"Mass properties.*\n  volume\s+(\S+)", out.stdout).group(1))
    assert volume == pytest.approx(V, rel=1e-9)
    row = re.search(r"volume \(method 4\)\s+\(([^)]*)\)", out.stdout).group(1)
    np.testing.assert_allclose([float(x) for x in row.split(",")], com, rtol=1e-5)
    for label in ("vertices (method 1)", "surface (method 2)", "bounding-box centre",
                  "Monte Carlo (method 3a)"):
        assert label in out.stdout
    scan = run_cli("report", str(data_path("common3d/stanford-bunny.obj")))
    assert scan.returncode == 0, scan.stderr
    assert "boundary edges" in scan.stdout and "NOT a solid's values" in scan.stdout


def test_thin_slab_is_a_solid():
    """A 1000 x 1000 x 1e-6 box (relative thickness 1e-9) is not "no volume"."""
    v, q = cube_quads()
    p = sq.mass_properties((v * [1000.0, 1000.0, 1e-6], q))
    assert p.volume == pytest.approx(1.0, rel=1e-9)
    np.testing.assert_allclose(p.center_of_mass, [500, 500, 5e-7], rtol=1e-9)
