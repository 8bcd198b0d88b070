#include "models/xillybus.h"

#include <cmath>
#include <cstring>

#include <systemc>

namespace models {

using sc_core::SC_PS;
using sc_core::sc_time;

SimulatedXillybus::SimulatedXillybus(XillybusParams p, const CpuCost& cpu, PlDomain& pl)
    : p_(p), cpu_(cpu), pl_(pl),
      word_ps_(static_cast<uint64_t>(std::llround(4.0 / p.bandwidth_bytes_per_s * 1e12))) {}

void SimulatedXillybus::add_downstream(const std::string& path, AxisFifo* fifo) {
  endpoints_[path] = {path, fifo, true};
}
void SimulatedXillybus::add_upstream(const std::string& path, AxisFifo* fifo) {
  endpoints_[path] = {path, fifo, false};
}

int SimulatedXillybus::open(const std::string& path) {
  auto it = endpoints_.find(path);
  if (it == endpoints_.end()) return -1;
  open_.push_back(&it->second);
  return static_cast<int>(open_.size() - 1);
}

void SimulatedXillybus::close(int) {}

uint64_t SimulatedXillybus::to_ps(double seconds) {
  return static_cast<uint64_t>(std::llround(seconds * 1e12));
}

void SimulatedXillybus::wait_until(uint64_t t_ps) {
  if (t_ps > now_ps()) sc_core::wait(sc_time(double(t_ps - now_ps()), SC_PS));
}

// The code's computation since its last device call is charged when it next calls in
// (or marks a timestamp), in the same SystemC wait as the call: one context switch per
// call instead of two. Each thread (SystemC process) has its own account.
uint64_t& SimulatedXillybus::pending() {
  return pending_ps_[sc_core::sc_get_current_process_handle().get_process_object()];
}

void SimulatedXillybus::account(const sw::OpMix& executed) {
  const uint64_t ps = cpu_.picoseconds(executed);
  cpu_busy_ps_ += ps;
  pending() += ps;
}

uint64_t SimulatedXillybus::take_pending() {
  uint64_t& p = pending();
  const uint64_t t = p;
  p = 0;
  return t;
}

void SimulatedXillybus::concurrently(const std::vector<std::function<void()>>& threads) {
  // Each thread becomes a SystemC process (on its own A9 core: there are as many
  // threads as cores in every use); the caller waits until the last one ends.
  wait_until(now_ps() + take_pending());
  size_t running = threads.size();
  sc_core::sc_event finished;
  for (const auto& t : threads)
    sc_core::sc_spawn([&, t] {
      t();
      wait_until(now_ps() + take_pending());
      if (--running == 0) finished.notify(sc_core::SC_ZERO_TIME);
    });
  if (running) sc_core::wait(finished);
}

void SimulatedXillybus::mark(const std::string& label) {
  wait_until(now_ps() + take_pending());
  marks_.push_back({label, now_ps(), cpu_busy_ps_});
}

size_t SimulatedXillybus::write(int fd, const void* buf, size_t n) {
  Endpoint& e = *open_.at(size_t(fd));
  const uint64_t call = to_ps(p_.call_latency_s + double(n) / p_.copy_bytes_per_s);
  call_ps_ += call;
  cpu_busy_ps_ += call;
  // The words reach the DMA buffers once the call has copied them.
  uint64_t ready = now_ps() + take_pending() + call;
  const auto* w = static_cast<const uint32_t*>(buf);
  for (size_t i = 0; i < n / 4; ++i) {
    while (e.fifo->size() >= capacity_words()) {
      waiting_on_ = "write to " + e.path + " (buffers full)";
      pl_.fifo_changed.notify(sc_core::SC_ZERO_TIME);
      sc_core::wait(pl_.progress);
      ready = std::max(ready, now_ps());
    }
    waiting_on_.clear();
    e.last_ps = std::max(ready, e.last_ps) + word_ps_;
    e.fifo->push({w[i], false, e.last_ps});
  }
  pl_.fifo_changed.notify(sc_core::SC_ZERO_TIME);
  wait_until(ready);
  bytes_down_ += n;
  return n;
}

size_t SimulatedXillybus::read(int fd, void* buf, size_t n) {
  Endpoint& e = *open_.at(size_t(fd));
  const uint64_t latency = to_ps(p_.call_latency_s);
  call_ps_ += latency;
  cpu_busy_ps_ += latency;
  uint64_t done = now_ps() + take_pending() + latency;
  auto* w = static_cast<uint32_t*>(buf);
  size_t got = 0;
  while (got < n / 4 && !e.eof) {
    while (e.fifo->empty()) {
      waiting_on_ = "read from " + e.path;
      sc_core::wait(pl_.progress);
    }
    waiting_on_.clear();
    const Beat b = e.fifo->pop();
    // The core moves a word once the kernel has produced it and the previous word is out;
    // the call returns once the last word it takes is in.
    e.last_ps = std::max(b.visible_ps, e.last_ps + word_ps_);
    done = std::max(done, e.last_ps);
    w[got++] = b.data;
    e.eof = b.last;
  }
  pl_.fifo_changed.notify(sc_core::SC_ZERO_TIME);
  const uint64_t copy = to_ps(double(got * 4) / p_.copy_bytes_per_s);
  call_ps_ += copy;
  cpu_busy_ps_ += copy;
  wait_until(done + copy);
  bytes_up_ += got * 4;
  return got * 4;
}

}  // namespace models
