// The NUS document's EDT accelerator (its sections 9.6.2 and 15.3) as an HLS-style kernel:
// the occupancy grid streams in (width, height, then one 0/1 word a cell), the distance
// map streams out (one float a cell, TLAST on the last), each cell's distance to the
// nearest occupied cell within the bounded window, clamped at kEdtMaxDist. Built under
// default directives (no pipelining, unrolling or partitioning); the Table 7 directives
// are not yet modelled. The square root needs no float unit: inside the window only
// squared distances below kEdtMaxDist^2 can beat the clamp, and a ROM of their square
// roots gives exactly what the software's sqrtf does.
#pragma once
#include "hls/kernels.h"

namespace hls {

constexpr int kEdtMaxSide = 512;  // the grid array: 512 x 512 bits, address y*512 + x
constexpr int kEdtMaxDist = 10;   // the document's maxDist

// unroll: Table 7's LOOP UNROLL on the window's column loop, with ARRAY_PARTITION cyclic
// by the same factor on the grid so the unrolled reads hit distinct banks; a power of two
// (1 = the default directives). An iteration then tests `unroll` window cells at once:
// their reads in parallel, their squares and the minimum of them chained behind.
KernelRun edt(axis& in, axis& out, int unroll = 1);

// The cycles edt() takes on a grid, from its schedule alone, without computing the map:
// what the co-simulation charges for a full-size grid (tests/edt_kernel_test.cpp shows
// it equal to edt() and so, through the equivalence tests, to the RTL).
uint64_t edt_cycles(const uint8_t* cells, int32_t width, int32_t height, int unroll = 1);

}  // namespace hls
