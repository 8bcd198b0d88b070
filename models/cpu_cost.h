// Deterministic CPU cost model, a roofline: a stretch of code takes the longer of its
// computation, cpi_scale * sum(count * cycles per class), and the time to stream its
// large-array bytes from DRAM at the core's share of the DDR bandwidth (the cores share
// it, so each is given bandwidth / cores). Counts come from what sw/ code executed
// (sw::OpMix); parameters from the platform YAML, each with its source.
#pragma once
#include <algorithm>
#include <string>

#include "sw/ops.h"

namespace models {

struct CpuParams {
  std::string name;
  int cores = 1;
  double clock_hz = 1e9;
  double int_alu = 1, branch = 1, load = 1, store = 1;
  double fadd = 1, fmul = 1, fdiv = 1, fcmp = 1, fcvt = 1;
  double ddr_bytes_per_s = 1e9;  // the whole DDR interface
  double cpi_scale = 1;
};

class CpuCost {
 public:
  explicit CpuCost(CpuParams p) : p_(std::move(p)) {}
  double cycles(const sw::OpMix& m) const {
    const double core = m.int_alu * p_.int_alu + m.branch * p_.branch + m.load * p_.load +
                        m.store * p_.store + m.fadd * p_.fadd + m.fmul * p_.fmul +
                        m.fdiv * p_.fdiv + m.fcmp * p_.fcmp + m.fcvt * p_.fcvt;
    const double memory = double(m.stream_bytes) / (p_.ddr_bytes_per_s / p_.cores) * p_.clock_hz;
    return std::max(p_.cpi_scale * core, memory);
  }
  // Whole picoseconds, so that every run rounds the same way.
  uint64_t picoseconds(const sw::OpMix& m) const {
    return static_cast<uint64_t>(cycles(m) / p_.clock_hz * 1e12 + 0.5);
  }
  const CpuParams& params() const { return p_; }

 private:
  CpuParams p_;
};

}  // namespace models
