"""The power crust (Amenta, Choi & Kolluri 2001): pole labels, the crust surface, the power shape.

One regular triangulation of the poles (weights = squared polar radii) gives
everything: the inner / outer labels by the power crust's propagation, the
crust (the power-diagram faces between an inner and an outer pole's cell,
oriented from inner to outer) and the power shape (the regular triangulation
restricted to the inner poles, powercrust's ``axis.off``).

Labeling. Box poles (``Poles.from_box``: stand-ins for poles at infinity) and
poles outside the samples' bounding box enlarged by ``box_margin`` of its
diagonal start outer with confidence 1. Labeling a pole with confidence ``c``
passes evidence ``c * w`` to its unlabeled neighbours: to the same side over
regular-triangulation edges whose balls intersect deeply, ``w = (r1**2 + r2**2
- d**2) / (2 r1 r2)`` (the cosine of their angle of intersection, used when it
exceeds ``deep_intersection``), and to the other side for the other pole of
each of its samples, ``w = -cos`` of the angle between the two poles seen from
the sample. The pole with the most one-sided evidence is labeled next (inner
when its inner evidence is larger); its confidence is ``|in - out|``. Each pole
leaves the queue once: O(E log E) work for E edges, whatever the noise.
Poles no evidence reaches stay unlabeled (0).

Noise (``sampling_ratio``, powercrust's ``-R``). The theory asks for an
``r``-sample: every point of the surface within ``r`` times its distance to the
medial axis of a sample, so a sample's Voronoi cell is long and skinny and its
polar balls are large against the spacing. Noise breaks this: samples a little
off the surface make fat cells whose poles sit near the surface with small
balls, and their labels decide where the crust gets spurious handles. With
``sampling_ratio=r`` a pole is *deferred* when its radius is below ``d / r``,
``d`` the distance from one of its samples to that sample's nearest other
sample. Deferred poles take no part in the labeling, the crust or the power
shape, which are built from the other poles alone. Then, in a second round, a
sample whose two remaining poles got the same label (a conflict: they lie on
either side of the surface) defers the less confident of them, and the
labeling and crust are made again without it. Last, the deferred poles are
labeled by the side of the crust they lie on (confidence 0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core
from ._mesh import Mesh
from ._pole_labels import given_labels
from ._shapes import SimplicialComplex
from ._typing import BoolArray, Float64Array, Int8Array, Int64Array, MeshLike
from ._validate import flag, frozen, points_array, real, thread_count
from .diagrams import delaunay
from .mass import contains
from .poles import Poles, check_poles
from .poles import poles as compute_poles

__all__ = ["PoleLabels", "PowerCrust", "label_poles", "power_crust"]


@dataclass(frozen=True)
class PoleLabels:
    """Inner / outer labels of the poles.

    Attributes
    ----------
    labels : (m,) int8
        +1 inner, -1 outer, 0 unlabeled, one per pole (``Poles.centers`` row).
    confidence : (m,) float64
        In [0, 1]: ``|in - out|`` of the propagation when the pole was labeled
        (1 for the poles that start outer), 0 for unlabeled poles.
    n_unlabeled : int
    """

    labels: Int8Array
    confidence: Float64Array
    n_unlabeled: int


@dataclass(frozen=True)
class PowerCrust:
    """The power crust of a surface sample and what it was built from.

    Attributes
    ----------
    mesh : Mesh
        The crust: polygons over power vertices (each vertex once; coincident
        ones merged unless ``merge_degenerate=False``), counter-clockwise seen
        from outside (normals from inner to outer). Closed where the labeling is
        complete.
    poles : Poles
        The poles it used.
    labels : (m,) int8
        +1 inner, -1 outer, 0 unlabeled.
    confidence : (m,) float64
        See :class:`PoleLabels`; with ``mesh`` or ``normals``, that of
        :func:`shapequery.polar_balls`.
    power_shape : SimplicialComplex
        The regular triangulation of the poles restricted to the inner poles,
        over ``poles.centers``: a simplified medial axis homotopy equivalent to
        the solid the crust bounds (a solid torus: Euler characteristic 0).
    face_poles : (f, 2) int64
        The inner and the outer pole every face separates (the loops of a face
        split at a merged vertex share the row).
    n_unlabeled : int
    n_open_faces : int
        Inner-outer faces left out because they are unbounded (0 for a
        well-sampled closed surface).
    deferred : (m,) bool
        The poles ``sampling_ratio`` deferred (all False without it): not in the
        crust, the power shape or ``face_poles``; labeled by the side of the
        crust they lie in, with confidence 0.
    """

    mesh: Mesh
    poles: Poles
    labels: Int8Array
    confidence: Float64Array
    power_shape: SimplicialComplex
    face_poles: Int64Array
    n_unlabeled: int
    n_open_faces: int
    deferred: BoolArray


def _canonical_poles(
    poles: Poles,
) -> tuple[Float64Array, Float64Array, Int64Array, NDArray[np.uint8]]:
    # Views, not copies, for a record made by shapequery.poles.
    box = np.ascontiguousarray(poles.from_box, dtype=np.bool_).view(np.uint8)
    return (np.ascontiguousarray(poles.centers, dtype=np.float64),
            np.ascontiguousarray(poles.radii, dtype=np.float64),
            np.ascontiguousarray(poles.sample_poles, dtype=np.int64), box)


def _check_options(deep_intersection: float, box_margin: float) -> tuple[float, float]:
    return (real(deep_intersection, "deep_intersection", minimum=-1, maximum=1, open_maximum=True),
            real(box_margin, "box_margin", minimum=0))


def _poles_of(p: Float64Array, poles: Poles | None, threads: int | None) -> Poles:
    # The same check as polar_balls: a Poles record of these very points.
    return check_poles(p, poles) if poles is not None else compute_poles(p, threads=threads)


def label_poles(
    points: ArrayLike,
    poles: Poles | None = None,
    *,
    threads: int | None = None,
    deep_intersection: float = 0.0,
    box_margin: float = 0.05,
) -> PoleLabels:
    """Inner / outer labels of the poles by the power crust's propagation.

    Parameters
    ----------
    points : (n, 3) array_like
        The surface samples.
    poles : Poles, optional
        Their poles (:func:`shapequery.poles`); computed when None.
    threads : int, optional
        For the regular triangulation of the poles, as for :func:`shapequery.delaunay`.
    deep_intersection : float
        Neighbouring poles pass evidence for the same label only when their
        balls' angle of intersection has a cosine above this, in [-1, 1).
    box_margin : float
        Poles outside the samples' bounding box enlarged by this fraction of
        its diagonal start outer.

    Returns
    -------
    PoleLabels

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> g = np.random.default_rng(0).normal(size=(500, 3))
    >>> s = g / np.linalg.norm(g, axis=1, keepdims=True)
    >>> s *= 1 + 1e-3 * np.random.default_rng(1).random((500, 1))
    >>> poles = sq.poles(s)
    >>> lab = sq.label_poles(s, poles)
    >>> r = np.linalg.norm(poles.centers, axis=1)   # inner poles: inside the sphere
    >>> bool(np.all((r < 1) == (lab.labels == 1))), lab.n_unlabeled
    (True, 0)
    """
    p = points_array(points, "points")
    deep, margin = _check_options(deep_intersection, box_margin)
    pl = _poles_of(p, poles, threads)
    d = _core.power_crust(p, *_canonical_poles(pl), None, thread_count(threads), deep, margin,
                          False, False)
    return PoleLabels(d.labels, d.confidence, int(d.n_unlabeled))


def power_crust(
    points: ArrayLike,
    *,
    poles: Poles | None = None,
    mesh: MeshLike | None = None,
    normals: ArrayLike | None = None,
    threads: int | None = None,
    deep_intersection: float = 0.0,
    box_margin: float = 0.05,
    merge_degenerate: bool = True,
    sampling_ratio: float | None = None,
) -> PowerCrust:
    """The power crust of a surface sample: a closed polygon mesh, its poles' labels, the power shape.

    Parameters
    ----------
    points : (n, 3) array_like
        The surface samples.
    poles : Poles, optional
        Their poles (:func:`shapequery.poles`); computed when None.
    mesh : Mesh, trimesh.Trimesh or (vertices, faces), optional
        A closed mesh the samples lie on: labels by the point-in-mesh test
        (as :func:`shapequery.polar_balls`), no propagation.
    normals : (n, 3) array_like, optional
        Oriented outward normals of the samples: labels by the side of the
        tangent plane (as :func:`shapequery.polar_balls`), no propagation.
    threads : int, optional
        As for :func:`shapequery.delaunay`.
    deep_intersection, box_margin : float
        The propagation's parameters (see :func:`label_poles`); used only
        without ``mesh`` and ``normals``.
    merge_degenerate : bool
        Merge coincident crust vertices and drop the faces that collapse (on by
        default). The polar balls of a sample all pass through it, so the
        sample is a power vertex where many cells meet; the regular
        triangulation splits it into cells whose power vertices coincide up to
        rounding, which leaves faces of near-zero area and several vertices at
        the sample. With the merge, crust vertices joined by an edge no longer
        than ``1e-8`` of the samples' bounding-box diagonal are one vertex, a
        face that then passes a vertex twice is split into its loops, and loops
        of fewer than three vertices are dropped: the crust stays closed and
        oriented, with the same genus and area. False: every inner-outer face
        of the triangulation as it comes.
    sampling_ratio : float, optional
        For noisy samples (powercrust's ``-R``): the ``r`` of the ``r``-sample
        the input is taken to be, > 0. A pole whose radius is below ``d / r``
        for one of its samples, ``d`` that sample's distance to its nearest
        other sample, is deferred (see the module notes and
        ``PowerCrust.deferred``), and so, after a first labeling, is the less
        confident pole of each sample whose two poles got the same label; the
        crust is built from the other poles. 0.4 keeps the genus under noise
        up to a fifth of the sample spacing, where the default crust gains
        spurious handles; smaller values defer more poles (and round off
        sharper features). Costs one Delaunay triangulation of the samples
        (the nearest-sample distances), a second labeling and crust, and a
        point-in-crust test of the deferred poles. Only with the power crust's
        own labeling (neither ``mesh`` nor ``normals``) are conflicts
        deferred. None (default): no pole is deferred.

    Returns
    -------
    PowerCrust

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> g = np.random.default_rng(0).normal(size=(500, 3))
    >>> s = g / np.linalg.norm(g, axis=1, keepdims=True)
    >>> s *= 1 + 1e-3 * np.random.default_rng(1).random((500, 1))
    >>> pc = sq.power_crust(s)
    >>> t = sq.topology(pc.mesh)
    >>> t.is_closed, t.genus, pc.power_shape.euler_characteristic
    (True, 0, 1)
    """
    p = points_array(points, "points")
    deep, margin = _check_options(deep_intersection, box_margin)
    merge = flag(merge_degenerate, "merge_degenerate")
    ratio = (None if sampling_ratio is None else
             real(sampling_ratio, "sampling_ratio", minimum=0, open_minimum=True))
    pl = _poles_of(p, poles, threads)
    given = given_labels(pl, mesh, normals)
    m = len(pl)
    deferred = (np.zeros(m, dtype=np.bool_) if ratio is None
                else _deferred_poles(p, pl, ratio, threads))

    def build(kept: Int64Array) -> _core.PowerCrust:
        used = pl if kept.size == m else _kept_poles(pl, kept)
        labels = None if given is None else np.ascontiguousarray(given[0][kept], dtype=np.int8)
        return _core.power_crust(p, *_canonical_poles(used), labels, thread_count(threads), deep,
                                 margin, True, merge)

    kept = np.flatnonzero(~deferred)
    d = build(kept)
    if ratio is not None and given is None:
        # Second round: a sample whose two poles got the same label defers the less
        # confident of them (one round: on the test samples it leaves 0-2 conflicts).
        conflict = _less_confident_of_conflicts(pl, kept, d.labels, d.confidence)
        if conflict.size:
            deferred[conflict] = True
            kept = np.flatnonzero(~deferred)
            d = build(kept)
    crust = Mesh.from_csr(d.vertices, d.face_offsets, d.face_indices)
    k = d.power_shape
    if kept.size == m:
        shape = SimplicialComplex(np.asarray(pl.centers), k.vertices, k.edges, k.triangles,
                                  k.tetrahedra)
        face_poles, all_labels, all_confidence = d.face_poles, d.labels, d.confidence
    else:  # back to the indices of all poles
        shape = SimplicialComplex(np.asarray(pl.centers), *(
            frozen(np.ascontiguousarray(kept[a])) for a in (k.vertices, k.edges, k.triangles,
                                                             k.tetrahedra)))
        face_poles = frozen(np.ascontiguousarray(kept[d.face_poles]))
        lab = np.zeros(m, dtype=np.int8)
        conf = np.zeros(m)
        lab[kept], conf[kept] = d.labels, d.confidence
        if given is None:  # the side of the crust the deferred poles lie on
            inside = contains(crust, pl.centers[deferred])
            lab[deferred] = np.where(inside, 1, -1)
        all_labels, all_confidence = frozen(lab), frozen(conf)
    if given is not None:
        all_labels, all_confidence = given[0], given[1]
    return PowerCrust(
        mesh=crust,
        poles=pl,
        labels=all_labels,
        confidence=all_confidence,
        power_shape=shape,
        face_poles=face_poles,
        n_unlabeled=int(np.count_nonzero(all_labels == 0)),
        n_open_faces=int(d.n_open_faces),
        deferred=frozen(deferred),
    )


def _nearest_sample_distance(p: Float64Array, threads: int | None) -> Float64Array:
    """Each sample's distance to its nearest other sample (always a Delaunay neighbour)."""
    tets = delaunay(p, threads=threads).simplices
    nearest = np.full(len(p), np.inf)
    for i, j in ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)):
        a, b = tets[:, i], tets[:, j]
        length = np.linalg.norm(p[a] - p[b], axis=1)
        np.minimum.at(nearest, a, length)
        np.minimum.at(nearest, b, length)
    return nearest


def _deferred_poles(p: Float64Array, pl: Poles, ratio: float,
                    threads: int | None) -> BoolArray:
    """Poles smaller than their sample's nearest-sample distance / ``ratio`` (not box poles)."""
    limit = _nearest_sample_distance(p, threads) / ratio
    deferred = np.zeros(len(pl), dtype=np.bool_)
    for side in (0, 1):
        j = pl.sample_poles[:, side]
        deferred[j[pl.radii[j] < limit]] = True
    return deferred & ~np.asarray(pl.from_box, dtype=np.bool_)


def _less_confident_of_conflicts(pl: Poles, kept: Int64Array, labels: Int8Array,
                                 confidence: Float64Array) -> Int64Array:
    """For each sample whose two kept, distinct poles have one label, its less confident pole
    (the second on a tie); ``labels``, ``confidence`` are per kept pole."""
    label = np.zeros(len(pl), dtype=np.int8)
    conf = np.zeros(len(pl))
    label[kept], conf[kept] = labels, confidence
    first, second = pl.sample_poles[:, 0], pl.sample_poles[:, 1]
    same = (first != second) & (label[first] != 0) & (label[first] == label[second])
    weaker = np.where(conf[first] < conf[second], first, second)[same]
    return np.unique(weaker[~np.asarray(pl.from_box, dtype=np.bool_)[weaker]])  # seeds stay


def _kept_poles(pl: Poles, kept: Int64Array) -> Poles:
    """The poles ``kept`` as a record of their own. A sample that lost one pole names its
    other twice (no opposite-side evidence, as for a pole that is both); one that lost both
    names kept pole 0, which is in the triangulation anyway."""
    index = np.full(len(pl), -1, dtype=np.int64)
    index[kept] = np.arange(len(kept))
    first, second = index[pl.sample_poles[:, 0]], index[pl.sample_poles[:, 1]]
    first = np.where(first < 0, second, first)
    second = np.where(second < 0, first, second)
    sample_poles = np.maximum(np.column_stack([first, second]), 0)
    return Poles(np.ascontiguousarray(pl.centers[kept]), np.ascontiguousarray(pl.radii[kept]),
                 sample_poles, np.ascontiguousarray(pl.from_box[kept]), pl.points)
