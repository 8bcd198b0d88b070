#include "models/axi_dma.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

namespace models {

using namespace dma;
using sc_core::SC_PS;
using sc_core::sc_time;

AxiDma::AxiDma(sc_core::sc_module_name name, AxiDmaParams p, Memory& mem, AxisFifo& mm2s_out,
               AxisFifo& s2mm_in, sc_core::sc_event& data_moved, sc_core::sc_event& more_data)
    : AxiDma(name, p, &mem, mm2s_out, s2mm_in, data_moved, more_data) {}

AxiDma::AxiDma(sc_core::sc_module_name name, AxiDmaParams p, AxisFifo& mm2s_out, AxisFifo& s2mm_in,
               sc_core::sc_event& data_moved, sc_core::sc_event& more_data)
    : AxiDma(name, p, nullptr, mm2s_out, s2mm_in, data_moved, more_data) {}

AxiDma::AxiDma(sc_core::sc_module_name name, AxiDmaParams p, Memory* mem, AxisFifo& mm2s_out,
               AxisFifo& s2mm_in, sc_core::sc_event& data_moved, sc_core::sc_event& more_data)
    : sc_module(name), p_(p), mem_(mem), out_(mm2s_out), in_(s2mm_in), data_moved_(data_moved),
      more_data_(more_data) {
  if (out_.width_bits() != p.stream_width_bits || in_.width_bits() != p.stream_width_bits)
    throw std::invalid_argument(fmt::format("{}: its streams are {} bits wide, the FIFOs it drives {} and {}", this->name(),
                                            p.stream_width_bits, out_.width_bits(), in_.width_bits()));
  // A beat is the stream's width: the slower of one a stream clock and the memory path's rate.
  beat_ps_ = static_cast<uint64_t>(std::llround(
      std::max(1e12 / p.stream_clock_hz, beat_bytes() / p.memory_bytes_per_s * 1e12)));
  setup_ps_ = static_cast<uint64_t>(std::llround(p.setup_s * 1e12));
  define_channel(MM2S_DMACR, MM2S_SA);
  define_channel(S2MM_DMACR, S2MM_DA);
  regs_.on_write([this](uint32_t off, uint32_t old_v, uint32_t new_v) { on_write(off, old_v, new_v); });
  SC_THREAD(run_mm2s);
  SC_THREAD(run_s2mm);
}

uint32_t AxiDma::transport(Channel& c, tlm::tlm_command cmd, uint64_t addr, void* data, uint32_t n, uint64_t& t_ps) {
  tlm::tlm_generic_payload& gp = c.payload;
  gp.set_command(cmd);
  gp.set_address(addr);
  gp.set_data_ptr(static_cast<unsigned char*>(data));
  gp.set_data_length(n);
  gp.set_streaming_width(n);
  gp.set_byte_enable_ptr(nullptr);
  gp.set_byte_enable_length(0);
  gp.set_dmi_allowed(false);
  gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  // Loosely timed: the delay is the beat's time ahead of the simulation's.
  sc_time delay(double(t_ps > now_ps() ? t_ps - now_ps() : 0), SC_PS);
  const sc_time before = delay;
  memory_socket->b_transport(gp, delay);
  t_ps += static_cast<uint64_t>((delay - before).value());
  if (gp.is_response_ok()) return 0;
  return gp.get_response_status() == tlm::TLM_ADDRESS_ERROR_RESPONSE ? DMA_DEC_ERR : DMA_SLV_ERR;
}

void AxiDma::define_channel(uint32_t base, uint32_t addr_reg) {
  const std::string ch = base == MM2S_DMACR ? "MM2S" : "S2MM";
  // DMACR: bit 1 reads 1 and IRQThreshold resets to 1 (PG021); RS, Reset, Keyhole,
  // Cyclic, the three IRQ enables, IRQThreshold and IRQDelay are writable.
  const uint32_t dmacr_writable = RS | RESET | (1u << 3) | (1u << 4) | IOC_IRQ_EN | DLY_IRQ_EN |
                                  ERR_IRQ_EN | 0xffff0000u;
  regs_.define({base, ch + "_DMACR", 0x00010002u, ~dmacr_writable, 0});
  regs_.define({base + 0x04, ch + "_DMASR", HALTED, ~(IOC_IRQ | DLY_IRQ | ERR_IRQ), IOC_IRQ | DLY_IRQ | ERR_IRQ});
  regs_.define({addr_reg, ch + (base == MM2S_DMACR ? "_SA" : "_DA"), 0, 0, 0});
  regs_.define({addr_reg + 0x04, ch + (base == MM2S_DMACR ? "_SA_MSB" : "_DA_MSB"), 0, 0, 0});
  regs_.define({base + 0x28, ch + "_LENGTH", 0, ~length_mask(), 0});
}

uint64_t AxiDma::address(uint32_t reg_lo) const {
  return (uint64_t(regs_.read(reg_lo + 4)) << 32) | regs_.read(reg_lo);
}

void AxiDma::wait_until(uint64_t t_ps) {
  if (t_ps > now_ps()) sc_core::wait(sc_time(double(t_ps - now_ps()), SC_PS));
}

void AxiDma::on_write(uint32_t offset, uint32_t, uint32_t value) {
  for (Channel* c : {&mm2s_, &s2mm_}) {
    const uint32_t cr = c->base, sr = c->base + 0x04;
    if (offset == cr) {
      if (value & RESET) {  // soft reset: the whole core, and the bit clears itself
        regs_.reset();
        mm2s_.busy = s2mm_.busy = false;
        return;
      }
      uint32_t& status = regs_.hw(sr);
      if (value & RS) status &= ~HALTED;
      else if (!c->busy) status |= HALTED;
    }
    if (offset == c->base + 0x28) {
      const bool running = !(regs_.read(sr) & HALTED) && (regs_.read(cr) & RS);
      if (running && value != 0 && !c->busy) {
        c->busy = true;
        c->length = value;
        c->received = 0;
        regs_.hw(sr) &= ~IDLE;
        c->start.notify(sc_core::SC_ZERO_TIME);
      }
    }
  }
}

void AxiDma::finish(Channel& c, uint32_t error_bits) {
  uint32_t& status = regs_.hw(c.base + 0x04);
  c.busy = false;
  if (error_bits) {
    // An error halts the channel: RS cleared, Halted set (PG021 DMACR.RS).
    status |= error_bits | ERR_IRQ | HALTED;
    regs_.hw(c.base) &= ~RS;
  } else {
    status |= IDLE | IOC_IRQ;
    if (!(regs_.read(c.base) & RS)) status |= HALTED;
  }
  done_.notify(sc_core::SC_ZERO_TIME);
}

void AxiDma::run_mm2s() {
  for (;;) {
    sc_core::wait(mm2s_.start);
    const uint64_t addr = address(MM2S_SA);
    const uint32_t n = mm2s_.length;
    const auto access = mem_ ? mem_->check(addr, n, false) : Memory::Access::ok;
    if (access != Memory::Access::ok) {
      wait_until(now_ps() + setup_ps_);
      finish(mm2s_, access == Memory::Access::decode_error ? DMA_DEC_ERR : DMA_SLV_ERR);
      continue;
    }
    uint64_t t = now_ps() + setup_ps_;
    const uint32_t bb = beat_bytes();
    uint32_t error = 0;
    for (uint32_t off = 0; off < n; off += bb) {
      while (out_.full()) {
        ++blocked_;
        sc_core::wait(more_data_);
        --blocked_;
        t = std::max(t, now_ps());
      }
      const uint32_t k = std::min<uint32_t>(bb, n - off);
      Beat b;
      uint32_t lanes[kMaxStreamBits / 32];
      std::memset(lanes, 0, (bb + 3) / 4 * 4);
      if (mem_) mem_->read(addr + off, lanes, k);
      else if ((error = transport(mm2s_, tlm::TLM_READ_COMMAND, addr + off, lanes, k, t)) != 0) break;
      b.data = lanes[0];
      if (bb > 4) b.upper.assign(lanes + 1, lanes + bb / 4);
      b.last = off + bb >= n;
      b.null_bytes = static_cast<uint16_t>(bb - k);
      b.visible_ps = t;
      out_.push(b);
      t += beat_ps_;
      data_moved_.notify(sc_core::SC_ZERO_TIME);
    }
    wait_until(t);
    finish(mm2s_, error);
  }
}

void AxiDma::run_s2mm() {
  for (;;) {
    sc_core::wait(s2mm_.start);
    const uint64_t addr = address(S2MM_DA);
    uint64_t t = now_ps() + setup_ps_;
    uint32_t error = 0;
    for (bool last = false; !last && !error;) {
      while (in_.empty()) {
        ++blocked_;
        sc_core::wait(more_data_);
        --blocked_;
      }
      const Beat b = in_.pop();
      data_moved_.notify(sc_core::SC_ZERO_TIME);
      t = std::max(t + beat_ps_, b.visible_ps);
      const uint32_t k = beat_bytes() - b.null_bytes;
      if (s2mm_.received + k > s2mm_.length) {
        error = DMA_INT_ERR;  // the packet does not fit the buffer (see axi_dma.h)
        break;
      }
      uint32_t lanes[kMaxStreamBits / 32];
      if (k <= 4) lanes[0] = b.data;
      else
        for (int i = 0; i * 4 < int(k); ++i) lanes[i] = b.lane(i);
      if (mem_) {
        const auto access = mem_->check(addr + s2mm_.received, k, true);
        if (access != Memory::Access::ok) {
          error = access == Memory::Access::decode_error ? DMA_DEC_ERR : DMA_SLV_ERR;
          break;
        }
        mem_->write(addr + s2mm_.received, lanes, k);
      } else if ((error = transport(s2mm_, tlm::TLM_WRITE_COMMAND, addr + s2mm_.received, lanes, k, t)) != 0) {
        break;
      }
      s2mm_.received += k;
      last = b.last;
    }
    wait_until(t);
    // At TLAST the byte count goes back into S2MM_LENGTH (PG021 S2MM_LENGTH).
    if (!error) regs_.hw(S2MM_LENGTH) = static_cast<uint32_t>(s2mm_.received) & length_mask();
    finish(s2mm_, error);
  }
}

uint64_t AxiDma::progress_signature() const {
  return (uint64_t(out_.pushed()) * 1000003u) ^ (uint64_t(in_.popped()) << 20) ^
         (uint64_t(read(MM2S_DMASR)) << 40) ^ read(S2MM_DMASR);
}

bool AxiDma::mm2s_interrupt() const {
  return (read(MM2S_DMASR) & read(MM2S_DMACR) & (IOC_IRQ | DLY_IRQ | ERR_IRQ)) != 0;
}
bool AxiDma::s2mm_interrupt() const {
  return (read(S2MM_DMASR) & read(S2MM_DMACR) & (IOC_IRQ | DLY_IRQ | ERR_IRQ)) != 0;
}

std::string AxiDma::describe() const {
  auto ch = [&](const char* name, const Channel& c, uint32_t sr) {
    if (!c.busy) return fmt::format("{} {} (DMASR {:#010x})", name, (read(sr) & HALTED) ? "halted" : "idle", read(sr));
    if (&c == &s2mm_)
      return fmt::format("S2MM channel busy: {} of {} bytes received and no TLAST yet (DMASR {:#010x})",
                         c.received, c.length, read(sr));
    return fmt::format("{} busy streaming {} bytes (DMASR {:#010x})", name, c.length, read(sr));
  };
  return fmt::format("{}: {}; {}", name(), ch("MM2S", mm2s_, MM2S_DMASR), ch("S2MM", s2mm_, S2MM_DMASR));
}

}  // namespace models
