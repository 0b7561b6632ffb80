#include "mapnbv_ros/ros_params.h"

#include "mapnbv/common/command_line.h"

namespace mapnbv_ros {

YAML::Node toYaml(const XmlRpc::XmlRpcValue& value_in) {
  XmlRpc::XmlRpcValue value = value_in;  // XmlRpcValue accessors are non-const
  YAML::Node out;
  switch (value.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean: out = static_cast<bool>(value); break;
    case XmlRpc::XmlRpcValue::TypeInt: out = static_cast<int>(value); break;
    case XmlRpc::XmlRpcValue::TypeDouble: out = static_cast<double>(value); break;
    case XmlRpc::XmlRpcValue::TypeString: out = static_cast<std::string>(value); break;
    case XmlRpc::XmlRpcValue::TypeArray:
      out = YAML::Node(YAML::NodeType::Sequence);
      for (int i = 0; i < value.size(); ++i) out.push_back(toYaml(value[i]));
      break;
    case XmlRpc::XmlRpcValue::TypeStruct:
      out = YAML::Node(YAML::NodeType::Map);
      for (auto it = value.begin(); it != value.end(); ++it) out[it->first] = toYaml(it->second);
      break;
    default: break;  // invalid / date / base64: null
  }
  return out;
}

YAML::Node privateParams(const ros::NodeHandle& private_nh) {
  XmlRpc::XmlRpcValue tree;
  if (!private_nh.getParam(private_nh.getNamespace(), tree)) return YAML::Node(YAML::NodeType::Map);
  return toYaml(tree);
}

mapnbv::ConfigReader paramReader(const ros::NodeHandle& private_nh) {
  return mapnbv::ConfigReader(privateParams(private_nh), "ROS parameters " + private_nh.getNamespace());
}

void handleNodeCommandLine(int argc, char** argv, const char* usage) {
  mapnbv::cli::Parser p(argc, argv, usage);
  while (p.next())
    if (!p.positional() && p.flag().find(":=") == std::string::npos) p.unknown();
}

}  // namespace mapnbv_ros
