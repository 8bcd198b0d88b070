#include "sw/museum.h"

#include "sw/slam.h"  // wrap_angle

#include <cmath>
#include <limits>
#include <random>

#include <fmt/format.h>

#include "sw/pointcloud.h"  // InputError

namespace sw {
namespace {

void add_box(std::vector<Segment>& w, double cx, double cy, double sx, double sy) {
  const double x0 = cx - sx / 2, x1 = cx + sx / 2, y0 = cy - sy / 2, y1 = cy + sy / 2;
  w.push_back({x0, y0, x1, y0});
  w.push_back({x1, y0, x1, y1});
  w.push_back({x1, y1, x0, y1});
  w.push_back({x0, y1, x0, y0});
}

// Distance along the ray (ox, oy) + t (dx, dy) to a segment, or infinity.
double hit(const Segment& s, double ox, double oy, double dx, double dy) {
  const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
  const double den = dx * ey - dy * ex;
  if (std::abs(den) < 1e-12) return std::numeric_limits<double>::infinity();
  const double t = ((s.x0 - ox) * ey - (s.y0 - oy) * ex) / den;
  const double u = ((s.x0 - ox) * dy - (s.y0 - oy) * dx) / den;
  return (t > 0 && u >= 0 && u <= 1) ? t : std::numeric_limits<double>::infinity();
}

}  // namespace

Museum synthetic_museum(const MuseumParams& p, const LidarGeometry& geometry) {
  std::mt19937_64 rng(p.seed);
  std::uniform_real_distribution<double> unit(0, 1);
  std::normal_distribution<double> noise(0, p.range_noise);
  Museum m;
  const double h = p.hall / 2;
  // The hall, with a side gallery through a doorway in its east wall.
  m.walls.push_back({-h, -h, h, -h});
  m.walls.push_back({h, -h, h, -2});
  m.walls.push_back({h, 2, h, h});
  m.walls.push_back({h, h, -h, h});
  m.walls.push_back({-h, h, -h, -h});
  m.walls.push_back({h, -2, h + 12, -2});
  m.walls.push_back({h, 2, h + 12, 2});
  m.walls.push_back({h + 12, -2, h + 12, 2});
  // The walk: a loop around the middle of the hall, smooth, at constant speed. Nothing
  // stands on it: a pillar or exhibit is placed only where it keeps 1.5 m clear of the
  // walk (a visitor walks around exhibits, not through them).
  const double step = p.speed / p.rate_hz, radius = h * 0.45;
  auto clear_of_walk = [&](double cx, double cy, double sx, double sy) {
    const double d = std::abs(std::hypot(cx, cy - radius) - radius);
    return d > 1.5 + std::hypot(sx, sy) / 2;
  };
  for (int i = 0; i < p.pillars; ++i) {
    const double x = -h + 6 + (i % 4) * (p.hall - 12) / 3, y = (i / 4 - 1) * 11.0 + (i % 2 ? 1.5 : -1.5);
    if (clear_of_walk(x, y, 0.6, 0.6)) add_box(m.walls, x, y, 0.6, 0.6);
  }
  // A hall too small for its exhibits would draw forever: the draw is bounded, and what
  // cannot be placed is refused, not left out.
  constexpr int kDrawsPerExhibit = 10000;
  for (int placed = 0, draws = 0; placed < p.exhibits; ++draws) {
    if (draws == kDrawsPerExhibit * p.exhibits)
      throw InputError(fmt::format("workload.hall_m {}: no room for {} exhibits clear of the walk ({} placed): "
                                   "a larger hall or fewer workload.exhibits",
                                   p.hall, p.exhibits, placed));
    const double cx = -h + 3 + unit(rng) * (p.hall - 6), cy = -h + 3 + unit(rng) * (p.hall - 6);
    const double sx = 1 + unit(rng) * 2, sy = 0.5 + unit(rng) * 1.5;
    if (!clear_of_walk(cx, cy, sx, sy)) continue;
    add_box(m.walls, cx, cy, sx, sy);
    ++placed;
  }

  m.log.geometry = geometry;
  for (int k = 0; k < p.scans; ++k) {
    const double s = k * step, a = s / radius;  // arc length to angle on the loop
    Scan sc;
    sc.has_pose = true;
    // Start at the origin heading +x: the SLAM's own first pose.
    sc.pose = {radius * std::sin(a), radius * (1 - std::cos(a)), wrap_angle(a)};
    sc.timestamp = k / p.rate_hz;
    const double c = std::cos(sc.pose.theta), sn = std::sin(sc.pose.theta);
    for (int b = 0; b < geometry.beams; ++b) {
      const double ang = geometry.angle_min + b * geometry.angle_increment;
      const double dx = c * std::cos(ang) - sn * std::sin(ang), dy = sn * std::cos(ang) + c * std::sin(ang);
      double r = std::numeric_limits<double>::infinity();
      for (const auto& w : m.walls) r = std::min(r, hit(w, sc.pose.x, sc.pose.y, dx, dy));
      const double n = noise(rng);
      const bool drop = unit(rng) < p.dropout;
      sc.ranges.push_back((drop || r > geometry.range_max) ? 0.0f : float(r + n));
    }
    m.log.scans.push_back(std::move(sc));
  }
  return m;
}

}  // namespace sw
