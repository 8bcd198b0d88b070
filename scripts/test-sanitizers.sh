#!/usr/bin/env bash
# The sanitizer lane: builds everything with ASan + UBSan (clang, build-asan/) and runs the
# non-slow suite there. Run it on demand, after changing a reader, a loader, a server or
# any memory handling: it takes several times the plain suite (the Verilated kernels are
# slow under ASan), so CI's scripts/test.sh runs only the fuzz smoke test on this build.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build-asan.sh
source scripts/sanitizer-env.sh
# Not the arm label: those tests run the ARM cross builds under qemu-user, which
# scripts/build.sh makes for build/ only (build/cross-TARGET), uninstrumented.
ctest --test-dir build-asan -LE 'slow|arm' -j"${JOBS:-$(nproc)}" --output-on-failure "$@"
