"""Writing: :func:`save` (a mesh), :func:`save_balls` and :func:`save_complex` (for viewers)."""

from __future__ import annotations

import re
from typing import Any, Literal

import numpy as np

from .._errors import InvalidInputError
from .._mesh import as_mesh
from .._shapes import SimplicialComplex
from .._typing import HasCentersAndRadii, MeshLike
from .._validate import choice, float_array
from ._common import PathLike, file_path, resolve_format
from .off import write_off
from .ply import check_int32, ply_column, write_ply

__all__ = ["WRITE_FORMATS", "PlyEncoding", "save", "save_balls", "save_complex"]

#: The file formats :func:`save` writes.
WRITE_FORMATS = ("ply", "off")
PlyEncoding = Literal["binary", "ascii"]
_ENCODINGS = {"binary": 0, "ascii": 1}

def save(
    path: PathLike,
    mesh: MeshLike,
    *,
    file_format: str | None = None,
    encoding: PlyEncoding = "binary",
) -> None:
    """Write a polygon mesh (or a point cloud) to a PLY or OFF file.

    Polygons are written as they are (nothing is triangulated); vertices are written
    as doubles, so :func:`load` gives back the same arrays.

    Parameters
    ----------
    path : str or os.PathLike
    mesh : Mesh, trimesh.Trimesh or (vertices, faces)
        A mesh without faces is written as a point cloud (PLY) or an OFF with no faces.
    file_format : {"ply", "off"}, optional
        Overrides the format deduced from the extension.
    encoding : {"binary", "ascii"}
        PLY only: binary little-endian (default) or ASCII. OFF is always ASCII.

    Raises
    ------
    InvalidInputError
        An unsupported extension or option, or a mesh with more than 2**31 - 1 vertices
        (PLY indices are 32-bit).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import shapequery as sq
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "torus.ply"
    >>> sq.save(path, sq.primitives.torus())
    >>> sq.load(path).face_sizes[:3].tolist()
    [4, 4, 4]
    """
    m = as_mesh(mesh)
    path = file_path(path)
    fmt = resolve_format(path, file_format, WRITE_FORMATS, "write")
    choice(encoding, "encoding", _ENCODINGS)
    if fmt == "off":
        write_off(path, m.vertices, m.offsets, m.indices)
        return
    vertex = {"x": m.vertices[:, 0], "y": m.vertices[:, 1], "z": m.vertices[:, 2]}
    write_ply(path, {"vertex": vertex}, m.n_vertices, encoding,
               faces=("face", "vertex_indices", m.offsets, m.indices))


def save_balls(
    path: PathLike,
    balls: HasCentersAndRadii,
    *,
    properties: dict[str, Any] | None = None,
    encoding: PlyEncoding = "binary",
) -> None:
    """Write balls as a PLY point cloud: ``x, y, z`` and a ``radius`` property.

    Parameters
    ----------
    path : str or os.PathLike
        A ``.ply`` file.
    balls : Balls, or anything with ``centers`` (k, 3) and ``radii`` (k,)
    properties : dict of str to (k,) arrays, optional
        Further per-ball scalar properties (e.g. ``{"label": labels}``), written with
        their own dtype (int8 as ``char``, bool as ``uchar``, int64 as ``int``).
    encoding : {"binary", "ascii"}

    Notes
    -----
    trimesh and Open3D read the file as a point cloud (Open3D drops ``radius``);
    :func:`load` reads the centres as a mesh without faces.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import numpy as np, shapequery as sq
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "balls.ply"
    >>> sq.save_balls(path, sq.Balls(np.eye(3), np.array([0.5, 1.0, 2.0])))
    >>> sq.load(path).n_vertices
    3
    """
    choice(encoding, "encoding", _ENCODINGS)
    try:
        centers, radii = balls.centers, balls.radii
    except AttributeError:
        raise InvalidInputError(
            f"balls must have .centers and .radii, got {type(balls).__name__}"
        ) from None
    centers = float_array(centers, "balls.centers")
    radii = np.ascontiguousarray(radii, dtype=np.float64)
    k = centers.shape[0]
    if radii.shape != (k,):
        raise InvalidInputError(f"balls.radii must have shape ({k},), got {radii.shape}")
    columns: dict[str, np.ndarray] = {
        "x": centers[:, 0], "y": centers[:, 1], "z": centers[:, 2], "radius": radii,
    }
    for name, values in (properties or {}).items():
        array = np.asarray(values)
        if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", name) or name in columns:
            raise InvalidInputError(f"properties: bad or repeated property name {name!r}")
        if array.shape != (k,):
            raise InvalidInputError(
                f"properties[{name!r}] must have shape ({k},), got {array.shape}")
        columns[name] = ply_column(array, f"properties[{name!r}]")
    write_ply(file_path(path), {"vertex": columns}, k, encoding)


def save_complex(
    path: PathLike,
    complex: SimplicialComplex,
    *,
    file_format: str | None = None,
    encoding: PlyEncoding = "binary",
) -> None:
    """Write a simplicial complex for viewers: its vertices, edges and triangles.

    Only the points the complex uses are written (renumbered in order). PLY gets a
    ``vertex`` element, an ``edge`` element (``vertex1``, ``vertex2``: every edge of the
    complex) and a ``face`` element (the triangles); OFF gets the triangles only.
    Tetrahedra have no PLY or OFF element; their faces are among the triangles.

    Parameters
    ----------
    path : str or os.PathLike
    complex : SimplicialComplex
    file_format : {"ply", "off"}, optional
    encoding : {"binary", "ascii"}

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import numpy as np, shapequery as sq
    >>> k = sq.SimplicialComplex(np.eye(3), np.arange(3), np.array([[0, 1], [1, 2], [0, 2]]),
    ...                          np.array([[0, 1, 2]]), np.zeros((0, 4), np.int64))
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "triangle.ply"
    >>> sq.save_complex(path, k)
    >>> sq.load(path).n_faces
    1
    """
    choice(encoding, "encoding", _ENCODINGS)
    points = np.asarray(complex.points, dtype=np.float64)
    parts = [np.asarray(a, dtype=np.int64).reshape(-1)
             for a in (complex.vertices, complex.edges, complex.triangles)]
    used = np.unique(np.concatenate(parts)) if any(p.size for p in parts) else np.zeros(0, np.int64)
    if used.size and (used[0] < 0 or used[-1] >= len(points)):
        raise InvalidInputError(
            f"complex refers to point {int(used[-1] if used[-1] >= len(points) else used[0])}, "
            f"but has {len(points)} points"
        )
    renumber = np.full(len(points), -1, dtype=np.int64)
    renumber[used] = np.arange(used.size)
    vertices = points[used]
    edges = renumber[np.asarray(complex.edges, dtype=np.int64).reshape(-1, 2)]
    triangles = renumber[np.asarray(complex.triangles, dtype=np.int64).reshape(-1, 3)]
    path = file_path(path)
    fmt = resolve_format(path, file_format, WRITE_FORMATS, "write")
    offsets = np.arange(0, 3 * len(triangles) + 1, 3, dtype=np.int64)
    if fmt == "off":
        write_off(path, vertices, offsets, triangles.reshape(-1))
        return
    columns = {"x": vertices[:, 0], "y": vertices[:, 1], "z": vertices[:, 2]}
    check_int32(len(vertices))
    edge = {"vertex1": edges[:, 0].astype("<i4"), "vertex2": edges[:, 1].astype("<i4")}
    write_ply(path, {"vertex": columns, "edge": edge}, len(vertices), encoding,
               faces=("face", "vertex_indices", offsets, triangles.reshape(-1)))
