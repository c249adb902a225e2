# Fuzz targets, one per input format a user hands us, mirroring tests/. Each has a seed corpus in
# corpus/<name>/ (shipped files, small hand-made ones, and every input that once crashed it).
# With PLATOON_FUZZ (clang) each links libFuzzer as fuzz_<name> (scripts/fuzz.sh fuzzes them);
# in every build ctest replays each corpus (label `fuzz`): through libFuzzer with -runs=0, or
# through replay_main.cpp as replay_<name> when libFuzzer is not there.
if(PLATOON_FUZZ)
  string(REGEX MATCH "^[0-9]+" platoon_clang_major "${CMAKE_CXX_COMPILER_VERSION}")
  find_library(PLATOON_LIBFUZZER NAMES Fuzzer PATHS /usr/lib/llvm-${platoon_clang_major}/lib NO_DEFAULT_PATH)
  if(NOT PLATOON_LIBFUZZER)
    message(FATAL_ERROR "PLATOON_FUZZ: libFuzzer.a for clang ${platoon_clang_major} not found in "
                        "/usr/lib/llvm-${platoon_clang_major}/lib: scripts/install-deps.sh installs libfuzzer-14-dev")
  endif()
endif()

# platoon_add_fuzzer(name [DEFINITIONS ...]): name_fuzz.cpp, corpus/name/.
function(platoon_add_fuzzer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "DEFINITIONS")
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(PLATOON_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} ${name}_fuzz.cpp)
    target_link_libraries(${target} PRIVATE ${PLATOON_LIBFUZZER})
    # -runs=0: run every corpus file once, no fuzzing; a crash fails the test and is saved here.
    set(command ${target} -runs=0 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ ${corpus})
  else()
    set(target replay_${name})
    add_executable(${target} ${name}_fuzz.cpp replay_main.cpp)
    set(command ${target} ${corpus})
  endif()
  target_link_libraries(${target} PRIVATE platoon::platoon platoon_warnings)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE ${arg_DEFINITIONS})
  add_test(NAME fuzz.${name}.corpus COMMAND ${command})
  set_tests_properties(fuzz.${name}.corpus PROPERTIES LABELS fuzz)
endfunction()

# Scenarios are read as if they were in data/scenarios/, so the shipped ones' relative paths resolve.
platoon_add_fuzzer(scenario         # scenario YAML + --set overrides: parser and validation
  DEFINITIONS PLATOON_SCENARIO_SOURCE="${PROJECT_SOURCE_DIR}/data/scenarios/fuzz.yaml")
platoon_add_fuzzer(camera_xml)      # ViSP camera XML
platoon_add_fuzzer(camera_yaml)     # OpenCV calibration YAML
platoon_add_fuzzer(track_csv)       # timestamps and ground-truth CSV
platoon_add_fuzzer(decode_track)    # image file bytes -> decoder -> each tracker
platoon_add_fuzzer(pixels_track)    # arbitrary pixels of a valid size -> each tracker

