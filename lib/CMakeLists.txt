# The library, as four components (docs/architecture.md):
#   platoon::control  core, control, kinematics: the paper's law on plain C++ (std only, no ViSP/OpenCV)
#   platoon::vision   camera, render, perception, calib: ViSP, OpenCV, AprilTag
#   platoon::sim      the sensors and the closed loop
#   platoon::io       file formats, frame sources, outputs and the runners the apps call
# and platoon::platoon, all four.

configure_file(version.hpp.in ${PROJECT_BINARY_DIR}/generated/include/platoon/version.hpp @ONLY)

add_library(platoon_control
  src/core/silenced_output.cpp
  src/core/thread_pool.cpp
  src/control/performance_function.cpp
  src/control/ppc_controller.cpp
  src/control/gain_check.cpp
  src/control/marker_loss_policy.cpp
  src/control/follower_controller.cpp
  src/kinematics/unicycle.cpp
  src/kinematics/leader_maneuver.cpp)
target_include_directories(platoon_control PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(platoon_control PUBLIC cxx_std_17)
target_link_libraries(platoon_control PRIVATE Threads::Threads $<BUILD_INTERFACE:platoon_warnings>)

add_library(platoon_vision
  src/camera/camera_model.cpp
  src/camera/mounting.cpp
  src/camera/camera_file.cpp
  src/camera/camera_response.cpp
  src/render/renderer.cpp
  src/render/scene.cpp
  src/render/sensor_response.cpp
  src/render/textures.cpp
  src/render/textured_plane.cpp
  src/render/marker_visibility.cpp
  src/perception/sphere_tracker.cpp
  src/perception/apriltag_tracker.cpp
  src/calib/calibration.cpp
  src/calib/patterns.cpp
  src/calib/synthetic_views.cpp)
# ViSP and OpenCV types (vpCameraParameters, vpImage, vpHomogeneousMatrix, cv::Mat) are in these headers.
target_link_libraries(platoon_vision
  PUBLIC platoon_control visp_core visp_io visp_detection ${OpenCV_LIBS}
  PRIVATE yaml-cpp apriltag::apriltag apriltag::apriltag-utils $<BUILD_INTERFACE:platoon_warnings>)

add_library(platoon_sim
  src/sim/ideal_sensor.cpp
  src/sim/image_sensor.cpp
  src/sim/follower_fleet.cpp
  src/sim/platoon_simulation.cpp
  src/sim/run_metrics.cpp)
target_link_libraries(platoon_sim PUBLIC platoon_vision PRIVATE $<BUILD_INTERFACE:platoon_warnings>)

add_library(platoon_io
  src/io/formats/scenario.cpp
  src/io/formats/general9.cpp
  src/io/formats/step_log.cpp
  src/io/formats/summary.cpp
  src/io/formats/csv_table.cpp
  src/io/formats/grey_image.cpp
  src/io/sources/frame_source.cpp
  src/io/sources/image_sequence.cpp
  src/io/output/output_dir.cpp
  src/io/output/plots.cpp
  src/io/output/frame_recorder.cpp
  src/io/output/run_view.cpp
  src/io/output/run_video.cpp
  src/io/runners/experiment.cpp
  src/io/runners/track_run.cpp
  src/io/runners/calibration_run.cpp
  src/io/runners/accuracy_grid.cpp
  src/io/runners/labelled_dataset.cpp)
target_link_libraries(platoon_io
  PUBLIC platoon_sim
  PRIVATE nlohmann_json::nlohmann_json yaml-cpp apriltag::apriltag $<BUILD_INTERFACE:platoon_warnings>)

add_library(platoon INTERFACE)
target_link_libraries(platoon INTERFACE platoon_io)

foreach(component control vision sim io)
  set_target_properties(platoon_${component} PROPERTIES EXPORT_NAME ${component})
  add_library(platoon::${component} ALIAS platoon_${component})
endforeach()
add_library(platoon::platoon ALIAS platoon)

if(PLATOON_FUZZ)
  # Comparison tracing (how libFuzzer learns the values an input is compared with) makes the sphere
  # tracker's per-pixel loops several times slower and finds nothing there: edge coverage only.
  set_source_files_properties(src/perception/sphere_tracker.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize-coverage=trace-cmp)
endif()

if(PLATOON_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 with the sanitizers warns -Wmaybe-uninitialized inside <regex> (a std::function in its
  # automaton: a false positive in a system header). Off for the file that uses <regex>, in that
  # build only: the Release build and the clang sanitizer build still check it.
  set_source_files_properties(src/io/sources/image_sequence.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
