# The version and git commit baked into every sticky binary at configure time
# (`sticky --version`, results JSON, bench rows, recordings). STICKY_GIT_COMMIT is
# the short hash of HEAD, with "-dirty" when the tree has uncommitted changes, or
# "unknown" outside a git checkout (a source tarball). Re-run cmake to refresh it.
find_package(Git QUIET)
set(STICKY_GIT_COMMIT "unknown")
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE _commit
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _rc)
  if(_rc EQUAL 0 AND _commit)
    set(STICKY_GIT_COMMIT "${_commit}")
    execute_process(COMMAND ${GIT_EXECUTABLE} diff --quiet HEAD --
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} RESULT_VARIABLE _dirty ERROR_QUIET)
    if(NOT _dirty EQUAL 0)
      set(STICKY_GIT_COMMIT "${STICKY_GIT_COMMIT}-dirty")
    endif()
  endif()
endif()
configure_file(${PROJECT_SOURCE_DIR}/src/version/version.h.in
               ${PROJECT_BINARY_DIR}/generated/version/version.h @ONLY)
# sticky_version: the generated header, for every module that stamps its outputs.
add_library(sticky_version INTERFACE)
target_include_directories(sticky_version INTERFACE ${PROJECT_BINARY_DIR}/generated)
