// Config errors name file:line:column and the key, suggest the closest valid key, and
// the CLI exits 2 without creating its output directory.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "sim/experiment.h"

namespace fs = std::filesystem;

namespace {

std::string experiment_text() {
  std::ifstream f("configs/experiments/cabanes2019.yaml");
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// Writes a variant of the shipped experiment beside it (so its platform path resolves).
std::string variant(const std::string& from, const std::string& to) {
  std::string s = experiment_text();
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
  const std::string path = std::string("configs/experiments/.test-") +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml";
  std::ofstream(path) << s;
  return path;
}

std::string load_error(const std::string& path) {
  try {
    sim::load_experiment(path);
  } catch (const sim::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Config, ShippedExperimentLoads) {
  const auto e = sim::load_experiment("configs/experiments/cabanes2019.yaml");
  EXPECT_EQ(e.seg.grid_w, 120);
  EXPECT_EQ(e.scene.points, 205300u);
  EXPECT_EQ(e.platform.cpu.cores, 2);
}

TEST(Config, UnknownKeyNamesPositionAndClosestKey) {
  const auto msg = load_error(variant("  grid_width: 120", "  grid_widht: 120"));
  EXPECT_TRUE(std::regex_search(msg, std::regex(R"(\.test-UnknownKeyNamesPositionAndClosestKey\.yaml:\d+:3: segmentation\.grid_widht: unknown key \(did you mean 'grid_width'\?\))"))) << msg;
}

TEST(Config, WrongTypeIsRefused) {
  const auto msg = load_error(variant("  points: 205300", "  points: many"));
  EXPECT_NE(msg.find("workload.points: expected an integer, got 'many'"), std::string::npos) << msg;
  EXPECT_TRUE(std::regex_search(msg, std::regex(R"(yaml:\d+:\d+: )"))) << msg;
}

TEST(Config, OutOfRangeIsRefused) {
  // 200 cells do not fit the kernels' 128 x 128 BRAM arrays.
  const auto msg = load_error(variant("  grid_width: 120", "  grid_width: 200"));
  EXPECT_NE(msg.find("segmentation.grid_width: 200 is out of range [1, 128]"), std::string::npos) << msg;
}

TEST(Config, CliExitsTwoAndWritesNothing) {
  const std::string bad = variant("  threshold_m: 0.5", "  threshold_m: -3");
  const fs::path out = fs::temp_directory_path() / "cosim-config-test-out";
  fs::remove_all(out);
  const std::string cmd = std::string(COSIM_BINARY) + " run " + bad + " --out " + out.string() + " 2>/dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_FALSE(fs::exists(out));
}
