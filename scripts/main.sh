#!/usr/bin/env bash
# The main job: install, build, and reproduce the published figures into results/.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/steps.sh  # step NAME CMD: CMD, timed for scripts/timings.sh
step setup scripts/setup.sh
step build scripts/build.sh
step "reproduce cabanes2019" ./build/cosim reproduce cabanes2019 --out results/cabanes2019
step "reproduce nus2024" ./build/cosim reproduce nus2024 --out results/nus2024
