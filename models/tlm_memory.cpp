#include "models/tlm_memory.h"

namespace models {

MemoryTarget::MemoryTarget(sc_core::sc_module_name name, Memory& mem) : sc_module(name), mem_(mem) {
  socket.register_b_transport(this, &MemoryTarget::b_transport);
  socket.register_transport_dbg(this, &MemoryTarget::transport_dbg);
}

void MemoryTarget::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time&) { execute(gp); }

unsigned int MemoryTarget::transport_dbg(tlm::tlm_generic_payload& gp) { return execute(gp); }

unsigned int MemoryTarget::execute(tlm::tlm_generic_payload& gp) {
  const tlm::tlm_command cmd = gp.get_command();
  const uint64_t addr = gp.get_address();
  const unsigned int n = gp.get_data_length();
  if (cmd == tlm::TLM_IGNORE_COMMAND) {
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    return 0;
  }
  if (gp.get_streaming_width() != 0 && gp.get_streaming_width() < n) {
    gp.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return 0;
  }
  const bool write = cmd == tlm::TLM_WRITE_COMMAND;
  switch (mem_.check(addr, n, write)) {
    case Memory::Access::decode_error: gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE); return 0;
    case Memory::Access::slave_error: gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE); return 0;
    case Memory::Access::ok: break;
  }
  unsigned char* data = gp.get_data_ptr();
  const unsigned char* be = gp.get_byte_enable_ptr();
  const unsigned int be_n = gp.get_byte_enable_length();
  if (!write) {
    mem_.read(addr, data, n);  // a read may return disabled bytes too (IEEE 1666 14.15)
  } else if (!be || be_n == 0) {
    mem_.write(addr, data, n);
  } else {
    uint8_t* at = mem_.at(addr);
    for (unsigned int i = 0; i < n; ++i)
      if (be[i % be_n] == TLM_BYTE_ENABLED) at[i] = data[i];
  }
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
  return n;
}

}  // namespace models
