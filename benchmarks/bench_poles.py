#!/usr/bin/env python
"""Benchmark shapequery's poles against its Delaunay triangulation (the floor) and scipy.

    python benchmarks/bench_poles.py [--sizes 1e4,1e5,1e6] [--threads 1,2] [--json OUT]

On noisy area-uniform samples of a torus (each size of ``--sizes``), in one run:
``shapequery.delaunay`` (the floor: the same triangulation, copied out), ``shapequery.poles``
(the triangulation of the samples plus 8 box corners, circumcentres and the
Amenta-Bern rule), and a peer: ``scipy.spatial.Delaunay`` on the same points plus the same
box corners, then the poles in numpy (circumcentres of all tetrahedra, per-sample
maxima by sorting). The peer's answer is checked against ours (polar radii per sample);
it is skipped above ``--scipy-max`` points (qhull takes minutes on 10^6 surface samples).
Prints the times, the ratios, and PASS/FAIL lines for the target:

* poles within 1.3x of delaunay() on the same points, at 10^5 and 10^6 samples
  (each thread count).

Each figure is the best of ``--repeat`` calls after ``--warmup`` untimed ones. See
benchmarks/README.md.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
from pathlib import Path

import numpy as np
from _common import (  # benchmarks/ is on sys.path
    best_of_with_cpu,
    loadavg,
    machine_facts,
    machine_line,
)
from _samples import torus_samples

REPO = Path(__file__).resolve().parent.parent
TARGET = 1.3


def box_corners(points: np.ndarray, scale: float = 2.0) -> np.ndarray:
    """The enclosing cube of shapequery.poles (PolesOptions::box_scale)."""
    lo, hi = points.min(0), points.max(0)
    mid, half = (lo + hi) / 2, scale * np.linalg.norm(hi - lo)
    signs = np.array([[(k >> i & 1) * 2 - 1 for i in range(3)] for k in range(8)], float)
    return mid + half * signs


def scipy_poles(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """First and second polar radii per sample: qhull's Delaunay, then numpy."""
    from scipy.spatial import Delaunay

    n = len(points)
    allp = np.concatenate([points, box_corners(points)])
    t = Delaunay(allp)
    s = t.simplices
    a = allp[s[:, 0]]
    u, v, w = allp[s[:, 1]] - a, allp[s[:, 2]] - a, allp[s[:, 3]] - a
    # circumcentre relative to a: (|u|^2 v x w + |v|^2 w x u + |w|^2 u x v) / (2 u.(v x w))
    vw, wu, uv = np.cross(v, w), np.cross(w, u), np.cross(u, v)
    num = ((u * u).sum(1)[:, None] * vw + (v * v).sum(1)[:, None] * wu
           + (w * w).sum(1)[:, None] * uv)
    den = 2 * np.einsum("ij,ij->i", u, vw)
    rel = num / den[:, None]
    centre = a + rel
    radius = np.linalg.norm(rel, axis=1)
    sample = s.ravel()
    cell = np.repeat(np.arange(len(s)), 4)
    real = sample < n
    sample, cell = sample[real], cell[real]
    order = np.lexsort((-radius[cell], sample))  # by sample, largest radius first
    sample, cell = sample[order], cell[order]
    head = np.flatnonzero(np.r_[True, sample[1:] != sample[:-1]])
    first = np.empty(n, np.int64)
    first[sample[head]] = cell[head]
    x = points[sample]
    far = np.einsum("ij,ij->i", centre[cell] - x, centre[first[sample]] - x) < 0
    s2, c2 = sample[far], cell[far]  # still sorted by sample, then radius descending
    head2 = np.flatnonzero(np.r_[True, s2[1:] != s2[:-1]])
    second = np.empty(n, np.int64)
    second[s2[head2]] = c2[head2]
    return radius[first], radius[second]


def git_commit() -> str:
    try:
        return subprocess.run(["git", "-C", str(REPO), "rev-parse", "HEAD"], check=True,
                              capture_output=True, text=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "?"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", default="1e4,1e5,1e6", help="torus sample counts")
    ap.add_argument("--threads", default=None,
                    help="thread counts (default: 1 and the core count)")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--warmup", type=int, default=1, help="untimed calls before timing")
    ap.add_argument("--peers", default="scipy", help="'scipy' or '' for none")
    ap.add_argument("--scipy-max", type=float, default=1e5)
    ap.add_argument("--json", help="write all figures here")
    args = ap.parse_args(argv)

    import shapequery as sq

    cores = os.cpu_count() or 1
    threads = ([int(t) for t in args.threads.split(",")] if args.threads
               else sorted({1, cores}))
    sizes = [int(float(s)) for s in args.sizes.split(",") if s]
    peers = [p for p in args.peers.split(",") if p]
    have_scipy = False
    if "scipy" in peers:
        try:
            import scipy  # noqa: F401

            have_scipy = True
        except ImportError:
            print("scipy: skipped (not installed)")

    print(f"shapequery {sq.__version__}, {platform.platform()}, {machine_line()}, "
          f"load {loadavg()}")
    rows: list[dict] = []
    targets: list[tuple[str, bool]] = []
    for n in sizes:
        points = torus_samples(n, noise=1e-4)
        for t in threads:
            for _ in range(args.warmup):  # first calls pay the page faults of fresh memory
                sq.delaunay(points, threads=t)
                sq.poles(points, threads=t)
            td, cd, _ = best_of_with_cpu(lambda p=points, t=t: sq.delaunay(p, threads=t),
                                         args.repeat)
            tp, cp, poles = best_of_with_cpu(lambda p=points, t=t: sq.poles(p, threads=t),
                                             args.repeat)
            row = {"n": n, "threads": t, "delaunay": td, "poles": tp, "ratio": tp / td,
                   "delaunay_cpu": cd, "poles_cpu": cp, "cpu_ratio": cp / cd,
                   "n_poles": len(poles), "load": loadavg()}
            rows.append(row)
            print(f"n={n:>8} threads={t}: delaunay {td:8.3f} s  poles {tp:8.3f} s  "
                  f"poles/delaunay {tp / td:5.2f}  (CPU {cd:.3f} / {cp:.3f} s: {cp / cd:4.2f})"
                  f"  {len(poles)} poles, load {row['load']}")
            if n >= 100_000:
                targets.append((f"poles within {TARGET}x of delaunay, n={n}, threads={t}",
                                tp <= TARGET * td))
        if have_scipy and n <= args.scipy_max:
            ts, _, (r1, r2) = best_of_with_cpu(lambda p=points: scipy_poles(p), args.repeat)
            ours = sq.poles(points, threads=1)
            agree = bool(np.allclose(r1, ours.first_radius, rtol=1e-6)
                         and np.allclose(r2, ours.second_radius, rtol=1e-6))
            tp1 = next(r["poles"] for r in rows if r["n"] == n and r["threads"] == threads[0])
            rows.append({"n": n, "peer": "scipy", "time": ts, "agree": agree})
            print(f"n={n:>8} scipy Delaunay + numpy poles {ts:8.3f} s  "
                  f"scipy/poles(threads={threads[0]}) {ts / tp1:5.1f}x  radii agree: {agree}")
        elif have_scipy:
            print(f"n={n:>8} scipy: skipped (above --scipy-max {args.scipy_max:g})")
    print()
    for name, ok in targets:
        print(f"{'PASS' if ok else 'FAIL'}  {name}")
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps({
            "rows": rows, "targets": [{"name": n, "pass": ok} for n, ok in targets],
            "machine": machine_facts(), "python": sys.version,
            "shapequery": sq.__version__, "commit": git_commit()}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
