"""shapequery.load: OBJ, OFF, PLY and STL read as they are (python/shapequery/io/).

Oracles, each independent of the reader under test:
* MANIFEST.md of the shared test meshes: vertex and face counts, face-size histograms;
* a deliberately naive line-by-line parser written here (full arrays for every OBJ/OFF);
* trimesh (process=False, maintain_order=True) and meshio where they are known correct;
* small files written by the tests themselves (with numpy / struct).
"""

from __future__ import annotations

import collections
import re
import struct
import warnings
from pathlib import Path

import meshio
import meshio.obj
import meshio.off
import meshio.ply
import numpy as np
import pytest
import shapequery as sq
from conftest import DATA_DIRS, OUTSIDE_DIR, VENDORED_DIR, data_path
from shapequery import InvalidInputError

# From MANIFEST.md (checked against it by test_expected_matches_manifest):
# file -> (V, F, face-size histogram). STL: V after merging equal positions.
EXPECTED = {
    "trimesh/torus.STL": (4350, 8700, {3: 8700}),
    "trimesh/quadknot.obj": (1440, 1440, {4: 1440}),
    "trimesh/1002_tray_bottom.STL": (2216, 4520, {3: 4520}),
    "trimesh/fixed_top.ply": (2374, 4772, {3: 4772}),
    "trimesh/target.obj": (1715, 1660, {3: 2, 4: 1658}),
    "trimesh/box.STL": (4455, 8954, {3: 8954}),
    "trimesh/rabbit.obj": (644, 678, {3: 176, 4: 496, 16: 6}),
    "trimesh/cycloidal.ply": (21384, 43368, {3: 43368}),
    "trimesh/joined_tetrahedra.obj": (5, 8, {3: 8}),
    "trimesh/shared.STL": (14, 24, {3: 24}),
    "trimesh/multibody.stl": (20, 32, {3: 32}),
    "trimesh/wallhole.obj": (92, 13, {6: 9, 8: 2, 11: 2}),
    "trimesh/capsule.obj": (5252, 10200, {3: 10200}),
    "libigl/bunny.off": (3485, 6966, {3: 6966}),
    "libigl/fandisk.off": (7229, 14454, {3: 14454}),
    "libigl/armadillo.obj": (43243, 86482, {3: 86482}),
    "libigl/3holes.off": (3596, 7200, {3: 7200}),
    "libigl/fertility.off": (4494, 9000, {3: 9000}),
    "libigl/halftunnel.off": (831, 784, {4: 784}),
    "libigl/truck.obj": (2956, 4770, {3: 4770}),
    "common3d/spot_quadrangulated.obj": (2930, 2928, {4: 2928}),
    "common3d/beast.obj": (32311, 32364, {3: 124, 4: 32228, 5: 10, 6: 2}),
    "common3d/stanford-bunny.obj": (35947, 69451, {3: 69451}),
    "common3d/cow.obj": (2903, 5804, {3: 5804}),
    "common3d/ogre.obj": (62194, 124008, {3: 124008}),
    "cgal/double-torus-example.off": (231, 220, {4: 202, 5: 12, 6: 4, 7: 2}),
    "cgal/fused_vertices.off": (40, 45, {3: 45}),
    "cgal/non_manifold_face_graph.off": (24, 11, {3: 1, 4: 10}),
    "derived/milk.ply": (13704, 0, {}),
    "derived/table_scene_mug_finite.ply": (209280, 0, {}),
}
LARGE = {"derived/armadillo_sub2.ply": (691858, 1383712, {3: 1383712})}  # 33 MB: not loaded
MESH_SUFFIXES = (".obj", ".off", ".ply", ".stl")
TEXT_FILES = [f for f in EXPECTED if f.lower().endswith((".obj", ".off"))]
STL_FILES = [f for f in EXPECTED if f.lower().endswith(".stl")]


class MeshFolders:
    """``mesh_dir / name``: the vendored or else the outside copy of a data file."""

    def __truediv__(self, name: str) -> Path:
        return data_path(name)


@pytest.fixture(scope="session")
def mesh_dir() -> MeshFolders:
    return MeshFolders()


@pytest.fixture(scope="session")
def loaded(mesh_dir):
    """Load each shared mesh once per session."""
    cache: dict = {}

    def get(name: str) -> sq.Mesh:
        if name not in cache:
            cache[name] = sq.load(mesh_dir / name)
        return cache[name]

    return get


def histogram(mesh: sq.Mesh) -> dict:
    return dict(collections.Counter(mesh.face_sizes.tolist()))


def polygons(mesh: sq.Mesh) -> list:
    return np.split(np.asarray(mesh.indices), np.asarray(mesh.offsets)[1:-1])


def assert_mesh(mesh: sq.Mesh, vertices, faces) -> None:
    """``mesh`` has exactly these vertices and faces (a list of index lists), in order."""
    vertices = np.asarray(vertices, dtype=np.float64).reshape(-1, 3)
    np.testing.assert_array_equal(mesh.vertices, vertices)
    assert mesh.face_sizes.tolist() == [len(f) for f in faces]
    expected = np.array([i for f in faces for i in f], dtype=np.int64)
    np.testing.assert_array_equal(mesh.indices, expected)


def fan(mesh: sq.Mesh) -> np.ndarray:
    """Fan triangles of every face, each sorted, the rows sorted: a triangulation fingerprint."""
    tris = [[f[0], f[i], f[i + 1]] for f in polygons(mesh) for i in range(1, len(f) - 1)]
    return sort_triangles(np.array(tris))


def sort_triangles(triangles) -> np.ndarray:
    t = np.sort(np.asarray(triangles), axis=1)
    return t[np.lexsort(t.T[::-1])]


# ---------------------------------------------------------------- naive oracles


def naive_obj(path: Path) -> tuple:
    """A slow, obvious OBJ reader: v and f lines, backslash continuations, relative indices."""
    logical, pending = [], ""
    for line in path.read_text().splitlines():
        line = line.split("#")[0]
        if line.rstrip().endswith("\\"):
            pending += line.rstrip()[:-1] + " "
            continue
        logical.append(pending + line)
        pending = ""
    vertices, faces = [], []
    for line in logical:
        words = line.split()
        if words and words[0] == "v":
            vertices.append([float(w) for w in words[1:4]])
        elif words and words[0] == "f":
            ids = [int(w.split("/")[0]) for w in words[1:]]
            faces.append([i - 1 if i > 0 else len(vertices) + i for i in ids])
    return vertices, faces


def naive_off(path: Path) -> tuple:
    rows = [ln.split("#")[0].split() for ln in path.read_text().splitlines()]
    rows = [r for r in rows if r]
    if rows[0][0].endswith("OFF"):
        rows[0] = rows[0][1:] or rows.pop(1)
    nv, nf = int(rows[0][0]), int(rows[0][1])
    vertices = [[float(w) for w in r[:3]] for r in rows[1 : 1 + nv]]
    faces = [[int(w) for w in r[1 : 1 + int(r[0])]] for r in rows[1 + nv : 1 + nv + nf]]
    return vertices, faces


def quiet_trimesh(path: Path, **kwargs):
    trimesh = pytest.importorskip("trimesh")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return trimesh.load(path, force="mesh", **kwargs)


# ---------------------------------------------------------------- the shared meshes


def manifest_counts(folder: Path) -> dict:
    """file -> (V, F, face-size histogram) from the table of ``folder``'s MANIFEST.md."""
    found = {}
    for line in (folder / "MANIFEST.md").read_text().splitlines():
        cells = [c.strip() for c in line.split("|")]
        if len(cells) < 8 or not cells[1].lower().endswith(MESH_SUFFIXES):
            continue
        n_vertices = int(cells[5].split()[0])
        if cells[6] == "-":
            found[cells[1]] = (n_vertices, 0, {})
            continue
        n_faces, sizes = re.fullmatch(r"(\d+) \(([\d:,]+)\)", cells[6]).groups()
        hist = {int(k): int(v) for k, v in (kv.split(":") for kv in sizes.split(","))}
        found[cells[1]] = (n_vertices, int(n_faces), hist)
    return found


@pytest.mark.parametrize("folder", DATA_DIRS, ids=lambda d: d.parent.parent.name)
def test_expected_matches_manifest(folder):
    """The table above is each MANIFEST.md's, and each covers every mesh file in its folder;
    the vendored copies are the outside files byte for byte."""
    found = manifest_counts(folder)
    expected = {**EXPECTED, **LARGE}
    assert {name: expected.get(name) for name in found} == found
    if folder == OUTSIDE_DIR:
        assert found == expected
    on_disk = {
        p.relative_to(folder).as_posix()
        for p in folder.rglob("*")
        if p.suffix.lower() in MESH_SUFFIXES
    }
    assert on_disk == set(found)
    if folder == VENDORED_DIR and OUTSIDE_DIR.is_dir():
        for name in found:
            assert (folder / name).read_bytes() == (OUTSIDE_DIR / name).read_bytes(), name


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_counts_and_face_sizes(loaded, name):
    n_vertices, n_faces, hist = EXPECTED[name]
    mesh = loaded(name)
    assert (mesh.n_vertices, mesh.n_faces) == (n_vertices, n_faces)
    assert histogram(mesh) == hist
    assert mesh.vertices.dtype == np.float64 and mesh.vertices.shape == (n_vertices, 3)
    assert mesh.offsets.dtype == np.int64 and mesh.offsets[0] == 0
    assert mesh.indices.dtype == np.int64 and mesh.indices.size == sum(
        k * v for k, v in hist.items()
    )
    if n_faces:
        assert mesh.is_triangle_mesh == (set(hist) == {3})


@pytest.mark.parametrize("name", TEXT_FILES)
def test_text_formats_match_naive_parser(mesh_dir, loaded, name):
    """Every vertex and face, in the file's order and count (no merging, splitting, fans)."""
    reader = naive_obj if name.endswith(".obj") else naive_off
    vertices, faces = reader(mesh_dir / name)
    assert_mesh(loaded(name), vertices, faces)


def test_first_and_last_vertex_are_the_files(loaded):
    mesh = loaded("libigl/armadillo.obj")
    # first and last `v` lines of the file, as text
    np.testing.assert_array_equal(
        mesh.vertices[0], [-0.35444599999999998, 0.351858, 0.21984200000000001]
    )
    np.testing.assert_array_equal(
        mesh.vertices[-1], [0.10976900000000001, 0.36440600000000001, 0.16248499999999999]
    )
    off = loaded("cgal/double-torus-example.off")
    np.testing.assert_array_equal(off.vertices[0], [-0.955208, -0.407325, -0.787544])
    assert polygons(off)[-1].tolist() == [156, 165, 160, 157]


def test_point_cloud_ply(mesh_dir, loaded):
    mesh = loaded("derived/milk.ply")
    assert mesh.n_faces == 0 and mesh.offsets.tolist() == [0] and mesh.indices.size == 0
    raw = (mesh_dir / "derived/milk.ply").read_bytes()
    body = raw[raw.index(b"end_header\n") + len(b"end_header\n") :]
    np.testing.assert_array_equal(mesh.vertices, np.frombuffer(body, "<f4").reshape(-1, 3))
    np.testing.assert_array_equal(
        mesh.vertices, meshio.ply.read(mesh_dir / "derived/milk.ply").points
    )


# ---------------------------------------------------------------- polygons stay polygons


def test_wallhole_ngons_and_continuations(loaded):
    mesh = loaded("trimesh/wallhole.obj")  # Rhino: CRLF, `\` continuations, v/vt/vn entries
    assert mesh.face_sizes.tolist() == [8, 11, 8, 6, 6, 6, 11, 6, 6, 6, 6, 6, 6]
    faces = polygons(mesh)
    assert faces[0].tolist() == [7, 0, 4, 2, 5, 3, 6, 1]
    assert faces[1].tolist() == [13, 16, 17, 18, 10, 14, 11, 15, 9, 12, 8]
    assert faces[-1].tolist() == [91, 86, 88, 87, 89, 90]


def test_beast_pentagons_and_hexagons_in_file_order(loaded):
    mesh = loaded("common3d/beast.obj")
    sizes = mesh.face_sizes
    assert np.flatnonzero(sizes >= 5)[0] == 5984  # the `f` line at line 72261
    assert polygons(mesh)[5984].tolist() == [5933, 6320, 6321, 5934, 5562]
    assert (sizes == 5).sum() == 10 and (sizes == 6).sum() == 2


def test_rabbit_16gons(loaded):
    mesh = loaded("trimesh/rabbit.obj")
    assert (mesh.face_sizes == 16).sum() == 6
    assert polygons(mesh)[-1].tolist() == [641, 643, 640]  # "f 642//730 644//732 641//729"


@pytest.mark.parametrize("name", ["trimesh/target.obj", "libigl/truck.obj"])
def test_meshio_blocks_keep_face_order_for_simple_obj(mesh_dir, loaded, name):
    """meshio starts a new cell block at every change of face size, so its blocks, joined,
    are the file's face order (target.obj: 1620 quads, 1 tri, 1 quad, 1 tri, 37 quads)."""
    blocks = meshio.obj.read(mesh_dir / name).cells
    mesh = loaded(name)
    sizes = np.concatenate([np.full(len(b.data), b.data.shape[1]) for b in blocks])
    np.testing.assert_array_equal(sizes, mesh.face_sizes)
    np.testing.assert_array_equal(np.concatenate([b.data.ravel() for b in blocks]), mesh.indices)


# ---------------------------------------------------------------- library oracles

OBJ_WITHOUT_VT = [
    "libigl/truck.obj",
    "common3d/cow.obj",
    "trimesh/rabbit.obj",
    "trimesh/target.obj",
    "trimesh/joined_tetrahedra.obj",
]
TRIANGLE_OFF = [
    "libigl/bunny.off",
    "libigl/fandisk.off",
    "libigl/3holes.off",
    "libigl/fertility.off",
    "cgal/fused_vertices.off",
]


@pytest.mark.parametrize(
    "name",
    OBJ_WITHOUT_VT
    + TRIANGLE_OFF
    + ["libigl/halftunnel.off", "cgal/non_manifold_face_graph.off"]
    + ["trimesh/cycloidal.ply", "trimesh/fixed_top.ply"],
)
def test_matches_trimesh_unprocessed(mesh_dir, loaded, name):
    """trimesh keeps the vertices with process=False, maintain_order=True, but fans polygons."""
    theirs = quiet_trimesh(mesh_dir / name, process=False, maintain_order=True)
    mesh = loaded(name)
    np.testing.assert_array_equal(mesh.vertices, theirs.vertices)
    if mesh.is_triangle_mesh:
        np.testing.assert_array_equal(mesh.indices.reshape(-1, 3), theirs.faces)
    else:
        np.testing.assert_array_equal(fan(mesh), sort_triangles(theirs.faces))


@pytest.mark.parametrize("name", TRIANGLE_OFF)
def test_matches_meshio_off(mesh_dir, loaded, name):
    theirs = meshio.off.read(mesh_dir / name)
    mesh = loaded(name)
    np.testing.assert_array_equal(mesh.vertices, theirs.points)
    np.testing.assert_array_equal(mesh.indices.reshape(-1, 3), theirs.cells[0].data)


@pytest.mark.parametrize("name", STL_FILES)
def test_stl_merged_by_exact_position(mesh_dir, loaded, name):
    """Corner positions equal trimesh's unmerged triangles; vertices are the distinct
    positions in order of first occurrence."""
    theirs = quiet_trimesh(mesh_dir / name, process=False)
    mesh = loaded(name)
    corners = mesh.vertices[mesh.indices.reshape(-1, 3)]
    np.testing.assert_array_equal(corners, theirs.vertices[theirs.faces])
    assert len(np.unique(mesh.vertices, axis=0)) == mesh.n_vertices  # all distinct
    used, first_use = np.unique(mesh.indices, return_index=True)
    np.testing.assert_array_equal(used, np.arange(mesh.n_vertices))  # all used
    assert (np.diff(first_use) > 0).all()  # vertex i first appears before vertex i + 1


# ---------------------------------------------------------------- OBJ details


def write(tmp_path: Path, name: str, text, newline: str = "\n") -> Path:
    path = tmp_path / name
    if isinstance(text, str):
        text = text.replace("\n", newline).encode()
    path.write_bytes(text)
    return path


def test_obj_negative_indices_count_back_from_the_face(tmp_path):
    path = write(
        tmp_path,
        "rel.obj",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 0 0 1\nf -4/-4 -3/-3/-3 -1//-1\nf 1 -1 3\n",
    )
    assert_mesh(
        sq.load(path), [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1], [[0, 1, 2], [0, 1, 3], [0, 3, 2]]
    )


@pytest.mark.parametrize("newline", ["\n", "\r\n"])
def test_obj_line_continuations(tmp_path, newline):
    text = (
        "# a comment \\\n"
        "v 0 0 0\nv 1 0 0\nv 1 1 \\\n  0\nv 0 1 0\nv 0.5 2 0\n"
        "f 1 2 \\\n 3 \\\n4   \\  \n 5\n"
        "f 1 2 3\n"
        "f 1 2 x\n"  # line 13: the error names the physical line
    )
    path = write(tmp_path, "cont.obj", text.replace("f 1 2 x\n", ""), newline)
    assert_mesh(
        sq.load(path),
        [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 2, 0],
        [[0, 1, 2, 3, 4], [0, 1, 2]],
    )
    with pytest.raises(
        InvalidInputError, match=r"cont2\.obj: line 13: face 2: bad vertex entry 'x'"
    ):
        sq.load(write(tmp_path, "cont2.obj", text, newline))


def test_obj_entry_forms_and_ignored_lines(tmp_path):
    path = write(
        tmp_path,
        "forms.obj",
        "mtllib x.mtl\no thing\ng group\nusemtl red\ns off\n"
        "v 0 0 0 1 0 0\n"  # vertex colour
        "v 1 0 0 1.0\n"  # w
        "\tv  1   1  0\n"
        "v 0 1 0\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n"
        "vn 0 0 1\n"
        "f 1/1 2/2 3/3 4/4 # a quad\n"
        "f 1//1 2//1 3//1\n"
        "f\t1/5/1\t3/3/1 4/4/1\n"
        "l 1 2 3\np 4\n",
    )
    mesh = sq.load(path)
    assert_mesh(mesh, [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0], [[0, 1, 2, 3], [0, 1, 2], [0, 2, 3]])


def test_obj_without_faces(tmp_path):
    mesh = sq.load(write(tmp_path, "pts.obj", "v 1 2 3\nv 4 5 6\n"))
    assert mesh.n_vertices == 2 and mesh.n_faces == 0


# ---------------------------------------------------------------- OFF details


def test_off_variants(tmp_path):
    square = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]
    cases = {
        "plain": "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n",
        "comments_and_blank_lines": "OFF\n# c\n\n4 2 5\n0 0 0 # v0\n1 0 0\n\n1 1 0\n0 1 0\n"
        "3 0 1 2\n3  0 2 3\n",
        "counts_on_keyword_line": "OFF 4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n",
        "no_keyword": "4 2\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n",
        "colours": "COFF\n4 2 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n"
        "0 1 0 9 9 9 9\n3 0 1 2 255 0 0\n3 0 2 3 0.5 0.5 0.5 1.0\n",
        "token_stream": "OFF\n4 2 0\n0 0 0 1 0 0 1 1 0\n0 1 0 3 0 1 2 3\n0 2 3\n",
        "crlf": "OFF\r\n4 2 0\r\n0 0 0\r\n1 0 0\r\n1 1 0\r\n0 1 0\r\n3 0 1 2\r\n3 0 2 3\r\n",
    }
    for name, text in cases.items():
        mesh = sq.load(write(tmp_path, f"{name}.off", text))
        assert_mesh(mesh, square, [[0, 1, 2], [0, 2, 3]])


# ---------------------------------------------------------------- PLY details


def ply_binary(vertices, faces, *, endian="<", count="uchar", extras=True) -> bytes:
    """A binary PLY with, if ``extras``, a flags byte before each face's list, colours after
    it, vertex normals and an 'edge' element between the vertices and the faces."""
    e = endian
    count_code = {"uchar": "B", "char": "b", "int": "i", "ushort": "H"}[count]
    header = [
        "ply",
        f"format binary_{'little' if e == '<' else 'big'}_endian 1.0",
        "comment written by test_load.py",
        "obj_info nothing",
        f"element vertex {len(vertices)}",
        "property float x",
        "property float y",
        "property float z",
    ]
    header += ["property double nx", "property uchar quality"] if extras else []
    header += ["element edge 2", "property int vertex1", "property int vertex2"] if extras else []
    header += [f"element face {len(faces)}"]
    header += ["property uchar flags"] if extras else []
    header += [f"property list {count} int vertex_indices"]
    header += (
        ["property uchar red", "property uchar green", "property uchar blue"] if extras else []
    )
    out = ["\n".join(header + ["end_header"]).encode() + b"\n"]
    for v in vertices:
        out.append(struct.pack(f"{e}3f", *v) + (struct.pack(f"{e}dB", 0.5, 7) if extras else b""))
    if extras:
        out.append(struct.pack(f"{e}4i", 0, 1, 1, 2))
    for f in faces:
        row = struct.pack(f"{e}{count_code}{len(f)}i", len(f), *f)
        out.append((b"\x01" + row + b"\x0a\x0b\x0c") if extras else row)
    return b"".join(out)


def ngon_mesh(n_ring: int = 200):
    """A 200-gon (list length > 127: the uchar length must be read unsigned), a fan of
    triangles and a few quads, in mixed order."""
    angles = np.linspace(0, 2 * np.pi, n_ring, endpoint=False)
    ring = np.column_stack([np.cos(angles), np.sin(angles), np.zeros(n_ring)]).astype(np.float32)
    vertices = np.vstack([ring, [[0, 0, 1]]]).astype(np.float32)
    apex = n_ring
    faces = [list(range(n_ring))]
    faces += [[i, (i + 1) % n_ring, apex] for i in range(5)]
    faces += [[10, 11, 12, 13], [20, 21, apex], [30, 31, 32, 33], [40, 41, 42, 43]]
    return vertices, faces


@pytest.mark.parametrize("endian", ["<", ">"])
@pytest.mark.parametrize("count", ["uchar", "int"])
@pytest.mark.parametrize("extras", [True, False])
def test_ply_binary_ragged_polygons(tmp_path, endian, count, extras):
    vertices, faces = ngon_mesh()
    path = write(
        tmp_path, "ngon.ply", ply_binary(vertices, faces, endian=endian, count=count, extras=extras)
    )
    assert_mesh(sq.load(path), vertices, faces)


@pytest.mark.parametrize("endian", ["<", ">"])
def test_ply_binary_uniform_quads_with_extras(tmp_path, endian):
    vertices = np.random.default_rng(0).random((8, 3)).astype(np.float32)
    faces = [[0, 1, 2, 3], [4, 5, 6, 7], [0, 4, 5, 1]]
    assert_mesh(
        sq.load(write(tmp_path, "quads.ply", ply_binary(vertices, faces, endian=endian))),
        vertices,
        faces,
    )


@pytest.mark.parametrize("encoding", ["ascii", "binary_big_endian"])
def test_ply_more_list_properties(tmp_path, encoding):
    """Lists besides the face's vertex list: per-vertex and per-face texture coordinates of
    varying length (the rows' layout then changes from row to row)."""
    vertices = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
    uv = [[0.5], [], [0.25, 0.75], [1.0]]
    faces = [[0, 1, 2, 3], [0, 1, 2], [2, 3, 0]]
    header = (
        f"ply\nformat {encoding} 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
        "property double z\nproperty list uchar float uv\nproperty uchar flag\n"
        "element face 3\nproperty list int int vertex_indices\n"
        "property list uchar float texcoord\nend_header\n"
    )
    if encoding == "ascii":
        rows = [" ".join(map(str, [*v, len(t), *t, 1])) for v, t in zip(vertices, uv)]
        rows += [" ".join(map(str, [len(f), *f, len(f), *[0.5] * len(f)])) for f in faces]
        body = ("\n".join(rows) + "\n").encode()
    else:
        body = b"".join(
            struct.pack(f">3dB{len(t)}fB", *v, len(t), *t, 1) for v, t in zip(vertices, uv)
        )
        body += b"".join(
            struct.pack(f">i{len(f)}iB{len(f)}f", len(f), *f, len(f), *[0.5] * len(f))
            for f in faces
        )
    assert_mesh(sq.load(write(tmp_path, "lists.ply", header.encode() + body)), vertices, faces)


def test_ply_ascii_polygons_with_properties(tmp_path):
    text = (
        "ply\nformat ascii 1.0\ncomment hi\n"
        "element vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
        "property uchar red\n"
        "element face 3\nproperty list uchar int vertex_indices\nproperty float quality\n"
        "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
        "end_header\n"
        "0 0 0 255\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0.5 0.5 1.5e0 7\n"
        "4 0 1 2 3 0.5\n3 0 1 4 1\n5 0 1 2 3 4 2.25\n"
        "0 1\n"
    )
    mesh = sq.load(write(tmp_path, "poly.ply", text))
    assert_mesh(
        mesh,
        [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 0.5, 1.5],
        [[0, 1, 2, 3], [0, 1, 4], [0, 1, 2, 3, 4]],
    )
    ascii_points = "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
    ascii_points += "property double z\nend_header\n1 2 3\n4 5 6\n"
    points = sq.load(write(tmp_path, "pts.ply", ascii_points))
    assert points.n_faces == 0 and points.vertices.tolist() == [[1, 2, 3], [4, 5, 6]]


# ---------------------------------------------------------------- STL round trips


def stl_triangles(seed: int = 0) -> np.ndarray:
    """Triangles over 7 float32 points, so that corners repeat; (m, 3, 3)."""
    rng = np.random.default_rng(seed)
    points = rng.standard_normal((7, 3)).astype(np.float32)
    faces = np.array([[0, 1, 2], [2, 1, 3], [4, 5, 6], [3, 1, 0], [6, 5, 2], [0, 2, 4]])
    return points[faces]


def merged(triangles: np.ndarray) -> tuple:
    """The expected STL result: distinct positions in order of first occurrence."""
    index: dict = {}
    faces = [[index.setdefault(tuple(c), len(index)) for c in t] for t in triangles.tolist()]
    return [list(p) for p in index], faces


def test_stl_binary_round_trip(tmp_path):
    triangles = stl_triangles()
    record = np.dtype([("normal", "<f4", (3,)), ("corners", "<f4", (3, 3)), ("attr", "<u2")])
    rows = np.zeros(len(triangles), record)
    rows["corners"] = triangles
    header = b"solid this binary file starts like an ASCII one".ljust(80, b" ")
    path = write(tmp_path, "t.stl", header + struct.pack("<I", len(rows)) + rows.tobytes())
    vertices, faces = merged(triangles)
    mesh = sq.load(path)
    assert mesh.n_vertices == 7
    assert_mesh(mesh, vertices, faces)

    empty = sq.load(write(tmp_path, "empty.stl", b"\0" * 80 + struct.pack("<I", 0)))
    assert empty.n_vertices == 0 and empty.n_faces == 0


def test_stl_ascii_round_trip(tmp_path):
    triangles = stl_triangles(1).astype(np.float64) / 3  # not float32-representable
    lines = []
    for name, part in (("a", triangles[:3]), ("b", triangles[3:])):  # two solids
        lines.append(f"solid {name}")
        for t in part:
            lines += ["  facet normal 0 0 0", "    outer loop"]
            lines += [f"      vertex {x!r} {y!r} {z!r}" for x, y, z in t.tolist()]
            lines += ["    endloop", "  endfacet"]
        lines.append(f"endsolid {name}")
    path = write(tmp_path, "t.STL", "\n".join(lines) + "\n")
    vertices, faces = merged(triangles)
    assert_mesh(sq.load(path), vertices, faces)


@pytest.mark.parametrize("name", STL_FILES)
def test_stl_matches_trimesh_merged(mesh_dir, loaded, name):
    """trimesh's own merge (process=True, positions rounded to 1e-8) finds as many
    vertices, at the same positions, and the same triangles over them."""
    theirs = quiet_trimesh(mesh_dir / name, process=True)
    mesh = loaded(name)
    assert mesh.n_vertices == len(theirs.vertices)
    ours_sorted = sort_rows(mesh.vertices)
    np.testing.assert_allclose(ours_sorted, sort_rows(theirs.vertices), rtol=0, atol=1e-7)
    # the same triangles, as sets of positions (trimesh may drop none: process=True
    # removes only degenerate and duplicate faces, which these files do not have)
    assert mesh.n_faces == len(theirs.faces)
    ours_corners = np.sort(mesh.vertices[mesh.indices.reshape(-1, 3)].reshape(-1, 9), axis=0)
    theirs_corners = np.sort(theirs.vertices[theirs.faces].reshape(-1, 9), axis=0)
    np.testing.assert_allclose(ours_corners, theirs_corners, rtol=0, atol=1e-7)


@pytest.mark.parametrize("name", STL_FILES)
def test_stl_binary_and_ascii_exports_read_back(mesh_dir, loaded, tmp_path, name):
    """The same triangles written by trimesh as binary and as ASCII STL read back to
    the same mesh (trimesh writes float32 corners; ASCII with enough digits to round trip)."""
    trimesh = pytest.importorskip("trimesh")
    mesh = loaded(name)
    tm = trimesh.Trimesh(mesh.vertices, mesh.indices.reshape(-1, 3), process=False)
    binary = write(tmp_path, "b.stl", trimesh.exchange.stl.export_stl(tm))
    text = write(tmp_path, "a.stl", trimesh.exchange.stl.export_stl_ascii(tm))
    corners = mesh.vertices[mesh.indices.reshape(-1, 3)]
    for path, expected in ((binary, corners.astype(np.float32)), (text, corners)):
        again = sq.load(path)
        np.testing.assert_array_equal(again.vertices[again.indices.reshape(-1, 3)], expected)


def sort_rows(a: np.ndarray) -> np.ndarray:
    return a[np.lexsort(a.T[::-1])]


def binary_stl(triangles: np.ndarray, header: bytes = b"") -> bytes:
    record = np.dtype([("normal", "<f4", (3,)), ("corners", "<f4", (3, 3)), ("attr", "<u2")])
    rows = np.zeros(len(triangles), record)
    rows["corners"] = triangles
    return header.ljust(80, b" ") + struct.pack("<I", len(rows)) + rows.tobytes()


def ascii_stl(triangles) -> str:
    lines = ["solid t"]
    for t in triangles:
        lines += ["facet normal 0 0 0", "outer loop"]
        lines += ["vertex " + " ".join(str(x) for x in c) for c in t]
        lines += ["endloop", "endfacet"]
    return "\n".join(lines + ["endsolid t"]) + "\n"


ASCII_TRI = ascii_stl([[[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 0], [0, 1, 0], [0, 0, 1]]])


def test_stl_ascii_keywords_any_case_crlf_and_empty_solids(tmp_path):
    upper = ASCII_TRI.upper().replace("\n", "\r\n")
    assert_mesh(sq.load(write(tmp_path, "u.stl", upper)),
                [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1], [[0, 1, 2], [0, 2, 3]])
    empty = sq.load(write(tmp_path, "e.stl", "solid nothing\nendsolid nothing\n"))
    assert empty.n_vertices == 0 and empty.n_faces == 0


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (ASCII_TRI.replace("endloop", "vertex 5 5 5\nendloop", 1),
         r"bad\.stl: line 7: facet 0: expected 'endloop', found 'vertex' \(a facet has 3"),
        (ASCII_TRI.replace("vertex 0 1 0\nendloop", "endloop", 1),
         r"line 6: facet 0: expected 'vertex', found 'endloop'"),
        (ASCII_TRI.replace("vertex 1 0 0", "vertex 1 0", 1),
         r"line 5: a vertex needs 3 coordinates, found 2"),
        (ASCII_TRI.replace("vertex 1 0 0", "vertex 1 zero 0", 1),
         r"line 5: cannot parse vertex '1 zero 0'"),
        (ASCII_TRI.replace("vertex 0 0 1", "vertex 0 nan 1", 1),
         r"line 13: corner 2 of triangle 1 is not finite: \(0\.0, nan, 1\.0\)"),
        (ASCII_TRI.replace("outer loop", "outer", 1).replace("facet normal", "facet", 1)
         .replace("endfacet", "", 1), r"line 9: facet 0: expected 'endfacet', found 'facet'"),
        (ASCII_TRI[: ASCII_TRI.index("endsolid")], r"the file ends early \(truncated\): no"),
        (ASCII_TRI[: ASCII_TRI.index("vertex 0 1 0")], r"line 5: the file ends early"),
        (ASCII_TRI.replace("endsolid t", "endsolid t\nendsolid t"),
         r"line 17: 'endsolid' without 'solid'"),
        (ASCII_TRI.replace("endsolid t", "facet normal 0 0 0\nendsolid t"),
         r"line 16: facet 2 ends before its 'outer'"),
        (ASCII_TRI + "vertex 0 0 0\n", r"line 17: 'vertex' outside a solid"),
        (ASCII_TRI.replace("endsolid t", "solid u"), r"line 16: 'solid' inside a solid"),
        ("solid\n", r"the file ends early \(truncated\): no 'endsolid'"),
        ("", r"bad\.stl: not an STL file: 0 bytes, fewer than the 84"),
    ],
)
def test_malformed_ascii_stl(tmp_path, text, message):
    with pytest.raises(InvalidInputError, match=message):
        sq.load(write(tmp_path, "bad.stl", text))


def test_malformed_binary_stl(tmp_path):
    triangles = stl_triangles()  # 6 triangles: 84 + 300 bytes
    good = binary_stl(triangles)
    for data, message in [
        (good[:-1], r"cut\.stl: triangle 5: the binary STL is truncated: the header declares "
                    r"6 triangles \(84 \+ 50 \* 6 = 384 bytes\), the file has 383 bytes"),
        (good[:84 + 120], r"triangle 2: the binary STL is truncated"),
        (binary_stl(triangles, b"solid but binary")[:-7], r"triangle 5: the binary STL is trunc"),
        (good[:83], r"not an STL file: 83 bytes, fewer than the 84"),
        (good + b"\0", r"the binary STL is longer than its triangles: the header declares 6"),
        (b"x" * 80 + struct.pack("<I", 1) + b"y" * 60,
         r"longer than its triangles: the header declares 1 triangles \(84 \+ 50 \* 1 = 134 "
         r"bytes\), the file has 144 bytes"),
    ]:
        with pytest.raises(InvalidInputError, match=message):
            sq.load(write(tmp_path, "cut.stl", data))
    bad = triangles.copy()
    bad[4, 1, 2] = np.inf
    with pytest.raises(InvalidInputError,
                       match=r"cut\.stl: corner 1 of triangle 4 is not finite: \(.*inf\)"):
        sq.load(write(tmp_path, "cut.stl", binary_stl(bad)))


# ---------------------------------------------------------------- paths and formats


def test_str_and_pathlike_and_file_format(tmp_path):
    text = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    path = write(tmp_path, "tri.off", text)
    for arg in (path, str(path)):
        assert_mesh(sq.load(arg), [0, 0, 0, 1, 0, 0, 0, 1, 0], [[0, 1, 2]])
    other = write(tmp_path, "tri.txt", text)
    for fmt in ("off", ".OFF"):
        assert sq.load(other, file_format=fmt).n_faces == 1
    misnamed = write(tmp_path, "really_obj.off", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    assert sq.load(misnamed, file_format="obj").n_faces == 1


def test_unknown_extension(mesh_dir, tmp_path):
    for path in (mesh_dir / "trimesh/points_agisoft.xyz", write(tmp_path, "mesh", "v 0 0 0\n")):
        with pytest.raises(InvalidInputError, match=r"supported formats: obj, off, ply, stl"):
            sq.load(path)
    with pytest.raises(InvalidInputError, match=r"file_format must be one of obj, off, ply, stl"):
        sq.load(write(tmp_path, "a.obj", "v 0 0 0\n"), file_format="gltf")
    with pytest.raises(TypeError, match="path must be a str or os.PathLike"):
        sq.load(3)
    with pytest.raises(FileNotFoundError):
        sq.load(tmp_path / "missing.obj")


# ---------------------------------------------------------------- malformed files


V3 = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
OFF3 = "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n"
PLY3 = (
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n"
)


@pytest.mark.parametrize(
    ("name", "text", "message"),
    [
        ("two.obj", V3 + "f 1 2 3\nf 1 2\n", r"two\.obj: line 5: face 1 has 2 vertices"),
        (
            "range.obj",
            V3 + "f 1 2 3\nf 1 2 4\n",
            r"line 5: face 1 refers to vertex 4, but the file has 3 vertices \(valid: 1\.\.3 or",
        ),
        ("neg.obj", V3 + "f -1 -2 -4\n", r"line 4: face 0 refers to vertex -4, but"),
        ("zero.obj", V3 + "f 0 1 2\n", r"line 4: face 0: vertex index 0"),
        ("vertex.obj", "v 0 0 0\nv 1 0\n", r"line 2: a vertex needs 3 coordinates"),
        ("number.obj", V3 + "v 1 2 z\n", r"line 4: cannot parse vertex 3"),
        ("entry.obj", V3 + "f 1 /2 3\n", r"line 4: face 0: bad vertex entry '/2'"),
        ("two.off", OFF3 + "3 0 1 2\n2 0 1\n", r"two\.off: line 7: face 1 has 2 vertices"),
        ("range.off", OFF3 + "3 0 1 2\n3 0 1 9\n", r"line 7: face 1 refers to vertex 9"),
        ("short.off", OFF3 + "3 0 1 2\n", r"truncated: 3 vertices and 2 faces declared"),
        ("listed.off", OFF3 + "3 0 1 2\n4 0 1 2\n", r"line 7: face 1 lists 4 vertices"),
        ("counts.off", "OFF\nthree 1 0\n", r"line 2: expected the counts"),
        (
            "coord.off",
            "OFF\n3 1 0\n0 0 0\n1 0 zero\n0 1 0\n3 0 1 2\n",
            r"line 4: cannot parse 'zero'",
        ),
        ("two.ply", PLY3 + "3 0 1 2\n2 0 1\n", r"two\.ply: line 14: face 1 has 2 vertices"),
        ("range.ply", PLY3 + "3 0 1 2\n3 0 1 3\n", r"line 14: face 1 refers to vertex 3"),
        ("rows.ply", PLY3 + "3 0 1 2\n", r"element 'face' row 1: the file ends early"),
        (
            "type.ply",
            PLY3.replace("float y", "real y"),
            r"header line 5: cannot parse 'property real y'",
        ),
        ("noend.ply", PLY3.replace("end_header\n", ""), r"no 'end_header' line"),
        ("nox.ply", PLY3.replace("float x", "float u"), r"no vertex property 'x'"),
        ("junk.stl", "hello, not an STL\n", r"junk\.stl: not an STL file"),
        ("nan.obj", "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", r"nan\.obj"),
    ],
)
def test_malformed_text_files(tmp_path, name, text, message):
    with pytest.raises(InvalidInputError, match=message):
        sq.load(write(tmp_path, name, text))


def test_malformed_binary_ply(mesh_dir, tmp_path):
    raw = (mesh_dir / "trimesh/fixed_top.ply").read_bytes()  # 12-byte vertices, 17-byte faces
    body = raw.index(b"end_header\n") + len(b"end_header\n")
    for cut, message in [
        (body + 12 * 100 + 5, r"element 'vertex' row 100: the file is truncated"),
        (len(raw) - 20, r"element 'face' row 4770: the file is truncated"),
        (len(raw) - 1, r"element 'face' row 4771: the file is truncated"),
    ]:
        with pytest.raises(InvalidInputError, match=message):
            sq.load(write(tmp_path, "cut.ply", raw[:cut]))

    vertices, faces = ngon_mesh()
    ragged = ply_binary(vertices, faces)
    with pytest.raises(InvalidInputError, match=r"element 'face' row 8: the file is truncated"):
        sq.load(write(tmp_path, "ragged.ply", ragged[:-40]))
    out_of_range = ply_binary(vertices, [[0, 1, 2], [0, 1, 999]])
    with pytest.raises(
        InvalidInputError, match=r"element 'face' row 1: face 1 refers to vertex 999"
    ):
        sq.load(write(tmp_path, "range.ply", out_of_range))
    negative = bytearray(ply_binary(vertices, [[0, 1, 2], [0, 1, 2]], count="char", extras=False))
    negative[-13] = 0xFF  # the second face's list length: -1
    with pytest.raises(InvalidInputError, match=r"element 'face' row 1: negative list length"):
        sq.load(write(tmp_path, "negative.ply", bytes(negative)))
    too_small = ply_binary(vertices, [[0, 1, 2], [0, 1]])
    with pytest.raises(InvalidInputError, match=r"element 'face' row 1: face 1 has 2 vertices"):
        sq.load(write(tmp_path, "small.ply", too_small))


def test_unsupported_variants(tmp_path):
    with pytest.raises(sq.NotSupportedError, match="binary OFF"):
        sq.load(write(tmp_path, "b.off", "OFF BINARY\n"))
    with pytest.raises(sq.NotSupportedError, match="4OFF"):
        sq.load(write(tmp_path, "h.off", "4OFF\n1 0 0\n0 0 0 1\n"))


# ------------------------------------- issue 15: wrong exceptions, silent wrong answers
# Each file below is malformed by construction (the oracle): the reader must raise
# InvalidInputError naming the file, where (line, byte or element row) and what was wrong.

TRI_OFF = b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
TRI_OBJ = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
TRI_PLY = (b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
           b"property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
           b"end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
TRI_STL = ascii_stl([[[0, 0, 0], [1, 0, 0], [0, 1, 0]]]).encode()
BIG = b"99999999999999999999"  # > 2**63


def free_layout(off: bytes) -> bytes:
    """The OFF with its data as one line of tokens (the token reader's path)."""
    head, counts, body = off.split(b"\n", 2)
    return head + b"\n" + counts + b"\n" + body.replace(b"\n", b" ") + b"\n"


def test_the_well_formed_templates_load(tmp_path):
    # the files the cases below break, each loading as the one triangle
    for name, data in (("t.off", TRI_OFF), ("t.obj", TRI_OBJ), ("t.ply", TRI_PLY),
                       ("t.stl", TRI_STL)):
        assert_mesh(sq.load(write(tmp_path, name, data)), [0, 0, 0, 1, 0, 0, 0, 1, 0],
                    [[0, 1, 2]])


@pytest.mark.parametrize(
    ("name", "data", "message"),
    [
        # not UTF-8 (was UnicodeDecodeError)
        ("utf.off", TRI_OFF.replace(b"1 0 0", b"1 0 \xff"),
         r"utf\.off: line 4: cannot parse '\\xff'"),
        ("utf.off", TRI_OFF.replace(b"3 0 1 2", b"3 0 1 \xfe2"), r"line 6: cannot parse '\\xfe2'"),
        ("utf.obj", TRI_OBJ.replace(b"f 1 2 3", b"f 1 2 \xff"),
         r"utf\.obj: line 4: face 0: bad vertex entry '\\xff'"),
        ("utf.obj", TRI_OBJ.replace(b"v 1 0 0", b"v 1 0 \xc3"), r"line 2: cannot parse vertex 1"),
        # indices beyond int64 (was OverflowError, or a message naming 2**63 - 1)
        ("big.off", TRI_OFF.replace(b"3 0 1 2", b"3 0 1 " + BIG),
         r"big\.off: line 6: '99999999999999999999' does not fit a 64-bit integer"),
        ("big.off", free_layout(TRI_OFF.replace(b"3 0 1 2", b"3 0 1 " + BIG)),
         r"big\.off: truncated"),  # neither layout reads it: the line layout's message
        ("big.obj", TRI_OBJ.replace(b"f 1 2 3", b"f 1 2 " + BIG),
         r"big\.obj: line 4: face 0: bad vertex entry '99999999999999999999': it does not fit"),
        ("big.obj", TRI_OBJ.replace(b"f 1 2 3", b"f 1 -2 -" + BIG + b"/1"),
         r"line 4: face 0: bad vertex entry '-99999999999999999999/1': it does not fit"),
        ("big.ply", TRI_PLY.replace(b"3 0 1 2", b"3 0 1 " + BIG),
         r"big\.ply: line 13: '99999999999999999999' does not fit a 64-bit integer"),
        # counts a file cannot hold, checked before allocating (was MemoryError: 745 GiB)
        ("count.off", TRI_OFF.replace(b"3 1 0", b"3 100000000000 0"),
         r"count\.off: truncated: 3 vertices and 100000000000 faces declared"),
        ("count.off", free_layout(TRI_OFF.replace(b"3 1 0", b"3 100000000000 0")),
         r"truncated: 3 vertices and 100000000000 faces declared"),
        ("count.off", TRI_OFF.replace(b"3 1 0", BIG + b" 1 0"), r"line 2: expected the counts"),
        ("count.ply", TRI_PLY.replace(b"vertex 3", b"vertex 9223372036854775808"),
         r"count\.ply: header line 3: .* the count a decimal integer in \[0, 2\*\*63\)"),
        ("count.ply", TRI_PLY.replace(b"vertex 3", b"vertex 18446744073709551615"),
         r"header line 3: .* the count a decimal integer"),
        # Python's number syntax is not the formats' (1_0 was read as 10)
        ("sep.obj", TRI_OBJ.replace(b"v 1 0 0", b"v 1_0 0 0"),
         r"sep\.obj: line 2: cannot parse vertex 1: '1_0 0 0'"),
        ("sep.obj", TRI_OBJ.replace(b"f 1 2 3", b"f 1 2 3_0"),
         r"line 4: face 0: bad vertex entry '3_0'"),
        ("sep.off", TRI_OFF.replace(b"1 0 0", b"1_0 0 0"), r"sep\.off: line 4: cannot parse '1_0'"),
        ("sep.off", TRI_OFF.replace(b"3 1 0", b"3 1_0 0"), r"line 2: expected the counts"),
        ("sep.off", TRI_OFF.replace(b"3 0 1 2", b"3 0 1 0_2"), r"line 6: cannot parse '0_2'"),
        ("sep.ply", TRI_PLY.replace(b"vertex 3", b"vertex 3_0"), r"header line 3: cannot parse"),
        ("sep.ply", TRI_PLY.replace(b"\n1 0 0", b"\n1_0 0 0"), r"line 11: cannot parse '1_0'"),
        ("sep.stl", TRI_STL.replace(b"vertex 1 0 0", b"vertex 1_0 0 0"),
         r"sep\.stl: line 5: cannot parse vertex '1_0 0 0'"),
        ("hex.obj", TRI_OBJ.replace(b"v 1 0 0", b"v 0x1 0 0"), r"line 2: cannot parse vertex 1"),
        ("nan.off", TRI_OFF.replace(b"1 0 0", b"1 0 nan(1)"), r"line 4: cannot parse 'nan\(1\)'"),
        ("wide.obj", TRI_OBJ.replace(b"v 1 0 0", "v １ 0 0".encode()),
         r"line 2: cannot parse vertex 1: '\\xef\\xbc\\x91 0 0'"),  # a fullwidth digit
        # not an OBJ file (loaded as an empty mesh)
        ("html.obj", b"<!DOCTYPE html>\n<title>404 Not Found</title>\n",  # a server's page
         r"html\.obj: line 1: expected a statement .*, found '<!DOCTYPE'"),
        ("text.obj", TRI_OBJ.replace(b"v 1 0 0", b"v1.0 0 0"),
         r"line 2: expected a statement \(a keyword such as 'v' or 'f'\), found 'v1\.0'"),
        ("nul.obj", TRI_OBJ + b"\0\0", r"nul\.obj: line 5 \(byte 32\): byte 0x00 is a control"),
        ("nul.off", TRI_OFF.replace(b"0 1 0", b"0 1 \x010"), r"line 5 \(byte 26\): byte 0x01"),
    ],
)
def test_malformed_numbers_counts_and_bytes(tmp_path, name, data, message):
    with pytest.raises(InvalidInputError, match=message):
        sq.load(write(tmp_path, name, data))


def test_text_marks_that_are_not_content(tmp_path):
    # a UTF-8 byte order mark and a DOS end-of-file mark change nothing (a BOM used to
    # hide the first vertex line); 4 vertices so that losing one would go unnoticed
    obj = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 2 3 4\n"
    off = b"OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 1 2 3\n"
    for name, data in (("m.obj", obj), ("m.off", off)):
        for marked in (b"\xef\xbb\xbf" + data, data + b"\x1a"):
            assert_mesh(sq.load(write(tmp_path, name, marked)),
                        [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1], [[1, 2, 3]])


def binary_ply_header(value_type: str, count_type: str = "uchar") -> bytes:
    return ("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
            "property float y\nproperty float z\nelement face 1\n"
            f"property list {count_type} {value_type} vertex_indices\nend_header\n").encode()


TRI_VERTICES = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)


@pytest.mark.parametrize(
    ("value_type", "row", "message"),
    [
        ("float", struct.pack("<B3f", 3, 0.9, 1.7, 2.9), r"got 0\.89999997"),  # was [0, 1, 2]
        ("double", struct.pack("<B3d", 3, 0, 1, 2.5), r"got 2\.5"),
        ("double", struct.pack("<B3d", 3, 0, 1, np.inf), r"got inf"),
        ("double", struct.pack("<B3d", 3, 0, 1, np.nan), r"got nan"),
        ("double", struct.pack("<B3d", 3, 0, 1, 1e300), r"got 1e\+300"),
        ("uint64", struct.pack("<B3Q", 3, 0, 1, 2**64 - 1), r"got 18446744073709551615"),
    ],
)
def test_binary_ply_indices_that_are_not_integers(tmp_path, value_type, row, message):
    path = write(tmp_path, "f.ply", binary_ply_header(value_type) + TRI_VERTICES + row)
    with pytest.raises(InvalidInputError, match=r"f\.ply: element 'face' row 0: a vertex "
                       r"index must be an integer that int64 holds, " + message):
        sq.load(path)
    integral = struct.pack("<B", 3) + np.array([0, 1, 2], dtype=_PLY_NUMPY[value_type]).tobytes()
    path = write(tmp_path, "f.ply", binary_ply_header(value_type) + TRI_VERTICES + integral)
    assert_mesh(sq.load(path), [0, 0, 0, 1, 0, 0, 0, 1, 0], [[0, 1, 2]])


_PLY_NUMPY = {"float": "<f4", "double": "<f8", "uint64": "<u8"}


@pytest.mark.parametrize(
    ("header", "body", "message"),
    [
        # rows that need more bytes than the file has (np.frombuffer's ValueError or an
        # allocation of count * row size before)
        ("element vertex 9223372036854775807\nproperty float x\nproperty float y\n"
         "property float z\n", b"\0" * 12,
         r"element 'vertex' row 1: the file is truncated: 9223372036854775807 rows of at "
         r"least 12 bytes need"),
        # an element of no properties: rows of no bytes, however many
        ("element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element nothing 9223372036854775807\n", TRI_VERTICES, None),
        # a first list longer than the file (was numpy's "dtype size overflow" ValueError)
        ("element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uint64 int vertex_indices\n",
         TRI_VERTICES + struct.pack("<Q", 2**64 - 1), r"element 'face' row 0: the file is trunc"),
        ("element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 2\nproperty list uint int vertex_indices\n",
         TRI_VERTICES + struct.pack("<I3i", 3, 0, 1, 2) + struct.pack("<I", 2**32 - 1),
         r"element 'face' row 1: the file is truncated"),
    ],
)
def test_binary_ply_sizes_checked_against_the_file(tmp_path, header, body, message):
    data = f"ply\nformat binary_little_endian 1.0\n{header}end_header\n".encode() + body
    path = write(tmp_path, "s.ply", data)
    if message is None:
        assert_mesh(sq.load(path), [0, 0, 0, 1, 0, 0, 0, 1, 0], np.zeros((0, 3), np.int64))
    else:
        with pytest.raises(InvalidInputError, match=r"s\.ply: " + message):
            sq.load(path)


def test_binary_stl_size_tests_do_not_wrap(tmp_path):
    # 84 + 50 * (2**31 + 24) wraps to 1,284 in 32-bit arithmetic: this 1,284-byte file
    # must not be taken for 2**31 + 24 triangles (nor allocate for them)
    data = b"solid wrap".ljust(80) + struct.pack("<I", 2**31 + 24) + b"\x01" * 1200
    assert len(data) == 1284 == (84 + 50 * (2**31 + 24)) % 2**32
    with pytest.raises(InvalidInputError, match=r"w\.stl: triangle 24: the binary STL is "
                       r"truncated: the header declares 2147483672 triangles"):
        sq.load(write(tmp_path, "w.stl", data))


@pytest.mark.parametrize("header", [b"", b"solid exported by a CAD program"])
def test_binary_stl_missing_its_last_triangle(tmp_path, header):
    # (loaded as 0 vertices and 0 faces): whatever the header says, a binary file of the
    # wrong size for its count is an error, not an empty ASCII solid
    data = binary_stl(stl_triangles(), header)
    with pytest.raises(InvalidInputError, match=r"m\.stl: triangle 5: the binary STL is "
                       r"truncated: the header declares 6 triangles"):
        sq.load(write(tmp_path, "m.stl", data[:-50]))


@pytest.mark.parametrize("suffix", MESH_SUFFIXES)
@pytest.mark.parametrize("seed", range(8))
def test_random_bytes_are_not_a_mesh(tmp_path, suffix, seed):
    # 1 KiB of random bytes (an empty mesh when named .obj): not a mesh in any format
    data = np.random.default_rng(seed).bytes(1024)
    with pytest.raises(InvalidInputError, match=re.escape(f"r{suffix}: ")):
        sq.load(write(tmp_path, f"r{suffix}", data))


SIGNALLING_NAN = struct.pack("<I", 0x7FA00000)  # float32; casting it to double warns


def test_signalling_nan_coordinates_are_errors_not_warnings(tmp_path):
    # found by the fuzz harness: a RuntimeWarning ("invalid value encountered in cast")
    # before the error, an exception of its own under warnings-as-errors
    assert np.isnan(np.frombuffer(SIGNALLING_NAN, "<f4")[0])
    stl = bytearray(binary_stl(stl_triangles()))
    stl[84 + 50 * 3 + 12 + 4 : 84 + 50 * 3 + 12 + 8] = SIGNALLING_NAN  # triangle 3, corner 0, y
    with pytest.raises(InvalidInputError, match=r"n\.stl: corner 0 of triangle 3 is not finite"):
        sq.load(write(tmp_path, "n.stl", bytes(stl)))
    ply = binary_ply_header("int") + TRI_VERTICES[:16] + SIGNALLING_NAN + TRI_VERTICES[20:]
    ply += struct.pack("<B3i", 3, 0, 1, 2)
    with pytest.raises(InvalidInputError, match=r"n\.ply: vertices\[1\] is not finite"):
        sq.load(write(tmp_path, "n.ply", ply))


@pytest.mark.parametrize("flags", [False, True], ids=["list-only", "scalar-then-list"])
@pytest.mark.parametrize(
    ("count_type", "code", "length", "message"),
    [
        ("uint64", "Q", 2**64 - 1, "the file is truncated"),  # was OverflowError
        ("int64", "q", 2**63 - 1, "the file is truncated"),  # was "negative dimensions"
        ("int64", "q", -(2**63), "negative list length"),  # was OverflowError
        ("int64", "q", -5, "negative list length"),
        ("char", "b", -1, "negative list length"),
    ],
)
def test_binary_ply_list_lengths_beyond_the_file(tmp_path, flags, count_type, code, length,
                                                 message):
    # row 0 a triangle, row 1 the length under test, row 2 a triangle: the varying lengths
    # take the row-by-row loop (one loop for a lone list, another after a scalar)
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
              "property float y\nproperty float z\nelement face 3\n"
              + ("property uchar flags\n" if flags else "")
              + f"property list {count_type} int vertex_indices\nend_header\n").encode()
    pre = b"\x01" if flags else b""
    rows = [pre + struct.pack(f"<{code}3i", n, 0, 1, 2) for n in (3, length, 3)]
    path = write(tmp_path, "l.ply", header + TRI_VERTICES + b"".join(rows))
    with pytest.raises(InvalidInputError, match=r"l\.ply: element 'face' row 1: " + message):
        sq.load(path)
