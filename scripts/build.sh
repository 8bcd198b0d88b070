#!/usr/bin/env bash
# Configures and builds into build/. Incremental: ccache and Ninja rebuild only what
# changed, and each kernel variant is verilated once per configuration. CMake reruns
# here, before Ninja starts, when build.ninja is out of date or build/ was configured for
# another source tree (scripts/cmake-configure.sh says when and why); a CMake failure
# fails this script.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/cmake-configure.sh
source scripts/steps.sh
step configure configure . build -DCMAKE_BUILD_TYPE=Release
step "build/" cmake --build build -j"$(nproc)"
# sw/ as ARM code, for the arm tests (measure/CMakeLists.txt).
for target in armhf aarch64; do
  step "cross-$target" configure measure build/cross-$target -DCMAKE_TOOLCHAIN_FILE="$PWD/measure/toolchains/$target.cmake"
  step "cross-$target" cmake --build build/cross-$target -j"$(nproc)"
done
