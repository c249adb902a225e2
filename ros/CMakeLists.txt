# ROS 1 nodes (Debian's roscpp 1.15 on plain CMake, no catkin): platoon_follower (one per vehicle),
# platoon_sim (the world over topics), and the rosbag frame source and recorder that platoon-track
# and platoon-sim link. The library (lib/) never sees ROS.

# ROS's pluginlib (image_transport, rosbag) runs a python3 at configure time: Debian's, not whatever
# python3 comes first on PATH.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "python3 for ROS's CMake helpers")

set(PLATOON_ROS_PACKAGES roscpp rosbag cv_bridge image_transport sensor_msgs geometry_msgs std_msgs
                         diagnostic_msgs rosgraph_msgs)
foreach(pkg IN LISTS PLATOON_ROS_PACKAGES)
  find_package(${pkg} QUIET)
  if(NOT ${pkg}_FOUND)
    set(PLATOON_ROS_MISSING "${PLATOON_ROS_MISSING} ${pkg}")
  endif()
endforeach()
if(PLATOON_ROS_MISSING)
  if(PLATOON_ROS STREQUAL "ON")
    message(FATAL_ERROR "PLATOON_ROS=ON but ROS packages are missing:${PLATOON_ROS_MISSING} "
                        "(scripts/install-deps.sh installs them)")
  endif()
  message(STATUS "platoon: ROS 1 not found (missing:${PLATOON_ROS_MISSING}): the ROS nodes are not built")
  set(PLATOON_WITH_ROS OFF PARENT_SCOPE)
  return()
endif()
message(STATUS "platoon: building the ROS 1 nodes (roscpp ${roscpp_VERSION})")
set(PLATOON_WITH_ROS ON PARENT_SCOPE)

set(ros_includes "")
set(ros_libraries "")
foreach(pkg IN LISTS PLATOON_ROS_PACKAGES)
  list(APPEND ros_includes ${${pkg}_INCLUDE_DIRS})
  list(APPEND ros_libraries ${${pkg}_LIBRARIES})
endforeach()
list(REMOVE_DUPLICATES ros_includes)

# Message conversions, the follower's and simulator's wiring, and the rosbag source and recorder.
add_library(platoon_ros STATIC
  src/conversions.cpp
  src/parameters.cpp)
add_library(platoon::ros ALIAS platoon_ros)
target_include_directories(platoon_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(platoon_ros SYSTEM PUBLIC ${ros_includes})
target_link_libraries(platoon_ros PUBLIC platoon::platoon ${ros_libraries} PRIVATE platoon_warnings)

add_executable(platoon_follower src/follower_node.cpp)
target_link_libraries(platoon_follower PRIVATE platoon_ros platoon_app_main platoon_warnings)

# Target platoon_sim_node (platoon_sim is the library's simulation component), executable platoon_sim.
add_executable(platoon_sim_node src/sim_node.cpp)
set_target_properties(platoon_sim_node PROPERTIES OUTPUT_NAME platoon_sim)
target_link_libraries(platoon_sim_node PRIVATE platoon_ros platoon_app_main platoon_warnings)

# roslaunch finds <node pkg="platoon_ros" type="..."> through ROS_PACKAGE_PATH=<build>/ros (no catkin,
# no rospack on Debian): a package.xml beside the executables makes that directory the package.
configure_file(package.xml.in ${CMAKE_CURRENT_BINARY_DIR}/package.xml @ONLY)

# rosbag footage: platoon-track reads a bag's camera topic, platoon-sim --record-bag writes one.
target_sources(platoon_ros PRIVATE src/bag_source.cpp src/bag_recorder.cpp)
foreach(app platoon-track platoon-sim)
  target_link_libraries(${app} PRIVATE platoon_ros)
  target_compile_definitions(${app} PRIVATE PLATOON_WITH_ROS)
endforeach()
