"""Sample sets shared by the benchmarks."""

from __future__ import annotations

import numpy as np


def torus_samples(n: int, seed: int = 1, major: float = 1.0, minor: float = 0.35,
                  noise: float = 1e-3) -> np.ndarray:
    """Area-uniform samples of a torus (rejection on the minor angle), Gaussian noise of
    ``noise * minor``: points near, not on, a surface (exactly cospherical or coplanar
    samples would force CGAL into exact arithmetic)."""
    rng = np.random.default_rng(seed)
    out = []
    count = 0
    while count < n:
        u = rng.random(2 * n) * 2 * np.pi
        v = rng.random(2 * n) * 2 * np.pi
        keep = rng.random(2 * n) < (major + minor * np.cos(v)) / (major + minor)
        u, v = u[keep], v[keep]
        ring = major + minor * np.cos(v)
        out.append(np.column_stack([ring * np.cos(u), ring * np.sin(u), minor * np.sin(v)]))
        count += len(u)
    p = np.concatenate(out)[:n]
    return p + rng.normal(scale=noise * minor, size=p.shape)
