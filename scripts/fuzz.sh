#!/usr/bin/env bash
# libFuzzer campaigns over cosim's input readers, one target after the other on one core:
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]    (default 600 s each, every target)
#   scripts/fuzz.sh --smoke                             (12 s each: scripts/test.sh's run)
# Targets: scans cloud config sweep http (tests/fuzz/fuzz_TARGET.cpp). Each starts from its
# seed corpus tests/fuzz/corpus/TARGET/ and keeps what it finds in
# build-asan/fuzz/corpus/TARGET/; a crash is written to build-asan/fuzz/crash-TARGET-*,
# ends the campaign with a non-zero status, and is replayed by
#   build-asan/fuzz_TARGET build-asan/fuzz/crash-TARGET-...
# Each target's final line (execs, coverage) goes to build-asan/fuzz/TARGET.stats.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/steps.sh
seconds=600
if [ "${1:-}" = "--smoke" ]; then seconds=12; shift; elif [[ "${1:-}" =~ ^[0-9]+$ ]]; then seconds=$1; shift; fi
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scans cloud config sweep http)
step "build-asan/ (fuzz targets)" scripts/build-asan.sh $(printf 'fuzz_%s ' "${targets[@]}")
source scripts/sanitizer-env.sh
mkdir -p build-asan/fuzz
status=0
for t in "${targets[@]}"; do
  mkdir -p "build-asan/fuzz/corpus/$t"
  extra=()
  # The servers' threads keep their allocations from one input to the next: not a leak.
  [ "$t" = http ] && extra+=(-detect_leaks=0)
  # The sweep constraints' std::regex recurses per character: inputs stay below 4 kB.
  # -timeout is wall-clock: the first input of http starts both servers (the lidar server
  # ray-casts the museum) and sweep's first hashes the build's sources; on a loaded shared
  # machine at nice 19 that took over 20 s with 1 s of CPU, a false "timeout" crash.
  log="build-asan/fuzz/$t.log"
  if ! "build-asan/fuzz_$t" "build-asan/fuzz/corpus/$t" "tests/fuzz/corpus/$t" -max_total_time="$seconds" \
      -max_len=4096 -timeout=60 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="build-asan/fuzz/crash-$t-" "${extra[@]}" > "$log" 2>&1; then
    echo "fuzz: $t FAILED; see $log and build-asan/fuzz/crash-$t-*" >&2
    tail -40 "$log" >&2
    status=1
  fi
  stats=$(grep -E '^#[0-9]+.*(DONE|cov:)' "$log" | tail -1 || true)
  execs=$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}' || true)
  echo "$t: ${seconds} s, ${execs:-?} execs; last: ${stats}" | tee "build-asan/fuzz/$t.stats"
done
exit $status
