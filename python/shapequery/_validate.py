"""Argument checks and conversion to the canonical arrays the C++ core accepts.

Shapes and dtypes are checked here; contents (finiteness, index range, face
sizes) are checked by the core, which names the first offending element.
Arrays a record keeps (a Mesh's) are frozen: read-only, over memory no one else
can write, so that the core reads them without a copy (see ``_core.freeze``).
"""

from __future__ import annotations

import math
import numbers
import os
import sys
from collections.abc import Iterable
from typing import Any

import numpy as np

from . import _core
from ._errors import InvalidInputError

#: Number of arrays copied during conversion; tests read it to prove that
#: canonical input (C-contiguous float64 / int64) is converted without a copy.
copies = 0
#: Number of canonical arrays copied only to be frozen (a Mesh over the caller's
#: writeable memory owns a copy of it).
frozen_copies = 0


def _count_copy(original: Any, converted: np.ndarray) -> np.ndarray:
    global copies
    if not isinstance(original, np.ndarray) or not np.shares_memory(original, converted):
        copies += 1
    return converted


def _convert(original: Any, array: np.ndarray, dtype: type, frozen: bool) -> np.ndarray:
    # one pass: a conversion to a frozen array copies once, not twice
    if not frozen:
        return _count_copy(original, np.ascontiguousarray(array, dtype=dtype))
    global frozen_copies
    canonical = array.dtype == dtype and array.flags.c_contiguous
    result: np.ndarray = _core.freeze(array, np.dtype(dtype))
    if not canonical or not isinstance(original, np.ndarray):
        _count_copy(original, result)
    elif result is not array:
        frozen_copies += 1
    return result


def frozen(array: np.ndarray) -> np.ndarray:
    """``array`` itself when no one can write it, else a frozen copy of it."""
    return _convert(array, array, array.dtype.type, True)


def float_array(
    value: Any, name: str, *, columns: int | None = 3, frozen: bool = False
) -> np.ndarray:
    """(n, columns) C-contiguous float64, copied only when needed (with ``frozen``,
    also when someone else could write it)."""
    try:
        array = np.asarray(value)
    except Exception as exc:  # ragged nested sequences and the like
        raise InvalidInputError(f"{name} must be a real array, got {type(value).__name__}") from exc
    if array.dtype == object or not (
        np.issubdtype(array.dtype, np.floating) or np.issubdtype(array.dtype, np.integer)
    ):
        raise InvalidInputError(f"{name} must be a real array, got dtype {array.dtype}")
    if columns is not None and (array.ndim != 2 or array.shape[1] != columns):
        raise InvalidInputError(
            f"{name} must have shape (n, {columns}), got {tuple(array.shape)}"
        )
    return _convert(value, array, np.float64, frozen)


def points_array(
    value: Any, name: str, *, dims: tuple[int, ...] = (3,), frozen: bool = False
) -> np.ndarray:
    """(n, d) C-contiguous float64 with d in `dims`; finiteness is checked by the core.
    ``frozen`` as in :func:`float_array` (for arrays a record keeps)."""
    array = float_array(value, name, columns=None, frozen=frozen)
    if array.ndim != 2 or array.shape[1] not in dims:
        wanted = " or ".join(f"(n, {d})" for d in dims)
        raise InvalidInputError(f"{name} must have shape {wanted}, got {tuple(array.shape)}")
    return array


def index_array(
    value: Any, name: str, *, ndim: int | None = None, frozen: bool = False
) -> np.ndarray:
    """C-contiguous int64 from any integer dtype; bool, float and object are refused.
    With ``frozen``, the result is frozen (a copy unless no one else can write it)."""
    try:
        array = np.asarray(value)
    except Exception as exc:
        raise InvalidInputError(f"{name} must be an integer array, got ragged input") from exc
    if array.size == 0 and array.dtype == np.float64 and not isinstance(value, np.ndarray):
        array = array.astype(np.int64)  # [] has no dtype of its own
    if array.dtype == np.bool_ or not np.issubdtype(array.dtype, np.integer):
        raise InvalidInputError(f"{name} must have an integer dtype, got {array.dtype}")
    if ndim is not None and array.ndim != ndim:
        raise InvalidInputError(f"{name} must be {ndim}-dimensional, got shape {array.shape}")
    if array.dtype == np.uint64 and array.size and array.max() > np.iinfo(np.int64).max:
        bad = int(np.argmax(array.reshape(-1) > np.iinfo(np.int64).max))
        raise InvalidInputError(f"{name} has an index too large for int64 at flat position {bad}")
    return _convert(value, array, np.int64, frozen)


def finite_rows(array: np.ndarray, name: str) -> None:
    """InvalidInputError naming the first row of ``array`` with a NaN or an infinity."""
    bad = np.flatnonzero(~np.isfinite(array).all(axis=tuple(range(1, array.ndim))))
    if bad.size:
        i = int(bad[0])
        raise InvalidInputError(f"{name}[{i}] is not finite: {tuple(array[i].tolist())}")


#: The largest radius accepted: its square, the power-diagram weight every ball query
#: uses, is the largest finite float64 (the core's max_radius(), ~1.34e154).
MAX_RADIUS = math.sqrt(np.finfo(np.float64).max)


def radii_array(value: Any, name: str, *, count: int, per: str = "center") -> np.ndarray:
    """(count,) float64 radii under the core's one rule (check_radii): finite, >= 0, and
    with a finite square; in the core's words (check_length, check_radii)."""
    array = float_array(value, name, columns=None)
    if array.shape != (count,):
        got = f"{array.ndim} dimensions" if array.ndim != 1 else str(len(array))
        raise InvalidInputError(f"{name} must have shape ({count},): one entry per {per}, "
                                f"got {got}")
    with np.errstate(over="ignore", invalid="ignore"):
        bad = np.flatnonzero(~(np.isfinite(array * array) & (array >= 0)))
    if bad.size:
        i = int(bad[0])
        raise InvalidInputError(
            f"{name}[{i}] must be finite and >= 0, got {float(array[i])!r}; its square is a "
            f"power weight, so a radius is at most {MAX_RADIUS!r}")
    return array


def faces_to_arrays(
    faces: Any, name: str = "faces", *, frozen: bool = False
) -> tuple[np.ndarray | None, np.ndarray]:
    """Faces as (offsets, indices): offsets is None and indices (m, 3) for triangles.

    Accepts an (m, k) integer array (k >= 3) or a sequence of index sequences;
    ``frozen`` as in :func:`index_array`.
    """
    if isinstance(faces, np.ndarray) and faces.dtype != object:
        array = faces
    else:
        if not isinstance(faces, Iterable) or isinstance(faces, (str, bytes)):
            raise InvalidInputError(
                f"{name} must be an (m, 3) integer array or a sequence of index sequences, "
                f"got {type(faces).__name__}"
            )
        faces = list(faces)
        if not faces:
            return None, np.zeros((0, 3), dtype=np.int64)
        sizes = [_face_size(face, name, i) for i, face in enumerate(faces)]
        for i, size in enumerate(sizes):
            if size < 3:
                raise InvalidInputError(
                    f"{name}[{i}] has {size} vertices; a face needs at least 3"
                )
        if all(s == sizes[0] for s in sizes):
            try:
                array = np.asarray(faces)
            except (ValueError, TypeError) as exc:
                raise InvalidInputError(f"{name} must hold integer vertex indices: {exc}") from None
        else:
            return _ragged_to_csr(faces, sizes, name)
    if array.ndim == 1 and array.size == 0:
        array = array.reshape(0, 3)
    if array.ndim != 2:
        raise InvalidInputError(f"{name} must have shape (m, k) with k >= 3, got {array.shape}")
    if array.shape[1] < 3 and array.shape[0] > 0:
        raise InvalidInputError(
            f"{name}[0] has {array.shape[1]} vertices; a face needs at least 3"
        )
    indices = index_array(array, name, frozen=frozen)
    if indices.shape[1] == 3 or indices.shape[0] == 0:
        return None, indices.reshape(-1, 3) if indices.size == 0 else indices
    m, k = indices.shape
    return np.arange(0, m * k + 1, k, dtype=np.int64), indices.reshape(-1)


def _face_size(face: Any, name: str, i: int) -> int:
    try:
        return len(face)
    except TypeError:
        raise InvalidInputError(
            f"{name}[{i}] must be a sequence of vertex indices, got {type(face).__name__}"
        ) from None


def _ragged_to_csr(
    faces: list[Any], sizes: list[int], name: str
) -> tuple[np.ndarray, np.ndarray]:
    offsets = np.zeros(len(sizes) + 1, dtype=np.int64)
    np.cumsum(sizes, out=offsets[1:])
    arrays = []
    for i, face in enumerate(faces):
        try:
            array = np.asarray(face)
        except (ValueError, TypeError) as exc:
            raise InvalidInputError(f"{name}[{i}] must be a sequence of vertex indices: {exc}") from None
        if array.ndim != 1:
            raise InvalidInputError(
                f"{name}[{i}] must be a flat sequence of vertex indices, got shape {array.shape}"
            )
        arrays.append(array)
    flat = np.concatenate(arrays)
    indices = index_array(flat, name)
    return offsets, indices


def choice(value: Any, name: str, allowed: dict[str, Any]) -> Any:
    """The core's enum for a Literal option, or an error listing the allowed values."""
    try:
        return allowed[value]
    except (KeyError, TypeError):
        options = ", ".join(repr(k) for k in allowed)
        raise InvalidInputError(f"{name} must be one of {options}; got {value!r}") from None


def _bound(limit: int) -> str:
    return f"2**{limit.bit_length() - 1}" if limit & (limit - 1) == 0 else str(limit)


def integer(value: object, name: str, *, minimum: int = 0, below: int = 2**63) -> int:
    """An integer in ``[minimum, below)``; counts go to the core as int64, hence 2**63."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise InvalidInputError(f"{name} must be an integer >= {minimum}, got {_shown(value)}")
    number = int(value)
    if number < minimum:
        raise InvalidInputError(f"{name} must be an integer >= {minimum}, got {_shown(number)}")
    if number >= below:
        raise InvalidInputError(
            f"{name} must be an integer < {_bound(below)}, got {_shown(number)}")
    return number


def real(value: object, name: str, *, minimum: float = -math.inf, maximum: float = math.inf,
         open_minimum: bool = False, open_maximum: bool = False) -> float:
    """A finite real number in the given interval (ends closed unless ``open_*``).

    Strings, None, bools, complex numbers and arrays are refused, as are NaN,
    infinities and integers too large for a float64.
    """
    number: float | None = None
    if isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_)):
        try:
            number = float(value)
        except OverflowError:  # an int beyond the float64 range
            number = None
    if number is not None and math.isfinite(number) and (
            (number > minimum if open_minimum else number >= minimum)
            and (number < maximum if open_maximum else number <= maximum)):
        return number
    raise InvalidInputError(f"{name} must be finite and "
                            f"{_interval(minimum, maximum, open_minimum, open_maximum)}, "
                            f"got {_shown(value)}")


def _shown(value: object) -> str:
    """repr, shortened: 10**400 is not worth 401 digits in a message."""
    text = repr(value)
    return text if len(text) <= 60 else f"{text[:28]}...{text[-28:]} ({len(text)} characters)"


def _interval(minimum: float, maximum: float, open_minimum: bool, open_maximum: bool) -> str:
    if maximum == math.inf:
        return "real" if minimum == -math.inf else f"{'>' if open_minimum else '>='} {minimum:g}"
    if minimum == -math.inf:
        return f"{'<' if open_maximum else '<='} {maximum:g}"
    return (f"in {'(' if open_minimum else '['}{minimum:g}, "
            f"{maximum:g}{')' if open_maximum else ']'}")


def flag(value: object, name: str) -> bool:
    """A bool (or numpy bool); anything else, even 0 or "no", is refused."""
    if not isinstance(value, (bool, np.bool_)):
        raise InvalidInputError(f"{name} must be a bool, got {value!r}")
    return bool(value)


def _memory_bytes() -> int:
    """This machine's physical memory (2**48, the x86-64 address space, where unknown)."""
    try:
        return int(os.sysconf("SC_PAGE_SIZE")) * int(os.sysconf("SC_PHYS_PAGES"))
    except (AttributeError, OSError, ValueError):
        return 2**48


def _size(n: float) -> str:
    units = ["bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB", "ZiB", "YiB"]
    k = 0
    while n >= 1024 and k < len(units) - 1:
        n, k = n / 1024, k + 1
    return f"{n:.4g} {units[k]}"


def allocation(value: int, name: str, *, bytes_each: int, what: str,
               items: int | None = None) -> int:
    """``value`` if its ``items`` (default ``value``) of ``bytes_each`` bytes fit in this
    machine's memory, else an InvalidInputError giving the size the request would need,
    raised before anything is allocated."""
    n = value if items is None else items
    need = n * bytes_each
    have = _memory_bytes()
    if need > have:
        count = "" if items is None else f"{n} "
        raise InvalidInputError(
            f"{name} = {value} would need {_size(need)} for {count}{what} ({bytes_each} bytes "
            f"each), more than this machine's {_size(have)} of memory")
    return value


#: Seeds go to the core as uint64 (mt19937_64), numpy's own range for SeedSequence entropy.
SEED_LIMIT = 2**64


def rng_seed(value: object) -> int:
    """A generator seed: an integer in ``[0, 2**64)``."""
    return integer(value, "seed", below=SEED_LIMIT)


def thread_count(threads: object) -> int:
    """The core's thread count: 0 (one per core) for None, else an integer >= 1 (a C int)."""
    if threads is None:
        return 0
    if isinstance(threads, (bool, np.bool_)) or not isinstance(threads, (int, np.integer)) or not (
        1 <= threads < 2**31
    ):
        raise InvalidInputError(f"threads must be None or an integer >= 1, got {threads!r}")
    return int(threads)


def progress_stream(value: object) -> Any:
    """The stream a ``progress`` argument names: sys.stderr for True, None for False,
    else the object itself if it has a ``write`` method."""
    if isinstance(value, (bool, np.bool_)):
        return sys.stderr if value else None
    if callable(getattr(value, "write", None)):
        return value
    raise InvalidInputError(f"progress must be a bool or a text stream, got {value!r}")


def points_of(value: Any, name: str) -> np.ndarray:
    """(n, 3) float64 points from an array-like or anything with ``.vertices`` and
    ``.faces`` (a Mesh, a trimesh.Trimesh: its vertices)."""
    if hasattr(value, "vertices") and hasattr(value, "faces"):
        return points_array(np.asarray(value.vertices), name)
    return points_array(value, name)
