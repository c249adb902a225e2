find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per library module, mirroring lib/. `LABEL x` tags its tests (ctest -L x).
# `LONG pattern...`, after the sources, tags the tests those gtest patterns match `long` instead:
# tests that run again, over many frames, code that shorter tests run, which the sanitizer build
# leaves out (scripts/test.sh).
function(platoon_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "LABEL" "LONG")
  if(arg_LABEL AND arg_LONG)
    message(FATAL_ERROR "platoon_add_test(${name}): LABEL and LONG together are not supported")
  endif()
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE platoon::platoon GTest::gtest_main platoon_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE PLATOON_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                             PLATOON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(arg_LONG)
    string(JOIN ":" long ${arg_LONG})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${long}" PROPERTIES LABELS long)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${long}")
  elseif(arg_LABEL)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${arg_LABEL})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

platoon_add_test(test_core
  core/silenced_output_test.cpp
  core/stats_test.cpp
  core/thread_pool_test.cpp
  core/types_test.cpp)
platoon_add_test(test_control
  control/performance_function_test.cpp
  control/ppc_controller_test.cpp
  control/gain_check_test.cpp
  control/marker_loss_policy_test.cpp
  control/follower_controller_test.cpp)
platoon_add_test(test_kinematics
  kinematics/unicycle_test.cpp
  kinematics/error_dynamics_test.cpp
  kinematics/leader_maneuver_test.cpp)
platoon_add_test(test_sim
  sim/ideal_sensor_test.cpp
  sim/platoon_simulation_test.cpp
  sim/funnel_property_test.cpp
  sim/image_sensor_test.cpp)
# The closed loops through images (label `image_loop`): some 15 minutes each under the sanitizers,
# so the sanitizer build leaves them to the Release build (scripts/test.sh).
platoon_add_test(test_sim_image_loop LABEL image_loop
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
  io/formats/scenario_test.cpp
  io/output/output_dir_test.cpp
  io/output/run_video_test.cpp
  io/runners/labelled_dataset_test.cpp
  io/runners/experiment_test.cpp
  io/runners/track_run_test.cpp
  io/formats/csv_table_test.cpp
  io/formats/general9_test.cpp)

# The apps' shared main (app/app_main.hpp).
platoon_add_test(test_app
  app/app_main_test.cpp)
target_link_libraries(test_app PRIVATE platoon_app_main yaml-cpp)

# Independent validation: POV-Ray renders (scripts/install-deps.sh installs it).
find_program(PLATOON_POVRAY povray)
if(NOT PLATOON_POVRAY)
  message(FATAL_ERROR "povray not found (the validation tests render with it): run scripts/install-deps.sh")
endif()
platoon_add_test(test_validation
  validation/camera_convention_test.cpp
  validation/povray_set_test.cpp
  validation/real_negatives_test.cpp
  validation/povray_guard_test.cpp
  # A tracker over the 218 frames of real footage in order. 55 of them, and tracking mode on our
  # own frames, run under the sanitizers in the other tests.
  LONG RealNegatives.NoMeasurementFromOneTrackerOverTheWholeSequence)
target_compile_definitions(test_validation PRIVATE PLATOON_POVRAY="${PLATOON_POVRAY}")
if(PLATOON_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # As for lib/src/io/sources/image_sequence.cpp (lib/CMakeLists.txt): GCC 12's false positive in <regex>.
  set_source_files_properties(validation/real_negatives_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
# The accuracy targets on that set (docs/perception.md "Independent validation"), apart: label
# `targets`, which scripts/test.sh leaves out as they are not all met; `ctest -L targets` runs them.
# test_validation holds the guard against regressions.
platoon_add_test(test_validation_targets LABEL targets
  validation/povray_targets_test.cpp)
# The set's scene generator (tests/validation/render_povray_set.sh drives it around povray).
add_executable(make_povray_set validation/make_povray_set.cpp)
target_link_libraries(make_povray_set PRIVATE ${OpenCV_LIBS} apriltag::apriltag apriltag::apriltag-utils platoon_warnings)
# `cmake --build build --target povray-set` regenerates data/validation/povray/ (about 20 minutes on 2 cores).
add_custom_target(povray-set
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/render_povray_set.sh $<TARGET_FILE:make_povray_set>
          ${PROJECT_SOURCE_DIR}/data/validation/povray
  DEPENDS make_povray_set
  USES_TERMINAL)

# The fuzz targets' corpora (tests/fuzz/; fuzzing itself needs PLATOON_FUZZ and clang).
add_subdirectory(fuzz)

# The app as a user runs it: exit codes, messages, files.
add_test(NAME app.platoon_sim_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/platoon_sim_cli_test.sh $<TARGET_FILE:platoon-sim> ${PROJECT_SOURCE_DIR}/data)
add_test(NAME app.platoon_track_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/platoon_track_cli_test.sh $<TARGET_FILE:platoon-track> ${PROJECT_SOURCE_DIR}/data)
# The POV-Ray sets through the app, with ViSP's detector beside ours, are label long: PovrayGuard runs
# our trackers over them under the sanitizers, and the one-frame set the app's own code.
add_test(NAME app.platoon_accuracy_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/platoon_accuracy_cli_test.sh $<TARGET_FILE:platoon-accuracy>
          ${PROJECT_SOURCE_DIR}/data sets)
set_tests_properties(app.platoon_accuracy_cli PROPERTIES LABELS long)
add_test(NAME app.platoon_accuracy_cli_one_frame
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/platoon_accuracy_cli_test.sh $<TARGET_FILE:platoon-accuracy>
          ${PROJECT_SOURCE_DIR}/data small)
add_test(NAME app.platoon_calibrate_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/platoon_calibrate_cli_test.sh $<TARGET_FILE:platoon-calibrate>
          $<TARGET_FILE:platoon-track> ${PROJECT_SOURCE_DIR}/data)

# The bad-input catalogue (tests/app/bad_inputs.sh): one test per entry, and docs/testing.md's table.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/app/bad_inputs.sh platoon_bad_inputs)
string(REGEX MATCHALL "\nbad_input [a-z0-9_]+" platoon_bad_inputs "${platoon_bad_inputs}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/bad_inputs.sh)
foreach(entry IN LISTS platoon_bad_inputs)
  string(REGEX REPLACE "\nbad_input " "" id "${entry}")
  if(id MATCHES "^bag_" AND NOT PLATOON_WITH_ROS)
    continue()  # rosbag footage needs the ROS build
  endif()
  add_test(NAME app.bad_input.${id}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/bad_input_test.sh ${id} $<TARGET_FILE_DIR:platoon-sim>
            ${PROJECT_SOURCE_DIR}/data)
  if(PLATOON_SANITIZE AND id MATCHES "^video_")
    # A file that is no video makes OpenCV probe cameras through libraries that leak (lsan.supp);
    # the slow unwinder gives LeakSanitizer the stacks those suppressions match. Only there: it
    # doubles the time of a run.
    set_tests_properties(app.bad_input.${id} PROPERTIES
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:fast_unwind_on_malloc=0:print_suppressions=0")
  endif()
endforeach()
add_test(NAME app.bad_inputs_documented
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/bad_inputs_documented_test.sh ${PROJECT_SOURCE_DIR}/docs/testing.md)

# ROS 1 (built when ROS is found, ros/): the message conversions, and the platoon over ROS end to end
# (a master, the simulator node and 3 follower nodes as processes, 20 s of simulated time in lockstep).
if(PLATOON_WITH_ROS)
  platoon_add_test(test_ros
    ros/conversions_test.cpp)
  target_link_libraries(test_ros PRIVATE platoon_ros)
  add_test(NAME ros.platoon_over_ros
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ros/platoon_over_ros.py
                   --bin $<TARGET_FILE_DIR:platoon_sim_node> --work ${CMAKE_CURRENT_BINARY_DIR}/ros-e2e
                   --followers 3 --duration 20)
  add_test(NAME ros.follower_watchdog
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ros/platoon_over_ros.py
                   --bin $<TARGET_FILE_DIR:platoon_sim_node> --work ${CMAKE_CURRENT_BINARY_DIR}/ros-watchdog
                   --followers 2 --duration 8 --outage 2:3.0:4.5)
  add_test(NAME ros.lockstep_deterministic
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ros/platoon_over_ros.py
                   --bin $<TARGET_FILE_DIR:platoon_sim_node> --work ${CMAKE_CURRENT_BINARY_DIR}/ros-twice
                   --followers 2 --duration 4 --set render.scene=void --twice)
  add_test(NAME ros.launch_demo
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ros/launch_smoke_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/ros-launch)
  set_tests_properties(ros.platoon_over_ros ros.follower_watchdog ros.lockstep_deterministic ros.launch_demo
                       PROPERTIES LABELS ros TIMEOUT 1200)

  # rosbag footage (ros/): the bag source on bags written in the test, and the round trip through
  # platoon-sim --record-bag and platoon-track.
  platoon_add_test(test_ros_bag
    ros/bag_source_test.cpp)
  target_link_libraries(test_ros_bag PRIVATE platoon_ros)
  add_test(NAME ros.bag_round_trip
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ros/bag_round_trip_test.sh $<TARGET_FILE:platoon-sim> $<TARGET_FILE:platoon-track>
            ${PROJECT_SOURCE_DIR}/data)
else()
  # Without ROS a .bag input is refused by name (the run fails before it looks for the file).
  add_test(NAME app.track_bag_without_ros COMMAND platoon-track -i run.bag --topic /robot1/camera/image_raw -o out -q)
  set_tests_properties(app.track_bag_without_ros PROPERTIES
    PASS_REGULAR_EXPRESSION "run.bag: a rosbag input needs platoon-track built with ROS \\(this one was built without ROS\\)")
  add_test(NAME app.sim_record_bag_without_ros COMMAND platoon-sim --sensor image --record-bag run.bag -o out -q)
  set_tests_properties(app.sim_record_bag_without_ros PROPERTIES
    PASS_REGULAR_EXPRESSION "--record-bag: needs platoon-sim built with ROS")
endif()

# The installed package: cmake --install, a consumer of platoon::control alone, the examples, the
# installed platoon-sim (tests/install/package_test.sh). Label `install`: the Release build runs it.
add_test(NAME install.package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/package_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/install-package)
set_tests_properties(install.package PROPERTIES LABELS install TIMEOUT 600)

# Every relative link of README.md and docs/ leads to a file and heading that exist.
add_test(NAME docs.links COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_doc_links.sh)

# The sources follow .clang-format.
add_test(NAME format.check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)

# No function in lib/, app/, ros/ or examples/ is over 80 lines.
add_test(NAME style.function_length COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_function_length.py 80
                                            lib app ros examples WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
