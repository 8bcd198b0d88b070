// The two dividers of og's and pf's sequential point chains, multi-cycle as HLS binds an
// fdiv or an ap_fixed division of a sequential schedule: x / width and y / height, both
// started by start_i in the chain's first cycle. float32 (FIXED 0) divides in
// fp32_div_iter; Q16.16 (FIXED 1) in int_div_iter, on (v << 16) / extent, the quotient
// kept to 32 bits as ap_fixed<32,16> keeps it (rtl/cell_coord.svh takes it from there).
//
// start_other_i starts the x divider alone on num_other_i / den_other_i instead: a
// division of the caller's in a state no point is in (og's cell mean), as HLS binds one
// core to operations in states that never overlap. In float32 an operand or a quotient
// is the low 32 bits of its port.
module coord_div #(
  parameter int FIXED = 0
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        start_i,
  input  logic [31:0] x_i,
  input  logic [31:0] width_i,
  input  logic [31:0] y_i,
  input  logic [31:0] height_i,
  input  logic        start_other_i,
  input  logic [47:0] num_other_i,
  input  logic [47:0] den_other_i,
  output logic [47:0] quo_x_o,
  output logic [47:0] quo_y_o
);
`include "hls_latency.svh"

  if (FIXED != 0) begin : g_fixed
    int_div_iter #(.WIDTH(48), .LATENCY(L_SDIV48)) u_div_x (
      .clk_i, .rst_ni, .start_i(start_i || start_other_i),
      .num_i(start_other_i ? num_other_i : {x_i, 16'b0}),
      .den_i(start_other_i ? den_other_i : 48'($signed(width_i))), .quo_o(quo_x_o));
    int_div_iter #(.WIDTH(48), .LATENCY(L_SDIV48)) u_div_y (
      .clk_i, .rst_ni, .start_i, .num_i({y_i, 16'b0}), .den_i(48'($signed(height_i))), .quo_o(quo_y_o));
  end else begin : g_float
    logic [31:0] qx, qy;
    fp32_div_iter #(.LATENCY(L_FDIV)) u_div_x (
      .clk_i, .rst_ni, .start_i(start_i || start_other_i),
      .a_i(start_other_i ? num_other_i[31:0] : x_i), .b_i(start_other_i ? den_other_i[31:0] : width_i), .y_o(qx));
    fp32_div_iter #(.LATENCY(L_FDIV)) u_div_y (
      .clk_i, .rst_ni, .start_i, .a_i(y_i), .b_i(height_i), .y_o(qy));
    assign quo_x_o = 48'(qx);
    assign quo_y_o = 48'(qy);
  end
endmodule
