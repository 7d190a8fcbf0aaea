# libFuzzer targets (clang only): the TUIO packet handler from raw UDP bytes to
# frames, and the recording line parser. Run with tools/fuzz.
foreach(name fuzz_tuio_packet fuzz_oscdump_line)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE sticky_touch_tuio)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  sticky_target(${name})
endforeach()
# The libraries under test are instrumented too, so coverage reaches into them.
foreach(lib sticky_touch sticky_touch_tuio)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
endforeach()
