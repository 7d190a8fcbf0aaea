# The command-line reference in docs/cli.md is the --help text of every subcommand:
# this test fails when they drift apart (tools/cli_doc > docs/cli.md regenerates it).
add_test(NAME "docs: cli.md matches --help"
         COMMAND ${PROJECT_SOURCE_DIR}/tools/cli_doc --check ${PROJECT_SOURCE_DIR}/docs/cli.md $<TARGET_FILE:sticky>)
set_tests_properties("docs: cli.md matches --help" PROPERTIES LABELS docs TIMEOUT 60)

# sweep and merge through the real binary (results naming, sweep id, --resume,
# --min-success, Slurm array variables, CSV, output paths checked before a run).
add_test(NAME "cli: sweep and merge" COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.sh $<TARGET_FILE:sticky> ${PROJECT_SOURCE_DIR})
set_tests_properties("cli: sweep and merge" PROPERTIES LABELS cli TIMEOUT 120)

# liblo's oscsendfile sends a sticky recording into `sticky live`: same frames as a
# replay of the file (fixed UDP port 39333).
add_test(NAME "cli: oscsendfile into live gives the replay's frames"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_oscsendfile.sh $<TARGET_FILE:sticky> ${PROJECT_SOURCE_DIR} 39333)
set_tests_properties("cli: oscsendfile into live gives the replay's frames" PROPERTIES LABELS cli TIMEOUT 120)

# `cmake --install`, moved elsewhere, runs on its own share/sticky (and STICKY_DATA,
# --data-dir): no source tree needed.
add_test(NAME "cli: a moved install runs on its own data" COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_BINARY_DIR})
set_tests_properties("cli: a moved install runs on its own data" PROPERTIES LABELS cli TIMEOUT 300)

# bench --json (one array), --jsonl, --csv at full precision, '-' for stdout.
add_test(NAME "cli: bench output formats" COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_formats.sh $<TARGET_FILE:sticky>)
set_tests_properties("cli: bench output formats" PROPERTIES LABELS cli TIMEOUT 300)

# The layering of docs/architecture.md ("What may include what") holds for every
# #include "folder/..." in src/ and bench/.
add_test(NAME "docs: the layers in architecture.md hold"
         COMMAND ${PROJECT_SOURCE_DIR}/tools/check_layers ${PROJECT_SOURCE_DIR})
set_tests_properties("docs: the layers in architecture.md hold" PROPERTIES LABELS docs TIMEOUT 60)

# sticky --version names the source tree's commit (the stamp is refreshed per build).
add_test(NAME "cli: --version names the source tree's commit"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_version.sh $<TARGET_FILE:sticky> ${PROJECT_SOURCE_DIR})
set_tests_properties("cli: --version names the source tree's commit" PROPERTIES LABELS cli TIMEOUT 30)
