"""Point queries on Dask arrays: one C++ call per chunk of query points.

``contains``, ``winding_number``, ``in_convex_hull`` and ``union_distance`` hand a
``dask.array.Array`` of points to :func:`map_point_chunks`, which returns a lazy
``(n,)`` array. The geometry (mesh, hull or balls) is validated here, once, and sent
to the workers once: scattered to every worker when a ``dask.distributed`` client is
running, else a single node of the graph (the threaded scheduler shares memory).
Dask is never imported by this module: a value can only be a Dask array if the
caller imported ``dask.array`` already.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from typing import Any

import numpy as np

from ._errors import InvalidInputError


def is_dask_array(value: Any) -> bool:
    """Whether ``value`` is a ``dask.array.Array`` (False when Dask was never imported)."""
    dask_array = sys.modules.get("dask.array")
    return dask_array is not None and isinstance(value, dask_array.Array)


def _share(geometry: Any) -> Any:
    """A reference to ``geometry`` that every chunk's task can use without a copy of it
    in the graph: a future of the data scattered to all workers, or a delayed node."""
    if "distributed" in sys.modules:
        from distributed import default_client

        try:
            client = default_client()
        except ValueError:  # no client: the local schedulers
            pass
        else:
            return client.scatter(geometry, broadcast=True, hash=False)
    from dask.delayed import delayed

    return delayed(geometry, pure=True, traverse=False)


def _chunk(
    points: np.ndarray,
    geometry: Any,
    query: Callable[..., np.ndarray],
    name: str,
    options: dict[str, Any],
    block_info: dict[Any, Any] | None = None,
) -> np.ndarray:
    try:
        return query(geometry, points, **options)
    except InvalidInputError as exc:
        start, stop = block_info[0]["array-location"][0] if block_info else (0, len(points))
        raise InvalidInputError(
            f"{name} rows {start} to {stop - 1} (one chunk; rows counted within it): {exc}"
        ) from exc


def map_point_chunks(
    query: Callable[..., np.ndarray],
    geometry: Any,
    points: Any,
    name: str,
    dtype: type,
    **options: Any,
) -> Any:
    """``query(geometry, chunk, **options)`` on every row chunk of the (n, 3) Dask array
    ``points``, as a lazy (n,) Dask array of ``dtype`` chunked like ``points``' rows."""
    if points.ndim != 2 or points.shape[1] != 3:
        raise InvalidInputError(f"{name} must have shape (n, 3), got {tuple(points.shape)}")
    if not (np.issubdtype(points.dtype, np.floating) or np.issubdtype(points.dtype, np.integer)):
        raise InvalidInputError(f"{name} must be a real array, got dtype {points.dtype}")
    if len(points.chunks[1]) != 1:  # a chunk must hold whole points
        points = points.rechunk({1: 3})
    return points.map_blocks(
        _chunk,
        _share(geometry),
        query,
        name,
        options,
        token=query.__name__.lstrip("_"),
        drop_axis=1,
        dtype=dtype,
        meta=np.empty((0,), dtype=dtype),
    )
