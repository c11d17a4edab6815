"""Arrays changed by another thread while a query runs.

Every entry point that takes arrays runs while another thread (and, for an invalid
value, a forked process too) toggles a block of one of its input arrays between its
values and another: an invalid one (a face index of -1, a NaN coordinate or radius, an
out-of-range pole or neighbour index) or a valid far one. The core must never
read memory that changes under it: each call either returns exactly the result of the
untouched input (a Mesh or a result record owns its arrays), or, for a bare array (read
from a copy taken at the call), the result of the input with the whole block changed, or
InvalidInputError when that input is invalid. Any other result (a mixture: a check that
saw one state and a later pass another) or a crash fails. Each case runs in its own
interpreter, so a crash fails its test instead of killing the pytest worker.

Run one case by hand: ``python tests/python/test_mutation.py topology``.
"""

from __future__ import annotations

import dataclasses
import mmap
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pytest
import shapequery as sq
from oracles import same_result

@dataclasses.dataclass
class Case:
    array: np.ndarray  # written by the other thread (the elements of _block)
    bad: Any  # the value it writes there (NaN, an index out of range, a far point)
    call: Callable[[], Any]
    may_refuse: bool = True  # False: the query reads a record's own copy, never the array

#: Elements toggled per write: below numpy's 500-element threshold for releasing the GIL
#: in a copy, so every write is atomic with respect to the core's copy, which is taken
#: with the GIL held.
BLOCK = 256


def _shared(array: Any) -> np.ndarray:
    """A C-contiguous copy over memory shared with a forked writer process."""
    array = np.asarray(array)
    memory = mmap.mmap(-1, max(array.nbytes, 1))
    out = np.frombuffer(memory, dtype=array.dtype, count=array.size).reshape(array.shape)
    out[...] = array
    return out


def _sphere_mesh():
    m = sq.primitives.icosphere(subdivisions=6)  # 81920 triangles
    return _shared(m.vertices), _shared(m.triangles)


def _torus_csr():
    m = sq.primitives.torus(major_segments=300, minor_segments=120)  # 36000 quads
    return _shared(m.vertices), _shared(m.offsets), _shared(m.indices)


def _block(array: np.ndarray) -> slice:
    middle = array.reshape(-1).shape[0] // 2
    return slice(middle, middle + BLOCK)


def _valid(value: Any) -> bool:
    # the far coordinates and radii of some cases; NaN, -1 and 10**9 (as an index) are not
    return isinstance(value, float) and bool(np.isfinite(value))


def _mesh_case(query: Callable[[Any], Any], *, target: str = "faces") -> Callable[[], Case]:
    """The caller's faces (or vertices) written after a Mesh was built over them."""

    def build() -> Case:
        v, f = _sphere_mesh()
        mesh = sq.Mesh(v, f)
        array, bad = (f, -1) if target == "faces" else (v, np.nan)
        return Case(array, bad, lambda: query(mesh), may_refuse=False)

    return build


def _pair_case(query: Callable[[Any], Any]) -> Callable[[], Case]:
    """A (vertices, faces) pair written while the query converts and runs it."""

    def build() -> Case:
        v, f = _sphere_mesh()
        return Case(f, 10**9, lambda: query((v, f)))

    return build


def _csr_case(query: Callable[[Any], Any], target: str) -> Callable[[], Case]:
    def build() -> Case:
        v, offsets, indices = _torus_csr()
        mesh = sq.Mesh.from_csr(v, offsets, indices)
        array = offsets if target == "offsets" else indices
        return Case(array, 10**9, lambda: query(mesh), may_refuse=False)

    return build


def _points(n: int, seed: int = 0) -> np.ndarray:
    return _shared(np.random.default_rng(seed).normal(size=(n, 3)))


def _sphere_points(n: int, seed: int = 0) -> np.ndarray:
    p = _points(n, seed)
    return _shared(p / np.linalg.norm(p, axis=1, keepdims=True))


def _points_case(query: Callable[[np.ndarray], Any], n: int, *, dim: int = 3,
                 sphere: bool = False, bad: float = np.nan) -> Callable[[], Case]:
    """Points written (NaN, or a far coordinate) while the query runs."""

    def build() -> Case:
        p = _sphere_points(n) if sphere else _points(n)
        p = _shared(p[:, :dim])
        return Case(p, bad, lambda: query(p))

    return build


def _query_points_case(query: Callable[[Any, np.ndarray], Any], n: int,
                       bad: float = np.nan) -> Callable[[], Case]:
    """Points against a fixed mesh, the points written."""

    def build() -> Case:
        mesh = sq.Mesh(*_sphere_mesh())
        q = _points(n) * 0.7
        return Case(q, bad, lambda: query(mesh, q))

    return build


def _balls(n: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(3)
    return _shared(rng.random((n, 3)) * 10), _shared(0.3 + 0.5 * rng.random(n))


def _balls_case(query: Callable[[np.ndarray, np.ndarray], Any], n: int,
                target: str, bad: float = np.nan) -> Callable[[], Case]:
    def build() -> Case:
        c, r = _balls(n)
        array = c if target == "centers" else r
        return Case(array, bad, lambda: query(c, r))

    return build


def _find_simplex_case(target: str) -> Callable[[], Case]:
    def build() -> Case:
        t = sq.delaunay(_points(3000), threads=1)
        q = _points(3000, seed=1) * 1.2
        if target == "neighbors":  # a record made by hand, over the caller's array
            neighbors = _shared(t.neighbors)
            mine = dataclasses.replace(t, neighbors=neighbors)
            return Case(neighbors, 10**9, lambda: mine.find_simplex(q))
        return Case(q, 0.9, lambda: t.find_simplex(q))

    return build


def _power_crust_case() -> Case:
    p = _sphere_points(800)
    poles = sq.poles(p, threads=1)
    sample_poles = _shared(poles.sample_poles)
    mine = dataclasses.replace(poles, sample_poles=sample_poles)
    return Case(sample_poles, 10**9,
                lambda: sq.power_crust(p, poles=mine, threads=1).mesh)


def _in_convex_hull_case(target: str) -> Callable[[], Case]:
    def build() -> Case:
        hull = sq.convex_hull(_sphere_points(1000))
        q = _points(5000, seed=2) * 0.6
        if target == "triangles":
            triangles = _shared(hull.triangles)
            mine = dataclasses.replace(hull, triangles=triangles)
            return Case(triangles, 10**9, lambda: sq.in_convex_hull(mine, q))
        return Case(q, 0.1, lambda: sq.in_convex_hull(hull, q))

    return build


def _weights_case(query: Callable[[np.ndarray, np.ndarray], Any]) -> Callable[[], Case]:
    def build() -> Case:
        p = _points(1500)
        w = _shared(np.random.default_rng(4).random(len(p)) * 0.01)
        return Case(w, np.nan, lambda: query(p, w))

    return build


def _cases() -> dict[str, Callable[[], Case]]:
    bounds = ([-4.0, -4.0, -4.0], [4.0, 4.0, 4.0])
    return {
        # mesh queries: the caller's arrays written after the Mesh was built
        "face_normals": _mesh_case(sq.face_normals),
        "face_areas": _mesh_case(sq.face_areas),
        "vertex_normals": _mesh_case(sq.vertex_normals),
        "angle_deficits": _mesh_case(sq.angle_deficits),
        "vertex_areas": _mesh_case(sq.vertex_areas),
        "gaussian_curvature": _mesh_case(sq.gaussian_curvature),
        "topology": _mesh_case(sq.topology),
        "mass_properties": _mesh_case(sq.mass_properties),
        "centroid": _mesh_case(lambda m: sq.centroid(m, method="surface")),
        "sample_surface": _mesh_case(lambda m: sq.sample_surface(m, 20_000)),
        "contains": _mesh_case(lambda m: sq.contains(m, _points(2000))),
        "winding_number": _mesh_case(lambda m: sq.winding_number(m, _points(500))),
        "vertex_normals_nan": _mesh_case(sq.vertex_normals, target="vertices"),
        "contains_nan": _mesh_case(lambda m: sq.contains(m, _points(2000)), target="vertices"),
        "mass_properties_nan": _mesh_case(sq.mass_properties, target="vertices"),
        # a (vertices, faces) pair: converted and checked while it changes
        "topology_pair": _pair_case(sq.topology),
        # polygon meshes: CSR offsets and indices
        "topology_offsets": _csr_case(sq.topology, "offsets"),
        "angle_deficits_indices": _csr_case(sq.angle_deficits, "indices"),
        "vertex_normals_offsets": _csr_case(sq.vertex_normals, "offsets"),
        # query points
        "contains_points": _query_points_case(sq.contains, 20_000),
        "winding_number_points": _query_points_case(sq.winding_number, 2000),
        # point sets
        "aabb": _points_case(sq.aabb, 200_000),
        "bounding_sphere": _points_case(sq.bounding_sphere, 200_000),
        "bounding_cylinder": _points_case(sq.bounding_cylinder, 5000, bad=50.0),
        "minimal_enclosing_ball": _points_case(sq.minimal_enclosing_ball, 20_000, bad=50.0),
        "minimal_enclosing_circle": _points_case(sq.minimal_enclosing_circle, 20_000, dim=2,
                                                 bad=50.0),
        "oriented_bounding_box_exact": _points_case(
            lambda p: sq.oriented_bounding_box(p, method="exact"), 300),
        "oriented_bounding_box_pca": _points_case(
            lambda p: sq.oriented_bounding_box(p, method="pca"), 100_000, bad=50.0),
        "convex_hull": _points_case(sq.convex_hull, 20_000, sphere=True),
        "delaunay": _points_case(lambda p: sq.delaunay(p, threads=1), 2000),
        "delaunay_2d": _points_case(lambda p: sq.delaunay(p, threads=1), 4000, dim=2),
        "voronoi": _points_case(lambda p: sq.voronoi(p, bounds=bounds, threads=1), 1000),
        "poles": _points_case(lambda p: sq.poles(p, threads=1), 1000, sphere=True),
        "power_crust": _points_case(lambda p: sq.power_crust(p, threads=1).mesh, 500,
                                    sphere=True),
        "power_crust_sampling_ratio": _points_case(
            lambda p: sq.power_crust(p, threads=1, sampling_ratio=0.4).mesh, 500, sphere=True),
        "label_poles": _points_case(lambda p: sq.label_poles(p, threads=1), 500, sphere=True),
        "polar_balls": _points_case(lambda p: sq.polar_balls(p, threads=1), 500, sphere=True),
        "medial_axis": _points_case(lambda p: sq.medial_axis(p, threads=1).inner_balls, 400,
                                    sphere=True),
        "regular_triangulation": _weights_case(
            lambda p, w: sq.regular_triangulation(p, w, threads=1)),
        "power_diagram": _weights_case(
            lambda p, w: sq.power_diagram(p, w, bounds=bounds, threads=1)),
        # records taken by a query
        "find_simplex_neighbors": _find_simplex_case("neighbors"),
        "find_simplex_queries": _find_simplex_case("queries"),
        "power_crust_sample_poles": _power_crust_case,
        "in_convex_hull_triangles": _in_convex_hull_case("triangles"),
        "in_convex_hull_queries": _in_convex_hull_case("queries"),
        # balls
        "minimal_enclosing_ball_of_balls": _balls_case(sq.minimal_enclosing_ball, 20_000,
                                                       "radii", bad=3.0),
        "union_volume": _balls_case(sq.union_volume, 500, "radii"),
        "union_volume_centers": _balls_case(sq.union_volume, 500, "centers"),
        "union_distance": _balls_case(lambda c, r: sq.union_distance(c, r, _points(5000)),
                                      2000, "radii"),
        "union_boundary_distance": _balls_case(
            lambda c, r: sq.union_boundary_distance(c, r, _points(200) * 3), 1000, "radii"),
        "dual_shape": _balls_case(sq.dual_shape, 500, "radii", bad=2.0),
        "union_medial_axis": _balls_case(sq.union_medial_axis, 300, "radii", bad=2.0),
    }


def run(name: str, seconds: float = 0.75, min_calls: int = 3) -> None:
    """Calls the case's query while another thread toggles its block; exits non-zero
    (or crashes, on a core that reads changing memory) when a call misbehaves."""
    case = _cases()[name]()
    flat, block, bad = case.array.reshape(-1), _block(case.array), case.bad
    good = flat[block].copy()
    expected = case.call()
    flat[block] = bad
    try:  # the other result a copy of the bare array can give
        changed = case.call() if case.may_refuse else None
    except sq.InvalidInputError:
        changed = None
    flat[block] = good
    stop = threading.Event()
    flips = 0

    def put(values: Any) -> None:
        flat[block] = values

    def flip() -> None:
        # each write in a call of its own: the interpreter hands the GIL over at a call's
        # entry, so a query can start with the block in either state
        nonlocal flips
        while not stop.is_set():
            put(bad)
            put(good)
            flips += 1

    sys.setswitchinterval(1e-4)
    writer = threading.Thread(target=flip)
    process = 0
    if not _valid(bad):
        # an invalid value is also written by another process, all the time: its writes
        # overlap the first microseconds of a call too, before a thread could wake up.
        # A copy torn between the states holds the invalid value or none of it.
        process = os.fork()
        if process == 0:
            try:
                while True:
                    put(bad)
                    put(good)
            finally:
                os._exit(0)
    writer.start()
    calls = errors = 0
    deadline = time.monotonic() + seconds
    try:
        while calls < min_calls or time.monotonic() < deadline:
            calls += 1
            try:
                got = case.call()
            except sq.InvalidInputError as error:
                if not case.may_refuse or changed is not None:
                    print(f"{name}: call {calls} refused valid input: {error}")
                    sys.exit(1)
                errors += 1  # the copy the call read held the invalid values
                continue
            if not same_result(got, expected) and not (
                    changed is not None and same_result(got, changed)):
                print(f"{name}: call {calls} differs from the result of the unchanged input")
                sys.exit(1)
    finally:
        stop.set()
        writer.join()
        if process:
            os.kill(process, signal.SIGKILL)
            os.waitpid(process, 0)
    print(f"{name}: {calls} calls ({errors} refused) during {flips} writes")
    assert flips > calls, "the other thread never ran during the calls"


# ----------------------------------------------------------------------------------------
# the tests

CASES = sorted(_cases())


@pytest.mark.parametrize("name", CASES)
def test_input_changed_by_another_thread(name):
    env = dict(os.environ)
    package = Path(sq.__file__).resolve().parents[1]
    env["PYTHONPATH"] = os.pathsep.join([str(package), env.get("PYTHONPATH", "")])
    try:
        done = subprocess.run([sys.executable, __file__, name], capture_output=True,
                              text=True, env=env, timeout=120)
    except subprocess.TimeoutExpired:
        pytest.fail(f"{name}: no answer in 120 s (a call hung on the changing input)")
    assert done.returncode == 0, (
        f"exit status {done.returncode}\n{done.stdout}\n{done.stderr[-3000:]}")
    assert "calls" in done.stdout


def _is_frozen(array: np.ndarray) -> bool:
    # the bindings' own test: freeze() returns a frozen array itself
    return sq._core.freeze(array, array.dtype) is array


def test_frozen_arrays_are_read_in_place():
    v, f = _sphere_mesh()
    mesh = sq.Mesh(v, f)
    assert _is_frozen(mesh.vertices) and _is_frozen(mesh.triangles) and _is_frozen(mesh.indices)
    on_bytes = np.frombuffer(np.arange(6.0).tobytes()).reshape(2, 3)
    assert _is_frozen(on_bytes)
    hull = sq.convex_hull(_points(500))
    t = sq.delaunay(_points(500), threads=1)
    poles = sq.poles(_sphere_points(300), threads=1)
    for array in (hull.triangles, hull.vertex_indices, hull.mesh.vertices, t.simplices,
                  t.neighbors, poles.centers, poles.radii, poles.sample_poles):
        assert _is_frozen(array)


def test_arrays_someone_could_write_are_copied():
    owner = np.arange(12.0).reshape(4, 3)
    read_only = owner.copy()
    read_only.flags.writeable = False  # its owner can set the flag back
    view = owner[:2]
    view.flags.writeable = False  # a read-only view of a writeable array
    for array in (owner, read_only, view, np.frombuffer(bytearray(48)).reshape(2, 3)):
        copy = sq._core.freeze(array, array.dtype)
        assert copy is not array and not np.shares_memory(copy, array)
        np.testing.assert_array_equal(copy, array)
        assert not copy.flags.writeable and _is_frozen(copy)


def test_freeze_converts_in_one_pass():
    a = np.arange(12, dtype=np.int32).reshape(3, 4)[:, ::2]
    copy = sq._core.freeze(a, np.dtype(np.int64))
    assert copy.dtype == np.int64 and copy.flags.c_contiguous and _is_frozen(copy)
    np.testing.assert_array_equal(copy, a)


def test_comparison_tells_results_apart():
    # the oracle of the cases above: equal results compare equal, others do not
    v, f = _sphere_mesh()
    mesh = sq.Mesh(v, f)
    assert same_result(sq.topology(mesh), sq.topology(sq.Mesh(v, f)))
    assert not same_result(sq.topology(mesh), sq.topology(sq.Mesh(v, f[:-2])))
    assert same_result(sq.mass_properties(mesh), sq.mass_properties(mesh))
    assert not same_result(sq.mass_properties(mesh), sq.mass_properties(sq.Mesh(v * 2, f)))
    assert not same_result(sq.aabb(v), sq.aabb(v * 2))
    assert not same_result(np.array([1.0, np.nan]), np.array([1.0, 2.0]))
    assert same_result(np.array([1.0, np.nan]), np.array([1.0, np.nan]))


if __name__ == "__main__":
    run(sys.argv[1])
