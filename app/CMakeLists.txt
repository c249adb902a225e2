# The shared way out of every main (app_main.hpp).
add_library(platoon_app_main STATIC app_main.cpp)
target_include_directories(platoon_app_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(platoon_app_main PUBLIC platoon::platoon CLI11::CLI11 PRIVATE yaml-cpp platoon_warnings)

add_executable(platoon-sim platoon_sim.cpp)
target_link_libraries(platoon-sim PRIVATE platoon_app_main platoon_warnings)
target_compile_definitions(platoon-sim PRIVATE PLATOON_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_executable(platoon-accuracy platoon_accuracy.cpp)
target_link_libraries(platoon-accuracy PRIVATE platoon_app_main platoon_warnings)
target_compile_definitions(platoon-accuracy PRIVATE PLATOON_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_executable(platoon-track platoon_track.cpp)
target_link_libraries(platoon-track PRIVATE platoon_app_main platoon_warnings)

add_executable(platoon-calibrate platoon_calibrate.cpp)
target_link_libraries(platoon-calibrate PRIVATE platoon_app_main platoon_warnings)
