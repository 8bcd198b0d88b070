#include "models/stream_kernel.h"

#include <stdexcept>

namespace models {

const KernelEntry& kernel_entry(const std::string& variant) {
  const auto& all = registered_kernels();
  for (const KernelEntry& k : all)
    if (variant == k.variant) return k;
  // The framework's callers (sim::kernel_entry) name the closest variant; this layer has
  // no config and only says what is missing.
  throw std::invalid_argument("no kernel named " + variant + ": a kernel is declared by a kernels/NAME/kernel.yaml");
}

std::unique_ptr<StreamKernel> make_kernel(const std::string& variant) { return kernel_entry(variant).make(); }

}  // namespace models
