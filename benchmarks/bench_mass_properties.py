#!/usr/bin/env python
"""Benchmark mass_properties, contains, centroid and winding_number against trimesh and libigl.

    python benchmarks/bench_mass_properties.py [--mesh PATH | --icosphere N] [--shuffle] [--subdivide N]
        [--points N] [--repeat N] [--peer-repeat N] [--contains-repeat N] [--json OUT]

On the same arrays in one process: ``sq.mass_properties`` (with each closure check)
against ``trimesh.Trimesh(...).mass_properties`` and ``igl.moments``, plus the streaming
floor (``V.sum() + F.sum()``); ``sq.contains`` on ``--points`` random points of the
bounding box against ``trimesh.Trimesh(...).contains`` and
``igl.fast_winding_number(...) > 0.5``; ``sq.centroid`` (each method) against trimesh's
``center_mass`` and ``sq.winding_number`` against ``igl.fast_winding_number``. Prints the answers' agreement, a table with the
peer/shapequery ratios and PASS/FAIL lines for the targets. See benchmarks/README.md.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import loadavg, machine_line, working_set_line  # noqa: E402
from bench_mesh_queries import (  # noqa: E402  (the shared timing and reporting helpers)
    git_info,
    import_peers,
    load_mesh,
    machine_info,
    measure_interleaved,
    shared_mesh,
    versions,
)

PEERS = ("trimesh", "igl")
MASS_TARGETS = [  # (label, shapequery key, peer key, minimum speed-up)
    ("mass_properties (default closure='manifold') >= 50x trimesh", "sq[manifold]", "trimesh", 50.0),
    ("mass_properties (closure='cycle') >= 50x trimesh", "sq[cycle]", "trimesh", 50.0),
]
FLOOR_TARGETS = [  # (label, shapequery key, maximum multiple of the floor)
    ("mass_properties (closure='manifold') within 5x of the streaming floor", "sq[manifold]", 5.0),
    ("mass_properties (closure='cycle') within 5x of the streaming floor", "sq[cycle]", 5.0),
]
CONTAINS_TARGET = ("contains >= 10x trimesh.contains", 10.0)


def ms(t) -> str:
    return f"{t.best * 1e3:10.1f}" + ("*" if t.cpu_per_wall > 1.25 else " ")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("--mesh", help="mesh file (default: derived/armadillo_sub2.ply from the "
                        "outside data, else a subdivided vendored mesh; see bench_mesh_queries)")
    parser.add_argument("--icosphere", type=int, help="use shapequery.primitives.icosphere(N)")
    parser.add_argument("--shuffle", action="store_true", help="the mesh's vertices in random order")
    parser.add_argument("--subdivide", type=int, default=0, metavar="N",
                        help="subdivide the mesh 1-to-4 N times first (a mesh larger than the L3)")
    parser.add_argument("--points", type=int, default=10**6, help="contains query points (1e6)")
    parser.add_argument("--repeat", type=int, default=5, help="timed runs of shapequery (best taken)")
    parser.add_argument("--peer-repeat", type=int, default=None, help="timed runs of the peers")
    parser.add_argument("--contains-repeat", type=int, default=1,
                        help="timed runs of each contains call (trimesh's takes long)")
    parser.add_argument("--peers", default=",".join(PEERS), help="subset of trimesh,igl")
    parser.add_argument("--json", help="write every timing and check here")
    parser.add_argument("--strict", action="store_true", help="exit 1 if a target fails")
    args = parser.parse_args(argv)

    import shapequery as sq

    load_start = loadavg()
    mesh, name, loader = load_mesh(args.mesh, args.icosphere, args.shuffle, args.subdivide)
    mesh = shared_mesh(mesh)
    V, F = np.array(mesh.vertices), np.array(mesh.triangles)  # writable copies for the peers
    peers = import_peers([p for p in args.peers.split(",") if p])
    tm = peers.get("trimesh") if not isinstance(peers.get("trimesh"), str) else None
    igl = peers.get("igl") if not isinstance(peers.get("igl"), str) else None
    for p in PEERS:
        if isinstance(peers.get(p), str):
            print(f"{p}: {peers[p]}")
    print(f"mesh: {name} ({loader}): {mesh.n_vertices} vertices, {mesh.n_faces} faces")
    print(f"machine: {machine_line()}; load average at start: {load_start}")
    print(working_set_line(mesh.n_vertices, mesh.n_faces))
    peer_repeat = args.peer_repeat or args.repeat

    # ------------------------------------------------------------------ mass properties
    Vr, Fr = mesh.vertices, mesh.triangles
    calls = {
        "floor": (lambda _: Vr.sum() + Fr.sum(), None),
        "sq[manifold]": (lambda _: sq.mass_properties(mesh), None),
        "sq[cycle]": (lambda _: sq.mass_properties(mesh, closure="cycle"), None),
        "sq[none]": (lambda _: sq.mass_properties(mesh, closure="none"), None),
        "sq.topology": (lambda _: sq.topology(mesh), None),
    }
    repeats = {}
    if tm is not None:
        calls["trimesh"] = (
            lambda t: t.mass_properties,
            lambda: tm.Trimesh(V, F, process=False),
        )
        repeats["trimesh"] = peer_repeat
    if igl is not None:
        calls["igl"] = (lambda _: igl.moments(V, F), None)
        repeats["igl"] = peer_repeat
    mass = measure_interleaved(calls, args.repeat, repeats)

    ours = mass["sq[manifold]"].result
    checks = []
    if tm is not None:
        mp = mass["trimesh"].result
        checks.append(("volume vs trimesh", abs(ours.volume - mp["volume"]) / ours.volume))
        checks.append(("center_of_mass vs trimesh",
                       float(np.abs(ours.center_of_mass - mp["center_mass"]).max())))
        checks.append(("inertia vs trimesh (relative)",
                       float(np.abs(ours.inertia - mp["inertia"]).max() / np.abs(ours.inertia).max())))
    if igl is not None:
        m0, m1, m2 = mass["igl"].result
        checks.append(("volume vs igl.moments", abs(ours.volume - m0) / ours.volume))
        checks.append(("center_of_mass vs igl.moments", float(np.abs(ours.center_of_mass - m1 / m0).max())))
        checks.append(("inertia vs igl.moments (relative)",
                       float(np.abs(ours.inertia - m2).max() / np.abs(ours.inertia).max())))

    floor = mass["floor"].best
    print("\nmass_properties                       best ms   /floor  trimesh/x  igl/x")
    for key in ("floor", "sq[manifold]", "sq[cycle]", "sq[none]", "sq.topology", "trimesh", "igl"):
        if key not in mass:
            continue
        t = mass[key]
        line = f"  {key:<34} {ms(t)} {t.best / floor:7.1f}"
        if key.startswith("sq"):
            for peer in ("trimesh", "igl"):
                line += f" {mass[peer].best / t.best:9.1f}" if peer in mass else "         -"
        print(line)
    print("  (* = more than one core busy; /floor = multiple of one numpy pass over V and F)")
    print("  sq[cycle] and sq[none] run the fused edge fingerprint only; sq[manifold] adds the "
          "duplicate-edge scan\n  (the directed edges bucketed by source block during the integration, "
          "each block checked in cache;\n  sq.topology, for scale, makes the exact count)")

    # ------------------------------------------------------------------ contains
    rng = np.random.default_rng(0)
    lo, hi = Vr.min(0), Vr.max(0)
    P = lo + (hi - lo) * rng.random((args.points, 3))
    ccalls = {"sq.contains": (lambda _: sq.contains(mesh, P), None)}
    crepeats = {"sq.contains": args.contains_repeat}
    if tm is not None:
        ccalls["trimesh.contains"] = (lambda t: t.contains(P), lambda: tm.Trimesh(V, F, process=False))
        crepeats["trimesh.contains"] = args.contains_repeat
    if igl is not None:
        ccalls["igl.fast_winding_number"] = (lambda _: igl.fast_winding_number(V, F, P) > 0.5, None)
        crepeats["igl.fast_winding_number"] = args.contains_repeat
    cont = measure_interleaved(ccalls, args.contains_repeat, crepeats, warmup=0)
    inside = cont["sq.contains"].result
    for key in ("trimesh.contains", "igl.fast_winding_number"):
        if key in cont:
            differ = int(np.count_nonzero(cont[key].result != inside))
            checks.append((f"contains vs {key}: points that differ (of {args.points})", differ))
    engine = ""
    if tm is not None:
        engine = " (embree)" if getattr(tm.ray, "has_embree", False) else " (rtree, no embree)"
    print(f"\ncontains, {args.points} random points in the bounding box ({inside.mean():.3f} inside)")
    base = cont["sq.contains"].best
    for key, t in cont.items():
        label = key + (engine if key == "trimesh.contains" else "")
        print(f"  {label:<40} {t.best:9.2f} s{'*' if t.cpu_per_wall > 1.25 else ' '}"
              f" {t.best / base:8.1f}x shapequery's time")

    # ------------------------------------------------------------------ centroid, winding_number
    # the lecture's centroid methods against trimesh's centre of mass; winding numbers of
    # the first --points // 10 query points against libigl's fast winding number
    gcalls = {f"sq.centroid[{m}]": (lambda _, m=m: sq.centroid(mesh, method=m), None)
              for m in ("volume", "surface", "vertices", "monte_carlo")}
    if tm is not None:
        gcalls["trimesh center_mass"] = (lambda t: t.center_mass,
                                         lambda: tm.Trimesh(V, F, process=False))
    Pw = np.ascontiguousarray(P[: max(args.points // 10, 1)])
    gcalls["sq.winding_number"] = (lambda _: sq.winding_number(mesh, Pw), None)
    if igl is not None:
        gcalls["igl.fast_winding_number"] = (lambda _: igl.fast_winding_number(V, F, Pw), None)
    gen = measure_interleaved(gcalls, args.repeat, {k: peer_repeat for k in gcalls
                                                    if not k.startswith("sq")})
    if tm is not None:
        checks.append(("centroid (volume) vs trimesh center_mass", float(np.abs(
            gen["sq.centroid[volume]"].result.point - gen["trimesh center_mass"].result).max())))
    if igl is not None:
        checks.append(("winding_number vs igl.fast_winding_number (max abs)", float(np.abs(
            gen["sq.winding_number"].result - gen["igl.fast_winding_number"].result).max())))
    print(f"\ncentroid and winding_number ({len(Pw)} points)   best ms")
    for key, t in gen.items():
        print(f"  {key:<40} {ms(t)}")

    print("\nagreement")
    for label, value in checks:
        print(f"  {label:<60} {value:.3g}")

    results = []
    print("\ntargets")
    for label, key, peer, minimum in MASS_TARGETS:
        if peer in mass:
            ratio = mass[peer].best / mass[key].best
            results.append((label, ratio, ratio >= minimum))
    for label, key, maximum in FLOOR_TARGETS:
        ratio = mass[key].best / floor
        results.append((label, ratio, ratio <= maximum))
    if "trimesh.contains" in cont:
        ratio = cont["trimesh.contains"].best / base
        results.append((CONTAINS_TARGET[0], ratio, ratio >= CONTAINS_TARGET[1]))
    for label, ratio, ok in results:
        print(f"  {'PASS' if ok else 'FAIL'}  {label}: {ratio:.1f}")
    load_end = loadavg()
    print(f"\nload average at end: {load_end}")

    if args.json:
        out = {
            "mesh": {"name": name, "vertices": mesh.n_vertices, "faces": mesh.n_faces},
            "points": args.points,
            "mass_properties": {k: t.as_json() for k, t in mass.items()},
            "contains": {k: t.as_json() for k, t in cont.items()},
            "centroid_winding_number": {k: t.as_json() for k, t in gen.items()},
            "checks": {label: value for label, value in checks},
            "targets": [{"target": l, "value": r, "pass": ok} for l, r, ok in results],
            "load": [load_start, load_end],
            "machine": machine_info(),
            "versions": versions(peers),
            "git": git_info(),
            "time": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        }
        os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
        with open(args.json, "w") as fh:
            json.dump(out, fh, indent=1, default=float)
    return 1 if args.strict and not all(ok for _, _, ok in results) else 0


# --------------------------------------------------------------------------- pytest-benchmark
# pytest benchmarks/bench_mass_properties.py --benchmark-only --benchmark-group-by=group
# (mesh from SHAPEQUERY_BENCH_MESH / SHAPEQUERY_BENCH_ICOSPHERE as in bench_mesh_queries.py;
# SHAPEQUERY_BENCH_POINTS query points for contains, default 100000)

try:
    import pytest
except ImportError:  # script mode without pytest installed
    pytest = None

if pytest is not None:

    @pytest.fixture(scope="module")
    def bench_inputs():
        pytest.importorskip("pytest_benchmark")
        ico = os.environ.get("SHAPEQUERY_BENCH_ICOSPHERE")
        mesh, _, _ = load_mesh(os.environ.get("SHAPEQUERY_BENCH_MESH"), int(ico) if ico else None,
                               os.environ.get("SHAPEQUERY_BENCH_SHUFFLE") == "1",
                               int(os.environ.get("SHAPEQUERY_BENCH_SUBDIVIDE", "0")))
        mesh = shared_mesh(mesh)
        V, F = np.array(mesh.vertices), np.array(mesh.triangles)
        n = int(os.environ.get("SHAPEQUERY_BENCH_POINTS", "100000"))
        lo, hi = V.min(0), V.max(0)
        P = lo + (hi - lo) * np.random.default_rng(0).random((n, 3))
        return mesh, V, F, P, import_peers(set(PEERS))

    @pytest.mark.parametrize("library", ("manifold", "cycle", "none", "trimesh", "igl"))
    def test_mass_properties(benchmark, bench_inputs, library):
        import shapequery as sq

        mesh, V, F, _, peers = bench_inputs
        benchmark.group = "mass_properties"
        if library in ("manifold", "cycle", "none"):
            benchmark(sq.mass_properties, mesh, closure=library)
        elif isinstance(peers.get(library), str):
            pytest.skip(peers[library])
        elif library == "trimesh":
            tm = peers["trimesh"]
            benchmark.pedantic(lambda t: t.mass_properties,
                               setup=lambda: ((tm.Trimesh(V, F, process=False),), {}),
                               rounds=5, iterations=1, warmup_rounds=1)
        else:
            benchmark(peers["igl"].moments, V, F)

    @pytest.mark.parametrize("library", ("shapequery", "trimesh", "igl"))
    def test_contains(benchmark, bench_inputs, library):
        import shapequery as sq

        mesh, V, F, P, peers = bench_inputs
        benchmark.group = "contains"
        if library == "shapequery":
            benchmark(sq.contains, mesh, P)
        elif isinstance(peers.get(library), str):
            pytest.skip(peers[library])
        elif library == "trimesh":
            tm = peers["trimesh"]
            benchmark.pedantic(lambda t: t.contains(P),
                               setup=lambda: ((tm.Trimesh(V, F, process=False),), {}),
                               rounds=3, iterations=1)
        else:
            benchmark.pedantic(peers["igl"].fast_winding_number, args=(V, F, P), rounds=3, iterations=1)


if __name__ == "__main__":
    sys.exit(main())
