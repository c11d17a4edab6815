"""Timing and machine facts shared by the benchmarks (benchmarks/ is on sys.path when one
runs as a script)."""

from __future__ import annotations

import gc
import os
import platform
import subprocess
import time
from pathlib import Path
from typing import Any, Callable


def best_of_with_cpu(fn: Callable[[], Any], repeat: int) -> tuple[float, float, Any]:
    """Best wall time of ``repeat`` calls of ``fn``, the process CPU time of that call, and
    the last call's result. Each call starts after a garbage collection, with the previous
    result released. (CPU time is the steadier figure on a busy machine for sequential runs.)"""
    best, cpu, result = float("inf"), float("inf"), None
    for _ in range(repeat):
        result = None
        gc.collect()
        start, cpu_start = time.perf_counter(), time.process_time()
        result = fn()
        wall, used = time.perf_counter() - start, time.process_time() - cpu_start
        if wall < best:
            best, cpu = wall, used
    return best, cpu, result


def best_of(fn: Callable[[], Any], repeat: int) -> tuple[float, Any]:
    """Best wall time of ``repeat`` calls of ``fn`` and the last call's result."""
    best, _, result = best_of_with_cpu(fn, repeat)
    return best, result


def loadavg() -> str:
    """The 1, 5 and 15-minute load averages, or "?" where the system has none."""
    try:
        return " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        return "?"


def usable_cores() -> int:
    """The CPUs this process may run on (its affinity), else the machine's count."""
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def l3_cache_bytes() -> int | None:
    """The L3 size in bytes (from l3_cache()), or None where unknown."""
    text = l3_cache()
    if text is None:
        return None
    number, _, unit = text.partition(" ")
    scale = {"KiB": 1 << 10, "MiB": 1 << 20, "GiB": 1 << 30, "K": 1 << 10, "M": 1 << 20}
    try:
        return int(float(number) * scale.get(unit.split()[0] if unit else "", 1))
    except ValueError:
        return None


def working_set_line(n_vertices: int, n_faces: int) -> str:
    """What a per-vertex pass over a triangle mesh touches: the vertex rows (float64 x 3),
    the face rows (int64 x 3) and one float64 x 3 output row per vertex, against the L3.
    The vertex and output rows are the randomly gathered and scattered part."""
    mib = 1 << 20
    vertices, faces = 24 * n_vertices, 24 * n_faces
    total = 2 * vertices + faces
    l3 = l3_cache_bytes()
    against = f", {total / l3:.1f}x the L3; gathered rows {2 * vertices / l3:.1f}x" if l3 else ""
    return (f"working set: vertices {vertices / mib:.1f} MiB + faces {faces / mib:.1f} MiB"
            f" + per-vertex output {vertices / mib:.1f} MiB = {total / mib:.1f} MiB{against}")


def l3_cache() -> str | None:
    """The size of the L3 cache that CPU 0 shares, e.g. "32 MiB": from sysfs, else from
    ``lscpu``; None where neither tells."""
    for index in sorted(Path("/sys/devices/system/cpu/cpu0/cache").glob("index*")):
        try:
            if (index / "level").read_text().strip() == "3":
                size = (index / "size").read_text().strip()  # e.g. "32768K"
                if size.endswith("K") and size[:-1].isdigit():
                    kib = int(size[:-1])
                    return f"{kib // 1024} MiB" if kib % 1024 == 0 else f"{kib} KiB"
                return size
        except OSError:
            continue
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, timeout=10).stdout
    except (OSError, subprocess.SubprocessError):
        return None
    for line in out.splitlines():
        if line.startswith("L3 cache:"):
            return line.split(":", 1)[1].strip()
    return None


def machine_facts() -> dict[str, Any]:
    """What a benchmark's figures depend on, for its JSON record."""
    return {"platform": platform.platform(), "machine": platform.machine(),
            "cores": os.cpu_count(), "usable_cores": usable_cores(), "l3_cache": l3_cache()}


def machine_line() -> str:
    """One header line: architecture, core count and L3 size."""
    cores, usable = os.cpu_count(), usable_cores()
    in_use = "" if usable == cores else f" ({usable} usable)"
    return f"{platform.machine()}, {cores} cores{in_use}, L3 {l3_cache() or 'unknown'}"
