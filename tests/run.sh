#!/usr/bin/env bash
# The whole test suite from a fresh Debian machine (run as root). One C++ build serves
# everything: `pip wheel` builds libshapequery, the extension and the Catch2 tests in one
# build folder; auditwheel repairs the wheel (GMP, MPFR and TBB grafted in); that wheel is
# installed here for pytest and into a fresh venv for the quickstart, a smoke part of the
# suite and the downstream C++ consumer; ctest runs in the same build folder.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${SHAPEQUERY_TEST_BUILD:-$root/build/tests}
jobs=$(nproc 2>/dev/null || echo 2)
export CMAKE_BUILD_PARALLEL_LEVEL=$jobs PIP_ROOT_USER_ACTION=ignore PIP_DISABLE_PIP_VERSION_CHECK=1
start=$SECONDS
step() { echo "== $1 ($((SECONDS - start)) s)"; }

step "system packages"
if command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    libcgal-dev libgmp-dev libmpfr-dev libboost-dev libtbb-dev catch2 g++ >/dev/null
else
  echo "(not root or no apt-get: assuming CGAL, GMP, MPFR, Boost, TBB and Catch2 are installed)"
fi

step "build tools"
python -m pip install -q --upgrade pip >/dev/null 2>&1 || true
# auditwheel needs patchelf >= 0.14.5 (Debian 12 has 0.14.3): PyPI's binary.
python -m pip install -q "scikit-build-core>=0.10" "pybind11>=2.12" cmake ninja auditwheel "patchelf>=0.14.5"
export PATH="$(python -c 'import sysconfig; print(sysconfig.get_path("scripts"))'):$PATH"

step "wheel (the one C++ build: library, extension, C++ tests)"
rm -rf "$build/dist" "$build/wheelhouse"
# No build isolation: the build folder keeps stable paths, so a second run is incremental.
python -m pip wheel . --no-deps --no-build-isolation -q -w "$build/dist" \
  -C build-dir="$build/wheel" -C cmake.define.SHAPEQUERY_BUILD_TESTS=ON
python -m auditwheel repair -w "$build/wheelhouse" "$build"/dist/shapequery-*.whl
wheel=$(ls "$build"/wheelhouse/shapequery-*.whl)
python -m auditwheel show "$wheel"
echo "$(basename "$wheel"): $(du -h "$wheel" | cut -f1)"

step "python package (the repaired wheel, with the test dependencies)"
python -m pip uninstall -q -y shapequery >/dev/null 2>&1 || true
python -m pip install -q "$wheel[test,docs]"

step "mypy"
python -m mypy python/shapequery

step "pytest"
# The consumer test runs in the fresh venv below, against the same wheel. Two processes
# (pytest-xdist); pytest-benchmark, where installed, would refuse to run under them.
python -m pytest tests/python -q -p no:cacheprovider -p no:benchmark -n "$jobs" \
  --deselect tests/python/test_cpp_consumer.py

step "docs (sphinx -W, the guide's examples)"
SHAPEQUERY_DOCTESTS_RAN=1 docs/build.sh

step "ctest"
ctest --test-dir "$build/wheel" --output-on-failure -j "$jobs"

step "consumer (cmake --install of the same build)"
rm -rf "$build/prefix" "$build/consumer"
cmake --install "$build/wheel" --prefix "$build/prefix" --component devel >/dev/null
cmake -S examples/cpp_consumer -B "$build/consumer" -DCMAKE_PREFIX_PATH="$build/prefix" >/dev/null
cmake --build "$build/consumer"
output=$("$build/consumer/consumer")
echo "$output"
grep -q "chi = 2, genus = 0, closed = yes" <<<"$output"
grep -q "sum of deficits / pi = 4.000000000000" <<<"$output"
grep -q "bad input: faces\[1\] refers to vertex 42" <<<"$output"
grep -q "delaunay of the corners: 12 hull triangles" <<<"$output"

step "fresh venv: the wheel alone, then a smoke part of the suite"
rm -rf "$build/venv"
python -m venv "$build/venv"
venv_python="$build/venv/bin/python"
"$venv_python" -m pip install -q "$wheel"
"$venv_python" examples/quickstart.py | tee "$build/quickstart.txt"
grep -q "chi = 0, genus = 1" "$build/quickstart.txt"
if "$venv_python" -c "import trimesh" 2>/dev/null; then
  echo "trimesh should not be installed with the wheel alone"; exit 1
fi
"$venv_python" -m pip install -q pytest hypothesis scipy
# The consumer test builds examples/cpp_consumer against this venv's package and checks
# that it and _core load GMP, MPFR and TBB from the wheel (ldd).
SHAPEQUERY_REQUIRE_BUNDLED=1 "$venv_python" -m pytest -q -p no:cacheprovider \
  tests/python/test_cpp_consumer.py tests/python/test_topology.py \
  tests/python/test_delaunay.py tests/python/test_mass_properties.py

step "all tests passed"
