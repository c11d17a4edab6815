find_package(Catch2 2 CONFIG REQUIRED)
include(Catch)
add_executable(shapequery_tests
  main.cpp
  test_mesh.cpp
  test_points.cpp
  test_face_normals.cpp
  test_vertex_normals.cpp
  test_angle_deficits.cpp
  test_gaussian_curvature.cpp
  test_topology.cpp
  test_mass_properties.cpp
  test_contains.cpp
  test_parallel.cpp
  test_cancel.cpp
  test_convex_hull.cpp
  test_expansion.cpp
  test_in_convex_hull.cpp
  test_aabb.cpp
  test_bounding_sphere.cpp
  test_minimal_enclosing_ball.cpp
  test_minimal_enclosing_circle.cpp
  test_oriented_bounding_box.cpp
  test_bounding_cylinder.cpp
  test_delaunay.cpp
  test_voronoi.cpp
  test_sample_surface.cpp
  test_power_crust.cpp
  test_poles.cpp
  test_union_volume.cpp
  test_union_distance.cpp
  test_dual_shape.cpp
  test_union_medial_axis.cpp
  test_regular_traits.cpp
  test_convex_decomposition.cpp)
target_link_libraries(shapequery_tests PRIVATE shapequery::shapequery Catch2::Catch2)
# test_regular_traits.cpp tests detail/regular_traits.hpp against Epick: CGAL itself.
target_link_libraries(shapequery_tests PRIVATE CGAL::CGAL)
# Catch2 2.x is one large header that every test file parses: parse it once.
target_precompile_headers(shapequery_tests PRIVATE <catch2/catch.hpp>)
# main.cpp defines CATCH_CONFIG_MAIN before its include, so it compiles without the PCH.
set_source_files_properties(main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# test_parallel.cpp tests the header-only helpers of cpp/src/detail (no CGAL there).
target_include_directories(shapequery_tests PRIVATE ${PROJECT_SOURCE_DIR}/cpp/src)
catch_discover_tests(shapequery_tests)
