// The document-form EDT's golden model (hls::edt_doc) and the offload experiment's random
// input for it: the largest square grid in about `beats` words (side, side, then a cell a
// word), 5 % of the cells occupied, as for kernels/edt. Its search covers the whole grid,
// so a side of n costs about n^4 x 2 cycles: the side is held to 64.
#include <cmath>
#include <random>

#include "hls/edt_doc.h"
#include "models/kernel_io.h"

namespace {
constexpr uint32_t kLargestSide = 64;  // 64^4 x 2 = 3.4e7 cycles, a few seconds Verilated
}  // namespace

COSIM_INPUT(edt_doc) {
  std::mt19937_64 rng(seed);
  const uint32_t side = uint32_t(std::max<double>(4, std::floor(std::sqrt(double(beats - 2)))));
  if (side > kLargestSide)
    throw models::InputTooLarge("a " + std::to_string(side) + "x" + std::to_string(side) +
                                " grid: the document-form EDT searches the whole grid for each cell, so it takes at most " +
                                std::to_string(kLargestSide) + " per side here");
  std::bernoulli_distribution occupied(0.05);
  std::vector<uint32_t> w{side, side};
  for (uint32_t k = 0; k < side * side; ++k) w.push_back(occupied(rng) ? 1 : 0);
  return models::bytes_of(w);
}

COSIM_GOLDEN(edt_doc) {
  hls::axis in, out;
  for (uint32_t w : models::words_of(input)) in.write({w, false});
  hls::edt_doc(in, out);
  std::vector<uint32_t> r;
  for (const auto& b : out.drain()) r.push_back(b.data);
  return models::bytes_of(r);
}
