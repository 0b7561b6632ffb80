<library path="lib/libmapnbv_ros_nodelets">
  <class name="mapnbv_ros/Simulator" type="mapnbv_ros::SimulatorNodelet" base_class_type="nodelet::Nodelet">
    <description>Multi-robot Embree depth-camera simulator on simulated time.</description>
  </class>
  <class name="mapnbv_ros/DepthSegmentation" type="mapnbv_ros::DepthSegmentationNodelet" base_class_type="nodelet::Nodelet">
    <description>Depth + labels + camera_info + tf to object-only observation in the world frame.</description>
  </class>
  <class name="mapnbv_ros/Fusion" type="mapnbv_ros::FusionNodelet" base_class_type="nodelet::Nodelet">
    <description>Fuses own and neighbours' observations into a voxel cloud and an OctoMap.</description>
  </class>
  <class name="mapnbv_ros/Prediction" type="mapnbv_ros::PredictionNodelet" base_class_type="nodelet::Nodelet">
    <description>Predicts the complete object from the fused cloud (type: none | network | ...).</description>
  </class>
  <class name="mapnbv_ros/Planner" type="mapnbv_ros::PlannerNodelet" base_class_type="nodelet::Nodelet">
    <description>MAP-NBV planner of one robot: claims, sequential greedy by robot ID, RRT-Connect effort, novelty stop.</description>
  </class>
  <class name="mapnbv_ros/RobotInterface" type="mapnbv_ros::RobotInterfaceNodelet" base_class_type="nodelet::Nodelet">
    <description>A real robot's flight stack and streaming depth camera to the planner and perception (the simulator's role).</description>
  </class>
</library>
