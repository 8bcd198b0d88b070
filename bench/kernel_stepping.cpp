// Benchmark (not a test): the occupancy-grid kernel on the full Table I workload, stepped
// (1) in a bare C++ loop and (2) inside the co-simulation's PL clock domain (SystemC
// thread, 1000-cycle quantum, FIFO visibility checks), and the ratio of the two.
// Issue 2 asks for (2) >= 80 % of (1). Each is the best of five runs, against noise from
// other processes. Usage: bench_kernel_stepping [points]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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

  constexpr int kRuns = 5;
  double bare_s = 1e300;
  uint64_t c = 0;
  for (int r = 0; r < kRuns; ++r) {
    auto bare = models::make_kernel("og");
    models::AxisFifo in("in", 1 << 30), out("out", 1 << 30);
    bare->bind_input(0, &in);
    bare->bind_output(&out);
    fill(in, cloud);
    const auto t0 = std::chrono::steady_clock::now();
    c = 0;
    while (out.pushed() < 120u * 120u || !bare->idle()) bare->cycle(c, c * 10000, 10000), ++c;
    bare_s = std::min(bare_s, seconds_since(t0));
  }

  // The same kernel in the PL domain, given the workload five times over; a monitor
  // process notes the host time at which each run ends.
  auto k = models::make_kernel("og");
  models::AxisFifo in("in", 1 << 30), out("out", 1 << 30);
  k->bind_input(0, &in);
  k->bind_output(&out);
  for (int r = 0; r < kRuns; ++r) fill(in, cloud);
  models::PlDomain pl("pl", 100e6, 1000);
  pl.add_kernel(k.get());
  pl.watch_input(&in);
  std::vector<std::chrono::steady_clock::time_point> ends;
  models::FunctionThread monitor("monitor", [&] {
    ends.push_back(std::chrono::steady_clock::now());
    while (ends.size() <= size_t(kRuns)) {
      wait(pl.progress);
      size_t finished = 0;
      for (const auto& r : k->runs()) finished += r.cycles != 0;
      while (ends.size() <= finished) ends.push_back(std::chrono::steady_clock::now());
    }
    sc_core::sc_stop();
  });
  sc_core::sc_start();
  double cosim_s = 1e300;
  for (size_t i = 1; i < ends.size(); ++i)
    cosim_s = std::min(cosim_s, std::chrono::duration<double>(ends[i] - ends[i - 1]).count());
  const uint64_t cosim_cycles = k->runs().empty() ? 0 : k->runs().front().cycles;

  const double bare_rate = double(c) / bare_s, cosim_rate = double(cosim_cycles) / cosim_s;
  std::printf("og kernel, %zu points\n", cloud.size());
  std::printf("  bare C++ loop      : %llu cycles in %.3f s = %6.1f Mcycles/s\n",
              (unsigned long long)c, bare_s, bare_rate / 1e6);
  std::printf("  inside co-simulation: %llu cycles in %.3f s = %6.1f Mcycles/s\n",
              (unsigned long long)cosim_cycles, cosim_s, cosim_rate / 1e6);
  std::printf("  co-simulation / bare = %.0f %% (issue 2 asks for >= 80 %%)\n", 100 * cosim_rate / bare_rate);
  return 0;
}
