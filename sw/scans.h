// 2D laser scans for the SLAM of the NUS document: readers for its CSV layout (one scan a
// row, one range a column, the Deutsches Museum geometry of 1079 beams) and for CARMEN
// logs (FLASER lines, with the log's reference poses). Bad input raises InputError naming
// the file and line: a row with the wrong number of ranges, a truncated FLASER line, a
// NaN range, a file with no scans.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sw/pointcloud.h"  // InputError

namespace sw {

struct Pose2 {
  double x = 0, y = 0, theta = 0;
};

struct LidarGeometry {
  int beams = 1079;
  double angle_min = -2.351831;     // rad (the Deutsches Museum data set)
  double angle_increment = 0.004363323;  // rad: 0.25 degree
  double range_min = 0.1, range_max = 30.0;  // m
};

struct Scan {
  std::vector<float> ranges;  // m, one a beam
  bool has_pose = false;
  Pose2 pose;                 // the log's reference pose, where it has one
  bool has_odometry = false;
  Pose2 odometry;             // the robot's odometry, where the log has it
  double timestamp = 0;       // s
};

struct ScanLog {
  LidarGeometry geometry;
  std::vector<Scan> scans;
};

ScanLog read_scan_csv(const std::string& path, const LidarGeometry& geometry = {});
// CARMEN: beams over -90..+90 degrees at 1 degree (the Intel Research Lab log's SICK LMS).
ScanLog read_carmen(const std::string& path);

}  // namespace sw
