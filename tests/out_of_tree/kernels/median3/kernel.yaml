# A kernel of a user's own, kept outside the repository (tests/out_of_tree.sh copies this
# folder to a temporary one and builds it with -DCOSIM_KERNEL_DIRS).
kernel: median3
description: 3-point running median over signed 32-bit samples
top: median3_kernel
sources: [median3_kernel.sv]
clock: clk_i
reset: {name: rst_ni, active: low}
completion: idle
ports:
  - {name: s_axis, role: input, width: 32, tlast: true}
  - {name: m_axis, role: output, width: 32, tlast: true}
variants:
  median3: {params: {}}
golden:
  sources: [golden.cpp]
  input_generator: true
