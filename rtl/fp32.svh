// IEEE-754 single-precision operators as combinational functions, included inside each
// kernel module. (An include rather than a package: yosys, which the resource flow
// synthesises this RTL with, reads package functions less reliably than module ones.)
//
// Round to nearest-even; subnormal inputs are read as zero and results below 2^-126 are
// flushed to a signed zero (as Xilinx's floating-point operator does by default); NaN
// results are the canonical quiet NaN 7fc00000. Each kernel holds an operator's
// operands in registers for the operator's latency (hls/schedule.h) and takes the
// result at the end of it, so the cycle count is the HLS schedule's.

localparam logic [31:0] FP_QNAN = 32'h7fc0_0000;

// Written without `return` (each function assigns its own name): yosys 0.23 reads no
// SystemVerilog return statements.

function automatic logic fp_is_nan(input logic [31:0] a);
  fp_is_nan = (a[30:23] == 8'hff) && (a[22:0] != 0);
endfunction
function automatic logic fp_is_inf(input logic [31:0] a);
  fp_is_inf = (a[30:23] == 8'hff) && (a[22:0] == 0);
endfunction
function automatic logic fp_is_zero(input logic [31:0] a);  // zero or subnormal
  fp_is_zero = a[30:23] == 8'h00;
endfunction

function automatic logic [4:0] fp_lzc27(input logic [26:0] v);
  fp_lzc27 = 5'd27;
  for (int i = 0; i <= 26; i++)
    if (v[i]) fp_lzc27 = 5'(26 - i);  // the highest set bit wins
endfunction

// m[26] is the leading one, m[25:3] the fraction, m[2] guard, m[1] round, m[0] sticky;
// the value is 1.m * 2^(e - 127).
function automatic logic [31:0] fp_round_pack(input logic s, input logic signed [11:0] e,
                                              input logic [26:0] m);
  logic [24:0] r;
  logic signed [11:0] e2;
  logic up;
  up = m[2] & (m[1] | m[0] | m[3]);
  r = {1'b0, m[26:3]} + 25'(up);
  e2 = e;
  if (r[24]) begin
    r = r >> 1;
    e2 = e + 12'sd1;
  end
  if (e <= 0) fp_round_pack = {s, 31'b0};
  else if (e2 >= 255) fp_round_pack = {s, 8'hff, 23'b0};
  else fp_round_pack = {s, e2[7:0], r[22:0]};
endfunction

function automatic logic [31:0] fp_add(input logic [31:0] a, input logic [31:0] b);
  logic [31:0] x, y;
  logic [23:0] mx, my;
  logic [7:0] d;
  logic [49:0] wide;
  logic [26:0] greater, lesser, diff;
  logic [27:0] sum;
  logic [4:0] lz;
  if (a[30:0] >= b[30:0]) begin x = a; y = b; end
  else begin x = b; y = a; end
  mx = {1'b1, x[22:0]};
  my = {1'b1, y[22:0]};
  d = x[30:23] - y[30:23];
  wide = {my, 26'b0} >> ((d > 8'd50) ? 8'd50 : d);
  lesser = {wide[49:24], |wide[23:0]};
  greater = {mx, 3'b0};
  sum = {1'b0, greater} + {1'b0, lesser};
  diff = greater - lesser;
  lz = fp_lzc27(diff);
  if (fp_is_nan(a) || fp_is_nan(b)) fp_add = FP_QNAN;
  else if (fp_is_inf(a) && fp_is_inf(b)) fp_add = (a[31] == b[31]) ? a : FP_QNAN;
  else if (fp_is_inf(a)) fp_add = a;
  else if (fp_is_inf(b)) fp_add = b;
  else if (fp_is_zero(a) && fp_is_zero(b)) fp_add = {a[31] & b[31], 31'b0};
  else if (fp_is_zero(a)) fp_add = b;
  else if (fp_is_zero(b)) fp_add = a;
  else if (x[31] == y[31])
    fp_add = sum[27] ? fp_round_pack(x[31], 12'(x[30:23]) + 12'sd1, {sum[27:2], sum[1] | sum[0]})
                     : fp_round_pack(x[31], 12'(x[30:23]), sum[26:0]);
  else if (diff == 0) fp_add = 32'h0000_0000;
  else fp_add = fp_round_pack(x[31], 12'(x[30:23]) - 12'(lz), diff << lz);
endfunction

// -b (a NaN stays as it is), so that fp_add(a, fp_neg(b)) is fp_sub(a, b): a kernel
// sharing one adder between sums and differences negates its operand with it.
function automatic logic [31:0] fp_neg(input logic [31:0] b);
  fp_neg = fp_is_nan(b) ? b : {~b[31], b[30:0]};
endfunction

function automatic logic [31:0] fp_sub(input logic [31:0] a, input logic [31:0] b);
  fp_sub = fp_add(a, fp_neg(b));
endfunction

function automatic logic [31:0] fp_mul(input logic [31:0] a, input logic [31:0] b);
  logic s;
  logic [47:0] p;
  logic signed [11:0] e;
  s = a[31] ^ b[31];
  p = {24'b0, 1'b1, a[22:0]} * {24'b0, 1'b1, b[22:0]};
  e = 12'(a[30:23]) + 12'(b[30:23]) - 12'sd127;
  if (fp_is_nan(a) || fp_is_nan(b)) fp_mul = FP_QNAN;
  else if ((fp_is_inf(a) && fp_is_zero(b)) || (fp_is_zero(a) && fp_is_inf(b))) fp_mul = FP_QNAN;
  else if (fp_is_inf(a) || fp_is_inf(b)) fp_mul = {s, 8'hff, 23'b0};
  else if (fp_is_zero(a) || fp_is_zero(b)) fp_mul = {s, 31'b0};
  else if (p[47]) fp_mul = fp_round_pack(s, e + 12'sd1, {p[47:22], |p[21:0]});
  else fp_mul = fp_round_pack(s, e, {p[46:21], |p[20:0]});
endfunction

// The quotient's exceptions, exponent and rounding, from the 27 mantissa quotient bits
// q = floor(ma * 2^26 / mb) and whether their remainder is non-zero (the sticky bit).
// Shared by fp_div and the multi-cycle divider (fp32_div_iter.sv), which differ only in
// how many cycles they take over q.
function automatic logic [31:0] fp_div_finish(input logic [31:0] a, input logic [31:0] b,
                                              input logic [26:0] q, input logic rem);
  logic s;
  logic signed [11:0] e;
  s = a[31] ^ b[31];
  e = 12'(a[30:23]) - 12'(b[30:23]) + 12'sd127;
  if (fp_is_nan(a) || fp_is_nan(b)) fp_div_finish = FP_QNAN;
  else if ((fp_is_inf(a) && fp_is_inf(b)) || (fp_is_zero(a) && fp_is_zero(b))) fp_div_finish = FP_QNAN;
  else if (fp_is_inf(a) || fp_is_zero(b)) fp_div_finish = {s, 8'hff, 23'b0};
  else if (fp_is_zero(a) || fp_is_inf(b)) fp_div_finish = {s, 31'b0};
  else if (q[26]) fp_div_finish = fp_round_pack(s, e, {q[26:1], q[0] | rem});
  else fp_div_finish = fp_round_pack(s, e - 12'sd1, {q[25:0], rem});
endfunction

// The mantissa quotient by restoring division, 27 quotient bits each from a 25-bit
// compare and subtract, all in one cycle's logic: for the pipelined builds, which need a
// quotient every cycle. The sequential builds use fp32_div_iter, two bits a cycle.
// Written as the loop rather than `/` and `%`, which yosys builds as two 50-bit array
// dividers, about 8x the logic for the same bits.
function automatic logic [31:0] fp_div(input logic [31:0] a, input logic [31:0] b);
  logic [26:0] q;
  logic [24:0] r, d;
  d = {2'b01, b[22:0]};
  r = {2'b01, a[22:0]};
  for (int i = 26; i >= 0; i--) begin
    q[i] = r >= d;
    if (q[i]) r = r - d;
    if (i > 0) r = r << 1;
  end
  fp_div = fp_div_finish(a, b, q, r != 0);
endfunction

// Ordered a < b: false if either is NaN; zeros (and subnormals) of either sign are equal.
function automatic logic fp_lt(input logic [31:0] a, input logic [31:0] b);
  logic [30:0] ma, mb;
  logic sa, sb;
  ma = fp_is_zero(a) ? 31'b0 : a[30:0];
  mb = fp_is_zero(b) ? 31'b0 : b[30:0];
  sa = fp_is_zero(a) ? 1'b0 : a[31];
  sb = fp_is_zero(b) ? 1'b0 : b[31];
  if (fp_is_nan(a) || fp_is_nan(b)) fp_lt = 1'b0;
  else if (sa != sb) fp_lt = sa;
  else fp_lt = sa ? (ma > mb) : (ma < mb);
endfunction

function automatic logic [31:0] fp_from_int(input logic [31:0] v);
  logic s;
  logic [31:0] mag, norm;
  logic [5:0] lz;
  s = v[31];
  mag = s ? (~v + 32'd1) : v;
  lz = 6'd0;
  for (int i = 0; i <= 31; i++)
    if (mag[i]) lz = 6'(31 - i);  // the highest set bit wins
  norm = mag << lz;
  if (v == 0) fp_from_int = 32'b0;
  else fp_from_int = fp_round_pack(s, 12'sd158 - 12'(lz), {norm[31:8], norm[7], norm[6], |norm[5:0]});
endfunction

// Truncation toward zero; NaN gives 0, out-of-range values saturate.
function automatic logic [31:0] fp_to_int(input logic [31:0] a);
  logic [55:0] mag;
  logic [7:0] e;
  e = a[30:23];
  mag = {32'b0, 1'b1, a[22:0]};
  mag = (e >= 8'd150) ? (mag << (e - 8'd150)) : (mag >> (8'd150 - e));
  if (fp_is_nan(a)) fp_to_int = 32'b0;
  else if (e < 8'd127) fp_to_int = 32'b0;
  else if (e >= 8'd158) fp_to_int = a[31] ? 32'h8000_0000 : 32'h7fff_ffff;
  else fp_to_int = a[31] ? (~mag[31:0] + 32'd1) : mag[31:0];
endfunction
