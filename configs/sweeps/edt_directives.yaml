# What do Table 7's directives buy the KV260's EDT IP, and what do they cost? The
# window loop unrolled by 8 over a grid partitioned cyclic by 8, and the output loop
# merged into processing, against the default directives, for museum halls whose local
# maps make grids from about 200 to 400 cells a side. 300 scans a point (the full 1000
# take three times as long, with the same shape).
sweep: edt_directives
base: ../../examples/nus2024/nus2024.yaml
axes:
  accelerator.unroll: [1, 8]
  accelerator.loop_merge: [false, true]
  workload.hall_m: [20, 30, 38]
  workload.count: [300]
report:
  latency: accelerator.cosim_all_scans.total_s
  plots:
    - {x: workload.hall_m, y: accelerator.cosim_all_scans.total_s}
