cmake_minimum_required(VERSION 3.16)
project(platoon VERSION 0.1.0 DESCRIPTION "Vision-based platoon control with prescribed performance" LANGUAGES CXX)

option(PLATOON_BUILD_TESTS "Build the unit and integration tests" ON)
option(PLATOON_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(PLATOON_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# ViSP first and once: its config sets CMAKE_CXX_STANDARD and appends -fopenmp -fPIC to the global
# flags (CONVENTIONS.md section 3).
find_package(VISP REQUIRED COMPONENTS visp_core visp_io visp_detection visp_robot)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(apriltag REQUIRED)  # the system library: tag bitmaps ViSP's bundled copy does not expose

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# Warnings for our own targets only (third-party headers come in as SYSTEM).
add_library(platoon_warnings INTERFACE)
target_compile_options(platoon_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

if(PLATOON_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(lib)
add_subdirectory(app)

if(PLATOON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(PLATOON_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
