"""Independent oracles shared by the test files: numpy and scipy versions of the documented
definitions, brute-force references on small input, closed-form solids' integrals, and the
record invariants several queries share. Test files import them from here (never from each
other), as trimesh's tests/generic.py serves its tests. Nothing here calls the code under test
to produce an expected value, except where a function checks a record's own invariants.
"""

from __future__ import annotations

import itertools
import os
import subprocess
import sys
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest
import shapequery as sq


class Peer:
    """A peer library imported at first use: the tests of a module that never touch it run
    without it, and those that do are skipped when it is absent."""

    def __init__(self, name: str) -> None:
        self._name = name

    def _module(self) -> ModuleType:
        return pytest.importorskip(self._name)

    def __getattr__(self, attr: str):
        return getattr(self._module(), attr)


scipy_spatial = Peer("scipy.spatial")

# --------------------------------------------------------------------------------------
# from conftest.py

def edge_face_counts(offsets: np.ndarray, indices: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distinct undirected edges (sorted pairs) and how many face sides use each."""
    offsets = np.asarray(offsets)
    indices = np.asarray(indices)
    sizes = np.diff(offsets)
    face_of = np.repeat(np.arange(len(sizes)), sizes)
    pos = np.arange(len(indices))
    nxt = np.where(pos + 1 == offsets[face_of + 1], offsets[face_of], pos + 1)
    lo = np.minimum(indices, indices[nxt])
    hi = np.maximum(indices, indices[nxt])
    n = int(indices.max(initial=0)) + 1
    keys, counts = np.unique(lo * n + hi, return_counts=True)  # one int64 per edge: fast
    return np.stack([keys // n, keys % n], axis=1).reshape(-1, 2), counts


def euler_characteristic(offsets: np.ndarray, indices: np.ndarray) -> int:
    """V - E + F on the polygons as given (referenced vertices only), by numpy."""
    edges, _ = edge_face_counts(offsets, indices)
    n_faces = len(offsets) - 1
    return int(len(np.unique(indices)) - len(edges) + n_faces)


def as_csr(vertices, faces) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """CSR arrays of an (m, k) array or a list of faces."""
    faces = [list(map(int, f)) for f in faces]
    sizes = [len(f) for f in faces]
    offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    indices = np.array([i for f in faces for i in f], dtype=np.int64)
    return np.asarray(vertices, dtype=np.float64), offsets, indices


def scatter_add(index: np.ndarray, values: np.ndarray, length: int) -> np.ndarray:
    """out[i] = sum of values[j] with index[j] == i, for (k, 3) values (np.add.at, but fast)."""
    return np.stack(
        [np.bincount(index, weights=values[:, c], minlength=length) for c in range(3)], axis=1
    )


def reference_corner_angles(vertices, offsets, indices) -> np.ndarray:
    """Interior angle of every corner (CSR order), by numpy, from the documented definition.

    The angle between the edges to the next and the previous corner; in a face of more
    than 3 corners a corner whose turn (next - here) x (prev - here) opposes the face's
    Newell vector is reflex and gets 2*pi minus it; corners with a zero-length edge share
    equally what the other corners leave of (k - 2) * pi.
    """
    vertices = np.asarray(vertices, dtype=np.float64)
    offsets = np.asarray(offsets)
    indices = np.asarray(indices)
    if len(indices) == 0:
        return np.zeros(0)
    sizes = np.diff(offsets)
    face_of = np.repeat(np.arange(len(sizes)), sizes)
    pos = np.arange(len(indices))
    first, last = offsets[face_of], offsets[face_of + 1] - 1
    nxt = np.where(pos == last, first, pos + 1)
    prv = np.where(pos == first, last, pos - 1)
    p = vertices[indices]
    a, b = p[nxt] - p, p[prv] - p
    c = np.cross(a, b)
    theta = np.arctan2(np.linalg.norm(c, axis=1), np.einsum("ij,ij->i", a, b))
    rel = p - p[first]
    newell = scatter_add(face_of, np.cross(rel, rel[nxt]), len(sizes))
    reflex = (sizes[face_of] > 3) & (np.einsum("ij,ij->i", c, newell[face_of]) < 0)
    theta = np.where(reflex, 2 * np.pi - theta, theta)
    undefined = (np.einsum("ij,ij->i", a, a) == 0) | (np.einsum("ij,ij->i", b, b) == 0)
    defined_sum = np.bincount(face_of, weights=np.where(undefined, 0, theta), minlength=len(sizes))
    n_undefined = np.bincount(face_of, weights=undefined, minlength=len(sizes))
    rest = (sizes - 2) * np.pi - defined_sum
    share = np.where(rest > 0, rest / np.maximum(n_undefined, 1), 0.0)
    return np.where(undefined, share[face_of], theta)


def reference_deficits(vertices, offsets, indices, boundary: str = "gauss_bonnet") -> np.ndarray:
    """Angle deficits from reference_corner_angles and the rule stated in the docs:
    2*pi minus the angle sum at every referenced vertex ("ignore"), plus, for
    "gauss_bonnet", (c - 2) * pi / 2 for every edge end at the vertex, c being the
    number of faces of the edge."""
    n = len(vertices)
    indices = np.asarray(indices)
    theta = reference_corner_angles(vertices, offsets, indices)
    used = np.bincount(indices, minlength=n) > 0
    deficit = 2 * np.pi * used - np.bincount(indices, weights=theta, minlength=n)
    if boundary == "gauss_bonnet" and len(indices):
        edges, counts = edge_face_counts(offsets, indices)
        term = (counts - 2) * np.pi / 2
        deficit += np.bincount(edges[:, 0], weights=term, minlength=n)
        deficit += np.bincount(edges[:, 1], weights=term, minlength=n)
    return deficit


def newell_reference(points: np.ndarray) -> np.ndarray:
    """Newell's normal by the textbook edge formula N_x = sum (y_i - y_j)(z_i + z_j), ...
    (j = i + 1 cyclically): twice the vector area, written without the fan."""
    p = np.asarray(points, dtype=np.float64)
    q = np.roll(p, -1, axis=0)
    return np.array(
        [
            np.sum((p[:, 1] - q[:, 1]) * (p[:, 2] + q[:, 2])),
            np.sum((p[:, 2] - q[:, 2]) * (p[:, 0] + q[:, 0])),
            np.sum((p[:, 0] - q[:, 0]) * (p[:, 1] + q[:, 1])),
        ]
    )


def shoelace(xy: np.ndarray) -> float:
    """Signed area of a planar polygon given by 2-D coordinates."""
    x, y = np.asarray(xy, dtype=np.float64).T
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def unit(x):
    x = np.asarray(x, dtype=np.float64)
    n = np.linalg.norm(x, axis=-1, keepdims=True)
    return np.divide(x, n, out=np.zeros_like(x), where=n > 0)


def reference_vertex_normals(vertices, offsets, indices, weighting):
    """The documented definition in numpy: sum over corners of weight * unit face normal,
    normalised; the face normal and area from the textbook Newell formula."""
    sizes = np.diff(offsets)
    face_of = np.repeat(np.arange(len(sizes)), sizes)
    pos = np.arange(len(indices))
    nxt = np.where(pos + 1 == offsets[face_of + 1], offsets[face_of], pos + 1)
    p, q = vertices[indices], vertices[indices[nxt]]
    newell = scatter_add(
        face_of, np.cross(p, q), len(sizes)
    )  # sum p_i x p_{i+1}: twice the vector area
    area = np.linalg.norm(newell, axis=1) / 2
    face_unit = unit(newell)
    weight = {
        "uniform": np.ones(len(indices)),
        "area": area[face_of],
        "area_per_vertex": (area / sizes)[face_of],
        "angle": reference_corner_angles(vertices, offsets, indices),
    }[weighting]
    acc = scatter_add(indices, weight[:, None] * face_unit[face_of], len(vertices))
    return unit(acc)


def reference_topology(offsets, indices, n_vertices) -> dict:
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    offsets, indices = np.asarray(offsets), np.asarray(indices)
    sizes = np.diff(offsets)
    m = len(sizes)
    face_of = np.repeat(np.arange(m), sizes)
    pos = np.arange(len(indices))
    nxt = np.where(pos + 1 == offsets[face_of + 1], offsets[face_of], pos + 1)
    a, b = indices, indices[nxt]
    edges, counts = edge_face_counts(offsets, indices)
    used = np.bincount(indices, minlength=n_vertices) > 0

    def components(n, i, j):
        g = coo_matrix((np.ones(len(i)), (i, j)), shape=(n, n))
        return connected_components(g, directed=False)[1]

    # vertex-connected components of faces: union the vertices of each face
    vlabel = components(n_vertices, a, b)
    face_label = vlabel[indices[offsets[:-1]]] if m else np.zeros(0, dtype=np.int64)
    n_components = len(np.unique(vlabel[used]))
    # edge-connected: faces sharing an undirected edge
    n = max(n_vertices, 1)
    _, edge_id = np.unique(np.minimum(a, b) * n + np.maximum(a, b), return_inverse=True)
    edge_id = edge_id.reshape(-1)
    if m:
        # link every face side to the first face side of its edge
        first_face = np.full(len(edges), -1)
        first_face[edge_id[::-1]] = face_of[::-1]
        elabel = components(m, face_of, first_face[edge_id])
        n_edge_components = len(np.unique(elabel))
    else:
        n_edge_components = 0
    boundary = edges[counts == 1]
    on_boundary = np.zeros(n_vertices, dtype=bool)
    on_boundary[boundary.ravel()] = True
    blabel = (
        components(n_vertices, boundary[:, 0], boundary[:, 1])
        if len(boundary)
        else np.arange(n_vertices)
    )
    n_loops = len(np.unique(blabel[on_boundary]))
    # fans: at every vertex, the components of its link graph, whose nodes are the
    # neighbours and whose edges are the corners (prev -- next); a node is (v, u) -> v*n + u
    prv = indices[np.where(pos == offsets[face_of], offsets[face_of + 1] - 1, pos - 1)]
    node_keys, node_id = np.unique(np.concatenate([a * n + prv, a * n + b]), return_inverse=True)
    node_id = node_id.reshape(-1)
    half = len(a)
    if half:
        flabel = components(len(node_keys), node_id[:half], node_id[half:])
        centre = node_keys // n
        fans = np.zeros(n_vertices, dtype=np.int64)
        width = int(flabel.max()) + 1
        pairs = np.unique(centre * width + flabel)  # distinct (vertex, fan) pairs
        fans = np.bincount(pairs // width, minlength=n_vertices)
    else:
        fans = np.zeros(n_vertices, dtype=np.int64)
    # orientation: a directed edge used twice
    _, dcounts = np.unique(a * n + b, return_counts=True)
    oriented = bool((dcounts <= 1).all())
    return {
        "vertices": int(used.sum()),
        "edges": len(edges),
        "faces": m,
        "euler_characteristic": euler_characteristic(offsets, indices),
        "components": n_components,
        "edge_connected_components": n_edge_components,
        "boundary_edges": int((counts == 1).sum()),
        "boundary_loops": n_loops,
        "non_manifold_edges": int((counts > 2).sum()),
        "unreferenced_vertices": int((~used).sum()),
        "is_closed": bool(m > 0 and (counts == 2).all()),
        "is_edge_manifold": bool((counts <= 2).all()),
        "is_oriented": oriented,
        "non_manifold_vertices": int((fans > 1).sum()),
        "is_vertex_manifold": bool((fans <= 1).all()),
        "_face_label": face_label,
        "_vertex_label": vlabel,
        "_boundary_label": blabel,
        "_on_boundary": on_boundary,
    }


def reference_genus(offsets, indices, n_vertices, ref) -> int:
    """Sum over components of (2 - chi_c - b_c) / 2."""
    total = 0
    for c in np.unique(ref["_face_label"]):
        faces = np.flatnonzero(ref["_face_label"] == c)
        sub = [indices[offsets[f] : offsets[f + 1]] for f in faces]
        sub_offsets = np.concatenate([[0], np.cumsum([len(s) for s in sub])])
        chi = euler_characteristic(sub_offsets, np.concatenate(sub))
        verts = np.unique(np.concatenate(sub))
        loops = len(np.unique(ref["_boundary_label"][verts[ref["_on_boundary"][verts]]]))
        total += 2 - chi - loops
    assert total % 2 == 0
    return total // 2

# --------------------------------------------------------------------------------------
# from test_minimal_enclosing_ball.py

def circumball(p: np.ndarray):
    """Smallest ball with all of p on its boundary (in p's affine hull), or None."""
    v = p[1:] - p[0]
    if len(v) == 0:
        return p[0], 0.0
    a = 2 * v @ v.T
    if abs(np.linalg.det(a)) < 1e-12 * max(1.0, np.abs(a).max()) ** len(v):
        return None
    c = p[0] + np.linalg.solve(a, (v * v).sum(1)) @ v
    return c, float(np.linalg.norm(p - c, axis=1).max())


def brute_force(points: np.ndarray) -> float:
    """Smallest enclosing radius over all support sets of 1 to d + 1 points."""
    d = points.shape[1]
    best = np.inf
    for k in range(1, d + 2):
        for subset in itertools.combinations(range(len(points)), k):
            ball = circumball(points[list(subset)])
            if ball is None:
                continue
            c, r = ball
            if r < best and np.linalg.norm(points - c, axis=1).max() <= r * (1 + 1e-10) + 1e-14:
                best = r
    return best


def assert_optimal(points: np.ndarray, ball) -> None:
    """Inside within 1e-12 relative, 1 to d + 1 support points on the boundary, and the
    centre in the convex hull of the support (the optimality condition)."""
    d = np.linalg.norm(points - ball.center, axis=1)
    assert d.max() <= ball.radius * (1 + 1e-12) + 1e-300
    s = points[ball.support]
    assert 1 <= len(s) <= points.shape[1] + 1
    assert np.allclose(np.linalg.norm(s - ball.center, axis=1), ball.radius, rtol=1e-9, atol=1e-12)
    if len(s) > 1:
        # barycentric coordinates of the centre in the support simplex: all >= 0
        lam, *_ = np.linalg.lstsq(np.vstack([(s - s[0]).T, np.ones(len(s))]),
                                  np.r_[ball.center - s[0], 1], rcond=None)
        assert lam.min() >= -1e-8
        assert np.allclose(lam @ s, ball.center, atol=1e-9 * max(1.0, ball.radius))

# --------------------------------------------------------------------------------------
# from test_mass_properties.py

def fan_triangles(vertices, faces):
    """Triangles and vertices of a polygon mesh: a triangle stays; a k-gon (k > 3) becomes
    the fan of k triangles about its vertex centroid (the documented rule)."""
    v = [np.asarray(vertices, dtype=np.float64)]
    tris = []
    n = len(v[0])
    for face in faces:
        face = list(face)
        if len(face) == 3:
            tris.append(face)
            continue
        c = v[0][face].mean(axis=0)
        v.append(c[None])
        centre = n
        n += 1
        tris += [[centre, face[i], face[(i + 1) % len(face)]] for i in range(len(face))]
    return np.concatenate(v), np.array(tris, dtype=np.int64).reshape(-1, 3)


def tet_oracle(vertices, triangles, density=1.0, apex=None):
    """(volume, center of mass, inertia about it, area) by tetrahedra from `apex`."""
    v = np.asarray(vertices, dtype=np.float64)
    apex = v[triangles[:, 0]].mean(axis=0) if apex is None else np.asarray(apex)
    p = v[triangles] - apex  # (m, 3 corners, 3)
    vol = np.linalg.det(p) / 6
    s = p.sum(axis=1)
    first = (vol[:, None] * s / 4).sum(axis=0)
    second = (
        vol[:, None, None]
        / 20
        * (np.einsum("mki,mkj->mij", p, p) + np.einsum("mi,mj->mij", s, s))
    ).sum(axis=0)
    V = vol.sum()
    sign = np.sign(V)
    V, first, second = sign * V, sign * first, sign * second
    d = first / V
    S = second - V * np.outer(d, d)
    inertia = density * (np.trace(S) * np.eye(3) - S)
    area = 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1).sum()
    return V, apex + d, inertia, area


def polyhedral_torus(R=2.0, r=0.7, n=20, k=11):
    """A torus of planar trapezoid quads (built here, not by shapequery.primitives)."""
    u = 2 * np.pi * np.arange(n) / n
    w = 2 * np.pi * np.arange(k) / k
    uu, ww = np.meshgrid(u, w, indexing="ij")
    ring = R + r * np.cos(ww)
    v = np.stack([ring * np.cos(uu), ring * np.sin(uu), r * np.sin(ww)], -1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(n), np.arange(k), indexing="ij")
    at = lambda a, b: (a * k + b).reshape(-1)  # noqa: E731
    quads = np.stack([at(i, j), at((i + 1) % n, j), at((i + 1) % n, (j + 1) % k), at(i, (j + 1) % k)], 1)
    return v, quads


def prism_cylinder(r=1.5, h=2.0, n=17):
    """A regular n-gon prism: n planar quads and two planar n-gon caps (polygons)."""
    t = 2 * np.pi * np.arange(n) / n
    ring = np.stack([r * np.cos(t), r * np.sin(t)], 1)
    v = np.concatenate([np.c_[ring, np.zeros(n)], np.c_[ring, np.full(n, h)]])
    sides = [[i, (i + 1) % n, n + (i + 1) % n, n + i] for i in range(n)]
    bottom = list(range(n))[::-1]
    top = list(range(n, 2 * n))
    return v, sides + [bottom, top]

# --------------------------------------------------------------------------------------
# from test_voronoi.py

def polyhedron_volume(vertices: np.ndarray, faces: list[np.ndarray]) -> float:
    """Divergence theorem on the faces (fans), independent of the core's formula."""
    total = 0.0
    for f in faces:
        p = vertices[f]
        for i in range(1, len(f) - 1):
            total += np.dot(p[0], np.cross(p[i], p[i + 1])) / 6
    return total


def check_closed_cells(v: sq.PowerDiagram) -> None:
    c = v.cells
    assert c is not None
    dim = v.points.shape[1]
    for i in range(len(v.points)):
        faces = c.faces(i)
        if c.volumes[i] == 0:
            assert not faces and np.all(np.isnan(c.centroids[i]))
            continue
        if dim == 3:
            # every directed edge is matched by its reverse in another face (closed, oriented)
            directed = [(int(f[k]), int(f[(k + 1) % len(f)])) for f in faces for k in range(len(f))]
            assert sorted(directed) == sorted((b, a) for a, b in directed)
            assert polyhedron_volume(c.vertices, faces) == pytest.approx(c.volumes[i], rel=1e-9)
        else:
            loop = [int(f[0]) for f in faces]
            assert [int(f[1]) for f in faces] == loop[1:] + loop[:1]
            x, y = c.vertices[loop].T
            area = 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)
            assert area == pytest.approx(c.volumes[i], rel=1e-9)

# --------------------------------------------------------------------------------------
# from test_delaunay.py

def simplex_set(simplices: np.ndarray) -> set[tuple[int, ...]]:
    return {tuple(sorted(map(int, s))) for s in simplices}


def volumes(points: np.ndarray, simplices: np.ndarray) -> np.ndarray:
    """Signed volumes (areas) times d!: det of the edge vectors from the first vertex."""
    p = points[simplices]
    return np.linalg.det(p[:, 1:] - p[:, :1])


def check_valid(t: sq.Triangulation) -> None:
    """Invariants of any triangulation record: orientation, neighbour symmetry, hull."""
    p, s, nb = t.points, t.simplices, t.neighbors
    k = t.dim + 1
    assert s.dtype == nb.dtype == np.int64 and s.flags.c_contiguous
    assert np.all(volumes(p, s) > 0)
    for i in range(k):
        other = nb[:, i]
        inner = other >= 0
        # the neighbour across facet i shares exactly the facet's vertices
        facet = np.sort(np.delete(s, i, axis=1), axis=1)[inner]
        back = nb[other[inner]]
        assert np.all(np.any(back == np.flatnonzero(inner)[:, None], axis=1))
        theirs = s[other[inner]]
        shared = (theirs[:, :, None] == facet[:, None, :]).any(axis=1).sum(axis=1)
        assert np.all(shared == t.dim)
    # hull facets = the facets with no neighbour, oriented outward
    n_open = int(np.sum(nb < 0))
    assert len(t.hull_facets) == n_open
    centre = p[t.vertex_map >= 0].mean(axis=0)
    h = p[t.hull_facets]
    if t.dim == 2:
        e = h[:, 1] - h[:, 0]
        outward = np.stack([e[:, 1], -e[:, 0]], axis=1)
    else:
        outward = np.cross(h[:, 1] - h[:, 0], h[:, 2] - h[:, 0])
    assert np.all(np.einsum("ij,ij->i", outward, h.mean(axis=1) - centre) > 0)

# --------------------------------------------------------------------------------------
# from test_contains.py

def brute_force_parity(vertices, triangles, points, seed=0):
    """Crossings of a random ray per point with every triangle (Moller-Trumbore), odd =
    inside. A random direction meets no edge or vertex with probability 1."""
    rng = np.random.default_rng(seed)
    v = np.asarray(vertices, dtype=np.float64)
    a, b, c = (v[triangles[:, i]] for i in range(3))
    e1, e2 = b - a, c - a
    inside = np.zeros(len(points), dtype=bool)
    for i, p in enumerate(np.asarray(points, dtype=np.float64)):
        d = rng.normal(size=3)
        d /= np.linalg.norm(d)
        h = np.cross(d, e2)
        det = np.einsum("ij,ij->i", e1, h)
        ok = np.abs(det) > 1e-300
        inv = np.where(ok, 1 / np.where(ok, det, 1), 0)
        s = p - a
        u = inv * np.einsum("ij,ij->i", s, h)
        q = np.cross(s, e1)
        w = inv * (q @ d)
        t = inv * np.einsum("ij,ij->i", e2, q)
        hits = ok & (u > 0) & (w > 0) & (u + w < 1) & (t > 0)
        inside[i] = hits.sum() % 2 == 1
    return inside

# --------------------------------------------------------------------------------------
# from test_dual_shape.py

def inner_polar_balls(p: np.ndarray, normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Inner poles from scipy's Voronoi diagram: per sample, the farthest vertex of its
    cell on the inner side of the (known) outward normal; radius = distance to it."""
    from scipy.spatial import Voronoi

    vor = Voronoi(p)
    best: dict[int, float] = {}
    for s, region in enumerate(vor.point_region):
        vs = [v for v in vor.regions[region] if v >= 0]
        if not vs:
            continue
        d = vor.vertices[vs] - p[s]
        dist = np.linalg.norm(d, axis=1)
        dist[d @ normals[s] >= 0] = -1
        k = int(np.argmax(dist))
        if dist[k] > 0:
            best[vs[k]] = float(dist[k])
    idx = np.array(sorted(best))
    return vor.vertices[idx], np.array([best[i] for i in idx])

# --------------------------------------------------------------------------------------
# from test_report.py

def run_cli(*args: str) -> subprocess.CompletedProcess:
    # the child must import the same shapequery as this process
    env = dict(os.environ)
    package_parent = str(Path(sq.__file__).resolve().parents[1])
    env["PYTHONPATH"] = os.pathsep.join([package_parent, env.get("PYTHONPATH", "")])
    return subprocess.run(
        [sys.executable, "-m", "shapequery", *args],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )


def same_result(a, b) -> bool:
    """Whether two results of a query are identical: arrays element by element (NaN equal
    to NaN), dataclasses and shapequery records field by field, sequences item by item."""
    import dataclasses

    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        nan = a.dtype.kind in "fc" and b.dtype.kind in "fc"
        return a.shape == b.shape and bool(np.array_equal(a, b, equal_nan=nan))
    if dataclasses.is_dataclass(a) and not isinstance(a, type):
        return type(a) is type(b) and all(
            same_result(getattr(a, f.name), getattr(b, f.name)) for f in dataclasses.fields(a))
    if isinstance(a, (list, tuple)):
        return len(a) == len(b) and all(same_result(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and isinstance(b, float):
        return a == b or (a != a and b != b)
    if isinstance(a, sq.Mesh):
        return isinstance(b, sq.Mesh) and all(
            same_result(getattr(a, n), getattr(b, n)) for n in ("vertices", "offsets", "indices"))
    if type(a).__module__.startswith("shapequery"):  # a _core record
        names = [n for n in dir(a) if not n.startswith("_") and not callable(getattr(a, n))]
        return type(a) is type(b) and all(same_result(getattr(a, n), getattr(b, n))
                                          for n in names)
    return bool(a == b)


def noisy_torus(n: int, fraction: float, seed: int, big: float = 1.0,
                small: float = 0.35) -> np.ndarray:
    """Area-uniform torus samples with Gaussian noise of ``fraction`` of the sample spacing
    ``sqrt(area / n)`` per coordinate."""
    rng = np.random.default_rng(seed)
    u, v = rng.random((2, 4 * n)) * 2 * np.pi
    keep = rng.random(4 * n) < (big + small * np.cos(v)) / (big + small)  # area-uniform
    u, v = u[keep][:n], v[keep][:n]
    p = np.column_stack([(big + small * np.cos(v)) * np.cos(u),
                         (big + small * np.cos(v)) * np.sin(u), small * np.sin(v)])
    spacing = np.sqrt(4 * np.pi**2 * big * small / n)
    return p + fraction * spacing * rng.normal(size=p.shape)
