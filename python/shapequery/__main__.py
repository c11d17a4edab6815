"""Command line: ``shapequery report [MESH]``, ``shapequery medial-axis INPUT -o OUTDIR``,
``shapequery batch INPUT... -o props.parquet``, ``shapequery --cmake-dir``."""

from __future__ import annotations

import argparse
import contextlib
import sys
from pathlib import Path
from typing import Any

_PACKAGE = Path(__file__).resolve().parent


def cmake_dir() -> Path:
    """Folder of the installed ``shapequeryConfig.cmake`` (for ``-Dshapequery_DIR=``)."""
    return _PACKAGE / "lib" / "cmake" / "shapequery"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="shapequery", description=__doc__)
    parser.add_argument("--version", action="store_true", help="print the version and exit")
    parser.add_argument("--cmake-dir", action="store_true",
                        help="print the folder of shapequeryConfig.cmake and exit")
    parser.add_argument("--prefix", action="store_true",
                        help="print the C++ package's install prefix (for CMAKE_PREFIX_PATH)")
    parser.add_argument("--include-dir", action="store_true",
                        help="print the folder of the C++ headers and exit")
    commands = parser.add_subparsers(dest="command")
    report_parser = commands.add_parser("report", help="report on a mesh file (or the demo shape)")
    report_parser.add_argument("mesh", nargs="?", help="PLY, OBJ, OFF or STL file; "
                               "omitted: the bundled demo torus")
    _add_medial_axis_parser(commands)
    _add_batch_parser(commands)
    args = parser.parse_args(argv)

    if args.version or args.cmake_dir or args.prefix or args.include_dir:
        import shapequery

        for flag, value in (("version", shapequery.__version__), ("prefix", _PACKAGE),
                            ("cmake_dir", cmake_dir()), ("include_dir", _PACKAGE / "include")):
            if getattr(args, flag):
                print(value)
        return 0
    if args.command == "report":
        import shapequery
        from shapequery._report import report

        if args.mesh is None:
            mesh, name = shapequery.primitives.torus(), "demo torus (48 x 24 planar quads)"
        else:
            try:
                mesh, name = shapequery.load(args.mesh), args.mesh
            except (OSError, shapequery.InvalidInputError) as exc:
                print(f"shapequery report: {exc}", file=sys.stderr)
                return 2
        report(mesh, name, sys.stdout)
        return 0
    if args.command == "medial-axis":
        return _medial_axis(args)
    if args.command == "batch":
        return _batch(args)
    parser.print_help()
    return 1


#: Extensions read as point files (one point per line, or a numpy array).
POINT_FORMATS = (".xyz", ".pts", ".txt", ".npy")


def _add_medial_axis_parser(commands: Any) -> None:
    p = commands.add_parser(
        "medial-axis",
        help="poles, inner balls, power crust, power shape, dual shape and M_I of a sample",
        description="Computes the medial-axis approximations of a surface sample and writes "
        "inner_balls.ply, poles.ply, power_shape.ply, dual_shape.ply, crust.ply and, with "
        "--union-axis, union_medial_axis.ply to OUTDIR.")
    p.add_argument("input", help="a point file (.xyz, .pts, .txt: x y z per line; .npy: an "
                   "(n, 3) array) or a mesh (PLY, OBJ, OFF, STL) whose vertices are used")
    p.add_argument("-o", "--output", required=True, metavar="OUTDIR", help="output folder")
    p.add_argument("--samples", type=int, metavar="N",
                   help="use N area-uniform samples of the mesh's surface instead of its vertices")
    p.add_argument("--seed", type=int, default=0,
                   help="seed of the surface samples and the noise (default 0)")
    p.add_argument("--noise", type=float, default=0.0, metavar="SIGMA",
                   help="add Gaussian noise of SIGMA times the bounding-box diagonal to the "
                   "points (e.g. 1e-7: samples of planar faces are exactly coplanar, a "
                   "degenerate Delaunay input; default 0)")
    p.add_argument("--labels", choices=("power_crust", "mesh"), default="power_crust",
                   help="label the poles by the power crust's propagation (default) or by "
                   "the input mesh (closed meshes only)")
    p.add_argument("--sampling-ratio", type=float, default=None, metavar="R",
                   help="for noisy samples (powercrust's -R): defer the poles whose balls are "
                   "smaller than the nearest-sample distance / R or whose labels conflict "
                   "(0.4 suits noise up to a fifth of the sample spacing; default: off)")
    p.add_argument("--union-axis", action="store_true",
                   help="also compute M_I, the exact medial axis of the union of the inner "
                   "balls (union_medial_axis.ply; off by default, an open defect)")
    p.add_argument("--threads", type=int, default=None, help="worker threads (default: all)")
    p.add_argument("--quiet", action="store_true", help="no progress lines")


def _read_points(path: str) -> Any:
    """An (n, 3) array from a text point file (extra columns ignored) or a .npy file."""
    import numpy as np

    if path.lower().endswith(".npy"):
        return np.load(path, allow_pickle=False)
    with open(path, "rb") as f:
        lines = [ln.split(b"#", 1)[0] for ln in f.read().splitlines()]
    rows = [ln for ln in lines if ln.strip()]
    if not rows:
        raise ValueError(f"{path}: no points")
    columns = len(rows[0].split())
    if columns < 3:
        raise ValueError(f"{path}: expected at least 3 numbers per line, got {columns}")
    values = np.array(b" ".join(rows).split(), dtype=bytes).astype(np.float64)
    if values.size != columns * len(rows):
        raise ValueError(f"{path}: every line must have {columns} numbers")
    return values.reshape(-1, columns)[:, :3]


def _medial_axis(args: Any) -> int:
    import os

    import shapequery as sq

    name = "shapequery medial-axis"
    mesh = None
    try:
        if os.path.splitext(args.input)[1].lower() in POINT_FORMATS:
            if args.samples is not None or args.labels == "mesh":
                print(f"{name}: --samples and --labels mesh need a mesh input", file=sys.stderr)
                return 2
            points = _read_points(args.input)
            what = f"{len(points)} points from {args.input}"
        else:
            mesh = sq.load(args.input)
            if args.samples is not None:
                points = sq.sample_surface(mesh, args.samples, seed=args.seed).points
                what = f"{len(points)} surface samples (seed {args.seed}) of {args.input}"
            else:
                points = mesh.vertices
                what = f"the {len(points)} vertices of {args.input}"
        if args.noise:
            import numpy as np

            if not (args.noise > 0 and np.isfinite(args.noise)):
                print(f"{name}: --noise must be a positive number", file=sys.stderr)
                return 2
            points = np.asarray(points, dtype=np.float64)
            diagonal = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0)))
            rng = np.random.default_rng(args.seed)
            points = points + rng.normal(scale=args.noise * diagonal, size=points.shape)
            what += f", noise {args.noise:g} of the diagonal"
        print(f"{name}: {what}", file=sys.stderr)
        result = sq.medial_axis(points, mesh=mesh if args.labels == "mesh" else None,
                                threads=args.threads, progress=not args.quiet,
                                sampling_ratio=args.sampling_ratio,
                                union_axis=args.union_axis)
        paths = result.save(args.output)
    except (OSError, ValueError, sq.ShapeQueryError) as exc:
        print(f"{name}: {exc}", file=sys.stderr)
        return 2
    print(result.summary())
    for path in paths.values():
        print(f"wrote          {path}")
    return 0


def _add_batch_parser(commands: Any) -> None:
    from shapequery.batch import DEFAULT_QUERIES, QUERIES

    p = commands.add_parser(
        "batch", help="a table of properties (Parquet or CSV) of a collection of mesh files, "
        "computed on Dask",
        description="One row per mesh file: counts, topology, area, mass properties, hull, "
        "bounding volumes, the time taken, and the error where a file failed. Runs on a "
        "LocalCluster of worker processes, or on the Dask cluster at --scheduler. Needs the "
        "batch extra: pip install 'shapequery[batch]'.")
    p.add_argument("inputs", nargs="+", metavar="INPUT",
                   help="mesh files, folders (searched recursively for PLY, OBJ, OFF, STL) "
                   "or glob patterns")
    p.add_argument("-o", "--output", required=True, metavar="OUTPUT",
                   help="a Parquet dataset (a folder, e.g. props.parquet) or a .csv file")
    p.add_argument("--queries", default=",".join(DEFAULT_QUERIES), metavar="Q1,Q2,...",
                   help=f"the queries whose columns the table gets, from: {', '.join(QUERIES)} "
                   f"(default: {','.join(DEFAULT_QUERIES)}; medial_axis is opt-in)")
    p.add_argument("--obb-method", choices=("fast", "pca", "search", "exact"), default="fast",
                   help="method of oriented_bounding_box (default fast; exact is quadratic "
                   "in the hull's edges)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="a running Dask scheduler (tcp://host:8786); default: a LocalCluster")
    p.add_argument("--workers", type=int, metavar="N",
                   help="worker processes of the LocalCluster (default: Dask's choice)")
    p.add_argument("--memory-limit", default="auto", metavar="LIMIT",
                   help="per LocalCluster worker (e.g. 2GB; default auto); a worker over it "
                   "is restarted and its file retried once")
    p.add_argument("--resume", action="store_true",
                   help="append to an existing OUTPUT, skipping the files it holds")
    p.add_argument("--rows-per-part", type=int, default=1000, metavar="N",
                   help="rows buffered before they are written (one Parquet part; default 1000)")
    p.add_argument("--quiet", action="store_true", help="no progress line")


def _batch(args: Any) -> int:
    import time
    from collections import Counter

    from shapequery._errors import InvalidInputError
    from shapequery.batch import (
        Progress,
        TableWriter,
        batch_rows,
        find_mesh_files,
        missing_extra,
        query_error_types,
    )

    name = "shapequery batch"
    hint = missing_extra()
    if hint:
        print(f"{name}: {hint}", file=sys.stderr)
        return 2
    start = time.perf_counter()
    try:
        files = find_mesh_files(args.inputs)
        writer = TableWriter(args.output, args.queries, resume=args.resume,
                             rows_per_part=args.rows_per_part)
    except (OSError, InvalidInputError) as exc:
        print(f"{name}: {exc}", file=sys.stderr)
        return 2
    todo = [f for f in files if f not in writer.written]
    skipped = len(files) - len(todo)
    failures: Counter[str] = Counter()
    query_failures: Counter[str] = Counter()
    meter = None if args.quiet else Progress(len(todo), sys.stderr)
    interrupted = False
    done = 0
    try:
        with contextlib.ExitStack() as stack:  # closed in reverse: client, then cluster
            rows: Any = ()  # nothing left to do: no cluster is started
            if todo:
                rows = batch_rows(todo, _batch_client(args, stack), queries=writer.queries,
                                  obb_method=args.obb_method)
            for row in rows:
                writer.add(row)
                done += 1
                if row["error"] is not None:
                    failures[row["error"].split(":", 1)[0]] += 1
                query_failures.update(query_error_types(row["query_errors"]))
                if meter:
                    meter.update(row)
    except KeyboardInterrupt:
        interrupted = True
    except OSError as exc:  # no scheduler at --scheduler
        print(f"{name}: {exc}", file=sys.stderr)
        return 2
    finally:
        writer.close()
        if meter:
            meter.close()
    seconds = time.perf_counter() - start
    print(f"files      {len(files)} ({skipped} already in {args.output}, {done} processed)")
    print(f"failed     {sum(failures.values())}"
          + "".join(f", {k} {v}" for k, v in failures.most_common()))
    print(f"query errors {sum(query_failures.values())}"
          + "".join(f", {k} {v}" for k, v in query_failures.most_common()))
    print(f"wall time  {seconds:.1f} s ({done / seconds:.1f} files/s)")
    print(f"wrote      {args.output}")
    if interrupted:
        print(f"{name}: interrupted; run again with --resume to finish", file=sys.stderr)
        return 130
    return 0


def _batch_client(args: Any, stack: contextlib.ExitStack[Any]) -> Any:
    """A client of the cluster at --scheduler, or of a new LocalCluster."""
    from distributed import Client

    from shapequery.batch import local_cluster

    if args.scheduler:
        return stack.enter_context(Client(args.scheduler))
    limit = None if args.memory_limit.lower() in ("none", "0") else args.memory_limit
    cluster = stack.enter_context(local_cluster(args.workers, limit))
    return stack.enter_context(Client(cluster))


if __name__ == "__main__":
    sys.exit(main())
