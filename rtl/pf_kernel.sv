// Point filtering (Algorithm 2 of Cabanes et al. 2019), the schedule of hls/kernels.cpp
// point_filter(): the occupancy grid arrives from og_kernel on s_grid, the points (with
// their configuration first) on s_axis; kept points leave on m_axis, then their count
// with TLAST. FIXED selects the Q16.16 datapath (hls::Datatype::fixed16). PIPELINE
// puts its loops under #pragma HLS PIPELINE (float32 only): hls/schedule.h's pf_pl_*,
// every stage frozen while a stream stalls the loop.
module pf_kernel #(
  parameter int GRID_LOG2 = 7,
  parameter int PIPELINE = 0,
  parameter int FIXED = 0  // 1: Q16.16
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic [31:0] s_grid_tdata_i,
  input  logic        s_grid_tvalid_i,
  input  logic        s_grid_tlast_i,
  output logic        s_grid_tready_o,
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
  localparam int L_CVT = FX ? 1 : L_SITOFP;  // Q16.16 converts nothing: one state

  typedef enum logic [4:0] {
    S_CFG, S_CVT, S_GRID, S_GLOOP, S_RX, S_RY, S_CHAIN, S_BRAM, S_W0, S_W1, S_W2, S_PLOOP,
    S_TRAILER,
    // the pipelined loops, each followed by the state that leaves it
    S_PGRID, S_PGRID_EXIT, S_PPTS, S_PPTS_EXIT,
    // A non-pipelined loop's header state once more, for its test that fails: after its
    // last iteration (and the points loop's, when there are none), before exit_to_q.
    S_EXIT
  } state_e;
  localparam bit PL = PIPELINE != 0;

  state_e state_q, exit_to_q;
  logic [1:0] exits_q;  // S_EXIT states still to run
  logic [2:0] cfg_idx_q;
  logic [5:0] wait_q;
  logic [31:0] width_q, height_q, gw_q, gh_q, n_q, gwf_q, ghf_q;
  logic [31:0] px_q, py_q, pz_q, i_q, kept_q;
  logic z_have_q, active_q;
  logic [GRID_LOG2-1:0] cx_q, cy_q;
  logic grid_mem [CELLS];

  // Pipeline registers (PIPELINE only): a slot of 3 cycles a point (its three reads, and
  // for a kept point its three writes), the cell through a delay line of the chain's
  // length, then the grid read and the writes.
  logic [1:0] ph_q, wr_q;                 // the slot's read cycle; the write to come (3, 2, 1)
  logic dl_v_q [L_CHAIN], dl_in_q [L_CHAIN];
  logic [2*GRID_LOG2-1:0] dl_addr_q [L_CHAIN];
  logic [31:0] dl_x_q [L_CHAIN], dl_y_q [L_CHAIN], dl_z_q [L_CHAIN];
  logic [31:0] ox_q, oy_q, oz_q;
  logic [5:0] drain_q;
  wire pt_read = (state_q == S_PPTS) && (i_q < n_q);
  wire pt_out = (state_q == S_PPTS) && (wr_q != 0) && active_q;
  wire pt_frozen = (pt_read && !s_axis_tvalid_i) || (pt_out && !m_axis_tready_i);

  wire [2*GRID_LOG2-1:0] addr = (state_q == S_PPTS) ? dl_addr_q[L_CHAIN-1] : {cy_q, cx_q};

  // The sequential datapaths' dividers (coord_div), started in the point chain's first
  // cycle. The pipelined build divides in fp_div, a quotient every cycle.
  logic [31:0] qx, qy;
  logic [47:0] iqx, iqy;
  wire point_start = (state_q == S_CHAIN) && (wait_q == 6'(L_CHAIN - 1));
  logic [47:0] quo_x, quo_y;
  if (!PL) begin : g_div
    coord_div #(.FIXED(FIXED)) u_div (
      .clk_i, .rst_ni, .start_i(point_start), .x_i(px_q), .width_i(width_q), .y_i(py_q), .height_i(height_q),
      .start_other_i(1'b0), .num_other_i('0), .den_other_i('0), .quo_x_o(quo_x), .quo_y_o(quo_y));
  end else begin : g_no_div
    assign {quo_x, quo_y} = '0;
  end
  assign {qx, qy} = {quo_x[31:0], quo_y[31:0]};
  assign {iqx, iqy} = {quo_x, quo_y};

  wire in_hs = s_axis_tvalid_i && s_axis_tready_o;
  wire grid_hs = s_grid_tvalid_i && s_grid_tready_o;
  wire out_hs = m_axis_tvalid_o && m_axis_tready_i;

  always_comb begin
    s_axis_tready_o = (state_q == S_CFG) || (state_q == S_RX) || (state_q == S_RY) ||
                      (state_q == S_CHAIN && !z_have_q) || (pt_read && !(pt_out && !m_axis_tready_i));
    s_grid_tready_o = (state_q == S_GRID) || (state_q == S_PGRID);
    m_axis_tvalid_o = (state_q == S_W0 && active_q) || (state_q == S_W1) || (state_q == S_W2) ||
                      (state_q == S_TRAILER) || (pt_out && !(pt_read && !s_axis_tvalid_i));
    unique case (state_q)
      S_W0: m_axis_tdata_o = px_q;
      S_W1: m_axis_tdata_o = py_q;
      S_W2: m_axis_tdata_o = pz_q;
      S_PPTS: m_axis_tdata_o = (wr_q == 2'd3) ? ox_q : (wr_q == 2'd2) ? oy_q : oz_q;
      default: m_axis_tdata_o = kept_q;
    endcase
    m_axis_tlast_o = (state_q == S_TRAILER);
    idle_o = (state_q == S_CFG) && (cfg_idx_q == 0);
  end

  always_ff @(posedge clk_i) begin
    if (grid_hs) grid_mem[addr] <= s_grid_tdata_i != 0;
    if (state_q == S_BRAM || (PL && state_q == S_PPTS && !pt_frozen && dl_v_q[L_CHAIN-1] && dl_in_q[L_CHAIN-1]))
      active_q <= grid_mem[addr];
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
      {width_q, height_q, gw_q, gh_q, n_q, gwf_q, ghf_q} <= '0;
      {px_q, py_q, pz_q, i_q, kept_q} <= '0;
      {cx_q, cy_q} <= '0;
    end else begin
      wait_q <= (wait_q != 0) ? wait_q - 1 : 6'd0;
      unique case (state_q)
        S_CFG: if (in_hs) begin
          unique case (cfg_idx_q)
            3'd0: width_q <= s_axis_tdata_i;
            3'd1: height_q <= s_axis_tdata_i;
            3'd2: gw_q <= s_axis_tdata_i;
            3'd3: gh_q <= s_axis_tdata_i;
            default: n_q <= s_axis_tdata_i;
          endcase
          cfg_idx_q <= cfg_idx_q + 1;
          if (cfg_idx_q == 3'd4) begin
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
            state_q <= PL ? S_PGRID : S_GRID;
          end
        end
        // --- the pipelined loops (PIPELINE); PL gates their logic out of other builds ---
        S_PGRID: if (PL && grid_hs) begin  // a cell a cycle
          if (32'(cx_q) == gw_q - 1) begin
            cx_q <= '0;
            cy_q <= cy_q + 1;
            if (32'(cy_q) == gh_q - 1) state_q <= S_PGRID_EXIT;
          end else cx_q <= cx_q + 1;
        end
        S_PGRID_EXIT: begin
          i_q <= '0;
          kept_q <= '0;
          ph_q <= '0;
          wr_q <= '0;
          drain_q <= '0;
          for (int k = 0; k < L_CHAIN; k++) dl_v_q[k] <= 1'b0;
          state_q <= (n_q == 0) ? S_TRAILER : S_PPTS;
        end
        S_PPTS: if (PL && !pt_frozen) begin
          ph_q <= (ph_q == 2'd2) ? 2'd0 : ph_q + 1;
          if (pt_read && ph_q == 2'd0) px_q <= s_axis_tdata_i;
          if (pt_read && ph_q == 2'd1) py_q <= s_axis_tdata_i;
          for (int k = 1; k < L_CHAIN; k++) begin
            dl_v_q[k] <= dl_v_q[k-1];
            dl_in_q[k] <= dl_in_q[k-1];
            dl_addr_q[k] <= dl_addr_q[k-1];
            dl_x_q[k] <= dl_x_q[k-1];
            dl_y_q[k] <= dl_y_q[k-1];
            dl_z_q[k] <= dl_z_q[k-1];
          end
          dl_v_q[0] <= pt_read && ph_q == 2'd2;
          if (pt_read && ph_q == 2'd2) begin
            cx = cell_coord(fp_div(px_q, width_q), gwf_q, gw_q);
            cy = cell_coord(fp_div(py_q, height_q), ghf_q, gh_q);
            dl_in_q[0] <= cx[32] && cy[32];
            dl_addr_q[0] <= {cy[GRID_LOG2-1:0], cx[GRID_LOG2-1:0]};
            dl_x_q[0] <= px_q;
            dl_y_q[0] <= py_q;
            dl_z_q[0] <= s_axis_tdata_i;
            i_q <= i_q + 1;
            if (i_q == n_q - 1) drain_q <= 6'(L_CHAIN + 3);
          end
          // The grid bit is read as the point leaves the delay line (active_q, above); its
          // three writes follow, predicated on it.
          if (wr_q == 2'd1 && active_q) kept_q <= kept_q + 1;  // its last write goes now
          if (dl_v_q[L_CHAIN-1]) begin
            wr_q <= dl_in_q[L_CHAIN-1] ? 2'd3 : 2'd0;
            ox_q <= dl_x_q[L_CHAIN-1];
            oy_q <= dl_y_q[L_CHAIN-1];
            oz_q <= dl_z_q[L_CHAIN-1];
          end else if (wr_q != 0) wr_q <= wr_q - 1;
          if (drain_q != 0) begin
            drain_q <= drain_q - 1;
            if (drain_q == 6'd1) state_q <= S_PPTS_EXIT;
          end
        end
        S_PPTS_EXIT: state_q <= S_TRAILER;
        S_GRID: if (grid_hs) state_q <= S_GLOOP;
        S_GLOOP: begin
          if (32'(cx_q) == gw_q - 1) begin
            cx_q <= '0;
            cy_q <= cy_q + 1;
            if (32'(cy_q) == gh_q - 1) begin
              i_q <= '0;
              kept_q <= '0;
              state_q <= S_EXIT;
              exits_q <= (n_q == 0) ? 2'd2 : 2'd1;
              exit_to_q <= (n_q == 0) ? S_TRAILER : S_RX;
            end else state_q <= S_GRID;
          end else begin
            cx_q <= cx_q + 1;
            state_q <= S_GRID;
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
            cx = FX ? cell_coord_fx(iqx, gw_q) : cell_coord(qx, gwf_q, gw_q);
            cy = FX ? cell_coord_fx(iqy, gh_q) : cell_coord(qy, ghf_q, gh_q);
            cx_q <= cx[GRID_LOG2-1:0];
            cy_q <= cy[GRID_LOG2-1:0];
            state_q <= (cx[32] && cy[32]) ? S_BRAM : S_PLOOP;
          end
        end
        // The cell read here arrives in S_W0, whose write of x is predicated on it: a
        // dropped point still spends that state.
        S_BRAM: state_q <= S_W0;
        S_W0: if (!active_q) state_q <= S_PLOOP; else if (out_hs) state_q <= S_W1;
        S_W1: if (out_hs) state_q <= S_W2;
        S_W2: if (out_hs) begin kept_q <= kept_q + 1; state_q <= S_PLOOP; end
        S_PLOOP: begin
          i_q <= i_q + 1;
          if (i_q == n_q - 1) begin
            state_q <= S_EXIT;
            exits_q <= 2'd1;
            exit_to_q <= S_TRAILER;
          end else state_q <= S_RX;
        end
        S_TRAILER: if (out_hs) state_q <= S_CFG;
        S_EXIT: begin
          exits_q <= exits_q - 1;
          if (exits_q == 2'd1) state_q <= exit_to_q;
        end
        default: state_q <= S_CFG;
      endcase
    end
  end

  logic unused;
  assign unused = s_axis_tlast_i ^ s_grid_tlast_i;
endmodule
