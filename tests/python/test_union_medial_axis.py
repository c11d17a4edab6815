"""union_medial_axis: closed forms (one to four balls), a brute-force medial test on
small unions (two or more nearest boundary points on the axis, one off it), the medial
radii against union_distance, Theorem 14 (the axis of the inner polar balls has the
solid's Euler characteristic), convergence to known axes, and bad input."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from conftest import data_path
from oracles import inner_polar_balls
from scipy.spatial import cKDTree

TETRAHEDRON = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]]) / np.sqrt(8)


def segments_of(m: sq.UnionMedialAxis) -> set[tuple[tuple[float, ...], ...]]:
    return {tuple(sorted(tuple(np.round(m.points[i], 9)) for i in e)) for e in m.edges}


def test_one_ball_is_its_centre():
    m = sq.union_medial_axis([[1.0, -2.0, 0.5]], [0.7])
    assert m.points.tolist() == [[1.0, -2.0, 0.5]] and m.radii.tolist() == [0.7]
    assert len(m.edges) == 0 and m.n_polygons == 0 and m.euler_characteristic == 1


def test_two_balls():
    # Two balls that meet: their boundary is two caps and the circle where the spheres
    # cross. A point of the centres' segment sees the circle at one distance, and every
    # cap point farther (the caps' nearest points to it, along the rays from the
    # centres, lie inside the other ball); off the segment the nearest point is unique
    # (the nearer crease point or a cap point). So the axis is the closed segment,
    # whatever the radii, even with one centre inside the other ball.
    for r0, r1, d in [(1.0, 1.0, 1.5), (1.0, 0.4, 1.1), (2.0, 0.5, 1.9), (1.0, 0.3, 0.8)]:
        m = sq.union_medial_axis([[0, 0, 0], [d, 0, 0]], [r0, r1])
        assert segments_of(m) == {((0.0, 0.0, 0.0), (d, 0.0, 0.0))}
        assert sorted(m.radii.tolist()) == sorted([r0, r1])
        assert m.euler_characteristic == 1
    # Apart: two points. One inside the other: the big one's centre.
    m = sq.union_medial_axis([[0, 0, 0], [3, 0, 0]], [1.0, 1.0])
    assert len(m.points) == 2 and len(m.edges) == 0 and m.euler_characteristic == 2
    m = sq.union_medial_axis([[0, 0, 0], [0.2, 0, 0]], [1.0, 0.5])
    assert m.points.tolist() == [[0.0, 0.0, 0.0]] and m.radii.tolist() == [1.0]


def test_three_balls():
    # Three balls in a row-less triangle with a common point: the boundary has two
    # vertices, mirror images in the centres' plane, equidistant from every point of
    # it; the axis is the triangle of the centres.
    c = np.array([[0, 0, 0], [1.2, 0, 0], [0.5, 1.0, 0]])
    m = sq.union_medial_axis(c, np.ones(3))
    assert m.n_polygons == 1 and len(m.points) == 3
    assert sorted(map(tuple, m.points)) == sorted(map(tuple, c))
    assert m.euler_characteristic == 1
    # Pairwise but with no common point: a ring of three segments (chi 0).
    c = np.array([[0, 0, 0], [2, 0, 0], [1, np.sqrt(3), 0]])
    m = sq.union_medial_axis(c, np.full(3, 1.1))
    assert m.n_polygons == 0 and len(m.edges) == 3 and m.euler_characteristic == 0
    assert segments_of(m) == {tuple(sorted((tuple(np.round(c[i], 9)), tuple(np.round(c[j], 9)))))
                              for i, j in [(0, 1), (0, 2), (1, 2)]}


def test_four_balls_on_a_regular_tetrahedron():
    # Four unit balls on a regular tetrahedron of edge a with a common point: each face's
    # power edge leaves the union at one boundary vertex, on the face's outward axis at
    # height sqrt(1 - a^2 / 3) above the face, i.e. a / sqrt(24) + that from the centre.
    # The bisector of two of those vertices holds the edge of their two common spheres:
    # the axis is the six triangles from the edges to the centre, whose medial radius
    # is the distance to the four vertices.
    a = 1.5
    c = TETRAHEDRON * a + [0.3, -0.1, 2.0]
    m = sq.union_medial_axis(c, np.ones(4))
    assert (len(m.points), len(m.edges), m.n_polygons, m.euler_characteristic) == (5, 10, 6, 1)
    apex = np.argmax(np.linalg.norm(m.points[:, None] - c[None], axis=2).min(axis=1))
    np.testing.assert_allclose(m.points[apex], c.mean(axis=0), atol=1e-12)
    assert m.radii[apex] == pytest.approx(a / np.sqrt(24) + np.sqrt(1 - a * a / 3), rel=1e-12)
    sides = {tuple(sorted(map(tuple, np.round(m.points[m.polygon(k)], 9))))
             for k in range(m.n_polygons)}
    centre = tuple(np.round(c.mean(axis=0), 9))
    assert sides == {tuple(sorted([tuple(np.round(c[i], 9)), tuple(np.round(c[j], 9)), centre]))
                     for i in range(4) for j in range(i + 1, 4)}


def boundary_samples(c: np.ndarray, r: np.ndarray, per_ball: int, rng) -> np.ndarray:
    """Points on the spheres inside no other ball: a dense sample of the boundary."""
    d = rng.normal(size=(len(c), per_ball, 3))
    d /= np.linalg.norm(d, axis=2, keepdims=True)
    p = (c[:, None] + r[:, None, None] * d).reshape(-1, 3)
    owner = np.repeat(np.arange(len(c)), per_ball)
    inside = np.linalg.norm(p[:, None] - c[None], axis=2) < r[None] * (1 - 1e-12)
    inside[np.arange(len(p)), owner] = False
    return p[~inside.any(axis=1)]


def points_on(m: sq.UnionMedialAxis, count: int, rng) -> np.ndarray:
    """Points drawn on the axis's triangles (by area) and bare edges."""
    t = m.points[m.triangles]
    area = np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1)
    out = []
    if area.sum() > 0:
        k = rng.choice(len(t), size=count, p=area / area.sum())
        u, v = rng.random((2, count))
        flip = u + v > 1
        u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
        out.append(t[k, 0] + u[:, None] * (t[k, 1] - t[k, 0]) + v[:, None] * (t[k, 2] - t[k, 0]))
    in_triangle = {tuple(sorted(e)) for tri in m.triangles for e in
                   [(tri[0], tri[1]), (tri[1], tri[2]), (tri[0], tri[2])]}
    bare = np.array([e for e in m.edges if tuple(sorted(e)) not in in_triangle]).reshape(-1, 2)
    if len(bare):
        k = rng.integers(len(bare), size=count)
        s = rng.random(count)[:, None]
        out.append(m.points[bare[k, 0]] * (1 - s) + m.points[bare[k, 1]] * s)
    return np.concatenate(out)


def gradient(c: np.ndarray, r: np.ndarray, x: np.ndarray, h: float = 1e-7) -> np.ndarray:
    """Central differences of the exact distance to the boundary (union_distance). Off
    the axis the distance is smooth with a unit gradient; on a sheet whose two feet are
    seen at an angle theta the differences average the two sides' gradients: a vector
    of length cos(theta / 2) < 1."""
    steps = np.eye(3) * h
    return np.stack([(sq.union_distance(c, r, x + e) - sq.union_distance(c, r, x - e)) / (2 * h)
                     for e in steps], axis=1)


def small_union(seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    return rng.random((7, 3)) * 1.6, 0.55 + 0.35 * rng.random(7)


def check_two_feet(c: np.ndarray, r: np.ndarray, m: sq.UnionMedialAxis, rng) -> None:
    """The definition by brute force, with the exact distance to the boundary
    (union_distance, checked here against a dense sample of the boundary):
    * on the axis there are two feet: the distance has a kink, and its central
      differences are shorter than 1 (except near a sheet's rim, where the feet meet);
    * off the axis there is one: where the foot jumps between two points 0.01 apart
      (their gradients 20 degrees or more apart), the axis must pass between them, so
      every such pair lies within 0.05 of the complex; and away from the complex the
      gradient has length 1."""
    n = len(c)
    boundary = cKDTree(boundary_samples(c, r, 20_000, rng))
    spacing = np.sqrt(4 * np.pi * (r**2).sum() / boundary.n)
    probe = c[rng.integers(n, size=2000)] + rng.normal(size=(2000, 3)) * 0.4
    probe = probe[np.linalg.norm(probe[:, None] - c[None], axis=2).min(axis=1) > 1e-3]
    np.testing.assert_allclose(np.abs(sq.union_distance(c, r, probe)), boundary.query(probe)[0],
                               atol=2 * spacing)

    on = points_on(m, 400, rng)
    assert np.all(sq.union_distance(c, r, on) < 0)
    kinked = np.linalg.norm(gradient(c, r, on), axis=1) < 1 - 1e-4
    assert kinked.mean() > 0.9, kinked.mean()

    x = c[rng.integers(n, size=6000)] + rng.normal(size=(6000, 3)) * 0.4
    x = x[sq.union_distance(c, r, x) < -0.03]  # x + step stays inside, 0.02 deep
    step = rng.normal(size=x.shape)
    step *= 0.01 / np.linalg.norm(step, axis=1, keepdims=True)
    g0, g1 = gradient(c, r, x), gradient(c, r, x + step)
    near = cKDTree(points_on(m, 40_000, rng)).query(x)[0]
    cosine = np.einsum("ij,ij->i", g0, g1) / np.linalg.norm(g0, axis=1) / np.linalg.norm(g1, axis=1)
    jumps = cosine < np.cos(np.radians(20))
    assert jumps.sum() >= 10 and near[jumps].max() < 0.05, near[jumps].max()
    away = near > 0.05
    assert away.sum() > 1000
    np.testing.assert_allclose(np.linalg.norm(g0[away], axis=1), 1, atol=1e-5)


@pytest.mark.parametrize("seed", range(4))
def test_brute_force_two_feet_on_the_axis_one_off_it(seed):
    # On small random unions of 7 balls (see check_two_feet).
    c, r = small_union(seed)
    rng = np.random.default_rng(seed)
    check_two_feet(c, r, sq.union_medial_axis(c, r), rng)


@pytest.mark.parametrize("seed", range(4))
def test_medial_radii_are_the_distances_to_the_boundary(seed):
    # Each point's radius is its distance to the boundary: no boundary sample is nearer,
    # and one is within a sample spacing; away from the centres, union_distance's exact
    # value. (At a centre the boundary is a radius away, as far as its sphere.)
    rng = np.random.default_rng(100 + seed)
    c = rng.random((12, 3)) * 2
    r = 0.5 + 0.4 * rng.random(12)
    m = sq.union_medial_axis(c, r)
    boundary = cKDTree(boundary_samples(c, r, 20_000, rng))
    spacing = np.sqrt(4 * np.pi * (r**2).sum() / boundary.n)
    nearest = boundary.query(m.points)[0]
    assert np.all(nearest >= m.radii * (1 - 1e-12)) and np.all(nearest <= m.radii + spacing)
    gap = np.linalg.norm(m.points[:, None] - c[None], axis=2)
    centre = gap.min(axis=1) == 0
    np.testing.assert_array_equal(m.radii[centre], r[gap[centre].argmin(axis=1)])
    np.testing.assert_allclose(m.radii[~centre], -sq.union_distance(c, r, m.points[~centre]),
                               rtol=1e-9, atol=1e-12)


def sphere_sample(n: int, rng) -> tuple[np.ndarray, np.ndarray]:
    normals = rng.normal(size=(n, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    return normals.copy(), normals


def torus_sample(n: int, rng, big: float = 1.0, small: float = 0.4):
    u, v = rng.random((2, 4 * n)) * 2 * np.pi
    keep = rng.random(4 * n) < (big + small * np.cos(v)) / (big + small)
    u, v = u[keep][:n], v[keep][:n]
    normals = np.column_stack([np.cos(v) * np.cos(u), np.cos(v) * np.sin(u), np.sin(v)])
    ring = big + small * np.cos(v)
    return np.column_stack([ring * np.cos(u), ring * np.sin(u), small * np.sin(v)]), normals


# The inner polar balls of a sample are degenerate: the spheres meet many at a time at
# the samples, and the centres of the polar balls of one Voronoi face of the samples
# are coplanar (flat tetrahedra in K lying in a bisector of two boundary vertices).
# These tests failed before union_medial_axis decided those cases consistently with K
# (torus, 400 samples: chi -226).


# Open (issue 17 part 1): at 3,000 samples the sphere's axis has chi -1 and the torus's
# 1, still one or two off; the cases reduced from them (test_near_concentric_polar_balls
# and its like: many nearly concentric balls of a sphere sample, in flat or nearly flat
# tetrahedra of K) show it is the degenerate clipping, not the rule.
STILL_OFF = pytest.mark.xfail(strict=True, reason="M_I's Euler characteristic on the polar "
                              "balls of 3,000 sphere / torus samples: -1 / 1 (open defect)")


@pytest.mark.parametrize("shape, chi", [pytest.param("sphere", 1, marks=STILL_OFF),
                                        pytest.param("torus", 0, marks=STILL_OFF),
                                        ("double_torus", -1)])
def test_theorem_14_euler_characteristic_of_the_inner_polar_balls_axis(shape, chi):
    # Amenta & Kolluri, Theorem 14: M_I, the medial axis of the union of the inner polar
    # balls of a dense sample, is homotopy equivalent to the solid: ball 1, solid torus
    # 0, solid double torus -1.
    rng = np.random.default_rng(12)
    if shape == "double_torus":
        mesh = sq.load(data_path("cgal/double-torus-example.off"))
        assert sq.topology(mesh).genus == 2
        p = sq.sample_surface(mesh, 6000, seed=5).points
        p = p + rng.normal(scale=1e-5, size=p.shape)
        m = sq.medial_axis(p, mesh=mesh, union_axis=True).union_medial_axis
        assert m is not None
    else:
        p, normals = sphere_sample(3000, rng) if shape == "sphere" else torus_sample(3000, rng)
        p = p + rng.normal(scale=1e-4, size=p.shape)
        c, r = inner_polar_balls(p, normals)
        m = sq.union_medial_axis(c, r)
    assert m.euler_characteristic == chi


def capsule_sample(n: int, rng, half: float = 0.6, radius: float = 0.4) -> np.ndarray:
    """Area-uniform samples of a capsule along z: a cylinder of length 2 half and two caps."""
    side = 2 * np.pi * radius * 2 * half
    on_side = rng.random(n) < side / (side + 4 * np.pi * radius**2)
    t = rng.random(n) * 2 * np.pi
    p = np.column_stack([radius * np.cos(t), radius * np.sin(t), (2 * rng.random(n) - 1) * half])
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    cap = d * radius + np.column_stack([np.zeros((n, 2)), np.sign(d[:, 2]) * half])
    return np.where(on_side[:, None], p, cap)


BOX = np.array([1.0, 0.7, 0.45])


def box_sample(n: int, rng) -> np.ndarray:
    a = BOX
    area = np.array([a[1] * a[2], a[0] * a[2], a[0] * a[1]])
    axis = rng.choice(3, size=n, p=area / area.sum())
    p = (2 * rng.random((n, 3)) - 1) * a
    p[np.arange(n), axis] = np.where(rng.random(n) < 0.5, -1, 1) * a[axis]
    return p


def distance_to_axis(shape: str, x: np.ndarray) -> np.ndarray:
    """Distance to the true medial axis: the centre, the capsule's segment, the core
    circle; for the box, half the gap between the two nearest faces' distances times
    sqrt(2) (the distance to the bisector of two perpendicular faces, exact near the
    sheets)."""
    if shape == "sphere":
        return np.linalg.norm(x, axis=1)
    if shape == "capsule":
        return np.hypot(np.hypot(x[:, 0], x[:, 1]), np.maximum(np.abs(x[:, 2]) - 0.6, 0))
    if shape == "torus":
        return np.hypot(np.hypot(x[:, 0], x[:, 1]) - 1.0, x[:, 2])
    faces = np.sort(np.concatenate([BOX - x, BOX + x], axis=1), axis=1)
    return (faces[:, 1] - faces[:, 0]) / np.sqrt(2)


SAMPLERS = {"sphere": lambda n, rng: sphere_sample(n, rng)[0], "capsule": capsule_sample,
            "torus": lambda n, rng: torus_sample(n, rng)[0], "box": box_sample}
DENSITIES = (1000, 4000)


OPEN = pytest.mark.xfail(strict=True, reason="open: the pipeline's inner balls keep poles far "
                         "from the axis (the dual shape's vertices reach as far), and M_I's "
                         "median does not fall on the sphere; see the printed table")


@pytest.mark.parametrize("shape", [pytest.param(s, marks=OPEN) for s in ("sphere", "capsule", "torus")]
                         + ["box"])
def test_convergence_to_the_known_medial_axis(shape):
    # As the sample grows denser, M_I moves to the shape's medial axis: the largest
    # distance from its points to the true axis (one-sided Hausdorff) falls. The dual
    # shape's vertices (the inner poles it keeps) at the same densities, for comparison.
    rows = []
    for n in DENSITIES:
        rng = np.random.default_rng(n)
        p = SAMPLERS[shape](n, rng)
        ma = sq.medial_axis(p + rng.normal(scale=1e-5, size=p.shape), union_axis=True)
        m, k = ma.union_medial_axis, ma.dual_shape
        assert m is not None
        rows.append((n, distance_to_axis(shape, m.points).max(),
                     np.median(distance_to_axis(shape, m.points)),
                     distance_to_axis(shape, ma.inner_balls.centers[k.vertices]).max(),
                     m.euler_characteristic))
    print(f"\n{shape}: samples, M_I max / median distance to the axis, dual shape max, M_I chi")
    for row in rows:
        print(f"  {row[0]:>6} {row[1]:.4f} {row[2]:.4f} {row[3]:.4f} {row[4]}")
    assert rows[-1][1] < 0.6 * rows[0][1] and rows[-1][2] < rows[0][2]


@pytest.mark.parametrize("shape, seed", [("torus", 1), ("torus", 2), ("sphere", 1)])
def test_euler_characteristic_of_the_polar_balls_of_small_samples(shape, seed):
    # Theorem 14 at 400 samples (the torus's case was chi -226 before), with scipy's poles.
    rng = np.random.default_rng(seed)
    p, normals = torus_sample(400, rng) if shape == "torus" else sphere_sample(400, rng)
    c, r = inner_polar_balls(p + rng.normal(scale=1e-4, size=p.shape), normals)
    assert sq.union_medial_axis(c, r).euler_characteristic == (0 if shape == "torus" else 1)


def test_euler_characteristic_of_random_unions():
    for seed in range(60):
        rng = np.random.default_rng(seed)
        n = 5 + seed % 20
        c, r = rng.random((n, 3)) * 2, 0.3 + 0.4 * rng.random(n)
        assert sq.union_medial_axis(c, r).euler_characteristic == \
            sq.dual_shape(c, r).euler_characteristic


def test_bad_input():
    with pytest.raises(sq.InvalidInputError, match=r"radii must have shape \(2,\)"):
        sq.union_medial_axis(np.zeros((2, 3)), [1.0])
    with pytest.raises(sq.InvalidInputError, match=r"radii\[1\] must be finite and >= 0"):
        sq.union_medial_axis(np.zeros((2, 3)), [1.0, -1.0])
    with pytest.raises(sq.InvalidInputError, match=r"centers"):
        sq.union_medial_axis([[0, 0, np.nan]], [1.0])
    empty = sq.union_medial_axis(np.zeros((0, 3)), np.zeros(0))
    assert len(empty.points) == 0 and empty.euler_characteristic == 0


# Four balls whose spheres all pass through one point X outside their centres'
# tetrahedron (X beyond the face opposite the last centre). The boundary vertices are
# X and the mirror images of X in the planes of the three faces through the last
# centre (the fourth mirror lies inside the last ball). The whole tetrahedron is in
# X's Voronoi cell, and those three faces lie on the bisectors of X and the mirrors:
# the axis is the three faces (a disc, chi 1). The power vertex of the four balls is
# X with power 0 up to rounding: K may hold the tetrahedron or not, by the last bit.
THROUGH_X = np.array([[0.9, -0.3, 0.25], [-0.2, 0.95, 0.3], [-0.8, -0.7, 0.35], [0.05, 0.1, 1.1]])


@pytest.mark.parametrize("seed", range(6))
def test_four_spheres_through_one_boundary_point(seed):
    rng = np.random.default_rng(seed)
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    x = rng.normal(size=3)
    c = THROUGH_X @ q.T * (0.5 + rng.random()) + x
    r = np.linalg.norm(c - x, axis=1)
    m = sq.union_medial_axis(c, r)
    assert m.euler_characteristic == 1
    faces = {tuple(sorted(map(tuple, np.round(m.points[m.polygon(k)], 9))))
             for k in range(m.n_polygons)}
    assert faces == {tuple(sorted(map(tuple, np.round(c[[i, j, 3]], 9))))
                     for i, j in [(0, 1), (0, 2), (1, 2)]}
    if seed == 0:
        check_two_feet(c, r, m, rng)


# Four of the inner polar balls of an 80-sample sphere (found by deleting balls while
# the Euler characteristic stayed wrong): radii about 1, centres within 3e-4 of each
# other, the four spheres through one sample. Each triangle of centres puts its power
# point a radius away; computed in double, the sample's copies from the four triangles
# fell 7e-9 apart and the axis got a spurious sheet between them (chi 0).
NEAR_CONCENTRIC = (
    np.array([[9.8921919465672081e-05, 3.0577194856329371e-05, -7.2697608408556214e-05],
              [8.5610689344178814e-05, 2.2158416712492190e-05, -8.0454206853763921e-05],
              [1.7996990337854069e-04, -8.5709137849110384e-05, -1.4977056719978066e-04],
              [2.6362692210135652e-04, -1.3057240147607008e-04, -3.4692582640127867e-04]]),
    np.array([0.9998269124792295, 0.9998359548079443, 0.9997166352509109, 0.9995643422261367]))


def test_near_concentric_polar_balls():
    # Every ball holds every centre: the union is star-shaped, so contractible (chi 1).
    c, r = NEAR_CONCENTRIC
    assert np.all(np.linalg.norm(c[:, None] - c[None], axis=2) < r.min())
    assert sq.union_medial_axis(c, r).euler_characteristic == 1


# Nine inner polar balls of an 80-sample sphere (seed 5), reduced the same way: the
# smallest known case of the open defect (chi 0). Its tetrahedra in K are not flat
# (volume / longest edge^3 >= 1e-4), so the fold of flat tetrahedra does not apply.
NINE_NEAR_CONCENTRIC = (
    np.array([[-1.7983809000421402e-05, -5.2289455488463421e-04, 4.3449311610443964e-04],
              [-3.2623197360748257e-05, -6.1612141303968304e-04, 3.2541443215738930e-04],
              [5.3748626895111506e-05, -4.5145188591433350e-04, 2.4758823268133945e-04],
              [4.1135143722315082e-04, -1.5566002736056017e-04, 2.0523148634432609e-04],
              [1.5188319789961602e-03, -1.6848452876503384e-03, 8.1962497153924285e-04],
              [4.7102288000344661e-04, -2.6286077112058770e-04, 1.9114119376099914e-04],
              [-6.7342647995984745e-04, 9.7457378055276767e-04, -3.9291858775242217e-04],
              [5.0534730670792616e-05, -3.4251498754889198e-04, 1.3143659434677879e-04],
              [9.6778871669211172e-04, -1.7470668953175617e-03, 4.2194661286207857e-03]]),
    np.array([0.9993697038059308, 0.9993845739735818, 0.999547246693442, 0.9995377602325339,
              0.9977469943749427, 0.9994601161864348, 0.9988513246256664, 0.9996411653148597,
              0.9957293726108403]))


@pytest.mark.xfail(strict=True, reason="open defect: chi 0 on these nine polar balls")
def test_nine_near_concentric_polar_balls():
    c, r = NINE_NEAR_CONCENTRIC
    assert np.all(np.linalg.norm(c[:, None] - c[None], axis=2) < r.min())  # star-shaped
    assert sq.union_medial_axis(c, r).euler_characteristic == 1
