#!/usr/bin/env bash
# Regenerates tests/golden/small.summary.json after an intended change to a model, a
# kernel or the platform; commit it so the change shows in the diff.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
out=$(mktemp -d)
./build/cosim run tests/golden/small.yaml --out "$out/run"
cp "$out/run/summary.json" tests/golden/small.summary.json
rm -rf "$out"
git --no-pager diff --stat -- tests/golden/small.summary.json
