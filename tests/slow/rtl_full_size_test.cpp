// The full-size RTL check on the NUS reproduction's own experiment (1000 scans): the
// largest grid the SLAM builds and two drawn, through PS, DMA and the Verilated kernel
// under the default directives and Table 7's, within 0.1 % of the IP's model, maps equal
// to the software's. Minutes of host time: label slow (ctest -L slow).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  return std::string(std::istreambuf_iterator<char>(f), {});
}
}  // namespace

TEST(RtlFullSizeSlow, ReproductionGridsAgreeWithTheModel) {
  const fs::path out = fs::temp_directory_path() / "cosim-rtl-full-size-nus2024";
  const fs::path err = fs::temp_directory_path() / "cosim-rtl-full-size-nus2024.stderr";
  fs::remove_all(out);
  const std::string cmd =
      std::string(COSIM_BINARY) + " run examples/nus2024/nus2024.yaml --out " + out.string() + " 2>" + err.string();
  ASSERT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << slurp(err);
  const json s = json::parse(slurp(out / "summary.json"));
  const json& c = s["accelerator"]["rtl_full_size"];
  EXPECT_EQ(c["grids_offered"], s["workload"]["edt_calls"]);
  const json& rows = c["offloads"];
  ASSERT_EQ(rows.size(), 6u);
  std::set<uint64_t> grids;
  std::set<std::string> directives;
  for (const auto& r : rows) {
    grids.insert(r["grid"].get<uint64_t>());
    directives.insert(r["directives"].get<std::string>());
    EXPECT_LE(r["cells"].get<uint64_t>(), rows[0]["cells"].get<uint64_t>());
    EXPECT_LE(std::abs(r["difference_pct"].get<double>()), 0.1);
    EXPECT_TRUE(r["map_equals_software"].get<bool>());
  }
  EXPECT_EQ(grids.size(), 3u);
  EXPECT_EQ(directives, (std::set<std::string>{"edt", "edt_u8_m"}));
  // Full size: the largest is the fine grid over a scan's reach, far past the 120 x 120 crop.
  EXPECT_GT(rows[0]["cells"].get<uint64_t>(), 10u * 120u * 120u);
  EXPECT_NE(slurp(out / "report.md").find("## The EDT kernel's RTL at full size"), std::string::npos);
}
