# Non-pipelined loops from public Vivado/Vitis HLS synthesis reports, against the rules of
# hls/schedule.h (method and results: hls/HLS_REPORTS.md; checked by tests/hls_reports_test.cpp).
#
# Per loop: where the report and its source are (repository, commit, paths; the source is
# cited, not copied), the tool, part and clock, the report's trip count, iteration latency and
# loop latency as [min, max] (null where the report prints "?"), a description of the body's
# operation chain, and that chain transcribed in hls::OperatorLatency's names, once for the
# iteration the report calls its minimum and once for its maximum.
#
# Chain terms, joined by " + ":
#   NAME         an OperatorLatency field (bram_read, bram_write, fcmp, sitofp, fptosi, imul, loop, ...)
#                (bram_write_chained: a store of a read's data or logic's result, in that state)
#   K*NAME       K of them in sequence
#   max(A,B,..)  chains in parallel: the longest
#   inner        the child loop (the entry whose parent is this one): its trip x its predicted
#                iteration + loop_exit (its header's failing test, once per execution of the loop),
#                with the child's minimum in the parent's minimum and likewise the maximum
#   call:N       a called function's latency as its own report gives it (an input, not a prediction:
#                the rules have no term for a call)
# As hls/SCHEDULE.md does for the EDT's window, an integer compare and the select behind it are
# chained into the state of the read they follow, so they add no term.
#
# difference = reported - predicted, per [min, max]. 0 is agreement; the others are the measured
# disagreements, each with its cause from the report's schedule (*.verbose.sched.rpt) in `why`.

loops:
# --- Vivado HLS 2016.1, Artix-7 xc7a100tcsg324-1 (7-series -1, the Zynq-7000 fabric), 10 ns --------
# 16-bit integers in an internal dual-port BRAM (a global array, ExposeGlobal 0).
- id: bubble_int_inner
  repository: aaron-ev/article-HLS-on-FGPA
  commit: 85683903e9e64743211cf27acb1bd74a60c0a193
  report: VivadoProjects/bubbleSort/solution1/syn/report/bubbleSort_csynth.rpt
  schedule: VivadoProjects/bubbleSort/solution1/.autopilot/db/bubbleSort.verbose.sched.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1.1
  parent: bubble_int_outer
  source: "VivadoProjects/bubbleSort/bubbleSort.cpp:13-22"
  trip: [0, 15]
  reported_iteration: [2, 2]
  reported_latency: [0, 30]
  body: "read A[j] and A[j+1] (both ports), int16 compare, on greater swap them (two writes, both ports)"
  chain: ["bram_read + bram_write_chained + loop", "bram_read + bram_write_chained + loop"]
  difference: [0, 0]
  why: "agrees: the writes are issued in the state the read data arrives in (state 4 holds the loads' second half, the icmp and both stores), as bram_write_chained counts them"
- id: bubble_int_outer
  repository: aaron-ev/article-HLS-on-FGPA
  commit: 85683903e9e64743211cf27acb1bd74a60c0a193
  report: VivadoProjects/bubbleSort/solution1/syn/report/bubbleSort_csynth.rpt
  schedule: VivadoProjects/bubbleSort/solution1/.autopilot/db/bubbleSort.verbose.sched.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1
  source: "VivadoProjects/bubbleSort/bubbleSort.cpp:11-23"
  trip: [16, 16]
  reported_iteration: [2, 32]
  reported_latency: [32, 512]
  body: "the inner loop over j < i, nothing else"
  chain: ["inner + loop", "inner + loop"]
  difference: [0, 0]
  why: "agrees: the inner loop's exit test (its header state runs trip + 1 times; state 3 -> 2) is the rules' loop_exit"
- id: bubble_n5_inner
  repository: aaron-ev/article-HLS-on-FGPA
  commit: 977e0147108042d831c8c30ec4bc3637d7ed6862
  report: VivadoProjects/bubbleSort/solution1/syn/report/bubbleSort_csynth.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1.1
  parent: bubble_n5_outer
  source: "VivadoProjects/bubbleSort/bubbleSort.cpp:13-22"
  trip: [0, 4]
  reported_iteration: [2, 2]
  reported_latency: [0, 8]
  body: "as bubble_int_inner, with 5 elements (a separate synthesis of the same body)"
  chain: ["bram_read + bram_write_chained + loop", "bram_read + bram_write_chained + loop"]
  difference: [0, 0]
  why: "agrees, as bubble_int_inner"
- id: bubble_n5_outer
  repository: aaron-ev/article-HLS-on-FGPA
  commit: 977e0147108042d831c8c30ec4bc3637d7ed6862
  report: VivadoProjects/bubbleSort/solution1/syn/report/bubbleSort_csynth.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1
  source: "VivadoProjects/bubbleSort/bubbleSort.cpp:11-23"
  trip: [5, 5]
  reported_iteration: [2, 10]
  reported_latency: [10, 50]
  body: "the inner loop, nothing else"
  chain: ["inner + loop", "inner + loop"]
  difference: [0, 0]
  why: "agrees: the inner loop's exit test is loop_exit"
- id: insertion_int_inner
  repository: aaron-ev/article-HLS-on-FGPA
  commit: 85683903e9e64743211cf27acb1bd74a60c0a193
  report: VivadoProjects/insertionSort/solution1/syn/report/insertionSort_csynth.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1.1
  parent: insertion_int_outer
  source: "VivadoProjects/insertionSort/insertionSort.cpp:11-20"
  trip: [1, 255]
  reported_iteration: [2, 2]
  reported_latency: [2, 510]
  body: "read A[j] and A[j+1], int16 compare, on greater swap them (two writes)"
  chain: ["bram_read + bram_write_chained + loop", "bram_read + bram_write_chained + loop"]
  difference: [0, 0]
  why: "agrees: the writes share the state of the read data, as in bubble_int_inner"
- id: insertion_int_outer
  repository: aaron-ev/article-HLS-on-FGPA
  commit: 85683903e9e64743211cf27acb1bd74a60c0a193
  report: VivadoProjects/insertionSort/solution1/syn/report/insertionSort_csynth.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1
  source: "VivadoProjects/insertionSort/insertionSort.cpp:9-21"
  trip: [255, 255]
  reported_iteration: [4, 512]
  reported_latency: [1020, 130560]
  body: "the inner loop, nothing else"
  chain: ["inner + loop", "inner + loop"]
  difference: [0, 0]
  why: "agrees: the inner loop's exit test is loop_exit"
- id: selection_int_inner
  repository: aaron-ev/article-HLS-on-FGPA
  commit: 85683903e9e64743211cf27acb1bd74a60c0a193
  report: VivadoProjects/selectionSort/solution1/syn/report/selectionSort_csynth.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1.1
  parent: selection_int_outer
  source: "VivadoProjects/selectionSort/selectionSort.cpp:15-22"
  trip: [1, 255]
  reported_iteration: [2, 2]
  reported_latency: [2, 510]
  body: "read A[j], int16 compare with the running minimum (a register), select the new minimum and its index; no write"
  chain: ["bram_read + loop", "bram_read + loop"]
  difference: [0, 0]
  why: "agrees; the same form as the EDT's window iteration"
- id: selection_int_outer
  repository: aaron-ev/article-HLS-on-FGPA
  commit: 85683903e9e64743211cf27acb1bd74a60c0a193
  report: VivadoProjects/selectionSort/solution1/syn/report/selectionSort_csynth.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1
  source: "VivadoProjects/selectionSort/selectionSort.cpp:11-27"
  trip: [255, 255]
  reported_iteration: [7, 515]
  reported_latency: [1785, 131325]
  body: "read A[i] as the first minimum; the inner loop; swap A[i] with A[index_min] (read both, write both)"
  chain: ["bram_read + inner + bram_read + bram_write + loop", "bram_read + inner + bram_read + bram_write + loop"]
  difference: [0, 0]
  why: "agrees: the inner loop's exit test is loop_exit (state 4 runs once more, and issues the swap's reads); the swap's read data and first store share state 6, the second store takes state 7, so the swap costs read 1 + write 1 as the rules count it"
- id: maxheap_int
  repository: aaron-ev/article-HLS-on-FGPA
  commit: 85683903e9e64743211cf27acb1bd74a60c0a193
  report: VivadoProjects/heapSort/solution1/syn/report/heapSort_maxHeapify_noRecurv_csynth.rpt
  schedule: VivadoProjects/heapSort/solution1/.autopilot/db/heapSort_maxHeapify_noRecurv.verbose.sched.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1
  source: "VivadoProjects/heapSort/heapSort.cpp:35-58"
  trip: [0, 256]
  reported_iteration: [6, 7]
  reported_latency: [0, 1792]
  body: "read A[current], A[left]; compare, select current; read A[current], A[right] at the selected index; compare, select; if current != startA swap A[current] and A[startA] (read both, write both)"
  chain: ["bram_read + bram_read + loop", "bram_read + bram_read + bram_read + bram_write_chained + loop"]
  difference: [3, 3]
  why: "each read whose address is the select just computed waits a state for its issue (states 4 and 6: the load data, icmp and select fill state 3 and 5 to 6.85 ns), +2; the branches rejoin in a state of their own (state 8), +1; the swap's writes share the state of its read data (bram_write_chained)"
- id: heap_int_build
  repository: aaron-ev/article-HLS-on-FGPA
  commit: 85683903e9e64743211cf27acb1bd74a60c0a193
  report: VivadoProjects/heapSort/solution1/syn/report/heapSort_csynth.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1
  source: "VivadoProjects/heapSort/heapSort.cpp:16-19"
  trip: [128, 128]
  reported_iteration: [3, 1795]
  reported_latency: [384, 229760]
  body: "call maxHeapify (its report: latency 1 to 1793, its loop's latency + 1 for the loop's exit test)"
  chain: ["call:1 + loop", "call:1793 + loop"]
  difference: [1, 1]
  why: "a call costs one caller state beyond the callee's latency (the ap_start/ap_done handshake)"
- id: heap_int_sort
  repository: aaron-ev/article-HLS-on-FGPA
  commit: 85683903e9e64743211cf27acb1bd74a60c0a193
  report: VivadoProjects/heapSort/solution1/syn/report/heapSort_csynth.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 2
  source: "VivadoProjects/heapSort/heapSort.cpp:20-29"
  trip: [256, 256]
  reported_iteration: [6, 1798]
  reported_latency: [1536, 460288]
  body: "swap A[0] and A[i] (read both, write both), then call maxHeapify (latency 1 to 1793)"
  chain: ["bram_read + bram_write_chained + call:1 + loop", "bram_read + bram_write_chained + call:1793 + loop"]
  difference: [3, 3]
  why: "+1 the call's handshake state, as in heap_int_build; +2 not resolved (no schedule report of this function is committed): with the swap's stores chained into their read data's state, as in maxheap_int, two states are unaccounted for"
# 32-bit floats in a top-level array argument (an ap_memory port, RAM read latency 1).
- id: insertion_float_inner
  repository: aaron-ev/article-HLS-on-FGPA
  commit: ccafb36f22e53fde843dc171a1b05609747c65d1
  report: VivadoProjects/insertion_sort/solution1/syn/report/insertion_sort_csynth.rpt
  schedule: VivadoProjects/insertion_sort/solution1/.autopilot/db/insertion_sort.verbose.sched.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1.1
  parent: insertion_float_outer
  source: "VivadoProjects/insertion_sort/solution1/.autopilot/db/insertion_sort.pragma.0.c:224-233"
  trip: [1, 47]
  reported_iteration: [3, 3]
  reported_latency: [3, 141]
  body: "read A[j] and A[j+1], float compare (fcmp ogt), on greater swap them (two writes)"
  chain: ["bram_read + fcmp + bram_write_chained + loop", "bram_read + fcmp + bram_write_chained + loop"]
  difference: [0, 0]
  why: "agrees: the fcmp (6.37 ns) cannot chain behind the port's read data, so it takes its own state, as the rules say; the two stores, of the read data, share that state (state 5, 7.74 ns)"
- id: insertion_float_outer
  repository: aaron-ev/article-HLS-on-FGPA
  commit: ccafb36f22e53fde843dc171a1b05609747c65d1
  report: VivadoProjects/insertion_sort/solution1/syn/report/insertion_sort_csynth.rpt
  schedule: VivadoProjects/insertion_sort/solution1/.autopilot/db/insertion_sort.verbose.sched.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1
  source: "VivadoProjects/insertion_sort/solution1/.autopilot/db/insertion_sort.pragma.0.c:222-234"
  trip: [47, 47]
  reported_iteration: [5, 143]
  reported_latency: [235, 6721]
  body: "the inner loop, nothing else"
  chain: ["inner + loop", "inner + loop"]
  difference: [0, 0]
  why: "agrees: the inner loop's exit test (state 3 -> 2) is loop_exit"
- id: selection_float_inner
  repository: aaron-ev/article-HLS-on-FGPA
  commit: ccafb36f22e53fde843dc171a1b05609747c65d1
  report: VivadoProjects/selection_sort/solution1/syn/report/selection_sort_csynth.rpt
  schedule: VivadoProjects/selection_sort/solution1/.autopilot/db/selection_sort.verbose.sched.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1.1
  parent: selection_float_outer
  source: "VivadoProjects/selection_sort/solution1/.autopilot/db/selection_sort.pragma.0.c:220-227"
  trip: [1, 47]
  reported_iteration: [8, 8]
  reported_latency: [8, 376]
  body: "the running minimum is an unsigned int, so each iteration converts it to float (uitofp, 6 stages) while A[j] is read, compares (fcmp olt), and on less converts A[j] back to unsigned (fptoui) and selects it"
  chain: ["max(bram_read,sitofp) + fcmp + fptosi + loop", "max(bram_read,sitofp) + fcmp + fptosi + loop"]
  difference: [0, 0]
  why: "agrees (states 5-12); the uitofp is the rules' sitofp (5), the fptoui their fptosi (1)"
- id: selection_float_outer
  repository: aaron-ev/article-HLS-on-FGPA
  commit: ccafb36f22e53fde843dc171a1b05609747c65d1
  report: VivadoProjects/selection_sort/solution1/syn/report/selection_sort_csynth.rpt
  schedule: VivadoProjects/selection_sort/solution1/.autopilot/db/selection_sort.verbose.sched.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1
  source: "VivadoProjects/selection_sort/solution1/.autopilot/db/selection_sort.pragma.0.c:216-232"
  trip: [47, 47]
  reported_iteration: [18, 386]
  reported_latency: [846, 18142]
  body: "read A[i] and convert it to unsigned (the first minimum); the inner loop; swap through an unsigned temporary (read A[i] and A[index_min], convert the temporary back to float, two stores)"
  chain: ["bram_read + fptosi + inner + max(bram_read,sitofp) + 2*bram_write + loop", "bram_read + fptosi + inner + max(bram_read,sitofp) + 2*bram_write + loop"]
  difference: [-1, -1]
  why: "the inner loop's exit-test state (5) also issues the conversion's first stage, so here it costs nothing where loop_exit counts 1; the two stores go to the one port in two states (17, 18), where the rules' write = 1 is right"
- id: shell_float
  repository: aaron-ev/article-HLS-on-FGPA
  commit: ccafb36f22e53fde843dc171a1b05609747c65d1
  report: VivadoProjects/shellSort/solution1/syn/report/shellSort_csynth.rpt
  schedule: VivadoProjects/shellSort/solution1/.autopilot/db/shellSort.verbose.sched.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1
  source: "VivadoProjects/shellSort/solution1/.autopilot/db/shellSort.pragma.0.c:1236-1247"
  trip: null
  reported_iteration: [5, 5]
  reported_latency: null
  body: "a data-dependent walk (gnome sort) - read A[index] and A[index-1], fcmp oge, then step on or swap the two (read both again, write both) and step back"
  chain: ["bram_read + fcmp + bram_read + bram_write_chained + loop", "bram_read + fcmp + bram_read + bram_write_chained + loop"]
  difference: [1, 1]
  why: "states 2-6: the header (2) computes the index with a select, and the reads it addresses are issued in the next state (3), +1, as maxheap_int's reads behind a select; then the data (4), the fcmp with the second reads' issue (5), and their data with both stores chained (6)"
- id: maxheap_float
  repository: aaron-ev/article-HLS-on-FGPA
  commit: ccafb36f22e53fde843dc171a1b05609747c65d1
  report: VivadoProjects/heapSort/solution1/syn/report/heapSort_noRecurv_maxHeapify_noRecurv_csynth.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1
  source: "VivadoProjects/heapSort/solution1/.autopilot/db/heapSort.pragma.0.c:1164-1181"
  trip: [0, 48]
  reported_iteration: [8, 16]
  reported_latency: [0, 768]
  body: "as maxheap_int on floats (fcmp olt); the swap goes through an int32 temporary (fptosi, then sitofp back)"
  chain: ["bram_read + fcmp + bram_read + fcmp + loop", "bram_read + fcmp + bram_read + fcmp + bram_read + fptosi + sitofp + bram_write + loop"]
  difference: [3, 3]
  why: "the select behind each fcmp, and the read it addresses, wait for the state after the fcmp (states 5 and 8), +2; the branches rejoin in a state of their own (state 17), +1; the swap (states 9-16) is read 1 + fptosi 1 + sitofp 5 + write 1 as the rules count it, so the +3 stays"
- id: heap_float_build
  repository: aaron-ev/article-HLS-on-FGPA
  commit: ccafb36f22e53fde843dc171a1b05609747c65d1
  report: VivadoProjects/heapSort/solution1/syn/report/heapSort_noRecurv_csynth.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1
  source: "VivadoProjects/heapSort/solution1/.autopilot/db/heapSort.pragma.0.c:1149-1153"
  trip: [24, 24]
  reported_iteration: [3, 771]
  reported_latency: [72, 18504]
  body: "call maxHeapify (its report: latency 1 to 769, its loop's latency + 1)"
  chain: ["call:1 + loop", "call:769 + loop"]
  difference: [1, 1]
  why: "the call's handshake state, as in heap_int_build"
- id: heap_float_sort
  repository: aaron-ev/article-HLS-on-FGPA
  commit: ccafb36f22e53fde843dc171a1b05609747c65d1
  report: VivadoProjects/heapSort/solution1/syn/report/heapSort_noRecurv_csynth.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 2
  source: "VivadoProjects/heapSort/solution1/.autopilot/db/heapSort.pragma.0.c:1154-1158"
  trip: [48, 48]
  reported_iteration: [13, 781]
  reported_latency: [624, 37488]
  body: "swap A[i] and A[0] through an int32 temporary (read both, fptosi, store, sitofp, store), then call maxHeapify (latency 1 to 769)"
  chain: ["bram_read + fptosi + sitofp + bram_write + call:1 + loop", "bram_read + fptosi + sitofp + bram_write + call:769 + loop"]
  difference: [3, 3]
  why: "+1 the call's handshake state; +2 not resolved (no schedule report of this function is committed)"
- id: bubble_float_inner
  repository: aaron-ev/article-HLS-on-FGPA
  commit: 466c26dbc50ff9fc50970e91bac0e467e14b10a6
  report: VivadoProjects/bubbleSort/solution1/syn/report/bubbleSort_csynth.rpt
  schedule: VivadoProjects/bubbleSort/solution1/.autopilot/db/bubbleSort.verbose.sched.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1.1
  parent: bubble_float_outer
  source: "VivadoProjects/bubbleSort/solution1/.autopilot/db/bubbleSort.pragma.0.c:681-685 (swap 667-673)"
  trip: [0, 47]
  reported_iteration: [4, 10]
  reported_latency: [0, 470]
  body: "read A[j] and A[j+1], fcmp ogt; on greater swap them through an int32 temporary (fptosi, store, sitofp, store); the minimum is the path without the swap"
  chain: ["bram_read + fcmp + loop", "bram_read + fcmp + fptosi + sitofp + bram_write + loop"]
  difference: [1, 0]
  why: "without the swap the branches rejoin in a state of their own (state 12), +1; with it the store after the sitofp is in that state (the conversion's result is registered), where the rules' write = 1 is right"
- id: bubble_float_outer
  repository: aaron-ev/article-HLS-on-FGPA
  commit: 466c26dbc50ff9fc50970e91bac0e467e14b10a6
  report: VivadoProjects/bubbleSort/solution1/syn/report/bubbleSort_csynth.rpt
  schedule: VivadoProjects/bubbleSort/solution1/.autopilot/db/bubbleSort.verbose.sched.rpt
  tool: Vivado HLS 2016.1
  part: xc7a100tcsg324-1
  clock_ns: 10
  loop: Loop 1
  source: "VivadoProjects/bubbleSort/solution1/.autopilot/db/bubbleSort.pragma.0.c:679-686"
  trip: [48, 48]
  reported_iteration: [2, 472]
  reported_latency: [96, 22656]
  body: "the inner loop, nothing else"
  chain: ["inner + loop", "inner + loop"]
  difference: [0, 0]
  why: "agrees: the inner loop's exit test (state 3 -> 2) is loop_exit"
# --- Vivado HLS 2020.1, Zynq-7000 xc7z020-clg400-1, 10 ns: the part and clock of hls/schedule.h ------
- id: cordic_float
  repository: xupsh/pp4fpgas-cn-hls
  commit: 83a33b5aa7b01a408728a345a494afb3fa2fae30
  report: projects/CORDIC/cordic/HLS/cordic/cordiccar2pol/solution1/syn/report/cordiccart2pol_csynth.rpt
  schedule: projects/CORDIC/cordic/HLS/cordic/cordiccar2pol/solution1/.autopilot/db/cordiccart2pol.verbose.sched.rpt
  tool: Vivado HLS 2020.1
  part: xc7z020-clg400-1
  clock_ns: 10
  loop: cordiccart2pol_label0
  source: "projects/CORDIC/cordic/HLS/cordic/cordiccart2pol.cpp:39-51"
  trip: [16, 16]
  reported_iteration: [15, 15]
  reported_latency: [240, 240]
  body: "float CORDIC step - fcmp currenty < 0 gives the sign (the int +-1 folds into a select of +-1.0f) while the step's factor and angle come from ROMs; x and y each take a product by the sign, a product by the factor and a subtract or add (fmul, fmul, fadd in sequence); the angle accumulates a product and an add in parallel"
  chain: ["max(fcmp,bram_read) + fmul + fmul + fadd + loop", "max(fcmp,bram_read) + fmul + fmul + fadd + loop"]
  difference: [3, 3]
  why: "the cores have the table's latencies (the schedule report's FCmp 1, FMul 3, FAddSub 4), but each result is used in the state after its core's last stage, so a dependent chain of cores takes the sum of latency + 1 - here 2 + 4 + 4 + 5 = 15 states (4 to 18), where the rules count 1 + 3 + 3 + 4 and a loop state that is really the fcmp's first"
# --- Vitis HLS 2023.2, Zynq-7000 xc7z020-clg400-1, 10 ns (default uncertainty 2.7 ns) ---------------
- id: nms_cluster_inner
  repository: xiongxiongz/hls_cluster_nms
  commit: 6757e08d61bbb341bbb66ce8529a40b7921a6278
  report: solution1/syn/report/nms_csynth.rpt
  schedule: solution1/.autopilot/db/nms.verbose.sched.rpt
  tool: Vitis HLS 2023.2
  part: xc7z020-clg400-1
  clock_ns: 10
  loop: VITIS_LOOP_89_9
  source: "src/nms_impl.cpp:89-92"
  trip: [0, 98]
  reported_iteration: [9, 9]
  reported_latency: [0, 882]
  body: "read a box's score (BRAM) and fcmp it with 0; index j*100 + i - map_arr[j] (a DSP multiply-add and a ROM read); read the IoU there (BRAM), fcmp with the running maximum (a register); and, select"
  chain: ["max(bram_read + fcmp, imul + bram_read + fcmp) + loop", "max(bram_read + fcmp, imul + bram_read + fcmp) + loop"]
  difference: [5, 5]
  why: "the multiply-add is a 3-stage DSP (mac_muladd_7ns_7ns_7ns_13_4_1, bind report latency 3), +2 over the rules' imul; the subtract and the IoU read's issue take a state each, +1; the fcmp is 2 stages and cannot chain behind the read data at 7.3 ns, +2 (states 446-454)"
