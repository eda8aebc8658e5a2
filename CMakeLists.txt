cmake_minimum_required(VERSION 3.20)
project(ninety VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(NINETY_BUILD_TESTS "Build the Catch2 tests" ON)
option(NINETY_BUILD_BENCH "Build the benchmarks" ON)

find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

set(NINETY_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# The library, in layers; each is a static library that links only the
# layers it may use:
#   base:    ninety_mesh (src/mesh: the corner mesh, vectors, angle units,
#            the random stream, the k-ring walk), ninety_surface
#            (src/surface: the input surface's index; mesh), ninety_io
#            (src/io: readers and writers; mesh), ninety_quality (src/quality:
#            angles, statistics, validation, repair, the contract check;
#            mesh, surface)
#   kernels: the operators (kernels/; base)
#   engine:  passes and schedules (src/engine; kernels)
#   rl:      learned scheduling (rl/: the MDP over the engine, the nets, the
#            learners, policy files; engine, io, quality)
#   api:     the public API (src/api, include/ninety; rl), exported as
#            ninety::ninety. rl is below the API because its default
#            schedule ("hybrid") runs the built-in per-patch policy.
# A layer's headers are included as "<dir>/<file>.h" from an include root
# of its own: a directory in the build tree that holds only a symbolic link
# named <dir> to the layer's sources. A target sees its own root and those
# of the layers it links, so an include against the layering (the kernels
# including engine/remesher.h, say) fails to build. All are built once,
# position-independent, for the programs and the Python module alike.
function(ninety_layer target dir)
  get_filename_component(name ${dir} NAME)
  set(root ${CMAKE_CURRENT_BINARY_DIR}/layers/${target})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${dir} ${root}/${name} SYMBOLIC)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}>)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE ${NINETY_WARNINGS})
endfunction()

ninety_layer(ninety_mesh src/mesh)
target_link_libraries(ninety_mesh PUBLIC TBB::tbb)
ninety_layer(ninety_surface src/surface)
target_link_libraries(ninety_surface PUBLIC ninety_mesh PRIVATE embree)
ninety_layer(ninety_io src/io)
target_link_libraries(ninety_io PUBLIC ninety_mesh)
ninety_layer(ninety_quality src/quality)
target_link_libraries(ninety_quality PUBLIC ninety_mesh Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE ninety_surface)
ninety_layer(ninety_kernels kernels)
target_link_libraries(ninety_kernels PUBLIC ninety_mesh ninety_surface ninety_quality)
ninety_layer(ninety_engine src/engine)
target_link_libraries(ninety_engine PUBLIC ninety_kernels Threads::Threads)
ninety_layer(ninety_rl rl)
target_link_libraries(ninety_rl PUBLIC ninety_engine Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE ninety_io ninety_quality)
ninety_layer(ninety_api src/api)
target_include_directories(ninety_api PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(ninety_api PUBLIC Eigen3::Eigen PRIVATE ninety_rl ninety_io ninety_quality)
set(NINETY_LAYERS ninety_mesh ninety_surface ninety_io ninety_quality ninety_kernels ninety_engine ninety_rl
  ninety_api)

# Mesh generators (marching cubes, planar domains, jittered subdivision):
# used by `ninety gen`, the tests and the benchmarks.
ninety_layer(ninety_generate tools/generate)
target_link_libraries(ninety_generate PUBLIC ninety_mesh)

# The policy `--schedule learned` uses, embedded at build time (rl/builtin_policy.h).
set(NINETY_BUILTIN_POLICY ${CMAKE_CURRENT_SOURCE_DIR}/rl/per-patch-engine-2026-12-14-avg5.json)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/rl/builtin_policy.cpp PROPERTIES
  COMPILE_DEFINITIONS "NINETY_BUILTIN_POLICY=\"${NINETY_BUILTIN_POLICY}\""
  OBJECT_DEPENDS ${NINETY_BUILTIN_POLICY})

# The command-line program.
file(GLOB NINETY_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli/*.cpp)
add_executable(ninety ${NINETY_CLI_SOURCES})
target_link_libraries(ninety PRIVATE ninety_rl ninety_io ninety_quality ninety_generate CLI11::CLI11)
target_compile_definitions(ninety PRIVATE NINETY_VERSION_STRING="${PROJECT_VERSION}")
target_compile_options(ninety PRIVATE ${NINETY_WARNINGS})

if(NINETY_BUILD_TESTS)
  find_package(Catch2 REQUIRED)
  enable_testing()
  include(Catch)
  file(GLOB NINETY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  add_executable(ninety_tests ${NINETY_TEST_SOURCES})
  target_link_libraries(ninety_tests PRIVATE ${NINETY_LAYERS} ninety_generate Catch2::Catch2)
  target_compile_options(ninety_tests PRIVATE ${NINETY_WARNINGS})
  target_compile_definitions(ninety_tests PRIVATE
    NINETY_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    NINETY_CLI_PATH="$<TARGET_FILE:ninety>")
  add_dependencies(ninety_tests ninety)
  catch_discover_tests(ninety_tests WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endif()

if(NINETY_BUILD_BENCH)
  file(GLOB NINETY_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  if(NINETY_BENCH_SOURCES)
    add_executable(ninety_bench ${NINETY_BENCH_SOURCES})
    target_link_libraries(ninety_bench PRIVATE ${NINETY_LAYERS} ninety_generate)
    target_compile_options(ninety_bench PRIVATE ${NINETY_WARNINGS})
  endif()
  # Kernel timings on fixed inputs (bench/kernels/): steadier than whole runs.
  file(GLOB NINETY_KERNEL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/kernels/*.cpp)
  if(NINETY_KERNEL_BENCH_SOURCES)
    add_executable(ninety_kernel_bench ${NINETY_KERNEL_BENCH_SOURCES})
    target_link_libraries(ninety_kernel_bench PRIVATE ${NINETY_LAYERS} ninety_generate)
    target_compile_options(ninety_kernel_bench PRIVATE ${NINETY_WARNINGS})
    target_compile_definitions(ninety_kernel_bench PRIVATE NINETY_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endif()
endif()

# ---------------------------------------------------------------------------
# Public API, install rules, CMake package and Python bindings.
# The public headers are include/ninety/*.h (standard library only, plus
# Eigen in ninety/eigen.h); their implementation is src/api/*.cpp, the
# ninety_api layer. `cmake --install` installs the headers, the layers'
# libraries (ninety_api exported as ninety::ninety, linking the others), the
# `ninety` program and
# lib/cmake/ninety/ninetyConfig.cmake, so that a consumer can write
#   find_package(ninety REQUIRED)
#   target_link_libraries(app PRIVATE ninety::ninety)
# The Python module is built only when pybind11 is found.
# ---------------------------------------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/api/api.cpp APPEND PROPERTY
  COMPILE_DEFINITIONS NINETY_VERSION_STRING="${PROJECT_VERSION}")
set_target_properties(ninety_api PROPERTIES EXPORT_NAME ninety)
add_library(ninety::ninety ALIAS ninety_api)

install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ninety
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(TARGETS ${NINETY_LAYERS} EXPORT ninetyTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ninety RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(NINETY_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ninety)
install(EXPORT ninetyTargets NAMESPACE ninety:: DESTINATION ${NINETY_CMAKE_INSTALL_DIR})
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/src/api/ninetyConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ninetyConfig.cmake INSTALL_DESTINATION ${NINETY_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ninetyConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ninetyConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ninetyConfigVersion.cmake
  DESTINATION ${NINETY_CMAKE_INSTALL_DIR})

if(NINETY_BUILD_TESTS)
  # Installs this build into a scratch prefix and builds and runs
  # tests/cmake_consumer against it with find_package(ninety).
  add_test(NAME "api: cmake consumer builds against an install tree"
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
      -DWORK_DIR=${CMAKE_BINARY_DIR}/api-consumer -DCXX=${CMAKE_CXX_COMPILER}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/cmake_consumer/run_consumer_test.cmake)
endif()

option(NINETY_BUILD_PYTHON "Build the Python module when pybind11 is found" ON)
if(NINETY_BUILD_PYTHON)
  # Python (interpreter and headers) first, so that a pybind11 without the
  # Python headers skips the module instead of failing the configure.
  find_package(Python 3.6 COMPONENTS Interpreter Development.Module QUIET)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(Python_FOUND AND pybind11_FOUND)
    message(STATUS "ninety: building the Python module (pybind11 ${pybind11_VERSION}, ${Python_EXECUTABLE})")
    # NO_EXTRAS: no LTO (its serial-LTRANS note would be the only linker
    # noise of the build) and no strip; hidden visibility set here instead.
    pybind11_add_module(ninety_python NO_EXTRAS ${CMAKE_CURRENT_SOURCE_DIR}/python/bindings.cpp)
    set_target_properties(ninety_python PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
    target_link_libraries(ninety_python PRIVATE ninety_api)
    target_compile_options(ninety_python PRIVATE ${NINETY_WARNINGS})
    set(NINETY_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/ninety)
    set_target_properties(ninety_python PROPERTIES OUTPUT_NAME _ninety
      LIBRARY_OUTPUT_DIRECTORY ${NINETY_PYTHON_PACKAGE_DIR})
    configure_file(${CMAKE_CURRENT_SOURCE_DIR}/python/ninety/__init__.py ${NINETY_PYTHON_PACKAGE_DIR}/__init__.py COPYONLY)
    set(NINETY_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING
      "Where `cmake --install` puts the Python package ninety (relative to the prefix)")
    install(TARGETS ninety_python LIBRARY DESTINATION ${NINETY_PYTHON_INSTALL_DIR}/ninety)
    install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/python/ninety/__init__.py DESTINATION ${NINETY_PYTHON_INSTALL_DIR}/ninety)
    if(NINETY_BUILD_TESTS)
      execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy" RESULT_VARIABLE NINETY_NUMPY_MISSING
        OUTPUT_QUIET ERROR_QUIET)
      if(NINETY_NUMPY_MISSING)
        message(STATUS "ninety: numpy not importable by ${Python_EXECUTABLE}; the Python test is not registered")
      else()
        add_test(NAME "api: python bindings"
          COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_ninety.py
          WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
        set_tests_properties("api: python bindings" PROPERTIES
          ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;NINETY_CLI=$<TARGET_FILE:ninety>")
      endif()
    endif()
  else()
    message(STATUS "ninety: pybind11 or the Python headers not found; the Python module is not built")
  endif()
endif()
# --- end of the public API / install / Python block ---------------------------
