// The guest program of scripts/measure-loop.sh: your loop, built as a board would build
// it, called at several iteration counts between the markers that measure/mix_plugin.c
// counts instructions between under QEMU. Your source defines
//   void cosim_user_loop(uint64_t n);   // n iterations of the loop you want charged
// and keeps its results observable (a volatile sink), so that none is optimised away.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

void cosim_user_loop(uint64_t n);

// Distinct bodies, so that the linker's identical-code folding keeps two addresses.
volatile int cosim_mix_state;
extern "C" __attribute__((noinline)) void cosim_mix_begin() { cosim_mix_state = 1; }
extern "C" __attribute__((noinline)) void cosim_mix_end() { cosim_mix_state = 2; }

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const uint64_t n = std::strtoull(argv[i], nullptr, 10);
    cosim_mix_begin();
    cosim_user_loop(n);
    cosim_mix_end();
    std::printf("region %d n=%llu\n", i - 1, static_cast<unsigned long long>(n));
  }
  return 0;
}
