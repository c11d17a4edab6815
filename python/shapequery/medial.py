"""Polar balls of a surface sample, labelled inner or outer, and the Voronoi balls
inside a mesh (Amenta & Kolluri, "Accurate and efficient unions of balls", 2000).

The polar balls of a sample ``s`` are the Voronoi balls of its two poles
(:func:`shapequery.poles`): centre the pole, radius the distance to ``s``. For a
dense sample the inner polar balls approximate the medial balls of the solid,
their union the solid, and the inner poles its medial axis.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ._pole_labels import LabelMethod, given_labels
from ._shapes import Balls
from ._typing import Float64Array, Int8Array, MeshLike
from ._validate import points_array
from .crust import label_poles
from .diagrams import voronoi
from .mass import contains
from .poles import Poles, check_poles
from .poles import poles as compute_poles

__all__ = ["PolarBalls", "inner_balls", "polar_balls", "voronoi_balls"]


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
    labels: Int8Array
    confidence: Float64Array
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


def polar_balls(
    points: ArrayLike,
    *,
    mesh: MeshLike | None = None,
    normals: ArrayLike | None = None,
    poles: Poles | None = None,
    threads: int | None = None,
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
      the power diagram of the poles), :func:`shapequery.label_poles`.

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
    pl = check_poles(p, poles) if poles is not None else compute_poles(p, threads=threads)
    given = given_labels(pl, mesh, normals)
    method: LabelMethod
    if given is None:
        lab = label_poles(p, pl, threads=threads)
        labels, confidence, method = lab.labels, lab.confidence, "power_crust"
    else:
        labels, confidence, method = given
    return PolarBalls(poles=pl, labels=labels, confidence=confidence, method=method)


def inner_balls(
    points: ArrayLike,
    *,
    mesh: MeshLike | None = None,
    normals: ArrayLike | None = None,
    poles: Poles | None = None,
    threads: int | None = None,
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


def voronoi_balls(points: ArrayLike, mesh: MeshLike) -> Balls:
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

