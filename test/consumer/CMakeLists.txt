# A project that uses the package as a user's project does: find_package, then link the target.
# test/Surface_mesh_cut_graph/CMakeLists.txt configures and builds it in a test (check_consumer.cmake)
# against the package's build tree, and checks that only consumer.cpp is compiled and that the
# program defines no OpenMP entry point of its own.
cmake_minimum_required(VERSION 3.16)
project(Surface_mesh_cut_graph_consumer LANGUAGES CXX)
find_package(Surface_mesh_cut_graph REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Surface_mesh_cut_graph)
