"""Every parameter of every public function refuses bad values with InvalidInputError
naming it: huge integers, strings, None, NaN, bools where numbers belong.

The table below is checked against ``sq.__all__`` and each function's signature, so
a new function or parameter without an entry fails the completeness test. Oracle:
the documented parameter types (a count is an int64 >= its minimum, a real scalar a
finite float in its range, a flag a bool, an option one of its Literal values, a
seed a uint64, threads a C int >= 1 or None); a bad value of a kind is refused.
"""

from __future__ import annotations

import dataclasses
import inspect
import re
import time
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
import shapequery as sq

SPHERE = sq.primitives.icosphere(1)
G = np.random.default_rng(0).normal(size=(40, 3))
SAMPLES = G / np.linalg.norm(G, axis=1, keepdims=True)
CENTERS = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
RADII = np.full(4, 0.8)
POLES = sq.poles(SAMPLES)
HULL = sq.convex_hull(CENTERS)

# Bad values of each kind of parameter (a callable makes one from the valid value);
# None is left out where the parameter accepts it.


def _nan_first(valid: Any) -> Any:
    bad = np.array(valid, dtype=np.float64)
    bad.flat[0] = np.nan
    return bad


def _one_column(valid: Any) -> Any:
    return np.asarray(valid)[:, :1]


HUGE = [2**64, 10**400, -(2**64)]
POINTS = ["abc", 5, _nan_first, _one_column, lambda v: np.full(np.shape(v), "a")]
BAD: dict[str, list[Any]] = {
    "count": [*HUGE, -1, 1.5, "3", None, True, float("nan"), np.float64(2.0)],
    "seed": [*HUGE, -1, 1.5, "3", None, True, float("nan")],
    "threads": [*HUGE, 0, 2**31, -1, 1.5, "2", True, float("nan")],
    # 2**64 is a fine real number; 10**400 is beyond float64
    "real": [10**400, -(10**400), float("nan"), float("inf"), -float("inf"), "1", None, True,
             1 + 2j, [1.0]],
    "optional_real": [10**400, float("nan"), float("inf"), "1", True, 1 + 2j, [1.0]],
    "flag": ["yes", None, 1, 0, float("nan"), "False"],
    "choice": ["no such option", None, 1, float("nan"), ["exact"]],
    "points": [*POINTS, None],
    "optional_points": POINTS,
    "mesh": ["abc", None, 5, ([[0, 0, 0]], [[0, 0, 5]])],
    "optional_mesh": ["abc", 5],
    # a radius's square is a power weight: 1e155 squared overflows float64
    "radii": ["abc", None, _nan_first, lambda v: -np.ones(len(v)), lambda v: np.full(len(v), 1e155),
              lambda v: np.ones(len(v) + 1)],
    "optional_radii": ["abc", _nan_first, lambda v: -np.ones(len(v)),
                       lambda v: np.full(len(v), 1e155), lambda v: np.ones(len(v) + 1)],
    "weights": ["abc", None, _nan_first, lambda v: np.full(len(v), np.inf),
                lambda v: np.ones(len(v) + 1)],
    "poles": ["abc", 5, HULL],
    "progress": ["yes", 5, 1.5],
    "paths": [5, None, [5], ["/no/such/file"]],
    "queries": ["no such query", 5, [[1]], [None]],
    "client": ["abc", 5],
    "workers": [0, -1, 2**31, 1.5, "2", True, float("nan")],
    "memory_limit": ["lots", float("nan"), -1, 0, True, [1]],
}


Call = Callable[..., Any]
# function -> (callable, valid keyword arguments, {parameter: kind})
TABLE: dict[str, tuple[Call, dict[str, Any], dict[str, str]]] = {
    "aabb": (sq.aabb, {"points": CENTERS}, {"points": "points"}),
    "angle_deficits": (sq.angle_deficits, {"mesh": SPHERE},
                       {"mesh": "mesh", "boundary": "choice"}),
    "bounding_cylinder": (sq.bounding_cylinder, {"points": CENTERS},
                          {"points": "points", "axis": "optional_points"}),
    "bounding_sphere": (sq.bounding_sphere, {"points": CENTERS},
                        {"points": "points", "method": "choice"}),
    "centroid": (sq.centroid, {"mesh": SPHERE, "method": "monte_carlo", "samples": 50},
                 {"mesh": "mesh", "method": "choice", "samples": "count", "seed": "seed",
                  "closure": "choice"}),
    "contains": (sq.contains, {"mesh": SPHERE, "points": CENTERS},
                 {"mesh": "mesh", "points": "points", "method": "choice", "beta": "real"}),
    "convex_decomposition": (sq.convex_decomposition, {"mesh": SPHERE}, {"mesh": "mesh"}),
    "convex_hull": (sq.convex_hull, {"points": CENTERS},
                    {"points": "points", "method": "choice", "merge_coplanar": "flag"}),
    "delaunay": (sq.delaunay, {"points": CENTERS}, {"points": "points", "threads": "threads"}),
    "dual_shape": (sq.dual_shape, {"centers": CENTERS, "radii": RADII},
                   {"centers": "points", "radii": "radii"}),
    "face_areas": (sq.face_areas, {"mesh": SPHERE}, {"mesh": "mesh"}),
    "face_normals": (sq.face_normals, {"mesh": SPHERE}, {"mesh": "mesh"}),
    "gaussian_curvature": (sq.gaussian_curvature, {"mesh": SPHERE},
                           {"mesh": "mesh", "area": "choice", "boundary": "choice"}),
    "in_convex_hull": (sq.in_convex_hull, {"hull_or_points": CENTERS, "queries": CENTERS},
                       {"hull_or_points": "points", "queries": "points",
                        "tolerance": "optional_real", "exact": "flag"}),
    "label_poles": (sq.label_poles, {"points": SAMPLES},
                    {"points": "points", "poles": "poles", "threads": "threads",
                     "deep_intersection": "real", "box_margin": "real"}),
    "inner_balls": (sq.inner_balls, {"points": SAMPLES, "normals": SAMPLES},
                    {"points": "points", "mesh": "optional_mesh", "normals": "optional_points",
                     "poles": "poles", "threads": "threads"}),
    "mass_properties": (sq.mass_properties, {"mesh": SPHERE},
                        {"mesh": "mesh", "density": "real", "closure": "choice",
                         "per_component": "flag"}),
    "medial_axis": (sq.medial_axis, {"points": SAMPLES, "normals": SAMPLES},
                    {"points": "points", "mesh": "optional_mesh", "normals": "optional_points",
                     "threads": "threads", "progress": "progress",
                     "sampling_ratio": "optional_real", "union_axis": "flag"}),
    "minimal_enclosing_ball": (sq.minimal_enclosing_ball, {"points": CENTERS, "radii": RADII},
                               {"points": "points", "radii": "optional_radii"}),
    "minimal_enclosing_circle": (sq.minimal_enclosing_circle, {"points": CENTERS[:, :2]},
                                 {"points": "points"}),
    "oriented_bounding_box": (sq.oriented_bounding_box, {"points": CENTERS},
                              {"points": "points", "method": "choice"}),
    "power_crust": (sq.power_crust, {"points": SAMPLES},
                    {"points": "points", "poles": "poles", "mesh": "optional_mesh",
                     "normals": "optional_points", "threads": "threads",
                     "deep_intersection": "real", "box_margin": "real",
                     "merge_degenerate": "flag", "sampling_ratio": "optional_real"}),
    "polar_balls": (sq.polar_balls, {"points": SAMPLES, "normals": SAMPLES},
                    {"points": "points", "mesh": "optional_mesh", "normals": "optional_points",
                     "poles": "poles", "threads": "threads"}),
    "poles": (sq.poles, {"points": SAMPLES},
              {"points": "points", "threads": "threads", "box_scale": "real"}),
    "power_diagram": (sq.power_diagram, {"points": CENTERS, "weights": RADII},
                      {"points": "points", "weights": "weights", "bounds": "optional_points",
                       "halfspaces": "optional_points", "threads": "threads"}),
    "regular_triangulation": (sq.regular_triangulation, {"points": CENTERS, "weights": RADII},
                              {"points": "points", "weights": "weights", "threads": "threads"}),
    "sample_surface": (sq.sample_surface, {"mesh": SPHERE, "count": 10},
                       {"mesh": "mesh", "count": "count", "seed": "seed"}),
    "topology": (sq.topology, {"mesh": SPHERE}, {"mesh": "mesh"}),
    "union_boundary_distance": (sq.union_boundary_distance,
                                {"centers": CENTERS, "radii": RADII, "samples": CENTERS,
                                 "per_ball": 4},
                                {"centers": "points", "radii": "radii", "samples": "points",
                                 "per_ball": "count", "seed": "seed"}),
    "union_distance": (sq.union_distance, {"centers": CENTERS, "radii": RADII, "points": CENTERS},
                       {"centers": "points", "radii": "radii", "points": "points"}),
    "union_medial_axis": (sq.union_medial_axis, {"centers": CENTERS, "radii": RADII},
                          {"centers": "points", "radii": "radii"}),
    "union_volume": (sq.union_volume,
                     {"centers": CENTERS, "radii": RADII, "method": "monte_carlo",
                      "samples": 100},
                     {"centers": "points", "radii": "radii", "method": "choice",
                      "samples": "count", "seed": "seed", "threads": "threads"}),
    "vertex_areas": (sq.vertex_areas, {"mesh": SPHERE}, {"mesh": "mesh", "area": "choice"}),
    "vertex_normals": (sq.vertex_normals, {"mesh": SPHERE},
                       {"mesh": "mesh", "weighting": "choice"}),
    "voronoi": (sq.voronoi, {"points": CENTERS},
                {"points": "points", "bounds": "optional_points",
                 "halfspaces": "optional_points", "threads": "threads"}),
    "voronoi_balls": (sq.voronoi_balls, {"points": SAMPLES, "mesh": SPHERE},
                      {"points": "points", "mesh": "mesh"}),
    "winding_number": (sq.winding_number, {"mesh": SPHERE, "points": CENTERS},
                       {"mesh": "mesh", "points": "points", "beta": "real"}),
    "batch": (sq.batch, {"paths": []},
              {"paths": "paths", "queries": "queries", "obb_method": "choice",
               "client": "client", "workers": "workers", "memory_limit": "memory_limit",
               "progress": "progress"}),
    "primitives.torus": (sq.primitives.torus, {},
                         {"major_radius": "real", "minor_radius": "real",
                          "major_segments": "count", "minor_segments": "count"}),
    "primitives.icosphere": (sq.primitives.icosphere, {"subdivisions": 1},
                             {"subdivisions": "count", "radius": "real"}),
}

# Public functions whose parameters are files and formats: their own tests
# (test_load, test_save, test_mesh) cover them.
ELSEWHERE = {"as_mesh", "load", "save", "save_balls", "save_complex"}


# documented other names: with radii, minimal_enclosing_ball's points are ball centres
# and in_convex_hull's hull_or_points, when points, are convex_hull's points
ALIASES = {("minimal_enclosing_ball", "points"): {"centers"},
           ("in_convex_hull", "hull_or_points"): {"points"}}


def _public_functions() -> dict[str, Call]:
    found = {name: getattr(sq, name) for name in sq.__all__
             if inspect.isfunction(getattr(sq, name))}
    for name in sq.primitives.__all__:
        found[f"primitives.{name}"] = getattr(sq.primitives, name)
    return found


def test_the_table_covers_every_public_function_and_parameter() -> None:
    functions = _public_functions()
    assert set(functions) - ELSEWHERE == set(TABLE)
    for name, (function, valid, kinds) in TABLE.items():
        assert function is functions[name]
        assert set(kinds) == set(inspect.signature(function).parameters), name
        function(**valid)  # the base call is valid


CASES = [(name, parameter, kind, i) for name, (_, _, kinds) in TABLE.items()
         for parameter, kind in kinds.items() for i in range(len(BAD[kind]))]


@pytest.mark.parametrize(("name", "parameter", "kind", "i"), CASES,
                         ids=[f"{n}-{p}-{i}" for n, p, _, i in CASES])
def test_a_bad_value_is_refused_naming_the_parameter(name: str, parameter: str, kind: str,
                                                      i: int) -> None:
    function, valid, _ = TABLE[name]
    bad = BAD[kind][i]
    if callable(bad):
        bad = bad(valid.get(parameter, valid.get("points", CENTERS)))
    with pytest.raises(sq.InvalidInputError) as caught:
        function(**{**valid, parameter: bad})
    message = str(caught.value)
    # "points[3] ...", "radii must ...", "mesh: ...", or vertices/faces of a mesh pair
    names = {parameter, "vertices", "faces"} if "mesh" in kind else {parameter}
    names |= ALIASES.get((name, parameter), set())
    assert any(re.search(rf"\b{re.escape(n)}\b", message) for n in names), message


# Hand-made records: any integer dtype is taken as for a query's own arrays, and an
# index out of range is an InvalidInputError naming the array, never an IndexError
# or pybind11's TypeError. Oracle: the same record with int64 arrays.


def test_records_with_int32_arrays_answer_as_with_int64() -> None:
    hull = sq.convex_hull(G)
    as32 = dataclasses.replace(hull, triangles=hull.triangles.astype(np.int32))
    same = sq.in_convex_hull(hull, G * 0.9)
    np.testing.assert_array_equal(sq.in_convex_hull(as32, G * 0.9), same)
    np.testing.assert_array_equal(as32.contains(G * 0.9), same)
    t = sq.delaunay(G)
    t32 = dataclasses.replace(t, simplices=t.simplices.astype(np.int32),
                              neighbors=t.neighbors.astype(np.int32))
    np.testing.assert_array_equal(t32.find_simplex(G * 0.5), t.find_simplex(G * 0.5))
    p32 = dataclasses.replace(POLES, sample_poles=POLES.sample_poles.astype(np.int32))
    np.testing.assert_array_equal(sq.polar_balls(SAMPLES, normals=SAMPLES, poles=p32).labels,
                                  sq.polar_balls(SAMPLES, normals=SAMPLES, poles=POLES).labels)


def test_records_with_bad_arrays_are_refused_naming_the_array() -> None:
    hull = sq.convex_hull(G)
    bad_hull = dataclasses.replace(hull, triangles=hull.triangles.astype(np.float64))
    with pytest.raises(sq.InvalidInputError, match=r"^hull\.triangles must have an integer dtype"):
        sq.in_convex_hull(bad_hull, G)
    t = sq.delaunay(G)
    with pytest.raises(sq.InvalidInputError, match=r"^simplices must have an integer dtype"):
        dataclasses.replace(t, simplices=t.simplices.astype(np.float64)).find_simplex(G)
    m = len(POLES)
    out_of_range = dataclasses.replace(POLES, sample_poles=POLES.sample_poles + m)
    fractional = dataclasses.replace(POLES, sample_poles=POLES.sample_poles + 0.5)
    huge = dataclasses.replace(POLES, radii=np.full(m, 1e155))
    for call in (lambda p: sq.polar_balls(SAMPLES, normals=SAMPLES, poles=p),
                 lambda p: sq.inner_balls(SAMPLES, normals=SAMPLES, poles=p),
                 lambda p: sq.label_poles(SAMPLES, p),
                 lambda p: sq.power_crust(SAMPLES, poles=p)):
        with pytest.raises(sq.InvalidInputError,
                           match=rf"^poles\.sample_poles\[0\] = \[\d+, \d+\] is out of range "
                                 rf"\[0, {m}\)"):
            call(out_of_range)
        with pytest.raises(sq.InvalidInputError,
                           match=r"^poles\.sample_poles must have an integer dtype"):
            call(fractional)
        with pytest.raises(sq.InvalidInputError,
                           match=r"^poles\.radii\[0\] must be finite and >= 0, got 1e\+155; "
                                 r"its square is a power weight"):
            call(huge)


# Requests that cannot fit fail at once with the size they would need (sample_surface
# asked numpy's ValueError "cannot create std::vector larger than max_size()" before).


@pytest.mark.parametrize(
    ("call", "pattern"),
    [
        (lambda: sq.sample_surface(SPHERE, 2**62),
         r"^count = 4611686018427387904 would need 128 EiB for samples \(32 bytes each\), "
         r"more than this machine's [\d.]+ [KMGTP]iB of memory"),
        (lambda: sq.centroid(SPHERE, method="monte_carlo", samples=2**60),
         r"^samples = 1152921504606846976 would need 25 EiB for Monte Carlo points"),
        (lambda: sq.union_boundary_distance(CENTERS, RADII, CENTERS, per_ball=2**60),
         r"^per_ball = 1152921504606846976 would need 160 EiB for 4611686018427387904 points"),
        (lambda: sq.primitives.icosphere(40), r"^subdivisions = 40 would need"),
        (lambda: sq.primitives.icosphere(2**62), r"^subdivisions = 4611686018427387904 would need"),
        (lambda: sq.primitives.torus(major_segments=2**31, minor_segments=2**31),
         r"^major_segments = 2147483648 would need 224 EiB for 4611686018427387904 vertices"),
    ],
)
def test_requests_beyond_memory_fail_fast_with_the_size(call: Callable[[], Any],
                                                         pattern: str) -> None:
    start = time.perf_counter()
    with pytest.raises(sq.InvalidInputError, match=pattern):
        call()
    assert time.perf_counter() - start < 1.0


def test_monte_carlo_union_volume_refuses_hours_of_samples_at_once() -> None:
    # streamed, so no memory to run out of: 10**10 samples at ~1 us each is hours
    start = time.perf_counter()
    for samples in (10**10, 2**32):
        with pytest.raises(sq.InvalidInputError, match=r"^samples must be an integer < 2\*\*32"):
            sq.union_volume(CENTERS, RADII, method="monte_carlo", samples=samples)
    assert time.perf_counter() - start < 1.0
    # the exact method ignores samples, and the cap leaves ordinary requests alone
    assert sq.union_volume(CENTERS, RADII, samples=10**10).method == "exact"
    assert sq.union_volume(CENTERS, RADII, method="monte_carlo", samples=2**12).volume > 0


# Methods of the records take the same checked arguments as the functions.
VORONOI = sq.voronoi(G, bounds=([-4, -4, -4], [4, 4, 4]))
CELLS = VORONOI.cells
assert CELLS is not None
METHODS: dict[str, tuple[Call, str, list[Any]]] = {
    "PowerDiagram.cell": (VORONOI.cell, "i", [-1, len(G), "0", 1.5, None, 2**64]),
    "PowerDiagram.ridge": (VORONOI.ridge, "r", [-1, len(VORONOI.ridge_points), "0", None]),
    "ClippedCells.faces": (CELLS.faces, "cell", [-1, len(G), "0", None]),
    "MassProperties.inertia_about": (sq.mass_properties(SPHERE).inertia_about, "point",
                                     ["abc", None, [0, 0], [np.nan, 0, 0]]),
    "Ball.contains": (lambda t: sq.minimal_enclosing_ball(G).contains(G, tolerance=t),
                      "tolerance", ["abc", -1.0, float("nan"), 10**400]),
    "OrientedBox.contains": (lambda t: sq.oriented_bounding_box(G, method="pca").contains(
        G, tolerance=t), "tolerance", ["abc", -1.0, float("inf")]),
    "ConvexHull.contains": (lambda e: HULL.contains(G, exact=e), "exact", ["yes", 1, None]),
    "Triangulation.find_simplex": (sq.delaunay(G).find_simplex, "queries",
                                   ["abc", None, [[np.nan, 0, 0]], [[0, 0]]]),
}
METHOD_CASES = [(name, i) for name, (_, _, bad) in METHODS.items() for i in range(len(bad))]


@pytest.mark.parametrize(("name", "i"), METHOD_CASES, ids=[f"{n}-{i}" for n, i in METHOD_CASES])
def test_record_methods_refuse_bad_arguments_naming_them(name: str, i: int) -> None:
    method, parameter, bad = METHODS[name]
    with pytest.raises(sq.InvalidInputError, match=rf"\b{parameter}\b"):
        method(bad[i])
