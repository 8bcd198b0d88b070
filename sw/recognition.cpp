#include "sw/recognition.h"

namespace sw {

std::vector<double> picked(const BoxFeatures& f, const RecognitionParams& p) {
  std::vector<double> v;
  v.reserve(p.features.size());
  for (Feature k : p.features) v.push_back(f[size_t(k)]);
  return v;
}

std::vector<RecognizedBox> recognize(const BoxedPoints& boxes, const SvmClassifier& svm, const RecognitionParams& p,
                                     LoopCounts* counts) {
  std::vector<RecognizedBox> out;
  out.reserve(boxes.boxes());
  for (size_t k = 0; k < boxes.boxes(); ++k) {
    const uint32_t n = boxes.count(k);
    if (counts) counts->add(Loop::rec_stage_box);
    if (n < p.min_points) {
      out.push_back({boxes.id[k], n, -1});
      continue;
    }
    if (counts) counts->add(Loop::rec_stage_classified);
    const BoxFeatures f = box_features(boxes.points.data() + boxes.begin[k], n, counts);
    out.push_back({boxes.id[k], n, svm.predict(picked(f, p).data(), counts)});
  }
  return out;
}

}  // namespace sw
