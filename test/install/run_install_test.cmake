# Installs the package into a scratch prefix, then configures, builds and runs a consumer project
# that uses find_package(Proximity_graphs).
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/package -G ${GENERATOR}
    -DCMAKE_INSTALL_PREFIX=${prefix} -DPROXIMITY_GRAPHS_BUILD_TESTS=OFF
    -DPROXIMITY_GRAPHS_BUILD_EXAMPLES=OFF -DPROXIMITY_GRAPHS_BUILD_BENCHMARKS=OFF
    -DPROXIMITY_GRAPHS_BUILD_TOOLS=OFF -DPROXIMITY_GRAPHS_BUILD_PYTHON=OFF)
run(${CMAKE_COMMAND} --install ${WORK_DIR}/package)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/test/install/consumer -B ${WORK_DIR}/consumer -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run(${WORK_DIR}/consumer/consumer)
