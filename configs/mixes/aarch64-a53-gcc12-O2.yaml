# Measured by scripts/measure-mixes.sh from the compiled sw/; do not edit. Per loop body
# (sw/ops.h), the instructions one iteration executes, by class, and the calls out
# it makes by callee (their instructions are in the classes). fit: the probe's
# workloads for its group and the largest residual, in instructions.
mixes: aarch64-a53-gcc12-O2
origin:
  how: measured
  target: "aarch64-linux-gnu, Debian's defaults (ARMv8-A), for the KV260's Cortex-A53"
  compiler: "aarch64-linux-gnu-g++ (Debian 12.2.0-14) 12.2.0"
  flags: "-O2 -std=c++17 -ffp-contract=off -static"
  emulator: "qemu-aarch64 version 7.2.22 (Debian 1:7.2+dfsg-7+deb12u18+b3)"
  tool: "measure/mix_plugin.c (QEMU TCG plugin), measure/mix_probe.cpp, measure/mix_fit.cpp"
  sources_xxh3: e8facf1837d0d7d1cbfc7103039fdcf3
loops:
  box.box:
    per_iteration: {int_alu: 0.547, branch: 0.187, fadd: 2, fmul: 2, fcvt: 1.011}
    fit: {workloads: 12, max_error_pct: 3.55}
  box.call:
    per_iteration: {fadd: 2, fmul: 2, fdiv: 2, fcvt: 15.958, simd: 2}
    calls: {".isra.0]": 3.781, "__free": 10.115, "__libc_malloc": 10.115, "__memmove_sve": 11.636, "__memset_generic": 1, "_int_free": 10.115, "_int_malloc": 2.387, "alloc_perturb": 1.986, "operator delete": 20.231, "operator new": 10.115, "std::vector::_M_realloc_insert": 10.115, "sw::native_box_slicing": 1, "systrim.constprop.0": 0.097, "unlink_chunk.constprop.0": 1.549}
    fit: {workloads: 12, max_error_pct: 3.55}
  box.hit:
    per_iteration: {int_alu: 55.84, branch: 35.008, load: 27.07, store: 11.323, other: 4.726}
    calls: {".isra.0]": 0.101}
    fit: {workloads: 12, max_error_pct: 3.55}
  box.point:
    per_iteration: {int_alu: 11.006, int_mul: 1, branch: 2.003, load: 2.002, fadd: 2, fcmp: 4}
    fit: {workloads: 12, max_error_pct: 3.55}
  dma.poll:
    per_iteration: {int_alu: 12.014, branch: 11, load: 9, store: 1.007}
    calls: {"::ProbeRegisters::account": 1, "::ProbeRegisters::read32": 1}
    fit: {workloads: 5, max_error_pct: 2.45, uncharged_per_region: 52.011}
  edt.bounded.call:
    per_iteration: {int_alu: 410.689, int_mul: 13.153, branch: 128.347, load: 106.644, store: 86.024, fcvt: 1, fmov: 1, simd: 2, other: 6.652}
    calls: {"__free": 1, "__libc_malloc": 1, "__memset_generic": 1, "_int_free": 1, "_int_malloc": 0.662, "alloc_perturb": 0.182, "operator delete": 2, "operator new": 1, "sw::::empty_like": 1, "sw::edt_bounded": 1, "unlink_chunk.constprop.0": 0.234}
    fit: {workloads: 18, max_error_pct: 0.4}
  edt.bounded.cell:
    per_iteration: {int_alu: 4.931, branch: 3.342, load: 2.196, store: 0.144, fadd: 1}
    fit: {workloads: 18, max_error_pct: 0.4}
  edt.bounded.free:
    per_iteration: {int_alu: 16.113, branch: 0.506, load: 1.66, store: 1.869, fmov: 1}
    fit: {workloads: 18, max_error_pct: 0.4}
  edt.bounded.hit:
    per_iteration: {branch: 1.001, fmul: 1, fcmp: 1, fcvt: 1}
    fit: {workloads: 18, max_error_pct: 0.4}
  edt.bounded.pair:
    per_iteration: {int_alu: 2.993, int_mul: 1, branch: 1.999, load: 0.999}
    fit: {workloads: 18, max_error_pct: 0.4}
  edt.bounded.root:
    per_iteration: {branch: 1.989, fsqrt: 1, fcmp: 1}
    fit: {workloads: 18, max_error_pct: 0.4}
  edt.bounded.row:
    per_iteration: {int_alu: 6.207, int_mul: 1.003, branch: 2.031, load: 0.029, other: 1}
    fit: {workloads: 18, max_error_pct: 0.4}
  edt.exact.call:
    per_iteration: {int_alu: 303.195, store: 92.756, simd: 5, other: 24.12}
    calls: {"__free": 4, "__libc_malloc": 4, "__memset_generic": 4, "_int_free": 4, "_int_malloc": 2.97, "alloc_perturb": 2.048, "operator delete": 8, "operator new": 4, "sw::::empty_like": 1, "sw::edt_exact": 1}
    fit: {workloads: 9, max_error_pct: 10.81}
  edt.exact.cell:
    per_iteration: {int_alu: 31.209, int_mul: 8.64, int_div: 0.946, branch: 14.961, load: 14.759, store: 2.151, fadd: 1, fsqrt: 0.975, fcmp: 1.95, fcvt: 0.975, other: 0.002}
    fit: {workloads: 9, max_error_pct: 10.81}
  edt.exact.column:
    per_iteration: {load: 3.15, other: 0.997}
    fit: {workloads: 9, max_error_pct: 10.81}
  edt.exact.none:
    per_iteration: {load: 0.591, fmov: 1.008, other: 0.001}
    fit: {workloads: 9, max_error_pct: 10.81}
  edt.exact.pop:
    per_iteration: {int_alu: 3.674, int_mul: 3.265, branch: 0.781, load: 2.876, fsqrt: 0.083, fcmp: 0.166, fcvt: 0.083, fmov: 0.036, other: 0.003}
    fit: {workloads: 9, max_error_pct: 10.81}
  edt.exact.push:
    per_iteration: {int_alu: 3.257, int_div: 0.022, branch: 0.829, store: 2.516}
    fit: {workloads: 9, max_error_pct: 10.81}
  edt.exact.reset:
    per_iteration: {fmov: 4.483, other: 0.035}
    fit: {workloads: 9, max_error_pct: 10.81}
  edt.exact.row:
    per_iteration: {store: 3.015, other: 0.932}
    fit: {workloads: 9, max_error_pct: 10.81}
  edt.naive.call:
    per_iteration: {int_alu: 174.823, branch: 39.756, load: 77.287, store: 54.597, fmov: 16.667, simd: 2, other: 5.856}
    calls: {"__free": 1, "__libc_malloc": 1, "__memset_generic": 1, "_int_free": 1, "_int_malloc": 0.804, "alloc_perturb": 0.415, "operator delete": 2, "operator new": 1, "sw::::empty_like": 1, "sw::edt_naive": 1}
    fit: {workloads: 9, max_error_pct: 0.41}
  edt.naive.cell:
    per_iteration: {int_alu: 6.08, branch: 3.525, load: 2.114, store: 0.105, fadd: 1, fsqrt: 0.022, fcmp: 0.045, fcvt: 0.022, other: 0.007}
    fit: {workloads: 9, max_error_pct: 0.41}
  edt.naive.free:
    per_iteration: {int_alu: 3.333, branch: 2.943, load: 0.948, store: 0.94, fsqrt: 0.824, fcmp: 1.647, fcvt: 0.824, other: 0.996}
    fit: {workloads: 9, max_error_pct: 0.41}
  edt.naive.hit:
    per_iteration: {int_alu: 0.999}
    fit: {workloads: 9, max_error_pct: 0.41}
  edt.naive.pair:
    per_iteration: {int_alu: 3.998, int_mul: 1, branch: 1.999, load: 1}
    fit: {workloads: 9, max_error_pct: 0.41}
  edt.naive.row:
    per_iteration: {int_alu: 5.048, int_mul: 1, branch: 1.022, load: 0.007, fsqrt: 0.004, fcmp: 0.009, fcvt: 0.004, other: 1}
    fit: {workloads: 9, max_error_pct: 0.41}
  edt_offload.pack.cell:
    per_iteration: {int_alu: 2, branch: 1, load: 1, store: 1}
    fit: {workloads: 5, max_error_pct: 0, uncharged_per_region: 23}
  edt_offload.unpack.cell:
    per_iteration: {int_alu: 0.204, branch: 0.071, load: 0.127, store: 0.133}
    fit: {workloads: 5, max_error_pct: 45.82, uncharged_per_region: 668.34}
  esp32.copy_byte:
    per_iteration: {}
    fit: {workloads: 7, max_error_pct: 68.63, uncharged_per_region: 0}
  esp32.digit:
    per_iteration: {fadd: 1.012, fmul: 1.013, fcvt: 1.013}
    fit: {workloads: 7, max_error_pct: 68.63}
  esp32.scan_byte:
    per_iteration: {int_alu: 8.041, branch: 3, load: 3.061, store: 2.077, fmov: 0.003, simd: 0.007}
    fit: {workloads: 7, max_error_pct: 68.63}
  esp32.value_done:
    per_iteration: {int_alu: 18.955, int_mul: 0.028, int_div: 0.007, branch: 10.796, load: 4.657, store: 4.082, fmul: 1.886, fdiv: 1, fmov: 2.082, simd: 2.185, other: 0.454}
    calls: {"operator delete": 0.06}
    fit: {workloads: 7, max_error_pct: 68.63}
  fifo.word:
    per_iteration: {int_alu: 7.547, branch: 6.032, load: 4.024, store: 1.51}
    calls: {"::ProbeRegisters::read32": 0.5, "::ProbeRegisters::write32": 0.5}
    fit: {workloads: 5, max_error_pct: 44.1, uncharged_per_region: 651.18}
  rec.group.assign:
    per_iteration: {int_alu: 12.066, int_mul: 1, branch: 3.035, load: 8.035, store: 6.023, other: 0.001}
    fit: {workloads: 6, max_error_pct: 1.71}
  rec.group.box:
    per_iteration: {int_alu: 5.988, branch: 3.918, load: 7.74, store: 5.147, other: 0.087}
    fit: {workloads: 6, max_error_pct: 1.71}
  rec.group.call:
    per_iteration: {int_alu: 1814.579, int_mul: 3, branch: 906.195, load: 816.848, store: 492.856, simd: 3, other: 91.083}
    calls: {"__free": 14.331, "__libc_malloc": 14.331, "__memmove_sve": 10.331, "__memset_generic": 1, "_int_free": 14.331, "_int_malloc": 2.027, "alloc_perturb": 0.667, "operator delete": 28.662, "operator new": 14.331, "std::vector::_M_default_append": 1, "std::vector::_M_realloc_insert": 12.331, "unlink_chunk.constprop.0": 1.373}
    fit: {workloads: 6, max_error_pct: 1.71}
  rec.group.slot:
    per_iteration: {int_alu: 4.017, branch: 2.008, load: 2.009, store: 2.017, other: 0.001}
    fit: {workloads: 6, max_error_pct: 1.71}
  rec.stage.box:
    per_iteration: {fadd_d: 1.251, fmul_d: 3.805, fdiv_d: 0.085, fcmp: 0.401, fcvt: 0.025, simd: 0.29}
    fit: {workloads: 15, max_error_pct: 0.41, uncharged_per_region: 1772.25}
  rec.stage.classified:
    per_iteration: {int_alu: 641.349, int_mul: 2, branch: 306.274, load: 362.059, store: 216.418, fadd_d: 48.448, fmul_d: 59.473, fdiv_d: 12.254, fsqrt_d: 3, fcmp: 23.239, fcvt: 6.582, fmov: 36.674, simd: 25.42, other: 24.043}
    calls: {".constprop.0]": 1, "Eigen::internal::direct_selfadjoint_eigenvalues::computeRoots": 1, "__atan2": 1, "__free": 6, "__ieee754_atan2": 1, "__libc_malloc": 6, "__memset_generic": 1, "__sincos": 1, "_int_free": 6, "_int_malloc": 0.13, "const": 1, "operator delete": 4, "operator new": 2, "svm_predict": 1, "svm_predict_values": 1, "sw::box_features": 1, "sw::picked": 1, "unlink_chunk.constprop.0": 0.108}
    fit: {workloads: 15, max_error_pct: 0.41}
  rec.stage.coef:
    per_iteration: {int_alu: 2.283, branch: 1.128, load: 2.159, store: 0.042, fadd_d: 1.018, fmul_d: 1.006, fcmp: 0.011, fmov: 0.002, simd: 0.009, other: 0.036}
    fit: {workloads: 15, max_error_pct: 0.41}
  rec.stage.feature:
    per_iteration: {int_alu: 0.947, branch: 3.44, load: 6.453, store: 3.974, fadd_d: 4.179, fmul_d: 1.34, fdiv_d: 1.015, fcmp: 2.945, fmov: 0.106, simd: 0.887}
    fit: {workloads: 15, max_error_pct: 0.41}
  rec.stage.pair:
    per_iteration: {}
    fit: {workloads: 15, max_error_pct: 0.41, folded: true}
  rec.stage.point:
    per_iteration: {int_alu: 18.011, branch: 10.282, load: 17.118, store: 11.104, fadd_d: 8.986, fmul_d: 5.911, fcmp: 6.003, fcvt: 2.999, fmov: 0.36}
    fit: {workloads: 15, max_error_pct: 0.41}
  rec.stage.sv:
    per_iteration: {int_alu: 15.037, branch: 8.744, load: 11.788, store: 0.962, fadd_d: 1.011, fmul_d: 10.994, fcmp: 0.033, fcvt: 1.999, fmov: 1.985, simd: 1.04}
    calls: {"Kernel::k_function": 1, "__exp": 1}
    fit: {workloads: 15, max_error_pct: 0.41}
  rec.stage.sv_term:
    per_iteration: {int_alu: 5.099, branch: 4.06, load: 4.042, store: 0.016, fadd_d: 1.997, fmul_d: 0.997}
    fit: {workloads: 15, max_error_pct: 0.41}
  seg.filter.keep:
    per_iteration: {int_alu: 2.488, branch: 2.786, load: 1.132, store: 3.729}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.filter.point:
    per_iteration: {}
    fit: {workloads: 12, max_error_pct: 0.17, folded: true}
  seg.grid.call:
    per_iteration: {int_alu: 126.03, int_mul: 2.459, int_div: 3, branch: 60.905, load: 47.061, store: 62.401, simd: 1.689, other: 11.796}
    calls: {"__free": 2.122, "__libc_malloc": 2.122, "__memmove_sve": 1.662, "__memset_generic": 0.23, "_int_free": 2.122, "operator delete": 4.243, "operator new": 2.122, "std::vector::_M_realloc_insert": 1.892, "sw::native_segmentation": 0.23}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.grid.cell:
    per_iteration: {int_alu: 5.903, int_mul: 1.001, int_div: 1, branch: 3.454, load: 3.353, store: 0.131, fcvt: 1, fmov: 0.889, simd: 1.002, other: 0.026}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.grid.full:
    per_iteration: {int_alu: 8.34, branch: 4.851, load: 5.337, store: 1.276, fadd: 1, fdiv: 1, fcmp: 1, fcvt: 1, fmov: 0.899, simd: 0.001, other: 0.02}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.grid.hit:
    per_iteration: {int_alu: 10.764, int_mul: 1.001, branch: 8.249, load: 10.731, fadd: 3, fmul: 2, fdiv: 2, fcmp: 3, fcvt: 4, simd: 0.001, other: 0.029}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.grid.point:
    per_iteration: {int_alu: 4.993, branch: 2.995, load: 0.997, fadd: 1, fmul: 1, fdiv: 1, fcmp: 1, fcvt: 1}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.grid.xhit:
    per_iteration: {int_alu: 2.997, branch: 2.033, load: 2.982, fadd: 1, fmul: 1, fdiv: 1, fcmp: 1, fcvt: 2, fmov: 0.018}
    fit: {workloads: 12, max_error_pct: 0.17}
  slam.grid.call:
    per_iteration: {int_alu: 614.434, int_mul: 1, branch: 569.06, load: 242.132, store: 196.078, fadd_d: 6, fmul_d: 1, fdiv_d: 2, fcvt: 2, fmov: 245.603, simd: 6, other: 15.013}
    calls: {"__brk": 0.125, "__free": 2, "__libc_malloc": 2, "__lround": 2, "__memset_generic": 2, "__sbrk": 0.25, "_int_free": 1.938, "_int_malloc": 2, "alloc_perturb": 0.555, "operator delete": 4, "operator new": 2, "std::_Function_handler::_M_invoke": 1, "sw::Slam::occupancy_grid": 1, "systrim.constprop.0": 0.125, "unlink_chunk.constprop.0": 1.772}
    fit: {workloads: 16, max_error_pct: 0.83}
  slam.grid.cell:
    per_iteration: {int_alu: 5.019, int_mul: 1, branch: 1.011, store: 1.009, fmul: 1, fcvt: 1, fmov: 0.001}
    fit: {workloads: 16, max_error_pct: 0.83}
  slam.grid.point:
    per_iteration: {int_alu: 5.001, int_mul: 1, branch: 10.102, load: 7.002, store: 1.004, fadd_d: 2, fdiv_d: 2, fcmp: 4, fcvt: 2, fmov: 0.099}
    calls: {"__lround": 2}
    fit: {workloads: 16, max_error_pct: 0.83}
  slam.key.add:
    per_iteration: {int_alu: 11.794, branch: 1.917, load: 18.945, store: 11.991, fadd_d: 2.001, fmul_d: 3.003, fcmp: 0.001, fmov: 0.001, simd: 4.002}
    calls: {"Eigen::internal::dense_assignment_loop::run": 1, "Eigen::internal::transform_right_product_impl::run": 1}
    fit: {workloads: 8, max_error_pct: 23.62}
  slam.key.call:
    per_iteration: {int_alu: 498.525, branch: 417.439, load: 437.325, store: 405.059, fadd_d: 5.849, fmul_d: 16.396, fcmp: 1.881, fmov: 9.849, simd: 5.698, other: 2.25}
    calls: {".isra.0]": 1, "__free": 0.25, "__libc_malloc": 0.25, "__sincos": 1, "_int_free": 0.25, "_int_malloc": 0.25, "operator delete": 0.5, "operator new": 0.25, "std::vector::_M_realloc_insert": 0.25, "sw::Slam::add_key_scan": 1, "sw::isometry": 1, "unlink_chunk.constprop.0": 0.375}
    fit: {workloads: 8, max_error_pct: 23.62}
  slam.key.point:
    per_iteration: {int_alu: 7.303, branch: 5.237, load: 5.223, store: 3.198, fcmp: 1}
    fit: {workloads: 8, max_error_pct: 23.62}
  slam.local.call:
    per_iteration: {int_alu: 1247.055, branch: 289.992, load: 382.003, store: 136.708, fadd_d: 5.795, fmul_d: 16.178, fmov: 9.708, simd: 10.589, other: 39.566}
    calls: {".isra.0]": 1, "__free": 9.313, "__libc_malloc": 9.313, "__sincos": 1, "_int_free": 9.313, "_int_malloc": 2.313, "alloc_perturb": 0.324, "operator delete": 18.626, "operator new": 9.313, "std::vector::_M_realloc_insert": 9.313, "sw::Slam::extract_local_map": 1, "sw::isometry": 1, "unlink_chunk.constprop.0": 3.338}
    fit: {workloads: 8, max_error_pct: 2.51}
  slam.local.keep:
    per_iteration: {int_alu: 2.043, branch: 2.573, load: 3.019, store: 2.915, fcmp: 0.655, other: 0.002}
    fit: {workloads: 8, max_error_pct: 2.51}
  slam.local.map:
    per_iteration: {int_alu: 2.351, branch: 5.39, load: 3.051, store: 0.299, fmul_d: 0.001, fcmp: 3.138, other: 0.002}
    fit: {workloads: 8, max_error_pct: 2.51}
  slam.local.scan:
    per_iteration: {int_alu: 18.216, branch: 8.072, load: 23.601, store: 17.081, fadd_d: 2, fmul_d: 2.999, fcmp: 0.503, simd: 5.999, other: 0.008}
    calls: {"Eigen::internal::dense_assignment_loop::run": 1, "Eigen::internal::transform_right_product_impl::run": 1}
    fit: {workloads: 8, max_error_pct: 2.51}
  slam.match.better:
    per_iteration: {int_alu: 224.889, branch: 224.871, load: 200.762, fadd_d: 0.828, fmul_d: 3.336, fdiv_d: 0.026, fcmp: 0.828, fcvt: 0.012, fmov: 1.779, simd: 2.905}
    calls: {"__memmove_sve": 0.411, "alloc_perturb": 0.055, "std::vector::operator=": 0.468}
    fit: {workloads: 24, max_error_pct: 0.19}
  slam.match.call:
    per_iteration: {int_alu: 1256.22, branch: 185.043, load: 1994.986, store: 1991.881, fadd_d: 9.31, fmul_d: 46.533, fdiv_d: 0.93, fcmp: 9.31, fcvt: 1.127, fmov: 17.724, simd: 631.687, other: 9.697}
    calls: {".isra.0]": 87.765, "__free": 2, "__libc_malloc": 1.994, "_int_free": 2, "_int_malloc": 2.195, "operator delete": 4, "operator new": 1.994, "std::vector::reserve": 2, "sw::Slam::fast_match": 1, "unlink_chunk.constprop.0": 2.741}
    fit: {workloads: 24, max_error_pct: 0.19}
  slam.match.copy:
    per_iteration: {int_alu: 0.68, branch: 0.532, load: 0.583, store: 0.01, fadd_d: 0.001, fmul_d: 0.003, fcmp: 0.001, other: 0.001}
    fit: {workloads: 24, max_error_pct: 0.19}
  slam.match.inside:
    per_iteration: {int_alu: 2.762, int_mul: 1, branch: 1.763, load: 3.76, store: 0.994, other: 1}
    fit: {workloads: 24, max_error_pct: 0.19}
  slam.match.iter:
    per_iteration: {fadd_d: 54.893, fmul_d: 42.538, fcmp: 30.893, fmov: 32.963, simd: 7.607, other: 3.763}
    calls: {"__libc_malloc": 0.064, "__memcpy_sve": 0.063, "__sincos": 3, "operator new": 0.064}
    fit: {workloads: 24, max_error_pct: 0.19}
  slam.match.point:
    per_iteration: {int_alu: 6.267, branch: 7.262, load: 9.283, store: 4.032, fadd_d: 1, fcvt: 3, fmov: 1, simd: 4.005}
    calls: {"__lround": 2}
    fit: {workloads: 24, max_error_pct: 0.19}
  slam.scan.beam:
    per_iteration: {int_alu: 3.983, branch: 1.966, load: 2.004, fcmp: 1, fcvt: 1}
    fit: {workloads: 8, max_error_pct: 0.09}
  slam.scan.call:
    per_iteration: {int_alu: 252.013, branch: 143.007, load: 120.627, store: 66.026, fcmp: 1, other: 4}
    calls: {"__free": 1, "__libc_malloc": 1, "_int_free": 1, "_int_malloc": 1, "operator delete": 2, "operator new": 1, "std::vector::reserve": 1, "sw::Slam::read_scan": 1, "unlink_chunk.constprop.0": 2}
    fit: {workloads: 8, max_error_pct: 0.09}
  slam.scan.point:
    per_iteration: {int_alu: 6.021, branch: 4.028, load: 6.999, store: 5.001, fcmp: 1, simd: 1}
    calls: {".isra.0]": 1}
    fit: {workloads: 8, max_error_pct: 0.09}
  xillybus.kept_point_q16:
    per_iteration: {int_alu: 12.518, branch: 9.166, load: 7.48, store: 4.313, fcvt: 5.946}
    calls: {"sw::::qval": 3}
    fit: {workloads: 7, max_error_pct: 0.21, uncharged_per_region: 6956.913}
  xillybus.pack.chunk:
    per_iteration: {int_alu: 24.468, int_mul: 0.998, branch: 11.996, load: 15.323, store: 0.992, fcvt: 0.002, other: 0.032}
    calls: {"::ProbeFiles::account": 2, "::ProbeFiles::write": 1}
    fit: {workloads: 7, max_error_pct: 0.21}
  xillybus.pack.point:
    per_iteration: {int_alu: 14.698, branch: 12.427, load: 10.865, store: 10.009, fmov: 3.5, other: 0.035}
    calls: {"sw::::fbits": 3.005, "sw::::fval": 1.064}
    fit: {workloads: 7, max_error_pct: 0.21}
  xillybus.pack.point_q16:
    per_iteration: {int_alu: 28.923, int_mul: 0.001, branch: 18.862, load: 8.89, store: 8.924, fmul_d: 3.004, fcmp: 9.011, fcvt: 9.02, fmov: 8.701}
    calls: {"sw::::qbits": 3.004}
    fit: {workloads: 7, max_error_pct: 0.21}
  xillybus.unpack.chunk:
    per_iteration: {int_alu: 60.595, branch: 33.193, load: 30.61, store: 12.561, fmov: 0.143, other: 10.066}
    calls: {"::ProbeFiles::account": 2, "::ProbeFiles::read": 1, "__memcpy_sve": 1.012, "__memmove_sve": 1, "sw::::append_words": 1, "sw::::fval": 0.598}
    fit: {workloads: 7, max_error_pct: 0.21}
  xillybus.unpack.word:
    per_iteration: {int_mul: 0.334, branch: 0.225, load: 1.239, store: 0.552, fmov: 1.084}
    fit: {workloads: 7, max_error_pct: 0.21}
