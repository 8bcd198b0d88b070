#!/usr/bin/env bash
# The main job: install, build, and reproduce the published figures into results/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
./build/cosim reproduce --paper cabanes2019 --out results/cabanes2019
./build/cosim reproduce --paper nus2024 --out results/nus2024
