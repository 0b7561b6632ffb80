<!-- One real robot: robot.launch (perception, fusion, prediction, planner) plus the robot
     interface nodelet in the same manager, between a flight stack and a streaming depth camera.
     Remap your drivers' topics with the args; the topic API is in the README ("Topic API").
     Start one per robot, each on its own machine (launch_scripts/robot_host.sh does the
     networking part; real_robot:=true there). -->
<launch>
  <arg name="id"/>
  <arg name="object_size" default="20.0"/>
  <arg name="config_dir" default="$(dirname)/../../../../config"/>
  <arg name="model_path" default="$(dirname)/../../../../models_onnx/completion.onnx"/>
  <arg name="results_dir" default=""/>
  <arg name="state_dir" default=""/>
  <arg name="profile" default=""/>  <!-- e.g. paper (config/profiles/<profile>); empty: the defaults -->
  <arg name="team_key" default=""/>  <!-- the team key file, mode 0600 (mapnbv_team_key create); empty: ~/.ros/mapnbv_team.key -->
  <arg name="roster" default="[]"/>  <!-- the team's robot IDs, e.g. "[0, 1, 2]" -->
  <arg name="create_team_key" default="false"/>  <!-- a real team's key is provisioned, not made up here -->
  <arg name="depth_topic" default="/camera/depth/image_rect_raw"/>   <!-- 16UC1 mm or 32FC1 m -->
  <arg name="camera_info_topic" default="/camera/depth/camera_info"/>
  <arg name="mask_topic" default="/camera/mask"/>                    <!-- mono8, with use_mask -->
  <arg name="odometry_topic" default="/odometry"/>                  <!-- nav_msgs/Odometry, world frame -->
  <arg name="flight_path_topic" default="flight/path"/>              <!-- to the flight stack -->
  <arg name="flight_goal_topic" default="flight/goal"/>
  <!-- true: the camera is on a pitch gimbal that follows flight/gimbal_pitch, with the gimbal in
       the camera's tf chain: the planner may plan pitched views (the default pitched_cap).
       false: a fixed camera along the body's x axis, so only yaw-only views can be flown: the
       planner plans on the paper's rings (candidates type paper), whatever the profile says. -->
  <arg name="gimbal" default="false"/>
  <include file="$(dirname)/robot.launch">
    <arg name="id" value="$(arg id)"/>
    <arg name="object_size" value="$(arg object_size)"/>
    <arg name="motion_mode" value="fly"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
    <arg name="profile" value="$(arg profile)"/>
    <arg name="model_path" value="$(arg model_path)"/>
    <arg name="results_dir" value="$(arg results_dir)"/>
    <arg name="state_dir" value="$(arg state_dir)"/>
    <arg name="team_key" value="$(arg team_key)"/>
    <arg name="roster" value="$(arg roster)"/>
    <arg name="create_team_key" value="$(arg create_team_key)"/>
  </include>
  <!-- After the include: overrides the planner.yaml (and profile) loaded there. -->
  <param unless="$(arg gimbal)" name="robot_$(arg id)/planner/planner/candidates/type" value="paper"/>
  <group ns="robot_$(arg id)">
    <node pkg="nodelet" type="nodelet" name="robot_interface" args="load mapnbv_ros/RobotInterface manager" output="screen">
      <rosparam command="load" file="$(arg config_dir)/robot_interface.yaml"/>
      <param name="robot_id" value="$(arg id)"/>
      <remap from="camera_in/depth/image_raw" to="$(arg depth_topic)"/>
      <remap from="camera_in/depth/camera_info" to="$(arg camera_info_topic)"/>
      <remap from="camera_in/label/image_raw" to="$(arg mask_topic)"/>
      <remap from="odometry" to="$(arg odometry_topic)"/>
      <remap from="flight/path" to="$(arg flight_path_topic)"/>
      <remap from="flight/goal" to="$(arg flight_goal_topic)"/>
    </node>
  </group>
</launch>
