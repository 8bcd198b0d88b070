// The EDT offloaded to the accelerator, as the PS program drives it with PYNQ-style DMA
// channels: the grid packed into a DMA buffer (width, height, then a word a cell), S2MM
// armed for the distance map before MM2S sends the grid, both waited on. The map comes
// back as floats.
#pragma once
#include "sw/axi_dma_driver.h"
#include "sw/edt.h"

namespace sw {

DistanceMap edt_on_fpga(DmaChannel& send, DmaChannel& receive, DmaMemory& mem, const BinaryGrid& g);

}  // namespace sw
