# Where models/ and scenarios/ are found: --data-dir, STICKY_DATA, an install's
# share/sticky, or the source tree (data_dir.h).
add_library(sticky_data STATIC data_dir.cpp)
target_include_directories(sticky_data PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(sticky_data PRIVATE STICKY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sticky_target(sticky_data)
