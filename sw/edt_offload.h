// The EDT offloaded to the accelerator, as the PS program drives it with PYNQ-style DMA
// channels: the grid packed into a DMA buffer (width, height, then a word a cell), S2MM
// armed for the distance map before MM2S sends the grid, both waited on. The map comes
// back as floats. The buffers are allocated once, for the largest grid, as a PYNQ
// program allocates its arrays.
#pragma once
#include "sw/axi_dma_driver.h"
#include "sw/edt.h"

namespace sw {

class EdtAccelerator {
 public:
  EdtAccelerator(DmaChannel& send, DmaChannel& receive, DmaMemory& mem, size_t max_cells);
  DistanceMap run(const BinaryGrid& g);
  uint64_t calls() const { return calls_; }

 private:
  DmaChannel& send_;
  DmaChannel& receive_;
  DmaMemory& mem_;
  size_t max_cells_;
  DmaBuffer in_, out_;
  uint64_t calls_ = 0;
};

}  // namespace sw
