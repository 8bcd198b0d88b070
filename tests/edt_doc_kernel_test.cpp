// The EDT as the NUS document writes it (hls/edt_doc.h): its RTL gives the golden model's
// beats bit for bit in the golden model's cycles, on 10 x 10 maps and larger ones; its
// distance map is our EDT's (hls/edt.h), and its cycles are the schedule's per search cell.
#include <gtest/gtest.h>

#include "hls/edt.h"
#include "hls/edt_doc.h"
#include "hls/fp32.h"
#include "hls/schedule.h"
#include "tests/kernel_harness.h"
#include "tests/random_grid.h"

using namespace testing_support;

namespace {

std::vector<uint32_t> edt_input(const sw::BinaryGrid& g) {
  std::vector<uint32_t> w{uint32_t(g.width), uint32_t(g.height)};
  for (auto c : g.cells) w.push_back(c);
  return w;
}

hls::KernelRun golden(const sw::BinaryGrid& g, std::vector<hls::AxisBeat>* beats) {
  hls::axis in, out;
  for (auto b : words(edt_input(g))) in.write(b);
  const auto run = hls::edt_doc(in, out);
  *beats = out.drain();
  return run;
}

void check(const sw::BinaryGrid& g, int stall = 0) {
  std::vector<hls::AxisBeat> beats;
  const auto run = golden(g, &beats);
  ASSERT_EQ(beats.size(), g.cells.size());
  EXPECT_TRUE(beats.back().last);
  // The same distance map as our form: no squared distance of 100 or more beats 10.0f^2.
  hls::axis in, out;
  for (auto b : words(edt_input(g))) in.write(b);
  hls::edt(in, out);
  const auto ours = out.drain();
  for (size_t k = 0; k < beats.size(); ++k) ASSERT_EQ(beats[k].data, ours[k].data) << "cell " << k;
  const auto rtl = run_rtl("edt_doc", {words(edt_input(g))}, stall, 3);
  ASSERT_EQ(rtl.out.size(), beats.size());
  for (size_t k = 0; k < beats.size(); ++k) {
    ASSERT_EQ(rtl.out[k].data, beats[k].data) << "cell " << k;
    ASSERT_EQ(rtl.out[k].last, beats[k].last) << "cell " << k;
  }
  if (stall == 0) EXPECT_EQ(rtl.cycles, run.cycles);
  else EXPECT_GE(rtl.cycles, run.cycles);
}

}  // namespace

TEST(EdtDocKernel, TenByTenMaps) {
  check(random_grid(10, 10, 0.5, 1));  // the C verification's random bitmap
  check(random_grid(10, 10, 0.1, 2));
  check(random_grid(10, 10, 0.0, 3));  // nothing occupied: all at maxDist
  check(random_grid(10, 10, 1.0, 4));  // everything occupied
}

TEST(EdtDocKernel, LargerMapsBeyondMaxDist) {
  check(random_grid(32, 24, 0.02, 5));  // cells farther than maxDist from any occupied one
  check(random_grid(1, 37, 0.1, 6));
  check(random_grid(23, 5, 0.3, 7));
}

TEST(EdtDocKernel, RandomStallsOnBothSides) { check(random_grid(12, 9, 0.2, 8), 30); }

TEST(EdtDocKernel, CyclesOnTheTenByTenMap) {
  // One occupied cell, (5, 5): a free cell's search is ours (223 cycles with its loops and
  // store), and the occupied search cell takes 8 instead of 2 (the read, sitofp 5, fcmp 1,
  // the loop) and, as every free cell lies within sqrt(50) of it, the square root's 15.
  // The output loop takes 3 a cell (no ROM).
  sw::BinaryGrid g{10, 10, std::vector<uint8_t>(100, 0)};
  g.cells[55] = 1;
  std::vector<hls::AxisBeat> beats;
  EXPECT_EQ(golden(g, &beats).cycles,
            2u + 100u * 2u + 1u + (10u * 2u + 1u) + 99u * (223u + 6u + 15u) + 2u + (10u * 2u + 1u) + 100u * 3u);
  const hls::Schedule& S = hls::kSchedule;
  EXPECT_EQ(S.edt_doc_window_hit, 8);
  EXPECT_EQ(S.edt_doc_improve, 15);
  EXPECT_EQ(S.edt_doc_store, 3);
}

TEST(EdtDocKernel, AnEqualDistanceCostsARootWhenMinDistSquaredRoundsUp) {
  // Of the squared distances below 100, fl(fl(sqrt s)^2) rounds above s for 37, 61, 82
  // (and below it for 2, 7, 8, 18, ...): an occupied cell at the same distance as the best
  // so far then beats minDist^2 and costs a second square root.
  for (int32_t s : {37, 61, 82}) {
    const float root = hls::fsqrt(float(s));
    EXPECT_GT(hls::fmul(root, root), float(s)) << s;
  }
  const float root2 = hls::fsqrt(2.0f);
  EXPECT_LT(hls::fmul(root2, root2), 2.0f);
  // An 8 x 7 map, occupied A = (0, 6) and B = (2, 6), A searched first. A free cell (x, y)
  // takes a root for A (every distance here is below 100) and one for B when B is nearer
  // (x > 1) or as near with a squared distance that rounds up: (1, 0) at 1 + 36 = 37.
  const int32_t w = 8, h = 7;
  sw::BinaryGrid g{w, h, std::vector<uint8_t>(size_t(w * h), 0)};
  g.cells[6 * w + 0] = g.cells[6 * w + 2] = 1;
  uint64_t expected = 2 + 2 * uint64_t(w * h) + 1 + 2 * (uint64_t(h) * 2 + 1) + 3 * uint64_t(w * h) + 2 * 2;
  for (int32_t y = 0; y < h; ++y)
    for (int32_t x = 0; x < w; ++x) {
      if (g.cells[size_t(y * w + x)]) continue;
      const uint64_t roots = 1 + (x > 1 ? 1 : 0) + (x == 1 && y == 0 ? 1 : 0);
      expected += 2 + uint64_t(h) * 2 + 2 * uint64_t(w * h) + 1 + 2 * 6 + 15 * roots;
    }
  std::vector<hls::AxisBeat> beats;
  EXPECT_EQ(golden(g, &beats).cycles, expected);
  check(g);
}
