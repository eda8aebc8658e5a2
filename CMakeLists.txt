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

set(NINETY_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# The engine: mesh, io, quality, surface index, passes, and the kernels.
file(GLOB_RECURSE NINETY_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.cpp)
add_library(ninety_engine STATIC ${NINETY_SOURCES})
target_include_directories(ninety_engine PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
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

# Learned operator scheduling: the MDP over the engine, the nets, the
# learners, policy files (depends on the engine, never the reverse).
file(GLOB NINETY_RL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rl/*.cpp)
add_library(ninety_rl STATIC ${NINETY_RL_SOURCES})
target_include_directories(ninety_rl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ninety_rl PUBLIC ninety_engine)
target_compile_options(ninety_rl PRIVATE ${NINETY_WARNINGS})

# The command-line program.
file(GLOB NINETY_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/cli/*.cpp)
add_executable(ninety ${NINETY_CLI_SOURCES})
target_link_libraries(ninety PRIVATE ninety_engine ninety_generate ninety_rl)
target_compile_options(ninety PRIVATE ${NINETY_WARNINGS})

if(NINETY_BUILD_TESTS)
  find_package(Catch2 REQUIRED)
  enable_testing()
  include(Catch)
  file(GLOB NINETY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  add_executable(ninety_tests ${NINETY_TEST_SOURCES})
  target_link_libraries(ninety_tests PRIVATE ninety_engine ninety_generate ninety_rl Catch2::Catch2)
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
endif()
