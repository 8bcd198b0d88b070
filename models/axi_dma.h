// Xilinx AXI DMA (PG021) in direct register mode, as software sees it and with the
// timing of its data movement. Two channels: MM2S reads a buffer from memory and streams
// it out, TLAST on the last beat; S2MM takes a stream into a buffer until TLAST, then
// writes the byte count back into S2MM_LENGTH.
//
// Register behaviour (PG021 v7.1, "Direct Register Mode Register Address Map"; bit
// positions as in Linux's drivers/dma/xilinx/xilinx_dma.c):
//  - DMASR resets to Halted (bit 0). DMACR.RS = 1 runs the channel (Halted clears); RS =
//    0 halts it once its transfer ends. DMACR.Reset resets the whole core.
//  - Idle (bit 1) reads 0 from run until a transfer completes, then 1.
//  - Writing a non-zero LENGTH to a running channel starts a transfer; writing it to a
//    halted channel has no effect. LENGTH holds `length_bits` bits (default 14, PG021's
//    "Buffer Length Register Width"); higher bits read as zero.
//  - IOC_Irq (12), Dly_Irq (13), Err_Irq (14) are cleared by writing 1.
//  - DMADecErr (6): an address outside memory; DMASlvErr (5): memory refused the access
//    (a write into a read-only window). Either halts the channel with Err_Irq.
//  - DMAIntErr (4): an S2MM packet longer than its buffer. PG021 calls that undefined;
//    this model flags it and halts the channel, so the fault is seen rather than
//    silently written past.
// The model has no scatter-gather, no keyhole and no cyclic mode. Its streams are
// stream_width_bits wide (PG021's Stream Data Width: 8 to 1024 bits, a power of two).
//
// Its memory side is bound one of two ways, chosen by construction. Given a Memory, it
// reads and writes it directly (the fast path). Given none, it issues each beat as a
// TLM-2.0 b_transport on memory_socket, to whatever target is bound there (our DDR as
// models/tlm_memory.h, or foreign SystemC IP such as an AXI bridge); the transfer's timing
// is still this model's, plus any delay the target annotates. An error response halts the
// channel: TLM_ADDRESS_ERROR_RESPONSE as DMADecErr, any other as DMASlvErr. Through TLM a
// bad MM2S address is found at the beat that reaches it, as on the AXI bus; directly, the
// whole buffer is checked before the first beat.
#pragma once
#include <cstdint>
#include <string>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "models/axis_fifo.h"
#include "models/memory.h"
#include "models/mmio_device.h"
#include "models/register_file.h"

namespace models {

struct AxiDmaParams {
  int length_bits = 14;
  int stream_width_bits = 32;           // TDATA of both streams
  double stream_clock_hz = 100e6;       // one beat a cycle on the stream side
  double memory_bytes_per_s = 1.2e9;    // the HP port and DDR path, whichever is slower
  double setup_s = 1e-6;                // from LENGTH write to first beat (or first write)
};

namespace dma {
// Register offsets (PG021 direct register mode).
constexpr uint32_t MM2S_DMACR = 0x00, MM2S_DMASR = 0x04, MM2S_SA = 0x18, MM2S_SA_MSB = 0x1c,
                   MM2S_LENGTH = 0x28, S2MM_DMACR = 0x30, S2MM_DMASR = 0x34, S2MM_DA = 0x48,
                   S2MM_DA_MSB = 0x4c, S2MM_LENGTH = 0x58;
// DMACR bits
constexpr uint32_t RS = 1u << 0, RESET = 1u << 2, IOC_IRQ_EN = 1u << 12, DLY_IRQ_EN = 1u << 13,
                   ERR_IRQ_EN = 1u << 14;
// DMASR bits
constexpr uint32_t HALTED = 1u << 0, IDLE = 1u << 1, DMA_INT_ERR = 1u << 4, DMA_SLV_ERR = 1u << 5,
                   DMA_DEC_ERR = 1u << 6, IOC_IRQ = 1u << 12, DLY_IRQ = 1u << 13, ERR_IRQ = 1u << 14;
}  // namespace dma

class AxiDma : public sc_core::sc_module, public MmioDevice {
 public:
  SC_HAS_PROCESS(AxiDma);
  // mm2s_out / s2mm_in: the streams (not owned). data_moved is notified after this model
  // pushes or pops a beat; more_data is what it waits on when its input is empty or its
  // output full (the PL domain's progress, or the other channel's data_moved).
  AxiDma(sc_core::sc_module_name name, AxiDmaParams p, Memory& mem, AxisFifo& mm2s_out,
         AxisFifo& s2mm_in, sc_core::sc_event& data_moved, sc_core::sc_event& more_data);
  // The same, its memory reached through memory_socket (bind it before the simulation starts).
  AxiDma(sc_core::sc_module_name name, AxiDmaParams p, AxisFifo& mm2s_out, AxisFifo& s2mm_in,
         sc_core::sc_event& data_moved, sc_core::sc_event& more_data);

  // Bound only when constructed without a Memory.
  tlm_utils::simple_initiator_socket_optional<AxiDma> memory_socket{"memory_socket"};

  uint32_t read(uint32_t offset) const { return regs_.read(offset); }
  void write(uint32_t offset, uint32_t value) { regs_.write(offset, value); }
  uint32_t mmio_read(uint32_t offset) override { return read(offset); }
  void mmio_write(uint32_t offset, uint32_t value) override { write(offset, value); }
  uint64_t progress_signature() const override;
  bool waiting_for_data() const override { return blocked_ != 0; }
  bool busy() const override { return mm2s_.busy || s2mm_.busy; }
  sc_core::sc_event& changed() override { return done_; }
  bool mm2s_interrupt() const;
  bool s2mm_interrupt() const;
  // What each channel is doing, for a fault's diagnosis.
  std::string describe() const override;
  uint64_t s2mm_bytes_in_flight() const { return s2mm_.received; }
  sc_core::sc_event& done() { return done_; }  // any transfer completed or failed

 private:
  struct Channel {
    explicit Channel(uint32_t register_base) : base(register_base) {}
    uint32_t base;               // 0x00 or 0x30
    bool busy = false;
    uint64_t received = 0;       // S2MM: bytes of the current packet so far
    uint32_t length = 0;         // bytes requested
    sc_core::sc_event start;
    tlm::tlm_generic_payload payload;  // its beats' transactions through memory_socket
  };
  AxiDma(sc_core::sc_module_name name, AxiDmaParams p, Memory* mem, AxisFifo& mm2s_out, AxisFifo& s2mm_in,
         sc_core::sc_event& data_moved, sc_core::sc_event& more_data);
  void define_channel(uint32_t base, uint32_t addr_reg);
  void on_write(uint32_t offset, uint32_t old_value, uint32_t new_value);
  void run_mm2s();
  void run_s2mm();
  void finish(Channel& c, uint32_t error_bits);
  // One beat's memory access through memory_socket: 0, or the DMASR error bit of the
  // response; the target's annotated delay is added to t_ps.
  uint32_t transport(Channel& c, tlm::tlm_command cmd, uint64_t addr, void* data, uint32_t n, uint64_t& t_ps);
  uint64_t address(uint32_t reg_lo) const;
  uint32_t beat_bytes() const { return uint32_t(p_.stream_width_bits) / 8; }
  uint32_t length_mask() const { return (1u << p_.length_bits) - 1; }
  static uint64_t now_ps() { return static_cast<uint64_t>(sc_core::sc_time_stamp().value()); }
  void wait_until(uint64_t t_ps);

  AxiDmaParams p_;
  Memory* mem_;  // null: memory_socket
  AxisFifo& out_;
  AxisFifo& in_;
  sc_core::sc_event& data_moved_;
  sc_core::sc_event& more_data_;
  RegisterFile regs_;
  Channel mm2s_{dma::MM2S_DMACR}, s2mm_{dma::S2MM_DMACR};
  sc_core::sc_event done_;
  uint64_t beat_ps_, setup_ps_;
  int blocked_ = 0;  // channels waiting on a stream
};

}  // namespace models
