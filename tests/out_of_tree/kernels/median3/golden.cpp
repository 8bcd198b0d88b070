// The 3-point median's golden model and input generator.
#include <algorithm>
#include <random>

#include "models/kernel_io.h"

COSIM_INPUT(median3) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int32_t> sample(-1000, 1000);
  std::vector<uint32_t> w(beats);
  for (uint32_t& s : w) s = uint32_t(sample(rng));
  return models::bytes_of(w);
}

COSIM_GOLDEN(median3) {
  const std::vector<uint32_t> x = models::words_of(input);
  std::vector<uint32_t> y(x.size());
  int32_t x1 = 0, x2 = 0;
  for (size_t n = 0; n < x.size(); ++n) {
    const int32_t x0 = int32_t(x[n]);
    y[n] = uint32_t(std::max(std::min(x0, x1), std::min(std::max(x0, x1), x2)));
    x2 = x1;
    x1 = x0;
  }
  return models::bytes_of(y);
}
