#include "hls/edt_doc.h"

#include "hls/edt.h"
#include "hls/fp32.h"
#include "hls/schedule.h"

namespace hls {

KernelRun edt_doc(axis& in, axis& out) {
  const Schedule& S = kSchedule;
  static bool grid[kEdtDocMaxSide * kEdtDocMaxSide];
  static float metric[kEdtDocMaxSide * kEdtDocMaxSide];  // the output array: metricGrid
  const float max_dist = sitofp(kEdtMaxDist);               // the document's maxDist = 10
  KernelRun run;

CONFIG:
  const int32_t w = static_cast<int32_t>(in.read().data), h = static_cast<int32_t>(in.read().data);
  run.cycles += S.edt_config;

INPUT:
  for (int32_t y = 0; y < h; ++y)
    for (int32_t x = 0; x < w; ++x) {
      grid[y * kEdtDocMaxSide + x] = in.read().data != 0;
      run.cycles += S.edt_load;
    }
  run.cycles += S.loop_exit;  // one loop: HLS flattens the perfect nest

PROCESS:
  for (int32_t y = 0; y < h; ++y) {
    run.cycles += S.edt_row;
    for (int32_t x = 0; x < w; ++x) {
      if (grid[y * kEdtDocMaxSide + x]) {
        metric[y * kEdtDocMaxSide + x] = 0.0f;
        run.cycles += S.edt_occupied;
        continue;
      }
      float min_dist = max_dist;
    SEARCH_ROWS:
      for (int32_t j = 0; j < h; ++j) {
        run.cycles += S.edt_window_row;
      SEARCH_COLS:
        for (int32_t i = 0; i < w; ++i) {
          if (!grid[j * kEdtDocMaxSide + i]) {
            run.cycles += S.edt_window_cell;
            continue;
          }
          const int32_t squared = (x - i) * (x - i) + (y - j) * (y - j);
          const float squared_f = sitofp(squared);
          run.cycles += S.edt_doc_window_hit;
          if (flt(squared_f, fmul(min_dist, min_dist))) {
            min_dist = fsqrt(squared_f);
            run.cycles += S.edt_doc_improve;
          }
        }
        run.cycles += S.loop_exit;  // the search row's columns
      }
      run.cycles += S.loop_exit;  // the search's rows
      metric[y * kEdtDocMaxSide + x] = min_dist;
      run.cycles += S.edt_free;
    }
    run.cycles += S.loop_exit;  // the row's cells
  }
  run.cycles += S.loop_exit;  // the rows

OUTPUT:
  for (int32_t y = 0; y < h; ++y) {
    run.cycles += S.edt_row;
    for (int32_t x = 0; x < w; ++x) {
      out.write({bits(metric[y * kEdtDocMaxSide + x]), y == h - 1 && x == w - 1});
      run.cycles += S.edt_doc_store;
    }
    run.cycles += S.loop_exit;
  }
  run.cycles += S.loop_exit;
  return run;
}

}  // namespace hls
