"""Shared fixtures of the mesh-query tests: seeded randomness, closed-form solids, data meshes.

The solids are built here from their coordinates (not from ``shapequery.primitives``)
so that they are independent oracles. Data meshes come from ``/work/shared/data/meshes``
(``DATA_DIR``) and are read by the small readers below (OFF, OBJ) or by trimesh (PLY,
STL), never by ``shapequery.load``: the tests must not depend on the code under test to
produce their input. Tests that need the data directory are skipped when it is absent.
"""

from __future__ import annotations

import functools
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

DATA_DIR = Path(__file__).resolve().parents[3] / "shared" / "data" / "meshes"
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


@functools.cache
def load_data_mesh(name: str) -> DataMesh:
    """The data file ``name`` (relative to DATA_DIR), read without shapequery; cached."""
    path = DATA_DIR / name
    if not path.is_file():
        pytest.skip(f"data mesh {name} not found in {DATA_DIR}")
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
    """Every mesh file of the data directory (relative names), point clouds excluded."""
    if not DATA_DIR.is_dir():
        return []
    return sorted(
        str(p.relative_to(DATA_DIR))
        for p in DATA_DIR.rglob("*")
        if p.suffix.lower() in (".off", ".obj", ".ply", ".stl")
        and p.stat().st_size <= MAX_BYTES
        and "milk" not in p.name
        and "table_scene" not in p.name
    )


@pytest.fixture(scope="session")
def data_dir() -> Path:
    if not DATA_DIR.is_dir():
        pytest.skip(f"data directory {DATA_DIR} not found")
    return DATA_DIR


# --------------------------------------------------------------------------------------
# independent oracles shared by several test files


def edge_face_counts(offsets: np.ndarray, indices: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distinct undirected edges (sorted pairs) and how many face sides use each."""
    offsets = np.asarray(offsets)
    indices = np.asarray(indices)
    sizes = np.diff(offsets)
    face_of = np.repeat(np.arange(len(sizes)), sizes)
    pos = np.arange(len(indices))
    nxt = np.where(pos + 1 == offsets[face_of + 1], offsets[face_of], pos + 1)
    lo = np.minimum(indices, indices[nxt])
    hi = np.maximum(indices, indices[nxt])
    n = int(indices.max(initial=0)) + 1
    keys, counts = np.unique(lo * n + hi, return_counts=True)  # one int64 per edge: fast
    return np.stack([keys // n, keys % n], axis=1).reshape(-1, 2), counts


def euler_characteristic(offsets: np.ndarray, indices: np.ndarray) -> int:
    """V - E + F on the polygons as given (referenced vertices only), by numpy."""
    edges, _ = edge_face_counts(offsets, indices)
    n_faces = len(offsets) - 1
    return int(len(np.unique(indices)) - len(edges) + n_faces)


def as_csr(vertices, faces) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """CSR arrays of an (m, k) array or a list of faces."""
    faces = [list(map(int, f)) for f in faces]
    sizes = [len(f) for f in faces]
    offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    indices = np.array([i for f in faces for i in f], dtype=np.int64)
    return np.asarray(vertices, dtype=np.float64), offsets, indices


def scatter_add(index: np.ndarray, values: np.ndarray, length: int) -> np.ndarray:
    """out[i] = sum of values[j] with index[j] == i, for (k, 3) values (np.add.at, but fast)."""
    return np.stack(
        [np.bincount(index, weights=values[:, c], minlength=length) for c in range(3)], axis=1
    )


def reference_corner_angles(vertices, offsets, indices) -> np.ndarray:
    """Interior angle of every corner (CSR order), by numpy, from the documented definition.

    The angle between the edges to the next and the previous corner; in a face of more
    than 3 corners a corner whose turn (next - here) x (prev - here) opposes the face's
    Newell vector is reflex and gets 2*pi minus it; corners with a zero-length edge share
    equally what the other corners leave of (k - 2) * pi.
    """
    vertices = np.asarray(vertices, dtype=np.float64)
    offsets = np.asarray(offsets)
    indices = np.asarray(indices)
    if len(indices) == 0:
        return np.zeros(0)
    sizes = np.diff(offsets)
    face_of = np.repeat(np.arange(len(sizes)), sizes)
    pos = np.arange(len(indices))
    first, last = offsets[face_of], offsets[face_of + 1] - 1
    nxt = np.where(pos == last, first, pos + 1)
    prv = np.where(pos == first, last, pos - 1)
    p = vertices[indices]
    a, b = p[nxt] - p, p[prv] - p
    c = np.cross(a, b)
    theta = np.arctan2(np.linalg.norm(c, axis=1), np.einsum("ij,ij->i", a, b))
    rel = p - p[first]
    newell = scatter_add(face_of, np.cross(rel, rel[nxt]), len(sizes))
    reflex = (sizes[face_of] > 3) & (np.einsum("ij,ij->i", c, newell[face_of]) < 0)
    theta = np.where(reflex, 2 * np.pi - theta, theta)
    undefined = (np.einsum("ij,ij->i", a, a) == 0) | (np.einsum("ij,ij->i", b, b) == 0)
    defined_sum = np.bincount(face_of, weights=np.where(undefined, 0, theta), minlength=len(sizes))
    n_undefined = np.bincount(face_of, weights=undefined, minlength=len(sizes))
    rest = (sizes - 2) * np.pi - defined_sum
    share = np.where(rest > 0, rest / np.maximum(n_undefined, 1), 0.0)
    return np.where(undefined, share[face_of], theta)


def reference_deficits(vertices, offsets, indices, boundary: str = "gauss_bonnet") -> np.ndarray:
    """Angle deficits from reference_corner_angles and the rule stated in the docs:
    2*pi minus the angle sum at every referenced vertex ("ignore"), plus, for
    "gauss_bonnet", (c - 2) * pi / 2 for every edge end at the vertex, c being the
    number of faces of the edge."""
    n = len(vertices)
    indices = np.asarray(indices)
    theta = reference_corner_angles(vertices, offsets, indices)
    used = np.bincount(indices, minlength=n) > 0
    deficit = 2 * np.pi * used - np.bincount(indices, weights=theta, minlength=n)
    if boundary == "gauss_bonnet" and len(indices):
        edges, counts = edge_face_counts(offsets, indices)
        term = (counts - 2) * np.pi / 2
        deficit += np.bincount(edges[:, 0], weights=term, minlength=n)
        deficit += np.bincount(edges[:, 1], weights=term, minlength=n)
    return deficit


def newell_reference(points: np.ndarray) -> np.ndarray:
    """Newell's normal by the textbook edge formula N_x = sum (y_i - y_j)(z_i + z_j), ...
    (j = i + 1 cyclically): twice the vector area, written without the fan."""
    p = np.asarray(points, dtype=np.float64)
    q = np.roll(p, -1, axis=0)
    return np.array(
        [
            np.sum((p[:, 1] - q[:, 1]) * (p[:, 2] + q[:, 2])),
            np.sum((p[:, 2] - q[:, 2]) * (p[:, 0] + q[:, 0])),
            np.sum((p[:, 0] - q[:, 0]) * (p[:, 1] + q[:, 1])),
        ]
    )


def shoelace(xy: np.ndarray) -> float:
    """Signed area of a planar polygon given by 2-D coordinates."""
    x, y = np.asarray(xy, dtype=np.float64).T
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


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


def perturbed_icosphere(subdivisions: int = 2, noise: float = 0.05, seed: int = 0):
    """An icosphere (built here, not by shapequery) with vertices moved radially at random:
    a closed genus-0 triangle mesh with unequal angles and areas."""
    v, f = icosahedron()
    v, f = subdivide(v / np.linalg.norm(v, axis=1, keepdims=True), f, subdivisions, project=True)
    r = 1 + noise * np.random.default_rng(seed).uniform(-1, 1, len(v))
    return np.ascontiguousarray(v * r[:, None]), f


def unit(x):
    x = np.asarray(x, dtype=np.float64)
    n = np.linalg.norm(x, axis=-1, keepdims=True)
    return np.divide(x, n, out=np.zeros_like(x), where=n > 0)


def reference_vertex_normals(vertices, offsets, indices, weighting):
    """The documented definition in numpy: sum over corners of weight * unit face normal,
    normalised; the face normal and area from the textbook Newell formula."""
    sizes = np.diff(offsets)
    face_of = np.repeat(np.arange(len(sizes)), sizes)
    pos = np.arange(len(indices))
    nxt = np.where(pos + 1 == offsets[face_of + 1], offsets[face_of], pos + 1)
    p, q = vertices[indices], vertices[indices[nxt]]
    newell = scatter_add(
        face_of, np.cross(p, q), len(sizes)
    )  # sum p_i x p_{i+1}: twice the vector area
    area = np.linalg.norm(newell, axis=1) / 2
    face_unit = unit(newell)
    weight = {
        "uniform": np.ones(len(indices)),
        "area": area[face_of],
        "area_per_vertex": (area / sizes)[face_of],
        "angle": reference_corner_angles(vertices, offsets, indices),
    }[weighting]
    acc = scatter_add(indices, weight[:, None] * face_unit[face_of], len(vertices))
    return unit(acc)


# --------------------------------------------------------------------------------------
# numpy / scipy oracles of the documented topology definitions


def reference_topology(offsets, indices, n_vertices) -> dict:
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    offsets, indices = np.asarray(offsets), np.asarray(indices)
    sizes = np.diff(offsets)
    m = len(sizes)
    face_of = np.repeat(np.arange(m), sizes)
    pos = np.arange(len(indices))
    nxt = np.where(pos + 1 == offsets[face_of + 1], offsets[face_of], pos + 1)
    a, b = indices, indices[nxt]
    edges, counts = edge_face_counts(offsets, indices)
    used = np.bincount(indices, minlength=n_vertices) > 0

    def components(n, i, j):
        g = coo_matrix((np.ones(len(i)), (i, j)), shape=(n, n))
        return connected_components(g, directed=False)[1]

    # vertex-connected components of faces: union the vertices of each face
    vlabel = components(n_vertices, a, b)
    face_label = vlabel[indices[offsets[:-1]]] if m else np.zeros(0, dtype=np.int64)
    n_components = len(np.unique(vlabel[used]))
    # edge-connected: faces sharing an undirected edge
    n = max(n_vertices, 1)
    _, edge_id = np.unique(np.minimum(a, b) * n + np.maximum(a, b), return_inverse=True)
    edge_id = edge_id.reshape(-1)
    if m:
        # link every face side to the first face side of its edge
        first_face = np.full(len(edges), -1)
        first_face[edge_id[::-1]] = face_of[::-1]
        elabel = components(m, face_of, first_face[edge_id])
        n_edge_components = len(np.unique(elabel))
    else:
        n_edge_components = 0
    boundary = edges[counts == 1]
    on_boundary = np.zeros(n_vertices, dtype=bool)
    on_boundary[boundary.ravel()] = True
    blabel = (
        components(n_vertices, boundary[:, 0], boundary[:, 1])
        if len(boundary)
        else np.arange(n_vertices)
    )
    n_loops = len(np.unique(blabel[on_boundary]))
    # fans: at every vertex, the components of its link graph, whose nodes are the
    # neighbours and whose edges are the corners (prev -- next); a node is (v, u) -> v*n + u
    prv = indices[np.where(pos == offsets[face_of], offsets[face_of + 1] - 1, pos - 1)]
    node_keys, node_id = np.unique(np.concatenate([a * n + prv, a * n + b]), return_inverse=True)
    node_id = node_id.reshape(-1)
    half = len(a)
    if half:
        flabel = components(len(node_keys), node_id[:half], node_id[half:])
        centre = node_keys // n
        fans = np.zeros(n_vertices, dtype=np.int64)
        width = int(flabel.max()) + 1
        pairs = np.unique(centre * width + flabel)  # distinct (vertex, fan) pairs
        fans = np.bincount(pairs // width, minlength=n_vertices)
    else:
        fans = np.zeros(n_vertices, dtype=np.int64)
    # orientation: a directed edge used twice
    _, dcounts = np.unique(a * n + b, return_counts=True)
    oriented = bool((dcounts <= 1).all())
    return {
        "vertices": int(used.sum()),
        "edges": len(edges),
        "faces": m,
        "euler_characteristic": euler_characteristic(offsets, indices),
        "components": n_components,
        "edge_connected_components": n_edge_components,
        "boundary_edges": int((counts == 1).sum()),
        "boundary_loops": n_loops,
        "non_manifold_edges": int((counts > 2).sum()),
        "unreferenced_vertices": int((~used).sum()),
        "is_closed": bool(m > 0 and (counts == 2).all()),
        "is_edge_manifold": bool((counts <= 2).all()),
        "is_oriented": oriented,
        "non_manifold_vertices": int((fans > 1).sum()),
        "is_vertex_manifold": bool((fans <= 1).all()),
        "_face_label": face_label,
        "_vertex_label": vlabel,
        "_boundary_label": blabel,
        "_on_boundary": on_boundary,
    }


def reference_genus(offsets, indices, n_vertices, ref) -> int:
    """Sum over components of (2 - chi_c - b_c) / 2."""
    total = 0
    for c in np.unique(ref["_face_label"]):
        faces = np.flatnonzero(ref["_face_label"] == c)
        sub = [indices[offsets[f] : offsets[f + 1]] for f in faces]
        sub_offsets = np.concatenate([[0], np.cumsum([len(s) for s in sub])])
        chi = euler_characteristic(sub_offsets, np.concatenate(sub))
        verts = np.unique(np.concatenate(sub))
        loops = len(np.unique(ref["_boundary_label"][verts[ref["_on_boundary"][verts]]]))
        total += 2 - chi - loops
    assert total % 2 == 0
    return total // 2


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
