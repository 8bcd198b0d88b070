// The PL clock domain in SystemC: beats that become visible between clock edges, pushed
// while every kernel sleeps, still wake the domain (it once slept through them until the
// time limit).
#include <gtest/gtest.h>

#include <systemc>

#include "hls/fp32.h"
#include "models/pl_domain.h"
#include "models/stream_kernel.h"
#include "tests/systemc_process.h"

namespace {

struct Producer : sc_core::sc_module {
  SC_HAS_PROCESS(Producer);
  models::AxisFifo& fifo;
  models::PlDomain& pl;
  Producer(sc_core::sc_module_name n, models::AxisFifo& f, models::PlDomain& d)
      : sc_module(n), fifo(f), pl(d) {
    SC_THREAD(run);
  }
  void run() {
    using hls::bits;
    wait(sc_core::sc_time(1, sc_core::SC_NS));
    const uint32_t words[] = {bits(0.5f), bits(40.0f), bits(40.0f), 4, 4, 1,
                              bits(1.0f), bits(2.0f), bits(-1.0f)};
    for (uint32_t w : words) {
      // Visible half a period after now: between two edges of the 100 MHz clock.
      const auto now = static_cast<uint64_t>(sc_core::sc_time_stamp().value());
      fifo.push({w, false, now + 5000});
      pl.fifo_changed.notify(sc_core::SC_ZERO_TIME);
      wait(sc_core::sc_time(40, sc_core::SC_NS));
    }
  }
};

}  // namespace

TEST(PlDomain, WakesForBeatsVisibleBetweenClockEdges) { IN_OWN_PROCESS({
  models::PlDomain pl("pl", 100e6, 1000);
  auto og = models::make_kernel("og");
  models::AxisFifo in("in", 64), out("out", 64);
  og->bind_input(0, &in);
  og->bind_output(&out);
  pl.add_kernel(og.get());
  pl.watch_input(&in);
  Producer producer("producer", in, pl);
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_MS));
  EXPECT_EQ(out.size(), 16u);  // the whole 4 x 4 grid came out
  ASSERT_EQ(og->runs().size(), 1u);
  EXPECT_GT(og->runs()[0].cycles, 0u);
}); }
