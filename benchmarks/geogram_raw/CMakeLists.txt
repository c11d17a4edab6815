# Geogram's 3-D Delaunay (PDEL parallel, BDEL sequential) and regular (BPOW)
# triangulations, for bench_delaunay.py, built against the `geogram` wheel
# from PyPI (its headers and static libgeogram.a): pass GEOGRAM_PREFIX, the
# wheel's install root (site-packages). Not part of the project's build.
cmake_minimum_required(VERSION 3.18)
project(geogram_raw LANGUAGES C CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_path(GEOGRAM_INCLUDE_DIR geogram/basic/common.h
          PATHS "${GEOGRAM_PREFIX}/include/geogram1" NO_DEFAULT_PATH REQUIRED)
find_library(GEOGRAM_LIBRARY NAMES libgeogram.a geogram
             PATHS "${GEOGRAM_PREFIX}/lib64" "${GEOGRAM_PREFIX}/lib" NO_DEFAULT_PATH REQUIRED)
# The static library's parallel loops call TBB 2020's tbb::task API, which
# the system's oneTBB no longer has: link the libtbb the wheel bundles.
file(GLOB GEOGRAM_TBB "${GEOGRAM_PREFIX}/geogram.libs/libtbb*.so*")
if(NOT GEOGRAM_TBB)
  message(FATAL_ERROR "no libtbb in ${GEOGRAM_PREFIX}/geogram.libs")
endif()
find_package(OpenMP REQUIRED)
find_package(Threads REQUIRED)
add_executable(geogram_raw geogram_raw.cpp)
target_compile_features(geogram_raw PRIVATE cxx_std_17)
target_include_directories(geogram_raw PRIVATE "${GEOGRAM_INCLUDE_DIR}")
target_link_libraries(geogram_raw PRIVATE "${GEOGRAM_LIBRARY}" ${GEOGRAM_TBB} OpenMP::OpenMP_CXX Threads::Threads
                      ${CMAKE_DL_LIBS})
