#!/usr/bin/env python
"""Benchmark shapequery's mesh queries against trimesh, libigl and Open3D.

Script mode (the main use)::

    python benchmarks/bench_mesh_queries.py [--mesh PATH | --icosphere N] [--shuffle] [--subdivide N]
                                            [--repeat N] [--json OUT]

times every query on the same arrays in one process, takes the best of
``--repeat`` runs after one warm-up, prints a table (shapequery, each peer, the
peer/shapequery ratio and shapequery's multiple of the streaming floor), checks
that the answers agree where the definitions match, and ends with PASS/FAIL
lines for the performance targets. See benchmarks/README.md.

pytest-benchmark mode::

    pytest benchmarks/bench_mesh_queries.py --benchmark-only [--benchmark-group-by=group]

collects one benchmark per (query, library); the mesh comes from
``SHAPEQUERY_BENCH_MESH`` (a path) or ``SHAPEQUERY_BENCH_ICOSPHERE`` (a subdivision
level), else the default mesh below; ``SHAPEQUERY_BENCH_SHUFFLE=1`` shuffles its vertices
and ``SHAPEQUERY_BENCH_SUBDIVIDE=N`` subdivides it N times first.

The default mesh is derived/armadillo_sub2.ply (1,383,712 faces) from the outside data
(``$SHAPEQUERY_TEST_DATA``, default ../shared/data/meshes). On a clone alone its stand-in
is the vendored trimesh/fixed_top.ply subdivided 1-to-4 four times (1,221,632 faces), in
the vertex order subdivision gives; ``--shuffle`` puts the vertices in random order.
"""

from __future__ import annotations

import argparse
import gc
import importlib.metadata
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import l3_cache, loadavg, working_set_line  # noqa: E402
from _samples import find_mesh, shuffled, stand_in_mesh, subdivide  # noqa: E402

DEFAULT_MESH = "derived/armadillo_sub2.ply"  # relative to the mesh folder
REPO = Path(__file__).resolve().parent.parent
PEER_NAMES = ("trimesh", "igl", "open3d")
THREAD_VARS = ("OMP_NUM_THREADS", "IGL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")
EVICT_BYTES = 1 << 30  # streamed through the cache before the cold-floor reference
THREADED = 1.25  # CPU time / wall time above which a call is marked as multi-threaded

# Targets: (label, query key, peer, minimum peer/shapequery speed-up).
SPEEDUP_TARGETS = [
    ("angle-weighted vertex normals >= 10x trimesh", "vertex_normals[angle]", "trimesh", 10.0),
    ("angle-weighted vertex normals >= 3x libigl", "vertex_normals[angle]", "igl", 3.0),
    (
        "angle deficits (default boundary) >= 10x trimesh",
        "angle_deficits[gauss_bonnet]",
        "trimesh",
        10.0,
    ),
    ("angle deficits (default boundary) >= 3x libigl", "angle_deficits[gauss_bonnet]", "igl", 3.0),
    (
        "angle deficits (boundary='ignore') >= 10x trimesh",
        "angle_deficits[ignore]",
        "trimesh",
        10.0,
    ),
    ("angle deficits (boundary='ignore') >= 3x libigl", "angle_deficits[ignore]", "igl", 3.0),
    ("topology >= 5x trimesh euler_number", "topology", "trimesh", 5.0),
]
# (label, query key, maximum shapequery/floor ratio)
FLOOR_TARGETS = [
    ("area-weighted vertex normals within 3x of the streaming floor", "vertex_normals[area]", 3.0)
]


# --------------------------------------------------------------------------- timing


@dataclass
class Timing:
    best: float  # seconds
    median: float
    times: list
    cpu_per_wall: float  # process CPU time / wall time over the timed calls (>1: threads)
    result: Any = field(default=None, repr=False)

    def as_json(self) -> dict:
        return {
            "best_ms": self.best * 1e3,
            "median_ms": self.median * 1e3,
            "times_ms": [t * 1e3 for t in self.times],
            "cpu_per_wall": self.cpu_per_wall,
        }


def measure(
    fn: Callable[[Any], Any],
    setup: Callable[[], Any] | None = None,
    repeat: int = 5,
    warmup: int = 1,
) -> Timing:
    """Best of `repeat` timed calls fn(setup()) after `warmup` untimed ones; setup is not timed."""
    for _ in range(warmup):
        fn(setup() if setup else None)
    times, cpu, out = [], 0.0, None
    for _ in range(repeat):
        arg = setup() if setup else None
        out = None  # free the previous result outside the timed region
        gc_enabled = gc.isenabled()
        gc.disable()
        try:
            c0 = time.process_time()
            t0 = time.perf_counter()
            out = fn(arg)
            t1 = time.perf_counter()
            c1 = time.process_time()
        finally:
            if gc_enabled:
                gc.enable()
        times.append(t1 - t0)
        cpu += c1 - c0
        del arg
    wall = sum(times)
    return Timing(min(times), statistics.median(times), times, cpu / wall if wall > 0 else 1.0, out)


def measure_interleaved(
    calls: dict, repeat: int, repeats: dict | None = None, warmup: int = 1
) -> dict:
    """Like measure() for several calls, alternating them repetition by repetition so that a
    burst of load on a shared machine hits all of them rather than one.

    calls: name -> (fn, setup or None); repeats: name -> repetitions (default `repeat`).
    """
    repeats = {name: (repeats or {}).get(name, repeat) for name in calls}
    for fn, setup in calls.values():
        for _ in range(warmup):
            fn(setup() if setup else None)
    times = {name: [] for name in calls}
    cpu = dict.fromkeys(calls, 0.0)
    outs = dict.fromkeys(calls)
    for rep in range(max(repeats.values(), default=0)):
        for name, (fn, setup) in calls.items():
            if rep >= repeats[name]:
                continue
            arg = setup() if setup else None
            outs[name] = None  # free the previous result outside the timed region
            gc_enabled = gc.isenabled()
            gc.disable()
            try:
                c0 = time.process_time()
                t0 = time.perf_counter()
                out = fn(arg)
                t1 = time.perf_counter()
                c1 = time.process_time()
            finally:
                if gc_enabled:
                    gc.enable()
            outs[name] = out
            del out, arg
            times[name].append(t1 - t0)
            cpu[name] += c1 - c0
    result = {}
    for name, ts in times.items():
        wall = sum(ts)
        result[name] = Timing(
            min(ts), statistics.median(ts), ts, cpu[name] / wall if wall > 0 else 1.0, outs[name]
        )
    return result


def per_call_us(fn: Callable[[], Any], calls: int = 2000, repeat: int = 5) -> float:
    """Best-of-`repeat` mean time of one call, in microseconds, over `calls` back-to-back calls."""
    fn()
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(calls):
            fn()
        best = min(best, time.perf_counter() - t0)
    return best / calls * 1e6


# --------------------------------------------------------------------------- inputs


def load_mesh(path: str | None, icosphere: int | None, shuffle: bool = False,
              rounds: int = 0):
    """(sq.Mesh, description, loader): the file, the icosphere, or the default mesh (its
    stand-in where it is absent); subdivided 1-to-4 ``rounds`` times (a mesh larger than
    the L3); with ``shuffle``, its vertices then put in random order.
    shapequery.load reads the file when it can, else trimesh."""
    import shapequery as sq

    mesh, source, loader = _load_mesh(path, icosphere)
    if not shuffle and rounds == 0:
        return mesh, source, loader
    vertices, faces = np.asarray(mesh.vertices), np.asarray(mesh.triangles, dtype=np.int64)
    for _ in range(rounds):
        vertices, faces = subdivide(vertices, faces)
    if rounds:
        source += f", subdivided {rounds}x"
    if shuffle:
        vertices, faces = shuffled(vertices, faces)
        source += ", vertices shuffled"
    return sq.Mesh(vertices, faces), source, loader


def _load_mesh(path: str | None, icosphere: int | None):
    import shapequery as sq

    if icosphere is not None:
        return (
            sq.primitives.icosphere(icosphere),
            f"icosphere({icosphere})",
            "shapequery.primitives",
        )
    if path is None:
        found = find_mesh(DEFAULT_MESH)
        if found is None:
            mesh, source = stand_in_mesh()
            print(f"note: default mesh {DEFAULT_MESH} not found; using {source}")
            return mesh, source, "shapequery.load + benchmarks/_samples.subdivide"
        path = str(found)
    try:
        mesh = sq.as_mesh(sq.load(path))
        loader = "shapequery.load"
    except Exception as exc:  # io.py missing or not implemented, or a reader error
        import trimesh

        print(f"note: shapequery.load failed ({type(exc).__name__}: {exc}); loading with trimesh")
        tm = trimesh.load(path, process=False)
        mesh = sq.Mesh(np.asarray(tm.vertices), np.asarray(tm.faces))
        loader = "trimesh.load(process=False)"
    return mesh, str(path), loader


def import_peers(wanted) -> dict:
    """name -> module, or name -> 'skipped: reason'."""
    peers = {}
    for name in PEER_NAMES:
        if name not in wanted:
            peers[name] = "skipped: not requested"
            continue
        try:
            peers[name] = __import__(name)
        except Exception as exc:  # ImportError, or a missing shared library (OSError)
            peers[name] = f"skipped: {type(exc).__name__}: {exc}"
    return peers


def _version(dist: str) -> str:
    try:
        return importlib.metadata.version(dist)
    except importlib.metadata.PackageNotFoundError:
        return "not installed"


# --------------------------------------------------------------------------- cases


@dataclass
class PeerCall:
    call: str  # what is timed, for the report
    fn: Callable[[Any], Any]
    setup: Callable[[], Any] | None = None  # untimed, run before every call


@dataclass
class Case:
    key: str
    call: str
    sq: Callable[[Any], Any]
    core: Callable[[Any], Any] | None = None  # the raw shapequery._core call
    peers: dict = field(default_factory=dict)


NORMAL_WEIGHTINGS = ("uniform", "area", "area_per_vertex", "angle")
CASE_KEYS = [f"vertex_normals[{w}]" for w in NORMAL_WEIGHTINGS] + [
    "angle_deficits[gauss_bonnet]",
    "angle_deficits[ignore]",
    "topology",
    "face_normals",
    "face_areas",
    "vertex_areas[voronoi]",
    "gaussian_curvature[voronoi]",
]


def shared_mesh(mesh):
    """The mesh over fresh writable float64/int64 arrays (no copy inside sq.Mesh), so that
    shapequery and every peer read the very same memory."""
    import shapequery as sq

    return sq.Mesh(
        np.array(mesh.vertices, dtype=np.float64, order="C"),
        np.array(mesh.triangles, dtype=np.int64, order="C"),
    )


def _writable_base(view: np.ndarray) -> np.ndarray:
    base = view.base
    if (
        isinstance(base, np.ndarray)
        and base.flags.writeable
        and base.shape == view.shape
        and base.dtype == view.dtype
        and base.flags.c_contiguous
        and base.ctypes.data == view.ctypes.data
    ):
        return base
    return np.array(view)


def build_cases(mesh, peers: dict) -> list:
    """Every query: shapequery, its raw _core call and each peer, on the same arrays."""
    import shapequery as sq
    from shapequery import _core

    V, F = mesh.vertices, mesh.triangles  # read-only views of the mesh's arrays
    Vw, Fw = _writable_base(V), _writable_base(F)  # the same memory, writable (Open3D wants that)

    tm = peers.get("trimesh")
    igl = peers.get("igl")
    o3d = peers.get("open3d")
    tm = tm if not isinstance(tm, str) else None
    igl = igl if not isinstance(igl, str) else None
    o3d = o3d if not isinstance(o3d, str) else None

    def trimesh_attr(attr):
        # A fresh Trimesh per repetition (untimed): trimesh caches every property.
        return PeerCall(
            f"Trimesh(V, F, process=False).{attr}",
            lambda t: getattr(t, attr),
            lambda: tm.Trimesh(Vw, Fw, process=False),
        )

    if o3d is not None:
        F32 = Fw.astype(np.int32)

        def o3d_mesh():
            return o3d.geometry.TriangleMesh(
                o3d.utility.Vector3dVector(Vw), o3d.utility.Vector3iVector(F32)
            )

        def o3d_vertex_normals(m):
            m.compute_vertex_normals()
            return np.asarray(m.vertex_normals)

        def o3d_face_normals(m):
            m.compute_triangle_normals()
            return np.asarray(m.triangle_normals)

        def o3d_topology(m):
            return m.euler_poincare_characteristic(), m.is_edge_manifold()

    cases = []
    for w in NORMAL_WEIGHTINGS:
        enum = getattr(_core.NormalWeighting, w)
        c = Case(
            f"vertex_normals[{w}]",
            f"sq.vertex_normals(mesh, weighting={w!r})",
            lambda _, w=w: sq.vertex_normals(mesh, weighting=w),
            lambda _, e=enum: _core.vertex_normals(V, None, F, e),
        )
        if tm is not None and w == "angle":
            # trimesh.Trimesh.vertex_normals -> geometry.weighted_vertex_normals: corner-angle
            # weights (Thuerrner & Wuethrich 1998), through a scipy sparse matrix.
            c.peers["trimesh"] = trimesh_attr("vertex_normals")
        if igl is not None and w in ("uniform", "area", "angle"):
            e = getattr(igl, f"PER_VERTEX_NORMALS_WEIGHTING_TYPE_{w.upper()}")
            c.peers["igl"] = PeerCall(
                f"igl.per_vertex_normals(V, F, {w.upper()})",
                lambda _, e=e: igl.per_vertex_normals(Vw, Fw, e),
            )
        if o3d is not None and w == "area":
            # Open3D sums unnormalised triangle normals (= 2 * area * unit normal): area weighting.
            c.peers["open3d"] = PeerCall(
                "TriangleMesh.compute_vertex_normals()", o3d_vertex_normals, o3d_mesh
            )
        cases.append(c)

    for rule in ("gauss_bonnet", "ignore"):
        enum = getattr(_core.BoundaryRule, rule)
        call = (
            "sq.angle_deficits(mesh)"
            if rule == "gauss_bonnet"
            else "sq.angle_deficits(mesh, boundary='ignore')"
        )
        kwargs = {} if rule == "gauss_bonnet" else {"boundary": rule}
        c = Case(
            f"angle_deficits[{rule}]",
            call,
            lambda _, kw=kwargs: sq.angle_deficits(mesh, **kw),
            lambda _, e=enum: _core.angle_deficits(V, None, F, e),
        )
        if tm is not None:
            c.peers["trimesh"] = trimesh_attr("vertex_defects")
        if igl is not None:
            c.peers["igl"] = PeerCall(
                "igl.gaussian_curvature(V, F)", lambda _: igl.gaussian_curvature(Vw, Fw)
            )
        cases.append(c)

    c = Case(
        "topology",
        "sq.topology(mesh)",
        lambda _: sq.topology(mesh),
        lambda _: _core.topology(V, None, F),
    )
    if tm is not None:
        c.peers["trimesh"] = trimesh_attr("euler_number")
    if igl is not None and hasattr(igl, "euler_characteristic"):
        c.peers["igl"] = PeerCall(
            "igl.euler_characteristic(F)", lambda _: igl.euler_characteristic(Fw)
        )
    if o3d is not None:
        c.peers["open3d"] = PeerCall(
            "euler_poincare_characteristic() + is_edge_manifold()", o3d_topology, o3d_mesh
        )
    cases.append(c)

    c = Case(
        "face_normals",
        "sq.face_normals(mesh)",
        lambda _: sq.face_normals(mesh),
        lambda _: _core.face_normals(V, None, F),
    )
    if tm is not None:
        c.peers["trimesh"] = trimesh_attr("face_normals")
    if igl is not None:
        c.peers["igl"] = PeerCall(
            "igl.per_face_normals(V, F)", lambda _: igl.per_face_normals(Vw, Fw)
        )
    if o3d is not None:
        c.peers["open3d"] = PeerCall(
            "TriangleMesh.compute_triangle_normals()", o3d_face_normals, o3d_mesh
        )
    cases.append(c)

    c = Case(
        "face_areas",
        "sq.face_areas(mesh)",
        lambda _: sq.face_areas(mesh),
        lambda _: _core.face_areas(V, None, F),
    )
    if tm is not None:
        c.peers["trimesh"] = trimesh_attr("area_faces")
    if igl is not None:
        c.peers["igl"] = PeerCall(
            "igl.doublearea(V, F)  (twice the areas)", lambda _: igl.doublearea(Vw, Fw)
        )
    cases.append(c)

    # no peer: libigl's and trimesh's "gaussian curvature" are the angle deficits above
    voronoi, gauss_bonnet = _core.VertexArea.voronoi, _core.BoundaryRule.gauss_bonnet
    cases.append(Case(
        "vertex_areas[voronoi]",
        "sq.vertex_areas(mesh)",
        lambda _: sq.vertex_areas(mesh),
        lambda _: _core.vertex_areas(V, None, F, voronoi),
    ))
    cases.append(Case(
        "gaussian_curvature[voronoi]",
        "sq.gaussian_curvature(mesh)",
        lambda _: sq.gaussian_curvature(mesh),
        lambda _: _core.gaussian_curvature(V, None, F, voronoi, gauss_bonnet),
    ))
    assert [c.key for c in cases] == CASE_KEYS
    return cases


def floor_fn(mesh) -> Callable[[Any], Any]:
    """The streaming floor: one pass over the inputs, the memory-bound minimum of any query."""
    V, F = mesh.vertices, mesh.triangles
    return lambda _: V.sum() + F.sum()


def reference_fns(mesh) -> dict:
    """Informational lower bounds for producing an output: allocating and writing it once
    (a fresh array is page-faulted in on first touch, as every query's result is)."""
    n, m = mesh.n_vertices, mesh.n_faces
    return {
        "write (n, 3) float64 once": lambda _: np.ones((n, 3)),
        "write (m, 3) float64 once": lambda _: np.ones((m, 3)),
        "write (m,) float64 once": lambda _: np.ones(m),
    }


# --------------------------------------------------------------------------- agreement


def _max_abs(a, b) -> float:
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    if a.shape != b.shape:
        return math.inf
    d = np.abs(a - b)
    return float(np.nanmax(d)) if d.size else 0.0


def _bad_rows(a, b, tol) -> int:
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    if a.shape != b.shape:
        return -1
    d = np.abs(a - b)
    if d.ndim > 1:
        d = d.max(axis=1)
    return int(np.count_nonzero(~(d <= tol)))  # NaN counts as bad


def agreement(results: dict, mesh) -> list:
    """Compare shapequery's answers with the peers' where the definitions match."""
    rows = []

    def get(key, lib):
        t = results.get((key, lib))
        return None if t is None else t.result

    def add(what, key, lib, sq_val, peer_val, tol, transform=None):
        if sq_val is None or peer_val is None:
            return
        if transform is not None:
            peer_val = transform(peer_val)
        if np.isscalar(sq_val) or isinstance(sq_val, (int, float)):
            diff = abs(float(sq_val) - float(peer_val))
            rows.append(
                {
                    "check": what,
                    "query": key,
                    "peer": lib,
                    "max_abs_diff": diff,
                    "rows_over_tol": int(not diff <= tol),
                    "tol": tol,
                    "values": [float(sq_val), float(peer_val)],
                    "ok": bool(diff <= tol),
                }
            )
            return
        diff = _max_abs(sq_val, peer_val)
        bad = _bad_rows(sq_val, peer_val, tol)
        rows.append(
            {
                "check": what,
                "query": key,
                "peer": lib,
                "max_abs_diff": diff,
                "rows_over_tol": bad,
                "tol": tol,
                "ok": bool(diff <= tol),
            }
        )

    for w in ("uniform", "area", "angle"):
        key = f"vertex_normals[{w}]"
        for lib in ("igl", "trimesh", "open3d"):
            add(f"{w} vertex normals", key, lib, get(key, "shapequery"), get(key, lib), 1e-9)
    key = "angle_deficits[ignore]"
    add(
        "deficits (ignore) vs vertex_defects",
        key,
        "trimesh",
        get(key, "shapequery"),
        get(key, "trimesh"),
        1e-9,
    )
    add(
        "deficits (ignore) vs gaussian_curvature",
        key,
        "igl",
        get(key, "shapequery"),
        get(key, "igl"),
        1e-9,
    )
    gb = get("angle_deficits[gauss_bonnet]", "shapequery")
    topo = get("topology", "shapequery")
    if topo is not None:
        chi = topo.euler_characteristic
        add("euler characteristic", "topology", "trimesh", chi, get("topology", "trimesh"), 0)
        add("euler characteristic", "topology", "igl", chi, get("topology", "igl"), 0)
        add(
            "euler characteristic",
            "topology",
            "open3d",
            chi,
            get("topology", "open3d"),
            0,
            transform=lambda r: r[0],
        )
        add(
            "is_edge_manifold",
            "topology",
            "open3d",
            float(topo.is_edge_manifold),
            get("topology", "open3d"),
            0,
            transform=lambda r: float(r[1]),
        )
        if gb is not None:
            add(
                "sum(deficits) = 2 pi chi (Gauss-Bonnet)",
                "angle_deficits[gauss_bonnet]",
                "theorem",
                float(np.sum(gb)),
                2 * math.pi * chi,
                1e-6 * max(1, len(gb)),
            )
    ign = get("angle_deficits[ignore]", "shapequery")
    if gb is not None and ign is not None and topo is not None and topo.is_closed:
        add(
            "default vs 'ignore' deficits (closed mesh)",
            "angle_deficits[gauss_bonnet]",
            "shapequery[ignore]",
            gb,
            ign,
            1e-9,
        )
    for lib in ("trimesh", "igl", "open3d"):
        add(
            "face normals",
            "face_normals",
            lib,
            get("face_normals", "shapequery"),
            get("face_normals", lib),
            1e-9,
        )
    add(
        "face areas",
        "face_areas",
        "trimesh",
        get("face_areas", "shapequery"),
        get("face_areas", "trimesh"),
        1e-12 * _scale2(mesh),
    )
    add(
        "face areas (doublearea / 2)",
        "face_areas",
        "igl",
        get("face_areas", "shapequery"),
        get("face_areas", "igl"),
        1e-12 * _scale2(mesh),
        transform=lambda r: 0.5 * np.asarray(r),
    )
    return rows


def _scale2(mesh) -> float:
    v = mesh.vertices
    extent = float(np.max(v.max(axis=0) - v.min(axis=0))) if len(v) else 1.0
    return max(extent * extent, 1e-300)


# --------------------------------------------------------------------------- wrapper cost


def wrapper_overhead_tiny() -> list:
    """Per-call cost of the Python layer: sq.<query>(prebuilt Mesh) vs the raw _core call, on
    icosphere(1) (80 faces), where the call overhead, not the work, dominates."""
    import shapequery as sq

    tiny = sq.primitives.icosphere(1)
    rows = []
    for c in build_cases(tiny, {}):
        py = per_call_us(lambda c=c: c.sq(None))
        core = per_call_us(lambda c=c: c.core(None))
        rows.append({"query": c.key, "python_us": py, "core_us": core, "overhead_us": py - core})
    V, F = np.array(tiny.vertices), np.array(tiny.triangles)
    rows.append(
        {
            "query": "face_areas((V, F)) vs face_areas(mesh)  (Mesh built per call)",
            "python_us": per_call_us(lambda: sq.face_areas((V, F))),
            "core_us": per_call_us(lambda: sq.face_areas(tiny)),
        }
    )
    rows[-1]["overhead_us"] = rows[-1]["python_us"] - rows[-1]["core_us"]
    return rows


def validation_costs(mesh, repeat: int) -> list:
    """What validation and conversion cost on the benchmark mesh."""
    import shapequery as sq
    from shapequery import _core

    V, F = mesh.vertices, mesh.triangles
    Vc, Fc = np.array(V), np.array(F)
    V32, F32 = Vc.astype(np.float32), Fc.astype(np.int32)
    calls = {
        "_core.check_mesh(V, None, F)  (done inside every _core query)": lambda _: _core.check_mesh(
            V, None, F
        ),
        "sq.Mesh(V, F)  float64/int64: no copy, check_mesh": lambda _: sq.Mesh(Vc, Fc),
        "sq.Mesh(V32, F32)  float32/int32: converted, check_mesh": lambda _: sq.Mesh(V32, F32),
        "_core.face_areas(V, None, F)  raw core": lambda _: _core.face_areas(V, None, F),
        "sq.face_areas(mesh)  prebuilt Mesh": lambda _: sq.face_areas(mesh),
        "sq.face_areas((V, F))  Mesh built per call": lambda _: sq.face_areas((Vc, Fc)),
    }
    timings = measure_interleaved({k: (fn, None) for k, fn in calls.items()}, repeat)
    return [{"call": k, **t.as_json()} for k, t in timings.items()]


# --------------------------------------------------------------------------- environment


def machine_info() -> dict:
    info = {
        "platform": platform.platform(),
        "python": sys.version.split()[0],
        "cpu_count": os.cpu_count(),
    }
    try:
        info["affinity_cpus"] = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        pass
    try:
        text = Path("/proc/cpuinfo").read_text()
        fields = {}
        for line in text.splitlines():
            if ":" in line:
                k, v = (s.strip() for s in line.split(":", 1))
                fields.setdefault(k, v)
        info["cpu_model"] = fields.get("model name", "unknown")
        info["cpu_mhz"] = fields.get("cpu MHz")
        info["cache_size"] = fields.get("cache size")
        info["l3_cache"] = l3_cache()
        info["cores_per_socket"] = fields.get("cpu cores")
        flags = set(fields.get("flags", "").split())
        info["simd"] = [f for f in ("sse4_2", "avx", "avx2", "fma", "avx512f") if f in flags]
    except OSError:
        info["cpu_model"] = platform.processor() or "unknown"
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal"):
                info["mem_total"] = line.split(":", 1)[1].strip()
    except OSError:
        pass
    info["loadavg_start"] = loadavg()
    info["thread_env"] = {k: os.environ[k] for k in THREAD_VARS if k in os.environ}
    return info


def versions(peers: dict) -> dict:
    import shapequery as sq

    out = {
        "shapequery": f"{sq.__version__} ({Path(sq.__file__).parent})",
        "numpy": np.__version__,
        "scipy": _version("scipy"),
    }
    for name, dist in (("trimesh", "trimesh"), ("igl", "libigl"), ("open3d", "open3d")):
        mod = peers.get(name)
        out[dist] = _version(dist) if not isinstance(mod, str) else f"{_version(dist)} ({mod})"
    return out


def git_info() -> dict:
    def git(*args):
        try:
            return subprocess.run(
                ["git", "-C", str(REPO), *args],
                capture_output=True,
                text=True,
                timeout=10,
                check=True,
            ).stdout.strip()
        except Exception:
            return None

    status = git("status", "--porcelain")
    return {
        "repo": str(REPO),
        "commit": git("rev-parse", "HEAD"),
        "branch": git("rev-parse", "--abbrev-ref", "HEAD"),
        "dirty": None if status is None else bool(status),
    }


# --------------------------------------------------------------------------- report


def _ms(t: Timing | None) -> str:
    return "-" if t is None else f"{t.best * 1e3:.2f}"


def _ratio(x: float | None) -> str:
    return "-" if x is None else f"{x:.1f}x"


def print_table(cases, results, floor: Timing, n_faces: int, libs) -> None:
    head = ["query", "shapequery ms", "ns/face", "/floor"]
    for lib in libs:
        head += [f"{lib} ms", f"{lib}/sq"]
    rows = []
    threaded = []

    def cell(key, lib, t):
        if t is not None and t.cpu_per_wall > THREADED:
            threaded.append(f"{key}/{lib} ({t.cpu_per_wall:.2f})")
            return _ms(t) + "*"
        return _ms(t)

    for c in cases:
        s = results[(c.key, "shapequery")]
        r = [c.key, cell(c.key, "shapequery", s), f"{s.best * 1e9 / n_faces:.1f}"]
        r.append(_ratio(s.best / floor.best))
        for lib in libs:
            p = results.get((c.key, lib))
            r += [cell(c.key, lib, p), _ratio(None if p is None else p.best / s.best)]
        rows.append(r)
    rows.append(
        ["floor: V.sum() + F.sum()", _ms(floor), f"{floor.best * 1e9 / n_faces:.1f}", "1.0x"]
        + ["", ""] * len(libs)
    )
    widths = [max(len(str(x)) for x in col) for col in zip(head, *rows)]
    line = "  ".join(
        h.ljust(widths[0]) if i == 0 else h.rjust(widths[i]) for i, h in enumerate(head)
    )
    print(line)
    print("-" * len(line))
    for r in rows:
        print(
            "  ".join(
                str(x).ljust(widths[0]) if i == 0 else str(x).rjust(widths[i])
                for i, x in enumerate(r)
            )
        )
    if threaded:
        print("* used more than one core (process CPU time / wall time): " + ", ".join(threaded))


def print_calls(cases) -> None:
    print(
        "\nwhat each peer column times (setup, e.g. a fresh Trimesh or an Open3D mesh, is untimed):"
    )
    for c in cases:
        for lib, p in c.peers.items():
            print(f"  {c.key:30s} {lib:8s} {p.call}")


def run_targets(results, floor: Timing) -> list:
    out = []
    for label, key, lib, need in SPEEDUP_TARGETS:
        s, p = results.get((key, "shapequery")), results.get((key, lib))
        if s is None or p is None:
            out.append({"target": label, "status": "SKIP", "detail": f"{lib} not available"})
            continue
        x = p.best / s.best
        out.append(
            {
                "target": label,
                "status": "PASS" if x >= need else "FAIL",
                "value": x,
                "need": need,
                "detail": f"{x:.2f}x ({p.best * 1e3:.1f} ms vs "
                f"{s.best * 1e3:.1f} ms; need >= {need:g}x)",
            }
        )
    for label, key, need in FLOOR_TARGETS:
        s = results[(key, "shapequery")]
        x = s.best / floor.best
        out.append(
            {
                "target": label,
                "status": "PASS" if x <= need else "FAIL",
                "value": x,
                "need": need,
                "detail": f"{x:.2f}x the floor ({s.best * 1e3:.2f} ms vs "
                f"{floor.best * 1e3:.2f} ms; need <= {need:g}x)",
            }
        )
    return out


# --------------------------------------------------------------------------- main


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    src = ap.add_mutually_exclusive_group()
    src.add_argument("--mesh", help=f"mesh file (default {DEFAULT_MESH})")
    src.add_argument(
        "--icosphere",
        type=int,
        metavar="N",
        help="use shapequery.primitives.icosphere(N) (20 * 4**N faces)",
    )
    ap.add_argument(
        "--shuffle", action="store_true", help="put the mesh's vertices in random order"
    )
    ap.add_argument(
        "--subdivide", type=int, default=0, metavar="N",
        help="subdivide the mesh 1-to-4 N times first (N=1: 5.5M faces, larger than most L3s)",
    )
    ap.add_argument(
        "--queries", default=None,
        help="comma-separated query keys to run (default: all), e.g. vertex_normals[angle]",
    )
    ap.add_argument(
        "--repeat", type=int, default=5, help="timed repetitions, best taken (default 5)"
    )
    ap.add_argument(
        "--peer-repeat",
        type=int,
        default=None,
        help="repetitions for peers (default: --repeat); trimesh takes ~1 s a call",
    )
    ap.add_argument(
        "--peers",
        default=",".join(PEER_NAMES),
        help="comma-separated peers to run (default: trimesh,igl,open3d; '' for none)",
    )
    ap.add_argument(
        "--threads",
        type=int,
        default=None,
        help="re-run with OMP/IGL/OPENBLAS/MKL_NUM_THREADS=N (the peers' thread pools; "
        "shapequery's core sizes its workers by std::thread::hardware_concurrency, "
        "restrict it with taskset)",
    )
    ap.add_argument(
        "--json", metavar="OUT", help="write every number, machine, versions, git commit"
    )
    ap.add_argument(
        "--strict",
        action="store_true",
        help="exit 1 if a target FAILs or an agreement check differs",
    )
    args = ap.parse_args(argv)
    if args.repeat < 1:
        ap.error("--repeat must be >= 1")
    peer_repeat = args.peer_repeat or args.repeat

    if args.threads is not None and os.environ.get("_SQ_BENCH_THREADS") != str(args.threads):
        # Thread pools (OpenBLAS under numpy, OpenMP, libigl) read these when first loaded, and
        # numpy is loaded already: run the script again with them set.
        env = dict(os.environ, _SQ_BENCH_THREADS=str(args.threads))
        for var in THREAD_VARS:
            env[var] = str(args.threads)
        argv = sys.argv[1:] if argv is None else list(argv)
        sys.stdout.flush()
        os.execve(sys.executable, [sys.executable, os.path.abspath(__file__), *argv], env)

    machine = machine_info()
    peers = import_peers({p.strip() for p in args.peers.split(",") if p.strip()})
    mesh, source, loader = load_mesh(args.mesh, args.icosphere, args.shuffle, args.subdivide)
    if not mesh.is_triangle_mesh:
        print("error: the benchmark needs a triangle mesh (the peers take (m, 3) faces)")
        return 2
    mesh = shared_mesh(mesh)
    n_faces, n_vertices = mesh.n_faces, mesh.n_vertices
    vers, git = versions(peers), git_info()

    print("shapequery mesh-query benchmark")
    print(
        f"machine : {machine['cpu_model']}, {machine.get('cores_per_socket')} cores/socket, "
        f"{machine['cpu_count']} logical CPUs ({machine.get('affinity_cpus')} usable), "
        f"L3 {machine.get('l3_cache')}, {machine.get('mem_total')}; "
        f"SIMD {'/'.join(machine.get('simd', []))}"
    )
    print(
        f"          {machine['platform']}, Python {machine['python']}, "
        f"load average {machine['loadavg_start']}"
        + (f", {machine['thread_env']}" if machine["thread_env"] else "")
    )
    print("versions: " + ", ".join(f"{k} {v}" for k, v in vers.items()))
    print(
        f"git     : {git['commit']} ({git['branch']}{', dirty' if git['dirty'] else ''})"
        f" in {git['repo']}"
    )
    print(f"mesh    : {source} via {loader}: {n_vertices:,} vertices, {n_faces:,} triangles")
    print(f"          {working_set_line(n_vertices, n_faces)}")
    print(
        f"timing  : best of {args.repeat} (peers {peer_repeat}) after 1 warm-up, "
        "time.perf_counter, GC off while timing"
    )
    for name, mod in peers.items():
        if isinstance(mod, str):
            print(f"peer    : {name} {mod}")
    sys.stdout.flush()

    cases = build_cases(mesh, peers)
    if args.queries:
        wanted = {q.strip() for q in args.queries.split(",") if q.strip()}
        unknown = wanted - {c.key for c in cases}
        if unknown:
            ap.error(f"--queries: unknown {', '.join(sorted(unknown))}")
        cases = [c for c in cases if c.key in wanted]
    floor = measure(floor_fn(mesh), repeat=max(args.repeat, 10))
    results = {}
    for c in cases:
        calls = {"shapequery": (c.sq, None), "core": (c.core, None)}
        for lib, p in c.peers.items():
            try:  # a peer that fails is reported and left out, not fatal
                p.fn(p.setup() if p.setup else None)
            except Exception as exc:
                print(f"warning: {lib} {p.call} failed: {type(exc).__name__}: {exc}")
                continue
            calls[lib] = (p.fn, p.setup)
        timed = measure_interleaved(
            calls, args.repeat, {lib: peer_repeat for lib in calls if lib in PEER_NAMES}
        )
        for lib, t in timed.items():
            results[(c.key, lib)] = t
    floor_end = measure(floor_fn(mesh), repeat=max(args.repeat, 10))
    if floor_end.best < floor.best:
        floor = floor_end  # the floor is a best-case bound: keep the lower of the two runs
    references = {
        k: measure(fn, repeat=max(args.repeat, 10)) for k, fn in reference_fns(mesh).items()
    }
    # The floor with the inputs evicted from the cache first (untimed): what it costs from DRAM.
    # Everything else is timed warm, as a query on a mesh just built or loaded would be.
    evict = np.ones(EVICT_BYTES // 8)
    references["floor, cold cache (1 GiB streamed first, untimed)"] = measure(
        floor_fn(mesh), setup=lambda: evict.sum(), repeat=args.repeat
    )
    evict = None  # release the 1 GiB
    machine["loadavg_end"] = loadavg()

    libs = [lib for lib in PEER_NAMES if any((c.key, lib) in results for c in cases)]
    print()
    print_table(cases, results, floor, n_faces, libs)
    print("references (informational; not in the targets):")
    for k, t in references.items():
        print(f"  {k:52s} {t.best * 1e3:8.2f} ms  {t.best * 1e9 / n_faces:6.2f} ns/face")
    print_calls(cases)

    print(
        "\nshapequery wrapper cost on this mesh (sq.<query>(prebuilt Mesh) vs raw _core call, "
        "interleaved; differences within noise are 0):"
    )
    big_wrapper = []
    for c in cases:
        s, r = results[(c.key, "shapequery")], results[(c.key, "core")]
        big_wrapper.append({"query": c.key, "python_ms": s.best * 1e3, "core_ms": r.best * 1e3})
        print(
            f"  {c.key:32s} python {s.best * 1e3:9.2f} ms   core {r.best * 1e3:9.2f} ms   "
            f"ratio {s.best / r.best:5.3f}"
        )
    tiny = wrapper_overhead_tiny()
    print("per-call overhead of the Python layer, on icosphere(1) (80 faces), us per call:")
    for row in tiny:
        print(
            f"  {row['query']:32s} python {row['python_us']:7.2f}   core {row['core_us']:7.2f}   "
            f"overhead {row['overhead_us']:+6.2f}"
        )
    conversion = validation_costs(mesh, args.repeat)
    print("validation / conversion on this mesh (ms, best, interleaved):")
    for row in conversion:
        print(f"  {row['call']:60s} {row['best_ms']:8.2f}")

    agree = agreement(results, mesh)
    print("\nagreement where the definitions match (max |difference|):")
    for a in agree:
        extra = ""
        if "values" in a:
            extra = f"  (shapequery {a['values'][0]:.12g}, {a['peer']} {a['values'][1]:.12g})"
        elif a["rows_over_tol"]:
            extra = f"  ({a['rows_over_tol']} rows over {a['tol']:g})"
        print(
            f"  {'ok     ' if a['ok'] else 'DIFFERS'} {a['check']:44s} vs {a['peer']:18s} "
            f"{a['max_abs_diff']:.3g}{extra}"
        )

    targets = run_targets(results, floor)
    print("\ntargets:")
    for t in targets:
        print(f"  {t['status']:4s}  {t['target']:62s} {t['detail']}")
    print(f"\nload average at end: {machine['loadavg_end']} (timings on a busy machine are noisy)")

    if args.json:
        out = {
            "machine": machine,
            "versions": vers,
            "git": git,
            "mesh": {"source": source, "loader": loader, "vertices": n_vertices, "faces": n_faces},
            "repeat": args.repeat,
            "peer_repeat": peer_repeat,
            "floor": {
                "call": "V.sum() + F.sum()",
                **floor.as_json(),
                "ns_per_face": floor.best * 1e9 / n_faces,
            },
            "results": [
                {
                    "query": c.key,
                    "library": lib,
                    "call": c.call
                    if lib == "shapequery"
                    else (
                        f"_core.{c.key.split('[')[0]}(V, None, F, ...)"
                        if lib == "core"
                        else c.peers[lib].call
                    ),
                    **results[(c.key, lib)].as_json(),
                    "ns_per_face": results[(c.key, lib)].best * 1e9 / n_faces,
                }
                for c in cases
                for lib in ("shapequery", "core", *PEER_NAMES)
                if (c.key, lib) in results
            ],
            "references": {k: t.as_json() for k, t in references.items()},
            "wrapper_big_mesh": big_wrapper,
            "wrapper_overhead_tiny_us": tiny,
            "validation_conversion": conversion,
            "agreement": agree,
            "targets": targets,
            "peers_skipped": {k: v for k, v in peers.items() if isinstance(v, str)},
        }
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(out, indent=2, default=float) + "\n")
        print(f"wrote {args.json}")

    if args.strict and (
        any(t["status"] == "FAIL" for t in targets) or not all(a["ok"] for a in agree)
    ):
        return 1
    return 0


# --------------------------------------------------------------------------- pytest-benchmark

try:
    import pytest
except ImportError:  # script mode without pytest installed
    pytest = None

if pytest is not None:

    @pytest.fixture(scope="module")
    def bench_cases():
        pytest.importorskip("pytest_benchmark")
        ico = os.environ.get("SHAPEQUERY_BENCH_ICOSPHERE")
        mesh, _, _ = load_mesh(os.environ.get("SHAPEQUERY_BENCH_MESH"), int(ico) if ico else None,
                               os.environ.get("SHAPEQUERY_BENCH_SHUFFLE") == "1",
                               int(os.environ.get("SHAPEQUERY_BENCH_SUBDIVIDE", "0")))
        mesh = shared_mesh(mesh)
        peers = import_peers(set(PEER_NAMES))
        return {c.key: c for c in build_cases(mesh, peers)}, mesh, peers

    def test_streaming_floor(benchmark, bench_cases):
        benchmark.group = "floor"
        benchmark(floor_fn(bench_cases[1]), None)

    @pytest.mark.parametrize("library", ("shapequery", "core", *PEER_NAMES))
    @pytest.mark.parametrize("key", CASE_KEYS)
    def test_mesh_query(benchmark, bench_cases, key, library):
        cases, mesh, peers = bench_cases
        case = cases[key]
        benchmark.group = key
        if library == "shapequery":
            benchmark(case.sq, None)
        elif library == "core":
            benchmark(case.core, None)
        else:
            call = case.peers.get(library)
            if call is None:
                reason = peers.get(library)
                pytest.skip(reason if isinstance(reason, str) else f"{library} has no {key}")
            if call.setup is None:
                benchmark(call.fn, None)
            else:
                benchmark.pedantic(
                    call.fn,
                    setup=lambda: ((call.setup(),), {}),
                    rounds=5,
                    iterations=1,
                    warmup_rounds=1,
                )


if __name__ == "__main__":
    sys.exit(main())
