// Occupancy grid (Algorithm 1 of Cabanes et al. 2019), the schedule of hls/kernels.cpp
// occupancy_grid() under the paper's directives: one state per operator latency of
// hls/schedule.h, no loop pipelined. Input and output are 32-bit AXI4-Stream. FIXED
// selects the Q16.16 datapath (hls::Datatype::fixed16) in place of float32. PIPELINE
// puts its loops under #pragma HLS PIPELINE (float32 only): the intervals and depths of
// hls/schedule.h (og_pl_*), every stage of a loop frozen while a stream stalls it.
module og_kernel #(
  parameter int GRID_LOG2 = 7,  // arrays sized 2^GRID_LOG2 per side (hls::kMaxGridSide)
  parameter int PIPELINE = 0,
  parameter int FIXED = 0  // 1: Q16.16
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
`include "hls_latency.svh"
`include "fp32.svh"
`include "cell_coord.svh"

  localparam int CELLS = 1 << (2 * GRID_LOG2);
  localparam bit FX = FIXED != 0;
  localparam int L_CHAIN = FX ? L_SDIV48 + L_IADD + L_IMUL_WIDE + L_ICMP
                                 : L_FDIV + L_FADD + L_FMUL + ((L_FPTOSI > L_FCMP) ? L_FPTOSI : L_FCMP);
  localparam int L_UPDATE = FX ? ((L_ICMP > L_IADD) ? L_ICMP : L_IADD) : ((L_FCMP > L_FADD) ? L_FCMP : L_FADD);
  localparam int L_CELL = FX ? L_SDIV48 + L_IADD + L_ICMP : L_SITOFP + L_FDIV + L_FADD + L_FCMP;
  localparam int L_CVT = FX ? 1 : L_SITOFP;  // Q16.16 converts nothing: one state
  localparam int ZW = FX ? 48 : 32;           // the height sum: 48 bits in Q16.16
  localparam logic [31:0] HIGHEST = FX ? 32'h7fff_ffff : 32'h7f80_0000;  // +inf in float

  typedef enum logic [4:0] {
    S_CFG, S_CVT, S_CLR_LOOP, S_RX, S_RY, S_CHAIN, S_BRAM, S_UPDATE, S_WRITE,
    S_PLOOP, S_ROW, S_CRD, S_CCALC, S_COUT, S_CLOOP,
    // the pipelined loops, each followed by the state that leaves it
    S_PCLR, S_PCLR_EXIT, S_PPTS, S_PPTS_EXIT, S_PCELLS, S_PCELLS_EXIT,
    // A non-pipelined loop's header state once more, for its test that fails: after its
    // last iteration (and its outer loop's, or the next loop's when it has none), before
    // exit_to_q.
    S_EXIT
  } state_e;
  localparam bit PL = PIPELINE != 0;
  // Points: a slot of PT_II cycles (x, y, z read in its first three), the cell's
  // coordinates through a delay line of the chain's length, then the read-modify-write.
  localparam int PT_II = (3 > 1 + L_FADD + 1) ? 3 : 1 + L_FADD + 1;
  localparam int CELL_CHAIN = L_SITOFP + L_FDIV + L_FADD + L_FCMP;

  state_e state_q, exit_to_q;
  logic [1:0] exits_q;  // S_EXIT states still to run
  logic [2:0] cfg_idx_q;
  logic [5:0] wait_q;
  logic [31:0] thr_q, width_q, height_q, gw_q, gh_q, n_q, gwf_q, ghf_q;
  logic [31:0] px_q, py_q, pz_q, i_q;
  logic z_have_q;
  logic [GRID_LOG2-1:0] cx_q, cy_q;
  logic active_q;
  logic [31:0] zmin_rd_q, zcnt_rd_q;
  logic [ZW-1:0] zsum_rd_q;

  // Pipeline registers (PIPELINE only).
  logic [2:0] ph_q;                       // the slot's cycle
  logic dl_v_q [L_CHAIN], dl_in_q [L_CHAIN];
  logic [2*GRID_LOG2-1:0] dl_addr_q [L_CHAIN];
  logic [31:0] dl_z_q [L_CHAIN];
  logic [2:0] rmw_q;                      // cycles of the read-modify-write still to run
  logic [2*GRID_LOG2-1:0] rmw_addr_q;
  logic [31:0] rmw_z_q;
  logic [5:0] drain_q;                    // after the last point: cycles to its write
  logic cells_left_q, rd_v_q, rd_last_q;
  logic cdl_v_q [CELL_CHAIN], cdl_a_q [CELL_CHAIN], cdl_last_q [CELL_CHAIN];

  logic [31:0] zmin_mem [CELLS];
  logic [ZW-1:0] zsum_mem [CELLS];
  logic [31:0] zcnt_mem [CELLS];

  // The points pipeline reads a cell as it leaves the delay line and writes it five
  // cycles later: never in the same cycle (PT_II >= 6 slots apart).
  wire pt_read = (state_q == S_PPTS) && (ph_q < 3) && (i_q < n_q);
  wire pt_frozen = pt_read && !s_axis_tvalid_i;
  wire cell_frozen = (state_q == S_PCELLS) && cdl_v_q[CELL_CHAIN-1] && !m_axis_tready_i;
  wire [2*GRID_LOG2-1:0] addr = (state_q == S_PPTS) ? ((rmw_q == 3'd1) ? rmw_addr_q : dl_addr_q[L_CHAIN-1])
                                                    : {cy_q, cx_q};



  // Q16.16: the mean (sum / count, truncated toward zero, from the divider) less the
  // lowest height, above the threshold.
  function automatic logic active_fx(input logic [ZW-1:0] mean, input logic [31:0] zmin,
                                     input logic [31:0] thr);
    active_fx = ($signed(mean) - ZW'($signed(zmin))) > ZW'($signed(thr));
  endfunction

  // The sequential datapaths' dividers (coord_div): x's and y's start in the point
  // chain's first cycle; x's also divides the cell's height sum by its count, from the
  // cell chain's second cycle (the two loops never overlap, and HLS binds one divider to
  // operations in different states the same way). The pipelined build divides in fp_div,
  // a quotient every cycle.
  logic [31:0] qx, qy;
  logic [47:0] iqx, iqy;
  wire point_start = (state_q == S_CHAIN) && (wait_q == 6'(L_CHAIN - 1));
  // In float32 the cell's count is converted (sitofp, its chain's first operation) into
  // a register in the cell chain's first cycle, and the division starts in its second.
  wire cell_start = (state_q == S_CCALC) && (wait_q == 6'(FX ? L_CELL - 1 : L_CELL - 2));
  logic [31:0] count_f_q;
  logic [47:0] quo_x, quo_y;
  if (!PL) begin : g_div
    coord_div #(.FIXED(FIXED)) u_div (
      .clk_i, .rst_ni, .start_i(point_start), .x_i(px_q), .width_i(width_q), .y_i(py_q), .height_i(height_q),
      .start_other_i(cell_start), .num_other_i(FX ? 48'(zsum_rd_q) : 48'(zsum_rd_q[31:0])),
      .den_other_i(FX ? 48'(zcnt_rd_q) : 48'(count_f_q)), .quo_x_o(quo_x), .quo_y_o(quo_y));
  end else begin : g_no_div
    assign {quo_x, quo_y} = '0;
  end
  assign {qx, qy} = {quo_x[31:0], quo_y[31:0]};
  assign {iqx, iqy} = {quo_x, quo_y};

  wire in_hs = s_axis_tvalid_i && s_axis_tready_o;
  wire out_hs = m_axis_tvalid_o && m_axis_tready_i;
  wire last_cell = (32'(cx_q) == gw_q - 1) && (32'(cy_q) == gh_q - 1);

  always_comb begin
    s_axis_tready_o = (state_q == S_CFG) || (state_q == S_RX) || (state_q == S_RY) ||
                      (state_q == S_CHAIN && !z_have_q) || pt_read;
    m_axis_tvalid_o = (state_q == S_COUT) || (state_q == S_CCALC && zcnt_rd_q == 0) ||
                      (state_q == S_PCELLS && cdl_v_q[CELL_CHAIN-1]);
    m_axis_tdata_o = {31'b0, ((state_q == S_COUT) && active_q) || ((state_q == S_PCELLS) && cdl_a_q[CELL_CHAIN-1])};
    m_axis_tlast_o = (state_q == S_PCELLS) ? cdl_last_q[CELL_CHAIN-1] : last_cell;
    idle_o = (state_q == S_CFG) && (cfg_idx_q == 0);
  end

  always_ff @(posedge clk_i) begin
    if (state_q == S_CLR_LOOP || state_q == S_PCLR) begin  // a cell's stores chained into its loop state
      zmin_mem[addr] <= HIGHEST;
      zsum_mem[addr] <= '0;
      zcnt_mem[addr] <= 32'b0;
    end else if (!PL && (state_q == S_WRITE || (FX && state_q == S_UPDATE && wait_q == 0))) begin
      // Q16.16: the add's and compare's results stored in their own state
      if (FX ? ($signed(pz_q) < $signed(zmin_rd_q)) : fp_lt(pz_q, zmin_rd_q)) zmin_mem[addr] <= pz_q;
      zsum_mem[addr] <= FX ? zsum_rd_q + ZW'($signed(pz_q)) : ZW'(fp_add(zsum_rd_q[31:0], pz_q));
      zcnt_mem[addr] <= zcnt_rd_q + 1;
    end else if (PL && state_q == S_PPTS && !pt_frozen && rmw_q == 3'd1) begin
      if (fp_lt(rmw_z_q, zmin_rd_q)) zmin_mem[addr] <= rmw_z_q;
      zsum_mem[addr] <= ZW'(fp_add(zsum_rd_q[31:0], rmw_z_q));
      zcnt_mem[addr] <= zcnt_rd_q + 1;
    end
    if (state_q == S_BRAM || state_q == S_CRD ||
        (state_q == S_PPTS && !pt_frozen && dl_v_q[L_CHAIN-1] && dl_in_q[L_CHAIN-1]) ||
        (state_q == S_PCELLS && !cell_frozen && cells_left_q)) begin
      zmin_rd_q <= zmin_mem[addr];
      zsum_rd_q <= zsum_mem[addr];
      zcnt_rd_q <= zcnt_mem[addr];
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    logic [32:0] cx, cy;
    if (!rst_ni) begin
      state_q <= S_CFG;
      exit_to_q <= S_CFG;
      exits_q <= '0;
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
            wait_q <= 6'(L_CVT - 1);
          end
        end
        S_CVT: begin
          if (wait_q == 0) begin
            gwf_q <= fp_from_int(gw_q);
            ghf_q <= fp_from_int(gh_q);
            {cx_q, cy_q} <= '0;
            state_q <= PL ? S_PCLR : S_CLR_LOOP;
          end
        end
        // --- the pipelined loops (PIPELINE) ---
        S_PCLR: begin  // a cell a cycle
          if (32'(cx_q) == gw_q - 1) begin
            cx_q <= '0;
            cy_q <= cy_q + 1;
            if (32'(cy_q) == gh_q - 1) begin
              cy_q <= '0;
              state_q <= S_PCLR_EXIT;
            end
          end else cx_q <= cx_q + 1;
        end
        S_PCLR_EXIT: begin
          i_q <= '0;
          ph_q <= '0;
          rmw_q <= '0;
          drain_q <= '0;
          for (int k = 0; k < L_CHAIN; k++) dl_v_q[k] <= 1'b0;
          if (n_q == 0) begin
            cells_left_q <= 1'b1;
            rd_v_q <= 1'b0;
            for (int k = 0; k < CELL_CHAIN; k++) cdl_v_q[k] <= 1'b0;
            state_q <= S_PCELLS;
          end else state_q <= S_PPTS;
        end
        // PL gates each pipelined state's logic, so that a build without PIPELINE has
        // none of it (and one with it, none of the sequential datapath's).
        S_PPTS: if (PL && !pt_frozen) begin
          ph_q <= (ph_q == 3'(PT_II - 1)) ? 3'd0 : ph_q + 1;
          if (pt_read && ph_q == 3'd0) px_q <= s_axis_tdata_i;
          if (pt_read && ph_q == 3'd1) py_q <= s_axis_tdata_i;
          for (int k = 1; k < L_CHAIN; k++) begin
            dl_v_q[k] <= dl_v_q[k-1];
            dl_in_q[k] <= dl_in_q[k-1];
            dl_addr_q[k] <= dl_addr_q[k-1];
            dl_z_q[k] <= dl_z_q[k-1];
          end
          dl_v_q[0] <= pt_read && ph_q == 3'd2;
          if (pt_read && ph_q == 3'd2) begin
            cx = cell_coord(fp_div(px_q, width_q), gwf_q, gw_q);
            cy = cell_coord(fp_div(py_q, height_q), ghf_q, gh_q);
            dl_in_q[0] <= cx[32] && cy[32];
            dl_addr_q[0] <= {cy[GRID_LOG2-1:0], cx[GRID_LOG2-1:0]};
            dl_z_q[0] <= s_axis_tdata_i;
            i_q <= i_q + 1;
            if (i_q == n_q - 1) drain_q <= 6'(L_CHAIN + L_UPDATE + 1);
          end
          if (dl_v_q[L_CHAIN-1] && dl_in_q[L_CHAIN-1]) begin  // its cell is read this cycle
            rmw_q <= 3'(L_UPDATE + 1);
            rmw_addr_q <= dl_addr_q[L_CHAIN-1];
            rmw_z_q <= dl_z_q[L_CHAIN-1];
          end else if (rmw_q != 0) rmw_q <= rmw_q - 1;
          if (drain_q != 0) begin
            drain_q <= drain_q - 1;
            if (drain_q == 6'd1) state_q <= S_PPTS_EXIT;
          end
        end
        S_PPTS_EXIT: begin
          {cx_q, cy_q} <= '0;
          cells_left_q <= 1'b1;
          rd_v_q <= 1'b0;
          for (int k = 0; k < CELL_CHAIN; k++) cdl_v_q[k] <= 1'b0;
          state_q <= S_PCELLS;
        end
        // A cell read a cycle; its activity computed from the read, then through a delay
        // line of the cell chain's length to the output.
        S_PCELLS: if (PL && !cell_frozen) begin
          rd_v_q <= cells_left_q;
          rd_last_q <= last_cell;
          if (cells_left_q) begin
            if (last_cell) cells_left_q <= 1'b0;
            else if (32'(cx_q) == gw_q - 1) begin
              cx_q <= '0;
              cy_q <= cy_q + 1;
            end else cx_q <= cx_q + 1;
          end
          for (int k = 1; k < CELL_CHAIN; k++) begin
            cdl_v_q[k] <= cdl_v_q[k-1];
            cdl_a_q[k] <= cdl_a_q[k-1];
            cdl_last_q[k] <= cdl_last_q[k-1];
          end
          cdl_v_q[0] <= rd_v_q;
          cdl_a_q[0] <= rd_v_q && zcnt_rd_q != 0 &&
                        fp_lt(thr_q, fp_sub(fp_div(zsum_rd_q[31:0], fp_from_int(zcnt_rd_q)), zmin_rd_q));
          cdl_last_q[0] <= rd_last_q;
          if (cdl_v_q[CELL_CHAIN-1] && cdl_last_q[CELL_CHAIN-1]) state_q <= S_PCELLS_EXIT;  // its beat goes now
        end
        S_PCELLS_EXIT: state_q <= S_CFG;
        S_CLR_LOOP: begin
          if (32'(cx_q) == gw_q - 1) begin
            cx_q <= '0;
            cy_q <= cy_q + 1;
            if (32'(cy_q) == gh_q - 1) begin  // the clear ends; without points the points loop too
              i_q <= '0;
              state_q <= S_EXIT;
              exits_q <= (n_q == 0) ? 2'd2 : 2'd1;
              exit_to_q <= (n_q == 0) ? S_ROW : S_RX;
              cy_q <= '0;
            end
          end else cx_q <= cx_q + 1;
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
          if (!PL && wait_q == 0 && (z_have_q || in_hs)) begin
            cx = FX ? cell_coord_fx(iqx, gw_q) : cell_coord(qx, gwf_q, gw_q);
            cy = FX ? cell_coord_fx(iqy, gh_q) : cell_coord(qy, ghf_q, gh_q);
            cx_q <= cx[GRID_LOG2-1:0];
            cy_q <= cy[GRID_LOG2-1:0];
            state_q <= (cx[32] && cy[32]) ? S_BRAM : S_PLOOP;
          end
        end
        S_BRAM: begin state_q <= S_UPDATE; wait_q <= 6'(L_UPDATE - 1); end
        S_UPDATE: if (wait_q == 0) state_q <= FX ? S_PLOOP : S_WRITE;
        S_WRITE: state_q <= S_PLOOP;
        S_PLOOP: begin
          i_q <= i_q + 1;
          if (i_q == n_q - 1) begin
            {cx_q, cy_q} <= '0;
            state_q <= S_EXIT;
            exits_q <= 2'd1;
            exit_to_q <= S_ROW;
          end else state_q <= S_RX;
        end
        S_ROW: state_q <= S_CRD;
        S_CRD: begin state_q <= S_CCALC; wait_q <= 6'(L_CELL - 1); end
        S_CCALC: begin
          if (!PL && !FX && wait_q == 6'(L_CELL - 1)) count_f_q <= fp_from_int(zcnt_rd_q);
          // An empty cell is inactive and skips the division (the branch the HLS code
          // takes): its 0 goes out from this state.
          if (zcnt_rd_q == 0) begin
            if (out_hs) state_q <= S_CLOOP;
          end else if (!PL && wait_q == 0) begin
            active_q <= FX ? active_fx(ZW'(iqx), zmin_rd_q, thr_q)  // iqx: the mean
                              : fp_lt(thr_q, fp_sub(qx, zmin_rd_q));  // qx: the mean
            state_q <= S_COUT;
          end
        end
        S_COUT: if (out_hs) state_q <= S_CLOOP;
        S_CLOOP: begin
          if (32'(cx_q) == gw_q - 1) begin
            cx_q <= '0;
            cy_q <= cy_q + 1;
            // the row's cells end, and with the last row the rows
            state_q <= S_EXIT;
            exits_q <= (32'(cy_q) == gh_q - 1) ? 2'd2 : 2'd1;
            exit_to_q <= (32'(cy_q) == gh_q - 1) ? S_CFG : S_ROW;
          end else begin
            cx_q <= cx_q + 1;
            state_q <= S_CRD;
          end
        end
        S_EXIT: begin
          exits_q <= exits_q - 1;
          if (exits_q == 2'd1) state_q <= exit_to_q;
        end
        default: state_q <= S_CFG;
      endcase
    end
  end

  logic unused;
  assign unused = s_axis_tlast_i;
endmodule
