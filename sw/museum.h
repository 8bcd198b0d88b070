// A deterministic synthetic data set in the Deutsches Museum's geometry: a floor plan of
// halls, pillars and exhibits, a walk through it, and the 1079-beam scans a LIDAR at the
// walker's poses would return (ray-cast, with range noise and dropouts), with the
// ground-truth poses. The halls are sized so that a scan's local map spans about 40 m,
// making the fine (0.1 m) local grid about the 400 x 400 cells the NUS document's EDT2
// input was.
#pragma once
#include <cstdint>
#include <vector>

#include "sw/scans.h"

namespace sw {

struct MuseumParams {
  uint64_t seed = 1;
  int scans = 1000;
  double hall = 38;            // m, side of the square main hall
  double speed = 0.5;          // m/s, a visitor's walk
  double rate_hz = 10;         // the sensor's rate
  double range_noise = 0.01;   // m, standard deviation
  double dropout = 0.01;       // share of beams with no return
  int pillars = 12, exhibits = 8;
};

struct Segment {
  double x0, y0, x1, y1;
};

struct Museum {
  std::vector<Segment> walls;
  ScanLog log;  // scans with their true poses
};

Museum synthetic_museum(const MuseumParams& p, const LidarGeometry& geometry = {});

}  // namespace sw
