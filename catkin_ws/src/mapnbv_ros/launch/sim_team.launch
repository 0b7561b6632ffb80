<!-- A simulated team on simulated time: the simulator (all robots), the communication relay,
     and per robot perception, prediction and (planner:=true) the MAP-NBV planner; rviz:=true
     opens rviz with a configuration generated for the team (scripts/rviz_launcher.py).
     robots:=false starts only the simulator and the relay (the base station), for robots that
     run on their own hosts (launch_scripts/robot_host.sh). -->
<launch>
  <arg name="config_dir" default="$(dirname)/../../../../config"/>
  <arg name="scene" default="$(arg config_dir)/default_scene.yaml"/>
  <arg name="num_robots" default="2"/>
  <arg name="motion_mode" default="fly"/>
  <arg name="seed" default="1"/>
  <arg name="object_size" default="20.0"/>
  <arg name="planner" default="true"/>
  <arg name="comm_range" default="0.0"/>
  <arg name="comm_loss" default="0.0"/>
  <arg name="comm_latency" default="0.0"/>
  <arg name="results_dir" default=""/>
  <arg name="rviz" default="false"/>
  <arg name="robots" default="true"/>
  <arg name="team_key" default=""/>  <!-- signed team messages: key file (empty: ~/.ros/mapnbv_team.key, created if missing) -->
  <arg name="roster" default="$(eval str(list(range(int(arg('num_robots'))))))"/>  <!-- team IDs -->
  <arg name="profile" default=""/>  <!-- e.g. paper: config/profiles/<profile>/ over the planner and prediction YAML -->
  <param name="/use_sim_time" value="true"/>
  <node pkg="mapnbv_ros" type="simulator_node" name="simulator" output="screen" required="true">
    <param name="config_file" value="$(arg scene)"/>
    <param name="num_robots" value="$(arg num_robots)"/>
    <param name="motion_mode" value="$(arg motion_mode)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
  <node pkg="mapnbv_ros" type="communication_relay" name="relay" output="screen" required="true">
    <rosparam command="load" file="$(arg config_dir)/relay.yaml"/>
    <param name="num_robots" value="$(arg num_robots)"/>
    <param name="range" value="$(arg comm_range)"/>
    <param name="loss" value="$(arg comm_loss)"/>
    <param name="latency" value="$(arg comm_latency)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
  <include if="$(arg robots)" file="$(dirname)/team.launch">
    <arg name="num_robots" value="$(arg num_robots)"/>
    <arg name="object_size" value="$(arg object_size)"/>
    <arg name="motion_mode" value="$(arg motion_mode)"/>
    <arg name="planner" value="$(arg planner)"/>
    <arg name="results_dir" value="$(arg results_dir)"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="scene" value="$(arg scene)"/>
    <arg name="profile" value="$(arg profile)"/>
    <arg name="team_key" value="$(arg team_key)"/>
    <arg name="roster" value="$(arg roster)"/>
  </include>
</launch>
