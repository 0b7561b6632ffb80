#pragma once
// Maps a node's private ROS parameters onto the core's config structs: the parameter tree is
// converted to YAML and read by the same strict mapnbv::ConfigReader the batch tools use, so
// wrong types, bad values and unknown keys fail the same way in both.
#include <ros/ros.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "mapnbv/common/config_reader.h"

namespace mapnbv_ros {

YAML::Node toYaml(const XmlRpc::XmlRpcValue& value);

// The private namespace of `nh` (e.g. ~) as YAML; `ignore` lists keys the wrapper handles itself.
YAML::Node privateParams(const ros::NodeHandle& private_nh);

// A reader over the private parameters, named after the node for error messages.
mapnbv::ConfigReader paramReader(const ros::NodeHandle& private_nh);

// Before ros::init: -h/--help prints `usage` and exits 0; any other argument starting with '-'
// is not a ROS argument (name:=value remaps, _param:=value, __name:=...) and exits 2 with it.
void handleNodeCommandLine(int argc, char** argv, const char* usage);

}  // namespace mapnbv_ros
