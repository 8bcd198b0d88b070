// The streaming algorithms (what the hardware computes) equal the native software, and
// the closed-form operation counts charged at full size equal what the native code counts
// when it really runs.
#include <gtest/gtest.h>

#include <random>

#include "sw/segmentation.h"

namespace {

sw::PointCloud small_scene(uint64_t points, uint64_t seed) {
  sw::SceneParams p;
  p.points = points;
  p.seed = seed;
  return sw::synthetic_scene(p);
}

sw::SegParams small_params() {
  sw::SegParams p;
  p.grid_w = 30;
  p.grid_h = 30;
  return p;
}

}  // namespace

TEST(Segmentation, StreamingEqualsNativeOnSyntheticScenes) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    const auto cloud = small_scene(3000, seed);
    const auto p = small_params();
    const auto native = sw::native_segmentation(cloud, p, 2);
    const auto grid = sw::occupancy_grid(cloud, p);
    ASSERT_EQ(native.grid, grid);
    EXPECT_GT(std::count(grid.active.begin(), grid.active.end(), 1), 0);
    EXPECT_EQ(native.kept, sw::filter_points(cloud, grid, p));
  }
}

TEST(Segmentation, ClosedFormCountsEqualCountedNativeRun) {
  const auto cloud = small_scene(2000, 4);
  const auto p = small_params();
  for (int tasks : {1, 2, 3}) {
    const auto native = sw::native_segmentation(cloud, p, tasks);
    const auto closed = sw::native_segmentation_ops(cloud, p, tasks, native.grid);
    ASSERT_EQ(closed.size(), native.task_ops.size());
    for (size_t t = 0; t < closed.size(); ++t) EXPECT_TRUE(closed[t] == native.task_ops[t]) << "task " << t;
  }
}

TEST(BoxSlicing, StreamingEqualsNativeForEveryOverlapCase) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<float> u(-21.0f, 21.0f);
  sw::PointCloud cloud;
  for (int i = 0; i < 400; ++i) cloud.push_back({u(rng), u(rng), 0.0f});
  // Points on box borders, the first and last box, and outside the map.
  for (float v : {-20.0f, -19.0f, -19.5f, 19.0f, 19.5f, 20.0f, 0.0f, 0.25f, -20.5f})
    cloud.push_back({v, v, 0.0f});
  for (float step : {1.0f, 0.75f, 0.5f, 0.25f}) {
    sw::SegParams p;
    p.step = step;
    const auto native = sw::native_box_slicing(cloud, p);
    EXPECT_EQ(native.assignments, sw::slice_boxes(cloud, p)) << "step " << step;
    EXPECT_TRUE(native.ops == sw::native_box_slicing_ops(cloud, p, native.assignments.size()));
  }
}

TEST(BoxSlicing, MultipleOverlapAssignsEveryCoveringBox) {
  sw::SegParams p;
  p.step = 0.25f;  // box 1 m: a point inside the map lies in 4 boxes per dimension
  const auto a = sw::slice_boxes({{0.1f, 0.1f, 0.0f}}, p);
  EXPECT_EQ(a.size(), 16u);
}
