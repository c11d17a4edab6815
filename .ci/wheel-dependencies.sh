#!/usr/bin/env bash
# cibuildwheel's before-all step: the build dependencies of the C++ core inside the wheel
# build image (manylinux_2_28, AlmaLinux 8) or on a macOS runner. CGAL is header-only;
# GMP, MPFR and TBB are compiled libraries that the repair step bundles into the wheel.
set -euo pipefail
cgal_version=5.6.1
if command -v dnf >/dev/null; then
  dnf install -y gmp-devel mpfr-devel boost-devel tbb-devel xz
  mkdir -p /opt/cgal
  curl -fsSL "https://github.com/CGAL/cgal/releases/download/v${cgal_version}/CGAL-${cgal_version}-library.tar.xz" \
    | tar -xJ -C /opt/cgal --strip-components=1
elif command -v brew >/dev/null; then
  brew install cgal gmp mpfr tbb boost
else
  echo "unknown build image: install CGAL (>= 5.5), GMP, MPFR, Boost and TBB" >&2
  exit 1
fi
