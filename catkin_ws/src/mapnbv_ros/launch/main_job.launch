<!-- Main job: a simulated team reconstructs the default object from a fixed ring of views and
     writes a report to results_dir. Ends when the mission ends. -->
<launch>
  <arg name="config_dir" default="$(dirname)/../../../../config"/>
  <arg name="scene" default="$(arg config_dir)/default_scene.yaml"/>
  <arg name="num_robots" default="2"/>
  <arg name="motion_mode" default="fly"/>
  <arg name="seed" default="1"/>
  <arg name="object_size" default="20.0"/>
  <arg name="results_dir"/>
  <include file="$(dirname)/sim_team.launch" pass_all_args="true"/>
  <node pkg="mapnbv_ros" type="ring_mission" name="ring_mission" output="screen" required="true">
    <rosparam command="load" file="$(arg config_dir)/main_job.yaml"/>
    <param name="num_robots" value="$(arg num_robots)"/>
    <param name="motion_mode" value="$(arg motion_mode)"/>
    <param name="results_dir" value="$(arg results_dir)"/>
  </node>
</launch>
