#include "sw/scans.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace sw {
namespace {

// strtof on one token; NaN and junk are errors with file and line.
float parse_range(const std::string& tok, const std::string& path, size_t line, size_t index) {
  char* end = nullptr;
  const float v = std::strtof(tok.c_str(), &end);
  if (tok.empty() || *end != '\0')
    throw InputError(fmt::format("{}:{}: range {} '{}' is not a number", path, line, index, tok));
  if (std::isnan(v)) throw InputError(fmt::format("{}:{}: range {} is NaN", path, line, index));
  return v;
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
    while (std::getline(row, tok, ',')) {
      const auto a = tok.find_first_not_of(" \t"), b = tok.find_last_not_of(" \t");
      s.ranges.push_back(parse_range(a == std::string::npos ? "" : tok.substr(a, b - a + 1), path, line, s.ranges.size()));
    }
    if (int(s.ranges.size()) != geometry.beams)
      throw InputError(fmt::format("{}:{}: {} ranges, expected {} (one a beam)", path, line, s.ranges.size(),
                                   geometry.beams));
    s.timestamp = double(log.scans.size()) / 10.0;  // the sensor's 10 Hz
    log.scans.push_back(std::move(s));
  }
  if (log.scans.empty()) throw InputError(fmt::format("{}: no scans", path));
  return log;
}

ScanLog read_carmen(const std::string& path) {
  std::ifstream f = open_input(path);
  ScanLog log;
  log.geometry = {180, -M_PI / 2, M_PI / 180, 0.0, 81.0};  // 81.83 m means "no return"
  std::string text;
  size_t line = 0;
  while (std::getline(f, text)) {
    ++line;
    std::istringstream is(text);
    std::string tag;
    if (!(is >> tag) || tag != "FLASER") continue;
    std::vector<std::string> tok;
    for (std::string t; is >> t;) tok.push_back(t);
    char* end = nullptr;
    const long n = tok.empty() ? -1 : std::strtol(tok[0].c_str(), &end, 10);
    if (tok.empty() || *end != '\0' || n <= 0)
      throw InputError(fmt::format("{}:{}: FLASER without a beam count", path, line));
    // n ranges, then x y theta odom_x odom_y odom_theta ipc_timestamp hostname logger_timestamp
    if (tok.size() < size_t(n) + 1 + 7)
      throw InputError(fmt::format("{}:{}: truncated FLASER line: {} beams announced, {} fields after the count",
                                   path, line, n, tok.size() - 1));
    if (n != log.geometry.beams)
      throw InputError(fmt::format("{}:{}: {} beams, expected {}", path, line, n, log.geometry.beams));
    Scan s;
    for (long i = 0; i < n; ++i) s.ranges.push_back(parse_range(tok[size_t(i) + 1], path, line, size_t(i)));
    auto num = [&](size_t k) {
      char* e = nullptr;
      const double v = std::strtod(tok[k].c_str(), &e);
      if (*e != '\0' || !std::isfinite(v))
        throw InputError(fmt::format("{}:{}: FLASER field {} '{}' is not a number", path, line, k, tok[k]));
      return v;
    };
    s.has_pose = true;
    s.pose = {num(size_t(n) + 1), num(size_t(n) + 2), num(size_t(n) + 3)};
    s.has_odometry = true;
    s.odometry = {num(size_t(n) + 4), num(size_t(n) + 5), num(size_t(n) + 6)};
    s.timestamp = num(size_t(n) + 7);
    log.scans.push_back(std::move(s));
  }
  if (log.scans.empty()) throw InputError(fmt::format("{}: no FLASER scans", path));
  return log;
}

}  // namespace sw
