// The segmentation experiment's Xillybus programs (integration.program), end to end on a
// reduced workload: each gives the software's outputs; the one that reads only after
// writing everything deadlocks, diagnosed in simulated time (exit 3), when the host's
// read buffers cannot hold a stage's output; and the driver's read path shows in the time.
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

std::string test_name() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }

void replace(std::string& s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
}

// The zedboard platform with `from` replaced by `to`, beside it (its relative paths hold).
std::string platform_variant(const std::string& tag, const std::string& from, const std::string& to) {
  std::string s = slurp("configs/platforms/zedboard.yaml");
  replace(s, from, to);
  const std::string name = ".test-" + test_name() + "-" + tag + ".yaml";
  std::ofstream("configs/platforms/" + name) << s;
  return name;
}

// Table I with 20,000 points, the program given, on the platform given.
std::string experiment(const std::string& tag, const std::string& program, const std::string& platform = "zedboard.yaml") {
  std::string s = slurp("examples/cabanes2019/cabanes2019.yaml");
  replace(s, "points: 205300", "points: 20000");
  replace(s, "  kind: xillybus\n", "  kind: xillybus\n  program: " + program + "\n");
  replace(s, "platforms/zedboard.yaml", "platforms/" + platform);
  const std::string path = "configs/experiments/.test-" + test_name() + "-" + tag + ".yaml";
  std::ofstream(path) << s;
  return path;
}

fs::path stderr_file() { return fs::temp_directory_path() / ("cosim-stderr-" + test_name() + ".txt"); }

int cosim(const std::string& args) {
  const std::string cmd = std::string(COSIM_BINARY) + " " + args + " 2>" + stderr_file().string();
  return WEXITSTATUS(std::system(cmd.c_str()));
}

nlohmann::json run(const std::string& cfg, const std::string& tag) {
  const fs::path out = fs::temp_directory_path() / ("cosim-programs-" + test_name() + "-" + tag);
  EXPECT_EQ(cosim("run " + cfg + " --out " + out.string()), 0) << slurp(stderr_file());
  return nlohmann::json::parse(slurp(out / "summary.json"));
}

}  // namespace

TEST(XillybusPrograms, EachGivesTheSoftwaresOutputs) {
  for (const char* program : {"two_threads", "write_then_read", "alternate"}) {
    const auto s = run(experiment(program, program), program);
    EXPECT_EQ(s["bus"]["program"], program);
    EXPECT_TRUE(s["checks"]["kept_points_match_software"].get<bool>()) << program;
    EXPECT_TRUE(s["checks"]["boxes_match_software"].get<bool>()) << program;
  }
}

TEST(XillybusPrograms, WriteThenReadDeadlocksWhenTheReadBuffersCannotHoldTheOutput) {
  // 20,000 points keep about 6,000, 72 kB back from point filtering: 16 kB of host
  // buffers and the PL FIFO cannot hold them, so filtering stalls, its input fills, and
  // the one thread blocks in write() for ever.
  const std::string small = platform_variant("small", "dma_buffer_bytes: 131072", "dma_buffer_bytes: 16384");
  const fs::path out = fs::temp_directory_path() / "cosim-programs-deadlock";
  fs::remove_all(out);
  EXPECT_EQ(cosim("run " + experiment("wtr", "write_then_read", small) + " --out " + out.string()), 3);
  EXPECT_FALSE(fs::exists(out));
  const std::string err = slurp(stderr_file());
  EXPECT_NE(err.find("deadlock (no process can proceed)"), std::string::npos) << err;
  EXPECT_NE(err.find("write to /dev/xillybus_pf_w32 (buffers full)"), std::string::npos) << err;
  EXPECT_NE(err.find("write_then_read needs the point filtering output"), std::string::npos) << err;
  // The two-thread program runs on the same buffers.
  const auto s = run(experiment("two", "two_threads", small), "two");
  EXPECT_TRUE(s["checks"]["kept_points_match_software"].get<bool>());
}

TEST(XillybusPrograms, TheReadPathShowsInTheTime) {
  const auto with = run(experiment("with", "two_threads"), "with");
  EXPECT_GT(with["bus"]["partial_buffer_requests"].get<uint64_t>(), 0u);
  EXPECT_GT(with["bus"]["read_sleep_ms"].get<double>(), 0);
  // Without the interrupt and the wake-up, the read side sleeps only for the data, and
  // the stages it ends take less time.
  std::string no_irq = platform_variant("noirq", "interrupt_us:\n    value: 5", "interrupt_us:\n    value: 0");
  std::string s = slurp("configs/platforms/" + no_irq);
  replace(s, "wakeup_us:\n    value: 20", "wakeup_us:\n    value: 0");
  std::ofstream("configs/platforms/" + no_irq) << s;
  const auto without = run(experiment("without", "two_threads", no_irq), "without");
  EXPECT_LT(without["bus"]["read_sleep_ms"].get<double>(), with["bus"]["read_sleep_ms"].get<double>());
  EXPECT_LT(without["figures"]["hw.bs_ms"].get<double>(), with["figures"]["hw.bs_ms"].get<double>());
  // Alternating per point, nearly every kept point costs a request and a sleep.
  const auto alt = run(experiment("alt", "alternate"), "alt");
  EXPECT_GT(alt["bus"]["partial_buffer_requests"].get<uint64_t>(), 10 * with["bus"]["partial_buffer_requests"].get<uint64_t>());
  EXPECT_GT(alt["figures"]["hw.pf_ms"].get<double>(), with["figures"]["hw.pf_ms"].get<double>());
}

TEST(XillybusPrograms, AnUnknownProgramIsRefusedAtItsKey) {
  EXPECT_EQ(cosim("run " + experiment("bad", "two_thread") + " --out " +
                  (fs::temp_directory_path() / "cosim-programs-bad").string()),
            2);
  const std::string err = slurp(stderr_file());
  EXPECT_NE(err.find("integration.program"), std::string::npos) << err;
  EXPECT_NE(err.find("two_threads"), std::string::npos) << err;
}
