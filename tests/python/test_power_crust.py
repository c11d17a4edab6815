"""Power crust: pole labels, the crust surface, the power shape.

Oracles: labels against the point-in-mesh test on samples of closed meshes
(an independent labeling), and the rule that the two poles of a sample lie on
opposite sides; the crust is closed with the genus of the sampled surface
(sphere 0, torus 1, double torus 2); the power shape has the Euler
characteristic of the solid (ball 1, solid torus 0); brute force on a small
sample for the power shape's definition (every simplex of the regular
triangulation with inner vertices, from scipy-independent enumeration).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import shapequery as sq
from conftest import data_path
from hypothesis import given, settings
from hypothesis import strategies as st
from oracles import noisy_torus

# --------------------------------------------------------------------------------------
# samples


def sphere_samples(n: int, seed: int = 0, noise: float = 1e-3) -> np.ndarray:
    rng = np.random.default_rng(seed)
    g = rng.normal(size=(n, 3))
    s = g / np.linalg.norm(g, axis=1, keepdims=True)
    return s * (1 + noise * rng.random((n, 1)))


def torus_samples(n: int, big: float = 1.0, small: float = 0.35, seed: int = 0,
                  noise: float = 1e-4) -> np.ndarray:
    """Area-uniform samples of a torus (rejection on the tube angle)."""
    rng = np.random.default_rng(seed)
    out: list[np.ndarray] = []
    count = 0
    while count < n:
        u, v, w = rng.random((3, 2 * n))
        u, v = 2 * np.pi * u, 2 * np.pi * v
        keep = w < (big + small * np.cos(v)) / (big + small)
        u, v = u[keep], v[keep]
        ring = big + small * np.cos(v)
        p = np.column_stack([ring * np.cos(u), ring * np.sin(u), small * np.sin(v)])
        out.append(p)
        count += len(p)
    p = np.concatenate(out)[:n]
    return p + noise * small * rng.normal(size=p.shape)


def mesh_samples(vertices: np.ndarray, triangles: np.ndarray, n: int, seed: int = 0) -> np.ndarray:
    """Area-uniform samples of a triangle mesh (numpy; independent of shapequery)."""
    rng = np.random.default_rng(seed)
    a, b, c = (vertices[triangles[:, i]] for i in range(3))
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    f = rng.choice(len(triangles), size=n, p=area / area.sum())
    r1, r2 = rng.random((2, n))
    s = np.sqrt(r1)[:, None]
    return (1 - s) * a[f] + s * (1 - r2[:, None]) * b[f] + s * r2[:, None] * c[f]


def load_mesh(name: str) -> sq.Mesh:
    return sq.load(data_path(name))


def triangles_of(mesh: sq.Mesh) -> np.ndarray:
    """The faces fanned into triangles (the test meshes' polygons are nearly planar)."""
    offsets, indices = np.asarray(mesh.offsets), np.asarray(mesh.indices)
    tris = [[indices[a], indices[a + k], indices[a + k + 1]]
            for a, b in zip(offsets[:-1], offsets[1:]) for k in range(1, b - a - 1)]
    return np.array(tris, dtype=np.int64)


# --------------------------------------------------------------------------------------
# labels


def test_sphere_labels_inner_poles_near_centre():
    s = sphere_samples(2000)
    pc = sq.power_crust(s)
    centers = pc.poles.centers
    inner = pc.labels == 1
    outer = pc.labels == -1
    assert pc.n_unlabeled == 0
    # Inner poles lie inside the sphere (most near its centre), outer ones outside.
    r = np.linalg.norm(centers, axis=1)
    assert r[inner].max() < 1 and r[outer].min() > 1
    assert np.median(r[inner]) < 0.1
    assert np.all((pc.confidence >= 0) & (pc.confidence <= 1))


@pytest.mark.parametrize("name", ["libigl/bunny.off", "trimesh/torus.STL"])
def test_labels_agree_with_point_in_mesh(name):
    mesh = load_mesh(name)
    s = mesh_samples(np.asarray(mesh.vertices), triangles_of(mesh), 6000, seed=3)
    poles = sq.poles(s)
    lab = sq.label_poles(s, poles)
    # The oracle: inside the closed mesh (winding-number test), box poles outside.
    oracle = np.where(sq.contains(mesh, poles.centers), 1, -1)
    oracle[poles.from_box] = -1
    used = np.unique(poles.sample_poles)
    agreement = float(np.mean(lab.labels[used] == oracle[used]))
    print(f"{name}: label agreement {agreement:.4f} over {len(used)} poles")
    assert agreement > 0.97
    # The two poles of (nearly) every sample get opposite labels.
    a, b = lab.labels[poles.sample_poles[:, 0]], lab.labels[poles.sample_poles[:, 1]]
    assert np.mean(a * b == -1) > 0.97


def test_two_poles_of_each_sample_opposite_on_clean_torus():
    s = torus_samples(4000)
    poles = sq.poles(s)
    lab = sq.label_poles(s, poles)
    a, b = lab.labels[poles.sample_poles[:, 0]], lab.labels[poles.sample_poles[:, 1]]
    assert np.all(a * b == -1)
    assert lab.n_unlabeled == 0


def test_given_labels_are_used_unchanged():
    s = sphere_samples(800, seed=4)
    poles = sq.poles(s)
    fixed = np.where(np.linalg.norm(poles.centers, axis=1) < 1, 1, -1).astype(np.int8)
    pc = sq.power_crust(s, poles=poles, mesh=sq.primitives.icosphere(4))
    # icosphere of radius 1: the labels are the point-in-mesh ones.
    inside = sq.contains(sq.primitives.icosphere(4), poles.centers)
    expect = np.where(inside, 1, -1)
    expect[poles.from_box] = -1
    assert np.array_equal(pc.labels, expect)
    assert np.array_equal(pc.labels == 1, fixed == 1)


# --------------------------------------------------------------------------------------
# the crust


@pytest.mark.parametrize(
    ("samples", "genus"),
    [(lambda: sphere_samples(3000, seed=1), 0), (lambda: torus_samples(6000, seed=2), 1)],
    ids=["sphere", "torus"],
)
def test_crust_closed_with_the_surface_genus(samples, genus):
    s = samples()
    pc = sq.power_crust(s)
    t = sq.topology(pc.mesh)
    assert pc.n_unlabeled == 0 and pc.n_open_faces == 0
    assert t.is_closed and t.is_oriented and t.boundary_edges == 0
    assert t.components == 1
    assert t.genus == genus


def test_crust_genus_two():
    mesh = load_mesh("cgal/double-torus-example.off")
    assert sq.topology(mesh).genus == 2
    s = mesh_samples(np.asarray(mesh.vertices), triangles_of(mesh), 12000, seed=5)
    pc = sq.power_crust(s)
    t = sq.topology(pc.mesh)
    assert t.is_closed and t.is_oriented
    assert t.genus == 2


def test_crust_oriented_outward_and_near_the_surface():
    s = sphere_samples(3000, seed=6)
    pc = sq.power_crust(s)
    m = pc.mesh
    # Outward orientation: positive enclosed volume close to the ball's.
    volume = sq.mass_properties(m).volume
    assert volume == pytest.approx(4 / 3 * np.pi, rel=0.02)
    # Every crust vertex lies near the unit sphere (the crust interpolates the samples).
    r = np.linalg.norm(m.vertices, axis=1)
    assert np.abs(r - 1).max() < 0.05
    # Each face separates an inner pole from an outer one, and its normal points from
    # the inner to the outer pole.
    inner, outer = pc.face_poles[:, 0], pc.face_poles[:, 1]
    assert np.all(pc.labels[inner] == 1) and np.all(pc.labels[outer] == -1)


def test_crust_error_shrinks_with_density():
    errors = []
    for n in (1500, 12000):
        pc = sq.power_crust(sphere_samples(n, seed=7, noise=0.0) * 1.0)
        r = np.linalg.norm(pc.mesh.vertices, axis=1)
        errors.append(np.abs(r - 1).max())
    assert errors[1] < 0.6 * errors[0]


# --------------------------------------------------------------------------------------
# the power shape


def test_power_shape_euler_characteristic():
    ball = sq.power_crust(sphere_samples(3000, seed=8)).power_shape
    torus = sq.power_crust(torus_samples(6000, seed=9)).power_shape
    assert ball.euler_characteristic == 1
    assert torus.euler_characteristic == 0


def test_power_shape_is_the_inner_subcomplex_brute_force():
    s = sphere_samples(300, seed=10, noise=0.02)
    pc = sq.power_crust(s)
    poles = pc.poles
    used = np.unique(poles.sample_poles)
    # The same regular triangulation, independently (the public query), and its
    # full subcomplex over the inner poles enumerated face by face.
    t = sq.regular_triangulation(poles.centers[used], poles.radii[used] ** 2)
    simplices = used[t.simplices]
    inner = pc.labels == 1
    tets = {tuple(sorted(c)) for c in simplices if inner[c].all()}
    tris, edges = set(), set()
    for c in simplices:
        for skip in range(4):
            f = tuple(sorted(np.delete(c, skip)))
            if inner[list(f)].all():
                tris.add(f)
        for i in range(4):
            for j in range(i + 1, 4):
                e = tuple(sorted((c[i], c[j])))
                if inner[list(e)].all():
                    edges.add(e)
    verts = {int(v) for c in simplices for v in c if inner[v]}
    k = pc.power_shape
    assert {tuple(sorted(x)) for x in k.tetrahedra.tolist()} == tets
    assert {tuple(sorted(x)) for x in k.triangles.tolist()} == tris
    assert {tuple(sorted(x)) for x in k.edges.tolist()} == edges
    assert set(k.vertices.tolist()) == verts
    assert len(k.triangles) == len(tris) and len(k.edges) == len(edges)
    assert np.shares_memory(k.points, poles.centers) or np.array_equal(k.points, poles.centers)


# --------------------------------------------------------------------------------------
# robustness and bad input


def test_noisy_input_terminates_with_an_answer():
    rng = np.random.default_rng(11)
    s = sphere_samples(2000, seed=11, noise=0.0) + 0.05 * rng.normal(size=(2000, 3))
    s = np.vstack([s, rng.uniform(-1.5, 1.5, size=(200, 3))])  # outliers
    pc = sq.power_crust(s)
    assert pc.labels.shape == pc.poles.radii.shape
    assert np.all(np.isin(pc.labels, (-1, 0, 1)))
    assert np.all((pc.confidence >= 0) & (pc.confidence <= 1))
    assert len(pc.mesh.vertices) > 0


def test_points_exactly_on_a_sphere():
    # Cospherical samples: a degenerate Delaunay input (every inner pole at the
    # centre; duplicates merged in the regular triangulation). The crust stays closed.
    s = sphere_samples(400, seed=12, noise=0.0)
    pc = sq.power_crust(s)
    inner = pc.labels == 1
    assert np.linalg.norm(pc.poles.centers[inner], axis=1).max() < 1e-6
    t = sq.topology(pc.mesh)
    assert t.is_closed and t.genus == 0


def test_bad_input():
    s = sphere_samples(200)
    poles = sq.poles(s)
    with pytest.raises(sq.InvalidInputError, match="deep_intersection"):
        sq.label_poles(s, poles, deep_intersection=1.5)
    with pytest.raises(sq.InvalidInputError, match="box_margin"):
        sq.power_crust(s, poles=poles, box_margin=-1)
    with pytest.raises(sq.InvalidInputError, match=r"poles are of 200 samples, but points has 100"):
        sq.power_crust(s[:100], poles=poles)
    bad = s.copy()
    bad[7, 1] = np.nan
    with pytest.raises(sq.InvalidInputError, match=r"points\[7\] is not finite"):
        sq.label_poles(bad, poles)
    with pytest.raises(sq.InvalidInputError, match=r"points\[7\] is not finite"):
        sq.label_poles(bad)
    # Poles of other points of the same count: refused, not silently used.
    with pytest.raises(sq.InvalidInputError, match="computed for other points"):
        sq.label_poles(s * 2, poles)
    with pytest.raises(sq.InvalidInputError, match="computed for other points"):
        sq.power_crust(s[::-1], poles=poles)
    with pytest.raises(sq.InvalidInputError, match="poles must be a Poles record"):
        sq.power_crust(s, poles=object())  # type: ignore[arg-type]
    with pytest.raises(sq.InvalidInputError, match="points"):
        sq.power_crust(np.full((10, 3), np.nan))
    with pytest.raises(sq.InvalidInputError, match=r"points must have shape \(n, 3\)"):
        sq.label_poles(np.zeros((10, 2)))


def test_same_answer_from_four_threads():
    from concurrent.futures import ThreadPoolExecutor

    s = torus_samples(2000, seed=13)
    poles = sq.poles(s)
    serial = sq.power_crust(s, poles=poles)
    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(lambda _: sq.power_crust(s, poles=poles), range(4)))
    for r in results:
        np.testing.assert_array_equal(r.labels, serial.labels)
        np.testing.assert_array_equal(r.mesh.indices, serial.mesh.indices)
        np.testing.assert_array_equal(r.mesh.vertices, serial.mesh.vertices)
        np.testing.assert_array_equal(r.power_shape.tetrahedra, serial.power_shape.tetrahedra)


@settings(max_examples=8)
@given(seed=st.integers(0, 2**32 - 1), exponent=st.integers(-20, 20))
def test_labels_invariant_under_sample_order_and_power_of_two_scaling(seed, exponent):
    # Scaling by 2**k is exact in floating point, so the triangulation's combinatorics
    # are equivariant; the propagation's outcome does not depend on the sample order.
    s = torus_samples(600, seed=14)
    poles = sq.poles(s)
    base = sq.label_poles(s, poles)
    perm = np.random.default_rng(seed).permutation(len(s))
    scale = 2.0**exponent

    moved_points = s[perm] * scale
    moved_poles = dataclasses.replace(
        poles, points=moved_points, centers=poles.centers * scale, radii=poles.radii * scale,
        sample_poles=poles.sample_poles[perm])
    moved = sq.label_poles(moved_points, moved_poles)
    np.testing.assert_array_equal(moved.labels, base.labels)
    np.testing.assert_allclose(moved.confidence, base.confidence, rtol=1e-12, atol=0)


def test_bad_samples_are_refused_by_the_pole_computation():
    rng = np.random.default_rng(15)
    with pytest.raises(sq.InvalidInputError, match="at least 5 points"):
        sq.power_crust(rng.random((4, 3)))
    flat = np.column_stack([rng.random((30, 2)), np.zeros(30)])
    with pytest.raises(sq.DegenerateInputError):
        sq.power_crust(flat)
    dup = rng.random((30, 3))
    dup[9] = dup[2]
    with pytest.raises(sq.InvalidInputError, match="duplicate|2.*9"):
        sq.label_poles(dup)


def test_labels_from_normals_give_the_same_crust_topology():
    s = sphere_samples(1500, seed=16)
    normals = s / np.linalg.norm(s, axis=1, keepdims=True)
    poles = sq.poles(s)
    by_normals = sq.power_crust(s, poles=poles, normals=normals)
    by_propagation = sq.power_crust(s, poles=poles)
    np.testing.assert_array_equal(by_normals.labels, by_propagation.labels)
    t = sq.topology(by_normals.mesh)
    assert t.is_closed and t.genus == 0
    assert np.array_equal(by_normals.confidence, sq.polar_balls(s, normals=normals,
                                                               poles=poles).confidence)


# --------------------------------------------------------------------------------------
# merge_degenerate: no coincident vertices, no zero-area faces


def ellipsoid_samples(n: int, seed: int = 0) -> np.ndarray:
    """Samples of the ellipsoid with semi-axes 1, 0.7, 0.4 (a radial map of the sphere's)."""
    return sphere_samples(n, seed=seed, noise=1e-4) * np.array([1.0, 0.7, 0.4])


def crust_degeneracies(mesh: sq.Mesh, diagonal: float) -> tuple[int, int, float]:
    """Faces of area below 1e-12 diagonal**2 and vertices with another within 1e-8
    diagonal (numpy and scipy's k-d tree, not shapequery), and the total area."""
    from scipy.spatial import cKDTree

    v = np.asarray(mesh.vertices)
    offsets, indices = np.asarray(mesh.offsets), np.asarray(mesh.indices)
    face = np.repeat(np.arange(len(offsets) - 1), np.diff(offsets))
    after = np.arange(len(indices)) + 1
    wrap = after == offsets[1:][face]
    after[wrap] = offsets[:-1][face[wrap]]
    # Vector area of each (planar) polygon: half the sum of x_i x x_{i+1}.
    cross = np.cross(v[indices], v[indices[after]])
    vector_area = np.zeros((len(offsets) - 1, 3))
    np.add.at(vector_area, face, cross)
    area = 0.5 * np.linalg.norm(vector_area, axis=1)
    close = cKDTree(v).query_pairs(1e-8 * diagonal, output_type="ndarray")
    return (int(np.sum(area < 1e-12 * diagonal**2)), len(np.unique(close)), float(area.sum()))


def vendored_torus_samples() -> np.ndarray:
    return np.asarray(sq.sample_surface(load_mesh("trimesh/torus.STL"), 8000, seed=4).points)


def bunny_samples() -> np.ndarray:
    mesh = load_mesh("libigl/bunny.off")
    return mesh_samples(np.asarray(mesh.vertices), triangles_of(mesh), 8000, seed=6)


@pytest.mark.parametrize(
    ("samples", "genus"),
    [(lambda: torus_samples(8000, seed=17), 1), (lambda: sphere_samples(5000, seed=18), 0),
     (lambda: ellipsoid_samples(5000, seed=19), 0), (vendored_torus_samples, 1),
     (bunny_samples, 0)],
    ids=["torus", "sphere", "ellipsoid", "torus.STL", "bunny"],
)
def test_merge_degenerate_leaves_no_degenerate_faces(samples, genus):
    s = samples()
    diagonal = float(np.linalg.norm(s.max(axis=0) - s.min(axis=0)))
    poles = sq.poles(s)
    raw = sq.power_crust(s, poles=poles, merge_degenerate=False)
    merged = sq.power_crust(s, poles=poles)
    zero_raw, coincident_raw, area_raw = crust_degeneracies(raw.mesh, diagonal)
    zero, coincident, area = crust_degeneracies(merged.mesh, diagonal)
    print(f"faces {raw.mesh.n_faces} -> {merged.mesh.n_faces}, vertices "
          f"{len(raw.mesh.vertices)} -> {len(merged.mesh.vertices)}; zero-area faces "
          f"{zero_raw} -> {zero}, coincident vertices {coincident_raw} -> {coincident}")
    # Unmerged, the crust is the old one: one face per inner-outer edge of the
    # regular triangulation of the poles (the public query, enumerated here).
    used = np.unique(poles.sample_poles)
    cells = used[sq.regular_triangulation(poles.centers[used], poles.radii[used] ** 2).simplices]
    six_edges = [[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]]
    pairs = np.unique(np.sort(cells[:, six_edges].reshape(-1, 2), axis=1), axis=0)
    assert raw.mesh.n_faces == int(np.sum(raw.labels[pairs[:, 0]] * raw.labels[pairs[:, 1]] == -1))
    # The old crust has them (the degenerate power vertices at the samples) ...
    assert zero_raw > 0.02 * raw.mesh.n_faces and coincident_raw > 0.1 * len(raw.mesh.vertices)
    # ... the merged one no coincident vertices, and zero-area faces only where a
    # true power face is that small (a sliver with all corners apart: under 0.1 %,
    # against 2-25 % before).
    assert coincident == 0
    assert zero < 1e-3 * merged.mesh.n_faces
    assert merged.mesh.n_faces < raw.mesh.n_faces
    for crust in (raw, merged):
        t = sq.topology(crust.mesh)
        assert crust.n_open_faces == 0 and crust.n_unlabeled == 0
        assert t.is_closed and t.is_oriented and t.components == 1
        assert t.genus == genus
    # The same surface: the vertices merged are rounding copies of one point
    # (spread below 1e-9 of the diagonal), so a face's area moves by at most that
    # times its perimeter, and the faces dropped have at most two distinct
    # corners (no area): below 1e-9 of the area, where the crust's own distance to
    # the surface is ~1e-3.
    assert area == pytest.approx(area_raw, rel=1e-9)
    np.testing.assert_array_equal(merged.labels, raw.labels)
    assert len(merged.face_poles) == merged.mesh.n_faces
    assert np.all(merged.labels[merged.face_poles[:, 0]] == 1)
    assert np.all(merged.labels[merged.face_poles[:, 1]] == -1)


def test_merge_degenerate_must_be_a_bool():
    s = sphere_samples(200)
    with pytest.raises(sq.InvalidInputError, match="merge_degenerate must be a bool, got 'yes'"):
        sq.power_crust(s, merge_degenerate="yes")  # type: ignore[arg-type]


# --------------------------------------------------------------------------------------
# noisy samples: sampling_ratio (powercrust's -R)
#
# Noise: Gaussian per coordinate, of a fraction of the sample spacing sqrt(area / n).
# The oracle is the sampled surface's genus (torus 1, double torus 2), and Theorem 14:
# the power shape is homotopy equivalent to the solid (Euler characteristic 1 - genus).
# Measured without the option on these very samples: the 10% double torus gets genus 3,
# the 20% torus genus 2 and the 20% double torus genus 5 (the 10% torus is right both ways).

NOISY_RATIO = 0.4


def noisy_double_torus(n: int, fraction: float, seed: int) -> np.ndarray:
    mesh = load_mesh("cgal/double-torus-example.off")
    p = sq.sample_surface(mesh, n, seed=seed).points
    spacing = np.sqrt(sq.face_areas(mesh).sum() / n)
    return p + fraction * spacing * np.random.default_rng(seed + 100).normal(size=p.shape)


def check_noisy_crust(points: np.ndarray, genus: int) -> None:
    pc = sq.power_crust(points, sampling_ratio=NOISY_RATIO)
    t = sq.topology(pc.mesh)
    assert t.is_closed and t.is_oriented and t.components == 1
    assert t.genus == genus
    assert pc.power_shape.euler_characteristic == 1 - genus
    assert pc.n_unlabeled == 0 and pc.n_open_faces == 0
    deferred = np.asarray(pc.deferred)
    assert deferred.any() and not deferred[np.asarray(pc.poles.from_box)].any()
    # deferred poles are in neither the crust nor the power shape, and lie on the side
    # of the crust their label says
    assert not deferred[np.asarray(pc.face_poles)].any()
    assert not deferred[np.asarray(pc.power_shape.vertices)].any()
    inside = sq.contains(pc.mesh, pc.poles.centers[deferred], method="winding_number")
    assert np.mean(inside == (pc.labels[deferred] > 0)) > 0.99
    assert np.all(pc.confidence[deferred] == 0)


def test_sampling_ratio_keeps_the_genus_under_noise_of_10_percent_of_the_spacing():
    check_noisy_crust(noisy_torus(10_000, 0.1, seed=0), genus=1)
    check_noisy_crust(noisy_double_torus(10_000, 0.1, seed=1), genus=2)


def test_sampling_ratio_keeps_the_genus_under_noise_of_20_percent_of_the_spacing():
    check_noisy_crust(noisy_torus(5_000, 0.2, seed=1), genus=1)
    check_noisy_crust(noisy_double_torus(5_000, 0.2, seed=4), genus=2)


def test_sampling_ratio_in_the_medial_axis():
    s = noisy_torus(5_000, 0.2, seed=1)
    ma = sq.medial_axis(s, sampling_ratio=NOISY_RATIO)
    assert ma.deferred is not None and ma.deferred.any()
    assert sq.topology(ma.crust).genus == 1
    assert ma.dual_shape.euler_characteristic == 0  # a solid torus (Theorem 14)
    # B_I: the inner poles that were not deferred
    inner = ma.poles.centers[(ma.labels > 0) & ~ma.deferred]
    assert np.array_equal(np.asarray(ma.inner_balls.centers), inner)
    assert "deferred" in ma.summary() and sq.medial_axis(s[:500]).deferred is None


def test_sampling_ratio_on_clean_samples_defers_nothing():
    s = torus_samples(6000, seed=2)
    pc = sq.power_crust(s, sampling_ratio=NOISY_RATIO)
    plain = sq.power_crust(s)
    assert not np.asarray(pc.deferred).any()
    assert np.array_equal(pc.labels, plain.labels)
    assert pc.mesh.n_faces == plain.mesh.n_faces


@pytest.mark.parametrize("bad", [0, -0.5, float("nan"), "0.4", True])
def test_sampling_ratio_must_be_a_positive_real(bad):
    with pytest.raises(sq.InvalidInputError, match="sampling_ratio"):
        sq.power_crust(sphere_samples(200), sampling_ratio=bad)
