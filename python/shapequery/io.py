"""Reading mesh files: :func:`shapequery.load`.

Which reader handles which format, and why
------------------------------------------
The rule is to use a maintained I/O library where it reads the file as it is, and to
write a reader only where none does. meshio 5.3.5 and trimesh 5.2.4 were run on every
mesh of the test data (``shared/data/meshes``); what was found:

* **STL** -> ``meshio.stl.read``. It reads binary and ASCII STL (telling them apart by
  the file size, so a binary file whose header starts with ``solid`` works) and merges
  exactly equal positions with ``np.unique``, in order of first occurrence: the policy
  here. It is called directly, not through ``meshio.read``, which prints and calls
  ``sys.exit(1)`` when a reader fails. Under numpy 2 its binary/ASCII test overflows a
  ``uint32`` scalar on ASCII files (a ``RuntimeWarning``, an error under the test
  suite's ``filterwarnings = error``; silenced here with ``np.errstate``).
* **OBJ** -> own reader. meshio's fails on every file whose ``vt``/``vn`` count differs
  from its ``v`` count (beast, spot_quadrangulated, quadknot, rabbit, joined_tetrahedra),
  fails on line continuations (wallhole) and turns negative (relative) indices into
  wrong ones without an error. trimesh fan-triangulates polygons, splits vertices by
  ``vt``/``vn`` unless ``maintain_order=True``, and needs Pillow for any file with ``vt``.
* **OFF** -> own reader. meshio's reads triangles only (it fails on halftunnel,
  double-torus-example, non_manifold_face_graph) and reads the data as one token
  stream, so per-face colours break it. trimesh triangulates in ``load_off`` and fails
  on double-torus-example under numpy 2.
* **PLY** -> own reader. meshio's binary reader fails when a face has scalar properties
  besides its index list (cycloidal, fixed_top: "buffer size must be a multiple of
  element size"), rejects elements other than vertex and face, and walks ragged lists
  in Python (0.4 s for the 1.4 M-triangle test file, against 0.05 s here).
  trimesh triangulates (``_elements_to_kwargs``). plyfile, not a dependency, is correct
  but takes 2.6 s on the 1.4 M-face test file unless told the list length.

The readers are vectorised: regular expressions pick the OBJ lines, token counts per
line are computed on the byte array, and binary PLY rows of one layout are read with a
single structured ``np.frombuffer``; a Python loop over rows remains only for binary PLY
faces of varying size (about 0.2 us a face).
"""

from __future__ import annotations

import os
import re
import struct
import warnings
from typing import Any, Callable, Literal, Union

import numpy as np

from ._errors import InvalidInputError, NotSupportedError
from ._mesh import Mesh

__all__ = ["SUPPORTED_FORMATS", "WRITE_FORMATS", "load", "save", "save_balls", "save_complex"]

#: The file formats :func:`load` reads, named by extension (case-insensitive).
SUPPORTED_FORMATS = ("obj", "off", "ply", "stl")

PathLike = Union[str, "os.PathLike[str]"]
# what every reader returns: vertices (n, 3) float64, offsets (m + 1,), indices (k,) int64
_Arrays = tuple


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
    OBJ: only ``v`` and ``f`` lines are read. A face entry ``v/vt/vn`` contributes its
    position index; a negative index counts back from the last vertex defined before
    the face; a backslash at the end of a line continues it; ``#`` starts a comment.
    PLY: ascii and both binary encodings; the face list is ``vertex_indices`` (or
    ``vertex_index``); other elements and properties are skipped. OFF: extra fields on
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
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path must be a str or os.PathLike, got {type(path).__name__}")
    path = os.fsdecode(os.fspath(path))
    fmt = _resolve_format(path, file_format)
    if fmt == "stl":
        vertices, offsets, indices = _read_stl(path)
    else:
        with open(path, "rb") as f:
            data = f.read()
        vertices, offsets, indices = _READERS[fmt](path, data)
    try:
        return Mesh.from_csr(vertices, offsets, indices)
    except InvalidInputError as e:  # e.g. a NaN coordinate
        raise type(e)(f"{path}: {e}") from e


def _resolve_format(path: str, file_format: str | None) -> str:
    supported = ", ".join(SUPPORTED_FORMATS)
    if file_format is not None:
        fmt = file_format.lower().lstrip(".") if isinstance(file_format, str) else None
        if fmt not in SUPPORTED_FORMATS:
            raise InvalidInputError(
                f"file_format must be one of {supported} or None, got {file_format!r}"
            )
        return fmt
    ext = os.path.splitext(path)[1].lower().lstrip(".")
    if ext not in SUPPORTED_FORMATS:
        shown = f"extension '.{ext}'" if ext else "no extension"
        raise InvalidInputError(
            f"{path}: cannot read a file with {shown}; supported formats: {supported} "
            "(file_format= overrides the extension)"
        )
    return ext


# --------------------------------------------------------------------------- helpers


def _error(
    path: str, where: str, message: str, kind: type = InvalidInputError
) -> InvalidInputError:
    return kind(f"{path}: {where}: {message}" if where else f"{path}: {message}")


def _line_of(data: bytes, pos: int) -> int:
    """1-based number of the line holding byte ``pos``."""
    return data.count(b"\n", 0, pos) + 1


def _normalize_text(data: bytes) -> bytes:
    """LF line ends and no ``#`` comments (each runs to the end of its line)."""
    if b"\r" in data:
        data = data.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
    if b"#" in data:
        data = re.sub(rb"#[^\n]*", b"", data)
    return data


def _content_lines(data: bytes, first_line: int = 1) -> list:
    """(line number, text) of every line that is not blank."""
    return [
        (i, ln) for i, ln in enumerate(data.split(b"\n"), first_line) if ln and not ln.isspace()
    ]


def _token_counts(text: bytes, n_lines: int) -> np.ndarray:
    """The number of whitespace-separated tokens on each of the lines of ``text``."""
    a = np.frombuffer(text, dtype=np.uint8)
    space = (a == 32) | ((a >= 9) & (a <= 13))
    starts = ~space
    starts[1:] &= space[:-1]
    line = np.searchsorted(np.flatnonzero(a == 10), np.flatnonzero(starts))
    return np.bincount(line, minlength=n_lines).astype(np.int64)


def _parse(tokens: list, dtype: type) -> np.ndarray:
    """Byte-string tokens as numbers (ValueError for a bad one)."""
    if not tokens:
        return np.empty(0, dtype=dtype)
    return np.array(tokens, dtype=bytes).astype(dtype)


def _fromstring_raises() -> bool:
    """Whether np.fromstring raises at a bad token (recent numpy) or warns and stops."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            np.fromstring(b"1 x", dtype=np.float64, sep=" ")
        except ValueError:
            return True
    return False


_FROMSTRING_RAISES = _fromstring_raises()


def _fromstring(text: bytes, dtype: type) -> np.ndarray | None:
    """numpy's C parser (5-10x faster than splitting), or None if it stops at a bad token."""
    try:
        if _FROMSTRING_RAISES:  # no warning filters to touch (they are process-wide)
            return np.fromstring(text, dtype=dtype, sep=" ")
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            values: np.ndarray = np.fromstring(text, dtype=dtype, sep=" ")
        return None if caught else values
    except ValueError:
        return None


def _parse_text(text: bytes, count: int, dtype: type) -> np.ndarray:
    """The ``count`` whitespace-separated numbers of ``text``; ValueError for anything else."""
    if count:
        values = _fromstring(text, dtype)
        if values is not None and values.size == count:
            return values
    tokens = text.split()
    if len(tokens) != count:
        raise ValueError(f"expected {count} numbers, found {len(tokens)} fields")
    return _parse(tokens, dtype)


def _first_bad(tokens: list, convert: type) -> int:
    for i, token in enumerate(tokens):
        try:
            convert(token)
        except ValueError:
            return i
    return -1


def _csr(sizes: np.ndarray) -> np.ndarray:
    offsets = np.zeros(len(sizes) + 1, dtype=np.int64)
    np.cumsum(sizes, out=offsets[1:])
    return offsets


def _face_of(offsets: np.ndarray, position: int) -> int:
    """The face holding ``indices[position]``."""
    return int(np.searchsorted(offsets, position, side="right")) - 1


def _check_faces(
    path: str,
    offsets: np.ndarray,
    indices: np.ndarray,
    n_vertices: int,
    where: Callable[[int], str],
    as_written: np.ndarray | None = None,
) -> None:
    """Raise for the first face of < 3 vertices or with an index outside [0, n).

    ``as_written``: the indices as the file writes them (OBJ: 1-based or negative), for
    the message.
    """
    _check_sizes(path, np.diff(offsets), where)
    bad = np.flatnonzero((indices < 0) | (indices >= n_vertices))
    if bad.size:
        j = int(bad[0])
        k = _face_of(offsets, j)
        if as_written is None:
            index, valid = int(indices[j]), f"0..{n_vertices - 1}"
        else:
            index, valid = int(as_written[j]), f"1..{n_vertices} or -1..-{n_vertices} (relative)"
        raise _error(
            path,
            where(k),
            f"face {k} refers to vertex {index}, but the file has {n_vertices} vertices "
            f"(valid: {valid})",
        )


def _check_sizes(path: str, sizes: np.ndarray, where: Callable[[int], str]) -> None:
    small = np.flatnonzero(sizes < 3)
    if small.size:
        k = int(small[0])
        raise _error(path, where(k), f"face {k} has {int(sizes[k])} vertices (at least 3 needed)")


class _LayoutError(InvalidInputError):
    """The data does not have the one-element-per-line layout (OFF may use another)."""


class _Rows:
    """Text rows, one element per line; the tokens of all rows parsed at once."""

    def __init__(self, path: str, rows: list, floats: bool) -> None:
        self.path, self.rows = path, rows
        text = b"\n".join(ln for _, ln in rows)
        self.counts = _token_counts(text, len(rows))
        self.first = _csr(self.counts)[:-1]  # index of each row's first token
        for dtype in (np.float64,) if floats else (np.int64, np.float64):
            try:
                self.values = _parse_text(text, int(self.counts.sum()), dtype)
                break
            except ValueError:
                pass
        else:
            tokens = text.split()
            j = _first_bad(tokens, float)
            row = int(np.searchsorted(np.cumsum(self.counts), j, side="right"))
            raise _error(path, self.where(row), f"cannot parse {tokens[j].decode()!r}")

    def where(self, k: int) -> str:
        return f"line {self.rows[k][0]}"

    def columns(self, columns: list, what: str) -> np.ndarray:
        """Columns of a table whose rows have at least ``max(columns) + 1`` fields."""
        short = np.flatnonzero(self.counts <= max(columns))
        if short.size:
            k = int(short[0])
            raise _LayoutError(
                f"{self.path}: {self.where(k)}: {what} {k} has {int(self.counts[k])} fields, "
                f"expected at least {max(columns) + 1}"
            )
        return self.values[self.first[:, None] + np.asarray(columns)].astype(np.float64)

    def lists(self, column: int, trailing: int | None) -> tuple:
        """The list ``n v_1 .. v_n`` at ``column`` of every row, as CSR (offsets, values).

        ``trailing``: the exact number of fields after the list, or None for any.
        """
        short = np.flatnonzero(self.counts <= column)
        if short.size:
            k = int(short[0])
            raise _LayoutError(
                f"{self.path}: {self.where(k)}: face {k} has {int(self.counts[k])} fields, "
                f"expected the list at field {column + 1}"
            )
        sizes = self.values[self.first + column]
        self._integers(sizes, lambda k: k, "a list length")
        sizes = sizes.astype(np.int64)
        _check_sizes(self.path, sizes, self.where)
        needed = column + 1 + sizes + (trailing or 0)
        bad = np.flatnonzero(
            self.counts != needed if trailing is not None else self.counts < needed
        )
        if bad.size:
            k = int(bad[0])
            raise _LayoutError(
                f"{self.path}: {self.where(k)}: face {k} lists {int(sizes[k])} vertices, so "
                f"{'' if trailing is None else 'exactly '}{int(needed[k])} fields are "
                f"expected, found {int(self.counts[k])}"
            )
        offsets = _csr(sizes)
        values = self.values[np.repeat(self.first + column + 1 - offsets[:-1], sizes)
                             + np.arange(offsets[-1])]  # fmt: skip
        self._integers(values, lambda j: _face_of(offsets, j), "a vertex index")
        return offsets, values.astype(np.int64)

    def _integers(self, values: np.ndarray, row: Callable[[int], int], what: str) -> None:
        if values.dtype.kind == "f":
            bad = np.flatnonzero(values != np.floor(values))
            if bad.size:
                k = row(int(bad[0]))
                raise _error(self.path, self.where(k), f"{what} must be an integer")


# --------------------------------------------------------------------------- OBJ

# A `v` line: its first three fields (empty for a `v` line with fewer).
_OBJ_V = re.compile(rb"^[ \t]*v(?:[ \t]+(\S+[ \t]+\S+[ \t]+\S+))?(?=[ \t]|$)", re.M)
# An `f` line: everything after the keyword.
_OBJ_F = re.compile(rb"^[ \t]*f(?=[ \t]|$)([^\n]*)", re.M)
# A logical line continued by trailing backslashes over several physical lines.
_OBJ_CONTINUED = re.compile(rb"^[^\n]*\\[ \t]*\n(?:[^\n]*\\[ \t]*\n)*[^\n]*", re.M)
_OBJ_BACKSLASH_NEWLINE = re.compile(rb"\\[ \t]*\n")


def _join_continued(m: re.Match) -> bytes:
    # One line, followed by the newlines it lost, so later lines keep their numbers.
    text = m.group(0)
    return _OBJ_BACKSLASH_NEWLINE.sub(b" ", text) + b"\n" * text.count(b"\n")


def _read_obj(path: str, data: bytes) -> _Arrays:
    data = _normalize_text(data)  # a comment's trailing backslash goes with the comment
    if b"\\" in data:
        data = _OBJ_CONTINUED.sub(_join_continued, data)

    def line_of(pattern: re.Pattern) -> Callable[[int], str]:
        def where(k: int) -> str:
            for i, m in enumerate(pattern.finditer(data)):
                if i == k:
                    return f"line {_line_of(data, m.start())}"
            raise AssertionError(k)  # pragma: no cover

        return where

    v_line, f_line = line_of(_OBJ_V), line_of(_OBJ_F)

    rows = _OBJ_V.findall(data)
    n = len(rows)
    if b"" in rows:
        raise _error(path, v_line(rows.index(b"")), "a vertex needs 3 coordinates")
    try:
        vertices = _parse_text(b"\n".join(rows), 3 * n, np.float64).reshape(n, 3)
    except ValueError:
        k = next(k for k, row in enumerate(rows) if _first_bad(row.split(), float) >= 0)
        coords = rows[k].decode(errors="replace")
        raise _error(path, v_line(k), f"cannot parse vertex {k}: {coords!r}") from None

    lines = _OBJ_F.findall(data)
    text = b"\n".join(lines)
    sizes = _token_counts(text, len(lines))
    offsets = _csr(sizes)
    if b"/" in text:  # the position of v/vt/vn, v//vn, v/vt
        text = re.sub(rb"/\S*", b"", text)
    try:  # an entry without a position, such as "/2", leaves fewer numbers than entries
        indices = _parse_text(text, int(offsets[-1]), np.int64)
    except ValueError:
        for k, line in enumerate(lines):
            for entry in line.split():
                if _first_bad([entry.split(b"/")[0]], int) == 0:
                    raise _error(
                        path, f_line(k), f"face {k}: bad vertex entry {entry.decode()!r}"
                    ) from None
        raise  # pragma: no cover

    zero = np.flatnonzero(indices == 0)
    if zero.size:
        k = _face_of(offsets, int(zero[0]))
        raise _error(path, f_line(k), f"face {k}: vertex index 0 (OBJ indices start at 1)")
    written = indices
    negative = written < 0
    if negative.any():
        # -j is the j-th vertex back from the last one defined before the face
        v_at = np.array([m.start() for m in _OBJ_V.finditer(data)], dtype=np.int64)
        f_at = np.array([m.start() for m in _OBJ_F.finditer(data)], dtype=np.int64)
        defined = np.repeat(np.searchsorted(v_at, f_at), sizes)
        indices = np.where(negative, written + defined, written - 1)
    else:
        indices = written - 1
    _check_faces(path, offsets, indices, n, f_line, written)
    return vertices, offsets, indices


# --------------------------------------------------------------------------- OFF

_OFF_KEYWORD = re.compile(rb"^(ST)?(C)?(N)?(4)?(n)?OFF$")


def _read_off(path: str, data: bytes) -> _Arrays:
    content = _content_lines(_normalize_text(data))
    if not content:
        raise _error(path, "", "empty OFF file")
    lineno, head = content[0][0], content[0][1].split()
    keyword = _OFF_KEYWORD.match(head[0])
    if keyword:  # the keyword is optional
        if keyword.group(4) or keyword.group(5):
            name = head[0].decode()
            raise _error(path, f"line {lineno}", f"{name} is not supported", NotSupportedError)
        if b"BINARY" in head[1:]:
            raise _error(path, f"line {lineno}", "binary OFF is not supported", NotSupportedError)
        head, content = head[1:], content[1:]
        if not head and content:  # the counts on a line of their own
            lineno, head, content = content[0][0], content[0][1].split(), content[1:]
    else:
        content = content[1:]
    try:
        nv, nf = int(head[0]), int(head[1])
        if nv < 0 or nf < 0:
            raise ValueError
    except (ValueError, IndexError):
        raise _error(
            path, f"line {lineno}", "expected the counts '<vertices> <faces> [<edges>]'"
        ) from None
    try:
        return _read_off_lines(path, content, nv, nf)
    except _LayoutError as e:
        # The format is free: whitespace may separate elements instead of line breaks.
        try:
            vertices, offsets, indices = _read_off_tokens(path, content, nv, nf)
        except (ValueError, IndexError):  # neither layout: report the line-based problem
            raise InvalidInputError(str(e)) from None
    _check_faces(path, offsets, indices, nv, lambda k: f"face {k}")
    return vertices, offsets, indices


def _read_off_lines(path: str, content: list, nv: int, nf: int) -> _Arrays:
    """One vertex or face per line; fields after the coordinates or the list are skipped."""
    if len(content) < nv + nf:
        raise _LayoutError(
            f"{path}: truncated: {nv} vertices and {nf} faces declared, "
            f"{len(content)} lines of data found"
        )
    vertices = _Rows(path, content[:nv], floats=True).columns([0, 1, 2], "vertex")
    faces = _Rows(path, content[nv : nv + nf], floats=False)
    offsets, indices = faces.lists(0, trailing=None)
    _check_faces(path, offsets, indices, nv, faces.where)
    return vertices, offsets, indices


def _read_off_tokens(path: str, content: list, nv: int, nf: int) -> _Arrays:
    """OFF as one token stream: 3 coordinates per vertex, then ``n i_1 .. i_n`` per face
    (indices not checked)."""
    tokens = [t for _, ln in content for t in ln.split()]
    vertices = _parse(tokens[: 3 * nv], np.float64).reshape(nv, 3)
    rest = _parse(tokens[3 * nv :], np.int64)
    sizes = np.empty(nf, dtype=np.int64)
    at = 0
    for k in range(nf):
        sizes[k] = rest[at]  # IndexError when truncated, as wanted
        at += 1 + max(int(rest[at]), 0)
    if at != len(rest):
        raise _LayoutError(f"{path}: {len(rest) - at} fields left after the faces")
    offsets = _csr(sizes)
    # face k's values follow its k + 1 length fields
    indices = rest[np.arange(offsets[-1]) + np.repeat(np.arange(1, nf + 1), sizes)]
    return vertices, offsets, indices


# --------------------------------------------------------------------------- PLY

_PLY_TYPES = {
    "char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1",
    "short": "i2", "int16": "i2", "ushort": "u2", "uint16": "u2",
    "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
    "int64": "i8", "uint64": "u8",
    "float": "f4", "float32": "f4", "double": "f8", "float64": "f8",
}  # fmt: skip
_STRUCT = {"i1": "b", "u1": "B", "i2": "h", "u2": "H", "i4": "i", "u4": "I", "i8": "q", "u8": "Q"}


class _Element:
    """A PLY element: its name, row count, header line and properties."""

    def __init__(self, name: str, count: int, line: int) -> None:
        self.name, self.count, self.line = name, count, line
        self.props: list = []  # (name, value type, list length type or None)

    def index(self, name: str) -> int:
        return [p[0] for p in self.props].index(name)

    @property
    def lists(self) -> list:
        return [i for i, p in enumerate(self.props) if p[2] is not None]

    def face_list(self) -> int:
        names = [p[0] for p in self.props]
        for wanted in ("vertex_indices", "vertex_index"):
            if wanted in names and self.props[names.index(wanted)][2] is not None:
                return names.index(wanted)
        if len(self.lists) == 1:
            return self.lists[0]
        raise ValueError("the face element has no 'vertex_indices' list")


def _ply_header(path: str, data: bytes) -> tuple:
    if not data.startswith(b"ply"):
        raise _error(path, "line 1", "not a PLY file (it must start with 'ply')")
    end = re.search(rb"(?:^|\n)end_header[ \t]*\r?\n", data)
    if end is None:
        raise _error(path, "", "the PLY header has no 'end_header' line")
    try:
        header = data[: end.start()].decode("ascii").splitlines()
    except UnicodeDecodeError:
        raise _error(path, "", "the PLY header is not ASCII") from None
    encoding = None
    elements: list = []
    for lineno, line in enumerate(header[1:], start=2):
        words = line.split()
        if not words or words[0] in ("comment", "obj_info"):
            continue
        try:
            if words[0] == "format":
                if words[1] not in ("ascii", "binary_little_endian", "binary_big_endian"):
                    raise ValueError
                encoding = words[1]
            elif words[0] == "element":
                elements.append(_Element(words[1], int(words[2]), lineno))
                if elements[-1].count < 0:
                    raise ValueError
            elif words[0] == "property" and elements:
                if words[1] == "list":
                    count_type, value_type = _PLY_TYPES[words[2]], _PLY_TYPES[words[3]]
                    if count_type[0] == "f":
                        raise ValueError
                    elements[-1].props.append((words[4], value_type, count_type))
                else:
                    elements[-1].props.append((words[2], _PLY_TYPES[words[1]], None))
            else:
                raise ValueError
        except (ValueError, IndexError, KeyError):
            raise _error(path, f"header line {lineno}", f"cannot parse {line.strip()!r}") from None
    if encoding is None:
        raise _error(path, "", "the PLY header has no 'format' line")
    return encoding, elements, end.end()


def _read_ply(path: str, data: bytes) -> _Arrays:
    encoding, elements, start = _ply_header(path, data)
    vertex = next((e for e in elements if e.name == "vertex"), None)
    face = next((e for e in elements if e.name == "face"), None)
    if any(e.name == "tristrips" for e in elements):
        raise _error(path, "", "PLY 'tristrips' elements are not supported", NotSupportedError)
    if vertex is not None:
        for c in "xyz":
            if c not in [p[0] for p in vertex.props] or vertex.props[vertex.index(c)][2]:
                raise _error(path, f"header line {vertex.line}", f"no vertex property {c!r}")
            if vertex.lists and vertex.index(c) > vertex.lists[0]:
                message = "vertex x, y, z after a list property are not supported"
                raise _error(path, f"header line {vertex.line}", message, NotSupportedError)
    if face is not None:
        try:
            face.face_list()
        except ValueError as e:
            raise _error(path, f"header line {face.line}", str(e)) from None
        if face.lists.index(face.face_list()) > 0:
            message = "a list property before the face's vertex list is not supported"
            raise _error(path, f"header line {face.line}", message, NotSupportedError)
    where: Callable[[int], str]
    if encoding == "ascii":
        out = _ply_ascii(path, data, start, elements, vertex, face)
        where = out.pop("where")
    else:
        out = _ply_binary(path, data, start, elements, vertex, face, encoding)
        where = lambda k: f"element 'face' row {k}"  # noqa: E731
    vertices = out.get("vertex", np.empty((0, 3), dtype=np.float64))
    offsets, indices = out.get("face", (np.zeros(1, np.int64), np.empty(0, np.int64)))
    _check_faces(path, offsets, indices, len(vertices), where)
    return vertices, offsets, indices


def _ply_ascii(path: str, data: bytes, start: int, elements: list, vertex, face) -> dict:
    content = _content_lines(data[start:].replace(b"\r", b""), _line_of(data, start))
    out: dict = {"where": lambda k: f"face {k}"}
    at = 0
    for el in elements:
        rows, at = content[at : at + el.count], at + el.count
        if len(rows) < el.count:
            raise _error(
                path, f"element {el.name!r} row {len(rows)}", "the file ends early (truncated)"
            )
        if el is vertex:
            table = _Rows(path, rows, floats=True)
            columns = [el.index(c) for c in "xyz"]
            if not el.lists:
                bad = np.flatnonzero(table.counts != len(el.props))
                if bad.size:
                    k = int(bad[0])
                    raise _error(
                        path,
                        table.where(k),
                        f"vertex {k} has {int(table.counts[k])} fields, expected {len(el.props)}",
                    )
            try:
                out["vertex"] = table.columns(columns, "vertex")
            except _LayoutError as e:
                raise InvalidInputError(str(e)) from None
        elif el is face:
            table = _Rows(path, rows, floats=False)
            column = el.face_list()
            trailing = len(el.props) - column - 1 if len(el.lists) == 1 else None
            try:
                out["face"] = table.lists(column, trailing)
            except _LayoutError as e:
                raise InvalidInputError(str(e)) from None
            out["where"] = table.where
    return out


def _ply_binary(
    path: str, data: bytes, pos: int, elements: list, vertex, face, encoding: str
) -> dict:
    endian = "<" if encoding == "binary_little_endian" else ">"
    out: dict = {}
    for el in elements:
        if el.count == 0:
            continue

        # 1. Rows all of the first row's layout (all triangles, say): one frombuffer.
        layout = _row_layout(path, data, pos, el, endian)
        rows = None
        if pos + el.count * layout.itemsize <= len(data):
            rows = np.frombuffer(data, layout, el.count, pos)
            for i in el.lists:
                if (rows[f"n{i}"] != layout[f"p{i}"].shape[0]).any():
                    rows = None  # ragged
                    break
        if rows is not None:
            pos += el.count * layout.itemsize
            if el is vertex:
                out["vertex"] = np.column_stack([rows[f"p{el.index(c)}"] for c in "xyz"])
            elif el is face:
                values = rows[f"p{el.face_list()}"]
                offsets = np.arange(el.count + 1, dtype=np.int64) * values.shape[1]
                out["face"] = (offsets, values.astype(np.int64).reshape(-1))
            continue
        if not el.lists:
            row = (len(data) - pos) // layout.itemsize
            raise _truncated(path, data, el, row)

        # 2. Lists of varying length: a Python loop finds where each row starts.
        pos = _ply_ragged(path, data, pos, el, vertex, face, endian, out)
    out.setdefault("vertex", np.empty((0, 3)))
    out["vertex"] = out["vertex"].astype(np.float64)
    return out


def _truncated(path: str, data: bytes, el: _Element, row: int) -> InvalidInputError:
    return _error(
        path,
        f"element {el.name!r} row {row}",
        f"the file is truncated ({len(data)} bytes; the element has {el.count} rows)",
    )


def _row_layout(path: str, data: bytes, pos: int, el: _Element, endian: str) -> np.dtype:
    """The structured dtype of the row at ``pos``: fields p<i> (values) and n<i> (lengths)."""
    fields: list[tuple[Any, ...]] = []
    for i, (_, value_type, count_type) in enumerate(el.props):
        if count_type is None:
            fields.append((f"p{i}", endian + value_type))
            pos += int(value_type[1])
            continue
        if pos + int(count_type[1]) > len(data):
            raise _truncated(path, data, el, 0)
        n = int(np.frombuffer(data, endian + count_type, 1, pos)[0])
        if n < 0:
            raise _error(path, f"element {el.name!r} row 0", f"negative list length {n}")
        fields += [(f"n{i}", endian + count_type), (f"p{i}", endian + value_type, (n,))]
        pos += int(count_type[1]) + n * int(value_type[1])
    return np.dtype(fields)


def _ply_ragged(
    path: str, data: bytes, pos: int, el: _Element, vertex, face, endian: str, out: dict
) -> int:
    size = [int(p[1][1]) for p in el.props]  # bytes of a scalar, or of one list value
    row_start: list = []  # of every row (vertex element only)
    list_start: list = []  # of the first value of the face list, row by row
    list_len: list = []
    target = el.face_list() if el is face else -1
    if len(el.lists) == 1 and el is not vertex:  # the usual layout, unrolled
        i = el.lists[0]
        count_type = el.props[i][2]
        pre, count_size, post = sum(size[:i]), int(count_type[1]), sum(size[i + 1 :])
        step, value_size, first = pre + count_size + post, size[i], pre + count_size
        unpack = struct.Struct(endian + _STRUCT[count_type]).unpack_from
        add_start, add_len = list_start.append, list_len.append
        try:
            for _ in range(el.count):
                n = unpack(data, pos + pre)[0]
                add_start(pos + first)
                add_len(n)
                pos += step + n * value_size
        except struct.error:
            pass
        ends = np.asarray(list_start, np.int64) + np.asarray(list_len, np.int64) * value_size + post
    else:
        # (None, bytes, -1) for a run of scalars, (format, bytes, i) for a list
        segments: list[tuple[str | None, int, int]] = []
        for i, (_, _, count_type) in enumerate(el.props):
            if count_type is not None:
                segments.append((endian + _STRUCT[count_type], int(count_type[1]), i))
            elif segments and segments[-1][0] is None:
                segments[-1] = (None, segments[-1][1] + size[i], -1)
            else:
                segments.append((None, size[i], -1))
        try:
            for _ in range(el.count):
                row_start.append(pos)
                for fmt, nbytes, i in segments:
                    if fmt is None:
                        pos += nbytes
                        continue
                    n = struct.unpack_from(fmt, data, pos)[0]
                    if i == target:
                        list_start.append(pos + nbytes)
                        list_len.append(n)
                    pos += nbytes + max(n, 0) * size[i]
            row_start.append(pos)
        except struct.error:
            pass
        ends = np.asarray(row_start[1:], dtype=np.int64)
    # the first row with a negative length, that does not fit, or whose length is cut off
    negative = np.flatnonzero(np.asarray(list_len, dtype=np.int64) < 0)
    short = np.flatnonzero(ends > len(data))
    truncated = int(short[0]) if short.size else len(ends) if len(ends) < el.count else el.count
    if negative.size and negative[0] <= truncated:
        row = int(negative[0])
        raise _error(path, f"element {el.name!r} row {row}", "negative list length")
    if truncated < el.count:
        raise _truncated(path, data, el, truncated)
    if el is vertex:
        starts = np.asarray(row_start[: el.count], dtype=np.int64)
        out["vertex"] = np.column_stack(
            [
                _gather(data, starts + sum(size[: el.index(c)]), endian + el.props[el.index(c)][1])
                for c in "xyz"
            ]
        )
    elif el is face:
        sizes = np.asarray(list_len, dtype=np.int64)
        offsets = _csr(sizes)
        value_type = endian + el.props[target][1]
        within = np.arange(offsets[-1]) - np.repeat(offsets[:-1], sizes)
        starts = np.repeat(np.asarray(list_start, dtype=np.int64), sizes)
        starts += within * np.dtype(value_type).itemsize
        out["face"] = (offsets, _gather(data, starts, value_type).astype(np.int64))
    return pos


def _gather(data: bytes, starts: np.ndarray, dtype: str) -> np.ndarray:
    """The values of ``dtype`` whose bytes start at the offsets ``starts`` of ``data``."""
    dt = np.dtype(dtype)
    # element j of this unaligned, read-only view is the value starting at byte j
    every_byte = np.ndarray((max(len(data) - dt.itemsize + 1, 0),), dt, data, strides=(1,))
    return every_byte[starts]


# --------------------------------------------------------------------------- STL


def _read_stl(path: str) -> _Arrays:
    import meshio  # a dependency; imported here, as only STL needs it
    import meshio.stl

    try:
        with np.errstate(over="ignore"):
            # meshio's binary test `84 + num_triangles * 50` overflows a numpy uint32
            # scalar for ASCII files under numpy 2; the result is only compared.
            mesh = meshio.stl.read(path)
    except (meshio.ReadError, ValueError, IndexError, UnicodeDecodeError) as e:
        detail = f"{type(e).__name__}: {e}" if str(e) else type(e).__name__
        raise _error(
            path,
            "",
            f"not an STL file: not binary ({os.path.getsize(path)} bytes is not "
            f"84 + 50 * triangles) and not ASCII ({detail})",
        ) from None
    triangles = [c.data for c in mesh.cells if c.type == "triangle"]
    faces = np.concatenate(triangles) if triangles else np.empty((0, 3), dtype=np.int64)
    vertices = np.asarray(mesh.points, dtype=np.float64).reshape(-1, 3)
    offsets = np.arange(0, 3 * len(faces) + 1, 3, dtype=np.int64)
    return vertices, offsets, np.ascontiguousarray(faces, dtype=np.int64).reshape(-1)


_READERS = {"obj": _read_obj, "off": _read_off, "ply": _read_ply}


# --------------------------------------------------------------------------- writers

#: The file formats :func:`save` writes.
WRITE_FORMATS = ("ply", "off")
PlyEncoding = Literal["binary", "ascii"]

_NUMPY_TO_PLY = {
    "i1": "char", "u1": "uchar", "i2": "short", "u2": "ushort", "i4": "int", "u4": "uint",
    "f4": "float", "f8": "double",
}  # fmt: skip


def save(
    path: PathLike,
    mesh: Any,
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
    from ._mesh import as_mesh
    from ._validate import choice

    m = as_mesh(mesh)
    path = _writable_path(path)
    fmt = _write_format(path, file_format)
    choice(encoding, "encoding", {"binary": 0, "ascii": 1})
    if fmt == "off":
        _write_off(path, m.vertices, m.offsets, m.indices)
        return
    vertex = {"x": m.vertices[:, 0], "y": m.vertices[:, 1], "z": m.vertices[:, 2]}
    _write_ply(path, {"vertex": vertex}, m.n_vertices, encoding,
               faces=("face", "vertex_indices", m.offsets, m.indices))


def save_balls(
    path: PathLike,
    balls: Any,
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
    from ._validate import choice, float_array

    choice(encoding, "encoding", {"binary": 0, "ascii": 1})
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
            raise InvalidInputError(f"properties[{name!r}] must have shape ({k},), got {array.shape}")
        columns[name] = _ply_column(array, f"properties[{name!r}]")
    _write_ply(_writable_path(path), {"vertex": columns}, k, encoding)


def save_complex(
    path: PathLike,
    complex: Any,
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
    from ._validate import choice

    choice(encoding, "encoding", {"binary": 0, "ascii": 1})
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
    path = _writable_path(path)
    fmt = _write_format(path, file_format)
    offsets = np.arange(0, 3 * len(triangles) + 1, 3, dtype=np.int64)
    if fmt == "off":
        _write_off(path, vertices, offsets, triangles.reshape(-1))
        return
    columns = {"x": vertices[:, 0], "y": vertices[:, 1], "z": vertices[:, 2]}
    _check_int32(len(vertices))
    edge = {"vertex1": edges[:, 0].astype("<i4"), "vertex2": edges[:, 1].astype("<i4")}
    _write_ply(path, {"vertex": columns, "edge": edge}, len(vertices), encoding,
               faces=("face", "vertex_indices", offsets, triangles.reshape(-1)))


def _writable_path(path: PathLike) -> str:
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path must be a str or os.PathLike, got {type(path).__name__}")
    return os.fsdecode(os.fspath(path))


def _write_format(path: str, file_format: str | None) -> str:
    if file_format is not None:
        fmt = file_format.lower().lstrip(".") if isinstance(file_format, str) else None
        if fmt not in WRITE_FORMATS:
            raise InvalidInputError(f"file_format must be one of ply, off or None, got {file_format!r}")
        return fmt
    ext = os.path.splitext(path)[1].lower().lstrip(".")
    if ext not in WRITE_FORMATS:
        raise InvalidInputError(
            f"{path}: cannot write a file with extension '.{ext}'; supported: ply, off "
            "(file_format= overrides the extension)"
        )
    return ext


def _ply_column(array: np.ndarray, name: str) -> np.ndarray:
    if array.dtype == np.bool_:
        return array.astype("u1")
    if array.dtype.kind in "iu":
        if array.dtype.itemsize <= 4:
            return array.astype(array.dtype.newbyteorder("<"))
        info = np.iinfo(np.int32)
        if array.size and (array.min() < info.min or array.max() > info.max):
            raise InvalidInputError(f"{name} does not fit a 32-bit PLY integer")
        return array.astype("<i4")
    if array.dtype.kind == "f":
        return array.astype("<f4" if array.dtype.itemsize == 4 else "<f8")
    raise InvalidInputError(f"{name} must be a boolean, integer or float array, got {array.dtype}")


def _check_int32(n_vertices: int) -> None:
    if n_vertices > np.iinfo(np.int32).max:
        raise InvalidInputError(
            f"PLY indices are 32-bit: cannot write {n_vertices} vertices")


def _format_rows(columns: list) -> bytes:
    """ASCII rows, one per element, floats with 17 significant digits (exact round trip)."""
    if not columns or not len(columns[0]):
        return b""
    parts = []
    for c in columns:
        fmt = "%.17g" if c.dtype.kind == "f" else "%d"
        parts.append(np.char.mod(fmt, c))
    rows = parts[0]
    for p in parts[1:]:
        rows = np.char.add(np.char.add(rows, " "), p)
    return ("\n".join(rows.tolist()) + "\n").encode()


def _face_lines(offsets: np.ndarray, indices: np.ndarray) -> bytes:
    sizes = np.diff(offsets)
    if not len(sizes):
        return b""
    if sizes.min() == sizes.max():
        k = int(sizes[0])
        table = np.column_stack([np.full(len(sizes), k), indices.reshape(-1, k)])
        return _format_rows([table[:, j] for j in range(k + 1)])
    text = (" ".join(map(str, face)) for face in np.split(indices, offsets[1:-1]))
    return ("\n".join(f"{s} {t}" for s, t in zip(sizes.tolist(), text)) + "\n").encode()


def _write_off(path: str, vertices: np.ndarray, offsets: np.ndarray, indices: np.ndarray) -> None:
    with open(path, "wb") as f:
        f.write(f"OFF\n{len(vertices)} {len(offsets) - 1} 0\n".encode())
        f.write(_format_rows([vertices[:, 0], vertices[:, 1], vertices[:, 2]]))
        f.write(_face_lines(offsets, indices))


def _write_ply(
    path: str,
    elements: dict[str, dict[str, np.ndarray]],
    n_vertices: int,
    encoding: str,
    faces: tuple[str, str, np.ndarray, np.ndarray] | None = None,
) -> None:
    """Elements of scalar columns (in order), then optionally a list element of faces."""
    header = ["ply", f"format {'binary_little_endian' if encoding == 'binary' else 'ascii'} 1.0",
              "comment written by shapequery"]
    for name, columns in elements.items():
        count = len(next(iter(columns.values()))) if columns else 0
        header.append(f"element {name} {count}")
        for prop, values in columns.items():
            header.append(f"property {_NUMPY_TO_PLY[values.dtype.str[1:]]} {prop}")
    if faces is not None:
        name, prop, offsets, indices = faces
        sizes = np.diff(offsets)
        _check_int32(n_vertices)
        count_type = "uchar" if not len(sizes) or sizes.max() <= 255 else "uint"
        header.append(f"element {name} {len(sizes)}")
        header.append(f"property list {count_type} int {prop}")
    with open(path, "wb") as f:
        f.write(("\n".join(header) + "\nend_header\n").encode())
        for columns in elements.values():
            if encoding == "ascii":
                f.write(_format_rows(list(columns.values())))
            else:
                cols = list(columns.items())
                n = len(cols[0][1]) if cols else 0
                table = np.empty(n, dtype=[(p, v.dtype.newbyteorder("<")) for p, v in cols])
                for p, v in cols:
                    table[p] = v
                f.write(table.tobytes())
        if faces is not None:
            if encoding == "ascii":
                f.write(_face_lines(offsets, indices))
            else:
                f.write(_face_bytes(offsets, indices, count_type))


def _face_bytes(offsets: np.ndarray, indices: np.ndarray, count_type: str) -> bytes:
    """Binary PLY face rows: the count, then the 32-bit indices, with no Python loop."""
    sizes = np.diff(offsets)
    m = len(sizes)
    width = 1 if count_type == "uchar" else 4
    starts = 4 * offsets[:-1] + width * np.arange(m)
    buf = np.empty(4 * len(indices) + width * m, dtype=np.uint8)
    is_count = np.zeros(buf.size, dtype=bool)
    for b in range(width):
        is_count[starts + b] = True
    counts = sizes.astype("<u1" if width == 1 else "<u4").view(np.uint8).reshape(m, width)
    for b in range(width):
        buf[starts + b] = counts[:, b]
    buf[~is_count] = indices.astype("<i4").view(np.uint8)
    return buf.tobytes()
