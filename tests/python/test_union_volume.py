"""union_volume: closed forms (two balls, disjoint, nested, chains), an independent
Monte Carlo in numpy, our own Monte Carlo's error bar, invariants."""

from __future__ import annotations

import numpy as np
import pytest
import shapequery as sq
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial import cKDTree


def ball(r: float) -> float:
    return 4.0 / 3.0 * np.pi * r**3


def lens(r1: float, r2: float, d: float) -> float:
    """Volume of the intersection of two balls (closed form)."""
    if d >= r1 + r2:
        return 0.0
    if d <= abs(r1 - r2):
        return ball(min(r1, r2))
    return np.pi * (r1 + r2 - d) ** 2 * (
        d**2 + 2 * d * (r1 + r2) - 3 * (r1 - r2) ** 2
    ) / (12 * d)


def box_monte_carlo(c: np.ndarray, r: np.ndarray, n: int, seed: int) -> tuple[float, float]:
    """Independent estimate: uniform points in the bounding box, cKDTree for membership."""
    rng = np.random.default_rng(seed)
    lo, hi = (c - r[:, None]).min(0), (c + r[:, None]).max(0)
    x = lo + (hi - lo) * rng.random((n, 3))
    tree = cKDTree(c)
    candidates = tree.query_ball_point(x, r.max())
    inside = np.array([any(np.linalg.norm(c[j] - p) <= r[j] for j in js)
                       for p, js in zip(x, candidates)])
    frac = inside.mean()
    vol = float(np.prod(hi - lo))
    return vol * frac, vol * np.sqrt(frac * (1 - frac) / n)


def test_two_unit_balls_at_distance_one():
    u = sq.union_volume([[0, 0, 0], [1, 0, 0]], [1.0, 1.0])
    assert u.volume == pytest.approx(7.068583, abs=1e-6)
    assert u.volume == pytest.approx(2 * ball(1) - lens(1, 1, 1), rel=1e-13)
    assert u.standard_error == 0 and u.method == "exact"
    assert u.ball_volumes.sum() == pytest.approx(u.volume, rel=1e-14)


@pytest.mark.parametrize("r1, r2, d", [(1, 1, 1), (1, 0.5, 1.2), (2, 0.7, 1.5), (1, 1, 1.999),
                                       (1, 1, 1e-3), (3, 1, 2.5)])
def test_two_balls_closed_form_inside_a_triangulated_set(r1, r2, d):
    # Far-away extra balls make the centres span 3-D: the regular triangulation path.
    far = np.array([[50, 0, 0], [0, 50, 0], [0, 0, 50]], dtype=float)
    c = np.vstack([[[0, 0, 0], [d, 0, 0]], far])
    r = np.array([r1, r2, 1, 1, 1])
    u = sq.union_volume(c, r)
    assert u.volume == pytest.approx(ball(r1) + ball(r2) - lens(r1, r2, d) + 3 * ball(1), rel=1e-12)
    # and alone (collinear centres: the pairs of intersecting balls)
    alone = sq.union_volume(c[:2], r[:2])
    assert alone.volume == pytest.approx(ball(r1) + ball(r2) - lens(r1, r2, d), rel=1e-12)


def test_disjoint_nested_and_identical_balls():
    rng = np.random.default_rng(1)
    c = rng.random((30, 3)) * 100
    r = rng.uniform(0.1, 0.5, 30)  # far apart: disjoint
    assert sq.union_volume(c, r).volume == pytest.approx(ball(r).sum(), rel=1e-12)
    # Nested: small balls inside big ones add nothing; the small ones get 0.
    inner_c = c + rng.uniform(-0.02, 0.02, c.shape)
    cc = np.vstack([c, inner_c])
    rr = np.concatenate([r, r * 0.5])
    u = sq.union_volume(cc, rr)
    assert u.volume == pytest.approx(ball(r).sum(), rel=1e-12)
    assert np.all(u.ball_volumes[30:] == 0)
    # Identical balls count once.
    u2 = sq.union_volume(np.vstack([c, c]), np.concatenate([r, r]))
    assert u2.volume == pytest.approx(ball(r).sum(), rel=1e-12)


def test_chain_by_inclusion_exclusion():
    # Balls along a noisy line, each meeting only its neighbours: V = sum - lenses.
    k = 12
    rng = np.random.default_rng(2)
    c = np.column_stack([np.arange(k) * 1.5, rng.uniform(-0.1, 0.1, k), rng.uniform(-0.1, 0.1, k)])
    r = rng.uniform(0.8, 1.0, k)
    d = np.linalg.norm(np.diff(c, axis=0), axis=1)
    assert np.all(np.linalg.norm(c[2:] - c[:-2], axis=1) > r[2:] + r[:-2])
    expected = ball(r).sum() - sum(lens(r[i], r[i + 1], d[i]) for i in range(k - 1))
    assert sq.union_volume(c, r).volume == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_random_sets_against_an_independent_monte_carlo(seed):
    rng = np.random.default_rng(seed)
    n = 60
    c = rng.random((n, 3))
    r = rng.uniform(0.05, 0.25, n)
    exact = sq.union_volume(c, r)
    est, err = box_monte_carlo(c, r, 40000, seed)
    assert abs(exact.volume - est) < 4.5 * err
    ours = sq.union_volume(c, r, method="monte_carlo", samples=200000, seed=seed)
    assert ours.ball_volumes is None and ours.method == "monte_carlo"
    assert abs(exact.volume - ours.volume) < 4.5 * ours.standard_error
    assert ours.standard_error < 0.01 * exact.volume
    # Per-ball pieces: within the ball, sum to the union.
    assert np.all(exact.ball_volumes <= ball(r) * (1 + 1e-12))
    assert exact.ball_volumes.sum() == pytest.approx(exact.volume, rel=1e-13)


def test_per_ball_pieces_match_monte_carlo_ownership():
    # Piece i = points of ball i whose power is smallest for ball i.
    rng = np.random.default_rng(5)
    c = rng.random((20, 3))
    r = rng.uniform(0.1, 0.3, 20)
    u = sq.union_volume(c, r)
    lo, hi = (c - r[:, None]).min(0), (c + r[:, None]).max(0)
    x = lo + (hi - lo) * rng.random((200000, 3))
    power = ((x[:, None, :] - c[None]) ** 2).sum(-1) - r**2
    owner = power.argmin(1)
    inside = power[np.arange(len(x)), owner] <= 0
    frac = np.bincount(owner[inside], minlength=20) / len(x)
    vol = np.prod(hi - lo)
    sigma = vol * np.sqrt(np.maximum(frac, 1e-6) / len(x))
    assert np.all(np.abs(u.ball_volumes - vol * frac) < 5 * sigma)


def test_grid_of_equal_balls_is_exact_despite_cospherical_centres():
    # 3x3x3 grid of unit spacing, radius 0.5: balls just touch -> the sum.
    g = np.array([[x, y, z] for x in range(3) for y in range(3) for z in range(3)], float)
    assert sq.union_volume(g, np.full(27, 0.5)).volume == pytest.approx(27 * ball(0.5), rel=1e-12)
    # radius 0.6: each touching pair overlaps by a lens; no three balls share a point
    # (the diagonal neighbours are sqrt(2) > 1.2 apart), so inclusion-exclusion is exact.
    pairs = 3 * 3 * 2 * 3  # axis-parallel neighbour pairs
    expected = 27 * ball(0.6) - pairs * lens(0.6, 0.6, 1.0)
    assert sq.union_volume(g, np.full(27, 0.6)).volume == pytest.approx(expected, rel=1e-12)


def test_threads_do_not_change_the_answer():
    rng = np.random.default_rng(3)
    c = rng.random((3000, 3))
    r = rng.uniform(0.01, 0.05, 3000)
    a = sq.union_volume(c, r, threads=1)
    b = sq.union_volume(c, r, threads=2)
    assert a.volume == pytest.approx(b.volume, rel=1e-12)


def test_zero_radii_and_empty_input():
    assert sq.union_volume(np.zeros((0, 3)), np.zeros(0)).volume == 0
    c = np.eye(3)
    assert sq.union_volume(c, np.zeros(3)).volume == 0
    assert sq.union_volume(np.vstack([c, [[5, 5, 5]]]), [0, 0, 0, 1]).volume == pytest.approx(ball(1))


@given(st.integers(0, 2**32 - 1))
def test_invariant_under_rigid_motion_and_reordering(seed):
    rng = np.random.default_rng(seed)
    n = 15
    c = rng.random((n, 3))
    r = rng.uniform(0.1, 0.4, n)
    v = sq.union_volume(c, r).volume
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    perm = rng.permutation(n)
    moved = sq.union_volume(c[perm] @ q.T + rng.normal(size=3) * 10, r[perm]).volume
    assert moved == pytest.approx(v, rel=1e-10)
    # monotone: adding a ball never shrinks the union
    more = sq.union_volume(np.vstack([c, rng.random((1, 3))]), np.append(r, 0.2)).volume
    assert more >= v * (1 - 1e-12)


def test_bad_input():
    c = np.random.default_rng(0).random((5, 3))
    with pytest.raises(sq.InvalidInputError, match=r"^radii\[2\] must be finite and >= 0, got -1"):
        sq.union_volume(c, [1, 1, -1, 1, 1])
    with pytest.raises(sq.InvalidInputError, match=r"^radii\[1\] must be finite"):
        sq.union_volume(c, [1, np.nan, 1, 1, 1])
    with pytest.raises(sq.InvalidInputError, match=r"^radii must have shape \(5,\)"):
        sq.union_volume(c, [1, 1])
    with pytest.raises(sq.InvalidInputError, match=r"^method must be one of"):
        sq.union_volume(c, np.ones(5), method="grid")  # type: ignore[arg-type]
    with pytest.raises(sq.InvalidInputError, match=r"^samples must be an integer >= 2"):
        sq.union_volume(c, np.ones(5), method="monte_carlo", samples=1)
    with pytest.raises(sq.InvalidInputError, match=r"^seed must be"):
        sq.union_volume(c, np.ones(5), seed=-1)


def test_monte_carlo_is_deterministic_whatever_the_threads(monkeypatch):
    rng = np.random.default_rng(9)
    c = rng.random((50, 3))
    r = rng.uniform(0.1, 0.2, 50)
    monkeypatch.setenv("SHAPEQUERY_NUM_THREADS", "1")
    one = sq.union_volume(c, r, method="monte_carlo", samples=150000, seed=4)
    monkeypatch.setenv("SHAPEQUERY_NUM_THREADS", "3")
    three = sq.union_volume(c, r, method="monte_carlo", samples=150000, seed=4)
    assert one == three
    other = sq.union_volume(c, r, method="monte_carlo", samples=150000, seed=5)
    assert other.volume != one.volume


@pytest.mark.parametrize("a", [0.3, 0.5, 0.8])
def test_cube_corner_balls_against_quadrature(a):
    # Unit balls at the corners (+-a)^3: by symmetry the union is 8 copies of the
    # corner ball cut by the positive octant (its power cell), integrated here by
    # adaptive quadrature of the chord lengths (kinks passed to quad). Cospherical
    # centres and several power planes through one point: degenerate faces.
    from scipy.integrate import quad

    lo = max(0.0, a - 1)

    def chord(y: float, x: float) -> float:
        h2 = 1 - (x - a) ** 2 - (y - a) ** 2
        if h2 <= 0:
            return 0.0
        h = np.sqrt(h2)
        return max(0.0, a + h - max(0.0, a - h))

    def inner(x: float) -> float:
        w2 = 1 - (x - a) ** 2
        if w2 <= 0:
            return 0.0
        w = np.sqrt(w2)
        y0, y1 = max(lo, a - w), a + w
        k2 = w2 - a * a
        kinks = [p for p in ([a - np.sqrt(k2), a + np.sqrt(k2)] if k2 > 0 else []) if y0 < p < y1]
        return quad(chord, y0, y1, args=(x,), points=kinks or None, epsabs=1e-13,
                    epsrel=1e-13, limit=200)[0]

    xk = [p for p in (a - np.sqrt(1 - a * a), a + np.sqrt(1 - a * a)) if lo < p < a + 1]
    piece = quad(inner, lo, a + 1, points=xk or None, epsabs=1e-12, epsrel=1e-12, limit=200)[0]
    corners = np.array([[x, y, z] for x in (-a, a) for y in (-a, a) for z in (-a, a)])
    u = sq.union_volume(corners, np.ones(8))
    assert u.volume == pytest.approx(8 * piece, rel=1e-10)
    assert u.ball_volumes == pytest.approx(np.full(8, piece), rel=1e-10)


@given(st.integers(0, 2**32 - 1), st.sampled_from([0.0, 1e5]))
def test_bounds_and_far_offsets(seed, offset):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(5, 40))
    c = rng.random((n, 3))
    r = rng.uniform(0.05, 0.5, n)
    u = sq.union_volume(c + offset, r)
    assert ball(r).max() * (1 - 1e-12) <= u.volume <= ball(r).sum() * (1 + 1e-12)
    assert np.all(u.ball_volumes >= 0)
    assert u.volume == pytest.approx(sq.union_volume(c, r).volume, rel=1e-8)


@pytest.mark.parametrize("method", ["exact", "monte_carlo"])
def test_a_volume_beyond_float64_is_refused_not_inf(method):
    # radii of 1e110 square to a finite power weight, but a ball's volume is ~4e330
    centers = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]]) * 1e110
    with pytest.raises(sq.InvalidInputError, match=r"^the union's volume exceeds the float64"):
        sq.union_volume(centers, np.full(4, 1e110), method=method, samples=100)
    # the largest representable case still answers: one ball of radius 3e102
    r = 3e102
    v = sq.union_volume(centers[:1], [r], method=method, samples=100).volume
    assert v == pytest.approx(4 / 3 * np.pi * r**3, rel=1e-12)
