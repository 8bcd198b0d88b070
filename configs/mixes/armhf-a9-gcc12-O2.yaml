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
  sources_xxh3: 45d58b6209843dd0f784e3ac8dc0e562
loops:
  box.box:
    per_iteration: {branch: 0.239, load: 1.656, fadd: 2, fmul: 2, fcvt: 1.011, fmov: 1}
    fit: {workloads: 12, max_error_pct: 2.65}
  box.call:
    per_iteration: {fadd: 2, fmul: 2, fdiv: 2, fcvt: 15.958, fmov: 9.115}
    calls: {"__free": 10.115, "__libc_malloc": 10.115, "__memcpy_neon": 10.115, "_int_free": 10.115, "_int_malloc": 3.115, "alloc_perturb": 2.593, "memmove": 11.636, "memset": 1, "operator delete": 20.231, "operator new": 10.115, "std::vector::_M_realloc_insert": 10.115, "sw::native_box_slicing": 1, "unlink_chunk.constprop.0": 2.658}
    fit: {workloads: 12, max_error_pct: 2.65}
  box.hit:
    per_iteration: {int_alu: 65.153, branch: 35.837, load: 30.095, store: 14.151, fmov: 0.001, other: 9.681}
    calls: {".isra.0]": 1.102}
    fit: {workloads: 12, max_error_pct: 2.65}
  box.point:
    per_iteration: {int_alu: 13.006, int_mul: 2, branch: 2.003, load: 3.002, fadd: 2, fcmp: 8, other: 4}
    fit: {workloads: 12, max_error_pct: 2.65}
  dma.poll:
    per_iteration: {int_alu: 16.007, branch: 16.007, load: 10, store: 2.007}
    calls: {"::ProbeRegisters::account": 1, "::ProbeRegisters::read32": 1}
    fit: {workloads: 5, max_error_pct: 1.8, uncharged_per_region: 71.011}
  edt.bounded.call:
    per_iteration: {int_alu: 392.549, int_mul: 13.153, branch: 113.135, load: 160.123, store: 117.981, fcvt: 1, other: 20.63}
    calls: {"__free": 1, "__libc_malloc": 1, "_int_free": 1, "_int_malloc": 0.825, "alloc_perturb": 0.182, "memset": 1, "operator delete": 2, "operator new": 1, "sw::::empty_like": 1, "sw::edt_bounded": 1, "unlink_chunk.constprop.0": 0.491}
    fit: {workloads: 18, max_error_pct: 0.48}
  edt.bounded.cell:
    per_iteration: {int_alu: 6.271, branch: 3.386, load: 2.283, store: 0.872, fadd: 1, other: 0.074}
    fit: {workloads: 18, max_error_pct: 0.48}
  edt.bounded.free:
    per_iteration: {int_alu: 12.405, branch: 0.579, load: 7.416, store: 2.676, fmov: 1, other: 0.937}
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
    fit: {workloads: 9, max_error_pct: 32.01}
  edt.exact.cell:
    per_iteration: {int_alu: 206.567, int_mul: 17.28, branch: 48.87, load: 42.494, store: 12.804, fadd: 1, fsqrt: 0.975, fcmp: 3.901, fmov: 0.818, other: 9.777}
    calls: {"__aeabi_l2f": 0.975, "__aeabi_ldivmod": 0.946, "__udivmoddi4": 0.946}
    fit: {workloads: 9, max_error_pct: 32.01}
  edt.exact.column:
    per_iteration: {load: 2.294}
    fit: {workloads: 9, max_error_pct: 32.01}
  edt.exact.none:
    per_iteration: {fmov: 0.19}
    fit: {workloads: 9, max_error_pct: 32.01}
  edt.exact.pop:
    per_iteration: {int_mul: 6.529, load: 6.964, fsqrt: 0.083, fcmp: 0.331, fmov: 0.512, other: 0.624}
    calls: {"__aeabi_l2f": 0.083}
    fit: {workloads: 9, max_error_pct: 32.01}
  edt.exact.push:
    per_iteration: {load: 3.184, store: 6.543}
    fit: {workloads: 9, max_error_pct: 32.01}
  edt.exact.reset:
    per_iteration: {fmov: 6.455}
    fit: {workloads: 9, max_error_pct: 32.01}
  edt.exact.row:
    per_iteration: {}
    fit: {workloads: 9, max_error_pct: 32.01}
  edt.naive.call:
    per_iteration: {load: 111.354, store: 75.362}
    calls: {"__free": 1, "__libc_malloc": 1, "_int_free": 1, "_int_malloc": 1, "alloc_perturb": 0.083, "memset": 1, "operator delete": 2, "operator new": 1, "sw::::empty_like": 1, "sw::edt_naive": 1}
    fit: {workloads: 9, max_error_pct: 3.69}
  edt.naive.cell:
    per_iteration: {int_alu: 8.305, branch: 4.17, load: 2.404, store: 0.843, fadd: 1, fsqrt: 0.022, fcmp: 0.089, other: 0.18}
    fit: {workloads: 9, max_error_pct: 3.69}
  edt.naive.free:
    per_iteration: {int_alu: 23.455, branch: 7.034, load: 4.809, store: 1.822, fsqrt: 0.824, fcmp: 3.295, fmov: 1.037, other: 4.281}
    calls: {"__aeabi_l2f": 0.824}
    fit: {workloads: 9, max_error_pct: 3.69}
  edt.naive.hit:
    per_iteration: {int_alu: 5.993, other: 1}
    fit: {workloads: 9, max_error_pct: 3.69}
  edt.naive.pair:
    per_iteration: {int_alu: 3, int_mul: 1, branch: 2, load: 2.999, store: 0.999, fcmp: 0.001, other: 0.001}
    fit: {workloads: 9, max_error_pct: 3.69}
  edt.naive.row:
    per_iteration: {int_alu: 5.093, int_mul: 1, branch: 1.028, load: 1.022, store: 1.029, fsqrt: 0.004, fcmp: 0.017, other: 0.017}
    fit: {workloads: 9, max_error_pct: 3.69}
  edt_offload.pack.cell:
    per_iteration: {int_alu: 4, branch: 1, load: 1, store: 1}
    fit: {workloads: 5, max_error_pct: 0, uncharged_per_region: 27}
  edt_offload.unpack.cell:
    per_iteration: {int_alu: 0.564, branch: 0.138, load: 0.502, store: 1}
    fit: {workloads: 5, max_error_pct: 27.76, uncharged_per_region: 630.51}
  esp32.copy_byte:
    per_iteration: {}
    fit: {workloads: 7, max_error_pct: 65.43, uncharged_per_region: 0}
  esp32.digit:
    per_iteration: {fmul: 1.013, fcvt: 1.013, fmov: 3.005}
    fit: {workloads: 7, max_error_pct: 65.43}
  esp32.scan_byte:
    per_iteration: {int_alu: 9.911, branch: 2.987, load: 5.228, store: 3.261, simd: 0.009}
    fit: {workloads: 7, max_error_pct: 65.43}
  esp32.value_done:
    per_iteration: {int_alu: 18.306, int_mul: 0.041, branch: 12.429, load: 4.14, store: 2.762, fadd: 0.001, fmul: 1.886, fdiv: 1, fcmp: 0.004, fmov: 0.964, simd: 0.41, other: 1.934}
    calls: {"__memcpy_neon": 0.071, "operator delete": 0.06}
    fit: {workloads: 7, max_error_pct: 65.43}
  fifo.word:
    per_iteration: {int_alu: 6.059, branch: 6.024, load: 4.028, store: 1.514, other: 0.004}
    calls: {"::ProbeRegisters::read32": 0.5, "::ProbeRegisters::write32": 0.5}
    fit: {workloads: 5, max_error_pct: 34.06, uncharged_per_region: 550.712}
  seg.filter.keep:
    per_iteration: {branch: 1.538, load: 1.662, store: 3.512}
    fit: {workloads: 12, max_error_pct: 0.18}
  seg.filter.point:
    per_iteration: {}
    fit: {workloads: 12, max_error_pct: 0.18, folded: true}
  seg.grid.call:
    per_iteration: {int_alu: 273.053, int_mul: 2.23, branch: 84.664, load: 71.466, store: 41.188, fmov: 1.472}
    calls: {".udivsi3_skip_div0_test": 4, "__free": 2.122, "__libc_malloc": 2.122, "__memcpy_neon": 1.662, "_int_free": 2.122, "memmove": 1.662, "memset": 0.23, "operator delete": 4.243, "operator new": 2.122, "std::vector::_M_realloc_insert": 1.892, "sw::native_segmentation": 0.23, "unlink_chunk.constprop.0": 0.287}
    fit: {workloads: 12, max_error_pct: 0.18}
  seg.grid.cell:
    per_iteration: {int_alu: 38.439, int_mul: 1.001, branch: 12.22, load: 7.38, store: 2.218, fcvt: 1, fmov: 1.001, other: 11.354}
    calls: {".udivsi3_skip_div0_test": 1, "__aeabi_uidivmod": 1}
    fit: {workloads: 12, max_error_pct: 0.18}
  seg.grid.full:
    per_iteration: {branch: 2.413, load: 4.582, store: 1.076, fadd: 1, fdiv: 1, fcmp: 2, fcvt: 1, fmov: 1.025}
    fit: {workloads: 12, max_error_pct: 0.18}
  seg.grid.hit:
    per_iteration: {int_alu: 11.845, int_mul: 2, branch: 6.373, load: 12.626, store: 0.272, fadd: 3, fmul: 2, fdiv: 2, fcmp: 6, fcvt: 4, fmov: 5.006, other: 3.057}
    fit: {workloads: 12, max_error_pct: 0.18}
  seg.grid.point:
    per_iteration: {int_alu: 7.006, branch: 2.998, load: 0.998, fadd: 1, fmul: 1, fdiv: 1, fcmp: 2, fcvt: 1, fmov: 1, other: 2.003}
    fit: {workloads: 12, max_error_pct: 0.18}
  seg.grid.xhit:
    per_iteration: {int_alu: 3.653, branch: 1.989, load: 2.999, fadd: 1, fmul: 1, fdiv: 1, fcmp: 2, fcvt: 2, fmov: 2, other: 1.841}
    fit: {workloads: 12, max_error_pct: 0.18}
  slam.grid.call:
    per_iteration: {int_alu: 746.506, int_mul: 4, branch: 295.502, load: 278.68, store: 172.821, fadd_d: 6, fmul_d: 1, fdiv_d: 2, fmov: 5, other: 41.368}
    calls: {"__brk": 0.125, "__free": 2, "__libc_do_syscall": 0.08, "__libc_malloc": 2, "__lround": 2, "__sbrk": 0.125, "_int_free": 1.938, "_int_malloc": 2, "alloc_perturb": 0.691, "malloc_consolidate": 0.438, "memset": 2, "operator delete": 4, "operator new": 2, "std::_Function_handler::_M_invoke": 1, "sw::Slam::occupancy_grid": 1, "sysmalloc": 0.08, "unlink_chunk.constprop.0": 2.322}
    fit: {workloads: 16, max_error_pct: 0.46}
  slam.grid.cell:
    per_iteration: {int_alu: 5.623, int_mul: 1, branch: 1.155, store: 1.624, fmul: 1, fcvt: 1, fmov: 1}
    fit: {workloads: 16, max_error_pct: 0.46}
  slam.grid.point:
    per_iteration: {int_alu: 68.002, int_mul: 3, branch: 10.002, load: 11, store: 5.002, fadd_d: 2, fdiv_d: 2, fcmp: 8, fmov: 4, other: 12.001}
    calls: {"__lround": 2}
    fit: {workloads: 16, max_error_pct: 0.46}
  slam.key.add:
    per_iteration: {int_alu: 22.506, branch: 3.782, load: 32.811, store: 11.93, fadd_d: 0.001, fmul_d: 9.003, fcmp: 0.003, fmov: 0.005}
    calls: {".isra.0]": 3, "Eigen::internal::transform_right_product_impl::run": 1}
    fit: {workloads: 8, max_error_pct: 25.16}
  slam.key.call:
    per_iteration: {int_alu: 1254.327, int_mul: 0.75, branch: 424.076, load: 458.833, store: 404.873, fadd_d: 7.849, fmul_d: 16.396, fcmp: 4.763, fmov: 6.093, other: 9.199}
    calls: {".isra.0]": 1, ".udivsi3_skip_div0_test": 0.5, "__aeabi_uidivmod": 0.5, "__free": 0.25, "__libc_memalign": 0.25, "__popcountsi2": 0.25, "__sincos": 1, "_int_free": 0.5, "_int_malloc": 0.25, "_int_memalign": 0.25, "_mid_memalign.constprop.0": 0.25, "operator delete": 0.5, "operator new": 0.25, "std::vector::_M_realloc_insert": 0.25, "sw::Slam::add_key_scan": 1, "sw::isometry": 1, "unlink_chunk.constprop.0": 0.625}
    fit: {workloads: 8, max_error_pct: 25.16}
  slam.key.point:
    per_iteration: {int_alu: 14.879, branch: 5.324, load: 5.308, store: 3.238, fcmp: 1.999, other: 0.001}
    fit: {workloads: 8, max_error_pct: 25.16}
  slam.local.call:
    per_iteration: {int_alu: 3818.107, int_mul: 23.516, branch: 1430.686, load: 1404.804, store: 542.513, fadd_d: 11.708, fmul_d: 16.178, fmov: 7.768, other: 209.872}
    calls: {".isra.0]": 1, ".udivsi3_skip_div0_test": 14.203, "__aeabi_uidivmod": 14.203, "__free": 9.313, "__libc_memalign": 9.313, "__popcountsi2": 9.313, "__sincos": 1, "_int_free": 19.373, "_int_malloc": 9.313, "_int_memalign": 9.313, "_mid_memalign.constprop.0": 9.313, "malloc_consolidate": 4.879, "operator delete": 18.626, "operator new": 9.313, "std::vector::_M_realloc_insert": 9.313, "sw::Slam::extract_local_map": 1, "sw::isometry": 1, "systrim.constprop.0": 0.125, "unlink_chunk.constprop.0": 20.239}
    fit: {workloads: 8, max_error_pct: 2.26}
  slam.local.keep:
    per_iteration: {int_alu: 5.156, int_mul: 0.003, branch: 2.671, load: 3.032, store: 2.977, fcmp: 1.309, other: 0.033}
    fit: {workloads: 8, max_error_pct: 2.26}
  slam.local.map:
    per_iteration: {int_alu: 4.004, int_mul: 0.001, branch: 4.553, load: 2.24, store: 0.307, fmul_d: 0.001, fcmp: 6.275, fmov: 0.001, other: 0.008}
    fit: {workloads: 8, max_error_pct: 2.26}
  slam.local.scan:
    per_iteration: {int_alu: 41.575, int_mul: 0.004, branch: 10.982, load: 38.526, store: 16.08, fmul_d: 8.999, fcmp: 9.008, fmov: 3.998, other: 4.008}
    calls: {".isra.0]": 3, "Eigen::internal::transform_right_product_impl::run": 1}
    fit: {workloads: 8, max_error_pct: 2.26}
  slam.match.better:
    per_iteration: {branch: 161.618, load: 115.46, fadd_d: 0.828, fdiv_d: 0.026, fcmp: 1.656, fcvt: 0.012, fmov: 5.144}
    calls: {"__memcpy_neon": 0.468, "memmove": 0.411, "std::vector::operator=": 0.468}
    fit: {workloads: 24, max_error_pct: 0.19}
  slam.match.call:
    per_iteration: {int_alu: 2370.593, branch: 637.252, load: 4393.702, store: 1890.474, fadd_d: 9.31, fmul_d: 753.243, fdiv_d: 0.93, fcmp: 18.62, fcvt: 3.127, fmov: 67.875}
    calls: {".isra.0]": 87.765, ".udivsi3_skip_div0_test": 1.24, "__aeabi_d2ulz": 1, "__aeabi_uidivmod": 1.24, "__free": 2, "__libc_malloc": 0.994, "__libc_memalign": 1, "__popcountsi2": 1, "_int_free": 3, "_int_malloc": 2.305, "_int_memalign": 1, "_mid_memalign.constprop.0": 1, "malloc_consolidate": 0.85, "operator delete": 4, "operator new": 1.994, "std::vector::reserve": 2, "sw::Slam::fast_match": 1, "unlink_chunk.constprop.0": 5.095}
    fit: {workloads: 24, max_error_pct: 0.19}
  slam.match.copy:
    per_iteration: {int_alu: 0.776, int_mul: 0.007, branch: 0.531, load: 0.285, store: 0.378, fadd_d: 0.001, fcmp: 0.001, fmov: 0.006, other: 0.007}
    fit: {workloads: 24, max_error_pct: 0.19}
  slam.match.inside:
    per_iteration: {int_alu: 3.35, int_mul: 1.031, branch: 1.793, load: 4.989, store: 0.994, fmul_d: 0.002, other: 0.031}
    fit: {workloads: 24, max_error_pct: 0.19}
  slam.match.iter:
    per_iteration: {int_alu: 489.478, int_mul: 25.997, fadd_d: 90.893, fcmp: 64.786, fmov: 10.97, other: 62.874}
    calls: {"__libc_malloc": 0.064, "__sincos": 3, "operator new": 0.064}
    fit: {workloads: 24, max_error_pct: 0.19}
  slam.match.point:
    per_iteration: {int_alu: 71.646, int_mul: 1.967, branch: 11.229, load: 10.051, store: 7.032, fadd_d: 3, fmul_d: 4.007, fcvt: 1, other: 9.967}
    calls: {"__lround": 2}
    fit: {workloads: 24, max_error_pct: 0.19}
  slam.scan.beam:
    per_iteration: {int_alu: 5.382, int_mul: 0.003, branch: 2.272, load: 2.118, fcmp: 2, fcvt: 1, other: 0.003}
    fit: {workloads: 8, max_error_pct: 0.18}
  slam.scan.call:
    per_iteration: {int_alu: 190.775, branch: 23.486, load: 104.347, store: 63.852, fcmp: 2, fmov: 1, other: 14.172}
    calls: {"__free": 1, "__libc_memalign": 1, "__popcountsi2": 1, "_int_free": 2, "_int_malloc": 1, "_int_memalign": 1, "_mid_memalign.constprop.0": 1, "operator delete": 2, "operator new": 1, "std::vector::reserve": 1, "sw::Slam::read_scan": 1}
    fit: {workloads: 8, max_error_pct: 0.18}
  slam.scan.point:
    per_iteration: {int_alu: 5.768, branch: 3.829, load: 6.927, store: 5, fmul_d: 2, fcmp: 2}
    calls: {".isra.0]": 1}
    fit: {workloads: 8, max_error_pct: 0.18}
  xillybus.kept_point_q16:
    per_iteration: {int_alu: 18.032, branch: 12.653, load: 12.72, store: 6.057, fcvt: 5.964, other: 0.238}
    calls: {"sw::::qval": 3}
    fit: {workloads: 7, max_error_pct: 0.36, uncharged_per_region: 8905.426}
  xillybus.pack.chunk:
    per_iteration: {int_alu: 19.605, int_mul: 0.995, branch: 9.223, load: 20.06, store: 4.627, fcvt: 0.002, other: 2.997}
    calls: {"::ProbeFiles::account": 2, "::ProbeFiles::write": 1}
    fit: {workloads: 7, max_error_pct: 0.36}
  xillybus.pack.point:
    per_iteration: {int_alu: 21.634, int_mul: 0.997, branch: 12.347, load: 14.369, store: 12.904, fmov: 0.004, other: 0.041}
    calls: {"sw::::fbits": 3.005, "sw::::fval": 1.064}
    fit: {workloads: 7, max_error_pct: 0.36}
  xillybus.pack.point_q16:
    per_iteration: {int_alu: 68.105, int_mul: 1, branch: 33.44, load: 59.537, store: 23.643, fadd_d: 6.007, fmul_d: 3.004, fcmp: 24.029, fcvt: 6.014, fmov: 6.013, simd: 6.007, other: 2.969}
    calls: {"__nearbyint": 3.004, "sw::::qbits": 3.004}
    fit: {workloads: 7, max_error_pct: 0.36}
  xillybus.unpack.chunk:
    per_iteration: {int_alu: 71.479, branch: 27.082, load: 41.168, store: 15.575, other: 1.062}
    calls: {"::ProbeFiles::account": 2, "::ProbeFiles::read": 1, "__memcpy_neon": 2.012, "memmove": 1, "sw::::append_words": 1, "sw::::fval": 0.598}
    fit: {workloads: 7, max_error_pct: 0.36}
  xillybus.unpack.word:
    per_iteration: {int_mul: 0.337, load: 1.089, store: 2.21, fmov: 1.662}
    fit: {workloads: 7, max_error_pct: 0.36}
