#pragma once
// What a robot has gathered, kept on disk so that a robot whose processes died resumes from it
// rather than from nothing (~state_dir of the fusion, depth segmentation and planner nodelets;
// empty: nothing is kept). One folder per robot:
//   observations.bin  every observation fused (own and received), appended as it is fused:
//                     records of [uint32 little-endian length][ROS-serialized Observation]
//   <name>.yaml       small state files (planner round, capture counter), replaced atomically
// A crash mid-append leaves a truncated last record: loading keeps every complete record
// before it and reports the rest.
#include <mapnbv_msgs/Observation.h>

#include <string>
#include <vector>

namespace mapnbv_ros {

class RobotStateStore {
 public:
  // Creates the folder if needed; throws mapnbv::InputError naming it if that fails.
  explicit RobotStateStore(const std::string& dir);

  const std::string& dir() const { return dir_; }

  struct Loaded {
    std::vector<mapnbv_msgs::Observation::ConstPtr> observations;
    std::size_t bytes_dropped = 0;  // an incomplete or corrupt tail (not loaded)
  };
  Loaded loadObservations() const;
  // Appends and flushes; throws mapnbv::InputError when the file cannot be written.
  void appendObservation(const mapnbv_msgs::Observation& msg);

  // Small text state: written to a temporary file and renamed over the old one.
  void saveText(const std::string& name, const std::string& text) const;
  // Empty when the file does not exist.
  std::string loadText(const std::string& name) const;

 private:
  std::string dir_;
};

}  // namespace mapnbv_ros
