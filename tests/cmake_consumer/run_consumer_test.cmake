# ctest "api: cmake consumer ...": cmake --install BUILD_DIR into a scratch
# prefix, configure and build tests/cmake_consumer against it with
# find_package(ninety), run the consumer on a bundled mesh.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... [-DCXX=...] -P run_consumer_test.cmake
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_consumer_test.cmake needs -D${var}=...")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f include/ninety/ninety.h include/ninety/eigen.h include/ninety/svg.h bin/ninety)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
file(GLOB_RECURSE configs ${prefix}/*/ninetyConfig.cmake)
if(NOT configs)
  message(FATAL_ERROR "no ninetyConfig.cmake under ${prefix}")
endif()
# No internal header may be installed.
file(GLOB_RECURSE headers RELATIVE ${prefix}/include ${prefix}/include/*)
foreach(h ${headers})
  if(NOT h MATCHES "^ninety/[a-z_]+\\.h$")
    message(FATAL_ERROR "unexpected installed header: ${h}")
  endif()
endforeach()

set(extra)
if(DEFINED CXX)
  list(APPEND extra -DCMAKE_CXX_COMPILER=${CXX})
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/cmake_consumer -B ${WORK_DIR}/build -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${prefix} ${extra})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer ${SOURCE_DIR}/data/dr_femur.obj ${WORK_DIR}/femur.svg)
run(${prefix}/bin/ninety stats ${SOURCE_DIR}/data/dr_femur.obj)
file(REMOVE_RECURSE ${WORK_DIR}/prefix)
