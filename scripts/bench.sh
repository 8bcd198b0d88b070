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
./build/cosim reproduce cabanes2019 --out "$out/r"
end=$(date +%s.%N)
printf 'cosim reproduce cabanes2019: %.2f s wall (issue 2 asks for < 10 s)\n' "$(echo "$end - $start" | bc)"
start=$(date +%s.%N)
./build/cosim run examples/nus2024/nus2024.yaml --out "$out/slam"
end=$(date +%s.%N)
printf 'cosim run nus2024 (1000 scans, KV260 + EDT IP co-simulated, with the software profiles): %.2f s wall (issue 3 asks for < 60 s)\n' "$(echo "$end - $start" | bc)"
# The TLM-2.0 binding against the direct one (README, "Binding foreign SystemC IP"): the
# same offload, bound each way, in this one run; their summaries must be the same bytes.
# CPU time (user + system), the least of three runs each: wall time on a shared machine
# is mostly other people's work.
plat="$PWD/configs/platforms/"
cpu_s() {  # the CPU seconds of `cosim run CONFIG --out DIR`
  local TIMEFORMAT='%U %S' t
  t=$( { time ./build/cosim run "$1" --out "$2" >/dev/null; } 2>&1 )
  echo "$t" | awk '{print $1 + $2}'
}
for case in "og axi_dma 1500000" "og axis_fifo 8000"; do
  set -- $case
  sed -e "s|platform: ../platforms/|platform: $plat|" -e "s|kernel: edt |kernel: $1 |" -e "s|words: 4096 |words: $3 |" \
      -e "s|integration: axi_dma |integration: $2 |" configs/experiments/offload.yaml > "$out/direct.yaml"
  sed -e "s|# binding: direct |binding: tlm |" "$out/direct.yaml" > "$out/tlm.yaml"
  times=""
  for _ in 1 2 3; do
    for b in direct tlm; do
      rm -rf "$out/$b"
      times+="$b $(cpu_s "$out/$b.yaml" "$out/$b")"$'\n'
    done
    cmp -s "$out/direct/summary.json" "$out/tlm/summary.json" || { echo "bench: the TLM binding's summary differs" >&2; exit 1; }
  done
  echo -n "$times" | awk -v what="offload $1 through $2, $3 words" '
    { if (!($1 in best) || $2 < best[$1]) best[$1] = $2 }
    END { printf "%s: direct %.2f s, TLM-2.0 sockets %.2f s CPU: TLM/direct %.2f (same summary)\n",
          what, best["direct"], best["tlm"], best["tlm"] / best["direct"] }'
done
rm -rf "$out"
