"""Delaunay and regular triangulations, Voronoi and power diagrams of 2-D and 3-D points.

The triangulations are CGAL's (``Delaunay_triangulation_2/3``,
``Regular_triangulation_2/3``) over a kernel with exact predicates: the
combinatorics are exact, and cospherical input (a grid, the corners of a cube)
is resolved by symbolic perturbation, so every simplex has positive volume.
Points exactly on one sphere make every predicate fall back to exact
arithmetic and run several times slower than points in general position.

Weights are squared radii: the weighted point ``(p, w)`` is the ball of centre
``p`` and radius ``sqrt(w)``, and its power distance to ``x`` is
``|x - p|**2 - w``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from . import _core, _scale
from ._errors import InvalidInputError
from ._typing import BoolArray, Float64Array, Int64Array
from ._validate import float_array, index_array, integer, points_array, thread_count

__all__ = [
    "ClippedCells",
    "PowerDiagram",
    "Triangulation",
    "delaunay",
    "power_diagram",
    "regular_triangulation",
    "voronoi",
]


def _weights(weights: ArrayLike, n: int) -> Float64Array:
    array = float_array(weights, "weights", columns=None, frozen=True)  # the record keeps it
    if array.shape != (n,):
        raise InvalidInputError(f"weights must have shape ({n},), got {tuple(array.shape)}")
    return array


def _nbytes(*arrays: Any) -> int:
    return int(sum(a.nbytes for a in arrays if isinstance(a, np.ndarray)))


@dataclass(frozen=True)
class Triangulation:
    """A Delaunay or regular triangulation of 2-D or 3-D points.

    Attributes
    ----------
    points : (n, d) float64
        The input points (the array the triangulation was built from).
    simplices : (t, d + 1) int64
        Triangles (counter-clockwise) or tetrahedra (positive volume:
        ``det[b - a, c - a, d - a] > 0``) as indices into ``points``.
    neighbors : (t, d + 1) int64
        ``neighbors[s, i]`` is the simplex across the facet opposite vertex
        ``i`` of simplex ``s``; -1 across the convex hull (as in scipy).
    hull_facets : (h, d) int64
        Convex hull edges (2-D, counter-clockwise around the hull) or
        triangles (3-D, counter-clockwise seen from outside).
    vertex_map : (n,) int64
        The point whose vertex represents each input point: itself, or the
        smallest index among exact duplicates (same coordinates, and same
        weight in a regular triangulation); -1 for a hidden point.
    n_vertices : int
        Distinct points that are vertices.
    weights : (n,) float64 or None
        The weights of a regular triangulation; None for a Delaunay one.
    """

    points: Float64Array
    simplices: Int64Array
    neighbors: Int64Array
    hull_facets: Int64Array
    vertex_map: Int64Array
    n_vertices: int
    weights: Float64Array | None = None

    @property
    def dim(self) -> int:
        """2 or 3."""
        return int(self.points.shape[1])

    @property
    def n_simplices(self) -> int:
        return int(self.simplices.shape[0])

    @property
    def hidden(self) -> Int64Array:
        """(k,) int64: the input points whose (power) cell is empty; none in a Delaunay one."""
        return np.flatnonzero(self.vertex_map < 0).astype(np.int64)

    @property
    def nbytes(self) -> int:
        """Bytes held by the output arrays (not counting the input points)."""
        return _nbytes(self.simplices, self.neighbors, self.hull_facets, self.vertex_map)

    def find_simplex(self, queries: ArrayLike) -> Int64Array:
        """The simplex containing each query point, -1 outside the convex hull.

        A point on a facet shared by several simplices gets one of them. Exact
        orientation tests; a walk through ``neighbors`` from the previous
        query's simplex, with the queries in spatial order.

        Parameters
        ----------
        queries : (m, d) array_like

        Returns
        -------
        (m,) int64
        """
        q = points_array(queries, "queries", dims=(self.dim,))
        # canonical arrays even for a record made by hand (int32 simplices, say)
        return _core.locate(points_array(self.points, "points", dims=(self.dim,)),
                            index_array(self.simplices, "simplices", ndim=2),
                            index_array(self.neighbors, "neighbors", ndim=2), q)

    #: Alias of :meth:`find_simplex` (CGAL's name).
    locate = find_simplex


def delaunay(points: ArrayLike, *, threads: int | None = None) -> Triangulation:
    """Delaunay triangulation of 2-D or 3-D points.

    Parameters
    ----------
    points : (n, 2) or (n, 3) array_like
    threads : int, optional
        Worker threads for 3-D input: None = one per core (``SHAPEQUERY_NUM_THREADS``
        caps it; below 100000 points the insertion stays sequential), 1 =
        sequential, k = CGAL's parallel (TBB) insertion with k threads. The
        simplices do not depend on it for points in general position (their
        order does). 2-D input is always sequential.

    Returns
    -------
    Triangulation
        Exact duplicates are merged (``vertex_map``).

    Raises
    ------
    DegenerateInputError
        When the points do not span the plane (2-D) or space (3-D): collinear
        or coplanar input, or fewer than d + 1 distinct points.

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> t = sq.delaunay(np.array([[0, 0], [1, 0], [0, 1], [1, 1.1]]))
    >>> t.simplices.shape, len(t.hull_facets)
    ((2, 3), 4)
    >>> t.find_simplex([[0.2, 0.2], [5, 5]])
    array([ 0, -1])
    """
    p = points_array(points, "points", dims=(2, 3), frozen=True)
    k = _scale.exponent(p)  # the same simplices, in the same order, at any scale
    return _triangulation(_core.delaunay(_scale.down(p, k), thread_count(threads)), p, None)


def regular_triangulation(
    points: ArrayLike, weights: ArrayLike, *, threads: int | None = None
) -> Triangulation:
    """Regular (weighted Delaunay) triangulation of weighted 2-D or 3-D points.

    Parameters
    ----------
    points : (n, 2) or (n, 3) array_like
    weights : (n,) array_like
        Squared radii: point ``i`` is the ball of radius ``sqrt(weights[i])``;
        the power distance of ``x`` is ``|x - points[i]|**2 - weights[i]``.
        Any finite value (negative ones too). Equal weights give
        :func:`delaunay`.
    threads : int, optional
        As for :func:`delaunay`.

    Returns
    -------
    Triangulation
        Points whose power cell is empty are hidden: not vertices,
        ``vertex_map`` -1, listed by ``Triangulation.hidden``.

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> p = np.array([[0, 0, 0], [4, 0, 0], [0, 4, 0], [0, 0, 4], [0.5, 0.5, 0.5]])
    >>> t = sq.regular_triangulation(p, [9, 9, 9, 9, 0.01])
    >>> t.hidden
    array([4])
    """
    p = points_array(points, "points", dims=(2, 3), frozen=True)
    w = _weights(weights, p.shape[0])
    k = _scale.exponent(p)
    t = _core.regular_triangulation(_scale.down(p, k), _scale.down(w, 2 * k), thread_count(threads))
    return _triangulation(t, p, w)


@dataclass(frozen=True)
class ClippedCells:
    """Cells clipped to the bounds, as closed convex polygons (2-D) or polyhedra (3-D).

    Cell ``i`` is the part of the bounds closer (in power distance) to point
    ``i`` than to any other point. Points outside the bounds keep the part of
    their cell inside (often empty), so the volumes sum to the volume of the
    bounds. Merged duplicates (other than their representative) and hidden
    points have empty cells.

    Attributes
    ----------
    volumes : (n,) float64
        Volume (3-D) or area (2-D) of every cell; 0 for empty cells.
    centroids : (n, d) float64
        NaN rows for empty cells.
    vertices : (m, d) float64
        The corners of all cells; cell ``i`` owns rows
        ``vertex_offsets[i]:vertex_offsets[i + 1]``. A cell inside the bounds
        is built from its ridges (no clipping), so cospherical input gives it
        coincident corners and zero-area faces (one per Delaunay neighbour).
    vertex_offsets : (n + 1,) int64
    face_offsets, face_vertices : int64
        The faces of all cells in CSR form, indices into ``vertices``:
        polygons counter-clockwise seen from outside the cell (3-D), or edges
        of 2 vertices counter-clockwise around the cell (2-D).
    face_neighbors : int64
        The point on the other side of each face; -1 on the bounds.
    cell_face_offsets : (n + 1,) int64
        Cell ``i`` has faces ``cell_face_offsets[i]:cell_face_offsets[i + 1]``.
    """

    volumes: Float64Array
    centroids: Float64Array
    vertices: Float64Array
    vertex_offsets: Int64Array
    face_offsets: Int64Array
    face_vertices: Int64Array
    face_neighbors: Int64Array
    cell_face_offsets: Int64Array

    def faces(self, cell: int) -> list[Int64Array]:
        """The faces of one cell, each an array of indices into ``vertices``."""
        cell = integer(cell, "cell", below=len(self.cell_face_offsets) - 1)
        first, last = self.cell_face_offsets[cell], self.cell_face_offsets[cell + 1]
        o = self.face_offsets
        return [self.face_vertices[o[f] : o[f + 1]] for f in range(first, last)]

    @property
    def nbytes(self) -> int:
        return _nbytes(*(getattr(self, f) for f in self.__dataclass_fields__))


@dataclass(frozen=True)
class PowerDiagram:
    """A Voronoi diagram (``triangulation.weights is None``) or power diagram.

    Attributes
    ----------
    triangulation : Triangulation
        The dual (Delaunay or regular) triangulation.
    vertices : (t, d) float64
        Vertex ``s`` is the circumcentre (weighted: the point of equal power
        distance) of simplex ``s``, so vertices share the simplices' indices.
        Cospherical points give coincident vertices (one per simplex).
    cell_offsets, cell_vertices : int64
        The vertices of the cell of every input point in CSR form
        (``cell_offsets`` has n + 1 entries): counter-clockwise in 2-D,
        ascending in 3-D. Empty for merged duplicates and hidden points.
    cell_unbounded : (n,) bool
        Points on the convex hull, whose cells are unbounded.
    ridge_points : (r, 2) int64
        The two points of every ridge (one per triangulation edge), ascending.
    ridge_offsets, ridge_vertices : int64
        Each ridge's vertices in cyclic order (CSR); an unbounded ridge starts
        with -1, the vertex at infinity (scipy's convention). In 3-D the order
        is counter-clockwise seen from the second point (the normal points
        from ``ridge_points[r, 0]`` to ``ridge_points[r, 1]``). Every
        triangulation edge has a ridge (qhull leaves out those of hull edges
        in a single tetrahedron).
    cells : ClippedCells or None
        The cells clipped to ``bounds``, when bounds were given.
    """

    triangulation: Triangulation
    vertices: Float64Array
    cell_offsets: Int64Array
    cell_vertices: Int64Array
    cell_unbounded: BoolArray
    ridge_points: Int64Array
    ridge_offsets: Int64Array
    ridge_vertices: Int64Array
    cells: ClippedCells | None

    @property
    def points(self) -> Float64Array:
        return self.triangulation.points

    def cell(self, i: int) -> Int64Array:
        """Vertex indices of the cell of point ``i``."""
        i = integer(i, "i", below=len(self.cell_offsets) - 1)
        return self.cell_vertices[self.cell_offsets[i] : self.cell_offsets[i + 1]]

    def ridge(self, r: int) -> Int64Array:
        """Vertex indices of ridge ``r`` (-1 first when it is unbounded)."""
        r = integer(r, "r", below=len(self.ridge_offsets) - 1)
        return self.ridge_vertices[self.ridge_offsets[r] : self.ridge_offsets[r + 1]]

    @property
    def nbytes(self) -> int:
        """Bytes held by the output arrays, triangulation and clipped cells included."""
        own = _nbytes(self.vertices, self.cell_offsets, self.cell_vertices, self.cell_unbounded,
                      self.ridge_points, self.ridge_offsets, self.ridge_vertices)
        return own + self.triangulation.nbytes + (self.cells.nbytes if self.cells else 0)


def _bounds(bounds: Any, halfspaces: Any, dim: int) -> tuple[Any, Any, Any]:
    if bounds is None:
        if halfspaces is not None:
            raise InvalidInputError("halfspaces need bounds: give the box that contains them")
        return None, None, None
    try:
        lo, hi = bounds
    except (TypeError, ValueError):
        raise InvalidInputError(
            f"bounds must be a pair (lo, hi) of {dim} coordinates each, got {bounds!r}"
        ) from None
    lo = np.ascontiguousarray(float_array(lo, "bounds lo", columns=None).reshape(-1))
    hi = np.ascontiguousarray(float_array(hi, "bounds hi", columns=None).reshape(-1))
    if lo.shape != (dim,) or hi.shape != (dim,):
        raise InvalidInputError(
            f"bounds must be (lo, hi) with {dim} coordinates each, got {lo.shape} and {hi.shape}"
        )
    h = None if halfspaces is None else float_array(halfspaces, "halfspaces", columns=dim + 1)
    return lo, hi, h


def _scaled_bounds(lo: Any, hi: Any, h: Any, k: int) -> tuple[Any, Any, Any]:
    """Bounds and half-spaces ``a . x <= b`` for points times 2**-k: b scales, a does not."""
    if not k or lo is None:
        return lo, hi, h
    if h is not None:
        h = h.copy()
        h[:, -1] = _scale.down(h[:, -1], k)
    return _scale.down(lo, k), _scale.down(hi, k), h


def _triangulation(
    t: _core.Triangulation, points: Float64Array, weights: Float64Array | None
) -> Triangulation:
    return Triangulation(points=points, simplices=t.simplices, neighbors=t.neighbors,
                         hull_facets=t.hull_facets, vertex_map=t.vertex_map,
                         n_vertices=int(t.n_vertices), weights=weights)


def _cells(c: _core.ClippedCells, k: int) -> ClippedCells:
    dim = c.centroids.shape[1]
    return ClippedCells(volumes=_scale.up(c.volumes, dim * k, "a cell's volume", size=True),
                        centroids=_scale.up(c.centroids, k),
                        vertices=_scale.up(c.vertices, k, "a cell's corner"),
                        vertex_offsets=c.vertex_offsets, face_offsets=c.face_offsets,
                        face_vertices=c.face_vertices, face_neighbors=c.face_neighbors,
                        cell_face_offsets=c.cell_face_offsets)


def _diagram(
    d: _core.PowerDiagram, points: Float64Array, weights: Float64Array | None, k: int
) -> PowerDiagram:
    """The record of a diagram the core computed on ``points * 2**-k``."""
    cells = d.cells
    return PowerDiagram(
        triangulation=_triangulation(d.triangulation, points, weights),
        vertices=_scale.up(d.vertices, k, "a diagram vertex"),
        cell_offsets=d.cell_offsets,
        cell_vertices=d.cell_vertices,
        cell_unbounded=d.cell_unbounded.view(np.bool_),
        ridge_points=d.ridge_points,
        ridge_offsets=d.ridge_offsets,
        ridge_vertices=d.ridge_vertices,
        cells=None if cells is None else _cells(cells, k),
    )


def voronoi(
    points: ArrayLike,
    *,
    bounds: tuple[ArrayLike, ArrayLike] | None = None,
    halfspaces: ArrayLike | None = None,
    threads: int | None = None,
) -> PowerDiagram:
    """Voronoi diagram of 2-D or 3-D points: the dual of :func:`delaunay`.

    Parameters
    ----------
    points : (n, 2) or (n, 3) array_like
    bounds : (lo, hi), optional
        A box; every cell is then also clipped to it (``PowerDiagram.cells``).
    halfspaces : (k, d + 1) array_like, optional
        Rows ``(a, b)`` of half-spaces ``a . x <= b`` that cut the box down
        to a convex polytope (needs ``bounds``).
    threads : int, optional
        As for :func:`delaunay`; the clipping uses one worker per core.

    Returns
    -------
    PowerDiagram

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> g = np.random.default_rng(0).random((50, 3))
    >>> v = sq.voronoi(g, bounds=([0, 0, 0], [1, 1, 1]))
    >>> round(float(v.cells.volumes.sum()), 12)
    1.0
    """
    p = points_array(points, "points", dims=(2, 3), frozen=True)
    lo, hi, h = _bounds(bounds, halfspaces, p.shape[1])
    k = _scale.exponent(p, *(a for a in (lo, hi) if a is not None))
    d = _core.voronoi(_scale.down(p, k), thread_count(threads), *_scaled_bounds(lo, hi, h, k))
    return _diagram(d, p, None, k)


def power_diagram(
    points: ArrayLike,
    weights: ArrayLike,
    *,
    bounds: tuple[ArrayLike, ArrayLike] | None = None,
    halfspaces: ArrayLike | None = None,
    threads: int | None = None,
) -> PowerDiagram:
    """Power (Laguerre) diagram of weighted points: the dual of :func:`regular_triangulation`.

    Parameters
    ----------
    points : (n, 2) or (n, 3) array_like
    weights : (n,) array_like
        Squared radii (see :func:`regular_triangulation`).
    bounds, halfspaces, threads
        As for :func:`voronoi`.

    Returns
    -------
    PowerDiagram
        Its vertices are the weighted circumcentres; hidden points have empty
        cells. Equal weights give :func:`voronoi`.

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> p = np.array([[0.25, 0.5], [0.75, 0.5], [0.5, 0.1], [0.5, 0.9]])
    >>> pd = sq.power_diagram(p, [0.1, 0.0, 0.0, 0.0], bounds=([0, 0], [1, 1]))
    >>> bool(pd.cells.volumes[0] > pd.cells.volumes[1]), round(float(pd.cells.volumes.sum()), 12)
    (True, 1.0)
    """
    p = points_array(points, "points", dims=(2, 3), frozen=True)
    w = _weights(weights, p.shape[0])
    lo, hi, h = _bounds(bounds, halfspaces, p.shape[1])
    k = _scale.exponent(p, *(a for a in (lo, hi) if a is not None))
    d = _core.power_diagram(_scale.down(p, k), _scale.down(w, 2 * k), thread_count(threads),
                            *_scaled_bounds(lo, hi, h, k))
    return _diagram(d, p, w, k)

