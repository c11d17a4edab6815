"""Bounding volumes: axis-aligned and oriented boxes, spheres, minimal balls and circles, cylinders.

Every result is a frozen record with ``volume`` (``area`` for the circle) and a
``contains(points, tolerance=None)`` method; ``tolerance`` defaults to ``1e-12``
times the volume's size (radius or diagonal), the slack the exact solvers
guarantee, so a volume always contains the points it was built from.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from . import _core, _scale
from ._errors import InvalidInputError
from ._typing import BoolArray, BoxMethod, Float64Array, Int64Array, PointsLike, SphereMethod
from ._validate import choice, float_array, points_array, points_of, radii_array, real

__all__ = [
    "AxisAlignedBox",
    "Ball",
    "Circle",
    "Cylinder",
    "OrientedBox",
    "aabb",
    "bounding_cylinder",
    "bounding_sphere",
    "minimal_enclosing_ball",
    "minimal_enclosing_circle",
    "oriented_bounding_box",
]

_SPHERE = {"centroid": _core.SphereMethod.centroid, "ritter": _core.SphereMethod.ritter}
_BOX = {
    "pca": _core.BoxMethod.pca,
    "fast": _core.BoxMethod.fast,
    "search": _core.BoxMethod.search,
    "exact": _core.BoxMethod.exact,
}


def _slack(tolerance: float | None, size: float) -> float:
    if tolerance is None:
        return 1e-12 * size
    return real(tolerance, "tolerance", minimum=0)


def _vec(values: ArrayLike) -> Float64Array:
    a = np.array(values, dtype=np.float64)
    a.flags.writeable = False
    return a


@dataclass(frozen=True)
class AxisAlignedBox:
    """``lower <= p <= upper`` coordinate-wise; ``lower``, ``upper`` : (3,) float64."""

    lower: Float64Array
    upper: Float64Array

    @property
    def extents(self) -> Float64Array:
        return self.upper - self.lower

    @property
    def center(self) -> Float64Array:
        return (self.lower + self.upper) / 2

    @property
    def volume(self) -> float:
        return float(np.prod(self.extents))

    def contains(self, points: ArrayLike, *, tolerance: float | None = None) -> BoolArray:
        p = points_array(points, "points")
        t = _slack(tolerance, float(np.linalg.norm(self.extents)))
        inside: BoolArray = np.all((p >= self.lower - t) & (p <= self.upper + t), axis=1)
        return inside


@dataclass(frozen=True)
class Ball:
    """A ball; ``support`` lists the input indices on its boundary that determine it
    (empty for the quick bounding spheres)."""

    center: Float64Array
    radius: float
    support: Int64Array

    @property
    def volume(self) -> float:
        return 4.0 / 3.0 * math.pi * self.radius**3

    def contains(self, points: ArrayLike, *, tolerance: float | None = None) -> BoolArray:
        p = points_array(points, "points")
        t = _slack(tolerance, self.radius)
        inside: BoolArray = np.linalg.norm(p - self.center, axis=1) <= self.radius + t
        return inside


@dataclass(frozen=True)
class Circle:
    """A circle in the plane; ``support``: the 1 to 3 input indices on it that determine it."""

    center: Float64Array
    radius: float
    support: Int64Array

    @property
    def area(self) -> float:
        return math.pi * self.radius**2

    def contains(self, points: ArrayLike, *, tolerance: float | None = None) -> BoolArray:
        p = points_array(points, "points", dims=(2,))
        t = _slack(tolerance, self.radius)
        inside: BoolArray = np.linalg.norm(p - self.center, axis=1) <= self.radius + t
        return inside


@dataclass(frozen=True)
class OrientedBox:
    """``center + axes @ (s * extents / 2)`` for s in [-1, 1]^3.

    Attributes
    ----------
    center : (3,) float64
    axes : (3, 3) float64
        A rotation matrix (det = +1) whose columns are the box axes.
    extents : (3,) float64
        Full side lengths along the axes.
    volume : float
    """

    center: Float64Array
    axes: Float64Array
    extents: Float64Array
    volume: float

    @property
    def corners(self) -> Float64Array:
        """(8, 3) float64; corner i has sign (-1)^(bit k of i + 1) along axis k."""
        signs = np.array([[(i >> k & 1) * 2 - 1 for k in range(3)] for i in range(8)], float)
        return self.center + (signs * (self.extents / 2)) @ self.axes.T

    def contains(self, points: ArrayLike, *, tolerance: float | None = None) -> BoolArray:
        p = points_array(points, "points")
        t = _slack(tolerance, float(np.linalg.norm(self.extents)))
        local = (p - self.center) @ self.axes
        inside: BoolArray = np.all(np.abs(local) <= self.extents / 2 + t, axis=1)
        return inside


@dataclass(frozen=True)
class Cylinder:
    """A solid cylinder: axis segment ``center +- axis * height / 2``, ``radius``."""

    center: Float64Array
    axis: Float64Array
    radius: float
    height: float

    @property
    def volume(self) -> float:
        return math.pi * self.radius**2 * self.height

    def contains(self, points: ArrayLike, *, tolerance: float | None = None) -> BoolArray:
        p = points_array(points, "points")
        t = _slack(tolerance, math.hypot(2 * self.radius, self.height))
        r = p - self.center
        along = r @ self.axis
        radial = np.linalg.norm(r - np.outer(along, self.axis), axis=1)
        inside: BoolArray = (np.abs(along) <= self.height / 2 + t) & (radial <= self.radius + t)
        return inside


def aabb(points: PointsLike) -> AxisAlignedBox:
    """Axis-aligned bounding box (one parallel streaming pass).

    Parameters
    ----------
    points : (n, 3) float array-like, or a mesh (its vertices); n >= 1

    Examples
    --------
    >>> import shapequery as sq
    >>> box = sq.aabb([[0, 0, 0], [1, 2, 3], [-1, 0, 1]])
    >>> box.lower.tolist(), box.upper.tolist(), box.volume
    ([-1.0, 0.0, 0.0], [1.0, 2.0, 3.0], 12.0)
    """
    box = _core.aabb(points_of(points, "points"))
    return AxisAlignedBox(_vec(box.lower), _vec(box.upper))


def bounding_sphere(points: PointsLike, *, method: SphereMethod = "ritter") -> Ball:
    """A quick bounding sphere (not minimal; see :func:`minimal_enclosing_ball`).

    Parameters
    ----------
    points : (n, 3) float array-like, or a mesh; n >= 1
    method : {"ritter", "centroid"}
        ``"centroid"``: centre at the mean of the points, radius the largest
        distance to it (the lecture's "max of radius from some rough center").
        ``"ritter"``: Ritter (1990), the ball on a far pair grown in one pass;
        typically 5-20% larger than minimal.

    Examples
    --------
    >>> import shapequery as sq
    >>> s = sq.bounding_sphere([[-1, 0, 0], [1, 0, 0], [0, 0.5, 0]], method="centroid")
    >>> round(s.radius, 6)
    1.013794
    """
    array = points_of(points, "points")
    k = _scale.exponent(array)
    ball = _core.bounding_sphere(_scale.down(array, k), choice(method, "method", _SPHERE))
    return _ball(ball.center, ball.radius, np.zeros(0, dtype=np.int64), k)


def _ball(center: ArrayLike, radius: float, support: Int64Array, k: int) -> Ball:
    # a ball computed on input scaled by 2**-k
    radius = _scale.up(float(radius), k, "the radius", size=True)
    return Ball(_vec(_scale.up(np.asarray(center, dtype=np.float64), k, "the centre")), radius,
                support)


def minimal_enclosing_ball(points: PointsLike, radii: ArrayLike | None = None) -> Ball:
    """The smallest ball enclosing a point set, or a set of balls.

    Parameters
    ----------
    points : (n, 3) float array-like, or a mesh; n >= 1
        The points, or with ``radii`` the centres of the balls.
    radii : (n,) float array-like, optional
        Radii (finite, >= 0) of balls centred at ``points``: the smallest ball
        enclosing their union (CGAL's Min_sphere_of_spheres_d).

    Returns
    -------
    Ball
        Every input point (ball) lies within ``radius * (1 + 1e-12)`` of the centre;
        ``support`` holds the 1 to 4 points (balls) on the boundary that determine it.

    Notes
    -----
    For points: Welzl's algorithm with move-to-front and pivoting (Gaertner's
    miniball) solves a subset; Clarkson-style rounds stream all points once per
    round, in parallel, and add the farthest of those outside the ball to the
    subset; typically two or three streaming passes in all.

    Examples
    --------
    >>> import shapequery as sq
    >>> b = sq.minimal_enclosing_ball([[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 0], [0, -2, 0]])
    >>> b.center.round(12).tolist(), round(b.radius, 12), b.support.tolist()
    ([0.0, -0.5, 0.0], 1.5, [1, 4])
    >>> sq.minimal_enclosing_ball([[0, 0, 0], [4, 0, 0]], radii=[1, 1]).radius
    3.0
    """
    array = points_of(points, "points" if radii is None else "centers")
    if radii is None:
        k = _scale.exponent(array)
        ball = _core.minimal_enclosing_ball(_scale.down(array, k))
    else:
        # the rule of every ball query, though rescaling would cope with larger radii
        r = radii_array(radii, "radii", count=len(array))
        k = _scale.exponent(array, r)
        ball = _core.minimal_enclosing_ball_of_balls(_scale.down(array, k), _scale.down(r, k))
    return _ball(ball.center, ball.radius, ball.support, k)


def minimal_enclosing_circle(points: ArrayLike) -> Circle:
    """The smallest circle enclosing a planar point set (the solver of
    :func:`minimal_enclosing_ball`, in 2-D).

    Parameters
    ----------
    points : (n, 2) float array-like; n >= 1

    Examples
    --------
    >>> import shapequery as sq
    >>> c = sq.minimal_enclosing_circle([[0, 0], [4, 0], [0, 3]])  # a right triangle
    >>> c.center.tolist(), c.radius
    ([2.0, 1.5], 2.5)
    """
    array = points_array(points, "points", dims=(2,))
    k = _scale.exponent(array)
    circle = _core.minimal_enclosing_circle(_scale.down(array, k))
    ball = _ball(circle.center, circle.radius, circle.support, k)
    return Circle(ball.center, ball.radius, ball.support)


def oriented_bounding_box(points: PointsLike, *, method: BoxMethod = "exact") -> OrientedBox:
    """An oriented bounding box.

    Parameters
    ----------
    points : (n, 3) float array-like, or a mesh; spanning 3-D
    method : {"exact", "search", "fast", "pca"}
        ``"exact"`` (default): the minimum-volume enclosing box. By O'Rourke's
        theorem (1985) a minimal box has two adjacent faces each flush with an
        edge of the convex hull. For every pair of hull edges ``(e1, e2)`` the
        boxes with ``e1`` on a face of normal ``n1`` (on ``e1``'s Gauss arc) and
        ``e2`` on an adjacent face of normal ``n2 = ±n1 × e2`` (on ``e2``'s arc)
        form a one-parameter family; between the breakpoints where a supporting
        hull vertex changes (found by hill climbing over the hull's vertex graph),
        the volume is a ratio of polynomials, minimised exactly at the piece ends
        and at the real roots of its derivative's numerator (degree 7). The
        face-flush boxes are ends of these families. Unlike Jylanki (2015), who enumerates
        only the configurations with three edges or a face flush (optimal by
        conjecture), the whole families are minimised, so the result rests on
        O'Rourke's theorem alone. Floating-point arithmetic: minimal to rounding
        (about 1e-15 relative). Only the families that can hold a smaller box
        are solved: the box's volume is at least the product of the hull's
        widths along its three axes, bounded from below over each edge's arc
        (and over the part of it a family uses), and the partners of an edge
        are found by Jylanki's sidepodal search (a walk over the hull's edges
        whose arcs meet the band perpendicular to its arc) or, when fewer,
        from the edges sorted by their width bound. 5000 or 10^4 points on a
        sphere (every point a hull vertex, the hard case) take about 1.5 s of
        CPU time, 10^5 from 5 s to over a minute (see benchmarks/README.md).
        The axes come in a fixed order: by decreasing
        extent, the first two with their first nonzero component positive,
        the third their cross product.
        ``"pca"``: the eigenvectors of the points' covariance.
        ``"fast"``: the best of the PCA box and, for the 64 largest hull faces,
        the box with a face on that face (minimal-area rectangle of the
        projection, rotating calipers), refined by a local rotation search.
        ``"search"``: the best of the PCA box, the box flush with *every* hull face
        (exact over that family, the one trimesh and Open3D search) while the hull
        has at most ``2e7 / k`` faces for ``k`` hull vertices (about 3000 vertices),
        else that many of the largest faces, and the boxes with an axis
        perpendicular to two of the 48 longest hull edges with the optimal
        rectangle about it, the best eight refined by a local rotation search.
        ``"fast"`` and ``"search"`` are heuristics, not proven minimal.

    Returns
    -------
    OrientedBox

    Raises
    ------
    DegenerateInputError
        Fewer than 4 points, or points that do not span 3-D.

    Examples
    --------
    >>> import shapequery as sq
    >>> tet = [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]]
    >>> round(sq.oriented_bounding_box(tet).volume, 9)
    8.0
    """
    array = points_of(points, "points")
    k = _scale.exponent(array)
    box = _core.oriented_bounding_box(_scale.down(array, k), choice(method, "method", _BOX))
    axes = box.axes
    axes.flags.writeable = False
    center = _scale.up(np.asarray(box.center, dtype=np.float64), k, "the box's centre")
    extents = _scale.up(np.asarray(box.extents, dtype=np.float64), k, "the box's extents",
                        size=True)
    volume = _scale.up(float(box.volume), 3 * k, "the box's volume", size=True)
    return OrientedBox(_vec(center), axes, _vec(extents), volume)


def bounding_cylinder(points: PointsLike, axis: ArrayLike | None = None) -> Cylinder:
    """A bounding cylinder (the lecture's "common in early FPS games").

    Parameters
    ----------
    points : (n, 3) float array-like, or a mesh; n >= 1
    axis : (3,) float array-like, optional
        Given: the exact smallest cylinder with this axis direction (the minimal
        enclosing circle of the points projected along it, and their extent
        along it). Omitted: a **heuristic** search for the smallest volume over
        candidate axes (PCA and "fast" box axes, the 32 largest hull face normals,
        200 evenly spread directions), each evaluated exactly on the hull vertices,
        then a local search on the sphere of directions from the best three. Not
        proven minimal. The points must then span 3-D.

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> t = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    >>> ring = np.c_[np.cos(t), np.sin(t), np.zeros(12)]
    >>> c = sq.bounding_cylinder(np.vstack([ring, ring + [0, 0, 3]]), axis=[0, 0, 1])
    >>> round(c.radius, 12), round(c.height, 12), c.center.round(12).tolist()
    (1.0, 3.0, [0.0, 0.0, 1.5])
    """
    array = points_of(points, "points")
    if axis is not None:
        a = float_array(axis, "axis", columns=None).reshape(-1)
        if a.shape != (3,):
            raise InvalidInputError(f"axis must have shape (3,), got {np.shape(axis)}")
        if not np.all(np.isfinite(a)) or not np.any(a):
            raise InvalidInputError(f"axis must be a finite, non-zero vector, got {a.tolist()}")
        axis = [float(x) for x in _scale.down(a, _scale.exponent(a))]  # a direction
    k = _scale.exponent(array)
    c = _core.bounding_cylinder(_scale.down(array, k), axis)
    radius = _scale.up(float(c.radius), k, "the cylinder's radius", size=True)
    height = _scale.up(float(c.height), k, "the cylinder's height", size=True)
    center = _scale.up(np.asarray(c.center, dtype=np.float64), k, "the cylinder's centre")
    return Cylinder(_vec(center), _vec(c.axis), radius, height)
