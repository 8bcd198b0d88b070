# FIFO against DMA inside a loop: every attachment from 16 to 64k words a frame, on both
# boards, serial (overlap.yaml double-buffers). The plots draw the loop's time a frame against
# the frame's bytes, a line per attachment, and name where two lines cross.
#   build/cosim sweep examples/stream_loop/crossover.yaml --out results/examples/stream_loop -j2
sweep: stream_loop_crossover
base: kv260.yaml
axes:
  platform: [../../configs/platforms/kv260.yaml, ../../configs/platforms/zedboard.yaml]
  loop.words: {from: 16, to: 65536, factor: 4}
  attach.integration: [xillybus, axis_fifo, axi_dma, axi_dma_acp]
report:
  latency: figures.iteration_us
  lines: {x: loop.bytes_in, by: attach.integration, per: platform}
  plots:
    - {x: loop.bytes_in, y: figures.cpu_busy_us}
