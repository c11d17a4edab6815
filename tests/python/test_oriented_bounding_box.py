"""oriented_bounding_box: closed forms, peers (trimesh, Open3D) and invariants."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from conftest import load_data_mesh, random_rotation
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

METHODS = ["exact", "search", "fast", "pca"]
TET = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], dtype=np.float64)


def assert_valid(points: np.ndarray, box: sq.OrientedBox) -> None:
    assert np.allclose(box.axes.T @ box.axes, np.eye(3), atol=1e-12)
    assert np.linalg.det(box.axes) == pytest.approx(1.0, abs=1e-12)
    assert box.volume == pytest.approx(np.prod(box.extents), rel=1e-12)
    assert box.contains(points).all()
    local = (points - box.center) @ box.axes  # tight: points touch both faces on every axis
    assert np.allclose(local.max(0) - local.min(0), box.extents, rtol=1e-12, atol=1e-12)
    corners = box.corners
    assert corners.shape == (8, 3)
    assert box.contains(corners).all()
    assert np.allclose(np.ptp((corners - box.center) @ box.axes, axis=0), box.extents)


@pytest.mark.parametrize("method", METHODS[:2])
def test_regular_tetrahedron_has_volume_8(method):
    # face-flush boxes (trimesh, Open3D) give 16; the optimum has faces on opposite edges
    for rot in (np.eye(3), random_rotation(11)):
        box = sq.oriented_bounding_box(TET @ rot.T, method=method)
        assert box.volume == pytest.approx(8.0, rel=1e-9)
        assert_valid(TET @ rot.T, box)


@pytest.mark.parametrize("method", METHODS[:3])
def test_rotated_box_gives_the_box(fresh_rng, method):
    sides = np.array([1.0, 2.0, 3.5])
    cloud = (fresh_rng.random((500, 3)) - 0.5) * sides
    corners = np.array([[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)]) * sides
    points = np.vstack([cloud, corners]) @ random_rotation(9).T + [1.0, 2.0, 3.0]
    box = sq.oriented_bounding_box(points, method=method)
    assert box.volume == pytest.approx(np.prod(sides), rel=1e-9)
    assert sorted(box.extents) == pytest.approx(sorted(sides), rel=1e-9)
    assert np.allclose(box.center, [1, 2, 3], atol=1e-9)
    assert_valid(points, box)


def test_pca_axes_are_the_covariance_eigenvectors(fresh_rng):
    points = fresh_rng.normal(size=(2000, 3)) * [5, 2, 1] @ random_rotation(1).T
    box = sq.oriented_bounding_box(points, method="pca")
    _, vectors = np.linalg.eigh(np.cov(points.T))
    assert np.allclose(np.abs(vectors[:, ::-1].T @ box.axes), np.eye(3), atol=1e-8)
    assert_valid(points, box)


def peer_volumes(points: np.ndarray) -> list[float]:
    """trimesh and Open3D (minimal and PCA), each scored by the tight box in its frame."""
    out = []
    trimesh = pytest.importorskip("trimesh")
    _, extents = trimesh.bounds.oriented_bounds(points)
    out.append(float(np.prod(extents)))
    try:
        import open3d as o3d
    except ImportError:
        return out
    pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.array(points)))
    for obb in (pc.get_minimal_oriented_bounding_box(), pc.get_oriented_bounding_box()):
        # Open3D's boxes can miss points by ~1e-7 and its R is orthonormal to ~1e-8 only:
        # compare with the tight box in the nearest rotation
        u, _, vt = np.linalg.svd(np.asarray(obb.R))
        out.append(float(np.prod(np.ptp(points @ (u @ vt), axis=0))))
    return out


def check_order(points: np.ndarray) -> float:
    """exact <= search <= fast, pca and every peer; returns the exact volume."""
    exact = sq.oriented_bounding_box(points, method="exact")
    assert_valid(points, exact)
    search = sq.oriented_bounding_box(points, method="search").volume
    assert exact.volume <= search * (1 + 1e-12)
    for method in ("fast", "pca"):
        assert search <= sq.oriented_bounding_box(points, method=method).volume * (1 + 1e-12)
    for peer in peer_volumes(points):
        assert search <= peer * (1 + 1e-9)
    return exact.volume


@pytest.mark.parametrize("seed", range(6))
def test_never_bigger_than_peers(seed):
    rng = np.random.default_rng(seed)
    n = [300, 12, 40, 8, 100, 25][seed]
    points = rng.normal(size=(n, 3)) * [3, 2, 1] @ random_rotation(seed).T
    check_order(points)


REAL = ["libigl/fandisk.off", "trimesh/box.STL", "trimesh/1002_tray_bottom.STL",
        "libigl/bunny.off", "common3d/cow.obj", "trimesh/quadknot.obj"]


@pytest.mark.parametrize("name", REAL)
def test_real_meshes_never_bigger_than_peers(name):
    check_order(load_data_mesh(name).vertices)


def unit_sphere(rng: np.random.Generator, n: int) -> np.ndarray:
    p = rng.normal(size=(n, 3))
    return p / np.linalg.norm(p, axis=1, keepdims=True)


def case_points(case: str) -> np.ndarray:
    """The point sets of the tests above, and a sphere and a ball of 2000 and 3000 points."""
    if case.startswith("seed"):
        seed = int(case[4:])
        rng = np.random.default_rng(seed)
        n = [300, 12, 40, 8, 100, 25][seed]
        return rng.normal(size=(n, 3)) * [3, 2, 1] @ random_rotation(seed).T
    if case in ("sphere", "ball"):
        rng = np.random.default_rng(5)
        sphere = unit_sphere(rng, 2000)
        ball = unit_sphere(rng, 3000) * rng.random((3000, 1)) ** (1 / 3)
        return sphere if case == "sphere" else ball
    return load_data_mesh(case).vertices


# The exact volumes from the solver before its edge pairs were pruned (commit 9f1f999, which
# solved the family of every pair of hull edges whose arcs can be perpendicular): the bounds
# only skip families that cannot hold a smaller box, so the minimum is the same.
FULL_PAIR_SCAN = {
    "seed0": 1157.8281133849675, "seed1": 78.4408087316397, "seed2": 457.15763250781555,
    "seed3": 85.81492692746833, "seed4": 622.1958603077537, "seed5": 175.89433659607533,
    "libigl/fandisk.off": 64.28926266055038, "trimesh/box.STL": 122.34385026992658,
    "trimesh/1002_tray_bottom.STL": 401483.06799999985, "libigl/bunny.off": 0.0024108442106942985,
    "common3d/cow.obj": 221.3204093487218, "trimesh/quadknot.obj": 3781978.937647885,
    "sphere": 7.912433700135527, "ball": 7.218798398756189,
}


@pytest.mark.parametrize("case", list(FULL_PAIR_SCAN))
def test_exact_equals_the_full_pair_scan(case):
    points = case_points(case)
    exact = sq.oriented_bounding_box(points, method="exact").volume
    assert exact == pytest.approx(FULL_PAIR_SCAN[case], rel=1e-12)
    assert exact <= sq.oriented_bounding_box(points, method="search").volume * (1 + 1e-12)


def test_exact_on_a_sphere_scales(fresh_rng):
    # 30,000 points on a sphere, every one a hull vertex (about 90,000 edges): the scan of all
    # edge pairs took over 100 s of CPU; the pruned search about 1-3 s. CPU time, so that a
    # loaded machine does not fail it.
    import time

    points = unit_sphere(fresh_rng, 30_000)
    start = time.process_time()
    box = sq.oriented_bounding_box(points, method="exact")
    used = time.process_time() - start
    assert used < 20, f"{used:.1f} s of CPU"
    assert_valid(points, box)
    # no heuristic does better; the axis-aligned cube [-1, 1]^3 holds the points, and every box
    # holds the ball inside the hull (radius: the nearest face plane, from qhull)
    from scipy.spatial import ConvexHull

    assert box.volume <= sq.oriented_bounding_box(points, method="fast").volume * (1 + 1e-12)
    inner = -ConvexHull(points).equations[:, 3].max()
    assert 8 * inner**3 * (1 - 1e-12) <= box.volume <= 8 * (1 + 1e-12)


def test_exact_axes_are_in_a_fixed_order(fresh_rng, monkeypatch):
    # by decreasing extent, the first two axes with their first component positive, the third
    # their cross product: the same axes whatever the points' order or the threads
    sides = np.array([1.0, 3.5, 2.0])
    cloud = (fresh_rng.random((400, 3)) - 0.5) * sides @ random_rotation(4).T
    points = np.vstack([cloud, unit_sphere(fresh_rng, 300) * 0.4])
    reference = sq.oriented_bounding_box(points, method="exact")
    boxes = [sq.oriented_bounding_box(points[fresh_rng.permutation(len(points))], method="exact")
             for _ in range(3)]
    for threads in ("1", "2"):
        monkeypatch.setenv("SHAPEQUERY_NUM_THREADS", threads)
        boxes.append(sq.oriented_bounding_box(points, method="exact"))
    for box in [reference, *boxes]:
        assert_valid(points, box)
        assert box.extents[0] >= box.extents[1] >= box.extents[2]
        for k in range(2):
            first = box.axes[:, k][np.abs(box.axes[:, k]) > 1e-9][0]
            assert first > 0
        assert np.allclose(box.axes[:, 2], np.cross(box.axes[:, 0], box.axes[:, 1]), atol=1e-12)
        assert np.allclose(box.axes, reference.axes, atol=1e-9)
        assert box.volume == pytest.approx(reference.volume, rel=1e-12)


def tight_volumes(points: np.ndarray, rotations: np.ndarray) -> np.ndarray:
    local = np.einsum("nj,rjk->rnk", points, rotations)
    return np.prod(local.max(axis=1) - local.min(axis=1), axis=1)


@pytest.mark.parametrize("seed", range(8))
def test_brute_force_on_tiny_hulls(seed):
    # a dense random rotation search, then Nelder-Mead from the best 6 rotations,
    # never beats the exact box
    from scipy.optimize import minimize
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(100 + seed)
    points = rng.normal(size=(6 + seed % 5, 3)) * [2, 1.5, 1]
    exact = sq.oriented_bounding_box(points, method="exact").volume
    rotations = Rotation.random(10000, random_state=seed)
    volumes = tight_volumes(points, rotations.as_matrix())
    best = volumes.min()
    assert best >= exact * (1 - 1e-9)

    def volume(v: np.ndarray, base: np.ndarray) -> float:
        return float(tight_volumes(points, (Rotation.from_rotvec(v) * Rotation.from_matrix(base)).as_matrix()[None])[0])

    for k in np.argsort(volumes)[:6]:
        base = rotations[int(k)].as_matrix()
        res = minimize(volume, np.zeros(3), args=(base,), method="Nelder-Mead",
                       options={"xatol": 1e-12, "fatol": 1e-15, "maxiter": 4000})
        best = min(best, res.fun)
        assert res.fun >= exact * (1 - 1e-9)
    # and the search reaches the exact volume closely (the test has teeth)
    assert best <= exact * (1 + 1e-3)


# Needles 2.5e10 long and 1 to 2000 wide, on which "search" (the first) and "fast" (the second)
# did not return in a minute: the pattern search's end depended on its progress, which such a
# narrow valley never stops giving.
NEEDLES = [
    [[1223331986.0, -0.0, 1.0], [1020658896.0, -1.0, 0.0], [12687681224.0, 1.0, -1.0],
     [-12312318776.0, -1.0, 0.0]],
    [[11685747671.131277, 161.7048444196604, 825.6124984484982],
     [16641615758.886002, 0.24956514050236986, -1113.0927526797261],
     [-1063938282.34851, -1374.1918074068435, -898.9146904788744],
     [-8358384241.113998, -806.0720906259321, 1074.0089416857077]],
]
NEEDLE_CHILD = """
import json, sys
import numpy as np, shapequery as sq
points = np.array(json.loads(sys.argv[1]))
boxes = {m: sq.oriented_bounding_box(points, method=m) for m in ("fast", "search", "exact", "pca")}
print(json.dumps({m: dict(volume=b.volume, center=b.center.tolist(), axes=b.axes.tolist(),
                          extents=b.extents.tolist()) for m, b in boxes.items()}))
"""


@pytest.mark.parametrize("needle", range(len(NEEDLES)))
def test_needles_return(needle):
    import json
    import subprocess
    import sys

    points = np.array(NEEDLES[needle])
    done = subprocess.run([sys.executable, "-c", NEEDLE_CHILD, json.dumps(NEEDLES[needle])],
                          capture_output=True, text=True, timeout=60)  # on main: no return
    assert done.returncode == 0, done.stderr
    boxes = json.loads(done.stdout)
    for m, b in boxes.items():
        axes, extents = np.array(b["axes"]), np.array(b["extents"])
        local = (points - b["center"]) @ axes  # every point inside, up to rounding
        assert (np.abs(local) <= extents / 2 + 1e-6 * np.abs(points).max()).all(), m
    # no heuristic beats the exact box, and none is worse than the PCA box it starts from
    for m in ("fast", "search"):
        assert boxes["exact"]["volume"] * (1 - 1e-6) <= boxes[m]["volume"]
        assert boxes[m]["volume"] <= boxes["pca"]["volume"] * (1 + 1e-12)
    # the brute force of test_brute_force_on_tiny_hulls: no rotation gives a smaller box
    from scipy.spatial.transform import Rotation

    rotations = Rotation.random(20000, random_state=needle).as_matrix()
    assert tight_volumes(points, rotations).min() >= boxes["exact"]["volume"] * (1 - 1e-6)


def test_degenerate_input():
    with pytest.raises(sq.DegenerateInputError, match="at least 4 points"):
        sq.oriented_bounding_box(TET[:3])
    with pytest.raises(sq.DegenerateInputError, match="coplanar"):
        sq.oriented_bounding_box(np.c_[np.random.default_rng(0).random((10, 2)), np.zeros(10)])
    with pytest.raises(sq.InvalidInputError, match="method must be one of"):
        sq.oriented_bounding_box(TET, method="optimal")  # type: ignore[arg-type]


@given(arrays(np.float64, st.tuples(st.integers(4, 30), st.just(3)),
              elements=st.integers(-5, 5).map(float)))
def test_property_contains_points(points):
    try:
        box = sq.oriented_bounding_box(points)
    except sq.DegenerateInputError:
        return
    assert_valid(points, box)
    hull = sq.convex_hull(points)
    assert box.volume >= hull.volume * (1 - 1e-9)


@given(arrays(np.float64, st.tuples(st.integers(4, 16), st.just(3)),
              elements=st.floats(-10, 10, allow_nan=False, width=32)),
       st.integers(0, 2**31 - 1))
def test_property_exact_volume_is_rotation_invariant(points, seed):
    try:
        box = sq.oriented_bounding_box(points, method="exact")
    except sq.DegenerateInputError:
        return
    rot = random_rotation(seed)
    moved = sq.oriented_bounding_box(points @ rot.T + [3.0, -1.0, 2.0], method="exact")
    assert moved.volume == pytest.approx(box.volume, rel=1e-9, abs=1e-12 * (1 + np.abs(points).max()) ** 3)
    assert box.volume <= sq.oriented_bounding_box(points, method="search").volume * (1 + 1e-12) + 1e-300
