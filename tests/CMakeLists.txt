find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per library module, mirroring lib/.
function(platoon_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE platoon::platoon GTest::gtest_main platoon_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE PLATOON_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                             PLATOON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

platoon_add_test(test_control
  control/performance_function_test.cpp
  control/ppc_controller_test.cpp
  control/gain_check_test.cpp)
platoon_add_test(test_kinematics
  kinematics/unicycle_test.cpp
  kinematics/error_dynamics_test.cpp
  kinematics/leader_maneuver_test.cpp)
platoon_add_test(test_sim
  sim/ideal_sensor_test.cpp
  sim/marker_loss_policy_test.cpp
  sim/platoon_simulation_test.cpp
  sim/funnel_property_test.cpp
  sim/image_loop_test.cpp)
platoon_add_test(test_camera
  camera/camera_test.cpp)
platoon_add_test(test_render
  render/renderer_test.cpp)
platoon_add_test(test_perception
  perception/tracker_test.cpp
  perception/robust_tracker_test.cpp)
platoon_add_test(test_calib
  calib/calibration_test.cpp)
platoon_add_test(test_io
  io/scenario_test.cpp
  io/output_dir_test.cpp
  io/experiment_test.cpp
  io/track_run_test.cpp)

# The app as a user runs it: exit codes, messages, files.
add_test(NAME app.platoon_sim_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/platoon_sim_cli_test.sh $<TARGET_FILE:platoon-sim> ${PROJECT_SOURCE_DIR}/data)
add_test(NAME app.platoon_track_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/platoon_track_cli_test.sh $<TARGET_FILE:platoon-track> ${PROJECT_SOURCE_DIR}/data)
add_test(NAME app.platoon_calibrate_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/platoon_calibrate_cli_test.sh $<TARGET_FILE:platoon-calibrate>
          $<TARGET_FILE:platoon-track> ${PROJECT_SOURCE_DIR}/data)
