#include "sw/edt.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sw {
namespace {

// Loop-body mixes, as the code below is written.
constexpr OpMix kNaiveCell{2, 2, 1, 1, 0, 0, 0, 0, 0, 0};       // test a cell, loop
constexpr OpMix kNaivePair{6, 3, 1, 0, 0, 0, 0, 0, 0, 0};       // test a candidate: dx,dy, squares, compare
constexpr OpMix kBoundedCell{6, 3, 1, 1, 0, 0, 0, 0, 1, 0};     // window bounds, store, int->float
constexpr OpMix kBoundedPair{6, 3, 1, 0, 0, 1, 0, 1, 1, 0};     // candidate: squares, float compare
constexpr OpMix kBoundedSqrt{0, 0, 0, 0, 0, 0, 1, 0, 1, 0};     // sqrt (charged as a divide) on a nearer hit
constexpr OpMix kExactCell{8, 4, 3, 2, 0, 0, 1, 1, 1, 0};       // both passes' amortised work, sqrt, clamp

DistanceMap empty_like(const BinaryGrid& g) {
  return {g.width, g.height, std::vector<float>(g.cells.size(), 0.0f)};
}

}  // namespace

DistanceMap edt_naive(const BinaryGrid& g, float max_dist, OpCounter* ops) {
  DistanceMap d = empty_like(g);
  uint64_t cells = 0, pairs = 0;
  for (int32_t y = 0; y < g.height; ++y)
    for (int32_t x = 0; x < g.width; ++x) {
      ++cells;
      if (g.at(x, y)) continue;
      int64_t best = std::numeric_limits<int64_t>::max();
      for (int32_t j = 0; j < g.height; ++j)
        for (int32_t i = 0; i < g.width; ++i) {
          ++pairs;
          if (!g.at(i, j)) continue;
          const int64_t dx = x - i, dy = y - j;
          best = std::min(best, dx * dx + dy * dy);
        }
      d.cells[size_t(y) * size_t(g.width) + size_t(x)] =
          best == std::numeric_limits<int64_t>::max() ? max_dist : std::min(std::sqrt(float(best)), max_dist);
    }
  if (ops) {
    ops->add(kNaiveCell, cells);
    ops->add(kNaivePair, pairs);
  }
  return d;
}

DistanceMap edt_bounded(const BinaryGrid& g, int32_t max_dist, OpCounter* ops) {
  DistanceMap d = empty_like(g);
  uint64_t cells = 0, pairs = 0, roots = 0;
  const float limit = float(max_dist);
  for (int32_t y = 0; y < g.height; ++y)
    for (int32_t x = 0; x < g.width; ++x) {
      ++cells;
      if (g.at(x, y)) continue;
      float min_dist = limit;
      const int32_t j0 = std::max(0, y - max_dist), j1 = std::min(g.height - 1, y + max_dist);
      const int32_t i0 = std::max(0, x - max_dist), i1 = std::min(g.width - 1, x + max_dist);
      for (int32_t j = j0; j <= j1; ++j)
        for (int32_t i = i0; i <= i1; ++i) {
          ++pairs;
          if (!g.at(i, j)) continue;
          const int32_t dx = x - i, dy = y - j;
          const int32_t squared = dx * dx + dy * dy;
          if (float(squared) < min_dist * min_dist) {
            min_dist = std::sqrt(float(squared));
            ++roots;
          }
        }
      d.cells[size_t(y) * size_t(g.width) + size_t(x)] = min_dist;
    }
  if (ops) {
    ops->add(kBoundedCell, cells);
    ops->add(kBoundedPair, pairs);
    ops->add(kBoundedSqrt, roots);
  }
  return d;
}

DistanceMap edt_bounded_counted(const BinaryGrid& g, int32_t max_dist, OpCounter* ops) {
  DistanceMap d = empty_like(g);
  std::vector<std::vector<int32_t>> occupied(size_t(g.height));
  for (int32_t y = 0; y < g.height; ++y)
    for (int32_t x = 0; x < g.width; ++x)
      if (g.at(x, y)) occupied[size_t(y)].push_back(x);
  uint64_t cells = 0, pairs = 0, roots = 0;
  const float limit = float(max_dist);
  for (int32_t y = 0; y < g.height; ++y)
    for (int32_t x = 0; x < g.width; ++x) {
      ++cells;
      if (g.at(x, y)) continue;
      float min_dist = limit;
      const int32_t j0 = std::max(0, y - max_dist), j1 = std::min(g.height - 1, y + max_dist);
      const int32_t i0 = std::max(0, x - max_dist), i1 = std::min(g.width - 1, x + max_dist);
      pairs += uint64_t(j1 - j0 + 1) * uint64_t(i1 - i0 + 1);
      for (int32_t j = j0; j <= j1; ++j) {
        const auto& row = occupied[size_t(j)];
        for (auto it = std::lower_bound(row.begin(), row.end(), i0); it != row.end() && *it <= i1; ++it) {
          const int32_t dx = x - *it, dy = y - j, squared = dx * dx + dy * dy;
          if (float(squared) < min_dist * min_dist) {
            min_dist = std::sqrt(float(squared));
            ++roots;
          }
        }
      }
      d.cells[size_t(y) * size_t(g.width) + size_t(x)] = min_dist;
    }
  if (ops) {
    ops->add(kBoundedCell, cells);
    ops->add(kBoundedPair, pairs);
    ops->add(kBoundedSqrt, roots);
  }
  return d;
}

OpMix edt_exact_ops(uint64_t cells) { return kExactCell * cells; }

DistanceMap edt_exact(const BinaryGrid& g, float max_dist, OpCounter* ops) {
  const int64_t m = g.height, n = g.width, inf = m + n;
  std::vector<int64_t> col(size_t(m * n));
  // Phase 1: per column, the distance to the nearest occupied cell above or below.
  for (int64_t x = 0; x < n; ++x) {
    col[size_t(x)] = g.at(int32_t(x), 0) ? 0 : inf;
    for (int64_t y = 1; y < m; ++y)
      col[size_t(y * n + x)] = g.at(int32_t(x), int32_t(y)) ? 0 : 1 + col[size_t((y - 1) * n + x)];
    for (int64_t y = m - 2; y >= 0; --y)
      if (col[size_t((y + 1) * n + x)] < col[size_t(y * n + x)])
        col[size_t(y * n + x)] = 1 + col[size_t((y + 1) * n + x)];
  }
  // Phase 2: per row, the lower envelope of the parabolas (x - i)^2 + col(i)^2.
  DistanceMap d = empty_like(g);
  std::vector<int64_t> s(static_cast<size_t>(n)), t(static_cast<size_t>(n));
  for (int64_t y = 0; y < m; ++y) {
    const int64_t* gy = &col[size_t(y * n)];
    auto f = [&](int64_t x, int64_t i) { return (x - i) * (x - i) + gy[i] * gy[i]; };
    auto sep = [&](int64_t i, int64_t u) {
      // floor division: the numerator can be negative
      const int64_t num = u * u - i * i + gy[u] * gy[u] - gy[i] * gy[i], den = 2 * (u - i);
      return num >= 0 ? num / den : -((-num + den - 1) / den);
    };
    int64_t q = 0;
    s[0] = 0;
    t[0] = 0;
    for (int64_t u = 1; u < n; ++u) {
      while (q >= 0 && f(t[size_t(q)], s[size_t(q)]) > f(t[size_t(q)], u)) --q;
      if (q < 0) {
        q = 0;
        s[0] = u;
      } else {
        const int64_t w = 1 + sep(s[size_t(q)], u);
        if (w < n) {
          ++q;
          s[size_t(q)] = u;
          t[size_t(q)] = w;
        }
      }
    }
    for (int64_t u = n - 1; u >= 0; --u) {
      const int64_t sq = f(u, s[size_t(q)]);
      const bool none = gy[s[size_t(q)]] >= inf;
      d.cells[size_t(y * n + u)] = none ? max_dist : std::min(std::sqrt(float(sq)), max_dist);
      if (u == t[size_t(q)]) --q;
    }
  }
  if (ops) ops->add(kExactCell, uint64_t(m * n));
  return d;
}

}  // namespace sw
