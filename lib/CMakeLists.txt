add_library(platoon
  src/control/performance_function.cpp
  src/control/ppc_controller.cpp
  src/control/gain_check.cpp
  src/control/marker_loss_policy.cpp
  src/control/follower_controller.cpp
  src/kinematics/unicycle.cpp
  src/kinematics/leader_maneuver.cpp
  src/sim/ideal_sensor.cpp
  src/sim/image_sensor.cpp
  src/sim/follower_fleet.cpp
  src/sim/platoon_simulation.cpp
  src/sim/run_metrics.cpp
  src/sim/accuracy_grid.cpp
  src/sim/labelled_dataset.cpp
  src/core/silenced_output.cpp
  src/core/thread_pool.cpp
  src/camera/camera_model.cpp
  src/camera/mounting.cpp
  src/camera/camera_file.cpp
  src/camera/camera_response.cpp
  src/render/renderer.cpp
  src/render/scene.cpp
  src/render/sensor_response.cpp
  src/render/textures.cpp
  src/render/textured_plane.cpp
  src/perception/sphere_tracker.cpp
  src/perception/apriltag_tracker.cpp
  src/calib/calibration.cpp
  src/calib/patterns.cpp
  src/calib/synthetic_views.cpp
  src/io/scenario.cpp
  src/io/output_dir.cpp
  src/io/general9.cpp
  src/io/step_log.cpp
  src/io/summary.cpp
  src/io/plots.cpp
  src/io/experiment.cpp
  src/io/frame_recorder.cpp
  src/io/frame_source.cpp
  src/io/image_sequence.cpp
  src/io/track_run.cpp
  src/io/csv_table.cpp
  src/io/grey_image.cpp
  src/io/calibration_run.cpp
)
add_library(platoon::platoon ALIAS platoon)

target_include_directories(platoon PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(platoon PUBLIC cxx_std_17)
# ViSP types (vpCameraParameters, vpImage, vpHomogeneousMatrix) appear in the camera, render and
# perception headers. control/ and kinematics/ include none of them.
target_link_libraries(platoon
  PUBLIC nlohmann_json::nlohmann_json visp_core visp_io visp_detection visp_robot ${OpenCV_LIBS}
  PRIVATE yaml-cpp apriltag::apriltag apriltag::apriltag-utils Threads::Threads platoon_warnings)

if(PLATOON_FUZZ)
  # Comparison tracing (how libFuzzer learns the values an input is compared with) makes the sphere
  # tracker's per-pixel loops several times slower and finds nothing there: edge coverage only.
  set_source_files_properties(src/perception/sphere_tracker.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize-coverage=trace-cmp)
endif()

if(PLATOON_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 with the sanitizers warns -Wmaybe-uninitialized inside <regex> (a std::function in its
  # automaton: a false positive in a system header). Off for the file that uses <regex>, in that
  # build only: the Release build and the clang sanitizer build still check it.
  set_source_files_properties(src/io/image_sequence.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
