"""Angle deficits and discrete Gaussian curvature."""

from __future__ import annotations

from . import _core, _scale
from ._mesh import as_mesh
from ._typing import BoundaryRule, Float64Array, MeshLike, VertexArea
from ._validate import choice

__all__ = ["angle_deficits", "gaussian_curvature", "vertex_areas"]

_BOUNDARY = {"gauss_bonnet": _core.BoundaryRule.gauss_bonnet, "ignore": _core.BoundaryRule.ignore}
_AREA = {"barycentric": _core.VertexArea.barycentric, "voronoi": _core.VertexArea.voronoi}


def angle_deficits(mesh: MeshLike, *, boundary: BoundaryRule = "gauss_bonnet") -> Float64Array:
    """Angle deficit at every vertex: 2*pi (pi on a boundary) minus the sum of its corner angles.

    Parameters
    ----------
    mesh : Mesh, trimesh.Trimesh, or (vertices, faces)
    boundary : {"gauss_bonnet", "ignore"}, default "gauss_bonnet"
        ``"gauss_bonnet"``: 2*pi minus the angle sum at interior vertices, pi
        minus it at vertices of a simple boundary. In general every edge at a
        vertex that has c faces adds (c - 2) * pi / 2 to the vertex (a boundary
        edge end takes pi / 2, a non-manifold edge gives some back), which makes
        the sum over all vertices exactly ``2 * pi * chi`` (chi = V - E + F, as
        :func:`topology` counts it) for every mesh of planar faces, closed or
        not: Descartes' theorem for closed meshes, discrete Gauss-Bonnet with
        geodesic-curvature boundary terms otherwise. ``"ignore"``: 2*pi minus
        the angle sum at every vertex, which is what trimesh
        (``vertex_defects``) and libigl (``gaussian_curvature``) compute; it
        obeys the theorem on closed meshes only.

    Returns
    -------
    deficits : (n,) float64
        0 for a vertex used by no face.

    Notes
    -----
    Corner angles are interior angles: a reflex corner of a non-convex polygon
    gets an angle above pi. A non-planar polygon's corner angles are the 3-D
    angles between its edges and need not sum to (k - 2) * pi, so on meshes
    with non-planar faces the theorem holds only approximately. A corner with
    a zero-length edge (coincident vertices) gets an equal share of what the
    face's other angles leave of (k - 2) * pi.

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> tetrahedron = ([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]],
    ...                [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
    >>> np.allclose(sq.angle_deficits(tetrahedron), np.pi)
    True
    """
    rule = choice(boundary, "boundary", _BOUNDARY)
    m = as_mesh(mesh)
    return _core.angle_deficits(*_scale.mesh_args(m, _scale.exponent(m.vertices)), rule)


def vertex_areas(mesh: MeshLike, *, area: VertexArea = "voronoi") -> Float64Array:
    """The area each vertex stands for; the areas sum to the mesh's total face area.

    Parameters
    ----------
    mesh : Mesh, trimesh.Trimesh, or (vertices, faces)
    area : {"voronoi", "barycentric"}, default "voronoi"
        ``"barycentric"``: every face gives area / k to each of its k vertices.
        ``"voronoi"``: the mixed Voronoi area of Meyer et al. (2003), libigl's
        ``massmatrix(..., MASSMATRIX_TYPE_VORONOI)``; triangle meshes only.

    Returns
    -------
    areas : (n,) float64

    Raises
    ------
    NotSupportedError
        ``area="voronoi"`` on a mesh with non-triangle faces.
    """
    a = choice(area, "area", _AREA)
    m = as_mesh(mesh)
    k = _scale.exponent(m.vertices)
    areas: Float64Array = _scale.up(_core.vertex_areas(*_scale.mesh_args(m, k), a), 2 * k,
                                    "a vertex area", size=True)
    return areas


def gaussian_curvature(
    mesh: MeshLike, *, area: VertexArea = "voronoi", boundary: BoundaryRule = "gauss_bonnet"
) -> Float64Array:
    """Discrete Gaussian curvature: the angle deficit divided by the vertex area.

    Parameters
    ----------
    mesh : Mesh, trimesh.Trimesh, or (vertices, faces)
    area : {"voronoi", "barycentric"}, default "voronoi"
        The vertex area, as in :func:`vertex_areas`.
    boundary : {"gauss_bonnet", "ignore"}, default "gauss_bonnet"
        The deficit rule, as in :func:`angle_deficits`.

    Returns
    -------
    curvature : (n,) float64
        NaN where the vertex area is zero (a vertex in no face, or touched only
        by zero-area faces).

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> sphere = sq.primitives.icosphere(4)
    >>> bool(np.allclose(sq.gaussian_curvature(sphere), 1.0, rtol=0.05))
    True
    """
    a = choice(area, "area", _AREA)
    rule = choice(boundary, "boundary", _BOUNDARY)
    m = as_mesh(mesh)
    k = _scale.exponent(m.vertices)
    # NaN where the vertex area is zero, as documented; no inf from the scaling
    curvature: Float64Array = _scale.up(
        _core.gaussian_curvature(*_scale.mesh_args(m, k), a, rule), -2 * k)
    return curvature
