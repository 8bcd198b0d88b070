// A Verilated module with clk_i and an active-low rst_ni, reset once and then stepped a
// clock at a time: for the tests of the RTL's multi-cycle operators.
#pragma once

template <class Dut>
class Clocked {
 public:
  Clocked() {
    dut.clk_i = 0;
    dut.rst_ni = 0;
    dut.eval();
    dut.rst_ni = 1;
    dut.eval();
  }
  void cycle() {
    dut.clk_i = 1;
    dut.eval();
    dut.clk_i = 0;
    dut.eval();
  }
  Dut dut;
};
