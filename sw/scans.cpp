#include "sw/scans.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace sw {
namespace {

// A range as the header states: +inf is no return (range_max); NaN, -inf, negative and
// junk are errors with file, line and beam.
float parse_range(const std::string& tok, float no_return, const std::string& where, size_t index) {
  char* end = nullptr;
  const float v = std::strtof(tok.c_str(), &end);
  if (tok.empty() || *end != '\0')
    throw InputError(fmt::format("{}: range {} '{}' is not a number", where, index, tok));
  if (std::isnan(v)) throw InputError(fmt::format("{}: range {} is NaN", where, index));
  if (v < 0) throw InputError(fmt::format("{}: range {} is negative ({})", where, index, tok));
  return std::isinf(v) ? no_return : v;
}

// One CARMEN line's fields after its tag, read strictly: each number named when it is not one.
class Fields {
 public:
  Fields(std::vector<std::string> tok, std::string where, std::string tag)
      : tok_(std::move(tok)), where_(std::move(where)), tag_(std::move(tag)) {}
  size_t size() const { return tok_.size(); }
  const std::string& at(size_t k) const { return tok_[k]; }
  const std::string& where() const { return where_; }
  double number(size_t k, const char* name) const {
    need(k, name);
    char* e = nullptr;
    const double v = std::strtod(tok_[k].c_str(), &e);
    if (*e != '\0' || !std::isfinite(v))
      throw InputError(fmt::format("{}: {} field {} ({}) '{}' is not a finite number", where_, tag_, k + 1, name, tok_[k]));
    return v;
  }
  long count(size_t k, const char* name, long max) const {
    need(k, name);
    char* e = nullptr;
    const long n = std::strtol(tok_[k].c_str(), &e, 10);
    if (*e != '\0' || n < 0 || n > max)
      throw InputError(fmt::format("{}: {} field {} ({}) '{}' is not a count from 0 to {}", where_, tag_, k + 1, name,
                                   tok_[k], max));
    return n;
  }
  Pose2 pose(size_t k, const char* name) const {
    const std::string n(name);
    const Pose2 p{number(k, (n + " x").c_str()), number(k + 1, (n + " y").c_str()),
                  number(k + 2, (n + " theta").c_str())};
    if (std::abs(p.x) > kMaxPoseCoordinate || std::abs(p.y) > kMaxPoseCoordinate)
      throw InputError(fmt::format("{}: {} {} ({}, {}) is beyond {:g} m: not a robot's pose", where_, tag_, name,
                                   tok_[k], tok_[k + 1], kMaxPoseCoordinate));
    if (std::abs(p.theta) > kMaxPoseAngle)
      throw InputError(fmt::format("{}: {} {} theta {} is beyond {:g} rad", where_, tag_, name, tok_[k + 2], kMaxPoseAngle));
    return p;
  }
  // The line's exact length, once its counts are known.
  void expect(size_t n, const std::string& layout) const {
    if (tok_.size() != n)
      throw InputError(fmt::format("{}: {} line has {} fields after its tag, expected {} ({})", where_, tag_,
                                   tok_.size(), n, layout));
  }

 private:
  void need(size_t k, const char* name) const {
    if (k >= tok_.size())
      throw InputError(fmt::format("{}: truncated {} line: it ends before field {} ({})", where_, tag_, k + 1, name));
  }
  std::vector<std::string> tok_;
  std::string where_, tag_;
};

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// The trailing ipc_timestamp ipc_hostname logger_timestamp of every CARMEN message.
double timestamps(const Fields& f, size_t k) {
  const double ipc = f.number(k, "ipc_timestamp");
  f.number(k + 2, "logger_timestamp");  // k + 1 is the host name, any word
  return ipc;
}

std::vector<float> ranges(const Fields& f, size_t first, long n, float no_return) {
  std::vector<float> r;
  r.reserve(size_t(n));
  for (long i = 0; i < n; ++i) r.push_back(parse_range(f.at(first + size_t(i)), no_return, f.where(), size_t(i)));
  return r;
}

constexpr long kMaxBeams = 1 << 16;

// FLASER n r1..rn x y theta odom_x odom_y odom_theta ipc_timestamp ipc_hostname logger_timestamp
Scan flaser(const Fields& f, LidarGeometry& g) {
  const long n = f.count(0, "num_readings", kMaxBeams);
  if (n < 2) throw InputError(fmt::format("{}: FLASER field 1 (num_readings) {}: a scan needs 2 beams or more", f.where(), n));
  f.expect(size_t(n) + 10, fmt::format("num_readings, {} ranges, x y theta, odom_x odom_y odom_theta, "
                                       "ipc_timestamp ipc_hostname logger_timestamp", n));
  // CARMEN's 180 degree field; an odd count has a beam at each end.
  g = {int(n), -M_PI / 2, (n % 2 ? M_PI / double(n - 1) : M_PI / double(n)), 0.0, 81.0};  // 81.83 m: no return
  Scan s;
  s.ranges = ranges(f, 1, n, float(g.range_max));
  const size_t k = size_t(n) + 1;
  s.has_pose = true;
  s.pose = f.pose(k, "pose");
  s.has_odometry = true;
  s.odometry = f.pose(k + 3, "odom");
  s.timestamp = timestamps(f, k + 6);
  return s;
}

// ROBOTLASER1 laser_type start_angle field_of_view angular_resolution maximum_range accuracy
// remission_mode n r1..rn m e1..em laser_pose(3) robot_pose(3) tv rv forward_safety_dist
// side_safety_dist turn_axis ipc_timestamp ipc_hostname logger_timestamp
Scan robotlaser(const Fields& f, LidarGeometry& g) {
  f.number(0, "laser_type");
  const double start = f.number(1, "start_angle"), fov = f.number(2, "field_of_view");
  const double step = f.number(3, "angular_resolution"), max_range = f.number(4, "maximum_range");
  f.number(5, "accuracy");
  f.number(6, "remission_mode");
  if (!(step > 0) || !(fov > 0) || fov > 2 * M_PI + 1e-6 || std::abs(start) > 2 * M_PI)
    throw InputError(fmt::format("{}: ROBOTLASER1 start_angle {}, field_of_view {}, angular_resolution {}: not a "
                                 "laser's field (radians, resolution above 0, field up to 2 pi)",
                                 f.where(), f.at(1), f.at(2), f.at(3)));
  if (!(max_range > 0) || max_range > 1e4)
    throw InputError(fmt::format("{}: ROBOTLASER1 field 5 (maximum_range) {} is not a range in metres", f.where(), f.at(4)));
  const long n = f.count(7, "num_readings", kMaxBeams);
  if (n < 2) throw InputError(fmt::format("{}: ROBOTLASER1 field 8 (num_readings) {}: a scan needs 2 beams or more", f.where(), n));
  const long m = f.count(8 + size_t(n), "num_remissions", kMaxBeams);
  f.expect(size_t(n + m) + 23,
           fmt::format("7 laser fields, num_readings, {} ranges, num_remissions, {} remissions, laser pose, robot pose, "
                       "tv rv forward_safety_dist side_safety_dist turn_axis, ipc_timestamp ipc_hostname logger_timestamp",
                       n, m));
  g = {int(n), start, step, 0.0, max_range};
  Scan s;
  s.ranges = ranges(f, 8, n, float(max_range));
  size_t k = 9 + size_t(n);
  for (long i = 0; i < m; ++i) f.number(k++, "remission");
  s.has_laser_pose = true;
  s.laser_pose = f.pose(k, "laser_pose");
  s.has_odometry = true;
  s.odometry = f.pose(k + 3, "robot_pose");
  // As in FLASER, whose x y theta is the laser's pose and odom the robot's.
  s.has_pose = true;
  s.pose = s.laser_pose;
  const double c = std::cos(s.odometry.theta), sn = std::sin(s.odometry.theta);
  const double dx = s.laser_pose.x - s.odometry.x, dy = s.laser_pose.y - s.odometry.y;
  s.laser_offset = {c * dx + sn * dy, -sn * dx + c * dy, wrap(s.laser_pose.theta - s.odometry.theta)};
  k += 6;
  for (const char* name : {"tv", "rv", "forward_safety_dist", "side_safety_dist", "turn_axis"}) f.number(k++, name);
  s.timestamp = timestamps(f, k);
  return s;
}

bool same(const LidarGeometry& a, const LidarGeometry& b) {
  return a.beams == b.beams && a.angle_min == b.angle_min && a.angle_increment == b.angle_increment &&
         a.range_max == b.range_max;
}

}  // namespace

ScanLog read_scan_csv(const std::string& path, const LidarGeometry& geometry) {
  std::ifstream f = open_input(path);
  ScanLog log;
  log.geometry = geometry;
  std::string text;
  size_t line = 0;
  while (std::getline(f, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.find_first_not_of(" \t") == std::string::npos) continue;
    Scan s;
    std::stringstream row(text);
    std::string tok;
    const std::string where = fmt::format("{}:{}", path, line);
    while (std::getline(row, tok, ',')) {
      const auto a = tok.find_first_not_of(" \t"), b = tok.find_last_not_of(" \t");
      s.ranges.push_back(parse_range(a == std::string::npos ? "" : tok.substr(a, b - a + 1), float(geometry.range_max),
                                     where, s.ranges.size()));
      if (s.ranges.size() > size_t(geometry.beams)) break;
    }
    if (int(s.ranges.size()) != geometry.beams)
      throw InputError(fmt::format("{}: {}{} ranges, expected {} (one a beam)", where,
                                   int(s.ranges.size()) > geometry.beams ? "more than " : "",
                                   std::min<size_t>(s.ranges.size(), size_t(geometry.beams)), geometry.beams));
    s.timestamp = double(log.scans.size()) / 10.0;  // the sensor's 10 Hz
    log.scans.push_back(std::move(s));
  }
  if (log.scans.empty()) throw InputError(fmt::format("{}: no scans", path));
  return log;
}

ScanLog read_carmen(const std::string& path) {
  std::ifstream f = open_input(path);
  struct Kind {
    std::vector<Scan> scans;
    LidarGeometry geometry;
    size_t first_line = 0;
  } flaser_lines, robotlaser_lines;
  std::string text;
  size_t line = 0;
  while (std::getline(f, text)) {
    ++line;
    std::istringstream is(text);
    std::string tag;
    if (!(is >> tag) || (tag != "FLASER" && tag != "ROBOTLASER1")) continue;
    std::vector<std::string> tok;
    for (std::string t; is >> t;) tok.push_back(t);
    const Fields fields(std::move(tok), fmt::format("{}:{}", path, line), tag);
    Kind& kind = tag == "FLASER" ? flaser_lines : robotlaser_lines;
    LidarGeometry g;
    Scan s = tag == "FLASER" ? flaser(fields, g) : robotlaser(fields, g);
    if (kind.scans.empty()) {
      kind.geometry = g;
      kind.first_line = line;
    } else if (!same(g, kind.geometry)) {
      throw InputError(fmt::format("{}: {} beams from {} rad by {} rad, up to {} m; line {} had {} from {} by {}, up to {} "
                                   "m: a log is read as one laser's scans",
                                   fields.where(), g.beams, g.angle_min, g.angle_increment, g.range_max, kind.first_line,
                                   kind.geometry.beams, kind.geometry.angle_min, kind.geometry.angle_increment,
                                   kind.geometry.range_max));
    }
    kind.scans.push_back(std::move(s));
  }
  Kind& used = robotlaser_lines.scans.empty() ? flaser_lines : robotlaser_lines;
  if (used.scans.empty()) throw InputError(fmt::format("{}: no FLASER or ROBOTLASER1 scans", path));
  return {used.geometry, std::move(used.scans)};
}

}  // namespace sw
