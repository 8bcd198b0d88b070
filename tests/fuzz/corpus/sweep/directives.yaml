# What pipelining the segmentation kernels buys, and when. Their loops under #pragma HLS
# PIPELINE (occupancy grid: points at an interval of 6 cycles instead of 32; point
# filtering: 3 instead of 28 to 30; box slicing: its box loop only, 4 a box instead of 5;
# hls/SCHEDULE.md), with the paper's one Xillybus call
# per point (12-byte writes) and with 4 kB writes.
sweep: directives
base: ../../examples/cabanes2019/cabanes2019.yaml
axes:
  kernels.pipeline: ["off", og, og+pf, og+pf+bs]
  integration.chunk_bytes: [12, 4096]
report:
  latency: figures.hw.total_ms
  plots:
    - {x: integration.chunk_bytes, y: figures.hw.og_ms}
