# The occupancy grid of Cabanes et al. 2019 (Algorithm 1): hls/kernels.cpp occupancy_grid()
# as RTL, float32 or Q16.16, its loops as HLS schedules them or pipelined.
kernel: og
description: occupancy grid (segmentation), float32 or Q16.16, loops sequential or pipelined
top: og_kernel
sources: [../../rtl/og_kernel.sv]
clock: clk_i
reset: {name: rst_ni, active: low}
completion: idle
idle_signal: idle_o
ports:
  - {name: s_axis, role: input, width: 32, tlast: true}
  - {name: m_axis, role: output, width: 32, tlast: true}
variants:
  og: {resources: [xc7]}
  og_fx: {params: {FIXED: 1}, resources: [xc7]}
  og_pl: {params: {PIPELINE: 1}, resources: [xc7]}
golden:
  sources: [golden.cpp]
  input_generator: true
options:                      # offload.options, the input generator's
  grid:
    type: integer
    min: 1
    max: 128                  # the kernel's arrays: 2^GRID_LOG2 cells a side (hls::kMaxGridSide)
    default: 32
    description: cells a side of the grid the generated configuration asks for
