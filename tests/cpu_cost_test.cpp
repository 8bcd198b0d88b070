// The CPU cost model is a roofline: compute time unless the bytes streamed from DRAM take
// longer at the core's share of the DDR bandwidth.
#include <gtest/gtest.h>

#include "models/cpu_cost.h"

TEST(CpuCost, ComputeBoundThenMemoryBound) {
  models::CpuParams p;
  p.cores = 2;
  p.clock_hz = 1e9;
  p.fdiv = 15;
  p.cpi_scale = 0.5;
  p.ddr_bytes_per_s = 4e9;  // 2 GB/s a core: 0.5 cycles a byte at 1 GHz
  const models::CpuCost cpu(p);
  sw::OpMix m;
  m.fdiv = 100;            // 750 cycles of computation
  m.stream_bytes = 1000;   // 500 cycles of streaming: hidden
  EXPECT_DOUBLE_EQ(cpu.cycles(m), 750);
  m.stream_bytes = 4000;   // 2000 cycles of streaming: the bound
  EXPECT_DOUBLE_EQ(cpu.cycles(m), 2000);
  EXPECT_EQ(cpu.picoseconds(m), 2000000u);
}
