// Euclidean distance transform, bounded window (the NUS document's 9.6.2), the schedule
// of hls/edt.cpp: the grid streams in (width, height, then one 0/1 word a cell), each
// cell's distance to the nearest occupied cell within MAX_DIST cells streams out as a
// float, TLAST on the last cell. Three loops, as the document's kernel: input, processing
// into an output array, output; or, with MERGE, the output loop merged into processing.
module edt_kernel #(
  parameter int SIDE_LOG2 = 9,  // grid array of 2^SIDE_LOG2 per side (hls::kEdtMaxSide)
  parameter int MAX_DIST = 10,  // hls::kEdtMaxDist; the ROM below is for 10
  // Table 7's LOOP UNROLL on the window's columns with ARRAY_PARTITION cyclic by the same
  // factor: UNROLL banks, bank b holding the columns x with x % UNROLL == b, so one
  // iteration reads UNROLL consecutive window cells at once. A power of two.
  parameter int UNROLL = 1,
  // Table 7's LOOP_MERGE: the output loop merged into the processing loop, so a cell's
  // distance goes out as soon as it is known and the output array is gone. (The input
  // loop reads the stream, and HLS merges no loop with FIFO reads.)
  parameter int MERGE = 0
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
  localparam int CELLS = 1 << (2 * SIDE_LOG2);
  localparam int BANK_CELLS = CELLS / UNROLL;
  localparam int ADDR_W = $clog2(BANK_CELLS);
  localparam int LIMIT = MAX_DIST * MAX_DIST;
  localparam logic [31:0] MAX_DIST_F = 32'h41200000;  // 10.0f

  // sqrt(k) as IEEE single, k < MAX_DIST^2: the square roots the window can produce
  // (generated with Python, float(math.sqrt(k)), which is sqrtf(k) for these integers).
  function automatic logic [31:0] sqrt_rom(input logic [6:0] k);
    unique case (k)
      7'd0: sqrt_rom = 32'h00000000;
      7'd1: sqrt_rom = 32'h3f800000;
      7'd2: sqrt_rom = 32'h3fb504f3;
      7'd3: sqrt_rom = 32'h3fddb3d7;
      7'd4: sqrt_rom = 32'h40000000;
      7'd5: sqrt_rom = 32'h400f1bbd;
      7'd6: sqrt_rom = 32'h401cc471;
      7'd7: sqrt_rom = 32'h402953fd;
      7'd8: sqrt_rom = 32'h403504f3;
      7'd9: sqrt_rom = 32'h40400000;
      7'd10: sqrt_rom = 32'h404a62c2;
      7'd11: sqrt_rom = 32'h40544395;
      7'd12: sqrt_rom = 32'h405db3d7;
      7'd13: sqrt_rom = 32'h4066c15a;
      7'd14: sqrt_rom = 32'h406f7751;
      7'd15: sqrt_rom = 32'h4077def6;
      7'd16: sqrt_rom = 32'h40800000;
      7'd17: sqrt_rom = 32'h4083f07b;
      7'd18: sqrt_rom = 32'h4087c3b6;
      7'd19: sqrt_rom = 32'h408b7c1a;
      7'd20: sqrt_rom = 32'h408f1bbd;
      7'd21: sqrt_rom = 32'h4092a476;
      7'd22: sqrt_rom = 32'h409617e3;
      7'd23: sqrt_rom = 32'h40997774;
      7'd24: sqrt_rom = 32'h409cc471;
      7'd25: sqrt_rom = 32'h40a00000;
      7'd26: sqrt_rom = 32'h40a32b2b;
      7'd27: sqrt_rom = 32'h40a646e1;
      7'd28: sqrt_rom = 32'h40a953fd;
      7'd29: sqrt_rom = 32'h40ac5345;
      7'd30: sqrt_rom = 32'h40af456f;
      7'd31: sqrt_rom = 32'h40b22b20;
      7'd32: sqrt_rom = 32'h40b504f3;
      7'd33: sqrt_rom = 32'h40b7d375;
      7'd34: sqrt_rom = 32'h40ba9728;
      7'd35: sqrt_rom = 32'h40bd5087;
      7'd36: sqrt_rom = 32'h40c00000;
      7'd37: sqrt_rom = 32'h40c2a5fe;
      7'd38: sqrt_rom = 32'h40c542e1;
      7'd39: sqrt_rom = 32'h40c7d706;
      7'd40: sqrt_rom = 32'h40ca62c2;
      7'd41: sqrt_rom = 32'h40cce665;
      7'd42: sqrt_rom = 32'h40cf623a;
      7'd43: sqrt_rom = 32'h40d1d689;
      7'd44: sqrt_rom = 32'h40d44395;
      7'd45: sqrt_rom = 32'h40d6a99b;
      7'd46: sqrt_rom = 32'h40d908d9;
      7'd47: sqrt_rom = 32'h40db6186;
      7'd48: sqrt_rom = 32'h40ddb3d7;
      7'd49: sqrt_rom = 32'h40e00000;
      7'd50: sqrt_rom = 32'h40e24630;
      7'd51: sqrt_rom = 32'h40e48695;
      7'd52: sqrt_rom = 32'h40e6c15a;
      7'd53: sqrt_rom = 32'h40e8f6a9;
      7'd54: sqrt_rom = 32'h40eb26a9;
      7'd55: sqrt_rom = 32'h40ed517f;
      7'd56: sqrt_rom = 32'h40ef7751;
      7'd57: sqrt_rom = 32'h40f1983e;
      7'd58: sqrt_rom = 32'h40f3b46a;
      7'd59: sqrt_rom = 32'h40f5cbf2;
      7'd60: sqrt_rom = 32'h40f7def6;
      7'd61: sqrt_rom = 32'h40f9ed91;
      7'd62: sqrt_rom = 32'h40fbf7df;
      7'd63: sqrt_rom = 32'h40fdfdfc;
      7'd64: sqrt_rom = 32'h41000000;
      7'd65: sqrt_rom = 32'h4100ff02;
      7'd66: sqrt_rom = 32'h4101fc10;
      7'd67: sqrt_rom = 32'h4102f734;
      7'd68: sqrt_rom = 32'h4103f07b;
      7'd69: sqrt_rom = 32'h4104e7ee;
      7'd70: sqrt_rom = 32'h4105dd98;
      7'd71: sqrt_rom = 32'h4106d182;
      7'd72: sqrt_rom = 32'h4107c3b6;
      7'd73: sqrt_rom = 32'h4108b43d;
      7'd74: sqrt_rom = 32'h4109a320;
      7'd75: sqrt_rom = 32'h410a9067;
      7'd76: sqrt_rom = 32'h410b7c1a;
      7'd77: sqrt_rom = 32'h410c6641;
      7'd78: sqrt_rom = 32'h410d4ee4;
      7'd79: sqrt_rom = 32'h410e360b;
      7'd80: sqrt_rom = 32'h410f1bbd;
      7'd81: sqrt_rom = 32'h41100000;
      7'd82: sqrt_rom = 32'h4110e2dc;
      7'd83: sqrt_rom = 32'h4111c456;
      7'd84: sqrt_rom = 32'h4112a476;
      7'd85: sqrt_rom = 32'h41138341;
      7'd86: sqrt_rom = 32'h411460be;
      7'd87: sqrt_rom = 32'h41153cf2;
      7'd88: sqrt_rom = 32'h411617e3;
      7'd89: sqrt_rom = 32'h4116f196;
      7'd90: sqrt_rom = 32'h4117ca11;
      7'd91: sqrt_rom = 32'h4118a15a;
      7'd92: sqrt_rom = 32'h41197774;
      7'd93: sqrt_rom = 32'h411a4c65;
      7'd94: sqrt_rom = 32'h411b2032;
      7'd95: sqrt_rom = 32'h411bf2df;
      7'd96: sqrt_rom = 32'h411cc471;
      7'd97: sqrt_rom = 32'h411d94ec;
      7'd98: sqrt_rom = 32'h411e6455;
      7'd99: sqrt_rom = 32'h411f32af;
      default: sqrt_rom = MAX_DIST_F;
    endcase
  endfunction

  typedef enum logic [4:0] {
    S_CFG, S_LOAD, S_LLOOP, S_ROW, S_SELF, S_DECIDE, S_WROW, S_WRD, S_WUPD, S_ROM, S_OUT, S_CLOOP,
    S_SROW, S_SRD, S_SROM, S_SOUT, S_SLOOP,  // the output loop
    // A loop's header state once more, for its test that fails: after a loop's last
    // iteration (an inner loop's and then its outer loop's, when both end), before exit_to_q.
    S_EXIT
  } state_e;

  state_e state_q, exit_to_q;
  logic [1:0] exits_q;     // S_EXIT states still to run
  logic cfg_idx_q;
  logic [31:0] w_q, h_q;
  logic [SIDE_LOG2-1:0] x_q, y_q, i_q, j_q, i0_q, i1_q, j1_q;
  logic [7:0] best_q;      // squared distance, < LIMIT or LIMIT
  logic [8:0] sq_q [UNROLL];
  logic in_window_q [UNROLL];  // this iteration's column of the bank is inside the window
  logic rd_q [UNROLL];         // each bank's read port
  logic hit [UNROLL];          // the cell is occupied and inside the window
  logic bit_q;
  logic [31:0] out_q;
  logic [6:0] stored_q;    // a squared distance read back from the output array

  function automatic int bank_of(input int x);
    bank_of = x % UNROLL;
  endfunction
  function automatic int index_of(input int y, input int x);
    index_of = y * ((1 << SIDE_LOG2) / UNROLL) + x / UNROLL;
  endfunction

  wire in_hs = s_axis_tvalid_i && s_axis_tready_o;
  wire out_hs = m_axis_tvalid_o && m_axis_tready_i;
  // The raster order of the three loops: the next cell's x and y, and row and map ends.
  wire last_col = 32'(x_q) == w_q - 1, last_row = 32'(y_q) == h_q - 1;
  wire last_cell = last_col && last_row;
  wire [SIDE_LOG2-1:0] next_x = last_col ? '0 : x_q + 1'b1;
  wire [SIDE_LOG2-1:0] next_y = !last_col ? y_q : last_row ? '0 : y_q + 1'b1;

  // Window bounds, clipped to the grid.
  function automatic logic [SIDE_LOG2-1:0] lo(input logic [SIDE_LOG2-1:0] v);
    lo = (v > SIDE_LOG2'(MAX_DIST)) ? v - SIDE_LOG2'(MAX_DIST) : '0;
  endfunction
  function automatic logic [SIDE_LOG2-1:0] hi(input logic [SIDE_LOG2-1:0] v, input logic [31:0] n);
    hi = (32'(v) + MAX_DIST < n - 1) ? v + SIDE_LOG2'(MAX_DIST) : SIDE_LOG2'(n - 1);
  endfunction

  always_comb begin
    s_axis_tready_o = (state_q == S_CFG) || (state_q == S_LOAD);
    m_axis_tvalid_o = (MERGE != 0) ? (state_q == S_OUT) || (state_q == S_DECIDE && bit_q) : (state_q == S_SOUT);
    m_axis_tdata_o = (state_q == S_OUT || state_q == S_SOUT) ? out_q : 32'b0;
    m_axis_tlast_o = last_cell;
    idle_o = (state_q == S_CFG) && !cfg_idx_q;
  end

  // Window columns of this iteration, one a bank: bank b reads the column of the group
  // i_q .. i_q+UNROLL-1 that falls in it.
  // The column of the group starting at i that falls in bank b.
  function automatic int column_of(input int b, input int i);
    column_of = i + ((b - i) % UNROLL + UNROLL) % UNROLL;
  endfunction
  function automatic logic [8:0] squared(input int x, input int col, input int y, input int j);
    squared = 9'((x - col) * (x - col) + (y - j) * (y - j));
  endfunction

  // One memory a bank, each with one write and one registered read port, so that
  // synthesis maps it to block RAM (a simple dual-port BRAM). The cell's own bit (S_SELF)
  // and the window's bits (S_WRD) are read in different states through the same port;
  // no state between a read and its use reads again, so each read port holds its bit
  // until it is used.
  for (genvar b = 0; b < UNROLL; b++) begin : g_bank
    logic mem [BANK_CELLS];
    wire [ADDR_W-1:0] rd_addr = (state_q == S_SELF) ? ADDR_W'(index_of(32'(y_q), 32'(x_q)))
                                                    : ADDR_W'(index_of(32'(j_q), column_of(b, 32'(i_q))));
    always_ff @(posedge clk_i) begin
      if (state_q == S_LOAD && in_hs && bank_of(32'(x_q)) == b)
        mem[index_of(32'(y_q), 32'(x_q))] <= s_axis_tdata_i != 0;
      if (state_q == S_SELF || state_q == S_WRD) rd_q[b] <= mem[rd_addr];
    end
  end

  // The output array, one squared distance (below LIMIT, or LIMIT) a cell, written by the
  // processing loop and read by the output loop: one write and one registered read port.
  // Each store is chained into a state with other work: an occupied cell's 0 into the
  // state its bit arrives in, a free cell's distance into its loop state.
  if (MERGE == 0) begin : g_output_array
    (* ram_style = "block" *) logic [6:0] mem [CELLS];
    wire [2*SIDE_LOG2-1:0] addr = {y_q, x_q};
    always_ff @(posedge clk_i) begin
      if ((state_q == S_DECIDE && bit_q) || state_q == S_CLOOP)
        mem[addr] <= (state_q == S_CLOOP) ? best_q[6:0] : 7'd0;
      if (state_q == S_SRD) stored_q <= mem[addr];
    end
  end else begin : g_no_output_array
    assign stored_q = '0;
  end

  always_comb begin
    bit_q = rd_q[bank_of(32'(x_q))];  // read in S_SELF, used in S_DECIDE
    for (int b = 0; b < UNROLL; b++) hit[b] = in_window_q[b] && rd_q[b];  // read in S_WRD, used in S_WUPD
  end

  // After a cell: the next one, or its row's cells' exit (and the rows' after the last row).
  state_e after_cell, after_cell_exit_to;
  logic [1:0] after_cell_exits;
  always_comb begin
    after_cell = last_col ? S_EXIT : S_SELF;
    after_cell_exits = last_row ? 2'd2 : 2'd1;
    after_cell_exit_to = !last_row ? S_ROW : (MERGE != 0) ? S_CFG : S_SROW;
  end

  always_ff @(posedge clk_i) begin
    if (state_q == S_WRD)
      for (int b = 0; b < UNROLL; b++) begin
        in_window_q[b] <= column_of(b, 32'(i_q)) <= 32'(i1_q);
        sq_q[b] <= squared(32'(x_q), column_of(b, 32'(i_q)), 32'(y_q), 32'(j_q));
      end
  end

  // The smallest squared distance among this iteration's occupied cells (LIMIT if none),
  // chained behind the reads.
  logic [8:0] group_min;
  always_comb begin
    group_min = 9'(LIMIT);
    for (int b = 0; b < UNROLL; b++)
      if (hit[b] && sq_q[b] < group_min) group_min = sq_q[b];
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= S_CFG;
      exit_to_q <= S_CFG;
      exits_q <= '0;
      cfg_idx_q <= 1'b0;
      {w_q, h_q, out_q} <= '0;
      {x_q, y_q, i_q, j_q, i0_q, i1_q, j1_q} <= '0;
      best_q <= '0;
    end else begin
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
        // The cell's bit is in: occupied cells write 0.0 from here; a free one starts its
        // window (this state is the first window row's loop state).
        S_DECIDE: begin
          if (bit_q) begin
            if (MERGE == 0) begin  // the 0 is stored in this state, which is also the loop's
              {x_q, y_q} <= {next_x, next_y};
              state_q <= after_cell;
              exits_q <= after_cell_exits;
              exit_to_q <= after_cell_exit_to;
            end else if (out_hs) state_q <= S_CLOOP;
          end else begin
            best_q <= 8'(LIMIT);
            j_q <= lo(y_q);
            j1_q <= hi(y_q, h_q);
            i_q <= lo(x_q);
            i0_q <= lo(x_q);
            i1_q <= hi(x_q, w_q);
            state_q <= S_WRD;
          end
        end
        S_WROW: begin
          i_q <= i0_q;
          state_q <= S_WRD;
        end
        S_WRD: state_q <= S_WUPD;  // the bits are read while their squares are formed
        S_WUPD: begin
          if (group_min < {1'b0, best_q}) best_q <= group_min[7:0];
          if (32'(i_q) + UNROLL > 32'(i1_q)) begin  // the columns end, and with the last row the rows
            state_q <= S_EXIT;
            if (j_q == j1_q) begin
              exits_q <= 2'd2;
              exit_to_q <= (MERGE != 0) ? S_ROM : S_CLOOP;
            end else begin
              j_q <= j_q + 1;
              exits_q <= 2'd1;
              exit_to_q <= S_WROW;
            end
          end else begin
            i_q <= i_q + SIDE_LOG2'(UNROLL);
            state_q <= S_WRD;
          end
        end
        S_ROM: begin
          out_q <= (best_q < 8'(LIMIT)) ? sqrt_rom(best_q[6:0]) : MAX_DIST_F;
          state_q <= S_OUT;
        end
        S_OUT: if (out_hs) state_q <= S_CLOOP;
        S_CLOOP: begin
          {x_q, y_q} <= {next_x, next_y};
          state_q <= after_cell;
          exits_q <= after_cell_exits;
          exit_to_q <= after_cell_exit_to;
        end
        S_SROW: state_q <= S_SRD;
        S_SRD: state_q <= S_SROM;  // the array's read port
        S_SROM: begin
          out_q <= sqrt_rom(stored_q);  // MAX_DIST_F for LIMIT
          state_q <= S_SOUT;
        end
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
    end
  end

  logic unused;
  assign unused = s_axis_tlast_i;
endmodule
