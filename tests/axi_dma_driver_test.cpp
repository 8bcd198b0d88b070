// The PYNQ-style DMA driver (sw/axi_dma_driver.h) on the simulated PS and AXI DMA: a
// loopback round trip, "DMA channel not idle", "not started", the length limit, decoded
// errors, cache maintenance only on a non-coherent port, and a stream without TLAST
// reported as a stall that names the S2MM channel.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "models/axi_dma.h"
#include "models/function_thread.h"
#include "models/ps_mmio.h"
#include "sw/axi_dma_driver.h"
#include "tests/systemc_process.h"

using namespace models;

namespace {

constexpr uint64_t kBase = 0x4000'0000, kSize = 1 << 20;

struct System {
  Memory mem{kBase, kSize};
  AxisFifo fifo{"loop", 16};
  sc_core::sc_event moved;
  CpuCost cost{CpuParams{}};
  CpuClock clock{cost};
  AxiDma dma;
  SimulatedPsMmio ps;
  sw::DmaChannel mm2s{ps, ps, sw::DmaChannel::Direction::mm2s};
  sw::DmaChannel s2mm{ps, ps, sw::DmaChannel::Direction::s2mm};
  explicit System(PsMmioParams p = {})
      : dma("dma", {}, mem, fifo, fifo, moved, moved), ps(p, clock, dma, mem, kBase) {}
};

// The CPU's program, given the system.
std::string run(System& s, const std::function<void(System&)>& body) { return run_cpu_program([&] { body(s); }); }

}  // namespace

TEST(AxiDmaDriver, RoundTripArmingS2mmFirst) {
  IN_OWN_PROCESS({
    System s;
    size_t received = 0;
    sw::DmaBuffer in{}, out{};
    EXPECT_EQ(run(s, [&](System& s) {
      in = s.ps.allocate(8000);
      out = s.ps.allocate(8000);
      for (size_t i = 0; i < 8000; ++i) static_cast<uint8_t*>(in.data)[i] = uint8_t(i * 7);
      s.mm2s.start();
      s.s2mm.start();
      s.s2mm.transfer(out, 8000);
      s.mm2s.transfer(in, 8000);
      s.mm2s.wait();
      received = s.s2mm.wait();
    }), "");
    EXPECT_EQ(received, 8000u);
    EXPECT_EQ(std::memcmp(in.data, out.data, 8000), 0);
    EXPECT_EQ(s.ps.cache_maintenance_ps(), 2u * 125u * 20000u);  // flush + invalidate, 125 lines each
  });
}

TEST(AxiDmaDriver, CoherentPortNeedsNoCacheMaintenance) {
  IN_OWN_PROCESS({
    PsMmioParams p;
    p.coherent = true;
    System s(p);
    EXPECT_EQ(run(s, [](System& s) {
      auto in = s.ps.allocate(256), out = s.ps.allocate(256);
      s.mm2s.start();
      s.s2mm.start();
      s.s2mm.transfer(out, 256);
      s.mm2s.transfer(in, 256);
      s.mm2s.wait();
      s.s2mm.wait();
    }), "");
    EXPECT_EQ(s.ps.cache_maintenance_ps(), 0u);
  });
}

TEST(AxiDmaDriver, SecondTransferOnBusyChannelIsRefused) {
  IN_OWN_PROCESS({
    System s;
    // S2MM is never armed, so MM2S stalls on the full loopback FIFO and stays busy.
    const std::string e = run(s, [](System& s) {
      auto in = s.ps.allocate(4096);
      s.mm2s.start();
      s.mm2s.transfer(in, 4096);
      s.mm2s.transfer(in, 4096);
    });
    EXPECT_EQ(e, "MM2S: DMA channel not idle");
  });
}

TEST(AxiDmaDriver, NotStartedAndTooLong) {
  IN_OWN_PROCESS({
    System s;
    EXPECT_EQ(run(s, [](System& s) { s.mm2s.transfer(s.ps.allocate(64), 64); }), "MM2S: DMA channel not started");
  });
  IN_OWN_PROCESS({
    System s;
    EXPECT_EQ(run(s, [](System& s) {
      s.s2mm.start();
      s.s2mm.transfer(s.ps.allocate(20000), 20000);
    }), "S2MM: transfer of 20000 bytes exceeds the maximum DMA buffer size 16383");
  });
}

TEST(AxiDmaDriver, WaitDecodesErrors) {
  IN_OWN_PROCESS({
    System s;
    EXPECT_EQ(run(s, [](System& s) {
      sw::DmaBuffer bad = s.ps.allocate(64);
      bad.physical = 0x1000;  // nothing there
      s.mm2s.start();
      s.mm2s.transfer(bad, 64);
      s.mm2s.wait();
    }), "MM2S: DMA decode error (invalid address)");
  });
}

TEST(AxiDmaDriver, MissingTlastIsAStallNamingS2mm) {
  IN_OWN_PROCESS({
    System s;
    FunctionThread kernel("kernel", [&] {  // sends 40 bytes and never TLAST
      for (uint32_t i = 0; i < 10; ++i) {
        while (s.fifo.full()) sc_core::wait(s.moved);
        s.fifo.push({i, false, 0});
        s.moved.notify(sc_core::SC_ZERO_TIME);
      }
    });
    const std::string e = run(s, [](System& s) {
      s.s2mm.start();
      s.s2mm.transfer(s.ps.allocate(4096), 4096);
      s.s2mm.wait();
    });
    EXPECT_NE(e.find("S2MM channel busy: 40 of 4096 bytes received and no TLAST"), std::string::npos) << e;
    EXPECT_LT(sc_core::sc_time_stamp(), sc_core::sc_time(1, sc_core::SC_SEC));  // found in simulated time
  });
}
