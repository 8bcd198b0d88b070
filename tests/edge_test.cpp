// ESP32 + edge end to end: the LIDAR server, the edge server and the ESP32 client as three
// real processes on loopback; 50 scans; every pose equal to running the SLAM directly on
// the same scans (after their trip through the text format). Then the LIDAR server is
// killed mid-run and restarted: the client reports it, resumes, and loses no pose.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "sim/edge.h"
#include "tests/cosim_process.h"
#include "sim/lidar_server.h"
#include "sw/museum.h"
#include "sw/slam.h"

namespace {

using Process = testing_support::CosimProcess;

// The poses the SLAM gives run directly on the first n scans, as the edge receives them.
std::vector<std::string> direct_poses(int n) {
  const auto log = sw::synthetic_museum({}).log;
  sw::SlamParams p;
  p.edt = sw::EdtKind::bounded_counted;
  sw::Slam slam(log.geometry, p);
  std::vector<std::string> out;
  for (int k = 0; k < n; ++k) {
    sw::Scan s;
    s.ranges = sim::parse_scan_text(sim::scan_as_text(log.scans[size_t(k)]));
    const auto pose = slam.step(s);
    out.push_back(fmt::format("Pose X: {:.6f}\nI example: Pose Y: {:.6f}", pose.x, pose.y));
  }
  return out;
}

}  // namespace

TEST(Edge, FiftyScansThroughThreeProcessesGiveTheDirectPoses) {
  Process lidar({"cosim", "lidar-server", "--port", "0"});
  Process edge({"cosim", "edge-server", "--port", "0"});
  const int lp = lidar.port(), ep = edge.port();
  ASSERT_GT(lp, 0);
  ASSERT_GT(ep, 0);
  Process client({"cosim", "esp32-client", "--lidar", fmt::format("http://127.0.0.1:{}", lp), "--edge",
                  fmt::format("http://127.0.0.1:{}", ep), "--scans", "50"});
  const std::string log = client.rest();
  EXPECT_EQ(client.wait(), 0) << log;
  const auto expected = direct_poses(50);
  size_t at = 0;
  for (int k = 0; k < 50; ++k) {
    at = log.find(expected[size_t(k)], at);
    ASSERT_NE(at, std::string::npos) << "scan " << k + 1 << ": " << expected[size_t(k)];
  }
  EXPECT_EQ(lidar.stop(), 0);
  EXPECT_EQ(edge.stop(), 0);
}

TEST(Edge, LostLidarServerIsReportedAndTheLoopResumes) {
  const int port = 20000 + int(::getpid() % 20000);
  auto lidar = std::make_unique<Process>(std::vector<std::string>{"cosim", "lidar-server", "--port", std::to_string(port)});
  Process edge({"cosim", "edge-server", "--port", "0"});
  ASSERT_EQ(lidar->port(), port);
  const int ep = edge.port();
  Process client({"cosim", "esp32-client", "--lidar", fmt::format("http://127.0.0.1:{}", port), "--edge",
                  fmt::format("http://127.0.0.1:{}", ep), "--scans", "30"});
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(lidar->stop(), 0);  // the LIDAR server goes away mid-run...
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  lidar = std::make_unique<Process>(std::vector<std::string>{"cosim", "lidar-server", "--port", std::to_string(port)});
  EXPECT_EQ(lidar->port(), port);  // ...and comes back
  const std::string log = client.rest();
  EXPECT_EQ(client.wait(), 0) << log;
  EXPECT_NE(log.find("connection to the LIDAR server lost at scan"), std::string::npos) << log;
  EXPECT_NE(log.find("connection to the LIDAR server back, resuming at scan"), std::string::npos) << log;
  const auto expected = direct_poses(30);
  size_t at = 0;
  for (int k = 0; k < 30; ++k) {
    at = log.find(expected[size_t(k)], at);
    ASSERT_NE(at, std::string::npos) << "scan " << k + 1 << " lost";
  }
  EXPECT_EQ(lidar->stop(), 0);
  EXPECT_EQ(edge.stop(), 0);
}
