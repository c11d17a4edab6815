"""The committed python/shapequery/_core.pyi is what pybind11-stubgen makes of the
extension module under test: a binding changed without regenerating the stub fails here."""

from __future__ import annotations

import difflib
import os
import subprocess
import sys
from pathlib import Path

import pytest
import shapequery

pytest.importorskip("pybind11_stubgen")

COMMITTED = Path(__file__).resolve().parents[2] / "python" / "shapequery" / "_core.pyi"
REGENERATE = "python -m pybind11_stubgen shapequery._core -o python"


def test_core_stub_matches_the_extension_module(tmp_path):
    # Generate from the very package these tests import (installed or the source tree).
    package_root = str(Path(shapequery.__file__).resolve().parents[1])
    path = os.pathsep.join([package_root, os.environ.get("PYTHONPATH", "")])
    env = {**os.environ, "PYTHONPATH": path}
    run = subprocess.run(
        [sys.executable, "-m", "pybind11_stubgen", "shapequery._core", "-o", str(tmp_path),
         "--exit-code"],
        env=env, capture_output=True, text=True, timeout=300,
    )
    assert run.returncode == 0, f"pybind11-stubgen failed:\n{run.stdout}\n{run.stderr}"
    generated = (tmp_path / "shapequery" / "_core.pyi").read_text()
    committed = COMMITTED.read_text()
    diff = "".join(difflib.unified_diff(committed.splitlines(True), generated.splitlines(True),
                                        "committed _core.pyi", "generated _core.pyi"))
    assert not diff, (
        f"_core.pyi is stale; regenerate it from the repository root with\n    {REGENERATE}\n{diff}"
    )
