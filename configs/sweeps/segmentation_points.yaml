# How does the ZedBoard pipeline's advantage scale with the cloud? Point counts from a
# sparse 16-beam frame to a dense 128-beam one, with box slicing on the FPGA or left on
# the A9 (the segmentation is on the FPGA in both).
sweep: segmentation_points
base: ../../examples/cabanes2019/cabanes2019.yaml
axes:
  workload.points: [25000, 50000, 100000, 205300, 400000]
  mapping.box_slicing: [hw, sw]
report:
  latency: figures.hw.total_ms    # the accelerated system's total
  plots:
    - {x: workload.points, y: figures.hw.total_ms}
    - {x: workload.points, y: figures.speedup.total}
