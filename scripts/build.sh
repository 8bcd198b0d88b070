#!/usr/bin/env bash
# Configures (once) and builds into build/. Incremental: ccache and Ninja rebuild only
# what changed, and each kernel is verilated once per configuration.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build/build.ninja ] || cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
