#!/usr/bin/env python
"""Benchmark shapequery's hulls and bounding volumes against qhull (scipy), trimesh,
Open3D and miniball (Gaertner's C++ miniball, the ``miniballcpp`` package).

    python benchmarks/bench_bounding_volumes.py [--scale S] [--repeat N] [--json OUT]

Runs every case on the same arrays in one process, after one untimed warm-up,
taking the best of ``--repeat`` timed runs (slow peers run fewer times, see
``--peer-repeat``); prints per case the time and the answer (vertex count,
volume, radius) of each tool with the peer/shapequery time ratio, and ends
with PASS/FAIL lines for the targets of issues 4 and 16. ``--scale`` multiplies every
input size (0.1 for a quick look). See benchmarks/README.md.
"""

from __future__ import annotations

import argparse
import importlib
import json
import platform
import subprocess
import sys
from pathlib import Path
from typing import Any, Callable

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import loadavg, machine_facts, machine_line  # noqa: E402
from _samples import find_mesh, stand_in_mesh  # noqa: E402
from bench_mesh_queries import measure  # noqa: E402  (same timing rules)

REPO = Path(__file__).resolve().parent.parent
REAL_MESH = "derived/armadillo_sub2.ply"  # relative to the mesh folder


def peer(name: str) -> Any:
    try:
        return importlib.import_module(name)
    except Exception as exc:  # not installed, or a broken install (open3d needs libusb)
        print(f"  (peer {name} skipped: {type(exc).__name__}: {exc})")
        return None


def ball(rng: np.random.Generator, n: int) -> np.ndarray:
    p = rng.normal(size=(n, 3))
    return np.ascontiguousarray(p / np.linalg.norm(p, axis=1, keepdims=True) * rng.random((n, 1)) ** (1 / 3))


def sphere(rng: np.random.Generator, n: int) -> np.ndarray:
    p = rng.normal(size=(n, 3))
    return np.ascontiguousarray(p / np.linalg.norm(p, axis=1, keepdims=True))


def rotated_box_faces(rng: np.random.Generator, n: int) -> np.ndarray:
    """A grid on the six faces of a box, rigidly rotated: a subdivided CAD part, whose
    face points are coplanar only up to the rotation's rounding."""
    k = max(2, int(np.sqrt(n / 6)))
    u = np.linspace(-1, 1, k)
    a, b = (g.ravel() for g in np.meshgrid(u, u))
    faces = [np.column_stack(np.roll([a, b, np.full_like(a, side)], shift, axis=0))
             for shift in range(3) for side in (-1.0, 1.0)]
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    return np.ascontiguousarray(np.unique(np.vstack(faces), axis=0) * [2.0, 1.0, 0.5] @ q.T + [0.3, -2, 5])


def tight_volume(points: np.ndarray, rotation: np.ndarray) -> float:
    """Volume of the smallest box with these axes around the points (the nearest
    rotation, as Open3D's R is orthonormal to ~1e-8 and its box can miss points)."""
    u, _, vt = np.linalg.svd(np.asarray(rotation, dtype=np.float64))
    return float(np.prod(np.ptp(points @ (u @ vt), axis=0)))


class Case:
    def __init__(self, name: str, description: str):
        self.name, self.description = name, description
        self.rows: list[dict] = []

    def run(self, tool: str, fn: Callable[[], Any], answer: Callable[[Any], dict], repeat: int) -> None:
        try:
            t = measure(lambda _: fn(), repeat=repeat, warmup=1 if repeat > 1 else 0)
        except Exception as exc:
            print(f"  {tool:<38} failed: {type(exc).__name__}: {exc}")
            self.rows.append({"tool": tool, "error": f"{type(exc).__name__}: {exc}"})
            return
        row = {"tool": tool, "best_s": t.best, "cpu_per_wall": t.cpu_per_wall, **answer(t.result)}
        self.rows.append(row)
        ours = self.rows[0].get("best_s")
        ratio = f"{t.best / ours:8.2f}x" if ours and row is not self.rows[0] else "        "
        extra = "  ".join(f"{k} {v:.10g}" if isinstance(v, float) else f"{k} {v}"
                          for k, v in row.items() if k not in ("tool", "best_s", "cpu_per_wall"))
        print(f"  {tool:<38} {t.best * 1e3:10.1f} ms {ratio}  {extra}")

    def best(self, tool: str) -> dict | None:
        return next((r for r in self.rows if r["tool"] == tool and "best_s" in r), None)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scale", type=float, default=1.0, help="multiplies every input size")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--peer-repeat", type=int, default=1, help="repetitions of the slow peers")
    ap.add_argument("--mesh", help=f"real mesh for the OBB case (default {REAL_MESH}, else "
                    "a vendored mesh subdivided to over 10^6 faces)")
    ap.add_argument("--json", help="write all rows here")
    ap.add_argument("--strict", action="store_true", help="exit 1 if a target fails")
    ap.add_argument("--slow", action="store_true", help="also run Open3D's hull on the sphere")
    args = ap.parse_args()

    import shapequery as sq

    scipy_spatial = peer("scipy.spatial")
    trimesh = peer("trimesh")
    o3d = peer("open3d")
    miniball = peer("miniball")
    rng = np.random.default_rng(0)
    size = lambda n: max(1000, int(n * args.scale))  # noqa: E731
    r, pr = args.repeat, args.peer_repeat
    print(f"shapequery {sq.__version__}, {platform.processor() or platform.machine()}, "
          f"{machine_line()}, load {loadavg()}")
    cases: list[Case] = []

    hull_answer = lambda h: {"vertices": len(h.vertex_indices), "volume": h.volume}  # noqa: E731
    where = {"ball": "in a ball", "sphere": "on a sphere",
             "flat": "on the faces of a rotated box (nearly coplanar)"}
    for kind, make, n in (("ball", ball, size(10**6)), ("sphere", sphere, size(10**6)),
                          ("flat", rotated_box_faces, size(3 * 10**5))):
        pts = make(rng, n)
        n = len(pts)
        c = Case(f"hull_{kind}", f"convex hull of {n} points {where[kind]}")
        print(f"\n{c.description}")
        c.run("shapequery convex_hull", lambda: sq.convex_hull(pts), hull_answer, r)
        c.run("shapequery convex_hull (delaunay)", lambda: sq.convex_hull(pts, method="delaunay"),
              hull_answer, pr)
        if scipy_spatial:
            c.run("scipy ConvexHull (qhull)", lambda: scipy_spatial.ConvexHull(pts),
                  lambda h: {"vertices": len(h.vertices), "volume": float(h.volume)}, r if kind != "sphere" else pr)
        if trimesh:
            c.run("trimesh convex_hull", lambda: trimesh.convex.convex_hull(pts),
                  lambda m: {"vertices": len(m.vertices), "volume": float(m.volume)}, pr)
        if o3d and (kind == "ball" or args.slow):
            pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts))
            c.run("open3d compute_convex_hull", lambda: pc.compute_convex_hull()[0],
                  lambda m: {"vertices": len(m.vertices), "volume": float(m.get_volume())}, pr)
        if o3d and kind == "sphere" and not args.slow:
            print("  open3d compute_convex_hull: not run (over 8 minutes on 10^6 points on a "
                  "sphere; --slow runs it)")
        cases.append(c)

    n_hull, n_q = size(10**4), size(10**6)
    hull_pts = ball(rng, n_hull)
    queries = rng.normal(size=(n_q, 3)) * 0.6
    hull = sq.convex_hull(hull_pts)
    c = Case("in_hull", f"{n_q} queries against the hull of {n_hull} points in a ball "
                        "(hull / triangulation built beforehand)")
    print(f"\n{c.description}")
    inside = lambda a: {"inside": int(np.count_nonzero(a))}  # noqa: E731
    c.run("shapequery in_convex_hull", lambda: sq.in_convex_hull(hull, queries), inside, r)
    c.run("shapequery in_convex_hull (exact)", lambda: sq.in_convex_hull(hull, queries, exact=True), inside, r)
    if scipy_spatial:
        tri = scipy_spatial.Delaunay(hull_pts)
        c.run("scipy Delaunay.find_simplex", lambda: tri.find_simplex(queries) >= 0, inside, pr)
    cases.append(c)

    n = size(10**7)
    pts = rng.normal(size=(n, 3))
    ball_answer = lambda b: {"radius": float(b.radius)}  # noqa: E731

    def peer_balls(c: Case, pts: np.ndarray) -> None:
        if miniball:
            c.run("miniball (Gaertner C++)", lambda: miniball.Miniball(pts),
                  lambda m: {"radius": float(m.squared_radius()) ** 0.5}, pr)
        if trimesh:
            c.run("trimesh minimum_nsphere", lambda: trimesh.nsphere.minimum_nsphere(pts),
                  lambda cr: {"radius": float(cr[1])}, pr)

    c = Case("min_ball", f"minimal enclosing ball of {n} normal points")
    print(f"\n{c.description}")
    c.run("shapequery minimal_enclosing_ball", lambda: sq.minimal_enclosing_ball(pts), ball_answer, r)
    c.run("streaming floor (shapequery aabb)", lambda: sq.aabb(pts), lambda b: {}, r)
    c.run("shapequery bounding_sphere (ritter)", lambda: sq.bounding_sphere(pts), ball_answer, r)
    peer_balls(c, pts)
    cases.append(c)

    plane = np.random.default_rng(1).normal(size=(n, 2))  # its own generator: the other inputs stay
    c = Case("min_circle", f"minimal enclosing circle of {n} normal points in the plane")
    print(f"\n{c.description}")
    c.run("shapequery minimal_enclosing_circle", lambda: sq.minimal_enclosing_circle(plane),
          ball_answer, r)
    peer_balls(c, plane)
    cases.append(c)

    obb_inputs = [("obb_ball", f"oriented bounding box of {size(10**5)} points in a ball", ball(rng, size(10**5)))]
    mesh_path = Path(args.mesh) if args.mesh else find_mesh(REAL_MESH)
    if mesh_path is None:
        stand_in, what = stand_in_mesh()
        print(f"\n  (real-mesh OBB case: {REAL_MESH} not found; using {what})")
        verts = np.array(stand_in.vertices)  # a writeable copy: Open3D refuses read-only arrays
        obb_inputs.append(("obb_mesh", f"oriented bounding box of {what} ({len(verts)} vertices)",
                           verts))
    elif mesh_path.is_file() and trimesh:
        verts = np.ascontiguousarray(trimesh.load(mesh_path, process=False, force="mesh").vertices, dtype=np.float64)
        obb_inputs.append(("obb_mesh", f"oriented bounding box of {mesh_path.name} ({len(verts)} vertices)", verts))
    else:
        print(f"\n  (real-mesh OBB case skipped: {mesh_path} not found or trimesh missing)")
    # every point a hull vertex: the exact method's hard case (issue 16); its own generator
    # keeps the other inputs as they were
    n_sphere = size(5000)
    obb_inputs.append(("obb_sphere", f"oriented bounding box of {n_sphere} points on a sphere "
                       "(every point a hull vertex)", sphere(np.random.default_rng(2), n_sphere)))
    for name, description, pts in obb_inputs:
        c = Case(name, description)
        print(f"\n{description}")
        box_answer = lambda b: {"volume": float(b.volume)}  # noqa: E731
        c.run("shapequery oriented_bounding_box (exact)", lambda: sq.oriented_bounding_box(pts), box_answer, r)
        c.run("shapequery oriented_bounding_box (search)",
              lambda: sq.oriented_bounding_box(pts, method="search"), box_answer, r)
        c.run("shapequery oriented_bounding_box (fast)",
              lambda: sq.oriented_bounding_box(pts, method="fast"), box_answer, r)
        c.run("shapequery oriented_bounding_box (pca)",
              lambda: sq.oriented_bounding_box(pts, method="pca"), box_answer, r)
        if trimesh:
            c.run("trimesh bounds.oriented_bounds", lambda: trimesh.bounds.oriented_bounds(pts),
                  lambda te: {"volume": tight_volume(pts, np.asarray(te[0])[:3, :3].T)}, pr)
        if o3d:
            pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts))
            c.run("open3d get_minimal_oriented_bounding_box", lambda: pc.get_minimal_oriented_bounding_box(),
                  lambda b: {"volume": tight_volume(pts, b.R)}, pr)
            c.run("open3d get_oriented_bounding_box", lambda: pc.get_oriented_bounding_box(),
                  lambda b: {"volume": tight_volume(pts, b.R)}, pr)
        print("  CGAL oriented_bounding_box: not run (CGAL's Optimal_bounding_box needs Eigen, "
              "which this machine lacks; shapequery does not use it)")
        c.run("shapequery bounding_cylinder", lambda: sq.bounding_cylinder(pts), box_answer, r)
        cases.append(c)

    # -- targets -------------------------------------------------------------------------
    by = {c.name: c for c in cases}
    results: list[tuple[str, bool | None]] = []

    def ratio(case: str, a: str, b: str) -> float | None:
        x, y = by[case].best(a) if case in by else None, by[case].best(b) if case in by else None
        return None if not x or not y else y["best_s"] / x["best_s"]

    for kind in ("ball", "sphere", "flat"):
        q = ratio(f"hull_{kind}", "shapequery convex_hull", "scipy ConvexHull (qhull)")
        results.append((f"hull of points {where[kind]} at least as fast as qhull"
                        + (f" ({q:.2f}x)" if q else ""), None if q is None else q >= 1))
    q = ratio("min_ball", "shapequery minimal_enclosing_ball", "trimesh minimum_nsphere")
    results.append(("minimal ball >= 10x faster than trimesh" + (f" ({q:.1f}x)" if q else ""),
                    None if q is None else q >= 10))
    f = ratio("min_ball", "streaming floor (shapequery aabb)", "shapequery minimal_enclosing_ball")
    results.append(("minimal ball within 3x of one streaming pass" + (f" ({f:.2f}x)" if f else ""),
                    None if f is None else f <= 3))
    ob = by["obb_ball"].best("shapequery oriented_bounding_box (exact)")
    results.append((f"exact OBB of 10^5 points in a ball under 1 s ({ob['best_s']:.3f} s)" if ob else "OBB time",
                    None if not ob or args.scale != 1 else ob["best_s"] < 1))
    sphere_row = by["obb_sphere"].best("shapequery oriented_bounding_box (exact)")
    results.append((f"exact OBB of 5000 points on a sphere under 1.5 s ({sphere_row['best_s']:.3f} s)" if sphere_row
                    else "OBB sphere time", None if not sphere_row or args.scale != 1 else sphere_row["best_s"] < 1.5))
    for name in ("obb_ball", "obb_mesh", "obb_sphere"):
        if name not in by:
            continue
        ours = by[name].best("shapequery oriented_bounding_box (exact)")
        peers = [row for row in by[name].rows if "volume" in row and not row["tool"].startswith("shapequery")]
        worst = max((ours["volume"] / p["volume"] for p in peers), default=None)
        results.append((f"{name}: OBB volume never bigger than a peer's"
                        + (f" (ours / smallest peer = {worst:.6f})" if worst else ""),
                        None if worst is None else worst <= 1 + 1e-12))
    print("\nTargets")
    failed = False
    for label, ok in results:
        print(f"  {'SKIP' if ok is None else 'PASS' if ok else 'FAIL'}  {label}")
        failed |= ok is False
    load = loadavg()
    print(f"load at the end {load}")
    if args.json:
        commit = subprocess.run(["git", "-C", str(REPO), "rev-parse", "HEAD"], capture_output=True,
                                text=True).stdout.strip()
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps({
            "commit": commit, "machine": machine_facts(), "load": load,
            "scale": args.scale, "cases": [{"name": c.name, "description": c.description, "rows": c.rows}
                                           for c in cases],
            "targets": [{"label": l, "ok": ok} for l, ok in results]}, indent=1))
    return 1 if failed and args.strict else 0


if __name__ == "__main__":
    sys.exit(main())
