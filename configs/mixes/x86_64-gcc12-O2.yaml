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
  sources_xxh3: e8facf1837d0d7d1cbfc7103039fdcf3
loops:
  box.box:
    per_iteration: {branch: 3.786, load: 1.773, fadd: 2, fmul: 2, fcmp: 4.562, fcvt: 1.011, fmov: 0.66, other: 0.657}
    fit: {workloads: 12, max_error_pct: 4.36}
  box.call:
    per_iteration: {fadd: 2, fmul: 2, fdiv: 2, fcvt: 15.958}
    calls: {".isra.0]": 3.781, "__free": 10.115, "__libc_malloc": 10.115, "__memcpy_avx_unaligned_erms": 11.636, "_int_free": 10.115, "_int_malloc": 2.387, "alloc_perturb": 1.986, "operator delete": 20.231, "operator new": 10.115, "std::vector::_M_realloc_insert": 10.115, "sw::native_box_slicing": 1, "systrim.constprop.0": 0.167, "unlink_chunk.constprop.0": 1.549}
    fit: {workloads: 12, max_error_pct: 4.36}
  box.hit:
    per_iteration: {int_alu: 69.285, branch: 38.888, load: 35.896, store: 15.889, fcmp: 5.022, fmov: 3.811, simd: 2.761, other: 2.899}
    calls: {".isra.0]": 0.101}
    fit: {workloads: 12, max_error_pct: 4.36}
  box.point:
    per_iteration: {int_alu: 13.005, int_mul: 1, branch: 2.007, load: 9.015, store: 1.005, fadd: 2, fcmp: 3.004}
    fit: {workloads: 12, max_error_pct: 4.36}
  dma.poll:
    per_iteration: {int_alu: 18.014, branch: 16.007, load: 11, store: 3.007}
    calls: {"::ProbeRegisters::account": 1, "::ProbeRegisters::read32": 1}
    fit: {workloads: 5, max_error_pct: 2.19, uncharged_per_region: 78.681}
  edt.bounded.call:
    per_iteration: {int_alu: 421.877, int_mul: 21.16, branch: 113.985, load: 162.595, fcvt: 1, fmov: 7.954, simd: 0.471, other: 6.291}
    calls: {"__free": 1, "__libc_malloc": 1, "__memset_avx2_unaligned_erms": 1, "_int_free": 1, "_int_malloc": 0.662, "alloc_perturb": 0.182, "operator delete": 2, "operator new": 1, "sw::::empty_like": 1, "sw::edt_bounded": 1, "unlink_chunk.constprop.0": 0.234}
    fit: {workloads: 18, max_error_pct: 0.87}
  edt.bounded.cell:
    per_iteration: {int_alu: 7.656, branch: 3.307, load: 2.419, store: 4.95, fadd: 1, fmov: 0.033}
    fit: {workloads: 18, max_error_pct: 0.87}
  edt.bounded.free:
    per_iteration: {int_alu: 15.01, branch: 0.532, load: 7.16, store: 4.145, fmov: 0.965, other: 1}
    fit: {workloads: 18, max_error_pct: 0.87}
  edt.bounded.hit:
    per_iteration: {int_alu: 1.995, int_mul: 1, branch: 1, fmul: 1, fcmp: 1, fcvt: 1, fmov: 2}
    fit: {workloads: 18, max_error_pct: 0.87}
  edt.bounded.pair:
    per_iteration: {int_alu: 3.99, branch: 1.999, load: 1.997}
    fit: {workloads: 18, max_error_pct: 0.87}
  edt.bounded.root:
    per_iteration: {branch: 1.991, fsqrt: 1, fcmp: 1, fmov: 0.999}
    fit: {workloads: 18, max_error_pct: 0.87}
  edt.bounded.row:
    per_iteration: {int_alu: 8.273, int_mul: 1.001, branch: 3.031, load: 0.088, store: 0.003}
    fit: {workloads: 18, max_error_pct: 0.87}
  edt.exact.call:
    per_iteration: {load: 120.653, other: 24.124}
    calls: {"__free": 4, "__libc_malloc": 4, "__memset_avx2_unaligned_erms": 4, "_int_free": 4, "_int_malloc": 2.97, "alloc_perturb": 2.048, "operator delete": 8, "operator new": 4, "sw::::empty_like": 1, "sw::edt_exact": 1}
    fit: {workloads: 9, max_error_pct: 21.7}
  edt.exact.cell:
    per_iteration: {int_alu: 42.764, int_mul: 8.64, int_div: 0.946, branch: 14.924, load: 14.937, store: 14.153, fadd: 1, fsqrt: 0.975, fcmp: 1.95, fcvt: 0.975, fmov: 0.822, other: 0.004}
    fit: {workloads: 9, max_error_pct: 21.7}
  edt.exact.column:
    per_iteration: {branch: 1.731, simd: 0.026, other: 0.87}
    fit: {workloads: 9, max_error_pct: 21.7}
  edt.exact.none:
    per_iteration: {load: 0.6, fmov: 0.265, simd: 0.015}
    fit: {workloads: 9, max_error_pct: 21.7}
  edt.exact.pop:
    per_iteration: {int_alu: 4.985, int_mul: 3.265, branch: 2.481, load: 2.911, store: 2.21, fsqrt: 0.083, fcmp: 0.166, fcvt: 0.083, fmov: 0.53}
    fit: {workloads: 9, max_error_pct: 21.7}
  edt.exact.push:
    per_iteration: {int_alu: 3.319, int_div: 0.022, load: 0.055, store: 1.485, simd: 0.001, other: 0.002}
    fit: {workloads: 9, max_error_pct: 21.7}
  edt.exact.reset:
    per_iteration: {fmov: 6.637, other: 0.025}
    fit: {workloads: 9, max_error_pct: 21.7}
  edt.exact.row:
    per_iteration: {branch: 3.19, simd: 0.109, other: 0.857}
    fit: {workloads: 9, max_error_pct: 21.7}
  edt.naive.call:
    per_iteration: {int_alu: 140.533, branch: 26.407, load: 91.711, store: 70.175, other: 5.869}
    calls: {"__free": 1, "__libc_malloc": 1, "__memset_avx2_unaligned_erms": 1, "_int_free": 1, "_int_malloc": 0.804, "alloc_perturb": 0.415, "operator delete": 2, "operator new": 1, "sw::::empty_like": 1, "sw::edt_naive": 1}
    fit: {workloads: 9, max_error_pct: 1.04}
  edt.naive.cell:
    per_iteration: {int_alu: 7.022, branch: 3.517, load: 2.28, fadd: 1, fsqrt: 0.022, fcmp: 0.045, fcvt: 0.022, other: 0.008}
    fit: {workloads: 9, max_error_pct: 1.04}
  edt.naive.free:
    per_iteration: {int_alu: 4.598, branch: 3.03, load: 3.816, fsqrt: 0.824, fcmp: 1.647, fcvt: 0.824, fmov: 1.976, other: 0.997}
    fit: {workloads: 9, max_error_pct: 1.04}
  edt.naive.hit:
    per_iteration: {int_alu: 3.999, int_mul: 1}
    fit: {workloads: 9, max_error_pct: 1.04}
  edt.naive.pair:
    per_iteration: {int_alu: 3.998, branch: 1.999, load: 0.999, store: 0.011}
    fit: {workloads: 9, max_error_pct: 1.04}
  edt.naive.row:
    per_iteration: {int_alu: 7.041, int_mul: 1, branch: 1.02, load: 0.025, fsqrt: 0.004, fcmp: 0.009, fcvt: 0.004, fmov: 0.004, other: 1}
    fit: {workloads: 9, max_error_pct: 1.04}
  edt_offload.pack.cell:
    per_iteration: {int_alu: 2, branch: 1, load: 1, store: 1}
    fit: {workloads: 5, max_error_pct: 0, uncharged_per_region: 25}
  edt_offload.unpack.cell:
    per_iteration: {load: 4.188, store: 8.252}
    fit: {workloads: 5, max_error_pct: 587.54, uncharged_per_region: -3657.365}
  esp32.copy_byte:
    per_iteration: {fmov: 0.26}
    fit: {workloads: 7, max_error_pct: 52, uncharged_per_region: 0}
  esp32.digit:
    per_iteration: {load: 1.222, store: 3.412, fadd: 1.012, fmul: 1.013, fcvt: 1.013, fmov: 0.437}
    fit: {workloads: 7, max_error_pct: 52}
  esp32.scan_byte:
    per_iteration: {int_alu: 9.807, branch: 2.93, load: 9.215, store: 5.067, fmov: 0.038, simd: 0.006}
    fit: {workloads: 7, max_error_pct: 52}
  esp32.value_done:
    per_iteration: {int_alu: 15.461, int_mul: 0.014, int_div: 0.003, branch: 12.146, fmul: 1.886, fdiv: 1, simd: 0.103, other: 0.258}
    calls: {"__memcpy_avx_unaligned_erms": 0.07, "operator delete": 0.06}
    fit: {workloads: 7, max_error_pct: 52}
  fifo.word:
    per_iteration: {int_alu: 7.053, branch: 6.03, load: 5.526, store: 2.512, fmov: 0.004, simd: 0.001}
    calls: {"::ProbeRegisters::read32": 0.5, "::ProbeRegisters::write32": 0.5}
    fit: {workloads: 5, max_error_pct: 44.7, uncharged_per_region: 686.18}
  rec.group.assign:
    per_iteration: {int_alu: 15.066, branch: 3.029, load: 8.037, store: 6.356, fmov: 0.003, simd: 0.001, other: 0.001}
    fit: {workloads: 6, max_error_pct: 2.5}
  rec.group.box:
    per_iteration: {int_alu: 7.913, branch: 4.842, load: 7.789, store: 2.07, fmov: 0.055, simd: 0.017, other: 0.104}
    fit: {workloads: 6, max_error_pct: 2.5}
  rec.group.call:
    per_iteration: {int_alu: 1786.655, int_mul: 3, branch: 833.7, load: 819.781, store: 132.596, fmov: 12.851, simd: 4.634, other: 52.665}
    calls: {"__free": 14.331, "__libc_malloc": 14.331, "__memcpy_avx_unaligned_erms": 10.331, "__memset_avx2_unaligned_erms": 1, "_int_free": 14.331, "_int_malloc": 2.027, "alloc_perturb": 0.667, "operator delete": 28.662, "operator new": 14.331, "std::vector::_M_default_append": 1, "std::vector::_M_realloc_insert": 12.331, "unlink_chunk.constprop.0": 1.373}
    fit: {workloads: 6, max_error_pct: 2.5}
  rec.group.slot:
    per_iteration: {int_alu: 5.987, branch: 1.993, load: 2.009, store: 6.327, other: 0.001}
    fit: {workloads: 6, max_error_pct: 2.5}
  rec.stage.box:
    per_iteration: {fadd_d: 1.251, fmul_d: 3.805, fdiv_d: 0.085, fcmp: 0.453, fcvt: 0.051, simd: 0.635}
    fit: {workloads: 15, max_error_pct: 0.35, uncharged_per_region: 1806.562}
  rec.stage.classified:
    per_iteration: {int_alu: 568.242, int_mul: 1, branch: 281.978, load: 375.679, store: 255.245, fadd_d: 48.448, fmul_d: 57.473, fdiv_d: 12.254, fsqrt_d: 3, fcmp: 20.603, fcvt: 5.587, fmov: 96.09, simd: 13.472, other: 14.991}
    calls: {".constprop.0]": 1, "Eigen::internal::direct_selfadjoint_eigenvalues::computeRoots": 1, "__atan2": 1, "__free": 6, "__ieee754_atan2_fma": 1, "__libc_malloc": 6, "__memset_avx2_unaligned_erms": 1, "__sincos_fma": 1, "_int_free": 6, "_int_malloc": 0.13, "const": 1, "operator delete": 4, "operator new": 2, "svm_predict": 1, "svm_predict_values": 1, "sw::box_features": 1, "sw::picked": 1, "unlink_chunk.constprop.0": 0.108}
    fit: {workloads: 15, max_error_pct: 0.35}
  rec.stage.coef:
    per_iteration: {int_alu: 2.056, branch: 1.125, load: 2.227, store: 0.051, fadd_d: 1.018, fmul_d: 1.006, fcmp: 0.011, fmov: 0.014, other: 0.042}
    fit: {workloads: 15, max_error_pct: 0.35}
  rec.stage.feature:
    per_iteration: {int_alu: 0.56, branch: 5.005, load: 7.034, store: 3.376, fadd_d: 4.179, fmul_d: 1.34, fdiv_d: 1.015, fcmp: 2.938, fmov: 0.883}
    fit: {workloads: 15, max_error_pct: 0.35}
  rec.stage.pair:
    per_iteration: {}
    fit: {workloads: 15, max_error_pct: 0.35, folded: true}
  rec.stage.point:
    per_iteration: {int_alu: 9.958, branch: 3.989, load: 17.178, store: 11.087, fadd_d: 14.986, fmul_d: 5.911, fcvt: 1.998, fmov: 15.064, simd: 0.019}
    fit: {workloads: 15, max_error_pct: 0.35}
  rec.stage.sv:
    per_iteration: {int_alu: 25.924, branch: 15.816, load: 24.02, store: 4.075, fadd_d: 2.011, fmul_d: 10.994, fcmp: 2.034, fmov: 10.016}
    calls: {"Kernel::k_function": 1, "__exp": 1, "__ieee754_exp_fma": 1}
    fit: {workloads: 15, max_error_pct: 0.35}
  rec.stage.sv_term:
    per_iteration: {int_alu: 5.123, branch: 4.05, load: 4.038, store: 0.02, fadd_d: 1.997, fmul_d: 0.997, fmov: 0.002, simd: 0.001}
    fit: {workloads: 15, max_error_pct: 0.35}
  seg.filter.keep:
    per_iteration: {int_alu: 3.38, branch: 1.791, load: 2.14, store: 3.862}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.filter.point:
    per_iteration: {}
    fit: {workloads: 12, max_error_pct: 0.17, folded: true}
  seg.grid.call:
    per_iteration: {int_alu: 129.389, int_mul: 2.459, int_div: 4, branch: 59.547, load: 54.744, store: 78.046, fmov: 0.487, other: 9.043}
    calls: {"__free": 2.122, "__libc_malloc": 2.122, "__memcpy_avx_unaligned_erms": 1.662, "__memset_avx2_unaligned_erms": 0.23, "_int_free": 2.122, "operator delete": 4.243, "operator new": 2.122, "std::vector::_M_realloc_insert": 1.892, "sw::native_segmentation": 0.23}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.grid.cell:
    per_iteration: {int_alu: 8.859, int_mul: 0.001, int_div: 1, branch: 3.429, load: 5.359, store: 0.177, fcvt: 1, fmov: 2.003, other: 1.014}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.grid.full:
    per_iteration: {int_alu: 8.983, branch: 3.284, load: 5.342, store: 1.302, fadd: 1, fdiv: 1, fcmp: 1, fcvt: 1, fmov: 1.028, other: 0.012}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.grid.hit:
    per_iteration: {int_alu: 13.779, int_mul: 1.001, branch: 7.253, load: 15.738, fadd: 4, fmul: 2, fdiv: 2, fcmp: 2, fcvt: 4, fmov: 6.024, simd: 0.002, other: 0.024}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.grid.point:
    per_iteration: {int_alu: 3.993, branch: 3.997, load: 0.997, fadd: 1, fmul: 1, fdiv: 1, fcmp: 1, fcvt: 1}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.grid.xhit:
    per_iteration: {int_alu: 1.993, branch: 3.003, load: 2.982, fadd: 1, fmul: 1, fdiv: 1, fcmp: 1, fcvt: 2, fmov: 0.999}
    fit: {workloads: 12, max_error_pct: 0.17}
  slam.grid.call:
    per_iteration: {int_alu: 571.897, int_mul: 3, branch: 278.378, load: 240.423, fadd_d: 4, fmul_d: 1, fdiv_d: 2, fmov: 29.882, simd: 6.685, other: 12.601}
    calls: {"__free": 2, "__libc_malloc": 2, "__llround": 2, "__memset_avx2_unaligned_erms": 2, "_int_free": 1.938, "_int_malloc": 2, "alloc_perturb": 0.555, "operator delete": 4, "operator new": 2, "std::_Function_handler::_M_invoke": 1, "sw::Slam::occupancy_grid": 1, "unlink_chunk.constprop.0": 1.772}
    fit: {workloads: 16, max_error_pct: 2.13}
  slam.grid.cell:
    per_iteration: {int_alu: 9, int_mul: 1, branch: 1, store: 6.002, fmul: 1, fcvt: 1, fmov: 1}
    fit: {workloads: 16, max_error_pct: 2.13}
  slam.grid.point:
    per_iteration: {int_alu: 50.011, int_mul: 3, branch: 12.006, load: 11.007, store: 3.036, fadd_d: 6, fdiv_d: 2, fmov: 8.002, simd: 0.001}
    calls: {"__llround": 2}
    fit: {workloads: 16, max_error_pct: 2.13}
  slam.key.add:
    per_iteration: {int_alu: 2.84, branch: 1.922, load: 26.933, store: 12.976, fadd_d: 2.001, fmul_d: 3.003, fcmp: 0.001, fmov: 7.003, simd: 6.999}
    calls: {"Eigen::internal::dense_assignment_loop::run": 1, "Eigen::internal::transform_right_product_impl::run": 1}
    fit: {workloads: 8, max_error_pct: 27.91}
  slam.key.call:
    per_iteration: {int_alu: 1211.435, branch: 420.089, load: 450.948, store: 414.154, fadd_d: 5.849, fmul_d: 16.396, fcmp: 1.881, fmov: 11.971, simd: 2.946, other: 2.25}
    calls: {".isra.0]": 1, "__free": 0.25, "__libc_malloc": 0.25, "__sincos_fma": 1, "_int_free": 0.25, "_int_malloc": 0.25, "operator delete": 0.5, "operator new": 0.25, "std::vector::_M_realloc_insert": 0.25, "sw::Slam::add_key_scan": 1, "sw::isometry": 1, "unlink_chunk.constprop.0": 0.375}
    fit: {workloads: 8, max_error_pct: 27.91}
  slam.key.point:
    per_iteration: {int_alu: 13.67, branch: 5.234, load: 7.228, store: 3.206, fcmp: 1, simd: 0.001}
    fit: {workloads: 8, max_error_pct: 27.91}
  slam.local.call:
    per_iteration: {int_alu: 800.925, branch: 290.683, load: 373.978, store: 216.518, fadd_d: 5.795, fmul_d: 16.178, simd: 8.98, other: 42.172}
    calls: {".isra.0]": 1, "__free": 9.313, "__libc_malloc": 9.313, "__sincos_fma": 1, "_int_free": 9.313, "_int_malloc": 2.313, "alloc_perturb": 0.324, "operator delete": 18.626, "operator new": 9.313, "std::vector::_M_realloc_insert": 9.313, "sw::Slam::extract_local_map": 1, "sw::isometry": 1, "systrim.constprop.0": 0.125, "unlink_chunk.constprop.0": 3.338}
    fit: {workloads: 8, max_error_pct: 2.9}
  slam.local.keep:
    per_iteration: {int_alu: 4.843, branch: 2.549, load: 4.043, store: 2.92, fcmp: 0.655, fmov: 1.109, simd: 0.002, other: 0.002}
    fit: {workloads: 8, max_error_pct: 2.9}
  slam.local.map:
    per_iteration: {int_alu: 2.898, branch: 4.506, load: 4.933, store: 0.304, fmul_d: 0.001, fcmp: 3.138, fmov: 0.853, simd: 0.002, other: 0.002}
    fit: {workloads: 8, max_error_pct: 2.9}
  slam.local.scan:
    per_iteration: {int_alu: 19.222, branch: 7.841, load: 32.82, store: 19.099, fadd_d: 2, fmul_d: 2.999, fcmp: 0.503, fmov: 9.25, simd: 9.003, other: 0.005}
    calls: {"Eigen::internal::dense_assignment_loop::run": 1, "Eigen::internal::transform_right_product_impl::run": 1}
    fit: {workloads: 8, max_error_pct: 2.9}
  slam.match.better:
    per_iteration: {branch: 155.818, load: 185.368, fadd_d: 0.828, fmul_d: 3.336, fdiv_d: 0.026, fcmp: 0.828, fcvt: 0.012, fmov: 3.261}
    calls: {"__memcpy_avx_unaligned_erms": 0.468, "alloc_perturb": 0.055, "std::vector::operator=": 0.468}
    fit: {workloads: 24, max_error_pct: 0.12}
  slam.match.call:
    per_iteration: {int_alu: 3839.29, branch: 892.802, load: 3645.105, store: 2793.099, fadd_d: 9.31, fmul_d: 46.533, fdiv_d: 0.93, fcmp: 10.31, fcvt: 1.127, fmov: 76.334, simd: 469.482, other: 9.242}
    calls: {".isra.0]": 87.765, "__free": 2, "__libc_malloc": 1.994, "_int_free": 2, "_int_malloc": 2.195, "operator delete": 4, "operator new": 1.994, "std::vector::reserve": 2, "sw::Slam::fast_match": 1, "unlink_chunk.constprop.0": 2.741}
    fit: {workloads: 24, max_error_pct: 0.12}
  slam.match.copy:
    per_iteration: {int_alu: 0.668, int_mul: 0.007, branch: 0.595, load: 0.343, fadd_d: 0.001, fmul_d: 0.003, fcmp: 0.001, fmov: 0.006, other: 0.002}
    fit: {workloads: 24, max_error_pct: 0.12}
  slam.match.inside:
    per_iteration: {int_alu: 6.005, int_mul: 1.031, branch: 1.795, load: 4.751, store: 1.005, simd: 0.001, other: 1}
    fit: {workloads: 24, max_error_pct: 0.12}
  slam.match.iter:
    per_iteration: {int_mul: 25.73, fadd_d: 54.893, fmul_d: 42.538, fcmp: 30.893, fmov: 75.335, other: 4.508}
    calls: {"__libc_malloc": 0.064, "__sincos_fma": 3, "operator new": 0.064}
    fit: {workloads: 24, max_error_pct: 0.12}
  slam.match.point:
    per_iteration: {int_alu: 49.023, int_mul: 1.967, branch: 14.226, load: 12.326, store: 7.045, fadd_d: 1, fcvt: 1, fmov: 8, simd: 4.004}
    calls: {"__llround": 2}
    fit: {workloads: 24, max_error_pct: 0.12}
  slam.scan.beam:
    per_iteration: {int_alu: 4.005, branch: 1.958, load: 3.004, fcmp: 1, fcvt: 1, fmov: 0.981}
    fit: {workloads: 8, max_error_pct: 0.06}
  slam.scan.call:
    per_iteration: {int_alu: 247.286, branch: 142.077, load: 124.627, store: 79.026, fadd_d: 1, fmov: 17.818, simd: 2.534, other: 5}
    calls: {"__free": 1, "__libc_malloc": 1, "_int_free": 1, "_int_malloc": 1, "operator delete": 2, "operator new": 1, "std::vector::reserve": 1, "sw::Slam::read_scan": 1, "unlink_chunk.constprop.0": 2}
    fit: {workloads: 8, max_error_pct: 0.06}
  slam.scan.point:
    per_iteration: {int_alu: 11.009, branch: 4.033, load: 13.999, store: 10.001, fcmp: 1, fmov: 1.012, simd: 1}
    calls: {".isra.0]": 1}
    fit: {workloads: 8, max_error_pct: 0.06}
  xillybus.kept_point_q16:
    per_iteration: {int_alu: 11.108, branch: 9.54, load: 9.89, fmul_d: 2.982, fcvt: 5.946, fmov: 0.061, simd: 0.031}
    calls: {"sw::::qval": 3}
    fit: {workloads: 7, max_error_pct: 0.48, uncharged_per_region: 5555.476}
  xillybus.pack.chunk:
    per_iteration: {int_alu: 20.94, int_mul: 0.998, branch: 10.917, load: 26.45, store: 8.89, fmul_d: 0.001, fcvt: 0.002}
    calls: {"::ProbeFiles::account": 2, "::ProbeFiles::write": 1}
    fit: {workloads: 7, max_error_pct: 0.48}
  xillybus.pack.point:
    per_iteration: {int_alu: 16.265, branch: 12.494, load: 17.692, store: 15.842, fmov: 3.038, simd: 0.015}
    calls: {"sw::::fbits": 3.005, "sw::::fval": 1.064}
    fit: {workloads: 7, max_error_pct: 0.48}
  xillybus.pack.point_q16:
    per_iteration: {int_alu: 24.82, int_mul: 0.001, branch: 27.87, load: 30.896, store: 16.453, fmul_d: 3.007, fcmp: 9.011, fcvt: 9.02, other: 0.004}
    calls: {"__nearbyint_sse41": 3.004, "sw::::qbits": 3.004}
    fit: {workloads: 7, max_error_pct: 0.48}
  xillybus.unpack.chunk:
    per_iteration: {int_alu: 62.152, branch: 33.413, load: 44.105, store: 7.227, other: 0.063}
    calls: {"::ProbeFiles::account": 2, "::ProbeFiles::read": 1, "__memcpy_avx_unaligned_erms": 2.012, "sw::::append_words": 1, "sw::::fval": 0.598}
    fit: {workloads: 7, max_error_pct: 0.48}
  xillybus.unpack.word:
    per_iteration: {int_mul: 0.334, branch: 0.045, load: 4.799, store: 6.293, fmov: 1.343}
    fit: {workloads: 7, max_error_pct: 0.48}
