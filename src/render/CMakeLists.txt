# Rendering: an OSMesa offscreen GL context, MuJoCo's renderer with our overlay
# (touches, regions, targets, two-sided meshes, text), and an FFmpeg video writer.
add_library(sticky_render STATIC
  mkv_frames.cpp
  offscreen_context.cpp
  offscreen_video.cpp
  scene_renderer.cpp
  video_writer.cpp
)
target_include_directories(sticky_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sticky_render PUBLIC mujoco::mujoco PRIVATE PkgConfig::OSMESA sticky_touch)
sticky_target(sticky_render)
