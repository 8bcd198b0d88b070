# Measured by scripts/measure-mixes.sh from the compiled sw/; do not edit. Per loop body
# (sw/ops.h), the instructions one iteration executes, by class, and the calls out
# it makes by callee (their instructions are in the classes). fit: the probe's
# workloads for its group and the largest residual, in instructions.
mixes: armhf-a9-gcc12-O2
origin:
  how: measured
  target: "arm-linux-gnueabihf, Debian's defaults (ARMv7-A, Thumb-2, VFPv3-D16, hard float), for the ZedBoard's Cortex-A9"
  compiler: "arm-linux-gnueabihf-g++ (Debian 12.2.0-14) 12.2.0"
  flags: "-O2 -std=c++17 -ffp-contract=off -static"
  emulator: "qemu-arm version 7.2.22 (Debian 1:7.2+dfsg-7+deb12u18+b3)"
  tool: "measure/mix_plugin.c (QEMU TCG plugin), measure/mix_probe.cpp, measure/mix_fit.cpp"
  sources_xxh3: e8facf1837d0d7d1cbfc7103039fdcf3
loops:
  box.box:
    per_iteration: {branch: 0.295, load: 1.654, fadd: 2, fmul: 2, fcvt: 1.011, fmov: 1}
    fit: {workloads: 12, max_error_pct: 2.63}
  box.call:
    per_iteration: {fadd: 2, fmul: 2, fdiv: 2, fcvt: 15.958, fmov: 9.115}
    calls: {"__free": 10.115, "__libc_malloc": 10.115, "__memcpy_neon": 10.115, "_int_free": 10.115, "_int_malloc": 3.115, "alloc_perturb": 2.593, "memmove": 11.636, "memset": 1, "operator delete": 20.231, "operator new": 10.115, "std::vector::_M_realloc_insert": 10.115, "sw::native_box_slicing": 1, "unlink_chunk.constprop.0": 2.658}
    fit: {workloads: 12, max_error_pct: 2.63}
  box.hit:
    per_iteration: {int_alu: 65.131, branch: 36.93, load: 30.095, store: 14.158, fmov: 0.001, other: 9.705}
    calls: {".isra.0]": 1.102}
    fit: {workloads: 12, max_error_pct: 2.63}
  box.point:
    per_iteration: {int_alu: 13.006, int_mul: 2, branch: 2.003, load: 3.002, fadd: 2, fcmp: 8, other: 4}
    fit: {workloads: 12, max_error_pct: 2.63}
  dma.poll:
    per_iteration: {int_alu: 16.007, branch: 16.007, load: 10, store: 2.007}
    calls: {"::ProbeRegisters::account": 1, "::ProbeRegisters::read32": 1}
    fit: {workloads: 5, max_error_pct: 1.78, uncharged_per_region: 72.011}
  edt.bounded.call:
    per_iteration: {int_alu: 388.746, int_mul: 13.153, branch: 120.723, load: 160.123, store: 117.981, fcvt: 1, other: 24.435}
    calls: {"__free": 1, "__libc_malloc": 1, "_int_free": 1, "_int_malloc": 0.825, "alloc_perturb": 0.182, "memset": 1, "operator delete": 2, "operator new": 1, "sw::::empty_like": 1, "sw::edt_bounded": 1, "unlink_chunk.constprop.0": 0.491}
    fit: {workloads: 18, max_error_pct: 0.48}
  edt.bounded.cell:
    per_iteration: {int_alu: 6.27, branch: 3.392, load: 2.283, store: 0.872, fadd: 1, other: 0.074}
    fit: {workloads: 18, max_error_pct: 0.48}
  edt.bounded.free:
    per_iteration: {int_alu: 12.406, branch: 0.57, load: 7.416, store: 2.676, fmov: 1, other: 0.936}
    fit: {workloads: 18, max_error_pct: 0.48}
  edt.bounded.hit:
    per_iteration: {branch: 1, fmul: 1, fcmp: 2, fcvt: 1}
    fit: {workloads: 18, max_error_pct: 0.48}
  edt.bounded.pair:
    per_iteration: {int_alu: 2.994, int_mul: 1, branch: 1.999, load: 0.998, fmov: 1}
    fit: {workloads: 18, max_error_pct: 0.48}
  edt.bounded.root:
    per_iteration: {branch: 0.994, fsqrt: 1, fcmp: 2}
    fit: {workloads: 18, max_error_pct: 0.48}
  edt.bounded.row:
    per_iteration: {int_alu: 6.172, int_mul: 1.003, branch: 2.031, load: 0.063, store: 0.001, other: 1}
    fit: {workloads: 18, max_error_pct: 0.48}
  edt.exact.call:
    per_iteration: {}
    calls: {"__free": 4, "__libc_malloc": 4, "_int_free": 4, "_int_malloc": 3.201, "memset": 4, "operator delete": 8, "operator new": 4, "sw::::empty_like": 1, "sw::edt_exact": 1}
    fit: {workloads: 9, max_error_pct: 31.86}
  edt.exact.cell:
    per_iteration: {int_alu: 206.559, int_mul: 17.28, branch: 49.84, load: 42.494, store: 12.804, fadd: 1, fsqrt: 0.975, fcmp: 3.901, fmov: 0.818, other: 9.785}
    calls: {"__aeabi_l2f": 0.975, "__aeabi_ldivmod": 0.946, "__udivmoddi4": 0.946}
    fit: {workloads: 9, max_error_pct: 31.86}
  edt.exact.column:
    per_iteration: {load: 2.294}
    fit: {workloads: 9, max_error_pct: 31.86}
  edt.exact.none:
    per_iteration: {fmov: 0.19}
    fit: {workloads: 9, max_error_pct: 31.86}
  edt.exact.pop:
    per_iteration: {int_mul: 6.529, load: 6.964, fsqrt: 0.083, fcmp: 0.331, fmov: 0.512, other: 0.627}
    calls: {"__aeabi_l2f": 0.083}
    fit: {workloads: 9, max_error_pct: 31.86}
  edt.exact.push:
    per_iteration: {load: 3.184, store: 6.543}
    fit: {workloads: 9, max_error_pct: 31.86}
  edt.exact.reset:
    per_iteration: {fmov: 6.455}
    fit: {workloads: 9, max_error_pct: 31.86}
  edt.exact.row:
    per_iteration: {}
    fit: {workloads: 9, max_error_pct: 31.86}
  edt.naive.call:
    per_iteration: {load: 111.354, store: 75.362}
    calls: {"__free": 1, "__libc_malloc": 1, "_int_free": 1, "_int_malloc": 1, "alloc_perturb": 0.083, "memset": 1, "operator delete": 2, "operator new": 1, "sw::::empty_like": 1, "sw::edt_naive": 1}
    fit: {workloads: 9, max_error_pct: 3.68}
  edt.naive.cell:
    per_iteration: {int_alu: 8.276, branch: 4.214, load: 2.404, store: 0.843, fadd: 1, fsqrt: 0.022, fcmp: 0.089, other: 0.209}
    fit: {workloads: 9, max_error_pct: 3.68}
  edt.naive.free:
    per_iteration: {int_alu: 23.452, branch: 7.062, load: 4.809, store: 1.822, fsqrt: 0.824, fcmp: 3.295, fmov: 1.037, other: 4.284}
    calls: {"__aeabi_l2f": 0.824}
    fit: {workloads: 9, max_error_pct: 3.68}
  edt.naive.hit:
    per_iteration: {int_alu: 5.993, other: 1}
    fit: {workloads: 9, max_error_pct: 3.68}
  edt.naive.pair:
    per_iteration: {int_alu: 3, int_mul: 1, branch: 1.999, load: 2.999, store: 0.999, fcmp: 0.001, other: 0.001}
    fit: {workloads: 9, max_error_pct: 3.68}
  edt.naive.row:
    per_iteration: {int_alu: 5.093, int_mul: 1, branch: 1.028, load: 1.022, store: 1.029, fsqrt: 0.004, fcmp: 0.017, other: 0.017}
    fit: {workloads: 9, max_error_pct: 3.68}
  edt_offload.pack.cell:
    per_iteration: {int_alu: 4, branch: 1, load: 1, store: 1}
    fit: {workloads: 5, max_error_pct: 0, uncharged_per_region: 27}
  edt_offload.unpack.cell:
    per_iteration: {int_alu: 0.565, branch: 0.139, load: 0.502, store: 1.001}
    fit: {workloads: 5, max_error_pct: 26.53, uncharged_per_region: 630.918}
  esp32.copy_byte:
    per_iteration: {}
    fit: {workloads: 7, max_error_pct: 66.34, uncharged_per_region: 0}
  esp32.digit:
    per_iteration: {fmul: 1.013, fcvt: 1.013, fmov: 3.003}
    fit: {workloads: 7, max_error_pct: 66.34}
  esp32.scan_byte:
    per_iteration: {int_alu: 9.807, branch: 2.944, load: 5.225, store: 3.257, simd: 0.002}
    fit: {workloads: 7, max_error_pct: 66.34}
  esp32.value_done:
    per_iteration: {int_alu: 18.942, int_mul: 0.041, branch: 13.369, load: 4.218, store: 2.856, fadd: 0.001, fmul: 1.886, fdiv: 1, fcmp: 0.004, fmov: 0.973, simd: 0.481, other: 2.22}
    calls: {"__memcpy_neon": 0.071, "operator delete": 0.06}
    fit: {workloads: 7, max_error_pct: 66.34}
  fifo.word:
    per_iteration: {int_alu: 6.048, branch: 6.023, load: 4.026, store: 1.511, other: 0.003}
    calls: {"::ProbeRegisters::read32": 0.5, "::ProbeRegisters::write32": 0.5}
    fit: {workloads: 5, max_error_pct: 39.68, uncharged_per_region: 588.222}
  rec.group.assign:
    per_iteration: {int_alu: 12.143, int_mul: 1, branch: 3.07, load: 6.085, store: 6.065, other: 0.008}
    fit: {workloads: 6, max_error_pct: 1.51}
  rec.group.box:
    per_iteration: {int_alu: 7.121, branch: 5.357, load: 9.142, store: 6.03, fmov: 0.021, other: 0.294}
    fit: {workloads: 6, max_error_pct: 1.51}
  rec.group.call:
    per_iteration: {int_alu: 1766.165, int_mul: 6, branch: 750.902, load: 832.002, store: 324.561, fmov: 2.331, other: 111.242}
    calls: {"__free": 14.331, "__libc_malloc": 14.331, "__memcpy_neon": 10.331, "_int_free": 14.331, "_int_malloc": 1.23, "memmove": 10.331, "memset": 1, "operator delete": 28.662, "operator new": 14.331, "std::vector::_M_default_append": 1, "std::vector::_M_realloc_insert": 12.331, "unlink_chunk.constprop.0": 1.008}
    fit: {workloads: 6, max_error_pct: 1.51}
  rec.group.slot:
    per_iteration: {int_alu: 6.545, branch: 2.147, load: 3.014, store: 2.501, other: 0.003}
    fit: {workloads: 6, max_error_pct: 1.51}
  rec.stage.box:
    per_iteration: {int_alu: 92.789, branch: 41.431, load: 27.376, store: 13.299, fadd_d: 1.481, fmul_d: 4.249, fdiv_d: 0.19, fcmp: 0.82, fcvt: 0.051, fmov: 0.297}
    calls: {".isra.0]": 1, "unlink_chunk.constprop.0": 0.133}
    fit: {workloads: 15, max_error_pct: 0.76, uncharged_per_region: -7932.089}
  rec.stage.classified:
    per_iteration: {int_alu: 533.192, int_mul: 3.899, branch: 201.508, load: 366.668, store: 188.693, fadd_d: 30.245, fmul_d: 65.499, fdiv_d: 16.399, fsqrt_d: 3, fcmp: 61.707, fcvt: 6.587, fmov: 54.373, other: 49.223}
    calls: {".constprop.0]": 1, "Eigen::internal::direct_selfadjoint_eigenvalues::computeRoots": 1, "__atan2": 1, "__free": 6, "__ieee754_atan2": 1, "__libc_malloc": 6, "__sincos": 1, "_int_free": 6, "const": 1, "memset": 1, "operator delete": 4, "operator new": 2, "svm_predict": 1, "svm_predict_values": 1, "sw::box_features": 1, "sw::picked": 1}
    fit: {workloads: 15, max_error_pct: 0.76}
  rec.stage.coef:
    per_iteration: {int_alu: 0.635, branch: 0.526, load: 1.832, fadd_d: 0.018, fmul_d: 1.01, fcmp: 0.035, other: 0.068}
    fit: {workloads: 15, max_error_pct: 0.76}
  rec.stage.feature:
    per_iteration: {fadd_d: 4.241, fmul_d: 1.435, fdiv_d: 1.031, fcmp: 5.99}
    fit: {workloads: 15, max_error_pct: 0.76}
  rec.stage.pair:
    per_iteration: {}
    fit: {workloads: 15, max_error_pct: 0.76, folded: true}
  rec.stage.point:
    per_iteration: {int_alu: 6.816, branch: 3.107, load: 17.474, store: 11.72, fadd_d: 2.975, fmul_d: 5.901, fcmp: 12.013, fcvt: 2.998, fmov: 6.042, other: 6.012}
    fit: {workloads: 15, max_error_pct: 0.76}
  rec.stage.sv:
    per_iteration: {int_alu: 34.536, branch: 14.721, load: 35.463, store: 4.856, fadd_d: 2.013, fmul_d: 10.984, fmov: 4.99}
    calls: {"Kernel::k_function": 1, "__exp": 1}
    fit: {workloads: 15, max_error_pct: 0.76}
  rec.stage.sv_term:
    per_iteration: {int_alu: 4.94, branch: 3.998, load: 4.007, store: 0.031, fadd_d: 0.997, fmul_d: 0.996, fmov: 0.001}
    fit: {workloads: 15, max_error_pct: 0.76}
  seg.filter.keep:
    per_iteration: {int_alu: 0.058, branch: 1.516, load: 1.669, store: 3.512}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.filter.point:
    per_iteration: {}
    fit: {workloads: 12, max_error_pct: 0.17, folded: true}
  seg.grid.call:
    per_iteration: {int_alu: 267.455, int_mul: 2.23, branch: 118.488, load: 71.709, store: 41.383, fmov: 1.472}
    calls: {".udivsi3_skip_div0_test": 4, "__free": 2.122, "__libc_malloc": 2.122, "__memcpy_neon": 1.662, "_int_free": 2.122, "memmove": 1.662, "memset": 0.23, "operator delete": 4.243, "operator new": 2.122, "std::vector::_M_realloc_insert": 1.892, "sw::native_segmentation": 0.23, "unlink_chunk.constprop.0": 0.287}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.grid.cell:
    per_iteration: {int_alu: 37.411, int_mul: 1.001, branch: 13.339, load: 7.381, store: 2.218, fcvt: 1, fmov: 1.001, other: 11.391}
    calls: {".udivsi3_skip_div0_test": 1, "__aeabi_uidivmod": 1}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.grid.full:
    per_iteration: {branch: 1.354, load: 4.58, store: 1.076, fadd: 1, fdiv: 1, fcmp: 2, fcvt: 1, fmov: 1.025}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.grid.hit:
    per_iteration: {int_alu: 11.709, int_mul: 2, branch: 6.401, load: 12.62, store: 0.272, fadd: 3, fmul: 2, fdiv: 2, fcmp: 6, fcvt: 4, fmov: 5.006, other: 3.096}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.grid.point:
    per_iteration: {int_alu: 7.005, branch: 2.999, load: 0.998, fadd: 1, fmul: 1, fdiv: 1, fcmp: 2, fcvt: 1, fmov: 1, other: 2.003}
    fit: {workloads: 12, max_error_pct: 0.17}
  seg.grid.xhit:
    per_iteration: {int_alu: 3.666, branch: 1.986, load: 2.999, fadd: 1, fmul: 1, fdiv: 1, fcmp: 2, fcvt: 2, fmov: 2, other: 1.841}
    fit: {workloads: 12, max_error_pct: 0.17}
  slam.grid.call:
    per_iteration: {int_alu: 700.737, int_mul: 4, branch: 295.565, load: 265.393, store: 163.007, fadd_d: 6, fmul_d: 1, fdiv_d: 2, fmov: 4, other: 54.341}
    calls: {"__free": 2, "__libc_malloc": 2, "__lround": 2, "_int_free": 2, "_int_malloc": 2, "alloc_perturb": 0.628, "malloc_consolidate": 0.375, "memset": 2, "operator delete": 4, "operator new": 2, "std::_Function_handler::_M_invoke": 1, "sw::Slam::occupancy_grid": 1, "unlink_chunk.constprop.0": 1.686}
    fit: {workloads: 16, max_error_pct: 0.4}
  slam.grid.cell:
    per_iteration: {int_alu: 5.624, int_mul: 1, branch: 1.156, store: 1.625, fmul: 1, fcvt: 1, fmov: 1}
    fit: {workloads: 16, max_error_pct: 0.4}
  slam.grid.point:
    per_iteration: {int_alu: 68.011, int_mul: 3, branch: 12.007, load: 11.005, store: 5.006, fadd_d: 2, fdiv_d: 2, fcmp: 8, fmov: 4, other: 12.001}
    calls: {"__lround": 2}
    fit: {workloads: 16, max_error_pct: 0.4}
  slam.key.add:
    per_iteration: {int_alu: 22.632, branch: 7.813, load: 32.874, store: 11.946, fadd_d: 0.001, fmul_d: 9.003, fcmp: 0.003, fmov: 0.005}
    calls: {".isra.0]": 3, "Eigen::internal::transform_right_product_impl::run": 1}
    fit: {workloads: 8, max_error_pct: 24.23}
  slam.key.call:
    per_iteration: {int_alu: 1231.622, int_mul: 0.5, branch: 417.796, load: 448.727, store: 397.953, fadd_d: 7.849, fmul_d: 16.396, fcmp: 4.763, fmov: 6.093, other: 8.764}
    calls: {".isra.0]": 1, ".udivsi3_skip_div0_test": 0.25, "__aeabi_uidivmod": 0.25, "__free": 0.25, "__libc_memalign": 0.25, "__popcountsi2": 0.25, "__sincos": 1, "_int_free": 0.5, "_int_malloc": 0.25, "_int_memalign": 0.25, "_mid_memalign.constprop.0": 0.25, "alloc_perturb": 0.25, "operator delete": 0.5, "operator new": 0.25, "std::vector::_M_realloc_insert": 0.25, "sw::Slam::add_key_scan": 1, "sw::isometry": 1, "unlink_chunk.constprop.0": 0.25}
    fit: {workloads: 8, max_error_pct: 24.23}
  slam.key.point:
    per_iteration: {int_alu: 14.804, branch: 5.308, load: 5.269, store: 3.231, fcmp: 1.999, other: 0.002}
    fit: {workloads: 8, max_error_pct: 24.23}
  slam.local.call:
    per_iteration: {int_alu: 3767.601, int_mul: 25.962, branch: 1563.565, load: 1376.942, store: 519.058, fadd_d: 11.708, fmul_d: 16.178, fmov: 7.768, other: 295.517}
    calls: {".isra.0]": 1, ".udivsi3_skip_div0_test": 16.775, "__aeabi_uidivmod": 16.775, "__free": 9.313, "__libc_memalign": 9.313, "__popcountsi2": 9.313, "__sincos": 1, "_int_free": 18.626, "_int_malloc": 9.313, "_int_memalign": 9.313, "_mid_memalign.constprop.0": 9.313, "alloc_perturb": 1.339, "malloc_consolidate": 4.867, "operator delete": 18.626, "operator new": 9.313, "std::vector::_M_realloc_insert": 9.313, "sw::Slam::extract_local_map": 1, "sw::isometry": 1, "systrim.constprop.0": 0.125, "unlink_chunk.constprop.0": 16.216}
    fit: {workloads: 8, max_error_pct: 2.17}
  slam.local.keep:
    per_iteration: {int_alu: 4.572, branch: 2.417, load: 2.913, store: 2.889, fcmp: 1.309, other: 0.003}
    fit: {workloads: 8, max_error_pct: 2.17}
  slam.local.map:
    per_iteration: {int_alu: 4.175, int_mul: 0.002, branch: 4.638, load: 2.282, store: 0.337, fmul_d: 0.001, fcmp: 6.275, fmov: 0.001, other: 0.026}
    fit: {workloads: 8, max_error_pct: 2.17}
  slam.local.scan:
    per_iteration: {int_alu: 42.346, int_mul: 0.004, branch: 15.364, load: 38.691, store: 16.244, fmul_d: 8.999, fcmp: 9.008, fmov: 3.998, other: 4.089}
    calls: {".isra.0]": 3, "Eigen::internal::transform_right_product_impl::run": 1}
    fit: {workloads: 8, max_error_pct: 2.17}
  slam.match.better:
    per_iteration: {branch: 169.313, load: 117.959, fadd_d: 0.828, fdiv_d: 0.026, fcmp: 1.656, fcvt: 0.012, fmov: 5.144}
    calls: {"__memcpy_neon": 0.468, "memmove": 0.411, "std::vector::operator=": 0.468}
    fit: {workloads: 24, max_error_pct: 0.18}
  slam.match.call:
    per_iteration: {int_alu: 2247.858, branch: 689.54, load: 4387.997, store: 1894.157, fadd_d: 9.31, fmul_d: 753.243, fdiv_d: 0.93, fcmp: 18.62, fcvt: 3.127, fmov: 67.875}
    calls: {".isra.0]": 87.765, ".udivsi3_skip_div0_test": 1.599, "__aeabi_d2ulz": 1, "__aeabi_uidivmod": 1.599, "__free": 2, "__libc_malloc": 0.994, "__libc_memalign": 1, "__popcountsi2": 1, "_int_free": 3, "_int_malloc": 2.305, "_int_memalign": 1, "_mid_memalign.constprop.0": 1, "malloc_consolidate": 0.85, "operator delete": 4, "operator new": 1.994, "std::vector::reserve": 2, "sw::Slam::fast_match": 1, "unlink_chunk.constprop.0": 5.062}
    fit: {workloads: 24, max_error_pct: 0.18}
  slam.match.copy:
    per_iteration: {int_alu: 0.775, int_mul: 0.007, branch: 0.536, load: 0.285, store: 0.379, fadd_d: 0.001, fcmp: 0.001, fmov: 0.006, other: 0.007}
    fit: {workloads: 24, max_error_pct: 0.18}
  slam.match.inside:
    per_iteration: {int_alu: 3.351, int_mul: 1.031, branch: 1.793, load: 4.989, store: 0.994, fmul_d: 0.002, other: 0.031}
    fit: {workloads: 24, max_error_pct: 0.18}
  slam.match.iter:
    per_iteration: {int_alu: 509.652, int_mul: 26.092, fadd_d: 90.893, fcmp: 64.786, fmov: 10.97, other: 65.448}
    calls: {"__libc_malloc": 0.064, "__sincos": 3, "operator new": 0.064}
    fit: {workloads: 24, max_error_pct: 0.18}
  slam.match.point:
    per_iteration: {int_alu: 71.645, int_mul: 1.967, branch: 13.228, load: 10.051, store: 7.032, fadd_d: 3, fmul_d: 4.007, fcvt: 1, other: 9.967}
    calls: {"__lround": 2}
    fit: {workloads: 24, max_error_pct: 0.18}
  slam.scan.beam:
    per_iteration: {int_alu: 4.527, branch: 1.806, load: 1.957, fcmp: 2, fcvt: 1}
    fit: {workloads: 8, max_error_pct: 0.21}
  slam.scan.call:
    per_iteration: {int_alu: 607.054, int_mul: 2.625, branch: 261.484, load: 186.328, store: 66.533, fcmp: 2, fmov: 1, other: 21.494}
    calls: {".udivsi3_skip_div0_test": 1.625, "__aeabi_uidivmod": 1.625, "__free": 1, "__libc_memalign": 1, "__popcountsi2": 1, "_int_free": 2, "_int_malloc": 1, "_int_memalign": 1, "_mid_memalign.constprop.0": 1, "operator delete": 2, "operator new": 1, "std::vector::reserve": 1, "sw::Slam::read_scan": 1, "unlink_chunk.constprop.0": 1.625}
    fit: {workloads: 8, max_error_pct: 0.21}
  slam.scan.point:
    per_iteration: {int_alu: 6.289, branch: 4.114, load: 7.022, store: 4.999, fmul_d: 2, fcmp: 2, other: 0.001}
    calls: {".isra.0]": 1}
    fit: {workloads: 8, max_error_pct: 0.21}
  xillybus.kept_point_q16:
    per_iteration: {int_alu: 20.467, branch: 13.338, load: 12.503, store: 6.021, fcvt: 5.964, other: 0.309}
    calls: {"sw::::qval": 3}
    fit: {workloads: 7, max_error_pct: 0.18, uncharged_per_region: 9704.614}
  xillybus.pack.chunk:
    per_iteration: {int_alu: 19.009, int_mul: 0.995, branch: 9.097, load: 20.069, store: 4.608, fcvt: 0.002, other: 3.002}
    calls: {"::ProbeFiles::account": 2, "::ProbeFiles::write": 1}
    fit: {workloads: 7, max_error_pct: 0.18}
  xillybus.pack.point:
    per_iteration: {int_alu: 21.01, int_mul: 0.997, branch: 11.966, load: 14.225, store: 12.76, fmov: 0.004, other: 0.017}
    calls: {"sw::::fbits": 3.005, "sw::::fval": 1.064}
    fit: {workloads: 7, max_error_pct: 0.18}
  xillybus.pack.point_q16:
    per_iteration: {int_alu: 67.438, int_mul: 1, branch: 39.119, load: 59.504, store: 23.583, fadd_d: 6.007, fmul_d: 3.004, fcmp: 24.029, fcvt: 6.014, fmov: 6.013, other: 8.942}
    calls: {"__nearbyint": 3.004, "sw::::qbits": 3.004}
    fit: {workloads: 7, max_error_pct: 0.18}
  xillybus.unpack.chunk:
    per_iteration: {int_alu: 70.954, branch: 33.45, load: 41.165, store: 15.62, other: 1.109}
    calls: {"::ProbeFiles::account": 2, "::ProbeFiles::read": 1, "__memcpy_neon": 2.012, "memmove": 1, "sw::::append_words": 1, "sw::::fval": 0.598}
    fit: {workloads: 7, max_error_pct: 0.18}
  xillybus.unpack.word:
    per_iteration: {int_mul: 0.337, branch: 0.122, load: 1.163, store: 2.268, fmov: 1.662}
    fit: {workloads: 7, max_error_pct: 0.18}
