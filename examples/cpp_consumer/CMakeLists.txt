# A downstream project: finds the installed shapequery package and links it.
# No CGAL headers are needed here.
cmake_minimum_required(VERSION 3.18)
project(shapequery_consumer LANGUAGES CXX)
find_package(shapequery 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE shapequery::shapequery)
