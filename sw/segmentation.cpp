#include "sw/segmentation.h"

#include <algorithm>
#include <limits>

namespace sw {
namespace {

// Loop-body mixes of the native code below, as written (one entry per operation the
// body performs; GCC -O2 keeps the accumulators in registers).
constexpr OpMix kCellScan{/*int_alu*/ 5, /*branch*/ 2, /*load*/ 2, /*store*/ 0, /*fadd*/ 2,
                          /*fmul*/ 2, /*fdiv*/ 2, /*fcmp*/ 2, /*fcvt*/ 2, /*stream_bytes*/ 12};
constexpr OpMix kCellHit{1, 1, 1, 0, 1, 0, 0, 1, 0, 0};
constexpr OpMix kCellFull{0, 1, 0, 1, 1, 0, 1, 1, 1, 0};
constexpr OpMix kCellEmpty{0, 1, 0, 1, 0, 0, 0, 0, 0, 0};
constexpr OpMix kFilterPoint{5, 2, 3, 0, 2, 2, 2, 2, 2, 12};
constexpr OpMix kFilterKeep{1, 0, 0, 1, 0, 0, 0, 0, 0, 0};
constexpr OpMix kBox{2, 1, 0, 0, 2, 2, 0, 0, 2, 0};
constexpr OpMix kBoxTest{4, 2, 2, 0, 2, 0, 0, 4, 0, 12};
constexpr OpMix kBoxHit{2, 0, 0, 2, 0, 0, 0, 0, 0, 0};

size_t task_begin(size_t total, int tasks, int t) { return total * size_t(t) / size_t(tasks); }

}  // namespace

int32_t cell_of(float v, float extent, int32_t grid) {
  const float u = (v / extent + 0.5f) * static_cast<float>(grid);
  if (!(u >= 0.0f)) return -1;  // left of the map, or NaN
  const int32_t i = static_cast<int32_t>(u);
  return i < grid ? i : -1;
}

int32_t boxes_along(float extent, float box, float step) {
  return static_cast<int32_t>((extent - box) / step) + 1;
}

Grid occupancy_grid(const PointCloud& c, const SegParams& p) {
  const size_t cells = size_t(p.grid_w) * size_t(p.grid_h);
  std::vector<float> zmin(cells, std::numeric_limits<float>::infinity()), zsum(cells, 0.0f);
  std::vector<int32_t> count(cells, 0);
  for (const Point& q : c) {
    const int32_t cx = cell_of(q.x, p.width, p.grid_w), cy = cell_of(q.y, p.height, p.grid_h);
    if (cx < 0 || cy < 0) continue;
    const size_t k = size_t(cy) * size_t(p.grid_w) + size_t(cx);
    if (q.z < zmin[k]) zmin[k] = q.z;
    zsum[k] += q.z;
    ++count[k];
  }
  Grid g{p.grid_w, p.grid_h, std::vector<uint8_t>(cells, 0)};
  for (size_t k = 0; k < cells; ++k)
    g.active[k] = count[k] != 0 && (zsum[k] / static_cast<float>(count[k]) - zmin[k]) > p.threshold;
  return g;
}

std::vector<uint32_t> filter_points(const PointCloud& c, const Grid& g, const SegParams& p) {
  std::vector<uint32_t> kept;
  for (size_t i = 0; i < c.size(); ++i) {
    const int32_t cx = cell_of(c[i].x, p.width, p.grid_w), cy = cell_of(c[i].y, p.height, p.grid_h);
    if (cx >= 0 && cy >= 0 && g.active[size_t(cy) * size_t(p.grid_w) + size_t(cx)])
      kept.push_back(static_cast<uint32_t>(i));
  }
  return kept;
}

namespace {
// Equations 1-3 for one coordinate (see hls/kernels.cpp box_range for the derivation).
struct Range { int32_t lo, hi; };
Range box_range(float v, float extent, float box, float step) {
  const float s = v + extent * 0.5f;
  if (!(s >= 0.0f)) return {1, 0};
  const int32_t m = static_cast<int32_t>(box / step);
  const float rem = box - static_cast<float>(m) * step;
  const int32_t id = static_cast<int32_t>(s / step);
  const float r = s - static_cast<float>(id) * step;
  const int32_t overlap = r < rem ? m : m - 1;
  return {std::max(id - overlap, 0), std::min(id, boxes_along(extent, box, step) - 1)};
}
}  // namespace

std::vector<BoxAssignment> slice_boxes(const PointCloud& c, const SegParams& p) {
  const int32_t per_row = boxes_along(p.width, p.box_w, p.step);
  std::vector<BoxAssignment> out;
  for (size_t i = 0; i < c.size(); ++i) {
    const Range rx = box_range(c[i].x, p.width, p.box_w, p.step);
    const Range ry = box_range(c[i].y, p.height, p.box_h, p.step);
    for (int32_t y = ry.lo; y <= ry.hi; ++y)
      for (int32_t x = rx.lo; x <= rx.hi; ++x)
        out.push_back({static_cast<uint32_t>(i), static_cast<uint32_t>(x + y * per_row)});
  }
  std::sort(out.begin(), out.end());
  return out;
}

NativeSegmentation native_segmentation(const PointCloud& c, const SegParams& p, int tasks) {
  const size_t cells = size_t(p.grid_w) * size_t(p.grid_h);
  NativeSegmentation r;
  r.grid = {p.grid_w, p.grid_h, std::vector<uint8_t>(cells, 0)};
  r.task_ops.assign(size_t(tasks), OpMix{});
  // Occupancy grid: each task owns a block of cells and scans the whole cloud for each.
  for (int t = 0; t < tasks; ++t) {
    OpCounter ops;
    for (size_t k = task_begin(cells, tasks, t); k < task_begin(cells, tasks, t + 1); ++k) {
      const int32_t gx = int32_t(k % size_t(p.grid_w)), gy = int32_t(k / size_t(p.grid_w));
      float zmin = std::numeric_limits<float>::infinity(), zsum = 0.0f;
      int32_t count = 0;
      for (const Point& q : c) {
        ops.add(kCellScan);
        if (cell_of(q.x, p.width, p.grid_w) == gx && cell_of(q.y, p.height, p.grid_h) == gy) {
          ops.add(kCellHit);
          if (q.z < zmin) zmin = q.z;
          zsum += q.z;
          ++count;
        }
      }
      if (count != 0) {
        ops.add(kCellFull);
        r.grid.active[k] = (zsum / static_cast<float>(count) - zmin) > p.threshold;
      } else {
        ops.add(kCellEmpty);
      }
    }
    r.task_ops[size_t(t)] += ops.ops;
  }
  // Point filtering: each task owns a block of points.
  for (int t = 0; t < tasks; ++t) {
    OpCounter ops;
    for (size_t i = task_begin(c.size(), tasks, t); i < task_begin(c.size(), tasks, t + 1); ++i) {
      ops.add(kFilterPoint);
      const int32_t cx = cell_of(c[i].x, p.width, p.grid_w), cy = cell_of(c[i].y, p.height, p.grid_h);
      if (cx >= 0 && cy >= 0 && r.grid.active[size_t(cy) * size_t(p.grid_w) + size_t(cx)]) {
        ops.add(kFilterKeep);
        r.kept.push_back(static_cast<uint32_t>(i));
      }
    }
    r.task_ops[size_t(t)] += ops.ops;
  }
  return r;
}

NativeBoxes native_box_slicing(const PointCloud& c, const SegParams& p) {
  NativeBoxes r;
  OpCounter ops;
  const int32_t nx = boxes_along(p.width, p.box_w, p.step), ny = boxes_along(p.height, p.box_h, p.step);
  const float hx = p.width * 0.5f, hy = p.height * 0.5f;
  for (int32_t by = 0; by < ny; ++by)
    for (int32_t bx = 0; bx < nx; ++bx) {
      ops.add(kBox);
      const float x0 = static_cast<float>(bx) * p.step, x1 = x0 + p.box_w;
      const float y0 = static_cast<float>(by) * p.step, y1 = y0 + p.box_h;
      for (size_t i = 0; i < c.size(); ++i) {
        ops.add(kBoxTest);
        const float sx = c[i].x + hx, sy = c[i].y + hy;
        if ((sx >= x0) & (sx < x1) & (sy >= y0) & (sy < y1)) {
          ops.add(kBoxHit);
          r.assignments.push_back({static_cast<uint32_t>(i), static_cast<uint32_t>(bx + by * nx)});
        }
      }
    }
  std::sort(r.assignments.begin(), r.assignments.end());
  r.ops = ops.ops;
  return r;
}

std::vector<OpMix> native_segmentation_ops(const PointCloud& c, const SegParams& p, int tasks,
                                           const Grid& g) {
  const size_t cells = size_t(p.grid_w) * size_t(p.grid_h);
  std::vector<uint64_t> per_cell(cells, 0);
  for (const Point& q : c) {
    const int32_t cx = cell_of(q.x, p.width, p.grid_w), cy = cell_of(q.y, p.height, p.grid_h);
    if (cx >= 0 && cy >= 0) ++per_cell[size_t(cy) * size_t(p.grid_w) + size_t(cx)];
  }
  std::vector<OpMix> out(static_cast<size_t>(tasks));
  for (int t = 0; t < tasks; ++t) {
    OpCounter ops;
    const size_t b = task_begin(cells, tasks, t), e = task_begin(cells, tasks, t + 1);
    ops.add(kCellScan, (e - b) * c.size());
    for (size_t k = b; k < e; ++k) {
      ops.add(kCellHit, per_cell[k]);
      ops.add(per_cell[k] ? kCellFull : kCellEmpty);
    }
    for (size_t i = task_begin(c.size(), tasks, t); i < task_begin(c.size(), tasks, t + 1); ++i) {
      ops.add(kFilterPoint);
      const int32_t cx = cell_of(c[i].x, p.width, p.grid_w), cy = cell_of(c[i].y, p.height, p.grid_h);
      if (cx >= 0 && cy >= 0 && g.active[size_t(cy) * size_t(p.grid_w) + size_t(cx)]) ops.add(kFilterKeep);
    }
    out[size_t(t)] = ops.ops;
  }
  return out;
}

OpMix native_box_slicing_ops(const PointCloud& c, const SegParams& p, uint64_t assignments) {
  const uint64_t boxes = uint64_t(boxes_along(p.width, p.box_w, p.step)) *
                         uint64_t(boxes_along(p.height, p.box_h, p.step));
  OpCounter ops;
  ops.add(kBox, boxes);
  ops.add(kBoxTest, boxes * c.size());
  ops.add(kBoxHit, assignments);
  return ops.ops;
}

}  // namespace sw
