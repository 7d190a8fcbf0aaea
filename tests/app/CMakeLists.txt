# The command-line reference in docs/cli.md is the --help text of every subcommand:
# this test fails when they drift apart (tools/cli_doc > docs/cli.md regenerates it).
add_test(NAME "docs: cli.md matches --help"
         COMMAND ${PROJECT_SOURCE_DIR}/tools/cli_doc --check ${PROJECT_SOURCE_DIR}/docs/cli.md $<TARGET_FILE:sticky>)
set_tests_properties("docs: cli.md matches --help" PROPERTIES LABELS docs TIMEOUT 60)

# sweep and merge through the real binary (results naming, sweep id, --resume,
# --min-success, Slurm array variables, CSV, output paths checked before a run).
add_test(NAME "cli: sweep and merge" COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.sh $<TARGET_FILE:sticky> ${PROJECT_SOURCE_DIR})
set_tests_properties("cli: sweep and merge" PROPERTIES LABELS cli TIMEOUT 120)
