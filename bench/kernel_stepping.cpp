// Benchmark (not a test): the occupancy-grid kernel on the full Table I workload, stepped
// (1) in a bare C++ loop and (2) inside the co-simulation's PL clock domain (SystemC
// thread, 1000-cycle quantum, FIFO visibility checks), and the ratio of the two. Issue 24
// asks for (2) >= 95 % of (1) (issue 2 asked for 80 %). Five pairs of runs, each pair back
// to back, and the median pair's ratio, against noise from other processes.
// Usage: bench_kernel_stepping [points]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <functional>
#include <vector>

#include <systemc>

#include "models/axis_fifo.h"
#include "models/function_thread.h"
#include "models/pl_domain.h"
#include "models/stream_kernel.h"
#include "sw/pointcloud.h"

namespace {

void fill(models::AxisFifo& in, const sw::PointCloud& cloud) {
  auto f = [](float v) { uint32_t u; std::memcpy(&u, &v, 4); return u; };
  for (uint32_t w : {f(0.5f), f(40), f(40), 120u, 120u, uint32_t(cloud.size())}) in.push({w, false, 0});
  for (const auto& p : cloud)
    for (float v : {p.x, p.y, p.z}) in.push({f(v), false, 0});
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

extern "C" int sc_main(int argc, char** argv) {
  // The thread ends the run with sc_stop; SystemC would report that as an Info line.
  sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  sw::SceneParams sp;
  sp.points = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 205300;
  const auto cloud = sw::synthetic_scene(sp);

  // The bare loop runs between the co-simulated runs, from the monitor thread while the
  // simulation waits for it, so that each pair is measured under the same load of a
  // shared machine; the ratio is the median pair's.
  constexpr int kRuns = 5;
  uint64_t c = 0;
  auto bare_run = [&] {
    auto bare = models::make_kernel("og");
    models::AxisFifo in("in", 1 << 30), out("out", 1 << 30);
    bare->bind_input(0, &in);
    bare->bind_output(&out);
    fill(in, cloud);
    const auto t0 = std::chrono::steady_clock::now();
    c = 0;
    while (out.pushed() < 120u * 120u || !bare->idle()) bare->cycle(c, c * 10000, 10000), ++c;
    return seconds_since(t0);
  };

  // The same kernel in the PL domain, given the workload five times over; a monitor
  // process notes the host time at which each run ends, runs the bare loop, and notes
  // when the simulation resumes.
  auto k = models::make_kernel("og");
  models::AxisFifo in("in", 1 << 30), out("out", 1 << 30);
  k->bind_input(0, &in);
  k->bind_output(&out);
  for (int r = 0; r < kRuns; ++r) fill(in, cloud);
  models::PlDomain pl("pl", 100e6, 1000);
  pl.add_kernel(k.get());
  pl.watch_input(&in);
  std::vector<double> bare_s, cosim_s;
  models::FunctionThread monitor("monitor", [&] {
    auto resumed = std::chrono::steady_clock::now();
    size_t noted = 0;
    while (noted < size_t(kRuns)) {
      wait(pl.progress);
      size_t finished = 0;
      for (const auto& r : k->runs()) finished += r.cycles != 0;
      while (noted < finished) {
        cosim_s.push_back(seconds_since(resumed));
        ++noted;
        bare_s.push_back(bare_run());
        resumed = std::chrono::steady_clock::now();
      }
    }
    sc_core::sc_stop();
  });
  sc_core::sc_start();
  const uint64_t cosim_cycles = k->runs().empty() ? 0 : k->runs().front().cycles;
  std::vector<double> ratios;
  for (size_t i = 0; i < cosim_s.size() && i < bare_s.size(); ++i) ratios.push_back(bare_s[i] / cosim_s[i]);
  std::sort(ratios.begin(), ratios.end());
  const double median_ratio = ratios.empty() ? 0 : ratios[ratios.size() / 2];
  const double best_bare = *std::min_element(bare_s.begin(), bare_s.end());
  const double best_cosim = *std::min_element(cosim_s.begin(), cosim_s.end());
  std::printf("og kernel, %zu points, %d pairs of runs\n", cloud.size(), kRuns);
  std::printf("  bare C++ loop      : %llu cycles, best %.3f s = %6.1f Mcycles/s\n", (unsigned long long)c, best_bare,
              double(c) / best_bare / 1e6);
  std::printf("  inside co-simulation: %llu cycles, best %.3f s = %6.1f Mcycles/s\n", (unsigned long long)cosim_cycles,
              best_cosim, double(cosim_cycles) / best_cosim / 1e6);
  std::string pairs;
  for (size_t i = 0; i < cosim_s.size() && i < bare_s.size(); ++i)
    pairs += (i ? ", " : "") + std::to_string(int(std::lround(100 * bare_s[i] / cosim_s[i]))) + " %";
  std::printf("  co-simulation / bare = %.1f %% (median of the pairs %s; best against best %.1f %%; issue 24 asks "
              "for >= 95 %%)\n",
              100 * median_ratio * double(cosim_cycles) / double(c), pairs.c_str(),
              100 * best_bare / best_cosim * double(cosim_cycles) / double(c));
  return 0;
}
