# Serial against double-buffered: the same 4,096-word frames through every attachment on
# both boards, with the PS's work overlapping the transfer or not.
#   build/cosim sweep examples/stream_loop/overlap.yaml --out results/examples/stream_loop_overlap -j2
sweep: stream_loop_overlap
base: kv260.yaml
axes:
  platform: [../../configs/platforms/kv260.yaml, ../../configs/platforms/zedboard.yaml]
  attach.integration: [xillybus, axis_fifo, axi_dma, axi_dma_acp]
  loop.overlap: [false, true]
report:
  latency: figures.iteration_us
