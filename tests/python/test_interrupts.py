"""Ctrl-C stops long calls: each call below runs for many seconds; a child process sends
itself SIGINT after 1 s and must see KeyboardInterrupt soon after (0.5 s is the promise; the
assertion leaves room for a loaded two-core machine), with its worker threads gone and its
memory returned. Also: a worker thread that cannot be started is not a crash."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from typing import Any

import numpy as np
import pytest
import shapequery as sq

#: Seconds from SIGINT to KeyboardInterrupt that the test accepts (the target is 0.5 s).
LATENCY_LIMIT = 1.5
SIGNAL_AFTER = 1.0

# The child: builds the inputs (`setup` defines `run(size)`), warms the call up on a small
# input (TBB's pool and the allocator's arenas then belong to the baseline), measures the
# baseline, interrupts the big call and reports what it saw as one line of JSON.
CHILD = """
import ctypes, json, os, signal, sys, threading, time
import numpy as np
import shapequery as sq

rng = np.random.default_rng(0)

def sphere(n, noise=1e-4):
    p = rng.normal(size=(n, 3))
    p /= np.linalg.norm(p, axis=1)[:, None]
    return p + rng.normal(scale=noise, size=p.shape)

{setup}

libc = ctypes.CDLL("libc.so.6")
def settled():
    libc.malloc_trim(0)  # freed memory back to the system, so that RSS can show it
    pages = int(open("/proc/self/statm").read().split()[1])
    return len(os.listdir("/proc/self/task")), pages * os.sysconf("SC_PAGE_SIZE")

sq.delaunay(rng.random((100_000, 3)))  # TBB's worker pool, kept between calls, is baseline
run(SMALL)
threads_before, rss_before = settled()
sent = []
def interrupt():
    sent.append(time.perf_counter())
    os.kill(os.getpid(), signal.SIGINT)
timer = threading.Timer(globals().get("SIGNAL_AFTER", {signal_after}), interrupt)
start = time.perf_counter()
timer.start()
try:
    run(BIG)
    outcome, latency = "returned", time.perf_counter() - start
except KeyboardInterrupt:
    outcome, latency = "interrupted", time.perf_counter() - sent[0]
timer.join()
cpu = time.process_time()
time.sleep(0.5)
busy = time.process_time() - cpu  # CPU seconds the process spent while this thread slept
threads_after, rss_after = settled()
import resource
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
print(json.dumps(dict(outcome=outcome, latency=latency, threads_before=threads_before,
                      threads_after=threads_after, rss_before=rss_before, rss_after=rss_after,
                      peak=peak, busy=busy)))
"""

# name -> setup: inputs and run(size), with SMALL and BIG sizes. BIG takes tens of seconds
# or more on two cores (measured on main: see the issue), so it is still running at 1 s.
CASES = {
    "delaunay": """
points = rng.random((3_000_000, 3))
def run(n): sq.delaunay(points[:n])
SMALL, BIG = 1000, 3_000_000
""",
    "delaunay_sequential": """
points = rng.random((3_000_000, 3))
def run(n): sq.delaunay(points[:n], threads=1)
SMALL, BIG = 1000, 3_000_000
""",
    "regular_triangulation": """
points = rng.random((3_000_000, 3))
weights = rng.random(3_000_000) * 1e-5
def run(n): sq.regular_triangulation(points[:n], weights[:n])
SMALL, BIG = 1000, 3_000_000
""",
    "voronoi": """
points = rng.random((2_000_000, 3))
def run(n): sq.voronoi(points[:n], bounds=([0, 0, 0], [1, 1, 1]))
SMALL, BIG = 1000, 2_000_000
""",
    "poles": """
points = sphere(2_000_000)
def run(n): sq.poles(points[:n])
SMALL, BIG = 1000, 2_000_000
""",
    "power_crust": """
points = sphere(60_000)  # poles cost about as much as the crust: few, signalled early
poles = {n: sq.poles(points[:n]) for n in (1000, 60_000)}
# one thread: TBB's parallel regular triangulation on an oversubscribed machine takes
# seconds per insertion batch (100,000 poles: 145 to 184 s on two threads, 10 s on one)
def run(n): sq.power_crust(points[:n], poles=poles[n], threads=1)
SMALL, BIG = 1000, 60_000
SIGNAL_AFTER = 0.5
""",
    "dual_shape": """
centers = rng.random((3_000_000, 3))
radii = np.full(3_000_000, 0.004)
def run(n): sq.dual_shape(centers[:n], radii[:n])
SMALL, BIG = 1000, 3_000_000
""",
    "union_volume_exact": """
centers = rng.random((2_000_000, 3))
radii = np.full(2_000_000, 0.01)
def run(n): sq.union_volume(centers[:n], radii[:n])
SMALL, BIG = 1000, 2_000_000
""",
    "union_volume_monte_carlo": """
centers = rng.random((1000, 3))
radii = np.full(1000, 0.1)
def run(samples): sq.union_volume(centers, radii, method="monte_carlo", samples=samples)
SMALL, BIG = 1000, 2**32 - 1  # the cap: hours of samples
""",
    "oriented_bounding_box_exact": """
# 20,000 took about a second once the pairs were pruned; 40,000 take 5 s on two quiet cores,
# after a hull (quickhull, which does not poll) of up to 2.5 s on a loaded machine: the
# signal comes later
points = sphere(40_000, noise=0)
def run(n): sq.oriented_bounding_box(points[:n], method="exact")
SMALL, BIG = 100, 40_000
SIGNAL_AFTER = 3.0
""",
    "medial_axis": """
points = sphere(1_000_000)
def run(n): sq.medial_axis(points[:n])
SMALL, BIG = 1000, 1_000_000
""",
}


def interrupted_child(setup: str) -> dict[str, Any]:
    code = CHILD.format(setup=textwrap.dedent(setup), signal_after=SIGNAL_AFTER)
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr[-3000:]
    report: dict[str, Any] = json.loads(done.stdout.strip().splitlines()[-1])
    return report


@pytest.mark.parametrize("name", sorted(CASES))
def test_sigint_stops_the_call(name: str) -> None:
    r = interrupted_child(CASES[name])
    print(f"{name}: {r['outcome']} {r['latency']:.3f} s after SIGINT, threads "
          f"{r['threads_before']} -> {r['threads_after']}, RSS {r['rss_before'] / 2**20:.0f}"
          f" -> {r['rss_after'] / 2**20:.0f} MiB (peak {r['peak'] / 2**20:.0f}), "
          f"{r['busy']:.3f} CPU s in the 0.5 s after")
    assert r["outcome"] == "interrupted", f"the call returned after {r['latency']:.1f} s"
    assert r["latency"] < LATENCY_LIMIT
    # no worker still computing: the process is idle afterwards
    assert r["busy"] < 0.1
    # no thread left but TBB's pool (one per core beside the caller's, started lazily and
    # kept by TBB between calls: the warm-up may or may not have started it)
    assert r["threads_after"] <= r["threads_before"] + (os.cpu_count() or 1) - 1
    # what the call allocated is freed, but for what the allocators keep cached
    grown = r["rss_after"] - r["rss_before"]
    assert grown < 48 * 2**20 + 0.1 * (r["peak"] - r["rss_before"])


# A worker the system cannot start: SHAPEQUERY_NUM_THREADS=1024 (the cap) asks for 1024
# workers of 8 MiB stacks each, which an address-space limit 1 GiB above the process's
# size does not allow. The call must still answer (on fewer threads), as without the limit.
STARVED = """
import hashlib, json, os, resource, sys
import numpy as np
import shapequery as sq

rng = np.random.default_rng(1)
vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
faces = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
points = rng.random((300_000, 3)) - 0.25
if sys.argv[1] == "limited":
    pages = int(open("/proc/self/statm").read().split()[0])
    size = pages * os.sysconf("SC_PAGE_SIZE")
    resource.setrlimit(resource.RLIMIT_AS, (size + 2**30, resource.RLIM_INFINITY))
w = sq.winding_number((vertices, faces), points)
h = sq.convex_hull(points)
print(json.dumps(dict(winding=hashlib.sha256(w.tobytes()).hexdigest(), inside=int((w > 0.5).sum()),
                      hull=sorted(h.vertices.tolist()))))
"""


def test_workers_that_cannot_start_do_not_crash() -> None:
    env = dict(os.environ, SHAPEQUERY_NUM_THREADS="1024")
    results = []
    for mode in ("limited", "free"):
        done = subprocess.run([sys.executable, "-c", STARVED, mode], capture_output=True,
                              text=True, timeout=120, env=env)
        assert done.returncode == 0, f"{mode}: exit {done.returncode}: {done.stderr[-2000:]}"
        results.append(json.loads(done.stdout.strip().splitlines()[-1]))
    assert results[0] == results[1]
    # and the answer is right: the points inside the tetrahedron x, y, z >= 0, x + y + z <= 1
    points = np.random.default_rng(1).random((300_000, 3)) - 0.25
    inside = (points.min(axis=1) > 0) & (points.sum(axis=1) < 1)
    assert results[0]["inside"] == inside.sum()


def test_signal_handlers_run_during_a_long_call() -> None:
    # the waiting thread runs Python's handlers every 50 ms; one that does not raise
    # leaves the call running, and its answer unchanged
    points = np.random.default_rng(2).random((300_000, 3))
    reference = sq.delaunay(points, threads=1)
    handled: list[float] = []
    previous = signal.signal(signal.SIGALRM, lambda *_: handled.append(time.perf_counter()))
    signal.setitimer(signal.ITIMER_REAL, 0.1, 0.1)
    try:
        t = sq.delaunay(points, threads=1)
        returned = time.perf_counter()
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0, 0)
        signal.signal(signal.SIGALRM, previous)
    assert handled and handled[0] < returned - 0.3
    assert len(t.simplices) == len(reference.simplices)
    same = {tuple(sorted(s)) for s in t.simplices.tolist()}
    assert same == {tuple(sorted(s)) for s in reference.simplices.tolist()}
