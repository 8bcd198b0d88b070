// The PS's DRAM as the DMA engine sees it: a physical address range backed by bytes,
// with read-only windows (a write there is a slave error) and nothing outside it (an
// access there is a decode error). Timing is the DMA's business (axi_dma.h).
#pragma once
#include <cstdint>
#include <cstring>
#include <vector>

namespace models {

class Memory {
 public:
  enum class Access { ok, decode_error, slave_error };

  Memory(uint64_t base, uint64_t size) : base_(base), bytes_(size, 0) {}
  uint64_t base() const { return base_; }
  uint64_t size() const { return bytes_.size(); }
  void add_read_only(uint64_t addr, uint64_t size) { read_only_.push_back({addr, size}); }

  Access check(uint64_t addr, uint64_t n, bool write) const {
    if (addr < base_ || addr + n > base_ + bytes_.size() || addr + n < addr) return Access::decode_error;
    if (write)
      for (const auto& w : read_only_)
        if (addr < w.addr + w.size && w.addr < addr + n) return Access::slave_error;
    return Access::ok;
  }
  void read(uint64_t addr, void* out, uint64_t n) const { std::memcpy(out, &bytes_[addr - base_], n); }
  void write(uint64_t addr, const void* in, uint64_t n) { std::memcpy(&bytes_[addr - base_], in, n); }
  uint8_t* at(uint64_t addr) { return &bytes_[addr - base_]; }

 private:
  struct Window {
    uint64_t addr, size;
  };
  uint64_t base_;
  std::vector<uint8_t> bytes_;
  std::vector<Window> read_only_;
};

}  // namespace models
