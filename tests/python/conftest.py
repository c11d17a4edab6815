"""Shared fixtures of the tests: seeded randomness, closed-form solids, data meshes.

The solids are built here from their coordinates (not from ``shapequery.primitives``)
so that they are independent oracles. Data meshes are looked up by their name relative to
the mesh folder (``"trimesh/torus.STL"``): first among the vendored meshes in
``tests/data/meshes`` (see its MANIFEST.md), then in the outside data folder named by
``SHAPEQUERY_TEST_DATA`` (default ``../shared/data/meshes`` beside the clone), which holds
the meshes whose licence does not allow copying them here. A test whose mesh is in neither
is skipped, and the run's summary counts those skips; on CI (``CI`` set) with the outside
folder present, a missing mesh fails instead. The files are read by the small readers
below (OFF, OBJ) or by trimesh (PLY, STL), never by ``shapequery.load``: the tests must not
depend on the code under test to produce their input.
"""

from __future__ import annotations

import functools
import os
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
import shapequery as sq
from hypothesis import HealthCheck, settings

# Property tests stay few and deterministic so the suite is fast and reproducible;
# no example database is written into the repository.
settings.register_profile(
    "shapequery",
    max_examples=25,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile("shapequery")


def pytest_configure(config):
    # When a property test fails, hypothesis's pytest plugin imports
    # hypothesis.extra._patching -> libcst -> mypy_extensions, whose deprecated TypedDict
    # warns; under the project's filterwarnings = error that becomes an INTERNALERROR
    # which aborts the whole session instead of reporting the failure.
    config.addinivalue_line(
        "filterwarnings", "ignore:mypy_extensions.TypedDict is deprecated:DeprecationWarning"
    )

REPO_DIR = Path(__file__).resolve().parents[2]
#: The meshes this repository carries (licences in its MANIFEST.md).
VENDORED_DIR = REPO_DIR / "tests" / "data" / "meshes"
#: The outside data: meshes that cannot be redistributed, one setting away.
OUTSIDE_DIR = (
    REPO_DIR / os.environ.get("SHAPEQUERY_TEST_DATA", str(REPO_DIR.parent / "shared" / "data" / "meshes"))
).resolve()
#: Every mesh folder that exists, vendored first.
DATA_DIRS = [d for d in (VENDORED_DIR, OUTSIDE_DIR) if d.is_dir()]
MISSING_DATA = "outside test data missing:"  # the skip reason the summary counts
MAX_BYTES = 5 * 1024 * 1024  # larger data files are skipped to keep the suite fast

# --------------------------------------------------------------------------------------
# closed-form solids (vertices, faces) built from coordinates; all outward-oriented


def tetrahedron() -> tuple[np.ndarray, np.ndarray]:
    """Regular tetrahedron, edge 2*sqrt(2), centred at the origin."""
    v = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], dtype=np.float64)
    f = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]], dtype=np.int64)
    return v, f


_CUBE_V = np.array(
    [[x, y, z] for x in (0.0, 1.0) for y in (0.0, 1.0) for z in (0.0, 1.0)], dtype=np.float64
)  # vertex i has coordinates given by the bits of i: x = i>>2, y = (i>>1)&1, z = i&1
_CUBE_QUADS = np.array(
    [
        [0, 1, 3, 2],  # x = 0, normal -x
        [4, 6, 7, 5],  # x = 1, normal +x
        [0, 4, 5, 1],  # y = 0, normal -y
        [2, 3, 7, 6],  # y = 1, normal +y
        [0, 2, 6, 4],  # z = 0, normal -z
        [1, 5, 7, 3],  # z = 1, normal +z
    ],
    dtype=np.int64,
)
CUBE_QUAD_NORMALS = np.array(
    [[-1, 0, 0], [1, 0, 0], [0, -1, 0], [0, 1, 0], [0, 0, -1], [0, 0, 1]], dtype=np.float64
)


def cube_quads(side: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned cube [0, side]^3 as 6 planar quads (see CUBE_QUAD_NORMALS)."""
    return _CUBE_V * side, _CUBE_QUADS.copy()


def cube_triangles(side: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """The same cube as 12 triangles: quad f becomes triangles 2f (0,1,2) and 2f+1 (0,2,3)."""
    q = _CUBE_QUADS
    tris = np.stack([q[:, [0, 1, 2]], q[:, [0, 2, 3]]], axis=1).reshape(-1, 3)
    return _CUBE_V * side, np.ascontiguousarray(tris)


def octahedron() -> tuple[np.ndarray, np.ndarray]:
    v = np.array(
        [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=np.float64
    )
    f = []
    for x in (0, 1):
        for y in (2, 3):
            for z in (4, 5):
                tri = [x, y, z]
                # outward when det(v_x, v_y, v_z) > 0
                if np.linalg.det(v[tri]) < 0:
                    tri = [x, z, y]
                f.append(tri)
    return v, np.array(f, dtype=np.int64)


def icosahedron() -> tuple[np.ndarray, np.ndarray]:
    """Regular icosahedron from the cyclic permutations of (0, +-1, +-phi); faces found as
    the triples of mutually adjacent vertices (edge length 2), oriented outward."""
    phi = (1 + 5**0.5) / 2
    v = []
    for a in (-1.0, 1.0):
        for b in (-phi, phi):
            v += [[0, a, b], [a, b, 0], [b, 0, a]]
    v = np.array(v, dtype=np.float64)
    d = np.linalg.norm(v[:, None] - v[None], axis=-1)
    adjacent = np.isclose(d, 2.0)
    faces = []
    for i in range(12):
        for j in range(i + 1, 12):
            for k in range(j + 1, 12):
                if adjacent[i, j] and adjacent[j, k] and adjacent[i, k]:
                    tri = [i, j, k]
                    if np.dot(np.cross(v[j] - v[i], v[k] - v[i]), v[i] + v[j] + v[k]) < 0:
                        tri = [i, k, j]
                    faces.append(tri)
    assert len(faces) == 20
    return v, np.array(faces, dtype=np.int64)


#: name -> (builder, angle deficit at every vertex)
PLATONIC = {
    "tetrahedron": (tetrahedron, np.pi),
    "cube_quads": (cube_quads, np.pi / 2),
    "cube_triangles": (cube_triangles, np.pi / 2),
    "octahedron": (octahedron, 2 * np.pi / 3),
    "icosahedron": (icosahedron, np.pi / 3),
}


def _readonly(*arrays: np.ndarray) -> tuple[np.ndarray, ...]:
    for a in arrays:
        a.flags.writeable = False
    return arrays


@pytest.fixture(scope="session")
def rng() -> np.random.Generator:
    """The suite's seeded generator (session-wide: draws depend on test order only)."""
    return np.random.default_rng(0)


@pytest.fixture
def fresh_rng() -> np.random.Generator:
    """A generator seeded 0 for this test alone (reproducible when run in isolation)."""
    return np.random.default_rng(0)


@pytest.fixture(params=sorted(PLATONIC), scope="session")
def platonic(request):
    """(name, vertices, faces, deficit per vertex) for each closed-form solid."""
    build, deficit = PLATONIC[request.param]
    v, f = build()
    return request.param, *_readonly(v, f), deficit


# --------------------------------------------------------------------------------------
# data meshes


@dataclass(frozen=True)
class DataMesh:
    """A mesh file read independently of shapequery: vertices and CSR faces."""

    name: str
    vertices: np.ndarray
    offsets: np.ndarray
    indices: np.ndarray

    @property
    def is_triangles(self) -> bool:
        return bool(np.all(np.diff(self.offsets) == 3))

    @property
    def triangles(self) -> np.ndarray:
        assert self.is_triangles, self.name
        return self.indices.reshape(-1, 3)

    def mesh(self) -> sq.Mesh:
        return sq.Mesh.from_csr(self.vertices, self.offsets, self.indices)

    def faces_list(self) -> list[np.ndarray]:
        return np.split(self.indices, self.offsets[1:-1])


def _read_off(path: Path) -> tuple[np.ndarray, list[list[int]]]:
    lines = [ln.split("#", 1)[0].split() for ln in path.read_text().splitlines()]
    lines = [ln for ln in lines if ln]
    assert lines[0][0].endswith("OFF"), path
    head = lines[0][1:] if len(lines[0]) > 1 else lines[1]
    body = lines[1:] if len(lines[0]) > 1 else lines[2:]
    nv, nf = int(head[0]), int(head[1])
    vertices = np.array([[float(x) for x in ln[:3]] for ln in body[:nv]], dtype=np.float64)
    faces = []
    for ln in body[nv : nv + nf]:
        k = int(ln[0])
        faces.append([int(x) for x in ln[1 : 1 + k]])
    return vertices.reshape(-1, 3), faces


def _read_obj(path: Path) -> tuple[np.ndarray, list[list[int]]]:
    text = path.read_text(errors="replace")
    text = re.sub(r"\\\r?\n", " ", text)  # line continuations
    vertices, faces = [], []
    for line in text.splitlines():
        if line.startswith("v "):
            vertices.append([float(x) for x in line.split()[1:4]])
        elif line.startswith("f "):
            face = []
            for token in line.split()[1:]:
                i = int(token.split("/")[0])
                face.append(i - 1 if i > 0 else len(vertices) + i)
            faces.append(face)
    return np.array(vertices, dtype=np.float64).reshape(-1, 3), faces


def _read_with_trimesh(path: Path) -> tuple[np.ndarray, np.ndarray]:
    trimesh = pytest.importorskip("trimesh")
    tm = trimesh.load(path, process=False, force="mesh")
    vertices = np.asarray(tm.vertices, dtype=np.float64)
    faces = np.asarray(tm.faces, dtype=np.int64)
    if path.suffix.lower() == ".stl":  # STL has no indices: merge exactly equal positions
        vertices, inverse = np.unique(vertices, axis=0, return_inverse=True)
        faces = inverse.reshape(-1)[faces]
    return vertices, faces


def find_data(name: str) -> Path | None:
    """The data file ``name`` (relative to a mesh folder), vendored first; None if absent."""
    for folder in DATA_DIRS:
        if (folder / name).is_file():
            return folder / name
    return None


def data_path(name: str) -> Path:
    """The data file ``name``; skips the test when it is absent (fails on CI when the
    outside folder exists, since then a missing file is a broken checkout)."""
    path = find_data(name)
    if path is not None:
        return path
    if os.environ.get("CI") and OUTSIDE_DIR.is_dir():
        pytest.fail(f"{name} is in neither {VENDORED_DIR} nor {OUTSIDE_DIR}")
    pytest.skip(f"{MISSING_DATA} {name} (set SHAPEQUERY_TEST_DATA; looked in {OUTSIDE_DIR})")


def pytest_terminal_summary(terminalreporter):
    reasons = [str(getattr(r, "longrepr", "")) for r in terminalreporter.stats.get("skipped", [])]
    missing = sum(MISSING_DATA in reason for reason in reasons)
    if missing:
        terminalreporter.write_line(
            f"{missing} tests skipped: their meshes are not redistributable and the outside "
            f"test data ({OUTSIDE_DIR}) is absent; set SHAPEQUERY_TEST_DATA to run them."
        )


@functools.cache
def load_data_mesh(name: str) -> DataMesh:
    """The data file ``name`` (see data_path), read without shapequery; cached."""
    path = data_path(name)
    if path.stat().st_size > MAX_BYTES:
        pytest.skip(f"{name} is larger than {MAX_BYTES} bytes")
    suffix = path.suffix.lower()
    if suffix in (".off", ".obj"):
        vertices, faces = (_read_off if suffix == ".off" else _read_obj)(path)
        sizes = np.array([len(f) for f in faces], dtype=np.int64)
        offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
        indices = np.array([i for f in faces for i in f], dtype=np.int64)
    else:
        vertices, tris = _read_with_trimesh(path)
        offsets = np.arange(0, 3 * len(tris) + 1, 3, dtype=np.int64)
        indices = tris.reshape(-1)
    vertices = np.ascontiguousarray(vertices)
    return DataMesh(name, *_readonly(vertices, offsets, indices))


def data_files() -> list[str]:
    """Every mesh file of the mesh folders (relative names), point clouds excluded."""
    return sorted(
        {
            p.relative_to(folder).as_posix()
            for folder in DATA_DIRS
            for p in folder.rglob("*")
            if p.suffix.lower() in (".off", ".obj", ".ply", ".stl")
            and p.stat().st_size <= MAX_BYTES
            and "milk" not in p.name
            and "table_scene" not in p.name
        }
    )


# --------------------------------------------------------------------------------------
# independent oracles shared by several test files


def random_rotation(seed: int) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    return Rotation.random(random_state=seed).as_matrix()


def subdivide(v: np.ndarray, f: np.ndarray, times: int = 1, project: bool = False):
    """1-to-4 midpoint subdivision of a triangle mesh (onto the unit sphere if project)."""
    v = np.asarray(v, dtype=np.float64)
    f = np.asarray(f, dtype=np.int64)
    for _ in range(times):
        e = np.sort(f[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
        n = len(v)
        unique, inverse = np.unique(e[:, 0] * n + e[:, 1], return_inverse=True)
        mid = (v[unique // n] + v[unique % n]) / 2
        if project:
            mid /= np.linalg.norm(mid, axis=1, keepdims=True)
        m = n + inverse.reshape(-1, 3)
        a, b, c = f.T
        f = np.concatenate(
            [
                np.stack([a, m[:, 0], m[:, 2]], 1),
                np.stack([b, m[:, 1], m[:, 0]], 1),
                np.stack([c, m[:, 2], m[:, 1]], 1),
                m,
            ]
        )
        v = np.concatenate([v, mid])
    return np.ascontiguousarray(v), np.ascontiguousarray(f)


def shuffled_vertices(v: np.ndarray, f: np.ndarray, seed: int = 0):
    """The same mesh with its vertices in random order (the faces keep theirs), as a
    scanned or merged mesh has: every face gathers its corners from all over memory.
    Returns (vertices, faces, perm) with new vertex i = old vertex perm[i]."""
    perm = np.random.default_rng(seed).permutation(len(v))
    new_id = np.empty_like(perm)
    new_id[perm] = np.arange(len(perm))
    return np.ascontiguousarray(np.asarray(v)[perm]), new_id[np.asarray(f)], perm


def perturbed_icosphere(subdivisions: int = 2, noise: float = 0.05, seed: int = 0):
    """An icosphere (built here, not by shapequery) with vertices moved radially at random:
    a closed genus-0 triangle mesh with unequal angles and areas."""
    v, f = icosahedron()
    v, f = subdivide(v / np.linalg.norm(v, axis=1, keepdims=True), f, subdivisions, project=True)
    r = 1 + noise * np.random.default_rng(seed).uniform(-1, 1, len(v))
    return np.ascontiguousarray(v * r[:, None]), f


# --------------------------------------------------------------------------------------
# numpy / scipy oracles of the documented topology definitions


# Every query as a function of the mesh only (options at their defaults and beyond),
# shared by the input-contract and the concurrency tests.
QUERIES = {
    "face_normals": sq.face_normals,
    "face_areas": sq.face_areas,
    "vertex_normals[angle]": lambda m: sq.vertex_normals(m, weighting="angle"),
    "vertex_normals[uniform]": lambda m: sq.vertex_normals(m, weighting="uniform"),
    "vertex_normals[area]": lambda m: sq.vertex_normals(m, weighting="area"),
    "vertex_normals[area_per_vertex]": lambda m: sq.vertex_normals(m, weighting="area_per_vertex"),
    "angle_deficits[gauss_bonnet]": lambda m: sq.angle_deficits(m, boundary="gauss_bonnet"),
    "angle_deficits[ignore]": lambda m: sq.angle_deficits(m, boundary="ignore"),
    "vertex_areas[voronoi]": lambda m: sq.vertex_areas(m, area="voronoi"),
    "vertex_areas[barycentric]": lambda m: sq.vertex_areas(m, area="barycentric"),
    "gaussian_curvature": sq.gaussian_curvature,
    "gaussian_curvature[barycentric]": lambda m: sq.gaussian_curvature(m, area="barycentric"),
    "gaussian_curvature[barycentric,ignore]": lambda m: sq.gaussian_curvature(
        m, area="barycentric", boundary="ignore"
    ),
    "topology.face_components": lambda m: sq.topology(m).face_components,
}
#: The queries defined on polygon meshes (mixed Voronoi areas need triangles).
POLYGON_QUERIES = {
    k: q for k, q in QUERIES.items() if "voronoi" not in k and k != "gaussian_curvature"
}
