<?xml version="1.0"?>
<!-- Lets roslaunch find coexplore's nodes in <build>/ros/coexplore (source <build>/ros/setup.sh).
     Built by CMake, not catkin. -->
<package format="2">
  <name>coexplore</name>
  <version>0.1.0</version>
  <description>Collaborative aerial-ground exploration: simulator, mapper and explorer nodes.</description>
  <maintainer email="coexplore@example.org">coexplore</maintainer>
  <license>unspecified</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>tf2_ros</depend>
</package>
