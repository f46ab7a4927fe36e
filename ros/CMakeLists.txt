# The ROS 1 nodes and `coexplore run --bag`: built when Debian's ROS 1 packages are present
# (scripts/setup.sh installs them). The ROS 1 message headers do not compile as C++20 (they use
# std::allocator<void>::rebind), so these targets are C++17 and include only the core's
# C++17-clean headers; the core itself stays free of ROS.
find_library(COEX_ROSBAG_LIB rosbag REQUIRED)
find_library(COEX_ROSBAG_STORAGE_LIB rosbag_storage REQUIRED)
find_library(COEX_ROSLZ4_LIB roslz4 REQUIRED)
find_library(COEX_CLASS_LOADER_LIB class_loader REQUIRED)
find_library(COEX_CONSOLE_BRIDGE_LIB console_bridge REQUIRED)
# Debian's rosbag_storage.pc names a pluginlib.pc that Debian does not ship: the include
# folders that rosbag/bag.h needs, by hand.
set(COEX_ROSBAG_INCLUDES /usr/include/pluginlib /usr/include/class_loader /usr/include/rcpputils /usr/include/rcutils /usr/include/ament_index_cpp)

# The package folder roslaunch finds (ROS_PACKAGE_PATH=<build>/ros): package.xml, the nodes,
# the launch files and the RViz configuration.
set(COEX_ROS_PKG ${CMAKE_BINARY_DIR}/ros/coexplore)
configure_file(package.xml ${COEX_ROS_PKG}/package.xml COPYONLY)
file(GLOB COEX_LAUNCH CONFIGURE_DEPENDS launch/*.launch)
foreach(f ${COEX_LAUNCH})
  get_filename_component(n ${f} NAME)
  configure_file(${f} ${COEX_ROS_PKG}/launch/${n} COPYONLY)
endforeach()
configure_file(rviz/coexplore.rviz ${COEX_ROS_PKG}/rviz/coexplore.rviz COPYONLY)
file(WRITE ${CMAKE_BINARY_DIR}/ros/setup.sh "# source this file: roslaunch then finds the coexplore package\nexport ROS_PACKAGE_PATH=${CMAKE_BINARY_DIR}/ros\${ROS_PACKAGE_PATH:+:\$ROS_PACKAGE_PATH}\n")

add_library(coexplore_ros STATIC
  src/coexplore_ros/conversions.cpp src/coexplore_ros/explorer_core.cpp src/coexplore_ros/node_params.cpp src/coexplore_ros/run_bag.cpp)
set_target_properties(coexplore_ros PROPERTIES CXX_STANDARD 17)
target_include_directories(coexplore_ros PUBLIC src)
target_include_directories(coexplore_ros SYSTEM PRIVATE ${COEX_ROSBAG_INCLUDES})
target_include_directories(coexplore_ros SYSTEM PUBLIC ${ROS_INCLUDE_DIRS})
target_compile_options(coexplore_ros PRIVATE ${COEX_WARNINGS})
target_link_libraries(coexplore_ros PUBLIC coexplore_core PkgConfig::ROS ${COEX_ROSBAG_LIB} ${COEX_ROSBAG_STORAGE_LIB} ${COEX_ROSLZ4_LIB}
                      ${COEX_CLASS_LOADER_LIB} ${COEX_CONSOLE_BRIDGE_LIB})

foreach(node sim mapper explorer)
  add_executable(coexplore_${node} nodes/${node}_node.cpp)
  set_target_properties(coexplore_${node} PROPERTIES CXX_STANDARD 17 RUNTIME_OUTPUT_DIRECTORY ${COEX_ROS_PKG}/lib)
  target_compile_options(coexplore_${node} PRIVATE ${COEX_WARNINGS})
  target_link_libraries(coexplore_${node} PRIVATE coexplore_ros)
endforeach()

if(COEXPLORE_BUILD_TESTS)
  file(GLOB COEX_ROS_TEST_SOURCES CONFIGURE_DEPENDS test/*_test.cpp)
  add_executable(coexplore_ros_tests ${COEX_ROS_TEST_SOURCES})
  set_target_properties(coexplore_ros_tests PROPERTIES CXX_STANDARD 17)
  target_compile_options(coexplore_ros_tests PRIVATE ${COEX_WARNINGS})
  target_include_directories(coexplore_ros_tests SYSTEM PRIVATE ${COEX_ROSBAG_INCLUDES})
  target_compile_definitions(coexplore_ros_tests PRIVATE COEX_CLI_PATH="$<TARGET_FILE:coexplore>")
  target_link_libraries(coexplore_ros_tests PRIVATE coexplore_ros GTest::gtest GTest::gtest_main)
  add_dependencies(coexplore_ros_tests coexplore)
  gtest_discover_tests(coexplore_ros_tests DISCOVERY_TIMEOUT 60)
  # The closed loop over a real roscore on a free loopback port (sim + mapper + explorer in
  # lockstep) against `coexplore run` with the same seed.
  add_test(NAME Ros.ClosedLoopMatchesRun
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/closed_loop.sh --build ${CMAKE_BINARY_DIR} --out ${CMAKE_BINARY_DIR}/ros-loop)
  set_tests_properties(Ros.ClosedLoopMatchesRun PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
endif()
