"""medial_axis (the whole pipeline), its files, the ``shapequery medial-axis`` command and
the report's medial-axis section. The stages are tested in their own files; here the
oracles are the shapes' known medial axes and topology, and the files read back."""

from __future__ import annotations

import importlib
import io
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import shapequery as sq
from conftest import load_data_mesh

# the module (shapequery.medial_axis, the attribute, is the function)
medial_axis_module = importlib.import_module("shapequery.medial_axis")


def sphere_samples(n: int, seed: int = 0, noise: float = 1e-4) -> np.ndarray:
    rng = np.random.default_rng(seed)
    u = rng.normal(size=(n, 3))
    return u / np.linalg.norm(u, axis=1, keepdims=True) * (1 + noise * rng.random((n, 1)))


def torus_samples(n: int, seed: int = 0, major: float = 1.0, minor: float = 0.4) -> np.ndarray:
    rng = np.random.default_rng(seed)
    u, v = rng.random((2, 4 * n)) * 2 * np.pi
    keep = rng.random(4 * n) < (major + minor * np.cos(v)) / (major + minor)
    u, v = u[keep][:n], v[keep][:n]
    ring = major + minor * np.cos(v)
    p = np.column_stack([ring * np.cos(u), ring * np.sin(u), minor * np.sin(v)])
    return p + rng.normal(scale=1e-5, size=p.shape)


@pytest.fixture(scope="module")
def sphere() -> sq.MedialAxis:
    # the medial axis of a sphere is one point, the most unstable there is: noise moves
    # the poles by about noise * R / spacing, so the noise here is tiny
    return sq.medial_axis(sphere_samples(3000, noise=1e-7), union_axis=True)


@pytest.fixture(scope="module")
def torus() -> sq.MedialAxis:
    return sq.medial_axis(torus_samples(6000))


def test_sphere(sphere) -> None:
    b = sphere.inner_balls
    assert len(b) > 0 and sphere.label_method == "power_crust"
    assert np.abs(b.radii - 1).max() < 0.05
    assert np.linalg.norm(b.centers, axis=1).max() < 0.05
    assert sphere.dual_shape.euler_characteristic == 1  # a ball
    t = sq.topology(sphere.crust)
    assert t.is_closed and t.genus == 0 and t.components == 1
    assert sphere.n_unlabeled == 0
    # inner balls are the poles labeled inner
    inner = np.flatnonzero(sphere.labels > 0)
    np.testing.assert_array_equal(b.centers, sphere.poles.centers[inner])
    np.testing.assert_array_equal(b.radii, sphere.poles.radii[inner])


def test_torus(torus) -> None:
    b = torus.inner_balls
    core, radius = _core_errors(torus)
    assert core < 1e-3 and radius < 1e-3
    assert np.percentile(np.abs(b.radii - 0.4), 90) < 0.01
    assert torus.dual_shape.euler_characteristic == 0  # homotopy equivalent to the solid torus
    t = sq.topology(torus.crust)
    assert t.is_closed and t.genus == 1


def _core_errors(ma: sq.MedialAxis) -> tuple[float, float]:
    b = ma.inner_balls
    core = np.hypot(np.hypot(b.centers[:, 0], b.centers[:, 1]) - 1, b.centers[:, 2])
    return float(np.median(core)), float(np.median(np.abs(b.radii - 0.4)))


def test_errors_shrink_with_density(torus) -> None:
    # Theorem 16: the inner poles converge to the medial axis as the sampling gets
    # denser (medians: a random sample has a few badly sampled patches at any density)
    sparse = _core_errors(sq.medial_axis(torus_samples(1500, seed=5)))
    dense = _core_errors(torus)
    assert dense[0] < sparse[0] / 2 and dense[1] < sparse[1] / 2, (sparse, dense)


def test_summary(sphere) -> None:
    text = sphere.summary(indent="  ")
    t = sq.topology(sphere.crust)
    assert f"  inner balls B_I    {len(sphere.inner_balls)}\n" in text
    assert f"{t.faces} faces, closed True, 1 components, genus 0, chi 2" in text
    k = sphere.dual_shape
    assert f"{len(k.vertices)} V, {len(k.edges)} E, {len(k.triangles)} F" in text


def test_timings(sphere) -> None:
    assert list(sphere.timings) == ["poles", "power_crust", "inner_balls", "dual_shape",
                                    "union_medial_axis"]
    assert all(t >= 0 for t in sphere.timings.values())


def test_union_axis_is_off_by_default() -> None:
    # M_I is opt-in while its Euler characteristic on some polar balls is off: no stage,
    # no field, no file.
    ma = sq.medial_axis(sphere_samples(300, noise=1e-7))
    assert ma.union_medial_axis is None and "union_medial_axis" not in ma.timings
    assert "M_I" not in ma.summary()


@pytest.mark.parametrize("name", ["libigl/bunny.off", "trimesh/torus.STL"])
def test_mesh_labels_agree_with_the_power_crust(name: str) -> None:
    data = load_data_mesh(name)
    mesh = data.mesh()
    points = sq.sample_surface(mesh, 5000, seed=1).points
    by_mesh = sq.medial_axis(points, mesh=mesh)
    by_crust = sq.medial_axis(points)
    assert by_mesh.label_method == "mesh"
    np.testing.assert_array_equal(by_mesh.poles.centers, by_crust.poles.centers)
    agree = np.mean(by_mesh.labels == by_crust.labels)
    assert agree > 0.95, agree


def test_save_writes_files_that_read_back(sphere, tmp_path) -> None:
    paths = sphere.save(tmp_path / "out")
    assert sorted(paths) == ["crust", "dual_shape", "inner_balls", "poles", "power_shape",
                             "union_medial_axis"]
    assert all(os.path.isfile(p) for p in paths.values())
    np.testing.assert_array_equal(sq.load(paths["inner_balls"]).vertices, sphere.inner_balls.centers)
    np.testing.assert_array_equal(sq.load(paths["poles"]).vertices, sphere.poles.centers)
    crust = sq.load(paths["crust"])
    np.testing.assert_array_equal(crust.vertices, sphere.crust.vertices)
    np.testing.assert_array_equal(crust.indices, sphere.crust.indices)
    header = Path(paths["poles"]).read_bytes().split(b"end_header")[0]
    for prop in (b"radius", b"char label", b"confidence", b"uchar from_box"):
        assert prop in header
    assert sq.load(paths["dual_shape"]).n_faces == len(sphere.dual_shape.triangles)
    assert sphere.union_medial_axis is not None
    assert sq.load(paths["union_medial_axis"]).n_faces == len(sphere.union_medial_axis.triangles)


def test_progress_lines(monkeypatch) -> None:
    monkeypatch.setattr(medial_axis_module, "PROGRESS_AFTER", 0.0)
    stream = io.StringIO()
    sq.medial_axis(sphere_samples(3000), progress=stream, union_axis=True)
    text = stream.getvalue()
    for stage in ("[1/5] poles", "[2/5] power_crust", "[4/5] dual_shape",
                  "[5/5] union_medial_axis"):
        assert stage in text
    assert "done in" in text
    monkeypatch.setattr(medial_axis_module, "PROGRESS_AFTER", 1.0)
    quiet = io.StringIO()
    sq.medial_axis(sphere_samples(200), progress=quiet)  # fast stages print nothing
    assert quiet.getvalue() == ""


def test_bad_input() -> None:
    with pytest.raises(sq.InvalidInputError):
        sq.medial_axis(np.zeros((4, 3)))
    with pytest.raises(sq.InvalidInputError, match="^points must have shape"):
        sq.medial_axis(np.zeros((10, 2)))
    p = sphere_samples(100)
    p[3, 1] = np.nan
    with pytest.raises(sq.InvalidInputError, match=r"points\[3\] is not finite"):
        sq.medial_axis(p)


# ----------------------------------------------------------------------------- the CLI


def _run(*args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    package_parent = str(Path(sq.__file__).resolve().parents[1])
    env["PYTHONPATH"] = os.pathsep.join([package_parent, env.get("PYTHONPATH", "")])
    return subprocess.run([sys.executable, "-m", "shapequery", *args], capture_output=True,
                          text=True, env=env, timeout=300)


def test_cli_on_a_point_file(tmp_path) -> None:
    points = torus_samples(3000, seed=2)
    np.savetxt(tmp_path / "torus.xyz", points, fmt="%.17g")
    result = _run("medial-axis", str(tmp_path / "torus.xyz"), "-o", str(tmp_path / "out"),
                  "--union-axis")
    assert result.returncode == 0, result.stderr
    assert re.search(r"^samples +3000$", result.stdout, re.M)
    assert "genus 1" in result.stdout and "closed True" in result.stdout
    for name in ("inner_balls", "poles", "power_shape", "dual_shape", "union_medial_axis", "crust"):
        assert (tmp_path / "out" / f"{name}.ply").is_file()
    expected = sq.medial_axis(points)  # the same numbers as the API
    assert len(sq.load(tmp_path / "out" / "inner_balls.ply").vertices) == len(expected.inner_balls)


def test_cli_on_npy_and_on_mesh_samples(tmp_path) -> None:
    np.save(tmp_path / "s.npy", sphere_samples(1000))
    result = _run("medial-axis", str(tmp_path / "s.npy"), "-o", str(tmp_path / "a"), "--quiet")
    assert result.returncode == 0, result.stderr
    mesh = tmp_path / "torus.ply"
    sq.save(mesh, sq.primitives.torus(major_segments=96, minor_segments=48))
    result = _run("medial-axis", str(mesh), "-o", str(tmp_path / "b"), "--samples", "4000",
                  "--seed", "3", "--labels", "mesh", "--noise", "1e-7")
    assert result.returncode == 0, result.stderr
    assert "4000 surface samples (seed 3) of" in result.stderr
    assert "noise 1e-07 of the diagonal" in result.stderr
    assert "labels by mesh" in result.stdout
    result = _run("medial-axis", str(mesh), "-o", str(tmp_path / "c"), "--noise", "1e-7")
    assert result.returncode == 0, result.stderr
    assert re.search(r"^samples +4608$", result.stdout, re.M)  # the vertices


def test_cli_on_exactly_coplanar_vertices(tmp_path) -> None:
    # the vertices of planar quads: flat Delaunay cells, whose circumcentres are no poles
    mesh = tmp_path / "torus.ply"
    sq.save(mesh, sq.primitives.torus(major_segments=96, minor_segments=48))
    result = _run("medial-axis", str(mesh), "-o", str(tmp_path / "c"))
    assert result.returncode == 0, result.stderr
    poles = sq.load(tmp_path / "c" / "poles.ply").vertices
    assert np.isfinite(poles).all()


def test_crust_of_exactly_coplanar_vertices() -> None:
    ma = sq.medial_axis(sq.primitives.torus(major_segments=96, minor_segments=48).vertices)
    t = sq.topology(ma.crust)
    assert t.is_closed and t.genus == 1


def test_cli_errors(tmp_path) -> None:
    result = _run("medial-axis", str(tmp_path / "missing.xyz"), "-o", str(tmp_path / "o"))
    assert result.returncode == 2 and "missing.xyz" in result.stderr
    (tmp_path / "flat.xyz").write_text("".join(f"{i} {j} 0\n" for i in range(4) for j in range(4)))
    result = _run("medial-axis", str(tmp_path / "flat.xyz"), "-o", str(tmp_path / "o"))
    assert result.returncode == 2 and "coplanar" in result.stderr
    np.save(tmp_path / "s.npy", sphere_samples(100))
    result = _run("medial-axis", str(tmp_path / "s.npy"), "-o", str(tmp_path / "o"),
                  "--samples", "10")
    assert result.returncode == 2 and "need a mesh input" in result.stderr


def test_report_has_a_medial_axis_section() -> None:
    result = _run("report")
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert "Medial axis (10000 area-uniform surface samples, seed 0, noise 1e-07" in out
    b_i = int(out.split("inner balls B_I")[1].split()[0])
    b_v = int(out.split("Voronoi balls B_V")[1].split()[0])
    assert b_v > b_i > 0  # the paper's Figure 1 finding
    assert re.search(r"^  power crust +\d+ faces, closed True, 1 components, genus 1, chi 0$", out,
                     re.M)
    assert re.search(r"^  input surface +closed True, 1 components, genus 1, chi 0$", out, re.M)
    assert "dual shape" in out
