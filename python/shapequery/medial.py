"""Poles and polar balls of a surface sample (Amenta & Bern; Amenta & Kolluri).

The poles of a sample ``s`` are the two vertices of its Voronoi cell farthest
from it, one on either side of the surface; their Voronoi balls (centre the
pole, radius the distance to ``s``) are the polar balls. For a dense sample the
inner polar balls approximate the medial balls of the solid, their union the
solid, and the inner poles its medial axis (Amenta & Kolluri, "Accurate and
efficient unions of balls", 2000).

Convex-hull samples have unbounded Voronoi cells. As in the paper, the samples
are enclosed in a large cube (centred on their bounding box, half-side
``box_scale`` times its diagonal) whose 8 corners join the Delaunay
triangulation: every Voronoi cell of a sample is then bounded, and the poles
that stand in for poles at infinity (Voronoi vertices of cells with a corner)
are marked ``from_box``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Literal, Optional

import numpy as np
from numpy.typing import ArrayLike

from . import _core
from ._errors import InvalidInputError
from ._shapes import Balls
from ._validate import float_array, points_array
from .diagrams import _threads, voronoi
from .mass import contains

__all__ = ["PolarBalls", "Poles", "inner_balls", "polar_balls", "poles", "voronoi_balls"]

#: How polar balls were labelled inner / outer.
LabelMethod = Literal["mesh", "normals", "power_crust"]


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

    centers: np.ndarray
    radii: np.ndarray
    sample_poles: np.ndarray
    from_box: np.ndarray
    points: np.ndarray

    def __len__(self) -> int:
        return int(self.radii.shape[0])

    @property
    def first(self) -> np.ndarray:
        """(n, 3) float64: each sample's first pole (its farthest Voronoi vertex)."""
        return self.centers[self.sample_poles[:, 0]]

    @property
    def second(self) -> np.ndarray:
        """(n, 3) float64: each sample's second pole (the farthest on the other side)."""
        return self.centers[self.sample_poles[:, 1]]

    @property
    def first_radius(self) -> np.ndarray:
        """(n,) float64: the radius of each sample's first polar ball."""
        return self.radii[self.sample_poles[:, 0]]

    @property
    def second_radius(self) -> np.ndarray:
        """(n,) float64: the radius of each sample's second polar ball."""
        return self.radii[self.sample_poles[:, 1]]

    @property
    def owner(self) -> np.ndarray:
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


def poles(points: ArrayLike, *, threads: Optional[int] = None,  # noqa: UP007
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
    p = points_array(points, "points")
    scale = float(box_scale)
    if not math.isfinite(scale) or scale < 1:
        raise InvalidInputError(f"box_scale must be a finite number >= 1, got {box_scale!r}")
    d = _core.poles(p, _threads(threads), scale)
    return Poles(centers=d.centers, radii=d.radii, sample_poles=d.sample_poles,
                 from_box=d.from_box.view(np.bool_), points=p)


_poles = poles


@dataclass(frozen=True)
class PolarBalls:
    """The polar balls of a sample, labelled inner (+1) or outer (-1).

    Attributes
    ----------
    poles : Poles
    labels : (m,) int8
        Per pole: +1 inner, -1 outer, 0 unlabelled.
    confidence : (m,) float64
        In [0, 1]: 1 for labels from a mesh; with normals the agreement of the
        votes of the samples sharing the pole; with the power crust's labelling
        its own measure.
    method : {"mesh", "normals", "power_crust"}
    """

    poles: Poles
    labels: np.ndarray
    confidence: np.ndarray
    method: LabelMethod

    def _select(self, label: int) -> Balls:
        keep = self.labels == label
        return Balls(self.poles.centers[keep], self.poles.radii[keep])

    @property
    def inner(self) -> Balls:
        """The inner polar balls (B_I of the paper)."""
        return self._select(1)

    @property
    def outer(self) -> Balls:
        """The outer polar balls."""
        return self._select(-1)

    @property
    def n_unlabeled(self) -> int:
        """Poles with label 0."""
        return int(np.count_nonzero(self.labels == 0))


def _check_poles(p: np.ndarray, value: Any) -> Poles:
    if not isinstance(value, Poles):
        raise InvalidInputError(f"poles must be a Poles record, got {type(value).__name__}")
    if value.sample_poles.shape != (len(p), 2):
        raise InvalidInputError(
            f"poles are of {value.sample_poles.shape[0]} samples, but points has {len(p)} rows")
    bad = np.flatnonzero(~np.isfinite(p).all(axis=1))
    if bad.size:  # named before the comparison below, which NaN would fail
        raise InvalidInputError(f"points[{int(bad[0])}] is not finite: {tuple(p[bad[0]])}")
    if value.points is not p and not np.array_equal(value.points, p):
        raise InvalidInputError("poles were computed for other points than these")
    return value


def _normal_labels(pl: Poles, normals: Any) -> tuple[np.ndarray, np.ndarray]:
    n = len(pl.points)
    nrm = float_array(normals, "normals")
    if nrm.shape != (n, 3):
        raise InvalidInputError(f"normals must have shape ({n}, 3), got {tuple(nrm.shape)}")
    length = np.linalg.norm(nrm, axis=1)
    bad = np.flatnonzero(~np.isfinite(length) | (length == 0))
    if bad.size:
        i = int(bad[0])
        raise InvalidInputError(f"normals[{i}] is not a finite nonzero vector: {tuple(nrm[i])}")
    m = len(pl)
    votes = np.zeros(m)
    counts = np.zeros(m)
    for k in range(2):
        j = pl.sample_poles[:, k]
        d = pl.centers[j] - pl.points
        dist = np.linalg.norm(d, axis=1)
        cosine = -np.einsum("ij,ij->i", d, nrm) / np.where(dist > 0, dist * length, 1.0)
        votes += np.bincount(j, weights=cosine, minlength=m)
        counts += np.bincount(j, minlength=m)
    mean = votes / np.maximum(counts, 1)
    return np.sign(mean).astype(np.int8), np.clip(np.abs(mean), 0.0, 1.0)


def polar_balls(
    points: ArrayLike,
    *,
    mesh: Any = None,
    normals: Optional[ArrayLike] = None,  # noqa: UP007
    poles: Optional[Poles] = None,  # noqa: UP007
    threads: Optional[int] = None,  # noqa: UP007
) -> PolarBalls:
    """The polar balls of a surface sample, labelled inner or outer.

    Three ways to tell inside from outside:

    * ``mesh`` (a closed mesh the samples lie on): a pole is inner iff the
      mesh contains it (:func:`contains`, exact ray parity; a mesh with
      boundary edges raises :class:`NotClosedError`); poles from the box are
      outer. Confidence 1.
    * ``normals`` (oriented outward, one per sample): the pole ``c`` of a
      sample ``s`` votes inner with weight ``-cos`` of the angle between
      ``c - s`` and the normal ``n_s`` (inner iff ``(c - s) . n_s < 0``); a pole
      shared by several samples takes the sign of the mean vote, and the
      confidence is its absolute value. A mean of exactly 0 leaves it
      unlabelled.
    * neither: the power crust's labelling (priority-queue propagation over
      the power diagram of the poles), ``shapequery.crust.label_poles``.

    Parameters
    ----------
    points : (n, 3) array_like
        The samples.
    mesh : Mesh, trimesh.Trimesh or (vertices, faces), optional
    normals : (n, 3) array_like, optional
    poles : Poles, optional
        The samples' poles, if already computed (:func:`poles`).
    threads : int, optional
        For :func:`poles`.

    Returns
    -------
    PolarBalls

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> g = np.random.default_rng(1).normal(size=(2000, 3))
    >>> s = g / np.linalg.norm(g, axis=1, keepdims=True)
    >>> b = sq.polar_balls(s, normals=s)          # the sphere's outward normals
    >>> b.method, b.n_unlabeled, bool(np.abs(b.inner.radii - 1).max() < 0.05)
    ('normals', 0, True)
    """
    p = points_array(points, "points")
    if mesh is not None and normals is not None:
        raise InvalidInputError("give mesh or normals, not both")
    pl = _check_poles(p, poles) if poles is not None else _poles(p, threads=threads)
    method: LabelMethod
    if mesh is not None:
        inside = contains(mesh, pl.centers, method="parity") & ~pl.from_box
        labels = np.where(inside, 1, -1).astype(np.int8)
        confidence = np.ones(len(pl))
        method = "mesh"
    elif normals is not None:
        labels, confidence = _normal_labels(pl, normals)
        method = "normals"
    else:
        from .crust import label_poles  # part of the power crust

        lab = label_poles(p, pl, threads=threads)
        labels, confidence = lab.labels, lab.confidence
        method = "power_crust"
    return PolarBalls(poles=pl, labels=labels, confidence=confidence, method=method)


def inner_balls(
    points: ArrayLike,
    *,
    mesh: Any = None,
    normals: Optional[ArrayLike] = None,  # noqa: UP007
    poles: Optional[Poles] = None,  # noqa: UP007
    threads: Optional[int] = None,  # noqa: UP007
) -> Balls:
    """The inner polar balls B_I: their union approximates the solid.

    Arguments as for :func:`polar_balls`.

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> g = np.random.default_rng(2).normal(size=(2000, 3))
    >>> s = g / np.linalg.norm(g, axis=1, keepdims=True)
    >>> b = sq.inner_balls(s, normals=s)
    >>> bool(np.linalg.norm(b.centers, axis=1).max() < 0.05)
    True
    """
    return polar_balls(points, mesh=mesh, normals=normals, poles=poles, threads=threads).inner


def voronoi_balls(points: ArrayLike, mesh: Any) -> Balls:
    """The Voronoi balls B_V inside a closed mesh: every Voronoi vertex inside it.

    The Voronoi vertices of the samples are the circumcentres of their
    Delaunay tetrahedra; each ball passes through the vertices of its
    tetrahedron. B_V holds many more balls than B_I (:func:`inner_balls`) for
    the same union (Amenta & Kolluri, Figure 1).

    Parameters
    ----------
    points : (n, 3) array_like
        Samples of the mesh's surface.
    mesh : Mesh, trimesh.Trimesh or (vertices, faces)
        A closed mesh (else :class:`NotClosedError`).

    Returns
    -------
    Balls

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> g = np.random.default_rng(3).normal(size=(500, 3))
    >>> s = g / np.linalg.norm(g, axis=1, keepdims=True)
    >>> ball = sq.primitives.icosphere(4)
    >>> len(sq.voronoi_balls(s, ball)) > len(sq.inner_balls(s, mesh=ball))
    True
    """
    p = points_array(points, "points")
    v = voronoi(p)
    t = v.triangulation
    centers = np.ascontiguousarray(v.vertices)
    radii = np.linalg.norm(centers - p[t.simplices[:, 0]], axis=1)
    keep = contains(mesh, centers, method="parity")
    return Balls(centers[keep], radii[keep])
