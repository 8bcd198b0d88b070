#include "hls/kernels.h"

#include <algorithm>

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
Coord coord(float v, float extent, float grid_f, int32_t grid) {
  const float u = fmul(fadd(fdiv(v, extent), 0.5f), grid_f);
  const int32_t i = fptosi(u);
  return {i, !flt(u, 0.0f) && u == u && i < grid};
}

}  // namespace

KernelRun occupancy_grid(axis& in, axis& out) {
  const Schedule& S = kSchedule;
  static float zmin[kMaxCells], zsum[kMaxCells];
  static int32_t zcount[kMaxCells];
  KernelRun run;

CONFIG:
  const float threshold = read_f(in), width = read_f(in), height = read_f(in);
  const int32_t gw = static_cast<int32_t>(read_u(in)), gh = static_cast<int32_t>(read_u(in));
  const uint32_t n = read_u(in);
  const float gw_f = sitofp(gw), gh_f = sitofp(gh);
  run.cycles += S.og_config;

CLEAR:
  for (int32_t y = 0; y < gh; ++y)
    for (int32_t x = 0; x < gw; ++x) {
      const int c = y * kMaxGridSide + x;
      zmin[c] = from_bits(0x7f800000u);  // +inf
      zsum[c] = 0.0f;
      zcount[c] = 0;
      run.cycles += S.og_clear;
    }

POINTS:
  for (uint32_t i = 0; i < n; ++i) {
    const float px = read_f(in), py = read_f(in), pz = read_f(in);
    const Coord cx = coord(px, width, gw_f, gw), cy = coord(py, height, gh_f, gh);
    if (!(cx.valid && cy.valid)) {
      run.cycles += S.og_point_out;
      continue;
    }
    const int c = cy.index * kMaxGridSide + cx.index;
    if (flt(pz, zmin[c])) zmin[c] = pz;
    zsum[c] = fadd(zsum[c], pz);
    zcount[c] = zcount[c] + 1;
    run.cycles += S.og_point_in;
  }

CELLS:
  for (int32_t y = 0; y < gh; ++y) {
    run.cycles += S.og_row;
    for (int32_t x = 0; x < gw; ++x) {
      const int c = y * kMaxGridSide + x;
      bool active = false;
      if (zcount[c] != 0) {
        const float mean = fdiv(zsum[c], sitofp(zcount[c]));
        active = fgt(fsub(mean, zmin[c]), threshold);
        run.cycles += S.og_cell_full;
      } else {
        run.cycles += S.og_cell_empty;
      }
      write_u(out, active ? 1u : 0u, y == gh - 1 && x == gw - 1);
    }
  }
  return run;
}

KernelRun point_filter(axis& grid_in, axis& points_in, axis& out) {
  const Schedule& S = kSchedule;
  static bool grid[kMaxCells];
  KernelRun run;

CONFIG:
  const float width = read_f(points_in), height = read_f(points_in);
  const int32_t gw = static_cast<int32_t>(read_u(points_in));
  const int32_t gh = static_cast<int32_t>(read_u(points_in));
  const uint32_t n = read_u(points_in);
  const float gw_f = sitofp(gw), gh_f = sitofp(gh);
  run.cycles += S.pf_config;

GRID:
  for (int32_t y = 0; y < gh; ++y)
    for (int32_t x = 0; x < gw; ++x) {
      grid[y * kMaxGridSide + x] = grid_in.read().data != 0;
      run.cycles += S.pf_grid;
    }

POINTS:
  uint32_t kept = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t bx = read_u(points_in), by = read_u(points_in), bz = read_u(points_in);
    const Coord cx = coord(from_bits(bx), width, gw_f, gw);
    const Coord cy = coord(from_bits(by), height, gh_f, gh);
    if (!(cx.valid && cy.valid)) {
      run.cycles += S.pf_point_out;
      continue;
    }
    if (grid[cy.index * kMaxGridSide + cx.index]) {
      write_u(out, bx);
      write_u(out, by);
      write_u(out, bz);
      ++kept;
      run.cycles += S.pf_point_kept;
    } else {
      run.cycles += S.pf_point_dropped;
    }
  }
  write_u(out, kept, true);
  run.cycles += S.pf_trailer;
  return run;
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

KernelRun box_slicing(axis& in, axis& out) {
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
        run.cycles += S.bs_assign;
      }
    }
  }
  write_u(out, assigned, true);
  run.cycles += S.bs_trailer;
  return run;
}

}  // namespace hls
