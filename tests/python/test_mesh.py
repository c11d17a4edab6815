"""The Mesh model and the input contract shared by every query: accepted forms, no-copy
canonical input, immutability, canonical outputs, and the errors raised for bad input."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from conftest import POLYGON_QUERIES, QUERIES, cube_quads, cube_triangles, tetrahedron
from shapequery import _validate
from oracles import as_csr


def _mixed_mesh():
    """Cube with one quad split into two triangles: a polygon mesh of quads and triangles."""
    v, q = cube_quads()
    faces = [list(f) for f in q[1:]] + [[0, 1, 3], [0, 3, 2]]
    return v, faces


# --------------------------------------------------------------------------------------
# construction and properties


def test_triangle_array_gives_triangle_mesh():
    v, f = tetrahedron()
    m = sq.Mesh(v, f)
    assert m.is_triangle_mesh
    assert (m.n_vertices, m.n_faces) == (4, 4)
    np.testing.assert_array_equal(m.triangles, f)
    np.testing.assert_array_equal(m.faces, f)
    np.testing.assert_array_equal(m.indices, f.reshape(-1))
    np.testing.assert_array_equal(m.offsets, [0, 3, 6, 9, 12])
    np.testing.assert_array_equal(m.face_sizes, [3, 3, 3, 3])
    np.testing.assert_array_equal(m.vertices, v)
    assert m.offsets.dtype == m.indices.dtype == m.face_sizes.dtype == np.int64
    assert m.vertices.dtype == np.float64
    assert repr(m) == "Mesh(4 vertices, 4 faces, triangles)"


def test_quad_array_gives_polygon_mesh():
    v, q = cube_quads()
    m = sq.Mesh(v, q)
    assert not m.is_triangle_mesh
    assert m.n_faces == 6
    np.testing.assert_array_equal(m.offsets, np.arange(0, 25, 4))
    np.testing.assert_array_equal(m.indices, q.reshape(-1))
    np.testing.assert_array_equal(m.face_sizes, [4] * 6)
    assert [f.tolist() for f in m.faces] == q.tolist()
    with pytest.raises(sq.InvalidInputError, match="polygon faces"):
        _ = m.triangles


def test_ragged_list_and_csr_agree():
    v, faces = _mixed_mesh()
    m = sq.Mesh(v, faces)
    _, offsets, indices = as_csr(v, faces)
    c = sq.Mesh.from_csr(v, offsets, indices)
    for mesh in (m, c):
        assert not mesh.is_triangle_mesh
        np.testing.assert_array_equal(mesh.offsets, offsets)
        np.testing.assert_array_equal(mesh.indices, indices)
        np.testing.assert_array_equal(mesh.face_sizes, [4] * 5 + [3, 3])
        assert [f.tolist() for f in mesh.faces] == faces
    np.testing.assert_array_equal(sq.vertex_normals(m), sq.vertex_normals(c))


def test_list_of_triangles_and_csr_of_triangles_take_the_fast_path():
    v, f = cube_triangles()
    assert sq.Mesh(v.tolist(), f.tolist()).is_triangle_mesh
    _, offsets, indices = as_csr(v, f)
    m = sq.Mesh.from_csr(v, offsets, indices)
    assert m.is_triangle_mesh
    np.testing.assert_array_equal(m.triangles, f)


def test_from_trimesh_and_as_mesh():
    trimesh = pytest.importorskip("trimesh")
    v, f = tetrahedron()
    tm = trimesh.Trimesh(v, f, process=False)
    for mesh in (sq.Mesh.from_trimesh(tm), sq.as_mesh(tm), sq.as_mesh((v, f)), sq.as_mesh([v, f])):
        assert isinstance(mesh, sq.Mesh)
        np.testing.assert_array_equal(mesh.vertices, v)
        np.testing.assert_array_equal(mesh.triangles, f)
    m = sq.Mesh(v, f)
    assert sq.as_mesh(m) is m


@pytest.mark.parametrize("query", sorted(QUERIES))
def test_every_query_accepts_mesh_trimesh_and_pair(query):
    trimesh = pytest.importorskip("trimesh")
    v, f = cube_triangles()
    fn = QUERIES[query]
    expected = fn(sq.Mesh(v, f))
    for form in ((v, f), [v.tolist(), f.tolist()], trimesh.Trimesh(v, f, process=False)):
        np.testing.assert_array_equal(fn(form), expected)


@pytest.mark.parametrize("bad", [42, "mesh", None, (np.zeros((3, 3)),), {"vertices": 1}, object()])
def test_as_mesh_refuses_non_meshes(bad):
    with pytest.raises(sq.InvalidInputError, match=r"mesh must be a shapequery\.Mesh.*got "):
        sq.as_mesh(bad)


@pytest.mark.parametrize("query", sorted(QUERIES) + ["topology"])
def test_every_query_refuses_non_meshes(query):
    fn = sq.topology if query == "topology" else QUERIES[query]
    with pytest.raises(sq.InvalidInputError, match=r"mesh must be .*got int"):
        fn(42)
    with pytest.raises(sq.InvalidInputError, match=r"got str"):
        fn("bunny.off")


# --------------------------------------------------------------------------------------
# immutability and copies


def test_mesh_is_immutable():
    v, f = tetrahedron()
    m = sq.Mesh(v, f)
    for name in ("vertices", "faces", "n_faces", "_vertices", "anything"):
        with pytest.raises(AttributeError):
            setattr(m, name, None)
    for array in (m.vertices, m.indices, m.triangles, m.faces):
        assert not array.flags.writeable
        with pytest.raises(ValueError, match="read-only"):
            array[0] = 0
    # the caller's arrays keep their own flags
    assert v.flags.writeable and f.flags.writeable


def test_polygon_mesh_arrays_are_read_only():
    v, q = cube_quads()
    m = sq.Mesh(v, q)
    for array in (m.vertices, m.offsets, m.indices):
        assert not array.flags.writeable
        with pytest.raises(ValueError, match="read-only"):
            array[0] = 0


def test_canonical_input_is_not_converted_but_owned():
    v, f = tetrahedron()
    before, frozen = _validate.copies, _validate.frozen_copies
    m = sq.Mesh(v, f)
    assert _validate.copies == before
    # the mesh owns one copy of each (the caller can still write theirs)
    assert _validate.frozen_copies == frozen + 2
    assert not np.shares_memory(m.vertices, v) and not np.shares_memory(m.triangles, f)
    # a query on a canonical (vertices, faces) pair converts nothing either
    sq.vertex_normals((v, f))
    sq.topology((v, f))
    assert _validate.copies == before
    # a mesh over a mesh's (frozen) arrays shares them
    again = sq.Mesh(m.vertices, m.triangles)
    assert _validate.frozen_copies == frozen + 6
    assert np.shares_memory(again.vertices, m.vertices)
    assert np.shares_memory(again.triangles, m.triangles)


def test_canonical_csr_and_trimesh_input_is_not_copied():
    trimesh = pytest.importorskip("trimesh")
    v, q = cube_quads()
    _, offsets, indices = as_csr(v, q)
    before = _validate.copies
    m = sq.Mesh.from_csr(v, offsets, indices)
    assert not np.shares_memory(m.offsets, offsets) and not np.shares_memory(m.indices, indices)
    np.testing.assert_array_equal(m.offsets, offsets)
    np.testing.assert_array_equal(m.indices, indices)
    frozen = _validate.frozen_copies
    m = sq.Mesh(v, q)  # (m, 4) int64: reshaped, not converted; owned
    assert not np.shares_memory(m.indices, q)
    np.testing.assert_array_equal(m.indices, q.reshape(-1))
    assert _validate.frozen_copies == frozen + 3  # vertices, indices, offsets
    assert _validate.copies == before
    tv, tf = tetrahedron()
    tm = trimesh.Trimesh(tv, tf, process=False)
    before = _validate.copies
    m = sq.as_mesh(tm)
    assert _validate.copies == before
    assert not np.shares_memory(m.vertices, tm.vertices)
    np.testing.assert_array_equal(m.vertices, tm.vertices)


def test_read_only_canonical_input_is_owned_too():
    # a read-only flag alone does not protect memory: its owner can set it back
    v, f = tetrahedron()
    v.flags.writeable = False
    f.flags.writeable = False
    before = _validate.copies
    m = sq.Mesh(v, f)
    assert _validate.copies == before
    assert not np.shares_memory(m.vertices, v)
    v.flags.writeable = True
    v[:] = np.nan
    np.testing.assert_allclose(sq.angle_deficits(m), np.pi)


def test_mesh_arrays_cannot_be_made_writeable():
    v, f = tetrahedron()
    m = sq.Mesh(v, f)
    for array in (m.vertices, m.triangles, m.indices):
        with pytest.raises(ValueError, match="WRITEABLE"):
            array.flags.writeable = True
        base = array.base
        while isinstance(base, np.ndarray):  # the owner of the memory is no ndarray
            with pytest.raises(ValueError, match="WRITEABLE"):
                base.flags.writeable = True
            base = base.base
        assert not isinstance(base, np.ndarray)


def test_writing_the_callers_arrays_leaves_the_mesh_unchanged():
    v, f = tetrahedron()
    m = sq.Mesh(v, f)
    expected = sq.angle_deficits(m)
    v[:] = np.nan
    f[:] = -1
    np.testing.assert_array_equal(sq.angle_deficits(m), expected)
    np.testing.assert_array_equal(m.triangles, tetrahedron()[1])


def _flavours(v: np.ndarray, f: np.ndarray):
    """Non-canonical versions of the same (vertices, faces): name, vertices, faces, copies."""
    v_strided = np.zeros((len(v), 6))
    v_strided[:, ::2] = v
    f_strided = np.zeros((len(f), 2 * f.shape[1]), dtype=np.int64)
    f_strided[:, ::2] = f
    ro_v, ro_f = v.copy(), f.copy()
    ro_v.flags.writeable = ro_f.flags.writeable = False
    return [
        ("fortran", np.asfortranarray(v), np.asfortranarray(f), 2),
        ("strided", v_strided[:, ::2], f_strided[:, ::2], 2),
        ("read-only", ro_v, ro_f, 0),
        ("int32", v, f.astype(np.int32), 1),
        ("uint16", v, f.astype(np.uint16), 1),
        ("int-vertices", v.astype(np.int64), f, 1),
        ("lists", v.tolist(), f.tolist(), None),
    ]


@pytest.mark.parametrize("query", sorted(QUERIES))
@pytest.mark.parametrize("flavour", range(7), ids=[n for n, *_ in _flavours(*tetrahedron())])
def test_non_canonical_input_gives_canonical_results(query, flavour):
    # integer-valued coordinates, so int vertices are the same mesh
    v, f = cube_triangles(2.0)
    name, fv, ff, n_copies = _flavours(v, f)[flavour]
    expected = QUERIES[query](sq.Mesh(v, f))
    before = _validate.copies
    got = QUERIES[query]((fv, ff))
    if n_copies is not None:
        assert _validate.copies - before == n_copies, name
    np.testing.assert_array_equal(got, expected)


@pytest.mark.parametrize("query", sorted(POLYGON_QUERIES))
def test_non_canonical_polygon_input_gives_canonical_results(query):
    v, q = cube_quads(3.0)
    expected = POLYGON_QUERIES[query](sq.Mesh(v, q))
    _, offsets, indices = as_csr(v, q)
    forms = [
        sq.Mesh(np.asfortranarray(v), np.asfortranarray(q)),
        sq.Mesh(v.astype(np.float32), q.astype(np.int32)),
        sq.Mesh.from_csr(v, offsets.astype(np.int32), indices.astype(np.uint32)),
        sq.Mesh.from_csr(v.tolist(), offsets.tolist(), indices.tolist()),
        sq.Mesh.from_csr(v, offsets[::-1][::-1], np.repeat(indices, 2)[::2]),
    ]
    for form in forms:
        np.testing.assert_array_equal(POLYGON_QUERIES[query](form), expected)


@pytest.mark.parametrize("query", sorted(QUERIES))
def test_float32_input_equals_its_float64_value(query, fresh_rng):
    v = fresh_rng.normal(size=(40, 3)).astype(np.float32)
    f = np.array([fresh_rng.choice(40, 3, replace=False) for _ in range(60)], dtype=np.int64)
    before = _validate.copies
    got = QUERIES[query]((v, f))
    assert _validate.copies - before == 1
    np.testing.assert_array_equal(got, QUERIES[query]((v.astype(np.float64), f)))


@pytest.mark.parametrize(
    ("query", "kind"),
    [(q, "triangles") for q in sorted(QUERIES)]
    + [(q, "polygons") for q in sorted(POLYGON_QUERIES)],
)
def test_outputs_are_canonical_fresh_arrays(query, kind):
    v, f = cube_triangles() if kind == "triangles" else cube_quads()
    m = sq.Mesh(v, f)
    out = QUERIES[query](m)
    expected_dtype = np.int64 if query.startswith("topology") else np.float64
    assert out.dtype == expected_dtype
    assert out.flags.c_contiguous
    # a bare array is the caller's to change; a record's field is a read-only view of it
    assert out.flags.writeable == (not query.startswith("topology"))
    assert not np.shares_memory(out, m.vertices) and not np.shares_memory(out, m.indices)
    rows = m.n_faces if query.startswith(("face", "topology")) else m.n_vertices
    assert out.shape[0] == rows
    # two calls give two independent arrays
    again = QUERIES[query](m)
    assert not np.shares_memory(out, again)


# --------------------------------------------------------------------------------------
# empty meshes


EMPTY_FORMS = {
    "int-array": lambda: (np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)),
    "quad-array": lambda: (np.zeros((0, 3)), np.zeros((0, 4), dtype=np.int64)),
    "flat-array": lambda: (np.zeros((0, 3)), np.zeros(0, dtype=np.int64)),
    "csr": lambda: sq.Mesh.from_csr(np.zeros((0, 3)), [0], []),
    "empty-list": lambda: (np.zeros((0, 3)), []),
}


@pytest.mark.parametrize("form", list(EMPTY_FORMS))
def test_empty_mesh(form):
    mesh = EMPTY_FORMS[form]()
    m = sq.as_mesh(mesh)
    assert (m.n_vertices, m.n_faces) == (0, 0)
    t = sq.topology(m)
    counts = [
        t.vertices,
        t.edges,
        t.faces,
        t.euler_characteristic,
        t.components,
        t.edge_connected_components,
        t.boundary_edges,
        t.boundary_loops,
        t.non_manifold_edges,
        t.non_manifold_vertices,
        t.unreferenced_vertices,
    ]
    assert counts == [0] * 11
    assert not t.is_closed
    assert t.face_components.shape == (0,) and t.face_components.dtype == np.int64
    assert sq.face_normals(m).shape == (0, 3)
    assert sq.face_areas(m).shape == (0,)
    for w in ("angle", "uniform", "area", "area_per_vertex"):
        assert sq.vertex_normals(m, weighting=w).shape == (0, 3)
    assert sq.angle_deficits(m).shape == (0,)
    assert sq.vertex_areas(m, area="barycentric").shape == (0,)
    assert sq.gaussian_curvature(m, area="barycentric").shape == (0,)


def test_vertices_without_faces():
    v = np.arange(15.0).reshape(5, 3)
    m = sq.Mesh(v, np.zeros((0, 3), dtype=np.int64))
    t = sq.topology(m)
    assert (t.vertices, t.unreferenced_vertices, t.euler_characteristic) == (0, 5, 0)
    np.testing.assert_array_equal(sq.vertex_normals(m), np.zeros((5, 3)))
    np.testing.assert_array_equal(sq.angle_deficits(m), np.zeros(5))
    np.testing.assert_array_equal(sq.vertex_areas(m), np.zeros(5))
    assert np.isnan(sq.gaussian_curvature(m)).all()


# --------------------------------------------------------------------------------------
# bad input: one case per row, each naming the argument and the offending element

V4 = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64)
F4 = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]], dtype=np.int64)


def _with(row, value):
    v = V4.copy()
    v[row] = value
    return v


BAD_MESHES = {
    "vertices (n, 2)": (V4[:, :2], F4, r"vertices must have shape \(n, 3\), got \(4, 2\)"),
    "vertices 1-d": (V4.reshape(-1), F4, r"vertices must have shape \(n, 3\), got \(12,\)"),
    "vertices 3-d": (V4[None], F4, r"vertices must have shape \(n, 3\), got \(1, 4, 3\)"),
    "vertices strings": (V4.astype(str), F4, r"vertices must be a real array, got dtype <U"),
    "vertices complex": (V4 + 0j, F4, r"vertices must be a real array, got dtype complex128"),
    "vertices ragged": ([[0, 0, 0], [1, 0]], F4, r"vertices must be a real array"),
    "vertices None": (None, F4, r"vertices must be a real array"),
    "vertex NaN": (
        _with(row=2, value=[0, np.nan, 0]),
        F4,
        r"vertices\[2\] is not finite: \(0, nan, 0\)",
    ),
    "vertex inf": (
        _with(row=3, value=[np.inf, 0, 1]),
        F4,
        r"vertices\[3\] is not finite: \(inf, 0, 1\)",
    ),
    "vertex -inf": (_with(row=1, value=[1, 0, -np.inf]), F4, r"vertices\[1\] is not finite"),
    "faces float": (V4, F4.astype(np.float64), r"faces must have an integer dtype, got float64"),
    "faces float list": (V4, [[0.0, 1.0, 2.0]], r"faces must have an integer dtype, got float64"),
    "faces bool": (V4, np.ones((2, 3), dtype=bool), r"faces must have an integer dtype, got bool"),
    "faces strings": (V4, [["0", "1", "2"]], r"faces must have an integer dtype, got <U1"),
    "faces (m, 2)": (V4, F4[:, :2], r"faces\[0\] has 2 vertices; a face needs at least 3"),
    "faces 1-d": (V4, np.array([0, 1, 2]), r"faces must have shape \(m, k\) with k >= 3"),
    "faces 3-d": (V4, F4[None], r"faces must have shape \(m, k\) with k >= 3, got \(1, 4, 3\)"),
    "faces int": (V4, 7, r"faces must be an \(m, 3\) integer array .* got int"),
    "faces str": (V4, "0 1 2", r"faces must be an \(m, 3\) integer array .* got str"),
    "faces None": (V4, None, r"faces must be an \(m, 3\) integer array .* got NoneType"),
    "face None": (
        V4,
        [[0, 1, 2], None],
        r"faces\[1\] must be a sequence of vertex indices, got NoneType",
    ),
    "face int": (
        V4,
        [[0, 1, 2], 3, [1, 2, 3]],
        r"faces\[1\] must be a sequence of vertex indices, got int",
    ),
    "2-vertex face in list": (
        V4,
        [[0, 1, 2], [1, 2]],
        r"faces\[1\] has 2 vertices; a face needs at least 3",
    ),
    "index out of range": (
        V4,
        [[0, 1, 2], [0, 3, 4]],
        r"faces\[1\] refers to vertex 4, outside \[0, 4\)",
    ),
    "index far out of range": (
        V4,
        [[0, 1, 2], [1, 2, 3], [2**40, 0, 1]],
        r"faces\[2\] refers to vertex 1099511627776",
    ),
    "negative index": (V4, [[0, 1, 2], [0, -1, 2]], r"faces\[1\] has a negative vertex index -1"),
    "polygon out of range": (
        V4,
        [[0, 1, 2], [0, 1, 2, 3, 9]],
        r"faces\[1\] refers to vertex 9, outside \[0, 4\)",
    ),
    "polygon negative": (
        V4,
        [[0, 1, 2, 3], [3, 2, -5]],
        r"faces\[1\] has a negative vertex index -5",
    ),
    "uint64 too large": (
        V4,
        np.array([[0, 1, 2**63]], dtype=np.uint64),
        r"faces has an index too large for int64 at flat position 2",
    ),
    "faces object array": (
        V4,
        np.array([[0, 1, 2], [0, 1]], dtype=object),
        r"faces\[1\] has 2 vertices",
    ),
    "face strings in list": (V4, [[0, 1, 2], [0, 1, "x"]], r"faces must have an integer dtype"),
    "empty face in list": (
        V4,
        [[0, 1, 2, 3], []],
        r"faces\[1\] has 0 vertices; a face needs at least 3",
    ),
    "nested garbage": (V4, [[0, 1, 2], [0, [1, 2], 3]], r"faces must hold integer vertex indices"),
    "string face": (V4, [[0, 1, 2], "abc"], r"faces must hold integer vertex indices"),
    "ragged nested garbage": (
        V4,
        [[0, 1, 2], [0, [1, 2], 3, 4]],
        r"faces\[1\] must be a sequence of vertex indices",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD_MESHES))
def test_bad_mesh_input(case):
    vertices, faces, message = BAD_MESHES[case]
    with pytest.raises(sq.InvalidInputError, match=message):
        sq.Mesh(vertices, faces)
    # the queries refuse it the same way when handed the pair
    with pytest.raises(sq.InvalidInputError, match=message):
        sq.face_normals((vertices, faces))


def test_two_dimensional_face_in_a_ragged_list():
    with pytest.raises(sq.InvalidInputError, match=r"faces\[1\] must be a flat sequence"):
        sq.Mesh(np.zeros((8, 3)), [[0, 1, 2, 3], [[0, 1], [2, 3], [1, 2]]])


def test_error_classes():
    assert issubclass(sq.InvalidInputError, ValueError)
    assert issubclass(sq.InvalidInputError, sq.ShapeQueryError)
    assert issubclass(sq.NotSupportedError, sq.ShapeQueryError)
    assert issubclass(sq.DegenerateInputError, sq.InvalidInputError)


_IDX6 = np.arange(6, dtype=np.int64)
BAD_CSR = {
    "offsets not from 0": ([1, 4, 6], _IDX6, r"offsets\[0\] must be 0, got 1"),
    # all faces of size 3: the triangle fast path must still check offsets[0]
    "offsets not from 0, triangles": ([3, 6], _IDX6, r"offsets\[0\] must be 0, got 3"),
    "offsets decrease": (
        [0, 4, 3, 6],
        _IDX6,
        r"faces\[1\] has 0 vertices; a face needs at least 3 \(offsets decrease at 2\)",
    ),
    "offsets short face": (
        [0, 3, 5, 6],
        _IDX6,
        r"faces\[1\] has 2 vertices; a face needs at least 3",
    ),
    "offsets last too large": (
        [0, 3, 7],
        _IDX6,
        r"offsets\[-1\] must equal len\(indices\) = 6, got 7",
    ),
    "offsets last too small": (
        [0, 3],
        _IDX6,
        r"offsets\[-1\] must equal len\(indices\) = 6, got 3",
    ),
    "offsets empty": ([], _IDX6, r"offsets must have shape \(m \+ 1,\), got \(0,\)"),
    "offsets 2-d": ([[0, 3, 6]], _IDX6, r"offsets must be 1-dimensional"),
    "offsets float": ([0.0, 3.0, 6.0], _IDX6, r"offsets must have an integer dtype, got float64"),
    "indices float": (
        [0, 3, 6],
        _IDX6.astype(float),
        r"indices must have an integer dtype, got float64",
    ),
    "indices bool": (
        [0, 3],
        np.ones(3, dtype=bool),
        r"indices must have an integer dtype, got bool",
    ),
    "indices 2-d": ([0, 3, 6], _IDX6.reshape(2, 3), r"indices must be 1-dimensional"),
    "indices out of range": (
        [0, 3, 6],
        np.array([0, 1, 2, 3, 4, 6]),
        r"faces\[1\] refers to vertex 6, outside \[0, 6\)",
    ),
    "indices negative": (
        [0, 3, 6],
        np.array([0, 1, 2, 3, -4, 5]),
        r"faces\[1\] has a negative vertex index -4",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD_CSR))
def test_bad_csr_input(case):
    offsets, indices, message = BAD_CSR[case]
    vertices = np.arange(18.0).reshape(6, 3)
    with pytest.raises(sq.InvalidInputError, match=message):
        sq.Mesh.from_csr(vertices, offsets, indices)


def test_from_csr_checks_vertices():
    v = np.ones((3, 3))
    v[1, 2] = np.nan
    with pytest.raises(sq.InvalidInputError, match=r"vertices\[1\] is not finite"):
        sq.Mesh.from_csr(v, [0, 3], [0, 1, 2])


def test_from_trimesh_refuses_objects_without_faces():
    with pytest.raises(
        sq.InvalidInputError, match=r"mesh must have \.vertices and \.faces, got int"
    ):
        sq.Mesh.from_trimesh(3)
