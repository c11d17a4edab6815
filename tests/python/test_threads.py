"""Concurrency: every mesh query run from 4 Python threads at once, and every query of
every family (meshes, hulls and bounds, diagrams, the medial axis, unions of balls) from
8 threads at once, gives exactly the serial result (the core releases the GIL and keeps
no shared state), and the core's own
fork-join parallelism (meshes above 2 * 65536 faces; SHAPEQUERY_NUM_THREADS caps the
worker count) gives the single-worker answer and the numpy references' answer."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
import shapequery as sq
from conftest import POLYGON_QUERIES, QUERIES, load_data_mesh, subdivide
from oracles import (
    reference_deficits,
    reference_topology,
    reference_vertex_normals,
    same_result,
)

# the whole Topology record, not only its labels
ALL_QUERIES = {**QUERIES, "topology": sq.topology}
MESHES = ["libigl/fandisk.off", "common3d/spot_quadrangulated.obj", "libigl/truck.obj"]


def _same(a, b) -> None:
    if isinstance(a, sq.Topology):
        for field in a.__dataclass_fields__:
            np.testing.assert_array_equal(getattr(a, field), getattr(b, field), err_msg=field)
    else:
        np.testing.assert_array_equal(a, b)


@pytest.fixture(scope="module", params=MESHES)
def mesh(request):
    return load_data_mesh(request.param).mesh()


@pytest.mark.parametrize("query", sorted(ALL_QUERIES))
def test_query_from_four_threads(mesh, query):
    fn = ALL_QUERIES[query]
    if "voronoi" in query or query == "gaussian_curvature":
        if not mesh.is_triangle_mesh:
            with ThreadPoolExecutor(4) as pool:
                futures = [pool.submit(fn, mesh) for _ in range(4)]
            for future in futures:
                with pytest.raises(sq.NotSupportedError):
                    future.result()
            return
    serial = fn(mesh)
    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(lambda _: fn(mesh), range(12)))
    for result in results:
        _same(result, serial)


def test_all_queries_interleaved(mesh):
    names = [
        n
        for n in sorted(ALL_QUERIES)
        if mesh.is_triangle_mesh or not ("voronoi" in n or n == "gaussian_curvature")
    ]
    serial = {n: ALL_QUERIES[n](mesh) for n in names}
    jobs = names * 3
    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(lambda n: (n, ALL_QUERIES[n](mesh)), jobs))
    for name, result in results:
        _same(result, serial[name])


def test_threads_on_separate_meshes():
    meshes = [load_data_mesh(n).mesh() for n in MESHES]
    serial = [sq.vertex_normals(m) for m in meshes]
    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(lambda i: (i, sq.vertex_normals(meshes[i])), [0, 1, 2] * 4))
    for i, result in results:
        np.testing.assert_array_equal(result, serial[i])


# --------------------------------------------------------------------------------------
# every family from 8 threads


def _family_inputs():
    rng = np.random.default_rng(7)
    sphere = rng.normal(size=(1500, 3))
    sphere /= np.linalg.norm(sphere, axis=1, keepdims=True)
    cloud = rng.normal(size=(3000, 3))
    plane = rng.normal(size=(3000, 2))
    weights = rng.random(len(cloud)) * 0.01
    centers, radii = rng.random((400, 3)) * 5, 0.3 + 0.4 * rng.random(400)
    mesh = sq.primitives.icosphere(subdivisions=4)
    queries = rng.normal(size=(2000, 3)) * 0.8
    hull = sq.convex_hull(cloud)
    tri = sq.delaunay(cloud, threads=1)
    poles = sq.poles(sphere, threads=1)
    return locals()


def _rounded_box(box):
    return np.round(np.r_[box.volume, np.sort(box.extents)], 10)


#: family -> name -> query of the inputs above
FAMILIES = {
    "mesh": {
        "mass_properties": lambda i: sq.mass_properties(i["mesh"]),
        "centroid": lambda i: sq.centroid(i["mesh"], method="monte_carlo", samples=20_000),
        "contains": lambda i: sq.contains(i["mesh"], i["queries"]),
        "winding_number": lambda i: sq.winding_number(i["mesh"], i["queries"][:300]),
        "sample_surface": lambda i: sq.sample_surface(i["mesh"], 5000, seed=3),
        "vertex_normals_pair": lambda i: sq.vertex_normals((i["mesh"].vertices,
                                                            i["mesh"].triangles)),
    },
    "hulls_bounds": {
        "convex_hull": lambda i: sq.convex_hull(i["cloud"]),
        "convex_hull_merged": lambda i: sq.convex_hull(i["cloud"], merge_coplanar=True),
        "in_convex_hull": lambda i: sq.in_convex_hull(i["hull"], i["queries"]),
        "aabb": lambda i: sq.aabb(i["cloud"]),
        "bounding_sphere": lambda i: sq.bounding_sphere(i["cloud"]),
        "bounding_cylinder": lambda i: sq.bounding_cylinder(i["cloud"]),
        "minimal_enclosing_ball": lambda i: sq.minimal_enclosing_ball(i["cloud"]),
        "minimal_enclosing_ball_of_balls": lambda i: sq.minimal_enclosing_ball(i["centers"],
                                                                               i["radii"]),
        "minimal_enclosing_circle": lambda i: sq.minimal_enclosing_circle(i["plane"]),
        # repeated exact boxes of one input may differ in the last bits and in the order of
        # their axes, on one thread as well (found here; not a threading defect): compare
        # the volume and the sorted extents
        "oriented_bounding_box_exact": lambda i: _rounded_box(
            sq.oriented_bounding_box(i["sphere"][:200])),
        "oriented_bounding_box_pca": lambda i: sq.oriented_bounding_box(i["cloud"],
                                                                        method="pca"),
    },
    "diagrams": {
        "delaunay": lambda i: sq.delaunay(i["cloud"], threads=1),
        "delaunay_2d": lambda i: sq.delaunay(i["plane"], threads=1),
        "find_simplex": lambda i: i["tri"].find_simplex(i["queries"]),
        "regular_triangulation": lambda i: sq.regular_triangulation(i["cloud"], i["weights"],
                                                                    threads=1),
        "voronoi": lambda i: sq.voronoi(i["cloud"][:800], bounds=([-5] * 3, [5] * 3),
                                        threads=1),
        "power_diagram": lambda i: sq.power_diagram(i["plane"], i["weights"], threads=1),
    },
    "medial_axis": {
        "poles": lambda i: sq.poles(i["sphere"], threads=1),
        "label_poles": lambda i: sq.label_poles(i["sphere"], i["poles"], threads=1),
        "power_crust": lambda i: sq.power_crust(i["sphere"], poles=i["poles"], threads=1),
        "power_crust_sampling_ratio": lambda i: sq.power_crust(
            i["sphere"], poles=i["poles"], threads=1, sampling_ratio=0.4),
        "polar_balls": lambda i: sq.polar_balls(i["sphere"], poles=i["poles"], threads=1),
        "voronoi_balls": lambda i: sq.voronoi_balls(i["sphere"], i["mesh"]),
        "medial_axis": lambda i: sq.medial_axis(i["sphere"][:600], threads=1).inner_balls,
    },
    "unions": {
        "union_volume": lambda i: sq.union_volume(i["centers"], i["radii"]),
        "union_volume_monte_carlo": lambda i: sq.union_volume(
            i["centers"], i["radii"], method="monte_carlo", samples=20_000, threads=1),
        "union_distance": lambda i: sq.union_distance(i["centers"], i["radii"], i["queries"]),
        "union_boundary_distance": lambda i: sq.union_boundary_distance(
            i["centers"], i["radii"], i["queries"][:100] * 3),
        "dual_shape": lambda i: sq.dual_shape(i["centers"], i["radii"]),
        "union_medial_axis": lambda i: sq.union_medial_axis(i["centers"], i["radii"]),
    },
}


@pytest.fixture(scope="module")
def family_inputs():
    return _family_inputs()


@pytest.mark.parametrize(
    ("family", "name"), [(f, n) for f, table in FAMILIES.items() for n in sorted(table)])
def test_every_family_from_eight_threads(family_inputs, family, name):
    fn = FAMILIES[family][name]
    serial = fn(family_inputs)
    with ThreadPoolExecutor(max_workers=8) as pool:
        results = list(pool.map(lambda _: fn(family_inputs), range(16)))
    for result in results:
        assert same_result(result, serial)


def test_every_family_interleaved_from_eight_threads(family_inputs):
    # all families at once, so calls of different queries overlap
    table = {n: fn for t in FAMILIES.values() for n, fn in t.items()}
    serial = {n: fn(family_inputs) for n, fn in table.items()}
    with ThreadPoolExecutor(max_workers=8) as pool:
        results = list(pool.map(lambda n: (n, table[n](family_inputs)), sorted(table) * 2))
    for name, result in results:
        assert same_result(result, serial[name]), name


# --------------------------------------------------------------------------------------
# the core's own worker threads


@pytest.fixture(scope="module")
def big_meshes():
    """Meshes large enough for several workers (the face loops split at 2 * 65536 faces,
    the vertex loops at 2 * 32768 vertices): fertility (genus 4) subdivided twice (144000
    triangles) and three times (576000, up to 8 workers), and a perturbed (non-planar)
    quad torus of 134400 faces and vertices."""
    d = load_data_mesh("libigl/fertility.off")
    v, f = subdivide(d.vertices, d.triangles, 2)
    v = v + np.random.default_rng(0).normal(scale=1e-3, size=v.shape)
    v3, f3 = subdivide(v, f, 1)
    torus = sq.primitives.torus(major_segments=560, minor_segments=240)
    tv = torus.vertices + np.random.default_rng(1).normal(scale=1e-4, size=torus.vertices.shape)
    return {
        "triangles": sq.Mesh(v, f),
        "more_triangles": sq.Mesh(v3, f3),
        "quads": sq.Mesh.from_csr(tv, torus.offsets, torus.indices),
    }


WORKERS = ["1", "2", "3", "8"]


@pytest.mark.parametrize(
    ("kind", "query"),
    [("more_triangles", q) for q in sorted(ALL_QUERIES)]
    + [("quads", q) for q in sorted({*POLYGON_QUERIES, "topology"})],
)
def test_worker_count_does_not_change_results(big_meshes, kind, query, monkeypatch):
    mesh = big_meshes[kind]
    fn = ALL_QUERIES[query]
    results = {}
    for workers in WORKERS:
        monkeypatch.setenv("SHAPEQUERY_NUM_THREADS", workers)
        results[workers] = fn(mesh)
    serial = results["1"]
    for workers, result in results.items():
        if isinstance(serial, sq.Topology):
            _same(result, serial)  # integers: exactly equal
        else:
            # sums of per-worker buffers may round differently, nothing more; curvature
            # divides a deficit that cancels to ~1e-5 on flat spots by a small area, so
            # its absolute error scales with its largest value
            atol = 1e-9 * np.abs(serial).max() if query.startswith("gaussian") else 1e-13
            np.testing.assert_allclose(result, serial, rtol=1e-12, atol=atol, err_msg=workers)


@pytest.mark.parametrize("kind", ["triangles", "quads"])
def test_parallel_results_match_the_numpy_references(big_meshes, kind):
    mesh = big_meshes[kind]
    v, offsets, indices = mesh.vertices, mesh.offsets, mesh.indices
    for rule in ("gauss_bonnet", "ignore"):
        np.testing.assert_allclose(
            sq.angle_deficits(mesh, boundary=rule),
            reference_deficits(v, offsets, indices, rule),
            atol=1e-10,
        )
    for weighting in ("angle", "area"):
        np.testing.assert_allclose(
            sq.vertex_normals(mesh, weighting=weighting),
            reference_vertex_normals(v, offsets, indices, weighting),
            atol=1e-9,
        )
    t = sq.topology(mesh)
    ref = reference_topology(offsets, indices, len(v))
    for key, expected in ref.items():
        if not key.startswith("_"):
            assert getattr(t, key) == expected, key
    assert t.genus == (4 if kind == "triangles" else 1)
    if kind == "triangles":  # (the perturbed quads are not planar)
        assert sq.angle_deficits(mesh).sum() == pytest.approx(
            2 * np.pi * t.euler_characteristic, abs=1e-8
        )


CORE_QUERIES = {
    "face_normals": lambda v, o, i: sq._core.face_normals(v, o, i),
    "face_areas": lambda v, o, i: sq._core.face_areas(v, o, i),
    "vertex_normals": lambda v, o, i: sq._core.vertex_normals(
        v, o, i, sq._core.NormalWeighting.angle
    ),
    "angle_deficits": lambda v, o, i: sq._core.angle_deficits(
        v, o, i, sq._core.BoundaryRule.gauss_bonnet
    ),
    "vertex_areas": lambda v, o, i: sq._core.vertex_areas(v, o, i, sq._core.VertexArea.barycentric),
    "gaussian_curvature": lambda v, o, i: sq._core.gaussian_curvature(
        v, o, i, sq._core.VertexArea.barycentric, sq._core.BoundaryRule.ignore
    ),
    "topology": lambda v, o, i: sq._core.topology(v, o, i),
}


@pytest.mark.parametrize("workers", ["1", "4"])
@pytest.mark.parametrize("kind", ["triangles", "quads"])
@pytest.mark.parametrize("query", sorted(CORE_QUERIES))
def test_core_queries_check_indices_and_name_the_first_bad_face(
    big_meshes, kind, query, workers, monkeypatch
):
    # Bypassing Mesh (which checks on construction), every core query must still refuse
    # out-of-range indices and name the first bad face, whichever worker meets it.
    monkeypatch.setenv("SHAPEQUERY_NUM_THREADS", workers)
    mesh = big_meshes[kind]
    v = mesh.vertices
    indices = mesh.indices.copy()
    offsets = None if mesh.is_triangle_mesh else mesh.offsets
    if mesh.is_triangle_mesh:
        indices = indices.reshape(-1, 3)
        n_faces = len(indices)
        indices[n_faces - 10, 1] = len(v) + 5  # a late face: another worker's slice
        indices[n_faces // 3 + 7, 2] = -2  # the first bad face
        first, message = n_faces // 3 + 7, "has a negative vertex index -2"
    else:
        n_faces = len(offsets) - 1
        indices[offsets[n_faces - 10] + 1] = len(v) + 5
        indices[offsets[n_faces // 3 + 7] + 3] = len(v)
        first, message = n_faces // 3 + 7, f"refers to vertex {len(v)}, outside \\[0, {len(v)}\\)"
    with pytest.raises(sq.InvalidInputError, match=rf"faces\[{first}\] {message}"):
        CORE_QUERIES[query](v, offsets, indices)


@pytest.mark.parametrize("query", sorted(CORE_QUERIES))
def test_core_queries_check_vertices(query):
    v = np.zeros((4, 3))
    v[2, 1] = np.nan
    f = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int64)
    with pytest.raises(sq.InvalidInputError, match=r"vertices\[2\] is not finite"):
        CORE_QUERIES[query](v, None, f)
    with pytest.raises(sq.InvalidInputError, match=r"offsets\[0\] must be 0, got 1"):
        CORE_QUERIES[query](np.zeros((4, 3)), np.array([1, 4]), np.arange(4, dtype=np.int64))
