"""The pip-installed package serves downstream CMake projects: build and run
examples/cpp_consumer; from a repaired wheel, it and _core load GMP, MPFR and TBB from the
copies the wheel bundles, not from the system."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import shapequery
from shapequery.__main__ import cmake_dir

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "cpp_consumer"
#: Where auditwheel puts the libraries it grafts into the wheel (beside the package).
BUNDLED = Path(shapequery.__file__).resolve().parents[1] / "shapequery.libs"
COMPILED_DEPENDENCIES = ("libgmp", "libmpfr", "libtbb")
# tests/run.sh sets this where the package must come from the repaired wheel.
REQUIRE_BUNDLED = bool(os.environ.get("SHAPEQUERY_REQUIRE_BUNDLED"))


def loaded_libraries(binary: Path) -> dict[str, Path]:
    """name -> resolved path of every library ``binary`` loads (``ldd``), transitively."""
    out = subprocess.run(["ldd", str(binary)], capture_output=True, text=True, check=True).stdout
    found = {}
    for line in out.splitlines():
        match = re.match(r"\s*(\S+) => (\S+)", line)
        if match:
            assert match.group(2) != "not", f"{binary}: {line.strip()}"
            found[match.group(1)] = Path(match.group(2)).resolve()
    return found


def check_dependencies_are_bundled(binary: Path) -> None:
    """GMP and TBB (and MPFR when linked) resolve inside the wheel's shapequery.libs."""
    libraries = loaded_libraries(binary)
    compiled = {n: p for n, p in libraries.items() if n.startswith(COMPILED_DEPENDENCIES)}
    assert any(n.startswith("libgmp") for n in compiled), (binary, sorted(libraries))
    assert any(n.startswith("libtbb") for n in compiled), (binary, sorted(libraries))
    outside = {n: p for n, p in compiled.items() if p.parent != BUNDLED.resolve()}
    assert not outside, f"{binary} loads these from outside the wheel: {outside}"


def requires_the_wheel() -> None:
    if not BUNDLED.is_dir():
        if REQUIRE_BUNDLED:
            pytest.fail(f"{BUNDLED} is missing: shapequery was not installed from the repaired wheel")
        pytest.skip("shapequery was not installed from a repaired wheel (no shapequery.libs)")
    if shutil.which("ldd") is None:
        pytest.skip("no ldd on this system")


def test_core_loads_the_bundled_libraries() -> None:
    requires_the_wheel()
    check_dependencies_are_bundled(Path(shapequery._core.__file__))


@pytest.mark.skipif(shutil.which("cmake") is None, reason="cmake not on PATH")
def test_consumer_builds_against_the_pip_installed_package(tmp_path: Path) -> None:
    printed = subprocess.run(
        [sys.executable, "-m", "shapequery", "--cmake-dir"], capture_output=True, text=True,
        check=True,
    ).stdout.strip()
    assert Path(printed) == cmake_dir()
    assert (cmake_dir() / "shapequeryConfig.cmake").is_file()
    build = tmp_path / "build"
    subprocess.run(
        ["cmake", "-S", str(EXAMPLE), "-B", str(build), f"-Dshapequery_DIR={printed}"],
        check=True, capture_output=True,
    )
    subprocess.run(["cmake", "--build", str(build)], check=True, capture_output=True)
    out = subprocess.run([str(build / "consumer")], capture_output=True, text=True, check=True)
    assert f"shapequery {shapequery.__version__}" in out.stdout
    assert "chi = 2, genus = 0, closed = yes" in out.stdout
    assert "sum of deficits / pi = 4.000000000000" in out.stdout
    assert "normal of vertex 6 = (0.577350, 0.577350, 0.577350)" in out.stdout
    assert "bad input: faces[1] refers to vertex 42, outside [0, 8)" in out.stdout
    assert "delaunay of the corners: 12 hull triangles" in out.stdout
    if BUNDLED.is_dir() or REQUIRE_BUNDLED:
        requires_the_wheel()
        check_dependencies_are_bundled(build / "consumer")
