<!-- A simulated team: the simulator (all robots) plus per-robot perception, on simulated time. -->
<launch>
  <arg name="config_dir" default="$(dirname)/../../../../config"/>
  <arg name="scene" default="$(arg config_dir)/default_scene.yaml"/>
  <arg name="num_robots" default="2"/>
  <arg name="motion_mode" default="fly"/>
  <arg name="seed" default="1"/>
  <arg name="object_size" default="20.0"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="mapnbv_ros" type="simulator_node" name="simulator" output="screen" required="true">
    <param name="config_file" value="$(arg scene)"/>
    <param name="num_robots" value="$(arg num_robots)"/>
    <param name="motion_mode" value="$(arg motion_mode)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
  <include file="$(dirname)/team_perception.launch">
    <arg name="num_robots" value="$(arg num_robots)"/>
    <arg name="object_size" value="$(arg object_size)"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
  </include>
</launch>
