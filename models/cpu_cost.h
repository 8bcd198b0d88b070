// Deterministic CPU cost model: cycles = cpi_scale * sum(count * cycles per class)
// + stream_bytes * cycles per byte streamed from DRAM. Counts come from what sw/ code
// executed (sw::OpMix); parameters from the platform YAML, each with its source.
#pragma once
#include <string>

#include "sw/ops.h"

namespace models {

struct CpuParams {
  std::string name;
  int cores = 1;
  double clock_hz = 1e9;
  double int_alu = 1, branch = 1, load = 1, store = 1;
  double fadd = 1, fmul = 1, fdiv = 1, fcmp = 1, fcvt = 1;
  double stream_cycles_per_byte = 0;
  double cpi_scale = 1;
};

class CpuCost {
 public:
  explicit CpuCost(CpuParams p) : p_(std::move(p)) {}
  double cycles(const sw::OpMix& m) const {
    const double core = m.int_alu * p_.int_alu + m.branch * p_.branch + m.load * p_.load +
                        m.store * p_.store + m.fadd * p_.fadd + m.fmul * p_.fmul +
                        m.fdiv * p_.fdiv + m.fcmp * p_.fcmp + m.fcvt * p_.fcvt;
    return p_.cpi_scale * core + m.stream_bytes * p_.stream_cycles_per_byte;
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
