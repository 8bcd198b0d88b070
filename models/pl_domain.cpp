#include "models/pl_domain.h"

#include <cmath>

namespace models {

using sc_core::SC_PS;
using sc_core::sc_time;

PlDomain::PlDomain(sc_core::sc_module_name name, double clock_hz, uint64_t quantum_cycles)
    : sc_module(name),
      period_ps_(static_cast<uint64_t>(std::llround(1e12 / clock_hz))),
      quantum_(quantum_cycles) {
  SC_THREAD(run);
}

bool PlDomain::frozen() const {
  for (const StreamKernel* k : kernels_)
    if (!k->frozen()) return false;
  return true;
}

uint64_t PlDomain::output_pops() const {
  uint64_t n = 0;
  for (const AxisFifo* f : outputs_) n += f->popped();
  return n;
}

void PlDomain::run() {
  const auto now_ps = [] { return static_cast<uint64_t>(sc_core::sc_time_stamp().value()); };
  // The next multiple of the quantum: kept, not divided for, on the per-cycle path.
  uint64_t boundary = (cycle_ / quantum_ + 1) * quantum_;
  for (;;) {
    const uint64_t t = cycle_ * period_ps_;
    for (StreamKernel* k : kernels_) k->cycle(cycle_, t, period_ps_);
    ++cycle_;
    ++stepped_;
    const bool at_boundary = cycle_ == boundary;  // cycle_ % quantum_ == 0
    if (at_boundary) boundary += quantum_;
    if (!at_boundary && !frozen()) continue;
    const uint64_t local = cycle_ * period_ps_;
    const uint64_t popped = output_pops();
    if (local > now_ps()) wait(sc_time(double(local - now_ps()), SC_PS));
    progress.notify(sc_core::SC_ZERO_TIME);
    if (on_progress_ && now_ps() >= next_progress_ps_) {
      on_progress_();
      next_progress_ps_ = now_ps() + 10'000'000'000ull;  // 10 ms
    }
    if (!frozen()) continue;
    // The PS side took a beat while the domain waited for its time above: it notified
    // fifo_changed before the domain listened, and a kernel frozen on that full output
    // would sleep for ever. (A beat pushed meanwhile is seen below.)
    if (output_pops() != popped) continue;
    // Sleep until the PS side moves a beat, or the earliest future beat becomes visible.
    // A beat already visible gets a cycle for a kernel to take it; one a frozen kernel
    // still leaves there (its output is full) wakes nothing, or the domain would step a
    // cycle at a time through a deadlock.
    uint64_t next = UINT64_MAX, moved = 0;
    bool visible_waiting = false;
    for (const AxisFifo* f : inputs_) {
      moved += f->pushed() + f->popped();
      if (f->empty()) continue;
      if (f->front().visible_ps > now_ps()) next = std::min(next, f->front().visible_ps);
      else visible_waiting = true;
    }
    if (visible_waiting && moved != moved_when_frozen_) {
      moved_when_frozen_ = moved;
      continue;
    }
    moved_when_frozen_ = moved;
    if (next == UINT64_MAX) wait(fifo_changed);
    else if (next > now_ps()) wait(sc_time(double(next - now_ps()), SC_PS), fifo_changed);
    cycle_ = std::max(cycle_, (now_ps() + period_ps_ - 1) / period_ps_);
    boundary = (cycle_ / quantum_ + 1) * quantum_;
  }
}

}  // namespace models
