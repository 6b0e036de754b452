# Core and control alone, with plain CMake: no catkin and no ROS package is
# looked for, so that they stay usable without ROS. scripts/run_tests.sh
# builds this in a fresh folder and runs the gtests:
#   cmake -S cmake/libraries -B BUILD_DIR && cmake --build BUILD_DIR -j2
#   ctest --test-dir BUILD_DIR
# and scripts/check_layers.py BUILD_DIR then checks that no ROS header or
# library got in.
cmake_minimum_required(VERSION 3.16)
project(quadrotor_sim_libraries CXX)

# Shared libraries as in the catkin build, so that each one's own links can
# be checked.
set(BUILD_SHARED_LIBS ON)
# Every library a target links is recorded in it (a NEEDED entry), used or
# not, for scripts/check_layers.py to read: the toolchain may default to
# --as-needed, which would hide a ROS library linked but not yet used.
add_link_options(LINKER:--no-as-needed)
# scripts/check_layers.py preprocesses every file again with these commands.
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(${CMAKE_CURRENT_LIST_DIR}/../quadrotor_sim_libraries.cmake)
qs_add_library_targets()
# The identification tool without ROS: CSV logs only (the catkin build adds bags).
add_executable(quadrotor_sim_identify ${QS_ROOT}/src/tools/identify_main.cpp)
target_link_libraries(quadrotor_sim_identify quadrotor_sim_identification)

# quadrotor_sim.core, for scripts/check_layers.py to check (the catkin build
# is the one that installs it in the Python package).
qs_add_python_module(${CMAKE_BINARY_DIR}/python/quadrotor_sim /usr/bin/python3)

find_package(GTest REQUIRED)
include(GoogleTest)
enable_testing()
# Each gtest case is one ctest test, named <target>.<Suite>.<Case>.
foreach(path ${QS_LIBRARY_TESTS})
  qs_library_test_name(${path} name)
  add_executable(${name} ${path})
  target_link_libraries(${name} GTest::gtest_main)
  qs_library_test_setup(${name})
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60)
endforeach()
