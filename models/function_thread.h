// A SystemC thread running a C++ function: how the simulated CPU runs the sw/ program
// (sw/ knows nothing of SystemC) and how benchmarks watch a simulation.
#pragma once
#include <functional>
#include <utility>

#include <systemc>

namespace models {

class FunctionThread : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(FunctionThread);
  FunctionThread(sc_core::sc_module_name name, std::function<void()> body)
      : sc_module(name), body_(std::move(body)) {
    SC_THREAD(run);
  }

 private:
  void run() { body_(); }
  std::function<void()> body_;
};

}  // namespace models
