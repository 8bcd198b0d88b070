#include "sw/edt.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sw {
namespace {

DistanceMap empty_like(const BinaryGrid& g) {
  return {g.width, g.height, std::vector<float>(g.cells.size(), 0.0f)};
}

template <class Tally>
DistanceMap naive(const BinaryGrid& g, float max_dist, Tally& tally) {
  tally.add(Loop::edt_naive_call);
  DistanceMap d = empty_like(g);
  for (int32_t y = 0; y < g.height; ++y)
    for (int32_t x = 0; x < g.width; ++x) {
      tally.add(Loop::edt_naive_cell);
      if (g.at(x, y)) continue;
      tally.add(Loop::edt_naive_free);
      int64_t best = std::numeric_limits<int64_t>::max();
      for (int32_t j = 0; j < g.height; ++j) {
        tally.add(Loop::edt_naive_row);
        for (int32_t i = 0; i < g.width; ++i) {
          tally.add(Loop::edt_naive_pair);
          if (!g.at(i, j)) continue;
          tally.add(Loop::edt_naive_hit);
          const int64_t dx = x - i, dy = y - j;
          best = std::min(best, dx * dx + dy * dy);
        }
      }
      d.cells[size_t(y) * size_t(g.width) + size_t(x)] =
          best == std::numeric_limits<int64_t>::max() ? max_dist : std::min(std::sqrt(float(best)), max_dist);
    }
  return d;
}

template <class Tally>
DistanceMap bounded(const BinaryGrid& g, int32_t max_dist, Tally& tally) {
  tally.add(Loop::edt_bounded_call);
  DistanceMap d = empty_like(g);
  const float limit = float(max_dist);
  for (int32_t y = 0; y < g.height; ++y)
    for (int32_t x = 0; x < g.width; ++x) {
      tally.add(Loop::edt_bounded_cell);
      if (g.at(x, y)) continue;
      tally.add(Loop::edt_bounded_free);
      float min_dist = limit;
      const int32_t j0 = std::max(0, y - max_dist), j1 = std::min(g.height - 1, y + max_dist);
      const int32_t i0 = std::max(0, x - max_dist), i1 = std::min(g.width - 1, x + max_dist);
      for (int32_t j = j0; j <= j1; ++j) {
        tally.add(Loop::edt_bounded_row);
        for (int32_t i = i0; i <= i1; ++i) {
          tally.add(Loop::edt_bounded_pair);
          if (!g.at(i, j)) continue;
          tally.add(Loop::edt_bounded_hit);
          const int32_t dx = x - i, dy = y - j;
          const int32_t squared = dx * dx + dy * dy;
          if (float(squared) < min_dist * min_dist) {
            min_dist = std::sqrt(float(squared));
            tally.add(Loop::edt_bounded_root);
          }
        }
      }
      d.cells[size_t(y) * size_t(g.width) + size_t(x)] = min_dist;
    }
  return d;
}

template <class Tally>
DistanceMap exact(const BinaryGrid& g, float max_dist, Tally& tally) {
  tally.add(Loop::edt_exact_call);
  const int64_t m = g.height, n = g.width, inf = m + n;
  std::vector<int64_t> col(size_t(m * n));
  // Phase 1: per column, the distance to the nearest occupied cell above or below.
  for (int64_t x = 0; x < n; ++x) {
    tally.add(Loop::edt_exact_column);
    col[size_t(x)] = g.at(int32_t(x), 0) ? 0 : inf;
    for (int64_t y = 1; y < m; ++y)
      col[size_t(y * n + x)] = g.at(int32_t(x), int32_t(y)) ? 0 : 1 + col[size_t((y - 1) * n + x)];
    for (int64_t y = m - 2; y >= 0; --y)
      if (col[size_t((y + 1) * n + x)] < col[size_t(y * n + x)])
        col[size_t(y * n + x)] = 1 + col[size_t((y + 1) * n + x)];
  }
  tally.add(Loop::edt_exact_cell, uint64_t(m * n));
  // Phase 2: per row, the lower envelope of the parabolas (x - i)^2 + col(i)^2.
  DistanceMap d = empty_like(g);
  std::vector<int64_t> s(static_cast<size_t>(n)), t(static_cast<size_t>(n));
  for (int64_t y = 0; y < m; ++y) {
    tally.add(Loop::edt_exact_row);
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
      while (q >= 0 && f(t[size_t(q)], s[size_t(q)]) > f(t[size_t(q)], u)) {
        tally.add(Loop::edt_exact_pop);
        --q;
      }
      if (q < 0) {
        tally.add(Loop::edt_exact_reset);
        q = 0;
        s[0] = u;
      } else {
        const int64_t w = 1 + sep(s[size_t(q)], u);
        if (w < n) {
          tally.add(Loop::edt_exact_push);
          ++q;
          s[size_t(q)] = u;
          t[size_t(q)] = w;
        }
      }
    }
    for (int64_t u = n - 1; u >= 0; --u) {
      const int64_t sq = f(u, s[size_t(q)]);
      const bool none = gy[s[size_t(q)]] >= inf;
      if (none) tally.add(Loop::edt_exact_none);
      d.cells[size_t(y * n + u)] = none ? max_dist : std::min(std::sqrt(float(sq)), max_dist);
      if (u == t[size_t(q)]) --q;  // (a row's pops and pushes give these: no loop of its own)
    }
  }
  return d;
}

// The uncounted instantiation is what a board runs (and what the mixes are measured on).
template <class F>
DistanceMap counted_or_not(LoopCounts* ops, F run) {
  if (ops) return run(*ops);
  NoTally none;
  return run(none);
}

}  // namespace

DistanceMap edt_naive(const BinaryGrid& g, float max_dist, LoopCounts* ops) {
  return counted_or_not(ops, [&](auto& t) { return naive(g, max_dist, t); });
}

DistanceMap edt_bounded(const BinaryGrid& g, int32_t max_dist, LoopCounts* ops) {
  return counted_or_not(ops, [&](auto& t) { return bounded(g, max_dist, t); });
}

DistanceMap edt_exact(const BinaryGrid& g, float max_dist, LoopCounts* ops) {
  return counted_or_not(ops, [&](auto& t) { return exact(g, max_dist, t); });
}

DistanceMap edt_bounded_counted(const BinaryGrid& g, int32_t max_dist, LoopCounts* ops) {
  DistanceMap d = empty_like(g);
  std::vector<std::vector<int32_t>> occupied(size_t(g.height));
  for (int32_t y = 0; y < g.height; ++y)
    for (int32_t x = 0; x < g.width; ++x)
      if (g.at(x, y)) occupied[size_t(y)].push_back(x);
  uint64_t cells = 0, free = 0, rows = 0, pairs = 0, hits = 0, roots = 0;
  const float limit = float(max_dist);
  for (int32_t y = 0; y < g.height; ++y)
    for (int32_t x = 0; x < g.width; ++x) {
      ++cells;
      if (g.at(x, y)) continue;
      ++free;
      float min_dist = limit;
      const int32_t j0 = std::max(0, y - max_dist), j1 = std::min(g.height - 1, y + max_dist);
      const int32_t i0 = std::max(0, x - max_dist), i1 = std::min(g.width - 1, x + max_dist);
      rows += uint64_t(j1 - j0 + 1);
      pairs += uint64_t(j1 - j0 + 1) * uint64_t(i1 - i0 + 1);
      for (int32_t j = j0; j <= j1; ++j) {
        const auto& row = occupied[size_t(j)];
        for (auto it = std::lower_bound(row.begin(), row.end(), i0); it != row.end() && *it <= i1; ++it) {
          ++hits;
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
    ops->add(Loop::edt_bounded_call);
    ops->add(Loop::edt_bounded_cell, cells);
    ops->add(Loop::edt_bounded_free, free);
    ops->add(Loop::edt_bounded_row, rows);
    ops->add(Loop::edt_bounded_pair, pairs);
    ops->add(Loop::edt_bounded_hit, hits);
    ops->add(Loop::edt_bounded_root, roots);
  }
  return d;
}

}  // namespace sw
