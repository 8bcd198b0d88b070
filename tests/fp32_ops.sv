// Test-only wrapper exposing rtl/fp32.svh's operators, so tests/fp32_test.cpp can check
// each against the golden hls/fp32.h operators bit for bit.
module fp32_ops (
  input  logic [2:0]  op_i,  // 0 add, 1 sub, 2 mul, 3 div, 4 lt, 5 from_int, 6 to_int, 7 sqrt
  input  logic [31:0] a_i,
  input  logic [31:0] b_i,
  output logic [31:0] r_o
);
`include "fp32.svh"
`include "fp32_sqrt.svh"
  always_comb begin
    unique case (op_i)
      3'd0: r_o = fp_add(a_i, b_i);
      3'd1: r_o = fp_sub(a_i, b_i);
      3'd2: r_o = fp_mul(a_i, b_i);
      3'd3: r_o = fp_div(a_i, b_i);
      3'd4: r_o = {31'b0, fp_lt(a_i, b_i)};
      3'd5: r_o = fp_from_int(a_i);
      3'd6: r_o = fp_to_int(a_i);
      default: r_o = fp_sqrt(a_i);
    endcase
  end
endmodule
