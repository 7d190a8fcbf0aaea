# MuJoCo glue: model/data ownership, loading MJCF from memory, the warning hook.
add_library(sticky_mj STATIC
  mj.cpp
)
target_include_directories(sticky_mj PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sticky_mj PUBLIC mujoco::mujoco)
sticky_target(sticky_mj)
