#!/usr/bin/env bash
# Benchmarks (timings are never asserted in tests): kernel stepping inside the
# co-simulation against a bare C++ loop, the reproductions computed and cached, and the
# TLM-2.0 binding against the direct one. Ratios within this one run: the machine is shared.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
./build/bench_kernel_stepping
out=$(mktemp -d)
# The reproductions (issue 24), each into a cache of its own: once computed (every
# reading, the full-size RTL check), then three times with nothing changed (the cache
# hits; the median). Wall seconds: on a shared machine compare them within this run.
# Beside them, host time per simulated kernel cycle: the cabanes2019 default run's PL
# cycles (host.json), and the Verilated EDT cycles of nus2024's full-size check.
export COSIM_CACHE_DIR="$out/cache"
wall() {  # the wall seconds of the command
  local start end
  start=$(date +%s.%N)
  "$@" >/dev/null 2>&1 || { echo "bench: $* failed" >&2; exit 1; }
  end=$(date +%s.%N)
  echo "$end - $start" | bc
}
median3() { printf '%s\n' "$@" | sort -g | sed -n 2p; }
for paper in cabanes2019 nus2024; do
  computed=$(wall ./build/cosim reproduce "$paper" --out "$out/$paper-computed")
  hit=$(median3 "$(wall ./build/cosim reproduce "$paper" --out "$out/$paper")" \
                "$(wall ./build/cosim reproduce "$paper" --out "$out/$paper")" \
                "$(wall ./build/cosim reproduce "$paper" --out "$out/$paper")")
  per_cycle=$(python3 - "$out/$paper-computed" "$paper" "$computed" <<'PY'
import json, sys
d, paper, wall = sys.argv[1], sys.argv[2], float(sys.argv[3])
host = json.load(open(f"{d}/{paper}/host.json"))
if paper == "cabanes2019":
    cycles = host["pl_cycles_simulated"]
    print(f"default run {1e9 * host['host_seconds'] / cycles:.0f} ns of host time per simulated PL cycle "
          f"({cycles} cycles); the computed reproduction {1e9 * wall / cycles:.0f} ns per default-run cycle")
else:
    s = json.load(open(f"{d}/{paper}/summary.json"))["accelerator"]["rtl_full_size"]
    cycles = s["rtl_cycles_stepped"]
    print(f"full-size check {1e9 * host['rtl_full_size_host_seconds'] / cycles:.0f} ns of host time per Verilated "
          f"EDT cycle ({cycles} cycles); the computed reproduction {1e9 * wall / cycles:.0f} ns per such cycle")
PY
)
  printf 'cosim reproduce %s: computed %.1f s wall, cached %.1f s (median of 3): cached/computed %.2f; %s\n' \
    "$paper" "$computed" "$hit" "$(echo "$hit / $computed" | bc -l)" "$per_cycle"
done
unset COSIM_CACHE_DIR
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
