// What the recognition stage knows of a box: its points gathered from the box slicing's
// assignments, and the features computed from them (the point count, the extent, height
// statistics, the eigenvalues of the points' covariance). Plain ARM-side code, counted
// like every other loop of sw/ (rec.group.*, rec.stage.point).
#pragma once
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "sw/ops.h"
#include "sw/pointcloud.h"

namespace sw {

// The boxes that hold points, ascending by box id; box k's points are
// points[begin[k] .. begin[k + 1]), in the order the box slicing assigned them.
struct BoxedPoints {
  std::vector<uint32_t> id;
  std::vector<uint32_t> begin;  // id.size() + 1 entries
  std::vector<Point> points;
  size_t boxes() const { return id.size(); }
  uint32_t count(size_t k) const { return begin[k + 1] - begin[k]; }
};

// Gathers n assignments into their boxes (a counting sort by box id, stable, so a box's
// points keep the order they came in). point_of(i) and box_of(i) read assignment i;
// box ids are below `slots` (the box slicing's boxes_along(width) x boxes_along(height)).
template <class PointOf, class BoxOf, class Tally>
BoxedPoints gather_boxes(size_t n, uint32_t slots, PointOf point_of, BoxOf box_of, Tally& tally) {
  tally.add(Loop::rec_group_call);
  std::vector<uint32_t> at(size_t(slots) + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    tally.add(Loop::rec_group_assign);  // this pass and the placing pass below
    ++at[box_of(i) + 1];
  }
  BoxedPoints b;
  for (uint32_t s = 0; s < slots; ++s) {
    tally.add(Loop::rec_group_slot);
    if (at[s + 1] != 0) {
      tally.add(Loop::rec_group_box);
      b.id.push_back(s);
      b.begin.push_back(at[s]);
    }
    at[s + 1] += at[s];
  }
  b.begin.push_back(static_cast<uint32_t>(n));
  b.points.resize(n);
  for (size_t i = 0; i < n; ++i) {
    b.points[at[box_of(i)]++] = point_of(i);
  }
  return b;
}

// Every feature the stage computes, in this order; a recognition config picks some of
// them by name, and the classifier sees the picked ones in the config's order.
#define SW_BOX_FEATURES(X)                                                    \
  X(points, "points")       /* how many points the box holds */              \
  X(extent_x, "extent_x")   /* max - min along the sensor's x (forward), m */ \
  X(extent_y, "extent_y")   /* ... along y (left), m */                      \
  X(extent_z, "extent_z")   /* ... along z (up), m */                        \
  X(z_min, "z_min")         /* lowest point, m (the sensor is at 0) */       \
  X(z_max, "z_max")         /* highest point, m */                           \
  X(z_mean, "z_mean")                                                        \
  X(z_std, "z_std")         /* standard deviation of the heights */          \
  X(eig1, "eig1")           /* the covariance's largest eigenvalue, m^2 */   \
  X(eig2, "eig2")                                                            \
  X(eig3, "eig3")           /* ... its smallest */

enum class Feature : uint8_t {
#define SW_FEATURE_ENUM(name, key) name,
  SW_BOX_FEATURES(SW_FEATURE_ENUM)
#undef SW_FEATURE_ENUM
};
#define SW_FEATURE_COUNT(name, key) +1
inline constexpr size_t kFeatures = 0 SW_BOX_FEATURES(SW_FEATURE_COUNT);
#undef SW_FEATURE_COUNT
inline constexpr std::array<std::string_view, kFeatures> kFeatureNames = {
#define SW_FEATURE_NAME(name, key) key,
    SW_BOX_FEATURES(SW_FEATURE_NAME)
#undef SW_FEATURE_NAME
};

using BoxFeatures = std::array<double, kFeatures>;

// The features of n points (n >= 1), in double: the sums run in the points' order, so
// the same points in the same order give the same bits on every target.
BoxFeatures box_features(const Point* p, size_t n, LoopCounts* counts);

}  // namespace sw
