"""Batch processing on Dask (python/shapequery/batch.py, ``shapequery batch``) and the
point queries on Dask arrays (python/shapequery/_dask.py).

Everything runs on a real ``LocalCluster`` of 2 worker processes, no mocks. Oracles:
* the serial answer: each query of the public API called here, in this process, on the
  mesh read by conftest's loaders (independent of ``shapequery.load``);
* bad files built here (truncated, NaN coordinate, zero bytes) with the exception
  ``shapequery.load`` raises for each, called serially;
* the numpy call of the same query for the Dask arrays;
* the set of input files for the fault-injection and resume runs (each exactly once).
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import shapequery as sq

pytest.importorskip("distributed")
pytest.importorskip("pandas")
pytest.importorskip("pyarrow")

import conftest  # noqa: E402
import dask.array as da  # noqa: E402
from distributed import Client  # noqa: E402
from shapequery.__main__ import main  # noqa: E402
from shapequery.batch import (  # noqa: E402
    DEFAULT_QUERIES,
    QUERIES,
    Progress,
    batch_rows,
    columns,
    find_mesh_files,
    local_cluster,
    read_table,
    to_dataframe,
)

MESH_SUFFIXES = (".stl", ".ply", ".obj")


@pytest.fixture(scope="module")
def mesh_folder() -> Path:
    """The folder of real meshes the batch runs over (the vendored trimesh models)."""
    return conftest.VENDORED_DIR / "trimesh"


@pytest.fixture(scope="module")
def mesh_names(mesh_folder: Path) -> list[str]:
    """Names relative to the vendored folder of its meshes, for conftest.load_data_mesh."""
    return sorted(
        p.relative_to(conftest.VENDORED_DIR).as_posix()
        for p in mesh_folder.iterdir()
        if p.suffix.lower() in MESH_SUFFIXES and p.stat().st_size <= conftest.MAX_BYTES
    )


@pytest.fixture(scope="module")
def bad_files(tmp_path_factory: pytest.TempPathFactory, mesh_folder: Path) -> dict[str, Path]:
    """A truncated binary STL, an OFF with a NaN coordinate and a zero-byte PLY."""
    folder = tmp_path_factory.mktemp("bad")
    truncated = folder / "truncated.STL"
    truncated.write_bytes((mesh_folder / "torus.STL").read_bytes()[:1000])
    nan = folder / "nan.off"
    nan.write_text("OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 nan\n0 0 1\n3 0 1 2\n3 0 2 3\n")
    empty = folder / "empty.ply"
    empty.write_bytes(b"")
    return {"truncated": truncated, "nan": nan, "empty": empty}


@pytest.fixture(scope="module")
def collection(tmp_path_factory, mesh_folder, mesh_names, bad_files) -> Path:
    """The real meshes (copied) and the three bad files, in one folder with a subfolder."""
    folder = tmp_path_factory.mktemp("collection")
    for name in mesh_names:
        shutil.copy(conftest.VENDORED_DIR / name, folder / Path(name).name)
    (folder / "bad").mkdir()
    for path in bad_files.values():
        shutil.copy(path, folder / "bad" / path.name)
    (folder / "notes.txt").write_text("not a mesh: a folder search skips it\n")
    return folder


def worker_pid(client: Client, address: str) -> int | None:
    """The pid of the worker process at ``address``, from its nanny in this process: no
    message to the worker, which may be dying (a message to a dead worker waits 30 s)."""
    for nanny in client.cluster.workers.values():
        if nanny.worker_address == address:
            return int(nanny.pid) if nanny.pid else None
    return None


@pytest.fixture(scope="module")
def client():
    """A LocalCluster of 2 worker processes, shared by this file's tests."""
    with local_cluster(workers=2) as cluster, Client(cluster, set_as_default=False) as c:
        c.wait_for_workers(2)
        yield c


@pytest.fixture(scope="module")
def table(collection, client):
    """sq.batch over the collection, every query but the medial axis."""
    queries = [q for q in QUERIES if q != "medial_axis"]
    return sq.batch(collection, queries=queries, client=client)


# --------------------------------------------------------------------------- oracle


def serial_values(mesh: sq.Mesh) -> dict[str, list | Exception]:
    """Each query's columns computed here by the public API, or the exception raised."""
    calls = {
        "topology": lambda: (
            lambda t: [t.euler_characteristic, t.components, t.boundary_loops, t.is_closed,
                       t.is_oriented, t.genus]
        )(sq.topology(mesh)),
        "face_areas": lambda: [sq.face_areas(mesh).sum()],
        "mass_properties": lambda: (
            lambda p: [p.volume, *p.center_of_mass, *p.principal_moments]
        )(sq.mass_properties(mesh)),
        "convex_hull": lambda: (lambda h: [h.volume, h.area])(sq.convex_hull(mesh)),
        "minimal_enclosing_ball": lambda: (
            lambda b: [*b.center, b.radius]
        )(sq.minimal_enclosing_ball(mesh)),
        "oriented_bounding_box": lambda: (  # the box of the hull's vertices, as documented
            lambda b: [*b.extents, b.volume]
        )(sq.oriented_bounding_box(sq.convex_hull(mesh).mesh.vertices, method="fast")),
        "aabb": lambda: (lambda b: [*b.lower, *b.upper])(sq.aabb(mesh)),
    }
    out: dict[str, list | Exception] = {}
    for query, call in calls.items():
        try:
            out[query] = call()
        except Exception as exc:
            out[query] = exc
    return out


def is_na(value) -> bool:
    import pandas as pd

    return value is None or value is pd.NA or (isinstance(value, float) and np.isnan(value))


def assert_row_matches(row, mesh: sq.Mesh, expected: dict[str, list | Exception]) -> None:
    assert is_na(row["error"]), row["error"]
    assert row["n_vertices"] == mesh.n_vertices and row["n_faces"] == mesh.n_faces
    query_errors = "" if is_na(row["query_errors"]) else row["query_errors"]
    for query, values in expected.items():
        names = [name for name, _ in QUERIES[query]]
        if isinstance(values, Exception):
            assert f"{query}: {type(values).__name__}: " in query_errors, (row["path"], query)
            assert all(is_na(row[name]) for name in names)
            continue
        assert f"{query}:" not in query_errors
        for name, value in zip(names, values):
            if value is None:  # genus of a non-oriented or non-manifold mesh
                assert is_na(row[name]), (row["path"], name)
            elif isinstance(value, (bool, np.bool_, int, np.integer)):
                assert row[name] == value, (row["path"], name)
            else:  # the STL oracle reader orders the vertices otherwise: rounding only
                np.testing.assert_allclose(row[name], value, rtol=1e-9, atol=1e-12,
                                           err_msg=f"{row['path']} {name}")


# --------------------------------------------------------------------------- tests


def test_table_of_real_meshes_equals_serial_answers(table, collection, mesh_names):
    rows = {Path(p).name: r for p, r in zip(table["path"], table.to_dict("records"))}
    assert list(table.columns) == [name for name, _ in columns([q for q in QUERIES
                                                                 if q != "medial_axis"])]
    assert len(table) == len(mesh_names) + 3  # notes.txt is not a mesh
    for name in mesh_names:
        mesh = conftest.load_data_mesh(name).mesh()
        row = rows[Path(name).name]
        assert row["size"] == (conftest.VENDORED_DIR / name).stat().st_size
        assert row["format"] == Path(name).suffix.lower().lstrip(".")
        assert row["seconds"] > 0
        assert_row_matches(row, mesh, serial_values(mesh))
    # the folder's closed genus-1 torus, as its manifest says
    torus = rows["torus.STL"]
    assert (torus["genus"], torus["euler_characteristic"], torus["is_closed"]) == (1, 0, True)


def test_bad_files_are_rows_with_their_errors(table, bad_files):
    rows = {Path(p).name: r for p, r in zip(table["path"], table.to_dict("records"))}
    for path in bad_files.values():
        row = rows[path.name]
        with pytest.raises(Exception) as serial:  # the serial answer: load raises
            sq.load(row["path"])
        assert row["error"] == f"{type(serial.value).__name__}: {serial.value}"
        assert row["error"].startswith("InvalidInputError: ") and str(path.name) in row["error"]
        assert row["size"] == path.stat().st_size
        assert all(is_na(row[name]) for name in ("n_vertices", "n_faces", "genus", "volume"))
    assert "not finite" in rows["nan.off"]["error"]
    assert rows["empty.ply"]["size"] == 0


def test_default_queries_and_table_order(collection, client):
    files = find_mesh_files([collection])
    assert files == sorted(files) and all(os.path.isabs(p) for p in files)
    table = sq.batch(files[::-1], client=client)  # the order of the paths given
    assert list(table["path"]) == files[::-1]
    assert list(table.columns) == [name for name, _ in columns(DEFAULT_QUERIES)]
    assert "medial_axis_inner_balls" not in table.columns


def test_opt_in_medial_axis_and_exact_box(mesh_folder, client):
    """The documented recipe, serially: MEDIAL_SAMPLES surface samples (seed 0) with
    noise of MEDIAL_NOISE of their diagonal, then sq.medial_axis; the exact box."""
    from shapequery.batch import MEDIAL_NOISE, MEDIAL_SAMPLES

    path = mesh_folder / "multibody.stl"
    table = sq.batch(path, queries=["medial_axis", "oriented_bounding_box"],
                     obb_method="exact", client=client)
    row = table.iloc[0]
    mesh = conftest.load_data_mesh("trimesh/multibody.stl").mesh()
    points = sq.sample_surface(sq.load(path), MEDIAL_SAMPLES, seed=0).points
    diagonal = np.linalg.norm(points.max(axis=0) - points.min(axis=0))
    points = points + np.random.default_rng(0).normal(scale=MEDIAL_NOISE * diagonal,
                                                      size=points.shape)
    ma = sq.medial_axis(points)
    assert (row["medial_axis_poles"], row["medial_axis_inner_balls"],
            row["medial_axis_crust_faces"]) == (len(ma.poles.radii), len(ma.inner_balls.radii),
                                                ma.crust.n_faces)
    box = sq.oriented_bounding_box(mesh, method="exact")
    np.testing.assert_allclose(row["oriented_bounding_box_volume"], box.volume, rtol=1e-9)
    assert box.volume <= sq.oriented_bounding_box(mesh, method="fast").volume * (1 + 1e-12)
    assert "genus" not in table.columns and "volume" not in table.columns


def test_unknown_query_and_missing_input_are_refused(collection, client):
    with pytest.raises(sq.InvalidInputError, match="unknown query 'volume'.*allowed: topology"):
        sq.batch(collection, queries=["volume"], client=client)
    with pytest.raises(sq.InvalidInputError, match="obb_method must be one of"):
        list(batch_rows([], client, obb_method="best"))
    with pytest.raises(sq.InvalidInputError, match="nowhere.ply' is not a file"):
        find_mesh_files([collection / "nowhere.ply"])
    with pytest.raises(sq.InvalidInputError, match="matches no file"):
        find_mesh_files([str(collection / "*.off")])


def test_glob_and_folder_inputs(collection, mesh_names):
    from_glob = find_mesh_files([str(collection / "*.STL"), str(collection / "bad" / "*")])
    assert [Path(p).name for p in from_glob] == sorted(
        [Path(n).name for n in mesh_names if n.endswith(".STL")]) + sorted(
        ["empty.ply", "nan.off", "truncated.STL"])
    assert len(find_mesh_files([collection, collection / "torus.STL"])) == len(mesh_names) + 3


def test_a_killed_worker_loses_and_doubles_no_row(tmp_path, mesh_folder, client):
    """SIGKILL of a worker process that holds finished results not yet read and runs a
    file: Dask replaces the worker and runs both files again; every file gives exactly
    one row, none of them an error."""
    paths = []
    for i in range(16):
        paths.append(str(tmp_path / f"torus_{i:02d}.STL"))
        shutil.copy(mesh_folder / "torus.STL", paths[-1])
    rows = []
    killed = None
    for row in batch_rows(paths, client, queries=["topology", "mass_properties"]):
        rows.append(row)
        if killed is None and len(rows) == 2:
            deadline = time.monotonic() + 30
            while not (victims := [w for w, keys in client.has_what().items()
                                   if keys and client.processing()[w]]):
                assert time.monotonic() < deadline, "no worker holds a result and runs a file"
                time.sleep(0.01)  # rows are not read meanwhile: results wait on the workers
            pid = worker_pid(client, victims[0])
            assert pid is not None
            os.kill(pid, signal.SIGKILL)
            killed = pid
    assert killed is not None
    assert sorted(r["path"] for r in rows) == sorted(paths)  # none lost, none doubled
    expected = serial_values(conftest.load_data_mesh("trimesh/torus.STL").mesh())
    for row in rows:
        assert row["error"] is None, row["error"]
        assert (row["genus"], row["is_closed"]) == (1, True)
        np.testing.assert_allclose(row["volume"], expected["mass_properties"][0], rtol=1e-9)
    client.wait_for_workers(2, timeout=60)
    assert killed not in client.run(os.getpid).values()  # a new process took its place


def kill_workers_running(client: Client, wanted, killed: list[int], stop: threading.Event,
                         most: int | None = None, pause: float = 0.02) -> None:
    """SIGKILLs each worker process (once) that runs a task ``wanted(keys)`` accepts, until
    ``stop`` is set or ``most`` were killed; their pids go to ``killed``."""
    while not stop.is_set() and (most is None or len(killed) < most):
        for worker, keys in client.processing().items():
            pid = worker_pid(client, worker) if wanted(keys) else None
            if pid is not None and pid not in killed:
                os.kill(pid, signal.SIGKILL)
                killed.append(pid)
        time.sleep(pause)


def test_files_go_to_tasks_in_runs_of_consecutive_small_files(tmp_path, monkeypatch):
    """Oracle, by brute force over the sizes: the runs concatenate to the input; each
    holds one file or stays within the bytes and the files allowed; each is maximal
    (the next file would break a bound); a collection smaller than TASKS_PER_WORKER
    tasks a worker gets a file a task."""
    batch_module = sys.modules["shapequery.batch"]
    monkeypatch.setattr(batch_module, "TASK_BYTES", 1000)
    rng = np.random.default_rng(0)
    paths = []
    for i, size in enumerate(rng.choice([0, 10, 300, 999, 1000, 2500], size=120)):
        paths.append(str(tmp_path / f"f{i:03d}.ply"))
        Path(paths[-1]).write_bytes(b"x" * int(size))
    for workers in (1, 2, 3):
        most = max(1, min(batch_module.TASK_FILES,
                          len(paths) // (batch_module.TASKS_PER_WORKER * workers)))
        runs = list(batch_module._groups(paths, workers))
        assert [p for run in runs for p in run] == paths
        sizes = [[os.path.getsize(p) for p in run] for run in runs]
        for i, run in enumerate(sizes):
            assert len(run) == 1 or (len(run) <= most and sum(run) <= 1000)
            if i + 1 < len(sizes):
                assert len(run) == most or sum(run) + sizes[i + 1][0] > 1000
    assert [len(r) for r in batch_module._groups(paths[:31], 2)] == [1] * 31


def test_tasks_of_several_files_equal_serial_answers_and_survive_a_killed_worker(
        tmp_path, collection, mesh_names, bad_files, client, monkeypatch):
    """Tasks of up to 4 files; each worker that runs the first task seen running is
    killed, twice: that task fails (KilledWorker) and its files run again, each as a
    task of its own. Every file gives exactly one row, the good ones the serial
    answers, the bad ones the errors load raises."""
    batch_module = sys.modules["shapequery.batch"]
    monkeypatch.setattr(batch_module, "TASKS_PER_WORKER", 1)
    monkeypatch.setattr(batch_module, "TASK_FILES", 4)
    paths = find_mesh_files(collection)
    assert all(len(g) > 1 for g in batch_module._groups(paths, 2))
    killed: list[int] = []
    stop = threading.Event()

    first: list = []  # the key of the first task seen running

    def is_the_first_task(keys) -> bool:
        if not first and keys:
            first.append(keys[0])
        return bool(first) and first[0] in keys

    def kill_whoever_runs_the_first_task() -> None:
        kill_workers_running(client, is_the_first_task, killed, stop, most=2, pause=0.005)

    killer = threading.Thread(target=kill_whoever_runs_the_first_task, daemon=True)
    killer.start()
    queries = [q for q in QUERIES if q != "medial_axis"]
    try:
        rows = list(batch_rows(paths, client, queries=queries))
    finally:
        stop.set()
        killer.join()
    assert len(killed) == 2
    assert sorted(r["path"] for r in rows) == sorted(paths)  # none lost, none doubled
    by_name = {Path(r["path"]).name: r for r in rows}
    for name in mesh_names:
        mesh = conftest.load_data_mesh(name).mesh()
        assert_row_matches(by_name[Path(name).name], mesh, serial_values(mesh))
    for path in bad_files.values():
        with pytest.raises(Exception) as serial:
            sq.load(collection / "bad" / path.name)
        assert by_name[path.name]["error"] == f"{type(serial.value).__name__}: {serial.value}"
    # two replacements: at load 17 on 2 cores they took over 60 s
    client.wait_for_workers(2, timeout=180)


def test_a_file_whose_worker_dies_twice_is_a_failed_row(tmp_path, mesh_folder, client):
    """Each worker that starts the file is killed: the file runs on a second worker
    (retried once), then its row carries KilledWorker; the run does not stop."""
    slow = tmp_path / "torus.STL"  # the medial axis takes seconds: time to kill
    shutil.copy(mesh_folder / "torus.STL", slow)
    killed: list[int] = []
    stop = threading.Event()

    def kill_whoever_runs_it() -> None:
        kill_workers_running(client, bool, killed, stop)

    killer = threading.Thread(target=kill_whoever_runs_it, daemon=True)
    killer.start()
    try:
        rows = list(batch_rows([str(slow)], client, queries=["medial_axis"]))
    finally:
        stop.set()
        killer.join()
    assert len(killed) == 2
    assert len(rows) == 1 and rows[0]["path"] == str(slow)
    assert rows[0]["error"].startswith("KilledWorker: ")
    assert rows[0]["size"] == slow.stat().st_size and rows[0]["medial_axis_poles"] is None
    client.wait_for_workers(2, timeout=60)


def test_local_workers_run_the_core_on_one_thread(client):
    """One file per process and one process per core: the core's threads would
    oversubscribe the cores."""
    expected = os.environ.get("SHAPEQUERY_NUM_THREADS", "1")
    threads = client.run(lambda: os.environ.get("SHAPEQUERY_NUM_THREADS"))
    assert list(threads.values()) == [expected, expected]
    assert all(n == 1 for n in client.nthreads().values())


def _cli_env() -> dict[str, str]:
    env = dict(os.environ)
    package_parent = str(Path(sq.__file__).resolve().parents[1])
    env["PYTHONPATH"] = os.pathsep.join([package_parent, env.get("PYTHONPATH", "")])
    return env


def _comparable(frame):
    return frame.drop(columns="seconds").sort_values("path").reset_index(drop=True)


def test_cli_resume_after_an_interrupted_run_equals_an_uninterrupted_one(
        tmp_path, collection, client):
    out = tmp_path / "props.parquet"
    args = ["batch", str(collection), "-o", str(out), "--scheduler", client.scheduler.address,
            "--rows-per-part", "2", "--queries", "topology,face_areas,mass_properties"]
    run = subprocess.Popen([sys.executable, "-m", "shapequery", *args], env=_cli_env(),
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 60
    while not list(out.glob("part-*.parquet")) and run.poll() is None:
        assert time.monotonic() < deadline, "no part written in 60 s"
        time.sleep(0.02)
    run.send_signal(signal.SIGINT)
    stdout, stderr = run.communicate(timeout=60)
    assert run.returncode == 130, stderr.decode()
    assert b"--resume" in stderr
    first = read_table(out)
    total = len(find_mesh_files([collection]))
    assert 0 < len(first) < total  # interrupted part way
    assert main(args) == 2  # an existing output is not overwritten
    assert main([*args, "--resume", "--quiet"]) == 0
    resumed = read_table(out)
    assert resumed["path"].is_unique and len(resumed) == total
    uninterrupted = sq.batch(collection, queries=["topology", "face_areas", "mass_properties"],
                             client=client)
    import pandas.testing as pdt

    pdt.assert_frame_equal(_comparable(resumed), _comparable(uninterrupted))
    # the rows written before the interruption are kept as they were
    pdt.assert_frame_equal(_comparable(first),
                           _comparable(resumed[resumed["path"].isin(first["path"])]))


def test_cli_csv_output_and_summary(tmp_path, collection, client, capsys):
    out = tmp_path / "props.csv"
    code = main(["batch", str(collection), "-o", str(out), "--scheduler",
                 client.scheduler.address, "--queries", "topology,aabb", "--quiet"])
    assert code == 0
    summary = capsys.readouterr().out
    total = len(find_mesh_files([collection]))
    assert f"files      {total} (0 already in" in summary
    assert "failed     3, InvalidInputError 3" in summary
    written = read_table(out)
    expected = sq.batch(collection, queries=["topology", "aabb"], client=client)
    import pandas.testing as pdt

    pdt.assert_frame_equal(_comparable(written), _comparable(expected))
    assert str(written["genus"].dtype) == "Int64" and str(written["is_closed"].dtype) == "boolean"
    capsys.readouterr()
    other = ["batch", str(collection), "-o", str(out), "--queries", "topology", "--resume"]
    assert main(other) == 2  # other columns than the table's: refused, nothing written
    assert "other columns than these queries" in capsys.readouterr().err
    pdt.assert_frame_equal(read_table(out), written)


def test_progress_line_counts_done_failed_and_rate():
    import io

    stream = io.StringIO()
    meter = Progress(3, stream)
    meter.update({"error": None})
    meter.update({"error": "InvalidInputError: bad"})
    meter.close()
    line = stream.getvalue().strip().splitlines()[-1]
    assert "2/3 files, 1 failed, " in line and line.endswith(" files/s")


def test_cli_names_the_extra_when_a_package_is_missing(monkeypatch, tmp_path, capsys):
    monkeypatch.setitem(sys.modules, "pyarrow", None)  # find_spec then reports it missing
    assert main(["batch", str(tmp_path), "-o", str(tmp_path / "x.parquet")]) == 2
    err = capsys.readouterr().err
    assert "pyarrow" in err and "pip install 'shapequery[batch]'" in err


def test_importing_shapequery_imports_no_batch_dependency():
    code = ("import sys, shapequery; "
            "print(sorted(m for m in ('dask', 'distributed', 'pandas', 'pyarrow') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], env=_cli_env(), capture_output=True,
                         text=True, check=True).stdout
    assert out.strip() == "[]"


def test_empty_collection_gives_an_empty_table(tmp_path):
    (tmp_path / "readme.txt").write_text("no meshes here\n")
    table = sq.batch(tmp_path)  # no cluster is started for no files
    assert len(table) == 0 and list(table.columns) == [n for n, _ in columns(DEFAULT_QUERIES)]
    assert to_dataframe([], ["aabb"]).columns[-1] == "query_errors"


# --------------------------------------------------------------------------- dask arrays


UNEVEN = ((1, 499, 1, 1500, 999), (3,))
# The dask-array tests need no data files: a closed genus-0 mesh built by conftest
# (1280 triangles of unequal size, independent of shapequery.primitives).


def _points(rng: np.random.Generator, mesh_vertices: np.ndarray) -> np.ndarray:
    """Random points in the box around the vertices, plus the vertices themselves
    (on the surface) placed first and last in chunks."""
    lo, hi = mesh_vertices.min(axis=0), mesh_vertices.max(axis=0)
    points = rng.uniform(lo - 0.2 * (hi - lo), hi + 0.2 * (hi - lo), (3000, 3))
    boundaries = np.cumsum(UNEVEN[0])[:-1]
    for k, at in enumerate(boundaries):  # vertices at both sides of each chunk boundary
        points[at - 1] = mesh_vertices[k]
        points[at] = mesh_vertices[-1 - k]
    return points


def _queries(mesh: sq.Mesh, rng: np.random.Generator):
    centers = rng.uniform(-1, 1, (30, 3))
    radii = rng.uniform(0.1, 0.6, 30)
    hull = sq.convex_hull(mesh)
    return {
        "contains": lambda p: sq.contains(mesh, p),
        "contains[winding_number]": lambda p: sq.contains(mesh, p, method="winding_number"),
        "winding_number": lambda p: sq.winding_number(mesh, p),
        "in_convex_hull": lambda p: sq.in_convex_hull(hull, p),
        "in_convex_hull[points, exact]": lambda p: sq.in_convex_hull(mesh.vertices, p,
                                                                     exact=True),
        "union_distance": lambda p: sq.union_distance(centers, radii, p),
    }


def test_a_mesh_pickles_as_it_was():
    """What a scattered mesh goes through on its way to a worker: triangles and polygons
    come back with equal arrays, read-only and checked again."""
    import pickle

    for vertices, faces in (conftest.perturbed_icosphere(1), conftest.cube_quads()):
        mesh = sq.Mesh(vertices, faces)
        back = pickle.loads(pickle.dumps(mesh))
        assert back.is_triangle_mesh == mesh.is_triangle_mesh
        for name in ("vertices", "offsets", "indices"):
            np.testing.assert_array_equal(getattr(back, name), getattr(mesh, name))
        assert not back.vertices.flags.writeable
    tampered = pickle.dumps(sq.Mesh(*conftest.cube_quads())).replace(
        np.float64(1.0).tobytes(), np.float64(np.nan).tobytes(), 1)
    with pytest.raises(sq.InvalidInputError, match="not finite"):
        pickle.loads(tampered)


@pytest.mark.parametrize("scheduler", ["threads", "distributed"])
def test_dask_arrays_equal_numpy(scheduler, client, fresh_rng):
    mesh = sq.Mesh(*conftest.perturbed_icosphere(3))
    points = _points(fresh_rng, mesh.vertices)
    chunked = [da.from_array(points, chunks=UNEVEN),
               da.from_array(points, chunks=(700, 1))]  # columns split: rechunked whole
    for name, query in _queries(mesh, fresh_rng).items():
        expected = query(points)
        for lazy_points in chunked:
            lazy = query(lazy_points)
            assert isinstance(lazy, da.Array) and lazy.shape == (len(points),)
            assert lazy.dtype == expected.dtype
            if scheduler == "threads":
                got = lazy.compute(scheduler="threads")
            else:
                got = client.compute(lazy).result()
            np.testing.assert_array_equal(got, expected, err_msg=name)
    assert sq.contains(mesh, points).any() and not sq.contains(mesh, points).all()


def _running_workers(client) -> set[str]:
    return {address for address, worker in client.scheduler_info()["workers"].items()
            if worker.get("status") == "running"}


def test_dask_array_geometry_is_scattered_to_every_worker(client):
    """With a default client the mesh is sent once to each worker, before any chunk runs."""
    mesh = sq.Mesh(*conftest.perturbed_icosphere(3))
    points = np.random.default_rng(1).uniform(-3, 3, (2000, 3))
    # Earlier tests kill workers; Dask scatters only to workers already running, so
    # wait until both replacements are up before the scatter.
    deadline = time.monotonic() + 60
    while len(running := _running_workers(client)) != 2 or len(client.has_what()) != 2:
        assert time.monotonic() < deadline, "the cluster did not settle on 2 running workers"
        time.sleep(0.05)
    with client.as_current():
        before = {k for keys in client.has_what().values() for k in keys}
        lazy = sq.contains(mesh, da.from_array(points, chunks=500))
        held = client.has_what()
        new = {k for keys in held.values() for k in keys} - before
        assert len(new) == 1  # the mesh, and no chunk yet
        assert all(new <= set(held[w]) for w in running)
        got = lazy.compute()
    np.testing.assert_array_equal(got, sq.contains(mesh, points))


def test_dask_array_bad_points_are_named():
    mesh = sq.Mesh(*conftest.perturbed_icosphere(3))
    with pytest.raises(sq.InvalidInputError,
                       match=r"points must have shape \(n, 3\), got \(10, 2\)"):
        sq.contains(mesh, da.zeros((10, 2), chunks=5))
    with pytest.raises(sq.InvalidInputError, match="queries must be a real array"):
        sq.in_convex_hull(mesh.vertices, da.zeros((10, 3), chunks=5, dtype=bool))
    with pytest.raises(sq.InvalidInputError, match="beta must be finite"):
        sq.winding_number(mesh, da.zeros((10, 3), chunks=5), beta=-1)
    bad = np.zeros((10, 3))
    bad[7, 1] = np.nan
    lazy = sq.contains(mesh, da.from_array(bad, chunks=5))
    with pytest.raises(sq.InvalidInputError, match="points rows 5 to 9"):
        lazy.compute(scheduler="threads")
