# The command-line reference in docs/cli.md is the --help text of every subcommand:
# this test fails when they drift apart (tools/cli_doc > docs/cli.md regenerates it).
add_test(NAME "docs: cli.md matches --help"
         COMMAND ${PROJECT_SOURCE_DIR}/tools/cli_doc --check ${PROJECT_SOURCE_DIR}/docs/cli.md $<TARGET_FILE:sticky>)
set_tests_properties("docs: cli.md matches --help" PROPERTIES LABELS docs TIMEOUT 60)
