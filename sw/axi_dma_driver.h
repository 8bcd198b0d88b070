// AXI DMA (direct register mode) driven the way PYNQ's DMA class drives it: start() each
// channel, arm S2MM (receive) before MM2S (send), transfer() one buffer per channel, and
// wait() with error decoding. A transfer on a channel that has run one and is not idle is
// refused with "DMA channel not idle", PYNQ's error.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

#include "sw/mmio.h"

namespace sw {

class DmaError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class DmaChannel {
 public:
  enum class Direction { mm2s, s2mm };
  // length_bits: the core's Buffer Length Register Width (PG021), bounding one transfer.
  DmaChannel(Mmio& mmio, DmaMemory& mem, Direction d, int length_bits = 14);

  void start();
  void stop();
  bool running();
  bool idle();
  // Sends (MM2S) or receives into (S2MM) the first `bytes` of the buffer.
  void transfer(const DmaBuffer& b, size_t bytes);
  // Polls until the channel is idle; decodes DMASR's error bits into a DmaError. For
  // S2MM, invalidates the buffer and returns the bytes received.
  size_t wait();
  const char* name() const { return dir_ == Direction::mm2s ? "MM2S" : "S2MM"; }

 private:
  uint32_t reg(uint32_t offset) const { return base_ + offset; }
  Mmio& mmio_;
  DmaMemory& mem_;
  Direction dir_;
  uint32_t base_;
  size_t max_bytes_;
  bool first_transfer_ = true;
  DmaBuffer active_{};
};

}  // namespace sw
