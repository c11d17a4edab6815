"""The mesh model: an immutable polygon mesh over canonical numpy arrays."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, cast

import numpy as np
from numpy.typing import ArrayLike

from . import _core
from ._errors import InvalidInputError
from ._typing import Float64Array, HasVerticesAndFaces, Int64Array, MeshLike
from ._validate import faces_to_arrays, float_array, frozen, index_array

if TYPE_CHECKING:
    import trimesh

__all__ = ["Mesh", "as_mesh"]


class Mesh:
    """An immutable polygon mesh.

    Parameters
    ----------
    vertices : (n, 3) float array-like
        Positions; any real dtype, converted once to C-contiguous float64.
    faces : (m, 3) integer array-like, (m, k) for k-gons, or a sequence of index sequences
        Each face lists its vertex indices (0-based) in winding order. Polygons
        of any size are kept as given, never triangulated.

    Notes
    -----
    The mesh owns its arrays: read-only, over memory no one else can write, so
    that no thread can change them while a query reads them. It copies the
    caller's arrays once, converting them if needed (changing them afterwards
    does not change the mesh), and uses without a copy the arrays of a Mesh or
    of a result record (``ConvexHull.triangles``, ...), which are frozen the
    same way. Polygons are stored in CSR
    form (``offsets``, ``indices``); a mesh whose faces are all triangles is
    stored as an (m, 3) array, the fast path of every query. The contents are
    checked on construction: non-finite coordinates, indices outside ``[0, n)``
    and faces of fewer than 3 vertices raise :class:`InvalidInputError` naming
    the first offending element.

    Examples
    --------
    >>> import shapequery as sq
    >>> quad = sq.Mesh([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2, 3]])
    >>> quad.n_faces, quad.face_sizes.tolist()
    (1, [4])
    """

    __slots__ = ("_vertices", "_offsets", "_indices")
    _vertices: Float64Array
    _offsets: Int64Array | None
    _indices: Int64Array

    def __init__(self, vertices: ArrayLike, faces: ArrayLike) -> None:
        offsets, indices = faces_to_arrays(faces, frozen=True)
        self._init(float_array(vertices, "vertices", frozen=True), offsets, indices)

    @classmethod
    def from_csr(cls, vertices: ArrayLike, offsets: ArrayLike, indices: ArrayLike) -> Mesh:
        """A polygon mesh from CSR arrays: face f is ``indices[offsets[f]:offsets[f + 1]]``."""
        mesh = cls.__new__(cls)
        offsets = index_array(offsets, "offsets", ndim=1, frozen=True)
        indices = index_array(indices, "indices", ndim=1, frozen=True)
        if offsets.shape[0] < 1:
            raise InvalidInputError("offsets must have shape (m + 1,), got (0,)")
        if offsets[-1] != indices.shape[0]:
            raise InvalidInputError(
                f"offsets[-1] must equal len(indices) = {indices.shape[0]}, got {offsets[-1]}"
            )
        mesh._init(float_array(vertices, "vertices", frozen=True), offsets, indices)
        return mesh

    @classmethod
    def from_trimesh(cls, mesh: HasVerticesAndFaces | trimesh.Trimesh) -> Mesh:
        """A mesh over a ``trimesh.Trimesh``'s vertices and faces (no copy when canonical)."""
        try:
            vertices, faces = mesh.vertices, mesh.faces
        except AttributeError:
            raise InvalidInputError(
                f"mesh must have .vertices and .faces, got {type(mesh).__name__}"
            ) from None
        return cls(np.asarray(vertices), np.asarray(faces))

    def _init(
        self, vertices: Float64Array, offsets: Int64Array | None, indices: Int64Array
    ) -> None:
        # checked after freezing: what the core checks is what every query reads
        vertices, indices = frozen(vertices), frozen(indices)
        offsets = None if offsets is None else frozen(offsets)
        if offsets is not None and offsets[0] == 0:
            sizes = np.diff(offsets)
            if sizes.size == 0 or (sizes.min() == 3 and sizes.max() == 3):
                indices, offsets = indices.reshape(-1, 3), None  # all triangles: the fast path
        _core.check_mesh(vertices, offsets, indices)
        object.__setattr__(self, "_vertices", vertices)
        object.__setattr__(self, "_offsets", offsets)
        object.__setattr__(self, "_indices", indices)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("Mesh is immutable")

    def __reduce__(self) -> tuple[Any, tuple[np.ndarray, np.ndarray, np.ndarray]]:
        # pickle (multiprocessing, Dask workers) cannot restore slots through the
        # immutable __setattr__: rebuild from CSR, which checks the arrays again
        return Mesh.from_csr, (self._vertices, self.offsets, self.indices)

    @property
    def vertices(self) -> Float64Array:
        """(n, 3) float64, read-only."""
        return self._vertices

    @property
    def is_triangle_mesh(self) -> bool:
        """True when every face is a triangle."""
        return self._offsets is None

    @property
    def n_vertices(self) -> int:
        return int(self._vertices.shape[0])

    @property
    def n_faces(self) -> int:
        if self._offsets is None:
            return int(self._indices.shape[0])
        return int(self._offsets.shape[0] - 1)

    @property
    def offsets(self) -> Int64Array:
        """(m + 1,) int64: face f is ``indices[offsets[f]:offsets[f + 1]]``."""
        if self._offsets is None:
            return np.arange(0, 3 * self.n_faces + 1, 3, dtype=np.int64)
        return self._offsets

    @property
    def indices(self) -> Int64Array:
        """All faces' vertex indices, concatenated: (sum of face sizes,) int64."""
        return self._indices.reshape(-1)

    @property
    def face_sizes(self) -> Int64Array:
        """(m,) int64: the number of vertices of every face."""
        if self._offsets is None:
            return np.full(self.n_faces, 3, dtype=np.int64)
        return np.diff(self._offsets)

    @property
    def triangles(self) -> Int64Array:
        """(m, 3) int64 faces of a triangle mesh; raises for a polygon mesh."""
        if self._offsets is not None:
            raise InvalidInputError(
                "this mesh has polygon faces; use offsets and indices (or faces)"
            )
        return self._indices

    @property
    def faces(self) -> Int64Array | list[Int64Array]:
        """(m, 3) int64 for a triangle mesh, else a list of one index array per face."""
        if self._offsets is None:
            return self._indices
        return np.split(self._indices, self._offsets[1:-1])

    @property
    def _core_args(self) -> tuple[Float64Array, Int64Array | None, Int64Array]:
        return self._vertices, self._offsets, self._indices

    def __repr__(self) -> str:
        kind = "triangles" if self.is_triangle_mesh else "polygons"
        return f"Mesh({self.n_vertices} vertices, {self.n_faces} faces, {kind})"


def as_mesh(mesh: MeshLike, name: str = "mesh") -> Mesh:
    """A Mesh from a Mesh, anything with ``.vertices`` and ``.faces``, or a (vertices, faces) pair."""
    if isinstance(mesh, Mesh):
        return mesh
    if hasattr(mesh, "vertices") and hasattr(mesh, "faces"):
        return Mesh.from_trimesh(cast("HasVerticesAndFaces", mesh))
    if isinstance(mesh, (tuple, list)) and len(mesh) == 2:
        return Mesh(mesh[0], mesh[1])
    raise InvalidInputError(
        f"{name} must be a shapequery.Mesh, a trimesh.Trimesh or a (vertices, faces) pair, "
        f"got {type(mesh).__name__}"
    )
