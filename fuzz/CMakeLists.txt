# The libFuzzer targets, a project of their own (clang only), configured and
# run by fuzz/build.sh:  cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14
# Everything is built with ASan + UBSan (UBSan errors abort); the project's
# sources are compiled once into two libraries that the targets share.
cmake_minimum_required(VERSION 3.20)
project(ninety_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)

set(root ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_compile_options(-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined
                    -fno-sanitize-recover=undefined)
add_link_options(-fsanitize=address,undefined)

# Readers, validation, statistics (with the mesh and the surface index they use).
file(GLOB io_sources CONFIGURE_DEPENDS ${root}/src/io/*.cpp ${root}/src/quality/*.cpp
     ${root}/src/mesh/*.cpp ${root}/src/surface/*.cpp)
add_library(fuzz_io STATIC ${io_sources})
target_include_directories(fuzz_io PUBLIC ${root}/src ${root})
target_link_libraries(fuzz_io PUBLIC embree TBB::tbb Eigen3::Eigen nlohmann_json::nlohmann_json)
# The pass driver and the operators, for the whole-pipeline target.
file(GLOB engine_sources CONFIGURE_DEPENDS ${root}/src/engine/*.cpp ${root}/kernels/*.cpp)
add_library(fuzz_engine STATIC ${engine_sources})
target_link_libraries(fuzz_engine PUBLIC fuzz_io)

# One executable per fuzz_*.cpp; fuzz/build.sh runs them all.
file(GLOB targets CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${targets})
  get_filename_component(target ${source} NAME_WE)
  add_executable(${target} ${source})
  if(target MATCHES "remesh")
    target_link_libraries(${target} PRIVATE fuzz_engine)
  else()
    target_link_libraries(${target} PRIVATE fuzz_io)
  endif()
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
