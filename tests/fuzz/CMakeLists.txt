# libFuzzer targets (clang only): the TUIO packet handler from raw UDP bytes to
# frames, the recording line parser, whole recordings with newlines in them, the
# scenario expression parser and the scenario reader. Run with tools/fuzz.
set(STICKY_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
function(sticky_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE ${STICKY_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  sticky_target(${name})
endfunction()
sticky_fuzz_target(fuzz_tuio_packet LIBS sticky_touch_tuio)
sticky_fuzz_target(fuzz_oscdump_line LIBS sticky_touch_tuio)
sticky_fuzz_target(fuzz_recording LIBS sticky_touch_tuio)
# The expression parser and the scenario reader are compiled into their targets
# (with the fuzzer's instrumentation) rather than linking all of sticky_scenario.
set(scn ${PROJECT_SOURCE_DIR}/src/scenario)
sticky_fuzz_target(fuzz_expression SOURCES ${scn}/expression.cpp)
sticky_fuzz_target(fuzz_scenario_file
  SOURCES ${scn}/scenario_file.cpp ${scn}/expression.cpp ${scn}/measure_registry.cpp ${PROJECT_SOURCE_DIR}/src/teleop/scene.cpp
          ${PROJECT_SOURCE_DIR}/src/cloth/cloth_mode.cpp ${PROJECT_SOURCE_DIR}/src/mj/mj.cpp
  LIBS sticky_touch_io sticky_data mujoco::mujoco)
# The libraries under test are instrumented too, so coverage reaches into them.
foreach(lib sticky_touch sticky_touch_io sticky_touch_tuio)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
endforeach()
