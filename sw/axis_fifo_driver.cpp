#include "sw/axis_fifo_driver.h"

#include <algorithm>

#include <fmt/format.h>

namespace sw {
namespace {
constexpr uint32_t ISR = 0x00, TDFV = 0x0c, TDFD = 0x10, TLR = 0x14, RDFO = 0x1c, RDFD = 0x20,
                   RLR = 0x24, SRR = 0x28, RESET_KEY = 0xa5;
constexpr uint32_t RC = 1u << 26, RFPF = 1u << 20, RLR_PARTIAL = 1u << 31, RLR_LENGTH = (1u << 23) - 1;
constexpr uint32_t ERRORS = (1u << 31) | (1u << 30) | (1u << 29) | (1u << 28) | (1u << 25);
}  // namespace

void StreamFifo::reset() {
  mmio_.write32(SRR, RESET_KEY);
  mmio_.write32(ISR, 0xffffffffu);
}

void StreamFifo::send(const std::vector<uint32_t>& words) {
  if (words.size() > mmio_.read32(TDFV))
    throw FifoError(fmt::format("AXI4-Stream FIFO: a {}-word packet does not fit the transmit FIFO", words.size()));
  cpu_.account(Loop::fifo_word, words.size());
  for (uint32_t w : words) mmio_.write32(TDFD, w);
  mmio_.write32(TLR, static_cast<uint32_t>(words.size() * 4));
  if (const uint32_t e = mmio_.read32(ISR) & ERRORS)
    throw FifoError(fmt::format("AXI4-Stream FIFO: transmit error, ISR {:#010x}", e));
}

void StreamFifo::send_stream(const uint32_t* words, size_t n, size_t packet_words) {
  for (size_t at = 0; at < n;) {
    const size_t k = std::min(packet_words, n - at);
    while (mmio_.read32(TDFV) < k) {
    }
    send(std::vector<uint32_t>(words + at, words + at + k));
    at += k;
  }
}

void StreamFifo::read_words(std::vector<uint32_t>& to, uint32_t bytes) {
  const size_t n = (bytes + 3) / 4;
  for (size_t k = 0; k < n; ++k) to.push_back(mmio_.read32(RDFD));
  cpu_.account(Loop::fifo_word, n);
}

std::vector<uint32_t> StreamFifo::receive() {
  std::vector<uint32_t> words;
  if (!cut_through_) {
    while (mmio_.read32(RDFO) == 0) {
    }
    const uint32_t bytes = mmio_.read32(RLR);
    words.reserve((bytes + 3) / 4);  // one allocation a packet, not a growth the words do not explain
    read_words(words, bytes);
  } else {
    uint32_t got = 0;  // bytes of the packet read so far
    for (;;) {
      uint32_t isr;
      while (((isr = mmio_.read32(ISR)) & (RC | RFPF)) == 0) {
      }
      mmio_.write32(ISR, isr & (RC | RFPF));  // write 1 to clear what woke us
      // RDFO before RLR, as PG080 asks. RFPF may have been set by words the last RLR
      // already handed over: then there is nothing yet, and we wait again.
      if (mmio_.read32(RDFO) == 0) continue;
      const uint32_t rlr = mmio_.read32(RLR), bytes = rlr & RLR_LENGTH;
      if (!(rlr & RLR_PARTIAL) && bytes < got)
        throw FifoError(fmt::format("AXI4-Stream FIFO: RLR gives {} bytes for a packet of which {} were read", bytes, got));
      const uint32_t now = (rlr & RLR_PARTIAL) ? bytes : bytes - got;
      read_words(words, now);
      got += now;
      if (!(rlr & RLR_PARTIAL)) {
        // The TLAST may have come after the write above: clear its RC too, since the
        // next call waits for the next packet (one packet a request).
        mmio_.write32(ISR, RC | RFPF);
        break;
      }
    }
  }
  if (const uint32_t e = mmio_.read32(ISR) & ERRORS)
    throw FifoError(fmt::format("AXI4-Stream FIFO: receive error, ISR {:#010x}", e));
  return words;
}

}  // namespace sw
