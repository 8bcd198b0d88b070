#!/usr/bin/env bash
# Load benchmark of the LIDAR simulator server (issue 4): wrk for 20 s at 64 connections
# on loopback must see no errors and at least 5,000 requests/s. A benchmark, not a test:
# it measures this machine.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
port=18080
./build/cosim lidar-server --port "$port" >/tmp/cosim-lidar-bench.log 2>&1 &
server=$!
trap 'kill -TERM $server 2>/dev/null || true' EXIT
for _ in $(seq 50); do grep -q listening /tmp/cosim-lidar-bench.log && break; sleep 0.1; done
out=$(wrk -t2 -c64 -d20s "http://127.0.0.1:$port/?param=0001")
echo "$out"
rps=$(echo "$out" | sed -n 's/^Requests\/sec: *\([0-9.]*\).*/\1/p')
errors=$(echo "$out" | sed -n 's/.*Socket errors: connect \([0-9]*\), read \([0-9]*\), write \([0-9]*\), timeout \([0-9]*\).*/\1+\2+\3+\4/p')
errors=$((${errors:-0}))
non2xx=$(echo "$out" | sed -n 's/.*Non-2xx or 3xx responses: *\([0-9]*\).*/\1/p')
errors=$((errors + ${non2xx:-0}))
printf 'lidar-server: %.0f requests/s, %d errors (issue 4 asks for >= 5000 and 0)\n' "$rps" "$errors"
awk -v r="$rps" -v e="$errors" 'BEGIN { exit !(r >= 5000 && e == 0) }'
