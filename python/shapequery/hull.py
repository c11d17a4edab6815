"""Convex hulls (the lecture's methods 1-3) and the point-in-convex-hull test."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from typing import cast

from numpy.typing import ArrayLike

from . import _core, _scale
from ._dask import is_dask_array, map_point_chunks
from ._mesh import Mesh
from ._typing import BoolArray, Float64Array, HullMethod, Int64Array, PointsLike
from ._validate import choice, finite_rows, flag, index_array, points_array, points_of, real

__all__ = ["ConvexHull", "convex_hull", "in_convex_hull"]

_METHOD = {"quickhull": _core.HullMethod.quickhull, "delaunay": _core.HullMethod.delaunay}


@dataclass(frozen=True)
class ConvexHull:
    """The convex hull of a point set: a closed, outward-oriented mesh.

    Attributes
    ----------
    mesh : Mesh
        Over the hull vertices: outward triangles, or with ``merge_coplanar=True``
        planar convex polygons (exactly coplanar adjacent triangles merged; a vertex
        can be collinear with its neighbours where quickhull kept a point on an edge).
    vertex_indices : (k,) int64
        Input index of every hull vertex, increasing (``mesh.vertices ==
        points[vertex_indices]``); of coincident input points, the first.
    triangles : (m, 3) int64
        Outward triangles into ``mesh.vertices`` (also when the faces are polygons).
    volume, area : float
    """

    mesh: Mesh
    vertex_indices: Int64Array
    triangles: Int64Array
    volume: float
    area: float

    @property
    def vertices(self) -> Float64Array:
        """(k, 3) float64: the hull vertices."""
        return self.mesh.vertices

    def contains(
        self, queries: ArrayLike, *, tolerance: float | None = None, exact: bool = False
    ) -> BoolArray:
        """``in_convex_hull(self, queries, ...)``."""
        return in_convex_hull(self, queries, tolerance=tolerance, exact=exact)


def convex_hull(
    points: PointsLike, *, method: HullMethod = "quickhull", merge_coplanar: bool = False
) -> ConvexHull:
    """Convex hull of a 3-D point set, with exact predicates.

    Parameters
    ----------
    points : (n, 3) float array-like, or a Mesh / trimesh.Trimesh (its vertices)
    method : {"quickhull", "delaunay"}
        ``"quickhull"``: CGAL's convex_hull_3 after an Akl-Toussaint filter (points
        strictly inside the polytope of the extreme points along 26, then 160,
        directions are dropped first: they cannot be hull vertices; the test keeps
        a wide rounding margin, so no vertex is ever lost). ``"delaunay"``: the
        exterior boundary of CGAL's 3-D Delaunay triangulation (the lecture's
        method 3), an independent check; it also keeps, as vertices, input points
        that lie inside a hull face or edge, which quickhull drops (except, rarely,
        a point on an edge of real scan data: then it stays a vertex).
    merge_coplanar : bool
        Return the faces as convex polygons ("the faces of a convex hull are always
        convex"): edge-adjacent triangles are merged when exactly coplanar.

    Returns
    -------
    ConvexHull

    Raises
    ------
    DegenerateInputError
        Fewer than 4 points, or all points coincident, collinear or coplanar (the
        message gives the rank found). No lower-dimensional hull is returned.
    InvalidInputError
        Wrong shape, non-finite coordinates, unknown method.

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> cube = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    >>> points = np.vstack([cube, [[0.5, 0.5, 0.5]]])
    >>> hull = sq.convex_hull(points)
    >>> hull.vertex_indices.tolist(), len(hull.triangles), round(hull.volume, 12)
    ([0, 1, 2, 3, 4, 5, 6, 7], 12, 1.0)
    >>> sq.convex_hull(points, merge_coplanar=True).mesh.face_sizes.tolist()
    [4, 4, 4, 4, 4, 4]
    """
    chosen = choice(method, "method", _METHOD)
    array = points_of(points, "points")
    k = _scale.exponent(array)
    r = _core.convex_hull(_scale.down(array, k), chosen, flag(merge_coplanar, "merge_coplanar"))
    triangles = r.triangles
    # the input rows themselves, not the scaled ones scaled back
    vertices = array[r.vertex_indices] if k else r.vertices
    if merge_coplanar:
        mesh = Mesh.from_csr(vertices, r.offsets, r.indices)
    else:
        mesh = Mesh(vertices, triangles)
    volume = _scale.up(float(r.volume), 3 * k, "the hull's volume", size=True)
    area = _scale.up(float(r.area), 2 * k, "the hull's area", size=True)
    return ConvexHull(
        mesh=mesh,
        vertex_indices=r.vertex_indices,
        triangles=triangles,
        volume=volume,
        area=area,
    )


def in_convex_hull(
    hull_or_points: ConvexHull | PointsLike,
    queries: ArrayLike,
    *,
    tolerance: float | None = None,
    exact: bool = False,
) -> BoolArray:
    """Which query points lie in a convex hull: the lecture's half-space test.

    A query is inside when, for every face, the dot product of the face's outward
    unit normal with the vector from the face to the query is at most
    ``tolerance``. Instead of testing every face, the face through which the ray
    from the hull's centre to the query leaves is found by hill-climbing over the
    face graph (the simplex method on the polar polytope; exactly coplanar faces
    merged), from a start looked up in a cube map of directions: a query costs a
    few dot products. The answer is always that of the full test: a query is
    outside for certain when one face plane is farther than ``tolerance``, inside
    for certain when the tetrahedron of the hull's centre and a triangle of the
    face found contains it (exact predicates); any other query is checked
    against every face.

    Parameters
    ----------
    hull_or_points : ConvexHull, or points / a mesh whose hull is computed first
    queries : (q, 3) float array-like
        Or a ``dask.array`` of them: the result is then a lazy dask array, each
        chunk of rows one call (the hull sent once to the workers).
    tolerance : float >= 0, optional
        Distance outside a face plane still counted as inside. Default
        ``1e-12`` times the diagonal of the hull's bounding box, so that the hull's
        own vertices and points on its faces are inside despite rounding.
    exact : bool
        Decide with exact orientation predicates (``tolerance`` ignored): points on
        the boundary are inside (the hull is closed). A query is certified inside by
        exact containment in a tetrahedron of the face found and the centre, and
        outside by an exact positive orientation; otherwise every face is tested.

    Returns
    -------
    inside : (q,) bool

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> tet = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    >>> sq.in_convex_hull(tet, [[0.1, 0.1, 0.1], [1, 1, 1], [0.5, 0.5, 0.0]]).tolist()
    [True, False, True]
    >>> sq.in_convex_hull(tet, [[0.5, 0.5, 0.0], [0.5, 0.5, 1e-17]], exact=True).tolist()
    [True, False]
    """
    if is_dask_array(queries):
        hull = (hull_or_points if isinstance(hull_or_points, ConvexHull)
                else convex_hull(hull_or_points))
        # a dask.array.Array when the points are one (dask has no type stubs)
        return cast(BoolArray, map_point_chunks(in_convex_hull, hull, queries, "queries", np.bool_,
                                tolerance=tolerance, exact=exact))
    q = points_array(queries, "queries")
    if isinstance(hull_or_points, ConvexHull):
        # canonical arrays even for a record made by hand (int32 triangles, say)
        v = points_array(hull_or_points.vertices, "hull.vertices")
        triangles = index_array(hull_or_points.triangles, "hull.triangles", ndim=2)
        k = _scale.exponent(v, q)
        v = _scale.down(v, k)
    else:  # the hull of the scaled points: its volume need not be representable
        points = points_of(hull_or_points, "points")  # convex_hull's word, as before
        finite_rows(points, "points")
        k = _scale.exponent(points, q)
        hull = convex_hull(_scale.down(points, k))
        v, triangles = hull.vertices, hull.triangles
    if tolerance is None:
        tol = 1e-12 * float(np.linalg.norm(v.max(axis=0) - v.min(axis=0)))
    else:  # a length, scaled with the points (to 0 where it is negligible beside them)
        tol = math.ldexp(real(tolerance, "tolerance", minimum=0), -k)
    out = _core.in_convex_hull(v, triangles, _scale.down(q, k), tol, flag(exact, "exact"))
    return out.view(np.bool_)
