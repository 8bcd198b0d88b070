// The three segmentation kernels (occupancy grid, point filter, box slicer; their document
// is cited in configs/published/) as HLS-style C++: fixed-size
// arrays, AXI4-Stream in and out, configuration streamed first. These are the golden
// models: rtl/ must produce the same output beats for the same input beats, in the
// number of cycles each kernel accumulates from hls/schedule.h.
//
// Directives (the paper's): clock period 10 ns, all others default (no PIPELINE, no
// UNROLL, no ARRAY_PARTITION), float32 datapath.
#pragma once
#include <cstdint>

#include "hls/stream.h"

namespace hls {

// Cell arrays are sized for the largest grid the BRAM budget allows; a power of two
// per row makes the address y*128 + x a concatenation, with no multiplier.
constexpr int kMaxGridSide = 128;
constexpr int kMaxCells = kMaxGridSide * kMaxGridSide;

// Input stream layouts (32-bit beats; f = IEEE float bits, u = unsigned):
//   occupancy_grid: f threshold, f width, f height, u grid_w, u grid_h, u n, then n*(x,y,z)
//   point_filter  : grid stream = grid_w*grid_h beats of 0/1 (TLAST on the last);
//                   points = f width, f height, u grid_w, u grid_h, u n, then n*(x,y,z)
//   box_slicing   : f width, f height, f box_w, f box_h, f step, u n, then n*(x,y,z)
// Outputs:
//   occupancy_grid: grid_w*grid_h beats of 0/1, row-major, TLAST on the last
//   point_filter  : 3 beats (x,y,z) per kept point, then u count with TLAST
//   box_slicing   : 4 beats (x,y,z,u box id) per (point, box), then u count with TLAST
struct KernelRun {
  uint64_t cycles = 0;   // latency under kSchedule, first input beat to last output beat
};

// The datapath of occupancy_grid and point_filter: the paper's float32, or Q16.16 fixed
// point (a signed 32-bit word, 16 fraction bits, as ap_fixed<32,16>): coordinates,
// extents, heights and the threshold arrive as Q16.16 words (the PS converts them, see
// sw/fixed_point.h), the per-cell height sum is 48 bits, and a mean is truncated toward
// zero. Kept points leave point_filter as the Q16.16 words they came in as.
enum class Datatype { float32, fixed16 };

// pipelined: occupancy_grid's loops under #pragma HLS PIPELINE (float32 only), as
// hls/schedule.h derives their intervals; the results are the same.
KernelRun occupancy_grid(axis& in, axis& out, Datatype d = Datatype::float32, bool pipelined = false);
KernelRun point_filter(axis& grid_in, axis& points_in, axis& out, Datatype d = Datatype::float32,
                       bool pipelined = false);
KernelRun box_slicing(axis& in, axis& out, bool pipelined = false);

}  // namespace hls
