// The EDT as the NUS document's 9.6.2 (Function 4) writes it, the schedule of
// hls/edt_doc.cpp: the grid streams in (width, height, then one 0/1 word a cell), each
// free cell searches the whole grid, comparing every occupied cell's squared distance,
// converted to float, with the float minDist^2 and taking its square root when it is
// smaller; minDist starts at MAX_DIST. Each cell's minDist streams out as a float, TLAST
// on the last cell. Three loops, as the document's kernel: input, processing into an
// output array of floats, output. rtl/edt_kernel.sv is our form (integer compares in a
// bounded window, roots from a ROM).
module edt_doc_kernel #(
  parameter int SIDE_LOG2 = 9,  // grid array of 2^SIDE_LOG2 per side (hls::kEdtDocMaxSide)
  parameter int MAX_DIST = 10   // the document's maxDist (hls::kEdtMaxDist)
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
`include "fp32_sqrt.svh"

  localparam int CELLS = 1 << (2 * SIDE_LOG2);
  localparam int SQ_W = 2 * SIDE_LOG2 + 1;  // a squared distance on the grid
  // An occupied search cell's conversion of its squared distance, with minDist^2 formed
  // beside it: the longer of sitofp and fmul (hls::Schedule::edt_doc_window_hit).
  localparam int CONVERT = (L_SITOFP > L_FMUL) ? L_SITOFP : L_FMUL;

  typedef enum logic [4:0] {
    S_CFG, S_LOAD, S_LLOOP, S_ROW, S_SELF, S_DECIDE,
    S_WROW, S_WRD, S_WTEST, S_CVT, S_CMP, S_SQRT, S_WLOOP,  // a free cell's search
    S_CLOOP,
    S_SROW, S_SRD, S_SOUT, S_SLOOP,  // the output loop
    // A loop's header state once more, for its test that fails: after a loop's last
    // iteration (an inner loop's and then its outer loop's, when both end), before exit_to_q.
    S_EXIT
  } state_e;

  state_e state_q, exit_to_q;
  logic [1:0] exits_q;  // S_EXIT states still to run
  logic cfg_idx_q;
  logic [31:0] w_q, h_q;
  logic [SIDE_LOG2-1:0] x_q, y_q, i_q, j_q;
  logic [SQ_W-1:0] sq_q;     // the search cell's squared distance
  logic [31:0] min_dist_q;   // minDist
  logic [4:0] wait_q;        // cycles left of a float core's latency
  logic rd_q;                // the grid's read port
  logic [31:0] stored_q;     // a distance read back from the output array

  wire in_hs = s_axis_tvalid_i && s_axis_tready_o;
  wire out_hs = m_axis_tvalid_o && m_axis_tready_i;
  // The raster order of the three loops: the next cell's x and y, and row and map ends.
  wire last_col = 32'(x_q) == w_q - 1, last_row = 32'(y_q) == h_q - 1;
  wire last_cell = last_col && last_row;
  wire [SIDE_LOG2-1:0] next_x = last_col ? '0 : x_q + 1'b1;
  wire [SIDE_LOG2-1:0] next_y = !last_col ? y_q : last_row ? '0 : y_q + 1'b1;
  wire search_last_col = 32'(i_q) == w_q - 1, search_last_row = 32'(j_q) == h_q - 1;

  always_comb begin
    s_axis_tready_o = (state_q == S_CFG) || (state_q == S_LOAD);
    m_axis_tvalid_o = state_q == S_SOUT;
    m_axis_tdata_o = (state_q == S_SOUT) ? stored_q : 32'b0;
    m_axis_tlast_o = last_cell;
    idle_o = (state_q == S_CFG) && !cfg_idx_q;
  end

  // One instance of each float operator: the squared distance converted, minDist^2,
  // their compare and the root. The operands are registers held through the operator's
  // latency (S_CVT, S_SQRT), and each result is taken in the state that ends it.
  wire [31:0] sq_f = fp_from_int(32'(sq_q));
  wire [31:0] min_dist_sq = fp_mul(min_dist_q, min_dist_q);
  wire improves = fp_lt(sq_f, min_dist_sq);
  wire [31:0] root = fp_sqrt(sq_f);

  function automatic logic [SQ_W-1:0] squared(input int x, input int i, input int y, input int j);
    squared = SQ_W'((x - i) * (x - i) + (y - j) * (y - j));
  endfunction

  // The grid, one bit a cell, with one write and one registered read port (a simple
  // dual-port BRAM). The cell's own bit (S_SELF) and the search's bits (S_WRD) are read in
  // different states through the same port; each is used in the state after its read.
  logic grid_mem [CELLS];
  wire [2*SIDE_LOG2-1:0] rd_addr = (state_q == S_SELF) ? {y_q, x_q} : {j_q, i_q};
  always_ff @(posedge clk_i) begin
    if (state_q == S_LOAD && in_hs) grid_mem[{y_q, x_q}] <= s_axis_tdata_i != 0;
    if (state_q == S_SELF || state_q == S_WRD) rd_q <= grid_mem[rd_addr];
  end

  // The output array, metricGrid: one float a cell, written by the processing loop and
  // read by the output loop. Each store is chained into a state with other work: an
  // occupied cell's 0.0 into the state its bit arrives in, a free cell's minDist into its
  // loop state.
  (* ram_style = "block" *) logic [31:0] metric_mem [CELLS];
  always_ff @(posedge clk_i) begin
    if ((state_q == S_DECIDE && rd_q) || state_q == S_CLOOP)
      metric_mem[{y_q, x_q}] <= (state_q == S_CLOOP) ? min_dist_q : 32'b0;
    if (state_q == S_SRD) stored_q <= metric_mem[{y_q, x_q}];
  end

  // After a cell: the next one, or its row's cells' exit (and the rows' after the last row).
  state_e after_cell, after_cell_exit_to;
  logic [1:0] after_cell_exits;
  always_comb begin
    after_cell = last_col ? S_EXIT : S_SELF;
    after_cell_exits = last_row ? 2'd2 : 2'd1;
    after_cell_exit_to = !last_row ? S_ROW : S_SROW;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= S_CFG;
      exit_to_q <= S_CFG;
      exits_q <= '0;
      cfg_idx_q <= 1'b0;
      {w_q, h_q, min_dist_q} <= '0;
      {x_q, y_q, i_q, j_q} <= '0;
      sq_q <= '0;
      wait_q <= '0;
    end else begin
      // The search loop's header: the next search cell, or the columns' exit (and, after
      // the last row, the rows' exit before the cell's loop state).
      logic search_next;
      search_next = 1'b0;
      unique case (state_q)
        S_CFG: if (in_hs) begin
          if (!cfg_idx_q) w_q <= s_axis_tdata_i;
          else begin
            h_q <= s_axis_tdata_i;
            {x_q, y_q} <= '0;
            state_q <= S_LOAD;
          end
          cfg_idx_q <= !cfg_idx_q;
        end
        S_LOAD: if (in_hs) state_q <= S_LLOOP;
        S_LLOOP: begin
          {x_q, y_q} <= {next_x, next_y};
          if (last_cell) begin
            state_q <= S_EXIT;
            exits_q <= 2'd1;
            exit_to_q <= S_ROW;
          end else state_q <= S_LOAD;
        end
        S_ROW: state_q <= S_SELF;
        S_SELF: state_q <= S_DECIDE;
        // The cell's bit is in: an occupied cell's 0.0 is stored in this state, which is
        // also its loop state; a free one starts its search (this state is the first
        // search row's loop state).
        S_DECIDE: begin
          if (rd_q) begin
            {x_q, y_q} <= {next_x, next_y};
            state_q <= after_cell;
            exits_q <= after_cell_exits;
            exit_to_q <= after_cell_exit_to;
          end else begin
            min_dist_q <= fp_from_int(32'(MAX_DIST));
            {i_q, j_q} <= '0;
            state_q <= S_WRD;
          end
        end
        S_WROW: begin
          i_q <= '0;
          state_q <= S_WRD;
        end
        S_WRD: begin  // the bit is read while its squared distance is formed
          sq_q <= squared(32'(x_q), 32'(i_q), 32'(y_q), 32'(j_q));
          state_q <= S_WTEST;
        end
        // A free search cell: this is its loop state. An occupied one: the conversion's
        // first cycle.
        S_WTEST: begin
          if (!rd_q) search_next = 1'b1;
          else begin
            wait_q <= 5'(CONVERT - 2);
            state_q <= (CONVERT > 1) ? S_CVT : S_CMP;
          end
        end
        S_CVT: begin
          if (wait_q == 0) state_q <= S_CMP;
          else wait_q <= wait_q - 1'b1;
        end
        S_CMP: begin
          if (improves) begin
            wait_q <= 5'(L_FSQRT - 1);
            state_q <= S_SQRT;
          end else state_q <= S_WLOOP;
        end
        S_SQRT: begin
          if (wait_q == 0) begin
            min_dist_q <= root;
            state_q <= S_WLOOP;
          end else wait_q <= wait_q - 1'b1;
        end
        S_WLOOP: search_next = 1'b1;
        S_CLOOP: begin
          {x_q, y_q} <= {next_x, next_y};
          state_q <= after_cell;
          exits_q <= after_cell_exits;
          exit_to_q <= after_cell_exit_to;
        end
        S_SROW: state_q <= S_SRD;
        S_SRD: state_q <= S_SOUT;  // the array's read port
        S_SOUT: if (out_hs) state_q <= S_SLOOP;
        S_SLOOP: begin
          {x_q, y_q} <= {next_x, next_y};
          if (!last_col) state_q <= S_SRD;
          else begin
            state_q <= S_EXIT;
            exits_q <= last_row ? 2'd2 : 2'd1;
            exit_to_q <= !last_row ? S_SROW : S_CFG;
          end
        end
        S_EXIT: begin
          exits_q <= exits_q - 1;
          if (exits_q == 2'd1) state_q <= exit_to_q;
        end
        default: state_q <= S_CFG;
      endcase
      if (search_next) begin
        if (!search_last_col) begin
          i_q <= i_q + 1'b1;
          state_q <= S_WRD;
        end else begin
          state_q <= S_EXIT;
          if (search_last_row) begin
            exits_q <= 2'd2;
            exit_to_q <= S_CLOOP;
          end else begin
            j_q <= j_q + 1'b1;
            exits_q <= 2'd1;
            exit_to_q <= S_WROW;
          end
        end
      end
    end
  end

  logic unused;
  assign unused = s_axis_tlast_i;
endmodule
