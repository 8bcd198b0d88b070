#include "sw/box_features.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace sw {
namespace {

template <class Tally>
BoxFeatures features(const Point* p, size_t n, Tally& tally) {
  double lo[3] = {p[0].x, p[0].y, p[0].z}, hi[3] = {p[0].x, p[0].y, p[0].z};
  double s[3] = {0, 0, 0}, ss[6] = {0, 0, 0, 0, 0, 0};  // xx yy zz xy xz yz
  for (size_t i = 0; i < n; ++i) {
    tally.add(Loop::rec_stage_point);
    const double v[3] = {p[i].x, p[i].y, p[i].z};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], v[a]);
      hi[a] = std::max(hi[a], v[a]);
      s[a] += v[a];
    }
    ss[0] += v[0] * v[0];
    ss[1] += v[1] * v[1];
    ss[2] += v[2] * v[2];
    ss[3] += v[0] * v[1];
    ss[4] += v[0] * v[2];
    ss[5] += v[1] * v[2];
  }
  const double k = static_cast<double>(n);
  const double m[3] = {s[0] / k, s[1] / k, s[2] / k};
  // Population covariance from the raw moments (coordinates are metres within tens of
  // metres of the sensor, so double keeps the cancellation far below a millimetre).
  Eigen::Matrix3d c;
  c(0, 0) = ss[0] / k - m[0] * m[0];
  c(1, 1) = ss[1] / k - m[1] * m[1];
  c(2, 2) = ss[2] / k - m[2] * m[2];
  c(0, 1) = c(1, 0) = ss[3] / k - m[0] * m[1];
  c(0, 2) = c(2, 0) = ss[4] / k - m[0] * m[2];
  c(1, 2) = c(2, 1) = ss[5] / k - m[1] * m[2];
  // The closed form for 3x3 (Eigen's computeDirect): the same operations whatever the
  // matrix, where the iterative solver's sweeps would vary from box to box.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(c, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ev = eig.eigenvalues();  // ascending
  BoxFeatures f{};
  f[size_t(Feature::points)] = k;
  f[size_t(Feature::extent_x)] = hi[0] - lo[0];
  f[size_t(Feature::extent_y)] = hi[1] - lo[1];
  f[size_t(Feature::extent_z)] = hi[2] - lo[2];
  f[size_t(Feature::z_min)] = lo[2];
  f[size_t(Feature::z_max)] = hi[2];
  f[size_t(Feature::z_mean)] = m[2];
  f[size_t(Feature::z_std)] = std::sqrt(std::max(c(2, 2), 0.0));
  // Rounding can leave a flat box's smallest eigenvalue a hair below zero.
  f[size_t(Feature::eig1)] = std::max(ev(2), 0.0);
  f[size_t(Feature::eig2)] = std::max(ev(1), 0.0);
  f[size_t(Feature::eig3)] = std::max(ev(0), 0.0);
  return f;
}

}  // namespace

BoxFeatures box_features(const Point* p, size_t n, LoopCounts* counts) {
  if (counts) return features(p, n, *counts);
  NoTally none;
  return features(p, n, none);
}

}  // namespace sw
