<!-- The whole loop in simulation: sim + mapper + explorer (lockstep), RViz optional, a bag optional.
     roslaunch coexplore sim.launch env:=maze seed:=1 ugvs:=1 uavs:=1 [config:=FILE] [rviz:=true] [bag:=FILE] [out:=DIR] -->
<launch>
  <arg name="env" default="maze"/>
  <arg name="seed" default="1"/>
  <arg name="map" default=""/>
  <arg name="map_resolution" default="0"/>
  <arg name="config" default=""/>
  <arg name="mode" default="collab"/>
  <arg name="ugvs" default="1"/>
  <arg name="uavs" default="1"/>
  <arg name="ugv_names" default=""/>
  <arg name="uav_names" default=""/>
  <arg name="time_limit" default="0"/>
  <arg name="lockstep" default="true"/>
  <arg name="out" default=""/>
  <arg name="rviz" default="false"/>
  <arg name="bag" default=""/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="coexplore" type="coexplore_sim" name="coexplore_sim" output="screen" required="true">
    <param name="env" value="$(arg env)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="map" value="$(arg map)"/>
    <param name="map_resolution" value="$(arg map_resolution)"/>
    <param name="config" value="$(arg config)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="ugvs" value="$(arg ugvs)"/>
    <param name="uavs" value="$(arg uavs)"/>
    <param name="ugv_names" value="$(arg ugv_names)"/>
    <param name="uav_names" value="$(arg uav_names)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="out" value="$(arg out)"/>
  </node>
  <node pkg="coexplore" type="coexplore_mapper" name="coexplore_mapper" output="screen">
    <param name="env" value="$(arg env)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="map" value="$(arg map)"/>
    <param name="map_resolution" value="$(arg map_resolution)"/>
    <param name="config" value="$(arg config)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="ugvs" value="$(arg ugvs)"/>
    <param name="uavs" value="$(arg uavs)"/>
    <param name="ugv_names" value="$(arg ugv_names)"/>
    <param name="uav_names" value="$(arg uav_names)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </node>
  <node pkg="coexplore" type="coexplore_explorer" name="coexplore_explorer" output="screen">
    <param name="env" value="$(arg env)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="map" value="$(arg map)"/>
    <param name="map_resolution" value="$(arg map_resolution)"/>
    <param name="config" value="$(arg config)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="ugvs" value="$(arg ugvs)"/>
    <param name="uavs" value="$(arg uavs)"/>
    <param name="ugv_names" value="$(arg ugv_names)"/>
    <param name="uav_names" value="$(arg uav_names)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find coexplore)/rviz/coexplore.rviz"/>
  <node unless="$(eval bag == '')" pkg="rosbag" type="record" name="record" args="-O $(arg bag) /map /map_heights /tf /clock /coexplore/frontiers /coexplore/progress /coexplore/collisions -e '/(ugv|uav)[0-9]*/.*'"/>
</launch>
