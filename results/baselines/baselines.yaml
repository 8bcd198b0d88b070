# The experiments `cosim check` regresses (CI runs it). Kernel cycle counts must equal the
# baseline exactly; modelled times may move by time_tolerance (relative), no more.
# Small configurations, to keep CI quick; after an intended change, `cosim check --update`
# and commit the diff of the NAME.json files.
baselines:
  segmentation_small:
    config: segmentation_small.yaml
    time_tolerance: 0.001
  slam_small:
    config: slam_small.yaml
    time_tolerance: 0.001
  offload_xillybus:
    config: offload_xillybus.yaml
    time_tolerance: 0.001
  offload_axis_fifo:
    config: offload_axis_fifo.yaml
    time_tolerance: 0.001
  offload_axi_dma:
    config: offload_axi_dma.yaml
    time_tolerance: 0.001
  offload_axi_dma_acp:
    config: offload_axi_dma_acp.yaml
    time_tolerance: 0.001
  stream_loop_kv260:
    config: stream_loop_kv260.yaml
    time_tolerance: 0.001
