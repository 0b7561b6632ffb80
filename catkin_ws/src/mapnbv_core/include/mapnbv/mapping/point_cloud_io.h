#pragma once
// PLY (binary little endian) and PCD (ASCII) writers/readers for xyz clouds, so results open in
// MeshLab, CloudCompare and pcl_viewer without this project.
#include <string>

#include "mapnbv/common/types.h"

namespace mapnbv {

void writePly(const std::string& path, const PointCloud& points);
void writePcd(const std::string& path, const PointCloud& points);
// Reads what writePly/writePcd write (xyz float); throws InputError naming the file otherwise.
PointCloud readPointCloud(const std::string& path);

}  // namespace mapnbv
