#include "models/tlm_mmio_target.h"

#include <cstring>

namespace models {

MmioTarget::MmioTarget(sc_core::sc_module_name name, MmioDevice& device, uint64_t window_bytes)
    : sc_module(name), device_(device), window_(window_bytes) {
  socket.register_b_transport(this, &MmioTarget::b_transport);
}

void MmioTarget::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time&) {
  const uint64_t addr = gp.get_address();
  if (gp.get_command() == tlm::TLM_IGNORE_COMMAND) {
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    return;
  }
  if (addr >= window_ || addr % 4 != 0) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  if (gp.get_data_length() != 4 || (gp.get_streaming_width() != 0 && gp.get_streaming_width() != 4)) {
    gp.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return;
  }
  if (const unsigned char* be = gp.get_byte_enable_ptr(); be && gp.get_byte_enable_length() > 0) {
    for (unsigned int i = 0; i < 4; ++i)
      if (be[i % gp.get_byte_enable_length()] != TLM_BYTE_ENABLED) {
        gp.set_response_status(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
        return;
      }
  }
  // The generic payload's data is in host order, as are the device's registers.
  uint32_t v;
  if (gp.get_command() == tlm::TLM_READ_COMMAND) {
    v = device_.mmio_read(static_cast<uint32_t>(addr));
    std::memcpy(gp.get_data_ptr(), &v, 4);
  } else {
    std::memcpy(&v, gp.get_data_ptr(), 4);
    device_.mmio_write(static_cast<uint32_t>(addr), v);
  }
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

}  // namespace models
