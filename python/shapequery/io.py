"""Reading mesh files: :func:`shapequery.load`.

Which reader handles which format, and why
------------------------------------------
The rule is to use a maintained I/O library where it reads the file as it is, and to
write a reader only where none does. Every library at hand was run on every mesh in the
test data (``shared/data/meshes``); what was found:

* **STL** -> ``meshio.stl.read``. It reads binary and ASCII STL (telling them apart by
  the file size, so binary files whose header starts with ``solid`` work) and merges
  exactly equal positions with ``np.unique`` in order of first occurrence, which is the
  policy here. It is called directly, not through ``meshio.read``, because
  ``meshio.read`` prints and calls ``sys.exit(1)`` when a reader fails. Under numpy 2
  its binary/ASCII test overflows a ``uint32`` scalar on ASCII files (a
  ``RuntimeWarning``), which is silenced here.
* **OBJ** -> own reader. meshio's fails on any file whose ``vt``/``vn`` count differs
  from the ``v`` count (beast, spot_quadrangulated, quadknot, rabbit,
  joined_tetrahedra), fails on line continuations (wallhole) and turns negative
  (relative) indices into wrong absolute ones without an error. trimesh fan-triangulates
  polygons, splits vertices by ``vt``/``vn`` unless ``maintain_order=True``, and needs
  Pillow for any file with ``vt``.
* **OFF** -> own reader. meshio's reads triangles only (``sys.exit`` via
  ``meshio.read`` on halftunnel, double-torus-example, non_manifold_face_graph) and
  reads the data as one token stream, so per-face colours break it. trimesh
  triangulates in ``load_off`` and fails on double-torus-example under numpy 2.
* **PLY** -> own reader. meshio's binary reader breaks when a face has scalar properties
  besides its index list (cycloidal.ply, fixed_top.ply: "buffer size must be a multiple
  of element size"), reads ``uchar`` list counts as signed (faces of > 127 vertices),
  rejects elements other than vertex/face, and walks ragged lists row by row in Python.
  trimesh triangulates in ``_elements_to_kwargs``. plyfile (not a dependency) is
  correct but takes ~2.6 s on a 1.4 M-face file unless told the list length.

The readers here are numpy-vectorised: regular expressions pick the OBJ lines, token
counts per line are computed on the byte array, and binary PLY rows of one layout are
read with a single structured ``np.frombuffer`` (a Python loop over rows remains only for
binary PLY faces of varying size).
"""

from __future__ import annotations

import os
import re
import struct
import warnings
from typing import Callable, Optional, Union

import numpy as np

from ._errors import InvalidInputError
from ._mesh import Mesh

__all__ = ["SUPPORTED_FORMATS", "load"]

#: File formats :func:`load` reads, by extension (case-insensitive).
SUPPORTED_FORMATS = ("obj", "off", "ply", "stl")

PathLike = Union[str, "os.PathLike[str]"]

_Arrays = tuple  # (vertices (n,3) float64, offsets (m+1,) int64, indices (k,) int64)


def load(path: PathLike, *, file_format: Optional[str] = None) -> Mesh:
    """Read a polygon mesh or point cloud from an OBJ, OFF, PLY or STL file.

    The file is read as it is: polygons stay polygons (no triangulation), vertices keep
    the file's order and count (no merging, no splitting by texture coordinates or
    normals) and faces keep the file's order. STL stores no indices, so its corners are
    merged by exactly equal position; the vertices are the distinct positions in order
    of first occurrence.

    Parameters
    ----------
    path : str or os.PathLike
        The file to read.
    file_format : {"obj", "off", "ply", "stl"}, optional
        Overrides the format deduced from the file's extension.

    Returns
    -------
    mesh : Mesh
        A PLY file without a face element (a point cloud) gives a mesh with no faces.

    Raises
    ------
    InvalidInputError
        The extension or ``file_format`` is not supported, or the file is malformed: a
        face of fewer than 3 vertices, an index out of range, a truncated binary file,
        an unparsable number. The message names the file and the line (text formats)
        or the element row (binary PLY).
    OSError
        The file cannot be opened.

    Notes
    -----
    OBJ: only ``v`` and ``f`` lines are used; ``f`` entries ``v/vt/vn`` use the position
    index only; negative indices count back from the last vertex defined before the
    face; a trailing backslash continues a line; ``l``, ``p``, ``vt``, ``vn``, groups and
    materials are ignored. PLY: ascii and both binary encodings; the face list is
    ``vertex_indices`` (or ``vertex_index``); other elements are skipped.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> import shapequery as sq
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "square.off"
    >>> _ = path.write_text("OFF\\n4 1 0\\n0 0 0\\n1 0 0\\n1 1 0\\n0 1 0\\n4 0 1 2 3\\n")
    >>> mesh = sq.load(path)
    >>> mesh.n_vertices, mesh.n_faces, mesh.face_sizes.tolist()
    (4, 1, [4])
    """
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path must be a str or os.PathLike, got {type(path).__name__}")
    path = os.fspath(path)
    if isinstance(path, bytes):
        path = os.fsdecode(path)
    fmt = _resolve_format(path, file_format)
    if fmt == "stl":
        vertices, offsets, indices = _read_stl(path)
    else:
        with open(path, "rb") as f:
            data = f.read()
        vertices, offsets, indices = _READERS[fmt](path, data)
    try:
        return Mesh.from_csr(vertices, offsets, indices)
    except InvalidInputError as e:
        raise InvalidInputError(f"{path}: {e}") from e


def _resolve_format(path: str, file_format: Optional[str]) -> str:
    supported = ", ".join(SUPPORTED_FORMATS)
    if file_format is not None:
        if not isinstance(file_format, str):
            raise InvalidInputError(
                f"file_format must be one of {supported} or None, got {file_format!r}"
            )
        fmt = file_format.lower().lstrip(".")
        if fmt not in SUPPORTED_FORMATS:
            raise InvalidInputError(
                f"file_format must be one of {supported} or None, got {file_format!r}"
            )
        return fmt
    ext = os.path.splitext(path)[1].lower().lstrip(".")
    if ext not in SUPPORTED_FORMATS:
        shown = f"'.{ext}'" if ext else "no extension"
        raise InvalidInputError(
            f"{path}: cannot read files with {shown}; supported formats: {supported} "
            "(pass file_format= to override the extension)"
        )
    return ext


# --------------------------------------------------------------------------- helpers


def _error(path: str, where: str, message: str) -> InvalidInputError:
    return InvalidInputError(f"{path}: {where}: {message}" if where else f"{path}: {message}")


def _line_of(data: bytes, pos: int) -> int:
    """1-based line number of byte offset ``pos``."""
    return data.count(b"\n", 0, pos) + 1


def _token_counts(text: bytes, n_lines: int) -> np.ndarray:
    """Whitespace-separated tokens on each of the ``n_lines`` lines of ``text``."""
    a = np.frombuffer(text, dtype=np.uint8)
    space = (a == 32) | ((a >= 9) & (a <= 13))
    starts = ~space
    starts[1:] &= space[:-1]
    newlines = np.flatnonzero(a == 10)
    line = np.searchsorted(newlines, np.flatnonzero(starts))
    return np.bincount(line, minlength=n_lines)[:n_lines].astype(np.int64)


def _parse(tokens: list, dtype: type) -> np.ndarray:
    """Parse a list of byte tokens; ValueError names the first bad one."""
    return np.array(tokens, dtype=bytes).astype(dtype) if tokens else np.empty(0, dtype)


def _first_bad_token(tokens: list, dtype: type) -> int:
    for i, t in enumerate(tokens):
        try:
            dtype(t)
        except ValueError:
            return i
    return -1


def _csr(sizes: np.ndarray) -> np.ndarray:
    offsets = np.zeros(len(sizes) + 1, dtype=np.int64)
    np.cumsum(sizes, out=offsets[1:])
    return offsets


def _check_faces(
    path: str,
    sizes: np.ndarray,
    indices: np.ndarray,
    n_vertices: int,
    where: Callable[[int], str],
) -> None:
    """Raise for the first face of < 3 vertices or with an index outside [0, n)."""
    small = np.flatnonzero(sizes < 3)
    if small.size:
        k = int(small[0])
        raise _error(path, where(k), f"face {k} has {int(sizes[k])} vertices (at least 3 needed)")
    bad = np.flatnonzero((indices < 0) | (indices >= n_vertices))
    if bad.size:
        k = int(np.searchsorted(np.cumsum(sizes), bad[0], side="right"))
        raise _error(
            path,
            where(k),
            f"face {k} refers to vertex {int(indices[bad[0]])}, but the file has "
            f"{n_vertices} vertices (valid: 0..{n_vertices - 1})",
        )


# --------------------------------------------------------------------------- OBJ

# A `v` line: its first three fields (the groups are empty for a `v` line with fewer).
_OBJ_V = re.compile(rb"^[ \t]*v(?:[ \t]+(\S+)[ \t]+(\S+)[ \t]+(\S+))?(?=[ \t]|$)", re.M)
# An `f` line: everything after the keyword.
_OBJ_F = re.compile(rb"^[ \t]*f(?=[ \t]|$)([^\n]*)", re.M)
# A logical line continued with trailing backslashes over several physical lines.
_OBJ_CONTINUED = re.compile(rb"^[^\n]*\\[ \t]*\n(?:[^\n]*\\[ \t]*\n)*[^\n]*", re.M)
_OBJ_BACKSLASH_NEWLINE = re.compile(rb"\\[ \t]*\n")


def _join_continued(m: re.Match) -> bytes:
    # Join the physical lines and put the removed newlines after the logical line, so
    # every later line keeps its line number (empty lines are ignored).
    text = m.group(0)
    return _OBJ_BACKSLASH_NEWLINE.sub(b" ", text) + b"\n" * text.count(b"\n")


def _read_obj(path: str, data: bytes) -> _Arrays:
    if b"\r" in data:
        data = data.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
    if b"#" in data:  # comments run to the end of the line (a backslash there too)
        data = re.sub(rb"#[^\n]*", b"", data)
    if b"\\" in data:
        data = _OBJ_CONTINUED.sub(_join_continued, data)

    def v_line(k: int) -> str:
        m = next(m for i, m in enumerate(_OBJ_V.finditer(data)) if i == k)
        return f"line {_line_of(data, m.start())}"

    def f_line(k: int) -> str:
        m = next(m for i, m in enumerate(_OBJ_F.finditer(data)) if i == k)
        return f"line {_line_of(data, m.start())}"

    # vertices
    rows = _OBJ_V.findall(data)
    n = len(rows)
    if n:
        fields = np.array(rows, dtype=bytes)
        short = np.flatnonzero(fields[:, 2] == b"")
        if short.size:
            raise _error(path, v_line(int(short[0])), "a vertex needs 3 coordinates")
        try:
            vertices = fields.astype(np.float64)
        except ValueError:
            flat = fields.ravel().tolist()
            k = _first_bad_token(flat, float) // 3
            raise _error(path, v_line(k), f"cannot parse vertex {k}: {rows[k]!r}") from None
    else:
        vertices = np.empty((0, 3), dtype=np.float64)

    # faces
    lines = _OBJ_F.findall(data)
    m = len(lines)
    text = b"\n".join(lines)
    sizes = _token_counts(text, m) if m else np.empty(0, np.int64)
    if b"/" in text:  # keep the position index of v/vt/vn, v//vn, v/vt
        text = re.sub(rb"/\S*", b"", text)
    tokens = text.split()
    try:
        if len(tokens) != int(sizes.sum()):  # an entry without a position, e.g. "/2"
            raise ValueError
        indices = _parse(tokens, np.int64)
    except ValueError:
        for k, line in enumerate(lines):
            entries = line.split()
            for entry in entries:
                head = entry.split(b"/")[0]
                try:
                    int(head)
                except ValueError:
                    raise _error(
                        path, f_line(k), f"face {k}: invalid vertex entry {entry.decode()!r}"
                    ) from None
        raise _error(path, "", "cannot parse the faces") from None  # pragma: no cover

    offsets = _csr(sizes)
    zero = np.flatnonzero(indices == 0)
    if zero.size:
        k = int(np.searchsorted(offsets, zero[0], side="right")) - 1
        raise _error(path, f_line(k), f"face {k}: OBJ indices start at 1, got 0")
    negative = indices < 0
    if negative.any():
        # relative index -j: the j-th vertex back from the last one defined before the face
        v_pos = np.array([mv.start() for mv in _OBJ_V.finditer(data)], dtype=np.int64)
        f_pos = np.array([mf.start() for mf in _OBJ_F.finditer(data)], dtype=np.int64)
        defined = np.repeat(np.searchsorted(v_pos, f_pos), sizes)
        indices = np.where(negative, indices + defined, indices - 1)
    else:
        indices = indices - 1
    _check_faces(path, sizes, indices, n, f_line)
    return vertices, offsets, indices


# --------------------------------------------------------------------------- OFF

_OFF_KEYWORD = re.compile(rb"^(ST)?(C)?(N)?(4)?(n)?OFF$")


def _read_off(path: str, data: bytes) -> _Arrays:
    if b"\r" in data:
        data = data.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
    if b"#" in data:
        data = re.sub(rb"#[^\n]*", b"", data)
    lines = data.split(b"\n")
    # (line number, text) of the non-empty lines
    content = [(i + 1, ln) for i, ln in enumerate(lines) if ln and not ln.isspace()]
    if not content:
        raise _error(path, "", "empty OFF file")
    head = content[0][1].split()
    keyword = _OFF_KEYWORD.match(head[0])
    extras = False  # vertex lines may carry colours, normals or texture coordinates
    if keyword:
        if keyword.group(4) or keyword.group(5):
            raise _error(path, "line 1", f"{head[0].decode()} (4D/nD OFF) is not supported")
        if b"BINARY" in head[1:]:
            raise _error(path, "line 1", "binary OFF is not supported")
        extras = any(keyword.group(i) for i in (1, 2, 3))
        head = head[1:]
        content = content[1:]
    if not head:  # counts on the next line
        if not content:
            raise _error(path, "", "missing the vertex and face counts")
        head = content[0][1].split()
        content = content[1:]
    counts_line = content[0][0] - 1 if content else len(lines)
    try:
        nv, nf = int(head[0]), int(head[1])
        if nv < 0 or nf < 0:
            raise ValueError
    except (ValueError, IndexError):
        raise _error(
            path, f"line {counts_line}", "expected '<vertices> <faces> [<edges>]' counts"
        ) from None

    body = content[: nv + nf]
    if len(body) < nv + nf or (not extras and nv and len(body[0][1].split()) != 3):
        return _read_off_tokens(path, content, nv, nf)

    # vertices: one per line, the first three fields
    vlines = [ln for _, ln in body[:nv]]
    vtext = b"\n".join(vlines)
    counts = _token_counts(vtext, nv)
    short = np.flatnonzero(counts < 3)
    if short.size:
        lineno = body[int(short[0])][0]
        raise _error(path, f"line {lineno}", "a vertex needs 3 coordinates")
    try:
        if (counts == 3).all():
            vertices = _parse(vtext.split(), np.float64).reshape(nv, 3)
        else:
            vertices = _parse([f for ln in vlines for f in ln.split()[:3]], np.float64)
            vertices = vertices.reshape(nv, 3)
    except ValueError:
        for k, ln in enumerate(vlines):
            if _first_bad_token(ln.split()[:3], float) >= 0:
                raise _error(path, f"line {body[k][0]}", f"cannot parse vertex {k}") from None
        raise  # pragma: no cover

    # faces: "n i_1 ... i_n [colour]" one per line
    flines = [ln for _, ln in body[nv:]]
    ftext = b"\n".join(flines)
    fcounts = _token_counts(ftext, nf)
    empty = np.flatnonzero(fcounts == 0)  # cannot happen: blank lines were dropped
    assert empty.size == 0
    tokens = ftext.split()
    try:
        values = _parse(tokens, np.int64)
    except ValueError:  # float colours after the indices
        try:
            values = _parse(tokens, np.float64)
        except ValueError:
            k = _first_bad_token(tokens, float)
            line_k = int(np.searchsorted(np.cumsum(fcounts), k, side="right"))
            raise _error(
                path, f"line {body[nv + line_k][0]}", f"cannot parse {tokens[k].decode()!r}"
            ) from None
    first = _csr(fcounts)[:-1]
    sizes = values[first]
    where = lambda k: f"line {body[nv + k][0]}"  # noqa: E731
    if values.dtype != np.int64 and not np.array_equal(sizes, np.floor(sizes)):
        k = int(np.flatnonzero(sizes != np.floor(sizes))[0])
        raise _error(path, where(k), f"face {k}: vertex count must be an integer")
    sizes = sizes.astype(np.int64)
    _check_sizes(path, sizes, where)
    overrun = np.flatnonzero(sizes + 1 > fcounts)
    if overrun.size:
        k = int(overrun[0])
        raise _error(
            path,
            where(k),
            f"face {k} declares {int(sizes[k])} vertices but lists {int(fcounts[k]) - 1}",
        )
    offsets = _csr(sizes)
    gather = np.repeat(first + 1 - offsets[:-1], sizes) + np.arange(offsets[-1])
    indices = values[gather]
    if indices.dtype != np.int64:
        if not np.array_equal(indices, np.floor(indices)):
            j = int(np.flatnonzero(indices != np.floor(indices))[0])
            k = int(np.searchsorted(offsets, j, side="right")) - 1
            raise _error(path, where(k), f"face {k}: vertex indices must be integers")
        indices = indices.astype(np.int64)
    _check_faces(path, sizes, indices, nv, where)
    return vertices, offsets, indices


def _check_sizes(path: str, sizes: np.ndarray, where: Callable[[int], str]) -> None:
    small = np.flatnonzero(sizes < 3)
    if small.size:
        k = int(small[0])
        raise _error(path, where(k), f"face {k} has {int(sizes[k])} vertices (at least 3 needed)")


def _read_off_tokens(path: str, content: list, nv: int, nf: int) -> _Arrays:
    """OFF whose data is not one element per line: read it as a token stream."""
    tokens = [t for _, ln in content for t in ln.split()]
    if len(tokens) < 3 * nv:
        raise _error(path, "", f"truncated: {nv} vertices declared, data ends early")
    try:
        vertices = _parse(tokens[: 3 * nv], np.float64).reshape(nv, 3)
        rest = _parse(tokens[3 * nv :], np.int64)
    except ValueError:
        raise _error(
            path, "", "cannot parse the data as an OFF token stream (3 coordinates per vertex)"
        ) from None
    sizes = np.empty(nf, dtype=np.int64)
    pos = 0
    for k in range(nf):
        if pos >= len(rest):
            raise _error(path, "", f"truncated: {nf} faces declared, data ends at face {k}")
        sizes[k] = rest[pos]
        if sizes[k] < 3:
            raise _error(path, f"face {k}", f"face {k} has {sizes[k]} vertices (at least 3 needed)")
        pos += 1 + int(sizes[k])
    if pos > len(rest):
        raise _error(path, "", f"truncated: data ends inside face {nf - 1}")
    offsets = _csr(sizes)
    first = offsets[:-1] + np.arange(1, nf + 1)
    indices = rest[np.repeat(first - offsets[:-1], sizes) + np.arange(offsets[-1])]
    _check_faces(path, sizes, indices, nv, lambda k: f"face {k}")
    return vertices, offsets, indices


# --------------------------------------------------------------------------- PLY

_PLY_TYPES = {
    "char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1",
    "short": "i2", "int16": "i2", "ushort": "u2", "uint16": "u2",
    "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
    "long": "i8", "int64": "i8", "ulong": "u8", "uint64": "u8",
    "float": "f4", "float32": "f4", "double": "f8", "float64": "f8",
}  # fmt: skip
_STRUCT = {"i1": "b", "u1": "B", "i2": "h", "u2": "H", "i4": "i", "u4": "I", "i8": "q", "u8": "Q"}


class _Element:
    def __init__(self, name: str, count: int, line: int) -> None:
        self.name = name
        self.count = count
        self.line = line
        # (name, value type, count type or None for a scalar)
        self.props: list = []

    def index(self, name: str) -> int:
        return [p[0] for p in self.props].index(name)

    def face_list(self) -> int:
        names = [p[0] for p in self.props]
        for wanted in ("vertex_indices", "vertex_index"):
            if wanted in names and self.props[names.index(wanted)][2] is not None:
                return names.index(wanted)
        lists = [i for i, p in enumerate(self.props) if p[2] is not None]
        if len(lists) == 1:
            return lists[0]
        raise ValueError("face element has no 'vertex_indices' list property")


def _ply_header(path: str, data: bytes) -> tuple:
    if not data.startswith(b"ply"):
        raise _error(path, "line 1", "not a PLY file (expected 'ply')")
    end = re.search(rb"(?:^|\n)end_header[ \t]*\r?\n", data)
    if end is None:
        raise _error(path, "", "PLY header has no 'end_header' line")
    try:
        header = data[: end.start()].decode("ascii").splitlines()
    except UnicodeDecodeError:
        raise _error(path, "", "PLY header is not ASCII") from None
    encoding = None
    elements: list = []
    for lineno, line in enumerate(header[1:], start=2):
        words = line.split()
        if not words or words[0] in ("comment", "obj_info"):
            continue
        where = f"header line {lineno}"
        try:
            if words[0] == "format":
                if words[1] not in ("ascii", "binary_little_endian", "binary_big_endian"):
                    raise ValueError
                encoding = words[1]
            elif words[0] == "element":
                elements.append(_Element(words[1], int(words[2]), lineno))
                if elements[-1].count < 0:
                    raise ValueError
            elif words[0] == "property":
                if not elements:
                    raise ValueError
                if words[1] == "list":
                    count_t, value_t = _PLY_TYPES[words[2]], _PLY_TYPES[words[3]]
                    if count_t[0] == "f":
                        raise ValueError
                    elements[-1].props.append((words[4], value_t, count_t))
                else:
                    elements[-1].props.append((words[2], _PLY_TYPES[words[1]], None))
            else:
                raise ValueError
        except (ValueError, IndexError, KeyError):
            raise _error(path, where, f"cannot parse {line.strip()!r}") from None
    if encoding is None:
        raise _error(path, "", "PLY header has no 'format' line")
    return encoding, elements, end.end()


def _read_ply(path: str, data: bytes) -> _Arrays:
    encoding, elements, start = _ply_header(path, data)
    names = [e.name for e in elements]
    if "tristrips" in names:
        raise _error(path, "", "PLY 'tristrips' elements are not supported")
    vertex = elements[names.index("vertex")] if "vertex" in names else None
    face = elements[names.index("face")] if "face" in names else None
    if vertex is not None:
        for c in "xyz":
            if c not in [p[0] for p in vertex.props] or vertex.props[vertex.index(c)][2]:
                raise _error(
                    path, f"header line {vertex.line}", f"vertex element has no scalar {c!r}"
                )
    if face is not None:
        try:
            face.face_list()
        except ValueError as e:
            raise _error(path, f"header line {face.line}", str(e)) from None
    reader = _ply_ascii if encoding == "ascii" else _ply_binary
    out = reader(path, data, start, elements, encoding)
    vertices = out.get("vertex", np.empty((0, 3), dtype=np.float64))
    if face is None:
        return vertices, np.zeros(1, dtype=np.int64), np.empty(0, dtype=np.int64)
    sizes, indices = out["face"]
    where = lambda k: f"element 'face' row {k}"  # noqa: E731
    _check_faces(path, sizes, indices, len(vertices), where)
    return vertices, _csr(sizes), indices


def _ply_binary(path: str, data: bytes, pos: int, elements: list, encoding: str) -> dict:
    endian = "<" if encoding == "binary_little_endian" else ">"
    u8 = np.frombuffer(data, dtype=np.uint8)
    out: dict = {}
    for el in elements:
        wanted = el.name in ("vertex", "face")
        target = el.face_list() if el.name == "face" else -1
        has_lists = any(p[2] is not None for p in el.props)

        def truncated(row: int) -> InvalidInputError:
            return _error(
                path,
                f"element {el.name!r} row {row}",
                f"file is truncated ({len(data)} bytes; element {el.name!r} has {el.count} "
                "rows)",
            )

        # 1. Every row with the layout of the first one (all triangles, say): read the
        #    element with one structured frombuffer and check the list counts.
        layout = None
        if el.count == 0:
            layout = np.dtype([])
        elif not has_lists:
            layout = np.dtype([(f"p{i}", endian + p[1]) for i, p in enumerate(el.props)])
        else:
            fields, at = [], pos
            for i, (_, value_t, count_t) in enumerate(el.props):
                if count_t is None:
                    fields.append((f"p{i}", endian + value_t))
                    at += int(value_t[1])
                    continue
                if at + int(count_t[1]) > len(data):
                    raise truncated(0)
                n = int(np.frombuffer(data, endian + count_t, 1, at)[0])
                if n < 0:
                    raise _error(path, f"element {el.name!r} row 0", f"list length {n}")
                fields += [(f"c{i}", endian + count_t), (f"p{i}", endian + value_t, (n,))]
                at += int(count_t[1]) + n * int(value_t[1])
            layout = np.dtype(fields)
        rows = None
        if layout is not None and pos + el.count * layout.itemsize <= len(data):
            rows = np.frombuffer(data, layout, el.count, pos) if el.count else None
            if has_lists and rows is not None:
                for i, p in enumerate(el.props):
                    if p[2] is not None and (rows[f"c{i}"] != layout[f"p{i}"].shape[0]).any():
                        rows = None  # ragged
                        break
        if rows is not None or el.count == 0:
            if wanted and el.name == "vertex":
                out["vertex"] = _xyz(rows, el, lambda c: f"p{el.index(c)}")
            elif wanted:
                idx = rows[f"p{target}"] if rows is not None else np.empty((0, 0))
                sizes = np.full(el.count, idx.shape[1] if idx.ndim == 2 else 0, np.int64)
                out["face"] = (sizes, idx.astype(np.int64).ravel())
            pos += el.count * layout.itemsize
            continue
        if not has_lists:
            raise truncated(max(0, (len(data) - pos) // layout.itemsize))

        # 2. Ragged lists: find where each row starts with a Python loop (~0.5 us a row),
        #    then gather the wanted values with numpy.
        segments = []  # (None, bytes) for scalars, (struct format, count bytes, value bytes, i)
        for i, (_, value_t, count_t) in enumerate(el.props):
            if count_t is None:
                if segments and segments[-1][0] is None:
                    segments[-1] = (None, segments[-1][1] + int(value_t[1]))
                else:
                    segments.append((None, int(value_t[1])))
            else:
                segments.append(
                    (endian + _STRUCT[count_t], int(count_t[1]), int(value_t[1]), i)
                )
        row_start, list_start, list_len = [], [], []
        row = 0
        try:
            unpack = struct.unpack_from
            for row in range(el.count):
                row_start.append(pos)
                for seg in segments:
                    if seg[0] is None:
                        pos += seg[1]
                        continue
                    n = unpack(seg[0], data, pos)[0]
                    if seg[3] == target:
                        list_start.append(pos + seg[1])
                        list_len.append(n)
                    pos += seg[1] + n * seg[2]
                    if n < 0:
                        raise _error(path, f"element {el.name!r} row {row}", f"list length {n}")
        except struct.error:
            raise truncated(row) from None
        if pos > len(data):
            raise truncated(el.count - 1)
        if el.name == "vertex":
            first_list = next(i for i, p in enumerate(el.props) if p[2] is not None)
            if any(el.index(c) > first_list for c in "xyz"):
                raise _error(
                    path,
                    f"header line {el.line}",
                    "x, y, z after a list property of varying length are not supported",
                )
            offset = {c: sum(int(p[1][1]) for p in el.props[: el.index(c)]) for c in "xyz"}
            starts = np.asarray(row_start, dtype=np.int64)
            out["vertex"] = np.column_stack(
                [_gather(u8, starts + offset[c], endian + el.props[el.index(c)][1]) for c in "xyz"]
            ).astype(np.float64)
        elif el.name == "face":
            sizes = np.asarray(list_len, dtype=np.int64)
            value_t = endian + el.props[target][1]
            item = np.dtype(value_t).itemsize
            offsets = _csr(sizes)
            within = np.arange(offsets[-1]) - np.repeat(offsets[:-1], sizes)
            starts = np.repeat(np.asarray(list_start, dtype=np.int64), sizes) + within * item
            out["face"] = (sizes, _gather(u8, starts, value_t).astype(np.int64))
    return out


def _gather(u8: np.ndarray, starts: np.ndarray, dtype: str) -> np.ndarray:
    """Values of ``dtype`` at byte offsets ``starts`` of the byte array ``u8``."""
    size = np.dtype(dtype).itemsize
    raw = u8[starts[:, None] + np.arange(size)]
    return np.ascontiguousarray(raw).view(dtype).ravel()


def _xyz(rows: Optional[np.ndarray], el: _Element, field: Callable[[str], str]) -> np.ndarray:
    if rows is None:
        return np.empty((0, 3), dtype=np.float64)
    return np.column_stack([rows[field(c)] for c in "xyz"]).astype(np.float64)


def _ply_ascii(path: str, data: bytes, pos: int, elements: list, encoding: str) -> dict:
    body = data[pos:]
    if b"\r" in body:
        body = body.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
    first_line = _line_of(data, pos)
    lines = body.split(b"\n")
    content = [(i + first_line, ln) for i, ln in enumerate(lines) if ln and not ln.isspace()]
    out: dict = {}
    at = 0
    for el in elements:
        rows = content[at : at + el.count]
        at += el.count
        if len(rows) < el.count:
            raise _error(
                path,
                f"element {el.name!r} row {len(rows)}",
                f"file is truncated (element {el.name!r} has {el.count} rows)",
            )
        if el.name not in ("vertex", "face"):
            continue
        where = lambda k, rows=rows: f"line {rows[k][0]}"  # noqa: E731
        text = b"\n".join(ln for _, ln in rows)
        counts = _token_counts(text, el.count)
        tokens = text.split()
        try:
            values = _parse(tokens, np.float64)
        except ValueError:
            k = _first_bad_token(tokens, float)
            row = int(np.searchsorted(np.cumsum(counts), k, side="right"))
            raise _error(path, where(row), f"cannot parse {tokens[k].decode()!r}") from None
        first = _csr(counts)[:-1]
        lists = [i for i, p in enumerate(el.props) if p[2] is not None]
        target = el.face_list() if el.name == "face" else None
        # the property that ends the part of each row at fixed token positions
        fixed = lists[0] if lists else len(el.props)
        if el.name == "vertex":
            cols = [el.index(c) for c in "xyz"]
            if any(c > fixed for c in cols):
                raise _error(
                    path,
                    f"header line {el.line}",
                    "x, y, z after a list property are not supported",
                )
            need = fixed + 1 if lists else len(el.props)
            short = np.flatnonzero(counts < need if lists else counts != need)
            if short.size:
                k = int(short[0])
                raise _error(
                    path, where(k), f"vertex {k} has {counts[k]} values, expected {need}"
                )
            out["vertex"] = values[first[:, None] + np.asarray(cols)]
            continue
        if target != fixed:
            raise _error(
                path,
                f"header line {el.line}",
                "a list property before the face's index list is not supported",
            )
        sizes_f = values[first + fixed] if el.count else np.empty(0)
        if not np.array_equal(sizes_f, np.floor(sizes_f)):
            k = int(np.flatnonzero(sizes_f != np.floor(sizes_f))[0])
            raise _error(path, where(k), f"face {k}: list length must be an integer")
        sizes = sizes_f.astype(np.int64)
        _check_sizes(path, sizes, where)
        after = len(el.props) - fixed - 1  # scalars after the list (if no other lists)
        expected = fixed + 1 + sizes + (after if len(lists) == 1 else 0)
        bad = np.flatnonzero(counts != expected if len(lists) == 1 else counts < expected)
        if bad.size:
            k = int(bad[0])
            raise _error(
                path, where(k), f"face {k} has {counts[k]} values, expected {expected[k]}"
            )
        offsets = _csr(sizes)
        gather = np.repeat(first + fixed + 1 - offsets[:-1], sizes) + np.arange(offsets[-1])
        idx = values[gather]
        if not np.array_equal(idx, np.floor(idx)):
            j = int(np.flatnonzero(idx != np.floor(idx))[0])
            k = int(np.searchsorted(offsets, j, side="right")) - 1
            raise _error(path, where(k), f"face {k}: vertex indices must be integers")
        out["face"] = (sizes, idx.astype(np.int64))
    return out


# --------------------------------------------------------------------------- STL


def _read_stl(path: str) -> _Arrays:
    import meshio  # a dependency; imported here so that the other formats do not need it
    import meshio.stl

    try:
        with warnings.catch_warnings(), np.errstate(over="ignore"):
            # meshio's binary test `84 + num_triangles * 50` overflows a uint32 scalar
            # for ASCII files under numpy 2 (harmless: it is only compared)
            warnings.simplefilter("ignore", RuntimeWarning)
            mesh = meshio.stl.read(path)
    except (meshio.ReadError, ValueError, IndexError, UnicodeDecodeError) as e:
        raise _error(
            path,
            "",
            f"not a valid STL file (neither binary: size {os.path.getsize(path)} bytes "
            f"is not 84 + 50 * triangles, nor ASCII: {type(e).__name__}: {e})",
        ) from None
    vertices = np.asarray(mesh.points, dtype=np.float64).reshape(-1, 3)
    triangles = [c.data for c in mesh.cells if c.type == "triangle"]
    faces = np.concatenate(triangles) if triangles else np.empty((0, 3), np.int64)
    faces = np.ascontiguousarray(faces, dtype=np.int64)
    offsets = np.arange(0, 3 * len(faces) + 1, 3, dtype=np.int64)
    return vertices, offsets, faces.ravel()


_READERS = {"obj": _read_obj, "off": _read_off, "ply": _read_ply}
