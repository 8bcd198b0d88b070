#!/usr/bin/env bash
# Times the README's two commands, step by step, on a clean clone of this checkout's HEAD,
# and writes the table to docs/timings.md (in this checkout: commit it).
#   scripts/timings.sh [--cold] [CLONE_DIR]      (default CLONE_DIR: build/timings/cosim)
# It runs scripts/test.sh, then scripts/main.sh, in the clone with COSIM_TIMINGS set, so
# that each `step` of those scripts (scripts/steps.sh) records its wall time; the table
# also lists the slowest tests and the build's largest items (Ninja's logs).
# The clone shares the machine's ccache: its builds mostly hit the cache unless --cold,
# which gives them an empty one (what a fresh machine's first build does). The default
# clone sits inside this checkout (build/ is ignored), so that ccache's base_dir (/work
# here) makes its compiles' paths the checkout's and the warm cache applies. Packages
# this machine has already installed make setup a check only. The table says which held.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd -P)
cold=false render_only=false
if [ "${1:-}" = "--cold" ]; then cold=true; shift; fi
# --render CLONE_DIR: rewrite the table from a finished run's files, without running.
if [ "${1:-}" = "--render" ]; then render_only=true; shift; fi
clone=${1:-$repo/build/timings/cosim}
ccache_counts() {  # hits misses, machine-wide (other users' compiles count too)
  ccache --print-stats 2>/dev/null | awk '$1 ~ /^(direct_cache_hit|preprocessed_cache_hit)$/ {h += $2}
    $1 == "cache_miss" {m += $2} END {print h + 0, m + 0}'
}
status=0
if ! $render_only; then
[ ! -e "$clone" ] || [ -z "$(ls -A "$clone")" ] || { echo "timings: $clone is not empty (remove it)" >&2; exit 2; }
mkdir -p "$(dirname "$clone")"
git clone -q "$repo" "$clone"
# The tests read ../shared/data beside the checkout.
shared=$(cd "$repo/../shared" && pwd -P)
[ -e "$(dirname "$clone")/shared" ] || ln -s "$shared" "$(dirname "$clone")/shared"
if $cold; then export CCACHE_DIR=$(mktemp -d /tmp/cosim-ccache.XXXXXX); fi
missing=0
for p in $(sed -n '/^packages=(/,/^)/p' "$repo/scripts/setup.sh" | sed 's/#.*//;s/packages=(//;s/)//'); do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing=$((missing + 1))
done
export COSIM_TIMINGS="$clone/timings.tsv"
: > "$COSIM_TIMINGS"
read -r hits0 misses0 < <(ccache_counts)
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
started=$(date -u '+%Y-%m-%d %H:%M UTC')
for cmd in test main; do
  t0=$(date +%s)
  (cd "$clone" && scripts/$cmd.sh) > "$clone/timings-$cmd.log" 2>&1 || status=$?
  printf '%s.sh\t(total)\t%s\t%s\n' "$cmd" "$(( $(date +%s) - t0 ))" "$([ $status -eq 0 ] && echo ok || echo "failed ($status)")" >> "$COSIM_TIMINGS"
  [ $status -eq 0 ] || { echo "timings: scripts/$cmd.sh failed; see $clone/timings-$cmd.log" >&2; break; }
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
read -r hits1 misses1 < <(ccache_counts)
hits=$((hits1 - hits0)) misses=$((misses1 - misses0))
printf '%s\n' "cold=$cold" "missing=$missing" "started='$started'" "load_before='$load_before'" \
  "load_after='$load_after'" "hits=$hits" "misses=$misses" > "$clone/timings.env"
fi
# A run stopped before its end (--render of it) has no timings.env: the table says so.
finished=true
if [ -f "$clone/timings.env" ]; then
  source "$clone/timings.env"
else
  finished=false cold=false missing=0 started=$(date -u -r "$clone/timings.tsv" '+%Y-%m-%d') load_before=? load_after=? hits=? misses=?
fi

mkdir -p "$repo/docs"
python3 - "$clone" "$repo/docs/timings.md" <<EOF
import collections, re, subprocess, sys
clone, out = sys.argv[1], sys.argv[2]
rows = collections.OrderedDict()
for line in open(f"{clone}/timings.tsv"):
    script, name, secs, outcome = line.rstrip("\n").split("\t")
    key = (script, name)
    prev = rows.get(key, (0.0, "ok"))
    rows[key] = (prev[0] + float(secs), outcome if outcome != "ok" else prev[1])
rev = subprocess.run(["git", "-C", clone, "log", "-1", "--format=%h %s"], capture_output=True, text=True).stdout.strip()
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
cores = subprocess.run(["nproc"], capture_output=True, text=True).stdout.strip()
L = ["# Timings of the README's two commands", "",
     "Written by \`scripts/timings.sh\`: a clean clone, \`scripts/test.sh\` then \`scripts/main.sh\`, each",
     "step's wall time (\`step\` in the scripts, scripts/steps.sh). Rerun it after a change that",
     "moves a step; do not edit by hand.", "",
     f"- Date: $started; revision: {rev[:120]}",
     f"- Machine: {cores} cores ({cpu}); load average before {'$load_before'}, after {'$load_after'}",
     "- ccache: " + ("empty (\`--cold\`): every compile ran, as on a fresh machine" if "$cold" == "true" else
                    "the machine's shared, warm cache: most compiles were cache hits, so the build steps are far below a fresh machine's") +
                f" (during the run, machine-wide: $hits hits, $misses misses)",
     "- Packages: " + ("all installed before the run: setup only checked them" if $missing == 0 else
                       f"{$missing} of setup.sh's packages were missing and were installed"),
     ]
if "$finished" != "true":
    L.append("- **Unfinished run**: it was stopped before its end; a step without a row below did not finish, and a command without a total did not finish")
# What the person who ran it adds about the run (timings.note in the clone), verbatim.
try:
    L += ["- Note: " + l for l in open(f"{clone}/timings.note").read().splitlines() if l.strip()]
except OSError:
    pass
L += ["", "| command | step | seconds | outcome |", "|---|---|---:|---|"]
for (script, name), (secs, outcome) in rows.items():
    label = f"**{name}**" if name == "(total)" else name
    L.append(f"| {script} | {label} | {secs:.0f} | {outcome} |")
# The slowest tests of the ctest step.
tests = []
for line in open(f"{clone}/timings-test.log", errors="replace"):
    m = re.search(r"Test\s+#\d+: (\S+) .*?(Passed|Failed|\*\*\*\S+)\s+([\d.]+) sec", line)
    if m: tests.append((float(m.group(3)), m.group(1), m.group(2)))
if tests:
    L += ["", f"Slowest of the {len(tests)} tests of the ctest step (wall seconds, at -j{cores}):", "",
          "| test | seconds |", "|---|---:|"]
    L += [f"| {n} | {s:.1f} |" for s, n, _ in sorted(tests, reverse=True)[:10]]
# The largest build items, from Ninja's logs (the last record of each output).
for d in ["build", "build-asan"]:
    try:
        lines = open(f"{clone}/{d}/.ninja_log").read().splitlines()[1:]
    except OSError:
        continue
    items = {}
    for l in lines:
        start, end, _, target, _ = l.split("\t")
        items[re.sub(r"^CMakeFiles/[^/]+\.dir/", "", target)[-70:]] = (int(end) - int(start)) / 1000
    total = sum(items.values())
    L += ["", f"\`{d}/\`: {len(items)} Ninja items, {total:.0f} s of compile and link in all; the largest:", "",
          "| item | seconds |", "|---|---:|"]
    L += [f"| {t} | {s:.1f} |" for t, s in sorted(items.items(), key=lambda x: -x[1])[:10]]
open(out, "w").write("\n".join(L) + "\n")
EOF
echo "timings: wrote $repo/docs/timings.md (clone: $clone)"
exit $status
