#include "mapnbv_ros/robot_state_store.h"

#include <ros/serialization.h>

#include <boost/make_shared.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "mapnbv/common/errors.h"

namespace mapnbv_ros {

namespace fs = std::filesystem;
using mapnbv::InputError;

namespace {
// Observations are at most a few MB (a 640 x 480 frame's points); anything far larger is a
// corrupt length, not a record.
constexpr std::uint32_t kMaxRecord = 256u << 20;
}  // namespace

RobotStateStore::RobotStateStore(const std::string& dir) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) throw InputError("state_dir", "cannot create folder '" + dir_ + "': " + ec.message());
}

RobotStateStore::Loaded RobotStateStore::loadObservations() const {
  Loaded out;
  std::ifstream in(dir_ + "/observations.bin", std::ios::binary);
  if (!in) return out;
  const std::vector<std::uint8_t> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t pos = 0;
  while (pos < data.size()) {
    const std::size_t left = data.size() - pos;
    std::uint32_t len = 0;
    for (int k = 0; k < 4 && k < static_cast<int>(left); ++k) len |= std::uint32_t(data[pos + k]) << (8 * k);
    if (left < 4 || len > kMaxRecord || len > left - 4) {
      out.bytes_dropped = left;  // an incomplete last record, or a corrupt length
      break;
    }
    auto msg = boost::make_shared<mapnbv_msgs::Observation>();
    try {
      ros::serialization::IStream s(const_cast<std::uint8_t*>(data.data() + pos + 4), len);
      ros::serialization::deserialize(s, *msg);
    } catch (const std::exception&) {  // ros::serialization::StreamOverrunException and kin
      out.bytes_dropped = left;
      break;
    }
    out.observations.push_back(msg);
    pos += 4 + len;
  }
  return out;
}

void RobotStateStore::appendObservation(const mapnbv_msgs::Observation& msg) {
  const std::uint32_t len = ros::serialization::serializationLength(msg);
  std::vector<std::uint8_t> buf(4 + static_cast<std::size_t>(len));
  for (int k = 0; k < 4; ++k) buf[k] = static_cast<std::uint8_t>(len >> (8 * k));
  ros::serialization::OStream s(buf.data() + 4, len);
  ros::serialization::serialize(s, msg);
  std::ofstream out(dir_ + "/observations.bin", std::ios::binary | std::ios::app);
  out.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(buf.size()));
  out.flush();
  if (!out) throw InputError("state_dir", "cannot append to '" + dir_ + "/observations.bin'");
}

void RobotStateStore::saveText(const std::string& name, const std::string& text) const {
  const std::string path = dir_ + "/" + name, tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw InputError("state_dir", "cannot write '" + tmp + "'");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw InputError("state_dir", "cannot replace '" + path + "': " + ec.message());
}

std::string RobotStateStore::loadText(const std::string& name) const {
  std::ifstream in(dir_ + "/" + name);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace mapnbv_ros
