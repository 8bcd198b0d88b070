# cosim check: one offload of edt through axi_dma (the FIFO-vs-DMA study's unit), its kernel's cycles and its split.
experiment: offload_axi_dma
kind: offload
platform: ../../configs/platforms/zedboard.yaml
offload:
  kernel: edt                 # any declared kernel variant (`cosim kernels` lists them): og, edt, ...
  words: 1024                 # beats the input generator makes: og 6 + 3 a point, edt 2 + 1 a cell
  integration: axi_dma        # xillybus, axis_fifo, axi_dma, axi_dma_acp
  # binding: direct          # or tlm: the PS's register port and the DMA's memory through TLM-2.0 sockets
  seed: 1
  options: {grid: 32}         # the kernel's input generator's: og answers grid^2 words
  # input: FILE               # the input from a file instead (.bin/.raw, .csv, .npy), beside this one
  # reference: FILE           # what the kernel must answer, if not its golden model
  xillybus_chunk_bytes: 4096  # bytes a write() / read() call
  xillybus_tlast: never       # or on_close: the last word before close() carries TLAST
axis_fifo:                    # the AXI4-Stream FIFO core (PG080) as the block design sets it
  tx_depth_words: {value: 8192, source: "PG080: C_TX_FIFO_DEPTH, a Vivado option from 512 to 128k words; 8k words (32 kB) chosen here"}
  rx_depth_words: {value: 8192, source: "PG080: C_RX_FIFO_DEPTH, as above; a received packet holds at most depth - 4 words"}
  receive: store_and_forward  # or cut_through: read as it arrives, a packet may outgrow the FIFO
  rx_full_threshold_words: {value: 4096, source: "PG080: C_RX_FIFO_PF_THRESHOLD, a Vivado option; half the FIFO chosen here (cut-through's driver waits for it)"}
