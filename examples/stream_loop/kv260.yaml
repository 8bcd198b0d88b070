# The YAML-only loop (apps/stream_loop) on the KV260: 100 frames, each 49,152 cycles of
# PS work to make a frame, a 4,096-sample FIR offload, the result consumed. Change
# attach.integration to compare attachments; loop.overlap: true double-buffers.
#   build/cosim run examples/stream_loop/kv260.yaml --out /tmp/loop
kind: stream_loop
experiment: fir-frames-kv260
platform: ../../configs/platforms/kv260.yaml
loop:
  iterations: 100
  kernel: fir
  words: 4096
  seed: 1
  work: {cycles: 49152, source: "assumed: 49,152 multiply-adds a frame at one a cycle (a stand-in for your own code)"}
  consume: {cycles: 4096, source: "assumed: one cycle a result word"}
  overlap: false
attach:
  integration: axi_dma        # xillybus, axis_fifo, axi_dma, axi_dma_acp
  binding: direct             # or tlm
axis_fifo:
  tx_depth_words: {value: 8192, source: "PG080: C_TX_FIFO_DEPTH, 512 to 128k words; 8k chosen here"}
  rx_depth_words: {value: 8192, source: "PG080: C_RX_FIFO_DEPTH; a received packet holds at most depth - 4 words"}
  receive: store_and_forward
