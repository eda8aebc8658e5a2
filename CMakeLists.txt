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

# The library: mesh, io, quality, surface index, passes, the kernels, and
# learned scheduling (rl/: the MDP over the engine, the nets, the learners,
# policy files; it depends on the engine, never the reverse). rl/ is in the
# same library because the public API's default schedule ("hybrid") runs
# the built-in per-patch policy.
file(GLOB_RECURSE NINETY_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rl/*.cpp)
add_library(ninety_engine STATIC ${NINETY_SOURCES})
target_include_directories(ninety_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src> $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(ninety_engine PUBLIC embree TBB::tbb Eigen3::Eigen Threads::Threads
  nlohmann_json::nlohmann_json)
target_compile_options(ninety_engine PRIVATE ${NINETY_WARNINGS})

# Mesh generators (marching cubes, planar domains, jittered subdivision):
# used by `ninety gen`, the tests and the benchmarks.
file(GLOB NINETY_GEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/generate/*.cpp)
add_library(ninety_generate STATIC ${NINETY_GEN_SOURCES})
target_include_directories(ninety_generate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(ninety_generate PUBLIC ninety_engine)
target_compile_options(ninety_generate PRIVATE ${NINETY_WARNINGS})

# The policy `--schedule learned` uses, embedded at build time (rl/builtin_policy.h).
set(NINETY_BUILTIN_POLICY ${CMAKE_CURRENT_SOURCE_DIR}/bench/rl_policies/per-patch-engine-2026-12-14-avg5.json)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/rl/builtin_policy.cpp PROPERTIES
  COMPILE_DEFINITIONS "NINETY_BUILTIN_POLICY=\"${NINETY_BUILTIN_POLICY}\""
  OBJECT_DEPENDS ${NINETY_BUILTIN_POLICY})

# The command-line program.
file(GLOB NINETY_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli/*.cpp)
add_executable(ninety ${NINETY_CLI_SOURCES})
target_link_libraries(ninety PRIVATE ninety_engine ninety_generate CLI11::CLI11)
target_compile_definitions(ninety PRIVATE NINETY_VERSION_STRING="${PROJECT_VERSION}")
target_compile_options(ninety PRIVATE ${NINETY_WARNINGS})

if(NINETY_BUILD_TESTS)
  find_package(Catch2 REQUIRED)
  enable_testing()
  include(Catch)
  file(GLOB NINETY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  add_executable(ninety_tests ${NINETY_TEST_SOURCES})
  target_link_libraries(ninety_tests PRIVATE ninety_engine ninety_generate Catch2::Catch2)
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
    target_link_libraries(ninety_bench PRIVATE ninety_engine ninety_generate)
    target_compile_options(ninety_bench PRIVATE ${NINETY_WARNINGS})
  endif()
  # Kernel timings on fixed inputs (bench/kernels/): steadier than whole runs.
  file(GLOB NINETY_KERNEL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/kernels/*.cpp)
  if(NINETY_KERNEL_BENCH_SOURCES)
    add_executable(ninety_kernel_bench ${NINETY_KERNEL_BENCH_SOURCES})
    target_link_libraries(ninety_kernel_bench PRIVATE ninety_engine ninety_generate)
    target_compile_options(ninety_kernel_bench PRIVATE ${NINETY_WARNINGS})
    target_compile_definitions(ninety_kernel_bench PRIVATE NINETY_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endif()
endif()

# ---------------------------------------------------------------------------
# Public API, install rules, CMake package and Python bindings.
# The public headers are include/ninety/*.h (standard library only, plus
# Eigen in ninety/eigen.h); their implementation is src/api/*.cpp, compiled
# into ninety_engine by its glob. `cmake --install` installs the headers, the
# library (exported as ninety::ninety), the `ninety` program and
# lib/cmake/ninety/ninetyConfig.cmake, so that a consumer can write
#   find_package(ninety REQUIRED)
#   target_link_libraries(app PRIVATE ninety::ninety)
# The Python module is built only when pybind11 is found.
# ---------------------------------------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/api/api.cpp APPEND PROPERTY
  COMPILE_DEFINITIONS NINETY_VERSION_STRING="${PROJECT_VERSION}")
set_target_properties(ninety_engine PROPERTIES EXPORT_NAME ninety)
add_library(ninety::ninety ALIAS ninety_engine)

install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ninety
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(TARGETS ninety_engine EXPORT ninetyTargets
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
    # A position-independent copy of the engine for the extension module
    # (ninety_engine itself stays as it is).
    add_library(ninety_engine_pic STATIC ${NINETY_SOURCES})
    set_target_properties(ninety_engine_pic PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_include_directories(ninety_engine_pic PUBLIC
      ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(ninety_engine_pic PUBLIC embree TBB::tbb Eigen3::Eigen Threads::Threads
      nlohmann_json::nlohmann_json)
    target_compile_options(ninety_engine_pic PRIVATE ${NINETY_WARNINGS})
    # NO_EXTRAS: no LTO (its serial-LTRANS note would be the only linker
    # noise of the build) and no strip; hidden visibility set here instead.
    pybind11_add_module(ninety_python NO_EXTRAS ${CMAKE_CURRENT_SOURCE_DIR}/python/bindings.cpp)
    set_target_properties(ninety_python PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
    target_link_libraries(ninety_python PRIVATE ninety_engine_pic)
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
