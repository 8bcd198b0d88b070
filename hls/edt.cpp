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

KernelRun edt(axis& in, axis& out, EdtDirectives d) {
  const Schedule& S = kSchedule;
  static bool grid[kEdtMaxSide * kEdtMaxSide];
  static uint8_t squared[kEdtMaxSide * kEdtMaxSide];  // the output array: each cell's squared distance
  constexpr int32_t kLimit = kEdtMaxDist * kEdtMaxDist;  // at or past it, the clamp
  auto distance_bits = [](int32_t sq) { return sq < kLimit ? kSqrt.bits[sq] : hls::bits(float(kEdtMaxDist)); };
  KernelRun run;

CONFIG:
  const int32_t w = static_cast<int32_t>(in.read().data), h = static_cast<int32_t>(in.read().data);
  run.cycles += S.edt_config;

INPUT:
  for (int32_t y = 0; y < h; ++y)
    for (int32_t x = 0; x < w; ++x) {
      grid[y * kEdtMaxSide + x] = in.read().data != 0;
      run.cycles += S.edt_load;
    }
  run.cycles += S.loop_exit;  // one loop: HLS flattens the perfect nest

PROCESS:  // with merge, the output loop's body runs in here
  for (int32_t y = 0; y < h; ++y) {
    run.cycles += S.edt_row;
    for (int32_t x = 0; x < w; ++x) {
      const bool last = y == h - 1 && x == w - 1;
      int32_t best = 0;
      if (!grid[y * kEdtMaxSide + x]) {
        best = kLimit;
      WINDOW_ROWS:
        for (int32_t j = std::max(0, y - kEdtMaxDist); j <= std::min(h - 1, y + kEdtMaxDist); ++j) {
          run.cycles += S.edt_window_row;
        WINDOW_COLS:
          for (int32_t i0 = std::max(0, x - kEdtMaxDist); i0 <= std::min(w - 1, x + kEdtMaxDist); i0 += d.unroll) {
          UNROLLED:
            for (int32_t i = i0; i < i0 + d.unroll && i <= std::min(w - 1, x + kEdtMaxDist); ++i) {
              const int32_t dx = x - i, dy = y - j, sq = dx * dx + dy * dy;
              if (grid[j * kEdtMaxSide + i] && sq < best) best = sq;
            }
            run.cycles += S.edt_window_cell;
          }
          run.cycles += S.loop_exit;  // the window row's columns
        }
        run.cycles += S.loop_exit;  // the window's rows
      }
      const bool occupied = grid[y * kEdtMaxSide + x];
      if (d.merge) {
        out.write({distance_bits(best), last});
        run.cycles += occupied ? S.edt_merged_occupied : S.edt_merged_free;
      } else {
        squared[y * kEdtMaxSide + x] = static_cast<uint8_t>(best);
        run.cycles += occupied ? S.edt_occupied : S.edt_free;
      }
    }
    run.cycles += S.loop_exit;  // the row's cells
  }
  run.cycles += S.loop_exit;  // the rows
  if (d.merge) return run;

OUTPUT:
  for (int32_t y = 0; y < h; ++y) {
    run.cycles += S.edt_row;
    for (int32_t x = 0; x < w; ++x) {
      out.write({distance_bits(squared[y * kEdtMaxSide + x]), y == h - 1 && x == w - 1});
      run.cycles += S.edt_store;
    }
    run.cycles += S.loop_exit;
  }
  run.cycles += S.loop_exit;
  return run;
}

uint64_t edt_cell_cycles(bool occupied, int32_t rows, int32_t cols, EdtDirectives d) {
  const Schedule& S = kSchedule;
  if (occupied) return uint64_t(d.merge ? S.edt_merged_occupied : S.edt_occupied);
  const uint64_t groups = uint64_t((cols + d.unroll - 1) / d.unroll);
  return uint64_t(d.merge ? S.edt_merged_free : S.edt_free) +
         uint64_t(S.edt_window_row + S.loop_exit) * uint64_t(rows) +  // each row, and its columns' exit
         uint64_t(S.edt_window_cell) * uint64_t(rows) * groups + uint64_t(S.loop_exit);  // the rows' exit
}

uint64_t edt_cycles(const uint8_t* cells, int32_t w, int32_t h, EdtDirectives d) {
  const Schedule& S = kSchedule;
  const uint64_t n = uint64_t(w) * uint64_t(h);
  // Each of the processing and output loops: its rows, each row's exit from its cells, and
  // its own exit; the input loop's one exit.
  const uint64_t rows = uint64_t(S.edt_row + S.loop_exit) * uint64_t(h) + uint64_t(S.loop_exit);
  uint64_t cycles = uint64_t(S.edt_config) + uint64_t(S.edt_load) * n + uint64_t(S.loop_exit) + rows;
  if (!d.merge) cycles += rows + uint64_t(S.edt_store) * n;
  for (int32_t y = 0; y < h; ++y) {
    const int32_t rows = std::min(h - 1, y + kEdtMaxDist) - std::max(0, y - kEdtMaxDist) + 1;
    for (int32_t x = 0; x < w; ++x) {
      const int32_t cols = std::min(w - 1, x + kEdtMaxDist) - std::max(0, x - kEdtMaxDist) + 1;
      cycles += edt_cell_cycles(cells[size_t(y) * size_t(w) + size_t(x)] != 0, rows, cols, d);
    }
  }
  return cycles;
}

std::string edt_build(EdtDirectives d) {
  return std::string("edt") + (d.unroll == 1 ? "" : "_u" + std::to_string(d.unroll)) + (d.merge ? "_m" : "");
}

}  // namespace hls
