#include "sw/edt_offload.h"

#include <cstring>

#include <fmt/format.h>

namespace sw {
namespace {
constexpr OpMix kPackCell{1, 1, 1, 1, 0, 0, 0, 0, 0, 0};    // a cell into the send buffer
constexpr OpMix kUnpackCell{1, 1, 1, 1, 0, 0, 0, 0, 0, 0};  // a distance out of the receive buffer
}  // namespace

EdtAccelerator::EdtAccelerator(DmaChannel& send, DmaChannel& receive, DmaMemory& mem, size_t max_cells)
    : send_(send), receive_(receive), mem_(mem), max_cells_(max_cells),
      in_(mem.allocate((max_cells + 2) * 4)), out_(mem.allocate(max_cells * 4)) {}

DistanceMap EdtAccelerator::run(const BinaryGrid& g) {
  const size_t cells = g.cells.size();
  if (cells > max_cells_)
    throw DmaError(fmt::format("EDT accelerator: a {}-cell grid exceeds its {}-cell buffers", cells, max_cells_));
  auto* w = static_cast<uint32_t*>(in_.data);
  w[0] = uint32_t(g.width);
  w[1] = uint32_t(g.height);
  for (size_t k = 0; k < cells; ++k) w[k + 2] = g.cells[k];
  OpCounter ops;
  ops.add(kPackCell, cells);
  mem_.account(ops.ops);
  const DmaBuffer in{in_.data, in_.physical, (cells + 2) * 4}, out{out_.data, out_.physical, cells * 4};
  receive_.transfer(out, cells * 4);  // arm S2MM first
  send_.transfer(in, (cells + 2) * 4);
  send_.wait();
  const size_t got = receive_.wait();
  if (got != cells * 4) throw DmaError(fmt::format("S2MM: {} bytes received, {} expected", got, cells * 4));
  DistanceMap d{g.width, g.height, std::vector<float>(cells)};
  std::memcpy(d.cells.data(), out_.data, cells * 4);
  OpCounter unpack;
  unpack.add(kUnpackCell, cells);
  mem_.account(unpack.ops);
  ++calls_;
  return d;
}

}  // namespace sw
