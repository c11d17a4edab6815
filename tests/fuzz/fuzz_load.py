"""Coverage-guided fuzzing (atheris) of the four mesh readers behind ``shapequery.load``.

    python tests/fuzz/fuzz_load.py TARGET [libFuzzer flags]      TARGET: obj, off, ply or stl

The oracle: every input either gives a valid mesh (finite (n, 3) float64 vertices, faces of
at least 3 vertices, every index in [0, n)) or raises ``InvalidInputError`` (or
``NotSupportedError`` for a valid variant the reader does not handle). Any other exception,
and any warning (they are errors here, as in the test suite), is a failure: atheris prints
the traceback and libFuzzer saves the input as ``crash-<sha1>`` (``-artifact_prefix=DIR/``).

The seed corpus is built at run time from the meshes in tests/data/meshes (nothing is
copied into the repository): each file of the target's format if small, its first 4 KiB
otherwise, and a 20-face piece of every mesh written in each encoding the reader handles.
``tests/python/test_load_fuzz.py`` runs a short fixed-seed budget of every target; the
longer form, one target at a time (the corpus folder keeps what it found between runs):

    python tests/fuzz/fuzz_load.py ply -max_total_time=600 -seed=0 build/fuzz/ply
"""

from __future__ import annotations

import struct
import sys
import tempfile
import warnings
from pathlib import Path

import atheris
import numpy as np

with atheris.instrument_imports(include=["shapequery"]):
    import shapequery as sq
    from shapequery.io.read import mesh_of_bytes

DATA = Path(__file__).resolve().parents[1] / "data" / "meshes"
TARGETS = ("obj", "off", "ply", "stl")
SMALL = 16 * 1024  # files up to this size are seeds as they are
HEAD = 4 * 1024  # of larger files, the first bytes (the header and some data)
PIECE = 20  # faces of each mesh written as a small valid seed
ACCEPTED = (sq.InvalidInputError, sq.NotSupportedError)


def check(fmt: str, data: bytes) -> None:
    """Raise AssertionError unless ``data`` loads as a valid mesh or is refused properly."""
    try:
        mesh = mesh_of_bytes(f"fuzz.{fmt}", fmt, data)
    except ACCEPTED:
        return
    v, offsets, indices = mesh.vertices, mesh.offsets, mesh.indices
    assert v.dtype == np.float64 and v.ndim == 2 and v.shape[1] == 3, v.shape
    assert np.isfinite(v).all(), "a vertex is not finite"
    assert offsets.dtype == np.int64 and indices.dtype == np.int64
    assert offsets[0] == 0 and offsets[-1] == len(indices), (offsets[:1], offsets[-1:])
    assert (np.diff(offsets) >= 3).all(), "a face of fewer than 3 vertices"
    assert ((indices >= 0) & (indices < len(v))).all(), "an index out of range"


def _piece(mesh: sq.Mesh) -> tuple[np.ndarray, list[list[int]]]:
    """The first PIECE faces of ``mesh`` over the vertices they use, renumbered."""
    faces = [mesh.indices[a:b] for a, b in zip(mesh.offsets[:PIECE], mesh.offsets[1:PIECE + 1])]
    used = np.unique(np.concatenate(faces)) if faces else np.arange(min(mesh.n_vertices, PIECE))
    renumber = {int(old): new for new, old in enumerate(used)}
    return mesh.vertices[used], [[renumber[int(i)] for i in f] for f in faces]


def _encodings(fmt: str, vertices: np.ndarray, faces: list[list[int]], folder: Path) -> list[bytes]:
    """``vertices`` and ``faces`` in every encoding of ``fmt`` that the reader handles."""
    if fmt == "obj":
        lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in vertices.tolist()]
        lines += ["f " + " ".join(str(i + 1) for i in f) for f in faces]
        return [("\n".join(lines) + "\n").encode()]
    if fmt == "stl":
        fan = [f[j] for f in faces for k in range(1, len(f) - 1) for j in (0, k, k + 1)]
        triangles = vertices[fan].reshape(-1, 3, 3)
        record = np.dtype([("n", "<f4", (3,)), ("c", "<f4", (3, 3)), ("a", "<u2")])
        rows = np.zeros(len(triangles), record)
        rows["c"] = triangles
        binary = b"seed".ljust(80) + struct.pack("<I", len(rows)) + rows.tobytes()
        text = ["solid seed"]
        for t in triangles.tolist():
            text += ["facet normal 0 0 0", "outer loop", *(f"vertex {x} {y} {z}" for x, y, z in t),
                     "endloop", "endfacet"]
        return [binary, ("\n".join(text + ["endsolid seed"]) + "\n").encode()]
    mesh = sq.Mesh.from_csr(vertices, np.cumsum([0] + [len(f) for f in faces]),
                            np.array([i for f in faces for i in f], dtype=np.int64))
    out = []
    for encoding in ("binary", "ascii") if fmt == "ply" else ("ascii",):
        path = folder / f"piece.{fmt}"
        sq.save(path, mesh, encoding=encoding)  # type: ignore[arg-type]
        out.append(path.read_bytes())
    if fmt == "ply":  # signed 64-bit list lengths after a scalar: the reader's other loop
        header = ("ply\nformat binary_big_endian 1.0\n"
                  f"element vertex {len(vertices)}\nproperty double x\nproperty double y\n"
                  f"property double z\nelement face {len(faces)}\nproperty uchar flags\n"
                  "property list int64 uint vertex_indices\nend_header\n")
        rows = [struct.pack(f">Bq{len(f)}I", 1, len(f), *f) for f in faces]
        out.append(header.encode() + vertices.astype(">f8").tobytes() + b"".join(rows))
    return out


def seed_corpus(fmt: str, folder: Path) -> Path:
    """Write the seeds of ``fmt`` into ``folder``; returns it."""
    folder.mkdir(parents=True, exist_ok=True)
    seeds: list[bytes] = []
    suffixes = {f".{t}" for t in TARGETS}
    for path in sorted(p for p in DATA.rglob("*") if p.suffix.lower() in suffixes):
        data = path.read_bytes()
        if path.suffix.lower() == f".{fmt}":
            seeds.append(data if len(data) <= SMALL else data[:HEAD])
        try:
            mesh = sq.load(path)
        except ACCEPTED:  # pragma: no cover - the data meshes load
            continue
        seeds += _encodings(fmt, *_piece(mesh), folder)
    for i, seed in enumerate(seeds):
        (folder / f"seed-{i:03d}").write_bytes(seed)
    for stale in folder.glob("piece.*"):
        stale.unlink()
    return folder


def main(argv: list[str]) -> None:
    if len(argv) < 2 or argv[1] not in TARGETS:
        sys.exit(f"usage: {argv[0]} {{{','.join(TARGETS)}}} [libFuzzer flags] [corpus folder]")
    fmt, flags = argv[1], argv[2:]
    warnings.simplefilter("error")  # a warning (an overflowing cast, say) is a failure
    corpus = [f for f in flags if not f.startswith("-")]
    if corpus:  # the caller's folder: seeds added to what earlier runs found
        seed_corpus(fmt, Path(corpus[0]))
    else:
        flags.append(str(seed_corpus(fmt, Path(tempfile.mkdtemp(prefix=f"fuzz-{fmt}-")))))
    atheris.Setup([argv[0], *flags], lambda data: check(fmt, data))
    atheris.Fuzz()


if __name__ == "__main__":
    main(sys.argv)
