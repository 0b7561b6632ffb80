<!-- One robot: a nodelet manager robot_<id>/manager with depth segmentation, fusion, prediction
     and (optionally) the MAP-NBV planner. Robot-to-robot traffic goes through outbox/<channel>
     and inbox/<channel> (the relay in simulation; remap them onto real radio topics). -->
<launch>
  <arg name="id"/>
  <arg name="object_size" default="20.0"/>
  <arg name="motion_mode" default="fly"/>
  <arg name="planner" default="true"/>
  <arg name="config_dir" default="$(dirname)/../../../../config"/>
  <arg name="model_path" default="$(dirname)/../../../../models_onnx/completion.onnx"/>
  <arg name="results_dir" default=""/>
  <!-- Kept on disk so that a restarted robot resumes (fused observations, capture counter,
       planner round) instead of starting from nothing; empty: nothing kept. -->
  <arg name="state_dir" default=""/>
  <!-- A profile of the config (config/profiles/<profile>/planner.yaml and prediction.yaml merged
       over the defaults, e.g. paper: the paper exactly); empty: the defaults. -->
  <arg name="profile" default=""/>
  <!-- Signed team messages (config/security.yaml): the team key file (mode 0600; empty:
       ~/.ros/mapnbv_team.key), whether to create it when missing (simulated robots; real_robot.launch
       does not by default), and the team's
       robot IDs (e.g. "[0, 1, 2]"; "[]": anyone). -->
  <arg name="team_key" default=""/>
  <arg name="create_team_key" default="true"/>
  <arg name="roster" default="[]"/>
  <arg name="team_key_path" value="$(eval arg('team_key') or env('HOME') + '/.ros/mapnbv_team.key')"/>
  <group ns="robot_$(arg id)">
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen"/>
    <node pkg="nodelet" type="nodelet" name="depth_segmentation" args="load mapnbv_ros/DepthSegmentation manager" output="screen">
      <rosparam command="load" file="$(arg config_dir)/segmentation.yaml"/>
      <param name="robot_id" value="$(arg id)"/>
      <param name="state_dir" value="$(arg state_dir)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="fusion" args="load mapnbv_ros/Fusion manager" output="screen">
      <rosparam command="load" file="$(arg config_dir)/fusion.yaml"/>
      <rosparam command="load" file="$(arg config_dir)/security.yaml" ns="security"/>
      <param name="security/key_file" value="$(arg team_key_path)"/>
      <param name="security/create_key" value="$(arg create_team_key)"/>
      <rosparam param="security/roster" subst_value="true">$(arg roster)</rosparam>
      <param name="robot_id" value="$(arg id)"/>
      <param name="object_size" value="$(arg object_size)"/>
      <param name="state_dir" value="$(arg state_dir)"/>
      <remap from="observation_out" to="outbox/observations"/>
      <remap from="neighbour_observations" to="inbox/observations"/>
      <remap from="digest_out" to="outbox/digests"/>
      <remap from="neighbour_digests" to="inbox/digests"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="prediction" args="load mapnbv_ros/Prediction manager" output="screen">
      <rosparam command="load" file="$(arg config_dir)/prediction.yaml"/>
      <rosparam if="$(eval profile != '')" command="load" file="$(arg config_dir)/profiles/$(arg profile)/prediction.yaml"/>
      <param name="model_path" value="$(arg model_path)"/>
      <param name="object_size" value="$(arg object_size)"/>
    </node>
    <node if="$(arg planner)" pkg="nodelet" type="nodelet" name="planner" args="load mapnbv_ros/Planner manager" output="screen">
      <rosparam command="load" file="$(arg config_dir)/planner.yaml"/>
      <rosparam if="$(eval profile != '')" command="load" file="$(arg config_dir)/profiles/$(arg profile)/planner.yaml"/>
      <rosparam command="load" file="$(arg config_dir)/security.yaml" ns="security"/>
      <param name="security/key_file" value="$(arg team_key_path)"/>
      <param name="security/create_key" value="$(arg create_team_key)"/>
      <rosparam param="security/roster" subst_value="true">$(arg roster)</rosparam>
      <param name="robot_id" value="$(arg id)"/>
      <param name="motion_mode" value="$(arg motion_mode)"/>
      <param name="object_size" value="$(arg object_size)"/>
      <param name="results_dir" value="$(arg results_dir)"/>
      <param name="state_dir" value="$(arg state_dir)"/>
    </node>
  </group>
</launch>
