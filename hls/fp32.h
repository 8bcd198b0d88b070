// IEEE-754 single-precision operators as the kernels' RTL implements them.
//
// The RTL float units (rtl/fp_*.sv) round to nearest-even and flush subnormal inputs
// and results to a signed zero (FTZ/DAZ), as Xilinx's floating-point operator does in
// its default configuration. These wrappers give the host's IEEE arithmetic the same
// flushing, so the golden model and the RTL agree bit for bit. Known difference: an
// exact result within half an ulp below 2^-126 may round to 2^-126 on one side and
// flush on the other; point clouds in metres never reach that range.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace hls {

inline uint32_t bits(float v) { uint32_t u; std::memcpy(&u, &v, 4); return u; }
inline float from_bits(uint32_t u) { float v; std::memcpy(&v, &u, 4); return v; }

inline float ftz(float v) {
  return std::fpclassify(v) == FP_SUBNORMAL ? std::copysign(0.0f, v) : v;
}
inline float fadd(float a, float b) { return ftz(ftz(a) + ftz(b)); }
inline float fsub(float a, float b) { return ftz(ftz(a) - ftz(b)); }
inline float fmul(float a, float b) { return ftz(ftz(a) * ftz(b)); }
inline float fdiv(float a, float b) { return ftz(ftz(a) / ftz(b)); }
// Correctly rounded, as IEEE requires and rtl/fp32_sqrt.svh computes.
inline float fsqrt(float a) { return ftz(std::sqrt(ftz(a))); }
// Ordered comparisons: false when either side is NaN; -0 == +0.
inline bool flt(float a, float b) { return ftz(a) < ftz(b); }
inline bool fgt(float a, float b) { return ftz(a) > ftz(b); }
inline float sitofp(int32_t v) { return static_cast<float>(v); }
// Truncation toward zero; NaN gives 0 and out-of-range values saturate, which is what
// rtl/fp_to_int.sv does (C++ leaves both undefined).
inline int32_t fptosi(float v) {
  v = ftz(v);
  if (std::isnan(v)) return 0;
  if (v >= 2147483648.0f) return std::numeric_limits<int32_t>::max();
  if (v < -2147483648.0f) return std::numeric_limits<int32_t>::min();
  return static_cast<int32_t>(v);
}

}  // namespace hls
