// SystemC elaborates one design per process. A test that builds one runs its body in a
// child process (a gtest death test), so the whole binary can run in one go as well
// as one test a process under ctest. The child exits 0 only if no assertion failed; its
// failure messages go to its stdout, which the death test does not show: see below.
// The child ends with _Exit, after flushing its output, and so without exit()'s handlers.
// Under ASan one of those is LeakSanitizer's check, and after SystemC's stack switches it
// no longer finds the pointers on the child's own stack: it reported gtest's death-test
// objects, still held there, as leaked in every such test. These tests stay checked by
// ASan's memory errors and by UBSan (README, "Fuzzing and sanitizers").
#pragma once
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include "models/function_thread.h"

// COSIM_TEST_NO_FORK=1 runs the body in the test's own process instead, to see its
// failures in full (run one such test at a time then).
inline void in_own_process(const std::function<void()>& body) {
  if (std::getenv("COSIM_TEST_NO_FORK")) return body();
  // "threadsafe": the child re-executes this binary for this one test, so it starts with
  // no SystemC design and none of the threads a Verilated model may leave behind.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        body();
        std::fflush(nullptr);
        std::_Exit(::testing::Test::HasFailure() ? 1 : 0);
      },
      ::testing::ExitedWithCode(0), "");
}

#define IN_OWN_PROCESS(...) in_own_process([&] { __VA_ARGS__; })

// Runs `body` as the simulated CPU's program (a SystemC thread), stopping the simulation
// when it returns; gives the message of what it threw, or "".
inline std::string run_cpu_program(const std::function<void()>& body) {
  std::string error;
  models::FunctionThread cpu("cpu", [&] {
    try {
      body();
    } catch (const std::exception& e) {
      error = e.what();
    }
    sc_core::sc_stop();
  });
  sc_core::sc_start(sc_core::sc_time(10, sc_core::SC_SEC), sc_core::SC_EXIT_ON_STARVATION);
  return error;
}
