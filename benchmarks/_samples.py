"""Inputs shared by the benchmarks: point samples, and the data meshes with a stand-in
generated from a vendored mesh where the outside data is absent (a clone alone)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np

REPO = Path(__file__).resolve().parent.parent
# The redistributable meshes, vendored with the tests (the same names as outside).
VENDORED = REPO / "tests" / "data" / "meshes"
# The meshes whose licence keeps them out of the repository: as the tests find them.
DATA = Path(os.environ.get("SHAPEQUERY_TEST_DATA", REPO.parent / "shared" / "data" / "meshes"))
# A closed genus-7 CAD part (4,772 faces): four rounds of subdivision give 1,221,632.
STAND_IN_BASES = ("trimesh/fixed_top.ply", "trimesh/torus.STL")
LARGE_FACES = 10**6


def torus_samples(n: int, seed: int = 1, major: float = 1.0, minor: float = 0.35,
                  noise: float = 1e-3) -> np.ndarray:
    """Area-uniform samples of a torus (rejection on the minor angle), Gaussian noise of
    ``noise * minor``: points near, not on, a surface (exactly cospherical or coplanar
    samples would force CGAL into exact arithmetic)."""
    rng = np.random.default_rng(seed)
    out = []
    count = 0
    while count < n:
        u = rng.random(2 * n) * 2 * np.pi
        v = rng.random(2 * n) * 2 * np.pi
        keep = rng.random(2 * n) < (major + minor * np.cos(v)) / (major + minor)
        u, v = u[keep], v[keep]
        ring = major + minor * np.cos(v)
        out.append(np.column_stack([ring * np.cos(u), ring * np.sin(u), minor * np.sin(v)]))
        count += len(u)
    p = np.concatenate(out)[:n]
    return p + rng.normal(scale=noise * minor, size=p.shape)


def find_mesh(name: str) -> Path | None:
    """The data mesh ``name`` (relative to the mesh folder): vendored, else outside."""
    for folder in (VENDORED, DATA):
        if (folder / name).is_file():
            return folder / name
    return None


def subdivide(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One round of 1-to-4 midpoint subdivision of a triangle mesh: the same surface with
    four times the faces. The vertex order is the one subdivision gives: the old vertices,
    then one midpoint per edge in the order the faces first meet the edges; each face's
    four children are consecutive. So neighbouring faces keep neighbouring vertices, as in
    a mesh from a scanner or a mesher."""
    n = len(vertices)
    corner_edges = np.stack([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]], axis=1)
    ends = np.sort(corner_edges.reshape(-1, 2), axis=1)
    _, first, inverse = np.unique(ends[:, 0] * n + ends[:, 1], return_index=True,
                                  return_inverse=True)
    by_appearance = np.argsort(first, kind="stable")
    rank = np.empty_like(by_appearance)
    rank[by_appearance] = np.arange(len(by_appearance))
    mid = (n + rank[inverse.reshape(-1)]).reshape(-1, 3)  # midpoints of edges 01, 12, 20
    a, b = ends[first[by_appearance]].T
    new_vertices = np.concatenate([vertices, 0.5 * (vertices[a] + vertices[b])])
    f0, f1, f2 = faces.T
    m01, m12, m20 = mid.T
    children = np.stack([np.column_stack([f0, m01, m20]), np.column_stack([m01, f1, m12]),
                         np.column_stack([m20, m12, f2]), np.column_stack([m01, m12, m20])],
                        axis=1)
    return new_vertices, children.reshape(-1, 3).astype(np.int64)


def shuffled(vertices: np.ndarray, faces: np.ndarray,
             seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """The same mesh with its vertices in random order (faces keep theirs): every face
    then gathers its corners from all over memory, the worst case for a cache."""
    perm = np.random.default_rng(seed).permutation(len(vertices))  # new position -> old id
    new_id = np.empty_like(perm)
    new_id[perm] = np.arange(len(perm))
    return np.ascontiguousarray(vertices[perm]), new_id[faces]


def stand_in_mesh(min_faces: int = LARGE_FACES, *, shuffle: bool = False) -> tuple[Any, str]:
    """(sq.Mesh, description): a vendored mesh subdivided until it has at least
    ``min_faces`` faces, with subdivision's vertex order or (``shuffle``) a random one."""
    import shapequery as sq

    for base in STAND_IN_BASES:
        path = find_mesh(base)
        if path is not None:
            break
    else:
        raise FileNotFoundError(f"none of {', '.join(STAND_IN_BASES)} under {VENDORED} or {DATA}")
    mesh = sq.load(path)
    vertices, faces = np.asarray(mesh.vertices), np.asarray(mesh.triangles, dtype=np.int64)
    rounds = 0
    while len(faces) < min_faces:
        vertices, faces = subdivide(vertices, faces)
        rounds += 1
    if shuffle:
        vertices, faces = shuffled(vertices, faces)
    order = "shuffled vertices" if shuffle else "subdivision's vertex order"
    return sq.Mesh(vertices, faces), f"{base} subdivided {rounds}x ({order})"

