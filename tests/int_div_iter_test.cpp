// The multi-cycle integer divider the Q16.16 kernels use (rtl/int_div_iter.sv): its
// quotient LATENCY cycles after the start is SystemVerilog's (and C's) signed `/`,
// truncated toward zero, 48 bits wide; 0 for a zero divisor, as Verilator's `/` gives.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "Vint_div_iter.h"
#include "tests/clocked.h"

namespace {

constexpr int kLatency = 52;  // the module's default, hls/schedule.h's sdiv48
constexpr uint64_t kMask = (uint64_t(1) << 48) - 1;

int64_t sign48(uint64_t v) {
  v &= kMask;
  return (v & (uint64_t(1) << 47)) ? int64_t(v) - (int64_t(1) << 48) : int64_t(v);
}

class IntDivIter : public ::testing::Test {
 protected:
  void cycle() { rtl_.cycle(); }
  uint64_t divide(int64_t num, int64_t den) {
    dut_.start_i = 1;
    dut_.num_i = uint64_t(num) & kMask;
    dut_.den_i = uint64_t(den) & kMask;
    cycle();
    dut_.start_i = 0;
    dut_.num_i = 0;
    dut_.den_i = 1;
    for (int i = 1; i < kLatency; ++i) cycle();
    return dut_.quo_o & kMask;
  }
  static uint64_t expected(int64_t num, int64_t den) {
    if (den == 0) return 0;
    // -2^47 / -1 overflows 48 bits: it wraps, as the RTL's does
    return uint64_t(num / den) & kMask;
  }
  void check(int64_t num, int64_t den) {
    ASSERT_EQ(divide(num, den), expected(num, den)) << num << " / " << den;
  }
  Clocked<Vint_div_iter> rtl_;
  Vint_div_iter& dut_ = rtl_.dut;
};

}  // namespace

TEST_F(IntDivIter, Edges) {
  const int64_t lo = -(int64_t(1) << 47), hi = (int64_t(1) << 47) - 1;
  for (int64_t n : {int64_t(0), int64_t(1), int64_t(-1), int64_t(7), int64_t(-7), lo, hi, lo + 1})
    for (int64_t d : {int64_t(0), int64_t(1), int64_t(-1), int64_t(2), int64_t(-3), lo, hi, int64_t(65536)}) check(n, d);
}

TEST_F(IntDivIter, RandomOperandsAndTheKernelsShapes) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 20000; ++i) {
    int64_t n = sign48(rng()), d = sign48(rng());
    if (i % 3 == 1) d = sign48(rng() >> (16 + rng() % 32));  // small divisors, large quotients
    if (i % 3 == 2) {  // a coordinate in Q16.16 shifted by 16 over an extent; a sum over a count
      n = sign48(uint64_t(int64_t(int32_t(rng()))) << 16);
      d = int64_t(int32_t(rng() % 5000000)) - 2500000;
    }
    check(n, d);
  }
}

TEST_F(IntDivIter, ReadyWithinItsLatencyNotBeforeItsBits) {
  // A bit a cycle: 48 cycles after the start the quotient's last bit is still missing;
  // by sdiv48's 52 it is there.
  dut_.start_i = 1;
  dut_.num_i = 1000001;
  dut_.den_i = 1;
  cycle();
  dut_.start_i = 0;
  for (int i = 1; i < 48; ++i) cycle();
  EXPECT_NE(dut_.quo_o & kMask, 1000001u);
  for (int i = 48; i < kLatency; ++i) cycle();
  EXPECT_EQ(dut_.quo_o & kMask, 1000001u);
}
