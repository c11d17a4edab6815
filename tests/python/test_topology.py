"""topology: closed forms, hand-built cases, the data directory's MANIFEST, numpy/scipy
oracles of every documented definition, trimesh and libigl, and relabelling invariance."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import shapequery as sq
from conftest import cube_quads, data_files, load_data_mesh, perturbed_icosphere
from hypothesis import given
from hypothesis import strategies as st
from oracles import reference_genus, reference_topology

COUNTS = [
    "vertices",
    "edges",
    "faces",
    "euler_characteristic",
    "components",
    "edge_connected_components",
    "boundary_edges",
    "boundary_loops",
    "non_manifold_edges",
    "non_manifold_vertices",
    "unreferenced_vertices",
    "is_closed",
    "is_edge_manifold",
    "is_vertex_manifold",
    "is_oriented",
    "genus",
]


def _summary(t: sq.Topology) -> dict:
    return {k: getattr(t, k) for k in COUNTS}


def _partition(labels: np.ndarray) -> np.ndarray:
    """Labels renumbered in order of first appearance: equal iff the partitions are."""
    _, first, inverse = np.unique(labels, return_index=True, return_inverse=True)
    order = np.argsort(np.argsort(first))
    return order[inverse]


# --------------------------------------------------------------------------------------
# closed forms and hand-built meshes

PLATONIC_COUNTS = {
    "tetrahedron": (4, 6, 4),
    "cube_quads": (8, 12, 6),
    "cube_triangles": (8, 18, 12),
    "octahedron": (6, 12, 8),
    "icosahedron": (12, 30, 20),
}


def test_platonic_solids(platonic):
    name, v, f, _ = platonic
    t = sq.topology((v, f))
    assert (t.vertices, t.edges, t.faces) == PLATONIC_COUNTS[name]
    assert t.euler_characteristic == 2 and t.genus == 0
    assert t.is_closed and t.is_oriented and t.is_manifold
    assert (t.components, t.edge_connected_components, t.boundary_edges, t.boundary_loops) == (
        1,
        1,
        0,
        0,
    )
    np.testing.assert_array_equal(t.face_components, 0)


def test_torus_primitive():
    t = sq.topology(sq.primitives.torus())
    assert (t.vertices, t.edges, t.faces) == (1152, 2304, 1152)
    assert t.euler_characteristic == 0 and t.genus == 1
    assert t.is_closed and t.is_oriented and t.is_manifold
    t = sq.topology(sq.primitives.torus(major_segments=5, minor_segments=3))
    assert (t.euler_characteristic, t.genus, t.is_closed) == (0, 1, True)


@pytest.mark.parametrize("n", [0, 2])
def test_icosphere_primitive(n):
    t = sq.topology(sq.primitives.icosphere(n))
    assert (t.vertices, t.faces) == (10 * 4**n + 2, 20 * 4**n)
    assert (t.euler_characteristic, t.genus, t.is_closed, t.is_oriented) == (2, 0, True, True)


def test_flipping_one_face_breaks_orientation():
    v, f = perturbed_icosphere(1)
    flipped = f.copy()
    flipped[5] = flipped[5, ::-1]
    t = sq.topology((v, flipped))
    assert not t.is_oriented and t.genus is None
    assert t.is_closed and t.is_manifold and t.euler_characteristic == 2
    t = sq.topology((v, np.ascontiguousarray(f[:, ::-1])))  # all flipped: consistent again
    assert t.is_oriented and t.genus == 0


def test_single_polygon():
    v = np.array(
        [[0, 0, 0], [2, 0, 0], [2, 1, 0], [1, 1, 0], [1, 2, 0], [0, 2, 0]], dtype=np.float64
    )
    t = sq.topology((v, [[0, 1, 2, 3, 4, 5]]))
    assert (t.vertices, t.edges, t.faces, t.euler_characteristic) == (6, 6, 1, 1)
    assert (t.boundary_edges, t.boundary_loops, t.genus, t.is_closed) == (6, 1, 0, False)


def test_bowtie_has_a_non_manifold_vertex():
    # two triangles sharing only vertex 0
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [-1, 0, 0], [-1, -1, 0]], dtype=np.float64)
    t = sq.topology((v, [[0, 1, 2], [0, 3, 4]]))
    assert (t.components, t.edge_connected_components) == (1, 2)
    assert (t.non_manifold_vertices, t.is_vertex_manifold, t.is_edge_manifold) == (1, False, True)
    assert t.genus is None and t.boundary_loops == 1  # one figure-eight boundary graph
    assert t.euler_characteristic == 5 - 6 + 2


def test_three_faces_on_one_edge():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 1], [0, -1, -1]], dtype=np.float64)
    t = sq.topology((v, [[0, 1, 2], [0, 1, 3], [0, 1, 4]]))
    assert (t.edges, t.non_manifold_edges, t.boundary_edges) == (7, 1, 6)
    assert not t.is_edge_manifold and not t.is_closed and t.genus is None
    assert not t.is_oriented  # (0 -> 1) is used by all three
    assert t.euler_characteristic == 1


def test_annulus_and_moebius_strip():
    n = 12
    angles = 2 * np.pi * np.arange(n) / n
    ring = np.c_[np.cos(angles), np.sin(angles), np.zeros(n)]
    v = np.vstack([ring, 2 * ring])
    annulus = [[i, (i + 1) % n, n + (i + 1) % n, n + i] for i in range(n)]
    t = sq.topology((v, annulus))
    assert (t.euler_characteristic, t.boundary_loops, t.genus, t.is_oriented) == (0, 2, 0, True)
    # Moebius: the last quad joins the inner ring to the outer one crosswise
    moebius = [[i, i + 1, n + i + 1, n + i] for i in range(n - 1)] + [[n - 1, n, 0, 2 * n - 1]]
    t = sq.topology((v, moebius))
    assert (t.euler_characteristic, t.boundary_loops, t.is_manifold) == (0, 1, True)
    assert not t.is_oriented and t.genus is None
    assert t.boundary_edges == 2 * n


def test_repeated_consecutive_vertex_gives_an_edge_to_itself():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float64)
    t = sq.topology((v, [[0, 0, 1, 2]]))
    assert (t.vertices, t.edges, t.faces, t.euler_characteristic) == (3, 4, 1, 0)


def test_unreferenced_vertices_are_counted_apart():
    v, f = perturbed_icosphere(1)
    v = np.vstack([v, np.ones((3, 3))])
    t = sq.topology((v, f))
    assert (t.unreferenced_vertices, t.vertices, t.euler_characteristic) == (3, len(v) - 3, 2)


def test_face_components_are_numbered_by_first_vertex():
    v, f = perturbed_icosphere(0)
    k = len(v)
    # three copies of the icosahedron, the last one using the lowest vertex indices
    v3 = np.vstack([v, v + 3, v + 6])
    faces = np.vstack([f + k, f + 2 * k, f])
    t = sq.topology((v3, faces))
    assert t.components == 3
    np.testing.assert_array_equal(t.face_components, np.repeat([1, 2, 0], len(f)))


def test_topology_record_is_frozen():
    t = sq.topology(cube_quads())
    with pytest.raises(dataclasses.FrozenInstanceError):
        t.genus = 3
    assert t.is_manifold == (t.is_edge_manifold and t.is_vertex_manifold)
    assert t.face_components.dtype == np.int64


# --------------------------------------------------------------------------------------
# the data directory: MANIFEST.md and the numpy oracles

# From MANIFEST.md ("Categories" and the per-file "exercises" column).
MANIFEST = {
    "libigl/bunny.off": {"genus": 0, "is_closed": True},
    "libigl/fandisk.off": {"genus": 0, "is_closed": True},
    "libigl/armadillo.obj": {"genus": 0, "is_closed": True},
    "common3d/spot_quadrangulated.obj": {"genus": 0, "is_closed": True},
    "common3d/beast.obj": {"genus": 0, "is_closed": True},
    "trimesh/torus.STL": {"genus": 1, "is_closed": True},
    "trimesh/quadknot.obj": {"genus": 1, "is_closed": True},
    "cgal/double-torus-example.off": {"genus": 2, "is_closed": True},
    "libigl/3holes.off": {"genus": 3, "is_closed": True},
    "libigl/fertility.off": {"genus": 4, "is_closed": True},
    "trimesh/fixed_top.ply": {"genus": 7, "is_closed": True},
    "trimesh/1002_tray_bottom.STL": {"genus": 23, "is_closed": True},
    "common3d/stanford-bunny.obj": {
        "boundary_loops": 5,
        "is_closed": False,
        "unreferenced_vertices": 35947 - 34834,
    },
    "libigl/halftunnel.off": {"boundary_loops": 3, "is_closed": False},
    "trimesh/target.obj": {"boundary_loops": 6, "is_closed": False},
    "trimesh/capsule.obj": {"is_closed": False},
    "cgal/fused_vertices.off": {"is_closed": False, "is_vertex_manifold": False},
    "trimesh/box.STL": {"components": 10, "is_closed": True},
    "trimesh/rabbit.obj": {"components": 9, "is_closed": True},
    "trimesh/multibody.stl": {"components": 2, "is_closed": True, "is_oriented": False},
    "trimesh/cycloidal.ply": {
        "components": 100,
        "is_edge_manifold": False,
        "is_vertex_manifold": False,
    },
    "libigl/truck.obj": {
        "components": 50,
        "is_edge_manifold": False,
        "is_vertex_manifold": False,
        "is_oriented": False,
    },
    "common3d/ogre.obj": {"components": 44},
    "cgal/non_manifold_face_graph.off": {
        "components": 3,
        "is_edge_manifold": True,
        "is_vertex_manifold": True,
    },
    "trimesh/wallhole.obj": {
        "components": 13,
        "boundary_loops": 13,
        "edge_connected_components": 13,
    },
    "trimesh/joined_tetrahedra.obj": {"is_edge_manifold": False},
    "trimesh/shared.STL": {"non_manifold_edges": 1},
    "common3d/cow.obj": {"is_closed": True, "is_vertex_manifold": False, "genus": None},
}


@pytest.mark.parametrize("name", sorted(MANIFEST))
def test_manifest(name):
    t = sq.topology(load_data_mesh(name).mesh())
    for key, expected in MANIFEST[name].items():
        assert getattr(t, key) == expected, key


@pytest.mark.parametrize("name", data_files())
def test_data_meshes_match_the_numpy_oracles(name):
    d = load_data_mesh(name)
    t = sq.topology(d.mesh())
    ref = reference_topology(d.offsets, d.indices, len(d.vertices))
    got = _summary(t)
    for key, expected in ref.items():
        if not key.startswith("_"):
            assert got[key] == expected, key
    np.testing.assert_array_equal(_partition(t.face_components), _partition(ref["_face_label"]))
    # labels count components in order of their lowest vertex index
    assert t.face_components.max(initial=-1) == t.components - 1
    lowest = np.full(t.components, len(d.vertices))
    np.minimum.at(lowest, np.repeat(t.face_components, np.diff(d.offsets)), d.indices)
    assert (np.diff(lowest) > 0).all()
    if t.genus is not None:
        assert t.genus == reference_genus(d.offsets, d.indices, len(d.vertices), ref)
    assert t.genus is None or (t.is_manifold and t.is_oriented)
    if t.is_manifold and t.is_oriented:
        assert t.genus is not None


# the data files made of triangles only (MANIFEST.md, column F); libigl and trimesh take
# triangles, the polygon files are checked by test_data_meshes_match_the_numpy_oracles
TRIANGLE_FILES = [
    "trimesh/torus.STL",
    "trimesh/1002_tray_bottom.STL",
    "trimesh/fixed_top.ply",
    "trimesh/box.STL",
    "trimesh/cycloidal.ply",
    "trimesh/joined_tetrahedra.obj",
    "trimesh/shared.STL",
    "trimesh/multibody.stl",
    "trimesh/capsule.obj",
    "libigl/bunny.off",
    "libigl/fandisk.off",
    "libigl/armadillo.obj",
    "libigl/3holes.off",
    "libigl/fertility.off",
    "libigl/truck.obj",
    "common3d/stanford-bunny.obj",
    "common3d/cow.obj",
    "common3d/ogre.obj",
    "cgal/fused_vertices.off",
]


@pytest.mark.parametrize("name", TRIANGLE_FILES)
def test_triangle_data_meshes_match_libigl_and_trimesh(name):
    igl = pytest.importorskip("igl")
    trimesh = pytest.importorskip("trimesh")
    d = load_data_mesh(name)
    f = d.triangles
    t = sq.topology(d.mesh())
    used = np.zeros(len(d.vertices), dtype=bool)
    used[f.ravel()] = True
    # libigl counts every vertex of V in chi, trimesh only referenced ones (like shapequery)
    assert igl.euler_characteristic(f) - t.unreferenced_vertices == t.euler_characteristic
    tm = trimesh.Trimesh(d.vertices, f, process=False)
    assert tm.euler_number == t.euler_characteristic
    assert tm.is_watertight == t.is_closed
    assert igl.is_edge_manifold(f)[0] == t.is_edge_manifold
    # libigl calls a vertex in no face non-manifold: count referenced ones only
    vertex_ok = igl.is_vertex_manifold(f)
    assert (~vertex_ok[used]).sum() == t.non_manifold_vertices
    n_facet, _ = igl.facet_components(f)
    assert n_facet == t.edge_connected_components
    assert len(np.unique(igl.vertex_components(f)[used])) == t.components
    if t.is_vertex_manifold:
        # libigl walks loops and splits them at pinched vertices; shapequery counts
        # components of the boundary graph: the same on vertex-manifold meshes
        assert len(igl.boundary_loop_all(f)) == t.boundary_loops
    if t.is_edge_manifold:
        # trimesh's face adjacency (and winding check) only sees edges of exactly two faces
        assert tm.is_winding_consistent == t.is_oriented
        groups = trimesh.graph.connected_components(
            tm.face_adjacency, nodes=np.arange(len(f)), min_len=1
        )
        assert len(groups) == t.edge_connected_components


# --------------------------------------------------------------------------------------
# relabelling


@given(st.integers(0, 2**32 - 1), st.sampled_from(["sphere", "open", "torus", "truck"]))
def test_relabelling_changes_nothing(seed, shape):
    rng = np.random.default_rng(seed)
    if shape == "torus":
        m = sq.primitives.torus(major_segments=8, minor_segments=5)
        v, faces = m.vertices, [list(f) for f in m.faces] + [[0, 1, 9]]
    elif shape == "truck":
        d = load_data_mesh("libigl/truck.obj")
        v, faces = d.vertices, list(d.triangles)
    else:
        v, f = perturbed_icosphere(1, seed=seed % 10)
        faces = list(f if shape == "sphere" else f[: len(f) // 3])
    t0 = sq.topology((v, faces))
    vp = rng.permutation(len(v))
    inverse = np.argsort(vp)
    fp = rng.permutation(len(faces))
    relabelled = [np.roll(inverse[np.asarray(faces[i])], int(rng.integers(0, 3))) for i in fp]
    t1 = sq.topology((v[vp], relabelled))
    assert _summary(t1) == _summary(t0)
    np.testing.assert_array_equal(
        _partition(t1.face_components), _partition(t0.face_components[fp])
    )


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: sq.primitives.torus(1.0, 1.5), r"0 < minor_radius < major_radius"),
        (lambda: sq.primitives.torus(1.0, 0.0), r"minor_radius must be finite and > 0, got 0.0"),
        (lambda: sq.primitives.torus(float("nan"), 0.4), r"major_radius must be finite and > 0, got nan"),
        (lambda: sq.primitives.torus(major_segments=2), r"major_segments must be an integer >= 3"),
        (lambda: sq.primitives.torus(minor_segments=4.5), r"minor_segments must be an integer"),
        (lambda: sq.primitives.icosphere(-1), r"subdivisions must be an integer >= 0, got -1"),
        (lambda: sq.primitives.icosphere(True), r"subdivisions must be an integer"),
        (lambda: sq.primitives.icosphere(2, radius=0.0), r"radius must be finite and > 0, got 0.0"),
        (lambda: sq.primitives.icosphere(2, radius=float("inf")), r"radius must be finite and > 0, got inf"),
    ],
)
def test_primitives_refuse_bad_parameters(call, message):
    with pytest.raises(sq.InvalidInputError, match=message):
        call()
