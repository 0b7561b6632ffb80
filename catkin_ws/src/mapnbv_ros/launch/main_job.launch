<!-- Main job: a simulated team reconstructs the default object with MAP-NBV and the mission
     monitor writes a report to results_dir. Ends when every planner has stopped. -->
<launch>
  <arg name="config_dir" default="$(dirname)/../../../../config"/>
  <arg name="scene" default="$(arg config_dir)/default_scene.yaml"/>
  <arg name="num_robots" default="2"/>
  <arg name="motion_mode" default="fly"/>
  <arg name="seed" default="1"/>
  <arg name="object_size" default="20.0"/>
  <arg name="comm_range" default="0.0"/>
  <arg name="comm_loss" default="0.0"/>
  <arg name="comm_latency" default="0.0"/>
  <arg name="results_dir"/>
  <arg name="rviz" default="false"/>  <!-- true: rviz with a generated team configuration -->
  <arg name="robots" default="true"/>  <!-- false: base station only; robots on their own hosts -->
  <arg name="lost_timeout" default="0.0"/>
  <arg name="team_key" default=""/>  <!-- signed team messages: key file (empty: ~/.ros/mapnbv_team.key, created if missing) -->
  <arg name="roster" default="$(eval str(list(range(int(arg('num_robots'))))))"/>  <!-- team IDs -->
  <arg name="profile" default=""/>  <!-- paper: the paper exactly (config/profiles/paper); empty: the defaults -->  <!-- s of silence before a robot counts as lost (0: neighbour_timeout) -->
  <include file="$(dirname)/sim_team.launch" pass_all_args="true"/>
  <node pkg="mapnbv_ros" type="mission_monitor" name="mission_monitor" output="screen" required="true">
    <rosparam command="load" file="$(arg config_dir)/mission.yaml"/>
    <param name="num_robots" value="$(arg num_robots)"/>
    <param name="results_dir" value="$(arg results_dir)"/>
    <param name="planner_config" value="$(arg config_dir)/planner.yaml"/>
    <param name="lost_timeout" value="$(arg lost_timeout)"/>
  </node>
</launch>
