cmake_minimum_required(VERSION 3.16)
project(platoon VERSION 0.1.0 DESCRIPTION "Vision-based platoon control with prescribed performance" LANGUAGES CXX)

option(PLATOON_BUILD_TESTS "Build the unit and integration tests" ON)
option(PLATOON_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(PLATOON_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PLATOON_FUZZ "Build the libFuzzer targets in tests/fuzz/ (needs clang; best with PLATOON_SANITIZE)" OFF)
set(PLATOON_ROS AUTO CACHE STRING "Build the ROS 1 nodes and rosbag support (ros/): AUTO (when ROS is found), ON, OFF")
set_property(CACHE PLATOON_ROS PROPERTY STRINGS AUTO ON OFF)

# ViSP first and once: its config sets CMAKE_CXX_STANDARD and appends -fopenmp -fPIC to the global
# flags (docs/conventions.md "ViSP facts").
find_package(VISP REQUIRED COMPONENTS visp_core visp_io visp_detection)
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
find_package(Threads REQUIRED)

# Warnings for our own targets only (third-party headers come in as SYSTEM).
add_library(platoon_warnings INTERFACE)
target_compile_options(platoon_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

if(PLATOON_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(PLATOON_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PLATOON_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: configure a fresh "
                        "build directory with -DCMAKE_CXX_COMPILER=clang++ (scripts/install-deps.sh installs it)")
  endif()
  # Coverage feedback from everything we compile; the fuzz targets link the engine (tests/fuzz/).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
add_subdirectory(lib)
add_subdirectory(app)
set(PLATOON_WITH_ROS OFF)
if(NOT PLATOON_ROS STREQUAL "OFF")
  add_subdirectory(ros)  # sets PLATOON_WITH_ROS
endif()

# Installed package: find_package(platoon COMPONENTS ...) (cmake/platoonConfig.cmake.in).
include(CMakePackageConfigHelpers)
set(PLATOON_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/platoon)
foreach(component control vision sim io)
  install(TARGETS platoon_${component} EXPORT platoon_${component}Targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT platoon_${component}Targets NAMESPACE platoon:: DESTINATION ${PLATOON_CMAKE_DIR})
endforeach()
configure_package_config_file(cmake/platoonConfig.cmake.in ${PROJECT_BINARY_DIR}/platoonConfig.cmake
                              INSTALL_DESTINATION ${PLATOON_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/platoonConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/platoonConfig.cmake ${PROJECT_BINARY_DIR}/platoonConfigVersion.cmake
        DESTINATION ${PLATOON_CMAKE_DIR})
install(DIRECTORY lib/include/platoon ${PROJECT_BINARY_DIR}/generated/include/platoon
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The data the apps find beside them (app/app_main.hpp, dataDir): share/platoon/{data,calib}.
install(DIRECTORY data/scenarios data/textures data/sequences DESTINATION ${CMAKE_INSTALL_DATADIR}/platoon/data)
install(DIRECTORY calib/ DESTINATION ${CMAKE_INSTALL_DATADIR}/platoon/calib)

if(PLATOON_BUILD_TESTS OR PLATOON_FUZZ)
  enable_testing()
endif()
if(PLATOON_BUILD_TESTS)
  add_subdirectory(tests)  # with tests/fuzz
elseif(PLATOON_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(PLATOON_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
