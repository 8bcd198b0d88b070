# Sourced by the scripts the README's two commands run (test.sh, main.sh, build.sh,
# fuzz.sh):  step NAME COMMAND...  runs COMMAND and, when COSIM_TIMINGS names a file,
# appends "SCRIPT<TAB>NAME<TAB>SECONDS" to it. scripts/timings.sh sets it on a clean clone
# and writes docs/timings.md from it. A failing COMMAND fails as it would unwrapped.
step() {
  local name=$1 t0 status=0
  shift
  t0=$(date +%s.%N)
  "$@" || status=$?
  if [ -n "${COSIM_TIMINGS:-}" ]; then
    printf '%s\t%s\t%.1f\t%s\n' "$(basename "$0")" "$name" "$(echo "$(date +%s.%N) - $t0" | bc)" \
      "$([ $status -eq 0 ] && echo ok || echo "failed ($status)")" >> "$COSIM_TIMINGS"
  fi
  return $status
}
