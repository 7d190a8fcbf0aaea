# Catch2 v2 test programs, one per module, each registered test case by test case
# with ctest (catch_discover_tests), so `ctest` counts and reports every case.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(sticky_catch_main STATIC catch_main.cpp)
target_link_libraries(sticky_catch_main PUBLIC Catch2::Catch2)
sticky_target(sticky_catch_main)
# GCC 12 reports a false maybe-uninitialized inside <regex> (used by Catch2's main)
# when the sanitizers are on; that is Catch2's code, not ours.
if(STICKY_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(sticky_catch_main PRIVATE -Wno-maybe-uninitialized)
endif()

# sticky_add_test(NAME SOURCES... LIBS libs... [LABELS labels...] [LOCK name]): one test
# program of Catch2 cases; LABELS become ctest labels of every case (e.g. "long", for
# ctest -L / -LE); LOCK a ctest RESOURCE_LOCK, so no two of its cases run at once.
function(sticky_add_test name)
  cmake_parse_arguments(T "" "LOCK" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE sticky_catch_main ${T_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE STICKY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  sticky_target(${name})
  set(labels "")
  if(T_LABELS)
    set(labels LABELS ${T_LABELS})
  endif()
  set(lock "")
  if(T_LOCK)
    set(lock RESOURCE_LOCK ${T_LOCK})
  endif()
  catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
                       PROPERTIES TIMEOUT 300 ${labels} ${lock})
endfunction()

add_subdirectory(touch)
add_subdirectory(cloth)
add_subdirectory(teleop)
add_subdirectory(render)
add_subdirectory(scenario)
add_subdirectory(app)
add_subdirectory(live)
add_subdirectory(cluster)
add_subdirectory(hostile)
