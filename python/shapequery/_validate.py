"""Argument checks and conversion to the canonical arrays the C++ core accepts.

Shapes and dtypes are checked here; contents (finiteness, index range, face
sizes) are checked by the core, which names the first offending element.
Arrays a record keeps (a Mesh's) are frozen: read-only, over memory no one else
can write, so that the core reads them without a copy (see ``_core.freeze``).
"""

from __future__ import annotations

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


def points_array(value: Any, name: str, *, dims: tuple[int, ...] = (3,)) -> np.ndarray:
    """(n, d) C-contiguous float64 with d in `dims`; finiteness is checked by the core."""
    array = float_array(value, name, columns=None)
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
        raise InvalidInputError(f"{name} must be an integer >= {minimum}, got {value!r}")
    number = int(value)
    if number < minimum:
        raise InvalidInputError(f"{name} must be an integer >= {minimum}, got {number}")
    if number >= below:
        raise InvalidInputError(f"{name} must be an integer < {_bound(below)}, got {number}")
    return number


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


def points_of(value: Any, name: str) -> np.ndarray:
    """(n, 3) float64 points from an array-like or anything with ``.vertices`` and
    ``.faces`` (a Mesh, a trimesh.Trimesh: its vertices)."""
    if hasattr(value, "vertices") and hasattr(value, "faces"):
        return points_array(np.asarray(value.vertices), name)
    return points_array(value, name)
