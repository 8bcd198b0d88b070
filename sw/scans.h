// 2D laser scans for the SLAM of the NUS document: readers for its CSV layout (one scan a
// row, one range a column, the Deutsches Museum geometry of 1079 beams) and for CARMEN
// logs (FLASER and ROBOTLASER1 lines, with the log's reference poses). Bad input raises
// InputError naming the file, the line and the field.
//
// The rules every reader applies, so that what reaches the SLAM, the servers and the
// co-simulated ESP32 is always finite and in range:
// - A range of +inf is "no return" and is stored as the geometry's range_max: CARMEN's
//   convention, where a SICK reports its maximum range when nothing comes back. NaN, -inf
//   and negative ranges are refused.
// - Poses (reference, odometry, laser) are refused beyond kMaxPoseCoordinate metres or
//   kMaxPoseAngle radians: no log of a robot spans that, and larger ones (1e308, a jump of
//   1e15) would overflow the SLAM's grids.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sw/pointcloud.h"  // InputError

namespace sw {

constexpr double kMaxPoseCoordinate = 1e6;  // m: 1000 km
constexpr double kMaxPoseAngle = 1e3;       // rad: unwrapped headings of long logs stay far below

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
  // ROBOTLASER1 lines give the laser's own pose beside the robot's: the laser pose in the
  // log's frame, and the same as an offset in the robot's frame (x forward, y left).
  bool has_laser_pose = false;
  Pose2 laser_pose;
  Pose2 laser_offset;
};

struct ScanLog {
  LidarGeometry geometry;
  std::vector<Scan> scans;
};

ScanLog read_scan_csv(const std::string& path, const LidarGeometry& geometry = {});
// CARMEN. FLASER lines: any beam count over CARMEN's 180 degree field from -90 degrees;
// an odd count (181, 361) includes both ends (step 180 / (n - 1) degrees), an even one
// does not (step 180 / n). ROBOTLASER1 lines carry their own start angle, resolution and
// maximum range, and the laser's pose. A log with ROBOTLASER1 lines is read from those
// (its FLASER lines, if any, are the same scans in the old format); every laser line of
// a log must share one geometry. Other messages (ODOM, PARAM, ...) are skipped.
ScanLog read_carmen(const std::string& path);

}  // namespace sw
