#include "sw/svm_classifier.h"

#include <cstdio>
#include <sstream>

#include <fmt/format.h>
#include <libsvm/svm.h>

namespace sw {
namespace {

[[noreturn]] void bad(const std::string& file, const std::string& what) { throw InputError(file + ": " + what); }

// LIBSVM's own reader prints its complaints to stderr and returns no model, and reads
// support vectors with strtod, unchecked. So the file is checked here first, line by
// line, against the format svm_save_model writes (LIBSVM's README, "model file"), and
// what the stage relies on is checked against the config: the kernel, the feature count,
// the labels.
void check_model_text(const std::string& file, size_t features, size_t classes) {
  std::ifstream in = open_input(file);
  std::string line;
  size_t no = 0;
  auto at = [&](const std::string& what) { bad(file, fmt::format("line {}: {}", no, what)); };
  long nr_class = -1, total_sv = -1;
  std::vector<long> labels;
  bool sv = false;
  while (!sv && std::getline(in, line)) {
    ++no;
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (no == 1 && key != "svm_type")
      bad(file, "not a LIBSVM model (its first line is not 'svm_type ...', as svm-train writes)");
    std::string value;
    if (key == "svm_type") {
      words >> value;
      if (value != "c_svc") at(fmt::format("svm_type {}: the recognition takes a C-SVC classifier (c_svc)", value));
    } else if (key == "kernel_type") {
      words >> value;
      if (value != "rbf")
        at(fmt::format("kernel_type {}: the recognition takes the RBF kernel, whose cost the mixes measure", value));
    } else if (key == "nr_class") {
      if (!(words >> nr_class) || nr_class < 2) at("nr_class: expected an integer of 2 or more");
    } else if (key == "total_sv") {
      if (!(words >> total_sv) || total_sv < 1) at("total_sv: expected a positive integer");
    } else if (key == "label") {
      long v;
      while (words >> v) labels.push_back(v);
    } else if (key == "SV") {
      sv = true;
    } else if (key != "gamma" && key != "rho" && key != "nr_sv" && key != "degree" && key != "coef0" &&
               key != "probA" && key != "probB") {
      at(fmt::format("'{}' is no key of a LIBSVM model", key));
    }
  }
  if (!sv) bad(file, "not a LIBSVM model (no 'SV' line before its support vectors)");
  if (nr_class < 0 || total_sv < 0) bad(file, "not a LIBSVM model (no nr_class or total_sv)");
  if (long(labels.size()) != nr_class) bad(file, fmt::format("{} labels for nr_class {}", labels.size(), nr_class));
  for (long v : labels)
    if (v < 0 || size_t(v) >= classes)
      bad(file, fmt::format("label {} is not one of the {} classes the recognition names (0 to {})", v, classes,
                            classes - 1));
  size_t widest = 0;
  for (long s = 0; s < total_sv; ++s) {
    if (!std::getline(in, line)) bad(file, fmt::format("{} support vectors of total_sv {}", s, total_sv));
    ++no;
    std::istringstream words(line);
    std::string w;
    for (long c = 0; c + 1 < nr_class; ++c) {
      double coef;
      if (!(words >> coef)) at("expected a support vector's coefficients");
    }
    long last = 0;
    while (words >> w) {
      long index;
      double value;
      char colon = 0;
      std::istringstream iv(w);
      if (!(iv >> index >> colon >> value) || colon != ':' || !iv.eof()) at(fmt::format("'{}' is not INDEX:VALUE", w));
      if (index <= last) at("feature indices must ascend from 1");
      last = index;
    }
    widest = std::max(widest, size_t(last));
  }
  if (widest != features)
    bad(file, fmt::format("its support vectors have {} features, and the recognition computes {}", widest, features));
}

}  // namespace

double FeatureScaling::scaled(size_t k, double v) const {
  if (max[k] == min[k]) return 0;
  if (v <= min[k]) return lower;
  if (v >= max[k]) return upper;
  return lower + (upper - lower) * (v - min[k]) / (max[k] - min[k]);
}

FeatureScaling read_feature_scaling(const std::string& path, size_t features) {
  std::ifstream in = open_input(path);
  std::string line;
  FeatureScaling s;
  s.min.assign(features, 0);
  s.max.assign(features, 0);
  if (!std::getline(in, line) || line != "x")
    bad(path, "not an svm-scale range file (its first line is not 'x')");
  if (!std::getline(in, line) || !(std::istringstream(line) >> s.lower >> s.upper) || !(s.lower < s.upper))
    bad(path, "line 2: expected 'LOWER UPPER', LOWER < UPPER");
  size_t no = 2;
  while (std::getline(in, line)) {
    ++no;
    std::istringstream w(line);
    long k;
    double lo, hi;
    if (!(w >> k >> lo >> hi)) bad(path, fmt::format("line {}: expected 'INDEX MIN MAX'", no));
    if (k < 1 || size_t(k) > features)
      bad(path, fmt::format("line {}: feature {}, and the recognition computes {}", no, k, features));
    s.min[size_t(k - 1)] = lo;
    s.max[size_t(k - 1)] = hi;
  }
  return s;
}

void write_feature_scaling(const std::string& path, const FeatureScaling& s) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(path + ": cannot write");
  std::fprintf(f, "x\n%.17g %.17g\n", s.lower, s.upper);
  for (size_t k = 0; k < s.min.size(); ++k)
    if (s.min[k] != s.max[k]) std::fprintf(f, "%zu %.17g %.17g\n", k + 1, s.min[k], s.max[k]);
  std::fclose(f);
}

SvmClassifier SvmClassifier::load(const std::string& model_file, const std::string& range_file, size_t features,
                                  size_t classes) {
  check_model_text(model_file, features, classes);
  svm_model* m = svm_load_model(model_file.c_str());
  if (!m) bad(model_file, "LIBSVM could not read it");
  return SvmClassifier(std::shared_ptr<svm_model>(m, [](svm_model* p) { svm_free_and_destroy_model(&p); }),
                       read_feature_scaling(range_file, features), features);
}

SvmClassifier::SvmClassifier(std::shared_ptr<svm_model> model, FeatureScaling scaling, size_t features)
    : model_(std::move(model)), scaling_(std::move(scaling)), features_(features) {}

int SvmClassifier::support_vectors() const { return svm_get_nr_sv(model_.get()); }
int SvmClassifier::classes() const { return svm_get_nr_class(model_.get()); }

int SvmClassifier::predict(const double* f, LoopCounts* counts) const {
  std::vector<svm_node> x(features_ + 1);
  for (size_t k = 0; k < features_; ++k) x[k] = {int(k) + 1, scaling_.scaled(k, f[k])};
  x[features_].index = -1;
  const int label = static_cast<int>(svm_predict(model_.get(), x.data()));
  if (counts) {
    // svm_predict's work, in closed form from the model (LIBSVM keeps no counts): an RBF
    // kernel value per support vector, each over the features of both vectors; the
    // one-against-one decisions, each summing the coefficients of its two classes'
    // support vectors (k - 1 sums a vector over all pairs); a vote per pair.
    const uint64_t l = uint64_t(model_->l), k = uint64_t(model_->nr_class);
    counts->add(Loop::rec_stage_feature, features_);
    counts->add(Loop::rec_stage_sv, l);
    counts->add(Loop::rec_stage_sv_term, l * features_);
    counts->add(Loop::rec_stage_coef, (k - 1) * l);
    counts->add(Loop::rec_stage_pair, k * (k - 1) / 2);
  }
  return label;
}

}  // namespace sw
