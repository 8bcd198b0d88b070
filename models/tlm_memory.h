// The PS's DRAM (models/memory.h) as a TLM-2.0 target, for an initiator that speaks the
// generic payload: the AXI DMA bound through its memory_socket, or foreign SystemC IP
// (libsystemctlm-soc's AXI-to-TLM bridge). It annotates no delay: timing is the
// initiator's (the DMA's own model), so a transfer takes the same simulated time as
// through the direct binding.
//
// Responses: outside the memory, TLM_ADDRESS_ERROR_RESPONSE (AXI's DECERR); a write
// into a read-only window, TLM_COMMAND_ERROR_RESPONSE (AXI's SLVERR); a streaming width
// below the length (a FIFO-like burst), TLM_BURST_ERROR_RESPONSE. Byte enables are
// honoured on writes. transport_dbg reads and writes without side effects. No DMI: the
// direct binding is the fast path.
#pragma once
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "models/memory.h"

namespace models {

class MemoryTarget : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<MemoryTarget> socket{"socket"};

  MemoryTarget(sc_core::sc_module_name name, Memory& mem);

 private:
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  unsigned int transport_dbg(tlm::tlm_generic_payload& gp);
  // Carries out gp on the memory and sets its response; the bytes moved.
  unsigned int execute(tlm::tlm_generic_payload& gp);

  Memory& mem_;
};

}  // namespace models
