# A consumer of an installed ninety: configured by
# run_consumer_test.cmake with CMAKE_PREFIX_PATH pointing at an install tree.
cmake_minimum_required(VERSION 3.20)
project(ninety_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(ninety 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ninety::ninety)
target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror)
