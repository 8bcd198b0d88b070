# Box size against the recognition's time (issue 25): the boxes' side with the model
# trained for it (scripts/recognition-results.sh trains them; their leave-one-frame-out
# accuracy is in results/recognition/README.md, beside these times).
sweep: recognition_box_size
base: ../experiments/recognition.yaml
zip:
  - segmentation.box_width_m: [1, 2, 3]
    segmentation.box_height_m: [1, 2, 3]
    segmentation.step_width_m: [1, 2, 3]
    recognition.model: [../recognition/kitti-1m.model, ../recognition/kitti-2m.model, ../recognition/kitti-3m.model]
    recognition.scale: [../recognition/kitti-1m.range, ../recognition/kitti-2m.range, ../recognition/kitti-3m.range]
report:
  latency: figures.hw.total_with_recognition_ms
  plots: [{x: segmentation.box_width_m, y: figures.hw.recognition_ms}]
