"""Face and vertex normals and face areas (the lecture's methods 1, 2, 2a and 3)."""

from __future__ import annotations

from . import _core, _scale
from ._mesh import as_mesh
from ._typing import Float64Array, MeshLike, Weighting
from ._validate import choice

__all__ = ["face_areas", "face_normals", "vertex_normals"]

_WEIGHTING = {
    "uniform": _core.NormalWeighting.uniform,
    "area": _core.NormalWeighting.area,
    "area_per_vertex": _core.NormalWeighting.area_per_vertex,
    "angle": _core.NormalWeighting.angle,
}


def face_normals(mesh: MeshLike) -> Float64Array:
    """Unit normal of every face, by Newell's method.

    The Newell vector ``N = sum_i (v_i - v_0) x (v_{i+1} - v_0)`` is twice the
    face's vector area: exact for planar polygons, convex or not, and for a
    non-planar polygon the normal of the plane of its largest projection.

    Parameters
    ----------
    mesh : Mesh, trimesh.Trimesh, or (vertices, faces)

    Returns
    -------
    normals : (m, 3) float64
        Zero rows for faces of zero area.

    Examples
    --------
    >>> import shapequery as sq
    >>> sq.face_normals(([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]])).tolist()
    [[0.0, 0.0, 1.0]]
    """
    m = as_mesh(mesh)
    return _core.face_normals(*_scale.mesh_args(m, _scale.exponent(m.vertices)))


def face_areas(mesh: MeshLike) -> Float64Array:
    """Area of every face: half the length of its Newell vector.

    Exact for planar polygons (convex or not); for a non-planar polygon, the
    area of its projection on the plane of its Newell normal.

    Parameters
    ----------
    mesh : Mesh, trimesh.Trimesh, or (vertices, faces)

    Returns
    -------
    areas : (m,) float64

    Examples
    --------
    >>> import shapequery as sq
    >>> sq.face_areas(([[0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0]], [[0, 1, 2, 3]])).tolist()
    [2.0]
    """
    m = as_mesh(mesh)
    k = _scale.exponent(m.vertices)
    areas: Float64Array = _scale.up(_core.face_areas(*_scale.mesh_args(m, k)), 2 * k,
                                    "a face area", size=True)
    return areas


def vertex_normals(mesh: MeshLike, *, weighting: Weighting = "angle") -> Float64Array:
    """Unit normal at every vertex: a weighted mean of the incident faces' unit normals.

    Parameters
    ----------
    mesh : Mesh, trimesh.Trimesh, or (vertices, faces)
    weighting : {"angle", "uniform", "area", "area_per_vertex"}, default "angle"
        ``"uniform"``: the mean of the incident face normals (method 1 of the
        lecture). ``"area"``: weighted by face area (method 2).
        ``"area_per_vertex"``: weighted by face area divided by the face's
        vertex count (method 2a). ``"angle"``: weighted by the face's interior
        angle at the vertex (method 3), which does not change when a face is
        split into a fan of triangles. Interior angles are true interior angles:
        a reflex corner of a non-convex polygon gets an angle above pi.

    Returns
    -------
    normals : (n, 3) float64
        Unit rows; a zero row for a vertex used by no face, or whose weighted
        sum vanishes (e.g. one touched only by zero-area faces, which
        contribute nothing).

    Examples
    --------
    >>> import shapequery as sq
    >>> square = ([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2, 3]])
    >>> sq.vertex_normals(square)[0].tolist()
    [0.0, 0.0, 1.0]
    """
    w = choice(weighting, "weighting", _WEIGHTING)
    m = as_mesh(mesh)
    return _core.vertex_normals(*_scale.mesh_args(m, _scale.exponent(m.vertices)), w)
