// Box slicing (Algorithms 3 and 4, Equations 1-3 of Cabanes et al. 2019), the schedule of
// hls/kernels.cpp box_slicing(): each point gets, per dimension, the most advanced box
// and the earlier boxes overlapping it; every (x box, y box) pair goes out as
// x, y, z, box id, and the number of pairs follows with TLAST.
module bs_kernel #(
  parameter int PIPELINE = 0  // 1: the box loop under #pragma HLS PIPELINE (II 4)
) (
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
`include "hls_latency.svh"  // and imul = 1: the row-base multiply is S_ROW's one cycle
`include "fp32.svh"

  localparam int L_M = L_FDIV + L_FPTOSI + L_SITOFP + L_FMUL + L_FADD;
  localparam int L_K = L_FADD + L_FDIV + L_FPTOSI;
  localparam int L_CFG = (L_M > L_K) ? L_M : L_K;
  localparam int L_CHAIN = L_FADD + L_FDIV + L_FPTOSI + L_SITOFP + L_FMUL + L_FADD + L_FCMP;
  localparam logic [31:0] HALF = 32'h3f00_0000;

  typedef enum logic [3:0] {
    S_CFG, S_CALC, S_RX, S_RY, S_CHAIN, S_ROW, S_A0, S_A1, S_A2, S_A3, S_ALOOP, S_RLOOP,
    S_PLOOP, S_TRAILER,
    // A non-pipelined loop's header state once more, for its test that fails: after its
    // last iteration, before exit_to_q.
    S_EXIT
  } state_e;

  state_e state_q, exit_to_q;
  logic [2:0] cfg_idx_q;
  logic [5:0] wait_q;
  logic [31:0] width_q, height_q, boxw_q, boxh_q, step_q, n_q;
  logic [31:0] halfx_q, halfy_q, remx_q, remy_q;
  logic signed [31:0] mx_q, my_q, kx_q, ky_q;
  logic [31:0] px_q, py_q, pz_q, i_q, count_q;
  logic z_have_q;
  logic signed [31:0] xlo_q, xhi_q, ylo_q, yhi_q, xid_q, yid_q, row_q;

  // Per-dimension constants: m = floor(box/step), rem = box - m*step,
  // boxes = floor((extent - box)/step) + 1, half = extent/2.

  // Equations 1-3 for one coordinate: the range of boxes [lo, hi] holding it, from
  // s = v + extent/2, its box id = trunc(s / step) and r = s - id * step.
  function automatic logic [63:0] box_range(input logic [31:0] s, input logic signed [31:0] id,
                                            input logic [31:0] r, input logic [31:0] rem,
                                            input logic signed [31:0] m,
                                            input logic signed [31:0] k);
    logic signed [31:0] overlap, lo, hi;
    overlap = fp_lt(r, rem) ? m : m - 1;
    lo = (id - overlap > 0) ? id - overlap : 32'sd0;
    hi = (id < k - 1) ? id : k - 1;
    // Left of the map (or NaN): the empty range [1, 0].
    box_range = (fp_lt(s, 32'b0) || fp_is_nan(s)) ? {32'sd1, 32'sd0} : {lo, hi};
  endfunction

  // Four multi-cycle dividers (fp32_div_iter), each started in the first cycle of the
  // chain that needs it. The configuration's four divisions are independent, so HLS
  // issues them together; x's and y's dividers then serve each point's two (the
  // configuration and the points never overlap, and HLS binds one fdiv core to
  // operations in different states the same way).
  // Their dividends are registers: s = v + extent/2 is taken as the point's y arrives,
  // extent - box as the configuration's last word does. (As wires, Verilator would
  // evaluate their float adds every cycle.)
  wire cfg_start = (state_q == S_CALC) && (wait_q == 6'(L_CFG - 1));
  wire point_start = (state_q == S_CHAIN) && (wait_q == 6'(L_CHAIN - 1));
  logic [31:0] sx_q, sy_q, spanx_q, spany_q;
  logic [31:0] qx, qy, qkx, qky;
  fp32_div_iter #(.LATENCY(L_FDIV)) u_div_x (
    .clk_i, .rst_ni, .start_i(cfg_start || point_start), .a_i(cfg_start ? boxw_q : sx_q),
    .b_i(step_q), .y_o(qx));
  fp32_div_iter #(.LATENCY(L_FDIV)) u_div_y (
    .clk_i, .rst_ni, .start_i(cfg_start || point_start), .a_i(cfg_start ? boxh_q : sy_q),
    .b_i(step_q), .y_o(qy));
  fp32_div_iter #(.LATENCY(L_FDIV)) u_div_kx (
    .clk_i, .rst_ni, .start_i(cfg_start), .a_i(spanx_q), .b_i(step_q), .y_o(qkx));
  fp32_div_iter #(.LATENCY(L_FDIV)) u_div_ky (
    .clk_i, .rst_ni, .start_i(cfg_start), .a_i(spany_q), .b_i(step_q), .y_o(qky));

  wire in_hs = s_axis_tvalid_i && s_axis_tready_o;
  wire out_hs = m_axis_tvalid_o && m_axis_tready_i;

  always_comb begin
    s_axis_tready_o = (state_q == S_CFG) || (state_q == S_RX) || (state_q == S_RY) ||
                      (state_q == S_CHAIN && !z_have_q);
    m_axis_tvalid_o = (state_q == S_A0) || (state_q == S_A1) || (state_q == S_A2) ||
                      (state_q == S_A3) || (state_q == S_TRAILER);
    unique case (state_q)
      S_A0: m_axis_tdata_o = px_q;
      S_A1: m_axis_tdata_o = py_q;
      S_A2: m_axis_tdata_o = pz_q;
      S_A3: m_axis_tdata_o = row_q + xid_q;
      default: m_axis_tdata_o = count_q;
    endcase
    m_axis_tlast_o = (state_q == S_TRAILER);
    idle_o = (state_q == S_CFG) && (cfg_idx_q == 0);
  end

  // The float chains are evaluated only in the cycle that latches them, once their
  // operands have been held for the chain's latency.
  wire cfg_last = (state_q == S_CFG) && in_hs && (cfg_idx_q == 3'd5);
  wire point_y = (state_q == S_RY) && in_hs;
  wire quot_rem = (state_q == S_CALC || state_q == S_CHAIN) && (wait_q == 0);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    logic [63:0] rx, ry;
    logic [31:0] add_x, add_y, rem_x, rem_y;
    logic signed [31:0] id_x, id_y;
    if (!rst_ni) begin
      state_q <= S_CFG;
      exit_to_q <= S_CFG;
      cfg_idx_q <= '0;
      wait_q <= '0;
      z_have_q <= 1'b0;
      {width_q, height_q, boxw_q, boxh_q, step_q, n_q} <= '0;
      {halfx_q, halfy_q, remx_q, remy_q, mx_q, my_q, kx_q, ky_q} <= '0;
      {sx_q, sy_q, spanx_q, spany_q} <= '0;
      {px_q, py_q, pz_q, i_q, count_q} <= '0;
      {xlo_q, xhi_q, ylo_q, yhi_q, xid_q, yid_q, row_q} <= '0;
    end else begin
      // The float units shared across states that never overlap, as HLS binds one core to
      // operations in different states: each is one call below, its operands chosen by
      // the state. Per dimension, one adder takes extent - box as the configuration's last
      // word arrives and v + extent/2 as a point's y does; one fptosi, sitofp, fmul and
      // fsub take the configuration's m = trunc(box / step) and box - m * step, and each
      // point's id = trunc(s / step) and s - id * step. (Each call runs only in its states,
      // so Verilator does not evaluate them every cycle.)
      {add_x, add_y, rem_x, rem_y, id_x, id_y} = '0;
      if (cfg_last || point_y) begin
        add_x = fp_add(cfg_last ? width_q : px_q, cfg_last ? fp_neg(boxw_q) : halfx_q);
        add_y = fp_add(cfg_last ? height_q : s_axis_tdata_i, cfg_last ? fp_neg(boxh_q) : halfy_q);
      end
      if (quot_rem) begin
        id_x = fp_to_int(qx);
        id_y = fp_to_int(qy);
        rem_x = fp_sub((state_q == S_CALC) ? boxw_q : sx_q, fp_mul(fp_from_int(id_x), step_q));
        rem_y = fp_sub((state_q == S_CALC) ? boxh_q : sy_q, fp_mul(fp_from_int(id_y), step_q));
      end
      wait_q <= (wait_q != 0) ? wait_q - 1 : 6'd0;
      unique case (state_q)
        S_CFG: if (in_hs) begin
          unique case (cfg_idx_q)
            3'd0: width_q <= s_axis_tdata_i;
            3'd1: height_q <= s_axis_tdata_i;
            3'd2: boxw_q <= s_axis_tdata_i;
            3'd3: boxh_q <= s_axis_tdata_i;
            3'd4: step_q <= s_axis_tdata_i;
            default: n_q <= s_axis_tdata_i;
          endcase
          cfg_idx_q <= cfg_idx_q + 1;
          if (cfg_idx_q == 3'd5) begin
            cfg_idx_q <= '0;
            spanx_q <= add_x;
            spany_q <= add_y;
            state_q <= S_CALC;
            wait_q <= 6'(L_CFG - 1);
          end
        end
        S_CALC: if (wait_q == 0) begin
          halfx_q <= fp_mul(width_q, HALF);
          halfy_q <= fp_mul(height_q, HALF);
          mx_q <= id_x;
          my_q <= id_y;
          remx_q <= rem_x;
          remy_q <= rem_y;
          kx_q <= fp_to_int(qkx) + 1;
          ky_q <= fp_to_int(qky) + 1;
          i_q <= '0;
          count_q <= '0;
          if (n_q == 0) begin  // the points loop's test fails at once
            state_q <= S_EXIT;
            exit_to_q <= S_TRAILER;
          end else state_q <= S_RX;
        end
        S_RX: if (in_hs) begin px_q <= s_axis_tdata_i; state_q <= S_RY; end
        S_RY: if (in_hs) begin
          py_q <= s_axis_tdata_i;
          sx_q <= add_x;
          sy_q <= add_y;
          z_have_q <= 1'b0;
          state_q <= S_CHAIN;
          wait_q <= 6'(L_CHAIN - 1);
        end
        S_CHAIN: begin
          if (in_hs) begin pz_q <= s_axis_tdata_i; z_have_q <= 1'b1; end
          if (wait_q == 0 && (z_have_q || in_hs)) begin
            rx = box_range(sx_q, id_x, rem_x, remx_q, mx_q, kx_q);
            ry = box_range(sy_q, id_y, rem_y, remy_q, my_q, ky_q);
            {xlo_q, xhi_q} <= rx;
            {ylo_q, yhi_q} <= ry;
            xid_q <= rx[63:32];
            yid_q <= ry[63:32];
            state_q <= ($signed(rx[63:32]) > $signed(rx[31:0]) ||
                        $signed(ry[63:32]) > $signed(ry[31:0])) ? S_PLOOP : S_ROW;
          end
        end
        S_ROW: begin
          row_q <= yid_q * kx_q;
          xid_q <= xlo_q;
          state_q <= S_A0;
        end
        S_A0: if (out_hs) state_q <= S_A1;
        S_A1: if (out_hs) state_q <= S_A2;
        S_A2: if (out_hs) state_q <= S_A3;
        // Pipelined, the next box's writes follow at once; the loop state is the exit only.
        S_A3: if (out_hs) begin
          count_q <= count_q + 1;
          if (PIPELINE != 0 && xid_q != xhi_q) begin
            xid_q <= xid_q + 1;
            state_q <= S_A0;
          end else state_q <= S_ALOOP;
        end
        // Pipelined, this is the box pipeline's exit; else the box loop's state, then its exit.
        S_ALOOP: begin
          if (xid_q == xhi_q) begin
            state_q <= (PIPELINE != 0) ? S_RLOOP : S_EXIT;
            exit_to_q <= S_RLOOP;
          end else begin
            xid_q <= xid_q + 1;
            state_q <= S_A0;
          end
        end
        S_RLOOP: begin
          if (yid_q == yhi_q) begin
            state_q <= S_EXIT;
            exit_to_q <= S_PLOOP;
          end else begin
            yid_q <= yid_q + 1;
            state_q <= S_ROW;
          end
        end
        S_PLOOP: begin
          i_q <= i_q + 1;
          if (i_q == n_q - 1) begin
            state_q <= S_EXIT;
            exit_to_q <= S_TRAILER;
          end else state_q <= S_RX;
        end
        S_TRAILER: if (out_hs) state_q <= S_CFG;
        S_EXIT: state_q <= exit_to_q;
        default: state_q <= S_CFG;
      endcase
    end
  end

  logic unused;
  assign unused = s_axis_tlast_i;
endmodule
