# TUIO side of the touch layer: OSC decoding (liblo), the TUIO state machine, the
# live UDP receiver and sender, recordings in oscdump text and their replay.
add_library(sticky_touch_tuio STATIC
  osc.cpp
  oscdump_format.cpp
  recorder.cpp
  replay.cpp
  tuio_receiver.cpp
  tuio_tracker.cpp
  tuio_writer.cpp
)
target_link_libraries(sticky_touch_tuio PUBLIC sticky_touch Threads::Threads PRIVATE PkgConfig::LIBLO sticky_version)
sticky_target(sticky_touch_tuio)
