"""STL: binary and ASCII, corners merged by exactly equal position.

Binary STL is an 80-byte header, a uint32 triangle count and 50 bytes per triangle
(normal, three corners as float32, a uint16 attribute). ASCII STL is ``solid``,
then ``facet normal`` / ``outer loop`` / three ``vertex x y z`` / ``endloop`` /
``endfacet`` per triangle, then ``endsolid``; a file may hold several solids. A binary
header may itself start with ``solid``, so the file size decides: a file of exactly
``84 + 50 * count`` bytes is binary.

STL stores no indices: the vertices are the distinct corner positions in order of
first occurrence (the rows ``np.unique(axis=0)`` merges, as meshio did); the facet
normals and attributes are not read.
"""

from __future__ import annotations

import re
from collections.abc import Callable

import numpy as np

from ._common import Arrays, NumberError, error, is_text, parse_text, shown, token_counts

__all__ = ["read_stl"]

_HEADER = 84  # 80 bytes of header, then the uint32 triangle count
_RECORD = np.dtype([("normal", "<f4", (3,)), ("corners", "<f4", (3, 3)), ("attribute", "<u2")])
# One facet's keywords in order: facet, outer (loop), vertex x3, endloop, endfacet.
_FACET = (b"facet", b"outer", b"vertex", b"vertex", b"vertex", b"endloop", b"endfacet")
_KEYWORD = re.compile(rb"^[ \t]*(\S*)", re.M)
_VERTEX = re.compile(rb"^[ \t]*vertex(?:[ \t]+([^\n]*)|[ \t]*$)", re.M)


def read_stl(path: str, data: bytes) -> Arrays:
    """Vertices, offsets and indices of an STL file (binary or ASCII)."""
    declared = _declared_triangles(data)
    if declared is not None and _HEADER + _RECORD.itemsize * declared == len(data):
        return _merge(path, _binary_corners(data, declared), None)
    if data.lstrip()[:5].lower() == b"solid" and not _binary_bytes(data):
        return _read_ascii(path, data)
    if declared is None:
        raise error(
            path, "", f"not an STL file: {len(data)} bytes, fewer than the {_HEADER} of a "
            "binary STL header, and no ASCII 'solid' line",
        )
    # not ASCII, so binary: with the wrong size for its triangle count
    raise _truncated_binary(path, data, declared, _HEADER + _RECORD.itemsize * declared)


def _declared_triangles(data: bytes) -> int | None:
    if len(data) < _HEADER:
        return None
    return int(np.frombuffer(data, "<u4", 1, 80)[0])


def _binary_bytes(data: bytes) -> bool:
    """Whether ``data`` holds bytes that ASCII STL cannot (a binary file's header that
    starts with 'solid'): anything but printable ASCII and whitespace."""
    return not (data.isascii() and is_text(data))


def _truncated_binary(path: str, data: bytes, declared: int, expected: int) -> Exception:
    whole = max(len(data) - _HEADER, 0) // _RECORD.itemsize
    kind = "truncated" if len(data) < expected else "longer than its triangles"
    return error(
        path, f"triangle {whole}" if len(data) < expected else "",
        f"the binary STL is {kind}: the header declares {declared} triangles "
        f"(84 + 50 * {declared} = {expected} bytes), the file has {len(data)} bytes",
    )


def _binary_corners(data: bytes, count: int) -> np.ndarray:
    records = np.frombuffer(data, _RECORD, count, _HEADER)
    with np.errstate(invalid="ignore"):  # a signalling NaN: reported by _merge, not warned
        return records["corners"].astype(np.float64).reshape(-1, 3)


def _read_ascii(path: str, data: bytes) -> Arrays:
    text = data.replace(b"\r\n", b"\n").replace(b"\r", b"\n").lower()
    keywords = _KEYWORD.findall(text)  # the first word of every line, b"" for a blank one
    lines = np.flatnonzero(np.array([bool(k) for k in keywords], dtype=bool)) + 1
    words = np.array([k for k in keywords if k], dtype=bytes)
    if not words.size:
        raise error(path, "", "empty ASCII STL file")
    inside = _check_solids(path, words, lines)
    facet_words, facet_lines = words[inside], lines[inside]
    # every facet is the same 7 keywords: compare them all with the pattern repeated
    pattern = np.resize(np.array(_FACET, dtype=bytes), facet_words.size)
    wrong = np.flatnonzero(facet_words != pattern)
    complete = facet_words.size - facet_words.size % len(_FACET)
    if wrong.size:
        i = int(wrong[0])
        found, wanted = facet_words[i].decode(errors="replace"), pattern[i].decode()
        hint = " (a facet has 3 vertices)" if "vertex" in (found, wanted) else ""
        raise error(path, f"line {int(facet_lines[i])}",
                    f"facet {i // len(_FACET)}: expected {wanted!r}, found {found!r}{hint}")
    if complete < facet_words.size:  # the last facet stops before its 'endfacet'
        missing = _FACET[facet_words.size - complete].decode()
        raise error(path, f"line {int(facet_lines[-1])}",
                    f"facet {complete // len(_FACET)} ends before its {missing!r}")
    rows = _VERTEX.findall(text)
    vertex_lines = facet_lines[facet_words == b"vertex"]
    joined = b"\n".join(rows)
    counts = token_counts(joined, len(rows))
    short = np.flatnonzero(counts != 3)
    if short.size:
        k = int(short[0])
        raise error(path, f"line {int(vertex_lines[k])}",
                    f"a vertex needs 3 coordinates, found {int(counts[k])}")
    try:
        corners = parse_text(joined, 3 * len(rows), np.float64).reshape(-1, 3)
    except NumberError as e:  # every row has 3 fields
        k = e.index // 3
        raise error(path, f"line {int(vertex_lines[k])}",
                    f"cannot parse vertex {shown(rows[k])}") from None
    return _merge(path, corners, lambda corner: f"line {int(vertex_lines[corner])}")


def _check_solids(path: str, words: np.ndarray, lines: np.ndarray) -> np.ndarray:
    """Raise unless 'solid' and 'endsolid' alternate, starting with 'solid', with every
    other line between them; the mask of those other lines."""
    opens, closes = words == b"solid", words == b"endsolid"
    depth = np.cumsum(opens.astype(np.int64) - closes)  # after each line
    before = depth - opens + closes
    inside = ~(opens | closes)
    bad = np.flatnonzero((opens & (before != 0)) | (closes & (before != 1))
                         | (inside & (before != 1)))
    if bad.size:
        i = int(bad[0])
        word = words[i].decode(errors="replace")
        problem = ("'solid' inside a solid (no 'endsolid' before it)" if opens[i]
                   else "'endsolid' without 'solid'" if closes[i]
                   else f"{word!r} outside a solid")
        raise error(path, f"line {int(lines[i])}", problem)
    if depth[-1]:
        raise error(path, f"line {int(lines[-1])}",
                    "the file ends early (truncated): no 'endsolid'")
    kept: np.ndarray = inside
    return kept


def _merge(path: str, corners: np.ndarray, line: Callable[[int], str] | None) -> Arrays:
    """The distinct corners and the triangles over them; ``line``: the line of a corner
    (ASCII) for the messages."""
    bad = np.flatnonzero(~np.isfinite(corners).all(axis=1))
    if bad.size:
        k = int(bad[0])
        raise error(path, line(k) if line else "", f"corner {k % 3} of triangle {k // 3} "
                    f"is not finite: {tuple(corners[k].tolist())}")
    if len(corners) == 0:
        return np.empty((0, 3)), np.zeros(1, np.int64), np.empty(0, np.int64)
    # Equal rows are adjacent after a stable sort by x, y, z (what np.unique(axis=0) finds,
    # 0.0 and -0.0 equal too, at a fifth of its cost), each run led by its first occurrence.
    order = np.lexsort((corners[:, 2], corners[:, 1], corners[:, 0]))
    rows = corners[order]
    starts = np.concatenate(([True], np.any(rows[1:] != rows[:-1], axis=1)))
    group = np.empty(len(corners), dtype=np.int64)
    group[order] = np.cumsum(starts) - 1
    first = order[starts]  # the first corner of every distinct position
    by_occurrence = np.argsort(first)
    rank = np.empty_like(by_occurrence)
    rank[by_occurrence] = np.arange(len(first))
    offsets = np.arange(0, len(corners) + 1, 3, dtype=np.int64)
    return np.ascontiguousarray(corners[first[by_occurrence]]), offsets, rank[group]
