// The cell of a coordinate, as Algorithms 1 and 2 compute it (included by og_kernel and
// pf_kernel after fp32.svh): index = fptosi((v / extent + 0.5) * grid_f), valid when the
// scaled value is >= 0, not NaN, and the index is below the grid size. Returns
// {valid, index}. The kernels evaluate it only in the cycle that latches its result,
// L_CHAIN cycles after its operands settle (hls/schedule.h coord_chain).
function automatic logic [32:0] cell_coord(input logic [31:0] v, input logic [31:0] extent,
                                           input logic [31:0] grid_f, input logic [31:0] grid);
  logic [31:0] u, i;
  u = fp_mul(fp_add(fp_div(v, extent), 32'h3f00_0000), grid_f);
  i = fp_to_int(u);
  cell_coord = {!fp_lt(u, 32'b0) && !fp_is_nan(u) && ($signed(i) < $signed(grid)), i};
endfunction
