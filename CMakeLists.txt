cmake_minimum_required(VERSION 3.16)
project(tracked_planner LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
option(TRACKED_PLANNER_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
if(TRACKED_PLANNER_SANITIZE)
  # No recovery: undefined behaviour aborts the test instead of printing and passing.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()

# The workspace links the repo's entries one by one; resolve the real repo for ../shared.
get_filename_component(TP_REPO_DIR ${PROJECT_SOURCE_DIR}/package.xml REALPATH)
get_filename_component(TP_REPO_DIR ${TP_REPO_DIR} DIRECTORY)
set(TP_SHARED_DATA_DIR ${TP_REPO_DIR}/../shared/data)

set(ROS_COMPONENTS
  roscpp std_msgs std_srvs geometry_msgs nav_msgs visualization_msgs sensor_msgs
  actionlib actionlib_msgs tf2 tf2_ros tf2_eigen tf2_geometry_msgs rosbag message_generation)
find_package(catkin REQUIRED COMPONENTS ${ROS_COMPONENTS})

find_package(Eigen3 REQUIRED)
find_package(Boost REQUIRED COMPONENTS system filesystem)
find_package(octomap REQUIRED)
find_package(ompl REQUIRED)
find_package(PCL REQUIRED COMPONENTS common io filters features kdtree search surface)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(nanoflann REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(benchmark QUIET)

# ---------------------------------------------------------------------------------------------
# Messages. Octomap.msg is octomap_msgs/Octomap verbatim (same MD5) so recorded bags play in.
add_message_files(FILES Octomap.msg)
add_service_files(FILES Plan.srv)
add_action_files(FILES Plan.action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs nav_msgs sensor_msgs actionlib_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES tracked_planner_core
  CATKIN_DEPENDS roscpp message_runtime std_msgs geometry_msgs nav_msgs sensor_msgs
    visualization_msgs)

# Debian packages no Python bindings for several message packages: generate them with genpy
# from the .msg files Debian does ship, so rosservice/rostopic work on our types.
include(cmake/python_msg_bindings.cmake)
tp_python_msg_bindings(geometry_msgs nav_msgs visualization_msgs sensor_msgs std_srvs)

# ---------------------------------------------------------------------------------------------
# Core: one static library per module, all ROS-free; tracked_planner_core bundles them.
set(TP_WARNINGS -Wall -Wextra -Wpedantic)
set(TP_SYSTEM_INCLUDES
  ${EIGEN3_INCLUDE_DIR} ${OCTOMAP_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS}
  ${Boost_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})

# tp_module(NAME DEPS...) builds src/core/NAME/*.cpp into tp_NAME when the module has sources.
function(tp_module name)
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/core/${name}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_library(tp_${name} STATIC ${srcs})
  target_include_directories(tp_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_include_directories(tp_${name} SYSTEM PUBLIC ${TP_SYSTEM_INCLUDES})
  target_compile_options(tp_${name} PRIVATE ${TP_WARNINGS})
  target_link_libraries(tp_${name} PUBLIC ${ARGN})
  set(TP_MODULES ${TP_MODULES} tp_${name} PARENT_SCOPE)
endfunction()

set(TP_MODULES "")
tp_module(common yaml-cpp)
tp_module(terrain tp_common ${OCTOMAP_LIBRARIES} ${PCL_COMMON_LIBRARIES} ${PCL_IO_LIBRARIES}
          ${PCL_FILTERS_LIBRARIES} ${PCL_KDTREE_LIBRARIES})
tp_module(traversability tp_terrain ${PCL_FEATURES_LIBRARIES} ${PCL_KDTREE_LIBRARIES}
          ${PCL_SEARCH_LIBRARIES} yaml-cpp nanoflann::nanoflann)
tp_module(physics tp_terrain PkgConfig::ODE yaml-cpp ${urdfdom_LIBRARIES})
tp_module(planning tp_physics tp_traversability ${OMPL_LIBRARIES} nlohmann_json::nlohmann_json)

add_library(tracked_planner_core INTERFACE)
target_link_libraries(tracked_planner_core INTERFACE ${TP_MODULES})

# ---------------------------------------------------------------------------------------------
# ROS layer: translates between ROS and the core.
file(GLOB TP_ROS_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
add_library(tracked_planner_ros ${TP_ROS_SOURCES})
target_include_directories(tracked_planner_ros PUBLIC include ${CATKIN_DEVEL_PREFIX}/include)
target_include_directories(tracked_planner_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS}
  ${urdfdom_INCLUDE_DIRS})
target_compile_options(tracked_planner_ros PRIVATE ${TP_WARNINGS})
target_link_libraries(tracked_planner_ros tracked_planner_core ${catkin_LIBRARIES} ${urdfdom_LIBRARIES})
add_dependencies(tracked_planner_ros ${PROJECT_NAME}_generate_messages_cpp)

# ---------------------------------------------------------------------------------------------
# Entry points: main() only; subcommands live in src/cli, node classes in src/ros.
foreach(node tracked_planner_node map_publisher_node)
  add_executable(${node} src/nodes/${node}.cpp)
  target_compile_options(${node} PRIVATE ${TP_WARNINGS})
  target_link_libraries(${node} tracked_planner_ros)
endforeach()

file(GLOB TP_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(tracked_planner_cli src/tools/tracked_planner_cli.cpp ${TP_CLI_SOURCES})
target_include_directories(tracked_planner_cli PRIVATE src)
target_compile_definitions(tracked_planner_cli PRIVATE TP_SOURCE_DIR="${TP_REPO_DIR}")
target_compile_options(tracked_planner_cli PRIVATE ${TP_WARNINGS})
target_link_libraries(tracked_planner_cli tracked_planner_core CLI11::CLI11
                      nlohmann_json::nlohmann_json)

# ---------------------------------------------------------------------------------------------
# Tests: one gtest executable per core module (test/unit/NAME/*.cpp), rostests in test/ros.
if(CATKIN_ENABLE_TESTING)
  foreach(module common terrain traversability physics planning)
    file(GLOB test_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/unit/${module}/*.cpp)
    if(test_srcs AND TARGET tp_${module})
      catkin_add_gtest(test_${module} ${test_srcs} WORKING_DIRECTORY ${TP_REPO_DIR})
      target_compile_options(test_${module} PRIVATE ${TP_WARNINGS})
      target_compile_definitions(test_${module} PRIVATE
        TP_SOURCE_DIR="${TP_REPO_DIR}" TP_SHARED_DATA_DIR="${TP_SHARED_DATA_DIR}")
      target_link_libraries(test_${module} tp_${module} gtest_main)
    endif()
  endforeach()
  # ROS wiring without a master: message traits, wire round trips, generated Python modules.
  file(GLOB ros_test_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/ros/*_test.cpp)
  if(ros_test_srcs)
    catkin_add_gtest(test_ros_messages ${ros_test_srcs})
    target_compile_options(test_ros_messages PRIVATE ${TP_WARNINGS})
    target_compile_definitions(test_ros_messages PRIVATE
      TP_DEVEL_PYTHON_DIR="${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_PYTHON_DESTINATION}"
      TP_SOURCE_DIR="${TP_REPO_DIR}")
    target_link_libraries(test_ros_messages tracked_planner_ros gtest_main)
    add_dependencies(test_ros_messages tp_python_msg_bindings ${PROJECT_NAME}_generate_messages)
  endif()
  # The nodes under a rostest master: test/ros/NAME.test runs test/ros/NAME_rostest.cpp.
  find_package(rostest REQUIRED)
  file(GLOB rostest_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/ros/*_rostest.cpp)
  foreach(src ${rostest_srcs})
    get_filename_component(name ${src} NAME_WE)
    string(REGEX REPLACE "_rostest$" "" name ${name})
    add_rostest_gtest(rostest_${name} test/ros/${name}.test ${src})
    target_compile_options(rostest_${name} PRIVATE ${TP_WARNINGS})
    target_compile_definitions(rostest_${name} PRIVATE
      TP_SOURCE_DIR="${TP_REPO_DIR}" TP_SHARED_DATA_DIR="${TP_SHARED_DATA_DIR}")
    target_link_libraries(rostest_${name} tracked_planner_ros)
    add_dependencies(rostest_${name} tracked_planner_node map_publisher_node
                     tp_python_msg_bindings ${PROJECT_NAME}_generate_messages)
  endforeach()
  # The CLI is tested as users run it: a child process, its exit code and its streams.
  file(GLOB cli_test_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/cli/*.cpp)
  if(cli_test_srcs)
    # plan_json is also unit-tested in process, on hand-built plans.
    catkin_add_gtest(test_cli ${cli_test_srcs} src/cli/plan_json.cpp
      WORKING_DIRECTORY ${TP_REPO_DIR})
    target_include_directories(test_cli PRIVATE src)
    target_compile_options(test_cli PRIVATE ${TP_WARNINGS})
    target_compile_definitions(test_cli PRIVATE TP_CLI_PATH="$<TARGET_FILE:tracked_planner_cli>"
      TP_SHARED_DATA_DIR="${TP_SHARED_DATA_DIR}")
    target_link_libraries(test_cli tracked_planner_core nlohmann_json::nlohmann_json gtest_main)
    add_dependencies(test_cli tracked_planner_cli)
  endif()
endif()

# ---------------------------------------------------------------------------------------------
# Benchmarks (bench/NAME/*.cpp -> bench_NAME); built on demand by `make bench-*`.
foreach(bench physics heuristic planner map)
  file(GLOB bench_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/${bench}/*.cpp)
  if(bench_srcs AND benchmark_FOUND)
    add_executable(bench_${bench} EXCLUDE_FROM_ALL ${bench_srcs})
    target_compile_options(bench_${bench} PRIVATE ${TP_WARNINGS})
    target_compile_definitions(bench_${bench} PRIVATE
      TP_SOURCE_DIR="${TP_REPO_DIR}" TP_SHARED_DATA_DIR="${TP_SHARED_DATA_DIR}")
    target_link_libraries(bench_${bench} tracked_planner_core benchmark::benchmark
                          nlohmann_json::nlohmann_json)
  endif()
endforeach()
