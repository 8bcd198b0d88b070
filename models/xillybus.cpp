#include "models/xillybus.h"

#include <cmath>
#include <cstring>

#include <systemc>

namespace models {

using sc_core::SC_PS;
using sc_core::sc_time;

// A beat of any width moves in one bus_clk: the stated bandwidth is 32-bit words at one a
// clock, and a narrower stream moves one of its words a clock through the same core.
SimulatedXillybus::SimulatedXillybus(XillybusParams p, const CpuCost& cpu, PlDomain& pl)
    : p_(p), cpu_(cpu), pl_(pl),
      word_ps_(CpuClock::to_ps(4.0 / p.bandwidth_bytes_per_s)) {}

void SimulatedXillybus::add_downstream(const std::string& path, AxisFifo* fifo, bool tlast_on_close) {
  Endpoint& e = endpoints_[path];
  e.path = path;
  e.fifo = fifo;
  e.downstream = true;
  e.tlast_on_close = tlast_on_close;
}
void SimulatedXillybus::add_upstream(const std::string& path, AxisFifo* fifo) {
  Endpoint& e = endpoints_[path];
  e.path = path;
  e.fifo = fifo;
  e.downstream = false;
}

int SimulatedXillybus::open(const std::string& path) {
  auto it = endpoints_.find(path);
  if (it == endpoints_.end()) return -1;
  // The end of file belongs to the open that read it (the driver clears it on open): a
  // stream opened again reads its next packet.
  it->second.moved_eof = false;
  open_.push_back(&it->second);
  return static_cast<int>(open_.size() - 1);
}

void SimulatedXillybus::close(int fd) {
  Endpoint& e = *open_.at(size_t(fd));
  if (e.holding) {
    e.held.last = true;
    e.fifo->push(e.held);
    e.holding = false;
    pl_.fifo_changed.notify(sc_core::SC_ZERO_TIME);
  }
}

void SimulatedXillybus::account(sw::Loop executed, uint64_t times) {
  sw::LoopCounts c;
  c.add(executed, times);
  cpu_.account(c);
}

void SimulatedXillybus::concurrently(const std::vector<std::function<void()>>& threads) {
  // Each thread becomes a SystemC process (on its own A9 core: there are as many
  // threads as cores in every use); the caller waits until the last one ends.
  cpu_.sync();
  size_t running = threads.size();
  sc_core::sc_event finished;
  for (const auto& t : threads)
    sc_core::sc_spawn([&, t] {
      t();
      cpu_.sync();
      if (--running == 0) finished.notify(sc_core::SC_ZERO_TIME);
    });
  if (running) sc_core::wait(finished);
}

void SimulatedXillybus::mark(const std::string& label) {
  cpu_.sync();
  marks_.push_back({label, CpuClock::now_ps(), cpu_.busy_ps()});
}

size_t SimulatedXillybus::write(int fd, const void* buf, size_t n) {
  Endpoint& e = *open_.at(size_t(fd));
  const uint64_t call = CpuClock::to_ps(p_.call_latency_s + double(n) / p_.copy_bytes_per_s);
  call_ps_ += call;
  cpu_.busy(call);
  // The words reach the DMA buffers once the call has copied them.
  uint64_t ready = CpuClock::now_ps() + cpu_.take_pending() + call;
  const size_t bytes = size_t(e.fifo->beat_bytes());
  const auto* w = static_cast<const uint8_t*>(buf);
  bool unannounced = false;  // words pushed that the PL has not been told of
  for (size_t i = 0; i < n / bytes; ++i) {
    while (e.fifo->size() >= capacity(*e.fifo)) {
      waiting_on_ = "write to " + e.path + " (buffers full)";
      // Told once: a PL with every kernel frozen then sleeps, and a full stream whose
      // reader never comes is a deadlock SystemC sees as starvation, not a busy loop.
      if (unannounced) pl_.fifo_changed.notify(sc_core::SC_ZERO_TIME);
      unannounced = false;
      sc_core::wait(pl_.progress);
      ready = std::max(ready, CpuClock::now_ps());
    }
    waiting_on_.clear();
    e.last_ps = std::max(ready, e.last_ps) + word_ps_;
    Beat b;
    std::memcpy(&b.data, w + i * bytes, bytes);
    b.visible_ps = e.last_ps;
    unannounced = true;
    if (!e.tlast_on_close) {
      e.fifo->push(std::move(b));
      continue;
    }
    if (e.holding) e.fifo->push(std::move(e.held));
    e.held = std::move(b);
    e.holding = true;
  }
  pl_.fifo_changed.notify(sc_core::SC_ZERO_TIME);
  CpuClock::wait_until(ready);
  bytes_down_ += n;
  return n;
}

uint64_t SimulatedXillybus::register_write(uint64_t t_ps) {
  const uint64_t ps = CpuClock::to_ps(p_.register_write_s);
  ++register_writes_;
  cpu_.busy(ps);
  return t_ps + ps;
}

uint64_t SimulatedXillybus::sleep_until_woken(uint64_t t_ps, uint64_t handed_ps) {
  const uint64_t isr_done = handed_ps + CpuClock::to_ps(p_.interrupt_s);
  // The ISR cleared the wait condition before the reader checked it: no sleep.
  if (isr_done <= t_ps) return t_ps;
  const uint64_t woken = isr_done + CpuClock::to_ps(p_.wakeup_s);
  read_sleep_ps_ += woken - t_ps;
  return woken;
}

bool SimulatedXillybus::move_one(Endpoint& e) {
  const Beat& b = e.fifo->at(e.handed + e.filling);
  e.last_ps = move_time(e, b);
  ++e.filling;
  e.moved_eof = b.last;
  if (e.filling < buffer_words() && !b.last) return false;
  e.handed_buffers.push_back(e.filling);
  e.handed += e.filling;
  e.filling = 0;
  return true;
}

void SimulatedXillybus::catch_up(Endpoint& e, uint64_t t_ps) {
  const uint64_t isr = CpuClock::to_ps(p_.interrupt_s);
  while (!e.moved_eof && e.handed + e.filling < e.fifo->size()) {
    const uint64_t m = move_time(e, e.fifo->at(e.handed + e.filling));
    // A buffer it would complete counts once the host has taken its interrupt.
    if (m + isr > t_ps) break;
    move_one(e);
  }
}

bool SimulatedXillybus::core_has_data(const Endpoint& e, uint64_t t_ps) const {
  if (e.filling > 0) return true;
  return e.handed + e.filling < e.fifo->size() && move_time(e, e.fifo->at(e.handed + e.filling)) <= t_ps;
}

uint64_t SimulatedXillybus::hand_over(Endpoint& e, size_t count, uint64_t request_ps, uint64_t deadline_ps) {
  auto more = [&] { return !e.moved_eof && e.handed + e.filling < e.fifo->size(); };
  for (;;) {
    if (e.filling > 0 && e.filling >= count) {
      // The requested offset reached: the partly filled buffer goes, with every word the
      // core has moved into it by then.
      const uint64_t s = std::max(e.last_ps, request_ps);
      const size_t before = e.handed;
      while (e.handed == before && more() && move_time(e, e.fifo->at(e.handed + e.filling)) <= s) move_one(e);
      if (e.handed == before) {
        e.handed_buffers.push_back(e.filling);
        e.handed += e.filling;
        e.filling = 0;
      }
      return s;
    }
    if (more()) {
      if (move_time(e, e.fifo->at(e.handed + e.filling)) > deadline_ps) return kGaveUp;
      if (move_one(e)) return std::max(e.last_ps, request_ps);  // full, or the end of the stream
      continue;
    }
    if (CpuClock::now_ps() >= deadline_ps) return kGaveUp;
    waiting_on_ = "read from " + e.path;
    if (deadline_ps == kGaveUp) sc_core::wait(pl_.progress);
    else sc_core::wait(sc_time(double(deadline_ps - CpuClock::now_ps()), SC_PS), pl_.progress);
    waiting_on_.clear();
  }
}

size_t SimulatedXillybus::take_handed_over(Endpoint& e, uint8_t* w, size_t want, uint64_t& t_ps) {
  const size_t bytes = size_t(e.fifo->beat_bytes());
  size_t got = 0;
  while (got < want && e.handed > 0) {
    const uint32_t data = e.fifo->pop().data;
    std::memcpy(w + got++ * bytes, &data, bytes);
    --e.handed;
    if (--e.handed_buffers.front() == 0) {
      e.handed_buffers.pop_front();
      t_ps = register_write(t_ps);  // the buffer is released to the core
    }
  }
  if (got) pl_.fifo_changed.notify(sc_core::SC_ZERO_TIME);
  return got;
}

uint64_t SimulatedXillybus::enter_read() {
  const uint64_t latency = CpuClock::to_ps(p_.call_latency_s);
  call_ps_ += latency;
  cpu_.busy(latency);
  return CpuClock::now_ps() + cpu_.take_pending() + latency;
}

size_t SimulatedXillybus::leave_read(uint64_t t_ps, size_t bytes) {
  const uint64_t copy = CpuClock::to_ps(double(bytes) / p_.copy_bytes_per_s);
  call_ps_ += copy;
  cpu_.busy(copy);
  CpuClock::wait_until(t_ps + copy);
  bytes_up_ += bytes;
  return bytes;
}

size_t SimulatedXillybus::read(int fd, void* buf, size_t n) {
  Endpoint& e = *open_.at(size_t(fd));
  uint64_t t = enter_read();
  const uint64_t deadline = t + CpuClock::to_ps(p_.rx_timeout_s);
  auto* w = static_cast<uint8_t*>(buf);
  const size_t bytes = size_t(e.fifo->beat_bytes());
  const size_t want = n / bytes;
  size_t got = 0;
  bool desperate = false;  // the driver's name: past the timeout with nothing
  for (;;) {
    catch_up(e, t);
    got += take_handed_over(e, w + got * bytes, want - got, t);
    if (got == want || (e.moved_eof && e.handed == 0 && e.filling == 0)) break;
    if (got > 0 && t >= deadline) break;  // the timeout returns what it has
    // The host's buffers are dry.
    const size_t remaining = want - got;
    uint64_t request = 0;
    size_t count = buffer_words();
    if (desperate) {
      t = register_write(t);  // "send anything you have or get"
      request = t;
      count = 1;
      ++partial_requests_;
    } else if (remaining < buffer_words()) {
      t = register_write(register_write(t));  // the offset limit, then the request
      request = t;
      count = remaining;
      ++partial_requests_;
    }
    const uint64_t handed = hand_over(e, count, request, desperate ? kGaveUp : deadline);
    if (handed == kGaveUp) {
      t = std::max(t, deadline);
      if (got > 0) break;
      desperate = true;
      continue;
    }
    t = sleep_until_woken(t, handed);
  }
  return leave_read(t, got * bytes);
}

long SimulatedXillybus::read_available(int fd, void* buf, size_t n) {
  Endpoint& e = *open_.at(size_t(fd));
  uint64_t t = enter_read();
  auto* w = static_cast<uint8_t*>(buf);
  const size_t bytes = size_t(e.fifo->beat_bytes());
  catch_up(e, t);
  size_t got = take_handed_over(e, w, n / bytes, t);
  if (got == 0) {
    if (e.moved_eof && e.handed == 0 && e.filling == 0) {
      CpuClock::wait_until(t);
      return 0;
    }
    if (!core_has_data(e, t)) {  // EAGAIN
      CpuClock::wait_until(t);
      return -1;
    }
    // O_NONBLOCK with the core holding data: the driver asks for anything and waits.
    t = register_write(t);
    ++partial_requests_;
    t = sleep_until_woken(t, hand_over(e, 1, t, kGaveUp));
    got = take_handed_over(e, w, n / bytes, t);
  }
  return static_cast<long>(leave_read(t, got * bytes));
}

}  // namespace models
