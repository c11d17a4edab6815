"""The fuzz harness of the loaders (tests/fuzz/fuzz_load.py): a short, fixed-seed budget of
every target, and a check that its oracle fails when a reader misbehaves.

The oracle: an input loads as a valid mesh or raises InvalidInputError / NotSupportedError;
anything else (another exception, a warning, an index out of range, a non-finite vertex)
fails. The longer form is in the README's testing section.
"""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import shapequery as sq

pytest.importorskip("atheris")  # Linux x86_64, CPython >= 3.11 (see pyproject's test extra)

HARNESS = Path(__file__).resolve().parents[1] / "fuzz" / "fuzz_load.py"
#: Inputs per target: about 5-10 s each here, 30 s for the four with their start-up.
RUNS = 20_000


def _harness():
    spec = importlib.util.spec_from_file_location("fuzz_load", HARNESS)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("target", ["obj", "off", "ply", "stl"])
def test_fixed_seed_budget(target, tmp_path):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(Path(sq.__file__).resolve().parents[1]),
                                         env.get("PYTHONPATH", "")])
    result = subprocess.run(
        [sys.executable, str(HARNESS), target, "-seed=1", f"-runs={RUNS}",
         "-max_total_time=120", f"-artifact_prefix={tmp_path}/", str(tmp_path / "corpus")],
        capture_output=True, text=True, env=env, timeout=300,
    )
    found = sorted(p.name for p in tmp_path.glob("crash-*")) + sorted(
        p.name for p in tmp_path.glob("timeout-*"))
    assert result.returncode == 0 and not found, (found, result.stderr[-3000:])
    assert f"Done {RUNS} runs" in result.stderr, result.stderr[-3000:]
    assert len(list((tmp_path / "corpus").iterdir())) > 10  # the seeds were built


def test_the_seed_corpus_holds_valid_meshes_of_every_target(tmp_path):
    fuzz = _harness()
    for fmt in fuzz.TARGETS:
        seeds = sorted(fuzz.seed_corpus(fmt, tmp_path / fmt).iterdir())
        loaded = 0
        for seed in seeds:
            try:
                loaded += sq.load(seed, file_format=fmt).n_faces > 0
            except (sq.InvalidInputError, sq.NotSupportedError):
                pass  # the first 4 KiB of a large file
        assert loaded >= 10, (fmt, loaded, len(seeds))


def test_the_oracle_fails_on_a_misbehaving_reader(monkeypatch):
    fuzz = _harness()
    good = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
    fuzz.check("obj", good)
    fuzz.check("obj", b"f 1 2\n")  # refused with InvalidInputError: fine

    from shapequery.io import read

    def out_of_range(path, data):
        return np.zeros((3, 3)), np.array([0, 3]), np.array([0, 1, 3])

    def crashes(path, data):
        raise KeyError("a reader bug")

    monkeypatch.setattr(fuzz, "mesh_of_bytes", lambda f, fmt, d: _unchecked(out_of_range))
    with pytest.raises(AssertionError, match="an index out of range"):
        fuzz.check("obj", good)
    monkeypatch.setitem(read._READERS, "obj", crashes)
    monkeypatch.setattr(fuzz, "mesh_of_bytes", read.mesh_of_bytes)
    with pytest.raises(KeyError, match="a reader bug"):
        fuzz.check("obj", good)


class _unchecked:
    """A mesh-like result that skips Mesh's own checks, as a broken reader might give."""

    def __init__(self, reader) -> None:
        self.vertices, self.offsets, self.indices = reader("x", b"")
