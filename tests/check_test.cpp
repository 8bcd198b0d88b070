// `cosim check`: equal baselines pass; a changed kernel cycle count fails, naming the
// kernel, the config and both counts; --junit writes the comparison.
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
int cosim(const std::string& args, const fs::path& out) {
  return WEXITSTATUS(std::system((std::string(COSIM_BINARY) + " " + args + " >" + out.string() + " 2>&1").c_str()));
}
// A copy of results/baselines where the configs' relative platform paths still resolve.
fs::path copy_baselines(const std::string& name) {
  const fs::path dir = fs::path("results") / (".test-" + name);
  fs::remove_all(dir);
  fs::copy("results/baselines", dir, fs::copy_options::recursive);
  return dir;
}
}  // namespace

TEST(Check, CommittedBaselinesHold) {
  const fs::path out = fs::temp_directory_path() / "cosim-check.txt", xml = fs::temp_directory_path() / "cosim-check.xml";
  EXPECT_EQ(cosim("check --junit " + xml.string(), out), 0) << slurp(out);
  EXPECT_NE(slurp(out).find("0 changed"), std::string::npos) << slurp(out);
  EXPECT_NE(slurp(xml).find("<testsuite name=\"cosim check\""), std::string::npos);
}

TEST(Check, ChangedCycleCountFailsNamingKernelConfigAndCounts) {
  const fs::path dir = copy_baselines("changed");
  const fs::path file = dir / "segmentation_small.json";
  auto j = nlohmann::json::parse(slurp(file));
  const uint64_t was = j["cycles"]["og"].get<uint64_t>();
  j["cycles"]["og"] = was + 7;  // as if the kernel's latency had changed since the baseline
  std::ofstream(file) << j.dump(2);
  const fs::path out = fs::temp_directory_path() / "cosim-check-changed.txt";
  EXPECT_EQ(cosim("check --baselines " + dir.string(), out), 1);
  const std::string text = slurp(out);
  EXPECT_NE(text.find("cycles of kernel og"), std::string::npos) << text;
  EXPECT_NE(text.find(std::to_string(was + 7)), std::string::npos) << text;
  EXPECT_NE(text.find(std::to_string(was)), std::string::npos) << text;
  EXPECT_NE(text.find("config segmentation_small.yaml"), std::string::npos) << text;
  // --update rewrites it, and then it holds.
  EXPECT_EQ(cosim("check --update --baselines " + dir.string(), out), 0);
  EXPECT_EQ(nlohmann::json::parse(slurp(file))["cycles"]["og"].get<uint64_t>(), was);
  EXPECT_EQ(cosim("check --baselines " + dir.string(), out), 0) << slurp(out);
  fs::remove_all(dir);
}
