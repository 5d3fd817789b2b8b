cmake_minimum_required(VERSION 3.18)
project(filtration CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(MPI REQUIRED COMPONENTS CXX)

# Our own code is built with warnings on; LIGGGHTS headers are included as system headers.
set(FILTRATION_WARNINGS -Wall -Wextra -Wno-unused-parameter)

add_subdirectory(src/liggghts)
add_subdirectory(coupling)

enable_testing()
add_subdirectory(tests/cpp)
