// The schedule Vivado HLS gives the kernels in this folder under the paper's directives
// (clock 10 ns, everything else default: no loop pipelined, default allocation), derived
// from each loop body's operation chain and the operator latencies below. The derivation,
// step by step, is in hls/SCHEDULE.md; rtl/ implements exactly this schedule and
// tests/rtl_equivalence_test.cpp checks every kernel's cycle count against it.
// Nothing here is fitted to a published time.
#pragma once
#include <algorithm>
#include <cstdint>

namespace hls {

// Operator latencies in cycles for a Zynq-7000 (-1) at 100 MHz, as the HLS operator
// library instantiates them with default allocation. rtl/hls_latency.svh is the same
// table for the RTL kernels.
struct OperatorLatency {
  int fadd = 4;       // fadd / fsub
  int fmul = 3;
  int fdiv = 15;
  // fsqrt: 15, as a public Vitis HLS design's generated cores list it
  // (fsqrt_32ns_32ns_32_16_no_dsp_1, LATENCY 15, beside its fdiv_32ns_32ns_32_16_no_dsp_1,
  // LATENCY 15, and the fadd 4 / fmul 3 / sitofp 5 / fcmp 1 of this table); only the
  // document-form EDT (hls/edt_doc.h) has one.
  int fsqrt = 15;
  int fcmp = 1;
  int sitofp = 5;
  int fptosi = 1;
  int bram_read = 1;
  // Not in the table, stated here as assumptions of this derivation, and checked
  // against real Vivado/Vitis HLS reports in hls/HLS_REPORTS.md:
  int bram_write = 1;          // a store in a state of its own: after a floating-point core, or behind
                               // another store on its port
  int bram_write_chained = 0;  // a store whose data comes from a read or logic in the same state
  int stream_io = 1;           // one beat per cycle per AXI4-Stream port
  int loop = 1;                // the header state of a non-pipelined loop, once per iteration
  int loop_exit = 1;           // the header's failing test: once per execution of a non-pipelined loop
  int imul = 1;        // <=18-bit multiply, one DSP48E1 with its output register
  // The Q16.16 datapath (kernels.h, Datatype::fixed16): a Q16.16 quotient is a 48-bit
  // dividend over a 32-bit divisor, which HLS builds as a sequential divider of 52
  // stages (its generated core sdiv_48ns_32s_32_52_seq: dividend bits + 4); the product
  // by the grid size spans two DSP48E1; adds and compares take a cycle each.
  int sdiv48 = 52;
  int imul_wide = 2;
  int iadd = 1;
  int icmp = 1;
};

constexpr OperatorLatency kZynq7000At100MHz{};

// Per-iteration latencies of each loop of each kernel (see SCHEDULE.md).
struct Schedule {
  // Charged once each time a non-pipelined loop ends (trip x iteration + 1): after the
  // last iteration its header state runs once more, for the test that fails.
  int loop_exit;
  // Shared chain: cell/coordinate = fptosi((v / extent + 0.5) * grid), with the
  // range check (u >= 0) in parallel with the fptosi.
  int coord_chain;
  // occupancy grid
  int og_config, og_clear, og_point_in, og_point_out, og_row, og_cell_full, og_cell_empty;
  // point filtering
  int pf_config, pf_grid, pf_point_kept, pf_point_dropped, pf_point_out, pf_trailer;
  // box slicing
  int bs_config, bs_point, bs_row, bs_assign, bs_trailer;
  // occupancy grid with #pragma HLS PIPELINE on its loops (kernels.pipeline: og): each
  // loop's initiation interval and iteration depth; a pipelined loop of n iterations
  // takes (n - 1) * ii + depth cycles, and one more to leave it.
  int og_pl_clear_ii, og_pl_clear_depth, og_pl_point_ii, og_pl_point_depth, og_pl_cell_ii, og_pl_cell_depth;
  // point filtering likewise (kernels.pipeline: pf)
  int pf_pl_grid_ii, pf_pl_grid_depth, pf_pl_point_ii, pf_pl_point_depth;
  // box slicing (kernels.pipeline: bs): only its innermost loop, over a row's boxes
  int bs_pl_box_ii, bs_pl_box_depth;
  // the same two kernels with the Q16.16 datapath
  int fx_coord_chain, fx_og_config, fx_og_point_in, fx_og_point_out, fx_og_cell_full;
  int fx_pf_config, fx_pf_point_kept, fx_pf_point_dropped, fx_pf_point_out;
  // Euclidean distance transform (NUS document 9.6.2, bounded window): its input loop,
  // rows, the processing loop's cells into the output array (occupied / free, before the
  // window), the output loop's cells, the same two cells with the output loop merged in
  // (LOOP_MERGE), and the window's rows and iterations
  int edt_config, edt_load, edt_row, edt_occupied, edt_free, edt_store, edt_merged_occupied, edt_merged_free,
      edt_window_row, edt_window_cell;
  // The EDT as the document's 9.6.2 writes it (hls/edt_doc.h): the search over the whole
  // grid, a window cell that is occupied (its squared distance against the float
  // minDist^2), the square root when it improves, and the output loop's cells (no ROM).
  // Its other loops are the EDT's above.
  int edt_doc_window_hit, edt_doc_improve, edt_doc_store;
};

constexpr Schedule derive(const OperatorLatency& L) {
  Schedule s{};
  const int io = L.stream_io;
  s.loop_exit = L.loop_exit;
  s.coord_chain = L.fdiv + L.fadd + L.fmul + std::max(L.fptosi, L.fcmp);
  // x is read in cycle 0, y in cycle 1 (z in cycle 2, hidden); the y chain starts once
  // y is in, so an iteration waits 2 reads + one chain.
  const int reads_then_chain = 2 * io + s.coord_chain;

  s.og_config = 6 * io + L.sitofp;  // thr,width,height,gw,gh,n; then float(gw) || float(gh)
  s.og_clear = L.bram_write_chained + L.loop;  // the constants' stores in the loop state
  s.og_point_in = reads_then_chain + L.bram_read + std::max(L.fcmp, L.fadd) + L.bram_write + L.loop;
  s.og_point_out = reads_then_chain + L.loop;
  s.og_row = L.loop;
  s.og_cell_full = L.bram_read + L.sitofp + L.fdiv + L.fadd + L.fcmp + io + L.loop;
  s.og_cell_empty = L.bram_read + io + L.loop;

  s.pf_config = 5 * io + L.sitofp;     // width,height,gw,gh,n
  s.pf_grid = io + L.loop;             // read a cell and store it in the same state
  s.pf_point_kept = reads_then_chain + L.bram_read + 3 * io + L.loop;
  s.pf_point_dropped = reads_then_chain + L.bram_read + io + L.loop;  // write slot predicated off
  s.pf_point_out = reads_then_chain + L.loop;
  s.pf_trailer = io;

  // Pipelined occupancy grid. Clearing: a cell a cycle. Points: three reads from one
  // stream port bound the interval at 3, and the read-modify-write of a cell's sums
  // (BRAM read, the fadd, BRAM write) is a recurrence through memory that HLS cannot
  // prove independent from one point to the next, so it bounds it at 1 + 4 + 1 = 6.
  // Cells: no recurrence, one a cycle; the empty-cell branch is flattened into the
  // same slot.
  s.og_pl_clear_ii = 1;
  s.og_pl_clear_depth = 1;  // one stage, its stores
  s.og_pl_point_ii = std::max(3 * io, L.bram_read + L.fadd + L.bram_write);
  s.og_pl_point_depth = reads_then_chain + L.bram_read + std::max(L.fcmp, L.fadd) + L.bram_write;
  s.og_pl_cell_ii = 1;
  s.og_pl_cell_depth = L.bram_read + L.sitofp + L.fdiv + L.fadd + L.fcmp + io;

  // Pipelined point filtering. The grid: a cell a cycle. Points: three reads on one port
  // and, for a kept point, three writes on the other bound the interval at 3; no
  // recurrence (the grid is only read). The depth is 2 reads + the chain + the grid's
  // BRAM read + 3 writes.
  s.pf_pl_grid_ii = 1;
  s.pf_pl_grid_depth = io;
  s.pf_pl_point_ii = 3 * io;
  s.pf_pl_point_depth = reads_then_chain + L.bram_read + 3 * io;

  // Pipelined box slicing. The point loop holds a loop nest whose trip counts depend on
  // the point, so HLS can pipeline only the innermost loop, over a row's boxes: its four
  // writes on one port set both the interval and the depth.
  s.bs_pl_box_ii = 4 * io;
  s.bs_pl_box_depth = 4 * io;

  // Q16.16: cell = ((v / extent + 0.5) * grid) >> 16, then the range check. No
  // conversions: the configuration state is the only cycle after the six reads.
  s.fx_coord_chain = L.sdiv48 + L.iadd + L.imul_wide + L.icmp;
  const int fx_reads_then_chain = 2 * io + s.fx_coord_chain;
  s.fx_og_config = 6 * io + 1;
  // the integer compare's and add's results are stored in their own state
  s.fx_og_point_in = fx_reads_then_chain + L.bram_read + std::max(L.icmp, L.iadd) + L.bram_write_chained + L.loop;
  s.fx_og_point_out = fx_reads_then_chain + L.loop;
  s.fx_og_cell_full = L.bram_read + L.sdiv48 + L.iadd + L.icmp + io + L.loop;  // mean = sum / count
  s.fx_pf_config = 5 * io + 1;
  s.fx_pf_point_kept = fx_reads_then_chain + L.bram_read + 3 * io + L.loop;
  s.fx_pf_point_dropped = fx_reads_then_chain + L.bram_read + io + L.loop;
  s.fx_pf_point_out = fx_reads_then_chain + L.loop;

  // width,height,box_w,box_h,step,n; then per dimension in parallel the longer of
  //   m   = fptosi(box/step); rem = box - sitofp(m)*step
  //   K   = fptosi((extent - box)/step) + 1;  half = extent*0.5
  s.bs_config = 6 * io + std::max(L.fdiv + L.fptosi + L.sitofp + L.fmul + L.fadd,
                                  L.fadd + L.fdiv + L.fptosi);
  // s = v + half; id = fptosi(s/step); r = s - sitofp(id)*step; overlap from r < rem
  s.bs_point = 2 * io + L.fadd + L.fdiv + L.fptosi + L.sitofp + L.fmul + L.fadd + L.fcmp + L.loop;
  s.bs_row = L.imul + L.loop;          // row base = yid * boxes_per_row
  s.bs_assign = 4 * io + L.loop;       // x, y, z, box id
  s.bs_trailer = io;

  s.edt_config = 2 * io;                       // width, height
  s.edt_load = io + L.loop;                    // read a cell and store it in the same state
  s.edt_row = L.loop;
  // A cell's own bit (BRAM read), then: occupied -> 0 into the output array in the state
  // the bit arrives in; free -> the window, then its smallest squared distance into the
  // output array in the loop state after it; and the loop.
  s.edt_occupied = L.bram_read + L.bram_write_chained + L.loop;
  s.edt_free = L.bram_read + L.bram_write_chained + L.loop;
  // The output loop: the array (BRAM read), the square root from a ROM (BRAM read), the
  // write, the loop.
  s.edt_store = L.bram_read + L.bram_read + io + L.loop;
  // Merged, the output loop's body is in the processing loop's: an occupied cell writes
  // 0.0 once its bit is in; a free one reads the ROM with its smallest squared distance.
  s.edt_merged_occupied = L.bram_read + io + L.loop;
  s.edt_merged_free = L.bram_read + L.bram_read + io + L.loop;
  s.edt_window_row = L.loop;
  // A window cell: its bit (BRAM read) while dx*dx and dy*dy multiply, then the compare
  // and select chained behind them; and the loop.
  s.edt_window_cell = std::max(L.bram_read, L.imul) + L.loop;
  // The document's form. A search cell's bit (BRAM read) while the integer squared
  // distance multiplies, as above; a free one then takes the loop state (edt_window_cell).
  // An occupied one converts the squared distance to float (sitofp, while minDist *
  // minDist multiplies from the register: max(sitofp 5, fmul 3)), compares (fcmp) and
  // takes the loop state; if it is smaller, the square root of the converted distance
  // (fsqrt) comes between the compare and the loop state and becomes minDist.
  s.edt_doc_window_hit = std::max(L.bram_read, L.imul) + std::max(L.sitofp, L.fmul) + L.fcmp + L.loop;
  s.edt_doc_improve = L.fsqrt;
  // The output loop: the float from the array (BRAM read), the write, the loop.
  s.edt_doc_store = L.bram_read + io + L.loop;
  return s;
}

constexpr Schedule kSchedule = derive(kZynq7000At100MHz);

}  // namespace hls
