// Occupancy grid (Algorithm 1 of Cabanes et al. 2019), the schedule of hls/kernels.cpp
// occupancy_grid() under the paper's directives: one state per operator latency of
// hls/schedule.h, no loop pipelined. Input and output are 32-bit AXI4-Stream.
module og_kernel #(
  parameter int GRID_LOG2 = 7,  // arrays sized 2^GRID_LOG2 per side (hls::kMaxGridSide)
  parameter int L_FADD = 4,
  parameter int L_FMUL = 3,
  parameter int L_FDIV = 15,
  parameter int L_FCMP = 1,
  parameter int L_SITOFP = 5,
  parameter int L_FPTOSI = 1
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
`include "fp32.svh"
`include "cell_coord.svh"

  localparam int CELLS = 1 << (2 * GRID_LOG2);
  localparam int L_CHAIN = L_FDIV + L_FADD + L_FMUL + ((L_FPTOSI > L_FCMP) ? L_FPTOSI : L_FCMP);
  localparam int L_UPDATE = (L_FCMP > L_FADD) ? L_FCMP : L_FADD;
  localparam int L_CELL = L_SITOFP + L_FDIV + L_FADD + L_FCMP;
  localparam logic [31:0] POS_INF = 32'h7f80_0000;

  typedef enum logic [3:0] {
    S_CFG, S_CVT, S_CLR, S_CLR_LOOP, S_RX, S_RY, S_CHAIN, S_BRAM, S_UPDATE, S_WRITE,
    S_PLOOP, S_ROW, S_CRD, S_CCALC, S_COUT, S_CLOOP
  } state_e;

  state_e state_q;
  logic [2:0] cfg_idx_q;
  logic [5:0] wait_q;
  logic [31:0] thr_q, width_q, height_q, gw_q, gh_q, n_q, gwf_q, ghf_q;
  logic [31:0] px_q, py_q, pz_q, i_q;
  logic z_have_q;
  logic [GRID_LOG2-1:0] cx_q, cy_q;
  logic active_q;
  logic [31:0] zmin_rd_q, zsum_rd_q, zcnt_rd_q;

  logic [31:0] zmin_mem [CELLS];
  logic [31:0] zsum_mem [CELLS];
  logic [31:0] zcnt_mem [CELLS];

  wire [2*GRID_LOG2-1:0] addr = {cy_q, cx_q};



  wire in_hs = s_axis_tvalid_i && s_axis_tready_o;
  wire out_hs = m_axis_tvalid_o && m_axis_tready_i;
  wire last_cell = (32'(cx_q) == gw_q - 1) && (32'(cy_q) == gh_q - 1);

  always_comb begin
    s_axis_tready_o = (state_q == S_CFG) || (state_q == S_RX) || (state_q == S_RY) ||
                      (state_q == S_CHAIN && !z_have_q);
    m_axis_tvalid_o = (state_q == S_COUT) || (state_q == S_CCALC && zcnt_rd_q == 0);
    m_axis_tdata_o = {31'b0, (state_q == S_COUT) && active_q};
    m_axis_tlast_o = last_cell;
    idle_o = (state_q == S_CFG) && (cfg_idx_q == 0);
  end

  always_ff @(posedge clk_i) begin
    if (state_q == S_CLR) begin
      zmin_mem[addr] <= POS_INF;
      zsum_mem[addr] <= 32'b0;
      zcnt_mem[addr] <= 32'b0;
    end else if (state_q == S_WRITE) begin
      if (fp_lt(pz_q, zmin_rd_q)) zmin_mem[addr] <= pz_q;
      zsum_mem[addr] <= fp_add(zsum_rd_q, pz_q);
      zcnt_mem[addr] <= zcnt_rd_q + 1;
    end
    if (state_q == S_BRAM || state_q == S_CRD) begin
      zmin_rd_q <= zmin_mem[addr];
      zsum_rd_q <= zsum_mem[addr];
      zcnt_rd_q <= zcnt_mem[addr];
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    logic [32:0] cx, cy;
    if (!rst_ni) begin
      state_q <= S_CFG;
      cfg_idx_q <= '0;
      wait_q <= '0;
      z_have_q <= 1'b0;
      {thr_q, width_q, height_q, gw_q, gh_q, n_q, gwf_q, ghf_q} <= '0;
      {px_q, py_q, pz_q, i_q} <= '0;
      {cx_q, cy_q} <= '0;
      active_q <= 1'b0;
    end else begin
      wait_q <= (wait_q != 0) ? wait_q - 1 : 6'd0;
      unique case (state_q)
        S_CFG: if (in_hs) begin
          unique case (cfg_idx_q)
            3'd0: thr_q <= s_axis_tdata_i;
            3'd1: width_q <= s_axis_tdata_i;
            3'd2: height_q <= s_axis_tdata_i;
            3'd3: gw_q <= s_axis_tdata_i;
            3'd4: gh_q <= s_axis_tdata_i;
            default: n_q <= s_axis_tdata_i;
          endcase
          cfg_idx_q <= cfg_idx_q + 1;
          if (cfg_idx_q == 3'd5) begin
            cfg_idx_q <= '0;
            state_q <= S_CVT;
            wait_q <= 6'(L_SITOFP - 1);
          end
        end
        S_CVT: begin
          if (wait_q == 0) begin
            gwf_q <= fp_from_int(gw_q);
            ghf_q <= fp_from_int(gh_q);
            {cx_q, cy_q} <= '0;
            state_q <= S_CLR;
          end
        end
        S_CLR: state_q <= S_CLR_LOOP;
        S_CLR_LOOP: begin
          if (32'(cx_q) == gw_q - 1) begin
            cx_q <= '0;
            cy_q <= cy_q + 1;
            if (32'(cy_q) == gh_q - 1) begin
              i_q <= '0;
              state_q <= (n_q == 0) ? S_ROW : S_RX;
              cy_q <= '0;
            end else state_q <= S_CLR;
          end else begin
            cx_q <= cx_q + 1;
            state_q <= S_CLR;
          end
        end
        S_RX: if (in_hs) begin px_q <= s_axis_tdata_i; state_q <= S_RY; end
        S_RY: if (in_hs) begin
          py_q <= s_axis_tdata_i;
          z_have_q <= 1'b0;
          state_q <= S_CHAIN;
          wait_q <= 6'(L_CHAIN - 1);
        end
        S_CHAIN: begin
          if (in_hs) begin pz_q <= s_axis_tdata_i; z_have_q <= 1'b1; end
          if (wait_q == 0 && (z_have_q || in_hs)) begin
            cx = cell_coord(px_q, width_q, gwf_q, gw_q);
            cy = cell_coord(py_q, height_q, ghf_q, gh_q);
            cx_q <= cx[GRID_LOG2-1:0];
            cy_q <= cy[GRID_LOG2-1:0];
            state_q <= (cx[32] && cy[32]) ? S_BRAM : S_PLOOP;
          end
        end
        S_BRAM: begin state_q <= S_UPDATE; wait_q <= 6'(L_UPDATE - 1); end
        S_UPDATE: if (wait_q == 0) state_q <= S_WRITE;
        S_WRITE: state_q <= S_PLOOP;
        S_PLOOP: begin
          i_q <= i_q + 1;
          if (i_q == n_q - 1) begin
            {cx_q, cy_q} <= '0;
            state_q <= S_ROW;
          end else state_q <= S_RX;
        end
        S_ROW: state_q <= S_CRD;
        S_CRD: begin state_q <= S_CCALC; wait_q <= 6'(L_CELL - 1); end
        S_CCALC: begin
          // An empty cell is inactive and skips the division (the branch the HLS code
          // takes): its 0 goes out from this state.
          if (zcnt_rd_q == 0) begin
            if (out_hs) state_q <= S_CLOOP;
          end else if (wait_q == 0) begin
            active_q <= fp_lt(thr_q, fp_sub(fp_div(zsum_rd_q, fp_from_int(zcnt_rd_q)), zmin_rd_q));
            state_q <= S_COUT;
          end
        end
        S_COUT: if (out_hs) state_q <= S_CLOOP;
        S_CLOOP: begin
          if (32'(cx_q) == gw_q - 1) begin
            cx_q <= '0;
            cy_q <= cy_q + 1;
            state_q <= (32'(cy_q) == gh_q - 1) ? S_CFG : S_ROW;
          end else begin
            cx_q <= cx_q + 1;
            state_q <= S_CRD;
          end
        end
        default: state_q <= S_CFG;
      endcase
    end
  end

  logic unused;
  assign unused = s_axis_tlast_i;
endmodule
