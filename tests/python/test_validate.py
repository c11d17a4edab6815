"""The argument rules that every query shares (python/shapequery/_validate.py): seeds,
counts and thread counts are checked once, the same way, at the same bounds.

Oracle: the C++ types these arguments become (``std::uint64_t`` seeds for mt19937_64,
``std::int64_t`` counts, ``int`` threads); numpy's SeedSequence takes the same seed range.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
import shapequery as sq
from conftest import cube_quads

TORUS = sq.primitives.torus(major_segments=12, minor_segments=6)
CENTERS = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
RADII = np.full(4, 0.8)

# every query that takes a seed, as seed -> an array that depends on it
SEEDED: dict[str, Callable[[Any], np.ndarray]] = {
    "centroid": lambda seed: sq.centroid(TORUS, method="monte_carlo", samples=500,
                                         seed=seed).point,
    "sample_surface": lambda seed: sq.sample_surface(TORUS, 20, seed=seed).points,
    "union_volume": lambda seed: np.array(sq.union_volume(
        CENTERS, RADII, method="monte_carlo", samples=500, seed=seed).volume),
    "union_boundary_distance": lambda seed: sq.union_boundary_distance(
        CENTERS, RADII, CENTERS, per_ball=4, seed=seed).points,
}


@pytest.mark.parametrize("query", sorted(SEEDED))
def test_seed_range_is_uint64_everywhere(query: str) -> None:
    run = SEEDED[query]
    top = 2**64 - 1
    for seed in (0, 2**63, top, np.uint64(top), np.int64(5)):
        np.testing.assert_array_equal(run(seed), run(seed))  # accepted, and deterministic
    assert not np.array_equal(run(0), run(top))  # the top bit reaches the generator
    np.testing.assert_array_equal(run(np.uint64(top)), run(top))
    np.random.SeedSequence(top)  # numpy takes the same top value
    with pytest.raises(sq.InvalidInputError, match=r"^seed must be an integer < 2\*\*64, got "):
        run(2**64)
    for seed in (-1, np.int64(-1), True, 1.5, "1", None):
        with pytest.raises(sq.InvalidInputError, match=r"^seed must be an integer >= 0, got "):
            run(seed)


@pytest.mark.parametrize(
    ("call", "name", "minimum", "below"),
    [
        # a cube fills its bounding box: one Monte Carlo sample is enough
        (lambda n: sq.centroid(cube_quads(), method="monte_carlo", samples=n), "samples", 1,
         63),
        (lambda n: sq.sample_surface(TORUS, n), "count", 0, 63),
        # Monte Carlo samples stream, but 2**32 of them are hours of work
        (lambda n: sq.union_volume(CENTERS, RADII, method="monte_carlo", samples=n),
         "samples", 2, 32),
        (lambda n: sq.union_volume(CENTERS, RADII, samples=n), "samples", 2, 63),
        (lambda n: sq.union_boundary_distance(CENTERS, RADII, CENTERS, per_ball=n),
         "per_ball", 1, 63),
        (lambda n: sq.primitives.torus(major_segments=n), "major_segments", 3, 63),
        (lambda n: sq.primitives.icosphere(n), "subdivisions", 0, 63),
    ],
)
def test_counts_are_int64_with_a_minimum(call: Callable[[Any], Any], name: str,
                                         minimum: int, below: int) -> None:
    call(minimum)
    call(np.int32(minimum))
    pattern = rf"^{name} must be an integer < 2\*\*{below}, got "
    for n in (2**below, 2**63):
        with pytest.raises(sq.InvalidInputError, match=pattern):
            call(n)
    for n in (minimum - 1, float(minimum), True, None):
        with pytest.raises(sq.InvalidInputError, match=rf"^{name} must be an integer >= {minimum}"):
            call(n)


@pytest.mark.parametrize(
    "call",
    [
        lambda t: sq.delaunay(np.random.default_rng(0).random((20, 3)), threads=t),
        lambda t: sq.poles(np.random.default_rng(0).random((20, 3)), threads=t),
        lambda t: sq.union_volume(CENTERS, RADII, threads=t),
        lambda t: sq.label_poles(np.random.default_rng(0).random((20, 3)), threads=t),
    ],
)
def test_threads_are_none_or_a_positive_c_int(call: Callable[[Any], Any]) -> None:
    call(None)
    call(1)
    call(np.int64(2))
    for t in (0, -1, 2**31, True, 1.0, "2"):
        with pytest.raises(sq.InvalidInputError, match=r"^threads must be None or an integer >= 1"):
            call(t)
