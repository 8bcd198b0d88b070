#include "sw/axis_fifo_driver.h"

#include <fmt/format.h>

namespace sw {
namespace {
constexpr uint32_t ISR = 0x00, TDFV = 0x0c, TDFD = 0x10, TLR = 0x14, RDFO = 0x1c, RDFD = 0x20,
                   RLR = 0x24, SRR = 0x28, RESET_KEY = 0xa5;
constexpr uint32_t ERRORS = (1u << 31) | (1u << 30) | (1u << 29) | (1u << 28) | (1u << 25);
constexpr OpMix kWord{1, 1, 1, 1, 0, 0, 0, 0, 0, 0};  // a word to or from the buffer, loop
}  // namespace

void StreamFifo::reset() {
  mmio_.write32(SRR, RESET_KEY);
  mmio_.write32(ISR, 0xffffffffu);
}

void StreamFifo::send(const std::vector<uint32_t>& words) {
  if (words.size() > mmio_.read32(TDFV))
    throw FifoError(fmt::format("AXI4-Stream FIFO: a {}-word packet does not fit the transmit FIFO", words.size()));
  OpCounter ops;
  ops.add(kWord, words.size());
  cpu_.account(ops.ops);
  for (uint32_t w : words) mmio_.write32(TDFD, w);
  mmio_.write32(TLR, static_cast<uint32_t>(words.size() * 4));
  if (const uint32_t e = mmio_.read32(ISR) & ERRORS)
    throw FifoError(fmt::format("AXI4-Stream FIFO: transmit error, ISR {:#010x}", e));
}

std::vector<uint32_t> StreamFifo::receive() {
  while (mmio_.read32(RDFO) == 0) {
  }
  const uint32_t bytes = mmio_.read32(RLR);
  std::vector<uint32_t> words((bytes + 3) / 4);
  for (uint32_t& w : words) w = mmio_.read32(RDFD);
  OpCounter ops;
  ops.add(kWord, words.size());
  cpu_.account(ops.ops);
  if (const uint32_t e = mmio_.read32(ISR) & ERRORS)
    throw FifoError(fmt::format("AXI4-Stream FIFO: receive error, ISR {:#010x}", e));
  return words;
}

}  // namespace sw
