// The AXI4-Stream FIFO (PG080) driven by programmed I/O, as Xilinx's llfifo driver and
// Linux's axis-fifo do: send() writes a packet's words to TDFD and its length to TLR;
// receive() waits for a complete packet (RDFO), reads its length (RLR), then its words
// (RDFD). Every word costs a register access: the overhead the NUS document weighs
// against AXI DMA (its section 15.3.4.2).
#pragma once
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "sw/mmio.h"

namespace sw {

class FifoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StreamFifo {
 public:
  StreamFifo(Mmio& mmio, DmaMemory& cpu) : mmio_(mmio), cpu_(cpu) {}
  void reset();
  // One packet; it must fit the transmit FIFO (store-and-forward).
  void send(const std::vector<uint32_t>& words);
  std::vector<uint32_t> receive();

 private:
  Mmio& mmio_;
  DmaMemory& cpu_;  // for account(): the program's own work between accesses
};

}  // namespace sw
