// A register device (models/mmio_device.h: the AXI DMA's or the AXI4-Stream FIFO's
// AXI4-Lite port) as a TLM-2.0 target, so that a foreign initiator (a CPU model, an
// AXI-to-TLM bridge) reaches its registers with the generic payload. It annotates no
// delay: the access time is the initiator's (the PS charges ps_mmio.register_access_s).
//
// The device occupies `window_bytes` from address 0 of the socket (the initiator's
// interconnect subtracts the base, as TLM's routers do). AXI4-Lite moves one 32-bit
// word: an access of another length or streaming width is TLM_BURST_ERROR_RESPONSE,
// partial byte enables TLM_BYTE_ENABLE_ERROR_RESPONSE, an address outside the window or
// not word-aligned TLM_ADDRESS_ERROR_RESPONSE (AXI's DECERR). Inside the window an
// offset no register has reads 0 and ignores writes, as the device's reserved registers
// do. There is no transport_dbg: a read may have side effects (popping a FIFO).
#pragma once
#include <cstdint>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "models/mmio_device.h"

namespace models {

class MmioTarget : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<MmioTarget> socket{"socket"};

  // Assumed 64 KiB: the range Vivado's address editor gives an AXI4-Lite slave of these
  // cores by default; the registers themselves take under 0x100 bytes (PG021, PG080).
  static constexpr uint64_t kDefaultWindowBytes = 0x10000;

  MmioTarget(sc_core::sc_module_name name, MmioDevice& device, uint64_t window_bytes = kDefaultWindowBytes);

 private:
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);

  MmioDevice& device_;
  uint64_t window_;
};

}  // namespace models
