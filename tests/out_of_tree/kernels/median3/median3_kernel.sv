// A 3-point running median over signed 32-bit samples: y[n] = median(x[n-2], x[n-1], x[n]),
// the history zero at a packet's start. One output beat per input beat through one
// register stage; TLAST goes through with its beat and clears the history.
module median3_kernel (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic [31:0] s_axis_tdata_i,
  input  logic        s_axis_tvalid_i,
  input  logic        s_axis_tlast_i,
  output logic        s_axis_tready_o,
  output logic [31:0] m_axis_tdata_o,
  output logic        m_axis_tvalid_o,
  output logic        m_axis_tlast_o,
  input  logic        m_axis_tready_i,
  output logic        idle_o
);
  logic signed [31:0] x1_q, x2_q;  // the previous sample and the one before it
  logic busy_q;
  logic signed [31:0] x0, lo, hi, med;

  assign x0 = s_axis_tdata_i;
  always_comb begin : median
    lo = (x1_q < x2_q) ? x1_q : x2_q;
    hi = (x1_q < x2_q) ? x2_q : x1_q;
    med = (x0 < lo) ? lo : (x0 > hi) ? hi : x0;
  end

  assign s_axis_tready_o = !m_axis_tvalid_o || m_axis_tready_i;
  assign idle_o = !busy_q && !m_axis_tvalid_o;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      x1_q <= '0;
      x2_q <= '0;
      m_axis_tdata_o <= '0;
      m_axis_tvalid_o <= 1'b0;
      m_axis_tlast_o <= 1'b0;
      busy_q <= 1'b0;
    end else begin
      if (m_axis_tvalid_o && m_axis_tready_i) m_axis_tvalid_o <= 1'b0;
      if (s_axis_tvalid_i && s_axis_tready_o) begin
        m_axis_tdata_o <= med;
        m_axis_tvalid_o <= 1'b1;
        m_axis_tlast_o <= s_axis_tlast_i;
        busy_q <= !s_axis_tlast_i;
        x1_q <= s_axis_tlast_i ? '0 : x0;
        x2_q <= s_axis_tlast_i ? '0 : x1_q;
      end
    end
  end
endmodule
