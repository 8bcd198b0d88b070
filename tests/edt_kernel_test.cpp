// The EDT accelerator: its RTL gives the HLS-style golden model's beats, bit for bit, in
// the golden model's cycles, on the document's 10 x 10 map and on larger ones; and the
// golden model's distance map is the software's bounded EDT.
#include <gtest/gtest.h>

#include <random>

#include "hls/edt.h"
#include "sw/edt.h"
#include "tests/random_grid.h"
#include "tests/kernel_harness.h"

using namespace testing_support;

namespace {

using testing_support::random_grid;

std::vector<uint32_t> edt_input(const sw::BinaryGrid& g) {
  std::vector<uint32_t> w{uint32_t(g.width), uint32_t(g.height)};
  for (auto c : g.cells) w.push_back(c);
  return w;
}

void check(const sw::BinaryGrid& g, int stall = 0, hls::EdtDirectives d = {}) {
  hls::axis in, out;
  for (auto b : words(edt_input(g))) in.write(b);
  const auto golden = hls::edt(in, out, d);
  const auto beats = out.drain();
  ASSERT_EQ(beats.size(), g.cells.size());
  // The golden model computes the software's bounded EDT.
  const auto sw_map = sw::edt_bounded(g, hls::kEdtMaxDist);
  for (size_t k = 0; k < beats.size(); ++k) ASSERT_EQ(beats[k].data, fbits(sw_map.cells[k])) << "cell " << k;
  EXPECT_TRUE(beats.back().last);
  const auto rtl = run_rtl(hls::edt_build(d), {words(edt_input(g))}, stall, 3);
  ASSERT_EQ(rtl.out.size(), beats.size());
  for (size_t k = 0; k < beats.size(); ++k) {
    ASSERT_EQ(rtl.out[k].data, beats[k].data) << "cell " << k;
    ASSERT_EQ(rtl.out[k].last, beats[k].last) << "cell " << k;
  }
  if (stall == 0) EXPECT_EQ(rtl.cycles, golden.cycles);
  else EXPECT_GE(rtl.cycles, golden.cycles);
}

}  // namespace

TEST(EdtKernel, DocumentsTenByTenMap) {
  check(random_grid(10, 10, 0.1, 1));
  check(random_grid(10, 10, 0.0, 2));  // nothing occupied: all at max_dist
  check(random_grid(10, 10, 1.0, 3));  // everything occupied
}

TEST(EdtKernel, LargerMapsAndWindowClipping) {
  check(random_grid(64, 48, 0.01, 4));
  check(random_grid(100, 100, 0.004, 5));
  check(random_grid(1, 37, 0.1, 6));
}

TEST(EdtKernel, RandomStallsOnBothSides) { check(random_grid(30, 20, 0.02, 7), 30); }

TEST(EdtKernel, CyclesOnTheTenByTenMap) {
  // Free cells of a 10 x 10 map with one occupied cell each search the whole (clipped)
  // map: 2 + 10 rows x (1 + its columns' exit 1) + 2 x 100 cells + the rows' exit 1 = 223
  // cycles into the output array (its store chained into the loop state); the occupied
  // one takes 2 (its 0 stored as its bit arrives). Input: 2 a cell and its
  // loop's exit. Processing and output: 10 rows x (1 + its cells' exit 1) and the rows'
  // exit, and the output loop's 4 a cell.
  sw::BinaryGrid g{10, 10, std::vector<uint8_t>(100, 0)};
  g.cells[55] = 1;
  hls::axis in, out;
  for (auto b : words(edt_input(g))) in.write(b);
  EXPECT_EQ(hls::edt(in, out).cycles,
            2u + 100u * 2u + 1u + (10u * 2u + 1u) + 99u * 223u + 2u + (10u * 2u + 1u) + 100u * 4u);
  // Merged, a free cell's ROM read and write take 4 + 10 x 2 + 200 + 1 = 225 cycles, with
  // no output loop: 10 x 2 + 1 + 400 - 99 x 2 - 1 = 222 cycles fewer.
  for (auto b : words(edt_input(g))) in.write(b);
  out.drain();
  EXPECT_EQ(hls::edt(in, out, {1, true}).cycles, 2u + 100u * 2u + 1u + (10u * 2u + 1u) + 99u * 225u + 3u);
}

TEST(EdtKernel, ScheduleFormulaEqualsTheKernelsCount) {
  for (auto [w, h, density, seed] : std::vector<std::tuple<int, int, double, int>>{
           {10, 10, 0.1, 21}, {64, 48, 0.02, 22}, {5, 90, 0.3, 23}, {120, 100, 0.01, 24}}) {
    const auto g = random_grid(w, h, density, uint64_t(seed));
    hls::axis in, out;
    for (auto b : words(edt_input(g))) in.write(b);
    EXPECT_EQ(hls::edt_cycles(g.cells.data(), g.width, g.height), hls::edt(in, out).cycles) << w << "x" << h;
    for (auto b : words(edt_input(g))) in.write(b);
    out.drain();
    EXPECT_EQ(hls::edt_cycles(g.cells.data(), g.width, g.height, {1, true}), hls::edt(in, out, {1, true}).cycles)
        << w << "x" << h << " merged";
  }
}

// Table 7's unroll and partition directives: eight window cells an iteration.
TEST(EdtKernel, UnrolledByEightWithPartitionedGrid) {
  check(random_grid(10, 10, 0.1, 41), 0, {8, false});
  check(random_grid(64, 48, 0.01, 42), 0, {8, false});
  check(random_grid(23, 31, 0.05, 43), 0, {8, false});  // widths that are not a multiple of 8
  check(random_grid(30, 20, 0.02, 44), 30, {8, false});
  for (auto [w, h, seed] : std::vector<std::tuple<int, int, int>>{{10, 10, 45}, {37, 29, 46}}) {
    const auto g = random_grid(w, h, 0.03, uint64_t(seed));
    hls::axis in, out;
    for (auto b : words(edt_input(g))) in.write(b);
    EXPECT_EQ(hls::edt_cycles(g.cells.data(), g.width, g.height, {8, false}), hls::edt(in, out, {8, false}).cycles);
    for (auto b : words(edt_input(g))) in.write(b);
    out.drain();
    EXPECT_EQ(hls::edt_cycles(g.cells.data(), g.width, g.height, {8, true}), hls::edt(in, out, {8, true}).cycles);
  }
}

// Table 7's loop merge: the output loop merged into processing, alone and with unroll 8;
// the same beats as the three-loop kernel, sooner.
TEST(EdtKernel, OutputLoopMergedIntoProcessing) {
  for (hls::EdtDirectives d : {hls::EdtDirectives{1, true}, hls::EdtDirectives{8, true}}) {
    check(random_grid(10, 10, 0.1, 51), 0, d);
    check(random_grid(10, 10, 1.0, 52), 0, d);
    check(random_grid(64, 48, 0.01, 53), 0, d);
    check(random_grid(23, 31, 0.05, 54), 30, d);
  }
  const auto g = random_grid(40, 40, 0.05, 55);
  EXPECT_LT(hls::edt_cycles(g.cells.data(), 40, 40, {1, true}), hls::edt_cycles(g.cells.data(), 40, 40));
}
