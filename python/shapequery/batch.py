"""Batch processing: one row of properties per mesh file, computed on Dask.

:func:`batch` (and the ``shapequery batch`` command) reads every file on a
``dask.distributed`` cluster: a ``LocalCluster`` of worker processes on this machine
unless a client is given. Dask schedules the files, replaces a worker that dies and
retries its file once; a file that fails becomes a row with its ``error``.

Needs the ``batch`` extra (``pip install shapequery[batch]``: dask[distributed],
pandas, pyarrow); they are imported when a batch runs, not with ``shapequery``.

Columns
-------
Every row has ``path`` (absolute), ``size`` (bytes), ``format``, ``n_vertices``,
``n_faces``, then the columns of the queries asked for, then ``seconds`` (load and
queries, on the worker), ``error`` (``"Type: message"`` when the file could not be
read or its worker died twice; the query columns are then empty) and
``query_errors`` (``"query: Type: message"`` for each query that raised on a file
that was read, e.g. ``mass_properties`` of an open mesh; its columns are empty).

========================  ==============================================================
query                     columns
========================  ==============================================================
topology                  euler_characteristic, components, boundary_loops, is_closed,
                          is_oriented, genus (empty where undefined)
face_areas                area (the sum)
mass_properties           volume, center_of_mass_{x,y,z}, principal_moments_{0,1,2}
convex_hull               convex_hull_volume, convex_hull_area
minimal_enclosing_ball    minimal_enclosing_ball_center_{x,y,z}, minimal_enclosing_ball_radius
oriented_bounding_box     oriented_bounding_box_extents_{0,1,2}, oriented_bounding_box_volume
aabb                      aabb_lower_{x,y,z}, aabb_upper_{x,y,z}
medial_axis (opt-in)      medial_axis_poles, medial_axis_inner_balls, medial_axis_crust_faces
========================  ==============================================================

The default queries cost O(n log n) at most; ``oriented_bounding_box`` is the box of
the convex hull's vertices (the same boxes enclose them as the mesh; the hull is
computed once for both queries) with ``method="fast"`` unless ``obb_method`` says
otherwise (``"exact"`` is opt-in: it is quadratic in the hull's edges).
``medial_axis`` runs :func:`shapequery.medial_axis` on
``MEDIAL_SAMPLES`` area-uniform surface samples (seed 0, noise of ``MEDIAL_NOISE`` of
the diagonal), as ``shapequery report`` does.
"""

from __future__ import annotations

import csv
import glob
import os
import re
import time
from collections.abc import Callable, Iterable, Iterator
from typing import Any, Literal, TextIO

import numpy as np

from ._errors import InvalidInputError
from ._report import MEDIAL_NOISE, MEDIAL_SAMPLES
from ._typing import BoxMethod
from ._validate import integer, progress_stream, real

__all__ = [
    "DEFAULT_QUERIES", "QUERIES", "Progress", "TableWriter", "batch", "batch_rows", "columns",
    "find_mesh_files", "local_cluster", "process_file", "process_files", "read_table",
    "to_dataframe",
]  # fmt: skip

Query = Literal[
    "topology", "face_areas", "mass_properties", "convex_hull", "minimal_enclosing_ball",
    "oriented_bounding_box", "aabb", "medial_axis",
]  # fmt: skip

_XYZ = ("x", "y", "z")

#: Columns of each query, with their Arrow types, in table order.
QUERIES: dict[str, tuple[tuple[str, str], ...]] = {
    "topology": (
        ("euler_characteristic", "int64"), ("components", "int64"), ("boundary_loops", "int64"),
        ("is_closed", "bool_"), ("is_oriented", "bool_"), ("genus", "int64"),
    ),
    "face_areas": (("area", "float64"),),
    "mass_properties": (
        ("volume", "float64"),
        *((f"center_of_mass_{c}", "float64") for c in _XYZ),
        *((f"principal_moments_{i}", "float64") for i in range(3)),
    ),
    "convex_hull": (("convex_hull_volume", "float64"), ("convex_hull_area", "float64")),
    "minimal_enclosing_ball": (
        *((f"minimal_enclosing_ball_center_{c}", "float64") for c in _XYZ),
        ("minimal_enclosing_ball_radius", "float64"),
    ),
    "oriented_bounding_box": (
        *((f"oriented_bounding_box_extents_{i}", "float64") for i in range(3)),
        ("oriented_bounding_box_volume", "float64"),
    ),
    "aabb": (
        *((f"aabb_lower_{c}", "float64") for c in _XYZ),
        *((f"aabb_upper_{c}", "float64") for c in _XYZ),
    ),
    "medial_axis": (
        ("medial_axis_poles", "int64"), ("medial_axis_inner_balls", "int64"),
        ("medial_axis_crust_faces", "int64"),
    ),
}  # fmt: skip

#: The queries run when none are named: each costs O(n log n) at most.
DEFAULT_QUERIES: tuple[str, ...] = (
    "topology", "face_areas", "mass_properties", "convex_hull", "minimal_enclosing_ball",
    "oriented_bounding_box", "aabb",
)  # fmt: skip

_FILE_COLUMNS = (
    ("path", "string"), ("size", "int64"), ("format", "string"),
    ("n_vertices", "int64"), ("n_faces", "int64"),
)  # fmt: skip
_TRAILING_COLUMNS = (("seconds", "float64"), ("error", "string"), ("query_errors", "string"))

#: The file extensions a folder is searched for (case-insensitive).
MESH_EXTENSIONS = (".ply", ".obj", ".off", ".stl")

#: Tasks handed to the scheduler at a time; more are submitted as these finish, so
#: a million files do not become a million tasks at once.
IN_FLIGHT = 1000


def _query_names(queries: Iterable[str] | None) -> tuple[str, ...]:
    if queries is None:
        return DEFAULT_QUERIES
    if isinstance(queries, str):
        queries = [q.strip() for q in queries.split(",") if q.strip()]
    if not isinstance(queries, Iterable):
        raise InvalidInputError(f"queries must be None, a string or query names, got {queries!r}")
    chosen = list(queries)
    for q in chosen:
        if not isinstance(q, str) or q not in QUERIES:
            raise InvalidInputError(
                f"queries: unknown query {q!r}; allowed: {', '.join(QUERIES)}"
            )
    return tuple(q for q in QUERIES if q in set(chosen))  # table order


def columns(queries: Iterable[str] | None = None) -> list[tuple[str, str]]:
    """``(name, Arrow type)`` of every column of the table for ``queries``."""
    names = _query_names(queries)
    query_columns = [c for q in names for c in QUERIES[q]]
    return [*_FILE_COLUMNS, *query_columns, *_TRAILING_COLUMNS]


# --------------------------------------------------------------------------- input


def find_mesh_files(inputs: str | os.PathLike[str] | Iterable[str | os.PathLike[str]], *,
                    name: str = "inputs") -> list[str]:
    """Absolute paths of the mesh files named by ``inputs``, in order, each once.

    Each input is a file (taken whatever its extension), a folder (searched
    recursively for PLY, OBJ, OFF and STL files, in sorted order) or a glob pattern.

    Raises
    ------
    InvalidInputError
        An input that is neither an existing file or folder nor a pattern matching one.
    """
    if isinstance(inputs, (str, os.PathLike)):
        inputs = [inputs]
    if not isinstance(inputs, Iterable):
        raise InvalidInputError(f"{name} must be a path or paths, got {type(inputs).__name__}")
    found: dict[str, None] = {}
    for item in inputs:
        if not isinstance(item, (str, bytes, os.PathLike)):
            raise InvalidInputError(f"{name} must be paths, got {item!r}")
        text = os.fsdecode(os.fspath(item))
        if os.path.isdir(text):
            matches = [os.path.join(root, name)
                       for root, _, names in os.walk(text)
                       for name in names if name.lower().endswith(MESH_EXTENSIONS)]
        elif os.path.exists(text):
            matches = [text]
        elif glob.has_magic(text):
            matches = [p for p in glob.glob(text, recursive=True) if os.path.isfile(p)]
            if not matches:
                raise InvalidInputError(f"{name}: the pattern {text!r} matches no file")
        else:
            raise InvalidInputError(f"{name}: {text!r} is not a file, a folder or a glob pattern")
        for path in sorted(matches):
            found[os.path.abspath(path)] = None
    return list(found)


# --------------------------------------------------------------------------- one file


#: The queries that compute the convex hull; the minimal ball then takes its vertices.
_HULL_QUERIES = frozenset({"convex_hull", "oriented_bounding_box"})


class _File:
    """One loaded mesh, the options of its queries, and its hull (computed once:
    ``convex_hull``, ``oriented_bounding_box`` and, with either, the minimal ball use it)."""

    def __init__(self, mesh: Any, obb_method: str, queries: Iterable[str] = ()) -> None:
        self.mesh, self.obb_method = mesh, obb_method
        self.hull_wanted = not _HULL_QUERIES.isdisjoint(queries)
        self._hull: Any = None
        self._hull_error: Exception | None = None

    @property
    def hull(self) -> Any:
        """The hull; its exception again for each query that asks (raised once)."""
        if self._hull_error is not None:
            raise self._hull_error
        if self._hull is None:
            from .hull import convex_hull

            try:
                self._hull = convex_hull(self.mesh)
            except Exception as exc:
                self._hull_error = exc
                raise
        return self._hull


def _topology(f: _File) -> list[Any]:
    from .topology import topology

    t = topology(f.mesh)
    return [t.euler_characteristic, t.components, t.boundary_loops, t.is_closed,
            t.is_oriented, t.genus]


def _face_areas(f: _File) -> list[Any]:
    from .normals import face_areas

    return [float(face_areas(f.mesh).sum())]


def _mass_properties(f: _File) -> list[Any]:
    from .mass import mass_properties

    p = mass_properties(f.mesh)
    return [p.volume, *p.center_of_mass.tolist(), *p.principal_moments.tolist()]


def _convex_hull(f: _File) -> list[Any]:
    return [f.hull.volume, f.hull.area]


def _minimal_enclosing_ball(f: _File) -> list[Any]:
    from .bounds import minimal_enclosing_ball
    from ._errors import ShapeQueryError

    points = f.mesh
    if f.hull_wanted:
        # every point of the smallest ball's boundary is a hull vertex: the same
        # ball from a fraction of the points (a flat mesh has no hull: all of them)
        try:
            points = f.hull.mesh.vertices
        except ShapeQueryError:
            pass
    b = minimal_enclosing_ball(points)
    return [*b.center.tolist(), b.radius]


def _oriented_bounding_box(f: _File) -> list[Any]:
    from .bounds import oriented_bounding_box

    # a box holds the mesh iff it holds the hull's vertices: the box of those (about
    # 8x faster for "fast" on 10^5 faces, which else builds the hull again)
    box = oriented_bounding_box(f.hull.mesh.vertices, method=f.obb_method)  # type: ignore[arg-type]
    return [*box.extents.tolist(), box.volume]


def _aabb(f: _File) -> list[Any]:
    from .bounds import aabb

    box = aabb(f.mesh)
    return [*box.lower.tolist(), *box.upper.tolist()]


def _medial_axis(f: _File) -> list[Any]:
    from .medial_axis import medial_axis
    from .sampling import sample_surface

    points = sample_surface(f.mesh, MEDIAL_SAMPLES, seed=0).points
    diagonal = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0)))
    points = points + np.random.default_rng(0).normal(scale=MEDIAL_NOISE * diagonal,
                                                      size=points.shape)
    ma = medial_axis(points)
    return [len(ma.poles.radii), len(ma.inner_balls.radii), ma.crust.n_faces]


_COMPUTE: dict[str, Callable[[_File], list[Any]]] = {
    "topology": _topology,
    "face_areas": _face_areas,
    "mass_properties": _mass_properties,
    "convex_hull": _convex_hull,
    "minimal_enclosing_ball": _minimal_enclosing_ball,
    "oriented_bounding_box": _oriented_bounding_box,
    "aabb": _aabb,
    "medial_axis": _medial_axis,
}


def query_error_types(text: str | None) -> list[str]:
    """The exception type of each entry of a ``query_errors`` cell."""
    pattern = rf"(?:^|; )(?:{'|'.join(QUERIES)}): ([A-Za-z_][A-Za-z0-9_]*)"
    return re.findall(pattern, text or "")


def _describe(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {exc}" if str(exc) else type(exc).__name__


def _file_size(path: str) -> int | None:
    try:
        return os.path.getsize(path)
    except OSError:
        return None


def _empty_row(path: str, queries: tuple[str, ...], error: str | None) -> dict[str, Any]:
    row: dict[str, Any] = dict.fromkeys(name for name, _ in columns(queries))
    row.update(path=path, size=_file_size(path),
               format=os.path.splitext(path)[1].lower().lstrip(".") or None, error=error)
    return row


def process_file(path: str, queries: tuple[str, ...], obb_method: str = "fast") -> dict[str, Any]:
    """The table's row for one file (what each Dask task computes).

    A file that cannot be read gives a row with ``error``; a query that raises leaves
    its columns empty and is named in ``query_errors``. Nothing is raised for the file.
    """
    from .io import load

    start = time.perf_counter()
    row = _empty_row(path, queries, None)
    try:
        mesh = load(path)
    except Exception as exc:  # a bad file is a row, never the end of the run
        row.update(error=_describe(exc), seconds=time.perf_counter() - start)
        return row
    row.update(n_vertices=mesh.n_vertices, n_faces=mesh.n_faces)
    failures = []
    file = _File(mesh, obb_method, queries)
    for query in queries:
        try:
            values = _COMPUTE[query](file)
        except Exception as exc:
            failures.append(f"{query}: {_describe(exc)}")
            continue
        for (name, _), value in zip(QUERIES[query], values):
            row[name] = value
    row.update(seconds=time.perf_counter() - start,
               query_errors="; ".join(failures) if failures else None)
    return row


# --------------------------------------------------------------------------- on Dask


def missing_extra() -> str | None:
    """The install hint when a package of the ``batch`` extra is missing, else None."""
    import importlib.util

    missing = [name for module, name in (("distributed", "dask[distributed]"),
                                         ("pandas", "pandas"), ("pyarrow", "pyarrow"))
               if importlib.util.find_spec(module) is None]
    if not missing:
        return None
    return (f"batch processing needs {', '.join(missing)}: "
            "pip install 'shapequery[batch]'")


def _require_extra() -> None:
    hint = missing_extra()
    if hint:
        raise ImportError(hint)


def local_cluster(workers: int | None = None, memory_limit: str | float | None = "auto") -> Any:
    """A ``LocalCluster`` of single-threaded worker processes whose scheduler gives a
    file one retry after its worker dies (``allowed-failures`` 1), then fails it.

    The core runs each call on one thread in these workers (``SHAPEQUERY_NUM_THREADS``
    1 unless set): the processes are the parallelism, one per core by default."""
    import dask
    from distributed import LocalCluster

    env = {"SHAPEQUERY_NUM_THREADS": os.environ.get("SHAPEQUERY_NUM_THREADS", "1")}
    with dask.config.set({"distributed.scheduler.allowed-failures": 1}):
        # the HTTP server on a free local port: 8787 may be taken by another cluster
        return LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                            memory_limit=memory_limit, dashboard_address="127.0.0.1:0",
                            env=env)


def _check_cluster(workers: object, memory_limit: object) -> None:
    if workers is not None:
        integer(workers, "workers", minimum=1, below=2**31)
    if isinstance(memory_limit, str) and memory_limit != "auto":
        from dask.utils import parse_bytes

        try:
            parse_bytes(memory_limit)
        except (ValueError, TypeError):
            raise InvalidInputError(
                f"memory_limit must be None, 'auto', a size such as '4GB' or a number of "
                f"bytes, got {memory_limit!r}") from None
    elif memory_limit is not None and not isinstance(memory_limit, str):
        real(memory_limit, "memory_limit", minimum=0, open_minimum=True)


def _check_obb_method(obb_method: str) -> None:
    from ._validate import choice
    from .bounds import _BOX

    choice(obb_method, "obb_method", _BOX)


def process_files(paths: list[str], queries: tuple[str, ...],
                  obb_method: str = "fast") -> list[dict[str, Any]]:
    """The rows of several files, one task's work (see :func:`process_file`)."""
    return [process_file(path, queries, obb_method) for path in paths]


#: A task holds consecutive files up to this many bytes in all (a file larger holds a
#: task alone): each task costs the worker, the scheduler and the client about 8 ms of
#: CPU (measured on 500 empty tasks), a tenth of a small file's work.
TASK_BYTES = 4_000_000
#: ... and up to this many files, and at most 1/TASKS_PER_WORKER of the files per
#: worker, so that every worker gets tasks to the end of a small collection.
TASK_FILES = 64
TASKS_PER_WORKER = 16


def _groups(paths: list[str], workers: int) -> Iterator[list[str]]:
    """Consecutive runs of ``paths``, each one task: see TASK_BYTES."""
    most = max(1, min(TASK_FILES, len(paths) // (TASKS_PER_WORKER * max(workers, 1))))
    group: list[str] = []
    size = 0
    for path in paths:
        bytes_ = _file_size(path) or 0
        if group and (len(group) >= most or size + bytes_ > TASK_BYTES):
            yield group
            group, size = [], 0
        group.append(path)
        size += bytes_
    if group:
        yield group


def batch_rows(
    paths: Iterable[str],
    client: Any,
    *,
    queries: Iterable[str] | None = None,
    obb_method: BoxMethod = "fast",
) -> Iterator[dict[str, Any]]:
    """The rows of ``paths`` (absolute file paths) as their tasks finish on ``client``.

    Every path gives exactly one row. Files go to the workers in tasks of several
    consecutive small files (see TASK_BYTES). A task of one file has ``retries=1``;
    one that still fails (its worker died again: ``KilledWorker``) gives a row with
    the exception as ``error``. A task of several files that fails (its worker died)
    is not retried as a whole: each of its files becomes a task of its own, so that
    a file that kills its worker fails alone. A finished task's result is released
    once yielded, so a worker dying later does not compute it again; one lost
    before it was yielded is.
    """
    from distributed import as_completed

    names = _query_names(queries)
    _check_obb_method(obb_method)
    unique = list(dict.fromkeys(os.fspath(p) for p in paths))
    workers = sum(client.nthreads().values()) if unique else 0
    pending = _groups(unique, workers)
    singles: list[list[str]] = []  # the files of failed groups, one task each
    group_of: dict[str, list[str]] = {}

    def submit() -> Any | None:
        group = singles.pop() if singles else next(pending, None)
        if group is None:
            return None
        future = client.submit(process_files, group, names, obb_method,
                               retries=1 if len(group) == 1 else 0, pure=False)
        group_of[future.key] = group
        return future

    first = [f for f in (submit() for _ in range(IN_FLIGHT)) if f is not None]
    done = as_completed(first, loop=client.loop)
    del first
    for future in done:
        group = group_of.pop(future.key)
        try:
            # a result lost with its worker after the task finished is computed again
            # (result() waits for it); a task that failed twice raises KilledWorker
            rows = future.result()
        except Exception as exc:
            if len(group) > 1:
                singles.extend([path] for path in reversed(group))
                rows = []
            else:
                rows = [_empty_row(group[0], names, _describe(exc))]
        future.release()
        del future
        for _ in range(len(group) if not rows else 1):  # keep IN_FLIGHT tasks in flight
            following = submit()
            if following is not None:
                done.add(following)
        yield from rows


def batch(
    paths: Any,
    *,
    queries: Iterable[str] | None = None,
    obb_method: BoxMethod = "fast",
    client: Any = None,
    workers: int | None = None,
    memory_limit: str | float | None = "auto",
    progress: bool | TextIO = False,
) -> Any:
    """A table of properties of a collection of mesh files, computed on Dask.

    Parameters
    ----------
    paths : str, os.PathLike or an iterable of them
        Files, folders (searched recursively for PLY, OBJ, OFF, STL) or glob patterns.
    queries : iterable of str, or a comma-separated str, optional
        The queries whose columns the table gets (see the module's table); default
        ``DEFAULT_QUERIES``, each O(n log n) at most. ``"medial_axis"`` is opt-in.
    obb_method : {"fast", "pca", "search", "exact"}
        The method of ``oriented_bounding_box``; ``"exact"`` is opt-in (quadratic).
    client : distributed.Client, optional
        Runs on this client's cluster. Default: a ``LocalCluster`` of ``workers``
        single-threaded processes with ``memory_limit`` each, closed at the end.
    workers : int, optional
        Worker processes of the local cluster (default: Dask's choice for this machine).
    memory_limit : str or float, optional
        Per worker process (``"2GB"``, ``"auto"``, None for none); a worker over it is
        restarted and its file retried once.
    progress : bool or text stream
        Show files done, failed and files/s (on stderr, or the stream).

    Returns
    -------
    pandas.DataFrame
        One row per file, in the order of ``paths``; nullable integer and boolean
        columns (``genus`` is empty where it is undefined).

    Raises
    ------
    ImportError
        dask[distributed], pandas or pyarrow is missing (the ``batch`` extra).
    InvalidInputError
        An unknown query or obb_method, or an input that names no file.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import shapequery as sq
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> sq.save(folder / "torus.ply", sq.primitives.torus())
    >>> table = sq.batch(folder, queries=["topology"], workers=1)  # doctest: +SKIP
    >>> table[["genus", "euler_characteristic"]].values.tolist()  # doctest: +SKIP
    [[1, 0]]
    """
    _require_extra()
    names = _query_names(queries)
    _check_obb_method(obb_method)  # before a cluster is started
    stream = progress_stream(progress)
    if client is None:
        _check_cluster(workers, memory_limit)
    elif not callable(getattr(client, "submit", None)):
        raise InvalidInputError(f"client must be a distributed.Client, got {client!r}")
    files = find_mesh_files(paths, name="paths")
    rows: list[dict[str, Any]] = []
    if not files:
        return to_dataframe(rows, names)
    meter = Progress(len(files), stream) if stream else None
    own_cluster = local_cluster(workers, memory_limit) if client is None else None
    own_client = None
    try:
        if own_cluster is not None:
            from distributed import Client

            client = own_client = Client(own_cluster, set_as_default=False)
        for row in batch_rows(files, client, queries=names, obb_method=obb_method):
            rows.append(row)
            if meter:
                meter.update(row)
    finally:
        if own_client is not None:
            own_client.close()
        if own_cluster is not None:
            own_cluster.close()
        if meter:
            meter.close()
    order = {path: i for i, path in enumerate(files)}
    rows.sort(key=lambda r: order[r["path"]])
    return to_dataframe(rows, names)


# --------------------------------------------------------------------------- output


def arrow_schema(queries: Iterable[str] | None = None) -> Any:
    import pyarrow as pa

    return pa.schema([(name, getattr(pa, kind)()) for name, kind in columns(queries)])


def to_dataframe(rows: list[dict[str, Any]], queries: Iterable[str] | None = None) -> Any:
    """Rows as a pandas DataFrame with the table's columns and nullable dtypes."""
    import pyarrow as pa

    return _to_pandas(pa.Table.from_pylist(rows, schema=arrow_schema(queries)))


def _to_pandas(table: Any) -> Any:
    import pandas as pd
    import pyarrow as pa

    nullable = {pa.int64(): pd.Int64Dtype(), pa.bool_(): pd.BooleanDtype(),
                pa.string(): pd.StringDtype()}
    return table.to_pandas(types_mapper=nullable.get)


class Progress:
    """One status line: files done of the total, failed, files per second."""

    def __init__(self, total: int, stream: TextIO, interval: float = 0.5) -> None:
        self.total, self.stream, self.interval = total, stream, interval
        self.done = self.failed = 0
        self.start = self.shown = time.perf_counter()
        self.tty = bool(getattr(stream, "isatty", lambda: False)())

    def update(self, row: dict[str, Any]) -> None:
        self.done += 1
        self.failed += row.get("error") is not None
        now = time.perf_counter()
        # a terminal gets a redrawn line; a log a line every 10 s
        if now - self.shown >= (self.interval if self.tty else 10.0):
            self.shown = now
            self._write()

    def line(self) -> str:
        elapsed = max(time.perf_counter() - self.start, 1e-9)
        width = len(str(self.total))
        share = self.done / self.total if self.total else 1.0
        bar = "#" * int(20 * share)
        return (f"[{bar:<20}] {self.done:>{width}}/{self.total} files, {self.failed} failed, "
                f"{self.done / elapsed:.1f} files/s")

    def _write(self) -> None:
        self.stream.write(("\r" if self.tty else "") + self.line() + ("" if self.tty else "\n"))
        self.stream.flush()

    def close(self) -> None:
        self._write()
        if self.tty:
            self.stream.write("\n")
        self.stream.flush()


class TableWriter:
    """Appends rows to a Parquet dataset (a folder of part files) or a CSV file.

    Rows are buffered and written ``rows_per_part`` at a time, so memory stays flat
    however many files there are. A Parquet part is written under a hidden name and
    renamed when complete, so an interrupted run leaves only whole parts (readers skip
    names starting with ``.``); :meth:`close` writes what is buffered.

    Parameters
    ----------
    path : str
        ``*.csv`` for CSV; anything else is a Parquet folder (``props.parquet``).
    queries : the table's queries (its columns)
    resume : bool
        Append to an existing table (its columns must be the same); without it an
        existing ``path`` is refused.
    """

    def __init__(self, path: str, queries: Iterable[str] | None, *, resume: bool = False,
                 rows_per_part: int = 1000) -> None:
        self.path = os.fspath(path)
        self.queries = _query_names(queries)
        self.csv = self.path.lower().endswith(".csv")
        self.rows_per_part = max(int(rows_per_part), 1)
        self.buffer: list[dict[str, Any]] = []
        self.written: set[str] = set()
        self.parts = 0
        if os.path.exists(self.path):
            if not resume:
                raise InvalidInputError(
                    f"output {self.path} exists: pass --resume (resume=True) to skip the "
                    "files it holds, or remove it")
            self._read_existing()

    def _read_existing(self) -> None:
        import pyarrow.parquet as pq

        expected = [name for name, _ in columns(self.queries)]
        if self.csv:
            table = _read_csv(self.path, self.queries) if os.path.getsize(self.path) else None
        else:
            table = pq.read_table(self.path) if self._part_files() else None
        if table is not None and table.num_rows:
            if table.column_names != expected:
                raise InvalidInputError(
                    f"output {self.path} has other columns than these queries: "
                    f"{table.column_names} instead of {expected}")
            self.written = set(table.column("path").to_pylist())
        self.parts = len(self._part_files()) if not self.csv else 0

    def _part_files(self) -> list[str]:
        return sorted(n for n in os.listdir(self.path)
                      if n.endswith(".parquet") and not n.startswith((".", "_")))

    def add(self, row: dict[str, Any]) -> None:
        self.buffer.append(row)
        self.written.add(row["path"])
        if len(self.buffer) >= self.rows_per_part:
            self.flush()

    def flush(self) -> None:
        if not self.buffer:
            return
        import pyarrow as pa

        table = pa.Table.from_pylist(self.buffer, schema=arrow_schema(self.queries))
        if self.csv:
            import pyarrow.csv as pacsv

            header = not os.path.exists(self.path) or os.path.getsize(self.path) == 0
            with open(self.path, "ab") as f:
                pacsv.write_csv(table, f, pacsv.WriteOptions(include_header=header))
        else:
            import pyarrow.parquet as pq

            os.makedirs(self.path, exist_ok=True)  # at the first part: a failed start leaves none
            while True:  # a name no earlier run used
                name = f"part-{self.parts:06d}.parquet"
                self.parts += 1
                if not os.path.exists(os.path.join(self.path, name)):
                    break
            hidden = os.path.join(self.path, "." + name)
            pq.write_table(table, hidden)
            os.replace(hidden, os.path.join(self.path, name))
        self.buffer.clear()

    def close(self) -> None:
        self.flush()


def _read_csv(path: str, queries: Iterable[str] | None = None) -> Any:
    """A CSV table with the column types of ``queries`` (default: the queries whose
    columns the header holds)."""
    import pyarrow.csv as pacsv

    if queries is None:
        with open(path, newline="") as f:
            header = set(next(csv.reader(f), []))
        queries = [q for q in QUERIES if {c for c, _ in QUERIES[q]} <= header]
    schema = arrow_schema(queries)
    options = pacsv.ConvertOptions(column_types=schema, strings_can_be_null=True)
    return pacsv.read_csv(path, convert_options=options)


def read_table(path: str | os.PathLike[str]) -> Any:
    """A table written by ``shapequery batch`` (Parquet folder or CSV) as a DataFrame."""
    import pyarrow.parquet as pq

    path = os.fspath(path)
    if path.lower().endswith(".csv"):
        return _to_pandas(_read_csv(path))
    return _to_pandas(pq.read_table(path))
