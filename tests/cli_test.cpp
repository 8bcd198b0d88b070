// The cosim CLI end to end on a reduced workload: same config, byte-identical
// summary.json; the accelerated outputs equal the software's; a run that cannot complete
// in its simulated time limit is a simulation fault (exit 3), diagnosed, not a hang.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

std::string small_config(const std::string& extra = "") {
  std::string s = slurp("configs/experiments/cabanes2019.yaml");
  s.replace(s.find("points: 205300"), 14, "points: 20000");
  s += extra;
  const std::string path = "configs/experiments/.test-small" + std::to_string(extra.size()) + ".yaml";
  std::ofstream(path) << s;
  return path;
}

int cosim(const std::string& args) {
  const std::string cmd = std::string(COSIM_BINARY) + " " + args + " 2>" +
                          (fs::temp_directory_path() / "cosim-stderr.txt").string();
  return WEXITSTATUS(std::system(cmd.c_str()));
}

}  // namespace

TEST(Cli, RunIsDeterministicAndCorrect) {
  const auto cfg = small_config();
  const fs::path a = fs::temp_directory_path() / "cosim-run-a", b = fs::temp_directory_path() / "cosim-run-b";
  ASSERT_EQ(cosim("run " + cfg + " --out " + a.string()), 0);
  ASSERT_EQ(cosim("run " + cfg + " --out " + b.string()), 0);
  const std::string sa = slurp(a / "summary.json");
  EXPECT_EQ(sa, slurp(b / "summary.json"));
  EXPECT_TRUE(fs::exists(a / "report.md"));
  const auto s = nlohmann::json::parse(sa);
  EXPECT_TRUE(s["checks"]["kept_points_match_software"].get<bool>());
  EXPECT_TRUE(s["checks"]["boxes_match_software"].get<bool>());
  EXPECT_GT(s["kernels"]["og"]["cycles"].get<uint64_t>(), 20000u * 26u);
  const auto h = nlohmann::json::parse(slurp(a / "host.json"));
  EXPECT_GT(h["pl_cycles_per_host_second"].get<double>(), 0);
}

TEST(Cli, TimeLimitIsASimulationFault) {
  const auto cfg = small_config("simulation:\n  time_limit_s: 0.001\n");
  const fs::path out = fs::temp_directory_path() / "cosim-run-fault";
  fs::remove_all(out);
  EXPECT_EQ(cosim("run " + cfg + " --out " + out.string()), 3);
  EXPECT_FALSE(fs::exists(out));
  const std::string err = slurp(fs::temp_directory_path() / "cosim-stderr.txt");
  EXPECT_NE(err.find("simulation fault at t=0.001"), std::string::npos) << err;
}

TEST(Cli, BadArgumentsExitTwo) {
  EXPECT_EQ(cosim("run"), 2);
  EXPECT_EQ(cosim("reproduce --out /tmp/x --paper nosuch"), 2);
  EXPECT_EQ(cosim("--help >/dev/null"), 0);
}
