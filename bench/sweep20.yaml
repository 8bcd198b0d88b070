# The -j benchmark's sweep (scripts/bench_sweep.sh): 20 full runs of the ZedBoard
# segmentation, 40k to 230k points.
sweep: bench20
base: ../examples/cabanes2019/cabanes2019.yaml
axes:
  workload.points: {from: 40000, to: 230000, step: 10000}
report:
  latency: figures.hw.total_ms
