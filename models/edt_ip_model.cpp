#include "models/edt_ip_model.h"

#include <algorithm>
#include <cmath>

#include "hls/edt.h"
#include "hls/fp32.h"
#include "hls/schedule.h"
#include "sw/edt.h"

namespace models {

EdtIpModel::EdtIpModel(sc_core::sc_module_name name, double clock_hz, AxisFifo& in, AxisFifo& out,
                       sc_core::sc_event& data_moved, sc_core::sc_event& more_data, hls::EdtDirectives directives)
    : sc_module(name), period_ps_(static_cast<uint64_t>(std::llround(1e12 / clock_hz))), in_(in), out_(out),
      data_moved_(data_moved), more_data_(more_data), directives_(directives) {
  SC_THREAD(run);
}

void EdtIpModel::run() {
  const hls::Schedule& S = hls::kSchedule;
  const auto now = [] { return static_cast<uint64_t>(sc_core::sc_time_stamp().value()); };
  // The kernel's clock: cycle c begins at c * period.
  auto take = [&](uint64_t& t) {
    while (in_.empty()) sc_core::wait(more_data_);
    const Beat b = in_.pop();
    data_moved_.notify(sc_core::SC_ZERO_TIME);
    t = std::max(t, (b.visible_ps + period_ps_ - 1) / period_ps_ * period_ps_);
    return b.data;
  };
  for (;;) {
    uint64_t t = 0;
    const auto w = static_cast<int32_t>(take(t));
    const uint64_t start = t;
    t += period_ps_;
    const auto h = static_cast<int32_t>(take(t));
    t += period_ps_;
    sw::BinaryGrid g{w, h, std::vector<uint8_t>(size_t(w) * size_t(h))};
    for (auto& c : g.cells) {
      c = take(t) != 0;
      t += uint64_t(S.edt_load) * period_ps_;
    }
    t += uint64_t(S.loop_exit) * period_ps_;
    const sw::DistanceMap d = sw::edt_exact(g, float(hls::kEdtMaxDist));
    const bool merge = directives_.merge;
    // A beat leaves in the cycle the schedule puts its stream write in: a cell's
    // second-to-last state (S_OUT or S_SOUT, or S_DECIDE for an occupied cell when
    // merged); its loop state follows.
    auto put = [&](size_t k, uint64_t cell_cycles) {
      const uint64_t write_at = t + (cell_cycles - 2) * period_ps_;
      out_.push({hls::bits(d.cells[k]), k + 1 == g.cells.size(), write_at + period_ps_});
    };
    for (int32_t y = 0; y < h; ++y) {
      t += uint64_t(S.edt_row) * period_ps_;
      const int32_t rows = std::min(h - 1, y + hls::kEdtMaxDist) - std::max(0, y - hls::kEdtMaxDist) + 1;
      for (int32_t x = 0; x < w; ++x) {
        const size_t k = size_t(y) * size_t(w) + size_t(x);
        const int32_t cols = std::min(w - 1, x + hls::kEdtMaxDist) - std::max(0, x - hls::kEdtMaxDist) + 1;
        const uint64_t cell = hls::edt_cell_cycles(g.cells[k] != 0, rows, cols, directives_);
        if (merge) put(k, cell);
        t += cell * period_ps_;
      }
      t += uint64_t(S.loop_exit) * period_ps_;
    }
    t += uint64_t(S.loop_exit) * period_ps_;
    if (!merge) {
      for (int32_t y = 0; y < h; ++y) {
        t += uint64_t(S.edt_row) * period_ps_;
        for (int32_t x = 0; x < w; ++x) {
          put(size_t(y) * size_t(w) + size_t(x), uint64_t(S.edt_store));
          t += uint64_t(S.edt_store) * period_ps_;
        }
        t += uint64_t(S.loop_exit) * period_ps_;
      }
      t += uint64_t(S.loop_exit) * period_ps_;
    }
    data_moved_.notify(sc_core::SC_ZERO_TIME);
    busy_cycles_ += (t - start) / period_ps_;
    ++runs_;
    if (t > now()) sc_core::wait(sc_core::sc_time(double(t - now()), sc_core::SC_PS));
  }
}

}  // namespace models
