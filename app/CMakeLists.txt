add_executable(platoon-sim platoon_sim.cpp)
target_link_libraries(platoon-sim PRIVATE platoon::platoon CLI11::CLI11 platoon_warnings)
target_compile_definitions(platoon-sim PRIVATE PLATOON_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_executable(platoon-accuracy platoon_accuracy.cpp)
target_link_libraries(platoon-accuracy PRIVATE platoon::platoon CLI11::CLI11 platoon_warnings)
target_compile_definitions(platoon-accuracy PRIVATE PLATOON_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_executable(platoon-track platoon_track.cpp)
target_link_libraries(platoon-track PRIVATE platoon::platoon CLI11::CLI11 platoon_warnings)

add_executable(platoon-calibrate platoon_calibrate.cpp)
target_link_libraries(platoon-calibrate PRIVATE platoon::platoon CLI11::CLI11 platoon_warnings)
