// IEEE-754 single-precision division over LATENCY cycles: fp32.svh's restoring division,
// STEP quotient bits a cycle instead of all 27 in one cycle's logic. Vivado HLS binds
// an fdiv of a sequential schedule to a multi-cycle Floating-Point core the same way;
// one 25-bit compare-and-subtract per quotient bit a cycle is about a tenth of fp_div's
// logic. The result is fp_div's, bit for bit (the same quotient bits, and
// fp_div_finish for exceptions and rounding).
//
// start_i in a cycle takes a_i and b_i at its end; y_o is the quotient from the
// LATENCY-th cycle after that one until the next quotient, as a kernel's schedule reads an
// operator's result LATENCY cycles after it issues it (hls/schedule.h).
module fp32_div_iter #(
  parameter int LATENCY = 15  // hls/schedule.h: fdiv
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        start_i,
  input  logic [31:0] a_i,
  input  logic [31:0] b_i,
  output logic [31:0] y_o
);
`include "fp32.svh"

  localparam int QBITS = 27;
  // The cycles after the start edge that compute, LATENCY - 1 at most, and the bits a
  // cycle that covers QBITS in them.
  localparam int STEP = (QBITS + LATENCY - 2) / (LATENCY - 1);

  logic [31:0] a_q, b_q;
  logic [24:0] r_q;
  logic [26:0] q_q;
  logic [4:0] left_q;  // quotient bits still to compute
  logic [31:0] y_q;    // the core's output register, loaded with the last bits

  always_ff @(posedge clk_i or negedge rst_ni) begin
    logic [24:0] r, d;
    logic [26:0] q;
    logic [4:0] left;
    if (!rst_ni) begin
      {a_q, b_q} <= '0;
      r_q <= '0;
      q_q <= '0;
      left_q <= '0;
      y_q <= '0;
    end else if (start_i) begin
      a_q <= a_i;
      b_q <= b_i;
      r_q <= {2'b01, a_i[22:0]};
      q_q <= '0;
      left_q <= 5'(QBITS);
    end else if (left_q != 0) begin
      r = r_q;
      q = q_q;
      left = left_q;
      d = {2'b01, b_q[22:0]};
      for (int k = 0; k < STEP; k++)
        if (left != 0) begin
          q = {q[25:0], r >= d};
          if (q[0]) r = r - d;
          r = r << 1;  // after the last bit too: r < d < 2^24 before it, so r != 0 is kept
          left = left - 5'd1;
        end
      r_q <= r;
      q_q <= q;
      left_q <= left;
      if (left == 0) y_q <= fp_div_finish(a_q, b_q, q, r != 0);
    end
  end
  assign y_o = y_q;

endmodule
