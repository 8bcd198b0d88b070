// A FIFO with the blocking-read interface of Vivado HLS's hls::stream, carrying
// AXI4-Stream beats. hls_stream.h ships only with Xilinx's tools, not Debian, and the
// golden models need nothing of it beyond read/write/empty.
#pragma once
#include <cstdint>
#include <deque>
#include <stdexcept>
#include <vector>

namespace hls {

struct AxisBeat {
  uint32_t data = 0;
  bool last = false;
  bool operator==(const AxisBeat& o) const { return data == o.data && last == o.last; }
};

template <typename T>
class stream {
 public:
  void write(const T& v) { q_.push_back(v); }
  T read() {
    if (q_.empty()) throw std::runtime_error("hls::stream read from an empty stream");
    T v = q_.front();
    q_.pop_front();
    return v;
  }
  bool empty() const { return q_.empty(); }
  size_t size() const { return q_.size(); }
  std::vector<T> drain() {
    std::vector<T> out(q_.begin(), q_.end());
    q_.clear();
    return out;
  }

 private:
  std::deque<T> q_;
};

using axis = stream<AxisBeat>;

}  // namespace hls
