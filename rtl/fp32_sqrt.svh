// IEEE-754 single-precision square root as a combinational function, included inside a
// kernel module after fp32.svh (whose FP_QNAN and fp_is_* it uses), with the same
// conventions: round to nearest-even, subnormal inputs read as zero (a signed zero out),
// NaN results the canonical quiet NaN. The kernel holds the operand for L_FSQRT cycles
// (hls_latency.svh) and takes the result at the end, as HLS's fsqrt core would give it.
// hls::fsqrt (hls/fp32.h) is the same function in C++.
//
// The mantissa's root by digit recurrence (restoring, a result bit a step): for
// a = 1.f x 2^(2k) or 2^(2k+1), the 25-bit root q = floor(sqrt(1.f x 2^48)) or of
// 1.f x 2^49 gives 23 fraction bits, a round bit and, from the remainder, a sticky bit. A
// square root of a float is never exactly halfway between two floats, so the round bit
// alone decides.
function automatic logic [31:0] fp_sqrt(input logic [31:0] a);
  logic [49:0] radicand;
  logic [24:0] q;
  logic [51:0] rem, trial;
  logic [24:0] mant;
  logic signed [9:0] e, e_even;
  logic [7:0] e_out;
  e = 10'sd0;
  e_even = 10'sd0;
  e_out = 8'd0;
  mant = 25'd0;
  radicand = 50'd0;
  q = 25'd0;
  rem = 52'd0;
  trial = 52'd0;
  if (fp_is_nan(a) || (a[31] && !fp_is_zero(a))) fp_sqrt = FP_QNAN;
  else if (fp_is_zero(a)) fp_sqrt = {a[31], 31'b0};
  else if (fp_is_inf(a)) fp_sqrt = a;
  else begin
    e = 10'(a[30:23]) - 10'sd127;
    // An odd exponent moves one factor of two into the mantissa.
    radicand = e[0] ? {1'b1, a[22:0], 26'b0} : {1'b0, 1'b1, a[22:0], 25'b0};
    for (int i = 24; i >= 0; i--) begin
      rem = {rem[49:0], radicand[2*i+1 -: 2]};
      trial = {25'b0, q, 2'b01};
      q = q << 1;
      if (rem >= trial) begin
        rem = rem - trial;
        q[0] = 1'b1;
      end
    end
    mant = {1'b0, q[24:1]} + 25'(q[0]);
    // (e - e[0]) / 2 + 127, one more if rounding carried into 2.0
    e_even = e - 10'(e[0]);
    e_out = 8'(e_even >>> 1) + 8'd127 + 8'(mant[24]);
    fp_sqrt = {1'b0, e_out, mant[24] ? mant[23:1] : mant[22:0]};
  end
endfunction
