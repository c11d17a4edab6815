# shapequery: geometry queries on meshes and point clouds, C++ core over CGAL.
# One project builds the C++ library (installed as a CMake package) and, when
# scikit-build-core drives the build, the Python extension shapequery._core.
cmake_minimum_required(VERSION 3.18)
project(shapequery VERSION 0.1.0 LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

if(DEFINED SKBUILD)
  set(_shapequery_python_default ON)
else()
  set(_shapequery_python_default OFF)
endif()
option(SHAPEQUERY_BUILD_PYTHON "Build the Python extension module" ${_shapequery_python_default})
option(SHAPEQUERY_BUILD_TESTS "Build the C++ tests (Catch2)" OFF)
option(SHAPEQUERY_USE_LIBMVEC "Vectorised atan2 from glibc's libmvec where available" ON)
# Shared by default: GMP, MPFR and TBB stay private to libshapequery, so a consumer's
# link line holds one library (and the wheel's copies of them are found by its RUNPATH).
option(BUILD_SHARED_LIBS "Build libshapequery as a shared library" ON)
option(SHAPEQUERY_NATIVE "Optimise for this machine's CPU (-march=native); off for portable builds" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(SHAPEQUERY_BUILD_PYTHON AND NOT SKBUILD)
  message(WARNING "Building the Python module outside scikit-build-core: "
                  "use `pip install .` unless you know what you are doing.")
endif()

# CGAL comes from the system; it is never downloaded.
if(POLICY CMP0167)
  cmake_policy(SET CMP0167 NEW)  # CGAL's FindBoost use; Debian ships BoostConfig
endif()
find_package(Threads REQUIRED)
find_package(CGAL CONFIG QUIET)
# TBB runs CGAL's parallel 3-D triangulations; without it they are sequential.
find_package(TBB CONFIG QUIET)
if(NOT CGAL_FOUND)
  message(FATAL_ERROR
    "shapequery needs CGAL (>= 5.5) and its dependencies, none of which were found.\n"
    "On Debian/Ubuntu install them with:\n"
    "  apt-get install libcgal-dev libgmp-dev libmpfr-dev libboost-dev libtbb-dev\n"
    "or point CMake at an installed CGAL with -DCGAL_DIR=<prefix>/lib/cmake/CGAL.")
endif()

set(SHAPEQUERY_SOURCES
  cpp/src/error.cpp
  cpp/src/cancel.cpp
  cpp/src/mesh.cpp
  cpp/src/points.cpp
  cpp/src/detail/atan2_batch.cpp
  cpp/src/detail/vertex_links.cpp
  cpp/src/face_normals.cpp
  cpp/src/vertex_normals.cpp
  cpp/src/angle_deficits.cpp
  cpp/src/gaussian_curvature.cpp
  cpp/src/topology.cpp
  cpp/src/detail/mass_integrals.cpp
  cpp/src/detail/closure.cpp
  cpp/src/mass_properties.cpp
  cpp/src/contains.cpp
  cpp/src/centroid.cpp
  cpp/src/convex_decomposition.cpp
  cpp/src/winding_number.cpp
  cpp/src/detail/hull3.cpp
  cpp/src/detail/min_ball.cpp
  cpp/src/convex_hull.cpp
  cpp/src/in_convex_hull.cpp
  cpp/src/aabb.cpp
  cpp/src/bounding_sphere.cpp
  cpp/src/minimal_enclosing_ball.cpp
  cpp/src/minimal_enclosing_circle.cpp
  cpp/src/oriented_bounding_box.cpp
  cpp/src/detail/obb_exact.cpp
  cpp/src/bounding_cylinder.cpp
  cpp/src/detail/vertex_groups.cpp
  cpp/src/detail/diagram.cpp
  cpp/src/detail/clip_cells.cpp
  cpp/src/delaunay.cpp
  cpp/src/regular_triangulation.cpp
  cpp/src/voronoi.cpp
  cpp/src/power_diagram.cpp
  cpp/src/sample_surface.cpp
  cpp/src/power_crust.cpp
  cpp/src/poles.cpp
  cpp/src/union_volume.cpp
  cpp/src/union_distance.cpp
  cpp/src/dual_shape.cpp
  cpp/src/union_medial_axis.cpp
)

add_library(shapequery ${SHAPEQUERY_SOURCES})
# The queries on one CGAL triangulation type compile as one unit each: instantiating
# Regular_triangulation_3 (or Delaunay_triangulation_3) and its parallel insertion is most
# of their compile time, and it is paid once per unit (regular + crust + dual shape: 38 s
# of CPU as one unit against 90 s as three).
set_source_files_properties(cpp/src/regular_triangulation.cpp cpp/src/power_crust.cpp
  cpp/src/dual_shape.cpp cpp/src/union_medial_axis.cpp PROPERTIES UNITY_GROUP regular_triangulation_3)
set_source_files_properties(cpp/src/delaunay.cpp cpp/src/poles.cpp
  PROPERTIES UNITY_GROUP delaunay_triangulation_3)
# convex_decomposition.cpp stays a unit of its own: Nef_polyhedron_3 over the exact kernel
# costs 67 s of CPU and 1.7 GB to compile, and no other source includes those headers.
set_target_properties(shapequery PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
add_library(shapequery::shapequery ALIAS shapequery)
target_compile_features(shapequery PUBLIC cxx_std_17)
set_target_properties(shapequery PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  EXPORT_NAME shapequery)
if(NOT SKBUILD)
  # A wheel cannot hold symlinks: there the library is one file, libshapequery.so.
  set_target_properties(shapequery PROPERTIES
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
target_include_directories(shapequery PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/cpp/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(shapequery PRIVATE ${PROJECT_SOURCE_DIR}/cpp/src)
# CGAL stays private: consumers of the installed package never see its headers.
target_link_libraries(shapequery PRIVATE $<BUILD_INTERFACE:CGAL::CGAL>)
if(TBB_FOUND)
  target_compile_definitions(shapequery PRIVATE CGAL_LINKED_WITH_TBB NOMINMAX)
  target_link_libraries(shapequery PRIVATE $<BUILD_INTERFACE:TBB::tbb> $<BUILD_INTERFACE:TBB::tbbmalloc>)
else()
  message(STATUS "TBB not found (libtbb-dev): 3-D triangulations will be sequential")
endif()
if(NOT BUILD_SHARED_LIBS)
  # A static shapequery hands CGAL's compiled dependencies on to its consumers' link
  # line, as targets that shapequeryConfig.cmake finds on the consumer's machine (no
  # paths of the build machine are exported); their headers stay private.
  target_link_libraries(shapequery INTERFACE
    "$<INSTALL_INTERFACE:shapequery::mpfr>" "$<INSTALL_INTERFACE:shapequery::gmp>"
    "$<INSTALL_INTERFACE:Threads::Threads>")
  if(TBB_FOUND)
    target_link_libraries(shapequery INTERFACE "$<INSTALL_INTERFACE:TBB::tbb>"
                                               "$<INSTALL_INTERFACE:TBB::tbbmalloc>")
  endif()
  set(SHAPEQUERY_CONFIG_STATIC ON)
  set(SHAPEQUERY_CONFIG_NEEDS_TBB ${TBB_FOUND})
else()
  set(SHAPEQUERY_CONFIG_STATIC OFF)
  set(SHAPEQUERY_CONFIG_NEEDS_TBB OFF)
endif()
if(MSVC)
  target_compile_options(shapequery PRIVATE /W4)
else()
  target_compile_options(shapequery PRIVATE -Wall -Wextra)
endif()
if(SHAPEQUERY_NATIVE)
  target_compile_options(shapequery PRIVATE -march=native)
endif()
# TLS descriptors: the library is loaded with dlopen (the Python module), where every
# access to a thread_local (CGAL's per-thread maps in each 3-D insertion) otherwise
# calls __tls_get_addr (4% of a sequential delaunay). Left out under sanitizers.
string(TOUPPER "${CMAKE_BUILD_TYPE}" SHAPEQUERY_BUILD_TYPE_UPPER)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_SYSTEM_NAME STREQUAL "Linux"
   AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang"
   AND NOT "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${SHAPEQUERY_BUILD_TYPE_UPPER}}" MATCHES "-fsanitize")
  target_compile_options(shapequery PRIVATE -mtls-dialect=gnu2)
endif()
if(SHAPEQUERY_USE_LIBMVEC)
  # glibc >= 2.35 on x86-64 ships vector atan2; the corner angles use it.
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_LIBRARIES mvec)
  check_cxx_source_compiles([=[
    #include <immintrin.h>
    extern "C" __m128d _ZGVbN2vv_atan2(__m128d, __m128d);
    int main() { __m128d a = _mm_set1_pd(1.0); return (int)_mm_cvtsd_f64(_ZGVbN2vv_atan2(a, a)); }
  ]=] SHAPEQUERY_HAVE_LIBMVEC)
  unset(CMAKE_REQUIRED_LIBRARIES)
  if(SHAPEQUERY_HAVE_LIBMVEC)
    target_compile_definitions(shapequery PRIVATE SHAPEQUERY_HAVE_LIBMVEC)
    target_link_libraries(shapequery PRIVATE mvec)
  endif()
endif()

include(GenerateExportHeader)
generate_export_header(shapequery
  EXPORT_FILE_NAME ${PROJECT_BINARY_DIR}/include/shapequery/export.hpp)
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/shapequery/version.hpp @ONLY)

# --- the C++ package ------------------------------------------------------------
set(SHAPEQUERY_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/shapequery)
install(TARGETS shapequery EXPORT shapequeryTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT devel)
install(DIRECTORY cpp/include/shapequery ${PROJECT_BINARY_DIR}/include/shapequery
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT devel)
install(EXPORT shapequeryTargets NAMESPACE shapequery::
  DESTINATION ${SHAPEQUERY_CMAKE_DIR} COMPONENT devel)
configure_package_config_file(cmake/shapequeryConfig.cmake.in
  ${PROJECT_BINARY_DIR}/shapequeryConfig.cmake
  INSTALL_DESTINATION ${SHAPEQUERY_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/shapequeryConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/shapequeryConfig.cmake
              ${PROJECT_BINARY_DIR}/shapequeryConfigVersion.cmake
  DESTINATION ${SHAPEQUERY_CMAKE_DIR} COMPONENT devel)

# --- the Python module ------------------------------------------------------------
if(SHAPEQUERY_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  pybind11_add_module(_core
    cpp/bindings/module.cpp
    cpp/bindings/records.cpp
    cpp/bindings/bind_mesh.cpp
    cpp/bindings/bind_face_normals.cpp
    cpp/bindings/bind_vertex_normals.cpp
    cpp/bindings/bind_angle_deficits.cpp
    cpp/bindings/bind_gaussian_curvature.cpp
    cpp/bindings/bind_topology.cpp
    cpp/bindings/bind_mass_properties.cpp
    cpp/bindings/bind_contains.cpp
    cpp/bindings/bind_centroid.cpp
    cpp/bindings/bind_convex_decomposition.cpp
    cpp/bindings/bind_winding_number.cpp
    cpp/bindings/bind_convex_hull.cpp
    cpp/bindings/bind_in_convex_hull.cpp
    cpp/bindings/bind_aabb.cpp
    cpp/bindings/bind_bounding_sphere.cpp
    cpp/bindings/bind_minimal_enclosing_ball.cpp
    cpp/bindings/bind_minimal_enclosing_circle.cpp
    cpp/bindings/bind_oriented_bounding_box.cpp
    cpp/bindings/bind_bounding_cylinder.cpp
    cpp/bindings/bind_delaunay.cpp
    cpp/bindings/bind_regular_triangulation.cpp
    cpp/bindings/bind_voronoi.cpp
    cpp/bindings/bind_power_diagram.cpp
    cpp/bindings/bind_sample_surface.cpp
    cpp/bindings/bind_power_crust.cpp
    cpp/bindings/bind_poles.cpp
    cpp/bindings/bind_union_volume.cpp
    cpp/bindings/bind_union_distance.cpp
    cpp/bindings/bind_dual_shape.cpp
    cpp/bindings/bind_union_medial_axis.cpp)
  target_link_libraries(_core PRIVATE shapequery)
  # The bindings are small and all parse pybind11 and numpy's headers, which cost more than
  # their own code: compiled as a few unity batches they take a fraction of the time.
  set_target_properties(_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  if(BUILD_SHARED_LIBS)
    # _core sits in the package directory, libshapequery.so in its lib/.
    set_target_properties(_core PROPERTIES INSTALL_RPATH "$ORIGIN/lib")
  endif()
  target_compile_definitions(_core PRIVATE SHAPEQUERY_VERSION="${PROJECT_VERSION}")
    # Under scikit-build-core the install prefix is the package directory itself.
  set(SHAPEQUERY_PYTHON_INSTALL_DIR "." CACHE STRING "Where _core goes, relative to the prefix")
  install(TARGETS _core LIBRARY DESTINATION ${SHAPEQUERY_PYTHON_INSTALL_DIR} COMPONENT python)
endif()

# --- C++ tests ----------------------------------------------------------------------
if(SHAPEQUERY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()
