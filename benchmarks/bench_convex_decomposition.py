#!/usr/bin/env python
"""Benchmark convex_decomposition (centroid method 3b) against CoACD and the other centroids.

    python benchmarks/bench_convex_decomposition.py [--cases a,b] [--coacd-threshold T] [--json OUT]

Each case runs in a child process (so that its peak memory is its own): the time and peak
resident memory of ``sq.convex_decomposition``, its piece count, the error of its two 3b
centroids (exact centres; the lecture's method 2 per piece) and of the other centroid
methods against method 4 (``sq.mass_properties``), all in units of the bounding-box
diagonal. The peer is CoACD (``pip install coacd``; approximate: its pieces are convex
hulls that overlap and overfill the solid), timed on the same triangles: its piece count,
the excess of its pieces' volume over the solid's, and the error of its volume-weighted
hull centroids. Sizes grow along the tori until the cost shows where the exact
decomposition stops being practical. See benchmarks/README.md.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import resource
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import loadavg, machine_line  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
CASES = ("icosphere3", "torus8x4", "torus16x8", "torus32x16", "double_torus", "torus48x24")
# The agreement with method 4 that PASS asks for, in diagonals and relative volume. The
# genus-2 mesh has four non-convex faces whose centroid fans fold: the decomposition fans
# them from a vertex, method 4 integrates the folded fans, and the two surfaces differ by
# those faces' non-planarity (2e-6): 5.6e-10 diagonals.
TOLERANCE = {"double_torus": 1e-8}


def make_mesh(case: str):
    import shapequery as sq

    if case == "icosphere3":
        return sq.primitives.icosphere(3)
    if case.startswith("torus"):
        major, minor = (int(x) for x in case[len("torus"):].split("x"))
        return sq.primitives.torus(major_segments=major, minor_segments=minor)
    if case == "double_torus":
        return sq.load(ROOT / "tests/data/meshes/cgal/double-torus-example.off")
    raise SystemExit(f"unknown case {case!r}; cases: {', '.join(CASES)}")


def triangles(mesh) -> tuple[np.ndarray, np.ndarray]:
    """The fan triangles every query integrates (a polygon about its vertex centroid)."""
    v, tris = [mesh.vertices], []
    n = len(mesh.vertices)
    for face in mesh.faces:
        face = list(face)
        if len(face) == 3:
            tris.append(face)
            continue
        v.append(mesh.vertices[face].mean(axis=0)[None])
        tris += [[n, face[i], face[(i + 1) % len(face)]] for i in range(len(face))]
        n += 1
    return np.concatenate(v), np.array(tris, dtype=np.int64)


def run_shapequery(case: str, out) -> None:
    import shapequery as sq

    mesh = make_mesh(case)
    diagonal = float(np.linalg.norm(np.ptp(mesh.vertices, axis=0)))
    exact = sq.mass_properties(mesh).center_of_mass
    start, cpu = time.perf_counter(), time.process_time()
    d = sq.convex_decomposition(mesh)
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    err = {m: float(np.linalg.norm(sq.centroid(mesh, method=m).point - exact) / diagonal)
           for m in ("vertices", "surface")}
    mc = sq.centroid(mesh, method="monte_carlo", samples=100_000, seed=0).point
    err["monte_carlo"] = float(np.linalg.norm(mc - exact) / diagonal)
    err["3b_exact"] = float(np.linalg.norm(d.center - exact) / diagonal)
    err["3b_lecture"] = float(np.linalg.norm(d.surface_center - exact) / diagonal)
    out.send({"faces": int(mesh.n_faces), "triangles": int(len(triangles(mesh)[1])),
              "seconds": wall, "cpu": cpu, "pieces": len(d.pieces),
              "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
              "volume_rel": abs(d.volume - sq.mass_properties(mesh).volume) / d.volume,
              "errors": err})


def run_coacd(case: str, threshold: float, out) -> None:
    import coacd
    import shapequery as sq

    mesh = make_mesh(case)
    v, f = triangles(mesh)
    p = sq.mass_properties(mesh)
    diagonal = float(np.linalg.norm(np.ptp(mesh.vertices, axis=0)))
    coacd.set_log_level("error")
    start, cpu = time.perf_counter(), time.process_time()
    parts = coacd.run_coacd(coacd.Mesh(v, f), threshold=threshold, seed=0)
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    hulls = [sq.convex_hull(np.asarray(pv)) for pv, _ in parts]
    volumes = np.array([h.volume for h in hulls])
    centers = np.array([sq.mass_properties((h.vertices, h.triangles)).center_of_mass
                        for h in hulls])
    center = volumes @ centers / volumes.sum()
    out.send({"seconds": wall, "cpu": cpu, "pieces": len(parts),
              "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
              "volume_excess": float(volumes.sum() / p.volume - 1),
              "error_3b": float(np.linalg.norm(center - p.center_of_mass) / diagonal)})


def in_child(target, *args):
    ctx = multiprocessing.get_context("spawn")
    receive, send = ctx.Pipe(duplex=False)
    child = ctx.Process(target=target, args=(*args, send))
    child.start()
    result = receive.recv() if receive.poll(3600) else {"error": "timed out"}
    child.join()
    return result


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("--cases", default=",".join(CASES),
                        help="comma-separated: " + ", ".join(CASES))
    parser.add_argument("--coacd-threshold", type=float, default=0.05,
                        help="CoACD's concavity threshold (its default 0.05)")
    parser.add_argument("--no-coacd", action="store_true", help="skip the peer")
    parser.add_argument("--json", help="write the results here")
    args = parser.parse_args(argv)

    print(f"convex_decomposition benchmark; {machine_line()}; load {loadavg()}")
    try:
        import coacd  # noqa: F401
        have_coacd = not args.no_coacd
    except ImportError:
        print("CoACD does not import (pip install coacd): the peer columns are skipped")
        have_coacd = False
    header = (f"{'case':<14}{'faces':>6}{'tris':>6}{'pieces':>7}{'s':>8}{'cpu s':>8}{'MB':>6}"
              f"{'3b':>9}{'3b lect':>9}{'m1':>9}{'m2':>9}{'m3a':>9}")
    if have_coacd:
        header += f" | {'coacd s':>8}{'cpu s':>8}{'pieces':>7}{'excess':>8}{'3b':>9}"
    print("centroid errors against method 4, in bounding-box diagonals; "
          "3b lect = method 2 per piece")
    print(header)
    results = {}
    for case in args.cases.split(","):
        r = in_child(run_shapequery, case)
        results[case] = {"shapequery": r}
        if "error" in r:
            print(f"{case:<14} {r['error']}")
            continue
        e = r["errors"]
        line = (f"{case:<14}{r['faces']:>6}{r['triangles']:>6}{r['pieces']:>7}{r['seconds']:>8.2f}"
                f"{r['cpu']:>8.2f}{r['peak_mb']:>6.0f}{e['3b_exact']:>9.1e}{e['3b_lecture']:>9.1e}"
                f"{e['vertices']:>9.1e}{e['surface']:>9.1e}{e['monte_carlo']:>9.1e}")
        if have_coacd:
            c = in_child(run_coacd, case, args.coacd_threshold)
            results[case]["coacd"] = c
            line += (f" | {c['seconds']:>8.2f}{c['cpu']:>8.2f}{c['pieces']:>7}"
                     f"{c['volume_excess']:>8.1%}{c['error_3b']:>9.1e}")
        print(line, flush=True)
    ok = all(r["shapequery"].get("errors", {}).get("3b_exact", 1) <= TOLERANCE.get(case, 1e-12)
             and r["shapequery"].get("volume_rel", 1) <= TOLERANCE.get(case, 1e-12)
             for case, r in results.items())
    print(("PASS" if ok else "FAIL") + ": the exact 3b centroid within 1e-12 diagonals of "
          "method 4, the pieces' volume within 1e-12 of the solid's, on every case (1e-8 on "
          "double_torus, see TOLERANCE)")
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
