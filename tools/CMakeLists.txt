# The cut_graph command-line program: one sub-command per command_*.cpp file, registered at start-up.
file(GLOB SMCG_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/command_*.cpp)
add_executable(cut_graph cut_graph.cpp ${SMCG_COMMAND_SOURCES})
target_link_libraries(cut_graph PRIVATE CGAL::Surface_mesh_cut_graph)
target_compile_definitions(cut_graph PRIVATE SMCG_DEFAULT_MESH="${SMCG_DEFAULT_MESH}")
install(TARGETS cut_graph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
