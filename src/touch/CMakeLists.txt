# Touch core: frames, regions, tilt filter, scripted tracks. Plain C++, no dependencies.
add_library(sticky_touch STATIC
  text.cpp
  track.cpp
)
target_include_directories(sticky_touch PUBLIC ${PROJECT_SOURCE_DIR}/src)
sticky_target(sticky_touch)

add_subdirectory(io)
add_subdirectory(tuio)
