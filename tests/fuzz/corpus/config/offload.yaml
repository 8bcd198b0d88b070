# One offload of a kernel's input, co-simulated through one way of attaching the kernel
# to the Zynq PS: the unit the FIFO-vs-DMA study (configs/studies/fifo_vs_dma.yaml)
# sweeps over transfer sizes and integrations. `cosim run` it on its own to see one split.
experiment: offload
kind: offload
platform: ../platforms/zedboard.yaml
offload:
  kernel: edt                 # og (the occupancy grid of the segmentation) or edt
  words: 4096                 # words the PS sends: og 6 + 3 a point, edt 2 + 1 a cell
  integration: axi_dma        # xillybus, axis_fifo, axi_dma, axi_dma_acp
  seed: 1
  og_grid: 32                 # og answers og_grid^2 words
  xillybus_chunk_bytes: 4096  # bytes a write() / read() call
axis_fifo:                    # the AXI4-Stream FIFO core (PG080) as the block design sets it
  tx_depth_words: {value: 8192, source: "PG080: C_TX_FIFO_DEPTH, a Vivado option from 512 to 128k words; 8k words (32 kB) chosen here"}
  rx_depth_words: {value: 8192, source: "PG080: C_RX_FIFO_DEPTH, as above; a received packet holds at most depth - 4 words"}
  receive: store_and_forward  # or cut_through: read as it arrives, a packet may outgrow the FIFO
  rx_full_threshold_words: {value: 4096, source: "PG080: C_RX_FIFO_PF_THRESHOLD, a Vivado option; half the FIFO chosen here (cut-through's driver waits for it)"}
