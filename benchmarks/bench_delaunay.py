#!/usr/bin/env python
"""Benchmark shapequery's Delaunay, Voronoi and regular triangulations.

    python benchmarks/bench_delaunay.py [--sizes 1e5,1e6,3e6] [--surface 1e6]
                                        [--threads 1,2] [--json OUT]

On uniform points in the unit cube (each size of ``--sizes``) and on noisy samples
of a torus (``--surface`` points), in one run: ``delaunay`` sequential and parallel
(every count of ``--threads``), ``voronoi``, ``regular_triangulation``; against
scipy.spatial (``Delaunay``, ``Voronoi``; skipped above ``--scipy-delaunay-max`` /
``--scipy-voronoi-max`` points and on the surface samples, where qhull takes many
minutes), raw CGAL (``benchmarks/cgal_raw``, built here with cmake in a temporary
directory: CGAL's own range insertion, plus copying the cells out once) and geogram
(``benchmarks/geogram_raw``, likewise; skipped without the ``geogram`` wheel). Prints the
times, the ratios, the output memory and PASS/FAIL lines for the targets:

* delaunay on 10^6 uniform points at least 5x faster than scipy.spatial.Delaunay;
* delaunay (sequential, and each thread count) within 10% of raw CGAL's build plus
  copy-out with the same threads;
* delaunay at least as fast as geogram (``benchmarks/geogram_raw``, built here against
  the pip-installed ``geogram`` wheel's headers and static library: PDEL with 2+ threads,
  BDEL with 1; BPOW for the regular triangulation), copy-out included;
* the parallel speed-up per thread count (reported; run with the other cores idle).

Each measurement is the best of ``--repeat`` calls (default 1: the large sizes take
seconds per call). See benchmarks/README.md.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any, Callable

import numpy as np
from _common import best_of, loadavg, machine_facts, machine_line  # benchmarks/ is on sys.path
from _samples import torus_samples

REPO = Path(__file__).resolve().parent.parent
RAW_SOURCE = REPO / "benchmarks" / "cgal_raw"
GEOGRAM_SOURCE = REPO / "benchmarks" / "geogram_raw"


def uniform(n: int, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).random((n, 3))


def weights_for(points: np.ndarray, seed: int = 2) -> np.ndarray:
    """Squared radii up to a quarter of the mean spacing squared: some points hidden."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    spacing = (np.prod(hi - lo) / len(points)) ** (1 / 3)
    return np.random.default_rng(seed).random(len(points)) * (0.5 * spacing) ** 2


def build_peer(name: str, source: Path, *cmake_args: str) -> Path | None:
    """Builds the peer program in ``source`` with cmake in a temporary directory."""
    if shutil.which("cmake") is None:
        print(f"{name}: skipped (cmake not on PATH)")
        return None
    build = Path(tempfile.mkdtemp(prefix=f"shapequery-{source.name}-"))
    try:
        subprocess.run(["cmake", "-S", str(source), "-B", str(build),
                        "-DCMAKE_BUILD_TYPE=Release", *cmake_args],
                       check=True, capture_output=True)
        subprocess.run(["cmake", "--build", str(build), "-j", str(os.cpu_count() or 1)],
                       check=True, capture_output=True)
    except subprocess.CalledProcessError as exc:
        print(f"{name}: skipped (build failed: {exc.stderr.decode(errors='replace')[-400:]})")
        return None
    return build / source.name


def build_raw() -> Path | None:
    return build_peer("raw CGAL", RAW_SOURCE)


def build_geogram() -> Path | None:
    """geogram_raw against the ``geogram`` wheel (PyPI), which installs include/geogram1,
    lib64/libgeogram.a and geogram.libs/libtbb*.so into site-packages."""
    from importlib import metadata

    try:
        dist = metadata.distribution("geogram")
    except metadata.PackageNotFoundError:
        print("geogram: skipped (pip install geogram: the wheel ships headers and libgeogram.a)")
        return None
    prefix = Path(str(dist.locate_file("")))
    if not (prefix / "lib64" / "libgeogram.a").is_file():
        print(f"geogram: skipped (no lib64/libgeogram.a under {prefix})")
        return None
    return build_peer("geogram", GEOGRAM_SOURCE, f"-DGEOGRAM_PREFIX={prefix}")


def run_raw(exe: Path, mode: str, points: np.ndarray, weights: np.ndarray | None,
            threads: int, repeat: int) -> dict | None:
    with tempfile.NamedTemporaryFile(suffix=".bin", delete=False) as f:
        path = f.name
        np.ascontiguousarray(points).tofile(f)
        if weights is not None:
            np.ascontiguousarray(weights).tofile(f)
    try:
        best = None
        for _ in range(repeat):
            out = subprocess.run([str(exe), mode, path, str(len(points)), str(threads)],
                                 check=True, capture_output=True, text=True).stdout
            r = json.loads(out)
            if best is None or r["build"] + r["copy_out"] < best["build"] + best["copy_out"]:
                best = r
        return best
    finally:
        os.unlink(path)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", default="1e5,1e6,3e6", help="uniform point counts")
    ap.add_argument("--surface", default="1e6", help="torus samples; 0 to skip")
    ap.add_argument("--threads", default=None,
                    help="thread counts for the parallel runs (default: 2..cores)")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--peers", default="scipy,cgal,geogram",
                    help="subset of scipy,cgal,geogram; '' for none")
    ap.add_argument("--scipy-delaunay-max", type=float, default=1e6)
    ap.add_argument("--scipy-voronoi-max", type=float, default=1e5)
    ap.add_argument("--voronoi-max", type=float, default=3e6,
                    help="largest input for shapequery's voronoi")
    ap.add_argument("--json", help="write all figures here")
    args = ap.parse_args(argv)

    import shapequery as sq

    cores = os.cpu_count() or 1
    threads = ([int(t) for t in args.threads.split(",")] if args.threads
               else list(range(2, cores + 1)))
    threads = [t for t in threads if t > 1]
    peers = {p for p in args.peers.split(",") if p}
    scipy_spatial = None
    if "scipy" in peers:
        try:
            import scipy.spatial as scipy_spatial  # type: ignore[no-redef]
        except ImportError:
            print("scipy: skipped (not installed)")
    raw = build_raw() if "cgal" in peers else None
    geogram = build_geogram() if "geogram" in peers else None

    datasets: list[tuple[str, Callable[[], np.ndarray], bool]] = [
        (f"uniform {int(float(n)):,}", lambda n=int(float(n)): uniform(n), False)
        for n in args.sizes.split(",") if n
    ]
    if float(args.surface) > 0:
        m = int(float(args.surface))
        datasets.append((f"torus {m:,} (noisy)", lambda: torus_samples(m), True))

    print(f"shapequery {sq.__version__}, {machine_line()}, "
          f"python {platform.python_version()}, numpy {np.__version__}")
    print(f"load average at start: {loadavg()}\n")
    rows: list[dict] = []
    targets: list[tuple[str, bool | None, str]] = []

    def record(dataset: str, n: int, what: str, seconds: float | None, **extra: Any) -> dict:
        row = {"dataset": dataset, "n": n, "what": what, "seconds": seconds,
               "load": loadavg(), **extra}
        rows.append(row)
        shown = "skipped" if seconds is None else f"{seconds:9.3f} s"
        notes = "  ".join(f"{k}={v}" for k, v in extra.items() if k != "note")
        note = extra.get("note", "")
        print(f"  {what:<44} {shown:>12}  {notes} {note}".rstrip())
        return row

    for name, make, surface in datasets:
        p = make()
        n = len(p)
        print(f"{name}  (load {loadavg()})")
        seq_t, t = best_of(lambda: sq.delaunay(p, threads=1), args.repeat)
        record(name, n, "shapequery delaunay, 1 thread", seq_t, simplices=t.n_simplices,
               MB=round(t.nbytes / 1e6, 1))
        times = {1: seq_t}
        del t
        for k in threads:
            tk, _ = best_of(lambda k=k: sq.delaunay(p, threads=k), args.repeat)
            times[k] = tk
            record(name, n, f"shapequery delaunay, {k} threads", tk,
                   speedup=f"{seq_t / tk:.2f}x")
        # Each peer with the same threads; the targets from 10^6 points up (below,
        # fixed costs -- checks, allocation -- dominate): within 10% of raw CGAL,
        # at least as fast as geogram.
        for exe, slack, goal in ((raw, 1.10, "within 10% of raw CGAL"),
                                 (geogram, 1.0, "at least as fast as geogram")):
            if exe is None:
                continue
            for k in [1, *threads]:
                r = run_raw(exe, "delaunay", p, None, k, args.repeat)
                if r is None:
                    continue
                total = r["build"] + r["copy_out"]
                peer = f"geogram {r['engine']}" if "engine" in r else "raw CGAL delaunay"
                record(name, n, f"{peer}, {k} thread{'s' if k > 1 else ''}", total,
                       build=f"{r['build']:.3f}", shapequery_over_peer=f"{times[k] / total:.3f}")
                if n >= 1_000_000:
                    targets.append((f"{name}: delaunay with {k} thread(s) {goal} "
                                    f"({peer}: build + copy out)", times[k] <= slack * total,
                                    f"{times[k] / total:.3f}x"))
        if scipy_spatial is not None and not surface and n <= args.scipy_delaunay_max:
            st, _ = best_of(lambda: scipy_spatial.Delaunay(p), 1)
            best = min(times.values())
            record(name, n, "scipy.spatial.Delaunay", st,
                   scipy_over_shapequery=f"{st / best:.1f}x",
                   scipy_over_shapequery_1_thread=f"{st / seq_t:.1f}x")
            if n >= 1_000_000:
                targets.append((f"{name}: delaunay >= 5x faster than scipy", st / best >= 5,
                                f"{st / best:.1f}x (1 thread: {st / seq_t:.1f}x)"))
        else:
            why = ("not requested or not installed" if scipy_spatial is None
                   else "surface samples (qhull takes many minutes)" if surface
                   else f"n > {int(args.scipy_delaunay_max):,} (qhull would take minutes)")
            record(name, n, "scipy.spatial.Delaunay", None, note=f"({why})")
        if n <= args.voronoi_max:
            vt, v = best_of(lambda: sq.voronoi(p), args.repeat)
            record(name, n, "shapequery voronoi", vt, ridges=len(v.ridge_points),
                   MB=round(v.nbytes / 1e6, 1))
            del v
        if scipy_spatial is not None and not surface and n <= args.scipy_voronoi_max:
            st, _ = best_of(lambda: scipy_spatial.Voronoi(p), 1)
            record(name, n, "scipy.spatial.Voronoi", st, scipy_over_shapequery=f"{st / vt:.1f}x")
        else:
            record(name, n, "scipy.spatial.Voronoi", None,
                   note=f"(n > {int(args.scipy_voronoi_max):,} or surface: minutes in qhull)")
        if n <= 100_000:
            lo, hi = p.min(0), p.max(0)
            ct, c = best_of(lambda: sq.voronoi(p, bounds=(lo, hi)), args.repeat)
            record(name, n, "shapequery voronoi, cells clipped to the box", ct,
                   volumes=f"{c.cells.volumes.sum():.12g}/{np.prod(hi - lo):.12g}",
                   MB=round(c.nbytes / 1e6, 1))
            del c
        w = weights_for(p)
        rt1, r = best_of(lambda: sq.regular_triangulation(p, w, threads=1), args.repeat)
        record(name, n, "shapequery regular_triangulation, 1 thread", rt1,
               hidden=len(r.hidden), MB=round(r.nbytes / 1e6, 1))
        del r
        rtimes = {1: rt1}
        for k in threads:
            rk, _ = best_of(lambda k=k: sq.regular_triangulation(p, w, threads=k), args.repeat)
            rtimes[k] = rk
            record(name, n, f"shapequery regular_triangulation, {k} threads", rk,
                   speedup=f"{rt1 / rk:.2f}x")
        if raw is not None:
            for k in [1, *threads]:
                r2 = run_raw(raw, "regular", p, w, k, args.repeat)
                if r2 is None:
                    continue
                total = r2["build"] + r2["copy_out"]
                record(name, n, f"raw CGAL regular, {k} thread{'s' if k > 1 else ''}", total,
                       shapequery_over_raw=f"{rtimes[k] / total:.3f}")
        if geogram is not None:  # BPOW is sequential
            g = run_raw(geogram, "regular", p, w, 1, args.repeat)
            if g is not None:
                total = g["build"] + g["copy_out"]
                record(name, n, "geogram BPOW regular, 1 thread", total,
                       build=f"{g['build']:.3f}", shapequery_over_geogram=f"{rt1 / total:.3f}")
                if n >= 1_000_000:
                    targets.append((f"{name}: regular_triangulation with 1 thread at least as "
                                    f"fast as geogram BPOW", rt1 <= total, f"{rt1 / total:.3f}x"))
        for k in threads:
            targets.append((f"{name}: parallel delaunay speed-up with {k} threads (reported)",
                            None, f"{times[1] / times[k]:.2f}x"))
        print()
        del p

    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"peak resident memory of this process: {peak:.0f} MB; load at end: {loadavg()}\n")
    print("Targets")
    failed = 0
    for label, ok, figure in targets:
        status = "INFO" if ok is None else ("PASS" if ok else "FAIL")
        failed += ok is False
        print(f"  {status}  {label}: {figure}")
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps({
            "rows": rows,
            "targets": [{"label": a, "ok": b, "figure": c} for a, b, c in targets],
            "machine": {**machine_facts(), "python": platform.python_version()},
            "peak_rss_mb": peak,
        }, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
