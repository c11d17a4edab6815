"""OFF: read (polygons, extra fields per line skipped, free layout) and write (ASCII)."""

from __future__ import annotations

import re

import numpy as np

from .._errors import InvalidInputError, NotSupportedError
from ._common import (
    Arrays,
    LayoutError,
    Lines,
    Rows,
    check_faces,
    check_text,
    content_lines,
    csr,
    error,
    face_lines,
    format_rows,
    normalize_text,
    parse_int,
    parse_text,
    shown,
)

__all__ = ["read_off", "write_off"]

_OFF_KEYWORD = re.compile(rb"^(ST)?(C)?(N)?(4)?(n)?OFF$")


def read_off(path: str, data: bytes) -> Arrays:
    check_text(path, data, "OFF")
    content = content_lines(normalize_text(data))
    if not content:
        raise error(path, "", "empty OFF file")
    lineno, head = content[0][0], content[0][1].split()
    keyword = _OFF_KEYWORD.match(head[0])
    if keyword:  # the keyword is optional
        if keyword.group(4) or keyword.group(5):
            name = head[0].decode()
            raise error(path, f"line {lineno}", f"{name} is not supported", NotSupportedError)
        if b"BINARY" in head[1:]:
            raise error(path, f"line {lineno}", "binary OFF is not supported", NotSupportedError)
        head, content = head[1:], content[1:]
        if not head and content:  # the counts on a line of their own
            lineno, head, content = content[0][0], content[0][1].split(), content[1:]
    else:
        content = content[1:]
    nv, nf = (parse_int(t) for t in (head + [b"", b""])[:2])
    if nv is None or nf is None or nv < 0 or nf < 0:
        raise error(
            path, f"line {lineno}", "expected the counts '<vertices> <faces> [<edges>]', "
            f"found {shown(b' '.join(head[:3]))}"
        )
    try:
        return _read_off_lines(path, content, nv, nf)
    except LayoutError as e:
        # The format is free: whitespace may separate elements instead of line breaks.
        try:
            vertices, offsets, indices = _read_off_tokens(path, content, nv, nf)
        except (ValueError, IndexError):  # neither layout: report the line-based problem
            raise InvalidInputError(str(e)) from None
    check_faces(path, offsets, indices, nv, lambda k: f"face {k}")
    return vertices, offsets, indices


def _read_off_lines(path: str, content: Lines, nv: int, nf: int) -> Arrays:
    """One vertex or face per line; fields after the coordinates or the list are skipped."""
    if len(content) < nv + nf:
        raise LayoutError(
            f"{path}: truncated: {nv} vertices and {nf} faces declared, "
            f"{len(content)} lines of data found"
        )
    vertices = Rows(path, content[:nv], floats=True).columns([0, 1, 2], "vertex")
    faces = Rows(path, content[nv : nv + nf], floats=False)
    offsets, indices = faces.lists(0, trailing=None)
    check_faces(path, offsets, indices, nv, faces.where)
    return vertices, offsets, indices


def _read_off_tokens(path: str, content: Lines, nv: int, nf: int) -> Arrays:
    """OFF as one token stream: 3 coordinates per vertex, then ``n i_1 .. i_n`` per face
    (indices not checked)."""
    tokens = [t for _, ln in content for t in ln.split()]
    if len(tokens) < 3 * nv + 4 * nf:  # before allocating for the counts the header claims
        raise ValueError("too few fields")
    vertices = _parse_tokens(tokens[: 3 * nv], np.float64).reshape(nv, 3)
    rest = _parse_tokens(tokens[3 * nv :], np.int64)
    sizes = np.empty(nf, dtype=np.int64)
    at = 0
    for k in range(nf):
        sizes[k] = rest[at]  # IndexError when truncated, as wanted
        at += 1 + max(int(rest[at]), 0)
    if at != len(rest):
        raise LayoutError(f"{path}: {len(rest) - at} fields left after the faces")
    offsets = csr(sizes)
    # face k's values follow its k + 1 length fields
    indices = rest[np.arange(offsets[-1]) + np.repeat(np.arange(1, nf + 1), sizes)]
    return vertices, offsets, indices


def _parse_tokens(tokens: list[bytes], dtype: type) -> np.ndarray:
    return parse_text(b" ".join(tokens), len(tokens), dtype)


def write_off(path: str, vertices: np.ndarray, offsets: np.ndarray, indices: np.ndarray) -> None:
    with open(path, "wb") as f:
        f.write(f"OFF\n{len(vertices)} {len(offsets) - 1} 0\n".encode())
        f.write(format_rows([vertices[:, 0], vertices[:, 1], vertices[:, 2]]))
        f.write(face_lines(offsets, indices))
