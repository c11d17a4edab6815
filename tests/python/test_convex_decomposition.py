"""convex_decomposition and centroid method 3b: the pieces against independent oracles
(tetrahedra, scipy's hull), closed forms on prisms of known decomposition, the exact 3b
centroid against Mirtich's (method 4), and a clear error for every kind of bad solid."""

from __future__ import annotations

import re
import threading
import time

import numpy as np
import pytest
import shapequery as sq
from conftest import cube_triangles, load_data_mesh, random_rotation
from oracles import fan_triangles, polyhedral_torus, run_cli, tet_oracle

ConvexHull = pytest.importorskip("scipy.spatial").ConvexHull


def prism(outline, caps, height=1.0):
    """The outline (counter-clockwise (x, y) points) extruded to ``height`` as an outward
    triangle mesh; ``caps`` triangulates the outline."""
    outline = np.asarray(outline, dtype=np.float64)
    n = len(outline)
    v = np.concatenate([np.c_[outline, np.zeros(n)], np.c_[outline, np.full(n, height)]])
    caps = np.asarray(caps)
    sides = [[i, (i + 1) % n, (i + 1) % n + n] for i in range(n)]
    sides += [[i, (i + 1) % n + n, i + n] for i in range(n)]
    return v, np.concatenate([caps[:, ::-1], caps + n, sides]).astype(np.int64)


# An L: the 2 x 2 square without its quarter x > 1, y > 1 (area 3, centroid (5/6, 5/6)).
L_OUTLINE = [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]
L_CAPS = [[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5]]
# A 3 x 3 square with a 1 x 1 notch cut into its top edge (area 8, centroid (3/2, 11/8)).
U_OUTLINE = [[0, 0], [3, 0], [3, 3], [2, 3], [2, 2], [1, 2], [1, 3], [0, 3]]
U_CAPS = [[0, 1, 4], [1, 2, 4], [2, 3, 4], [0, 4, 5], [0, 5, 7], [5, 6, 7]]


def surface_centroid(vertices, triangles):
    p = vertices[triangles]
    area = 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1)
    return (area[:, None] * p.mean(axis=1)).sum(0) / area.sum()


def check_pieces(d: sq.ConvexDecomposition, mesh: sq.Mesh, volume: float, center, scale: float,
                 exact_vertices: bool = False) -> None:
    """Every piece closed and convex (every vertex behind the plane of every face; qhull's
    hull of its vertices has its volume, and, for ``exact_vertices``, all of them), inside
    the solid, with the volume and moments of the tetrahedra oracle; the totals those of
    the solid. Pieces a rounding error from flat are left to the moment checks: their
    centres, and qhull's hull, are ill-conditioned. ``exact_vertices``: the input's
    coordinates make every cut exact (axis-aligned solids), so every rounded vertex is
    still a hull vertex and no sliver is cut."""
    assert len(d.pieces) == len(d.volumes) == len(d.centers) == len(d.surface_centers) >= 1
    sound = d.volumes > 1e-9 * scale**3
    for piece, v, c, s, well in zip(d.pieces, d.volumes, d.centers, d.surface_centers, sound):
        p, t = piece.vertices, piece.faces
        normals = np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]])
        heights = p @ normals.T - np.einsum("mi,mi->m", normals, p[t[:, 0]])  # (vertex, face)
        assert heights.max() <= 1e-12 * scale**3
        topo = sq.topology(piece)
        assert topo.is_closed and topo.is_oriented and topo.euler_characteristic == 2
        tv, tc, _, _ = tet_oracle(p, t)
        assert v > 0 and tv == pytest.approx(v, rel=1e-12, abs=1e-15 * scale**3)
        np.testing.assert_allclose(v * c, tv * tc, atol=1e-12 * scale**4)
        np.testing.assert_allclose(s, surface_centroid(p, t), atol=1e-12 * scale)
        if well:
            hull = ConvexHull(p)
            assert hull.volume == pytest.approx(v, rel=1e-9)
            if exact_vertices:
                assert len(hull.vertices) == piece.n_vertices  # every vertex a hull vertex
    assert sq.contains(mesh, d.centers[sound]).all()
    if exact_vertices:
        assert sound.all() and d.slivers == 0
    assert d.volumes.sum() == pytest.approx(volume, rel=1e-12)
    assert d.volume == pytest.approx(volume, rel=1e-12)
    np.testing.assert_allclose(d.center, center, atol=1e-12 * scale)
    np.testing.assert_allclose(d.center, d.volumes @ d.centers / d.volumes.sum(),
                               atol=1e-12 * scale)
    np.testing.assert_allclose(d.surface_center, d.volumes @ d.surface_centers / d.volumes.sum(),
                               atol=1e-12 * scale)


@pytest.mark.parametrize("height", [1.0, 2.5])
def test_an_l_shaped_prism(height):
    v, f = prism(L_OUTLINE, L_CAPS, height)
    mesh = sq.Mesh(v, f)
    d = sq.convex_decomposition(mesh)
    check_pieces(d, mesh, 3 * height, [5 / 6, 5 / 6, height / 2], np.linalg.norm([2, 2, height]),
                 exact_vertices=True)
    assert len(d.pieces) >= 2  # not convex: one reflex edge needs one wall at least
    # the walls are planes through the reflex edge; no piece crosses the missing quarter
    for piece in d.pieces:
        assert not sq.contains(piece, [[1.5, 1.5, height / 2]])[0]


def test_a_cube_with_a_notch():
    v, f = prism(U_OUTLINE, U_CAPS, 3.0)
    mesh = sq.Mesh(v, f)
    d = sq.convex_decomposition(mesh)
    # 27 - 3 = 24; the centroid: (27 * 3/2 - 3 * 5/2) / 24 = 11/8 across the notch
    check_pieces(d, mesh, 24.0, [1.5, 11 / 8, 1.5], np.sqrt(27), exact_vertices=True)
    assert len(d.pieces) >= 3  # two reflex edges, three prongs
    # CGAL's walls are axis-parallel planes, so the pieces are boxes (each fills its own
    # bounding box), and method 2 of a box is its centre: the lecture's 3b is exact here
    for piece, volume in zip(d.pieces, d.volumes):
        assert np.prod(np.ptp(piece.vertices, axis=0)) == pytest.approx(volume, rel=1e-14)
    np.testing.assert_allclose(d.surface_center, d.center, atol=1e-14)


def test_a_convex_solid_is_one_piece_and_method_2_is_not_its_centre():
    # a tetrahedron: its surface centroid differs from its centre of mass except by symmetry
    v = np.array([[0, 0, 0], [3, 0, 0], [0, 2, 0], [0, 0, 1]], dtype=np.float64)
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], dtype=np.int64)
    mesh = sq.Mesh(v, f)
    d = sq.convex_decomposition(mesh)
    check_pieces(d, mesh, 1.0, v.mean(axis=0), 3.0, exact_vertices=True)
    assert len(d.pieces) == 1
    np.testing.assert_allclose(d.surface_center, surface_centroid(v, f), atol=1e-14)
    assert np.linalg.norm(d.surface_center - d.center) > 0.05


def test_a_cavity_is_subtracted():
    outer_v, outer_f = cube_triangles(3.0)
    inner_v, inner_f = cube_triangles(1.0)
    inner_v = inner_v + [1.5, 0.5, 0.5]  # [1.5, 2.5] x [0.5, 1.5] x [0.5, 1.5]
    v = np.concatenate([outer_v, inner_v])
    f = np.concatenate([outer_f, inner_f[:, ::-1] + 8])  # wound inward: a cavity
    mesh = sq.Mesh(v, f)
    d = sq.convex_decomposition(mesh)
    center = (27 * np.array([1.5, 1.5, 1.5]) - np.array([2.0, 1.0, 1.0])) / 26
    check_pieces(d, mesh, 26.0, center, np.sqrt(27), exact_vertices=True)
    inside_the_cavity = [2.0, 1.0, 1.0]
    assert not any(sq.contains(piece, [inside_the_cavity])[0] for piece in d.pieces)


def test_an_inward_mesh_is_turned_and_motions_move_the_centre():
    v, f = prism(L_OUTLINE, L_CAPS, 1.0)
    rotation = random_rotation(3)
    moved = v @ rotation.T + [10.0, -4.0, 7.0]
    mesh = sq.Mesh(moved, f[:, ::-1])
    d = sq.convex_decomposition(mesh)
    center = np.array([5 / 6, 5 / 6, 0.5]) @ rotation.T + [10.0, -4.0, 7.0]
    check_pieces(d, mesh, 3.0, center, 3.0)


def test_a_torus_of_planar_quads():
    v, f = polyhedral_torus(R=2.0, r=0.7, n=8, k=5)  # 40 quads, fanned then merged again
    mesh = sq.Mesh(v, f)
    d = sq.convex_decomposition(mesh)
    p = sq.mass_properties(mesh)
    check_pieces(d, mesh, p.volume, p.center_of_mass, np.linalg.norm(np.ptp(v, axis=0)))
    tv, tc, _, _ = tet_oracle(*fan_triangles(v, f))  # method 4 by an independent formula
    assert d.volume == pytest.approx(tv, rel=1e-12)


def star_fans(vertices, faces):
    """Triangles of a polygon mesh by the documented rule, written independently: a fan
    about the vertex centroid where every triangle turns the polygon's way (Newell), else
    about the first vertex from which that holds."""
    v, tris = [np.asarray(vertices, dtype=np.float64)], []
    n = len(v[0])
    for face in faces:
        face, p = list(face), v[0][list(face)]
        k, c = len(face), v[0][list(face)].mean(axis=0)
        newell = sum(np.cross(p[i] - c, p[(i + 1) % k] - c) for i in range(k))

        def turns(apex):
            return all(np.dot(np.cross(p[i] - apex, p[(i + 1) % k] - apex), newell) > 0
                       for i in range(k) if not (np.array_equal(p[i], apex) or
                                                 np.array_equal(p[(i + 1) % k], apex)))
        if k == 3:
            tris.append(face)
        elif turns(c):
            v.append(c[None])
            tris += [[n, face[i], face[(i + 1) % k]] for i in range(k)]
            n += 1
        else:
            a = next(i for i in range(k) if turns(p[i]))
            tris += [[face[a], face[(a + j) % k], face[(a + j + 1) % k]] for j in range(1, k - 1)]
    return np.concatenate(v), np.array(tris, dtype=np.int64)


def test_the_vendored_double_torus_matches_method_4():
    # The closed vendored mesh small enough (220 polygons, genus 2; 13 s of CPU, 871 pieces),
    # triangulated here, so that method 4 integrates the very surface that is decomposed:
    # four of its non-convex faces fold when fanned about their centroid.
    data = load_data_mesh("cgal/double-torus-example.off")
    v, f = star_fans(data.vertices, data.faces_list())
    mesh = sq.Mesh(v, f)
    diagonal = np.linalg.norm(np.ptp(v, axis=0))
    d = sq.convex_decomposition(mesh)
    p = sq.mass_properties(mesh)
    check_pieces(d, mesh, p.volume, p.center_of_mass, diagonal)
    assert np.linalg.norm(d.center - p.center_of_mass) <= 1e-12 * diagonal
    # the polygons' own method 4 integrates the four folded fans instead, which differ from
    # the vertex fans by the faces' non-planarity (2e-6): 5.6e-10 diagonals measured
    polygons = sq.mass_properties(data.mesh())
    assert np.linalg.norm(d.center - polygons.center_of_mass) <= 1e-8 * diagonal
    # the lecture's variant (method 2 on each piece) is an approximation, not the centre
    assert np.linalg.norm(d.surface_center - p.center_of_mass) > 1e-6 * diagonal


def test_polygons_are_fanned_from_a_vertex_where_the_centroid_fan_folds():
    # the L's caps as hexagons: the vertex centroid (1, 1) is a corner, its fan degenerates
    outline = np.array(L_OUTLINE, dtype=np.float64)
    v = np.concatenate([np.c_[outline, np.zeros(6)], np.c_[outline, np.ones(6)]])
    sides = [[i, (i + 1) % 6, (i + 1) % 6 + 6, i + 6] for i in range(6)]
    mesh = sq.Mesh(v, [[5, 4, 3, 2, 1, 0], [6, 7, 8, 9, 10, 11], *sides])
    d = sq.convex_decomposition(mesh)
    check_pieces(d, mesh, 3.0, [5 / 6, 5 / 6, 0.5], 3.0, exact_vertices=True)
    # the notched square is star-shaped from no point of its own: refused, named
    outline = np.array(U_OUTLINE, dtype=np.float64)
    v = np.concatenate([np.c_[outline, np.zeros(8)], np.c_[outline, np.ones(8)]])
    sides = [[i, (i + 1) % 8, (i + 1) % 8 + 8, i + 8] for i in range(8)]
    faces = [list(range(7, -1, -1)), list(range(8, 16)), *sides]
    message = r"faces\[0\] \(8 vertices\) is star-shaped neither from its vertex centroid nor"
    with pytest.raises(sq.InvalidInputError, match=message):
        sq.convex_decomposition(sq.Mesh(v, faces))


def test_centroid_method_3b_on_the_l():
    v, f = prism(L_OUTLINE, L_CAPS, 1.0)
    c = sq.centroid(sq.Mesh(v, f), method="convex_decomposition")
    np.testing.assert_allclose(c.point, [5 / 6, 5 / 6, 0.5], atol=1e-14)
    np.testing.assert_array_equal(c.standard_error, 0)


def test_the_gil_is_released():
    # while one thread decomposes, the main thread keeps running Python
    mesh = sq.Mesh(*polyhedral_torus(n=8, k=5))
    done = threading.Event()
    worker = threading.Thread(target=lambda: (sq.convex_decomposition(mesh), done.set()))
    start = time.perf_counter()
    worker.start()
    ticks = 0
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    worker.join()
    assert time.perf_counter() - start > 0.05 and ticks > 10


# ------------------------------------------------------------------------- bad solids


def two_cubes(offset):
    v, f = cube_triangles()
    return sq.Mesh(np.concatenate([v, v + offset]), np.concatenate([f, f + 8]))


def test_bad_solids_raise_before_cgal():
    v, f = cube_triangles()
    with pytest.raises(sq.NotClosedError, match="has 4 boundary edges, 0 non-manifold edges"):
        sq.convex_decomposition(sq.Mesh(v, f[2:]))  # a face (two triangles) missing
    with pytest.raises(sq.NotClosedError, match="inconsistently oriented"):
        sq.convex_decomposition(sq.Mesh(v, np.concatenate([f[:1, ::-1], f[1:]])))
    # two cubes sharing an edge (non-manifold edge), then sharing a vertex only
    shared_edge = np.concatenate([v, v + [1, 1, 0]])
    _, keep = np.unique(shared_edge, axis=0, return_inverse=True)
    ff = np.concatenate([f, f + 8])
    with pytest.raises(sq.NotClosedError, match="1 non-manifold edges"):
        sq.convex_decomposition(sq.Mesh(np.unique(shared_edge, axis=0), keep.reshape(-1)[ff]))
    shared_vertex = np.concatenate([v, v + [1, 1, 1]])
    merged, keep = np.unique(shared_vertex, axis=0, return_inverse=True)
    with pytest.raises(sq.InvalidInputError, match=r"vertex-manifold mesh; vertex \d+ joins 2"):
        sq.convex_decomposition(sq.Mesh(merged, keep.reshape(-1)[ff]))
    with pytest.raises(sq.InvalidInputError, match=r"faces\[\d+\] and faces\[\d+\] intersect"):
        sq.convex_decomposition(two_cubes([0.5, 0.5, 0.5]))  # overlapping
    with pytest.raises(sq.InvalidInputError, match=r"faces\[\d+\] and faces\[\d+\] intersect"):
        sq.convex_decomposition(two_cubes([1.0, 0.0, 0.0]))  # touching along a face, unshared
    flat = v.copy()
    flat[7] = flat[3]  # the corner (1, 1, 1) moved onto (0, 1, 1): triangle 6 is (2, 3, 7)
    with pytest.raises(sq.InvalidInputError, match=r"faces\[6\] has zero area"):
        sq.convex_decomposition(sq.Mesh(flat, f))
    with pytest.raises(sq.DegenerateInputError, match="no faces"):
        sq.convex_decomposition(sq.Mesh(v, np.zeros((0, 3), dtype=np.int64)))
    with pytest.raises(sq.NotClosedError):
        sq.centroid(sq.Mesh(v, f[2:]), method="convex_decomposition")


def test_components_wound_against_each_other():
    # two disjoint cubes, the second inward: not a cavity (it is outside the first)
    v, f = cube_triangles()
    mesh = sq.Mesh(np.concatenate([v, v + [3, 0, 0]]), np.concatenate([f, f[:, ::-1] + 8]))
    with pytest.raises(sq.InvalidInputError, match="oriented inconsistently with each other"):
        sq.convex_decomposition(mesh)


@pytest.mark.parametrize("name", ["trimesh/shared.STL", "trimesh/joined_tetrahedra.obj",
                                  "trimesh/multibody.stl", "cgal/fused_vertices.off"])
def test_vendored_meshes_that_are_not_manifold_solids(name):
    with pytest.raises(sq.InvalidInputError):
        sq.convex_decomposition(load_data_mesh(name).mesh())


def test_degenerate_face_is_named():
    v, f = cube_triangles()
    v = np.concatenate([v, [[0.5, 0.5, 0.0]]])  # the midpoint of the bottom's diagonal
    # the bottom (z = 0) quad's two triangles, (0, 2, 6) and (0, 6, 4), become four, one
    # of them (0, 8, 6)... replaced by a sliver through the midpoint of (0, 6)
    bottom = [i for i, t in enumerate(f) if np.all(v[t][:, 2] == 0)]
    rest = np.delete(f, bottom, axis=0)
    new = np.array([[0, 2, 6], [0, 6, 8], [0, 8, 4], [8, 6, 4]])
    mesh = sq.Mesh(v, np.concatenate([rest, new]))
    with pytest.raises(sq.InvalidInputError, match=rf"faces\[{len(rest) + 1}\] has zero area"):
        sq.convex_decomposition(mesh)


def test_the_report_shows_method_3b(tmp_path):
    v, f = prism(U_OUTLINE, U_CAPS, 3.0)
    path = tmp_path / "notched_cube.off"
    rows = [f"{float(x)!r} {float(y)!r} {float(z)!r}" for x, y, z in v]
    rows += [f"3 {a} {b} {c}" for a, b, c in f]
    path.write_text(f"OFF\n{len(v)} {len(f)} 0\n" + "\n".join(rows) + "\n")
    result = run_cli("report", str(path))
    assert result.returncode == 0, result.stderr
    exact = next(line for line in result.stdout.splitlines() if "convex pieces (method 3b)" in line)
    lecture = next(line for line in result.stdout.splitlines() if "3b, method 2 per piece" in line)
    d = sq.convex_decomposition(sq.Mesh(v, f))
    assert f"({len(d.pieces)} convex pieces)" in exact
    # after the point, the distance to the true centroid in diagonals
    def distance(line):
        return float(re.search(r"\)  (\S+)  \(\d+ convex pieces\)", line).group(1))

    assert distance(exact) < 1e-12
    expected = np.linalg.norm(d.surface_center - [1.5, 11 / 8, 1.5]) / np.sqrt(27)
    assert distance(lecture) == pytest.approx(expected, rel=1e-2, abs=1e-12)


def test_the_report_skips_large_meshes():
    result = run_cli("report")  # the demo torus: 4608 fan triangles
    assert result.returncode == 0, result.stderr
    assert "convex decomposition (method 3b): skipped, 4608 triangles" in result.stdout
