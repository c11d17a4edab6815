"""Records shared by the medial-axis queries: a set of balls, a simplicial complex."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._mesh import Mesh
from ._typing import Float64Array, Int64Array

__all__ = ["Balls", "SimplicialComplex", "UnionMedialAxis"]


@dataclass(frozen=True)
class Balls:
    """Balls in 3-D: the polar balls of a sample, a union of balls.

    Attributes
    ----------
    centers : (k, 3) float64
    radii : (k,) float64

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> b = sq.Balls(np.zeros((2, 3)), np.array([1.0, 2.0]))
    >>> len(b)
    2
    """

    centers: Float64Array
    radii: Float64Array

    def __len__(self) -> int:
        return int(self.radii.shape[0])


@dataclass(frozen=True)
class SimplicialComplex:
    """A simplicial complex in 3-D over a vertex array.

    Every face of a listed simplex is listed too. The dual shape of a union of
    balls and the power shape of the poles are of this form.

    Attributes
    ----------
    points : (p, 3) float64
        The coordinates the indices refer to (for instance the centres of the
        balls); not every point need be a vertex.
    vertices : (v,) int64
        The 0-simplices, indices into ``points``.
    edges : (e, 2) int64
    triangles : (f, 3) int64
    tetrahedra : (t, 4) int64

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> k = sq.SimplicialComplex(np.eye(3), np.arange(3), np.array([[0, 1], [1, 2], [0, 2]]),
    ...                          np.zeros((0, 3), np.int64), np.zeros((0, 4), np.int64))
    >>> k.euler_characteristic   # a circle
    0
    """

    points: Float64Array
    vertices: Int64Array
    edges: Int64Array
    triangles: Int64Array
    tetrahedra: Int64Array

    @property
    def euler_characteristic(self) -> int:
        """V - E + F - T: equal for homotopy-equivalent spaces (a solid torus: 0)."""
        return int(len(self.vertices) - len(self.edges) + len(self.triangles)
                   - len(self.tetrahedra))

    def surface(self) -> Mesh:
        """The triangles as a :class:`Mesh` over the vertices they use (for viewers)."""
        used, inverse = np.unique(self.triangles, return_inverse=True)
        return Mesh(self.points[used], inverse.reshape(-1, 3).astype(np.int64))


@dataclass(frozen=True)
class UnionMedialAxis(SimplicialComplex):
    """The medial axis of a union of balls: convex polygons (its sheets), bare edges and points.

    A :class:`SimplicialComplex` over its own points: ``triangles`` fan every polygon
    from its first corner and ``edges`` hold every polygon side, every fan diagonal and
    the bare edges, so the Euler characteristic is that of the polygons' complex. It
    saves with :func:`save_complex` and draws with :meth:`surface` like any complex.

    Attributes
    ----------
    radii : (p,) float64
        Each point's distance to the union's boundary: the radius of the medial ball
        centred there.
    polygon_offsets : (m + 1,) int64
    polygon_indices : (polygon_offsets[-1],) int64
        The m polygons in CSR form, corners in cyclic order (indices into ``points``).

    Examples
    --------
    >>> import numpy as np, shapequery as sq
    >>> m = sq.union_medial_axis([[0, 0, 0], [1, 0, 0]], [1.0, 1.0])
    >>> sorted(m.points[m.edges[0]].tolist()), m.radii.tolist()   # the segment of the centres
    ([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], [1.0, 1.0])
    >>> m.n_polygons, m.euler_characteristic
    (0, 1)
    """

    radii: Float64Array
    polygon_offsets: Int64Array
    polygon_indices: Int64Array

    @property
    def n_polygons(self) -> int:
        """The number of polygons (sheets' pieces)."""
        return int(len(self.polygon_offsets) - 1)

    def polygon(self, k: int) -> Int64Array:
        """The corners of polygon ``k`` in cyclic order, indices into ``points``."""
        return self.polygon_indices[self.polygon_offsets[k]:self.polygon_offsets[k + 1]]
