<!-- Robots id .. num_robots-1 (recursive include: roslaunch has no loops). rviz:=true opens rviz
     with a configuration generated for num_robots (scene: the simulator YAML, for the camera). -->
<launch>
  <arg name="num_robots"/>
  <arg name="id" default="0"/>
  <arg name="object_size" default="20.0"/>
  <arg name="motion_mode" default="fly"/>
  <arg name="planner" default="true"/>
  <arg name="results_dir" default=""/>
  <arg name="config_dir" default="$(dirname)/../../../../config"/>
  <arg name="rviz" default="false"/>
  <arg name="scene" default=""/>
  <arg name="profile" default=""/>
  <arg name="team_key" default=""/>  <!-- robot.launch: signed team messages -->
  <arg name="create_team_key" default="true"/>
  <arg name="roster" default="$(eval str(list(range(int(arg('num_robots'))))))"/>
  <node if="$(eval arg('rviz') and arg('id') == 0)" pkg="mapnbv_ros" type="rviz_launcher.py" name="rviz"
        output="screen" args="--robots $(arg num_robots) --object-size $(arg object_size) --scene '$(arg scene)'"/>
  <include file="$(dirname)/robot.launch">
    <arg name="id" value="$(arg id)"/>
    <arg name="object_size" value="$(arg object_size)"/>
    <arg name="motion_mode" value="$(arg motion_mode)"/>
    <arg name="planner" value="$(arg planner)"/>
    <arg name="results_dir" value="$(arg results_dir)"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="profile" value="$(arg profile)"/>
    <arg name="team_key" value="$(arg team_key)"/>
    <arg name="create_team_key" value="$(arg create_team_key)"/>
    <arg name="roster" value="$(arg roster)"/>
  </include>
  <include file="$(dirname)/team.launch" if="$(eval arg('id') + 1 &lt; arg('num_robots'))">
    <arg name="num_robots" value="$(arg num_robots)"/>
    <arg name="id" value="$(eval arg('id') + 1)"/>
    <arg name="object_size" value="$(arg object_size)"/>
    <arg name="motion_mode" value="$(arg motion_mode)"/>
    <arg name="planner" value="$(arg planner)"/>
    <arg name="results_dir" value="$(arg results_dir)"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="profile" value="$(arg profile)"/>
    <arg name="team_key" value="$(arg team_key)"/>
    <arg name="create_team_key" value="$(arg create_team_key)"/>
    <arg name="roster" value="$(arg roster)"/>
  </include>
</launch>
