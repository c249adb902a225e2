# The examples, built against an installed platoon (the test install.package builds and runs them):
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build build-examples
cmake_minimum_required(VERSION 3.16)
project(platoon_examples LANGUAGES CXX)

find_package(platoon 0.1 REQUIRED COMPONENTS control vision)
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion)

# The PPC law and the kinematics alone: no ViSP, no OpenCV on this program's include path or link line.
add_executable(ppc_two_unicycles ppc_two_unicycles.cpp)
target_link_libraries(ppc_two_unicycles PRIVATE platoon::control)

add_executable(follow_tag_video follow_tag_video.cpp)
target_link_libraries(follow_tag_video PRIVATE platoon::vision)

add_executable(sphere_on_image sphere_on_image.cpp)
target_link_libraries(sphere_on_image PRIVATE platoon::vision)
