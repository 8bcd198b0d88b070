#include "sw/slam.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>
#include <fmt/format.h>

namespace sw {
namespace {

// b in a's frame, as DiffPose.m: the world-frame difference, the angle wrapped.
Pose2 diff_pose(const Pose2& a, const Pose2& b) { return {b.x - a.x, b.y - a.y, wrap_angle(b.theta - a.theta)}; }

}  // namespace

Eigen::Isometry2d isometry(const Pose2& p) {
  return Eigen::Translation2d(p.x, p.y) * Eigen::Rotation2Dd(p.theta);
}

Pose2 pose_of(const Eigen::Isometry2d& t) {
  return {t.translation().x(), t.translation().y(), Eigen::Rotation2Dd(t.rotation()).angle()};
}

double wrap_angle(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a < -M_PI) a += 2 * M_PI;
  return a;
}

Slam::Slam(const LidarGeometry& geometry, SlamParams p) : geometry_(geometry), p_(p) {
  // SetLidarParameters.m's lidar.angles, from the scans' own geometry.
  for (int i = 0; i < geometry.beams; ++i) {
    const double a = geometry.angle_min + double(i) * geometry.angle_increment;
    beams_.emplace_back(std::cos(a), std::sin(a));
  }
}

std::vector<Point2> Slam::read_scan(const Scan& s) {
  if (s.ranges.size() != beams_.size())
    throw std::invalid_argument(fmt::format("a scan of {} ranges, the sensor's geometry has {} beams", s.ranges.size(),
                                            beams_.size()));
  // ReadAScan.m's cut at the usable range, and the sensor's own limits: a range at or past
  // range_max is no return (CARMEN's convention), not a point.
  const double far = std::min(p_.usable_range, geometry_.range_max);
  std::vector<Point2> pts;
  pts.reserve(s.ranges.size());
  for (size_t i = 0; i < s.ranges.size(); ++i) {
    const double r = s.ranges[i];
    if (!(r > geometry_.range_min) || r >= far) continue;
    pts.push_back(r * beams_[i]);
  }
  if (p_.counted) {
    LoopCounts& c = profile_.read_scan;
    c.add(Loop::slam_scan_call);
    c.add(Loop::slam_scan_beam, s.ranges.size());
    c.add(Loop::slam_scan_point, pts.size());
  }
  return pts;
}

LocalGrid Slam::occupancy_grid(const std::vector<Point2>& pts, double pixel) {
  LocalGrid g;
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x, max_x = -min_x, max_y = -min_x;
  for (const auto& q : pts) {
    min_x = std::min(min_x, q.x());
    min_y = std::min(min_y, q.y());
    max_x = std::max(max_x, q.x());
    max_y = std::max(max_y, q.y());
  }
  // OccuGrid.m: three cells of margin, size round(extent / pixel) + 1.
  g.min_x = min_x - 3 * pixel;
  g.min_y = min_y - 3 * pixel;
  g.pixel = pixel;
  const int32_t w = int32_t(std::lround((max_x + 3 * pixel - g.min_x) / pixel)) + 1;
  const int32_t h = int32_t(std::lround((max_y + 3 * pixel - g.min_y) / pixel)) + 1;
  g.occupied = {w, h, std::vector<uint8_t>(size_t(w) * size_t(h), 0)};
  for (const auto& q : pts) {
    const auto x = int32_t(std::lround((q.x() - g.min_x) / pixel)), y = int32_t(std::lround((q.y() - g.min_y) / pixel));
    g.occupied.cells[size_t(y) * size_t(w) + size_t(x)] = 1;
  }
  if (p_.counted) {
    LoopCounts& c = profile_.occupancy_grid;
    c.add(Loop::slam_grid_call);
    c.add(Loop::slam_grid_point, pts.size());
    c.add(Loop::slam_grid_cell, uint64_t(w) * uint64_t(h));
  }
  if (on_grid_) on_grid_(g.occupied, pixel);
  ++profile_.edt_calls;
  profile_.edt_cells += uint64_t(w) * uint64_t(h);
  if (p_.edt_offload) {
    g.metric = p_.edt_offload(g.occupied);
    return g;
  }
  LoopCounts edt_ops;
  LoopCounts* counter = p_.counted ? &edt_ops : nullptr;
  switch (p_.edt) {
    case EdtKind::naive: g.metric = edt_naive(g.occupied, p_.max_dist, counter); break;
    case EdtKind::bounded: g.metric = edt_bounded(g.occupied, int32_t(p_.max_dist), counter); break;
    case EdtKind::bounded_counted: g.metric = edt_bounded_counted(g.occupied, int32_t(p_.max_dist), counter); break;
    case EdtKind::exact: g.metric = edt_exact(g.occupied, p_.max_dist, counter); break;
  }
  profile_.edt += edt_ops;
  if (pixel < p_.pixel) profile_.edt_fine += edt_ops;
  return g;
}

Pose2 Slam::fast_match(const LocalGrid& g, const std::vector<Point2>& scan, Pose2 pose, double t, double r,
                       std::vector<float>* best_hits) {
  if (p_.counted) {
    LoopCounts ops;
    const Pose2 best = match(g, scan, pose, t, r, best_hits, ops);
    profile_.scan_match += ops;
    if (g.pixel < p_.pixel) profile_.scan_match_fine += ops;
    return best;
  }
  NoTally none;
  return match(g, scan, pose, t, r, best_hits, none);
}

template <class Tally>
Pose2 Slam::match(const LocalGrid& g, const std::vector<Point2>& scan, Pose2 pose, double t, double r,
                  std::vector<float>* best_hits, Tally& tally) {
  tally.add(Loop::slam_match_call);
  const double ipixel = 1.0 / g.pixel;
  const int32_t cols = g.metric.width, rows = g.metric.height;
  // FastMatch.m: the scan in cells, rotated by each candidate angle, then offset.
  std::vector<Point2> pixel_scan;
  pixel_scan.reserve(scan.size());
  for (const auto& q : scan) pixel_scan.push_back(q * ipixel);
  const Eigen::Vector2d corner(g.min_x, g.min_y);
  Pose2 best = pose;
  double best_score = std::numeric_limits<double>::infinity();
  std::vector<float> hits;
  hits.reserve(scan.size());
  int depth = 0;
  for (int iter = 0; iter < p_.max_iter; ++iter) {
    tally.add(Loop::slam_match_iter);
    bool no_change = true;
    for (double dth : {-r, 0.0, r}) {
      const double theta = pose.theta + dth;
      const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(theta).toRotationMatrix();
      for (double dx : {-t, 0.0, t})
        for (double dy : {-t, 0.0, t}) {
          tally.add(Loop::slam_match_point, scan.size());
          const double tx = pose.x + dx, ty = pose.y + dy;
          const Eigen::Vector2d offset = (Eigen::Vector2d(tx, ty) - corner) * ipixel;
          double score = 0;
          hits.clear();
          for (const auto& q : pixel_scan) {
            const Eigen::Vector2d cell = rotation * q + offset;
            const auto ix = int32_t(std::lround(cell.x())), iy = int32_t(std::lround(cell.y()));
            // A beam that lands off the grid scores as one far from every map point.
            // (FastMatch.m scores it 0, as if it hit a wall: the hill-climb then gains by
            // pushing what the scan sees beyond the local map off the grid, and on the
            // Intel log that walked a perfect prior 22 m away.)
            float v = p_.max_dist;
            if (ix > 0 && iy > 0 && ix < cols - 1 && iy < rows - 1) {
              tally.add(Loop::slam_match_inside);
              v = g.metric.cells[size_t(iy) * size_t(cols) + size_t(ix)];
            }
            score += v;
            hits.push_back(v);
          }
          if (score < best_score) {
            tally.add(Loop::slam_match_better);
            no_change = false;
            best = {tx, ty, theta};
            best_score = score;
            if (best_hits) {
              tally.add(Loop::slam_match_copy, hits.size());
              *best_hits = hits;
            }
          }
        }
    }
    if (no_change) {
      r /= 2;
      t /= 2;
      if (++depth > p_.max_depth) break;
    }
    pose = best;
  }
  return best;
}

std::vector<Point2> Slam::extract_local_map(const std::vector<Point2>& scan, const Pose2& around) {
  // ExtractLocalMap.m: the map points inside the transformed scan's box, plus a border.
  // Around the motion prior rather than the last pose (MATLAB's choice): on a log a metre
  // a scan, or turning 30 degrees a scan, the last pose's box misses much of what this
  // scan sees.
  const Eigen::Isometry2d at = isometry(around);
  Eigen::AlignedBox2d box;
  for (const auto& q : scan) box.extend(at * q);
  box.min().array() -= p_.border;
  box.max().array() += p_.border;
  std::vector<Point2> local;
  for (const auto& m : map_)
    if ((m.array() > box.min().array()).all() && (m.array() < box.max().array()).all()) local.push_back(m);
  if (p_.counted) {
    LoopCounts& c = profile_.extract_local_map;
    c.add(Loop::slam_local_call);
    c.add(Loop::slam_local_scan, scan.size());
    c.add(Loop::slam_local_map, map_.size());
    c.add(Loop::slam_local_keep, local.size());
  }
  return local;
}

void Slam::add_key_scan(const std::vector<Point2>& scan, const std::vector<float>& hits, const Pose2& pose) {
  // AddAKeyScan.m: the points the map does not explain yet.
  const size_t before = map_.size();
  const Eigen::Isometry2d at = isometry(pose);
  for (size_t i = 0; i < scan.size(); ++i)
    if (hits[i] > 1.1f) map_.push_back(at * scan[i]);
  if (p_.counted) {
    LoopCounts& c = profile_.map_update;
    c.add(Loop::slam_key_call);
    c.add(Loop::slam_key_point, scan.size());
    c.add(Loop::slam_key_add, map_.size() - before);
  }
}

Pose2 Slam::step(const Scan& s) {
  const std::vector<Point2> scan = read_scan(s);
  if (!have_map_) {  // Initialize.m: the first scan is the map
    const Eigen::Isometry2d at = isometry(pose_);
    for (const auto& q : scan) map_.push_back(at * q);
    have_map_ = true;
    mini_updated_ = true;
    last_key_ = pose_;
    last_odometry_ = s.odometry;
    path_.push_back(pose_);
    return pose_;
  }
  // Motion prior: the odometry increment, in the robot's frame, where there is one;
  // else constant velocity.
  Pose2 guess = pose_;
  if (s.has_odometry) {
    guess = pose_of(isometry(pose_) * isometry(last_odometry_).inverse() * isometry(s.odometry));
    last_odometry_ = s.odometry;
  } else if (path_.size() >= 2) {
    const Pose2 d = diff_pose(path_[path_.size() - 2], pose_);
    guess = {pose_.x + d.x, pose_.y + d.y, wrap_angle(pose_.theta + d.theta)};
  }
  const bool every_scan = p_.fine_grid == FineGrid::every_scan;
  if (mini_updated_) {
    local_ = extract_local_map(scan, guess);
    if (!local_.empty()) {
      coarse_ = occupancy_grid(local_, p_.pixel);
      if (!every_scan) fine_ = occupancy_grid(local_, p_.pixel / 2);
    }
  }
  std::vector<float> hits;
  Pose2 pose = fast_match(mini_updated_ ? coarse_ : fine_, scan, guess, p_.match_t, p_.match_r, nullptr);
  if (every_scan && !local_.empty()) fine_ = occupancy_grid(local_, p_.pixel / 2);
  pose = fast_match(fine_, scan, pose, p_.match_t / 2, p_.match_r / 2, &hits);

  const Pose2 dp = diff_pose(last_key_, pose);
  if (std::abs(dp.x) > p_.update_distance || std::abs(dp.y) > p_.update_distance ||
      std::abs(dp.theta) > p_.update_angle) {
    mini_updated_ = true;
    // AddAKeyScan.m's sanity check, against the motion prior (see slam.h).
    const Pose2 jump = diff_pose(guess, pose);
    if (std::abs(jump.x) > p_.max_jump || std::abs(jump.y) > p_.max_jump) pose = guess;
    add_key_scan(scan, hits, pose);
    last_key_ = pose;
  } else {
    mini_updated_ = false;
  }
  pose_ = pose;
  path_.push_back(pose_);
  return pose_;
}

double ate_rmse(const std::vector<Pose2>& est, const std::vector<Pose2>& truth) {
  const size_t n = std::min(est.size(), truth.size());
  if (n == 0) return 0;
  const Eigen::Matrix2Xd aligned = aligned_positions(est, truth);
  double sum = 0;
  for (size_t i = 0; i < n; ++i) sum += (aligned.col(Eigen::Index(i)) - Eigen::Vector2d(truth[i].x, truth[i].y)).squaredNorm();
  return std::sqrt(sum / double(n));
}

Eigen::Matrix2Xd aligned_positions(const std::vector<Pose2>& est, const std::vector<Pose2>& truth) {
  const auto n = Eigen::Index(std::min(est.size(), truth.size()));
  // Dynamic-size matrices: with Matrix2Xd, GCC 12 sees a false out-of-bounds read inside
  // Eigen::umeyama (-Wstringop-overread).
  Eigen::MatrixXd a(2, n), b(2, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    a.col(i) << est[size_t(i)].x, est[size_t(i)].y;
    b.col(i) << truth[size_t(i)].x, truth[size_t(i)].y;
  }
  if (n == 0) return a;
  // Umeyama (1991) without scale: the rotation and translation that best fit a onto b.
  const Eigen::MatrixXd t = Eigen::umeyama(a, b, false);
  return (t.topLeftCorner(2, 2) * a).colwise() + t.topRightCorner(2, 1).col(0);
}

}  // namespace sw
