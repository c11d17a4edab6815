"""Small generated meshes: the report's demo shape and analytic test shapes."""

from __future__ import annotations

import numpy as np

from ._errors import InvalidInputError
from ._mesh import Mesh
from ._validate import allocation, integer, real

__all__ = ["icosphere", "torus"]


def torus(
    major_radius: float = 1.0,
    minor_radius: float = 0.4,
    *,
    major_segments: int = 48,
    minor_segments: int = 24,
) -> Mesh:
    """A closed quad torus (genus 1) about the z axis.

    Every quad is an isosceles trapezoid (symmetric about the meridian plane
    between its two rings), hence planar: the mesh obeys Descartes' theorem
    exactly, with chi = 0.

    Parameters
    ----------
    major_radius, minor_radius : float
        Distance from the axis to the tube's centre, and the tube's radius;
        0 < minor_radius < major_radius.
    major_segments, minor_segments : int
        Quads around the axis and around the tube, each at least 3.

    Returns
    -------
    Mesh
        major_segments * minor_segments vertices and quads, outward-oriented.
    """
    major_segments = integer(major_segments, "major_segments", minimum=3)
    minor_segments = integer(minor_segments, "minor_segments", minimum=3)
    allocation(major_segments, "major_segments", items=major_segments * minor_segments,
               bytes_each=56, what="vertices and quads")
    major_radius = real(major_radius, "major_radius", minimum=0, open_minimum=True)
    minor_radius = real(minor_radius, "minor_radius", minimum=0, open_minimum=True)
    if not 0 < minor_radius < major_radius:
        raise InvalidInputError(
            f"torus needs 0 < minor_radius < major_radius, got {minor_radius}, {major_radius}"
        )
    u = 2 * np.pi * np.arange(major_segments) / major_segments
    v = 2 * np.pi * np.arange(minor_segments) / minor_segments
    uu, vv = np.meshgrid(u, v, indexing="ij")
    ring = major_radius + minor_radius * np.cos(vv)
    vertices = np.stack(
        [ring * np.cos(uu), ring * np.sin(uu), minor_radius * np.sin(vv)], axis=-1
    ).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(major_segments), np.arange(minor_segments), indexing="ij")
    i1, j1 = (i + 1) % major_segments, (j + 1) % minor_segments

    def at(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        flat: np.ndarray = (a * minor_segments + b).reshape(-1)
        return flat

    quads = np.stack([at(i, j), at(i1, j), at(i1, j1), at(i, j1)], axis=1)
    return Mesh(vertices, quads)


def icosphere(subdivisions: int = 3, radius: float = 1.0) -> Mesh:
    """A triangulated sphere: an icosahedron split 1-to-4 ``subdivisions`` times, projected.

    Parameters
    ----------
    subdivisions : int
        0 gives the icosahedron (12 vertices, 20 faces); each step multiplies
        the face count by 4.
    radius : float
        Every vertex lies on the sphere of this radius about the origin.

    Returns
    -------
    Mesh
        Outward-oriented, closed, genus 0.
    """
    subdivisions = integer(subdivisions, "subdivisions", minimum=0)
    # 20 * 4**s faces of 24 bytes and half as many vertices of 24 bytes; s capped so
    # that the count stays a small int (4**64 faces fit nowhere anyway)
    allocation(subdivisions, "subdivisions", items=20 * 4 ** min(subdivisions, 64),
               bytes_each=36, what="faces and their vertices")
    radius = real(radius, "radius", minimum=0, open_minimum=True)
    t = (1 + 5**0.5) / 2
    vertices = np.array(
        [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t],
         [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]],
        dtype=np.float64,
    )
    faces = np.array(
        [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4],
         [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8],
         [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]],
        dtype=np.int64,
    )
    vertices /= np.linalg.norm(vertices, axis=1, keepdims=True)
    for _ in range(subdivisions):
        edges = np.sort(faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
        unique, inverse = np.unique(edges, axis=0, return_inverse=True)
        mid = vertices[unique].mean(axis=1)
        mid /= np.linalg.norm(mid, axis=1, keepdims=True)
        m = len(vertices) + inverse.reshape(-1, 3)  # midpoints of edges 01, 12, 20
        a, b, c = faces.T
        faces = np.concatenate(
            [np.stack([a, m[:, 0], m[:, 2]], 1), np.stack([b, m[:, 1], m[:, 0]], 1),
             np.stack([c, m[:, 2], m[:, 1]], 1), m]
        )
        vertices = np.concatenate([vertices, mid])
    return Mesh(vertices * radius, faces)
