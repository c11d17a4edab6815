"""Type aliases and the Literal option types of the public API."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Literal, Protocol, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

if TYPE_CHECKING:  # trimesh stays optional: it is named here, never imported at run time
    import trimesh

    from ._mesh import Mesh

Float64Array = NDArray[np.float64]
Int64Array = NDArray[np.int64]
Int8Array = NDArray[np.int8]
BoolArray = NDArray[np.bool_]
#: An array of any dtype (a PLY property column, say).
AnyArray = NDArray[Any]


class HasVerticesAndFaces(Protocol):
    """Anything with ``.vertices`` (n, 3) and ``.faces`` (m, k) arrays."""

    @property
    def vertices(self) -> ArrayLike: ...

    @property
    def faces(self) -> ArrayLike: ...


class HasCentersAndRadii(Protocol):
    """Balls: anything with ``.centers`` (k, 3) and ``.radii`` (k,) (a :class:`Balls`)."""

    @property
    def centers(self) -> ArrayLike: ...

    @property
    def radii(self) -> ArrayLike: ...


#: What :func:`shapequery.as_mesh` accepts: a Mesh, a trimesh.Trimesh or anything else with
#: ``.vertices`` and ``.faces``, or a (vertices, faces) pair (faces (m, k) or ragged).
MeshLike = Union[
    "Mesh", "trimesh.Trimesh", HasVerticesAndFaces, "tuple[ArrayLike, ArrayLike]", "list[ArrayLike]"
]

#: Points (n, 3), or a mesh whose vertices are the points.
PointsLike = Union[ArrayLike, HasVerticesAndFaces]

Weighting = Literal["uniform", "area", "area_per_vertex", "angle"]
BoundaryRule = Literal["gauss_bonnet", "ignore"]
VertexArea = Literal["barycentric", "voronoi"]
Closure = Literal["manifold", "cycle", "none"]
CentroidMethod = Literal["volume", "surface", "vertices", "monte_carlo", "convex_decomposition"]
InsideMethod = Literal["auto", "parity", "winding_number"]
HullMethod = Literal["quickhull", "delaunay"]
SphereMethod = Literal["centroid", "ritter"]
BoxMethod = Literal["pca", "fast", "search", "exact"]
