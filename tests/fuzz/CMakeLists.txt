# libFuzzer targets (PLATOON_FUZZ=ON, clang): one per input format a user hands us, mirroring tests/.
# Each has a seed corpus in corpus/<name>/ (shipped files, small hand-made ones, and every input
# that once crashed it), replayed by ctest (label `fuzz`); scripts/fuzz.sh fuzzes them.
string(REGEX MATCH "^[0-9]+" platoon_clang_major "${CMAKE_CXX_COMPILER_VERSION}")
find_library(PLATOON_LIBFUZZER NAMES Fuzzer PATHS /usr/lib/llvm-${platoon_clang_major}/lib NO_DEFAULT_PATH)
if(NOT PLATOON_LIBFUZZER)
  message(FATAL_ERROR "PLATOON_FUZZ: libFuzzer.a for clang ${platoon_clang_major} not found in "
                      "/usr/lib/llvm-${platoon_clang_major}/lib: scripts/install-deps.sh installs libfuzzer-14-dev")
endif()

function(platoon_add_fuzzer name)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE platoon::platoon platoon_warnings ${PLATOON_LIBFUZZER})
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # -runs=0: run every corpus file once, no fuzzing; a crash fails the test and is saved here.
  add_test(NAME fuzz.${name}.corpus
    COMMAND fuzz_${name} -runs=0 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz.${name}.corpus PROPERTIES LABELS fuzz)
endfunction()

platoon_add_fuzzer(scenario)        # scenario YAML + --set overrides: parser and validation
# Read as if it were in data/scenarios/, so the shipped scenarios' relative paths resolve.
target_compile_definitions(fuzz_scenario PRIVATE PLATOON_SCENARIO_SOURCE="${PROJECT_SOURCE_DIR}/data/scenarios/fuzz.yaml")
platoon_add_fuzzer(camera_xml)      # ViSP camera XML
platoon_add_fuzzer(camera_yaml)     # OpenCV calibration YAML
platoon_add_fuzzer(track_csv)       # timestamps and ground-truth CSV
platoon_add_fuzzer(decode_track)    # image file bytes -> decoder -> each tracker
platoon_add_fuzzer(pixels_track)    # arbitrary pixels of a valid size -> each tracker
