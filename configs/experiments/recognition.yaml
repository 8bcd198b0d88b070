# The ZedBoard system end to end (issue 25): Table I's segmentation and box slicing of a
# KITTI object frame, then the recognition of each box on the A9, features and LIBSVM's
# prediction. The model was trained on the host by cosim-recognition train from labelled
# KITTI object frames (configs/recognition/README.md).
kind: segmentation
experiment: recognition
platform: ../platforms/zedboard.yaml
workload:
  cloud: ../../../shared/data/kitti/object/000000.bin   # ../shared/data beside the repository
segmentation:                 # Table I
  threshold_m: 0.5
  width_m: 40
  height_m: 40
  grid_width: 120
  grid_height: 120
  box_width_m: 1
  box_height_m: 1
  step_width_m: 1
  box_slicing_input: kept
software:
  tasks: 2
mapping:
  segmentation: hw
  box_slicing: hw
kernels:
  clock_period_ns: 10
  pipeline: "off"
integration:
  kind: xillybus
  chunk_bytes: 4096
  og_to_pf_fifo_depth: 1024
recognition:
  model: ../recognition/kitti-1m.model     # LIBSVM's model file (svm-train's format)
  scale: ../recognition/kitti-1m.range     # svm-scale's range file for its features
  classes: [background, car, pedestrian, cyclist]   # label i is class i
  features: [points, extent_x, extent_y, extent_z, z_min, z_max, z_mean, z_std, eig1, eig2, eig3]
  min_points: 3               # smaller boxes are left unclassified: fewer than 3 points span no 3-D covariance
