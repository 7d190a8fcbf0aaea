# Touch files: frames as JSON lines, scripted tracks from YAML, strict YAML reading.
add_library(sticky_touch_io STATIC
  frames_jsonl.cpp
  track_yaml.cpp
  yaml_limits.cpp
  yaml_read.cpp
)
target_link_libraries(sticky_touch_io PUBLIC sticky_touch yaml-cpp PRIVATE nlohmann_json::nlohmann_json)
sticky_target(sticky_touch_io)
