#!/usr/bin/env bash
# Sanitizer runs, a separate CI step after tests/run.sh (it needs what run.sh installed):
#   address  ASan + UBSan build of the library, the C++ tests and the extension; runs ctest
#            and a smoke part of the Python suite with the ASan runtime preloaded.
#   thread   TSan build; runs the C++ tests on 4 workers and tests/python/test_threads.py.
# Usage: tests/sanitize.sh [address|thread]...   (both by default)
# Any report is fatal (halt_on_error), so a finding turns the run red.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${SHAPEQUERY_SANITIZE_BUILD:-$root/build/sanitize}
jobs=$(nproc 2>/dev/null || echo 2)
kinds=("$@")
[ ${#kinds[@]} -gt 0 ] || kinds=(address thread)
start=$SECONDS
step() { echo "== $1 ($((SECONDS - start)) s)"; }

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # Debug builds hash the working directory: relative paths let a fresh clone reuse the
  # objects of an earlier one (CI builds each run in a new clone).
  export CCACHE_BASEDIR=$root CCACHE_NOHASHDIR=1
fi

# Build one sanitizer's tree and a Python package folder that imports its extension.
build_tree() {
  local kind=$1 flags=$2 dir="$build/$1"
  cmake -S . -B "$dir" -G Ninja -Wno-dev -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -fno-omit-frame-pointer -fdebug-prefix-map=$root=. $flags" \
    -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags" \
    -DCMAKE_MODULE_LINKER_FLAGS="$flags" \
    -DSHAPEQUERY_BUILD_PYTHON=ON -DSHAPEQUERY_BUILD_TESTS=ON \
    -Dpybind11_DIR="$(python -m pybind11 --cmakedir)" "${launcher[@]}" >/dev/null
  cmake --build "$dir" -j "$jobs"
  rm -rf "$dir/pkg" && mkdir -p "$dir/pkg"
  cp -r python/shapequery "$dir/pkg/"
  rm -f "$dir"/pkg/shapequery/_core*.so
  cp "$dir"/_core*.so "$dir/pkg/shapequery/"
}

# The interpreter is not instrumented: the runtime must be loaded before it.
runtime() { "${CXX:-g++}" -print-file-name="$1"; }

for kind in "${kinds[@]}"; do
  case $kind in
  address)
    step "ASan + UBSan build"
    build_tree address "-fsanitize=address,undefined -fno-sanitize-recover=undefined"
    export ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:abort_on_error=0
    export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
    step "ASan + UBSan: ctest"
    # The latency tests time a release build: instrumented code is several times slower.
    ctest --test-dir "$build/address" --output-on-failure -j "$jobs" -E "fraction of a second"
    step "ASan + UBSan: Python smoke"
    # Leak detection stays off: the interpreter keeps its allocations to exit.
    # libstdc++ too: ASan's __cxa_throw interceptor needs it loaded at start-up.
    LD_PRELOAD="$(runtime libasan.so) $(runtime libstdc++.so)" PYTHONPATH="$build/address/pkg" \
      python -m pytest -q -p no:cacheprovider -p no:benchmark -p no:xdist --capture=sys \
      tests/python/test_mesh.py tests/python/test_topology.py tests/python/test_vertex_normals.py \
      tests/python/test_angle_deficits.py tests/python/test_mass_properties.py \
      tests/python/test_contains.py tests/python/test_winding_number.py \
      tests/python/test_convex_hull.py tests/python/test_delaunay.py \
      tests/python/test_power_crust.py tests/python/test_dual_shape.py \
      tests/python/test_union_volume.py tests/python/test_oriented_bounding_box.py \
      tests/python/test_load.py tests/python/test_validate.py
    unset ASAN_OPTIONS UBSAN_OPTIONS
    ;;
  thread)
    step "TSan build"
    build_tree thread "-fsanitize=thread"
    # TBB is not instrumented: the synchronisation of its tasks (CGAL's parallel
    # sort and Delaunay) is invisible to TSan. Our own threads (parallel_for) are.
    # CGAL's Parallel_tag code (parallel insertion, its parallel spatial sort) runs on TBB
    # tasks whose waits, inlined from TBB's headers, carry no TBB frame: match the tag.
    # At exit, libtbbmalloc's finaliser unlocks a mutex it has destroyed.
    printf '%s\n' called_from_lib:libtbb.so.12 called_from_lib:libtbbmalloc.so.2 \
      'race:tbb::detail::' 'race:Parallel_tag' mutex:__cxa_finalize \
      >"$build/thread/tsan.supp"
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$build/thread/tsan.supp"
    # Four workers on any machine, so that every parallel path runs threaded.
    export SHAPEQUERY_NUM_THREADS=4
    step "TSan: C++ tests, 4 workers"
    "$build/thread/tests/cpp/shapequery_tests" "~*fraction of a second*"  # latency: as for ASan
    step "TSan: tests/python/test_threads.py"
    LD_PRELOAD="$(runtime libtsan.so) $(runtime libstdc++.so)" PYTHONPATH="$build/thread/pkg" \
      python -m pytest -q -p no:cacheprovider -p no:benchmark -p no:xdist --capture=sys \
      tests/python/test_threads.py
    unset TSAN_OPTIONS SHAPEQUERY_NUM_THREADS
    ;;
  *) echo "unknown sanitizer: $kind (address or thread)"; exit 2 ;;
  esac
done
step "sanitizer runs passed"
