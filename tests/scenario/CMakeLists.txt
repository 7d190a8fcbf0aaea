sticky_add_test(test_scenario
  SOURCES test_scenario_files.cpp test_operator.cpp test_watching.cpp test_scenario_runs.cpp test_hostile_scenarios.cpp test_measure_registry.cpp
  LIBS sticky_session sticky_scenario sticky_teleop sticky_touch_io nlohmann_json::nlohmann_json mujoco::mujoco)
# The towel's two-way frictional contact with MuJoCo (issue 13), on small MJCF scenes.
sticky_add_test(test_towel
  SOURCES test_towel_contact.cpp test_towel_grid.cpp
  LIBS sticky_scenario sticky_cloth sticky_teleop mujoco::mujoco)
# The 10-simulated-minute teleop run: its own program with the ctest label "long"
# (`ctest -L long` runs it, `ctest -LE long` leaves it out).
sticky_add_test(test_long_run
  SOURCES test_long_run.cpp
  LIBS sticky_teleop mujoco::mujoco
  LABELS long)

# Every scenario on its default seed, through the command line users run: exit 0
# means the task succeeded. New scenario files are picked up at configure time.
file(GLOB_RECURSE STICKY_SCENARIO_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
foreach(f ${STICKY_SCENARIO_FILES})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/scenarios ${f})
  add_test(NAME "scenario: ${rel}" COMMAND sticky run ${f} WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties("scenario: ${rel}" PROPERTIES TIMEOUT 600 LABELS scenario)
endforeach()

# The nightly evaluation (issue 12): every scenario with hidden conditions over seeds
# 100..199, the seeds no one tunes on, through `sticky sweep`; it fails below 90%
# success. Not in CI (100 runs a task): configure with -DSTICKY_NIGHTLY=ON, then
# `ctest -L nightly`.
option(STICKY_NIGHTLY "register the nightly evaluation sweeps (ctest -L nightly)" OFF)
if(STICKY_NIGHTLY)
  foreach(f ${STICKY_SCENARIO_FILES})
    file(STRINGS ${f} hidden_lines REGEX "^hidden:")
    if(hidden_lines)
      file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/scenarios ${f})
      add_test(NAME "nightly: ${rel} seeds 100..199"
               COMMAND sticky sweep ${f} --seeds 100..199 --min-success 0.9 --results-dir nightly/${rel}
               WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
      set_tests_properties("nightly: ${rel} seeds 100..199" PROPERTIES TIMEOUT 7200 LABELS nightly)
    endif()
  endforeach()
endif()
