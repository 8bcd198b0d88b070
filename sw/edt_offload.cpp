#include "sw/edt_offload.h"

#include <cstring>

#include <fmt/format.h>

namespace sw {
namespace {
constexpr OpMix kPackCell{1, 1, 1, 1, 0, 0, 0, 0, 0, 0};    // a cell into the send buffer
constexpr OpMix kUnpackCell{1, 1, 1, 1, 0, 0, 0, 0, 0, 0};  // a distance out of the receive buffer
}  // namespace

DistanceMap edt_on_fpga(DmaChannel& send, DmaChannel& receive, DmaMemory& mem, const BinaryGrid& g) {
  const size_t cells = g.cells.size();
  const DmaBuffer in = mem.allocate((cells + 2) * 4), out = mem.allocate(cells * 4);
  auto* w = static_cast<uint32_t*>(in.data);
  w[0] = uint32_t(g.width);
  w[1] = uint32_t(g.height);
  for (size_t k = 0; k < cells; ++k) w[k + 2] = g.cells[k];
  OpCounter ops;
  ops.add(kPackCell, cells);
  mem.account(ops.ops);
  receive.transfer(out, cells * 4);  // arm S2MM first
  send.transfer(in, (cells + 2) * 4);
  send.wait();
  const size_t got = receive.wait();
  if (got != cells * 4)
    throw DmaError(fmt::format("S2MM: {} bytes received, {} expected", got, cells * 4));
  DistanceMap d{g.width, g.height, std::vector<float>(cells)};
  std::memcpy(d.cells.data(), out.data, cells * 4);
  OpCounter unpack;
  unpack.add(kUnpackCell, cells);
  mem.account(unpack.ops);
  return d;
}

}  // namespace sw
