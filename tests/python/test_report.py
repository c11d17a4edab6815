"""``python -m shapequery report``: exits 0 and prints the Descartes / Gauss-Bonnet
section, with numbers that agree with an independent count."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import shapequery as sq
from conftest import data_path, load_data_mesh
from oracles import euler_characteristic, run_cli


def _descartes(stdout: str) -> tuple[float, float]:
    """(2*pi*chi, gauss_bonnet error) as printed."""
    assert "Descartes / Gauss-Bonnet: sum of angle deficits against 2*pi*chi" in stdout
    target = float(re.search(r"2\*pi\*chi\s+(\S+)\n", stdout).group(1))
    error = float(re.search(r"sum \(gauss_bonnet\)\s+\S+\s+error (\S+)", stdout).group(1))
    return target, error


def test_report_on_the_demo_shape():
    result = run_cli("report")
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("shapequery report: demo torus")
    target, error = _descartes(result.stdout)
    assert target == 0.0  # the torus: chi = 0
    assert abs(error) < 1e-9
    assert "genus              1" in result.stdout
    assert "1152 - 2304 + 1152 = 0" in result.stdout


def _loadable(path: Path) -> None:
    """Skips while shapequery.load is still the placeholder."""
    try:
        sq.load(path)
    except NotImplementedError:
        pytest.skip("shapequery.load is not implemented yet")


@pytest.fixture
def tiny_off(tmp_path) -> Path:
    path = tmp_path / "tetrahedron.off"
    path.write_text(
        "OFF\n4 4 0\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n"
    )
    return path


def test_report_on_a_small_file(tiny_off):
    _loadable(tiny_off)
    result = run_cli("report", str(tiny_off))
    assert result.returncode == 0, result.stderr
    target, error = _descartes(result.stdout)
    assert target == pytest.approx(4 * np.pi) and abs(error) < 1e-12
    assert "4 - 6 + 4 = 2" in result.stdout


@pytest.mark.parametrize(
    "name", ["trimesh/shared.STL", "libigl/halftunnel.off", "cgal/fused_vertices.off"]
)
def test_report_on_a_data_mesh(name):
    path = data_path(name)
    _loadable(path)
    result = run_cli("report", str(path))
    assert result.returncode == 0, result.stderr
    d = load_data_mesh(name)
    chi = euler_characteristic(d.offsets, d.indices)
    target, error = _descartes(result.stdout)
    assert target == pytest.approx(2 * np.pi * chi, rel=1e-10)
    assert abs(error) < 1e-6  # halftunnel's quads are planar to ~1e-7
    assert f"= {chi}\n" in result.stdout


def test_report_on_a_missing_file(tmp_path, tiny_off):
    _loadable(tiny_off)
    result = run_cli("report", str(tmp_path / "no-such-mesh.off"))
    assert result.returncode == 2
    assert "shapequery report:" in result.stderr and "no-such-mesh.off" in result.stderr
    assert result.stdout == ""


def test_version():
    result = run_cli("--version")
    assert result.returncode == 0
    assert result.stdout.strip() == sq.__version__


def test_report_bounding_volumes_of_the_tetrahedron(tiny_off):
    _loadable(tiny_off)
    result = run_cli("report", str(tiny_off))
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert "convex hull        4 vertices, 4 triangles, volume 2.666666667" in out
    # regular tetrahedron of volume 8/3: minimal ball radius sqrt(3), best box 8 (ratio 3)
    ball = float(re.search(r"minimal ball\s+(\S+)", out).group(1))
    assert ball == pytest.approx(4 / 3 * np.pi * 3**1.5, rel=1e-9)
    assert re.search(r"box \(search\)\s+8(\.0+)?\s+3\.000", out)
    assert re.search(r"aabb\s+8(\.0+)?\s+3\.000", out)


def test_report_delaunay_and_voronoi_sections(tmp_path):
    """Vertices in general position: the printed counts equal scipy's."""
    spatial = pytest.importorskip("scipy.spatial")
    rng = np.random.default_rng(0)
    v = rng.random((60, 3))
    v = np.concatenate([v, v[:2]])  # two duplicates
    faces = [[i, i + 1, i + 2] for i in range(0, 57, 3)]
    path = tmp_path / "cloud.off"
    path.write_text(
        f"OFF\n{len(v)} {len(faces)} 0\n"
        + "".join(f"{x!r} {y!r} {z!r}\n" for x, y, z in v.tolist())
        + "".join(f"3 {a} {b} {c}\n" for a, b, c in faces)
    )
    _loadable(path)
    result = run_cli("report", str(path))
    assert result.returncode == 0, result.stderr
    out = result.stdout
    ref = spatial.Delaunay(v[:60])
    hull = spatial.ConvexHull(v[:60])
    edges = {tuple(sorted((s[i], s[j]))) for s in ref.simplices for i in range(4) for j in range(i)}
    assert "vertices           60 (2 duplicates merged)" in out
    assert f"tetrahedra         {len(ref.simplices)}\n" in out
    assert f"hull triangles     {len(hull.simplices)}\n" in out
    assert f"{60 - len(hull.vertices)} bounded, {len(hull.vertices)} unbounded" in out
    assert f"ridges             {len(edges)}\n" in out
    error = float(re.search(r"volumes sum \S+ of \S+ \(error (\S+)\)", out).group(1))
    assert abs(error) < 1e-12
    assert re.search(r"  delaunay\s+\d+\.\d+ ms", out)


def test_report_on_planar_vertices(tmp_path):
    path = tmp_path / "square.off"
    path.write_text("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")
    _loadable(path)
    result = run_cli("report", str(path))
    assert result.returncode == 0, result.stderr
    assert "Delaunay tetrahedralization of the vertices\n  not defined:" in result.stdout
    assert "coplanar" in result.stdout
