"""Unions of balls: exact volume, distances to the boundary, the dual shape, the medial axis.

A union of balls is given by its centres ``(k, 3)`` and radii ``(k,)`` (any
finite radii >= 0; identical balls count once). The power diagram of the balls
(weights = squared radii) splits the union into convex pieces, one per ball:
the ball cut by its power cell (Amenta & Kolluri, "Accurate and Efficient
Unions of Balls", section 2). The exact volume sums those pieces; the dual
shape is their nerve, which is homotopy equivalent to the union (so its Euler
characteristic is the union's).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, cast

import numpy as np
from numpy.typing import ArrayLike

from . import _core, _scale
from ._dask import is_dask_array, map_point_chunks
from ._errors import InvalidInputError
from ._shapes import SimplicialComplex, UnionMedialAxis
from ._typing import Float64Array, Int64Array
from ._validate import (
    allocation,
    choice,
    integer,
    points_array,
    radii_array,
    rng_seed,
    thread_count,
)

__all__ = [
    "UnionBoundaryDistance",
    "UnionVolume",
    "dual_shape",
    "union_boundary_distance",
    "union_distance",
    "union_medial_axis",
    "union_volume",
]

VolumeMethod = Literal["exact", "monte_carlo"]
#: Monte Carlo samples of union_volume stream (no memory per sample) but cost about a
#: microsecond each per core: 2**32 is hours, so larger requests fail fast.
MONTE_CARLO_SAMPLES = 2**32
_METHOD = {
    "exact": _core.UnionVolumeMethod.exact,
    "monte_carlo": _core.UnionVolumeMethod.monte_carlo,
}


def _balls(centers: ArrayLike, radii: ArrayLike) -> tuple[Float64Array, Float64Array]:
    c = points_array(centers, "centers")
    # the one rule for radii (a finite square) before any rescaling can hide it
    return c, radii_array(radii, "radii", count=c.shape[0])


@dataclass(frozen=True)
class UnionVolume:
    """The volume of a union of balls.

    Attributes
    ----------
    volume : float
    standard_error : float
        One-sigma error of ``volume``: 0 for the exact method.
    ball_volumes : (k,) float64 or None
        Exact method: the volume of each ball cut by its power cell (these
        pieces tile the union; 0 for hidden balls and repeated identical
        balls). None for Monte Carlo.
    method : {"exact", "monte_carlo"}
    """

    volume: float
    standard_error: float
    ball_volumes: Float64Array | None
    method: str


def union_volume(
    centers: ArrayLike,
    radii: ArrayLike,
    *,
    method: VolumeMethod = "exact",
    samples: int = 1_000_000,
    seed: int = 0,
    threads: int | None = None,
) -> UnionVolume:
    """Volume of the union of balls.

    Parameters
    ----------
    centers : (k, 3) array_like
    radii : (k,) array_like
        Finite, >= 0.
    method : {"exact", "monte_carlo"}
        ``"exact"``: the regular triangulation of the centres weighted by
        ``radii**2`` gives every ball's power cell; each ball is cut by the
        power planes of its neighbours that cross it, and the volume of the cut
        ball is integrated in closed form face by face (divergence theorem
        about the centre). Error: rounding only. Centres that do not span 3-D
        (fewer than 4, coplanar) use the pairs of intersecting balls instead.
        ``"monte_carlo"``: ``samples`` points, each drawn uniformly in a ball
        chosen with probability proportional to its volume and weighted by
        1 / (number of balls containing it), an unbiased estimate with a
        one-sigma ``standard_error``.
    samples : int
        Monte Carlo only: number of points, in ``[2, 2**32)``. The standard error
        falls as ``1 / sqrt(samples)``, and ``2**32`` samples are already hours of
        work (about a microsecond each per core); ``"exact"`` is both faster and
        exact to rounding.
    seed : int
        Monte Carlo only: seed of the generator (same seed, same estimate).
    threads : int, optional
        Exact only: threads of the regular triangulation, as for
        :func:`shapequery.delaunay`.

    Returns
    -------
    UnionVolume

    Examples
    --------
    Two unit balls at distance 1: two balls less the lens, ``27 pi / 12``.

    >>> import numpy as np, shapequery as sq
    >>> u = sq.union_volume([[0, 0, 0], [1, 0, 0]], [1, 1])
    >>> round(u.volume, 6), round(27 * np.pi / 12, 6)
    (7.068583, 7.068583)
    >>> mc = sq.union_volume([[0, 0, 0], [1, 0, 0]], [1, 1], method="monte_carlo", samples=100000)
    >>> abs(mc.volume - u.volume) < 4 * mc.standard_error
    True
    """
    m = choice(method, "method", _METHOD)
    c, r = _balls(centers, radii)
    n_samples = integer(samples, "samples", minimum=2,
                        below=MONTE_CARLO_SAMPLES if m == _METHOD["monte_carlo"] else 2**63)
    k = _scale.exponent(c, r)
    u = _core.union_volume(_scale.down(c, k), _scale.down(r, k), m, n_samples, rng_seed(seed),
                           thread_count(threads))
    if not np.isfinite(u.volume):  # radii near 1e103 and up: r**3 overflows
        raise InvalidInputError("the union's volume exceeds the float64 range (about 1.8e308); "
                                "scale the balls down")
    return UnionVolume(
        volume=_scale.up(float(u.volume), 3 * k, "the union's volume", size=True),
        standard_error=_scale.up(float(u.standard_error), 3 * k),
        ball_volumes=_scale.up(u.ball_volumes, 3 * k) if method == "exact" else None,
        method=str(method),
    )


def union_distance(centers: ArrayLike, radii: ArrayLike, points: ArrayLike) -> Float64Array:
    """Signed distance from points to the boundary of a union of balls.

    Parameters
    ----------
    centers : (k, 3) array_like
    radii : (k,) array_like
    points : (q, 3) array_like
        Or a ``dask.array`` of them: the result is then a lazy dask array, each
        chunk of rows one call (the balls sent once to the workers).

    Returns
    -------
    (q,) float64
        Positive outside the union, negative inside, 0 on the boundary; +inf
        for every point when there are no balls. Exact on both sides: outside
        it is ``min_i(|x - c_i| - r_i)``; inside, the boundary is the union of
        the spheres' parts inside their own power cells (regular triangulation
        of the balls), and the nearest point of such a patch is the sphere's
        nearest point, or the nearest point of its circle with a neighbour, or
        a point where a common neighbour's sphere crosses that circle. A ball
        tree finds the spheres within reach. The cost per point grows with the
        number of spheres passing within the answer's distance of it (about
        0.3 ms a point in a union where every point is in ~5 balls).

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> d = sq.union_distance([[0, 0, 0], [1, 0, 0]], [1, 1], [[3, 0, 0], [0.5, 0, 0]])
    >>> np.round(d, 6)   # outside by 1; the middle is sqrt(3)/2 from the crease circle
    array([ 1.      , -0.866025])
    """
    c, r = _balls(centers, radii)
    if is_dask_array(points):
        # a dask.array.Array when the points are one (dask has no type stubs)
        return cast(Float64Array, map_point_chunks(_union_distance_of, (c, r), points, "points", np.float64))
    p = points_array(points, "points")
    k = _scale.exponent(c, r, p)
    d: Float64Array = _scale.up(
        _core.union_distance(_scale.down(c, k), _scale.down(r, k), _scale.down(p, k)), k)
    return d


def _union_distance_of(balls: tuple[np.ndarray, np.ndarray], points: ArrayLike) -> np.ndarray:
    """:func:`union_distance` with the balls as one argument (what a Dask chunk gets)."""
    return union_distance(balls[0], balls[1], points)


@dataclass(frozen=True)
class UnionBoundaryDistance:
    """How far the boundary of a union of balls strays from a sample.

    Attributes
    ----------
    max, mean : float
        Over the boundary points, the distance to the nearest sample (0 when
        there is no boundary point).
    points : (m, 3) float64
        The points drawn on the spheres that lie on the union's boundary
        (inside no other ball).
    ball : (m,) int64
        The ball each point lies on.
    distances : (m,) float64
        Each point's distance to its nearest sample.
    """

    max: float
    mean: float
    points: Float64Array
    ball: Int64Array
    distances: Float64Array


def union_boundary_distance(
    centers: ArrayLike,
    radii: ArrayLike,
    samples: ArrayLike,
    *,
    per_ball: int = 64,
    seed: int = 0,
) -> UnionBoundaryDistance:
    """Hausdorff-style distance from the boundary of a union of balls to samples.

    ``per_ball`` points are drawn uniformly on every sphere; those inside no
    other ball lie on the union's boundary, and each is measured to its nearest
    sample (a tree over the samples). With the union of a sample's inner polar
    balls, this is the one-sided distance the paper's Theorem 16 bounds.

    Parameters
    ----------
    centers : (k, 3) array_like
    radii : (k,) array_like
    samples : (n, 3) array_like
        At least one point.
    per_ball : int
        Points drawn on each sphere (>= 1).
    seed : int
        Seed of the generator (same seed, same points).

    Returns
    -------
    UnionBoundaryDistance

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> u = sq.union_boundary_distance([[0, 0, 0]], [1.0], [[0, 0, 0]], per_ball=10)
    >>> round(u.max, 12), len(u.points)
    (1.0, 10)
    """
    c, r = _balls(centers, radii)
    s = points_array(samples, "samples")
    n = integer(per_ball, "per_ball", minimum=1)
    allocation(n, "per_ball", items=n * len(c), bytes_each=40, what="points on the spheres")
    u = _core.union_boundary_distance(c, r, s, n, rng_seed(seed))
    return UnionBoundaryDistance(float(u.max), float(u.mean), u.points, u.ball, u.distances)


def dual_shape(centers: ArrayLike, radii: ArrayLike) -> SimplicialComplex:
    """The dual shape (dual complex) of a union of balls.

    Edelsbrunner's dual complex: a simplex for every set of balls whose pieces
    (each ball cut by its power cell) share a point. It is the weighted alpha
    shape at alpha = 0 over CGAL's ``Regular_triangulation_3`` (weights
    ``radii**2``), classified with exact predicates by the rule of CGAL's
    ``Fixed_alpha_shape_3``: all simplices it calls INTERIOR, REGULAR or
    SINGULAR), and by the nerve
    theorem it is homotopy equivalent to the union: the same Euler
    characteristic (a ring of balls: 0; one blob: 1; a hollow shell: 2).

    Parameters
    ----------
    centers : (k, 3) array_like
        Spanning 3-D (at least 4 distinct balls, not coplanar).
    radii : (k,) array_like

    Returns
    -------
    SimplicialComplex
        Over ``centers``; simplices list their vertices ascending, rows sorted.
        Identical balls appear once (the first); balls whose power cell misses
        them (covered by others) are in no simplex.

    Examples
    --------
    Four unit balls at the corners of a regular tetrahedron of edge 1.5 meet
    pairwise and all together: the complex is the solid tetrahedron.

    >>> import numpy as np, shapequery as sq
    >>> c = 1.5 / np.sqrt(8) * np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]])
    >>> k = sq.dual_shape(c, np.ones(4))
    >>> len(k.vertices), len(k.edges), len(k.triangles), len(k.tetrahedra), k.euler_characteristic
    (4, 6, 4, 1, 1)
    """
    c, r = _balls(centers, radii)
    e = _scale.exponent(c, r)  # the same complex at any scale
    k = _core.dual_shape(_scale.down(c, e), _scale.down(r, e))
    return SimplicialComplex(c, k.vertices, k.edges, k.triangles, k.tetrahedra)


def union_medial_axis(centers: ArrayLike, radii: ArrayLike) -> UnionMedialAxis:
    """The exact interior medial axis of a union of balls.

    The medial axis M of the union U is the closure of the points of U with two or
    more nearest points on its boundary. The construction is Amenta & Kolluri's ("The
    medial axis of a union of balls", Comput. Geom. 20, 2001), which joins Attali &
    Montanvert's characterisation to the combinatorics of the dual shape K (the
    weighted alpha complex at 0, :func:`dual_shape`). Let V be the vertices of the
    boundary of U: the points on three spheres inside no ball, which are where the
    power edges of K's triangles leave U. Then M is the union of

    * the simplices of K that are faces of no other simplex of K and are not
      tetrahedra, whole: a lone ball's centre, the segment of the centres of two balls
      that meet no third (their intersection circle is all boundary and every point
      of the segment is equidistant from it), the triangle of three centres whose
      power edge leaves U at both ends (its two boundary vertices are mirror images
      in the triangle's plane); and
    * the Voronoi diagram of V (its polygons, edges and vertices) inside the
      tetrahedra of K: in a tetrahedron of K every nearest boundary point is a vertex
      of the boundary, so M there is where two or more vertices are nearest. A lone
      tetrahedron's axis is the cone from the centre of its four boundary vertices
      over its six edges.

    The power diagram of the balls restricted to U is not part of it: on a power
    face inside U, the nearest boundary point is the nearer crease point, one.

    A facet of a tetrahedron of K can lie on such a bisector (the two vertices are
    mirror images in the plane of three centres whose spheres pass through both):
    that facet is a sheet of M.

    Each tetrahedron of K is clipped by the Voronoi cells of V that meet it (a walk
    over the Delaunay triangulation of V); corners are named by the planes they lie
    on, so neighbouring tetrahedra share them. The points lying on the centres'
    planes by construction (a bisector of two vertices on a common sphere passes
    through its centre) are put on them exactly. About as fast as the dual shape plus
    a Delaunay triangulation of V.

    Degenerate unions are decided as if every squared radius were larger by 1e-12 of
    the union's squared size: the inner polar balls of a sample all pass through it,
    so the cells of K there have power 0 up to rounding; K counts them in, V is read
    off K's flags (a triangle between a tetrahedron of K and a cell outside leaves U
    once, towards the outside cell; between two cells outside, twice), the copies of
    one vertex found from several triangles (computed in quadruple precision) are
    one, and a tetrahedron flat in a bisector (coplanar centres: the polar balls of
    one Voronoi face of the samples) counts its quadrilateral once. So the inner
    polar balls of 400-sample spheres and tori and of a 6,000-sample double torus
    give an axis of the solid's Euler characteristic (Theorem 14 of the paper).
    Known defect (issue 17): on 3,000-sample spheres and tori the polar balls still
    give a characteristic one or two off (some cells of nearly concentric polar
    balls are assembled twice); unions in general position are not affected.

    Parameters
    ----------
    centers : (k, 3) array_like
        Any number of balls, in any position (none: an empty complex).
    radii : (k,) array_like
        Finite, >= 0. Balls covered by others have no part in the axis; identical
        balls count once.

    Returns
    -------
    UnionMedialAxis
        Over its own points, each with its medial radius (its distance to the
        boundary of U). Its Euler characteristic is the union's (the axis is
        homotopy equivalent to it).

    Examples
    --------
    One ball: its centre. Four unit balls on a regular tetrahedron of edge 1.5: six
    triangles, from each edge to the centre.

    >>> import numpy as np, shapequery as sq
    >>> sq.union_medial_axis([[1, 2, 3]], [2.0]).points.tolist()
    [[1.0, 2.0, 3.0]]
    >>> c = 1.5 / np.sqrt(8) * np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]])
    >>> m = sq.union_medial_axis(c, np.ones(4))
    >>> len(m.points), len(m.edges), m.n_polygons, m.euler_characteristic
    (5, 10, 6, 1)
    """
    c, r = _balls(centers, radii)
    m = _core.union_medial_axis(c, r)
    return UnionMedialAxis(m.points, m.vertices, m.edges, m.triangles,
                           np.zeros((0, 4), np.int64), m.radii, m.polygon_offsets,
                           m.polygon_indices)
