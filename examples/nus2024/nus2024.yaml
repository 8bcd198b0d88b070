# The NUS document (Lynthia and Jain, 2023/24): scan-to-map 2D LIDAR SLAM on the desktop
# and on the Kria KV260, with the EDT moved to an HLS IP behind an AXI DMA.
experiment: nus2024
kind: slam
platforms:
  desktop: ../../configs/platforms/desktop.yaml
  kria: ../../configs/platforms/kv260.yaml
  esp32: ../../configs/platforms/esp32s3.yaml
  # The document states no compiler flags (GCC with none compiles at -O0): the report sets
  # each of these builds beside the desktop's own (examples/nus2024/desktop_builds.h).
  desktop_other_mixes: [x86_64-gcc12-O0]
workload:
  scans: synthetic            # or a CSV (one scan a row) or a CARMEN .log
  count: 1000                 # the document profiles 1000 scans
  seed: 1
  # A 38 m hall: a scan's local map then spans about 40 m, so the fine (0.1 m) local grid
  # is about the 400 x 400 cells the document's EDT2 input was.
  hall_m: 38
  # On a log with odometry (CARMEN), seeded noise on its increments makes the prior noisy
  # in a known way; summary.json then gives trajectory.prior_ate_rmse_m beside ate_rmse_m:
  # odometry_noise: {translation: 0.05, rotation_deg_per_m: 2, seed: 1}
slam:
  pixel_m: 0.2                # coarse grid; the fine one is half (MATLAB LaserSLAM)
  border_m: 1
  max_dist: 10                # the document's maxDist
  edt: bounded                # the document's euclidean_distance_transform2
  # When the fine grid (euclidean_distance_transform2's, FastMatch2's) is built: every_scan,
  # before each refinement match (LaserSLAM main.m's commented-out line), or key_scans,
  # with the coarse grid after a key scan (main.m as it runs). every_scan is the reading
  # Figure 9's 13-to-1 transforms, 15.3.2's per-scan EDT2 and Table 8's 400 x 400 input
  # a scan support; REPRODUCTION.md shows both (examples/nus2024/figure9.h).
  fine_grid: every_scan
accelerator:
  integration: axi_dma        # or axis_fifo: the AXI4-Stream FIFO by programmed I/O (15.3.4.2)
  dma_demo_words: 8294400     # 3840 x 2160, PYNQ's DMA demo
  hls_map_side: 10            # the document's C/RTL co-simulation map
  cosim_grid_side: 120        # a crop of a real grid offloaded through the co-simulation
  tlast: connected            # unconnected: the document's Figure 15 failure (exit 3)
  # The EDT IP's directives, the document's Table 7 (the report adds all three beside them):
  unroll: 1                   # loop unroll + array partition: 1 (default directives) or 8
  loop_merge: false           # true: the output loop merged into processing
  # The Verilated EDT kernel at full size against the IP's model the totals use: the
  # largest grid the SLAM builds and `draws` more drawn with `seed`, offloaded under the
  # default directives and Table 7's; over 0.1 % apart is a simulation fault (exit 3).
  # Without this key the check does not run.
  rtl_full_size: {draws: 2, seed: 1}
axis_fifo:                    # the AXI4-Stream FIFO core (PG080), used with integration: axis_fifo
  tx_depth_words: {value: 8192, source: "PG080: C_TX_FIFO_DEPTH, a Vivado option from 512 to 128k words; 8k words (32 kB) chosen here"}
  rx_depth_words: {value: 8192, source: "PG080: C_RX_FIFO_DEPTH, as above"}
  receive: cut_through        # a map (up to 640 kB) is longer than any receive FIFO
  rx_full_threshold_words: {value: 4096, source: "PG080: C_RX_FIFO_PF_THRESHOLD, a Vivado option; half the FIFO chosen here"}
