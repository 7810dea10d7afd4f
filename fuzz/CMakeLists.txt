# libFuzzer targets for the map inputs (see docs/fuzzing.md). A plain CMake project, built with
# clang outside catkin: the targets need only the ROS-free tp_common and tp_terrain sources.
#   cmake -S fuzz -B .ws_fuzz/build -DCMAKE_CXX_COMPILER=clang++-14 && cmake --build ...
# `make fuzz` does this and runs every target for FUZZ_SECONDS.
cmake_minimum_required(VERSION 3.16)
# C too: PCL pulls in VTK, whose MPI target needs the C compiler.
project(tracked_planner_fuzz LANGUAGES C CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang (configure with -DCMAKE_CXX_COMPILER=clang++-14)")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

get_filename_component(TP_REPO_DIR ${PROJECT_SOURCE_DIR}/.. REALPATH)
find_package(Eigen3 REQUIRED)
find_package(octomap REQUIRED)
find_package(PCL REQUIRED COMPONENTS common io filters)

# The code under test carries the fuzzer's coverage instrumentation and both sanitizers; UB
# aborts (no recovery) so libFuzzer records it as a crash.
set(TP_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                       -fno-omit-frame-pointer)
file(GLOB TP_FUZZ_CORE_SOURCES CONFIGURE_DEPENDS ${TP_REPO_DIR}/src/core/common/*.cpp
     ${TP_REPO_DIR}/src/core/terrain/*.cpp)
add_library(tp_fuzz_core STATIC ${TP_FUZZ_CORE_SOURCES})
target_include_directories(tp_fuzz_core PUBLIC ${TP_REPO_DIR}/include)
target_include_directories(tp_fuzz_core SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIR}
                           ${OCTOMAP_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})
target_compile_options(tp_fuzz_core PUBLIC -fsanitize=fuzzer-no-link ${TP_FUZZ_SANITIZERS}
                       PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(tp_fuzz_core PUBLIC ${OCTOMAP_LIBRARIES} ${PCL_COMMON_LIBRARIES}
                      ${PCL_IO_LIBRARIES} ${PCL_FILTERS_LIBRARIES})

# One target per fuzz/NAME_fuzz.cpp.
file(GLOB TP_FUZZ_TARGETS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/*_fuzz.cpp)
foreach(src ${TP_FUZZ_TARGETS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
  target_link_libraries(${name} tp_fuzz_core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${TP_FUZZ_SANITIZERS})
endforeach()
