"""OBJ: the ``v`` and ``f`` lines, polygons as they are.

A face entry ``v/vt/vn`` contributes its position index; a negative index counts back
from the last vertex defined before the face; a backslash at the end of a line
continues it; ``#`` starts a comment. Lines of other keywords are skipped; a line that
starts with no keyword (or a control character anywhere: a binary file) is an error.
"""

from __future__ import annotations

import re
from collections.abc import Callable

import numpy as np

from ._common import (
    Arrays,
    NumberError,
    bad_number,
    check_faces,
    check_text,
    csr,
    error,
    face_of,
    line_of,
    normalize_text,
    parse_text,
    shown,
    token_counts,
)

__all__ = ["read_obj"]

# A `v` line: its first three fields (empty for a `v` line with fewer).
_OBJ_V = re.compile(rb"^[ \t]*v(?:[ \t]+(\S+[ \t]+\S+[ \t]+\S+))?(?=[ \t]|$)", re.M)
# An `f` line: everything after the keyword.
_OBJ_F = re.compile(rb"^[ \t]*f(?=[ \t]|$)([^\n]*)", re.M)
# A logical line continued by trailing backslashes over several physical lines.
_OBJ_CONTINUED = re.compile(rb"^[^\n]*\\[ \t]*\n(?:[^\n]*\\[ \t]*\n)*[^\n]*", re.M)
_OBJ_BACKSLASH_NEWLINE = re.compile(rb"\\[ \t]*\n")
# The first field of a line that does not start with a keyword (every OBJ statement does),
# searched in the text after a newline (a literal first: twice as fast as ^ with re.M).
_OBJ_NOT_STATEMENT = re.compile(
    rb"\n[ \t\x0b\x0c]*(?![A-Za-z_][A-Za-z0-9_]*(?:[ \t\x0b\x0c]|$))(\S+)", re.M
)


def _join_continued(m: re.Match[bytes]) -> bytes:
    # One line, followed by the newlines it lost, so later lines keep their numbers.
    text: bytes = m.group(0)
    return _OBJ_BACKSLASH_NEWLINE.sub(b" ", text) + b"\n" * text.count(b"\n")


def read_obj(path: str, data: bytes) -> Arrays:
    check_text(path, data, "OBJ")
    data = normalize_text(data)  # a comment's trailing backslash goes with the comment
    if b"\\" in data:
        data = _OBJ_CONTINUED.sub(_join_continued, data)
    stray = _OBJ_NOT_STATEMENT.search(b"\n" + data)
    if stray:
        raise error(path, f"line {line_of(data, stray.start())}",
                    f"expected a statement (a keyword such as 'v' or 'f'), found "
                    f"{shown(stray.group(1)[:40])}")

    def line_finder(pattern: re.Pattern[bytes]) -> Callable[[int], str]:
        def where(k: int) -> str:
            for i, m in enumerate(pattern.finditer(data)):
                if i == k:
                    return f"line {line_of(data, m.start())}"
            raise AssertionError(k)  # pragma: no cover

        return where

    v_line, f_line = line_finder(_OBJ_V), line_finder(_OBJ_F)

    rows = _OBJ_V.findall(data)
    n = len(rows)
    if b"" in rows:
        raise error(path, v_line(rows.index(b"")), "a vertex needs 3 coordinates")
    try:
        vertices = parse_text(b"\n".join(rows), 3 * n, np.float64).reshape(n, 3)
    except NumberError as e:  # every row has 3 fields
        k = e.index // 3
        raise error(path, v_line(k), f"cannot parse vertex {k}: {shown(rows[k])}") from None

    lines = _OBJ_F.findall(data)
    text = b"\n".join(lines)
    sizes = token_counts(text, len(lines))
    offsets = csr(sizes)
    if b"/" in text:  # the position of v/vt/vn, v//vn, v/vt
        text = re.sub(rb"/\S*", b"", text)
    try:  # an entry without a position, such as "/2", leaves fewer numbers than entries
        indices = parse_text(text, int(offsets[-1]), np.int64)
    except ValueError:
        for k, line in enumerate(lines):
            for entry in line.split():
                bad = bad_number([entry.split(b"/")[0]], np.int64)
                if bad is not None:
                    why = ": it does not fit a 64-bit integer" if bad.too_large else ""
                    raise error(path, f_line(k),
                                f"face {k}: bad vertex entry {shown(entry)}{why}") from None
        raise  # pragma: no cover

    zero = np.flatnonzero(indices == 0)
    if zero.size:
        k = face_of(offsets, int(zero[0]))
        raise error(path, f_line(k), f"face {k}: vertex index 0 (OBJ indices start at 1)")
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
    check_faces(path, offsets, indices, n, f_line, written)
    return vertices, offsets, indices
