cmake_minimum_required(VERSION 3.16)
project(quadrotor_sim)

# catkin leaves the build type empty, which means unoptimised code. The
# simulator is meant to run thousands of flights: default to Release.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (default Release)" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(catkin REQUIRED COMPONENTS
  dynamic_reconfigure
  geometry_msgs
  message_generation
  nav_msgs
  nodelet
  pluginlib
  rosgraph_msgs
  roscpp
  roslib
  sensor_msgs
  std_msgs
  std_srvs
  tf2_ros
  visualization_msgs
)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_python_setup()

add_message_files(FILES
  RotorSpeeds.msg
  SimulatorStatus.msg
  # wire-identical to mav_msgs (RotorS), which quadrotor_sim does not depend on
  Actuators.msg
  AttitudeThrust.msg
  RateThrust.msg
  RollPitchYawrateThrust.msg
)
add_service_files(FILES
  ApplyWrench.srv
  SetPose.srv
  SetRotorEfficiency.srv
)
generate_messages(DEPENDENCIES geometry_msgs std_msgs)
generate_dynamic_reconfigure_options(cfg/Controller.cfg)
# Controller.cfg reads the table of controller keys and the shipped values.
add_custom_command(OUTPUT ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_INCLUDE_DESTINATION}/ControllerConfig.h APPEND
  DEPENDS include/quadrotor_sim/control/controller_keys.def config/controller.yaml)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES quadrotor_sim_core quadrotor_sim_control
  CATKIN_DEPENDS dynamic_reconfigure geometry_msgs message_runtime nav_msgs nodelet roscpp sensor_msgs std_msgs std_srvs tf2_ros visualization_msgs
  DEPENDS EIGEN3
)

# ---------------------------------------------------------------------------
# Core: the physics, with no ROS in it (Eigen and yaml-cpp only).
add_library(quadrotor_sim_core
  src/core/attitude.cpp
  src/core/frames.cpp
  src/core/airframe.cpp
  src/core/allocation.cpp
  src/core/model.cpp
  src/core/imu.cpp
  src/core/collisions.cpp
  src/core/vehicle.cpp
  src/core/vehicle_list.cpp
  src/core/world.cpp
)
target_include_directories(quadrotor_sim_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>
  ${EIGEN3_INCLUDE_DIRS}
)
target_link_libraries(quadrotor_sim_core PUBLIC yaml-cpp)
target_compile_options(quadrotor_sim_core PRIVATE -Wall -Wextra)

# Control law, beside the core and as free of ROS.
add_library(quadrotor_sim_control
  src/control/controller_params.cpp
  src/control/stages.cpp
  src/control/cascade.cpp
  src/control/flight_params.cpp
  src/control/flight_manager.cpp
)
target_link_libraries(quadrotor_sim_control PUBLIC quadrotor_sim_core)
target_compile_options(quadrotor_sim_control PRIVATE -Wall -Wextra)

# Offline runner: no ROS master needed.
add_executable(quadrotor_sim_offline src/tools/offline_runner_main.cpp)
target_link_libraries(quadrotor_sim_offline quadrotor_sim_control)

# ---------------------------------------------------------------------------
# Nodes: thin ROS glue over the core.
# Strict private parameters, shared by the nodes.
add_library(quadrotor_sim_params src/nodes/param_reader.cpp)
target_include_directories(quadrotor_sim_params PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(quadrotor_sim_params quadrotor_sim_core ${catkin_LIBRARIES})
target_compile_options(quadrotor_sim_params PRIVATE -Wall -Wextra)

add_library(quadrotor_sim_nodes
  src/nodes/vehicle_interface.cpp
  src/nodes/simulator_node.cpp
)
target_include_directories(quadrotor_sim_nodes PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(quadrotor_sim_nodes quadrotor_sim_core quadrotor_sim_params ${catkin_LIBRARIES})
add_dependencies(quadrotor_sim_nodes ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
target_compile_options(quadrotor_sim_nodes PRIVATE -Wall -Wextra)

add_executable(simulator_node src/nodes/simulator_main.cpp)
target_link_libraries(simulator_node quadrotor_sim_nodes)

add_library(quadrotor_sim_controller_node src/nodes/controller_node.cpp src/nodes/gain_config.cpp)
target_include_directories(quadrotor_sim_controller_node PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(quadrotor_sim_controller_node quadrotor_sim_control quadrotor_sim_params ${catkin_LIBRARIES})
add_dependencies(quadrotor_sim_controller_node ${PROJECT_NAME}_gencfg
  ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
target_compile_options(quadrotor_sim_controller_node PRIVATE -Wall -Wextra)
add_executable(controller_node src/nodes/controller_main.cpp)
target_link_libraries(controller_node quadrotor_sim_controller_node)

add_library(quadrotor_sim_nodelets src/nodes/nodelets.cpp)
target_link_libraries(quadrotor_sim_nodelets quadrotor_sim_nodes quadrotor_sim_controller_node ${catkin_LIBRARIES})

add_executable(visualizer_node src/nodes/visualizer_node.cpp)
target_include_directories(visualizer_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(visualizer_node quadrotor_sim_core quadrotor_sim_params ${catkin_LIBRARIES})
add_dependencies(visualizer_node ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})

# Core benchmark (prints figures; not a test).
add_executable(quadrotor_sim_bench bench/core_bench.cpp)
target_link_libraries(quadrotor_sim_bench quadrotor_sim_core)

# ROS-level benchmark probes (bench/run_benchmarks.sh drives them).
foreach(probe closed_loop_probe transport_pingpong)
  add_executable(${probe} bench/${probe}.cpp)
  target_include_directories(${probe} PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(${probe} ${catkin_LIBRARIES})
  add_dependencies(${probe} ${${PROJECT_NAME}_EXPORTED_TARGETS})
endforeach()

# ---------------------------------------------------------------------------
# Install: everything runs from the install space as from devel.
install(TARGETS quadrotor_sim_core quadrotor_sim_control quadrotor_sim_params quadrotor_sim_nodes quadrotor_sim_controller_node
  quadrotor_sim_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS quadrotor_sim_offline quadrotor_sim_bench simulator_node controller_node visualizer_node
  closed_loop_probe transport_pingpong
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/quadrotor_sim/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
install(DIRECTORY config launch rviz
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
)
catkin_install_python(PROGRAMS
  scripts/demo_mission.py
  scripts/plot_flight.py
  scripts/reproduce_seed001.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

# ---------------------------------------------------------------------------
# Tests
if(CATKIN_ENABLE_TESTING)
  set(QS_TEST_DEFS
    QS_AIRFRAME_DIR="${PROJECT_SOURCE_DIR}/config/airframes"
    QS_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
  )
  foreach(t attitude airframe allocation model integrator imu collisions world)
    catkin_add_gtest(test_core_${t} test/core/test_${t}.cpp)
    target_link_libraries(test_core_${t} quadrotor_sim_core gtest_main)
    target_compile_definitions(test_core_${t} PRIVATE ${QS_TEST_DEFS})
  endforeach()
  catkin_add_gtest(test_config_walk test/core/test_config_walk.cpp)
  target_link_libraries(test_config_walk quadrotor_sim_control gtest_main)
  catkin_add_gtest(test_control test/control/test_controller.cpp)
  target_link_libraries(test_control quadrotor_sim_control gtest_main)
  target_compile_definitions(test_control PRIVATE ${QS_TEST_DEFS})
  foreach(t stages flight_manager)
    catkin_add_gtest(test_control_${t} test/control/test_${t}.cpp)
    target_link_libraries(test_control_${t} quadrotor_sim_control gtest_main)
    target_compile_definitions(test_control_${t} PRIVATE ${QS_TEST_DEFS})
  endforeach()
  catkin_add_gtest(test_gain_config test/nodes/test_gain_config.cpp)
  target_link_libraries(test_gain_config quadrotor_sim_controller_node gtest_main)
  target_compile_definitions(test_gain_config PRIVATE ${QS_TEST_DEFS})
  catkin_add_gtest(test_offline_runner test/core/test_offline_runner.cpp)
  target_link_libraries(test_offline_runner quadrotor_sim_core gtest_main)
  target_compile_definitions(test_offline_runner PRIVATE ${QS_TEST_DEFS}
    QS_OFFLINE_RUNNER="$<TARGET_FILE:quadrotor_sim_offline>")
  add_dependencies(test_offline_runner quadrotor_sim_offline)

  find_package(rostest REQUIRED)
  # The set-up scripts' package list brings every module and program used.
  add_rostest(test/packaging/dependencies.test)
  foreach(t basics lockstep timeout processes swarm rotors)
    add_rostest(test/simulator/sim_${t}.test DEPENDENCIES simulator_node)
  endforeach()
  foreach(t flight takeoff_airframes demo gains)
    add_rostest(test/controller/${t}.test DEPENDENCIES simulator_node controller_node)
  endforeach()
  add_rostest(test/rviz/rviz.test DEPENDENCIES simulator_node controller_node visualizer_node)
  add_rostest(test/faults/faults.test DEPENDENCIES simulator_node controller_node)
  add_rostest(test/nodes/strict_params.test DEPENDENCIES simulator_node controller_node)
  add_rostest(test/integration/offline_equals_lockstep.test
    DEPENDENCIES simulator_node controller_node quadrotor_sim_offline)
  add_executable(fuzz_commands test/faults/fuzz_commands.cpp)
  target_include_directories(fuzz_commands PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(fuzz_commands ${catkin_LIBRARIES})
  add_dependencies(fuzz_commands ${${PROJECT_NAME}_EXPORTED_TARGETS})
  add_dependencies(tests fuzz_commands)
  add_rostest(test/faults/fuzz.test DEPENDENCIES simulator_node fuzz_commands)
endif()
