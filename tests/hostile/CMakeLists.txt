# The hostile-input corpus (issue 14), each file one ctest case run through the real
# `sticky` by run_case.py (exit code, "file:line: field: what", peak memory < 500 MB,
# < 60 s, no terminal control bytes in the output). make_corpus.py writes the files.
# Label "hostile": `ctest -L hostile` runs only these.
# Debian's python3 (tools/deps.txt) first: a version-manager shim in PATH can cost
# seconds per start, and the corpus starts it once per case.
find_program(STICKY_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT STICKY_PYTHON3)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(STICKY_PYTHON3 ${Python3_EXECUTABLE})
endif()
set(run_case ${STICKY_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_case.py)

# sticky_hostile_case(NAME MODE ARGS...): one case; MODE as run_case.py's.
function(sticky_hostile_case name mode)
  add_test(NAME "hostile: ${name}" COMMAND ${run_case} ${mode} -- $<TARGET_FILE:sticky> ${ARGN}
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties("hostile: ${name}" PROPERTIES TIMEOUT 120 LABELS hostile)
endfunction()

# sticky_hostile_corpus(FOLDER EXT MODE ARGS...): every FOLDER/*.EXT, the file first.
function(sticky_hostile_corpus folder ext mode)
  file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.${ext})
  foreach(f ${files})
    get_filename_component(n ${f} NAME)
    sticky_hostile_case("${folder}/${n}" ${mode} ${ARGN} ${f})
  endforeach()
endfunction()

sticky_hostile_corpus(scenarios/reject yaml reject run)
sticky_hostile_corpus(scenarios/run yaml run run)
sticky_hostile_corpus(recordings/reject osc reject replay --app monitor -q)
sticky_hostile_corpus(recordings/replay osc ok replay --app monitor)
sticky_hostile_corpus(recordings/app_reject osc reject replay --app cloth)

# Command-line cases: outputs and options (items 8, 15, 16, 17).
set(ok_scenario ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/run/tiny_time.yaml)
set(ok_recording ${CMAKE_CURRENT_SOURCE_DIR}/recordings/replay/newline_escapes.osc)
sticky_hostile_case("cli: --video in a missing folder" "usage;--contains;does not exist" run ${ok_scenario} --video /missing/x.mp4)
# MODE may carry run_case.py's --contains: "usage;--contains;TEXT".
set(full "usage;--contains;No space left")
sticky_hostile_case("cli: --video /dev/full" "usage;--contains;ffmpeg" run ${ok_scenario} --video /dev/full)
sticky_hostile_case("cli: --results /dev/full" "${full}" run ${ok_scenario} --results /dev/full)
sticky_hostile_case("cli: --trace /dev/full" "${full}" run ${ok_scenario} --trace /dev/full)
sticky_hostile_case("cli: --frames /dev/full" "${full}" replay ${ok_recording} --app monitor --frames /dev/full)
sticky_hostile_case("cli: live --record /dev/full" "${full}" live --port 0 --duration 0.3 --record /dev/full)
sticky_hostile_case("cli: --allow garbage" "usage;--contains;not an IPv4 address" live --port 0 --duration 0.1 --allow garbage)
sticky_hostile_case("cli: --allow ::1" "usage;--contains;not an IPv4 address" live --port 0 --duration 0.1 --allow ::1)
sticky_hostile_case("cli: --allow localhost" ok live --port 0 --duration 0.1 --allow localhost)
sticky_hostile_case("cli: --max-particles is the budget" reject run ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/run/edge_values.yaml --max-particles 1000)
sticky_hostile_case("cli: --max-steps lifts the budget" run run ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/reject/steps_over_budget.yaml --max-steps 20000 --max-file-kb 2048)
sticky_hostile_case("cli: --frames with a source that is not UTF-8" ok replay
                    ${CMAKE_CURRENT_SOURCE_DIR}/recordings/replay/invalid_utf8_source.osc --app monitor
                    --frames ${PROJECT_BINARY_DIR}/hostile_invalid_utf8.jsonl)
sticky_hostile_case("cli: replay uses the recorded --flip-u" "ok;--contains;u=0.750" replay
                    ${CMAKE_CURRENT_SOURCE_DIR}/recordings/replay/settings_flip_u.osc --app monitor)
add_test(NAME "hostile: cli: --bind 0.0.0.0 warns"
         COMMAND ${run_case} ok --contains "accepts touches from any host" -- $<TARGET_FILE:sticky>
                 live --bind 0.0.0.0 --port 0 --duration 0.1)
add_test(NAME "hostile: cli: --touch-timeout 0 means never (help)"
         COMMAND ${run_case} ok --contains "0 = never" -- $<TARGET_FILE:sticky> replay --help)
set_tests_properties("hostile: cli: --bind 0.0.0.0 warns" "hostile: cli: --touch-timeout 0 means never (help)"
                     PROPERTIES TIMEOUT 60 LABELS hostile)
