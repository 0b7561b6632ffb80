<!-- Perception of one robot: a nodelet manager with depth segmentation and fusion in robot_<id>.
     Own observations go out on observation_out and neighbours' come in on neighbour_observations:
     here both are wired to one shared team topic (everyone in range); the communication relay
     of the planner issue replaces that with remaps. -->
<launch>
  <arg name="id"/>
  <arg name="object_size" default="20.0"/>
  <arg name="config_dir" default="$(dirname)/../../../../config"/>
  <arg name="team_topic" default="/team/observations"/>
  <group ns="robot_$(arg id)">
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen"/>
    <node pkg="nodelet" type="nodelet" name="depth_segmentation" args="load mapnbv_ros/DepthSegmentation manager" output="screen">
      <rosparam command="load" file="$(arg config_dir)/segmentation.yaml"/>
      <param name="robot_id" value="$(arg id)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="fusion" args="load mapnbv_ros/Fusion manager" output="screen">
      <rosparam command="load" file="$(arg config_dir)/fusion.yaml"/>
      <param name="robot_id" value="$(arg id)"/>
      <param name="object_size" value="$(arg object_size)"/>
      <remap from="observation_out" to="$(arg team_topic)"/>
      <remap from="neighbour_observations" to="$(arg team_topic)"/>
    </node>
  </group>
</launch>
