<!-- On robots: mapper + explorer, no simulator. The robots publish /NAME/scan (UGVs, with tf
     map -> NAME/base_link), /NAME/camera/points (UAVs, in the map frame) and /NAME/odom, and
     follow /NAME/trajectory.
     roslaunch coexplore robot.launch width:=400 height:=400 resolution:=0.1 ugvs:=1 uavs:=1 [config:=FILE]
     (the explorer takes the world's name for the configuration's per-world values from env:=) -->
<launch>
  <arg name="width"/>
  <arg name="height"/>
  <arg name="resolution" default="0.1"/>
  <arg name="origin_x" default="0"/>
  <arg name="origin_y" default="0"/>
  <arg name="config" default=""/>
  <arg name="mode" default="collab"/>
  <arg name="ugvs" default="1"/>
  <arg name="uavs" default="1"/>
  <arg name="ugv_names" default=""/>
  <arg name="uav_names" default=""/>
  <arg name="rviz" default="false"/>
  <arg name="slam_map" default=""/>  <!-- e.g. /slam/map: the UGVs' 2D map from gmapping or cartographer -->
  <node pkg="coexplore" type="coexplore_mapper" name="coexplore_mapper" output="screen">
    <param name="width" value="$(arg width)"/>
    <param name="height" value="$(arg height)"/>
    <param name="resolution" value="$(arg resolution)"/>
    <param name="origin_x" value="$(arg origin_x)"/>
    <param name="origin_y" value="$(arg origin_y)"/>
    <param name="config" value="$(arg config)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="ugvs" value="$(arg ugvs)"/>
    <param name="uavs" value="$(arg uavs)"/>
    <param name="ugv_names" value="$(arg ugv_names)"/>
    <param name="uav_names" value="$(arg uav_names)"/>
    <param name="lockstep" value="false"/>
    <param name="slam_map" value="$(arg slam_map)"/>
  </node>
  <node pkg="coexplore" type="coexplore_explorer" name="coexplore_explorer" output="screen">
    <param name="config" value="$(arg config)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="ugvs" value="$(arg ugvs)"/>
    <param name="uavs" value="$(arg uavs)"/>
    <param name="ugv_names" value="$(arg ugv_names)"/>
    <param name="uav_names" value="$(arg uav_names)"/>
    <param name="lockstep" value="false"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find coexplore)/rviz/coexplore.rviz"/>
</launch>
