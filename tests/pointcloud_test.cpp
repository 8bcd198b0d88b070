// Point-cloud readers: real KITTI data when ../shared/data is there, and one-line errors
// naming the file and record for bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "sw/pointcloud.h"
#include "sw/segmentation.h"

namespace fs = std::filesystem;

namespace {
std::string tmpfile(const std::string& name, const std::string& bytes) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p, std::ios::binary) << bytes;
  return p.string();
}
std::string error_of(const std::string& path) {
  try {
    sw::read_cloud(path);
  } catch (const sw::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PointCloud, ReadsKittiFrame) {
  const std::string path = std::string(COSIM_SHARED_DATA) + "/kitti/hdl64_full_000000.bin";
  if (!fs::exists(path)) GTEST_SKIP() << "no ../shared/data (KITTI frame absent)";
  const auto c = sw::read_kitti_bin(path);
  EXPECT_EQ(c.size(), 124668u);
  // Table I's segmentation keeps 30 % of the in-map points of this frame (the figure the
  // synthetic scene's object share is set from).
  const auto g = sw::occupancy_grid(c, {});
  EXPECT_EQ(sw::filter_points(c, g, {}).size(), 31884u);
}

TEST(PointCloud, SyntheticSceneKeepsAboutWhatKittiKeeps) {
  const auto c = sw::synthetic_scene({});
  ASSERT_EQ(c.size(), 205300u);
  const auto kept = sw::filter_points(c, sw::occupancy_grid(c, {}), {});
  const double share = double(kept.size()) / double(c.size());
  EXPECT_NEAR(share, 31884.0 / 106303.0, 0.005);  // the KITTI frame's share, measured above
  EXPECT_EQ(sw::synthetic_scene({}).size(), c.size());
  EXPECT_EQ(std::memcmp(sw::synthetic_scene({}).data(), c.data(), c.size() * 12), 0);
}

TEST(PointCloud, TruncatedBinNamesRecord) {
  EXPECT_NE(error_of(tmpfile("trunc.bin", std::string(16 * 3 + 5, '\0'))).find("trunc.bin: point 3: truncated"),
            std::string::npos);
}

TEST(PointCloud, EmptyAndNaN) {
  EXPECT_NE(error_of(tmpfile("empty.bin", "")).find("empty point cloud"), std::string::npos);
  EXPECT_NE(error_of(tmpfile("empty.csv", "# nothing\n")).find("empty point cloud"), std::string::npos);
  EXPECT_NE(error_of(tmpfile("nan.csv", "1,2,3\n4,nan,6\n")).find("nan.csv:2: coordinate is NaN"), std::string::npos);
  EXPECT_NE(error_of(tmpfile("bad.csv", "1,2,x\n")).find("bad.csv:1: 'x' is not a number"), std::string::npos);
  float nanpt[4] = {1, NAN, 2, 0};
  EXPECT_NE(error_of(tmpfile("nan.bin", std::string(reinterpret_cast<char*>(nanpt), 16))).find("point 0: coordinate"),
            std::string::npos);
}

TEST(PointCloud, MissingFileAndDirectoryAreNamed) {
  EXPECT_NE(error_of("/nonexistent-cosim.bin").find("/nonexistent-cosim.bin: cannot open"), std::string::npos);
  const fs::path dir = fs::temp_directory_path() / "cosim-cloud-dir.csv";
  fs::create_directories(dir);
  EXPECT_NE(error_of(dir.string()).find(dir.string() + ": is a directory"), std::string::npos) << error_of(dir.string());
}

TEST(PointCloud, ReadsCsv) {
  const auto c = sw::read_cloud(tmpfile("ok.csv", "1,2,3\n-4.5 5 6\n").c_str());
  ASSERT_EQ(c.size(), 2u);
  EXPECT_FLOAT_EQ(c[1].x, -4.5f);
}
