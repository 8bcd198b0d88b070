// Xillybus as the PS sees it: device files whose write() copies into the driver's DMA
// buffers and returns, the IP core then moving the words over AXI into the PL FIFO at
// its bandwidth; and whose read() takes words the core has moved from the PL FIFO into
// DMA buffers, ending at the kernel's TLAST (end of file). Each call costs the CPU a
// fixed latency (system call + driver) plus the copy of its bytes.
//
// The read path follows the Linux driver (drivers/char/xillybus/xillybus_core.c,
// xillybus_read): the core hands a DMA buffer to the host by itself only when it is full
// or at end of file. A read() that finds the host's buffers dry, and wants less than a
// buffer, writes the "offset limit" request (two register writes) and sleeps; the core
// hands over the partly filled buffer once it holds what the read wants, raises an
// interrupt, the ISR wakes the reader, and it copies and releases the buffer (one more
// register write). A read still waiting after the driver's rx timeout (XILLY_RX_TIMEOUT)
// returns what it has, or, with nothing, asks for anything (one register write) and waits.
//
// Simplification: the PL FIFO and the DMA buffers of one stream are one FIFO here, of
// their summed capacity, whose beats become visible at the time the core would have
// moved them; the write side's core latency is folded into the per-call latency.
#pragma once
#include <deque>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <systemc>

#include "models/axis_fifo.h"
#include "models/cpu_clock.h"
#include "models/cpu_cost.h"
#include "models/pl_domain.h"
#include "sw/device.h"

namespace models {

struct XillybusParams {
  double bandwidth_bytes_per_s = 100e6;  // per stream and direction
  double call_latency_s = 5e-6;          // per write()/read() call
  double copy_bytes_per_s = 300e6;       // driver's copy between user and DMA buffers
  size_t pl_fifo_words = 512;
  size_t dma_buffer_bytes = 4 * 4096;  // host DMA buffering per stream, all its buffers
  int stream_width_bits = 32;            // 8, 16 or 32: the IP core's stream widths on Zynq
  size_t buffer_bytes = 4096;          // each DMA buffer (the IDT's bufsize)
  double register_write_s = 150e-9;    // one write to the core's registers over the AXI bus
  double interrupt_s = 5e-6;           // buffer handed over to ISR done (message, IRQ, ISR)
  double wakeup_s = 20e-6;             // ISR's wake-up to the reader running again
  double rx_timeout_s = 10e-3;         // XILLY_RX_TIMEOUT
};

class SimulatedXillybus final : public sw::DeviceFiles {
 public:
  SimulatedXillybus(XillybusParams p, const CpuCost& cpu, PlDomain& pl);
  // A downstream (PS->PL) device file feeding `fifo`, or an upstream one draining it; the
  // FIFO's width is the stream's. Xillybus's FPGA side has no TLAST of its own: with
  // tlast_on_close, the last word written before close() carries it, as a block design
  // that turns the stream's end of file into TLAST gives it.
  void add_downstream(const std::string& path, AxisFifo* fifo, bool tlast_on_close = false);
  void add_upstream(const std::string& path, AxisFifo* fifo);
  // 32-bit words the PL FIFO and the DMA buffers hold; capacity(f) in f's words.
  size_t capacity_words() const { return p_.pl_fifo_words + p_.dma_buffer_bytes / 4; }
  size_t capacity(const AxisFifo& f) const { return p_.pl_fifo_words + p_.dma_buffer_bytes / size_t(f.beat_bytes()); }

  int open(const std::string& path) override;
  size_t write(int fd, const void* buf, size_t n) override;
  size_t read(int fd, void* buf, size_t n) override;
  long read_available(int fd, void* buf, size_t n) override;
  void close(int fd) override;
  void account(sw::Loop executed, uint64_t times) override;
  void mark(const std::string& label) override;
  void concurrently(const std::vector<std::function<void()>>& threads) override;

  struct Mark {
    std::string label;
    uint64_t time_ps;
    uint64_t cpu_busy_ps;  // CPU time spent so far, all threads
  };
  const std::vector<Mark>& marks() const { return marks_; }
  uint64_t cpu_busy_ps() const { return cpu_.busy_ps(); }
  uint64_t call_ps() const { return call_ps_; }
  uint64_t bytes_down() const { return bytes_down_; }
  uint64_t bytes_up() const { return bytes_up_; }
  std::string waiting_on() const { return waiting_on_; }
  // The read path when the host's buffers ran dry: how often a read asked the core for a
  // partly filled buffer, and the time reads slept from their request to their wake-up.
  uint64_t partial_requests() const { return partial_requests_; }
  uint64_t read_sleep_ps() const { return read_sleep_ps_; }
  uint64_t register_writes() const { return register_writes_; }

 private:
  struct Endpoint {
    std::string path;
    AxisFifo* fifo = nullptr;
    bool downstream = false;
    uint64_t last_ps = 0;  // when the core moved this stream's previous word
    // Upstream, counted from the FIFO's head (words leave it only when the host reads
    // them, so the DMA buffers keep their place in its capacity): the first `handed`
    // are in buffers handed to the host (each buffer's size in handed_buffers), the next
    // `filling` in the core's current buffer; `moved_eof`: the last of them ends the stream.
    size_t handed = 0, filling = 0;
    std::deque<size_t> handed_buffers;
    bool moved_eof = false;
    bool tlast_on_close = false;
    bool holding = false;  // tlast_on_close: the latest word waits for the next one or close()
    Beat held;
  };

  // Copies up to `want` handed-over words into w; a buffer read to its end is released
  // to the core (a register write, advancing t_ps).
  size_t take_handed_over(Endpoint& e, uint8_t* w, size_t want, uint64_t& t_ps);
  // The core's current buffer handed over once it holds `count` words, or at end of
  // file, and not before request_ps; returns that time, or kGaveUp if `deadline_ps`
  // passes first (the words it moved stay in its buffer).
  static constexpr uint64_t kGaveUp = UINT64_MAX;
  uint64_t hand_over(Endpoint& e, size_t count, uint64_t request_ps, uint64_t deadline_ps);
  // A read call's entry: its system-call and driver latency charged; returns when it has run.
  uint64_t enter_read();
  // A read call's end at t_ps: the copy of `bytes` to the user's buffer charged and
  // waited for; returns `bytes`.
  size_t leave_read(uint64_t t_ps, size_t bytes);
  // A write to the core's registers by the calling thread at t_ps; returns when it is done.
  uint64_t register_write(uint64_t t_ps);
  // The thread sleeping from t_ps until the interrupt for a buffer handed over at
  // handed_ps has woken it; returns when it runs again.
  uint64_t sleep_until_woken(uint64_t t_ps, uint64_t handed_ps);
  // Whether the core has told the host it holds data by t_ps (its "nonempty" message).
  bool core_has_data(const Endpoint& e, uint64_t t_ps) const;
  // The words the core moved by t_ps, the buffers it filled by then handed over.
  void catch_up(Endpoint& e, uint64_t t_ps);
  // Moves the next word into the core's buffer, handing the buffer over when it fills or
  // the word ends the stream; returns whether that handed a buffer over.
  bool move_one(Endpoint& e);
  size_t buffer_words() const { return std::max<size_t>(1, p_.buffer_bytes / 4); }
  uint64_t move_time(const Endpoint& e, const Beat& b) const {
    return std::max(b.visible_ps, e.last_ps + word_ps_);
  }

  XillybusParams p_;
  CpuClock cpu_;
  PlDomain& pl_;
  uint64_t word_ps_;
  std::map<std::string, Endpoint> endpoints_;
  std::vector<Endpoint*> open_;
  std::vector<Mark> marks_;
  uint64_t call_ps_ = 0, bytes_down_ = 0, bytes_up_ = 0;
  uint64_t partial_requests_ = 0, read_sleep_ps_ = 0, register_writes_ = 0;
  std::string waiting_on_;
};

}  // namespace models
