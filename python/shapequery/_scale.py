"""Exact power-of-two rescaling for coordinates far from 1.

The core computes in float64: squared lengths, cross products and volumes of
coordinates near 2**512 overflow to inf, and those near 2**-500 underflow to
zero, although the answers (a normal, a winding number, a radius) are
representable. Multiplying by a power of two is exact in floating point, so
such input is brought to a largest magnitude in [0.5, 1), computed, and the
answer scaled back: lengths by 2**k, areas by 2**2k, volumes by 2**3k; normals,
angles, winding numbers and inside/outside answers are unchanged. Input whose
largest magnitude lies within [2**-64, 2**64] goes to the core untouched.
Where a scaled-back answer is itself beyond float64 (the volume of a box
2**512 wide, or 2**-500 wide), :func:`up` refuses it rather than return inf or 0.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ._errors import InvalidInputError
from ._mesh import Mesh
from ._typing import Float64Array, Int64Array

#: Coordinates whose largest magnitude is within [LOWEST, HIGHEST] are not rescaled.
LOWEST = 2.0**-64
HIGHEST = 2.0**64


def exponent(*arrays: np.ndarray) -> int:
    """k such that the arrays times 2**-k have their largest magnitude in [0.5, 1);
    0 when that magnitude is within [LOWEST, HIGHEST], zero or not finite (the core
    then names the non-finite element)."""
    # max and -min: two passes, no temporary |a| (these arrays can be large)
    largest = max((max(float(a.max()), -float(a.min())) for a in arrays if a.size), default=0.0)
    if not np.isfinite(largest) or largest == 0 or LOWEST <= largest <= HIGHEST:
        return 0
    return int(np.frexp(largest)[1])


def down(array: np.ndarray, k: int) -> np.ndarray:
    """``array * 2**-k`` (the array itself for k = 0)."""
    return np.ldexp(array, -k) if k else array


def up(value: Any, k: int, what: str | None = None, *, size: bool = False) -> Any:
    """``value * 2**k``: an array, or a float for a float. With ``what``, an element
    that overflows to inf raises InvalidInputError naming ``what``: its true value is
    beyond float64; with ``size`` too (a radius, an area: not a coordinate, which
    may round to 0 harmlessly), so does a nonzero one that underflows to 0."""
    if not k:
        return value
    with np.errstate(over="ignore", under="ignore"):
        scaled = np.ldexp(value, k)
    if what is not None:
        # NaN stays NaN (an undefined centre): only finite values that overflow are refused
        if np.any(np.isinf(scaled) & np.isfinite(value)):
            raise InvalidInputError(
                f"{what} exceeds the float64 range (about 1.8e308) for input this large; "
                "scale the input down")
        if size and np.any((scaled == 0) & (np.asarray(value) != 0)):
            raise InvalidInputError(
                f"{what} is below the float64 range (about 4.9e-324) for input this small; "
                "scale the input up")
    return float(scaled) if isinstance(value, float) else scaled


def mesh_args(mesh: Mesh, k: int) -> tuple[Float64Array, Int64Array | None, Int64Array]:
    """A Mesh's core arguments with its vertices times 2**-k."""
    vertices, offsets, indices = mesh._core_args
    return down(vertices, k), offsets, indices
