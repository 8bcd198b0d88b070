#!/usr/bin/env bash
# A kernel and an application of a user's own, from a folder outside the repository:
# tests/out_of_tree/ is copied to /tmp, built in with -DCOSIM_KERNEL_DIRS and
# -DCOSIM_APPLICATION_DIRS (no file of the repository edited), and its experiment runs
# through the AXI4-Stream FIFO and the AXI DMA, the answer checked against the golden
# model. The build names the user's kernel and edt_doc alone (examples/nus2024/edt_variants.cpp, the
# NUS analysis, still links edt_doc's golden model: issue 21), so it verilates little; it
# still compiles the framework (minutes): label slow.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
ext=/tmp/cosim-out-of-tree-$(id -u)
build=$src/build/out-of-tree
before=$(git -C "$src" status --porcelain)
rm -rf "$ext"
mkdir -p "$ext"
cp -r "$src/tests/out_of_tree/." "$ext/"
mkdir -p "$build"
log=$build/out-of-tree.log
if ! { cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
         -DCOSIM_KERNEL_DIRS="$src/kernels/edt_doc;$ext/kernels" -DCOSIM_APPLICATION_DIRS="$src/apps;$ext/apps" &&
       cmake --build "$build" --target cosim -j"$(nproc)"; } >"$log" 2>&1; then
  tail -30 "$log" >&2
  exit 1
fi
"$build/cosim" kernels | grep -q '^median3 '
for integration in axis_fifo axi_dma; do
  cat > "$ext/$integration.yaml" <<YAML
kind: one_shot
experiment: median3-$integration
platform: $src/configs/platforms/zedboard.yaml
frame: {kernel: median3, words: 1000, integration: $integration}
YAML
  rm -rf "$ext/out-$integration"
  "$build/cosim" run "$ext/$integration.yaml" --out "$ext/out-$integration"
  grep -q '"output_matches_golden": true' "$ext/out-$integration/summary.json"
  grep -q '"median3"' "$ext/out-$integration/summary.json"
  echo "median3 through $integration: $(grep -o '"total_us": [0-9.e+-]*' "$ext/out-$integration/summary.json")"
done
# No file of the repository was edited for it.
[ "$(git -C "$src" status --porcelain)" = "$before" ]
rm -rf "$ext"
