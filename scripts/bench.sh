#!/usr/bin/env bash
# Benchmarks (timings are never asserted in tests): kernel stepping inside the
# co-simulation against a bare C++ loop, and the wall time of the whole reproduction.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
./build/bench_kernel_stepping
out=$(mktemp -d)
start=$(date +%s.%N)
./build/cosim reproduce --paper cabanes2019 --out "$out/r"
end=$(date +%s.%N)
printf 'cosim reproduce --paper cabanes2019: %.2f s wall (issue 2 asks for < 10 s)\n' "$(echo "$end - $start" | bc)"
start=$(date +%s.%N)
./build/cosim run configs/experiments/nus2024.yaml --out "$out/slam"
end=$(date +%s.%N)
printf 'cosim run nus2024 (1000 scans, KV260 + EDT IP co-simulated, with the software profiles): %.2f s wall (issue 3 asks for < 60 s)\n' "$(echo "$end - $start" | bc)"
rm -rf "$out"
