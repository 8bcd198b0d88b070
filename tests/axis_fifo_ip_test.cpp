// The AXI4-Stream FIFO model (PG080) and its programmed-I/O driver on a loopback: a packet
// round trip, vacancy and occupancy, TC/RC and write-1-to-clear, the error bits, the 0xA5
// resets, the cost of one register access a word, and a stream without TLAST reported as
// a stall.
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "models/axis_fifo_ip.h"
#include "models/function_thread.h"
#include "models/memory.h"
#include "models/ps_mmio.h"
#include "sw/axis_fifo_driver.h"
#include "tests/systemc_process.h"

using namespace models;
using namespace models::pio;

namespace {

// The FIFO, the PS's register port to it and the driver. Looped back (the transmit stream
// is the receive stream) by default; else the PL's side is to_pl and from_pl.
struct System {
  AxisFifo to_pl{"to_pl", 16}, from_pl{"from_pl", 16};
  sc_core::sc_event moved;
  Memory mem{0, 4096};
  CpuCost cost{CpuParams{}};
  CpuClock clock{cost};
  AxisFifoIp fifo;
  SimulatedPsMmio ps;
  sw::StreamFifo driver;
  explicit System(AxisFifoIpParams p = {}, bool loopback = true, PsMmioParams mp = {}, const char* name = "fifo")
      : fifo(name, p, to_pl, loopback ? to_pl : from_pl, moved, moved), ps(mp, clock, fifo, mem, 0),
        driver(ps, ps, p.rx_cut_through) {}
};

// The CPU's program, given the system.
std::string run(System& s, const std::function<void(System&)>& body) { return run_cpu_program([&] { body(s); }); }

}  // namespace

TEST(AxisFifoIp, RoundTripCostsOneRegisterAccessAWord) {
  IN_OWN_PROCESS({
    System s;
    std::vector<uint32_t> got;
    uint64_t took = 0;
    EXPECT_EQ(run(s, [&](System& s) {
      s.driver.reset();
      std::vector<uint32_t> packet(300);
      for (uint32_t i = 0; i < 300; ++i) packet[i] = i * 0x01010101u;
      const auto t0 = sc_core::sc_time_stamp();
      s.driver.send(packet);
      got = s.driver.receive();
      took = static_cast<uint64_t>((sc_core::sc_time_stamp() - t0).value());
      EXPECT_EQ(got, packet);
    }), "");
    EXPECT_EQ(got.size(), 300u);
    // 300 TDFD writes + 300 RDFD reads at 150 ns, plus control accesses and the RDFO
    // polls while the 300 beats cross the stream (3 us at 10 ns a beat: 20 polls).
    EXPECT_GE(took, 600u * 150'000u);
    EXPECT_LE(took, 650u * 150'000u);
  });
}

TEST(AxisFifoIp, RegistersVacancyOccupancyAndInterrupts) {
  IN_OWN_PROCESS({
    System s;
    EXPECT_EQ(run(s, [](System& s) {
      auto& f = s.fifo;
      EXPECT_EQ(f.mmio_read(TDFV), 512u);
      for (uint32_t i = 0; i < 5; ++i) f.mmio_write(TDFD, i);
      EXPECT_EQ(f.mmio_read(TDFV), 507u);
      f.mmio_write(IER, TC | RC);
      f.mmio_write(TLR, 20);
      sc_core::wait(1, sc_core::SC_US);
      EXPECT_EQ(f.mmio_read(ISR) & (TC | RC), TC | RC);
      EXPECT_TRUE(f.interrupt());
      EXPECT_EQ(f.mmio_read(RDFO), 5u);
      EXPECT_EQ(f.mmio_read(RLR), 20u);
      for (uint32_t i = 0; i < 5; ++i) EXPECT_EQ(f.mmio_read(RDFD), i);
      EXPECT_EQ(f.mmio_read(RDFO), 0u);
      f.mmio_write(ISR, 0);  // 0 clears nothing
      EXPECT_EQ(f.mmio_read(ISR) & (TC | RC), TC | RC);
      f.mmio_write(ISR, TC | RC);
      EXPECT_EQ(f.mmio_read(ISR), 0u);
      EXPECT_FALSE(f.interrupt());
    }), "");
  });
}

TEST(AxisFifoIp, ErrorBitsAndResets) {
  IN_OWN_PROCESS({
    System s;
    EXPECT_EQ(run(s, [](System& s) {
      auto& f = s.fifo;
      f.mmio_read(RDFD);
      EXPECT_TRUE(f.mmio_read(ISR) & RPUE);   // nothing to read
      f.mmio_read(RLR);
      EXPECT_TRUE(f.mmio_read(ISR) & RPURE);  // no packet
      f.mmio_write(TDFD, 1);
      f.mmio_write(TLR, 8);                   // 8 bytes asked, 4 there
      EXPECT_TRUE(f.mmio_read(ISR) & TSE);
      for (uint32_t i = 0; i < 600; ++i) f.mmio_write(TDFD, i);
      EXPECT_TRUE(f.mmio_read(ISR) & TPOE);   // past the 512-word FIFO
      EXPECT_EQ(f.mmio_read(TDFV), 0u);
      f.mmio_write(TDFR, 0x12);               // not the key: nothing
      EXPECT_EQ(f.mmio_read(TDFV), 0u);
      f.mmio_write(TDFR, RESET_KEY);
      EXPECT_EQ(f.mmio_read(TDFV), 512u);
      EXPECT_TRUE(f.mmio_read(ISR) & TRC);
      f.mmio_write(SRR, RESET_KEY);
      EXPECT_TRUE(f.mmio_read(ISR) & RRC);
    }), "");
  });
}

TEST(AxisFifoIp, OversizePacketIsRefusedByTheDriver) {
  IN_OWN_PROCESS({
    System s;
    EXPECT_EQ(run(s, [](System& s) { s.driver.send(std::vector<uint32_t>(1000)); }),
              "AXI4-Stream FIFO: a 1000-word packet does not fit the transmit FIFO");
  });
}

TEST(AxisFifoIp, StreamWithoutTlastIsAStall) {
  IN_OWN_PROCESS({
    AxisFifo to_pl("to_pl", 16), from_pl("from_pl", 16);
    sc_core::sc_event moved;
    Memory mem(0, 4096);
    CpuCost cost{CpuParams{}};
    CpuClock clock(cost);
    AxisFifoIp fifo("fifo", {}, to_pl, from_pl, moved, moved);
    SimulatedPsMmio ps({}, clock, fifo, mem, 0);
    sw::StreamFifo driver(ps, ps);
    FunctionThread kernel("kernel", [&] {
      for (uint32_t i = 0; i < 8; ++i) {
        from_pl.push({i, false, 0});
        moved.notify(sc_core::SC_ZERO_TIME);
        sc_core::wait(10, sc_core::SC_NS);
      }
    });
    std::string error;
    FunctionThread cpu("cpu", [&] {
      try {
        driver.receive();
      } catch (const std::exception& e) {
        error = e.what();
      }
    });
    sc_core::sc_start(sc_core::sc_time(10, sc_core::SC_SEC), sc_core::SC_EXIT_ON_STARVATION);
    EXPECT_NE(error.find("8 words of a packet without TLAST yet"), std::string::npos) << error;
  });
}

namespace {
// A receive-only set-up: a source in the PL sends `beats` words (TLAST on the last), one
// every `gap_ns`, to a FIFO built with receive cut-through; the program receives them.
AxisFifoIpParams cut_through(uint32_t depth, uint32_t threshold) {
  AxisFifoIpParams p;
  p.rx_depth_words = depth;
  p.rx_cut_through = true;
  p.rx_full_threshold_words = threshold;
  return p;
}
PsMmioParams deferring(bool defer) {
  PsMmioParams mp;
  mp.defer_timeless = defer;
  return mp;
}
struct CutThrough : System {
  CutThrough(uint32_t depth, uint32_t threshold, bool defer = true, const std::string& name = "fifo")
      : System(cut_through(depth, threshold), false, deferring(defer), name.c_str()), name_(name) {}
  // The source's and the program's threads, to run with sc_start.
  void start(uint32_t beats, int gap_ns) {
    source_ = std::make_unique<FunctionThread>((name_ + "_source").c_str(), [=] {
      sc_core::wait(1, sc_core::SC_US);  // after the driver's reset
      for (uint32_t i = 0; i < beats; ++i) {
        while (from_pl.full()) sc_core::wait(moved);
        from_pl.push({i * 7u, i + 1 == beats, 0});
        moved.notify(sc_core::SC_ZERO_TIME);
        sc_core::wait(gap_ns, sc_core::SC_NS);
      }
    });
    cpu_ = std::make_unique<FunctionThread>((name_ + "_cpu").c_str(), [this] {
      driver.reset();
      got = driver.receive();
      clock.sync();
      done_ps = CpuClock::now_ps();
    });
  }
  std::vector<uint32_t> run(uint32_t beats, int gap_ns, uint64_t* done = nullptr) {
    start(beats, gap_ns);
    sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_SEC), sc_core::SC_EXIT_ON_STARVATION);
    if (done) *done = done_ps;
    return got;
  }
  std::vector<uint32_t> got;
  uint64_t done_ps = 0;

 private:
  std::string name_;
  std::unique_ptr<FunctionThread> source_, cpu_;
};
}  // namespace

TEST(AxisFifoIp, CutThroughReceivesAPacketLongerThanTheFifo) {
  IN_OWN_PROCESS({
    CutThrough s(64, 32);
    uint64_t done = 0;
    const auto got = s.run(1000, 500, &done);
    ASSERT_EQ(got.size(), 1000u);
    for (uint32_t i = 0; i < 1000; ++i) ASSERT_EQ(got[i], i * 7u) << i;
    EXPECT_EQ(s.fifo.rx_full_waits(), 0u);  // the program kept up: timing exact
    const uint64_t last_beat = 1'000'000u + 999u * 500'000u;
    EXPECT_GE(done, last_beat);  // not before the last beat
    // Read as it came: done well before 1000 reads after the last beat would have been.
    EXPECT_LT(done, last_beat + 200u * 150'000u);
  });
}

TEST(AxisFifoIp, CutThroughLengthsAndProgrammableFull) {
  IN_OWN_PROCESS({
    AxisFifo to_pl("to_pl", 16), from_pl("from_pl", 64);
    sc_core::sc_event moved;
    AxisFifoIp f("fifo", cut_through(64, 4), to_pl, from_pl, moved, moved);
    FunctionThread test("test", [&] {
      for (uint32_t i = 0; i < 3; ++i) from_pl.push({i, false, 0});
      moved.notify(sc_core::SC_ZERO_TIME);
      sc_core::wait(1, sc_core::SC_US);
      EXPECT_EQ(f.mmio_read(RDFO), 3u);          // stored words, the packet still open
      EXPECT_EQ(f.mmio_read(ISR) & RFPF, 0u);    // below the threshold of 4
      EXPECT_EQ(f.mmio_read(RLR), RLR_PARTIAL | 12u);
      for (uint32_t i = 0; i < 3; ++i) EXPECT_EQ(f.mmio_read(RDFD), i);
      for (uint32_t i = 3; i < 8; ++i) from_pl.push({i, i == 7, 0});
      moved.notify(sc_core::SC_ZERO_TIME);
      sc_core::wait(1, sc_core::SC_US);
      EXPECT_EQ(f.mmio_read(ISR) & (RFPF | RC), RFPF | RC);
      EXPECT_EQ(f.mmio_read(RLR), 32u);          // TLAST in: the whole packet's length
      for (uint32_t i = 3; i < 8; ++i) EXPECT_EQ(f.mmio_read(RDFD), i);
      f.mmio_read(RDFD);
      EXPECT_TRUE(f.mmio_read(ISR) & RPUE);      // nothing more to read
    });
    sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_MS), sc_core::SC_EXIT_ON_STARVATION);
  });
}

// The fast path (words written before TLR, and handed-over words read, charged without a
// wait each) against every access waiting, for a source faster than the program (the
// FIFO fills), about as fast, and slower: the same words, and times within 0.5 %. They
// are not equal: a deferred read frees its word's room early, which can move the
// programmable-full interrupt and so the reads that follow it.
TEST(AxisFifoIp, DeferredReadsKeepTheTimeOfWaitedOnes) {
  IN_OWN_PROCESS({
    // Side by side in one simulation, independent of each other.
    std::vector<std::unique_ptr<CutThrough>> fast, exact;
    const std::vector<int> gaps{10, 40, 500};
    for (int g : gaps) {
      fast.push_back(std::make_unique<CutThrough>(64, 32, true, fmt::format("fast{}", g)));
      exact.push_back(std::make_unique<CutThrough>(64, 32, false, fmt::format("exact{}", g)));
      fast.back()->start(2000, g);
      exact.back()->start(2000, g);
    }
    sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_SEC), sc_core::SC_EXIT_ON_STARVATION);
    for (size_t k = 0; k < gaps.size(); ++k) {
      EXPECT_EQ(fast[k]->got, exact[k]->got);
      ASSERT_EQ(exact[k]->got.size(), 2000u);
      EXPECT_NEAR(double(fast[k]->done_ps), double(exact[k]->done_ps), 0.005 * double(exact[k]->done_ps))
          << "a beat every " << gaps[k] << " ns: " << fast[k]->done_ps << " against " << exact[k]->done_ps;
      if (gaps[k] == 10) {
        EXPECT_GT(exact[k]->fifo.rx_full_waits(), 0u);  // the FIFO did fill
      }
    }
  });
}

TEST(AxisFifoIp, CutThroughCountsASourceFasterThanTheProgram) {
  IN_OWN_PROCESS({
    CutThrough s(64, 60);  // drained only near full, a beat every 10 ns, a read every 150
    const auto got = s.run(1000, 10);
    ASSERT_EQ(got.size(), 1000u);
    for (uint32_t i = 0; i < 1000; ++i) ASSERT_EQ(got[i], i * 7u) << i;
    EXPECT_GT(s.fifo.rx_full_waits(), 0u);
  });
}
