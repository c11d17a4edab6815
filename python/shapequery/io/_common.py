"""What the readers and writers share: error messages, text tokenising, face checks."""

from __future__ import annotations

import os
import re
import warnings
from collections.abc import Callable
from typing import Union

import numpy as np

from .._errors import InvalidInputError

PathLike = Union[str, "os.PathLike[str]"]
#: What every reader returns: vertices (n, 3) float64, offsets (m + 1,), indices (k,) int64.
Arrays = tuple[np.ndarray, np.ndarray, np.ndarray]
#: Text lines: (1-based line number, content).
Lines = list[tuple[int, bytes]]


def file_path(path: PathLike) -> str:
    """``path`` as a str; TypeError for anything but a str or os.PathLike."""
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path must be a str or os.PathLike, got {type(path).__name__}")
    return os.fsdecode(os.fspath(path))


def resolve_format(path: str, file_format: str | None, formats: tuple[str, ...],
                   verb: str) -> str:
    """The format to ``verb`` ("read" or "write"): ``file_format`` if given, else the
    extension; InvalidInputError naming ``formats`` when it is not one of them."""
    supported = ", ".join(formats)
    if file_format is not None:
        fmt = file_format.lower().lstrip(".") if isinstance(file_format, str) else None
        if fmt not in formats:
            raise InvalidInputError(
                f"file_format must be one of {supported} or None, got {file_format!r}"
            )
        return fmt
    ext = os.path.splitext(path)[1].lower().lstrip(".")
    if ext not in formats:
        shown = f"extension '.{ext}'" if ext else "no extension"
        raise InvalidInputError(
            f"{path}: cannot {verb} a file with {shown}; supported formats: {supported} "
            "(file_format= overrides the extension)"
        )
    return ext


def error(
    path: str, where: str, message: str, kind: type = InvalidInputError
) -> InvalidInputError:
    made: InvalidInputError = kind(f"{path}: {where}: {message}" if where else f"{path}: {message}")
    return made


def line_of(data: bytes, pos: int) -> int:
    """1-based number of the line holding byte ``pos``."""
    return data.count(b"\n", 0, pos) + 1


# The bytes a text file holds: all but the C0 controls that are not whitespace, and DEL.
_TEXT_BYTES = bytes(range(0x20, 0x7F)) + b"\t\n\r\x0b\x0c" + bytes(range(0x80, 0x100))


def is_text(data: bytes) -> bool:
    """Whether ``data`` holds only bytes a text file holds."""
    return not data.translate(None, _TEXT_BYTES)


def check_text(path: str, data: bytes, what: str) -> None:
    """Raise at the first byte that no text file holds (``what``: "OBJ", say)."""
    data = data.rstrip(b"\x1a")  # a DOS end-of-file mark may end it
    others = data.translate(None, _TEXT_BYTES)
    if others:
        at = min(data.find(bytes([c])) for c in set(others))
        raise error(path, f"line {line_of(data, at)} (byte {at})",
                    f"byte 0x{data[at]:02x} is a control character: not a text {what} file")


def normalize_text(data: bytes) -> bytes:
    """LF line ends, no ``#`` comments (each runs to the end of its line), no UTF-8 byte
    order mark, no DOS end-of-file mark (Ctrl-Z)."""
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    data = data.rstrip(b"\x1a")
    if b"\r" in data:
        data = data.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
    if b"#" in data:
        data = re.sub(rb"#[^\n]*", b"", data)
    return data


def content_lines(data: bytes, first_line: int = 1) -> Lines:
    """(line number, text) of every line that is not blank."""
    return [
        (i, ln) for i, ln in enumerate(data.split(b"\n"), first_line) if ln and not ln.isspace()
    ]


def token_counts(text: bytes, n_lines: int) -> np.ndarray:
    """The number of whitespace-separated tokens on each of the lines of ``text``."""
    a = np.frombuffer(text, dtype=np.uint8)
    space = (a == 32) | ((a >= 9) & (a <= 13))
    starts = ~space
    starts[1:] &= space[:-1]
    line = np.searchsorted(np.flatnonzero(a == 10), np.flatnonzero(starts))
    return np.bincount(line, minlength=n_lines).astype(np.int64)


# The numbers of the text formats (OBJ, OFF, ASCII PLY, ASCII STL): C's decimal syntax, what
# strtod reads less its hex and nan(...) forms. Not Python's float() and int(), which also
# take "1_0", non-ASCII digits and surrounding whitespace.
_NUMBER: dict[type, re.Pattern[bytes]] = {
    np.float64: re.compile(
        rb"[+-]?(?:(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?|inf(?:inity)?|nan)", re.I
    ),
    np.int64: re.compile(rb"[+-]?[0-9]+"),
}
_INT64 = np.iinfo(np.int64)


# The bytes a text of such numbers holds: only such a text goes to numpy's C parser, whose
# result then matches the syntax above exactly (a token it splits or stops in fails the count).
_WHITESPACE = b" \t\n\r\x0b\x0c"
_NUMBER_BYTES: dict[type, bytes] = {np.float64: b"0123456789+-.eEnaiftyNAIFTY" + _WHITESPACE,
                 np.int64: b"0123456789+-" + _WHITESPACE}  # fmt: skip


def shown(token: bytes) -> str:
    """A token quoted for a message, any byte that is not printable ASCII escaped."""
    return repr(token)[1:]


class NumberError(ValueError):
    """Token ``index`` of a text is not a number of the kind wanted (``too_large``: an
    integer outside int64's range); the message says which."""

    def __init__(self, index: int, message: str, too_large: bool = False) -> None:
        super().__init__(message)
        self.index, self.too_large = index, too_large


def bad_number(tokens: list[bytes], dtype: type) -> NumberError | None:
    """The error for the first token that is not a number of ``dtype``, or None."""
    pattern = _NUMBER[dtype]
    for i, token in enumerate(tokens):
        if not pattern.fullmatch(token):
            return NumberError(i, f"cannot parse {shown(token)}")
        if dtype is np.int64 and not _INT64.min <= int(token) <= _INT64.max:
            return NumberError(i, f"{shown(token)} does not fit a 64-bit integer", True)
    return None


def parse_int(token: bytes) -> int | None:
    """A decimal integer that int64 holds, or None."""
    return None if bad_number([token], np.int64) else int(token)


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


def parse_text(text: bytes, count: int, dtype: type) -> np.ndarray:
    """The ``count`` whitespace-separated numbers of ``text`` (int64 or float64).

    NumberError at the first token that is not a number of that kind (or an integer out of
    int64's range); ValueError if there are not ``count`` tokens.
    """
    if not count and not text.strip():
        return np.empty(0, dtype=dtype)
    if not text.translate(None, _NUMBER_BYTES[dtype]):
        values = _fromstring(text, dtype)
        # strtoll saturates: an extreme integer is checked token by token below
        if values is not None and values.size == count and (
            dtype is np.float64 or not np.isin(values, (_INT64.min, _INT64.max)).any()
        ):
            return values
    tokens = text.split()
    error = bad_number(tokens, dtype)
    if error is not None:
        raise error
    if len(tokens) != count:
        raise ValueError(f"expected {count} numbers, found {len(tokens)} fields")
    return np.array([int(t) if dtype is np.int64 else float(t) for t in tokens], dtype=dtype)


def not_int64(values: np.ndarray) -> np.ndarray:
    """Where ``values`` (any numeric dtype) are not integers that int64 holds (a float
    index such as 0.9 or 1e300, a uint64 above 2**63 - 1)."""
    bad: np.ndarray
    if values.dtype.kind == "f":
        with np.errstate(invalid="ignore"):  # NaN compares unequal: bad, as wanted
            bad = ~((values == np.floor(values)) & (np.abs(values) < 2.0**63))
    elif values.dtype == np.uint64:
        bad = values > np.uint64(_INT64.max)
    else:
        bad = np.zeros(values.shape, dtype=bool)
    return bad


def csr(sizes: np.ndarray) -> np.ndarray:
    offsets = np.zeros(len(sizes) + 1, dtype=np.int64)
    np.cumsum(sizes, out=offsets[1:])
    return offsets


def face_of(offsets: np.ndarray, position: int) -> int:
    """The face holding ``indices[position]``."""
    return int(np.searchsorted(offsets, position, side="right")) - 1


def check_faces(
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
    check_sizes(path, np.diff(offsets), where)
    bad = np.flatnonzero((indices < 0) | (indices >= n_vertices))
    if bad.size:
        j = int(bad[0])
        k = face_of(offsets, j)
        if as_written is None:
            index, valid = int(indices[j]), f"0..{n_vertices - 1}"
        else:
            index, valid = int(as_written[j]), f"1..{n_vertices} or -1..-{n_vertices} (relative)"
        raise error(
            path,
            where(k),
            f"face {k} refers to vertex {index}, but the file has {n_vertices} vertices "
            f"(valid: {valid})",
        )


def check_sizes(path: str, sizes: np.ndarray, where: Callable[[int], str]) -> None:
    small = np.flatnonzero(sizes < 3)
    if small.size:
        k = int(small[0])
        raise error(path, where(k), f"face {k} has {int(sizes[k])} vertices (at least 3 needed)")


class LayoutError(InvalidInputError):
    """The data does not have the one-element-per-line layout (OFF may use another)."""


class Rows:
    """Text rows, one element per line; the tokens of all rows parsed at once."""

    def __init__(self, path: str, rows: Lines, floats: bool) -> None:
        self.path, self.rows = path, rows
        text = b"\n".join(ln for _, ln in rows)
        self.counts = token_counts(text, len(rows))
        self.first = csr(self.counts)[:-1]  # index of each row's first token
        self.values = self._parse(text, (np.float64,) if floats else (np.int64, np.float64))

    def _parse(self, text: bytes, dtypes: tuple[type, ...]) -> np.ndarray:
        """The tokens as the first of ``dtypes`` that reads them all."""
        for dtype in dtypes:
            try:
                return parse_text(text, int(self.counts.sum()), dtype)
            except NumberError as e:
                error = e
                if e.too_large:  # an integer that int64 cannot hold is no float either
                    break
        row = int(np.searchsorted(np.cumsum(self.counts), error.index, side="right"))
        raise InvalidInputError(f"{self.path}: {self.where(row)}: {error}")

    def where(self, k: int) -> str:
        return f"line {self.rows[k][0]}"

    def columns(self, columns: list[int], what: str) -> np.ndarray:
        """Columns of a table whose rows have at least ``max(columns) + 1`` fields."""
        short = np.flatnonzero(self.counts <= max(columns))
        if short.size:
            k = int(short[0])
            raise LayoutError(
                f"{self.path}: {self.where(k)}: {what} {k} has {int(self.counts[k])} fields, "
                f"expected at least {max(columns) + 1}"
            )
        table: np.ndarray = self.values[self.first[:, None] + np.asarray(columns)]
        return table.astype(np.float64)

    def lists(self, column: int, trailing: int | None) -> tuple[np.ndarray, np.ndarray]:
        """The list ``n v_1 .. v_n`` at ``column`` of every row, as CSR (offsets, values).

        ``trailing``: the exact number of fields after the list, or None for any.
        """
        short = np.flatnonzero(self.counts <= column)
        if short.size:
            k = int(short[0])
            raise LayoutError(
                f"{self.path}: {self.where(k)}: face {k} has {int(self.counts[k])} fields, "
                f"expected the list at field {column + 1}"
            )
        sizes = self.values[self.first + column]
        self._integers(sizes, lambda k: k, "a list length")
        sizes = sizes.astype(np.int64)
        check_sizes(self.path, sizes, self.where)
        needed = column + 1 + sizes + (trailing or 0)
        bad = np.flatnonzero(
            self.counts != needed if trailing is not None else self.counts < needed
        )
        if bad.size:
            k = int(bad[0])
            raise LayoutError(
                f"{self.path}: {self.where(k)}: face {k} lists {int(sizes[k])} vertices, so "
                f"{'' if trailing is None else 'exactly '}{int(needed[k])} fields are "
                f"expected, found {int(self.counts[k])}"
            )
        offsets = csr(sizes)
        values = self.values[np.repeat(self.first + column + 1 - offsets[:-1], sizes)
                             + np.arange(offsets[-1])]  # fmt: skip
        self._integers(values, lambda j: face_of(offsets, j), "a vertex index")
        return offsets, values.astype(np.int64)

    def _integers(self, values: np.ndarray, row: Callable[[int], int], what: str) -> None:
        bad = np.flatnonzero(not_int64(values))
        if bad.size:
            j = int(bad[0])
            raise error(self.path, self.where(row(j)),
                        f"{what} must be an integer that int64 holds, got {values[j].item()!r}")


def format_rows(columns: list[np.ndarray]) -> bytes:
    """ASCII rows, one per element, floats with 17 significant digits (exact round trip).

    One ``%`` over a template of the whole table: linear in its size for any number of
    columns (joining column by column was quadratic in the row length).
    """
    if not columns or not len(columns[0]):
        return b""
    row = " ".join("%.17g" if c.dtype.kind == "f" else "%d" for c in columns) + "\n"
    table = np.empty((len(columns[0]), len(columns)), dtype=object)
    for j, c in enumerate(columns):
        table[:, j] = c.tolist()
    return ((row * len(table)) % tuple(table.ravel().tolist())).encode()


def face_lines(offsets: np.ndarray, indices: np.ndarray) -> bytes:
    """``n i_1 .. i_n``, a line per face; linear in the number of indices for any face size."""
    sizes = np.diff(offsets)
    m = len(sizes)
    if not m:
        return b""
    at = offsets[:-1] + np.arange(m)  # where each face's size goes in the token stream
    tokens = np.empty(m + len(indices), dtype=np.int64)
    is_size = np.zeros(len(tokens), dtype=bool)
    is_size[at] = True
    tokens[at], tokens[~is_size] = sizes, indices
    template = np.tile(np.frombuffer(b"%d ", dtype=np.uint8), (len(tokens), 1))
    template[np.append(at[1:], len(tokens)) - 1, 2] = ord("\n")  # after each face's last
    return (template.tobytes().decode() % tuple(tokens.tolist())).encode()
