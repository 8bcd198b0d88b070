# The NUS document (Lynthia and Jain, 2023/24): scan-to-map 2D LIDAR SLAM on the desktop
# and on the Kria KV260, with the EDT moved to an HLS IP behind an AXI DMA.
experiment: nus2024-small
kind: slam
platforms:
  desktop: ../../configs/platforms/desktop.yaml
  kria: ../../configs/platforms/kv260.yaml
  esp32: ../../configs/platforms/esp32s3.yaml
workload:
  scans: synthetic            # or a CSV (one scan a row) or a CARMEN .log
  count: 40                 # the document profiles 1000 scans
  seed: 1
  # A 38 m hall: a scan's local map then spans about 40 m, so the fine (0.1 m) local grid
  # is about the 400 x 400 cells the document's EDT2 input was.
  hall_m: 38
slam:
  pixel_m: 0.2                # coarse grid; the fine one is half (MATLAB LaserSLAM)
  border_m: 1
  max_dist: 10                # the document's maxDist
  edt: bounded                # the document's euclidean_distance_transform2
accelerator:
  dma_demo_words: 100000     # 3840 x 2160, PYNQ's DMA demo
  hls_map_side: 10            # the document's C/RTL co-simulation map
  cosim_grid_side: 120        # a crop of a real grid offloaded through the co-simulation
  tlast: connected            # unconnected: the document's Figure 15 failure (exit 3)
  unroll: 1                   # the EDT IP's UNROLL: 1 (default directives) or 8 (Table 7)
