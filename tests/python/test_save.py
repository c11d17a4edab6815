"""Writers (save, save_balls, save_complex): round trips through our load and through
trimesh / Open3D, in binary and ASCII PLY and in OFF."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from conftest import load_data_mesh


def _same_mesh(a: sq.Mesh, b: sq.Mesh) -> None:
    np.testing.assert_array_equal(a.vertices, b.vertices)
    np.testing.assert_array_equal(a.offsets, b.offsets)
    np.testing.assert_array_equal(a.indices, b.indices)


@pytest.mark.parametrize("name", ["ply-binary", "ply-ascii", "off"])
@pytest.mark.parametrize("shape", ["torus-quads", "double-torus-polygons", "bunny"])
def test_mesh_round_trip(tmp_path, name, shape) -> None:
    if shape == "torus-quads":
        mesh = sq.primitives.torus()
    elif shape == "bunny":
        mesh = load_data_mesh("libigl/bunny.off").mesh()
    else:
        mesh = load_data_mesh("cgal/double-torus-example.off").mesh()
    # coordinates that need all 17 digits
    mesh = sq.Mesh.from_csr(mesh.vertices * np.pi + 1e5, mesh.offsets, mesh.indices)
    ext, _, encoding = name.partition("-")
    path = tmp_path / f"m.{ext}"
    sq.save(path, mesh, encoding=encoding or "binary")  # type: ignore[arg-type]
    _same_mesh(sq.load(path), mesh)


def test_trimesh_reads_what_we_write(tmp_path) -> None:
    trimesh = pytest.importorskip("trimesh")
    data = load_data_mesh("libigl/bunny.off")
    for ext in ("ply", "off"):
        path = tmp_path / f"bunny.{ext}"
        sq.save(path, data.mesh())
        tm = trimesh.load(path, process=False, force="mesh")
        np.testing.assert_allclose(tm.vertices, data.vertices)
        np.testing.assert_array_equal(tm.faces, data.triangles)


def test_point_cloud_and_empty_mesh(tmp_path) -> None:
    cloud = sq.Mesh(np.random.default_rng(0).random((10, 3)), np.zeros((0, 3), np.int64))
    for ext in ("ply", "off"):
        sq.save(tmp_path / f"c.{ext}", cloud)
        back = sq.load(tmp_path / f"c.{ext}")
        np.testing.assert_array_equal(back.vertices, cloud.vertices)
        assert back.n_faces == 0


def test_balls_round_trip(tmp_path) -> None:
    rng = np.random.default_rng(1)
    balls = sq.Balls(rng.random((50, 3)), rng.random(50))
    labels = rng.integers(-1, 2, 50).astype(np.int8)
    for encoding in ("binary", "ascii"):
        path = tmp_path / f"b-{encoding}.ply"
        sq.save_balls(path, balls, properties={"label": labels, "from_box": labels > 0},
                      encoding=encoding)  # type: ignore[arg-type]
        np.testing.assert_array_equal(sq.load(path).vertices, balls.centers)
        header = path.read_bytes().split(b"end_header")[0].decode()
        assert "property double radius" in header and "property char label" in header
        assert "property uchar from_box" in header
        trimesh = pytest.importorskip("trimesh")
        cloud = trimesh.load(path, process=False)
        np.testing.assert_allclose(cloud.vertices, balls.centers)
        attrs = cloud.metadata["_ply_raw"]["vertex"]["data"]
        np.testing.assert_array_equal(np.ravel(attrs["radius"]), balls.radii)
        np.testing.assert_array_equal(np.ravel(attrs["label"]), labels)


def test_open3d_reads_balls(tmp_path) -> None:
    o3d = pytest.importorskip("open3d")
    balls = sq.Balls(np.random.default_rng(2).random((20, 3)), np.ones(20))
    sq.save_balls(tmp_path / "b.ply", balls)
    cloud = o3d.io.read_point_cloud(str(tmp_path / "b.ply"))
    np.testing.assert_allclose(np.asarray(cloud.points), balls.centers)


def test_complex_round_trip(tmp_path) -> None:
    # a tetrahedron and all its faces over points 2..5 of a larger array, plus an edge
    points = np.random.default_rng(3).random((8, 3))
    tet = np.array([[2, 3, 4, 5]])
    tris = np.array([[2, 3, 4], [2, 3, 5], [2, 4, 5], [3, 4, 5]])
    edges = np.array([[2, 3], [2, 4], [2, 5], [3, 4], [3, 5], [4, 5], [5, 7]])
    k = sq.SimplicialComplex(points, np.array([2, 3, 4, 5, 7]), edges, tris, tet)
    sq.save_complex(tmp_path / "k.ply", k)
    back = sq.load(tmp_path / "k.ply")
    np.testing.assert_array_equal(back.vertices, points[[2, 3, 4, 5, 7]])
    np.testing.assert_array_equal(back.triangles, tris - 2)
    text = (tmp_path / "k.ply").read_bytes()
    assert b"element edge 7" in text and b"property int vertex1" in text
    trimesh = pytest.importorskip("trimesh")
    raw = trimesh.load(tmp_path / "k.ply", process=False).metadata["_ply_raw"]
    got = np.column_stack([np.ravel(raw["edge"]["data"]["vertex1"]), np.ravel(raw["edge"]["data"]["vertex2"])])
    renumber = {2: 0, 3: 1, 4: 2, 5: 3, 7: 4}
    np.testing.assert_array_equal(got, np.vectorize(renumber.get)(edges))
    sq.save_complex(tmp_path / "k.off", k)
    np.testing.assert_array_equal(sq.load(tmp_path / "k.off").triangles, tris - 2)


def test_bad_arguments(tmp_path) -> None:
    torus = sq.primitives.torus()
    with pytest.raises(sq.InvalidInputError, match="cannot write a file with extension '.stl'"):
        sq.save(tmp_path / "t.stl", torus)
    with pytest.raises(sq.InvalidInputError, match="^encoding must be one of"):
        sq.save(tmp_path / "t.ply", torus, encoding="utf8")  # type: ignore[arg-type]
    with pytest.raises(sq.InvalidInputError, match="^balls must have"):
        sq.save_balls(tmp_path / "b.ply", np.zeros((3, 3)))
    balls = sq.Balls(np.zeros((3, 3)), np.ones(3))
    with pytest.raises(sq.InvalidInputError, match=r"properties\['label'\] must have shape"):
        sq.save_balls(tmp_path / "b.ply", balls, properties={"label": np.ones(2)})
    with pytest.raises(sq.InvalidInputError, match="bad or repeated property name 'radius'"):
        sq.save_balls(tmp_path / "b.ply", balls, properties={"radius": np.ones(3)})


# ------------------------------------------------- one polygon of k vertices (issue 15)


def _polygon(k: int) -> sq.Mesh:
    """A regular k-gon whose coordinates need all 17 digits."""
    t = np.linspace(0, 2 * np.pi, k, endpoint=False)
    vertices = np.column_stack([np.cos(t), np.sin(t), np.full(k, np.pi)])
    return sq.Mesh.from_csr(vertices, np.array([0, k]), np.arange(k))


def _naive_ascii(path) -> tuple[np.ndarray, list[list[int]]]:
    """Vertices and faces of an ASCII OFF or PLY written by save, read line by line."""
    lines = path.read_text().splitlines()
    if lines[0] == "ply":
        end = lines.index("end_header")
        counts = [int(ln.split()[2]) for ln in lines[:end] if ln.startswith("element")]
        body = lines[end + 1 :]
    else:
        counts = [int(x) for x in lines[1].split()[:2]]
        body = lines[2:]
    nv, nf = counts
    assert len(body) == nv + nf
    vertices = np.array([[float(x) for x in ln.split()] for ln in body[:nv]])
    faces = [[int(x) for x in ln.split()] for ln in body[nv:]]
    assert all(f[0] == len(f) - 1 for f in faces)
    return vertices, [f[1:] for f in faces]


@pytest.mark.parametrize(("ext", "encoding"), [("off", "binary"), ("ply", "ascii")])
def test_one_large_polygon_is_written_in_linear_work(tmp_path, ext, encoding) -> None:
    # Time grows like the size: 8x the vertices cost ~8x (joining column by column cost
    # ~64x). Best of 5 in the same run against the machine's noise; the bound is loose.
    import time

    def seconds(k: int) -> float:
        mesh, best = _polygon(k), np.inf
        for _ in range(5):
            start = time.process_time()
            sq.save(tmp_path / f"p.{ext}", mesh, encoding=encoding)  # type: ignore[arg-type]
            best = min(best, time.process_time() - start)
        return best

    small, large = seconds(5_000), seconds(40_000)
    assert large < 20 * max(small, 1e-3), (small, large)


@pytest.mark.parametrize(("ext", "encoding"), [("off", "binary"), ("ply", "ascii")])
def test_one_polygon_of_100000_vertices_round_trips(tmp_path, ext, encoding) -> None:
    k = 100_000
    mesh = _polygon(k)
    path = tmp_path / f"p.{ext}"
    sq.save(path, mesh, encoding=encoding)  # type: ignore[arg-type]
    vertices, faces = _naive_ascii(path)
    np.testing.assert_array_equal(vertices, mesh.vertices)
    assert faces == [list(range(k))]
