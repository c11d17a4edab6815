#!/usr/bin/env bash
# The whole test suite from a fresh Debian machine (run as root): installs the
# system packages and the Python package, then runs pytest, the C++ tests
# (ctest) and the downstream consumer against a plain `cmake --install`.
# (tests/python/test_cpp_consumer.py builds it against the pip-installed package too.)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${SHAPEQUERY_TEST_BUILD:-$root/build/tests}
jobs=$(nproc 2>/dev/null || echo 2)

echo "== system packages"
if command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    libcgal-dev libgmp-dev libmpfr-dev libboost-dev libtbb-dev catch2 g++ >/dev/null
else
  echo "(not root or no apt-get: assuming CGAL, GMP, MPFR, Boost, TBB and Catch2 are installed)"
fi

echo "== python package"
python -m pip install -q --upgrade pip >/dev/null 2>&1 || true
python -m pip install -q ".[test]"

echo "== mypy"
python -m mypy python/shapequery

echo "== pytest"
python -m pytest tests/python -q -p no:cacheprovider

echo "== ctest"
cmake -S . -B "$build/cpp" -DCMAKE_BUILD_TYPE=Release -DSHAPEQUERY_BUILD_TESTS=ON \
  -DSHAPEQUERY_BUILD_PYTHON=OFF -Wno-dev >/dev/null
cmake --build "$build/cpp" -j "$jobs"
ctest --test-dir "$build/cpp" --output-on-failure -j "$jobs"

echo "== consumer (cmake --install)"
rm -rf "$build/prefix"
cmake --install "$build/cpp" --prefix "$build/prefix" >/dev/null
cmake -S examples/cpp_consumer -B "$build/consumer" \
  -DCMAKE_PREFIX_PATH="$build/prefix" >/dev/null
cmake --build "$build/consumer"
output=$("$build/consumer/consumer")
echo "$output"
grep -q "chi = 2, genus = 0, closed = yes" <<<"$output"
grep -q "sum of deficits / pi = 4.000000000000" <<<"$output"
grep -q "bad input: faces\[1\] refers to vertex 42" <<<"$output"
grep -q "delaunay of the corners: 12 hull triangles" <<<"$output"

echo "== minimal install (no optional dependencies)"
rm -rf "$build/minimal"
python -m venv "$build/minimal"
"$build/minimal/bin/python" -m pip install -q .
"$build/minimal/bin/python" examples/quickstart.py | tee "$build/minimal.txt"
grep -q "chi = 0, genus = 1" "$build/minimal.txt"
if "$build/minimal/bin/python" -c "import trimesh" 2>/dev/null; then
  echo "trimesh should not be installed in the minimal environment"; exit 1
fi

echo "== all tests passed"
