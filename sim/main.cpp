// cosim: co-simulation of FPGA-accelerated perception systems.
//   cosim run CONFIG --out DIR [--trace FILE.fst]
//   cosim reproduce --out DIR [--paper cabanes2019]
// Exit status: 0 success, 2 bad input, 3 simulation fault, 1 anything else.
#include <stdlib.h>
#include <unistd.h>

#include <systemc>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "sim/check.h"
#include "sim/edge.h"
#include "sim/lidar_server.h"
#include "sim/experiment.h"
#include "sim/report.h"
#include "sw/accelerated.h"

int sc_main(int argc, char** argv) {
  // stderr carries cosim's own diagnostics only: no SystemC banner, no note that the
  // simulation was stopped (the CPU thread always ends it with sc_stop).
  sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  CLI::App app{"cosim: cycle-approximate HW/SW co-simulation of FPGA accelerators (Verilated RTL "
               "kernels in SystemC models of the Zynq PS, Xillybus and AXI4-Stream)"};
  app.require_subcommand(1);
  std::string config, out, trace, paper = "cabanes2019";
  auto* run = app.add_subcommand("run", "run one experiment config");
  run->add_option("config", config, "experiment YAML (configs/experiments/)")->required();
  run->add_option("--out", out, "output directory (summary.json, report.md, host.json)")->required();
  run->add_option("--trace", trace, "write the kernels' waves (FST, first 2M cycles) to FILE.KERNEL.fst");
  auto* rep = app.add_subcommand("reproduce", "reproduce a paper's published figures");
  rep->add_option("--out", out, "output directory (figures.json, REPRODUCTION.md)")->required();
  rep->add_option("--paper", paper, "cabanes2019 (ZedBoard segmentation) or nus2024 (SLAM on the KV260)");
  sim::LidarServerOptions lidar;
  auto* srv = app.add_subcommand("lidar-server", "serve LIDAR scans over HTTP, as the NUS document's simulator does");
  srv->add_option("--port", lidar.port, "TCP port (default 8080; 0 picks a free one)");
  srv->add_option("--bind", lidar.bind, "address to listen on (default 127.0.0.1)");
  srv->add_option("--dataset", lidar.dataset, "CSV (a scan a row) or CARMEN .log; default: the synthetic museum");
  srv->add_option("--pace", lidar.pace_hz, "serve scan k no sooner than k / RATE s after start (the sensor's 10 Hz)");
  sim::EdgeServerOptions edge_opts;
  auto* edge_srv = app.add_subcommand("edge-server", "run the SLAM for scans POSTed to /scan?param=N, answer the pose");
  edge_srv->add_option("--port", edge_opts.port, "TCP port (default 8081; 0 picks a free one)");
  edge_srv->add_option("--bind", edge_opts.bind, "address to listen on (default 127.0.0.1)");
  sim::Esp32ClientOptions esp;
  auto* esp_cli = app.add_subcommand("esp32-client", "the ESP32's loop: scans from the LIDAR server to the edge, poses back");
  esp_cli->add_option("--lidar", esp.lidar, "LIDAR server URL");
  esp_cli->add_option("--edge", esp.edge, "edge server URL");
  esp_cli->add_option("--first", esp.first, "first scan number (default 1)");
  esp_cli->add_option("--scans", esp.scans, "how many scans (default 1000)");
  sim::CheckOptions check_opts;
  check_opts.baselines_dir = std::string(COSIM_SOURCE_DIR) + "/results/baselines";
  auto* chk = app.add_subcommand("check", "regress kernel cycles (exact) and modelled times against results/baselines/");
  chk->add_flag("--update", check_opts.update, "rewrite the baselines with this build's values");
  chk->add_option("--baselines", check_opts.baselines_dir, "directory with baselines.yaml");
  chk->add_option("--junit", check_opts.junit_path, "also write the comparison as JUnit XML");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    fmt::print(stderr, "cosim: {}\n", e.what());
    return 2;
  }
  sim::RunOptions opts;
  opts.trace_path = trace;
  opts.progress = ::isatty(2);
  try {
    if (*chk) return sim::check(check_opts);
    if (*srv) return sim::run_lidar_server(lidar);
    if (*edge_srv) return sim::run_edge_server(edge_opts);
    if (*esp_cli) return sim::run_esp32_client(esp);
    if (*run && sim::is_slam_experiment(config)) {
      const sim::SlamExperiment e = sim::load_slam_experiment(config);
      sim::write_slam_run(out, e, opts);
    } else if (*run) {
      const sim::Experiment e = sim::load_experiment(config);
      sim::write_run(out, e, sim::run_experiment(e, opts));
    } else {
      sim::reproduce(paper, out, opts);
    }
    return 0;
  } catch (const sw::InputError& e) {  // bad config or data
    fmt::print(stderr, "cosim: {}\n", e.what());
    return 2;
  } catch (const sim::SimulationFault& e) {
    fmt::print(stderr, "cosim: {}\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    fmt::print(stderr, "cosim: error: {}\n", e.what());
    return 1;
  }
}

// Ours rather than libsystemc's main(): SystemC prints its banner before sc_main runs,
// unless told otherwise first.
int main(int argc, char** argv) {
  ::setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  return sc_core::sc_elab_and_sim(argc, argv);
}
