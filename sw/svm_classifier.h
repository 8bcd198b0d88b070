// A box's class from its features: LIBSVM's svm_predict on a model in LIBSVM's own file
// format (trained on the host with Debian's libsvm, cosim-recognition train), after
// scaling the features as svm-scale's range file says. On the host sw/ links Debian's
// libsvm; the ARM builds compile the same version's svm.cpp from Debian's source package
// (scripts/setup.sh fetches it), so the prediction is LIBSVM's own code on every target.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "sw/ops.h"
#include "sw/pointcloud.h"

struct svm_model;

namespace sw {

// svm-scale's range file: features scaled linearly from [min, max] to [lower, upper];
// a feature whose min equals its max is left at 0, as svm-scale leaves it out.
struct FeatureScaling {
  double lower = -1, upper = 1;
  std::vector<double> min, max;  // per feature, in the model's order
  double scaled(size_t k, double v) const;
};

// Reads a range file; InputError "FILE:LINE: what" when it is not one. Absent features
// (svm-scale writes none for a constant one) read as min = max = 0.
FeatureScaling read_feature_scaling(const std::string& path, size_t features);
void write_feature_scaling(const std::string& path, const FeatureScaling& s);

class SvmClassifier {
 public:
  // The model file must be LIBSVM's (C-SVC, RBF kernel: the kernel the measured mixes
  // are of), its support vectors of exactly `features` features and its labels classes
  // 0 .. classes-1. Anything else is an InputError naming the file and what is wrong.
  static SvmClassifier load(const std::string& model_file, const std::string& range_file, size_t features,
                            size_t classes);
  // From a model trained in this process (the host's training and evaluation).
  SvmClassifier(std::shared_ptr<svm_model> model, FeatureScaling scaling, size_t features);

  // The class index of one box's picked features (features() of them).
  int predict(const double* features, LoopCounts* counts) const;

  size_t features() const { return features_; }
  int support_vectors() const;
  int classes() const;

 private:
  std::shared_ptr<svm_model> model_;
  FeatureScaling scaling_;
  size_t features_ = 0;
};

}  // namespace sw
