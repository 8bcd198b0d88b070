# Sourced by scripts/build.sh and scripts/build-asan.sh (and tests/build_scripts_test.sh):
#   configure SOURCE_DIR BUILD_DIR [CMAKE_ARGS...]
# configures BUILD_DIR for SOURCE_DIR with Ninja when it needs it, and fails (status 1,
# CMake's output on stderr) when CMake fails.
#
# It needs it when BUILD_DIR has no build.ninja, when one of build.ninja's inputs changed
# since the last configure (a CMakeLists.txt, a kernel descriptor, the kernel generator,
# or the set of files a CONFIGURE_DEPENDS glob finds: a new kernels/NAME/kernel.yaml), or
# when BUILD_DIR was configured for another source tree. Ninja's own regeneration of
# build.ninja cannot be relied on for the second: it runs the old build file's Verilator
# steps first. Nor for the third: a copied checkout's build/ names the old tree's files
# everywhere, so Ninja built the old tree's sources ("no work to do") and CMake refused
# the copied cache ("CMakeCache.txt directory ... is different"). Such a directory is
# configured afresh: its cache and CMake's own files go (everything is rebuilt anyway, as
# every command names the tree; ccache makes that cheap). Configuring takes tens of seconds for build/ (Verilator runs once
# per variant), so it is not done when nothing changed.

# The source tree BUILD_DIR's cache was configured for, or nothing.
configured_source() {
  # No cache yet is no tree (sed's status 2 on a missing file would end a set -e caller).
  [ -f "$1/CMakeCache.txt" ] || return 0
  sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$1/CMakeCache.txt"
}

# Whether BUILD_DIR's build.ninja is missing or older than one of its inputs.
build_file_stale() {
  local dir=$1 f
  [ -f "$dir/build.ninja" ] || return 0
  # Touches cmake.verify_globs, one of build.ninja's inputs, when a glob's files changed.
  if [ -f "$dir/CMakeFiles/VerifyGlobs.cmake" ]; then
    cmake -P "$dir/CMakeFiles/VerifyGlobs.cmake" >/dev/null || return 0
  fi
  for f in $(awk '/^build build.ninja:/{f=1} f{print} f&&!/\$$/{exit}' "$dir/build.ninja" | tr ' ' '\n' | grep '^/'); do
    if [ ! -e "$f" ] || [ "$f" -nt "$dir/build.ninja" ]; then return 0; fi
  done
  return 1
}

configure() {
  local src dir=$2 home
  src=$(cd "$1" && pwd -P)
  shift 2
  home=$(configured_source "$dir")
  if [ -n "$home" ] && [ "$(cd "$home" 2>/dev/null && pwd -P)" != "$src" ]; then
    echo "configure: $dir was configured for $home, not $src: configuring it afresh" >&2
    rm -rf "$dir/CMakeCache.txt" "$dir/CMakeFiles" "$dir/build.ninja"
  fi
  build_file_stale "$dir" || return 0
  mkdir -p "$dir"
  # CMake's stdout (long: a line per Verilated variant) goes to a log, its warnings and
  # errors to stderr. An explicit test, not set -e, which a caller's condition would turn
  # off (a function called in an `if` runs without it).
  if ! cmake -S "$src" -B "$dir" -G Ninja "$@" >"$dir/configure.log"; then
    echo "configure: CMake failed for $dir (its output: $dir/configure.log)" >&2
    return 1
  fi
  touch "$dir/build.ninja"  # CMake leaves it alone when its text is unchanged
}
