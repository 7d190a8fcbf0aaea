cmake_minimum_required(VERSION 3.22)
project(sticky VERSION 0.1 LANGUAGES CXX)

# ---- Options (all prefixed STICKY_) -------------------------------------------
option(STICKY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STICKY_WERROR "Treat warnings on our own targets as errors" ON)
option(STICKY_FUZZ "Build libFuzzer targets (needs clang and libclang-rt-14-dev)" OFF)
option(STICKY_TESTS "Build the Catch2 test programs" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(StickyTarget)
include(StickyVersion)

# ---- Dependencies (Debian packages, see tools/deps.txt) -----------------------
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(mujoco REQUIRED)
pkg_check_modules(LIBLO REQUIRED IMPORTED_TARGET liblo)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Threads REQUIRED)

# ---- Modules (docs/architecture.md; tools/check_layers checks the includes) -----
# app -> {live, bench} -> session -> scenario -> {teleop, cloth, render} -> touch;
# teleop -> mj. Nothing below session knows a driver; cloth never sees MuJoCo.
add_subdirectory(src/data)
add_subdirectory(src/touch)
add_subdirectory(src/mj)
add_subdirectory(src/cloth)
add_subdirectory(src/teleop)
add_subdirectory(src/render)
add_subdirectory(src/scenario)
add_subdirectory(src/session)
add_subdirectory(src/live)
add_subdirectory(bench)
add_subdirectory(src/app)

if(STICKY_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STICKY_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
