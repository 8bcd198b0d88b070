#include "hls/edt.h"

#include <algorithm>
#include <cmath>

#include "hls/fp32.h"
#include "hls/schedule.h"

namespace hls {
namespace {
struct SqrtRom {
  uint32_t bits[kEdtMaxDist * kEdtMaxDist];
  SqrtRom() {
    for (int k = 0; k < kEdtMaxDist * kEdtMaxDist; ++k) bits[k] = hls::bits(std::sqrt(float(k)));
  }
};
const SqrtRom kSqrt;
}  // namespace

KernelRun edt(axis& in, axis& out, int unroll) {
  const Schedule& S = kSchedule;
  static bool grid[kEdtMaxSide * kEdtMaxSide];
  KernelRun run;

CONFIG:
  const int32_t w = static_cast<int32_t>(in.read().data), h = static_cast<int32_t>(in.read().data);
  run.cycles += S.edt_config;

LOAD:
  for (int32_t y = 0; y < h; ++y)
    for (int32_t x = 0; x < w; ++x) {
      grid[y * kEdtMaxSide + x] = in.read().data != 0;
      run.cycles += S.edt_load;
    }

CELLS:
  const uint32_t max_bits = hls::bits(float(kEdtMaxDist));
  for (int32_t y = 0; y < h; ++y) {
    run.cycles += S.edt_row;
    for (int32_t x = 0; x < w; ++x) {
      const bool last = y == h - 1 && x == w - 1;
      if (grid[y * kEdtMaxSide + x]) {
        out.write({0u, last});
        run.cycles += S.edt_cell_occupied;
        continue;
      }
      int32_t best = kEdtMaxDist * kEdtMaxDist;  // squared; at or past it, the clamp
    WINDOW_ROWS:
      for (int32_t j = std::max(0, y - kEdtMaxDist); j <= std::min(h - 1, y + kEdtMaxDist); ++j) {
        run.cycles += S.edt_window_row;
      WINDOW_COLS:
        for (int32_t i0 = std::max(0, x - kEdtMaxDist); i0 <= std::min(w - 1, x + kEdtMaxDist); i0 += unroll) {
        UNROLLED:
          for (int32_t i = i0; i < i0 + unroll && i <= std::min(w - 1, x + kEdtMaxDist); ++i) {
            const int32_t dx = x - i, dy = y - j, sq = dx * dx + dy * dy;
            if (grid[j * kEdtMaxSide + i] && sq < best) best = sq;
          }
          run.cycles += S.edt_window_cell;
        }
      }
      out.write({best < kEdtMaxDist * kEdtMaxDist ? kSqrt.bits[best] : max_bits, last});
      run.cycles += S.edt_cell_free;
    }
  }
  return run;
}

}  // namespace hls

namespace hls {

uint64_t edt_cycles(const uint8_t* cells, int32_t w, int32_t h, int unroll) {
  const Schedule& S = kSchedule;
  uint64_t cycles = uint64_t(S.edt_config) + uint64_t(S.edt_load) * uint64_t(w) * uint64_t(h) +
                    uint64_t(S.edt_row) * uint64_t(h);
  for (int32_t y = 0; y < h; ++y) {
    const int32_t rows = std::min(h - 1, y + kEdtMaxDist) - std::max(0, y - kEdtMaxDist) + 1;
    for (int32_t x = 0; x < w; ++x) {
      if (cells[size_t(y) * size_t(w) + size_t(x)]) {
        cycles += uint64_t(S.edt_cell_occupied);
        continue;
      }
      const int32_t cols = std::min(w - 1, x + kEdtMaxDist) - std::max(0, x - kEdtMaxDist) + 1;
      const uint64_t groups = uint64_t((cols + unroll - 1) / unroll);
      cycles += uint64_t(S.edt_cell_free) + uint64_t(S.edt_window_row) * uint64_t(rows) +
                uint64_t(S.edt_window_cell) * uint64_t(rows) * groups;
    }
  }
  return cycles;
}

}  // namespace hls
