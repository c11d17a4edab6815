"""``python -m shapequery report``: exits 0 and prints the Descartes / Gauss-Bonnet
section, with numbers that agree with an independent count."""

from __future__ import annotations

import io
import re
from decimal import Context, Decimal
from pathlib import Path

import numpy as np
import pytest
import shapequery as sq
from conftest import data_path, load_data_mesh, tetrahedron
from oracles import euler_characteristic, noisy_torus, run_cli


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


# ------------------------------------------------ every scale (issue 15: ZeroDivisionError)
# The regular tetrahedron of conftest (vertices (+-1, +-1, +-1) with an even number of
# minus signs, edge a = 2 sqrt(2)) scaled by 2**k: volume a^3 / (6 sqrt(2)) = 8/3, area
# sqrt(3) a^2 = 8 sqrt(3), inertia about any axis through the centre V a^2 / 20 = 16/15,
# times 2**(3k), 2**(2k), 2**(5k). Exact decimal arithmetic for values no double holds.

_CONTEXT = Context(prec=40)


def _closed_form(value: str, k: int, dimension: int) -> Decimal:
    return _CONTEXT.multiply(Decimal(value), _CONTEXT.power(Decimal(2), dimension * k))


def _report_at(k: int, monkeypatch) -> str:
    from shapequery import _report

    monkeypatch.setattr(_report, "MEDIAL_SAMPLES", 400)  # the section's code, at less cost
    vertices, faces = tetrahedron()
    out = io.StringIO()
    _report.report(sq.Mesh(np.ldexp(vertices, k), faces), f"tetrahedron * 2**{k}", out)
    return out.getvalue()


def _number(out: str, pattern: str) -> Decimal:
    return Decimal(re.search(pattern, out).group(1))


def _close(got: Decimal, want: Decimal) -> bool:
    return abs(got - want) <= abs(want) * Decimal("1e-9")


def _bounding_ratios(out: str) -> list[str]:
    """The '/ hull' column of the bounding-volume table: the same at every scale."""
    table = out.split("/ hull\n")[1].split("Delaunay")[0]
    return [line.split()[-1] for line in table.splitlines()]


# subnormal coordinates (2**-1070), a volume below the smallest double (2**-500), moments
# above the largest (2**1020)
@pytest.mark.parametrize("k", [-1070, -500, -120, 0, 20, 500, 1020])
def test_report_on_the_tetrahedron_at_every_scale(k, monkeypatch):
    out = _report_at(k, monkeypatch)
    mass = out.split("Mass properties")[1]
    assert _close(_number(mass, r"volume\s+(\S+)"), _closed_form("2.666666666666666666667", k, 3))
    area = _closed_form(str(8 * Decimal(3).sqrt(_CONTEXT)), k, 2)
    assert _close(_number(mass, r"surface area\s+(\S+)"), area)
    assert _close(_number(out, r"Normals\n  surface area\s+(\S+)"), area)
    moments = re.search(r"principal moments\s+\((\S+), (\S+), (\S+)\)", out).groups()
    for m in moments:  # printed to 6 digits
        want = _closed_form("1.066666666666666666667", k, 5)
        assert abs(Decimal(m) - want) <= want * Decimal("1e-5")
    hull = _number(out, r"convex hull\s+4 vertices, 4 triangles, volume (\S+),")
    assert _close(hull, _closed_form("2.666666666666666666667", k, 3))
    assert _bounding_ratios(out) == _bounding_ratios(_report_at(0, monkeypatch))
    assert "sum (gauss_bonnet) 12.5663706144" in out


def test_report_cli_on_a_tiny_tetrahedron(tmp_path):
    # the case through the command line: no traceback, exit status 0
    vertices, faces = tetrahedron()
    path = tmp_path / "tiny.off"
    path.write_text("OFF\n4 4 0\n" + "".join(f"{x!r} {y!r} {z!r}\n" for x, y, z in
                                              (vertices * 1e-110).tolist())
                    + "".join(f"3 {a} {b} {c}\n" for a, b, c in faces))
    result = run_cli("report", str(path))
    assert result.returncode == 0, result.stderr
    assert "Traceback" not in result.stderr
    volume = _number(result.stdout.split("Mass properties")[1], r"volume\s+(\S+)")
    want = Decimal(8) / 3 * Decimal("1e-110") ** 3
    assert abs(volume - want) <= want * Decimal("1e-9")


def test_report_on_a_point_cloud_runs_the_medial_axis_with_and_without_sampling_ratio():
    # 5,000 torus samples, noise 20 % of the spacing: the default crust has genus 2 here
    # (test_power_crust.py), the deferred poles give the torus's genus 1
    from shapequery._report import report

    out = io.StringIO()
    report(sq.Mesh(noisy_torus(5_000, 0.2, seed=1), np.zeros((0, 3), np.int64)), "torus", out)
    text = out.getvalue()
    default = text.split("Medial axis of the 5000 points (default)")[1].split("Medial axis")[0]
    robust = text.split("Medial axis of the 5000 points (sampling_ratio=0.4)")[1]
    assert "deferred" not in default
    assert re.search(r"labels by power_crust; \d+ deferred\)", robust)
    assert re.search(r"^  power crust +\d+ faces, closed True, 1 components, genus 1, chi 0$",
                     robust, re.M)
