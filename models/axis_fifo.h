// An AXI4-Stream FIFO between two clocked parties: depth in beats, TDATA of 8 to 1024
// bits, TLAST and TKEEP, back-pressure when full. Each beat carries the simulated time from which the reader
// may see it, so a producer that runs ahead (a DMA filling the FIFO, a kernel stepped
// a quantum ahead of SystemC time) never shows a beat before its time.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace models {

constexpr int kMaxStreamBits = 1024;  // AXI4-Stream's widest TDATA as PG021 offers it

// A beat of a stream up to 32 bits wide is as small and as cheap to copy as it always was
// (the fast path moves 1e8 of them); a wider one carries its TDATA above bit 31 beside it.
struct Beat {
  uint32_t data = 0;              // TDATA bits 0-31 (all of a stream up to 32 bits)
  bool last = false;
  uint64_t visible_ps = 0;
  uint16_t null_bytes = 0;        // TKEEP low on the beat's last bytes (a packet's partial last beat)
  std::vector<uint32_t> upper = {};  // TDATA bits 32 and up, 32 a lane, on a wider stream

  uint32_t lane(int i) const { return i == 0 ? data : (size_t(i) <= upper.size() ? upper[size_t(i) - 1] : 0); }
  void set_lane(int i, uint32_t v) {
    if (i == 0) {
      data = v;
      return;
    }
    if (upper.size() < size_t(i)) upper.resize(size_t(i), 0);
    upper[size_t(i) - 1] = v;
  }
};

class AxisFifo {
 public:
  AxisFifo(std::string name, size_t depth, int width_bits = 32)
      : name_(std::move(name)), depth_(depth), width_bits_(width_bits) {
    if (width_bits < 8 || width_bits > kMaxStreamBits || width_bits % 8)
      throw std::invalid_argument(name_ + ": a stream is 8 to 1024 bits wide, in whole bytes");
  }
  const std::string& name() const { return name_; }
  size_t depth() const { return depth_; }
  int width_bits() const { return width_bits_; }
  int beat_bytes() const { return width_bits_ / 8; }
  bool full() const { return count_ >= depth_; }
  bool empty() const { return count_ == 0; }
  size_t size() const { return count_; }
  // Head beat if one is visible at time now_ps.
  const Beat* head(uint64_t now_ps) const {
    return (count_ != 0 && ring_[head_].visible_ps <= now_ps) ? &ring_[head_] : nullptr;
  }
  const Beat& front() const { return ring_[head_]; }
  const Beat& at(size_t i) const { return ring_[(head_ + i) & (ring_.size() - 1)]; }  // i-th beat from the head, 0 the head
  void push(const Beat& b) {
    if (count_ == ring_.size()) grow();
    ring_[(head_ + count_) & (ring_.size() - 1)] = b;
    ++count_;
    ++pushed_;
    if (count_ > high_water_) high_water_ = count_;
  }
  Beat pop() {
    Beat b = std::move(ring_[head_]);
    head_ = (head_ + 1) & (ring_.size() - 1);
    --count_;
    ++popped_;
    return b;
  }
  uint64_t pushed() const { return pushed_; }
  uint64_t popped() const { return popped_; }
  size_t high_water() const { return high_water_; }

 private:
  std::string name_;
  size_t depth_;
  int width_bits_;
  // The beats in a ring of a power-of-two size that doubles when full, rather than a
  // std::deque, which allocates a block every ten beats (malloc and free were a tenth of
  // the all-scans workers' host time): head_ the oldest, count_ of them.
  void grow() {
    std::vector<Beat> bigger(ring_.empty() ? 64 : 2 * ring_.size());
    for (size_t i = 0; i < count_; ++i) bigger[i] = std::move(ring_[(head_ + i) & (ring_.size() - 1)]);
    ring_.swap(bigger);
    head_ = 0;
  }
  std::vector<Beat> ring_;
  size_t head_ = 0, count_ = 0;
  uint64_t pushed_ = 0, popped_ = 0;
  size_t high_water_ = 0;
};

}  // namespace models
