// What the ARM-side code executed, as iteration counts of its loop bodies and branch
// paths. sw/ holds no instruction mix: a body's instructions are measured from the
// compiled code (configs/mixes/, scripts/measure-mixes.sh) and a platform's CPU cost model
// turns counts times measured mixes into time. Each loop's events are chosen so that the
// compiled code's instruction count is linear in them; the measurement checks that.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace sw {

// name, then the table key. A function's ".call" event counts its calls (its set-up and
// allocation); the others count the iterations of a body or the times a path is taken.
#define SW_LOOPS(X)                                                                      \
  X(seg_grid_call, "seg.grid.call")             /* a task (its grid and filter blocks) */ \
  X(seg_grid_cell, "seg.grid.cell")             /* a cell of the task's block */         \
  X(seg_grid_point, "seg.grid.point")           /* a point tested against the cell */    \
  X(seg_grid_xhit, "seg.grid.xhit")             /* ...whose x column matches */          \
  X(seg_grid_hit, "seg.grid.hit")               /* ...and its y row too (as many as the */ \
                                                /* points filtering finds in the grid) */ \
  X(seg_grid_full, "seg.grid.full")             /* a cell with points */                 \
  X(seg_filter_point, "seg.filter.point")                                                \
  X(seg_filter_keep, "seg.filter.keep")                                                  \
  X(box_call, "box.call")                       /* native box slicing */                 \
  X(box_box, "box.box")                                                                  \
  X(box_point, "box.point")                     /* a point tested against a box */       \
  X(box_hit, "box.hit")                                                                  \
  X(edt_naive_call, "edt.naive.call")                                                    \
  X(edt_naive_cell, "edt.naive.cell")                                                    \
  X(edt_naive_free, "edt.naive.free")           /* a free cell: scan the grid */         \
  X(edt_naive_row, "edt.naive.row")             /* a row of that scan */                 \
  X(edt_naive_pair, "edt.naive.pair")           /* a candidate cell */                   \
  X(edt_naive_hit, "edt.naive.hit")             /* ...that is occupied */                \
  X(edt_bounded_call, "edt.bounded.call")                                                \
  X(edt_bounded_cell, "edt.bounded.cell")                                                \
  X(edt_bounded_free, "edt.bounded.free")       /* a free cell: its window */            \
  X(edt_bounded_row, "edt.bounded.row")         /* a window row */                       \
  X(edt_bounded_pair, "edt.bounded.pair")       /* a window cell */                      \
  X(edt_bounded_hit, "edt.bounded.hit")         /* ...that is occupied */                \
  X(edt_bounded_root, "edt.bounded.root")       /* ...and nearer: a square root */       \
  X(edt_exact_call, "edt.exact.call")                                                    \
  X(edt_exact_column, "edt.exact.column")                                                \
  X(edt_exact_cell, "edt.exact.cell")                                                    \
  X(edt_exact_row, "edt.exact.row")                                                      \
  X(edt_exact_pop, "edt.exact.pop")             /* a parabola dropped from the envelope */ \
  X(edt_exact_push, "edt.exact.push")           /* a parabola added to it */             \
  X(edt_exact_reset, "edt.exact.reset")         /* the envelope emptied: restarted */    \
  X(edt_exact_none, "edt.exact.none")           /* a cell with no occupied cell */       \
  X(slam_scan_call, "slam.scan.call")           /* ReadAScan */                          \
  X(slam_scan_beam, "slam.scan.beam")                                                    \
  X(slam_scan_point, "slam.scan.point")         /* a beam in range: a point */           \
  X(slam_local_call, "slam.local.call")         /* ExtractLocalMap */                    \
  X(slam_local_scan, "slam.local.scan")         /* a scan point: its bounding box */     \
  X(slam_local_map, "slam.local.map")           /* a map point tested */                 \
  X(slam_local_keep, "slam.local.keep")         /* ...inside: kept */                    \
  X(slam_grid_call, "slam.grid.call")           /* OccuGrid */                           \
  X(slam_grid_point, "slam.grid.point")                                                  \
  X(slam_grid_cell, "slam.grid.cell")                                                    \
  X(slam_match_call, "slam.match.call")         /* FastMatch */                          \
  X(slam_match_iter, "slam.match.iter")         /* a hill-climbing iteration: 27 poses */ \
  X(slam_match_point, "slam.match.point")       /* a scan point at a candidate pose */   \
  X(slam_match_inside, "slam.match.inside")     /* ...that lands inside the grid */      \
  X(slam_match_better, "slam.match.better")     /* a candidate that improves */          \
  X(slam_match_copy, "slam.match.copy")         /* ...a point of its hits kept */        \
  X(slam_key_call, "slam.key.call")             /* AddAKeyScan */                        \
  X(slam_key_point, "slam.key.point")           /* a scan point tested */                \
  X(slam_key_add, "slam.key.add")               /* ...added to the map */                \
  X(xb_pack_chunk, "xillybus.pack.chunk")       /* a write() of packed points */         \
  X(xb_pack_point, "xillybus.pack.point")                                                \
  X(xb_pack_point_q16, "xillybus.pack.point_q16")                                        \
  X(xb_unpack_chunk, "xillybus.unpack.chunk")   /* a read() appended */                  \
  X(xb_unpack_word, "xillybus.unpack.word")                                              \
  X(xb_kept_point_q16, "xillybus.kept_point_q16") /* a kept point from Q16.16 words */ \
  X(dma_poll, "dma.poll")                       /* a status read tested */               \
  X(fifo_word, "fifo.word")                     /* a word to or from the FIFO by PIO */  \
  X(edt_pack_cell, "edt_offload.pack.cell")                                              \
  X(edt_unpack_cell, "edt_offload.unpack.cell")                                          \
  X(esp_scan_byte, "esp32.scan_byte")           /* ESP32 HTTP client: a byte scanned */  \
  X(esp_copy_byte, "esp32.copy_byte")                                                    \
  X(esp_digit, "esp32.digit")                                                            \
  X(esp_value_done, "esp32.value_done")                                                  \
  X(rec_group_call, "rec.group.call")           /* boxes gathered from the assignments */ \
  X(rec_group_assign, "rec.group.assign")       /* an assignment: counted, then placed */ \
  X(rec_group_slot, "rec.group.slot")           /* a box of the slicing's grid */        \
  X(rec_group_box, "rec.group.box")             /* ...that holds a point */              \
  X(rec_stage_box, "rec.stage.box")             /* recognition: a box visited */         \
  X(rec_stage_classified, "rec.stage.classified") /* ...with min_points: features, svm_predict */ \
  X(rec_stage_point, "rec.stage.point")         /* a point into the box's moments */     \
  X(rec_stage_feature, "rec.stage.feature")     /* a feature scaled into a LIBSVM node */ \
  X(rec_stage_sv, "rec.stage.sv")               /* an RBF kernel value: a support vector */ \
  X(rec_stage_sv_term, "rec.stage.sv_term")     /* ...a feature of it (sv x features) */ \
  X(rec_stage_coef, "rec.stage.coef")           /* a coefficient of a pairwise decision */ \
  X(rec_stage_pair, "rec.stage.pair")           /* a one-against-one decision and vote */

enum class Loop : uint8_t {
#define SW_LOOP_ENUM(name, key) name,
  SW_LOOPS(SW_LOOP_ENUM)
#undef SW_LOOP_ENUM
};
#define SW_LOOP_COUNT(name, key) +1
inline constexpr size_t kLoops = 0 SW_LOOPS(SW_LOOP_COUNT);
#undef SW_LOOP_COUNT

inline constexpr std::array<std::string_view, kLoops> kLoopKeys = {
#define SW_LOOP_KEY(name, key) key,
    SW_LOOPS(SW_LOOP_KEY)
#undef SW_LOOP_KEY
};
inline std::string_view loop_key(Loop l) { return kLoopKeys[size_t(l)]; }

// Concurrent tasks each keep their own.
struct LoopCounts {
  std::array<uint64_t, kLoops> n{};
  // Bytes the loops stream from arrays larger than the caches (the record sizes they
  // walk, sizeof of what they read): the roofline's DRAM side.
  uint64_t stream_bytes = 0;

  void add(Loop l, uint64_t times = 1) { n[size_t(l)] += times; }
  void stream(uint64_t bytes) { stream_bytes += bytes; }
  uint64_t operator[](Loop l) const { return n[size_t(l)]; }
  LoopCounts& operator+=(const LoopCounts& o) {
    for (size_t i = 0; i < kLoops; ++i) n[i] += o.n[i];
    stream_bytes += o.stream_bytes;
    return *this;
  }
  LoopCounts& operator-=(const LoopCounts& o) {
    for (size_t i = 0; i < kLoops; ++i) n[i] -= o.n[i];
    stream_bytes -= o.stream_bytes;
    return *this;
  }
  LoopCounts operator-(const LoopCounts& o) const { return LoopCounts(*this) -= o; }
  LoopCounts operator*(uint64_t k) const {
    LoopCounts r = *this;
    for (auto& v : r.n) v *= k;
    r.stream_bytes *= k;
    return r;
  }
  bool operator==(const LoopCounts& o) const { return n == o.n && stream_bytes == o.stream_bytes; }
  bool operator!=(const LoopCounts& o) const { return !(*this == o); }
};

// What the code runs with when nobody counts: the build a board runs, and the one the
// mixes are measured from. Its calls compile to nothing, so the measured loop bodies
// hold no counting.
struct NoTally {
  void add(Loop, uint64_t = 1) {}
  void stream(uint64_t) {}
};

}  // namespace sw
