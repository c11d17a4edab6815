"""Reading: :func:`load`, dispatching on the format to the reader of its module."""

from __future__ import annotations

from collections.abc import Callable

from .._errors import InvalidInputError
from .._mesh import Mesh
from ._common import Arrays, PathLike, file_path, resolve_format
from .obj import read_obj
from .off import read_off
from .ply import read_ply
from .stl import read_stl

__all__ = ["SUPPORTED_FORMATS", "load"]

#: The file formats :func:`load` reads, named by extension (case-insensitive).
SUPPORTED_FORMATS = ("obj", "off", "ply", "stl")

_READERS: dict[str, Callable[[str, bytes], Arrays]] = {
    "obj": read_obj, "off": read_off, "ply": read_ply, "stl": read_stl,
}


def load(path: PathLike, *, file_format: str | None = None) -> Mesh:
    """Read a polygon mesh or a point cloud from an OBJ, OFF, PLY or STL file.

    The file is read as it is: polygons stay polygons (nothing is triangulated),
    vertices keep the file's order and count (nothing is merged or split by texture
    coordinates or normals), and faces keep the file's order. STL stores no indices,
    so its corners are merged by exactly equal position: the vertices are the distinct
    positions in order of first occurrence.

    Parameters
    ----------
    path : str or os.PathLike
        The file to read.
    file_format : {"obj", "off", "ply", "stl"}, optional
        The format, overriding the one deduced from the file's extension.

    Returns
    -------
    mesh : Mesh
        A PLY file without a face element (a point cloud) gives a mesh with no faces.

    Raises
    ------
    InvalidInputError
        The extension or ``file_format`` is not supported, or the file is malformed: a
        face of fewer than 3 vertices, an index out of range, a truncated binary file,
        a field that is not a number. The message names the file and the line (text
        formats) or the element row (binary PLY).
    NotSupportedError
        A valid variant this reader does not handle (binary or 4-D OFF, PLY
        ``tristrips``).
    OSError
        The file cannot be read.

    Notes
    -----
    Numbers in the text formats are C's decimal numbers (``-1.5e3``, ``inf``, ``nan``),
    not Python's: ``1_0``, hex and non-ASCII digits are errors, and an integer outside
    int64 is an error naming it. Counts are checked against the file's length before
    anything is allocated. A UTF-8 byte order mark and a DOS end-of-file mark are ignored;
    OBJ and OFF files must be text (a control character is an error).
    OBJ: only ``v`` and ``f`` lines are read; every line starts with a keyword (a line
    that does not is an error). A face entry ``v/vt/vn`` contributes its
    position index; a negative index counts back from the last vertex defined before
    the face; a backslash at the end of a line continues it; ``#`` starts a comment.
    PLY: ascii and both binary encodings; the face list is ``vertex_indices`` (or
    ``vertex_index``), whose values must be integers (a float list holding 0.9 is an
    error); other elements and properties are skipped. OFF: extra fields on
    a line (colours, normals) are skipped.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import shapequery as sq
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "square.off"
    >>> _ = path.write_text("OFF\\n4 1 0\\n0 0 0\\n1 0 0\\n1 1 0\\n0 1 0\\n4 0 1 2 3\\n")
    >>> mesh = sq.load(path)
    >>> mesh.n_vertices, mesh.n_faces, mesh.face_sizes.tolist()
    (4, 1, [4])
    """
    file = file_path(path)
    fmt = resolve_format(file, file_format, SUPPORTED_FORMATS, "read")
    with open(file, "rb") as f:
        data = f.read()
    return mesh_of_bytes(file, fmt, data)


def mesh_of_bytes(file: str, fmt: str, data: bytes) -> Mesh:
    """The mesh that the bytes ``data`` of a file in format ``fmt`` hold (what :func:`load`
    returns; the fuzz harness calls it without a file)."""
    vertices, offsets, indices = _READERS[fmt](file, data)
    try:
        return Mesh.from_csr(vertices, offsets, indices)
    except InvalidInputError as e:  # e.g. a NaN coordinate
        raise type(e)(f"{file}: {e}") from e
