"""Poles of a surface sample (Amenta & Bern): :func:`poles`, the :class:`Poles` record.

The poles of a sample ``s`` are the two vertices of its Voronoi cell farthest
from it, one on either side of the surface; their Voronoi balls (centre the
pole, radius the distance to ``s``) are the polar balls (:mod:`shapequery.medial`).

Convex-hull samples have unbounded Voronoi cells. As in the paper, the samples
are enclosed in a large cube (centred on their bounding box, half-side
``box_scale`` times its diagonal) whose 8 corners join the Delaunay
triangulation: every Voronoi cell of a sample is then bounded, and the poles
that stand in for poles at infinity (Voronoi vertices of cells with a corner)
are marked ``from_box``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from . import _core, _scale
from ._errors import InvalidInputError
from ._shapes import Balls
from ._typing import BoolArray, Float64Array, Int64Array
from ._validate import finite_rows, index_array, points_array, radii_array, real, thread_count

__all__ = ["Poles", "check_poles", "poles"]


@dataclass(frozen=True)
class Poles:
    """The poles of ``n`` samples.

    A Voronoi vertex can be a pole of several samples: each is stored once.

    Attributes
    ----------
    centers : (m, 3) float64
        Pole centres (Voronoi vertices = Delaunay circumcentres).
    radii : (m,) float64
        Polar radii: the distance from the centre to the samples whose Voronoi
        cell it is a vertex of.
    sample_poles : (n, 2) int64
        The first and second pole of each sample, as indices into ``centers``.
    from_box : (m,) bool
        True for a Voronoi vertex of a cell with a corner of the enclosing
        cube: it stands in for a pole at infinity of a convex-hull sample.
    points : (n, 3) float64
        The samples.
    """

    centers: Float64Array
    radii: Float64Array
    sample_poles: Int64Array
    from_box: BoolArray
    points: Float64Array

    def __len__(self) -> int:
        return int(self.radii.shape[0])

    @property
    def first(self) -> Float64Array:
        """(n, 3) float64: each sample's first pole (its farthest Voronoi vertex)."""
        return self.centers[self.sample_poles[:, 0]]

    @property
    def second(self) -> Float64Array:
        """(n, 3) float64: each sample's second pole (the farthest on the other side)."""
        return self.centers[self.sample_poles[:, 1]]

    @property
    def first_radius(self) -> Float64Array:
        """(n,) float64: the radius of each sample's first polar ball."""
        return self.radii[self.sample_poles[:, 0]]

    @property
    def second_radius(self) -> Float64Array:
        """(n,) float64: the radius of each sample's second polar ball."""
        return self.radii[self.sample_poles[:, 1]]

    @property
    def owner(self) -> Int64Array:
        """(m,) int64: for each pole, the smallest index of a sample it is a pole of
        (``sample_poles`` lists them all)."""
        n = len(self.sample_poles)
        owner = np.full(len(self), n, dtype=np.int64)
        samples = np.repeat(np.arange(n, dtype=np.int64), 2)
        np.minimum.at(owner, self.sample_poles.reshape(-1), samples)
        return owner

    @property
    def balls(self) -> Balls:
        """All polar balls."""
        return Balls(self.centers, self.radii)


def poles(points: ArrayLike, *, threads: int | None = None,
          box_scale: float = 2.0) -> Poles:
    """The two poles of every sample of a surface (the Amenta-Bern rule).

    The 3-D Delaunay triangulation of the samples plus the 8 corners of an
    enclosing cube, then one pass over its cells that computes every
    circumcentre once: the first pole of a sample ``s`` is the farthest vertex
    ``p1`` of its Voronoi cell, the second the farthest vertex ``v`` with
    ``(v - s) . (p1 - s) < 0``.

    Parameters
    ----------
    points : (n, 3) array_like
        Samples of a surface, n >= 5, pairwise distinct, not coplanar. A
        little noise is welcome: points exactly on one sphere are a degenerate
        Delaunay input (the answer stays right, but CGAL falls back to exact
        arithmetic and runs several times slower).
    threads : int, optional
        As for :func:`delaunay`.
    box_scale : float, default 2.0
        Half-side of the enclosing cube in units of the diagonal of the
        samples' bounding box (>= 1).

    Returns
    -------
    Poles

    Raises
    ------
    InvalidInputError
        Fewer than 5 samples, a non-finite coordinate, or two equal samples
        (both indices named).
    DegenerateInputError
        The samples do not span space (the rank is named).

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> g = np.random.default_rng(0).normal(size=(2000, 3))
    >>> s = g / np.linalg.norm(g, axis=1, keepdims=True)   # the unit sphere
    >>> p = sq.poles(s)
    >>> # a convex surface: every first pole stands in for infinity, every second
    >>> # pole is (up to rounding) the centre, at distance 1
    >>> bool(p.from_box[p.sample_poles[:, 0]].all()), bool(np.abs(p.second_radius - 1).max() < 1e-6)
    (True, True)
    """
    p = points_array(points, "points", frozen=True)  # the record keeps it
    scale = real(box_scale, "box_scale", minimum=1)
    k = _scale.exponent(p)
    d = _core.poles(_scale.down(p, k), thread_count(threads), scale)
    centers, radii = _scale.up(d.centers, k, "a pole"), _scale.up(d.radii, k, "a polar radius", size=True)
    return Poles(centers=centers, radii=radii, sample_poles=d.sample_poles,
                 from_box=d.from_box.view(np.bool_), points=p)


def check_poles(p: Float64Array, value: object) -> Poles:
    """``value`` if it is a Poles record of the samples ``p``, else InvalidInputError."""
    if not isinstance(value, Poles):
        raise InvalidInputError(f"poles must be a Poles record, got {type(value).__name__}")
    # A record may be made by hand: every array is checked as a query's input is.
    centers = points_array(value.centers, "poles.centers")
    finite_rows(centers, "poles.centers")
    m = len(centers)
    radii = radii_array(value.radii, "poles.radii", count=m, per="pole")
    sample_poles = index_array(value.sample_poles, "poles.sample_poles", ndim=2)
    if sample_poles.shape[1:] != (2,) or len(sample_poles) != len(p):
        raise InvalidInputError(
            f"poles are of {sample_poles.shape[0]} samples, but points has {len(p)} rows")
    outside = np.flatnonzero(((sample_poles < 0) | (sample_poles >= m)).any(axis=1))
    if outside.size:
        i = int(outside[0])
        raise InvalidInputError(f"poles.sample_poles[{i}] = {sample_poles[i].tolist()} is out of "
                                f"range [0, {m})")
    from_box = np.asarray(value.from_box)
    if from_box.dtype != np.bool_ or from_box.shape != (m,):
        raise InvalidInputError(f"poles.from_box must be a ({m},) bool array, got "
                                f"{from_box.dtype} {from_box.shape}")
    finite_rows(p, "points")  # named before the comparison below, which NaN would fail
    if value.points is not p and not np.array_equal(value.points, p):
        raise InvalidInputError("poles were computed for other points than these")
    if any(a is not b for a, b in ((centers, value.centers), (radii, value.radii),
                                   (sample_poles, value.sample_poles))):
        return Poles(centers, radii, sample_poles, from_box, value.points)
    return value

