// The PS's register port (M_AXI_GP/HPM) as a TLM-2.0 initiator: SimulatedPsMmio
// (models/ps_mmio.h) reaches a device through `socket` with one b_transport a 32-bit
// access, instead of calling the device's model. Bind it to models/tlm_mmio_target.h
// around one of our devices, or to foreign SystemC IP (through libsystemctlm-soc's
// TLM-to-AXI bridge, say).
//
// The generic payload carries data only, not what the PS's backend uses to skip poll
// loops and to diagnose a stalled device (models/mmio_device.h). Give the port the
// device it reaches (`observed`) when it is one of ours, and it answers those from it, so
// a program takes the same simulated time as through the direct binding. A foreign
// device is never skipped or diagnosed: every poll is a transaction, and only the run's
// time limit ends a program waiting on it.
//
// The access time is the PS's; a delay the target annotates is waited out on top. An
// error response is the external abort a load or store on the ARM would take: it throws.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "models/mmio_device.h"

namespace models {

class BusError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TlmRegisterPort : public sc_core::sc_module, public MmioDevice {
 public:
  tlm_utils::simple_initiator_socket<TlmRegisterPort> socket{"socket"};

  explicit TlmRegisterPort(sc_core::sc_module_name name, MmioDevice* observed = nullptr);

  uint32_t mmio_read(uint32_t offset) override;
  void mmio_write(uint32_t offset, uint32_t value) override;
  uint64_t progress_signature() const override { return observed_ ? observed_->progress_signature() : accesses_; }
  bool waiting_for_data() const override { return observed_ && observed_->waiting_for_data(); }
  bool busy() const override { return observed_ && observed_->busy(); }
  bool timeless(uint32_t offset, bool write) const override { return observed_ && observed_->timeless(offset, write); }
  sc_core::sc_event& changed() override { return observed_ ? observed_->changed() : never_; }
  std::string describe() const override;

 private:
  void transport(tlm::tlm_command cmd, uint32_t offset, uint32_t& value);

  MmioDevice* observed_;
  tlm::tlm_generic_payload payload_;
  sc_core::sc_event never_;
  uint64_t accesses_ = 0;
};

}  // namespace models
