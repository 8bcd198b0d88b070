#include "hls/kernels.h"

#include <algorithm>
#include <climits>
#include <stdexcept>

#include "hls/fp32.h"
#include "hls/schedule.h"

namespace hls {
namespace {

float read_f(axis& s) { return from_bits(s.read().data); }
uint32_t read_u(axis& s) { return s.read().data; }
void write_u(axis& s, uint32_t v, bool last = false) { s.write({v, last}); }

// (v / extent + 0.5) * grid, truncated; valid when the scaled value is >= 0 and the
// index below the grid size (points outside the map are dropped, NaN too).
struct Coord { int32_t index; bool valid; };

// The two datapaths of occupancy_grid and point_filter, each with its schedule.
struct Float32 {
  using Value = float;
  using Sum = float;
  static Value value(uint32_t w) { return from_bits(w); }
  static float grid_value(int32_t g) { return sitofp(g); }
  static Coord coord(Value v, Value extent, float grid_f, int32_t grid) {
    const float u = fmul(fadd(fdiv(v, extent), 0.5f), grid_f);
    const int32_t i = fptosi(u);
    return {i, !flt(u, 0.0f) && u == u && i < grid};
  }
  static Value highest() { return from_bits(0x7f800000u); }  // +inf
  static Sum zero() { return 0.0f; }
  static bool less(Value a, Value b) { return flt(a, b); }
  static Sum add(Sum s, Value v) { return fadd(s, v); }
  static bool active(Sum sum, int32_t count, Value zmin, Value threshold) {
    return fgt(fsub(fdiv(sum, sitofp(count)), zmin), threshold);
  }
  static int config(const Schedule& S, bool og) { return og ? S.og_config : S.pf_config; }
  static int point_in(const Schedule& S) { return S.og_point_in; }
  static int point_out(const Schedule& S, bool og) { return og ? S.og_point_out : S.pf_point_out; }
  static int cell_full(const Schedule& S) { return S.og_cell_full; }
  static int kept(const Schedule& S) { return S.pf_point_kept; }
  static int dropped(const Schedule& S) { return S.pf_point_dropped; }
};

struct Fixed16 {
  using Value = int32_t;
  using Sum = int64_t;  // 48 bits in the RTL: 2^16 per metre, at most 2^26 points a cell
  static Value value(uint32_t w) { return static_cast<int32_t>(w); }
  static float grid_value(int32_t) { return 0; }  // unused
  static Coord coord(Value v, Value extent, float, int32_t grid) {
    // ap_fixed<32,16> division: a 48-bit dividend, the quotient kept to 32 bits.
    const int32_t q = static_cast<int32_t>((static_cast<int64_t>(v) * 65536) / extent);
    const int64_t u = (static_cast<int64_t>(q) + 32768) * grid;  // (q + 0.5) * grid
    const int64_t i = u >> 16;
    return {static_cast<int32_t>(i), u >= 0 && i < grid};
  }
  static Value highest() { return INT32_MAX; }
  static Sum zero() { return 0; }
  static bool less(Value a, Value b) { return a < b; }
  static Sum add(Sum s, Value v) { return s + v; }
  static bool active(Sum sum, int32_t count, Value zmin, Value threshold) {
    return sum / count - zmin > threshold;
  }
  static int config(const Schedule& S, bool og) { return og ? S.fx_og_config : S.fx_pf_config; }
  static int point_in(const Schedule& S) { return S.fx_og_point_in; }
  static int point_out(const Schedule& S, bool og) { return og ? S.fx_og_point_out : S.fx_pf_point_out; }
  static int cell_full(const Schedule& S) { return S.fx_og_cell_full; }
  static int kept(const Schedule& S) { return S.fx_pf_point_kept; }
  static int dropped(const Schedule& S) { return S.fx_pf_point_dropped; }
};


}  // namespace

namespace {

// A pipelined loop's cycles: (n - 1) * ii + depth, and one to leave it; none if it
// does not run.
uint64_t pipelined_loop(uint64_t n, int ii, int depth) { return n == 0 ? 0 : (n - 1) * uint64_t(ii) + uint64_t(depth) + 1; }

template <class D>
KernelRun occupancy_grid_with(axis& in, axis& out, bool pipelined) {
  using V = typename D::Value;
  const Schedule& S = kSchedule;
  static V zmin[kMaxCells];
  static typename D::Sum zsum[kMaxCells];
  static int32_t zcount[kMaxCells];
  KernelRun run;

CONFIG:
  const V threshold = D::value(read_u(in)), width = D::value(read_u(in)), height = D::value(read_u(in));
  const int32_t gw = static_cast<int32_t>(read_u(in)), gh = static_cast<int32_t>(read_u(in));
  const uint32_t n = read_u(in);
  const float gw_f = D::grid_value(gw), gh_f = D::grid_value(gh);
  run.cycles += D::config(S, true);

CLEAR:
  for (int32_t y = 0; y < gh; ++y)
    for (int32_t x = 0; x < gw; ++x) {
      const int c = y * kMaxGridSide + x;
      zmin[c] = D::highest();
      zsum[c] = D::zero();
      zcount[c] = 0;
      if (!pipelined) run.cycles += S.og_clear;
    }
  // The nest is one loop (HLS flattens a perfect nest): one exit.
  run.cycles += pipelined ? pipelined_loop(uint64_t(gw) * uint64_t(gh), S.og_pl_clear_ii, S.og_pl_clear_depth)
                          : uint64_t(S.loop_exit);

POINTS:
  for (uint32_t i = 0; i < n; ++i) {
    const V px = D::value(read_u(in)), py = D::value(read_u(in)), pz = D::value(read_u(in));
    const Coord cx = D::coord(px, width, gw_f, gw), cy = D::coord(py, height, gh_f, gh);
    if (!(cx.valid && cy.valid)) {
      if (!pipelined) run.cycles += D::point_out(S, true);
      continue;
    }
    const int c = cy.index * kMaxGridSide + cx.index;
    if (D::less(pz, zmin[c])) zmin[c] = pz;
    zsum[c] = D::add(zsum[c], pz);
    zcount[c] = zcount[c] + 1;
    if (!pipelined) run.cycles += D::point_in(S);
  }
  run.cycles += pipelined ? pipelined_loop(n, S.og_pl_point_ii, S.og_pl_point_depth) : uint64_t(S.loop_exit);

CELLS:
  for (int32_t y = 0; y < gh; ++y) {
    if (!pipelined) run.cycles += S.og_row;  // pipelined: the nest flattened into one loop
    for (int32_t x = 0; x < gw; ++x) {
      const int c = y * kMaxGridSide + x;
      bool active = false;
      if (zcount[c] != 0) {
        active = D::active(zsum[c], zcount[c], zmin[c], threshold);
        if (!pipelined) run.cycles += D::cell_full(S);
      } else {
        if (!pipelined) run.cycles += S.og_cell_empty;
      }
      write_u(out, active ? 1u : 0u, y == gh - 1 && x == gw - 1);
    }
    if (!pipelined) run.cycles += S.loop_exit;  // the row's cells
  }
  run.cycles += pipelined ? pipelined_loop(uint64_t(gw) * uint64_t(gh), S.og_pl_cell_ii, S.og_pl_cell_depth)
                          : uint64_t(S.loop_exit);  // the rows
  return run;
}

template <class D>
KernelRun point_filter_with(axis& grid_in, axis& points_in, axis& out, bool pipelined) {
  using V = typename D::Value;
  const Schedule& S = kSchedule;
  static bool grid[kMaxCells];
  KernelRun run;

CONFIG:
  const V width = D::value(read_u(points_in)), height = D::value(read_u(points_in));
  const int32_t gw = static_cast<int32_t>(read_u(points_in));
  const int32_t gh = static_cast<int32_t>(read_u(points_in));
  const uint32_t n = read_u(points_in);
  const float gw_f = D::grid_value(gw), gh_f = D::grid_value(gh);
  run.cycles += D::config(S, false);

GRID:
  for (int32_t y = 0; y < gh; ++y)
    for (int32_t x = 0; x < gw; ++x) {
      grid[y * kMaxGridSide + x] = grid_in.read().data != 0;
      if (!pipelined) run.cycles += S.pf_grid;
    }
  // Flattened, as og's clear: one exit.
  run.cycles += pipelined ? pipelined_loop(uint64_t(gw) * uint64_t(gh), S.pf_pl_grid_ii, S.pf_pl_grid_depth)
                          : uint64_t(S.loop_exit);

POINTS:
  uint32_t kept = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t bx = read_u(points_in), by = read_u(points_in), bz = read_u(points_in);
    const Coord cx = D::coord(D::value(bx), width, gw_f, gw);
    const Coord cy = D::coord(D::value(by), height, gh_f, gh);
    if (!(cx.valid && cy.valid)) {
      if (!pipelined) run.cycles += D::point_out(S, false);
      continue;
    }
    if (grid[cy.index * kMaxGridSide + cx.index]) {
      write_u(out, bx);
      write_u(out, by);
      write_u(out, bz);
      ++kept;
      if (!pipelined) run.cycles += D::kept(S);
    } else {
      if (!pipelined) run.cycles += D::dropped(S);
    }
  }
  run.cycles += pipelined ? pipelined_loop(n, S.pf_pl_point_ii, S.pf_pl_point_depth) : uint64_t(S.loop_exit);
  write_u(out, kept, true);
  run.cycles += S.pf_trailer;
  return run;
}

}  // namespace

KernelRun occupancy_grid(axis& in, axis& out, Datatype d, bool pipelined) {
  if (pipelined && d != Datatype::float32) throw std::invalid_argument("the pipelined occupancy grid is float32 only");
  return d == Datatype::fixed16 ? occupancy_grid_with<Fixed16>(in, out, false) : occupancy_grid_with<Float32>(in, out, pipelined);
}

KernelRun point_filter(axis& grid_in, axis& points_in, axis& out, Datatype d, bool pipelined) {
  if (pipelined && d != Datatype::float32) throw std::invalid_argument("the pipelined point filtering is float32 only");
  return d == Datatype::fixed16 ? point_filter_with<Fixed16>(grid_in, points_in, out, false)
                                : point_filter_with<Float32>(grid_in, points_in, out, pipelined);
}

namespace {
// Per-dimension constants of Algorithm 3: boxes start every `step`, each `box` wide.
struct BoxAxis {
  float half;      // extent / 2: shifts coordinates to [0, extent)
  float step;
  int32_t m;       // floor(box / step): previous boxes a point can also lie in
  float rem;       // box - m*step: a point whose offset in its step is below this lies in m
  int32_t count;   // boxes along this dimension
};
BoxAxis box_axis(float extent, float box, float step) {
  BoxAxis a;
  a.half = fmul(extent, 0.5f);
  a.step = step;
  a.m = fptosi(fdiv(box, step));
  a.rem = fsub(box, fmul(sitofp(a.m), step));
  a.count = fptosi(fdiv(fsub(extent, box), step)) + 1;
  return a;
}
// Equations 1-3: the most advanced box (1) and how many earlier boxes overlap the point.
// The simple case (step > box/2, Eq. 2) is m == 1: one earlier box when r < box - step.
// For the multiple case this uses the exact count, m or m-1, rather than Eq. 3's fixed
// floor(box/step), which would add a box the point is not in whenever r >= rem.
struct BoxRange { int32_t lo, hi; };
BoxRange box_range(float v, const BoxAxis& a) {
  const float s = fadd(v, a.half);
  const int32_t id = fptosi(fdiv(s, a.step));
  const float r = fsub(s, fmul(sitofp(id), a.step));
  const int32_t overlap = flt(r, a.rem) ? a.m : a.m - 1;
  if (flt(s, 0.0f) || !(s == s)) return {1, 0};      // left of the map (or NaN): none
  return {std::max(id - overlap, 0), std::min(id, a.count - 1)};
}
}  // namespace

KernelRun box_slicing(axis& in, axis& out, bool pipelined) {
  const Schedule& S = kSchedule;
  KernelRun run;

CONFIG:
  const float width = read_f(in), height = read_f(in);
  const float box_w = read_f(in), box_h = read_f(in), step = read_f(in);
  const uint32_t n = read_u(in);
  const BoxAxis ax = box_axis(width, box_w, step), ay = box_axis(height, box_h, step);
  run.cycles += S.bs_config;

POINTS:
  uint32_t assigned = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t bx = read_u(in), by = read_u(in), bz = read_u(in);
    const BoxRange rx = box_range(from_bits(bx), ax), ry = box_range(from_bits(by), ay);
    run.cycles += S.bs_point;
    if (rx.lo > rx.hi || ry.lo > ry.hi) continue;
  ROWS:
    for (int32_t yid = ry.lo; yid <= ry.hi; ++yid) {
      const int32_t row = yid * ax.count;
      run.cycles += S.bs_row;
    BOXES:
      for (int32_t xid = rx.lo; xid <= rx.hi; ++xid) {
        write_u(out, bx);
        write_u(out, by);
        write_u(out, bz);
        write_u(out, static_cast<uint32_t>(row + xid));
        ++assigned;
        if (!pipelined) run.cycles += S.bs_assign;
      }
      run.cycles += pipelined ? pipelined_loop(uint64_t(rx.hi - rx.lo + 1), S.bs_pl_box_ii, S.bs_pl_box_depth)
                              : uint64_t(S.loop_exit);
    }
    run.cycles += S.loop_exit;  // the rows (never pipelined)
  }
  run.cycles += S.loop_exit;  // the points (never pipelined)
  write_u(out, assigned, true);
  run.cycles += S.bs_trailer;
  return run;
}

}  // namespace hls
