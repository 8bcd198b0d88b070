// Scan readers: the real CARMEN log when ../shared/data is there, the document's CSV
// layout, and one-line errors naming file and line for bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sw/scans.h"

namespace fs = std::filesystem;

namespace {
std::string tmpfile(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}
std::string csv_row(int n, const char* value = "1.5") {
  std::string r;
  for (int i = 0; i < n; ++i) r += (i ? "," : "") + std::string(value);
  return r + "\n";
}
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const sw::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Scans, ReadsTheIntelCarmenLog) {
  const std::string path = std::string(COSIM_SHARED_DATA) + "/carmen/intel-corrected.log";
  if (!fs::exists(path)) GTEST_SKIP() << "no ../shared/data (CARMEN log absent)";
  const auto log = sw::read_carmen(path);
  ASSERT_EQ(log.scans.size(), 910u);
  EXPECT_EQ(log.scans[0].ranges.size(), 180u);
  EXPECT_FLOAT_EQ(log.scans[0].ranges[0], 1.09f);
  EXPECT_TRUE(log.scans[0].has_pose);
}

TEST(Scans, ReadsCsvRows) {
  const auto log = sw::read_scan_csv(tmpfile("ok.csv", csv_row(1079) + csv_row(1079, "60.00")));
  ASSERT_EQ(log.scans.size(), 2u);
  EXPECT_FLOAT_EQ(log.scans[1].ranges[1078], 60.0f);
}

TEST(Scans, ADirectoryIsNamedAsOne) {
  const fs::path dir = fs::temp_directory_path() / "cosim-scans-dir.log";
  fs::create_directories(dir);
  EXPECT_NE(error_of([&] { sw::read_carmen(dir.string()); }).find(": is a directory"), std::string::npos);
  EXPECT_NE(error_of([&] { sw::read_scan_csv(dir.string(), {}); }).find(": is a directory"), std::string::npos);
}

TEST(Scans, BadInputNamesFileAndLine) {
  EXPECT_NE(error_of([] { sw::read_scan_csv(tmpfile("short.csv", csv_row(1079) + csv_row(1000))); })
                .find("short.csv:2: 1000 ranges, expected 1079"),
            std::string::npos);
  EXPECT_NE(error_of([] { sw::read_scan_csv(tmpfile("nan.csv", csv_row(1079, "nan"))); }).find("nan.csv:1: range 0 is NaN"),
            std::string::npos);
  EXPECT_NE(error_of([] { sw::read_scan_csv(tmpfile("empty.csv", "")); }).find("empty.csv: no scans"), std::string::npos);
  EXPECT_NE(error_of([] { sw::read_carmen(tmpfile("trunc.log", "# c\nFLASER 180 1.0 2.0 3.0\n")); })
                .find("trunc.log:2: truncated FLASER line: 180 beams announced, 3 fields after the count"),
            std::string::npos);
  EXPECT_NE(error_of([] { sw::read_carmen(tmpfile("none.log", "ODOM 0 0 0\n")); }).find("none.log: no FLASER scans"),
            std::string::npos);
}
