find_package(benchmark REQUIRED)
add_executable(platoon-bench control_bench.cpp sim_bench.cpp perception_bench.cpp track_bench.cpp calib_bench.cpp)
target_link_libraries(platoon-bench PRIVATE platoon::platoon benchmark::benchmark_main platoon_warnings)
target_compile_definitions(platoon-bench PRIVATE PLATOON_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
