"""Random samples of a mesh surface: :func:`sample_surface`."""

from __future__ import annotations

from typing import NamedTuple

from . import _core, _scale
from ._mesh import as_mesh
from ._typing import Float64Array, Int64Array, MeshLike
from ._validate import allocation, integer, rng_seed

__all__ = ["SurfaceSamples", "sample_surface"]


class SurfaceSamples(NamedTuple):
    """Points on a surface and the face each lies on; unpacks as ``points, face_index``.

    Attributes
    ----------
    points : (count, 3) float64
    face_index : (count,) int64
    """

    points: Float64Array
    face_index: Int64Array


def sample_surface(mesh: MeshLike, count: int, *, seed: int = 0) -> SurfaceSamples:
    """Points drawn independently and uniformly by area on a mesh's surface.

    Parameters
    ----------
    mesh : Mesh, trimesh.Trimesh, or (vertices, faces)
        Triangles are sampled as they are; a polygon of more than 3 corners as the fan
        of triangles about its vertex centroid (the polygon itself when it is
        star-shaped about that centroid, e.g. convex). Zero-area faces get no samples.
    count : int
        Number of samples (>= 0).
    seed : int
        Seed (>= 0) of the generator (mt19937_64, in blocks of 65536 samples each
        seeded with ``(seed, block)``): the same mesh, count and seed give the same
        samples on every machine and thread count.

    Returns
    -------
    SurfaceSamples
        ``(points, face_index)``: (count, 3) float64 and (count,) int64.

    Raises
    ------
    InvalidInputError
        A negative or non-integer count or seed, or an invalid mesh.
    DegenerateInputError
        ``count > 0`` and the surface has zero area.

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> points, faces = sq.sample_surface(sq.primitives.icosphere(2), 1000, seed=1)
    >>> points.shape, faces.dtype.name
    ((1000, 3), 'int64')
    >>> bool(abs(np.linalg.norm(points, axis=1) - 1).max() < 0.05)  # near the unit sphere
    True
    """
    m = as_mesh(mesh)
    n = allocation(integer(count, "count"), "count", bytes_each=32, what="samples")
    k = _scale.exponent(m.vertices)
    s = _core.sample_surface(*_scale.mesh_args(m, k), n, rng_seed(seed))
    return SurfaceSamples(_scale.up(s.points, k), s.face_index)

