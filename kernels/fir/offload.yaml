# One offload of the FIR example (README "Add your own kernel"): `cosim run` it, or sweep
# it with fifo_vs_dma.yaml beside it.
experiment: fir_offload
kind: offload
platform: ../../configs/platforms/zedboard.yaml
offload:
  kernel: fir                 # fir (32-bit stream) or fir64 (64-bit: set axi_dma.stream_width_bits: 64)
  words: 4096                 # beats: 4096 samples on 32 bits, 8192 on 64
  integration: axi_dma        # xillybus, axis_fifo, axi_dma, axi_dma_acp
  seed: 1
  # input: samples.npy        # or a file: .bin/.raw, .csv (a sample a beat on 32 bits), .npy (int32)
  xillybus_chunk_bytes: 4096
  xillybus_tlast: on_close    # the FIR ends its packet on TLAST; Xillybus has none of its own
axis_fifo:
  tx_depth_words: {value: 8192, source: "PG080: C_TX_FIFO_DEPTH, a Vivado option from 512 to 128k words; 8k words (32 kB) chosen here"}
  rx_depth_words: {value: 8192, source: "PG080: C_RX_FIFO_DEPTH, as above; a received packet holds at most depth - 4 words"}
  receive: store_and_forward
  rx_full_threshold_words: {value: 4096, source: "PG080: C_RX_FIFO_PF_THRESHOLD, a Vivado option; half the FIFO chosen here"}
