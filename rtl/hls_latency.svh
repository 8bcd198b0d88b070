// The operator latencies every kernel's schedule is derived from: hls/schedule.h's
// OperatorLatency (kZynq7000At100MHz), in cycles at 100 MHz on a Zynq-7000. Included
// inside each kernel module, so that the table is written once on this side as well;
// tests/rtl_equivalence_test.cpp fails if a kernel's cycles leave the C++ schedule's.
/* verilator lint_off UNUSEDPARAM */
localparam int L_FADD = 4;       // fadd / fsub
localparam int L_FMUL = 3;
localparam int L_FDIV = 15;
localparam int L_FSQRT = 15;    // fsqrt (the document-form EDT, rtl/edt_doc_kernel.sv)
localparam int L_FCMP = 1;
localparam int L_SITOFP = 5;
localparam int L_FPTOSI = 1;
// The Q16.16 datapath: the 48-by-32-bit sequential divider, the two-DSP product, and
// single-cycle integer adds and compares.
localparam int L_SDIV48 = 52;
localparam int L_IMUL_WIDE = 2;
localparam int L_IADD = 1;
localparam int L_ICMP = 1;
/* verilator lint_on UNUSEDPARAM */
