#!/usr/bin/env python
"""Benchmark batch processing: files per second over a generated collection, and
``contains`` on a Dask array of 10^8 points.

    python benchmarks/bench_batch.py [--files 500] [--max-faces 100000]
        [--trimesh-files 100] [--points 1e8] [--chunk 1e6] [--dir DIR] [--json OUT]

The collection: ``--files`` binary PLY files made from the trimesh models of the test
data by a random rigid motion (seeded) and 0 or more rounds of 1-to-4 midpoint
subdivision (the same surface, 4x the faces a round), sizes mixed up to
``--max-faces``. Timed, on the same files:

* a plain Python loop over trimesh: ``trimesh.load`` and the same properties
  (euler_number, body_count, watertight and winding checks, area, volume, centre of
  mass, principal inertia, hull volume, minimum n-sphere, oriented and axis-aligned
  boxes), over every ``len / --trimesh-files``-th file (trimesh takes about a second a
  file at 10^5 faces); its files/s is that of the sample;
* a plain loop over shapequery: ``shapequery.batch.process_file`` (load + the default
  queries) in this process;
* ``sq.batch`` on a LocalCluster of 1 and of 2 worker processes (the cluster started
  before the clock, one warm-up file first);
* ``sq.contains`` on a Dask array of ``--points`` uniform points (``--chunk`` a chunk,
  drawn on the workers) with 2 workers: points/s and each worker's peak resident memory.

Targets (issue 12): sq.batch on 2 workers >= 10x the trimesh loop; 1 -> 2 workers within
15% of linear (>= 1.7x). Both need two free cores; the load average is printed.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import loadavg, machine_line  # noqa: E402
from bench_mesh_queries import git_info, machine_info  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
#: Triangle meshes the collection is made from (names relative to the mesh folder).
SOURCES = (
    "trimesh/torus.STL", "trimesh/fixed_top.ply", "trimesh/box.STL",
    "trimesh/1002_tray_bottom.STL", "trimesh/capsule.obj", "trimesh/cycloidal.ply",
    "trimesh/multibody.stl", "trimesh/shared.STL",
)  # fmt: skip


def mesh_folder() -> Path:
    for candidate in (REPO / "tests" / "data" / "meshes",
                      REPO.parent / "shared" / "data" / "meshes",
                      REPO.parents[1] / "shared" / "data" / "meshes"):
        if (candidate / "trimesh").is_dir():
            return candidate
    raise SystemExit("no mesh folder (tests/data/meshes or ../shared/data/meshes) found")


def subdivide(v: np.ndarray, f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One round of 1-to-4 midpoint subdivision (the same surface, 4x the faces)."""
    e = np.sort(f[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    n = len(v)
    unique, inverse = np.unique(e[:, 0] * n + e[:, 1], return_inverse=True)
    mid = (v[unique // n] + v[unique % n]) / 2
    m = n + inverse.reshape(-1, 3)
    a, b, c = f.T
    faces = np.concatenate([np.stack([a, m[:, 0], m[:, 2]], 1), np.stack([b, m[:, 1], m[:, 0]], 1),
                            np.stack([c, m[:, 2], m[:, 1]], 1), m])
    return np.concatenate([v, mid]), faces


def rotation(rng: np.random.Generator) -> np.ndarray:
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def generate(folder: Path, count: int, max_faces: int,
             seed: int = 0) -> tuple[list[str], list[int]]:
    """``count`` PLY files (paths, face counts): each source mesh moved rigidly and
    subdivided 0..k times; file i is level i mod the number of levels, so any first
    files have the collection's mix of sizes."""
    import shapequery as sq

    data = mesh_folder()
    rng = np.random.default_rng(seed)
    levels = []  # (vertices, faces) of every subdivision level within max_faces
    for name in SOURCES:
        m = sq.load(data / name)
        v, f = m.vertices.copy(), m.triangles.copy()
        while len(f) <= max_faces:
            levels.append((v, f))
            v, f = subdivide(v, f)
    paths, faces = [], []
    for i in range(count):
        v, f = levels[i % len(levels)]
        moved = v @ rotation(rng).T + rng.uniform(-10, 10, 3)
        path = folder / f"mesh_{i:05d}.ply"
        sq.save(path, (moved, f))
        paths.append(str(path))
        faces.append(len(f))
    return paths, faces


def trimesh_calls() -> tuple:
    """(label, call on a loaded Trimesh) for the properties the trimesh loop computes:
    the counterparts of the default queries."""
    import trimesh.nsphere

    return (
        ("euler_number", lambda tm: tm.euler_number), ("body_count", lambda tm: tm.body_count),
        ("is_watertight", lambda tm: tm.is_watertight),
        ("is_winding_consistent", lambda tm: tm.is_winding_consistent),
        ("area, volume, center_mass, inertia",
         lambda tm: (tm.area, tm.volume, tm.center_mass, tm.principal_inertia_components)),
        ("convex_hull.volume", lambda tm: tm.convex_hull.volume),
        ("minimum_nsphere", trimesh.nsphere.minimum_nsphere),
        ("bounding_box_oriented", lambda tm: tm.bounding_box_oriented.volume),
        ("bounds", lambda tm: tm.bounds),
    )  # fmt: skip


def trimesh_properties(path: str, calls: tuple) -> list:
    import trimesh

    tm = trimesh.load(path, force="mesh")
    return [call(tm) for _, call in calls]


def breakdown(paths: list[str]) -> dict:
    """Seconds per query (shapequery, in this process) and per property (trimesh)."""
    import shapequery as sq
    from shapequery.batch import _COMPUTE, DEFAULT_QUERIES, _File

    ours: dict[str, float] = dict.fromkeys(["load", *DEFAULT_QUERIES], 0.0)
    try:
        calls = trimesh_calls()
    except ImportError:
        calls = ()
    theirs: dict[str, float] = dict.fromkeys(["load", *(k for k, _ in calls)], 0.0)
    for path in paths:
        start = time.perf_counter()
        file = _File(sq.load(path), "fast")
        ours["load"] += time.perf_counter() - start
        for query in DEFAULT_QUERIES:
            start = time.perf_counter()
            try:
                _COMPUTE[query](file)
            except sq.ShapeQueryError:
                pass
            ours[query] += time.perf_counter() - start
        if not calls:
            continue
        import trimesh

        start = time.perf_counter()
        tm = trimesh.load(path, force="mesh")
        theirs["load"] += time.perf_counter() - start
        for label, call in calls:
            start = time.perf_counter()
            call(tm)
            theirs[label] += time.perf_counter() - start
    return {"shapequery": ours, "trimesh": theirs}


def loop(fn, paths: list[str]) -> tuple[float, float]:
    """(wall seconds, CPU seconds of this process) of ``fn`` on every path."""
    start, cpu = time.perf_counter(), time.process_time()
    for p in paths:
        fn(p)
    return time.perf_counter() - start, time.process_time() - cpu


def _cpu_seconds() -> float:
    import resource

    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def timed_batch(paths: list[str], workers: int) -> tuple[float, float, int, float]:
    """(seconds of sq.batch, seconds to start the cluster, failed rows, CPU seconds the
    workers spent on it)."""
    import shapequery as sq
    from distributed import Client
    from shapequery.batch import local_cluster

    start = time.perf_counter()
    with local_cluster(workers=workers, memory_limit=None) as cluster, \
            Client(cluster, set_as_default=False) as client:
        client.wait_for_workers(workers)
        sq.batch(paths[:workers], client=client)  # imports on every worker
        before = client.run(_cpu_seconds)
        ready = time.perf_counter()
        table = sq.batch(paths, client=client)
        seconds = time.perf_counter() - ready
        after = client.run(_cpu_seconds)
    cpu = sum(after[w] - before[w] for w in after)
    return seconds, ready - start, int(table["error"].notna().sum()), cpu


def _peak_rss() -> int:
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def _rss() -> int:
    import psutil

    return psutil.Process().memory_info().rss


def dask_contains(n_points: int, chunk: int) -> dict:
    import dask.array as da
    import shapequery as sq
    from distributed import Client
    from shapequery.batch import local_cluster

    mesh = sq.load(mesh_folder() / "trimesh" / "torus.STL")
    lo, hi = mesh.vertices.min(axis=0), mesh.vertices.max(axis=0)
    with local_cluster(workers=2, memory_limit=None) as cluster, Client(cluster) as client:
        client.wait_for_workers(2)
        before = client.run(_rss)
        # random() then scaled: uniform(lo, hi) with array bounds puts them, broadcast to
        # the full shape, into the graph (192 MB for 4e6 points)
        unit = da.random.default_rng(0).random(size=(n_points, 3), chunks=(chunk, 3))
        points = unit * (hi - lo) + lo
        inside = sq.contains(mesh, points)
        start = time.perf_counter()
        count = int(inside.sum().compute())
        seconds = time.perf_counter() - start
        peak = client.run(_peak_rss)
    serial_points = np.random.default_rng(0).uniform(lo, hi, (chunk, 3))
    start = time.perf_counter()
    sq.contains(mesh, serial_points)
    serial = time.perf_counter() - start
    return {"points": n_points, "chunk": chunk, "seconds": seconds, "inside": count,
            "points_per_s": n_points / seconds, "serial_chunk_seconds": serial,
            "worker_rss_before_mb": [b / 1e6 for b in before.values()],
            "worker_peak_rss_mb": [p / 1e6 for p in peak.values()]}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("--files", type=int, default=500)
    parser.add_argument("--max-faces", type=int, default=100_000)
    parser.add_argument("--trimesh-files", type=int, default=100,
                        help="files of the collection the trimesh loop is timed on")
    parser.add_argument("--points", type=float, default=1e8)
    parser.add_argument("--chunk", type=float, default=1e6)
    parser.add_argument("--breakdown", type=int, default=0, metavar="N",
                        help="also time each query and trimesh property over the first N "
                        "files")
    parser.add_argument("--dir", help="folder for the collection (default: a temporary one)")
    parser.add_argument("--json", help="write the figures here")
    args = parser.parse_args(argv)

    from shapequery.batch import DEFAULT_QUERIES, process_file

    folder = Path(args.dir or tempfile.mkdtemp(prefix="sq_batch_"))
    folder.mkdir(parents=True, exist_ok=True)
    print(f"{machine_line()}, load average {loadavg()}")
    start = time.perf_counter()
    paths, faces = generate(folder, args.files, args.max_faces)
    print(f"generated {len(paths)} files in {time.perf_counter() - start:.1f} s: faces "
          f"{min(faces)} to {max(faces)}, median {int(np.median(faces))}, "
          f"total {sum(faces)}, {sum(os.path.getsize(p) for p in paths) / 1e6:.0f} MB")

    results: dict = {"files": len(paths), "faces": {"min": min(faces), "max": max(faces),
                                                    "total": int(sum(faces))}}
    rates: dict[str, float] = {}
    cpu_per_file: dict[str, float] = {}  # CPU seconds a file: the work, whatever the load
    sample = paths[: args.trimesh_files]
    try:
        calls = trimesh_calls()
        seconds, cpu = loop(lambda p: trimesh_properties(p, calls), sample)
        rates["trimesh loop"] = len(sample) / seconds
        cpu_per_file["trimesh loop"] = cpu / len(sample)
        print(f"trimesh loop        {len(sample):5d} files {seconds:8.1f} s "
              f"{rates['trimesh loop']:8.2f} files/s  (the first {len(sample)} files; "
              f"{cpu:.1f} CPU s)")
    except ImportError:
        print("trimesh loop        skipped: trimesh is not installed")
    seconds, cpu = loop(lambda p: process_file(p, DEFAULT_QUERIES), sample)
    rates["shapequery loop (sample)"] = len(sample) / seconds
    cpu_per_file["shapequery loop (sample)"] = cpu / len(sample)
    seconds, cpu = loop(lambda p: process_file(p, DEFAULT_QUERIES), paths)
    rates["shapequery loop"] = len(paths) / seconds
    cpu_per_file["shapequery loop"] = cpu / len(paths)
    print(f"shapequery loop     {len(paths):5d} files {seconds:8.1f} s "
          f"{rates['shapequery loop']:8.2f} files/s  (sample: "
          f"{rates['shapequery loop (sample)']:.2f}; {cpu:.1f} CPU s)")
    for workers in (1, 2):
        seconds, startup, failed, cpu = timed_batch(paths, workers)
        key = f"sq.batch {workers} worker" + ("s" if workers > 1 else "")
        rates[key] = len(paths) / seconds
        cpu_per_file[key] = cpu / len(paths)
        print(f"{key:<19} {len(paths):5d} files {seconds:8.1f} s {rates[key]:8.2f} files/s  "
              f"(cluster start {startup:.1f} s, {failed} failed; workers {cpu:.1f} CPU s)")
    results["cpu_seconds_per_file"] = cpu_per_file
    results["files_per_s"] = rates

    if args.breakdown:
        parts = breakdown(paths[: args.breakdown])
        results["breakdown_seconds"] = parts
        for side, seconds in parts.items():
            print(f"{side} over the first {args.breakdown} files ({sum(seconds.values()):.1f} s): "
                  + ", ".join(f"{k} {v:.2f}" for k, v in seconds.items()))

    c = dask_contains(int(args.points), int(args.chunk))
    results["dask_contains"] = c
    print(f"contains on dask    {c['points']:.0e} points in chunks of {c['chunk']:.0e}: "
          f"{c['seconds']:.1f} s, {c['points_per_s'] / 1e6:.1f} M points/s "
          f"(one chunk serially {c['serial_chunk_seconds']:.2f} s), {c['inside']} inside")
    print("                    worker RSS before " + ", ".join(
        f"{x:.0f}" for x in c["worker_rss_before_mb"]) + " MB, peak " + ", ".join(
        f"{x:.0f}" for x in c["worker_peak_rss_mb"]) + " MB")

    print("\nratios")
    checks = []
    if "trimesh loop" in rates:
        for key in ("shapequery loop (sample)", "sq.batch 2 workers"):
            print(f"  {key} / trimesh loop = {rates[key] / rates['trimesh loop']:.1f}x")
        speedup = rates["sq.batch 2 workers"] / rates["trimesh loop"]
        checks.append(("sq.batch on 2 workers >= 10x the trimesh loop", speedup >= 10,
                       f"{speedup:.1f}x"))
    # On a loaded machine the wall times of runs made minutes apart are not comparable;
    # CPU seconds are (the same files' loops; the batch on all files).
    print("  CPU seconds a file: " + ", ".join(f"{k} {v:.3f}" for k, v in cpu_per_file.items()))
    if "trimesh loop" in cpu_per_file:
        work = cpu_per_file["trimesh loop"] / cpu_per_file["shapequery loop (sample)"]
        print(f"  trimesh loop / shapequery loop in CPU seconds (same files) = {work:.1f}x "
              "(2 workers scaling linearly give 2x this in files/s)")
    scaling = rates["sq.batch 2 workers"] / rates["sq.batch 1 worker"]
    print(f"  sq.batch 1 worker / shapequery loop = "
          f"{rates['sq.batch 1 worker'] / rates['shapequery loop']:.2f}x")
    checks.append(("1 -> 2 workers within 15% of linear (>= 1.7x)", scaling >= 1.7,
                   f"{scaling:.2f}x"))
    for label, ok, value in checks:
        print(f"{'PASS' if ok else 'FAIL'}  {label}: {value}")
    print(f"load average {loadavg()}")
    results.update(checks={label: ok for label, ok, _ in checks}, loadavg=loadavg(),
                   machine=machine_info(), git=git_info())
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=2, default=str))
    if not args.dir:
        shutil.rmtree(folder)
    return 0


if __name__ == "__main__":
    sys.exit(main())
