"""Inner / outer labels of poles from a closed mesh or from oriented normals.

Shared by :func:`shapequery.polar_balls` and :func:`shapequery.power_crust`; the third
way, the power crust's own propagation, is :func:`shapequery.label_poles`.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from . import _scale
from ._errors import InvalidInputError
from ._typing import Float64Array, Int8Array, MeshLike
from ._validate import float_array
from .mass import contains
from .poles import Poles

__all__ = ["LabelMethod", "given_labels"]

#: How polar balls were labelled inner / outer.
LabelMethod = Literal["mesh", "normals", "power_crust"]


def given_labels(
    poles: Poles, mesh: MeshLike | None, normals: ArrayLike | None
) -> tuple[Int8Array, Float64Array, LabelMethod] | None:
    """Labels, confidence and method from ``mesh`` or ``normals``; None when neither is given."""
    if mesh is not None and normals is not None:
        raise InvalidInputError("give mesh or normals, not both")
    if mesh is not None:
        inside = contains(mesh, poles.centers, method="parity") & ~poles.from_box
        return np.where(inside, 1, -1).astype(np.int8), np.ones(len(poles)), "mesh"
    if normals is not None:
        labels, confidence = _normal_labels(poles, normals)
        return labels, confidence, "normals"
    return None


def _normal_labels(pl: Poles, normals: ArrayLike) -> tuple[Int8Array, Float64Array]:
    # each sample votes for its two poles with -cos(pole - sample, normal); the mean decides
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
    # the cosines at a scale near 1: |d| of samples beyond about 1e154 would overflow
    e = _scale.exponent(pl.points)
    centers, points = _scale.down(np.asarray(pl.centers), e), _scale.down(np.asarray(pl.points), e)
    for k in range(2):
        j = pl.sample_poles[:, k]
        d = centers[j] - points
        dist = np.linalg.norm(d, axis=1)
        cosine = -np.einsum("ij,ij->i", d, nrm) / np.where(dist > 0, dist * length, 1.0)
        votes += np.bincount(j, weights=cosine, minlength=m)
        counts += np.bincount(j, minlength=m)
    mean = votes / np.maximum(counts, 1)
    return np.sign(mean).astype(np.int8), np.clip(np.abs(mean), 0.0, 1.0)
