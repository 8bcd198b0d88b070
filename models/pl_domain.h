// The programmable logic's clock domain: one SystemC thread steps every kernel of the
// domain cycle by cycle in C++ and synchronises with SystemC time once per quantum, or
// sooner when every kernel is idle or frozen on a FIFO (then it sleeps until a FIFO
// changes or a beat becomes visible). FIFOs between kernels of the domain need no
// synchronisation at all; FIFOs to the PS carry visibility times (axis_fifo.h).
#pragma once
#include <functional>
#include <memory>
#include <vector>

#include <systemc>

#include "models/stream_kernel.h"

namespace models {

class PlDomain : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(PlDomain);
  PlDomain(sc_core::sc_module_name name, double clock_hz, uint64_t quantum_cycles);

  void add_kernel(StreamKernel* k) { kernels_.push_back(k); }
  // FIFOs a party outside the domain writes: their future beats set a wake-up time.
  void watch_input(AxisFifo* f) { inputs_.push_back(f); }
  // FIFOs a party outside the domain drains: a pop while the domain waits for its time to
  // come, before it listens for fifo_changed again, still unfreezes a kernel stuck on it.
  void watch_output(AxisFifo* f) { outputs_.push_back(f); }
  uint64_t period_ps() const { return period_ps_; }
  uint64_t cycle() const { return cycle_; }
  // Cycles the domain has stepped its kernels through; it stops stepping when all of them
  // are idle or frozen on a FIFO. A PS polling a device can tell from it that the PL is
  // still computing (an EDT of a large map sends nothing for a second).
  uint64_t stepped_cycles() const { return stepped_; }
  // Called at a synchronisation once every 10 ms of simulated time: progress display.
  // From here rather than a process of its own, which would keep time moving and turn a
  // deadlock into a time-out.
  void on_progress(std::function<void()> f) { on_progress_ = std::move(f); }

  sc_core::sc_event fifo_changed;  // notified by the PS side on every push or pop
  sc_core::sc_event progress;      // notified at every synchronisation

 private:
  void run();
  bool frozen() const;
  uint64_t output_pops() const;

  uint64_t period_ps_;
  uint64_t quantum_;
  uint64_t cycle_ = 0, stepped_ = 0;
  std::vector<StreamKernel*> kernels_;
  std::vector<AxisFifo*> inputs_, outputs_;
  std::function<void()> on_progress_;
  uint64_t next_progress_ps_ = 0;
  uint64_t moved_when_frozen_ = UINT64_MAX;  // the input FIFOs' beats in and out, last frozen
};

}  // namespace models
