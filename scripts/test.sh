#!/usr/bin/env bash
# Install, build, run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/steps.sh  # step NAME CMD: CMD, timed for scripts/timings.sh
step setup scripts/setup.sh
step build scripts/build.sh
step ctest ctest --test-dir build --output-on-failure -j"$(nproc)" -LE slow
# The regression of kernel cycles and modelled times against results/baselines/.
step "cosim check" ./build/cosim check --junit build/cosim-check.xml
# Every declared calibration is still at its fit: a change that moved a calibrated figure
# must refit (scripts/calibrate.py) and commit, or the figure would be neither fitted nor
# predicted.
step "calibrate.py --check" scripts/calibrate.py --check
# Each fuzz target for 12 s (about a minute in all) on the ASan + UBSan build in
# build-asan/; a crash fails the suite. Long campaigns: scripts/fuzz.sh SECONDS.
step "fuzz.sh --smoke" scripts/fuzz.sh --smoke
