"""PLY: read (ascii and both binary encodings) and write (ascii or binary little-endian).

The face list is ``vertex_indices`` (or ``vertex_index``); other elements and
properties are skipped. Binary rows of one layout are read with a single structured
``np.frombuffer``; a Python loop over rows remains only for faces of varying size
(about 0.2 us a face).
"""

from __future__ import annotations

import re
import struct
from collections.abc import Callable
from typing import Any

import numpy as np

from .._errors import InvalidInputError, NotSupportedError
from ._common import (
    Arrays,
    LayoutError,
    Rows,
    check_faces,
    content_lines,
    csr,
    error,
    face_lines,
    face_of,
    format_rows,
    line_of,
    not_int64,
    parse_int,
)

__all__ = ["check_int32", "ply_column", "read_ply", "write_ply"]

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
        self.props: list[tuple[str, str, str | None]] = []  # name, value type, length type

    def index(self, name: str) -> int:
        return [p[0] for p in self.props].index(name)

    @property
    def lists(self) -> list[int]:
        return [i for i, p in enumerate(self.props) if p[2] is not None]

    def face_list(self) -> int:
        names = [p[0] for p in self.props]
        for wanted in ("vertex_indices", "vertex_index"):
            if wanted in names and self.props[names.index(wanted)][2] is not None:
                return names.index(wanted)
        if len(self.lists) == 1:
            return int(self.lists[0])
        raise ValueError("the face element has no 'vertex_indices' list")


def _ply_header(path: str, data: bytes) -> tuple[str, list[_Element], int]:
    if not data.startswith(b"ply"):
        raise error(path, "line 1", "not a PLY file (it must start with 'ply')")
    end = re.search(rb"(?:^|\n)end_header[ \t]*\r?\n", data)
    if end is None:
        raise error(path, "", "the PLY header has no 'end_header' line")
    try:
        header = data[: end.start()].decode("ascii").splitlines()
    except UnicodeDecodeError:
        raise error(path, "", "the PLY header is not ASCII") from None
    encoding = None
    elements: list[_Element] = []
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
                count = parse_int(words[2].encode())
                if count is None or count < 0 or len(words) != 3:
                    raise ValueError("expected 'element <name> <count>', the count a decimal "
                                     "integer in [0, 2**63)")
                elements.append(_Element(words[1], count, lineno))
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
        except (ValueError, IndexError, KeyError) as e:
            why = f": {e}" if isinstance(e, ValueError) and str(e) else ""
            raise error(path, f"header line {lineno}",
                        f"cannot parse {line.strip()!r}{why}") from None
    if encoding is None:
        raise error(path, "", "the PLY header has no 'format' line")
    return encoding, elements, end.end()


def read_ply(path: str, data: bytes) -> Arrays:
    encoding, elements, start = _ply_header(path, data)
    vertex = next((e for e in elements if e.name == "vertex"), None)
    face = next((e for e in elements if e.name == "face"), None)
    if any(e.name == "tristrips" for e in elements):
        raise error(path, "", "PLY 'tristrips' elements are not supported", NotSupportedError)
    if vertex is not None:
        for c in "xyz":
            if c not in [p[0] for p in vertex.props] or vertex.props[vertex.index(c)][2]:
                raise error(path, f"header line {vertex.line}", f"no vertex property {c!r}")
            if vertex.lists and vertex.index(c) > vertex.lists[0]:
                message = "vertex x, y, z after a list property are not supported"
                raise error(path, f"header line {vertex.line}", message, NotSupportedError)
    if face is not None:
        try:
            face.face_list()
        except ValueError as e:
            raise error(path, f"header line {face.line}", str(e)) from None
        if face.lists.index(face.face_list()) > 0:
            message = "a list property before the face's vertex list is not supported"
            raise error(path, f"header line {face.line}", message, NotSupportedError)
    where: Callable[[int], str]
    if encoding == "ascii":
        out = _ply_ascii(path, data, start, elements, vertex, face)
        where = out.pop("where")
    else:
        out = _ply_binary(path, data, start, elements, vertex, face, encoding)
        where = lambda k: f"element 'face' row {k}"  # noqa: E731
    vertices = out.get("vertex", np.empty((0, 3), dtype=np.float64))
    offsets, indices = out.get("face", (np.zeros(1, np.int64), np.empty(0, np.int64)))
    check_faces(path, offsets, indices, len(vertices), where)
    return vertices, offsets, indices


def _ply_ascii(
    path: str, data: bytes, start: int, elements: list[_Element], vertex: _Element | None,
    face: _Element | None,
) -> dict[str, Any]:
    content = content_lines(data[start:].replace(b"\r", b""), line_of(data, start))
    out: dict[str, Any] = {"where": lambda k: f"face {k}"}
    at = 0
    for el in elements:
        rows, at = content[at : at + el.count], at + el.count
        if len(rows) < el.count:
            raise error(
                path, f"element {el.name!r} row {len(rows)}", "the file ends early (truncated)"
            )
        if el is vertex:
            table = Rows(path, rows, floats=True)
            columns = [el.index(c) for c in "xyz"]
            if not el.lists:
                bad = np.flatnonzero(table.counts != len(el.props))
                if bad.size:
                    k = int(bad[0])
                    raise error(
                        path,
                        table.where(k),
                        f"vertex {k} has {int(table.counts[k])} fields, expected {len(el.props)}",
                    )
            try:
                out["vertex"] = table.columns(columns, "vertex")
            except LayoutError as e:
                raise InvalidInputError(str(e)) from None
        elif el is face:
            table = Rows(path, rows, floats=False)
            column = el.face_list()
            trailing = len(el.props) - column - 1 if len(el.lists) == 1 else None
            try:
                out["face"] = table.lists(column, trailing)
            except LayoutError as e:
                raise InvalidInputError(str(e)) from None
            out["where"] = table.where
    return out


def _ply_binary(
    path: str, data: bytes, pos: int, elements: list[_Element], vertex: _Element | None,
    face: _Element | None, encoding: str,
) -> dict[str, Any]:
    endian = "<" if encoding == "binary_little_endian" else ">"
    out: dict[str, Any] = {}
    for el in elements:
        if el.count == 0 or not el.props:  # rows of no bytes
            continue
        # the smallest row (every list empty) times the count, before anything is allocated
        smallest = sum(int((count_type or value_type)[1]) for _, value_type, count_type in el.props)
        if el.count * smallest > len(data) - pos:
            raise error(
                path, f"element {el.name!r} row {(len(data) - pos) // smallest}",
                f"the file is truncated: {el.count} rows of at least {smallest} bytes need "
                f"{el.count * smallest} bytes, {len(data) - pos} are left",
            )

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
                out["face"] = (offsets, _indices(path, values, offsets))
            continue
        if not el.lists:
            row = (len(data) - pos) // layout.itemsize
            raise _truncated(path, data, el, row)

        # 2. Lists of varying length: a Python loop finds where each row starts.
        pos = _ply_ragged(path, data, pos, el, vertex, face, endian, out)
    out.setdefault("vertex", np.empty((0, 3)))
    with np.errstate(invalid="ignore"):  # a signalling NaN: reported as not finite
        out["vertex"] = out["vertex"].astype(np.float64)
    return out


def _truncated(path: str, data: bytes, el: _Element, row: int) -> InvalidInputError:
    return error(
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
            raise error(path, f"element {el.name!r} row 0", f"negative list length {n}")
        if pos + int(count_type[1]) + n * int(value_type[1]) > len(data):
            raise _truncated(path, data, el, 0)
        fields += [(f"n{i}", endian + count_type), (f"p{i}", endian + value_type, (n,))]
        pos += int(count_type[1]) + n * int(value_type[1])
    return np.dtype(fields)


def _ply_ragged(
    path: str, data: bytes, pos: int, el: _Element, vertex: _Element | None,
    face: _Element | None, endian: str, out: dict[str, Any],
) -> int:
    size = [int(p[1][1]) for p in el.props]  # bytes of a scalar, or of one list value
    row_start: list[int] = []  # of every row (vertex element only)
    list_start: list[int] = []  # of the first value of the face list, row by row
    list_len: list[int] = []
    target = el.face_list() if el is face else -1
    if len(el.lists) == 1 and el is not vertex:  # the usual layout, unrolled
        i = el.lists[0]
        count_type = el.props[i][2]
        assert count_type is not None  # i is a list property
        pre, count_size, post = sum(size[:i]), int(count_type[1]), sum(size[i + 1 :])
        step, value_size, first = pre + count_size + post, size[i], pre + count_size
        unpack = struct.Struct(endian + _STRUCT[count_type]).unpack_from
        add_start, add_len = list_start.append, list_len.append
        try:
            for _ in range(el.count):
                n = unpack(data, pos + pre)[0]
                add_start(pos + first)
                add_len(n)
                if n < 0:  # reported below; stepping back by it could leave the buffer
                    break
                pos += step + n * value_size
        except (struct.error, OverflowError):  # a row past the end (beyond ssize_t: Overflow)
            pass
        _clamp_last(list_len, len(data))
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
        except (struct.error, OverflowError):  # a row past the end (beyond ssize_t: Overflow)
            pass
        _clamp_last(list_len, len(data))
        _clamp_last(row_start, len(data))
        ends = np.asarray(row_start[1:], dtype=np.int64)
    # the first row with a negative length, that does not fit, or whose length is cut off
    negative = np.flatnonzero(np.asarray(list_len, dtype=np.int64) < 0)
    short = np.flatnonzero(ends > len(data))
    truncated = int(short[0]) if short.size else len(ends) if len(ends) < el.count else el.count
    if negative.size and negative[0] <= truncated:
        row = int(negative[0])
        raise error(path, f"element {el.name!r} row {row}", "negative list length")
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
        offsets = csr(sizes)
        value_type = endian + el.props[target][1]
        within = np.arange(offsets[-1]) - np.repeat(offsets[:-1], sizes)
        starts = np.repeat(np.asarray(list_start, dtype=np.int64), sizes)
        starts += within * np.dtype(value_type).itemsize
        out["face"] = (offsets, _indices(path, _gather(data, starts, value_type), offsets))
    return pos


def _indices(path: str, values: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    """The face list's values (any shape) as flat int64; an error for a value that is no
    such integer (a float 0.9 must not become 0, a uint64 above 2**63 - 1 must not wrap)."""
    if values.dtype.kind == "f" or values.dtype == np.uint64:  # other integers all fit
        bad = np.flatnonzero(not_int64(values))
        if bad.size:
            j = int(bad[0])
            raise error(path, f"element 'face' row {face_of(offsets, j)}",
                        f"a vertex index must be an integer that int64 holds, got "
                        f"{values.reshape(-1)[j].item()!r}")
    return values.astype(np.int64).reshape(-1)


def _clamp_last(values: list[int], size: int) -> None:
    """A list length or position beyond the file (up to 2**64) stops the row loops at once,
    so only the last one read can be; clamp it to just past the file so that int64 arrays
    hold it and arithmetic on it cannot overflow (its row stays truncated)."""
    if values and values[-1] > size:
        values[-1] = size + 1


def _gather(data: bytes, starts: np.ndarray, dtype: str) -> np.ndarray:
    """The values of ``dtype`` whose bytes start at the offsets ``starts`` of ``data``."""
    dt = np.dtype(dtype)
    # element j of this unaligned, read-only view is the value starting at byte j
    every_byte = np.ndarray((max(len(data) - dt.itemsize + 1, 0),), dt, data, strides=(1,))
    values: np.ndarray = every_byte[starts]
    return values


_NUMPY_TO_PLY = {
    "i1": "char", "u1": "uchar", "i2": "short", "u2": "ushort", "i4": "int", "u4": "uint",
    "f4": "float", "f8": "double",
}  # fmt: skip


def ply_column(array: np.ndarray, name: str) -> np.ndarray:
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


def check_int32(n_vertices: int) -> None:
    if n_vertices > np.iinfo(np.int32).max:
        raise InvalidInputError(
            f"PLY indices are 32-bit: cannot write {n_vertices} vertices")


def write_ply(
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
        check_int32(n_vertices)
        count_type = "uchar" if not len(sizes) or sizes.max() <= 255 else "uint"
        header.append(f"element {name} {len(sizes)}")
        header.append(f"property list {count_type} int {prop}")
    with open(path, "wb") as f:
        f.write(("\n".join(header) + "\nend_header\n").encode())
        for columns in elements.values():
            if encoding == "ascii":
                f.write(format_rows(list(columns.values())))
            else:
                cols = list(columns.items())
                n = len(cols[0][1]) if cols else 0
                table = np.empty(n, dtype=[(p, v.dtype.newbyteorder("<")) for p, v in cols])
                for p, v in cols:
                    table[p] = v
                f.write(table.tobytes())
        if faces is not None:
            if encoding == "ascii":
                f.write(face_lines(offsets, indices))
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
