#!/usr/bin/env python
"""Benchmark the whole medial-axis pipeline against powercrust and the triangulation.

    python benchmarks/bench_medial_axis.py [--sizes 1e4,1e5,1e6] [--shapes torus,armadillo]
                                           [--powercrust PATH] [--json OUT]

For every shape and size, on the same samples in the same run, each in a subprocess of
its own (so that its peak RSS is its own, read from ``wait4``):

* ``delaunay``: ``sq.delaunay`` of the samples alone, the floor;
* ``pipeline``: ``sq.medial_axis`` (poles, power-crust labels + crust + power shape,
  inner balls, dual shape, M_I), with the time of every stage; then, on its inner balls,
  ``sq.dual_shape`` and ``sq.union_medial_axis`` back to back (their ratio: M_I's target
  is within 2x of the dual shape);
* ``powercrust``: Amenta's powercrust 1.2 (the kubkon/powercrust port, built by you
  outside the repository: ``gcc -O2 -fcommon src/*.c -o powercrust -lm``), run as
  ``powercrust -m 1000000 -s SEED -i samples.pts`` under ``ulimit -s unlimited`` in a
  scratch folder (it writes fixed-name files), with an address-space limit
  (``--powercrust-memory``) so that it fails instead of exhausting the machine.
  Skipped with a message when ``--powercrust`` is not given or not executable.

Shapes: ``torus`` (area-uniform samples of a torus, R = 1, r = 0.35) and the surfaces
of data meshes (``armadillo``, ``bunny`` from $SHAPEQUERY_TEST_DATA, default
../shared/data/meshes; ``fixed_top``, vendored in tests/data/meshes, stands in for
those that are absent), sampled with
``sq.sample_surface``; every shape is scaled to a bounding-box diagonal of 2 and gets
Gaussian noise of 1e-5 (exactly cospherical or coplanar samples force CGAL's exact
arithmetic; powercrust rounds to a 1e-6 grid anyway).

Prints a table of wall times, peak memory and ratios, and PASS/FAIL for the targets:
poles within 1.3x of the Delaunay floor; M_I within 2x of the dual shape on the same
balls; the pipeline at least 5x faster than powercrust
with at most a quarter of its memory; 10^6 real-surface samples under 8 GB.
Timings are noisy on a loaded machine: the load average is printed with every run.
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
import time
from pathlib import Path
from typing import Any

import numpy as np
from _common import loadavg, machine_facts, machine_line  # benchmarks/ is on sys.path
from _samples import DATA, VENDORED, find_mesh

REPO = Path(__file__).resolve().parent.parent
MESHES = {"armadillo": "libigl/armadillo.obj", "bunny": "libigl/bunny.off",
          "fixed_top": "trimesh/fixed_top.ply"}
STAND_IN = "fixed_top"  # vendored: a clone alone has it


def torus_samples(n: int, rng: np.random.Generator, major: float = 1.0,
                  minor: float = 0.35) -> np.ndarray:
    """Area-uniform samples of a torus (rejection on the minor angle)."""
    out, count = [], 0
    while count < n:
        u = rng.random(2 * n) * 2 * np.pi
        v = rng.random(2 * n) * 2 * np.pi
        keep = rng.random(2 * n) < (major + minor * np.cos(v)) / (major + minor)
        u, v = u[keep], v[keep]
        ring = major + minor * np.cos(v)
        out.append(np.column_stack([ring * np.cos(u), ring * np.sin(u), minor * np.sin(v)]))
        count += len(u)
    return np.concatenate(out)[:n]


def samples(shape: str, n: int, seed: int) -> np.ndarray:
    import shapequery as sq

    rng = np.random.default_rng(seed)
    if shape == "torus":
        p = torus_samples(n, rng)
    else:
        mesh = sq.load(find_mesh(MESHES[shape]))
        p = sq.sample_surface(mesh, n, seed=seed).points
    lo, hi = p.min(axis=0), p.max(axis=0)
    p = (p - (lo + hi) / 2) * (2 / np.linalg.norm(hi - lo))
    return np.ascontiguousarray(p + rng.normal(scale=1e-5, size=p.shape))


# ----------------------------------------------------------------------- subprocesses


def worker(mode: str, path: str, threads: int | None) -> None:
    """Runs in the child: one measurement, a JSON line on stdout."""
    import shapequery as sq

    points = np.load(path)
    start = time.perf_counter()
    out: dict[str, Any] = {}
    if mode == "delaunay":
        t = sq.delaunay(points, threads=threads)
        out["tetrahedra"] = int(t.n_simplices)
    else:
        ma = sq.medial_axis(points, threads=threads, union_axis=True)
        out["stages"] = ma.timings
        out["poles"] = len(ma.labels)
        out["inner"] = len(ma.inner_balls)
        out["unlabeled"] = ma.n_unlabeled
        topo = sq.topology(ma.crust)
        out["crust"] = {"faces": topo.faces, "closed": topo.is_closed, "genus": topo.genus}
        out["dual_chi"] = ma.dual_shape.euler_characteristic
        assert ma.union_medial_axis is not None
        out["axis_chi"] = ma.union_medial_axis.euler_characteristic
        b = ma.inner_balls
        begin = time.perf_counter()
        sq.dual_shape(b.centers, b.radii)
        middle = time.perf_counter()
        sq.union_medial_axis(b.centers, b.radii)
        out["dual_vs_axis"] = [middle - begin, time.perf_counter() - middle]
    out["seconds"] = time.perf_counter() - start - sum(out.get("dual_vs_axis", [0.0]))
    print(json.dumps(out))


def run_child(argv: list[str], cwd: str | None = None, limit_bytes: int | None = None,
              timeout: float | None = None) -> tuple[int, float, float, float, str]:
    """(exit status, wall s, cpu s, peak RSS bytes, stdout) of a child process."""

    def limits() -> None:
        resource.setrlimit(resource.RLIMIT_STACK, (resource.RLIM_INFINITY, resource.RLIM_INFINITY))
        if limit_bytes:
            resource.setrlimit(resource.RLIMIT_AS, (limit_bytes, limit_bytes))

    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        child = subprocess.Popen(argv, cwd=cwd, stdout=out, stderr=err, preexec_fn=limits)
        deadline = None if timeout is None else start + timeout
        while True:
            pid, status, usage = os.wait4(child.pid, os.WNOHANG)
            if pid:
                break
            if deadline is not None and time.perf_counter() > deadline:
                child.kill()
                pid, status, usage = os.wait4(child.pid, 0)
                status = -9
                break
            time.sleep(0.02)
        wall = time.perf_counter() - start
        child.returncode = 0  # reaped by wait4
        out.seek(0)
        text = out.read().decode(errors="replace")
        if status not in (0, -9) and os.WIFEXITED(status):
            status = os.WEXITSTATUS(status)
        elif status not in (0, -9) and os.WIFSIGNALED(status):
            status = -os.WTERMSIG(status)
        if status != 0:
            err.seek(0)
            tail = err.read().decode(errors="replace")[-300:]
            text += tail
    return status, wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss * 1024.0, text


def run_ours(mode: str, path: str, threads: int | None) -> dict[str, Any]:
    argv = [sys.executable, __file__, "--worker", mode, "--points", path]
    if threads:
        argv += ["--threads", str(threads)]
    status, wall, cpu, rss, text = run_child(argv)
    if status != 0:
        return {"error": f"exit {status}: {text.strip()[-200:]}"}
    result = json.loads(text.strip().splitlines()[-1])
    result.update(wall=wall, cpu=cpu, rss=rss)
    return result


def run_powercrust(exe: str, points: np.ndarray, seed: int, limit: int,
                   timeout: float) -> dict[str, Any]:
    folder = tempfile.mkdtemp(prefix="bench_powercrust_")
    try:
        np.savetxt(os.path.join(folder, "samples.pts"), points, fmt="%.7f")
        status, wall, cpu, rss, _ = run_child(
            [exe, "-m", "1000000", "-s", str(seed), "-i", "samples.pts"], cwd=folder,
            limit_bytes=limit, timeout=timeout)
        if status != 0:
            why = "timed out" if status == -9 else f"failed (status {status}; memory limit?)"
            return {"error": why, "wall": wall, "cpu": cpu, "rss": rss}
        # poleinfo: "poles faces", then x y z r^2 label d per pole (label 2 = inner), then
        # the power shape's faces
        info = os.path.join(folder, "poleinfo")
        with open(info) as f:
            n_poles = int(f.readline().split()[0])
        labels = np.loadtxt(info, skiprows=1, usecols=4, max_rows=n_poles, ndmin=1)
        with open(os.path.join(folder, "pc.off")) as f:
            f.readline()
            faces = int(f.readline().split()[1])
        return {"wall": wall, "cpu": cpu, "rss": rss, "inner": int((labels == 2).sum()),
                "crust_faces": faces}
    finally:
        shutil.rmtree(folder, ignore_errors=True)


# ----------------------------------------------------------------------------- main


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", default="1e4,1e5,1e6", help="sample counts")
    ap.add_argument("--shapes", default="torus,armadillo", help="torus and/or " + ", ".join(MESHES))
    ap.add_argument("--powercrust", help="the powercrust executable (skipped if absent)")
    ap.add_argument("--powercrust-max", type=float, default=1e6,
                    help="largest size given to powercrust")
    ap.add_argument("--powercrust-memory", type=float, default=16,
                    help="powercrust's address-space limit in GB")
    ap.add_argument("--powercrust-timeout", type=float, default=1800)
    ap.add_argument("--threads", type=int, default=None, help="our worker threads (default all)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--json", help="write all figures here")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    ap.add_argument("--points", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        worker(args.worker, args.points, args.threads)
        return 0

    exe = args.powercrust
    if exe and not (os.path.isfile(exe) and os.access(exe, os.X_OK)):
        print(f"powercrust: {exe} is not an executable; skipped")
        exe = None
    elif not exe:
        print("powercrust: not given (--powercrust PATH); skipped")
    shapes: list[str] = []
    for shape in args.shapes.split(","):
        if shape != "torus" and shape not in MESHES:
            print(f"{shape}: unknown shape; skipped")
            continue
        if shape != "torus" and find_mesh(MESHES[shape]) is None:
            print(f"{shape}: data mesh not found under {VENDORED} or {DATA}; "
                  f"sampling {STAND_IN} instead")
            shape = STAND_IN
        if shape not in shapes:
            shapes.append(shape)
    sizes = [int(float(s)) for s in args.sizes.split(",") if s]
    print(f"machine: {machine_line()}; python {platform.python_version()}")
    records: list[dict[str, Any]] = []
    folder = tempfile.mkdtemp(prefix="bench_medial_")
    try:
        for shape in shapes:
            for n in sizes:
                points = samples(shape, n, args.seed)
                path = os.path.join(folder, f"{shape}_{n}.npy")
                np.save(path, points)
                rec: dict[str, Any] = {"shape": shape, "n": n, "load_before": loadavg()}
                rec["delaunay"] = run_ours("delaunay", path, args.threads)
                rec["pipeline"] = run_ours("pipeline", path, args.threads)
                if exe and n <= args.powercrust_max:
                    rec["powercrust"] = run_powercrust(
                        exe, points, args.seed, int(args.powercrust_memory * 2**30),
                        args.powercrust_timeout)
                rec["load_after"] = loadavg()
                records.append(rec)
                report(rec)
                os.unlink(path)
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    summary(records)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"machine": machine_facts(), "records": records}, f, indent=1)
    return 0


def report(rec: dict[str, Any]) -> None:
    gb = 2.0**30
    print(f"\n{rec['shape']}, {rec['n']} samples (load {rec['load_before']} -> {rec['load_after']})")
    d, p = rec["delaunay"], rec["pipeline"]
    for name, r in (("delaunay (floor)", d), ("pipeline", p), ("powercrust", rec.get("powercrust"))):
        if r is None:
            continue
        if "error" in r and "seconds" not in r and "inner" not in r:
            print(f"  {name:<18} {r['error']}" + (f" after {r['wall']:.1f} s, peak "
                  f"{r['rss'] / gb:.2f} GB" if "wall" in r else ""))
            continue
        inside = r.get("seconds", r["wall"])
        print(f"  {name:<18} {inside:9.3f} s (process wall {r['wall']:.3f} s, cpu "
              f"{r['cpu']:.2f} s)  peak RSS {r['rss'] / gb:6.3f} GB")
    if "stages" in p:
        for stage, seconds in p["stages"].items():
            extra = f"   {seconds / d['seconds']:.2f}x delaunay" if stage == "poles" and "seconds" in d else ""
            print(f"    {stage:<16} {seconds:9.3f} s{extra}")
        print(f"    poles {p['poles']}, inner {p['inner']}, unlabeled {p['unlabeled']}; crust "
              f"{p['crust']['faces']} faces, closed {p['crust']['closed']}, genus "
              f"{p['crust']['genus']}; dual shape chi {p['dual_chi']}; M_I chi {p['axis_chi']}")
        dual, axis = p["dual_vs_axis"]
        print(f"    same balls, back to back: dual_shape {dual:.3f} s, union_medial_axis "
              f"{axis:.3f} s, ratio {axis / dual:.2f}x")
    pc = rec.get("powercrust")
    if pc and "inner" in pc and "seconds" in p:
        print(f"    powercrust: inner poles {pc['inner']}, crust faces {pc['crust_faces']}")
        print(f"  ratio powercrust / pipeline: time {pc['wall'] / p['wall']:.1f}x (process wall), "
              f"{pc['cpu'] / p['cpu']:.1f}x (process cpu), memory {pc['rss'] / p['rss']:.1f}x")


def summary(records: list[dict[str, Any]]) -> None:
    print("\nTargets")
    for rec in records:
        d, p, pc = rec["delaunay"], rec["pipeline"], rec.get("powercrust")
        tag = f"{rec['shape']} {rec['n']}"
        if "stages" in p and "seconds" in d:
            ratio = p["stages"]["poles"] / d["seconds"]
            print(f"  {'PASS' if ratio <= 1.3 else 'FAIL'} poles within 1.3x of delaunay ({tag}): {ratio:.2f}x")
            dual, axis = p["dual_vs_axis"]
            print(f"  {'PASS' if axis <= 2 * dual else 'FAIL'} union_medial_axis within 2x of "
                  f"dual_shape ({tag}): {axis / dual:.2f}x")
        if "stages" in p and pc:
            if "inner" in pc:
                t, m = pc["wall"] / p["wall"], pc["rss"] / p["rss"]
                c = pc["cpu"] / p["cpu"]
                print(f"  {'PASS' if t >= 5 else 'FAIL'} pipeline >= 5x faster than powercrust ({tag}): "
                      f"{t:.1f}x wall ({c:.1f}x cpu)")
                print(f"  {'PASS' if m >= 4 else 'FAIL'} pipeline <= 1/4 of powercrust's memory ({tag}): {1 / m:.3f}")
            else:
                print(f"  PASS pipeline finished where powercrust {pc['error']} ({tag})")
        if rec["shape"] != "torus" and rec["n"] >= 10**6 and "rss" in p:
            gb = p["rss"] / 2**30
            print(f"  {'PASS' if gb < 8 and 'stages' in p else 'FAIL'} 10^6 real-surface samples under 8 GB ({tag}): {gb:.2f} GB")


if __name__ == "__main__":
    sys.exit(main())
