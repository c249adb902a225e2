# The shared way out of every main (app_main.hpp).
add_library(platoon_app_main STATIC app_main.cpp)
target_include_directories(platoon_app_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(platoon_app_main PUBLIC platoon::platoon CLI11::CLI11 PRIVATE yaml-cpp platoon_warnings)

add_executable(platoon-sim platoon_sim.cpp)
target_link_libraries(platoon-sim PRIVATE platoon_app_main platoon_warnings)

add_executable(platoon-accuracy platoon_accuracy.cpp)
target_link_libraries(platoon-accuracy PRIVATE platoon_app_main platoon_warnings)

add_executable(platoon-track platoon_track.cpp)
target_link_libraries(platoon-track PRIVATE platoon_app_main platoon_warnings)

add_executable(platoon-calibrate platoon_calibrate.cpp)
target_link_libraries(platoon-calibrate PRIVATE platoon_app_main platoon_warnings)

# The build tree has the installed layout's data (app_main.hpp, dataDir): <build>/share/platoon/{data,calib}.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/platoon)
foreach(dir data calib)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${PROJECT_BINARY_DIR}/share/platoon/${dir} SYMBOLIC)
endforeach()

install(TARGETS platoon-sim platoon-track platoon-calibrate platoon-accuracy RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
