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

void SimulatedXillybus::spend(uint64_t ps) {
  if (ps) sc_core::wait(sc_time(double(ps), SC_PS));
}

void SimulatedXillybus::account(const sw::OpMix& executed) {
  const uint64_t ps = cpu_.picoseconds(executed);
  cpu_busy_ps_ += ps;
  spend(ps);
}

void SimulatedXillybus::concurrently(const std::vector<std::function<void()>>& threads) {
  // Each thread becomes a SystemC process (on its own A9 core: there are as many
  // threads as cores in every use); the caller waits until the last one ends.
  size_t running = threads.size();
  sc_core::sc_event finished;
  for (const auto& t : threads)
    sc_core::sc_spawn([&, t] {
      t();
      if (--running == 0) finished.notify(sc_core::SC_ZERO_TIME);
    });
  if (running) sc_core::wait(finished);
}

void SimulatedXillybus::mark(const std::string& label) { marks_.push_back({label, now_ps()}); }

size_t SimulatedXillybus::write(int fd, const void* buf, size_t n) {
  Endpoint& e = *open_.at(size_t(fd));
  const uint64_t call = static_cast<uint64_t>(std::llround(
      (p_.call_latency_s + double(n) / p_.copy_bytes_per_s) * 1e12));
  call_ps_ += call;
  cpu_busy_ps_ += call;
  spend(call);
  const auto* w = static_cast<const uint32_t*>(buf);
  for (size_t i = 0; i < n / 4; ++i) {
    while (e.fifo->size() >= capacity_words()) {
      waiting_on_ = "write to " + e.path + " (buffers full)";
      sc_core::wait(pl_.progress);
    }
    waiting_on_.clear();
    e.last_ps = std::max(now_ps(), e.last_ps) + word_ps_;
    e.fifo->push({w[i], false, e.last_ps});
    pl_.fifo_changed.notify(sc_core::SC_ZERO_TIME);
  }
  bytes_down_ += n;
  return n;
}

size_t SimulatedXillybus::read(int fd, void* buf, size_t n) {
  Endpoint& e = *open_.at(size_t(fd));
  const uint64_t latency = static_cast<uint64_t>(std::llround(p_.call_latency_s * 1e12));
  call_ps_ += latency;
  cpu_busy_ps_ += latency;
  spend(latency);
  auto* w = static_cast<uint32_t*>(buf);
  size_t got = 0;
  while (got < n / 4 && !e.eof) {
    while (e.fifo->empty()) {
      waiting_on_ = "read from " + e.path;
      sc_core::wait(pl_.progress);
    }
    waiting_on_.clear();
    const Beat b = e.fifo->front();
    // The core moves a word once the kernel has produced it and the previous word is out.
    const uint64_t arrive = std::max(b.visible_ps, e.last_ps + word_ps_);
    if (arrive > now_ps()) sc_core::wait(sc_time(double(arrive - now_ps()), SC_PS));
    e.fifo->pop();
    pl_.fifo_changed.notify(sc_core::SC_ZERO_TIME);
    e.last_ps = arrive;
    w[got++] = b.data;
    e.eof = b.last;
  }
  const uint64_t copy = static_cast<uint64_t>(std::llround(double(got * 4) / p_.copy_bytes_per_s * 1e12));
  call_ps_ += copy;
  cpu_busy_ps_ += copy;
  spend(copy);
  bytes_up_ += got * 4;
  return got * 4;
}

}  // namespace models
