# Configures and builds test/consumer against the package found in PACKAGE_DIR (its build tree), runs
# it on MESH, and fails if the build compiles any file but consumer.cpp or if the program defines a
# GOMP_ symbol (an OpenMP entry point of its own: the package must interpose nothing).
# cmake -DSOURCE_DIR=... -DBINARY_DIR=... -DPACKAGE_DIR=... -DCXX=... -DNM=... -DMESH=...
#       -DOPTIONS="-DSMCG_WITH_...=..." -P check_consumer.cmake
separate_arguments(OPTIONS)
file(REMOVE_RECURSE "${BINARY_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${BINARY_DIR}" -DCMAKE_CXX_COMPILER=${CXX}
    -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O0" -DSurface_mesh_cut_graph_DIR=${PACKAGE_DIR} ${OPTIONS}
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "configuring the consumer project failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${BINARY_DIR}" --verbose
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "building the consumer project failed:\n${output}")
endif()
string(REGEX MATCHALL " -c [^ \n]+" compiled "${output}")
if(NOT compiled)
  message(FATAL_ERROR "no compile command in the build output:\n${output}")
endif()
foreach(command ${compiled})
  if(NOT command MATCHES "/consumer\\.cpp$")
    message(FATAL_ERROR "the consumer's build compiled another file:${command}")
  endif()
endforeach()
execute_process(COMMAND ${NM} --defined-only "${BINARY_DIR}/consumer" RESULT_VARIABLE result OUTPUT_VARIABLE symbols)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "nm failed on the consumer")
endif()
string(REGEX MATCHALL "[^\n]* GOMP_[^\n]*" defined "${symbols}")
if(defined)
  message(FATAL_ERROR "the consumer defines OpenMP entry points: ${defined}")
endif()
execute_process(COMMAND "${BINARY_DIR}/consumer" "${MESH}" RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the consumer failed on ${MESH}")
endif()
list(LENGTH compiled count)
message(STATUS "consumer: ${count} file compiled (consumer.cpp), no GOMP_ symbol defined, spectrum valid")
