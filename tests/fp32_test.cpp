// The RTL float operators (rtl/fp32.svh, rtl/fp32_sqrt.svh) against the golden ones (hls/fp32.h), bit for
// bit, NaNs compared as NaNs: random operands across the whole exponent range, and the
// special values (zeros, subnormals, infinities, NaN, overflow, cancellation).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "Vfp32_div_iter.h"
#include "Vfp32_ops.h"
#include "hls/fp32.h"
#include "tests/clocked.h"

namespace {

enum Op { kAdd, kSub, kMul, kDiv, kLt, kFromInt, kToInt, kSqrt };

class Fp32Ops : public ::testing::Test {
 protected:
  uint32_t rtl(Op op, uint32_t a, uint32_t b = 0) {
    dut_.op_i = op;
    dut_.a_i = a;
    dut_.b_i = b;
    dut_.eval();
    return dut_.r_o;
  }
  static uint32_t golden(Op op, uint32_t a, uint32_t b) {
    const float x = hls::from_bits(a), y = hls::from_bits(b);
    switch (op) {
      case kAdd: return hls::bits(hls::fadd(x, y));
      case kSub: return hls::bits(hls::fsub(x, y));
      case kMul: return hls::bits(hls::fmul(x, y));
      case kDiv: return hls::bits(hls::fdiv(x, y));
      case kLt: return hls::flt(x, y);
      case kFromInt: return hls::bits(hls::sitofp(static_cast<int32_t>(a)));
      case kSqrt: return hls::bits(hls::fsqrt(x));
      default: return static_cast<uint32_t>(hls::fptosi(x));
    }
  }
  void check(Op op, uint32_t a, uint32_t b = 0) {
    const uint32_t r = rtl(op, a, b), g = golden(op, a, b);
    const bool float_result = op <= kDiv || op == kSqrt;
    if (float_result && std::isnan(hls::from_bits(g))) {
      EXPECT_TRUE(std::isnan(hls::from_bits(r))) << "op " << op << std::hex << " a=" << a << " b=" << b;
      return;
    }
    ASSERT_EQ(r, g) << "op " << op << std::hex << " a=" << a << " b=" << b;
  }
  // Results within half an ulp below 2^-126 may round up on one side and flush on the
  // other (hls/fp32.h says why); keep random operands out of that band.
  static bool near_underflow(Op op, uint32_t a, uint32_t b) {
    if (op > kDiv) return false;  // (a square root is never near underflow)
    const double x = hls::from_bits(a), y = hls::from_bits(b);
    const double exact = op == kAdd ? x + y : op == kSub ? x - y : op == kMul ? x * y : x / y;
    return std::abs(exact) < 1.2e-38 && std::abs(exact) > 1.1e-38;
  }
  Vfp32_ops dut_;
};

const uint32_t kSpecials[] = {0x00000000, 0x80000000, 0x00000001, 0x807fffff, 0x00800000, 0x7f7fffff,
                              0xff7fffff, 0x7f800000, 0xff800000, 0x7fc00000, 0x3f800000, 0xbf800000,
                              0x3f000000, 0x4f000000, 0xcf000000, 0x4effffff, 0x3fffffff, 0x33800000};

}  // namespace

TEST_F(Fp32Ops, SpecialValues) {
  for (Op op : {kAdd, kSub, kMul, kDiv, kLt, kToInt})
    for (uint32_t a : kSpecials)
      for (uint32_t b : kSpecials) check(op, a, b);
  for (uint32_t v : {0u, 1u, 0x7fffffffu, 0x80000000u, 0xffffffffu, 16777217u, 0x7fffff80u}) check(kFromInt, v);
}

TEST_F(Fp32Ops, RandomOperandsAcrossExponents) {
  std::mt19937_64 rng(42);
  for (int i = 0; i < 200000; ++i) {
    const Op op = static_cast<Op>(rng() % 7);
    uint32_t a = static_cast<uint32_t>(rng()), b = static_cast<uint32_t>(rng());
    if (rng() % 4 == 0) b = (b & 0x807fffff) | (a & 0x7f800000);  // close exponents: cancellation
    if (near_underflow(op, a, b)) continue;
    check(op, a, b);
  }
}

// fp_sqrt: the specials, every integer the document-form EDT can take the root of
// (squared distances on a 512 x 512 grid), and random operands across the exponents.
TEST_F(Fp32Ops, SquareRoot) {
  for (uint32_t a : kSpecials) check(kSqrt, a);
  for (int32_t v = 0; v <= 2 * 511 * 511; ++v) check(kSqrt, hls::bits(float(v)));
  std::mt19937_64 rng(11);
  for (int i = 0; i < 200000; ++i) check(kSqrt, static_cast<uint32_t>(rng()));
}

TEST_F(Fp32Ops, RandomMetreScaleValues) {
  // The range the kernels see: coordinates and sums in metres.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> u(-100.0f, 100.0f);
  for (int i = 0; i < 100000; ++i) {
    const uint32_t a = hls::bits(u(rng)), b = hls::bits(u(rng));
    for (Op op : {kAdd, kSub, kMul, kDiv, kLt, kToInt}) check(op, a, b);
  }
}

// The multi-cycle divider the sequential kernels use (rtl/fp32_div_iter.sv): its
// quotient LATENCY cycles after the start is fp_div's, bit for bit, and stays there
// until the next start; starts back to back each give their own quotient.
class Fp32DivIter : public ::testing::Test {
 protected:
  static constexpr int kLatency = 15;  // the module's default, hls/schedule.h's fdiv
  void cycle() { rtl_.cycle(); }
  void start(uint32_t a, uint32_t b) {
    dut_.start_i = 1;
    dut_.a_i = a;
    dut_.b_i = b;
    cycle();
    dut_.start_i = 0;
    dut_.a_i = ~a;  // operands are taken at the start only
    dut_.b_i = ~b;
  }
  uint32_t divide(uint32_t a, uint32_t b) {
    start(a, b);
    for (int i = 1; i < kLatency; ++i) cycle();
    return dut_.y_o;
  }
  void check(uint32_t a, uint32_t b) {
    const uint32_t r = divide(a, b), g = hls::bits(hls::fdiv(hls::from_bits(a), hls::from_bits(b)));
    if (std::isnan(hls::from_bits(g))) {
      EXPECT_TRUE(std::isnan(hls::from_bits(r))) << std::hex << "a=" << a << " b=" << b;
      return;
    }
    ASSERT_EQ(r, g) << std::hex << "a=" << a << " b=" << b;
    for (int i = 0; i < 5; ++i) cycle();
    ASSERT_EQ(dut_.y_o, r) << "the quotient must hold until the next start";
  }
  Clocked<Vfp32_div_iter> rtl_;
  Vfp32_div_iter& dut_ = rtl_.dut;
};

TEST_F(Fp32DivIter, SpecialValues) {
  for (uint32_t a : kSpecials)
    for (uint32_t b : kSpecials) check(a, b);
}

TEST_F(Fp32DivIter, RandomOperandsEqualTheOneCycleDivider) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> metres(-100.0f, 100.0f);
  for (int i = 0; i < 20000; ++i) {
    uint32_t a = static_cast<uint32_t>(rng()), b = static_cast<uint32_t>(rng());
    if (i % 2) a = hls::bits(metres(rng)), b = hls::bits(metres(rng));
    const double exact = double(hls::from_bits(a)) / double(hls::from_bits(b));
    if (std::abs(exact) < 1.2e-38 && std::abs(exact) > 1.1e-38) continue;  // as near_underflow
    check(a, b);
  }
}

TEST_F(Fp32DivIter, BackToBackStarts) {
  // A start while a division is running abandons it for the new one.
  start(hls::bits(1.0f), hls::bits(3.0f));
  for (int i = 0; i < 4; ++i) cycle();
  EXPECT_EQ(divide(hls::bits(10.0f), hls::bits(4.0f)), hls::bits(2.5f));
  EXPECT_EQ(divide(hls::bits(-7.0f), hls::bits(2.0f)), hls::bits(-3.5f));
}
