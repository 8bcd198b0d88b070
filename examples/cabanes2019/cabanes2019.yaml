# Cabanes et al. (2019), Table I on the ZedBoard: segmentation (occupancy grid + point
# filtering) and box slicing, all-software vs the three HLS IPs over Xillybus.
kind: segmentation
experiment: cabanes2019
platform: ../../configs/platforms/zedboard.yaml
workload:
  cloud: synthetic            # or a KITTI .bin / x,y,z text file, relative to this file
  points: 205300              # Table I
  seed: 1
  # Share of points on objects. With it the synthetic scene keeps 30 % of its points
  # under Table I's segmentation, as KITTI frame hdl64_full_000000 does (measured: 31,884
  # of 106,303 in-map points); chosen from that real frame, not from any published time.
  object_fraction: 0.27
segmentation:                 # Table I
  threshold_m: 0.5
  width_m: 40
  height_m: 40
  grid_width: 120
  grid_height: 120
  box_width_m: 1
  box_height_m: 1
  step_width_m: 1
  box_slicing_input: kept     # the paper: box slicing takes the points filtering kept
software:
  tasks: 2                    # "concurrent tasks": one per A9 core
mapping:
  segmentation: hw
  box_slicing: hw
kernels:
  clock_period_ns: 10         # the paper's only directive
  pipeline: "off"             # all others default
integration:
  kind: xillybus
  # Bytes the program hands to each write()/read(). 12 = one point a call: "The Point
  # Cloud is then streamed point per point to the occupancy grid IP" (section IV.A).
  chunk_bytes: 12
  og_to_pf_fifo_depth: 1024   # AXI4-Stream FIFO from the occupancy grid IP to filtering
