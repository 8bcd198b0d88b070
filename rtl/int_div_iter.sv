// Signed integer division over LATENCY cycles, truncating toward zero as C and
// SystemVerilog's `/` do (and, like Verilator's `/`, 0 for a zero divisor): restoring
// division of the magnitudes, STEP quotient bits a cycle, instead of a WIDTH-bit array
// divider in one cycle's logic. The Q16.16 builds divide with it as HLS binds an
// ap_fixed division of a sequential schedule to a multi-cycle divider.
//
// start_i in a cycle takes num_i and den_i at its end; quo_o is the quotient from the
// LATENCY-th cycle after that one until the next start (hls/schedule.h: sdiv48).
module int_div_iter #(
  parameter int WIDTH = 48,
  parameter int LATENCY = 52
) (
  input  logic                    clk_i,
  input  logic                    rst_ni,
  input  logic                    start_i,
  input  logic signed [WIDTH-1:0] num_i,
  input  logic signed [WIDTH-1:0] den_i,
  output logic signed [WIDTH-1:0] quo_o
);
  // The cycles after the start edge that compute, LATENCY - 1 at most, and the bits a
  // cycle that covers WIDTH in them.
  localparam int STEP = (WIDTH + LATENCY - 2) / (LATENCY - 1);
  localparam int CW = $clog2(WIDTH + 1);

  logic [WIDTH-1:0] n_q, d_q, q_q;  // dividend bits still to bring down, |divisor|, quotient
  logic [WIDTH:0] r_q;              // partial remainder, below 2 |divisor|
  logic neg_q, zero_q;
  logic [CW-1:0] left_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    logic [WIDTH-1:0] n, q;
    logic [WIDTH:0] r;
    logic [CW-1:0] left;
    if (!rst_ni) begin
      {n_q, d_q, q_q} <= '0;
      r_q <= '0;
      {neg_q, zero_q} <= '0;
      left_q <= '0;
    end else if (start_i) begin
      n_q <= num_i[WIDTH-1] ? WIDTH'(-num_i) : num_i;
      d_q <= den_i[WIDTH-1] ? WIDTH'(-den_i) : den_i;
      q_q <= '0;
      r_q <= '0;
      neg_q <= num_i[WIDTH-1] ^ den_i[WIDTH-1];
      zero_q <= den_i == 0;
      left_q <= CW'(WIDTH);
    end else if (left_q != 0) begin
      n = n_q;
      q = q_q;
      r = r_q;
      left = left_q;
      for (int k = 0; k < STEP; k++)
        if (left != 0) begin
          r = {r[WIDTH-1:0], n[WIDTH-1]};
          n = n << 1;
          q = q << 1;
          if (r >= {1'b0, d_q}) begin
            r = r - {1'b0, d_q};
            q[0] = 1'b1;
          end
          left = left - 1'b1;
        end
      n_q <= n;
      q_q <= q;
      r_q <= r;
      left_q <= left;
    end
  end

  assign quo_o = zero_q ? '0 : neg_q ? -$signed(q_q) : $signed(q_q);
endmodule
