#!/usr/bin/env bash
# Configures and builds the sanitizer and fuzzing build in build-asan/: clang, ASan +
# UBSan, libFuzzer's coverage, the fuzz targets (CMake option COSIM_FUZZ). Incremental;
# reconfigures as scripts/build.sh does (scripts/cmake-configure.sh).
#   scripts/build-asan.sh [TARGET...]   (none: everything, what scripts/test-sanitizers.sh runs)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/cmake-configure.sh
configure . build-asan -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DCOSIM_FUZZ=ON
cmake --build build-asan -j"${JOBS:-$(nproc)}" ${1:+--target "$@"}
