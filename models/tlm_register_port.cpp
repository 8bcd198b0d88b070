#include "models/tlm_register_port.h"

#include <fmt/format.h>

namespace models {

TlmRegisterPort::TlmRegisterPort(sc_core::sc_module_name name, MmioDevice* observed)
    : sc_module(name), observed_(observed) {}

void TlmRegisterPort::transport(tlm::tlm_command cmd, uint32_t offset, uint32_t& value) {
  tlm::tlm_generic_payload& gp = payload_;
  gp.set_command(cmd);
  gp.set_address(offset);
  gp.set_data_ptr(reinterpret_cast<unsigned char*>(&value));
  gp.set_data_length(4);
  gp.set_streaming_width(4);
  gp.set_byte_enable_ptr(nullptr);
  gp.set_byte_enable_length(0);
  gp.set_dmi_allowed(false);
  gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
  ++accesses_;
  socket->b_transport(gp, delay);
  if (!gp.is_response_ok())
    throw BusError(fmt::format("{}: a {} at register offset {:#x} answered {}", name(),
                               cmd == tlm::TLM_READ_COMMAND ? "read" : "write", offset, gp.get_response_string()));
  if (delay != sc_core::SC_ZERO_TIME) sc_core::wait(delay);
}

uint32_t TlmRegisterPort::mmio_read(uint32_t offset) {
  uint32_t v = 0;
  transport(tlm::TLM_READ_COMMAND, offset, v);
  return v;
}

void TlmRegisterPort::mmio_write(uint32_t offset, uint32_t value) { transport(tlm::TLM_WRITE_COMMAND, offset, value); }

std::string TlmRegisterPort::describe() const {
  return observed_ ? observed_->describe() : fmt::format("{}: a device behind a TLM-2.0 socket", name());
}

}  // namespace models
