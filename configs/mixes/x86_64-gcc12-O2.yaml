# Measured by scripts/measure-mixes.sh from the compiled sw/; do not edit. Per loop body
# (sw/ops.h), the instructions one iteration executes, by class, and the calls out
# it makes by callee (their instructions are in the classes). fit: the probe's
# workloads for its group and the largest residual, in instructions.
mixes: x86_64-gcc12-O2
origin:
  how: measured
  target: "x86_64-linux-gnu, Debian's defaults (x86-64 baseline, SSE2), for the desktop"
  compiler: "g++ (Debian 12.2.0-14+deb12u1) 12.2.0"
  flags: "-O2 -std=c++17 -ffp-contract=off -static"
  emulator: "qemu-x86_64 version 7.2.22 (Debian 1:7.2+dfsg-7+deb12u18+b3)"
  tool: "measure/mix_plugin.c (QEMU TCG plugin), measure/mix_probe.cpp, measure/mix_fit.cpp"
  sources_xxh3: 45d58b6209843dd0f784e3ac8dc0e562
loops:
  box.box:
    per_iteration: {branch: 3.784, fadd: 2, fmul: 2, fcmp: 4.562, fcvt: 1.011, fmov: 8.701}
    fit: {workloads: 12, max_error_pct: 4.44}
  box.call:
    per_iteration: {fadd: 2, fmul: 2, fdiv: 2, fcvt: 15.958, simd: 19.183, other: 2}
    calls: {".isra.0]": 3.781, "__free": 10.115, "__libc_malloc": 10.115, "__memcpy_avx_unaligned_erms": 11.636, "_int_free": 10.115, "_int_malloc": 2.387, "alloc_perturb": 1.986, "operator delete": 20.231, "operator new": 10.115, "std::vector::_M_realloc_insert": 10.115, "sw::native_box_slicing": 1, "systrim.constprop.0": 0.167, "unlink_chunk.constprop.0": 1.549}
    fit: {workloads: 12, max_error_pct: 4.44}
  box.hit:
    per_iteration: {int_alu: 73.212, branch: 38.889, fcmp: 5.022, fmov: 39.352, simd: 3.845}
    calls: {".isra.0]": 0.101}
    fit: {workloads: 12, max_error_pct: 4.44}
  box.point:
    per_iteration: {int_alu: 13.008, branch: 2.007, fadd: 2, fcmp: 3.004, fmov: 7.007}
    fit: {workloads: 12, max_error_pct: 4.44}
  dma.poll:
    per_iteration: {int_alu: 21.022, branch: 16.007, fmov: 5}
    calls: {"::ProbeRegisters::account": 1, "::ProbeRegisters::read32": 1}
    fit: {workloads: 5, max_error_pct: 2.46, uncharged_per_region: 70.681}
  edt.bounded.call:
    per_iteration: {branch: 113.985, fcvt: 1, fmov: 201.19, simd: 52.196, other: 1}
    calls: {"__free": 1, "__libc_malloc": 1, "__memset_avx2_unaligned_erms": 1, "_int_free": 1, "_int_malloc": 0.662, "alloc_perturb": 0.182, "operator delete": 2, "operator new": 1, "sw::::empty_like": 1, "sw::edt_bounded": 1, "unlink_chunk.constprop.0": 0.234}
    fit: {workloads: 18, max_error_pct: 0.48}
  edt.bounded.cell:
    per_iteration: {int_alu: 13.503, branch: 3.307, fadd: 1, fmov: 0.743, simd: 0.001}
    fit: {workloads: 18, max_error_pct: 0.48}
  edt.bounded.free:
    per_iteration: {int_alu: 17.755, branch: 0.532, fmov: 8.341, other: 1}
    fit: {workloads: 18, max_error_pct: 0.48}
  edt.bounded.hit:
    per_iteration: {int_alu: 2.992, branch: 1, fmul: 1, fcmp: 1, fcvt: 1, fmov: 2.003}
    fit: {workloads: 18, max_error_pct: 0.48}
  edt.bounded.pair:
    per_iteration: {int_alu: 4.986, branch: 1.999}
    fit: {workloads: 18, max_error_pct: 0.48}
  edt.bounded.root:
    per_iteration: {branch: 1.991, fsqrt: 1, fcmp: 1, fmov: 0.975}
    fit: {workloads: 18, max_error_pct: 0.48}
  edt.bounded.row:
    per_iteration: {int_alu: 8.386, branch: 3.031, fmov: 1.004}
    fit: {workloads: 18, max_error_pct: 0.48}
  edt.exact.call:
    per_iteration: {fmov: 67.422, simd: 155.14}
    calls: {"__free": 4, "__libc_malloc": 4, "__memset_avx2_unaligned_erms": 4, "_int_free": 4, "_int_malloc": 2.97, "alloc_perturb": 2.048, "operator delete": 8, "operator new": 4, "sw::::empty_like": 1, "sw::edt_exact": 1}
    fit: {workloads: 9, max_error_pct: 20.92}
  edt.exact.cell:
    per_iteration: {int_alu: 58.345, branch: 14.924, fadd: 1, fsqrt: 0.975, fcmp: 1.95, fcvt: 0.975, fmov: 19.119}
    fit: {workloads: 9, max_error_pct: 20.92}
  edt.exact.column:
    per_iteration: {branch: 1.731, simd: 0.105}
    fit: {workloads: 9, max_error_pct: 20.92}
  edt.exact.none:
    per_iteration: {fmov: 0.077}
    fit: {workloads: 9, max_error_pct: 20.92}
  edt.exact.pop:
    per_iteration: {int_alu: 10.376, branch: 2.481, fsqrt: 0.083, fcmp: 0.166, fcvt: 0.083, fmov: 4.368}
    fit: {workloads: 9, max_error_pct: 20.92}
  edt.exact.push:
    per_iteration: {int_alu: 1.742, fmov: 2.3, simd: 0.001}
    fit: {workloads: 9, max_error_pct: 20.92}
  edt.exact.reset:
    per_iteration: {}
    fit: {workloads: 9, max_error_pct: 20.92}
  edt.exact.row:
    per_iteration: {branch: 3.19, simd: 0.29}
    fit: {workloads: 9, max_error_pct: 20.92}
  edt.naive.call:
    per_iteration: {int_alu: 786.309, branch: 26.407, fmov: 55.119, simd: 51.691}
    calls: {"__free": 1, "__libc_malloc": 1, "__memset_avx2_unaligned_erms": 1, "_int_free": 1, "_int_malloc": 0.804, "alloc_perturb": 0.415, "operator delete": 2, "operator new": 1, "sw::::empty_like": 1, "sw::edt_naive": 1}
    fit: {workloads: 9, max_error_pct: 0.85}
  edt.naive.cell:
    per_iteration: {int_alu: 2.488, branch: 3.517, fadd: 1, fsqrt: 0.022, fcmp: 0.045, fcvt: 0.022, fmov: 0.846}
    fit: {workloads: 9, max_error_pct: 0.85}
  edt.naive.free:
    per_iteration: {branch: 3.03, fsqrt: 0.824, fcmp: 1.647, fcvt: 0.824, fmov: 7.623}
    fit: {workloads: 9, max_error_pct: 0.85}
  edt.naive.hit:
    per_iteration: {int_alu: 4.008, fmov: 0.998}
    fit: {workloads: 9, max_error_pct: 0.85}
  edt.naive.pair:
    per_iteration: {int_alu: 4.016, branch: 1.999}
    fit: {workloads: 9, max_error_pct: 0.85}
  edt.naive.row:
    per_iteration: {int_alu: 8.254, branch: 1.02, fsqrt: 0.004, fcmp: 0.009, fcvt: 0.004, fmov: 0.991}
    fit: {workloads: 9, max_error_pct: 0.85}
  edt_offload.pack.cell:
    per_iteration: {int_alu: 4, branch: 1}
    fit: {workloads: 5, max_error_pct: 0, uncharged_per_region: 22}
  edt_offload.unpack.cell:
    per_iteration: {int_alu: 8.252}
    fit: {workloads: 5, max_error_pct: 306.33, uncharged_per_region: -1764.034}
  esp32.copy_byte:
    per_iteration: {}
    fit: {workloads: 7, max_error_pct: 56.3, uncharged_per_region: 0}
  esp32.digit:
    per_iteration: {fadd: 1.012, fmul: 1.013, fcvt: 1.013}
    fit: {workloads: 7, max_error_pct: 56.3}
  esp32.scan_byte:
    per_iteration: {int_alu: 16.375, branch: 2.934, fmov: 3.797}
    fit: {workloads: 7, max_error_pct: 56.3}
  esp32.value_done:
    per_iteration: {branch: 12.101, fmul: 1.886, fdiv: 1, fmov: 8.428, simd: 2.502, other: 0.007}
    calls: {"__memcpy_avx_unaligned_erms": 0.07, "operator delete": 0.06}
    fit: {workloads: 7, max_error_pct: 56.3}
  fifo.word:
    per_iteration: {int_alu: 8.545, branch: 6.03, fmov: 3.029, simd: 0.008}
    calls: {"::ProbeRegisters::read32": 0.5, "::ProbeRegisters::write32": 0.5}
    fit: {workloads: 5, max_error_pct: 49.65, uncharged_per_region: 631.281}
  seg.filter.keep:
    per_iteration: {int_alu: 5.76, branch: 2.001, fmov: 2.234}
    fit: {workloads: 12, max_error_pct: 0.15}
  seg.filter.point:
    per_iteration: {}
    fit: {workloads: 12, max_error_pct: 0.15, folded: true}
  seg.grid.call:
    per_iteration: {int_alu: 117.363, branch: 58.671, fmov: 64.44, simd: 75.89, other: 0.23}
    calls: {"__free": 2.122, "__libc_malloc": 2.122, "__memcpy_avx_unaligned_erms": 1.662, "__memset_avx2_unaligned_erms": 0.23, "_int_free": 2.122, "operator delete": 4.243, "operator new": 2.122, "std::vector::_M_realloc_insert": 1.892, "sw::native_segmentation": 0.23}
    fit: {workloads: 12, max_error_pct: 0.15}
  seg.grid.cell:
    per_iteration: {int_alu: 8.82, branch: 3.446, fcvt: 1, fmov: 9.4, simd: 0.142, other: 0.001}
    fit: {workloads: 12, max_error_pct: 0.15}
  seg.grid.full:
    per_iteration: {int_alu: 7.327, branch: 3.309, fadd: 1, fdiv: 1, fcmp: 1, fcvt: 1, fmov: 5.127, simd: 0.033}
    fit: {workloads: 12, max_error_pct: 0.15}
  seg.grid.hit:
    per_iteration: {int_alu: 14.379, branch: 7.118, fadd: 4, fmul: 2, fdiv: 2, fcmp: 2, fcvt: 4, fmov: 15.744, simd: 0.211}
    fit: {workloads: 12, max_error_pct: 0.15}
  seg.grid.point:
    per_iteration: {int_alu: 3.993, branch: 3.996, fadd: 1, fmul: 1, fdiv: 1, fcmp: 1, fcvt: 1, fmov: 0.997}
    fit: {workloads: 12, max_error_pct: 0.15}
  seg.grid.xhit:
    per_iteration: {int_alu: 3.01, branch: 3.01, fadd: 1, fmul: 1, fdiv: 1, fcmp: 1, fcvt: 2, fmov: 1.986}
    fit: {workloads: 12, max_error_pct: 0.15}
  slam.grid.call:
    per_iteration: {int_alu: 215.668, branch: 280.148, fadd_d: 4, fmul_d: 1, fdiv_d: 2, fmov: 281.443, simd: 116.658, other: 1}
    calls: {"__free": 2, "__libc_malloc": 2, "__llround": 2, "__memset_avx2_unaligned_erms": 2, "_int_free": 1.938, "_int_malloc": 2, "alloc_perturb": 0.555, "operator delete": 4, "operator new": 2, "std::_Function_handler::_M_invoke": 1, "sw::Slam::occupancy_grid": 1, "systrim.constprop.0": 0.125, "unlink_chunk.constprop.0": 1.772}
    fit: {workloads: 16, max_error_pct: 1.93}
  slam.grid.cell:
    per_iteration: {int_alu: 12.003, branch: 1, fmul: 1, fcvt: 1, fmov: 5}
    fit: {workloads: 16, max_error_pct: 1.93}
  slam.grid.point:
    per_iteration: {int_alu: 48.075, branch: 12.006, fadd_d: 6, fdiv_d: 2, fmov: 18.01, simd: 0.001}
    calls: {"__llround": 2}
    fit: {workloads: 16, max_error_pct: 1.93}
  slam.key.add:
    per_iteration: {branch: 1.922, fadd_d: 2.001, fmul_d: 3.003, fmov: 37.96, simd: 12.971}
    calls: {"Eigen::internal::dense_assignment_loop::run": 1, "Eigen::internal::transform_right_product_impl::run": 1}
    fit: {workloads: 8, max_error_pct: 29.56}
  slam.key.call:
    per_iteration: {int_alu: 1262.993, branch: 420.089, fadd_d: 5.849, fmul_d: 16.396, fcmp: 1, fmov: 819.516, simd: 45.758}
    calls: {".isra.0]": 1, "__free": 0.25, "__libc_malloc": 0.25, "__sincos_fma": 1, "_int_free": 0.25, "_int_malloc": 0.25, "operator delete": 0.5, "operator new": 0.25, "std::vector::_M_realloc_insert": 0.25, "sw::Slam::add_key_scan": 1, "sw::isometry": 1, "unlink_chunk.constprop.0": 0.375}
    fit: {workloads: 8, max_error_pct: 29.56}
  slam.key.point:
    per_iteration: {int_alu: 12.447, branch: 5.234, fcmp: 1, fmov: 9.414, simd: 0.014}
    fit: {workloads: 8, max_error_pct: 29.56}
  slam.local.call:
    per_iteration: {int_alu: 643.268, branch: 290.683, fadd_d: 5.795, fmul_d: 16.178, simd: 396.576, other: 1}
    calls: {".isra.0]": 1, "__free": 9.313, "__libc_malloc": 9.313, "__sincos_fma": 1, "_int_free": 9.313, "_int_malloc": 2.313, "alloc_perturb": 0.324, "operator delete": 18.626, "operator new": 9.313, "std::vector::_M_realloc_insert": 9.313, "sw::Slam::extract_local_map": 1, "sw::isometry": 1, "systrim.constprop.0": 0.125, "unlink_chunk.constprop.0": 3.338}
    fit: {workloads: 8, max_error_pct: 3.25}
  slam.local.keep:
    per_iteration: {int_alu: 4.82, branch: 2.549, fcmp: 0.655, fmov: 6.957, simd: 0.021}
    fit: {workloads: 8, max_error_pct: 3.25}
  slam.local.map:
    per_iteration: {int_alu: 2.887, branch: 4.506, fmul_d: 0.001, fcmp: 3.137, fmov: 4.23, simd: 0.024}
    fit: {workloads: 8, max_error_pct: 3.25}
  slam.local.scan:
    per_iteration: {int_alu: 14.183, branch: 7.841, fadd_d: 2, fmul_d: 2.999, fcmp: 0.502, fmov: 52.064, simd: 15.076}
    calls: {"Eigen::internal::dense_assignment_loop::run": 1, "Eigen::internal::transform_right_product_impl::run": 1}
    fit: {workloads: 8, max_error_pct: 3.25}
  slam.match.better:
    per_iteration: {branch: 155.818, fadd_d: 0.828, fmul_d: 3.336, fdiv_d: 0.026, fcvt: 0.012, fmov: 34.872}
    calls: {"__memcpy_avx_unaligned_erms": 0.468, "alloc_perturb": 0.055, "std::vector::operator=": 0.468}
    fit: {workloads: 24, max_error_pct: 0.12}
  slam.match.call:
    per_iteration: {int_alu: 3588.683, branch: 892.802, fadd_d: 9.31, fmul_d: 46.533, fdiv_d: 0.93, fcmp: 1, fcvt: 1.127, fmov: 5516.361, simd: 1668.472}
    calls: {".isra.0]": 87.765, "__free": 2, "__libc_malloc": 1.994, "_int_free": 2, "_int_malloc": 2.195, "operator delete": 4, "operator new": 1.994, "std::vector::reserve": 2, "sw::Slam::fast_match": 1, "unlink_chunk.constprop.0": 2.741}
    fit: {workloads: 24, max_error_pct: 0.12}
  slam.match.copy:
    per_iteration: {int_alu: 1.42, branch: 0.595, fadd_d: 0.001, fmul_d: 0.003, fmov: 0.043}
    fit: {workloads: 24, max_error_pct: 0.12}
  slam.match.inside:
    per_iteration: {int_alu: 8.804, branch: 1.795, fmov: 4.987, simd: 0.033}
    fit: {workloads: 24, max_error_pct: 0.12}
  slam.match.iter:
    per_iteration: {fadd_d: 54.893, fmul_d: 42.538, fcmp: 30}
    calls: {"__libc_malloc": 0.064, "__sincos_fma": 3, "operator new": 0.064}
    fit: {workloads: 24, max_error_pct: 0.12}
  slam.match.point:
    per_iteration: {int_alu: 46.213, branch: 14.226, fadd_d: 1, fcvt: 1, fmov: 23.07, simd: 4.029}
    calls: {"__llround": 2}
    fit: {workloads: 24, max_error_pct: 0.12}
  slam.scan.beam:
    per_iteration: {int_alu: 4.044, branch: 1.958, fcmp: 1, fcvt: 1, fmov: 1.947}
    fit: {workloads: 8, max_error_pct: 0.07}
  slam.scan.call:
    per_iteration: {int_alu: 208.566, branch: 142.077, fadd_d: 1, fmov: 148.886, simd: 61.753}
    calls: {"__free": 1, "__libc_malloc": 1, "_int_free": 1, "_int_malloc": 1, "operator delete": 2, "operator new": 1, "std::vector::reserve": 1, "sw::Slam::read_scan": 1, "unlink_chunk.constprop.0": 2}
    fit: {workloads: 8, max_error_pct: 0.07}
  slam.scan.point:
    per_iteration: {int_alu: 5.984, branch: 4.033, fcmp: 1, fmov: 13.036, simd: 13}
    calls: {".isra.0]": 1}
    fit: {workloads: 8, max_error_pct: 0.07}
  xillybus.kept_point_q16:
    per_iteration: {branch: 9.54, fmul_d: 2.982, fcvt: 5.946, fmov: 8.119, simd: 0.542}
    calls: {"sw::::qval": 3}
    fit: {workloads: 7, max_error_pct: 0.23, uncharged_per_region: 4725.532}
  xillybus.pack.chunk:
    per_iteration: {int_alu: 23.384, branch: 10.917, fmul_d: 0.001, fcvt: 0.002, fmov: 23.164}
    calls: {"::ProbeFiles::account": 2, "::ProbeFiles::write": 1}
    fit: {workloads: 7, max_error_pct: 0.23}
  xillybus.pack.point:
    per_iteration: {int_alu: 20.056, branch: 12.494, fmov: 21.761, simd: 0.34}
    calls: {"sw::::fbits": 3.005, "sw::::fval": 1.064}
    fit: {workloads: 7, max_error_pct: 0.23}
  xillybus.pack.point_q16:
    per_iteration: {int_alu: 28.736, branch: 27.87, fmul_d: 3.007, fcmp: 9.011, fcvt: 9.02, fmov: 19.766, simd: 0.036}
    calls: {"__nearbyint_sse41": 3.004, "sw::::qbits": 3.004}
    fit: {workloads: 7, max_error_pct: 0.23}
  xillybus.unpack.chunk:
    per_iteration: {int_alu: 16.652, branch: 33.413, fmov: 49.575, simd: 18.871}
    calls: {"::ProbeFiles::account": 2, "::ProbeFiles::read": 1, "__memcpy_avx_unaligned_erms": 2.012, "sw::::append_words": 1, "sw::::fval": 0.598}
    fit: {workloads: 7, max_error_pct: 0.23}
  xillybus.unpack.word:
    per_iteration: {int_alu: 7.211, branch: 0.045, fmov: 5.045}
    fit: {workloads: 7, max_error_pct: 0.23}
