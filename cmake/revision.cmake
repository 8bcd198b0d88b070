# Writes the git revision of SOURCE_DIR to OUT, only when it changed: run at every build by
# the cosim_revision target (CMakeLists.txt), so that `cosim --version` names the revision
# built, and a moved HEAD rewrites one small file and recompiles nothing.
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc ERROR_QUIET)
if(rc OR revision STREQUAL "")
  set(revision "unknown (not a git checkout)")
endif()
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL "${revision}\n")
  file(WRITE "${OUT}" "${revision}\n")
endif()
