// A small segmentation, the recognition of its boxes and a short SLAM, printed exactly
// (floats as hex), so that a target's build can be compared with the host's byte for
// byte (the arm tests): the ARM builds' LIBSVM (svm.cpp from Debian's source) and Eigen
// must classify as the host's libsvm-dev does.
#include <cstdio>

#include "sw/museum.h"
#include "sw/recognition.h"
#include "sw/segmentation.h"
#include "sw/slam.h"

int main() {
  sw::SceneParams scene;
  scene.points = 4000;
  const sw::PointCloud cloud = sw::synthetic_scene(scene);
  sw::SegParams p;
  p.grid_w = p.grid_h = 40;
  const auto native = sw::native_segmentation(cloud, p, 2);
  std::printf("segmentation: %zu kept", native.kept.size());
  for (size_t i = 0; i < native.kept.size(); i += 97) std::printf(" %u", native.kept[i]);
  const auto boxes = sw::native_box_slicing(cloud, p);
  std::printf("\nboxes: %zu\n", boxes.assignments.size());
  {
    const auto& a = boxes.assignments;
    const uint32_t slots = uint32_t(sw::boxes_along(p.width, p.box_w, p.step) * sw::boxes_along(p.height, p.box_h, p.step));
    sw::NoTally none;
    const sw::BoxedPoints b = sw::gather_boxes(
        a.size(), slots, [&](size_t i) { return cloud[a[i].point]; }, [&](size_t i) { return a[i].box; }, none);
    // The shipped model: 11 features, 4 classes.
    const auto svm = sw::SvmClassifier::load(COSIM_RECOGNITION_MODEL ".model", COSIM_RECOGNITION_MODEL ".range", 11, 4);
    sw::RecognitionParams rp;
    for (size_t k = 0; k < sw::kFeatures; ++k) rp.features.push_back(sw::Feature(k));
    for (const auto& r : sw::recognize(b, svm, rp, nullptr)) std::printf("box %u %u %d\n", r.box, r.points, r.label);
    for (size_t k = 0; k < b.boxes(); k += 37) {
      const auto f = sw::box_features(b.points.data() + b.begin[k], b.count(k), nullptr);
      std::printf("features %u", b.id[k]);
      for (double v : f) std::printf(" %a", v);
      std::printf("\n");
    }
  }
  sw::MuseumParams m;
  m.scans = 30;
  m.hall = 16;
  const auto museum = sw::synthetic_museum(m);
  sw::Slam slam(museum.log.geometry);
  for (const auto& s : museum.log.scans) {
    const sw::Pose2 q = slam.step(s);
    std::printf("pose %a %a %a\n", q.x, q.y, q.theta);
  }
  std::printf("map points: %zu\n", slam.map_points().size());
  return 0;
}
