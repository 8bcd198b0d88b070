#!/usr/bin/env bash
# scripts/cmake-configure.sh on a tiny CMake project (a second or two, no compiler): a
# configured tree is left alone, a copied checkout's build directory is configured for
# the copy and builds the copy's sources, and a CMake failure fails the caller.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
source "$here/scripts/cmake-configure.sh"

mkdir "$tmp/a"
cat > "$tmp/a/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.16)
project(t NONE)
add_custom_command(OUTPUT out.txt COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_SOURCE_DIR}/in.txt out.txt
                   DEPENDS ${CMAKE_SOURCE_DIR}/in.txt)
add_custom_target(t ALL DEPENDS out.txt)
CM
echo a > "$tmp/a/in.txt"
# A fresh directory as build-asan.sh configures it: a caller under set -e, not in a
# condition (which would turn set -e off and hide a failing command inside).
bash -e -c "source '$here/scripts/cmake-configure.sh'; configure '$tmp/a' '$tmp/a/build'" ||
  fail "configuring a fresh directory under set -e"
ninja -C "$tmp/a/build" >/dev/null
[ "$(cat "$tmp/a/build/out.txt")" = a ] || fail "the first build"

# Nothing changed: no CMake run.
rm "$tmp/a/build/configure.log"
configure "$tmp/a" "$tmp/a/build" || fail "configuring an up-to-date directory"
[ ! -e "$tmp/a/build/configure.log" ] || fail "CMake reran with nothing changed"

# A copied checkout: configured for the copy, and the copy's sources are built.
cp -a "$tmp/a" "$tmp/b"
echo b > "$tmp/b/in.txt"
touch -d '1 hour ago' "$tmp/b/in.txt"  # older than the copied outputs: only the paths tell
configure "$tmp/b" "$tmp/b/build" 2>"$tmp/err" || fail "configuring a copied build directory"
grep -q "was configured for $tmp/a" "$tmp/err" || fail "no word of the other tree: $(cat "$tmp/err")"
[ "$(configured_source "$tmp/b/build")" = "$tmp/b" ] || fail "the copy's cache still names $(configured_source "$tmp/b/build")"
ninja -C "$tmp/b/build" >/dev/null
[ "$(cat "$tmp/b/build/out.txt")" = b ] || fail "the copy built the old tree's input"

# A CMake failure is the caller's failure, in a condition (no set -e) and under set -e.
echo 'message(FATAL_ERROR "broken on purpose")' >> "$tmp/b/CMakeLists.txt"
if configure "$tmp/b" "$tmp/b/build" 2>"$tmp/err"; then fail "a CMake failure returned 0"; fi
grep -q "CMake failed for $tmp/b/build" "$tmp/err" || fail "no failure message: $(cat "$tmp/err")"
if bash -c "set -euo pipefail; source '$here/scripts/cmake-configure.sh'; configure '$tmp/b' '$tmp/b/build'; echo reached" \
     >"$tmp/out" 2>/dev/null; then
  fail "a script under set -e went on after a CMake failure"
fi
[ ! -s "$tmp/out" ] || fail "a script under set -e went on after a CMake failure"
echo "configure: all checks passed"
