# Run at build time (cmake -P) by the sticky_version_header target: writes
# OUT from IN with PROJECT_VERSION and the source tree's git commit, and touches OUT
# only when its text changes, so a build after a commit restamps the binaries and a
# build with nothing new recompiles nothing.
# Inputs: -DSRC=<source dir> -DIN=<version.h.in> -DOUT=<version.h> -DPROJECT_VERSION=<x.y>
set(STICKY_GIT_COMMIT "unknown")
find_program(_git git)
if(_git AND EXISTS "${SRC}/.git")
  execute_process(COMMAND ${_git} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${SRC} OUTPUT_VARIABLE _commit
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _rc)
  if(_rc EQUAL 0 AND _commit)
    set(STICKY_GIT_COMMIT "${_commit}")
    execute_process(COMMAND ${_git} diff --quiet HEAD --
                    WORKING_DIRECTORY ${SRC} RESULT_VARIABLE _dirty ERROR_QUIET)
    if(NOT _dirty EQUAL 0)
      set(STICKY_GIT_COMMIT "${STICKY_GIT_COMMIT}-dirty")
    endif()
  endif()
endif()
configure_file(${IN} ${OUT} @ONLY)  # rewrites OUT only when the text differs
