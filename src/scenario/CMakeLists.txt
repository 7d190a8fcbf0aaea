# Scenarios: files, the scripted and watching operators, the towel, judging a task
# (the runner that drives a scenario is session/run.h).
add_library(sticky_scenario STATIC
  app_setup.cpp
  cloth_measures.cpp
  criteria_eval.cpp
  expression.cpp
  measure_registry.cpp
  observer.cpp
  render_scene.cpp
  results.cpp
  scenario_file.cpp
  scene_export.cpp
  scene_overlay.cpp
  scripted_operator.cpp
  text_output.cpp
  trace_header.cpp
  towel.cpp
  towel_contact.cpp
  towel_grid.cpp
  verdict_overlay.cpp
  watching_operator.cpp
)
target_include_directories(sticky_scenario PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sticky_scenario
  PUBLIC sticky_touch sticky_render
  PRIVATE sticky_touch_io sticky_cloth sticky_teleop sticky_mj nlohmann_json::nlohmann_json sticky_version)
sticky_target(sticky_scenario)
# The towel's 4- and 8-lane projections give the same bits only if no multiply-add is
# fused (towel_grid.h).
set_source_files_properties(towel_grid.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
