// `cosim run` on the SLAM experiment (reduced: 40 scans, a small DMA array): deterministic,
// every figure present and sane, the EDT IP's full-size latency far above the small map's,
// and a bad SLAM config refused with its position.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include <nlohmann/json.hpp>

#include "sw/scans.h"

namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  return std::string(std::istreambuf_iterator<char>(f), {});
}
std::string variant(const std::string& from, const std::string& to, const std::string& name) {
  std::string s = slurp("examples/nus2024/nus2024.yaml");
  for (auto [a, b] : {std::pair<std::string, std::string>{"count: 1000", "count: 40"},
                      {"dma_demo_words: 8294400", "dma_demo_words: 100000"},
                      {"  rtl_full_size: {", "  # rtl_full_size: {"},  // tests/rtl_full_size_test.cpp's
                      {from, to}}) {
    const auto at = s.find(a);
    if (!a.empty() && at != std::string::npos) s.replace(at, a.size(), b);
  }
  const std::string path = "configs/experiments/.test-" + name + ".yaml";
  std::ofstream(path) << s;
  return path;
}
// Each test's own file: ctest runs tests in parallel processes.
fs::path stderr_file() {
  return fs::temp_directory_path() /
         (std::string("cosim-slam-stderr-") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt");
}
int cosim(const std::string& args) {
  return WEXITSTATUS(std::system((std::string(COSIM_BINARY) + " " + args + " 2>" + stderr_file().string()).c_str()));
}
}  // namespace

TEST(SlamCli, RunIsDeterministicAndComplete) {
  const auto cfg = variant("", "", "slam-small");
  const fs::path a = fs::temp_directory_path() / "cosim-slam-a", b = fs::temp_directory_path() / "cosim-slam-b";
  ASSERT_EQ(cosim("run " + cfg + " --out " + a.string()), 0) << slurp(stderr_file());
  ASSERT_EQ(cosim("run " + cfg + " --out " + b.string()), 0);
  EXPECT_EQ(slurp(a / "summary.json"), slurp(b / "summary.json"));
  const auto s = nlohmann::json::parse(slurp(a / "summary.json"));
  const auto& f = s["figures"];
  EXPECT_GT(f["desktop.sw.edt2_share"].get<double>(), 0.5);
  EXPECT_LT(f["desktop.sw.edt2_share"].get<double>(), 1.0);
  EXPECT_GT(f["kria.dma.ns_per_word"].get<double>(), 1.0);
  EXPECT_GT(s["accelerator"]["edt_latency_mean_per_grid_s"].get<double>(),
            100 * f["kria.hls.edt_latency_s"].get<double>());
  EXPECT_LT(s["trajectory"]["ate_rmse_m"].get<double>(), 0.2);
  EXPECT_NE(slurp(a / "report.md").find("euclidean_distance_transform2"), std::string::npos);
  // The ESP32 + edge exchange: its time is the link's, the ESP32's and the edge's, and
  // its working set fits the ESP32's 52 kB.
  const auto& esp = s["esp32"];
  EXPECT_NEAR(esp["total_s"].get<double>(),
              esp["link_s"].get<double>() + esp["esp32_s"].get<double>() + esp["edge_s"].get<double>(), 1e-6);
  EXPECT_NEAR(esp["edge_s"].get<double>(), f["desktop.sw.total_s"].get<double>(), 1e-6);  // the edge is the desktop
  EXPECT_TRUE(esp["fits"].get<bool>());
  EXPECT_EQ(s["comparison"].size(), 3u);
  const std::string png = slurp(a / "map.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");  // the map and trajectory as an image
  const std::string plot = slurp(a / "trajectory.png");  // and the trajectory as a plot
  ASSERT_GT(plot.size(), 1000u);
  EXPECT_EQ(plot.substr(1, 3), "PNG");
  // The co-simulated offload agrees with the per-grid model the full-size total uses.
  const auto& co = s["accelerator"]["cosim_offload"];
  EXPECT_TRUE(co["map_equals_software"].get<bool>());
  EXPECT_NEAR(co["seconds"].get<double>(), co["model_estimate_s"].get<double>(), 0.02 * co["model_estimate_s"].get<double>());
  // ...and the IP's transaction-level model, which the all-scans run uses, agrees with the RTL.
  EXPECT_NEAR(co["ip_model_seconds"].get<double>(), co["seconds"].get<double>(), 0.001 * co["seconds"].get<double>());
  // Co-simulating every scan (SLAM on the A53, each EDT through the DMA to the IP) gives
  // the total the per-grid models give.
  const auto& all = s["accelerator"]["cosim_all_scans"];
  // The IP takes the fine grids (euclidean_distance_transform2's), the A53 the coarse ones.
  EXPECT_EQ(all["offloads"].get<uint64_t>(), s["workload"]["fine_grid_calls"].get<uint64_t>());
  EXPECT_LT(all["offloads"].get<uint64_t>(), s["workload"]["edt_calls"].get<uint64_t>());
  EXPECT_NEAR(all["total_s"].get<double>(), s["accelerator"]["total_full_size_s"].get<double>(),
              0.02 * s["accelerator"]["total_full_size_s"].get<double>());
}

// The AXI4-Stream FIFO in place of the DMA (the document's 15.3.4.2): the same maps, every
// word of every grid a register access from the A53, the map read as it arrives.
TEST(SlamCli, AxisFifoIntegrationPaysARegisterAccessAWord) {
  const fs::path d = fs::temp_directory_path() / "cosim-slam-dma", f = fs::temp_directory_path() / "cosim-slam-fifo";
  ASSERT_EQ(cosim("run " + variant("", "", "slam-dma") + " --out " + d.string()), 0);
  ASSERT_EQ(cosim("run " + variant("integration: axi_dma ", "integration: axis_fifo ", "slam-fifo") + " --out " + f.string()), 0)
      << slurp(stderr_file());
  const auto dma = nlohmann::json::parse(slurp(d / "summary.json")), fifo = nlohmann::json::parse(slurp(f / "summary.json"));
  EXPECT_EQ(fifo["accelerator"]["integration"], "axis_fifo");
  const auto& co = fifo["accelerator"]["cosim_offload"];
  EXPECT_TRUE(co["map_equals_software"].get<bool>());
  // The kernel stalls on the full receive FIFO. The fast register path keeps to every
  // access waited on, and the transaction-level model to the RTL.
  EXPECT_NEAR(co["seconds"].get<double>(), co["exact_seconds"].get<double>(), 0.005 * co["exact_seconds"].get<double>());
  EXPECT_NEAR(co["ip_model_seconds"].get<double>(), co["exact_seconds"].get<double>(), 0.005 * co["exact_seconds"].get<double>());
  EXPECT_GT(co["seconds"].get<double>(), dma["accelerator"]["cosim_offload"]["seconds"].get<double>());
  const auto& all = fifo["accelerator"]["cosim_all_scans"];
  EXPECT_EQ(all["offloads"].get<uint64_t>(), fifo["workload"]["fine_grid_calls"].get<uint64_t>());
  // At least every word sent (the grid and its two sizes) at 150 ns more than by DMA.
  const double words_in = fifo["workload"]["fine_grid_cells"].get<double>() + 2 * all["offloads"].get<double>();
  EXPECT_GT(all["total_s"].get<double>(), dma["accelerator"]["cosim_all_scans"]["total_s"].get<double>() + words_in * 150e-9);
  EXPECT_NE(slurp(f / "report.md").find("the AXI4-Stream FIFO by programmed I/O"), std::string::npos);
  // A store-and-forward receive FIFO cannot take a map: refused at the key.
  std::string cfg = variant("integration: axi_dma ", "integration: axis_fifo ", "slam-fifo-sf");
  {
    std::string t = slurp(cfg);
    t.replace(t.find("receive: cut_through"), 20, "receive: store_and_forward");
    std::ofstream(cfg) << t;
  }
  EXPECT_EQ(cosim("run " + cfg + " --out " + (f.string() + "-sf")), 2);
  const std::string err = slurp(stderr_file());
  EXPECT_TRUE(std::regex_search(err, std::regex(R"(\.test-slam-fifo-sf\.yaml:\d+:\d+: axis_fifo\.receive: )"))) << err;
}

// workload.odometry_noise on a real log's odometry: both ATEs in the summary, the noise
// echoed, the report's wording following the scan count. On scans without odometry, and
// with a misspelt key, it is refused.
TEST(SlamCli, OdometryNoiseOnARealLog) {
  const std::string log = std::string(COSIM_SHARED_DATA) + "/carmen/intel-corrected.log";
  if (!fs::exists(log)) GTEST_SKIP() << "no ../shared/data (CARMEN log absent)";
  const std::string noise = "  hall_m: 38\n  odometry_noise: {translation: 0.05, rotation_deg_per_m: 2, seed: 3}";
  std::string cfg = variant("  hall_m: 38", noise, "slam-noise");
  {
    std::string t = slurp(cfg);
    t.replace(t.find("scans: synthetic "), 17, "scans: " + log + " ");
    std::ofstream(cfg) << t;
  }
  const fs::path out = fs::temp_directory_path() / "cosim-slam-noise";
  ASSERT_EQ(cosim("run " + cfg + " --out " + out.string()), 0) << slurp(stderr_file());
  const auto s = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(s["workload"]["scans"].get<int>(), 40);
  EXPECT_EQ(s["workload"]["odometry_noise"]["seed"].get<int>(), 3);
  EXPECT_GT(s["trajectory"]["prior_ate_rmse_m"].get<double>(), 0.01);  // the noise is there
  EXPECT_LT(s["trajectory"]["ate_rmse_m"].get<double>(), s["trajectory"]["prior_ate_rmse_m"].get<double>());
  const std::string report = slurp(out / "report.md");
  EXPECT_NE(report.find("40-scan total by the document's method"), std::string::npos) << report;
  EXPECT_NE(report.find("the odometry alone (with 5 % translation and 2 degrees a metre of noise, seed 3)"), std::string::npos);
  // The plot's path is the aligned one: its error column's RMS is the ATE.
  std::ifstream dat(out / "trajectory.dat");
  std::string line;
  std::getline(dat, line);
  EXPECT_NE(line.find("aligned"), std::string::npos);
  double sum = 0, k, x, y, rx, ry, e;
  int n = 0;
  while (dat >> k >> x >> y >> rx >> ry >> e) {
    sum += e * e;
    ++n;
  }
  ASSERT_EQ(n, 40);
  EXPECT_NEAR(std::sqrt(sum / n), s["trajectory"]["ate_rmse_m"].get<double>(), 1e-5);
  // Beside it, the estimate and the prior with the log's timestamps, in the TUM format.
  const auto scans = sw::read_carmen(log).scans;
  for (const char* f : {"trajectory.tum", "prior.tum"}) {
    std::ifstream tum(out / f);
    ASSERT_TRUE(tum) << f;
    std::getline(tum, line);
    EXPECT_EQ(line.rfind("# timestamp tx ty tz qx qy qz qw", 0), 0u) << f;
    double t, tx, ty, tz, qx, qy, qz, qw;
    int rows = 0;
    while (tum >> t >> tx >> ty >> tz >> qx >> qy >> qz >> qw) {
      EXPECT_NEAR(t, scans[size_t(rows)].timestamp, 1e-6) << f << " row " << rows;
      EXPECT_NEAR(qz * qz + qw * qw, 1, 1e-6);
      ++rows;
    }
    EXPECT_EQ(rows, 40) << f;
  }
}

TEST(SlamCli, OdometryNoiseIsRefusedWhereItCannotApply) {
  const fs::path out = fs::temp_directory_path() / "cosim-slam-noise-bad";
  fs::remove_all(out);
  const auto synthetic = variant("  hall_m: 38", "  hall_m: 38\n  odometry_noise: {translation: 0.05, rotation_deg_per_m: 2}",
                                 "slam-noise-synthetic");
  EXPECT_EQ(cosim("run " + synthetic + " --out " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(slurp(stderr_file()).find("workload.odometry_noise: the scans (synthetic) carry no odometry"), std::string::npos)
      << slurp(stderr_file());
  const auto misspelt = variant("  hall_m: 38", "  hall_m: 38\n  odometry_noise: {translation: 0.05, rotation_deg_per_metre: 2}",
                                "slam-noise-misspelt");
  EXPECT_EQ(cosim("run " + misspelt + " --out " + out.string()), 2);
  const std::string err = slurp(stderr_file());
  EXPECT_TRUE(std::regex_search(err, std::regex(R"(\.test-slam-noise-misspelt\.yaml:\d+:\d+: workload\.odometry_noise\.)"))) << err;
  EXPECT_NE(err.find("rotation_deg_per_m"), std::string::npos) << err;
}

TEST(SlamCli, BadConfigIsRefusedWithItsPosition) {
  const auto cfg = variant("max_dist: 10", "max_dist: 12", "slam-bad");
  const fs::path out = fs::temp_directory_path() / "cosim-slam-bad";
  fs::remove_all(out);
  EXPECT_EQ(cosim("run " + cfg + " --out " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
  const std::string err = slurp(stderr_file());
  EXPECT_TRUE(std::regex_search(err, std::regex(R"(\.test-slam-bad\.yaml:\d+:\d+: slam\.max_dist: the EDT kernel is built for max_dist 10)")))
      << err;
}

// The document's Figure 15 failure: the EDT IP's TLAST unconnected. The run must end with
// exit status 3 and a diagnosis naming the S2MM channel and the missing TLAST, found in
// simulated time.
// With --trace, the EDT kernel's waves of the failing offload are left to look at.
TEST(SlamCli, MissingTlastIsASimulationFaultNamingS2mm) {
  const auto cfg = variant("tlast: connected", "tlast: unconnected", "slam-no-tlast");
  const fs::path out = fs::temp_directory_path() / "cosim-slam-no-tlast";
  const fs::path waves = fs::temp_directory_path() / "cosim-slam-no-tlast-waves";
  fs::remove_all(out);
  fs::remove_all(waves);
  fs::create_directories(waves);
  EXPECT_EQ(cosim("run " + cfg + " --out " + out.string() + " --trace " + (waves / "w.fst").string()), 3);
  EXPECT_FALSE(fs::exists(out));
  const std::string err = slurp(stderr_file());
  EXPECT_NE(err.find("simulation fault at t="), std::string::npos) << err;
  EXPECT_NE(err.find("S2MM channel busy"), std::string::npos) << err;
  EXPECT_NE(err.find("no TLAST"), std::string::npos) << err;
  const fs::path fst = waves / "w.edt.fst", vcd = waves / "w.vcd";
  ASSERT_TRUE(fs::exists(fst));
  ASSERT_EQ(std::system(("fst2vcd " + fst.string() + " > " + vcd.string() + " 2>/dev/null").c_str()), 0)
      << "fst2vcd (Debian gtkwave) is needed: scripts/setup.sh installs it";
  const std::string text = slurp(vcd);
  EXPECT_NE(text.find("m_axis_tlast_o"), std::string::npos);
  EXPECT_NE(text.find("m_axis_tvalid_o"), std::string::npos);
}

TEST(SlamCli, TraceBelowAFileExitsTwoWritingNothing) {
  const auto cfg = variant("", "", "slam-bad-trace");
  const fs::path out = fs::temp_directory_path() / "cosim-slam-bad-trace", file = out.string() + ".file";
  fs::remove_all(out);
  std::ofstream(file) << "x";
  EXPECT_EQ(cosim("run " + cfg + " --out " + out.string() + " --trace " + (file / "w.fst").string()), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(slurp(stderr_file()).find("--trace " + file.string() + ": exists and is not a directory"), std::string::npos)
      << slurp(stderr_file());
}

// Bad scan files: one line naming file and line, exit 2, nothing written.
TEST(SlamCli, BadScanFileExitsTwoNamingFileAndLine) {
  const fs::path csv = fs::temp_directory_path() / "cosim-bad-scans.csv";
  {
    std::ofstream f(csv);
    for (int i = 0; i < 1079; ++i) f << (i ? "," : "") << "1.5";
    f << "\n1.0,2.0\n";
  }
  const auto cfg = variant("scans: synthetic ", "scans: " + csv.string() + " ", "slam-bad-csv");
  const fs::path out = fs::temp_directory_path() / "cosim-slam-bad-csv";
  fs::remove_all(out);
  EXPECT_EQ(cosim("run " + cfg + " --out " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
  const std::string err = slurp(stderr_file());
  EXPECT_NE(err.find("cosim-bad-scans.csv:2: 2 ranges, expected 1079"), std::string::npos) << err;
}

// The desktop's build is an open reading: each other build's table is charged the same
// counts at the same cpi_scale, so the unoptimised one costs more, and its EDT share is
// its own; a table that does not exist is refused where it is named.
TEST(SlamCli, OtherDesktopBuildsAreReportedBesideTheDefault) {
  const auto cfg = variant("", "", "desktop-builds");
  const fs::path out = fs::temp_directory_path() / "cosim-slam-builds";
  ASSERT_EQ(cosim("run " + cfg + " --out " + out.string()), 0) << slurp(stderr_file());
  const auto s = nlohmann::json::parse(slurp(out / "summary.json"));
  ASSERT_EQ(s["desktop_builds"].size(), 1u);
  const auto& o0 = s["desktop_builds"][0];
  EXPECT_EQ(o0["mixes"], "x86_64-gcc12-O0");
  EXPECT_GT(o0["total_s"].get<double>(), 2 * s["figures"]["desktop.sw.total_s"].get<double>());
  EXPECT_NEAR(o0["edt2_share"].get<double>(), o0["edt2_s"].get<double>() / o0["total_s"].get<double>(), 1e-12);
  EXPECT_NE(o0["edt2_share"].get<double>(), s["figures"]["desktop.sw.edt2_share"].get<double>());
  EXPECT_TRUE(o0["compute_bound"].is_boolean());

  const auto bad = variant("desktop_other_mixes: [x86_64-gcc12-O0]", "desktop_other_mixes: [x86_64-gcc12-O1]", "builds-bad");
  EXPECT_EQ(cosim("run " + bad + " --out " + (fs::temp_directory_path() / "cosim-never").string()), 2);
  EXPECT_TRUE(std::regex_search(slurp(stderr_file()),
                                std::regex(R"(\.test-builds-bad\.yaml:\d+:\d+: platforms\.desktop_other_mixes: no mix table x86_64-gcc12-O1)")))
      << slurp(stderr_file());
}
