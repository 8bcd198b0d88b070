# What the occupancy grid's resolution changes: 32 to 128 cells a side over the same
# 40 x 40 m (the kernels' BRAM arrays hold 128 x 128), at two cloud sizes. The cells the
# segmentation marks active, the points it keeps, and the hardware time, per point.
sweep: segmentation_grid
base: ../../examples/cabanes2019/cabanes2019.yaml
axes:
  workload.points: [100000, 205300]
zip:
  - segmentation.grid_width: [32, 64, 96, 120, 128]
    segmentation.grid_height: [32, 64, 96, 120, 128]
report:
  latency: figures.hw.total_ms
  plots:
    - {x: segmentation.grid_width, y: workload.kept_points}
    - {x: segmentation.grid_width, y: figures.hw.total_ms}
