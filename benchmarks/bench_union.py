#!/usr/bin/env python
"""Benchmark the union-of-balls queries.

    python benchmarks/bench_union.py [--sizes 1e4,1e5] [--samples 1e6] [--json OUT]

On random balls (centres uniform in the unit cube, radii 0.5 to 1.5 times the mean
spacing: one connected, heavily overlapping union), in one run:

* ``union_volume`` exact and Monte Carlo (``--samples`` points) against the floor,
  ``regular_triangulation`` of the same weighted centres, and against a Monte Carlo
  peer in numpy + scipy ``cKDTree`` (no library computes unions of balls: open3d and
  trimesh have none). The exact method's error is rounding; the Monte Carlo figures
  are printed with their one-sigma errors, so the ratio reads as time at that error.
* ``dual_shape`` against ``regular_triangulation`` with one thread (the floor: the
  alpha shape is a classification on top of the same triangulation, built
  sequentially because CGAL's alpha shapes are not concurrent).
* ``union_distance`` (10^5 query points near the boundary) and
  ``union_boundary_distance`` (64 points per ball), reported.

Each figure is the best of ``--repeat`` calls. The machine's load average is printed:
on a busy machine the times are noisy. See benchmarks/README.md.
"""

from __future__ import annotations

import argparse
import json
import platform
from typing import Any

import numpy as np
from _common import best_of, loadavg, machine_facts, machine_line  # benchmarks/ is on sys.path


def random_balls(n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    spacing = n ** (-1 / 3)
    return rng.random((n, 3)), rng.uniform(0.5, 1.5, n) * spacing


def scipy_monte_carlo(c: np.ndarray, r: np.ndarray, samples: int, seed: int = 0,
                      chunk: int = 200_000) -> tuple[float, float]:
    """Uniform points in the bounding box; membership from the 32 nearest centres."""
    from scipy.spatial import cKDTree

    rng = np.random.default_rng(seed)
    lo, hi = (c - r[:, None]).min(0), (c + r[:, None]).max(0)
    tree = cKDTree(c)
    hits = 0
    for start in range(0, samples, chunk):
        m = min(chunk, samples - start)
        x = lo + (hi - lo) * rng.random((m, 3))
        d, idx = tree.query(x, k=32, distance_upper_bound=float(r.max()))
        rr = np.append(r, 0.0)[np.minimum(idx, len(r))]
        hits += int(np.count_nonzero((d <= rr).any(axis=1)))
    frac = hits / samples
    vol = float(np.prod(hi - lo))
    return vol * frac, vol * np.sqrt(frac * (1 - frac) / samples)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", default="1e4,1e5", help="ball counts")
    ap.add_argument("--samples", type=float, default=1e6, help="Monte Carlo points")
    ap.add_argument("--queries", type=float, default=1e5, help="union_distance points")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--peers", default="scipy", help="'scipy' or '' for none")
    ap.add_argument("--json", help="write all figures here")
    args = ap.parse_args(argv)

    import shapequery as sq

    sizes = [int(float(s)) for s in args.sizes.split(",") if s]
    samples = int(args.samples)
    peers = {p for p in args.peers.split(",") if p}
    if "scipy" in peers:
        try:
            import scipy  # noqa: F401
        except ImportError:
            print("scipy: not installed, Monte Carlo peer skipped")
            peers.discard("scipy")
    # The first parallel triangulation starts TBB's workers: not a cost of any query.
    sq.regular_triangulation(np.random.default_rng(9).random((2000, 3)), np.zeros(2000),
                             threads=2)
    print(f"{machine_line()}; load average before: {loadavg()}")
    results: dict[str, Any] = {"machine": machine_facts(), "python": platform.python_version(),
                               "load_before": loadavg(), "runs": []}
    for n in sizes:
        c, r = random_balls(n)
        w = r**2
        row: dict[str, Any] = {"n": n}
        t_floor, _ = best_of(lambda: sq.regular_triangulation(c, w), args.repeat)
        # dual_shape inserts sequentially (CGAL's alpha shapes are not concurrent)
        t_floor1, _ = best_of(lambda: sq.regular_triangulation(c, w, threads=1), args.repeat)
        t_exact, exact = best_of(lambda: sq.union_volume(c, r), args.repeat)
        t_mc, mc = best_of(lambda: sq.union_volume(c, r, method="monte_carlo", samples=samples),
                           args.repeat)
        t_dual, dual = best_of(lambda: sq.dual_shape(c, r), args.repeat)
        rng = np.random.default_rng(1)
        q = int(args.queries)
        pick = rng.integers(0, n, q)
        direction = rng.normal(size=(q, 3))
        direction /= np.linalg.norm(direction, axis=1, keepdims=True)
        x = c[pick] + direction * (r[pick] * rng.uniform(0.8, 1.2, q))[:, None]
        t_dist, _ = best_of(lambda: sq.union_distance(c, r, x), args.repeat)
        t_bd, bd = best_of(lambda: sq.union_boundary_distance(c, r, x[: min(q, n)]), args.repeat)
        row.update(regular_triangulation=t_floor, regular_triangulation_sequential=t_floor1,
                   union_volume_exact=t_exact,
                   volume=exact.volume, union_volume_mc=t_mc, mc_volume=mc.volume,
                   mc_error=mc.standard_error, dual_shape=t_dual,
                   dual_euler=dual.euler_characteristic,
                   dual_counts=[len(dual.vertices), len(dual.edges), len(dual.triangles),
                                len(dual.tetrahedra)],
                   union_distance=t_dist, union_distance_queries=q,
                   union_boundary_distance=t_bd, boundary_points=len(bd.points))
        print(f"\n{n} balls: volume {exact.volume:.6f} (exact), "
              f"{mc.volume:.6f} +- {mc.standard_error:.1e} (ours, {samples} samples)")
        print(f"  regular_triangulation (floor) {t_floor:8.3f} s   (1 thread: {t_floor1:.3f} s)")
        print(f"  union_volume exact            {t_exact:8.3f} s   {t_exact / t_floor:5.2f}x floor")
        print(f"  union_volume monte_carlo      {t_mc:8.3f} s   {t_mc / t_floor:5.2f}x floor")
        if "scipy" in peers:
            t_peer, (pv, pe) = best_of(lambda: scipy_monte_carlo(c, r, samples), args.repeat)
            row.update(scipy_mc=t_peer, scipy_mc_volume=pv, scipy_mc_error=pe)
            print(f"  scipy cKDTree Monte Carlo     {t_peer:8.3f} s   {pv:.6f} +- {pe:.1e}; "
                  f"exact is {t_peer / t_exact:5.2f}x faster, ours MC {t_peer / t_mc:5.2f}x")
            # time the peer would need for an error of 1e-6 of the volume (1/sqrt(N) law)
            need = t_peer * (pe / (1e-6 * exact.volume)) ** 2
            row["scipy_mc_time_to_1e-6"] = need
            print(f"  scipy MC to a 1e-6 relative error: ~{need:.3g} s "
                  f"({need / t_exact:.3g}x the exact method)")
        print(f"  dual_shape                    {t_dual:8.3f} s   {t_dual / t_floor1:5.2f}x "
              "1-thread floor"
              f"   (V, E, F, T) = {tuple(row['dual_counts'])}, chi = {dual.euler_characteristic}")
        print(f"  union_distance ({q} points)  {t_dist:8.3f} s")
        print(f"  union_boundary_distance       {t_bd:8.3f} s   ({len(bd.points)} boundary points)")
        results["runs"].append(row)
    results["load_after"] = loadavg()
    print(f"\nload average after: {loadavg()}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
