# The cut_graph command-line program: one sub-command per command_*.cpp file, registered at start-up.
# The PNG and glTF writers are compiled apart (cairo, librsvg and tinygltf stay out of the commands).
# The process is tuned with SMCG_TUNE_PROCESS only (tools/process_tuning).
add_compile_options(${SMCG_CHECKED_RELEASE_OPTIONS})
find_package(PkgConfig REQUIRED)
pkg_check_modules(SMCG_RSVG IMPORTED_TARGET librsvg-2.0 cairo)
smcg_require(SMCG_RSVG_FOUND "librsvg and cairo" "librsvg2-dev libcairo2-dev")
find_package(TinyGLTF QUIET)
smcg_require(TinyGLTF_FOUND "tinygltf" libtinygltf-dev)

file(GLOB SMCG_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/command_*.cpp)
add_executable(cut_graph cut_graph.cpp ${SMCG_COMMAND_SOURCES} Raster_output.cpp Gltf_output.cpp)
# The commands compiled in two translation units (CMake's unity build): the pipeline's templates are
# instantiated twice instead of once per command. The two writers stay apart.
set_target_properties(cut_graph PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
set_source_files_properties(Raster_output.cpp Gltf_output.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(cut_graph PRIVATE CGAL::Surface_mesh_cut_graph CGAL::Surface_mesh_cut_graph_process_tuning
  PkgConfig::SMCG_RSVG TinyGLTF::TinyGLTF)
target_compile_definitions(cut_graph PRIVATE SMCG_DEFAULT_MESH="${SMCG_DEFAULT_MESH}"
  SMCG_VERSION="${PROJECT_VERSION}")
install(TARGETS cut_graph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
