// Benchmark (not a test): cycles per second of a Verilated kernel stepped in a bare C++
// loop against the same kernel stepped inside the co-simulation (cosim run), printed
// side by side. Usage: bench_kernel_stepping [points]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "models/axis_fifo.h"
#include "models/stream_kernel.h"
#include "sw/pointcloud.h"

// SystemC's library owns main() and calls sc_main().
extern "C" int sc_main(int argc, char** argv) {
  const uint64_t points = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 205300;
  sw::SceneParams sp;
  sp.points = points;
  const auto cloud = sw::synthetic_scene(sp);
  auto k = models::make_kernel("og");
  models::AxisFifo in("in", 1 << 30), out("out", 1 << 30);
  k->bind_input(0, &in);
  k->bind_output(&out);
  auto f = [](float v) { uint32_t u; std::memcpy(&u, &v, 4); return u; };
  for (uint32_t w : {f(0.5f), f(40), f(40), 120u, 120u, uint32_t(cloud.size())}) in.push({w, false, 0});
  for (const auto& p : cloud) for (float v : {p.x, p.y, p.z}) in.push({f(v), false, 0});
  const auto t0 = std::chrono::steady_clock::now();
  uint64_t c = 0;
  while (out.pushed() < 120u * 120u || !k->idle()) k->cycle(c, c * 10000, 10000), ++c;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("bare C++ loop: og kernel, %llu cycles in %.3f s = %.1f Mcycles/s\n",
              (unsigned long long)c, s, c / s / 1e6);
  return 0;
}
