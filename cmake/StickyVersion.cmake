# The version and git commit baked into every sticky binary (`sticky --version`,
# results JSON, traces, bench rows, recordings). STICKY_GIT_COMMIT is the short hash
# of HEAD, with "-dirty" when the tree has uncommitted changes, or "unknown" outside a
# git checkout (a source tarball). It is refreshed on every build, not only at
# configure time (cmake/WriteVersion.cmake): results must name the commit that made them.
set(_version_h ${PROJECT_BINARY_DIR}/generated/version/version.h)
set(_write_version ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DIN=${PROJECT_SOURCE_DIR}/src/version/version.h.in
    -DOUT=${_version_h} -DPROJECT_VERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/WriteVersion.cmake)
execute_process(COMMAND ${_write_version})  # there at configure time for the first build
add_custom_target(sticky_version_header ALL COMMAND ${_write_version} BYPRODUCTS ${_version_h}
                  COMMENT "sticky: version stamp")
# sticky_version: the generated header, for every module that stamps its outputs.
add_library(sticky_version INTERFACE)
target_include_directories(sticky_version INTERFACE ${PROJECT_BINARY_DIR}/generated)
add_dependencies(sticky_version sticky_version_header)
