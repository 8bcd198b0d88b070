// The cell of a coordinate, as Algorithms 1 and 2 compute it (included by og_kernel and
// pf_kernel after fp32.svh): index = fptosi((v / extent + 0.5) * grid_f), valid when the
// scaled value is >= 0, not NaN, and the index is below the grid size. Takes the
// quotient v / extent, from a multi-cycle divider (fp32_div_iter) in the sequential
// builds and from fp_div in the pipelined ones. Returns {valid, index}. The kernels
// evaluate it only in the cycle that latches its result, L_CHAIN cycles after its
// operands settle (hls/schedule.h coord_chain).
function automatic logic [32:0] cell_coord(input logic [31:0] v_over_extent,
                                           input logic [31:0] grid_f, input logic [31:0] grid);
  logic [31:0] u, i;
  u = fp_mul(fp_add(v_over_extent, 32'h3f00_0000), grid_f);
  i = fp_to_int(u);
  cell_coord = {!fp_lt(u, 32'b0) && !fp_is_nan(u) && ($signed(i) < $signed(grid)), i};
endfunction

// The same cell in Q16.16 (hls/kernels.cpp Fixed16::coord): q = (v << 16) / extent, the
// quotient kept to 32 bits as ap_fixed<32,16> keeps it; u = (q + 0.5) * grid; index =
// u >> 16, valid when u >= 0 and the index is below the grid size. Takes the 48-bit
// quotient from coord_div.
function automatic logic [32:0] cell_coord_fx(input logic [47:0] quotient, input logic [31:0] grid);
  logic signed [47:0] i;
  logic signed [31:0] q;
  logic signed [63:0] u;
  q = 32'(quotient);
  u = (64'(q) + 64'sd32768) * 64'($signed({1'b0, grid}));
  i = 48'(u >>> 16);
  cell_coord_fx = {(u >= 0) && (i < 48'($signed({1'b0, grid}))), 32'(i)};
endfunction
